"""glGet*, glIsEnabled, glGetError, glGetString (Mesa's get.c, getstring.c)."""

from .. import enums as E
from .. import matrix as M
from .._lazy import lazy_numpy
from ..context import current
from ..state import (EDGE_FLAG_SLOT, FOG_COORD_SLOT, PIXEL_MAPS, PIXEL_TRANSFER_DEFAULTS, CLIENT_CAPS as _CLIENT_CAPS, GLOBAL_CAPS, MAX_ATTRIB_DEPTH, MAX_CLIENT_ATTRIB_DEPTH, MAX_LIGHTS,
                     MAX_LIST_NESTING, MAX_TEXTURE_UNITS, UNIT_CAPS)
from ._entry import _entry, _entry_zero, _enum, _fail, _output, _outside_begin
from .arrays import _TYPES
from .accum import QUERIES as _ACCUM_QUERIES
from .blend import QUERIES as _BLEND_QUERIES
from .buffers import binding_query
from .colorsum import QUERIES as _COLOR_SUM_QUERIES
from .drawbuffer import QUERIES as _DRAW_BUFFER_QUERIES
from .enable import _cap_key
from .extensions import VERSION, extension_string
from .feedback import QUERIES as _FEEDBACK_QUERIES
from .raster import _HINT_TARGETS
from .select import QUERIES as _SELECT_QUERIES
from .texture import MAX_TEXTURE_SIZE, texture_query

np = lazy_numpy(__name__)


@_entry_zero
def glIsEnabled(cap):
    ctx = current()
    _outside_begin(ctx, "glIsEnabled")
    if int(cap) in _CLIENT_CAPS:
        return E.GL_TRUE if int(cap) in ctx.client_enabled() else E.GL_FALSE
    key = _cap_key(ctx, cap, "glIsEnabled")
    return E.GL_TRUE if ctx.state.enabled(*(key if isinstance(key, tuple) else (key,))) else E.GL_FALSE


def glGetError():
    ctx = current()
    if ctx.immediate is not None and (ctx.compiler is None or ctx.compiler.executes):
        # Mesa's ASSERT_OUTSIDE_BEGIN_END_WITH_RETVAL: the call itself is the error, kept for later
        # (a glBegin compiled under GL_COMPILE only is not an executing one)
        if ctx.gl_error == E.GL_NO_ERROR:
            ctx.gl_error = E.GL_INVALID_OPERATION
        return E.GL_NO_ERROR
    code, ctx.gl_error = ctx.gl_error, E.GL_NO_ERROR
    return code


_STRINGS = {E.GL_VENDOR: b"glenv", E.GL_RENDERER: None, E.GL_VERSION: b"%d.%d glenv" % VERSION,
            E.GL_EXTENSIONS: extension_string(),  # exactly what OpenGL.GL.ARB/EXT/SGIS emulate
            E.GL_SHADING_LANGUAGE_VERSION: b"1.30"}  # glenv.glsl translates 1.10, 1.20 and 1.30


@_entry
def glGetString(name):
    ctx = current()
    _outside_begin(ctx, "glGetString")
    name = _enum(name, _STRINGS, "glGetString")
    if name == E.GL_RENDERER:
        return f"glenv on {ctx.mgl.info['GL_RENDERER']}".encode()
    return _STRINGS[name]


_QUERIES = {  # glGet pname -> f(ctx, state): its value as a tuple (or a 4x4 matrix)
    E.GL_ARRAY_ELEMENT_LOCK_FIRST_EXT: lambda ctx, state: (ctx.array_lock[0],),
    E.GL_ARRAY_ELEMENT_LOCK_COUNT_EXT: lambda ctx, state: (ctx.array_lock[1],),
    E.GL_MODELVIEW_MATRIX: lambda ctx, state: M.to_gl(state.modelview.top),
    E.GL_PROJECTION_MATRIX: lambda ctx, state: M.to_gl(state.projection.top),
    E.GL_TEXTURE_MATRIX: lambda ctx, state: M.to_gl(state.texture_matrices[state.active_texture].top),
    # ARB_transpose_matrix: the same matrices row-major
    E.GL_TRANSPOSE_MODELVIEW_MATRIX: lambda ctx, state: np.ascontiguousarray(state.modelview.top),
    E.GL_TRANSPOSE_PROJECTION_MATRIX: lambda ctx, state: np.ascontiguousarray(state.projection.top),
    E.GL_TRANSPOSE_TEXTURE_MATRIX:
        lambda ctx, state: np.ascontiguousarray(state.texture_matrices[state.active_texture].top),
    E.GL_MODELVIEW_STACK_DEPTH: lambda ctx, state: (state.modelview.depth,),
    E.GL_PROJECTION_STACK_DEPTH: lambda ctx, state: (state.projection.depth,),
    E.GL_TEXTURE_STACK_DEPTH: lambda ctx, state: (state.texture_matrices[state.active_texture].depth,),
    E.GL_ATTRIB_STACK_DEPTH: lambda ctx, state: (len(state.attrib_stack),),
    E.GL_MATRIX_MODE: lambda ctx, state: (state.matrix_mode,),
    E.GL_VIEWPORT: lambda ctx, state: state.viewport,
    E.GL_DEPTH_RANGE: lambda ctx, state: state.depth_range,
    E.GL_CURRENT_COLOR: lambda ctx, state: state.color,
    E.GL_CURRENT_NORMAL: lambda ctx, state: state.normal,
    E.GL_CURRENT_TEXTURE_COORDS: lambda ctx, state: state.texcoords[state.active_texture],
    E.GL_CURRENT_FOG_COORD: lambda ctx, state: state.texcoords[FOG_COORD_SLOT][:1],
    E.GL_EDGE_FLAG: lambda ctx, state: (state.texcoords[EDGE_FLAG_SLOT][0] != 0.0,),
    E.GL_EDGE_FLAG_ARRAY_STRIDE: lambda ctx, state: (getattr(ctx.client_arrays.get(("texcoord", EDGE_FLAG_SLOT)), "stride", 0),),
    E.GL_FOG_COORD_SRC: lambda ctx, state: (state.fog_coord_source,),
    E.GL_COLOR_CLEAR_VALUE: lambda ctx, state: state.clear_color,
    E.GL_DEPTH_CLEAR_VALUE: lambda ctx, state: (state.clear_depth,),
    E.GL_STENCIL_CLEAR_VALUE: lambda ctx, state: (state.clear_stencil,),
    E.GL_DEPTH_FUNC: lambda ctx, state: (state.depth_func,),
    E.GL_DEPTH_WRITEMASK: lambda ctx, state: (state.depth_mask,),
    E.GL_COLOR_WRITEMASK: lambda ctx, state: state.color_mask,
    E.GL_BLEND_SRC: lambda ctx, state: (state.blend_func[0],),
    E.GL_BLEND_DST: lambda ctx, state: (state.blend_func[1],),
    E.GL_ALPHA_TEST_FUNC: lambda ctx, state: (state.alpha_func[0],),
    E.GL_ALPHA_TEST_REF: lambda ctx, state: (state.alpha_func[1],),
    E.GL_CULL_FACE_MODE: lambda ctx, state: (state.cull_face_mode,),
    E.GL_FRONT_FACE: lambda ctx, state: (state.front_face,),
    E.GL_SCISSOR_BOX: lambda ctx, state: state.scissor_box,
    E.GL_STENCIL_FUNC: lambda ctx, state: (state.stencil_func[0],),
    E.GL_STENCIL_REF: lambda ctx, state: (state.stencil_func[1],),
    E.GL_STENCIL_VALUE_MASK: lambda ctx, state: (state.stencil_func[2],),
    E.GL_STENCIL_FAIL: lambda ctx, state: (state.stencil_op[0],),
    E.GL_STENCIL_PASS_DEPTH_FAIL: lambda ctx, state: (state.stencil_op[1],),
    E.GL_STENCIL_PASS_DEPTH_PASS: lambda ctx, state: (state.stencil_op[2],),
    E.GL_STENCIL_WRITEMASK: lambda ctx, state: (state.stencil_writemask,),
    E.GL_SHADE_MODEL: lambda ctx, state: (state.shade_model,),
    E.GL_POLYGON_MODE: lambda ctx, state: state.polygon_mode,
    E.GL_LINE_WIDTH: lambda ctx, state: (state.line_width,),
    E.GL_POINT_SIZE: lambda ctx, state: (state.point_size,),
    E.GL_FOG_MODE: lambda ctx, state: (state.fog_mode,),
    E.GL_FOG_DENSITY: lambda ctx, state: (state.fog_density,),
    E.GL_FOG_START: lambda ctx, state: (state.fog_start,),
    E.GL_FOG_END: lambda ctx, state: (state.fog_end,),
    E.GL_FOG_COLOR: lambda ctx, state: state.fog_color,
    E.GL_LIGHT_MODEL_AMBIENT: lambda ctx, state: state.light_model_ambient,
    E.GL_LIGHT_MODEL_LOCAL_VIEWER: lambda ctx, state: (state.light_model_local_viewer,),
    E.GL_LIGHT_MODEL_TWO_SIDE: lambda ctx, state: (state.light_model_two_side,),
    E.GL_COLOR_MATERIAL_FACE: lambda ctx, state: (state.color_material_face,),
    E.GL_COLOR_MATERIAL_PARAMETER: lambda ctx, state: (state.color_material_mode,),
    E.GL_ACTIVE_TEXTURE: lambda ctx, state: (E.GL_TEXTURE0 + state.active_texture,),
    E.GL_CLIENT_ACTIVE_TEXTURE: lambda ctx, state: (E.GL_TEXTURE0 + state.client_active_texture,),
    E.GL_TEXTURE_BINDING_1D: lambda ctx, state: (state.units[state.active_texture].bindings[E.GL_TEXTURE_1D],),
    E.GL_TEXTURE_BINDING_2D: lambda ctx, state: (state.units[state.active_texture].bindings[E.GL_TEXTURE_2D],),
    E.GL_TEXTURE_BINDING_3D: lambda ctx, state: (state.units[state.active_texture].bindings[E.GL_TEXTURE_3D],),
    E.GL_TEXTURE_BINDING_CUBE_MAP: lambda ctx, state: (state.units[state.active_texture].bindings[E.GL_TEXTURE_CUBE_MAP],),
    E.GL_LIST_BASE: lambda ctx, state: (ctx.list_base,),
    E.GL_LIST_INDEX: lambda ctx, state: (ctx.compiler.name if ctx.compiler else 0,),
    E.GL_LIST_MODE: lambda ctx, state: (ctx.compiler.mode if ctx.compiler else 0,),
    E.GL_MAX_LIGHTS: lambda ctx, state: (MAX_LIGHTS,),
    E.GL_MAX_TEXTURE_UNITS: lambda ctx, state: (MAX_TEXTURE_UNITS,),
    E.GL_MAX_TEXTURE_SIZE: lambda ctx, state: (MAX_TEXTURE_SIZE,),
    E.GL_MAX_CUBE_MAP_TEXTURE_SIZE: lambda ctx, state: (MAX_TEXTURE_SIZE,),
    E.GL_MAX_MODELVIEW_STACK_DEPTH: lambda ctx, state: (state.modelview.max_depth,),
    E.GL_MAX_PROJECTION_STACK_DEPTH: lambda ctx, state: (state.projection.max_depth,),
    E.GL_MAX_TEXTURE_STACK_DEPTH: lambda ctx, state: (state.texture_matrices[0].max_depth,),
    E.GL_MAX_ATTRIB_STACK_DEPTH: lambda ctx, state: (MAX_ATTRIB_DEPTH,),
    E.GL_MAX_LIST_NESTING: lambda ctx, state: (MAX_LIST_NESTING,),
    E.GL_MAX_VIEWPORT_DIMS: lambda ctx, state: (16384, 16384),
    # the rest as Mesa's llvmpipe reports them (glGet round-trips compare against it)
    E.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: lambda ctx, state: (MAX_CLIENT_ATTRIB_DEPTH,),
    E.GL_CLIENT_ATTRIB_STACK_DEPTH: lambda ctx, state: (len(ctx.client_attrib_stack),),
    E.GL_MAX_3D_TEXTURE_SIZE: lambda ctx, state: (2048,),
    E.GL_MAX_CLIP_PLANES: lambda ctx, state: (8,),
    E.GL_MAX_ELEMENTS_VERTICES: lambda ctx, state: (3000,),
    E.GL_MAX_ELEMENTS_INDICES: lambda ctx, state: (3000,),
    E.GL_MAX_EVAL_ORDER: lambda ctx, state: (30,),
    E.GL_MAP1_GRID_DOMAIN: lambda ctx, state: state.map_grid1[1:],
    E.GL_MAP1_GRID_SEGMENTS: lambda ctx, state: state.map_grid1[:1],
    E.GL_MAP2_GRID_DOMAIN: lambda ctx, state: state.map_grid2[1:3] + state.map_grid2[4:],
    E.GL_MAP2_GRID_SEGMENTS: lambda ctx, state: (state.map_grid2[0], state.map_grid2[3]),
    E.GL_MAX_PIXEL_MAP_TABLE: lambda ctx, state: (256,),
    E.GL_LINE_STIPPLE_REPEAT: lambda ctx, state: state.line_stipple[:1],
    E.GL_POINT_SIZE_MIN: lambda ctx, state: (state.point_size_min,),
    E.GL_POINT_SIZE_MAX: lambda ctx, state: (state.point_size_max,),
    E.GL_POINT_FADE_THRESHOLD_SIZE: lambda ctx, state: (state.point_fade_threshold,),
    E.GL_POINT_DISTANCE_ATTENUATION: lambda ctx, state: state.point_attenuation,
    E.GL_POINT_SPRITE_COORD_ORIGIN: lambda ctx, state: (state.point_sprite_origin,),
    E.GL_LINE_STIPPLE_PATTERN: lambda ctx, state: state.line_stipple[1:],
    E.GL_SUBPIXEL_BITS: lambda ctx, state: (8,),
    E.GL_POINT_SIZE_RANGE: lambda ctx, state: (1.0, 255.0),
    E.GL_LINE_WIDTH_RANGE: lambda ctx, state: (1.0, 255.0),
    E.GL_LINE_WIDTH_GRANULARITY: lambda ctx, state: (0.1,),
    E.GL_POINT_SIZE_GRANULARITY: lambda ctx, state: (0.1,),
    E.GL_ALIASED_POINT_SIZE_RANGE: lambda ctx, state: (1.0, 255.0),
    E.GL_ALIASED_LINE_WIDTH_RANGE: lambda ctx, state: (1.0, 255.0),
    E.GL_RED_BITS: lambda ctx, state: (8,), E.GL_GREEN_BITS: lambda ctx, state: (8,), E.GL_BLUE_BITS: lambda ctx, state: (8,),
    E.GL_ALPHA_BITS: lambda ctx, state: (ctx.alpha_bits,), E.GL_DEPTH_BITS: lambda ctx, state: (ctx.depth_bits,),
    E.GL_STENCIL_BITS: lambda ctx, state: (ctx.stencil_bits,),  # the window's buffers (Context options)
    # found answering INVALID_ENUM where Mesa answers (tests/test_fuzz_errors.py's state read-back)
    E.GL_POLYGON_OFFSET_FACTOR: lambda ctx, state: (state.polygon_offset[0],),
    E.GL_POLYGON_OFFSET_UNITS: lambda ctx, state: (state.polygon_offset[1],),
    E.GL_MAX_TEXTURE_COORDS: lambda ctx, state: (MAX_TEXTURE_UNITS,),
    E.GL_CURRENT_PROGRAM: lambda ctx, state: (state.program,),
    E.GL_MAX_VERTEX_ATTRIBS: lambda ctx, state: (16,),
    E.GL_MAX_TEXTURE_IMAGE_UNITS: lambda ctx, state: (MAX_TEXTURE_UNITS,),
    E.GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS: lambda ctx, state: (MAX_TEXTURE_UNITS,),
    E.GL_RGBA_MODE: lambda ctx, state: (1,), E.GL_INDEX_MODE: lambda ctx, state: (0,), E.GL_DOUBLEBUFFER: lambda ctx, state: (int(ctx.double_buffer),),
    E.GL_CURRENT_RASTER_POSITION: lambda ctx, state: state.raster.window + (state.raster.clip_w,),
    E.GL_CURRENT_RASTER_POSITION_VALID: lambda ctx, state: (int(state.raster.valid),),
    E.GL_CURRENT_RASTER_COLOR: lambda ctx, state: state.raster.color,
    E.GL_CURRENT_RASTER_TEXTURE_COORDS: lambda ctx, state: state.raster.texcoords[state.active_texture],
    E.GL_CURRENT_RASTER_DISTANCE: lambda ctx, state: (state.raster.distance,),
    E.GL_ZOOM_X: lambda ctx, state: state.pixel_zoom[:1], E.GL_ZOOM_Y: lambda ctx, state: state.pixel_zoom[1:],
    **{pname: (lambda ctx, state, pname=pname: (state.pixel_transfer[pname],)) for pname in PIXEL_TRANSFER_DEFAULTS},
    **{size: (lambda ctx, state, name=name: (len(state.pixel_maps[name]),))
       for name, size in zip(PIXEL_MAPS, range(E.GL_PIXEL_MAP_I_TO_I_SIZE, E.GL_PIXEL_MAP_I_TO_I_SIZE + 10))},
    E.GL_MAX_PIXEL_MAP_TABLE: lambda ctx, state: (256,),
    E.GL_LINE_STIPPLE_REPEAT: lambda ctx, state: state.line_stipple[:1],
    E.GL_POINT_SIZE_MIN: lambda ctx, state: (state.point_size_min,),
    E.GL_POINT_SIZE_MAX: lambda ctx, state: (state.point_size_max,),
    E.GL_POINT_FADE_THRESHOLD_SIZE: lambda ctx, state: (state.point_fade_threshold,),
    E.GL_POINT_DISTANCE_ATTENUATION: lambda ctx, state: state.point_attenuation,
    E.GL_POINT_SPRITE_COORD_ORIGIN: lambda ctx, state: (state.point_sprite_origin,),
    E.GL_LINE_STIPPLE_PATTERN: lambda ctx, state: state.line_stipple[1:],
    **_FEEDBACK_QUERIES, **_SELECT_QUERIES, **_ACCUM_QUERIES, **_BLEND_QUERIES, **_COLOR_SUM_QUERIES,
    **_DRAW_BUFFER_QUERIES,
    E.GL_SAMPLE_BUFFERS: lambda ctx, state: (0,), E.GL_AUX_BUFFERS: lambda ctx, state: (0,),
}


def _query(ctx, pname):
    """The value of a glGet parameter as a tuple (or a 4×4 matrix array), or None if unknown."""
    state = ctx.state
    p = int(pname)
    for kind, pnames in _ARRAY_QUERIES.items():
        if p in pnames:
            key = kind if kind != "texcoord" else ("texcoord", state.client_active_texture)
            return _array_query(ctx, key, pnames.index(p))
    getter = _QUERIES.get(p)
    if getter is not None:
        return getter(ctx, state)
    if p in GLOBAL_CAPS or p in UNIT_CAPS:
        key = (p, state.active_texture) if p in UNIT_CAPS else p
        return (state.enabled(*(key if isinstance(key, tuple) else (key,))),)
    hint = state.hints.get(p) if p in _HINT_TARGETS else None
    if p in _HINT_TARGETS:
        return (hint or E.GL_DONT_CARE,)
    return binding_query(ctx, p) or texture_query(ctx, p)


_ARRAY_QUERIES = {  # client array -> its glGet pnames for (size, type, stride)
    "vertex": (E.GL_VERTEX_ARRAY_SIZE, E.GL_VERTEX_ARRAY_TYPE, E.GL_VERTEX_ARRAY_STRIDE),
    "normal": (None, E.GL_NORMAL_ARRAY_TYPE, E.GL_NORMAL_ARRAY_STRIDE),
    "color": (E.GL_COLOR_ARRAY_SIZE, E.GL_COLOR_ARRAY_TYPE, E.GL_COLOR_ARRAY_STRIDE),
    "texcoord": (E.GL_TEXTURE_COORD_ARRAY_SIZE, E.GL_TEXTURE_COORD_ARRAY_TYPE, E.GL_TEXTURE_COORD_ARRAY_STRIDE),
}


def _array_query(ctx, key, field):
    """(size, GL type, stride) of a client array as glGet reports it; GL's defaults when unset."""
    array = ctx.client_arrays.get(key)
    if array is None:
        return ((3 if key == "normal" else 4, E.GL_FLOAT, 0)[field],)
    gl_type = next(t for t, d in _TYPES.items() if np.dtype(d) == np.dtype(array.dtype))
    return ((array.size, gl_type, array.stride)[field],)


def _get(pname, function, dtype, convert):
    ctx = current()
    _outside_begin(ctx, function)
    value = _query(ctx, pname)
    if value is None:
        _fail(E.GL_INVALID_ENUM, function, f"{int(pname):#x} is not a queryable parameter")
    array = np.asarray(value)
    if array.shape == (4, 4):
        return array.astype(dtype)
    array = convert(np.asarray(value, dtype=np.float64)).astype(dtype)
    return array[0] if array.size == 1 else array


# glGet values of normalized type (Mesa's TYPE_FLOATN / DOUBLEN)
_NORMALIZED = frozenset({E.GL_CURRENT_COLOR, E.GL_CURRENT_RASTER_COLOR, E.GL_COLOR_CLEAR_VALUE, E.GL_FOG_COLOR, E.GL_LIGHT_MODEL_AMBIENT,
                         E.GL_DEPTH_RANGE, E.GL_DEPTH_CLEAR_VALUE, E.GL_ALPHA_TEST_REF, E.GL_CURRENT_NORMAL})


def _to_int(values):
    rounded = np.round(values)
    return np.where(rounded > 2**31 - 1, rounded - 2**32, rounded)  # masks such as 0xFFFFFFFF read back as -1


@_output
@_entry
def glGetFloatv(pname):
    return _get(pname, "glGetFloatv", np.float32, lambda v: v)


@_output
@_entry
def glGetDoublev(pname):
    return _get(pname, "glGetDoublev", np.float64, lambda v: v)


@_output
@_entry
def glGetIntegerv(pname):
    pname_value = int(pname)
    if pname_value in _NORMALIZED:  # [-1, 1] maps to the integer range, truncated (Mesa's FLOAT_TO_INT)
        return _get(pname, "glGetIntegerv", np.int32, lambda v: np.trunc(v * 2147483647.0).clip(-2**31, 2**31 - 1))
    return _get(pname, "glGetIntegerv", np.int32, _to_int)


@_output
@_entry
def glGetBooleanv(pname):
    return _get(pname, "glGetBooleanv", np.uint8, lambda v: v != 0)


glGetFloat, glGetDouble, glGetInteger, glGetBoolean = glGetFloatv, glGetDoublev, glGetIntegerv, glGetBooleanv
