"""glenv.compat: PyOpenGL's module names map to glenv's inside the context manager only."""
import sys

import glenv.compat


def test_every_import_spelling_resolves_to_glenv():
    with glenv.compat.pyopengl_modules():
        from OpenGL import GL
        import OpenGL.GLU as GLU
        namespace = {}
        exec("from OpenGL.GLUT import *", namespace)
        assert GL.__name__ == "glenv.gl"
        assert GLU.__name__ == "glenv.glu"
        assert namespace["glutSolidTeapot"].__module__.startswith("glenv.")


def test_sys_modules_restored_after():
    before = {name: sys.modules.get(name) for name in ("OpenGL", "OpenGL.GL")}
    with glenv.compat.pyopengl_modules():
        assert sys.modules["OpenGL.GL"].__name__ == "glenv.gl"
    assert {name: sys.modules.get(name) for name in ("OpenGL", "OpenGL.GL")} == before
