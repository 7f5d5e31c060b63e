"""ShaderKey: the smallest description of the code a draw needs, and the program cache.

`key_of` is a pure function of the GL state (plus the bound textures' base formats); the
program for a key is shaders/ff.vert + ff.frag compiled under a `#define` preamble made
from the key. Two draws with the same key share one program; a feature that is off is
never defined, so its `#if` blocks compile to nothing (Mesa's ffvertex_prog.c does the same).
"""
import pathlib
from dataclasses import dataclass

from . import enums as E
from .state import (COMBINE_ORDER, FOG_COORD_SLOT, GLENV_TEXGEN_HINT, MAX_CLIP_PLANES, MAX_TEXTURE_UNITS,
                    SECONDARY_COLOR_SLOT, combine_state)

TEXGEN_CODES = {E.GL_OBJECT_LINEAR: 1, E.GL_EYE_LINEAR: 2, E.GL_SPHERE_MAP: 3, E.GL_REFLECTION_MAP: 4,
                E.GL_NORMAL_MAP: 5}
_FRAGMENT_MODES = (3, 4, 5)  # sphere, reflection and normal map are what per-fragment evaluation changes
_TEXGEN_CAPS = (E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q)
# glTexGen texture target priority on one unit
TARGET_PRIORITY = (E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_3D, E.GL_TEXTURE_2D, E.GL_TEXTURE_1D)
_SAMPLERS = {E.GL_TEXTURE_1D: "sampler1D", E.GL_TEXTURE_2D: "sampler2D", E.GL_TEXTURE_3D: "sampler3D",
             E.GL_TEXTURE_CUBE_MAP: "samplerCube"}


# ShaderKey.pixels: what a pixel rectangle's fragments take from its image
PIXELS_IMAGE, PIXELS_BITMAP, PIXELS_DEPTH = 1, 2, 3


@dataclass(frozen=True)
class UnitKey:
    target: int  # 0 when the unit does not texture
    base_format: int
    env_mode: int
    texgen: tuple  # TEXGEN_CODES per coordinate s, t, r, q; 0 = not generated
    fragment: bool  # some coordinate is generated per fragment
    clamp: int = 0  # GL_CLAMP under linear filtering: bits s=1, t=2, r=4 clamped to [0,1] in the shader
    combine: tuple = ()  # GL_COMBINE settings in state.COMBINE_ORDER; () for the other env modes
    texture_matrix: bool = True  # False when the unit's texture matrix is the identity (Mesa keys this too)
    affine: bool = False  # q is exactly 1 at every vertex (set by the renderer per batch): no division by q


@dataclass(frozen=True)
class LightKey:
    positional: bool
    spot: bool
    attenuated: bool


# ShaderKey.color_sum: the secondary colour is the vertices' own (GL_COLOR_SUM, lighting off) or
# lighting's specular term (GL_SEPARATE_SPECULAR_COLOR, which sums whatever GL_COLOR_SUM says);
# lit in GL_SINGLE_COLOR the secondary colour is 0, so there is nothing to add.
COLOR_SUM_VERTEX, COLOR_SUM_SPECULAR = 1, 2


@dataclass(frozen=True)
class ShaderKey:
    lights: tuple = None  # None: lighting off; else one LightKey per enabled light
    local_viewer: bool = False
    two_side: bool = False
    color_material: int = 0  # the tracked property, 0 when off
    color_material_sides: int = 0  # bit 0 front, bit 1 back
    normal_mode: int = 0  # 0 as is, GL_RESCALE_NORMAL or GL_NORMALIZE
    flat_lit: bool = False
    fragment_lighting: bool = False
    units: tuple = ()
    alpha_func: int = 0
    fog: int = 0
    point_snap: bool = False  # drawing points: centre them as legacy (non-sprite) GL points
    point_smooth: bool = False  # GL_POINT_SMOOTH points: Mesa's aapoint discs
    line_smooth: bool = False  # GL_LINE_SMOOTH lines: Mesa's aaline quads (made by the renderer)
    point_attenuated: bool = False  # glPointParameter distance attenuation: a size per vertex
    sprite_units: int = 0  # GL_POINT_SPRITE: bit i when unit i's coordinates are replaced
    shininess_zero: bool = False  # Mesa's material_shininess_is_zero: the degenerate specular term
    polygon_stipple: bool = False  # a stippled polygon draw (set by the renderer for TRIANGLES batches)
    clip_planes: int = 0  # bit i: GL_CLIP_PLANEi is enabled (gl_ClipDistance[i] is written)
    fog_coord: bool = False  # fog from the vertices' glFogCoord (GL_FOG_COORD_SRC = GL_FOG_COORD)
    color_sum: int = 0  # added after texturing: COLOR_SUM_VERTEX (glSecondaryColor) or COLOR_SUM_SPECULAR
    pixels: int = 0  # a pixel rectangle: PIXELS_IMAGE (glDrawPixels/glCopyPixels) or PIXELS_BITMAP

    @property
    def fragment_eval(self):
        return self.fragment_lighting or any(unit.fragment for unit in self.units)

    @property
    def needs_normal(self):
        return self.lights is not None or any(
            code in (3, 4, 5) for unit in self.units for code in unit.texgen)

    def describe(self):
        """One line saying what this program contains (for `glenv info --shaders`)."""
        parts = []
        if self.lights is not None:
            parts.append(f"lighting×{len(self.lights)}" + (" per-fragment" if self.fragment_lighting else ""))
        for index, unit in enumerate(self.units):
            if unit.target:
                gen = "".join("-OESRN"[code] for code in unit.texgen)
                parts.append(f"unit{index}:{_SAMPLERS[unit.target]}/{unit.env_mode:#x}/texgen={gen}"
                             + ("/fragment" if unit.fragment else ""))
        if self.fog:
            parts.append(f"fog={self.fog:#x}" + ("/coord" if self.fog_coord else ""))
        if self.color_sum:
            parts.append("separate-specular" if self.color_sum == COLOR_SUM_SPECULAR else "color-sum")
        if self.alpha_func:
            parts.append(f"alpha={self.alpha_func:#x}")
        if self.polygon_stipple:
            parts.append("polygon-stipple")
        if self.line_smooth:
            parts.append("smooth-lines")
        if self.point_smooth or self.point_attenuated or self.sprite_units:
            parts.append("points:" + "/".join(name for name, on in (
                ("smooth", self.point_smooth), ("attenuated", self.point_attenuated),
                (f"sprite={self.sprite_units:#x}", self.sprite_units)) if on))
        if self.clip_planes:
            parts.append(f"clip-planes={self.clip_planes:#x}")
        if self.pixels:
            parts.append({PIXELS_IMAGE: "pixel image", PIXELS_BITMAP: "bitmap", PIXELS_DEPTH: "depth image"}[self.pixels])
        return ", ".join(parts) or "plain colour"


def _unit_key(state, index, textures, fragment_texgen):
    unit = state.units[index]
    for target in TARGET_PRIORITY:
        if state.enables.get((target, index)):
            texture = textures.resolve(target, unit.bindings[target])
            if texture is None or not texture.complete:
                continue  # as Mesa: the next enabled target that is complete; none disables the unit
            codes = tuple(TEXGEN_CODES[unit.texgen[c].mode] if state.enables.get((cap, index)) else 0
                          for c, cap in enumerate(_TEXGEN_CAPS))
            fragment = fragment_texgen and any(code in _FRAGMENT_MODES for code in codes)
            combine = ()
            if unit.env_mode == E.GL_COMBINE:
                settings = combine_state(unit)
                combine = tuple(settings[name] for name in COMBINE_ORDER)
            return UnitKey(target, texture.base_format, unit.env_mode, codes, fragment,
                           getattr(texture, "clamp_mask", 0), combine,
                           not state.texture_matrices[index].is_identity)
    return None


def key_of(state, textures, default_texgen="vertex"):
    """The ShaderKey of a draw under `state`; `textures.resolve(target, name)` gives bound objects."""
    hint = state.hints.get(GLENV_TEXGEN_HINT, E.GL_DONT_CARE)
    per_fragment = hint == E.GL_NICEST or (hint == E.GL_DONT_CARE and default_texgen == "fragment")
    units = [_unit_key(state, i, textures, per_fragment) for i in range(MAX_TEXTURE_UNITS)]
    while units and units[-1] is None:
        units.pop()
    units = tuple(u or UnitKey(0, 0, 0, (0, 0, 0, 0), False, texture_matrix=False) for u in units)

    lights = None
    local_viewer = two_side = False
    color_material = color_material_sides = 0
    flat_lit = False
    shininess_zero = False
    if state.enables.get(E.GL_LIGHTING):
        lights = []
        for i, light in enumerate(state.lights):
            if state.enables.get(E.GL_LIGHT0 + i):
                positional = light.position[3] != 0.0
                lights.append(LightKey(positional, light.spot_cutoff != 180.0,
                                       positional and tuple(light.attenuation) != (1.0, 0.0, 0.0)))
        lights = tuple(lights)
        local_viewer = state.light_model_local_viewer
        two_side = state.light_model_two_side
        if state.enables.get(E.GL_COLOR_MATERIAL):
            color_material = state.color_material_mode
            color_material_sides = {E.GL_FRONT: 1, E.GL_BACK: 2, E.GL_FRONT_AND_BACK: 3}[state.color_material_face]
        flat_lit = state.shade_model == E.GL_FLAT
        # as Mesa's make_state_key: the front shininess, or with two-sided lighting the back one too
        shininess_zero = state.front_material.shininess == 0.0 and not (
            two_side and state.back_material.shininess != 0.0)
    normal_mode = 0
    if state.enables.get(E.GL_NORMALIZE):
        normal_mode = E.GL_NORMALIZE
    elif state.enables.get(E.GL_RESCALE_NORMAL):
        normal_mode = E.GL_RESCALE_NORMAL
    alpha_func = state.alpha_func[0] if state.enables.get(E.GL_ALPHA_TEST) else 0
    if alpha_func == E.GL_ALWAYS:
        alpha_func = 0  # passes everything: no code
    return ShaderKey(
        lights=lights, local_viewer=local_viewer, two_side=two_side, color_material=color_material,
        color_material_sides=color_material_sides, normal_mode=normal_mode, flat_lit=flat_lit,
        fragment_lighting=lights is not None and per_fragment and state.shade_model != E.GL_FLAT,
        units=units, alpha_func=alpha_func, fog=state.fog_mode if state.enables.get(E.GL_FOG) else 0,
        shininess_zero=shininess_zero,
        fog_coord=bool(state.enables.get(E.GL_FOG)) and state.fog_coord_source == E.GL_FOG_COORD,
        color_sum=(COLOR_SUM_SPECULAR if state.light_model_color_control == E.GL_SEPARATE_SPECULAR_COLOR else 0)
        if lights is not None else (COLOR_SUM_VERTEX if state.enables.get(E.GL_COLOR_SUM) else 0),
        clip_planes=sum(1 << i for i in range(MAX_CLIP_PLANES) if state.enables.get(E.GL_CLIP_PLANE0 + i)))


assert FOG_COORD_SLOT == 8, "ff.vert reads the fog coordinate as a_texcoord8"
assert SECONDARY_COLOR_SLOT == 9, "ff.vert reads the secondary colour as a_texcoord9"


def _glsl_bools(values):
    return "bool[](" + ", ".join("true" if v else "false" for v in values) + ")"


def preamble(key):
    """The `#define` lines that specialize ff.vert / ff.frag for `key`."""
    d = {
        "NUM_UNITS": len(key.units),
        "NEEDS_NORMAL": int(key.needs_normal),
        "NORMALIZE": int(key.normal_mode == E.GL_NORMALIZE),
        "RESCALE_NORMAL": int(key.normal_mode == E.GL_RESCALE_NORMAL),
        "FLAT_LIT": int(key.flat_lit),
        "FRAGMENT_EVAL": int(key.fragment_eval),
        "FRAGMENT_LIGHTING": int(key.fragment_lighting),
        "TWO_SIDE": int(key.two_side),
        "ALPHA_FUNC": key.alpha_func,
        "FOG": key.fog,
        "POINT_SNAP": int(key.point_snap),
        "POINT_SMOOTH": int(key.point_smooth),
        "LINE_SMOOTH": int(key.line_smooth),
        "POINT_ATTENUATED": int(key.point_attenuated),
        "SPRITE_UNITS": key.sprite_units,
        "PIXELS": key.pixels,
        "FOG_COORD": int(key.fog_coord),
        "COLOR_SUM": key.color_sum,
        "SEPARATE_SPECULAR": int(key.color_sum == COLOR_SUM_SPECULAR),
        # the vertex stage hands the fragment stage a secondary colour (per-fragment lighting makes its own)
        "VERTEX_SECONDARY": int(key.color_sum == COLOR_SUM_VERTEX
                                or (key.color_sum == COLOR_SUM_SPECULAR and not key.fragment_lighting)),
        "CLIP_PLANES": key.clip_planes,
        "POLYGON_STIPPLE": int(key.polygon_stipple),
        "SHININESS_ZERO": int(key.shininess_zero),
        "LIGHTING": int(key.lights is not None),
        "ANY_OBJECT_LINEAR": int(any(1 in u.texgen for u in key.units)),
        "ANY_EYE_LINEAR": int(any(2 in u.texgen for u in key.units)),
    }
    lights = key.lights or ()
    d.update({
        "NUM_LIGHTS": len(lights),
        "LIGHT_POSITIONAL_INIT": _glsl_bools(l.positional for l in lights),
        "LIGHT_SPOT_INIT": _glsl_bools(l.spot for l in lights),
        "LIGHT_ATTENUATED_INIT": _glsl_bools(l.attenuated for l in lights),
        "LOCAL_VIEWER": int(key.local_viewer),
        "COLOR_MATERIAL": key.color_material,
        "COLOR_MATERIAL_SIDES": key.color_material_sides,
    })
    # ARB_texture_env_crossbar: some GL_COMBINE source reads another unit's texture
    d["CROSSBAR"] = int(any(E.GL_TEXTURE0 <= source < E.GL_TEXTURE0 + MAX_TEXTURE_UNITS
                            for unit in key.units for source in unit.combine[2:8]))
    for i in range(MAX_TEXTURE_UNITS):
        unit = key.units[i] if i < len(key.units) else None
        target = unit.target if unit else 0
        d[f"UNIT{i}_TARGET"] = target
        if target:
            vertex_modes = tuple(0 if (unit.fragment and c in _FRAGMENT_MODES) else c for c in unit.texgen)
            fragment_modes = tuple(c if (unit.fragment and c in _FRAGMENT_MODES) else 0 for c in unit.texgen)
            d[f"UNIT{i}_SAMPLER"] = _SAMPLERS[target]
            d[f"UNIT{i}_ENV"] = unit.env_mode
            d[f"UNIT{i}_FORMAT"] = unit.base_format
            d[f"UNIT{i}_CLAMP"] = unit.clamp
            d[f"UNIT{i}_AFFINE"] = int(unit.affine)
            d[f"UNIT{i}_COMBINE"] = int(bool(unit.combine))
            if unit.combine:
                c = unit.combine  # rgb, alpha, src0..2 rgb, src0..2 alpha, op0..2 rgb, op0..2 alpha, scales
                d[f"UNIT{i}_COMBINE_ARGS"] = ("%d, %d, ivec3(%d, %d, %d), ivec3(%d, %d, %d), ivec3(%d, %d, %d), "
                                              "ivec3(%d, %d, %d), %.1f, %.1f") % c
            d[f"UNIT{i}_FRAGMENT"] = "true" if unit.fragment else "false"
            d[f"UNIT{i}_VERTEX_TEXGEN"] = "ivec4(%d, %d, %d, %d)" % vertex_modes
            d[f"UNIT{i}_FRAGMENT_TEXGEN"] = "ivec4(%d, %d, %d, %d)" % fragment_modes
        else:
            d[f"UNIT{i}_COMBINE"] = 0
        if not target and i < len(key.units):
            d[f"UNIT{i}_FRAGMENT"] = "false"
            d[f"UNIT{i}_VERTEX_TEXGEN"] = "ivec4(0)"
    d["UNIT_TEXTURE_MATRIX_INIT"] = _glsl_bools(u.texture_matrix for u in key.units)
    # per fragment, a cube map looked up along its generated reflection needs only its direction
    d["UNIT_REFLECTION_DIRECTION_INIT"] = _glsl_bools(
        u.fragment and u.target == E.GL_TEXTURE_CUBE_MAP and u.affine and not u.texture_matrix
        and u.texgen[:3] == (TEXGEN_CODES[E.GL_REFLECTION_MAP],) * 3 for u in key.units)
    return "\n".join(f"#define {name} {value}" for name, value in d.items()) + "\n"


def shader_dir():
    """shaders/ next to the package when running from a checkout, glenv/shaders in a wheel."""
    here = pathlib.Path(__file__).resolve().parent
    for candidate in (here / "shaders", here.parent / "shaders"):
        if (candidate / "ff.vert").is_file():
            return candidate
    raise FileNotFoundError(f"glenv's GLSL files are missing (looked in {here / 'shaders'} and "
                            f"{here.parent / 'shaders'}): reinstall glenv")


class ProgramCache:
    """One compiled moderngl.Program per ShaderKey, with counts for tests and `glenv info`."""

    VERSION = "#version 330 core\n"

    def __init__(self, mgl):
        self.mgl = mgl
        self.programs = {}
        self.feedback = {}  # (ShaderKey, varyings) -> vertex-only transform-feedback program
        self.glsl = {}  # glenv.glsl: (user sources, StageKey, fixed ShaderKey) -> moderngl.Program
        self.compiled = 0
        self.hits = 0
        directory = shader_dir()
        self._vertex = (directory / "ff.vert").read_text()
        self._fragment = (directory / "ff.frag").read_text()
        for include in directory.glob("*.glsl"):
            mgl.includes[include.name] = include.read_text()

    def get(self, key):
        program = self.programs.get(key)
        if program is not None:
            self.hits += 1
            return program
        head = self.VERSION + preamble(key)
        program = self.mgl.program(vertex_shader=head + self._vertex, fragment_shader=head + self._fragment)
        program.extra = {"uniforms": {name for name in program}, "key": key}
        self.programs[key] = program
        self.compiled += 1
        return program

    def vertex_feedback(self, key, varyings):
        """The vertex stage of `key` alone, capturing `varyings` by transform feedback (glRasterPos
        runs its point through it, as Mesa's st_RasterPos runs the vertex program)."""
        cache_key = (key, tuple(varyings))
        program = self.feedback.get(cache_key)
        if program is None:
            head = self.VERSION + preamble(key)
            program = self.mgl.program(vertex_shader=head + self._vertex, varyings=list(varyings))
            program.extra = {"uniforms": {name for name in program}, "key": key}
            self.feedback[cache_key] = program
            self.compiled += 1
        else:
            self.hits += 1
        return program

    @property
    def stats(self):
        return {"programs": len(self.programs), "compiled": self.compiled, "hits": self.hits}

    def release(self):
        for program in (*self.programs.values(), *self.feedback.values(), *self.glsl.values()):
            program.release()
        self.programs.clear()
        self.feedback.clear()
        self.glsl.clear()

