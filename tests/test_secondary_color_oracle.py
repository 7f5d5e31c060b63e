"""The secondary colour against Mesa: GL_COLOR_SUM with per-vertex glSecondaryColor (immediate,
arrays, display lists; smooth and flat), added after texturing and before fog, and lighting's
GL_SEPARATE_SPECULAR_COLOR (one- and two-sided, per-vertex and flat), with glGet values and
glPushAttrib(GL_CURRENT_BIT / GL_LIGHTING_BIT / GL_FOG_BIT)."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

# glGetFloatv(GL_CURRENT_SECONDARY_COLOR) returns one value under PyOpenGL 3.1 (its size table
# lacks the pname) and four under 4.0; the output-array form gives all four under both
HELPERS = """
    def secondary_color():
        out = (GLfloat * 4)()
        glGetFloatv(GL_CURRENT_SECONDARY_COLOR, out)
        return list(out)
"""

TEXTURE = """
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    checker = bytes(v for i in range(8) for j in range(8)
                    for v in ((255, 255, 255, 255) if (i + j) % 2 else (90, 140, 200, 255)))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
"""

SCENES = {
    "color-sum-immediate-textured": """
        flat2d()
        glEnable(GL_TEXTURE_2D)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
        glEnable(GL_COLOR_SUM)
        glColor3f(0.6, 0.6, 0.6)
        glBegin(GL_QUADS)
        glSecondaryColor3f(0.5, 0.0, 0.0); glTexCoord2f(0, 0); glVertex2f(-1.1, -0.9)
        glSecondaryColor3ub(0, 128, 0); glTexCoord2f(1, 0); glVertex2f(-0.1, -0.9)
        glSecondaryColor3f(0.0, 0.0, 0.7); glTexCoord2f(1, 1); glVertex2f(-0.1, 0.9)
        glSecondaryColor3fv((0.3, 0.3, 0.0)); glTexCoord2f(0, 1); glVertex2f(-1.1, 0.9)
        glEnd()
        glShadeModel(GL_FLAT)
        glBegin(GL_TRIANGLES)
        glSecondaryColor3f(0.9, 0.0, 0.4); glTexCoord2f(0, 0); glVertex2f(0.1, -0.9)
        glSecondaryColor3s(0, 32767, 0); glTexCoord2f(1, 0); glVertex2f(1.1, -0.9)
        glSecondaryColor3f(0.0, 0.2, 0.9); glTexCoord2f(0.5, 1); glVertex2f(0.6, 0.9)
        glEnd()
        record('current', secondary_color())
        record('enabled', glIsEnabled(GL_COLOR_SUM))
        glPushAttrib(GL_CURRENT_BIT | GL_FOG_BIT)  # (GL_COLOR_SUM is not in Mesa's fog group)
        glSecondaryColor3f(1, 1, 1)
        glDisable(GL_COLOR_SUM)
        glPopAttrib()
        record('after-pop', secondary_color())
        record('after-pop-enabled', glIsEnabled(GL_COLOR_SUM))
        glDisable(GL_COLOR_SUM)
        glShadeModel(GL_SMOOTH)
        glBegin(GL_TRIANGLES)  # colour sum off: the secondary colour is not added
        glSecondaryColor3f(1, 1, 1); glTexCoord2f(0, 0); glVertex2f(-0.3, 0.5); glVertex2f(0.3, 0.5); glVertex2f(0, 0.95)
        glEnd()
    """,
    "color-sum-arrays-lists-fog": """
        flat2d()
        glEnable(GL_COLOR_SUM)
        glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0); glFogf(GL_FOG_END, 3.0)
        glFogfv(GL_FOG_COLOR, (0.2, 0.2, 0.5, 1.0))
        vertices = np.array([[-1.1, -0.9, -0.5], [0.0, -0.9, -1.0], [-0.5, 0.9, -1.5]], np.float32)
        secondary = np.array([[255, 0, 0], [0, 200, 0], [0, 0, 255]], np.uint8)
        glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, vertices)
        glEnableClientState(GL_SECONDARY_COLOR_ARRAY); glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, secondary)
        record('array', (glIsEnabled(GL_SECONDARY_COLOR_ARRAY), glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE),
                         glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_TYPE)))
        glColor3f(0.1, 0.1, 0.1)
        glDrawArrays(GL_TRIANGLES, 0, 3)
        glDisableClientState(GL_SECONDARY_COLOR_ARRAY); glDisableClientState(GL_VERTEX_ARRAY)
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glBegin(GL_TRIANGLES)
        glSecondaryColor3f(0.8, 0.0, 0.8); glVertex3f(0.1, -0.9, -0.2)
        glSecondaryColor3f(0.0, 0.8, 0.8); glVertex3f(1.1, -0.9, -0.2)
        glSecondaryColor3f(0.8, 0.8, 0.0); glVertex3f(0.6, 0.9, -2.0)
        glEnd()
        glEndList()
        record('compiled-only', secondary_color())
        glCallList(lst)
        record('after-list', secondary_color())
    """,
}

LIT = """
    perspective()
    glEnable(GL_DEPTH_TEST)
    light_on(0)
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.3, 0.3, 0.8, 1))
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, {control})
    glShadeModel({shade})
    glPushMatrix(); glTranslatef(-0.9, 0.0, 0.0); glRotatef(30, 1, 0, 0)
    glBegin(GL_QUADS)
    glNormal3f(0, 0, 1)
    glTexCoord2f(0, 0); glVertex3f(-0.8, -0.8, 0); glTexCoord2f(1, 0); glVertex3f(0.8, -0.8, 0)
    glTexCoord2f(1, 1); glVertex3f(0.8, 0.8, 0); glTexCoord2f(0, 1); glVertex3f(-0.8, 0.8, 0)
    glEnd()
    glPopMatrix()
    glTranslatef(0.9, 0.0, 0.0)
    glTexCoord2f(0.3, 0.3)  # one texel (inside it, away from the wrap's edge)
    sphere(0.8, 20, 14)
    record('control', glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL))
    glPushAttrib(GL_LIGHTING_BIT)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR if {control} == GL_SEPARATE_SPECULAR_COLOR else GL_SEPARATE_SPECULAR_COLOR)
    glPopAttrib()
    record('after-pop', glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL))
"""


@pytest.mark.parametrize("name", list(SCENES))
def test_color_sum(name):
    check(textwrap.dedent(HELPERS) + textwrap.dedent(TEXTURE) + textwrap.dedent(SCENES[name]), f"secondary-{name}")


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("control", ["GL_SEPARATE_SPECULAR_COLOR", "GL_SINGLE_COLOR"])
def test_separate_specular(control, shade):
    check(textwrap.dedent(TEXTURE) + textwrap.dedent(LIT).format(control=control, shade=shade),
          f"specular-{control}-{shade}")


def test_separate_specular_two_sided():
    # (front faces; back faces lit two-sided are pinned in test_polygon_mode_oracle.py)
    body = LIT.format(control="GL_SEPARATE_SPECULAR_COLOR", shade="GL_SMOOTH").replace(
        "light_on(0)", "light_on(0); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)")
    check(textwrap.dedent(TEXTURE) + textwrap.dedent(body), "specular-two-sided")


def test_glsl_reads_gl_secondary_color():
    body = """
        flat2d()
        from OpenGL.GL import shaders
        vertex = shaders.compileShader(
            "void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color + gl_SecondaryColor; }",
            GL_VERTEX_SHADER)
        glUseProgram(shaders.compileProgram(vertex))
        glColor3f(0.5, 0.0, 0.0)
        glBegin(GL_TRIANGLES)
        glSecondaryColor3f(0.0, 0.5, 0.0); glVertex2f(-1, -0.9)
        glSecondaryColor3f(0.0, 0.0, 0.8); glVertex2f(1, -0.9); glVertex2f(0, 0.9)
        glEnd()
        glUseProgram(0)
    """
    check(textwrap.dedent(body), "glsl-secondary-color")
