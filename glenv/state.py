"""The fixed-function state of one context, as plain data, and glPushAttrib's groups.

The glenv.gl chapters validate and then mutate this; shadergen.key_of reads it; nothing here
talks to GL. Constants both layers need (client caps, glenv's texgen hint, GL_COMBINE's
defaults) live here too, so that neither imports the other.
Colours and vectors are tuples of floats (immutable, so snapshots can share them).
"""
import copy
from dataclasses import dataclass, field

from . import enums as E
from .matrix import MatrixStack

MAX_LIGHTS = 8
MAX_TEXTURE_UNITS = 8  # Mesa's GL_MAX_TEXTURE_UNITS (fixed function)
MAX_MODELVIEW_DEPTH = 32
MAX_PROJECTION_DEPTH = 32
MAX_TEXTURE_DEPTH = 10
MAX_ATTRIB_DEPTH = 16
MAX_CLIENT_ATTRIB_DEPTH = 16
MAX_LIST_NESTING = 64
MAX_CLIP_PLANES = 8
# The current fog coordinate (glFogCoord, GL 1.4) rides as one more texture-coordinate slot after
# the units' own: it is per vertex, current, interpolated and compiled into lists exactly as they
# are, so batches, display lists and glPushAttrib(GL_CURRENT_BIT) carry it without a channel of its own.
FOG_COORD_SLOT = MAX_TEXTURE_UNITS
TEXCOORD_SLOTS = MAX_TEXTURE_UNITS + 1

# Capabilities stored per texture unit: enables dict keys are (cap, unit) for these.
UNIT_CAPS = frozenset({
    E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP,
    E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q,
})
GLOBAL_CAPS = frozenset({
    E.GL_LIGHTING, E.GL_COLOR_MATERIAL, E.GL_NORMALIZE, E.GL_RESCALE_NORMAL,
    E.GL_DEPTH_TEST, E.GL_CULL_FACE, E.GL_BLEND, E.GL_ALPHA_TEST, E.GL_SCISSOR_TEST,
    E.GL_STENCIL_TEST, E.GL_FOG, E.GL_DITHER, E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE,
    E.GL_POLYGON_OFFSET_POINT, E.GL_LINE_SMOOTH, E.GL_POINT_SMOOTH, E.GL_POLYGON_SMOOTH,
    E.GL_LINE_STIPPLE, E.GL_POLYGON_STIPPLE, E.GL_COLOR_LOGIC_OP, E.GL_MULTISAMPLE,
    E.GL_TEXTURE_CUBE_MAP_SEAMLESS, E.GL_AUTO_NORMAL, E.GL_CLIP_PLANE0, E.GL_CLIP_PLANE1,
    E.GL_CLIP_PLANE2, E.GL_CLIP_PLANE3, E.GL_CLIP_PLANE4, E.GL_CLIP_PLANE5, E.GL_CLIP_PLANE0 + 6,
    E.GL_CLIP_PLANE0 + 7,
    E.GL_SAMPLE_ALPHA_TO_COVERAGE, E.GL_SAMPLE_COVERAGE, E.GL_POINT_SPRITE,
    E.GL_VERTEX_PROGRAM_TWO_SIDE, E.GL_VERTEX_PROGRAM_POINT_SIZE,
}) | {E.GL_LIGHT0 + i for i in range(MAX_LIGHTS)}
# The evaluator maps (glMap1/glMap2 targets): components per point and the default point,
# order 1 on [0, 1] (Mesa's init_1d_map/init_2d_map).
MAX_EVAL_ORDER = 30
MAP_COMPONENTS = {
    E.GL_MAP1_VERTEX_3: 3, E.GL_MAP1_VERTEX_4: 4, E.GL_MAP1_INDEX: 1, E.GL_MAP1_COLOR_4: 4,
    E.GL_MAP1_NORMAL: 3, E.GL_MAP1_TEXTURE_COORD_1: 1, E.GL_MAP1_TEXTURE_COORD_2: 2,
    E.GL_MAP1_TEXTURE_COORD_3: 3, E.GL_MAP1_TEXTURE_COORD_4: 4,
    E.GL_MAP2_VERTEX_3: 3, E.GL_MAP2_VERTEX_4: 4, E.GL_MAP2_INDEX: 1, E.GL_MAP2_COLOR_4: 4,
    E.GL_MAP2_NORMAL: 3, E.GL_MAP2_TEXTURE_COORD_1: 1, E.GL_MAP2_TEXTURE_COORD_2: 2,
    E.GL_MAP2_TEXTURE_COORD_3: 3, E.GL_MAP2_TEXTURE_COORD_4: 4,
}
MAP1_TARGETS = frozenset(t for t in MAP_COMPONENTS if t < E.GL_MAP2_COLOR_4)
MAP2_TARGETS = frozenset(MAP_COMPONENTS) - MAP1_TARGETS
_MAP_DEFAULTS = {E.GL_MAP1_VERTEX_3: (0.0, 0.0, 0.0), E.GL_MAP1_VERTEX_4: (0.0, 0.0, 0.0, 1.0),
                 E.GL_MAP1_INDEX: (1.0,), E.GL_MAP1_COLOR_4: (1.0, 1.0, 1.0, 1.0),
                 E.GL_MAP1_NORMAL: (0.0, 0.0, 1.0), E.GL_MAP1_TEXTURE_COORD_1: (0.0,),
                 E.GL_MAP1_TEXTURE_COORD_2: (0.0, 0.0), E.GL_MAP1_TEXTURE_COORD_3: (0.0, 0.0, 0.0),
                 E.GL_MAP1_TEXTURE_COORD_4: (0.0, 0.0, 0.0, 1.0)}
GLOBAL_CAPS = GLOBAL_CAPS | MAP1_TARGETS | MAP2_TARGETS
EVAL_CAPS = tuple(sorted(MAP1_TARGETS | MAP2_TARGETS)) + (E.GL_AUTO_NORMAL,)


@dataclass
class EvalMap:
    """One glMap1/glMap2 map: points shaped (uorder, [vorder,] components), float32 as Mesa
    stores them; domain (u1, u2[, v1, v2])."""
    points: tuple
    domain: tuple


def default_maps():
    maps = {}
    for target, point in _MAP_DEFAULTS.items():
        maps[target] = EvalMap(points=(point,), domain=(0.0, 1.0))
        maps[target + (E.GL_MAP2_COLOR_4 - E.GL_MAP1_COLOR_4)] = EvalMap(points=((point,),),
                                                                        domain=(0.0, 1.0, 0.0, 1.0))
    return maps


DEFAULT_ON = frozenset({E.GL_DITHER, E.GL_MULTISAMPLE})
# client-array capabilities -> the array they enable (glEnableClientState)
CLIENT_CAPS = {E.GL_VERTEX_ARRAY: "vertex", E.GL_NORMAL_ARRAY: "normal", E.GL_COLOR_ARRAY: "color",
               E.GL_TEXTURE_COORD_ARRAY: "texcoord", E.GL_INDEX_ARRAY: "index", E.GL_EDGE_FLAG_ARRAY: "edge",
               E.GL_FOG_COORD_ARRAY: "fogcoord"}

GLENV_TEXGEN_HINT = 0x1F0F0  # glenv's own hint target (outside GL's enum ranges)

# GL_COMBINE (ARB_texture_env_combine, GL 1.3) settings of a unit, with GL's defaults
COMBINE_DEFAULTS = {
    "rgb": E.GL_MODULATE, "alpha": E.GL_MODULATE,
    "src0_rgb": E.GL_TEXTURE, "src1_rgb": E.GL_PREVIOUS, "src2_rgb": E.GL_CONSTANT,
    "src0_alpha": E.GL_TEXTURE, "src1_alpha": E.GL_PREVIOUS, "src2_alpha": E.GL_CONSTANT,
    "op0_rgb": E.GL_SRC_COLOR, "op1_rgb": E.GL_SRC_COLOR, "op2_rgb": E.GL_SRC_ALPHA,
    "op0_alpha": E.GL_SRC_ALPHA, "op1_alpha": E.GL_SRC_ALPHA, "op2_alpha": E.GL_SRC_ALPHA,
    "rgb_scale": 1.0, "alpha_scale": 1.0,
}
COMBINE_ORDER = tuple(COMBINE_DEFAULTS)


def combine_state(unit):
    """The unit's GL_COMBINE settings (the defaults until glTexEnv sets one)."""
    return getattr(unit, "combine", None) or dict(COMBINE_DEFAULTS)


@dataclass
class Light:
    ambient: tuple = (0.0, 0.0, 0.0, 1.0)
    diffuse: tuple = (0.0, 0.0, 0.0, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    position: tuple = (0.0, 0.0, 1.0, 0.0)  # eye space, transformed at glLight time
    spot_direction: tuple = (0.0, 0.0, -1.0)  # eye space
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    attenuation: tuple = (1.0, 0.0, 0.0)  # constant, linear, quadratic


@dataclass
class Material:
    ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    diffuse: tuple = (0.8, 0.8, 0.8, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    emission: tuple = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0


@dataclass
class TexGen:
    mode: int = E.GL_EYE_LINEAR
    object_plane: tuple = (0.0, 0.0, 0.0, 0.0)
    eye_plane: tuple = (0.0, 0.0, 0.0, 0.0)


def _default_texgen():
    s, t, r, q = TexGen(), TexGen(), TexGen(), TexGen()
    s.object_plane = s.eye_plane = (1.0, 0.0, 0.0, 0.0)
    t.object_plane = t.eye_plane = (0.0, 1.0, 0.0, 0.0)
    return [s, t, r, q]


@dataclass
class TextureUnit:
    # target -> texture name; 0 is the target's default texture
    bindings: dict = field(default_factory=lambda: {
        E.GL_TEXTURE_1D: 0, E.GL_TEXTURE_2D: 0, E.GL_TEXTURE_3D: 0, E.GL_TEXTURE_CUBE_MAP: 0})
    env_mode: int = E.GL_MODULATE
    env_color: tuple = (0.0, 0.0, 0.0, 0.0)
    texgen: list = field(default_factory=_default_texgen)
    coord_replace: bool = False  # glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE): sprites take gl_PointCoord


@dataclass(frozen=True)
class RasterPos:
    """The current raster position (GL 1.x §2.13): window coordinates, clip w, validity and the
    attributes glRasterPos latched from the vertex stage (lit colour, transformed texcoords)."""
    window: tuple = (0.0, 0.0, 0.0)
    clip_w: float = 1.0
    valid: bool = True
    color: tuple = (1.0, 1.0, 1.0, 1.0)
    texcoords: tuple = ((0.0, 0.0, 0.0, 1.0),) * MAX_TEXTURE_UNITS
    distance: float = 0.0  # the fog coordinate of the raster position


# glPixelTransfer's scale and bias parameters and their initial values
PIXEL_TRANSFER_DEFAULTS = {
    E.GL_RED_SCALE: 1.0, E.GL_GREEN_SCALE: 1.0, E.GL_BLUE_SCALE: 1.0, E.GL_ALPHA_SCALE: 1.0,
    E.GL_DEPTH_SCALE: 1.0, E.GL_RED_BIAS: 0.0, E.GL_GREEN_BIAS: 0.0, E.GL_BLUE_BIAS: 0.0,
    E.GL_ALPHA_BIAS: 0.0, E.GL_DEPTH_BIAS: 0.0, E.GL_INDEX_SHIFT: 0, E.GL_INDEX_OFFSET: 0,
    E.GL_MAP_COLOR: False, E.GL_MAP_STENCIL: False,
}
PIXEL_MAPS = tuple(range(E.GL_PIXEL_MAP_I_TO_I, E.GL_PIXEL_MAP_I_TO_I + 10))  # I_TO_I … A_TO_A


@dataclass
class State:
    enables: dict = field(default_factory=dict)
    # current vertex attributes
    color: tuple = (1.0, 1.0, 1.0, 1.0)
    normal: tuple = (0.0, 0.0, 1.0)
    texcoords: list = field(default_factory=lambda: [(0.0, 0.0, 0.0, 1.0)] * TEXCOORD_SLOTS)  # + fog coordinate
    # lighting
    lights: list = field(default_factory=lambda: [
        Light(diffuse=(1.0, 1.0, 1.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))]  # GL_LIGHT0 is white
        + [Light() for _ in range(MAX_LIGHTS - 1)])
    front_material: Material = field(default_factory=Material)
    back_material: Material = field(default_factory=Material)
    light_model_ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    light_model_local_viewer: bool = False
    light_model_two_side: bool = False
    color_material_face: int = E.GL_FRONT_AND_BACK
    color_material_mode: int = E.GL_AMBIENT_AND_DIFFUSE
    shade_model: int = E.GL_SMOOTH
    # transform
    matrix_mode: int = E.GL_MODELVIEW
    modelview: MatrixStack = field(default_factory=lambda: MatrixStack(MAX_MODELVIEW_DEPTH))
    projection: MatrixStack = field(default_factory=lambda: MatrixStack(MAX_PROJECTION_DEPTH))
    texture_matrices: list = field(
        default_factory=lambda: [MatrixStack(MAX_TEXTURE_DEPTH) for _ in range(MAX_TEXTURE_UNITS)])
    viewport: tuple = (0, 0, 0, 0)
    depth_range: tuple = (0.0, 1.0)
    # texturing
    units: list = field(default_factory=lambda: [TextureUnit() for _ in range(MAX_TEXTURE_UNITS)])
    active_texture: int = 0
    client_active_texture: int = 0
    # framebuffer operations
    clear_color: tuple = (0.0, 0.0, 0.0, 0.0)
    clear_depth: float = 1.0
    clear_stencil: int = 0
    accum_clear: tuple = (0.0, 0.0, 0.0, 0.0)  # glClearAccum, clamped to [-1, 1]
    depth_func: int = E.GL_LESS
    depth_mask: bool = True
    blend_func: tuple = (E.GL_ONE, E.GL_ZERO)
    color_mask: tuple = (True, True, True, True)
    alpha_func: tuple = (E.GL_ALWAYS, 0.0)
    scissor_box: tuple = (0, 0, 0, 0)
    stencil_func: tuple = (E.GL_ALWAYS, 0, 0xFFFFFFFF)
    stencil_op: tuple = (E.GL_KEEP, E.GL_KEEP, E.GL_KEEP)
    stencil_writemask: int = 0xFFFFFFFF
    # rasterization
    cull_face_mode: int = E.GL_BACK
    front_face: int = E.GL_CCW
    polygon_mode: tuple = (E.GL_FILL, E.GL_FILL)  # front, back
    polygon_offset: tuple = (0.0, 0.0)
    line_width: float = 1.0
    point_size: float = 1.0
    # glPointParameter: size clamp, distance attenuation (constant, linear, quadratic), fade
    point_size_min: float = 0.0
    point_size_max: float = 255.0  # llvmpipe's GL_POINT_SIZE_RANGE maximum
    point_fade_threshold: float = 1.0
    point_attenuation: tuple = (1.0, 0.0, 0.0)
    point_sprite_origin: int = E.GL_UPPER_LEFT
    fog_mode: int = E.GL_EXP
    fog_density: float = 1.0
    fog_start: float = 0.0
    fog_end: float = 1.0
    fog_color: tuple = (0.0, 0.0, 0.0, 0.0)
    fog_coord_source: int = E.GL_FRAGMENT_DEPTH  # or GL_FOG_COORD: the vertex's glFogCoord
    hints: dict = field(default_factory=dict)
    # evaluators: the maps (not in GL_EVAL_BIT) and glMapGrid's (n, u1, u2[, n, v1, v2])
    maps: dict = field(default_factory=default_maps)
    map_grid1: tuple = (1, 0.0, 1.0)
    map_grid2: tuple = (1, 0.0, 1.0, 1, 0.0, 1.0)
    # stipple: (repeat factor, 16-bit pattern); 32 rows of 32 bits, bottom row first, bit 31 = x 0
    line_stipple: tuple = (1, 0xFFFF)
    polygon_stipple: tuple = (0xFFFFFFFF,) * 32
    # user clip planes in eye space (glClipPlane transforms them by the modelview's inverse)
    clip_planes: tuple = ((0.0, 0.0, 0.0, 0.0),) * MAX_CLIP_PLANES
    # pixel rectangles
    raster: RasterPos = field(default_factory=RasterPos)
    pixel_zoom: tuple = (1.0, 1.0)
    pixel_transfer: dict = field(default_factory=lambda: dict(PIXEL_TRANSFER_DEFAULTS))
    pixel_maps: dict = field(default_factory=lambda: {name: (0.0,) for name in PIXEL_MAPS})
    # GLSL (glenv.gl.shader): the program in use (0: fixed function), generic attributes' current values
    program: int = 0
    vertex_attribs: dict = field(default_factory=dict)
    # glPushAttrib's stack of (mask, saved fields)
    attrib_stack: list = field(default_factory=list)

    def enabled(self, cap, unit=None):
        return self.enables.get(cap if unit is None else (cap, unit), cap in DEFAULT_ON)


_LIGHTING_CAPS = (E.GL_LIGHTING, E.GL_COLOR_MATERIAL) + tuple(E.GL_LIGHT0 + i for i in range(MAX_LIGHTS))

# mask bit -> (State fields, global enable caps, whether per-unit enables belong to it)
ATTRIB_GROUPS = {
    E.GL_CURRENT_BIT: (("color", "normal", "texcoords", "raster"), (), False),
    E.GL_ENABLE_BIT: ((), tuple(GLOBAL_CAPS), True),
    E.GL_LIGHTING_BIT: (("lights", "front_material", "back_material", "light_model_ambient",
                         "light_model_local_viewer", "light_model_two_side", "color_material_face",
                         "color_material_mode", "shade_model"), _LIGHTING_CAPS, False),
    E.GL_DEPTH_BUFFER_BIT: (("depth_func", "depth_mask", "clear_depth"), (E.GL_DEPTH_TEST,), False),
    E.GL_COLOR_BUFFER_BIT: (("alpha_func", "blend_func", "color_mask", "clear_color"),
                            (E.GL_ALPHA_TEST, E.GL_BLEND, E.GL_DITHER, E.GL_COLOR_LOGIC_OP), False),
    E.GL_TRANSFORM_BIT: (("matrix_mode", "clip_planes"), (E.GL_NORMALIZE, E.GL_RESCALE_NORMAL) +
                         tuple(E.GL_CLIP_PLANE0 + i for i in range(8)), False),
    E.GL_VIEWPORT_BIT: (("viewport", "depth_range"), (), False),
    E.GL_POLYGON_BIT: (("cull_face_mode", "front_face", "polygon_mode", "polygon_offset"),
                       (E.GL_CULL_FACE, E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE,
                        E.GL_POLYGON_OFFSET_POINT, E.GL_POLYGON_SMOOTH, E.GL_POLYGON_STIPPLE), False),
    E.GL_TEXTURE_BIT: (("units", "active_texture"), (), True),
    E.GL_FOG_BIT: (("fog_mode", "fog_density", "fog_start", "fog_end", "fog_color", "fog_coord_source"),
                   (E.GL_FOG,), False),
    E.GL_STENCIL_BUFFER_BIT: (("stencil_func", "stencil_op", "stencil_writemask", "clear_stencil"),
                              (E.GL_STENCIL_TEST,), False),
    E.GL_SCISSOR_BIT: (("scissor_box",), (E.GL_SCISSOR_TEST,), False),
    E.GL_LINE_BIT: (("line_width", "line_stipple"), (E.GL_LINE_SMOOTH, E.GL_LINE_STIPPLE), False),
    E.GL_POLYGON_STIPPLE_BIT: (("polygon_stipple",), (), False),
    E.GL_POINT_BIT: (("point_size", "point_size_min", "point_size_max", "point_fade_threshold",
                      "point_attenuation", "point_sprite_origin"), (E.GL_POINT_SMOOTH, E.GL_POINT_SPRITE), False),
    E.GL_HINT_BIT: (("hints",), (), False),
    E.GL_EVAL_BIT: (("map_grid1", "map_grid2"), EVAL_CAPS, False),
    E.GL_PIXEL_MODE_BIT: (("pixel_zoom", "pixel_transfer"), (), False),
    E.GL_ACCUM_BUFFER_BIT: (("accum_clear",), (), False),
}


def push_attrib(state, mask, extra=None):
    """Save the groups in `mask`; `extra` is kept alongside (state held outside State, such as
    bound textures' parameters) and handed back by pop_attrib."""
    saved_fields, saved_caps = {}, {}
    for bit, (names, caps, unit_caps) in ATTRIB_GROUPS.items():
        if not mask & bit:
            continue
        for name in names:
            saved_fields[name] = copy.deepcopy(getattr(state, name))
        for cap in caps:
            saved_caps[cap] = state.enables.get(cap)
        if unit_caps:
            saved_caps.update({k: v for k, v in state.enables.items() if isinstance(k, tuple)})
            saved_caps["units"] = True  # the unit keys absent now must be absent after pop
    state.attrib_stack.append((saved_fields, saved_caps, extra))


def pop_attrib(state):
    saved_fields, saved_caps, extra = state.attrib_stack.pop()
    for name, value in saved_fields.items():
        setattr(state, name, value)
    if saved_caps.pop("units", False):
        for key in [k for k in state.enables if isinstance(k, tuple)]:
            del state.enables[key]
    for cap, value in saved_caps.items():
        if value is None:
            state.enables.pop(cap, None)
        else:
            state.enables[cap] = value
    return extra
