"""glenv.gl as a package (one module per GL chapter): its flat namespace, the one
error_checking flag, and the layering rules (no import cycle, state below the API layer)."""
import ast
import pathlib

import pytest

import glenv
import glenv.enums

ROOT = pathlib.Path(glenv.__file__).parent

# The public names of glenv.gl before it became a package (besides glenv.enums' constants,
# which it exports too): `from glenv.gl import *` must keep exporting every one. Not numpy's `np`
# (as PyOpenGL's GL: importing glenv.gl loads no numpy, tests/test_startup.py).
EXPORTS_BEFORE_PACKAGE = """
    BASE_FORMATS Batch COMBINE_DEFAULTS COMBINE_ORDER CUBE_FACES ClientArray DrawOp E GLENV_TEXGEN_HINT
    GLError GLOBAL_CAPS GLbitfield GLboolean GLbyte GLchar GLclampd GLclampf GLdouble GLenum GLfloat
    GLint GLshort GLsizei GLubyte GLuint GLushort GLvoid INHERIT_COLOR INHERIT_NORMAL INHERIT_TEXCOORD
    Immediate LevelImage ListCompiler M MAG_FILTERS MAX_3D_LEVELS MAX_ATTRIB_DEPTH
    MAX_CLIENT_ATTRIB_DEPTH MAX_LIGHTS MAX_LIST_NESTING MAX_SIZE MAX_TEXTURE_LEVELS MAX_TEXTURE_SIZE
    MAX_TEXTURE_UNITS MIN_FILTERS UNIT_CAPS WRAP_MODES combine_state ctypes current decode_pixels
    error_checking expand functools glActiveTexture glAlphaFunc glAreTexturesResident glArrayElement
    glBegin glBindTexture glBlendFunc glCallList glCallLists glClear glClearColor glClearDepth
    glClearDepthf glClearStencil glClientActiveTexture glColor glColor3b glColor3bv glColor3d glColor3dv
    glColor3f glColor3fv glColor3i glColor3iv glColor3s glColor3sv glColor3ub glColor3ubv glColor3ui
    glColor3uiv glColor3us glColor3usv glColor4b glColor4bv glColor4d glColor4dv glColor4f glColor4fv
    glColor4i glColor4iv glColor4s glColor4sv glColor4ub glColor4ubv glColor4ui glColor4uiv glColor4us
    glColor4usv glColorMask glColorMaterial glColorPointer glColorPointerd glColorPointerf
    glCopyTexImage1D glCopyTexImage2D glCopyTexSubImage1D glCopyTexSubImage2D glCullFace glDeleteLists
    glDeleteTextures glDepthFunc glDepthMask glDepthRange glDepthRanged glDisable glDisableClientState
    glDrawArrays glDrawElements glDrawElementsub glDrawElementsui glDrawElementsus glEnable
    glEnableClientState glEnd glEndList glFinish glFlush glFog glFogf glFogfv glFogi glFogiv glFogv
    glFrontFace glFrustum glGenLists glGenTextures glGetBoolean glGetBooleanv glGetDouble glGetDoublev
    glGetError glGetFloat glGetFloatv glGetInteger glGetIntegerv glGetLightfv glGetLightiv
    glGetMaterialfv glGetMaterialiv glGetString glGetTexEnvf glGetTexEnvfv glGetTexEnvi glGetTexEnviv
    glGetTexGendv glGetTexGenfv glGetTexGeniv glGetTexImage glGetTexLevelParameterf
    glGetTexLevelParameterfv glGetTexLevelParameteri glGetTexLevelParameteriv glGetTexParameterfv
    glGetTexParameteriv glHint glInterleavedArrays glIsEnabled glIsList glIsTexture glLight glLightModel
    glLightModelf glLightModelfv glLightModeli glLightModeliv glLightf glLightfv glLighti glLightiv
    glLineWidth glListBase glLoadIdentity glLoadMatrix glLoadMatrixd glLoadMatrixf glMaterial
    glMaterialf glMaterialfv glMateriali glMaterialiv glMatrixMode glMultMatrix glMultMatrixd
    glMultMatrixf glMultiTexCoord1d glMultiTexCoord1f glMultiTexCoord2d glMultiTexCoord2dv
    glMultiTexCoord2f glMultiTexCoord2fv glMultiTexCoord3d glMultiTexCoord3dv glMultiTexCoord3f
    glMultiTexCoord3fv glMultiTexCoord4d glMultiTexCoord4dv glMultiTexCoord4f glMultiTexCoord4fv
    glNewList glNormal glNormal3b glNormal3bv glNormal3d glNormal3dv glNormal3f glNormal3fv glNormal3i
    glNormal3iv glNormal3s glNormal3sv glNormalPointer glNormalPointerd glNormalPointerf glOrtho
    glPixelStore glPixelStoref glPixelStorei glPointSize glPolygonMode glPolygonOffset glPopAttrib
    glPopMatrix glPrioritizeTextures glPushAttrib glPushMatrix glReadPixels glReadPixelsf glReadPixelsub
    glRect glRectd glRectdv glRectf glRectfv glRecti glRectiv glRects glRectsv glRotate glRotated
    glRotatef glScale glScaled glScalef glScissor glShadeModel glStencilFunc glStencilMask glStencilOp
    glTexCoord glTexCoord1d glTexCoord1dv glTexCoord1f glTexCoord1fv glTexCoord1i glTexCoord1s
    glTexCoord2d glTexCoord2dv glTexCoord2f glTexCoord2fv glTexCoord2i glTexCoord2iv glTexCoord2s
    glTexCoord3d glTexCoord3dv glTexCoord3f glTexCoord3fv glTexCoord3i glTexCoord3iv glTexCoord3s
    glTexCoord4d glTexCoord4dv glTexCoord4f glTexCoord4fv glTexCoord4i glTexCoord4iv glTexCoord4s
    glTexCoordPointer glTexCoordPointerd glTexCoordPointerf glTexEnv glTexEnvf glTexEnvfv glTexEnvi
    glTexEnviv glTexGen glTexGend glTexGendv glTexGenf glTexGenfv glTexGeni glTexGeniv glTexImage1D
    glTexImage2D glTexImage3D glTexParameter glTexParameterf glTexParameterfv glTexParameteri
    glTexParameteriv glTexSubImage1D glTexSubImage2D glTexSubImage3D glTranslate glTranslated
    glTranslatef glVertex glVertex2d glVertex2dv glVertex2f glVertex2fv glVertex2i glVertex2iv
    glVertex2s glVertex2sv glVertex3d glVertex3dv glVertex3f glVertex3fv glVertex3i glVertex3iv
    glVertex3s glVertex3sv glVertex4d glVertex4dv glVertex4f glVertex4fv glVertex4i glVertex4iv
    glVertex4s glVertex4sv glVertexPointer glVertexPointerd glVertexPointerf glViewport math
    pop_attrib push_attrib safe_inverse sys texture_query
""".split()

CHAPTERS = ("enable", "matrix", "raster", "immediate", "lighting", "arrays", "buffers", "lists", "query", "pixels",
            "texture", "texenv", "texgen", "datatypes", "extensions")


def _star(module="glenv.gl"):
    namespace = {}
    exec(f"from {module} import *", namespace)
    return namespace


def test_star_import_exports_every_name_it_did_before_the_package():
    namespace = _star()
    enums = [n for n in dir(glenv.enums) if not n.startswith("_")]
    missing = [n for n in EXPORTS_BEFORE_PACKAGE + enums if n not in namespace]
    assert not missing, f"no longer exported: {missing[:20]}"


def test_star_import_leaves_the_chapter_modules_out():
    import glenv.gl as gl

    namespace = _star()
    for chapter in CHAPTERS:
        assert getattr(gl, chapter).__name__ == f"glenv.gl.{chapter}"  # importable as a module
        assert chapter not in namespace  # but a program's own `texture` or `lists` is left alone


def test_each_entry_point_lives_in_its_chapter():
    import glenv.gl as gl

    where = {"glTexGeni": "texgen", "glTexEnvi": "texenv", "glBindTexture": "texture",
             "glPixelStorei": "pixels", "glReadPixels": "pixels", "glGetFloatv": "query",
             "glIsEnabled": "query", "glGetError": "query", "glNewList": "lists", "glDrawArrays": "arrays",
             "glLightfv": "lighting", "glBegin": "immediate", "glRectf": "immediate", "glClear": "raster",
             "glPushAttrib": "raster", "glRotatef": "matrix", "glEnable": "enable", "glBindBuffer": "buffers"}
    for name, chapter in where.items():
        assert getattr(gl, name).__module__ == f"glenv.gl.{chapter}", name


def test_error_checking_is_one_flag_read_and_written_through_the_package():
    import glenv.gl as gl
    from glenv.gl import _entry

    assert gl.error_checking is True and _entry.error_checking is True
    try:
        gl.error_checking = False
        assert _entry.error_checking is False and gl.error_checking is False
        _entry.error_checking = True
        assert gl.error_checking is True  # the package reads the flag the chapters use
    finally:
        gl.error_checking = True


def test_error_checking_false_keeps_the_error_for_glgeterror(glenv_ctx):
    import glenv.gl as gl

    gl.error_checking = False
    try:
        assert gl.glEnable(0x1234) is None  # no exception: the error waits for glGetError
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, 0x1234)  # a chapter's error is kept the same way
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        assert gl.glGetError() == gl.GL_NO_ERROR
    finally:
        gl.error_checking = True
    with pytest.raises(glenv.GLError) as info:
        gl.glEnable(0x1234)
    assert info.value.err == gl.GL_INVALID_ENUM


def _imports(path):
    """The glenv modules a file imports (module-level and function-level alike)."""
    tree = ast.parse(path.read_text())
    package = ".".join(("glenv",) + path.relative_to(ROOT).parent.parts)
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
            target = (f"{base}.{node.module}" if node.module else base) if node.level else (node.module or "")
            found.add(target)
            found.update(f"{target}.{alias.name}" for alias in node.names)
        elif isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
    return found


@pytest.mark.parametrize("module", ["state.py", "shadergen.py", "renderer.py", "context.py", "geometry.py",
                                    "lists.py", "texture.py", "matrix.py"])
def test_the_layers_below_the_api_never_import_it(module):
    bad = sorted(name for name in _imports(ROOT / module) if name == "glenv.gl" or name.startswith("glenv.gl.")
                 or name in ("glenv.gltex",))
    assert not bad, f"{module} imports the GL API layer: {bad}"


def test_commands_never_import_the_cli():
    for path in ROOT.glob("*.py"):
        if path.name != "cli.py":
            assert "glenv.cli" not in _imports(path), path.name
