"""GL 1.x entry points in PyOpenGL's spelling: `from glenv.gl import *` replaces `from OpenGL.GL import *`.

One module per GL chapter, as Mesa's src/mesa/main keeps one file each (enable.c, light.c,
texgen.c…), all built on the machinery of _entry.py: each function validates first and raises
GLError (code as Mesa's glGetError gives it) before touching anything, then mutates the current
context's State; draws go to the renderer. This package re-exports every chapter as PyOpenGL's
one flat namespace; a new chapter is one more `from .chapter import *` line below.

`glenv.gl.error_checking = False` keeps errors for glGetError instead of raising them (the
role of PyOpenGL's OpenGL.ERROR_CHECKING); the flag itself lives in _entry.py, which every
chapter reads, and this package's attribute reads and writes it there.
"""
import sys
import types as _types

from ..enums import *  # noqa: F401,F403  (PyOpenGL exports every GL_ constant)
from . import _entry
from ._entry import *  # noqa: F401,F403  (the ctypes GL types, GLError, error_checking)

# the chapters, one line each (before the null-function fill below, which only fills gaps)
from .enable import *  # noqa: F401,F403
from .matrix import *  # noqa: F401,F403
from .raster import *  # noqa: F401,F403
from .immediate import *  # noqa: F401,F403
from .lighting import *  # noqa: F401,F403
from .arrays import *  # noqa: F401,F403
from .buffers import *  # noqa: F401,F403
from .vao import *  # noqa: F401,F403
from .lists import *  # noqa: F401,F403
from .query import *  # noqa: F401,F403
from .pixels import *  # noqa: F401,F403
from .rasterpos import *  # noqa: F401,F403
from .drawpix import *  # noqa: F401,F403
from .clip import *  # noqa: F401,F403
from .stipple import *  # noqa: F401,F403
from .feedback import *  # noqa: F401,F403
from .select import *  # noqa: F401,F403
from .accum import *  # noqa: F401,F403
from .points import *  # noqa: F401,F403
from .clientattrib import *  # noqa: F401,F403
from .texture import *  # noqa: F401,F403
from .texenv import *  # noqa: F401,F403
from .texgen import *  # noqa: F401,F403
from .shader import *  # noqa: F401,F403
from .eval import *  # noqa: F401,F403
from .blend import *  # noqa: F401,F403
from .drawbuffer import *  # noqa: F401,F403
from .colorsum import *  # noqa: F401,F403
from .typed import *  # noqa: F401,F403  (glReadPixelsub, glTexImage2Df…: PyOpenGL's typed image functions)
from .datatypes import ArrayDatatype, GLenumArray, GLintArray  # noqa: F401 (PyOpenGL's GL has these)

# Every other GL 1.0-2.0 entry point PyOpenGL has is a null function, as PyOpenGL's are on a
# driver without it: false in a test, and a call raises NullFunctionError naming it.
from .extensions import VERSIONS as _VERSIONS  # noqa: E402

for _version, _names in _VERSIONS.items():
    for _name in _names.split():
        if _name not in globals():
            globals()[_name] = _entry.NullFunction(_name, f"GL {_version[3]}.{_version[5]}")

# What `import *` exports: every public name, but not the chapter modules themselves (a
# program's own `texture` or `lists` variable must not meet them).
del np  # the chapters' numpy (lazy: glenv._lazy), which PyOpenGL's GL does not export either
_OWN = [name for name, value in globals().items()
        if not name.startswith("_")
        and not (isinstance(value, _types.ModuleType) and value.__name__.startswith(__name__ + "."))]


# The rest of PyOpenGL's OpenGL.GL (null functions, a few constants) comes from glenv/data on
# first need: a star import asks for __all__, which adds them all at once; a plain
# `import glenv.gl` never reads the file.
def _extras():
    from .extensions import gl_extras

    extras = gl_extras(globals())
    globals().update(extras)
    globals()["__all__"] = sorted(_OWN + list(extras))
    return extras


def __getattr__(name):
    if name == "__all__":
        _extras()
        return globals()["__all__"]
    if name.startswith(("gl", "GL_")) and "__all__" not in globals() and name in _extras():
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    if "__all__" not in globals():
        _extras()
    return sorted(globals())


class _Package(_types.ModuleType):
    """glenv.gl itself: `error_checking` is _entry's flag (one flag, wherever it is set)."""

    @property
    def error_checking(self):
        return _entry.error_checking

    @error_checking.setter
    def error_checking(self, value):
        _entry.error_checking = value


sys.modules[__name__].__class__ = _Package
