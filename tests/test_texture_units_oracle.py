"""Eight texture units, as Mesa's fixed function has: every unit textured at once (each with
its own texture, texcoords, texture matrix and env mode), texgen on the last unit, and
GL_COMBINE reading another unit's texture (crossbar) from a high unit."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

SETUP = """
    flat2d()
    glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
    names = glGenTextures(8)
    for unit in range(8):
        glActiveTexture(GL_TEXTURE0 + unit)
        glBindTexture(GL_TEXTURE_2D, names[unit])
        y, x = np.mgrid[0:4, 0:4]
        image = np.stack([(x * 60 + unit * 30) % 256, (y * 60 + unit * 50) % 256, ((x + y + unit) % 2) * 255], -1)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, image.astype(np.uint8))
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glEnable(GL_TEXTURE_2D)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GL_MODULATE, GL_ADD, GL_DECAL, GL_MODULATE)[unit % 4])
        glMatrixMode(GL_TEXTURE); glLoadIdentity(); glRotatef(11.0 * unit, 0, 0, 1); glMatrixMode(GL_MODELVIEW)
"""
SCENES = {
    "eight-units": """
        glActiveTexture(GL_TEXTURE7)
        glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T)
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
        glBegin(GL_QUADS)
        for (x, y) in ((-1, -0.9), (1, -0.9), (1, 0.9), (-1, 0.9)):
            glColor3f(0.8, 0.9, 1.0)
            for unit in range(8):
                glMultiTexCoord2f(GL_TEXTURE0 + unit, (x + 1) * 0.5 * (1 + unit * 0.1), (y + 1) * 0.5)
            glVertex2f(x, y)
        glEnd()
        record('units', glGetIntegerv(GL_MAX_TEXTURE_UNITS))
    """,
    "crossbar-from-unit-6": """
        for unit in range(1, 8):
            glActiveTexture(GL_TEXTURE0 + unit); glDisable(GL_TEXTURE_2D)
        glActiveTexture(GL_TEXTURE6); glEnable(GL_TEXTURE_2D)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
        glActiveTexture(GL_TEXTURE7); glEnable(GL_TEXTURE_2D)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE)
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE)
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0)
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE6)
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PRIMARY_COLOR)
        glBegin(GL_QUADS)
        for (x, y) in ((-1, -0.9), (1, -0.9), (1, 0.9), (-1, 0.9)):
            glColor3f((x + 1) / 2, 0.5, (y + 1) / 2)
            for unit in range(8):
                glMultiTexCoord2f(GL_TEXTURE0 + unit, (x + 1) * 0.5, (y + 1) * 0.5 * (1 + unit * 0.2))
            glVertex2f(x, y)
        glEnd()
    """,
}


@pytest.mark.parametrize("name", list(SCENES))
def test_eight_texture_units(name):
    check(textwrap.dedent(SETUP) + textwrap.dedent(SCENES[name]), f"units-{name}")
