"""Antialiased lines against Mesa: GL_LINE_SMOOTH as Mesa's aaline stage draws them (quads
with a coverage term), thin and wide, smooth and flat colours, strips and loops in perspective,
with line stipple, and GL_POLYGON_SMOOTH (which llvmpipe leaves aliased)."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

SCENES = {
    "widths-and-colours": """
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        glClearColor(0.05, 0.05, 0.15, 1); glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_LINE_SMOOTH); glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        for i, width in enumerate((0.5, 1.0, 1.5, 2.0, 3.5, 6.0)):
            glLineWidth(width)
            glBegin(GL_LINES)
            glColor4f(1.0, 0.2 * i, 0.1, 1.0); glVertex2f(8 + 30 * i, 10.3)
            glColor4f(0.1, 1.0, 0.5, 0.6); glVertex2f(28 + 30 * i, 150.6)
            glEnd()
        glShadeModel(GL_FLAT)
        glLineWidth(2.0)
        glBegin(GL_LINE_LOOP)
        glColor3f(1, 1, 0); glVertex2f(20, 60); glColor3f(0, 1, 1); glVertex2f(170, 70); glVertex2f(120, 120)
        glEnd()
    """,
    "perspective-strip-stippled": """
        perspective()
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_LINE_SMOOTH); glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE)
        glBegin(GL_LINE_STRIP)
        for i in range(40):
            a = i * 0.3
            glColor3f(0.5 + 0.5 * math.cos(a), 0.5, 0.5 + 0.5 * math.sin(a))
            glVertex3f(0.05 * i * math.cos(a), 0.05 * i * math.sin(a), -0.05 * i)
        glEnd()
        glLineStipple(2, 0x0F0F); glEnable(GL_LINE_STIPPLE)
        glBegin(GL_LINES); glColor3f(1, 1, 1); glVertex3f(-1.5, -1.2, 0); glVertex3f(1.5, -0.9, 0); glEnd()
    """,
    "polygon-smooth-is-aliased": """
        flat2d()
        glEnable(GL_POLYGON_SMOOTH); glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE)
        rgb_quad(-0.9, -0.7, 0.6, 0.8)
        glBegin(GL_TRIANGLES); glColor3f(1, 1, 1); glVertex2f(0.1, -0.9); glVertex2f(1.1, -0.2); glVertex2f(0.4, 0.9); glEnd()
    """,
}


@pytest.mark.parametrize("name", list(SCENES))
def test_smooth_lines(name):
    check(textwrap.dedent(SCENES[name]), f"smooth-{name}")
