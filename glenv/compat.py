"""PyOpenGL module names resolved to glenv's, for running unmodified PyOpenGL programs."""
import contextlib
import importlib
import sys

_ALIASES = {"OpenGL.GL": "glenv.gl", "OpenGL.GLU": "glenv.glu", "OpenGL.GLUT": "glenv.glut"}


@contextlib.contextmanager
def pyopengl_modules():
    """While active, `import OpenGL.GL` (and GLU, GLUT) gives glenv's modules; restored after."""
    import glenv

    saved = {name: sys.modules.get(name) for name in ["OpenGL", *_ALIASES]}
    try:
        sys.modules["OpenGL"] = glenv
        for alias, target in _ALIASES.items():
            sys.modules[alias] = importlib.import_module(target)
        yield
    finally:
        for name, module in saved.items():
            if module is None:
                sys.modules.pop(name, None)
            else:
                sys.modules[name] = module
