"""Edge flags against Mesa: glEdgeFlag per vertex in immediate mode, glEdgeFlagPointer arrays
(glDrawArrays / glDrawElements), display lists and glPushAttrib(GL_CURRENT_BIT), under
glPolygonMode(GL_LINE) and (GL_POINT), for independent triangles, quads, polygons, strips and
fans: edge j of a decomposed triangle is drawn where the primitive has it and v_j's flag is set."""
import textwrap

import pytest

import glenv
from glenv.gl import *  # noqa: F403
from test_core_oracle import check

SCENES = {
    "immediate-polygon-quads-triangles": """
        flat2d()
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glLineWidth(2.0)
        glBegin(GL_POLYGON)
        for i in range(7):
            a = 2 * math.pi * i / 7
            glEdgeFlag(i % 3 != 1)
            glColor3f(1, 0.5 + 0.5 * math.cos(a), 0.3)
            glVertex2f(-0.6 + 0.45 * math.cos(a), 0.45 + 0.45 * math.sin(a))
        glEnd()
        glBegin(GL_QUADS)
        glColor3f(0.2, 1, 0.4)
        glEdgeFlag(GL_TRUE); glVertex2f(0.1, 0.1); glEdgeFlag(GL_FALSE); glVertex2f(1.0, 0.1)
        glEdgeFlagv([GL_TRUE]); glVertex2f(1.0, 0.9); glVertex2f(0.1, 0.9)
        glEnd()
        record('flag', glGetIntegerv(GL_EDGE_FLAG))
        glPushAttrib(GL_CURRENT_BIT)
        glEdgeFlag(GL_FALSE)
        record('inside', glGetIntegerv(GL_EDGE_FLAG))
        glPopAttrib()
        record('after-pop', glGetIntegerv(GL_EDGE_FLAG))
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
        glPointSize(4.0)
        glBegin(GL_TRIANGLES)
        glColor3f(0.4, 0.6, 1)
        for i, (x, y) in enumerate(((-1, -0.9), (-0.2, -0.9), (-0.6, -0.1), (0.0, -0.9), (0.8, -0.9), (0.4, -0.1))):
            glEdgeFlag(i not in (1, 5))
            glVertex2f(x, y)
        glEnd()
        glEdgeFlag(GL_TRUE)
    """,
    "strip-and-fan": """
        flat2d()
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glLineWidth(2.0)
        for mode, x in ((GL_TRIANGLE_STRIP, -1.1), (GL_TRIANGLE_FAN, 0.1)):
            glBegin(mode)
            for i, (dx, dy) in enumerate(((0, -0.8), (0.2, 0.7), (0.4, -0.7), (0.6, 0.8), (0.9, -0.8))):
                glEdgeFlag(i % 2 == 0)
                glColor3f(1, 1 - 0.2 * i, 0.2 * i)
                glVertex2f(x + dx, dy)
            glEnd()
        glEdgeFlag(GL_TRUE)
    """,
    "arrays-and-lists": """
        flat2d()
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glLineWidth(2.0)
        vertices = np.array([[-1.0, -0.9], [-0.2, -0.9], [-0.2, -0.1], [-1.0, -0.1],
                             [0.1, -0.9], [1.0, -0.9], [1.0, -0.1], [0.1, -0.1]], np.float32)
        flags = np.array([1, 0, 1, 1, 0, 1, 1, 0], np.uint8)
        glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, vertices)
        glEnableClientState(GL_EDGE_FLAG_ARRAY); glEdgeFlagPointer(0, flags.tobytes())  # bytes: both PyOpenGLs pass them as is
        record('array', (glIsEnabled(GL_EDGE_FLAG_ARRAY), glGetIntegerv(GL_EDGE_FLAG_ARRAY_STRIDE)))
        glColor3f(1, 0.8, 0.2)
        glDrawArrays(GL_QUADS, 0, 4)
        glColor3f(0.3, 1, 0.9)
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, np.array([4, 5, 6, 4, 6, 7], np.uint32))
        glDisableClientState(GL_EDGE_FLAG_ARRAY); glDisableClientState(GL_VERTEX_ARRAY)
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glBegin(GL_POLYGON)
        glColor3f(1, 0.3, 0.8)
        for i, (x, y) in enumerate(((-0.9, 0.1), (0.0, 0.1), (0.3, 0.5), (0.0, 0.9), (-0.9, 0.9))):
            glEdgeFlag(i != 2)
            glVertex2f(x, y)
        glEnd()
        glEdgeFlag(GL_TRUE)
        glEndList()
        glCallList(lst)
        record('after-list', glGetIntegerv(GL_EDGE_FLAG))
    """,
}


@pytest.mark.usefixtures("needs_oracle")
@pytest.mark.parametrize("name", list(SCENES))
def test_edge_flags(name):
    check(textwrap.dedent(SCENES[name]), f"edge-flags-{name}")


def test_cleared_flags_draw_no_edges():
    ctx = glenv.Context(32, 32)
    try:
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glBegin(GL_TRIANGLES)
        glEdgeFlag(GL_FALSE)
        glVertex2f(-0.9, -0.9); glVertex2f(0.9, -0.9); glVertex2f(0.0, 0.9)
        glEnd()
        assert not ctx.read_pixels()[..., :3].any()
        glEdgeFlag(GL_TRUE)
        glBegin(GL_TRIANGLES)
        glVertex2f(-0.9, -0.9); glVertex2f(0.9, -0.9); glVertex2f(0.0, 0.9)
        glEnd()
        assert ctx.read_pixels()[..., :3].any()
    finally:
        ctx.close()
