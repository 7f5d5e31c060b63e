"""Points against Mesa: smooth points (Mesa's aapoint discs, opaque and translucent, with
blending), size clamping and distance attenuation (glPointParameter), point sprites with
GL_COORD_REPLACE per unit and both coordinate origins, and their glGet values."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

SCENES = {
    "smooth-sizes": """
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        glClearColor(0.1, 0.2, 0.3, 1); glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_POINT_SMOOTH); glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        for i, size in enumerate((1.0, 2.0, 3.0, 5.5, 8.0, 13.0, 20.0)):
            glPointSize(size)
            glBegin(GL_POINTS)
            glColor4f(1.0, 0.8, 0.2, 1.0); glVertex2f(14 + 25 * i + 0.3, 40.6)
            glColor4f(0.2, 1.0, 0.6, 0.4); glVertex2f(14 + 25 * i, 100.0)
            glEnd()
        record('size', glGetFloatv(GL_POINT_SIZE))
    """,
    "attenuation-clamp": """
        perspective(near=1.0, far=40.0)
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.3, 0.02))
        glPointParameterf(GL_POINT_SIZE_MIN, 2.0)
        glPointParameterf(GL_POINT_SIZE_MAX, 14.0)
        glPointSize(20.0)
        glBegin(GL_POINTS)
        for i in range(12):
            glColor3f(1.0, i / 11.0, 0.3); glVertex3f(-1.8 + 0.33 * i, 0.5, 2.0 - 2.5 * i)
        glEnd()
        glEnable(GL_POINT_SMOOTH)
        glBegin(GL_POINTS)
        for i in range(12):
            glVertex3f(-1.8 + 0.33 * i, -0.8, 2.0 - 2.5 * i)
        glEnd()
        record('attenuation', glGetFloatv(GL_POINT_DISTANCE_ATTENUATION))
        record('min-max', [glGetFloatv(GL_POINT_SIZE_MIN), glGetFloatv(GL_POINT_SIZE_MAX)])
    """,
    "clamped-size": """
        flat2d()
        glPointParameterf(GL_POINT_SIZE_MAX, 6.0)
        glPointSize(15.0)
        glBegin(GL_POINTS); glVertex2f(-0.5, 0.0); glEnd()
        glPointParameterf(GL_POINT_SIZE_MAX, 255.0)
        glPointParameterf(GL_POINT_SIZE_MIN, 9.0)
        glPointSize(1.0)
        glBegin(GL_POINTS); glVertex2f(0.5, 0.0); glEnd()
    """,
    "sprites": """
        flat2d()
        glClearColor(0.0, 0.0, 0.2, 1); glClear(GL_COLOR_BUFFER_BIT)
        y, x = np.mgrid[0:8, 0:8]
        image = np.stack([x * 32, y * 32, ((x + y) % 2) * 255], -1).astype(np.uint8)
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
        glEnable(GL_TEXTURE_2D)
        glEnable(GL_POINT_SPRITE)
        glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE)
        glPointSize(32.0)
        glBegin(GL_POINTS); glTexCoord2f(0.9, 0.9); glVertex2f(-0.6, 0.4); glEnd()
        glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT)
        glBegin(GL_POINTS); glVertex2f(0.0, 0.4); glEnd()
        glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_FALSE)  # the texcoord again
        glBegin(GL_POINTS); glTexCoord2f(0.3, 0.6); glVertex2f(0.6, 0.4); glEnd()
        glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE)
        glPointSize(16.0)  # (an odd size at an integer centre: Mesa's quad drops a row that core points keep)
        glBegin(GL_POINTS); glVertex2f(-0.6, -0.5); glEnd()
        glDisable(GL_POINT_SPRITE)
        glBegin(GL_POINTS); glVertex2f(0.0, -0.5); glEnd()
        record('origin', glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN))
        record('replace', glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE))
    """,
}


@pytest.mark.parametrize("name", list(SCENES))
def test_points(name):
    check(textwrap.dedent(SCENES[name]), f"points-{name}")
