"""The machinery every GL chapter shares: GLError or glGetError mode, validation, and the
recording of commands into the display list being compiled (Mesa's save_* dispatch).

`glenv.gl.error_checking` reads and writes `error_checking` here (the package's property):
True raises each GL error at once (PyOpenGL's default); False keeps the first one for
glGetError, as plain GL does.
"""
import ctypes
import functools
import inspect

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..errors import GLError, NullFunctionError
from ..state import MAX_TEXTURE_UNITS

np = lazy_numpy(__name__)

# ctypes GL types, as PyOpenGL exports them
GLboolean, GLbyte, GLubyte = ctypes.c_ubyte, ctypes.c_byte, ctypes.c_ubyte
GLshort, GLushort, GLint, GLuint = ctypes.c_short, ctypes.c_ushort, ctypes.c_int, ctypes.c_uint
GLsizei, GLenum, GLbitfield = ctypes.c_int, ctypes.c_uint, ctypes.c_uint
GLfloat, GLclampf, GLdouble, GLclampd = ctypes.c_float, ctypes.c_float, ctypes.c_double, ctypes.c_double
GLvoid = None
GLchar = GLcharARB = ctypes.c_char
GLint64, GLuint64, GLintptr, GLsizeiptr = ctypes.c_int64, ctypes.c_uint64, ctypes.c_ssize_t, ctypes.c_size_t
GLhandleARB, GLfixed, GLclampx, GLhalfNV, GLulong = (ctypes.c_uint, ctypes.c_int32, ctypes.c_int32, ctypes.c_ushort,
                                                      ctypes.c_ulong)
GLvoidp = ctypes.c_void_p
# the other spellings PyOpenGL's OpenGL.GL exports (extension suffixes, opaque handles)
GLhalfARB, GLhandle, GLint64EXT, GLuint64EXT = GLhalfNV, GLhandleARB, GLint64, GLuint64
GLintptrARB, GLsizeiptrARB, GLvdpauSurfaceNV = GLintptr, GLsizeiptr, GLintptr
GLsync = GLeglImageOES = GLeglClientBufferEXT = ctypes.c_void_p
# PyOpenGL's fixed-size ctypes arrays (OpenGL.raw.GL._types)
GLfloat_2, GLfloat_3, GLfloat_4 = GLfloat * 2, GLfloat * 3, GLfloat * 4
GLdouble_2, GLdouble_3, GLdouble_4 = GLdouble * 2, GLdouble * 3, GLdouble * 4
GLubyte_3 = GLubyte * 3
CTYPES = ("GLboolean", "GLbyte", "GLubyte", "GLshort", "GLushort", "GLint", "GLuint", "GLsizei", "GLenum",
          "GLbitfield", "GLfloat", "GLclampf", "GLdouble", "GLclampd", "GLvoid", "GLchar", "GLcharARB", "GLint64",
          "GLuint64", "GLintptr", "GLsizeiptr", "GLhandleARB", "GLfixed", "GLclampx", "GLhalfNV", "GLulong",
          "GLvoidp", "GLhalfARB", "GLhandle", "GLint64EXT", "GLuint64EXT", "GLintptrARB", "GLsizeiptrARB",
          "GLvdpauSurfaceNV", "GLsync", "GLeglImageOES", "GLeglClientBufferEXT", "GLfloat_2", "GLfloat_3", "GLfloat_4", "GLdouble_2", "GLdouble_3", "GLdouble_4", "GLubyte_3")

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


# -- PyOpenGL's call conventions, one helper each -------------------------------------------
def _into(out, value):
    """PyOpenGL's output-array argument (glGetFloatv(pname, params) and the like): `value`
    copied into `out` (a numpy array, a ctypes array or scalar, or a list), which is returned;
    without `out`, `value` itself."""
    if out is None:
        return value
    flat = (np.frombuffer(value, np.uint8) if isinstance(value, (bytes, bytearray)) else np.asarray(value)).ravel()
    if isinstance(out, ctypes._SimpleCData):
        out.value = flat[0].item()
    elif isinstance(out, ctypes.Array):
        target = np.ctypeslib.as_array(out).reshape(-1)
        target[:flat.size] = flat[:target.size]
    elif isinstance(out, np.ndarray):
        count = min(out.size, flat.size)
        out.flat[:count] = flat[:count]
    elif isinstance(out, list):
        out[:flat.size] = flat.tolist()
    else:
        raise TypeError(f"cannot write GL output into {type(out).__name__}")
    return out


def _output(fn):
    """A query taking PyOpenGL's optional output array as one more last argument
    (glGetFloatv(pname, params)): the values go into it, and it is returned."""
    arity = len(inspect.signature(fn).parameters)

    @functools.wraps(fn)
    def query(*args):
        if len(args) == arity + 1:
            value = fn(*args[:-1])
            return args[-1] if value is None else _into(args[-1], value)  # None: a kept GL error
        return fn(*args)
    return query


def _gen_names(names, out=None):
    """glGen*'s result as PyOpenGL gives it: one name as an int, several as a uint32 array,
    or written into the caller's array `out` (which is returned)."""
    if out is not None:
        target = np.asarray(out) if not isinstance(out, ctypes.Array) else None
        if target is None:
            for i, name in enumerate(names):
                out[i] = name
        else:
            target.ravel()[:len(names)] = names
        return out
    if len(names) == 1:
        return names[0]
    return np.asarray(names, dtype=np.uint32)


def _names(args, function):
    """glDelete*'s names: (n, names) as GL, or (names) as PyOpenGL."""
    if len(args) == 2:
        count, names = int(args[0]), args[1]
        if count < 0:
            _fail(E.GL_INVALID_VALUE, function, "negative count")
        return [int(v) for v in np.asarray(names).ravel()[:count]]
    if len(args) != 1:
        raise TypeError(f"{function}(textures) or {function}(n, textures)")
    names = args[0]
    if isinstance(names, ctypes.Array):
        names = list(names)
    return [int(v) for v in np.atleast_1d(np.asarray(names)).ravel()]


def _padded(params, default, function):
    """Short vectors where GL reads more (glLightfv(GL_LIGHT0, GL_AMBIENT, (r, g, b))): the
    missing components are the parameter's GL default (PyOpenGL hands Mesa the shorter array
    and Mesa reads past it; glenv reads the default instead)."""
    if len(params) == 0:
        raise TypeError(f"{function}: expected {len(default)} values, got none")
    return tuple(params[:len(default)]) + tuple(default[len(params):])


def _typed(pointer, dtype):
    """The typed pointer variants' data (glVertexPointerf(array) and the like): a contiguous
    numpy array of `dtype`, its last axis the size."""
    return np.ascontiguousarray(pointer, dtype=dtype)


def as_8_bit(x, encoding="utf-8"):
    """Strings as PyOpenGL takes them (OpenGL._bytes.as_8_bit, which its GL module exports too):
    bytes kept, str encoded, anything else str()-ed then encoded."""
    if isinstance(x, str):
        return x.encode(encoding)
    if isinstance(x, bytes):
        return x
    return str(x).encode(encoding)


bytes, unicode = bytes, str  # PyOpenGL's GL module exports these names too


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


class NullFunction:
    """A GL entry point glenv does not emulate, as PyOpenGL's null functions: false in a test
    (`if glCreateShader:`), and a call raises NullFunctionError naming what is missing."""

    def __init__(self, name, feature):
        self.__name__ = self.__qualname__ = name
        self.feature = feature

    def __bool__(self):
        return False

    def __call__(self, *args, **named):
        raise NullFunctionError(f"{self.__name__}: not emulated by glenv ({self.feature})")

    def __repr__(self):
        return f"<NullFunction {self.__name__}: not emulated ({self.feature})>"

