"""glDrawBuffer, glReadBuffer, glDrawBuffers (Mesa's drawbuffer.c / buffers.c) on a window
framebuffer, and the colour-index state of an RGBA context.

The model: glenv has one colour buffer, which is the window's back buffer of a double-buffered
context and its front buffer of a single-buffered one (glenv.Context's double_buffer: a plain
Context is an offscreen surface as Mesa's pbuffer, starting on GL_BACK / reading GL_FRONT). Every buffer a context has (GL_FRONT,
GL_BACK, GL_LEFT, GL_FRONT_AND_BACK…) names that one buffer, so drawing to GL_FRONT of a
double-buffered window shows at the next captured frame (on Mesa it is on screen at once and
the swap then shows the back buffer; a program that draws a rubber band to GL_FRONT over a
frame it swapped looks the same either way, as the buffer still holds that frame). GL_NONE
draws nothing (colour writes off). Errors are Mesa's: an unknown enum is GL_INVALID_ENUM; a
buffer the window lacks (GL_BACK single-buffered, the right buffers, GL_AUXi, colour
attachments) GL_INVALID_OPERATION. The enums are kept as given and read back by glGet.
"""

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ._entry import _entry, _fail, _outside_begin, _recorded, _recorded_anywhere

np = lazy_numpy(__name__)

MAX_DRAW_BUFFERS = 8  # llvmpipe's GL_MAX_DRAW_BUFFERS
_FRONT_ONLY = (E.GL_FRONT, E.GL_FRONT_LEFT, E.GL_LEFT, E.GL_FRONT_AND_BACK)
_BACK = (E.GL_BACK, E.GL_BACK_LEFT)
_MISSING = (E.GL_RIGHT, E.GL_FRONT_RIGHT, E.GL_BACK_RIGHT, *range(E.GL_AUX0, E.GL_AUX0 + 4),
            *range(E.GL_COLOR_ATTACHMENT0, E.GL_COLOR_ATTACHMENT0 + 16))


def _buffer(ctx, buffer, function, allow_none=True):
    buffer = int(buffer)
    if buffer == E.GL_NONE and allow_none:
        return buffer
    if buffer in _FRONT_ONLY or (buffer in _BACK and ctx.has_back_buffer):
        return buffer
    if buffer in _BACK or buffer in _MISSING:
        _fail(E.GL_INVALID_OPERATION, function, f"this window has no buffer {buffer:#x}")
    _fail(E.GL_INVALID_ENUM, function, f"{buffer:#x} is not a colour buffer")


@_recorded
def glDrawBuffer(ctx, buffer):
    ctx.state.draw_buffer = _buffer(ctx, buffer, "glDrawBuffer")


@_recorded
def glReadBuffer(ctx, buffer):
    ctx.state.read_buffer = _buffer(ctx, buffer, "glReadBuffer")


def check_read_colour(ctx, function):
    """Reading colour with glReadBuffer(GL_NONE): GL_INVALID_OPERATION, as Mesa (no read buffer)."""
    if ctx.state.read_buffer == E.GL_NONE:
        _fail(E.GL_INVALID_OPERATION, function, "the read buffer is GL_NONE")


@_entry
def glDrawBuffers(*args):
    """glDrawBuffers(n, bufs) or PyOpenGL's glDrawBuffers(bufs). A window framebuffer takes one
    buffer: GL_NONE, GL_BACK (n = 1) or a single left buffer; GL_FRONT, GL_LEFT and
    GL_FRONT_AND_BACK are GL_INVALID_ENUM here, more than one buffer GL_INVALID_OPERATION."""
    ctx = current()
    _outside_begin(ctx, "glDrawBuffers")
    if len(args) == 2:
        count, buffers = int(args[0]), args[1]
    elif len(args) == 1:
        buffers = args[0]
        count = np.asarray(buffers).size
    else:
        raise TypeError("glDrawBuffers(n, bufs) or glDrawBuffers(bufs)")
    if count < 0 or count > MAX_DRAW_BUFFERS:
        _fail(E.GL_INVALID_VALUE, "glDrawBuffers", f"n = {count} is outside [0, {MAX_DRAW_BUFFERS}]")
    names = [int(v) for v in np.atleast_1d(np.asarray(buffers, dtype=np.int64)).ravel()[:count]]
    for name in names:
        if name in (E.GL_FRONT, E.GL_LEFT, E.GL_RIGHT, E.GL_FRONT_AND_BACK):
            _fail(E.GL_INVALID_ENUM, "glDrawBuffers", f"{name:#x} is not allowed in glDrawBuffers")
        if name == E.GL_BACK and count != 1:
            _fail(E.GL_INVALID_ENUM, "glDrawBuffers", "GL_BACK only as the one buffer")
        if name != E.GL_BACK:
            _buffer(ctx, name, "glDrawBuffers")
    if count > 1:
        _fail(E.GL_INVALID_OPERATION, "glDrawBuffers", "a window framebuffer has one draw buffer")
    ctx.state.draw_buffer = names[0] if names else E.GL_NONE


glDrawBuffersARB = glDrawBuffers


# -- colour index in an RGBA context: state only, as Mesa keeps it -----------------------------
@_recorded_anywhere
def _index(ctx, value):
    ctx.state.index = value


def glIndexf(c):
    _index(float(c))


def glIndexfv(c):
    _index(float(np.asarray(c, dtype=np.float64).ravel()[0]))


glIndexd = glIndexi = glIndexs = glIndexub = glIndexf
glIndexdv = glIndexiv = glIndexsv = glIndexubv = glIndexfv


@_recorded
def glClearIndex(ctx, c):
    ctx.state.index_clear = int(float(c)) & 0xFFFFFFFF  # Mesa stores it as an unsigned integer


@_recorded
def glIndexMask(ctx, mask):
    ctx.state.index_writemask = int(mask) & 0xFFFFFFFF


QUERIES = {  # glGet pname -> f(ctx, state), as query._QUERIES
    E.GL_DRAW_BUFFER: lambda ctx, state: (state.draw_buffer,),
    E.GL_DRAW_BUFFER0: lambda ctx, state: (state.draw_buffer,),
    **{E.GL_DRAW_BUFFER0 + i: (lambda ctx, state: (E.GL_NONE,)) for i in range(1, MAX_DRAW_BUFFERS)},
    E.GL_READ_BUFFER: lambda ctx, state: (state.read_buffer,),
    E.GL_MAX_DRAW_BUFFERS: lambda ctx, state: (MAX_DRAW_BUFFERS,),
    E.GL_CURRENT_INDEX: lambda ctx, state: (state.index,),
    E.GL_INDEX_CLEAR_VALUE: lambda ctx, state: (state.index_clear,),
    E.GL_INDEX_WRITEMASK: lambda ctx, state: (state.index_writemask,),
    E.GL_INDEX_BITS: lambda ctx, state: (0,),
}

__all__ = [name for name in dir() if name.startswith("gl")]
