"""`OpenGL.error`: PyOpenGL's exception classes; GLError is glenv's own (`.err` is the GL code)."""
from ..errors import Error, GLError, GLUError, GLUTError, NullFunctionError  # noqa: F401


class NoContext(Error):
    """A GL call without a current context (glenv raises glenv.ContextError)."""


class CopyError(Error):
    """PyOpenGL's ERROR_ON_COPY refusal (glenv never raises it)."""


GLerror, GLUerror, GLUTerror = GLError, GLUError, GLUTError
