"""glPolygonMode against Mesa: with a mode other than GL_FILL, Mesa hands QUADS, QUAD_STRIP and
POLYGON to its draw module whole, which splits them along other diagonals than the filled path
does; the filled faces of the same draw then shade differently. Scenes mix modes per face."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

WAVE = """
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); top = 0.1 * math.tan(math.radians(22.5))
    glFrustum(-top * WIDTH / HEIGHT, top * WIDTH / HEIGHT, -top, top, 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
    glEnable(GL_DEPTH_TEST)
    glPolygonMode(GL_BACK, {back})
    glPolygonMode(GL_FRONT, {front})
    glTranslatef(0.0, 0.0, -12.0)
    glRotatef({angle}, 0.0, 1.0, 0.0)
    pts = [[((x / 5.0) - 4.5, (y / 5.0) - 4.5, math.sin(x / 5.0 * 40.0 / 360.0 * math.pi * 2.0))
            for y in range(46)] for x in range(46)]
"""
QUADS = """
    glBegin(GL_QUADS)
    for x in range(45):
        for y in range(45):
            glColor3f(0.0, 0.0, 0.0); glVertex3f(*pts[x][y])
            glColor3f(0.0, 0.5, 0.0); glVertex3f(*pts[x][y + 1])
            glColor3f(0.5, 0.5, 0.0); glVertex3f(*pts[x + 1][y + 1])
            glColor3f(0.0, 0.5, 0.5); glVertex3f(*pts[x + 1][y])
    glEnd()
"""
QUAD_STRIP = """
    for x in range(0, 45, 3):
        glBegin(GL_QUAD_STRIP)
        for y in range(46):
            glColor3f(y % 2, 0.5, 0.0); glVertex3f(*pts[x][y])
            glColor3f(0.0, 0.3 * (y % 3), 1.0); glVertex3f(*pts[x + 1][y])
        glEnd()
"""
POLYGON = """
    for x in range(0, 45, 5):
        for y in range(0, 45, 5):
            glBegin(GL_POLYGON)
            for k, (dx, dy) in enumerate(((0, 0), (2, 0), (4, 1), (4, 3), (2, 4), (0, 3))):
                glColor3f(k / 5.0, 1.0 - k / 5.0, 0.5); glVertex3f(*pts[x + dx][y + dy])
            glEnd()
"""
CASES = {
    "quads-line-front": dict(front="GL_LINE", back="GL_FILL", angle=0, body=QUADS),
    "quads-point-front": dict(front="GL_POINT", back="GL_FILL", angle=0, body=QUADS),
    "quads-line-back": dict(front="GL_FILL", back="GL_LINE", angle=180, body=QUADS),
    "quad-strip-line": dict(front="GL_LINE", back="GL_FILL", angle=30, body=QUAD_STRIP),
    "polygon-line": dict(front="GL_LINE", back="GL_FILL", angle=150, body=POLYGON),
    "polygon-fill-both-sides": dict(front="GL_FILL", back="GL_LINE", angle=20, body=POLYGON),
}


@pytest.mark.parametrize("name", list(CASES))
def test_polygon_mode_split(name):
    case = CASES[name]
    setup = textwrap.dedent(WAVE).format(**case)
    check(setup + textwrap.dedent(case["body"]), f"polygon-mode-{name}")
