"""Bad input: the GL error code is Mesa's, and the failed call leaves the state as it was.

Each case is (setup, bad call, expected code). It runs on Mesa and on glenv twice:
- error_checking=False: the program reads glGetError() itself, as a C program would;
- error_checking=True: the call raises (PyOpenGL's GLError on Mesa, glenv.GLError here),
  and the program records the exception's `.err`.
Both times a broad snapshot of glGet state is taken before and after the bad call: the two
sides' records must be equal, and on glenv the snapshot after equals the one before.
"""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O


pytestmark = pytest.mark.usefixtures("needs_oracle")


HEADER = '''
import numpy as np
from OpenGL.GL import *

PNAMES = [GL_MATRIX_MODE, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_MODELVIEW_STACK_DEPTH,
          GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH, GL_ATTRIB_STACK_DEPTH, GL_DEPTH_FUNC,
          GL_BLEND_SRC, GL_BLEND_DST, GL_STENCIL_FUNC, GL_STENCIL_REF, GL_STENCIL_FAIL, GL_STENCIL_PASS_DEPTH_FAIL,
          GL_SHADE_MODEL, GL_POLYGON_MODE, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_FOG_MODE, GL_FOG_DENSITY,
          GL_VIEWPORT, GL_SCISSOR_BOX, GL_LINE_WIDTH, GL_POINT_SIZE, GL_ALPHA_TEST_FUNC, GL_ALPHA_TEST_REF,
          GL_COLOR_MATERIAL_PARAMETER, GL_LIST_BASE, GL_FOG_HINT, GL_CURRENT_COLOR, GL_DEPTH_TEST, GL_LIGHTING,
          GL_LIGHT_MODEL_AMBIENT, GL_CURRENT_RASTER_POSITION, GL_CURRENT_RASTER_COLOR, GL_ZOOM_X, GL_RED_SCALE,
          GL_MAP_COLOR, GL_LINE_STIPPLE_PATTERN, GL_LINE_STIPPLE_REPEAT, GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX,
          GL_DRAW_BUFFER, GL_LOGIC_OP_MODE, GL_BLEND_COLOR, GL_BLEND_EQUATION_ALPHA, GL_BLEND_SRC_ALPHA,
          GL_STENCIL_BACK_REF, GL_STENCIL_BACK_FAIL, GL_LIGHT_MODEL_COLOR_CONTROL,
          GL_EDGE_FLAG]

def snap(tag):
    state = [np.asarray(glGetFloatv(p), dtype=np.float64).ravel() for p in PNAMES]
    state.append(np.asarray(glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF), dtype=np.float64).ravel())
    state.append(np.asarray(glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT), dtype=np.float64).ravel())
    state.append(np.asarray(glGetMaterialfv(GL_FRONT, GL_SHININESS), dtype=np.float64).ravel())
    record(tag, np.concatenate(state))

DATA = np.zeros((4, 3), np.float32)
'''

INVALID_ENUM, INVALID_VALUE, INVALID_OPERATION = 0x0500, 0x0501, 0x0502
STACK_OVERFLOW, STACK_UNDERFLOW = 0x0503, 0x0504

# (id, setup, bad call, expected GL error)
CASES = [
    ("enable-bad-cap", "", "glEnable(0x1234)", INVALID_ENUM),
    ("disable-bad-cap", "", "glDisable(GL_TRIANGLES)", INVALID_ENUM),
    ("matrix-mode", "glMatrixMode(GL_PROJECTION)", "glMatrixMode(GL_LIGHTING)", INVALID_ENUM),
    ("depth-func", "glDepthFunc(GL_GREATER)", "glDepthFunc(GL_LINE)", INVALID_ENUM),
    ("blend-func", "glBlendFunc(GL_SRC_ALPHA, GL_ONE)", "glBlendFunc(GL_ONE, GL_LESS)", INVALID_ENUM),
    ("stencil-func", "", "glStencilFunc(0x1234, 1, 0xFF)", INVALID_ENUM),
    ("stencil-op", "glStencilOp(GL_INCR, GL_KEEP, GL_KEEP)", "glStencilOp(GL_KEEP, 0x9999, GL_KEEP)", INVALID_ENUM),
    ("shade-model", "glShadeModel(GL_FLAT)", "glShadeModel(GL_LINE)", INVALID_ENUM),
    ("polygon-mode", "", "glPolygonMode(GL_FRONT_AND_BACK, GL_TRIANGLES)", INVALID_ENUM),
    ("polygon-face", "", "glPolygonMode(GL_LINE, GL_LINE)", INVALID_ENUM),
    ("cull-face", "glCullFace(GL_FRONT)", "glCullFace(GL_CW)", INVALID_ENUM),
    ("front-face", "", "glFrontFace(GL_FRONT)", INVALID_ENUM),
    ("alpha-func", "glAlphaFunc(GL_LESS, 0.5)", "glAlphaFunc(GL_LINE, 0.25)", INVALID_ENUM),
    ("fog-mode", "glFogi(GL_FOG_MODE, GL_LINEAR)", "glFogi(GL_FOG_MODE, GL_LINE)", INVALID_ENUM),
    ("fog-pname", "", "glFogf(0x1234, 1.0)", INVALID_ENUM),
    ("fog-density", "glFogf(GL_FOG_DENSITY, 0.5)", "glFogf(GL_FOG_DENSITY, -1.0)", INVALID_VALUE),
    ("hint", "", "glHint(GL_FOG_HINT, GL_LINE)", INVALID_ENUM),
    ("spot-cutoff", "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0)", "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100.0)",
     INVALID_VALUE),
    ("spot-exponent", "", "glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 200.0)", INVALID_VALUE),
    ("attenuation", "", "glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1.0)", INVALID_VALUE),
    ("light-pname", "", "glLightf(GL_LIGHT0, GL_SHININESS, 1.0)", INVALID_ENUM),
    ("light-name", "", "glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0)", INVALID_ENUM),
    ("shininess", "glMaterialf(GL_FRONT, GL_SHININESS, 10.0)", "glMaterialf(GL_FRONT, GL_SHININESS, 129.0)",
     INVALID_VALUE),
    ("material-face", "", "glMaterialf(GL_LINE, GL_SHININESS, 10.0)", INVALID_ENUM),
    ("color-material", "glColorMaterial(GL_FRONT, GL_DIFFUSE)", "glColorMaterial(GL_FRONT, GL_SHININESS)",
     INVALID_ENUM),
    ("light-model", "", "glLightModelf(0x1234, 1.0)", INVALID_ENUM),
    ("line-width", "glLineWidth(2.0)", "glLineWidth(0.0)", INVALID_VALUE),
    ("point-size", "glPointSize(3.0)", "glPointSize(-1.0)", INVALID_VALUE),
    ("viewport", "glViewport(1, 2, 30, 20)", "glViewport(0, 0, -1, 10)", INVALID_VALUE),
    ("scissor", "glScissor(1, 2, 3, 4)", "glScissor(0, 0, 5, -2)", INVALID_VALUE),
    ("frustum-near", "glTranslatef(1, 2, 3)", "glFrustum(-1, 1, -1, 1, 0.0, 10.0)", INVALID_VALUE),
    ("frustum-box", "", "glFrustum(1, 1, -1, 1, 1.0, 10.0)", INVALID_VALUE),
    ("ortho-box", "glScalef(2, 2, 2)", "glOrtho(-1, 1, 2, 2, -1, 1)", INVALID_VALUE),
    ("clear-bits", "", "glClear(0x1)", INVALID_VALUE),
    ("begin-mode", "", "glBegin(0x20)", INVALID_ENUM),
    ("end-without-begin", "", "glEnd()", INVALID_OPERATION),
    ("modelview-overflow", "for i in range(31): glPushMatrix()", "glPushMatrix()", STACK_OVERFLOW),
    ("projection-overflow", "glMatrixMode(GL_PROJECTION)\nfor i in range(31): glPushMatrix()", "glPushMatrix()",
     STACK_OVERFLOW),
    ("texture-overflow", "glMatrixMode(GL_TEXTURE)\nfor i in range(9): glPushMatrix()", "glPushMatrix()",
     STACK_OVERFLOW),
    ("modelview-underflow", "glTranslatef(1, 0, 0)", "glPopMatrix()", STACK_UNDERFLOW),
    ("projection-underflow", "glMatrixMode(GL_PROJECTION)", "glPopMatrix()", STACK_UNDERFLOW),
    ("attrib-overflow", "for i in range(16): glPushAttrib(GL_ALL_ATTRIB_BITS)", "glPushAttrib(GL_ENABLE_BIT)",
     STACK_OVERFLOW),
    ("attrib-underflow", "", "glPopAttrib()", STACK_UNDERFLOW),
    ("newlist-zero", "", "glNewList(0, GL_COMPILE)", INVALID_VALUE),
    ("newlist-mode", "", "glNewList(1, 0x1234)", INVALID_ENUM),
    ("endlist-alone", "", "glEndList()", INVALID_OPERATION),
    ("genlists-negative", "", "glGenLists(-1)", INVALID_VALUE),
    ("deletelists-negative", "", "glDeleteLists(1, -1)", INVALID_VALUE),
    ("drawarrays-mode", "glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, DATA)",
     "glDrawArrays(0x20, 0, 3)", INVALID_ENUM),
    ("drawarrays-count", "glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, DATA)",
     "glDrawArrays(GL_TRIANGLES, 0, -1)", INVALID_VALUE),
    ("drawelements-type", "glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, DATA)",
     "glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, np.zeros(3, np.float32))", INVALID_ENUM),
    ("vertexpointer-size", "", "glVertexPointer(5, GL_FLOAT, 0, DATA)", INVALID_VALUE),
    ("vertexpointer-type", "", "glVertexPointer(3, GL_UNSIGNED_BYTE, 0, DATA)", INVALID_ENUM),
    ("vertexpointer-stride", "", "glVertexPointer(3, GL_FLOAT, -4, DATA)", INVALID_VALUE),
    ("clientstate-cap", "", "glEnableClientState(GL_LIGHTING)", INVALID_ENUM),
    ("interleaved-format", "", "glInterleavedArrays(0x1234, 0, DATA)", INVALID_ENUM),
    ("bitmap-negative", "glRasterPos2f(0.1, 0.2)", "glBitmap(-1, 2, 0, 0, 5, 5, bytes(8))", INVALID_VALUE),
    ("drawpixels-negative", "glRasterPos2f(0.1, 0.2)", "glDrawPixels(2, -1, GL_RGB, GL_FLOAT, DATA)", INVALID_VALUE),
    ("drawpixels-format", "", "glDrawPixels(2, 2, 0x1234, GL_FLOAT, DATA)", INVALID_ENUM),
    ("copypixels-type", "", "glCopyPixels(0, 0, 2, 2, GL_RGB)", INVALID_ENUM),
    ("copypixels-negative", "", "glCopyPixels(0, 0, -2, 2, GL_COLOR)", INVALID_VALUE),
    ("pixeltransfer-pname", "glPixelTransferf(GL_RED_SCALE, 2.0)", "glPixelTransferf(GL_LIGHTING, 1.0)", INVALID_ENUM),
    ("pixelmap-size", "", "glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, (0.1, 0.2, 0.3))", INVALID_VALUE),
    ("pixelmap-name", "", "glPixelMapfv(GL_LIGHTING, 2, (0.1, 0.2))", INVALID_ENUM),
    ("clipplane-name", "glClipPlane(GL_CLIP_PLANE0, (1, 0, 0, 0))", "glClipPlane(GL_CLIP_PLANE0 + 8, (1, 0, 0, 0))",
     INVALID_ENUM),
    ("getclipplane-name", "", "glGetClipPlane(GL_LIGHT0)", INVALID_ENUM),
    ("client-attrib-overflow", "for i in range(16): glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)",
     "glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT)", STACK_OVERFLOW),
    ("client-attrib-underflow", "", "glPopClientAttrib()", STACK_UNDERFLOW),
    ("rendermode-enum", "", "glRenderMode(GL_LINE)", INVALID_ENUM),
    ("rendermode-no-select-buffer", "", "glRenderMode(GL_SELECT)", INVALID_OPERATION),
    ("rendermode-no-feedback-buffer", "", "glRenderMode(GL_FEEDBACK)", INVALID_OPERATION),
    ("selectbuffer-size", "", "glSelectBuffer(-1, np.zeros(4, np.uint32))", INVALID_VALUE),
    ("selectbuffer-in-select", "glSelectBuffer(8)\nglRenderMode(GL_SELECT)", "glSelectBuffer(8)", INVALID_OPERATION),
    ("feedbackbuffer-type", "", "glFeedbackBuffer(8, GL_LINE)", INVALID_ENUM),
    ("feedbackbuffer-size", "", "glFeedbackBuffer(-1, GL_2D, np.zeros(4, np.float32))", INVALID_VALUE),
    ("feedbackbuffer-in-feedback", "glFeedbackBuffer(8, GL_2D)\nglRenderMode(GL_FEEDBACK)", "glFeedbackBuffer(8, GL_3D)",
     INVALID_OPERATION),
    ("pushname-overflow", "glSelectBuffer(8)\nglRenderMode(GL_SELECT)\nfor i in range(64): glPushName(i)",
     "glPushName(64)", STACK_OVERFLOW),
    ("popname-underflow", "glSelectBuffer(8)\nglRenderMode(GL_SELECT)", "glPopName()", STACK_UNDERFLOW),
    ("loadname-empty", "glSelectBuffer(8)\nglRenderMode(GL_SELECT)", "glLoadName(3)", INVALID_OPERATION),
    ("accum-op", "", "glAccum(GL_ACCUM_BUFFER_BIT, 1.0)", INVALID_ENUM),
    ("accum-no-buffer", "glClearAccum(0.5, 0.5, 0.5, 0.5)", "glAccum(GL_LOAD, 1.0)", INVALID_OPERATION),
    ("pointparameter-pname", "", "glPointParameterf(GL_LIGHTING, 1.0)", INVALID_ENUM),
    ("pointparameter-negative", "glPointParameterf(GL_POINT_SIZE_MIN, 2.0)", "glPointParameterf(GL_POINT_SIZE_MIN, -1.0)",
     INVALID_VALUE),
    ("drawbuffer-enum", "glDrawBuffer(GL_FRONT)", "glDrawBuffer(GL_TRIANGLES)", INVALID_ENUM),
    ("drawbuffer-right", "", "glDrawBuffer(GL_RIGHT)", INVALID_OPERATION),
    ("drawbuffer-aux", "", "glDrawBuffer(GL_AUX0)", INVALID_OPERATION),
    ("readbuffer-attachment", "", "glReadBuffer(GL_COLOR_ATTACHMENT0)", INVALID_OPERATION),
    ("readbuffer-enum", "", "glReadBuffer(GL_DEPTH)", INVALID_ENUM),
    ("readpixels-read-buffer-none", "glReadBuffer(GL_NONE)", "glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE)",
     INVALID_OPERATION),
    ("copypixels-read-buffer-none", "glReadBuffer(GL_NONE)", "glCopyPixels(0, 0, 1, 1, GL_COLOR)", INVALID_OPERATION),
    ("drawbuffers-front", "", "glDrawBuffers(1, [GL_FRONT])", INVALID_ENUM),
    ("drawbuffers-two", "", "glDrawBuffers(2, [GL_BACK_LEFT, GL_FRONT_LEFT])", INVALID_OPERATION),
    ("drawbuffers-too-many", "", "glDrawBuffers(9, [GL_NONE] * 9)", INVALID_VALUE),
    ("drawbuffers-negative", "", "glDrawBuffers(-1, [GL_BACK_LEFT])", INVALID_VALUE),
    ("logicop", "glLogicOp(GL_XOR)", "glLogicOp(GL_TRIANGLES)", INVALID_ENUM),
    ("blend-equation", "glBlendEquation(GL_MIN)", "glBlendEquation(GL_ONE)", INVALID_ENUM),
    ("blend-equation-separate", "", "glBlendEquationSeparate(GL_FUNC_ADD, GL_ONE)", INVALID_ENUM),
    ("blend-func-separate", "glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE)",
     "glBlendFuncSeparate(GL_ONE, GL_ONE, GL_LESS, GL_ONE)", INVALID_ENUM),
    ("stencil-func-separate-face", "", "glStencilFuncSeparate(GL_LINE, GL_LESS, 1, 1)", INVALID_ENUM),
    ("stencil-func-separate-func", "", "glStencilFuncSeparate(GL_BACK, GL_LINE, 1, 1)", INVALID_ENUM),
    ("stencil-op-separate", "glStencilOpSeparate(GL_BACK, GL_INCR, GL_KEEP, GL_KEEP)",
     "glStencilOpSeparate(GL_BACK, GL_KEEP, 0x9999, GL_KEEP)", INVALID_ENUM),
    ("stencil-mask-separate", "", "glStencilMaskSeparate(GL_LINE, 1)", INVALID_ENUM),
    ("secondary-pointer-type", "", "glSecondaryColorPointer(3, GL_INT + 100, 0, DATA)", INVALID_ENUM),
    ("secondary-pointer-size", "", "glSecondaryColorPointer(2, GL_FLOAT, 0, DATA)", INVALID_VALUE),
    ("secondary-pointer-stride", "", "glSecondaryColorPointer(3, GL_FLOAT, -1, DATA)", INVALID_VALUE),
    ("multidraw-count", "", "glMultiDrawArrays(GL_TRIANGLES, [0], [-1], 1)", INVALID_VALUE),
    ("multidraw-mode", "", "glMultiDrawArrays(0x99, [0], [3], 1)", INVALID_ENUM),
    ("multidraw-drawcount", "", "glMultiDrawArrays(GL_TRIANGLES, [0], [3], -1)", INVALID_VALUE),
    ("index-pointer-type", "", "glIndexPointer(GL_BYTE, 0, DATA)", INVALID_ENUM),
    ("edge-flag-pointer-stride", "", "glEdgeFlagPointer(-1, DATA)", INVALID_VALUE),
    ("light-model-color-control", "glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)",
     "glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_ONE)", INVALID_ENUM),
]

# Calls GL forbids between glBegin and glEnd: INVALID_OPERATION, and no effect.
INSIDE_BEGIN = ["glBegin(GL_LINES)", "glEnable(GL_DEPTH_TEST)", "glMatrixMode(GL_PROJECTION)", "glPushMatrix()",
                "glLoadIdentity()", "glTranslatef(1, 2, 3)", "glViewport(0, 0, 5, 5)", "glShadeModel(GL_FLAT)",
                "glDepthFunc(GL_ALWAYS)", "glPushAttrib(GL_ALL_ATTRIB_BITS)", "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30)",
                "glPointSize(4.0)", "glNewList(1, GL_COMPILE)", "glGenLists(1)", "glClear(GL_COLOR_BUFFER_BIT)",
                "glFogi(GL_FOG_MODE, GL_LINEAR)", "glFrustum(-1, 1, -1, 1, 1, 10)", "glEnableClientState(GL_VERTEX_ARRAY)",
                "glRasterPos2f(0.5, 0.5)", "glWindowPos2f(3, 4)", "glPixelZoom(2, 2)",
                "glBitmap(8, 1, 0, 0, 1, 1, bytes(1))", "glClipPlane(GL_CLIP_PLANE1, (0, 1, 0, 0))",
                "glLineStipple(2, 0x0F0F)", "glPolygonStipple(bytes(128))", "glRenderMode(GL_SELECT)",
                "glSelectBuffer(4)", "glFeedbackBuffer(4, GL_2D)", "glPushName(1)", "glInitNames()", "glPassThrough(1.0)",
                "glAccum(GL_ACCUM, 1.0)", "glClearAccum(0, 0, 0, 0)", "glPointParameterf(GL_POINT_SIZE_MAX, 9.0)",
                "glDrawBuffer(GL_FRONT)", "glReadBuffer(GL_FRONT)", "glDrawBuffers(1, [GL_NONE])", "glLogicOp(GL_XOR)",
                "glBlendColor(1, 0, 0, 1)", "glBlendEquation(GL_MAX)", "glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE)",
                "glStencilFuncSeparate(GL_BACK, GL_LESS, 1, 1)", "glStencilMaskSeparate(GL_BACK, 1)",
                "glSampleCoverage(0.5, GL_TRUE)", "glClearIndex(2)", "glIndexMask(3)"]
CASES += [(f"inside-begin-{call.split('(')[0]}", "glBegin(GL_TRIANGLES)", call, INVALID_OPERATION)
          for call in INSIDE_BEGIN]


def _program(setup, bad, raising):
    # inside glBegin/glEnd glGet is itself an error, so the snapshots around a bad call made
    # there are taken outside: before glBegin and after glEnd
    inside = setup.startswith("glBegin")
    lines = [] if inside else setup.splitlines()
    lines += ["while glGetError() != GL_NO_ERROR: pass", "snap('before')"]
    if inside:
        lines.append(setup)
    if raising:
        # glenv raises at the bad call itself. PyOpenGL cannot check errors inside glBegin/glEnd
        # (nor after glBegin), so on Mesa the error surfaces at the next checked call:
        # glEnd, or glFinish. Both are recorded the same way.
        # (after a failed glBegin PyOpenGL still thinks it is inside one: glEnd it is)
        follow = "glEnd()" if inside or bad.startswith("glBegin") else "glFinish()"
        lines += ["try:", f"    {bad}", "except Exception as exc:", "    record('err', int(exc.err))",
                  "    record('type', type(exc).__name__)"]
        if inside:
            lines.append("    glEnd()")
        lines += ["else:", "    try:", f"        {follow}", "    except Exception as exc:",
                  "        record('err', int(exc.err))", "        record('type', type(exc).__name__)",
                  "    else:", "        record('err', 0)"]
    else:
        lines.append(bad)
        if inside:
            lines.append("glEnd()")
        lines.append("record('err', int(glGetError()))")
        lines.append("record('then', int(glGetError()))")
    lines.append("snap('after')")
    return HEADER + "\n\ndef draw():\n" + textwrap.indent("\n".join(lines), "    ")


@pytest.mark.parametrize("raising", [False, True], ids=["glGetError", "raise"])
@pytest.mark.parametrize("name, setup, bad, code", CASES, ids=[c[0] for c in CASES])
def test_bad_call(name, setup, bad, code, raising):
    comparison = O.compare_programs(_program(setup, bad, raising), 32, 24, error_checking=raising)
    for side, result in (("Mesa", comparison.oracle), ("glenv", comparison.glenv)):
        assert result.error is None, f"{side} raised:\n{result.error}"
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert mesa["err"] == code, f"Mesa gives {mesa['err']:#x} for {bad}: the case's expectation is wrong"
    assert ours["err"] == code
    if raising:
        assert ours["type"] == "GLError" and mesa["type"] == "GLError"
    else:
        assert ours["then"] == mesa["then"] == 0  # one error, reported once
    np.testing.assert_allclose(ours["after"], ours["before"], rtol=0, atol=0,
                               err_msg="glenv: the failed call changed the state")
    np.testing.assert_allclose(ours["before"], mesa["before"], rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(ours["after"], mesa["after"], rtol=1e-6, atol=1e-6)


def test_glenv_error_is_a_gl_error_with_code_and_function(glenv_ctx):
    import glenv
    from glenv import gl

    with pytest.raises(glenv.GLError) as info:
        gl.glDepthFunc(gl.GL_LINE)
    assert info.value.err == gl.GL_INVALID_ENUM
    assert "glDepthFunc" in str(info.value)
    assert gl.glGetError() == gl.GL_NO_ERROR  # a raised error is not also queued
