"""glenv: OpenGL fixed-function texturing and environment mapping on headless moderngl."""
from .errors import ContextError, GLError

__version__ = "0.1.0"
__all__ = ["Context", "ContextError", "GLError", "__version__", "current_context"]


def __getattr__(name):
    # Context pulls in moderngl; importing glenv alone must work without any GL library.
    if name in ("Context", "current_context"):
        from . import context

        return getattr(context, name)
    raise AttributeError(f"module 'glenv' has no attribute {name!r}")
