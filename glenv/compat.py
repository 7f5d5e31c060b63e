"""PyOpenGL module names resolved to glenv's, for running unmodified PyOpenGL programs."""
import contextlib
import importlib
import sys
import types

_ALIASES = {"GL": "glenv.gl", "GLU": "glenv.glu", "GLUT": "glenv.glut"}
# submodules a program imports by their PyOpenGL path (never loaded a second time under it)
_SUBMODULES = {"GL.shaders": "glenv.gl.shaders"}


@contextlib.contextmanager
def mapped_modules(mapping):
    """The sys.modules entries of `mapping` while active; the previous entries restored after."""
    saved = {name: sys.modules.get(name) for name in mapping}
    try:
        sys.modules.update(mapping)
        yield
    finally:
        for name, module in saved.items():
            if module is None:
                sys.modules.pop(name, None)
            else:
                sys.modules[name] = module


@contextlib.contextmanager
def pyopengl_modules():
    """While active, `import OpenGL.GL` (and GLU, GLUT, `from OpenGL import GL`) give glenv's
    modules; sys.modules is restored afterwards."""
    package = types.ModuleType("OpenGL", "glenv standing in for PyOpenGL")
    package.__path__ = []  # a package, so `import OpenGL.GL` resolves through sys.modules
    mapping = {"OpenGL": package}
    for name, target in _ALIASES.items():
        module = importlib.import_module(target)
        setattr(package, name, module)
        mapping[f"OpenGL.{name}"] = module
    for name, target in _SUBMODULES.items():
        mapping[f"OpenGL.{name}"] = importlib.import_module(target)
    with mapped_modules(mapping):
        yield
