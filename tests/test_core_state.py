"""glGet round-trips: the same calls on Mesa and on glenv record the same values.

Each program records glGet results after every call of interest; the two sides' records must
be equal (float32 matrices to 1e-6 relative), key by key and in the same order.
"""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O


pytestmark = pytest.mark.usefixtures("needs_oracle")


HEADER = '''
import numpy as np
from OpenGL.GL import *

def snap(name, *pnames, get=glGetFloatv):
    for p in pnames:
        record(f"{name}:{int(p):#x}", get(p))
'''


def records_of(body, rtol=1e-6, atol=1e-6):
    source = HEADER + "\n\ndef draw():\n" + textwrap.indent(textwrap.dedent(body), "    ")
    comparison = O.compare_programs(source, 64, 48)
    for side, result in (("Mesa", comparison.oracle), ("glenv", comparison.glenv)):
        assert result.error is None, f"{side} raised:\n{result.error}"
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert list(ours) == list(mesa)
    assert mesa, "the program recorded nothing"
    for key, expected in mesa.items():
        np.testing.assert_allclose(np.asarray(ours[key], dtype=np.float64),
                                   np.asarray(expected, dtype=np.float64), rtol=rtol, atol=atol, err_msg=key)
    return ours


TRANSFORM_CALLS = [
    "glTranslatef(1.5, -2.0, 0.25)", "glTranslated(-0.125, 3.0, 7.5)",
    "glRotatef(33.0, 0.2, 1.0, -0.4)", "glRotated(-120.0, 1.0, 0.0, 0.0)", "glRotatef(10.0, 0.0, 0.0, 0.0)",
    "glScalef(2.0, 0.5, -1.0)", "glScaled(0.3, 0.3, 3.0)",
    "glFrustum(-1.0, 1.5, -0.7, 0.9, 0.5, 30.0)", "glOrtho(-3.0, 2.0, -1.0, 4.0, -5.0, 9.0)",
    "glLoadMatrixf([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16])",
    "glLoadMatrixd(np.arange(16, dtype=np.float64) * 0.5 + 1)",
    "glMultMatrixf(np.eye(4, dtype=np.float32) * 2 + np.tri(4, k=-1, dtype=np.float32))",
    "glMultMatrixd([0.5, 0, 0, 0, 0, 0.25, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1])",
    "glPushMatrix()", "glTranslatef(9, 9, 9)", "glPopMatrix()", "glLoadIdentity()",
]


@pytest.mark.parametrize("mode", ["GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"])
def test_matrix_after_every_transform_call(mode):
    matrix = {"GL_MODELVIEW": "GL_MODELVIEW_MATRIX", "GL_PROJECTION": "GL_PROJECTION_MATRIX",
              "GL_TEXTURE": "GL_TEXTURE_MATRIX"}[mode]
    depth = matrix.replace("_MATRIX", "_STACK_DEPTH")
    lines = [f"glMatrixMode({mode})", "glTranslatef(0.5, 0.25, -1.0)"]
    for i, call in enumerate(TRANSFORM_CALLS):
        lines += [call, f"record('{i}:{call[:24]}', glGetFloatv({matrix}))",
                  f"record('{i}:depth', glGetIntegerv({depth}))"]
    lines += [f"record('double', glGetDoublev({matrix}))", "record('mode', glGetIntegerv(GL_MATRIX_MODE))"]
    records = records_of("\n".join(lines))
    assert records["double"].dtype == np.float64
    assert len(records) == 2 * len(TRANSFORM_CALLS) + 2


def test_viewport_depth_range_and_current_attributes():
    records = records_of("""
        snap("initial", GL_VIEWPORT, GL_DEPTH_RANGE, GL_CURRENT_COLOR, GL_CURRENT_NORMAL, GL_CURRENT_TEXTURE_COORDS)
        glViewport(3, 5, 40, 30)
        glDepthRange(0.25, 0.75)
        snap("set", GL_VIEWPORT, GL_DEPTH_RANGE, get=glGetIntegerv)
        snap("set-f", GL_VIEWPORT, GL_DEPTH_RANGE)
        glDepthRange(-1.0, 2.0)               # clamped to [0, 1]
        snap("clamped", GL_DEPTH_RANGE)
        glColor4f(0.25, 0.5, 0.75, 0.125); snap("c4f", GL_CURRENT_COLOR)
        glColor3ub(255, 128, 0); snap("c3ub", GL_CURRENT_COLOR)
        glColor4d(1.5, -0.5, 0.5, 1.0); snap("c4d-unclamped", GL_CURRENT_COLOR)
        glColor3f(0.5, 0.25, 1.0); snap("c-int", GL_CURRENT_COLOR, get=glGetIntegerv)
        glNormal3f(0.0, 3.0, 4.0); snap("n", GL_CURRENT_NORMAL)
        glNormal3d(-1.0, 0.5, 0.25); snap("nd", GL_CURRENT_NORMAL)
        glTexCoord2f(0.3, 0.7); snap("t2", GL_CURRENT_TEXTURE_COORDS)
        glTexCoord4f(1, 2, 3, 4); snap("t4", GL_CURRENT_TEXTURE_COORDS)
        glTexCoord1d(0.5); snap("t1", GL_CURRENT_TEXTURE_COORDS)
        glBegin(GL_TRIANGLES); glColor3f(0.1, 0.2, 0.3); glNormal3f(1, 0, 0); glVertex3f(0, 0, 0); glEnd()
        snap("after-end", GL_CURRENT_COLOR, GL_CURRENT_NORMAL)
        glClearColor(0.1, 0.2, 0.3, 0.4); glClearDepth(0.5); glClearStencil(7)
        snap("clear", GL_COLOR_CLEAR_VALUE, GL_DEPTH_CLEAR_VALUE, GL_STENCIL_CLEAR_VALUE)
    """)
    assert tuple(records[f"set:{0x0BA2:#x}"]) == (3, 5, 40, 30)


CAPS = ["GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT7", "GL_COLOR_MATERIAL", "GL_NORMALIZE", "GL_RESCALE_NORMAL",
        "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_BLEND", "GL_ALPHA_TEST", "GL_SCISSOR_TEST", "GL_STENCIL_TEST",
        "GL_FOG", "GL_DITHER", "GL_TEXTURE_2D", "GL_TEXTURE_GEN_S", "GL_POLYGON_OFFSET_FILL", "GL_LINE_SMOOTH",
        "GL_POINT_SMOOTH", "GL_MULTISAMPLE", "GL_CLIP_PLANE0"]


def test_enables():
    lines = []
    for cap in CAPS:
        lines += [f"record('{cap}:default', glIsEnabled({cap}))", f"glEnable({cap})",
                  f"record('{cap}:on', glIsEnabled({cap}))", f"record('{cap}:bool', glGetBooleanv({cap}))",
                  f"glDisable({cap})", f"record('{cap}:off', glIsEnabled({cap}))"]
    lines += ["glEnableClientState(GL_VERTEX_ARRAY)", "record('va', glIsEnabled(GL_VERTEX_ARRAY))",
              "record('na', glIsEnabled(GL_NORMAL_ARRAY))", "glDisableClientState(GL_VERTEX_ARRAY)",
              "record('va-off', glIsEnabled(GL_VERTEX_ARRAY))"]
    records = records_of("\n".join(lines))
    assert records["GL_DITHER:default"] and not records["GL_LIGHTING:default"]


LIMITS = ["GL_MAX_LIGHTS", "GL_MAX_MODELVIEW_STACK_DEPTH", "GL_MAX_PROJECTION_STACK_DEPTH",
          "GL_MAX_TEXTURE_STACK_DEPTH", "GL_MAX_ATTRIB_STACK_DEPTH", "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH",
          "GL_MAX_LIST_NESTING", "GL_MAX_TEXTURE_UNITS", "GL_MAX_TEXTURE_SIZE", "GL_MAX_CUBE_MAP_TEXTURE_SIZE",
          "GL_MAX_3D_TEXTURE_SIZE", "GL_MAX_VIEWPORT_DIMS", "GL_MAX_CLIP_PLANES", "GL_MAX_ELEMENTS_VERTICES",
          "GL_MAX_ELEMENTS_INDICES", "GL_MAX_EVAL_ORDER", "GL_MAX_PIXEL_MAP_TABLE", "GL_MAX_NAME_STACK_DEPTH",
          "GL_RED_BITS", "GL_GREEN_BITS", "GL_BLUE_BITS", "GL_ALPHA_BITS", "GL_DEPTH_BITS", "GL_STENCIL_BITS",
          "GL_SUBPIXEL_BITS", "GL_POINT_SIZE_RANGE", "GL_LINE_WIDTH_RANGE", "GL_ALIASED_POINT_SIZE_RANGE",
          "GL_ALIASED_LINE_WIDTH_RANGE"]


# glenv's fixed-function shaders have 4 texture units (shaders/ff.vert); Mesa reports 8.
@pytest.mark.parametrize("limit", LIMITS)
def test_limits_match_mesa(limit):
    records_of(f"record('{limit}', glGetIntegerv({limit})); record('f', glGetFloatv({limit}))")


STATE_PNAMES = ("GL_DEPTH_FUNC, GL_DEPTH_WRITEMASK, GL_COLOR_WRITEMASK, GL_BLEND_SRC, GL_BLEND_DST, "
                "GL_ALPHA_TEST_FUNC, GL_ALPHA_TEST_REF, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_SCISSOR_BOX, "
                "GL_STENCIL_FUNC, GL_STENCIL_REF, GL_STENCIL_VALUE_MASK, GL_STENCIL_FAIL, "
                "GL_STENCIL_PASS_DEPTH_FAIL, GL_STENCIL_PASS_DEPTH_PASS, GL_STENCIL_WRITEMASK, GL_SHADE_MODEL, "
                "GL_POLYGON_MODE, GL_LINE_WIDTH, GL_POINT_SIZE, GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, "
                "GL_FOG_END, GL_FOG_COLOR, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, "
                "GL_LIGHT_MODEL_TWO_SIDE, GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER, GL_MATRIX_MODE, "
                "GL_VIEWPORT, GL_DEPTH_RANGE, GL_CURRENT_COLOR, GL_CURRENT_NORMAL, GL_COLOR_CLEAR_VALUE, "
                "GL_DEPTH_CLEAR_VALUE, GL_ATTRIB_STACK_DEPTH, GL_MODELVIEW_MATRIX")

CHANGE_EVERYTHING = """
glDepthFunc(GL_GEQUAL); glDepthMask(GL_FALSE); glColorMask(0, 1, 0, 1); glBlendFunc(GL_SRC_ALPHA, GL_ONE)
glAlphaFunc(GL_LESS, 0.25); glCullFace(GL_FRONT); glFrontFace(GL_CW); glScissor(1, 2, 3, 4)
glStencilFunc(GL_EQUAL, 5, 0x0F); glStencilOp(GL_INCR, GL_DECR, GL_INVERT); glStencilMask(0x3C)
glShadeModel(GL_FLAT); glPolygonMode(GL_FRONT, GL_LINE); glLineWidth(2.0); glPointSize(3.0)
glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_DENSITY, 0.5); glFogf(GL_FOG_START, 2.0); glFogf(GL_FOG_END, 9.0)
glFogfv(GL_FOG_COLOR, (0.1, 0.2, 0.3, 0.4))
glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.5, 0.4, 0.3, 1.0)); glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); glColorMaterial(GL_BACK, GL_SPECULAR); glMatrixMode(GL_PROJECTION)
glViewport(1, 1, 20, 10); glDepthRange(0.2, 0.6); glColor3f(0.3, 0.6, 0.9); glNormal3f(0.6, 0.8, 0)
glClearColor(0.9, 0.8, 0.7, 0.6); glClearDepth(0.3)
glEnable(GL_LIGHTING); glEnable(GL_DEPTH_TEST); glEnable(GL_BLEND); glEnable(GL_CULL_FACE); glEnable(GL_FOG)
glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.5, 0.5, 0.5, 1)); glMaterialf(GL_FRONT, GL_SHININESS, 60.0)
"""


@pytest.mark.parametrize("mask", ["GL_ALL_ATTRIB_BITS", "GL_CURRENT_BIT | GL_ENABLE_BIT | GL_LIGHTING_BIT",
                                  "GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT",
                                  "GL_TRANSFORM_BIT | GL_VIEWPORT_BIT | GL_POLYGON_BIT | GL_FOG_BIT",
                                  "GL_SCISSOR_BIT | GL_LINE_BIT | GL_POINT_BIT | GL_HINT_BIT"])
def test_push_pop_attrib_restores(mask):
    records = records_of(f"""
        glTranslatef(1, 2, 3)
        glPushAttrib({mask})
        snap("pushed", GL_ATTRIB_STACK_DEPTH, get=glGetIntegerv)
    """ + textwrap.indent(CHANGE_EVERYTHING, "        ") + f"""
        snap("changed", {STATE_PNAMES})
        for cap in (GL_LIGHTING, GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_FOG):
            record(f"changed-cap{{int(cap):#x}}", glIsEnabled(cap))
        record("light1", glGetLightfv(GL_LIGHT1, GL_DIFFUSE))
        record("shininess", glGetMaterialfv(GL_FRONT, GL_SHININESS))
        glPopAttrib()
        snap("popped", {STATE_PNAMES})
        for cap in (GL_LIGHTING, GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_FOG):
            record(f"popped-cap{{int(cap):#x}}", glIsEnabled(cap))
        record("light1-popped", glGetLightfv(GL_LIGHT1, GL_DIFFUSE))
        record("shininess-popped", glGetMaterialfv(GL_FRONT, GL_SHININESS))
    """)
    assert records[f"pushed:{0x0BB0:#x}"] == 1


def test_lights_and_materials_read_back():
    records_of("""
        glMatrixMode(GL_MODELVIEW)
        glRotatef(30, 0, 1, 0); glTranslatef(1, 2, 3)
        glLightfv(GL_LIGHT2, GL_POSITION, (1.0, 2.0, 3.0, 1.0))
        glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, (0.0, -1.0, -1.0))
        glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 30.0); glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 4.0)
        glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.5)
        for p in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                  GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION):
            record(f"l0:{int(p):#x}", glGetLightfv(GL_LIGHT0, p))
            record(f"l2:{int(p):#x}", glGetLightfv(GL_LIGHT2, p))
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, (0.1, 0.2, 0.3, 0.4))
        glMaterialfv(GL_BACK, GL_EMISSION, (0.5, 0.5, 0.0, 1.0))
        for face in (GL_FRONT, GL_BACK):
            for p in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS):
                record(f"m{int(face):#x}:{int(p):#x}", glGetMaterialfv(face, p))
    """, rtol=1e-5)


def test_display_list_state_queries():
    records_of("""
        base = glGenLists(2)
        record("base", base)
        glNewList(base, GL_COMPILE)
        record("index", glGetIntegerv(GL_LIST_INDEX)); record("mode", glGetIntegerv(GL_LIST_MODE))
        glColor3f(0.5, 0.5, 0.5); glTranslatef(1, 0, 0)
        glEndList()
        record("after-compile", glGetFloatv(GL_CURRENT_COLOR))
        record("mv-after-compile", glGetFloatv(GL_MODELVIEW_MATRIX))
        glCallList(base)
        record("after-call", glGetFloatv(GL_CURRENT_COLOR))
        record("mv-after-call", glGetFloatv(GL_MODELVIEW_MATRIX))
        glNewList(base + 1, GL_COMPILE_AND_EXECUTE)
        glColor3f(0.25, 0.0, 1.0); glScalef(2, 2, 2)
        glEndList()
        record("after-cae", glGetFloatv(GL_CURRENT_COLOR))
        record("mv-after-cae", glGetFloatv(GL_MODELVIEW_MATRIX))
        record("is", [glIsList(base), glIsList(base + 1), glIsList(base + 2)])
        glDeleteLists(base, 1)
        record("deleted", [glIsList(base), glIsList(base + 1)])
        glListBase(7); record("listbase", glGetIntegerv(GL_LIST_BASE))
    """)


def test_integer_attributes_are_normalized_as_mesa():
    # signed (2c + 1) / (2^n - 1), unsigned c / (2^n - 1): Mesa's vbo conversions
    calls = [("glNormal3b", (0, 127, -128)), ("glNormal3bv", ((1, -1, 64),)), ("glNormal3s", (0, 32767, -32768)),
             ("glNormal3sv", ((1, -1, 100),)), ("glNormal3i", (0, 2147483647, -2147483648)), ("glNormal3d", (1, 2, 3)),
             ("glColor3b", (0, 127, -128)), ("glColor4bv", ((1, -1, 64, 127),)), ("glColor3s", (0, 32767, -32768)),
             ("glColor3i", (0, 2147483647, 5)), ("glColor3ub", (0, 255, 128)), ("glColor3us", (0, 65535, 32768)),
             ("glColor4usv", ((1, 2, 3, 65535),)), ("glColor3ui", (0, 4294967295, 5)), ("glColor4i", (1, 2, 3, 4)),
             ("glColor4ui", (1, 2, 3, 4)), ("glColor4ubv", ((10, 20, 30, 40),)), ("glColor3d", (1.5, -0.5, 0.25))]
    lines = []
    for name, args in calls:
        query = "GL_CURRENT_NORMAL" if "Normal" in name else "GL_CURRENT_COLOR"
        lines.append(f"{name}(*{args!r}); record('{name}{args}', glGetDoublev({query}))")
    records_of("\n".join(lines), rtol=1e-6, atol=1e-7)


def test_integer_light_material_fog_parameters_and_iv_queries():
    records = records_of("""
        big = 2147483647
        glMaterialiv(GL_FRONT, GL_DIFFUSE, (big // 2, big, 0, big)); record("mat", glGetMaterialfv(GL_FRONT, GL_DIFFUSE))
        glMateriali(GL_FRONT, GL_SHININESS, 7); record("shin", glGetMaterialfv(GL_FRONT, GL_SHININESS))
        glLightiv(GL_LIGHT1, GL_DIFFUSE, (big // 4, big, 0, big)); record("light", glGetLightfv(GL_LIGHT1, GL_DIFFUSE))
        glLightiv(GL_LIGHT1, GL_POSITION, (1, 2, 3, 1)); record("lpos", glGetLightfv(GL_LIGHT1, GL_POSITION))
        glLightModeliv(GL_LIGHT_MODEL_AMBIENT, (big // 2, 0, big, big)); record("lm", glGetFloatv(GL_LIGHT_MODEL_AMBIENT))
        glFogiv(GL_FOG_COLOR, (big // 2, 0, big, big)); record("fog", glGetFloatv(GL_FOG_COLOR))
        record("getmativ", glGetMaterialiv(GL_FRONT, GL_DIFFUSE))
        record("getlightiv", glGetLightiv(GL_LIGHT1, GL_DIFFUSE))
        record("getlightiv-pos", glGetLightiv(GL_LIGHT1, GL_POSITION))
    """, rtol=1e-6, atol=1e-9)
    assert records["getmativ"].dtype == np.int32
