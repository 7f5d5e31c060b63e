"""GLError: the exception every GL entry point raises, shaped like PyOpenGL's (OpenGL.error)."""
from . import enums

_DESCRIPTIONS = {
    enums.GL_INVALID_ENUM: "invalid enumerant",
    enums.GL_INVALID_VALUE: "invalid value",
    enums.GL_INVALID_OPERATION: "invalid operation",
    enums.GL_STACK_OVERFLOW: "stack overflow",
    enums.GL_STACK_UNDERFLOW: "stack underflow",
    enums.GL_OUT_OF_MEMORY: "out of memory",
    enums.GL_INVALID_FRAMEBUFFER_OPERATION: "invalid framebuffer operation",
}

ERROR_NAMES = {
    enums.GL_INVALID_ENUM: "GL_INVALID_ENUM",
    enums.GL_INVALID_VALUE: "GL_INVALID_VALUE",
    enums.GL_INVALID_OPERATION: "GL_INVALID_OPERATION",
    enums.GL_STACK_OVERFLOW: "GL_STACK_OVERFLOW",
    enums.GL_STACK_UNDERFLOW: "GL_STACK_UNDERFLOW",
    enums.GL_OUT_OF_MEMORY: "GL_OUT_OF_MEMORY",
    enums.GL_INVALID_FRAMEBUFFER_OPERATION: "GL_INVALID_FRAMEBUFFER_OPERATION",
}


class Error(Exception):
    """The base of glenv's GL exceptions, as PyOpenGL's OpenGL.error.Error."""


class GLError(Error):
    """A GL error. `.err` is the GL code (as glGetError would give), like PyOpenGL's GLError."""

    def __init__(self, err, function="", message=""):
        self.err = err
        self.function = function
        self.message = message
        self.description = _DESCRIPTIONS.get(err, "unknown error").encode()
        self.baseOperation = function
        super().__init__(f"{function}: {ERROR_NAMES.get(err, hex(err))}: {message}")


class NullFunctionError(Error, NotImplementedError):
    """A GL entry point glenv does not emulate was called (PyOpenGL raises this for a function
    the driver lacks); the message names the missing feature."""


class GLUError(Error, ValueError):
    """A GLU error, as PyOpenGL's OpenGL.error.GLUError (glenv's NURBS raise it for a bad order,
    knot sequence or control array, as PyOpenGL's do)."""


class GLUTError(Error):
    """A GLUT error, as PyOpenGL's OpenGL.error.GLUTError."""


class ContextError(RuntimeError):
    """No usable GL context: none current, closed, owned by another thread, or no backend."""
