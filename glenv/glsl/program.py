"""GL 2.0 shader and program objects over translated GLSL, and the per-draw program variants.

A `Shader` keeps its source and compile result; glCompileShader translates it (translate.py)
and compiles the translation with the driver, so status and log are the driver's, on the
user's lines. A `Program` links copies of its shaders' sources: it owns the user's uniform
values and attribute locations (GL-visible numbers glenv assigns), independent of the
moderngl programs that draw it. Those are its `variants`, one per (StageKey bits, the
fixed-function ShaderKey of a missing stage), built on first use; the compiled programs live in
the context's ProgramCache keyed by (sources, those bits), so equal sources compile once.
"""
import ctypes
import re
from dataclasses import dataclass, replace

from .. import enums as E
from .._lazy import lazy_numpy
from ..shadergen import _TEXGEN_CAPS, TEXGEN_CODES, ShaderKey, UnitKey, preamble
from ..state import MAX_TEXTURE_UNITS, State
from .translate import FRAGMENT, VERTEX, StageKey, TranslationError, translated as translate, user_name

np = lazy_numpy(__name__)

GL_VERTEX_SHADER, GL_FRAGMENT_SHADER = E.GL_VERTEX_SHADER, E.GL_FRAGMENT_SHADER
STAGES = {GL_VERTEX_SHADER: VERTEX, GL_FRAGMENT_SHADER: FRAGMENT}
MAX_VERTEX_ATTRIBS = 16

# sampler uniform GL type -> texture target
SAMPLER_TARGETS = {E.GL_SAMPLER_1D: E.GL_TEXTURE_1D, E.GL_SAMPLER_2D: E.GL_TEXTURE_2D,
                   E.GL_SAMPLER_3D: E.GL_TEXTURE_3D, E.GL_SAMPLER_CUBE: E.GL_TEXTURE_CUBE_MAP,
                   E.GL_SAMPLER_1D_SHADOW: E.GL_TEXTURE_1D, E.GL_SAMPLER_2D_SHADOW: E.GL_TEXTURE_2D}
_INTERNAL = re.compile(r"(a|v|u)_\w+\Z|glenv_(?!id_)")


def is_user_name(name):
    """A name the user's code declared (as opposed to a built-in or fixed-function one)."""
    return not _INTERNAL.match(name)


class Shader:
    def __init__(self, name, shader_type):
        self.name = name
        self.type = shader_type
        self.stage = STAGES[shader_type]
        self.source = ""
        self.compiled_source = ""  # what the last glCompileShader compiled: what a link uses
        self.compiled = False
        self.log = ""
        self.delete_pending = False
        self.attached_to = set()  # program names


@dataclass
class UniformInfo:
    name: str  # the user's name of the base ("light.color", "weights")
    glsl: str  # the translated name moderngl lists
    gl_type: int
    size: int  # array length (1 for a non-array)
    location: int  # of element 0
    components: int
    integer: bool  # stored as ints (int, bool, sampler types)


class Program:
    def __init__(self, name):
        self.name = name
        self.shaders = []  # attached Shader objects
        self.bound_attributes = {}  # glBindAttribLocation: name -> index (applied at the next link)
        self.bound_frag_data = {}  # glBindFragDataLocation: name -> colour number (the same)
        self.linked = False
        self.validated = False
        self.log = ""
        self.delete_pending = False
        self.link_count = 0
        self._reset_link()

    def _reset_link(self):
        self.sources = {}  # stage -> user source, as linked
        self.uniforms = {}  # user base name -> UniformInfo
        self.locations = {}  # location -> (UniformInfo, element)
        self.values = {}  # glsl base name -> np array (size, components)
        self.attributes = {}  # user name -> (index, gl type)
        self.frag_data = {}  # fragment output name -> colour number (glGetFragDataLocation)
        self.blocks = []  # GL 3.1 uniform blocks: (user name, glsl name, data size), by index
        self.block_bindings = {}  # block index -> binding point (glUniformBlockBinding; 0 after a link)
        self.builtin_uniforms = []  # gl_ uniforms the shaders read (active in GL, location -1)
        self.values_version = 0
        self.variants = {}

    # -- uniforms -------------------------------------------------------------------------
    def uniform_location(self, name):
        m = re.fullmatch(r"(.*?)(?:\[(\d+)\])?", name)
        base, index = m.group(1), int(m.group(2) or 0)
        info = self.uniforms.get(base)
        if info is None:
            info = self.uniforms.get(name)  # "lights[1].color" is listed per element
            base, index = name, 0
        if info is None or index >= info.size:
            return -1
        return info.location + index

    def set_uniform(self, location, values):
        info, element = self.locations[location]
        array = self.values[info.glsl]
        count = len(values) // info.components
        count = min(count, info.size - element)
        array[element:element + count] = np.asarray(values[:count * info.components]).reshape(count, -1)
        self.values_version += 1

    def uniform_value(self, location):
        info, element = self.locations[location]
        return self.values[info.glsl][element]

    def release(self):
        self.variants.clear()  # their moderngl programs belong to the cache, shared by equal sources


def compile_shader(raw, shader):
    """glCompileShader: translate, then compile the translation with the driver for its log."""
    shader.compiled_source = shader.source
    try:
        translation = translate(shader.source, shader.stage)
    except TranslationError as exc:
        shader.compiled, shader.log = False, exc.log
        return
    ok, log = driver_compile(raw, shader.type, translation.source)
    shader.compiled, shader.log = ok, log


def driver_compile(raw, shader_type, source):
    name = raw.glCreateShader(shader_type)
    try:
        data = source.encode()
        text = ctypes.c_char_p(data)
        length = ctypes.c_int(len(data))
        raw.glShaderSource(name, 1, ctypes.byref(text), ctypes.byref(length))
        raw.glCompileShader(name)
        status, size = ctypes.c_int(0), ctypes.c_int(0)
        raw.glGetShaderiv(name, 0x8B81, ctypes.byref(status))  # GL_COMPILE_STATUS
        raw.glGetShaderiv(name, 0x8B84, ctypes.byref(size))  # GL_INFO_LOG_LENGTH
        buffer = ctypes.create_string_buffer(max(size.value, 1))
        raw.glGetShaderInfoLog(name, len(buffer), None, buffer)
        return bool(status.value), buffer.value.decode("utf-8", "replace")
    finally:
        raw.glDeleteShader(name)


def _link_error_log(exc):
    text = str(exc)
    for header in ("GLSL Linker failed", "GLSL Compiler failed"):
        text = text.replace(header, "")
    return text.strip() + "\n"


@dataclass(frozen=True)
class VariantKey:
    """What one moderngl program of a GL program is specialized for (shown by glenv info --shaders)."""

    program: int
    link: int
    stage_key: StageKey
    fixed: object = None  # the ShaderKey of the fixed-function stage, if one is
    fixed_stage: str = ""

    builtins: tuple = ()  # the gl_ names the user's stages use

    def describe(self):
        """One line for `glenv info --shaders`."""
        parts = [f"program {self.program}"]
        if self.fixed is not None:
            parts.append(f"fixed-function {self.fixed_stage} stage: {self.fixed.describe()}")
        bits = [f"{name}={value:#x}" if name == "alpha_func" else name
                for name, value in vars(self.stage_key).items() if value]
        if bits:
            parts.append(" ".join(bits))
        if self.builtins:
            parts.append("built-ins " + " ".join(self.builtins))
        return ", ".join(parts)


class Variant:
    def __init__(self, program, key, translations):
        self.program = program
        self.key = key
        self.translations = translations  # stage -> Translation
        self.builtins = frozenset().union(*(t.uniforms for t in translations.values()))
        names = {name for name in program}
        self.user_uniforms = {name: program[name] for name in names
                              if is_user_name(name) and isinstance(program[name], _uniform_type())}
        self.attributes = {name: program[name] for name in names
                           if isinstance(program[name], _attribute_type())}
        self.elements = None  # builtins.elements() of its uniforms, on first draw


def _uniform_type():
    import moderngl  # here, not at the top: glenv.gl imports without moderngl installed
    return moderngl.Uniform


def _attribute_type():
    import moderngl
    return moderngl.Attribute


_EXECUTABLE = ("sources", "uniforms", "locations", "values", "attributes", "builtin_uniforms", "values_version",
               "variants", "frag_data", "blocks", "block_bindings")


def link_program(mgl, cache, program):
    """glLinkProgram: Mesa's result (status, log) and, on success, uniforms and attributes.
    A failed link keeps the previous executable for drawing, as GL keeps it in use."""
    previous = {name: getattr(program, name) for name in _EXECUTABLE} if program.linked else None
    ok = _link(mgl, cache, program)
    if not ok and previous is not None:
        for name, value in previous.items():
            setattr(program, name, value)
    return ok


def _link(mgl, cache, program):
    program.release()
    program._reset_link()
    program.link_count += 1
    program.linked = program.validated = False
    by_stage = {}
    for shader in program.shaders:
        by_stage.setdefault(shader.stage, []).append(shader)
    for stage, shaders in by_stage.items():
        if len(shaders) > 1:
            program.log = (f"error: glenv links one {stage} shader object per program "
                           f"({len(shaders)} are attached)\n")
            return False
        if not shaders[0].compiled:
            program.log = f"error: linking with uncompiled/unspecialized shader\n"
            return False
    program.sources = {stage: shaders[0].compiled_source for stage, shaders in by_stage.items()}
    if not program.sources:
        program.linked = True  # the compatibility profile links an empty program: fixed function
        return True
    for stage, source in program.sources.items():
        if not translate(source, stage).has_main:
            program.log = f"error: {stage} shader lacks `main'\n"
            return False
    import moderngl
    try:
        variant = build_variant(mgl, cache, program, StageKey(), None)
    except moderngl.Error as exc:  # the driver's link log
        program.log = _link_error_log(exc)
        return False
    location = 0
    for glsl in sorted(variant.user_uniforms, key=lambda n: variant.user_uniforms[n].location):
        uniform = variant.user_uniforms[glsl]
        gl_type = uniform.gl_type
        integer = uniform.fmt[-1] == "i"
        info = UniformInfo(user_name(glsl), glsl, gl_type, uniform.array_length, location,
                           uniform.dimension, integer)
        program.uniforms[info.name] = info
        program.values[glsl] = np.zeros((info.size, info.components), np.int32 if integer else np.float64)
        for element in range(info.size):
            program.locations[location + element] = (info, element)
        location += info.size
    used = set()
    generic = [(user_name(n), a) for n, a in variant.attributes.items() if is_user_name(n)]
    explicit = explicit_locations(program.sources.get(VERTEX, ""))
    for name, attribute in generic:
        # layout(location = N) wins over glBindAttribLocation, as GL says
        index = explicit.get(name, program.bound_attributes.get(name))
        if index is not None:
            program.attributes[name] = (index, attribute.gl_type)
            used.add(index)
    # a shader without gl_Vertex (a 1.40+ one declaring its own inputs) has generic 0 free:
    # the driver's own assignment there is Mesa's (attribute 0 upwards)
    core = translate(program.sources[VERTEX], VERTEX).version >= 140 if VERTEX in program.sources else False
    for name, attribute in sorted(generic, key=lambda item: item[1].location):
        if core and name not in program.attributes and attribute.location not in used:
            program.attributes[name] = (attribute.location, attribute.gl_type)
            used.add(attribute.location)
    free = (i for i in range(0 if core else 1, MAX_VERTEX_ATTRIBS) if i not in used)
    for name, attribute in sorted(generic, key=lambda item: item[1].location):
        if name not in program.attributes:
            program.attributes[name] = (next(free), attribute.gl_type)
    block_type = type(None) if not hasattr(moderngl, "UniformBlock") else moderngl.UniformBlock
    blocks = sorted((variant.program[n] for n in variant.program if isinstance(variant.program[n], block_type)),
                    key=lambda block: block.index)
    program.blocks = [(user_name(block.name), block.name, block.size) for block in blocks]
    program.block_bindings = {index: 0 for index in range(len(blocks))}
    program.frag_data = _frag_data(program.sources.get(FRAGMENT, ""), program.bound_frag_data)
    program.builtin_uniforms = _active_builtins(variant)
    program.variants[(StageKey(), None)] = variant  # link-time variant, keyed as variant_for_draw keys
    program.linked = True
    return True


_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_LAYOUT_IN = re.compile(r"\blayout\s*\(([^)]*)\)\s*(?:(?:flat|smooth|noperspective|highp|mediump|lowp|invariant)\s+)*"
                        r"in\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(\w+)")


def explicit_locations(source, inputs=True):
    """name -> N of the `layout(location = N) in` declarations (`out` ones with inputs=False)."""
    pattern = _LAYOUT_IN if inputs else re.compile(_LAYOUT_IN.pattern.replace("in\\s+", "out\\s+", 1))
    found = {}
    for m in pattern.finditer(_COMMENTS.sub(" ", source)):
        location = re.search(r"\blocation\s*=\s*(\d+)", m.group(1))
        if location:
            found[m.group(2)] = int(location.group(1))
    return found


_OUT = re.compile(r"(?:^|[;}\n])\s*(?:layout\s*\([^)]*\)\s*)?out\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(\w+)\s*;")


def _frag_data(source, bound):
    """A 1.30+ fragment shader's outputs and their colour numbers: layout(location) first, then
    glBindFragDataLocation's, then the free numbers from 0 in declaration order (a single
    output is 0, as on Mesa; glenv draws colour 0 only, so this is what the queries report)."""
    text = _COMMENTS.sub(" ", source)
    names = [m.group(1) for m in _OUT.finditer(text)]
    found = dict(explicit_locations(text, inputs=False))
    for name in names:
        if name not in found and name in bound:
            found[name] = bound[name]
    free = (i for i in range(16) if i not in found.values())
    for name in names:
        if name not in found:
            found[name] = next(free)
    return found


def _active_builtins(variant):
    """(gl_ name, size, GL type) of the built-in uniforms the program reads, as Mesa lists them:
    the driver's own list for the translation (struct members per element read), except that
    ftransform() reads gl_ModelViewProjectionMatrix in Mesa where glenv reads the two factors."""
    reported = set().union(*(t.reported_uniforms for t in variant.translations.values()))
    out = []
    for name in variant.program:
        member = variant.program[name]
        if not (isinstance(member, _uniform_type()) and name.startswith("glenv_") and not name.startswith("glenv_id_")):
            continue
        gl = "gl_" + name[len("glenv_"):]
        base = gl.split("[")[0].split(".")[0]
        if base in ("gl_ModelViewMatrix", "gl_ProjectionMatrix") and base not in reported:
            continue  # read only by ftransform()
        out.append((gl + ("[0]" if member.array_length > 1 else ""), member.array_length, member.gl_type))
    if "gl_ModelViewProjectionMatrix" in reported and not any(n == "gl_ModelViewProjectionMatrix" for n, _, _ in out):
        out.append(("gl_ModelViewProjectionMatrix", 1, 0x8B5C))
    return out


def fixed_fragment_key(key, two_side):
    """ff.frag's key under a user vertex shader: texturing, fog and alpha test as the state says;
    lighting, texgen and texture matrices belong to the (replaced) vertex stage."""
    units = tuple(replace(u, texgen=(0, 0, 0, 0), fragment=False, texture_matrix=False, affine=False)
                  for u in key.units)
    return replace(key, lights=None, local_viewer=False, two_side=two_side, color_material=0,
                   color_material_sides=0, normal_mode=0, flat_lit=False, fragment_lighting=False,
                   units=units, point_snap=False, shininess_zero=False, clip_planes=0)


def fixed_vertex_key(key, state, translation):
    """ff.vert's key under a user fragment shader: lighting per vertex, and texture coordinates
    for every unit the shader reads (Mesa passes those whether or not the unit is enabled)."""
    count = max(translation.texcoords, default=-1) + 1
    count = min(count, MAX_TEXTURE_UNITS)
    units = []
    for i in range(max(count, len(key.units))):
        unit = key.units[i] if i < len(key.units) else None
        if unit is None or not unit.target:
            codes = tuple(TEXGEN_CODES[state.units[i].texgen[c].mode] if state.enables.get((cap, i)) else 0
                          for c, cap in enumerate(_TEXGEN_CAPS))
            # a stand-in target: ff.vert only needs to know that the unit's coordinates go out
            unit = replace(unit, target=E.GL_TEXTURE_2D, texgen=codes) if unit else \
                UnitKey(E.GL_TEXTURE_2D, E.GL_RGBA, E.GL_MODULATE, codes, False)
        units.append(replace(unit, fragment=False, affine=False,
                             texture_matrix=not state.texture_matrices[i].is_identity))
    fog = key.fog or (E.GL_EXP if "v_fog_coord" in translation.outputs else 0)
    return replace(key, fragment_lighting=False, units=tuple(units), fog=fog, alpha_func=0)


def build_variant(mgl, cache, program, stage_key, fixed):
    """The moderngl program for `program` under `stage_key`, with `fixed` (a ShaderKey) for a
    missing stage (None: the default key)."""
    translations = {stage: translate(source, stage, stage_key) for stage, source in program.sources.items()}
    head = cache.VERSION
    fixed_stage = ""
    if VERTEX not in translations:
        fixed_stage = "vertex"
        fixed = fixed or fixed_vertex_key(ShaderKey(), State(), translations[FRAGMENT])
        vertex, fragment = head + preamble(fixed) + cache._vertex, translations[FRAGMENT].source
    elif FRAGMENT not in translations:
        fixed_stage = "fragment"
        fixed = fixed or fixed_fragment_key(ShaderKey(), False)
        vertex, fragment = translations[VERTEX].source, head + preamble(fixed) + cache._fragment
    else:
        fixed = None
        vertex, fragment = translations[VERTEX].source, translations[FRAGMENT].source
    shared = (tuple(sorted(program.sources.items())), stage_key, fixed)
    moderngl_program = cache.glsl.get(shared)
    if moderngl_program is None:
        moderngl_program = mgl.program(vertex_shader=vertex, fragment_shader=fragment)
        # owner: the GL program whose uniform values it holds; written: built-ins' last bytes
        moderngl_program.extra = {"uniforms": {name for name in moderngl_program}, "key": fixed,
                                  "owner": None, "owner_version": -1, "written": {}}
        cache.glsl[shared] = moderngl_program
    key = VariantKey(program.name, program.link_count, stage_key, fixed, fixed_stage,
                     tuple(sorted(set().union(*(t.builtins for t in translations.values())))))
    variant = Variant(moderngl_program, key, translations)
    return variant


def variant_for_draw(mgl, cache, program, state, ff_key, points=False, stipple=False):
    """The variant drawing `program` under `state`; `ff_key` is key_of(state) for a missing stage."""
    flat = state.shade_model == E.GL_FLAT
    stages = program.sources
    if VERTEX in stages:
        two_side = bool(state.enables.get(E.GL_VERTEX_PROGRAM_TWO_SIDE))
    else:
        two_side = ff_key.two_side if ff_key.lights is not None else False
    alpha = state.alpha_func[0] if state.enables.get(E.GL_ALPHA_TEST) and FRAGMENT in stages else 0
    clip = sum(1 << i for i in range(8) if state.enables.get(E.GL_CLIP_PLANE0 + i)) if VERTEX in stages else 0
    # legacy (non-sprite, aliased) points are squares on pixel centres; sprites and smooth
    # points keep the core rasterizer's placement (fixed function's stage does the same)
    snap = points and VERTEX in stages and not (state.enables.get(E.GL_POINT_SPRITE)
                                                or state.enables.get(E.GL_POINT_SMOOTH))
    stage_key = StageKey(two_side=two_side, flat=flat and VERTEX in stages, alpha_func=alpha, clip_planes=clip,
                         point_snap=snap, polygon_stipple=stipple and FRAGMENT in stages,
                         program_point_size=snap and bool(state.enables.get(E.GL_VERTEX_PROGRAM_POINT_SIZE)))
    fixed = None
    if VERTEX not in stages:
        fixed = fixed_vertex_key(ff_key, state, translate(stages[FRAGMENT], FRAGMENT, stage_key))
    elif FRAGMENT not in stages:
        fixed = fixed_fragment_key(ff_key, two_side)
    lookup = (stage_key, fixed)
    variant = program.variants.get(lookup)
    if variant is None:
        variant = program.variants[lookup] = build_variant(mgl, cache, program, stage_key, fixed)
    return variant


def variant_keys(ctx):
    """The VariantKeys of every GLSL program drawn on `ctx` so far (for `glenv info --shaders`)."""
    registry = getattr(ctx, "glsl_objects", None)
    if registry is None:
        return []
    return [variant.key for obj in registry.objects.values() if isinstance(obj, Program)
            for variant in obj.variants.values()]
