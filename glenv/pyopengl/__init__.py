"""`OpenGL` for the programs glenv runs (glenv.compat maps PyOpenGL's module names here).

PyOpenGL's package-level flags, with its defaults. ERROR_CHECKING is glenv.gl's
error_checking flag itself (setting it before or after `from OpenGL.GL import *` switches
between raising GLError and glGetError semantics); the others are accepted and kept, and
change nothing in glenv.
"""
import sys
import types

from .. import gl as _gl

__version__ = "3.1.10"  # the PyOpenGL whose documented behaviour glenv.gl follows (README)

ERROR_LOGGING = False
ERROR_ON_COPY = False
ARRAY_SIZE_CHECKING = True
STORE_POINTERS = True
WARN_ON_FORMAT_UNAVAILABLE = False
FORWARD_COMPATIBLE_ONLY = False
SIZE_1_ARRAY_UNPACK = True
USE_ACCELERATE = True
CONTEXT_CHECKING = False
ERROR_DEBUG_OUTPUT = True
FULL_LOGGING = False
ALLOW_NUMPY_SCALARS = False
UNSIGNED_BYTE_IMAGES_AS_STRING = True
MODULE_ANNOTATIONS = False
TYPE_ANNOTATIONS = False

FLAGS = ("ERROR_CHECKING", "ERROR_LOGGING", "ERROR_ON_COPY", "ARRAY_SIZE_CHECKING", "STORE_POINTERS",
         "WARN_ON_FORMAT_UNAVAILABLE", "FORWARD_COMPATIBLE_ONLY", "SIZE_1_ARRAY_UNPACK", "USE_ACCELERATE",
         "CONTEXT_CHECKING", "ERROR_DEBUG_OUTPUT", "FULL_LOGGING", "ALLOW_NUMPY_SCALARS",
         "UNSIGNED_BYTE_IMAGES_AS_STRING", "MODULE_ANNOTATIONS", "TYPE_ANNOTATIONS")


def flags():
    """The flags' values now (for glenv.compat to restore after a program ran)."""
    return {name: getattr(sys.modules[__name__], name) for name in FLAGS}


def restore_flags(saved):
    module = sys.modules[__name__]
    for name, value in saved.items():
        setattr(module, name, value)


class _Package(types.ModuleType):
    @property
    def ERROR_CHECKING(self):
        return _gl.error_checking

    @ERROR_CHECKING.setter
    def ERROR_CHECKING(self, value):
        _gl.error_checking = bool(value)


sys.modules[__name__].__class__ = _Package
