"""PyOpenGL module names resolved to glenv's, for running unmodified PyOpenGL programs."""
import contextlib
import importlib
import sys
import types

_ALIASES = {"GL": "glenv.gl", "GLU": "glenv.glu", "GLUT": "glenv.glut"}


@contextlib.contextmanager
def pyopengl_modules():
    """While active, `import OpenGL.GL` (and GLU, GLUT, `from OpenGL import GL`) give glenv's
    modules; sys.modules is restored afterwards."""
    names = ["OpenGL"] + [f"OpenGL.{name}" for name in _ALIASES]
    saved = {name: sys.modules.get(name) for name in names}
    package = types.ModuleType("OpenGL", "glenv standing in for PyOpenGL")
    package.__path__ = []  # a package, so `import OpenGL.GL` resolves through sys.modules
    try:
        sys.modules["OpenGL"] = package
        for name, target in _ALIASES.items():
            module = importlib.import_module(target)
            setattr(package, name, module)
            sys.modules[f"OpenGL.{name}"] = module
        yield
    finally:
        for name, module in saved.items():
            if module is None:
                sys.modules.pop(name, None)
            else:
                sys.modules[name] = module
