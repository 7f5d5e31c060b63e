"""`OpenGL.constants`: PyOpenGL's ctypes GL types (GLfloat, GLfloat_3…) and type constants."""
from ..enums import (GL_BYTE, GL_DOUBLE, GL_FALSE, GL_FLOAT, GL_INT, GL_SHORT, GL_TRUE,  # noqa: F401
                     GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT)
from ..gl import _entry
from ._bytes import as_8_bit, bytes, long  # noqa: F401

globals().update((name, getattr(_entry, name)) for name in _entry.CTYPES)
