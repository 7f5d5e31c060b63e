"""PyOpenGL's import surface (glenv.compat, glenv/gl/extensions.py, glenv.pyopengl) and call
conventions (glenv/gl/_entry.py's helpers), on glenv; the GL values against Mesa where Mesa
defines them."""
import ctypes
import sys
import textwrap

import numpy as np
import pytest

import glenv
import glenv.compat
from glenv.errors import NullFunctionError


def _run(source):
    namespace = {}
    with glenv.compat.pyopengl_modules():
        exec(textwrap.dedent(source), namespace)
    return namespace


def test_every_import_form_of_real_programs_resolves():
    ns = _run("""
        import OpenGL
        OpenGL.ERROR_ON_COPY = True
        from OpenGL.GL import *
        from OpenGL.GLU import *
        from OpenGL.GLUT import *
        from OpenGL.GLUT.freeglut import *
        from OpenGL.GL.ARB.multitexture import *
        from OpenGL.GL.ARB.vertex_buffer_object import *
        from OpenGL.GL.EXT.texture_filter_anisotropic import GL_TEXTURE_MAX_ANISOTROPY_EXT
        from OpenGL.GL.ARB.shader_objects import *
        from OpenGL.GL.EXT.fog_coord import *
        from OpenGL.GL import shaders
        from OpenGL.GL.shaders import *
        import OpenGL.GL.VERSION.GL_1_5 as gl15
        from OpenGL._bytes import as_8_bit, bytes, unicode
        from OpenGL.constants import GLfloat
        from OpenGL.arrays import vbo, ArrayDatatype, GLfloatArray
        from OpenGL.error import GLError, NullFunctionError
        from OpenGL.raw.GL._types import GLfloat_3
        from OpenGL.raw.GL.VERSION.GL_1_1 import glBindTexture
        from OpenGL.extensions import hasGLExtension
        version = OpenGL.__version__
    """)
    import glenv.gl as gl

    assert ns["glActiveTextureARB"] is gl.glActiveTexture and ns["GL_TEXTURE0_ARB"] == gl.GL_TEXTURE0
    assert ns["glInitMultitextureARB"]() is True and ns["glInitVertexBufferObjectARB"]() is True
    assert ns["glBindBufferARB"] is gl.glBindBuffer and ns["GL_ARRAY_BUFFER_ARB"] == gl.GL_ARRAY_BUFFER
    assert ns["GL_TEXTURE_MAX_ANISOTROPY_EXT"] == 0x84FE
    assert ns["gl15"].glInitGl15VERSION() is True and ns["gl15"].glGenBuffers is gl.glGenBuffers
    assert ns["as_8_bit"]("abc") == b"abc" and ns["as_8_bit"](b"x") == b"x" and ns["as_8_bit"](3) == b"3"
    assert ns["GLfloat"] is ctypes.c_float and ns["GLError"] is glenv.GLError
    assert ns["GLfloat_3"] is gl.GLfloat_3 and ns["glBindTexture"] is gl.glBindTexture
    assert ns["hasGLExtension"](b"GL_ARB_multitexture") and ns["hasGLExtension"]("GL_ARB_shader_objects")
    assert not ns["hasGLExtension"]("GL_ARB_geometry_shader4")
    assert ns["hasGLExtension"]("GL_VERSION_2_0") and not ns["hasGLExtension"]("GL_VERSION_2_1")
    assert ns["version"].startswith("3.1")
    # what glenv does not emulate imports, tests false and says what is missing when called
    assert ns["glInitFogCoordEXT"]() is True and ns["glFogCoordfEXT"] is gl.glFogCoordf
    # GLSL is emulated (glenv.glsl): the ARB object forms and OpenGL.GL.shaders are the real ones
    assert ns["glInitShaderObjectsARB"]() is True and ns["glCreateShaderObjectARB"] is gl.glCreateShaderObjectARB
    assert ns["glShaderSourceARB"] is gl.glShaderSource and ns["compileShader"] is gl.shaders.compileShader


def test_one_module_under_both_names_and_everything_restored():
    import glenv.gl as gl

    before = {name: module for name, module in sys.modules.items() if name.split(".")[0] == "OpenGL"}
    with glenv.compat.pyopengl_modules():
        import OpenGL
        import OpenGL.GL.ARB.multitexture as multitexture

        OpenGL.ERROR_CHECKING = False  # PyOpenGL's flag is glenv.gl's
        assert gl.error_checking is False
        assert multitexture is sys.modules["glenv.gl.ARB.multitexture"]
        assert "OpenGL.GL._entry" not in sys.modules  # no second copy of the machinery
    assert gl.error_checking is True
    assert {name: module for name, module in sys.modules.items() if name.split(".")[0] == "OpenGL"} == before


def test_extension_table_is_honest():
    import glenv.gl as gl
    from glenv.gl import extensions

    for extension in extensions.EMULATED:
        namespace = extensions.extension_namespace(gl, extension)
        nulls = [name for name, value in namespace.items() if isinstance(value, gl._entry.NullFunction)]
        assert not nulls, f"{extension} is listed as emulated but lacks {nulls}"
    for extension in extensions.MISSING:
        assert extension not in extensions.EMULATED
    assert set(extensions.extension_string().decode().split()) == set(extensions.EMULATED)


def test_functions_no_chapter_has_are_null_functions():
    import glenv.gl as gl

    assert not gl.glGenQueries and not gl.glBeginQuery  # GL 1.5's occlusion queries: not emulated
    with pytest.raises(NullFunctionError, match="glGenQueries"):
        gl.glGenQueries(1)
    assert gl.glIndexf and gl.glDrawBuffers  # kept as state (gl/drawbuffer.py)
    assert gl.glBegin and callable(gl.glBegin) and gl.glCreateShader  # GLSL is a chapter (gl/shader.py)


def test_array_handlers():
    from glenv.pyopengl import arrays

    a = arrays.GLfloatArray.asArray([[1, 2, 3], [4, 5, 6]])
    assert a.dtype == np.float32 and a.shape == (2, 3)
    assert arrays.ArrayDatatype.arrayByteCount(a) == 24 and arrays.GLuintArray.zeros((4,)).dtype == np.uint32
    assert arrays.ArrayDatatype.arrayToGLType(a) == 0x1406 and arrays.ArrayDatatype.dataPointer(a) == a.ctypes.data
    c = (ctypes.c_int * 3)(1, 2, 3)
    assert arrays.GLintArray.asArray(c).tolist() == [1, 2, 3]


def test_output_arrays(glenv_ctx):
    import glenv.gl as gl

    sizes = gl.GLfloat_2()
    assert gl.glGetFloatv(gl.GL_LINE_WIDTH_RANGE, sizes) is sizes and list(sizes) == [1.0, 255.0]
    viewport = np.zeros(4, np.int32)
    assert gl.glGetIntegerv(gl.GL_VIEWPORT, viewport) is viewport and viewport.tolist() == [0, 0, 192, 160]
    matrix = (gl.GLfloat * 16)()
    gl.glTranslatef(1, 2, 3)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX, matrix)
    assert list(matrix)[12:15] == [1.0, 2.0, 3.0]
    gl.glClearColor(1.0, 0.5, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    pixels = np.zeros((2, 2, 4), np.uint8)
    assert gl.glReadPixels(0, 0, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels) is pixels
    assert pixels[1, 1].tolist() == [255, 128, 0, 255]
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(8)))
    texels = (gl.GLubyte * 8)()
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, texels)
    assert list(texels) == list(range(8))
    light = [0.0] * 4
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, light) == [1.0, 1.0, 1.0, 1.0]
    gl.error_checking = False
    try:  # a kept error leaves the output alone
        out = np.full(2, 7.0)
        assert gl.glGetFloatv(0x1234, out) is out and out.tolist() == [7.0, 7.0]
        assert gl.glGetError() == gl.GL_INVALID_ENUM
    finally:
        gl.error_checking = True


def test_short_vectors_take_gl_defaults(glenv_ctx):
    import glenv.gl as gl

    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.7, 0.7, 0.7))
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT).tolist() == pytest.approx([0.7, 0.7, 0.7, 1.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, gl.GLfloat_3(0.5, 0.5, 0.5))
    assert gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE).tolist() == [0.5, 0.5, 0.5, 1.0]
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0))
    assert gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR).tolist() == [1.0, 1.0, 1.0, 1.0]
    gl.glFogfv(gl.GL_FOG_COLOR, (1.0, 0.5, 0.25))
    assert gl.glGetFloatv(gl.GL_FOG_COLOR).tolist() == [1.0, 0.5, 0.25, 0.0]
    gl.glTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE, (2.0, 3.0))
    assert gl.glGetTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE).tolist() == [2.0, 3.0, 0.0, 0.0]
    with pytest.raises(TypeError):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, ())


def test_typed_pointer_variants(glenv_ctx):
    import glenv.gl as gl

    gl.glVertexPointerd(np.zeros((4, 3)))
    assert (gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_TYPE), gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE)) == (gl.GL_DOUBLE, 3)
    gl.glColorPointerub(np.zeros((4, 4)))
    assert gl.glGetIntegerv(gl.GL_COLOR_ARRAY_TYPE) == gl.GL_UNSIGNED_BYTE
    assert gl.glGetIntegerv(gl.GL_COLOR_ARRAY_SIZE) == 4
    gl.glNormalPointerb(np.zeros((4, 3)))
    assert gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE) == gl.GL_BYTE
    gl.glTexCoordPointers(np.zeros((4, 2)))
    assert (gl.glGetIntegerv(gl.GL_TEXTURE_COORD_ARRAY_TYPE), gl.glGetIntegerv(gl.GL_TEXTURE_COORD_ARRAY_SIZE)) == (
        gl.GL_SHORT, 2)


MESA_VALUES = '''
import numpy as np
from OpenGL.GL import *

def draw():
    glMatrixMode(GL_MODELVIEW)
    glLoadTransposeMatrixf([1, 0, 0, 5,  0, 1, 0, 6,  0, 0, 1, 7,  0, 0, 0, 1])
    glMultTransposeMatrixd([2, 0, 0, 0,  0, 2, 0, 0,  0, 0, 2, 0,  0, 0, 0, 1])
    record("modelview", [float(v) for v in np.ravel(glGetFloatv(GL_MODELVIEW_MATRIX))])
    record("transpose", [float(v) for v in np.ravel(glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX))])
    record("max-anisotropy", float(glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY)))
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 0.5)
    record("anisotropy-below-one", int(glGetError()))
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 100.0)
    record("anisotropy", float(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY)))
    glDrawRangeElements(GL_TRIANGLES, 3, 1, 3, GL_UNSIGNED_BYTE, np.zeros(3, np.uint8))
    record("range-end-before-start", int(glGetError()))
    record("version", glGetString(GL_VERSION).split()[0][:3] >= b"1.5")
    record("granularity", [round(float(glGetFloatv(p)), 6) for p in (GL_LINE_WIDTH_GRANULARITY, GL_POINT_SIZE_GRANULARITY)])
'''


def test_new_entry_points_agree_with_mesa(oracle):
    from glenv import oracle as O

    mesa = O.compare_programs(MESA_VALUES, 8, 8, error_checking=False).assert_same_records()
    assert mesa["modelview"][12:15] == [5.0, 6.0, 7.0] and mesa["anisotropy-below-one"] == 0x501


def test_glenv_run_runs_a_shader_program(tmp_path, capsys):
    from glenv import cli

    program = tmp_path / "shader_program.py"
    program.write_text(textwrap.dedent("""
        import sys
        from OpenGL.GL import *
        from OpenGL.GLUT import *
        from OpenGL.GL import shaders

        def display():
            glUseProgram(shaders.compileProgram(
                shaders.compileShader("void main() { gl_FragColor = vec4(1.0, 0.5, 0.0, 1.0); }", GL_FRAGMENT_SHADER)))
            glRectf(-1, -1, 1, 1)
            glutSwapBuffers()

        glutInit(sys.argv)
        glutCreateWindow(b"shaders")
        glutDisplayFunc(display)
        glutMainLoop()
    """))
    out = tmp_path / "frame.png"
    assert cli.main(["run", str(program), "--size", "32x24", "-o", str(out)]) == 0
    from glenv.imagediff import load_png
    assert tuple(load_png(out)[12, 16][:3]) == (255, 128, 0)
