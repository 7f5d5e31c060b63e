"""The accumulation buffer: glAccum, glClearAccum, glClear's GL_ACCUM_BUFFER_BIT (Mesa's accum.c).

A context has one only when asked for (glenv.Context(accum_bits=16), glutInitDisplayMode with
GLUT_ACCUM), as Mesa's GLX visuals give one only then and its EGL pbuffer configs never: without
it glAccum is GL_INVALID_OPERATION and clearing it does nothing. The buffer itself
(glenv/accumbuffer.py) is made on first use and does each operation as one full-screen pass.
"""
from .. import enums as E
from ._entry import _enum, _fail, _recorded

_OPS = (E.GL_ACCUM, E.GL_LOAD, E.GL_RETURN, E.GL_MULT, E.GL_ADD)


def _buffer(ctx):
    if ctx.accum_buffer is None:
        from ..accumbuffer import AccumBuffer  # it imports moderngl: glenv.gl imports without it

        ctx.accum_buffer = AccumBuffer(ctx)
    return ctx.accum_buffer


@_recorded
def glAccum(ctx, op, value):
    op = _enum(op, _OPS, "glAccum", "operation")
    if not ctx.accum_bits:
        _fail(E.GL_INVALID_OPERATION, "glAccum", "this context has no accumulation buffer "
              "(glenv.Context(accum_bits=16), or GLUT_ACCUM in glutInitDisplayMode)")
    if ctx.render_sink is not None:
        return  # GL_SELECT / GL_FEEDBACK: Mesa accumulates in GL_RENDER only
    ctx.check_usable()
    _buffer(ctx).accum(ctx.state, op, float(value))


@_recorded
def glClearAccum(ctx, red, green, blue, alpha):
    ctx.state.accum_clear = tuple(min(max(float(c), -1.0), 1.0) for c in (red, green, blue, alpha))


def clear_accum(ctx):
    """glClear's GL_ACCUM_BUFFER_BIT: the clear colour in the scissor box; nothing without a buffer."""
    if ctx.accum_bits:
        _buffer(ctx).clear(ctx.state, ctx.state.accum_clear)


QUERIES = {
    E.GL_ACCUM_CLEAR_VALUE: lambda ctx, state: state.accum_clear,
    **{pname: (lambda ctx, state: (ctx.accum_bits,))
       for pname in (E.GL_ACCUM_RED_BITS, E.GL_ACCUM_GREEN_BITS, E.GL_ACCUM_BLUE_BITS, E.GL_ACCUM_ALPHA_BITS)},
}

__all__ = ["glAccum", "glClearAccum"]
