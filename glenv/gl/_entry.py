"""The machinery every GL chapter shares: GLError or glGetError mode, validation, and the
recording of commands into the display list being compiled (Mesa's save_* dispatch).

`glenv.gl.error_checking` reads and writes `error_checking` here (the package's property):
True raises each GL error at once (PyOpenGL's default); False keeps the first one for
glGetError, as plain GL does.
"""
import ctypes
import functools

import numpy as np

from .. import enums as E
from ..context import current
from ..errors import GLError
from ..state import MAX_TEXTURE_UNITS

# ctypes GL types, as PyOpenGL exports them
GLboolean, GLbyte, GLubyte = ctypes.c_ubyte, ctypes.c_byte, ctypes.c_ubyte
GLshort, GLushort, GLint, GLuint = ctypes.c_short, ctypes.c_ushort, ctypes.c_int, ctypes.c_uint
GLsizei, GLenum, GLbitfield = ctypes.c_int, ctypes.c_uint, ctypes.c_uint
GLfloat, GLclampf, GLdouble, GLclampd = ctypes.c_float, ctypes.c_float, ctypes.c_double, ctypes.c_double
GLvoid = None
GLchar = ctypes.c_char

error_checking = True  # False: errors are kept for glGetError, as plain GL does


def _fail(code, function, message):
    """Report a GL error: raise it, or keep the first one for glGetError."""
    if error_checking:
        raise GLError(code, function, message)
    ctx = current()
    if ctx.gl_error == E.GL_NO_ERROR:
        ctx.gl_error = code
    raise _Silenced()


class _Silenced(Exception):
    """Unwinds an erroring call in glGetError mode; never escapes an entry point."""


def _entry(fn, default=None):
    """Entry points that validate: in glGetError mode a failed call returns `default` quietly."""
    @functools.wraps(fn)
    def entry(*args):
        try:
            return fn(*args)
        except _Silenced:
            return default
    return entry


def _entry_zero(fn):
    """As _entry, for queries: a failed call returns 0 (GL_FALSE), as Mesa's do."""
    return _entry(fn, 0)


def _outside_begin(ctx, function):
    """Commands that are not compiled into lists fail between glBegin and glEnd only when no list
    is being compiled: Mesa swaps in its begin/end dispatch table (every such call an error) only
    outside list compilation; while compiling (either mode) they run as usual."""
    if ctx.immediate is not None and ctx.compiler is None:
        _fail(E.GL_INVALID_OPERATION, function, "not allowed between glBegin and glEnd")


def _recorded(fn, inside_begin=False):
    """A state command: compiled into a display list while one is being built (Mesa's save_*)."""
    name = fn.__name__

    @functools.wraps(fn)
    def entry(*args):
        ctx = current()
        compiler = ctx.compiler
        try:
            if not inside_begin and ctx.immediate is not None:
                # compiling: Mesa's ASSERT_OUTSIDE_SAVE_BEGIN_END, a compile error
                _compile_fail(ctx, E.GL_INVALID_OPERATION, name, "not allowed between glBegin and glEnd")
            if compiler is None:
                return fn(ctx, *args)
            compiler.list.add((fn, args))
            if compiler.executes:
                compiler.swap_current(ctx.state)
                try:
                    fn(ctx, *args)
                finally:
                    compiler.swap_current(ctx.state)
        except _Silenced:
            return None
    entry.apply = fn
    return entry


def _enum(value, allowed, function, what="enum"):
    value = int(value)
    if value not in allowed:
        _fail(E.GL_INVALID_ENUM, function, f"{value:#x} is not a valid {what}")
    return value


def _floats(values, count, function):
    """A sequence (tuple, list, numpy or ctypes array) → tuple of `count` floats."""
    try:
        array = np.asarray(values, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise TypeError(f"{function}: expected {count} numbers, got {values!r}") from None
    if array.size < count:
        raise TypeError(f"{function}: expected {count} values, got {array.size}")
    return tuple(float(v) for v in array[:count])


def _scalar_or_vector(params):
    try:
        return tuple(float(v) for v in np.asarray(params, dtype=np.float64).ravel())
    except (TypeError, ValueError):
        raise TypeError(f"expected numbers, got {params!r}") from None


def _compile_fail(ctx, code, function, message):
    """An error found while compiling a list (Mesa's _mesa_compile_error): it is stored in the
    list and raised each time the list runs, and raised now too unless under GL_COMPILE."""
    compiler = ctx.compiler
    if compiler is not None:
        compiler.list.add((_deferred_error, (code, function, message)))
        if not compiler.executes:
            raise _Silenced()
    _fail(code, function, message)


def _deferred_error(ctx, code, function, message):
    _fail(code, function, message)


def _recorded_anywhere(fn):
    """_recorded for the commands GL allows between glBegin and glEnd too (glMaterial)."""
    return _recorded(fn, inside_begin=True)


def _int_to_float(values):
    """Integer colour components as Mesa's INT_TO_FLOAT: (2c + 1) / (2^32 - 1)."""
    return tuple((2.0 * v + 1.0) / 4294967295.0 for v in values)


def _unit_of(target, function):
    unit = int(target) - E.GL_TEXTURE0
    if not 0 <= unit < MAX_TEXTURE_UNITS:
        _fail(E.GL_INVALID_ENUM, function, f"{int(target):#x} is not a texture unit")
    return unit


def _unit(ctx):
    return ctx.state.units[ctx.state.active_texture]


_FACES = (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK)
