"""Line and polygon stipple against Mesa: patterns and repeat factors on strips, loops and
independent lines (the counter continues along a strip and restarts per GL_LINES segment),
flat and smooth colours, polygon stipple aligned to the window, under the unpack state, in
display lists and glPushAttrib, and glGet of the state."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

SCENES = {
    "line-loop-lines": """
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        glEnable(GL_LINE_STIPPLE)
        glLineStipple(3, 0xAAAA)
        glBegin(GL_LINE_LOOP)
        glColor3f(1, 1, 0); glVertex2f(10, 60); glVertex2f(90, 62); glVertex2f(85, 100); glVertex2f(15, 96)
        glEnd()
        glLineStipple(2, 0x1C47)
        glShadeModel(GL_FLAT)
        glBegin(GL_LINES)
        for i in range(6):
            glColor3f(0.2, 0.5 + 0.1 * i, 1.0); glVertex2f(110 + 10 * i, 5); glVertex2f(120 + 12 * i, 115)
        glEnd()
        record('repeat', glGetIntegerv(GL_LINE_STIPPLE_REPEAT))
        record('pattern', glGetIntegerv(GL_LINE_STIPPLE_PATTERN))
    """,
    "line-stipple-wide-and-list": """
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glLineStipple(5, 0x1C47)
        glEnable(GL_LINE_STIPPLE)
        glLineWidth(5.0)
        glBegin(GL_LINES); glVertex2f(10, 20); glVertex2f(180, 20); glEnd()
        glLineWidth(1.0)
        glBegin(GL_LINE_STRIP)
        for i in range(12):
            glVertex2f(10 + 15 * i, 60 + (i % 3) * 20)
        glEnd()
        glEndList()
        glPushAttrib(GL_LINE_BIT)
        glCallList(lst)
        glPopAttrib()
        record('enabled-after-pop', glIsEnabled(GL_LINE_STIPPLE))
        glColor3f(1, 0, 0)
        glBegin(GL_LINES); glVertex2f(10, 140); glVertex2f(180, 130); glEnd()
    """,
    "polygon-stipple": """
        flat2d()
        glClearColor(0.1, 0.1, 0.3, 1); glClear(GL_COLOR_BUFFER_BIT)
        pattern = bytes((r * 37 + c * 11 + (r * c) % 7) & 0xFF for r in range(32) for c in range(4))
        glPolygonStipple(pattern)
        glEnable(GL_POLYGON_STIPPLE)
        rgb_quad(-1.1, -0.9, 0.3, 0.9)
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE)
        glPolygonStipple(bytes([0xF0, 0x0F, 0x33, 0xCC] * 32))
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 1, 1); glVertex2f(0.1, -0.9); glVertex2f(1.1, -0.5); glVertex2f(0.6, 0.9)
        glEnd()
        glColor3f(1, 0, 0)
        glBegin(GL_LINES); glVertex2f(-1, 0.95); glVertex2f(1, 0.95); glEnd()  # lines are not polygon-stippled
        record('stipple', glGetPolygonStipple())
    """,
    "polygon-stipple-attrib-list": """
        perspective()
        glEnable(GL_DEPTH_TEST)
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glPolygonStipple(bytes([0xAA, 0xAA, 0xAA, 0xAA, 0x55, 0x55, 0x55, 0x55] * 16))
        glEndList()
        glPushAttrib(GL_POLYGON_STIPPLE_BIT)
        glCallList(lst)
        glEnable(GL_POLYGON_STIPPLE)
        light_on(0)
        sphere(1.2, 24, 16)
        glPopAttrib()
        record('after-pop', glGetPolygonStipple())
        glDisable(GL_LIGHTING)
        glTranslatef(0.8, 0.5, 0.5)
        rgb_quad(-0.5, -0.5, 0.5, 0.5)
    """,
}


@pytest.mark.parametrize("name", list(SCENES))
def test_stipple(name, oracle):
    source = textwrap.dedent(SCENES[name])
    if oracle.info["pyopengl_version"].startswith("3."):
        # PyOpenGL 3.1's glGetPolygonStipple() raises inside its own converters (4.0 returns
        # the pattern, as glenv does): under 3.1 the frames are compared without that query.
        source = "\n".join(line for line in source.splitlines() if "glGetPolygonStipple" not in line)
    check(source, f"stipple-{name}")


STRIP = """
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
    glLineStipple(1, 0x0F0F)
    glEnable(GL_LINE_STIPPLE)
    glBegin(GL_LINE_STRIP)
    for i in range(7):
        glColor3f(i / 6.0, 1 - i / 6.0, 0.5); glVertex2f(8 + 26 * i, 150 - 13 * (i % 2))
    glEnd()
"""


def test_stipple_counter_continues_along_a_strip():
    # The counter steps ceil(length) per segment; Mesa's float32 window coordinates can put a
    # length of exactly 26 a hair over it (in a 192-wide window, not in an 80-wide one), so
    # later segments may start one pixel further along the pattern: a few dash ends differ
    # (about 0.1% of pixels). A counter restarted per segment would differ on most dashes.
    stats = check(textwrap.dedent(STRIP), "stipple-strip", rms=8.0)
    assert stats.bad_fraction <= 0.002
