"""PyOpenGL module names resolved to glenv's, for running unmodified PyOpenGL programs.

While `pyopengl_modules()` is active, every `OpenGL…` import a program makes resolves to
the glenv module standing in for it: `OpenGL` → glenv.pyopengl (flags, error, constants,
_bytes, arrays, arrays.vbo), `OpenGL.GL` → glenv.gl (with its ARB/EXT/SGIS/VERSION
extension modules and shaders), `OpenGL.GLU` → glenv.glu, `OpenGL.GLE` → glenv.gle, `OpenGL.GLUT` → glenv.glut. One
finder on sys.meta_path does the mapping, so any depth of submodule resolves to the one glenv
module (never a second copy under the OpenGL name).
"""
import contextlib
import importlib
import importlib.abc
import importlib.util
import sys

# PyOpenGL module -> glenv module; the longest matching prefix maps a submodule too
_ALIASES = {
    "OpenGL": "glenv.pyopengl",
    "OpenGL.GL": "glenv.gl",
    "OpenGL.GLU": "glenv.glu",
    "OpenGL.GLE": "glenv.gle",
    "OpenGL.GLUT": "glenv.glut",
    "OpenGL.GLUT.freeglut": "glenv.glut",  # freeglut's additions live in glenv.glut itself
    "OpenGL.raw.GL": "glenv.gl",
    "OpenGL.raw.GL._types": "glenv.pyopengl.constants",
    "OpenGL.raw.GLU": "glenv.glu",
    "OpenGL.raw.GLUT": "glenv.glut",
}
# imported when the mapping starts, as before (a program's first import costs nothing more)
# (and `from OpenGL import GLE` needs GLE imported: the from-list looks below glenv.pyopengl)
_EAGER = ("OpenGL", "OpenGL.GL", "OpenGL.GLU", "OpenGL.GLE", "OpenGL.GLUT")


def glenv_name(name):
    """The glenv module standing in for the PyOpenGL module `name`, or None."""
    if name in _ALIASES:
        return _ALIASES[name]
    prefix = name
    while "." in prefix:
        prefix = prefix.rsplit(".", 1)[0]
        if prefix in _ALIASES:
            return _ALIASES[prefix] + name[len(prefix):]
    return None


class _Alias(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds `OpenGL…` names and loads them as the glenv module already imported."""

    def find_spec(self, fullname, path=None, target=None):
        target_name = glenv_name(fullname)
        if target_name is None:
            return None
        try:
            module = importlib.import_module(target_name)
        except ModuleNotFoundError as exc:
            if exc.name == target_name:  # no such glenv module: the program's import fails as usual
                return None
            raise
        return importlib.util.spec_from_loader(fullname, self, origin=getattr(module, "__file__", None),
                                               is_package=hasattr(module, "__path__"))

    def create_module(self, spec):
        return importlib.import_module(glenv_name(spec.name))

    def exec_module(self, module):
        pass  # already executed under its glenv name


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
    """While active, `import OpenGL.GL` (and every other PyOpenGL module a program imports)
    gives glenv's modules; afterwards sys.modules, the finder, PyOpenGL's flags and
    glenv.gl.error_checking are as they were."""
    from . import gl, glut
    from . import pyopengl

    saved = {name: module for name, module in sys.modules.items() if name == "OpenGL" or name.startswith("OpenGL.")}
    flags = pyopengl.flags()
    added_path = not hasattr(glut, "__path__")
    if added_path:
        glut.__path__ = []  # so that OpenGL.GLUT.freeglut can be imported below it
    finder = _Alias()
    for name in saved:
        del sys.modules[name]
    sys.meta_path.insert(0, finder)
    try:
        for name in _EAGER:
            importlib.import_module(name)
        yield
    finally:
        sys.meta_path.remove(finder)
        for name in [name for name in sys.modules if name == "OpenGL" or name.startswith("OpenGL.")]:
            del sys.modules[name]
        sys.modules.update(saved)
        pyopengl.restore_flags(flags)  # ERROR_CHECKING among them: glenv.gl.error_checking too
        if added_path:
            del glut.__path__
