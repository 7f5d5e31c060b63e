"""Blending beyond glBlendFunc, logic ops, two-sided stencil and sample coverage (Mesa's blend.c,
stencil.c, multisample.c): all compiled into display lists, as Mesa saves them. The renderer
applies them through rawgl (core GL has every one of them)."""
from .. import enums as E
from ._entry import _FACES, _enum, _recorded
from .raster import _BLEND_FACTORS, _COMPARE, _STENCIL_OPS

_LOGIC_OPS = tuple(range(E.GL_CLEAR, E.GL_SET + 1))
_EQUATIONS = (E.GL_FUNC_ADD, E.GL_FUNC_SUBTRACT, E.GL_FUNC_REVERSE_SUBTRACT, E.GL_MIN, E.GL_MAX)


@_recorded
def glLogicOp(ctx, opcode):
    ctx.state.logic_op = _enum(opcode, _LOGIC_OPS, "glLogicOp", "logic op")


@_recorded
def glBlendColor(ctx, r, g, b, a):
    # clamped as a fixed-point colour buffer uses (and Mesa's glGet reads back) the colour
    ctx.state.blend_color = tuple(min(max(float(v), 0.0), 1.0) for v in (r, g, b, a))


@_recorded
def glBlendEquation(ctx, mode):
    mode = _enum(mode, _EQUATIONS, "glBlendEquation", "blend equation")
    ctx.state.blend_equation = (mode, mode)


@_recorded
def glBlendEquationSeparate(ctx, rgb, alpha):
    ctx.state.blend_equation = (_enum(rgb, _EQUATIONS, "glBlendEquationSeparate", "blend equation"),
                                _enum(alpha, _EQUATIONS, "glBlendEquationSeparate", "blend equation"))


@_recorded
def glBlendFuncSeparate(ctx, src_rgb, dst_rgb, src_alpha, dst_alpha):
    ctx.state.blend_func = tuple(_enum(v, _BLEND_FACTORS, "glBlendFuncSeparate", "blend factor")
                                 for v in (src_rgb, dst_rgb, src_alpha, dst_alpha))


def _faces(face, function):
    face = _enum(face, _FACES, function, "face")
    return (face != E.GL_BACK, face != E.GL_FRONT)


@_recorded
def glStencilFuncSeparate(ctx, face, func, ref, mask):
    front, back = _faces(face, "glStencilFuncSeparate")
    value = (_enum(func, _COMPARE, "glStencilFuncSeparate"), min(max(int(ref), 0), 255), int(mask) & 0xFFFFFFFF)
    if front:
        ctx.state.stencil_func = value
    if back:
        ctx.state.stencil_back_func = value


@_recorded
def glStencilOpSeparate(ctx, face, sfail, dpfail, dppass):
    front, back = _faces(face, "glStencilOpSeparate")
    value = tuple(_enum(v, _STENCIL_OPS, "glStencilOpSeparate") for v in (sfail, dpfail, dppass))
    if front:
        ctx.state.stencil_op = value
    if back:
        ctx.state.stencil_back_op = value


@_recorded
def glStencilMaskSeparate(ctx, face, mask):
    front, back = _faces(face, "glStencilMaskSeparate")
    if front:
        ctx.state.stencil_writemask = int(mask) & 0xFFFFFFFF
    if back:
        ctx.state.stencil_back_writemask = int(mask) & 0xFFFFFFFF


@_recorded
def glSampleCoverage(ctx, value, invert):
    """Kept and read back; glenv's framebuffer has one sample, where coverage changes nothing."""
    ctx.state.sample_coverage = (min(max(float(value), 0.0), 1.0), bool(invert))


glBlendEquationEXT, glBlendColorEXT, glBlendFuncSeparateEXT = glBlendEquation, glBlendColor, glBlendFuncSeparate
glBlendEquationSeparateEXT = glBlendEquationSeparate
glSampleCoverageARB = glSampleCoverage

QUERIES = {  # glGet pname -> f(ctx, state), as query._QUERIES
    E.GL_LOGIC_OP_MODE: lambda ctx, state: (state.logic_op,),
    E.GL_BLEND_COLOR: lambda ctx, state: state.blend_color,
    E.GL_BLEND_EQUATION: lambda ctx, state: state.blend_equation[:1],
    E.GL_BLEND_EQUATION_ALPHA: lambda ctx, state: state.blend_equation[1:],
    E.GL_BLEND_SRC_RGB: lambda ctx, state: (state.blend_func[0],),
    E.GL_BLEND_DST_RGB: lambda ctx, state: (state.blend_func[1],),
    E.GL_BLEND_SRC_ALPHA: lambda ctx, state: (state.blend_func[2],),
    E.GL_BLEND_DST_ALPHA: lambda ctx, state: (state.blend_func[3],),
    E.GL_STENCIL_BACK_FUNC: lambda ctx, state: state.stencil_back_func[:1],
    E.GL_STENCIL_BACK_REF: lambda ctx, state: state.stencil_back_func[1:2],
    E.GL_STENCIL_BACK_VALUE_MASK: lambda ctx, state: state.stencil_back_func[2:],
    E.GL_STENCIL_BACK_FAIL: lambda ctx, state: state.stencil_back_op[:1],
    E.GL_STENCIL_BACK_PASS_DEPTH_FAIL: lambda ctx, state: state.stencil_back_op[1:2],
    E.GL_STENCIL_BACK_PASS_DEPTH_PASS: lambda ctx, state: state.stencil_back_op[2:],
    E.GL_STENCIL_BACK_WRITEMASK: lambda ctx, state: (state.stencil_back_writemask,),
    E.GL_SAMPLE_COVERAGE_VALUE: lambda ctx, state: state.sample_coverage[:1],
    E.GL_SAMPLE_COVERAGE_INVERT: lambda ctx, state: state.sample_coverage[1:],
}

__all__ = [name for name in dir() if name.startswith("gl")]
