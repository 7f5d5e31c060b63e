"""Per-fragment and framebuffer state: clear, depth, blend, stencil, cull, polygon mode,
line width, point size, fog, hints, glPush/PopAttrib, glFinish/glFlush."""
from .. import enums as E
from ..context import current
from ..state import GLENV_TEXGEN_HINT, MAX_ATTRIB_DEPTH, pop_attrib, push_attrib
from .accum import clear_accum
from ._entry import (_FACES, _entry, _enum, _fail, _int_to_float, _outside_begin, _padded, _recorded,
                     _scalar_or_vector)


_COMPARE = (E.GL_NEVER, E.GL_LESS, E.GL_EQUAL, E.GL_LEQUAL, E.GL_GREATER, E.GL_NOTEQUAL, E.GL_GEQUAL, E.GL_ALWAYS)
_BLEND_FACTORS = (E.GL_ZERO, E.GL_ONE, E.GL_SRC_COLOR, E.GL_ONE_MINUS_SRC_COLOR, E.GL_DST_COLOR,
                  E.GL_ONE_MINUS_DST_COLOR, E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA, E.GL_DST_ALPHA,
                  E.GL_ONE_MINUS_DST_ALPHA, E.GL_SRC_ALPHA_SATURATE, E.GL_CONSTANT_COLOR,
                  E.GL_ONE_MINUS_CONSTANT_COLOR, E.GL_CONSTANT_ALPHA, E.GL_ONE_MINUS_CONSTANT_ALPHA)
_STENCIL_OPS = (E.GL_KEEP, E.GL_ZERO, E.GL_REPLACE, E.GL_INCR, E.GL_DECR, E.GL_INVERT, E.GL_INCR_WRAP,
                E.GL_DECR_WRAP)


@_recorded
def glClearColor(ctx, r, g, b, a):
    ctx.state.clear_color = tuple(min(max(float(v), 0.0), 1.0) for v in (r, g, b, a))


@_recorded
def glClearDepth(ctx, depth):
    ctx.state.clear_depth = min(max(float(depth), 0.0), 1.0)


glClearDepthf = glClearDepth


@_recorded
def glClearStencil(ctx, s):
    ctx.state.clear_stencil = int(s)


@_recorded
def glClear(ctx, mask):
    allowed = E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT | E.GL_ACCUM_BUFFER_BIT
    if int(mask) & ~allowed:
        _fail(E.GL_INVALID_VALUE, "glClear", f"unknown bits in mask {int(mask):#x}")
    if ctx.render_sink is not None:
        return  # GL_SELECT / GL_FEEDBACK: Mesa's _mesa_Clear clears in GL_RENDER only
    ctx.renderer.clear(ctx.state, int(mask))
    if int(mask) & E.GL_ACCUM_BUFFER_BIT:
        clear_accum(ctx)


@_recorded
def glDepthFunc(ctx, func):
    ctx.state.depth_func = _enum(func, _COMPARE, "glDepthFunc")


@_recorded
def glDepthMask(ctx, flag):
    ctx.state.depth_mask = bool(flag)


@_recorded
def glColorMask(ctx, r, g, b, a):
    ctx.state.color_mask = (bool(r), bool(g), bool(b), bool(a))


@_recorded
def glBlendFunc(ctx, src, dst):
    ctx.state.blend_func = (_enum(src, _BLEND_FACTORS, "glBlendFunc"), _enum(dst, _BLEND_FACTORS, "glBlendFunc"))


@_recorded
def glAlphaFunc(ctx, func, ref):
    ctx.state.alpha_func = (_enum(func, _COMPARE, "glAlphaFunc"), min(max(float(ref), 0.0), 1.0))


@_recorded
def glCullFace(ctx, mode):
    ctx.state.cull_face_mode = _enum(mode, _FACES, "glCullFace")


@_recorded
def glFrontFace(ctx, mode):
    ctx.state.front_face = _enum(mode, (E.GL_CW, E.GL_CCW), "glFrontFace")


@_recorded
def glScissor(ctx, x, y, width, height):
    if width < 0 or height < 0:
        _fail(E.GL_INVALID_VALUE, "glScissor", "negative width or height")
    ctx.state.scissor_box = (int(x), int(y), int(width), int(height))


@_recorded
def glStencilFunc(ctx, func, ref, mask):
    ref = min(max(int(ref), 0), 255)  # GL clamps ref to [0, 2^stencil_bits - 1]
    ctx.state.stencil_func = (_enum(func, _COMPARE, "glStencilFunc"), ref, int(mask) & 0xFFFFFFFF)


@_recorded
def glStencilOp(ctx, sfail, dpfail, dppass):
    ctx.state.stencil_op = tuple(_enum(v, _STENCIL_OPS, "glStencilOp") for v in (sfail, dpfail, dppass))


@_recorded
def glStencilMask(ctx, mask):
    ctx.state.stencil_writemask = int(mask) & 0xFFFFFFFF


@_recorded
def glShadeModel(ctx, mode):
    ctx.state.shade_model = _enum(mode, (E.GL_FLAT, E.GL_SMOOTH), "glShadeModel")


@_recorded
def glPolygonMode(ctx, face, mode):
    face = _enum(face, _FACES, "glPolygonMode", "face")
    mode = _enum(mode, (E.GL_POINT, E.GL_LINE, E.GL_FILL), "glPolygonMode", "mode")
    front, back = ctx.state.polygon_mode
    ctx.state.polygon_mode = (mode if face != E.GL_BACK else front, mode if face != E.GL_FRONT else back)


@_recorded
def glPolygonOffset(ctx, factor, units):
    ctx.state.polygon_offset = (float(factor), float(units))


@_recorded
def glLineWidth(ctx, width):
    if width <= 0:
        _fail(E.GL_INVALID_VALUE, "glLineWidth", "width must be positive")
    ctx.state.line_width = float(width)


@_recorded
def glPointSize(ctx, size):
    if size <= 0:
        _fail(E.GL_INVALID_VALUE, "glPointSize", "size must be positive")
    ctx.state.point_size = float(size)


_FOG_MODES = (E.GL_LINEAR, E.GL_EXP, E.GL_EXP2)


@_recorded
def _fog(ctx, pname, params):
    state = ctx.state
    if pname == E.GL_FOG_MODE:
        state.fog_mode = _enum(params[0], _FOG_MODES, "glFog", "fog mode")
    elif pname == E.GL_FOG_DENSITY:
        if params[0] < 0:
            _fail(E.GL_INVALID_VALUE, "glFog", "negative fog density")
        state.fog_density = params[0]
    elif pname == E.GL_FOG_START:
        state.fog_start = params[0]
    elif pname == E.GL_FOG_END:
        state.fog_end = params[0]
    elif pname == E.GL_FOG_COLOR:
        params = _padded(params, (0.0, 0.0, 0.0, 0.0), "glFog")  # a short colour: GL's default for the rest
        state.fog_color = tuple(min(max(v, 0.0), 1.0) for v in params[:4])
    elif pname == E.GL_FOG_COORD_SRC:
        state.fog_coord_source = _enum(params[0], (E.GL_FOG_COORD, E.GL_FRAGMENT_DEPTH), "glFog", "fog coordinate source")
    elif pname == E.GL_FOG_INDEX:
        pass  # colour-index fog is not modelled; accepted as GL does
    else:
        _fail(E.GL_INVALID_ENUM, "glFog", f"{int(pname):#x} is not a fog parameter")


def glFogf(pname, param):
    _fog(int(pname), (float(param), 0.0, 0.0, 0.0))  # padded as Mesa's _mesa_Fogf


def glFogfv(pname, params):
    """glFog with a vector; a vector shorter than GL reads gets GL's default for the missing components
    (PyOpenGL passes the short array on and Mesa reads past it)."""
    _fog(int(pname), _scalar_or_vector(params))


glFogi, glFog, glFogv = glFogf, glFogfv, glFogfv  # Mesa's _mesa_Fogi goes through Fogfv: no colour conversion


def glFogiv(pname, params):
    values = _scalar_or_vector(params)
    _fog(int(pname), _int_to_float(values) if int(pname) == E.GL_FOG_COLOR else values)


_HINT_TARGETS = (E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_POINT_SMOOTH_HINT, E.GL_LINE_SMOOTH_HINT,
                 E.GL_POLYGON_SMOOTH_HINT, E.GL_FOG_HINT, E.GL_GENERATE_MIPMAP_HINT,
                 E.GL_TEXTURE_COMPRESSION_HINT, E.GL_FRAGMENT_SHADER_DERIVATIVE_HINT, GLENV_TEXGEN_HINT)


@_recorded
def glHint(ctx, target, mode):
    target = _enum(target, _HINT_TARGETS, "glHint", "hint target")
    ctx.state.hints[target] = _enum(mode, (E.GL_FASTEST, E.GL_NICEST, E.GL_DONT_CARE), "glHint", "hint mode")


@_recorded
def glPushAttrib(ctx, mask):
    if len(ctx.state.attrib_stack) >= MAX_ATTRIB_DEPTH:
        _fail(E.GL_STACK_OVERFLOW, "glPushAttrib", f"the attribute stack is full ({MAX_ATTRIB_DEPTH})")
    # GL_TEXTURE_BIT also saves the parameters of every bound texture object
    textures = ctx.textures.bound_parameters(ctx.state) if int(mask) & E.GL_TEXTURE_BIT else None
    push_attrib(ctx.state, int(mask), textures)


@_recorded
def glPopAttrib(ctx):
    if not ctx.state.attrib_stack:
        _fail(E.GL_STACK_UNDERFLOW, "glPopAttrib", "the attribute stack is empty")
    textures = pop_attrib(ctx.state)
    if textures is not None:
        ctx.textures.restore_parameters(textures)


@_entry
def glFinish():
    ctx = current()
    _outside_begin(ctx, "glFinish")
    ctx.raw.glFinish()


@_entry
def glFlush():
    ctx = current()
    _outside_begin(ctx, "glFlush")
    ctx.raw.glFlush()
