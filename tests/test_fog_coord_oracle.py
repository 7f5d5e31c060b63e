"""Fog coordinates (GL 1.4 / EXT_fog_coord) against Mesa: glFogCoord per vertex with
GL_FOG_COORD_SRC = GL_FOG_COORD in every fog mode, switching back to fragment depth, display
lists, the EXT spellings NeHe lesson 41 uses, and glGet of the state."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

SCENES = {
    "linear-coords": """
        perspective()
        glEnable(GL_FOG)
        glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0); glFogf(GL_FOG_END, 1.0)
        glFogfv(GL_FOG_COLOR, (0.6, 0.3, 0.1, 1.0))
        glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD)
        glBegin(GL_QUADS)
        for (x, y, f) in ((-1.5, -1, 0.0), (1.5, -1, 1.0), (1.5, 1, 0.5), (-1.5, 1, 0.2)):
            glColor3f(0.2, 0.6, 1.0); glFogCoordf(f); glVertex3f(x, y, 0.0)
        glEnd()
        record('coord', glGetFloatv(GL_CURRENT_FOG_COORD))
        record('source', glGetIntegerv(GL_FOG_COORD_SRC))
        glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH)
        glBegin(GL_TRIANGLES); glVertex3f(-0.5, 1.2, 1.0); glVertex3f(0.5, 1.2, 1.0); glVertex3f(0.0, 1.6, 1.0); glEnd()
    """,
    "exp-modes-and-list": """
        perspective()
        glEnable(GL_FOG)
        glFogfv(GL_FOG_COLOR, (0.9, 0.9, 0.9, 1.0))
        glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD)
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glBegin(GL_TRIANGLE_STRIP)
        for i in range(9):
            glColor3f(1.0, i / 8.0, 0.0); glFogCoordf(0.4 * i); glVertex3f(-1.6 + 0.4 * i, -0.3 + 0.6 * (i % 2), 0.0)
        glEnd()
        glEndList()
        for mode, dy in ((GL_EXP, 0.8), (GL_EXP2, -0.8)):
            glFogi(GL_FOG_MODE, mode); glFogf(GL_FOG_DENSITY, 0.7)
            glPushMatrix(); glTranslatef(0.0, dy, 0.0); glCallList(lst); glPopMatrix()
    """,
    "ext-spelling": """
        from OpenGL.GL.EXT.fog_coord import glInitFogCoordEXT, glFogCoordfEXT, GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT
        assert glInitFogCoordEXT()
        perspective()
        glEnable(GL_FOG)
        glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0); glFogf(GL_FOG_END, 1.0)
        glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT)
        glBegin(GL_QUADS)
        glFogCoordfEXT(1.0); glVertex3f(-1, -1, 0); glVertex3f(1, -1, 0)
        glFogCoordfEXT(0.0); glVertex3f(1, 1, 0); glVertex3f(-1, 1, 0)
        glEnd()
    """,
}


@pytest.mark.parametrize("name", list(SCENES))
def test_fog_coordinates(name):
    check(textwrap.dedent(SCENES[name]), f"fog-coord-{name}")


ARRAYS = """
    perspective()
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0); glFogf(GL_FOG_END, 2.0)
    glFogfv(GL_FOG_COLOR, (0.2, 0.8, 0.2, 1.0))
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD)
    vertices = np.array([(-1.5, -1, 0), (1.5, -1, 0), (1.5, 1, 0), (-1.5, 1, 0)], np.float32)
    fog = np.array([0.0, 2.0, 1.0, 0.3], np.float32)
    glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, vertices)
    glEnableClientState(GL_FOG_COORD_ARRAY); glFogCoordPointer(GL_FLOAT, 0, fog)
    glColor3f(1.0, 0.3, 0.6)
    glDrawArrays(GL_QUADS, 0, 4)
"""


def test_fog_coordinate_array():
    check(textwrap.dedent(ARRAYS), "fog-coord-array")
