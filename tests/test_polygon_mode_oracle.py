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


# Two-sided lighting and polygon offset are draw-pipeline stages on Mesa too: the same split.
# (The hidden scene of issue 11: linear fog, a local-viewer spot light and two-sided lighting
# differed in the rows nearest the camera, where its floor quads are largest.)
FLOOR = """
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 50.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
    glRotatef(15, 1, 0, 0); glTranslatef(0.0, -1.0, -3.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 1.0); glFogf(GL_FOG_END, 12.0)
    glFogfv(GL_FOG_COLOR, (0.5, 0.5, 0.6, 1.0))
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, {two_side})
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 2.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (0.0, -1.0, -0.3))
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0)
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.8, 0.8, 0.8, 1)); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0)
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.9, 0.2, 0.2, 1))
    if {offset}:
        glEnable(GL_POLYGON_OFFSET_FILL); glPolygonOffset(1.0, 1.0)
    glNormal3f(0, 1, 0)
    glBegin({mode})
    for i in range(4):
        for j in range(4):
            x0, z0 = -6 + 3 * i, -10 + 3.5 * j
            x1, z1 = x0 + 3, z0 + 3.5
            if {mode} == GL_QUADS:
                glVertex3f(x0, 0, z0); glVertex3f(x0, 0, z1); glVertex3f(x1, 0, z1); glVertex3f(x1, 0, z0)
    glEnd()
    if {mode} == GL_POLYGON:
        for i in range(4):
            glBegin(GL_POLYGON)
            for (dx, dz) in ((0, 0), (0, 14), (3, 14), (3, 7), (2, 0)):
                glVertex3f(-6 + 3 * i + dx, 0, -10 + dz)
            glEnd()
"""
PIPELINE_CASES = {
    "two-sided-quads": dict(two_side="GL_TRUE", offset=False, mode="GL_QUADS"),
    "offset-quads": dict(two_side="GL_FALSE", offset=True, mode="GL_QUADS"),
    "two-sided-polygons": dict(two_side="GL_TRUE", offset=False, mode="GL_POLYGON"),
    "plain-quads": dict(two_side="GL_FALSE", offset=False, mode="GL_QUADS"),
}


@pytest.mark.parametrize("name", list(PIPELINE_CASES))
def test_draw_pipeline_split(name):
    check(textwrap.dedent(FLOOR).format(**PIPELINE_CASES[name]), f"pipeline-{name}")


OFFSCREEN = """
    flat2d()
    glBegin(GL_QUADS)
    glColor3f(1, 0, 0); glVertex2f({x}, -0.8)
    glColor3f(0, 1, 0); glVertex2f(0.8, -0.8)
    glColor3f(0, 0, 1); glVertex2f(0.8, 0.8)
    glColor3f(1, 1, 0); glVertex2f(-0.8, 0.8)
    glEnd()
"""


@pytest.mark.parametrize("x", [-0.8, -1.5, -40.0])
def test_a_vertex_outside_the_view_volume_splits_like_the_pipeline(x):
    # Mesa clips such a primitive in its draw pipeline, splitting the quad (v0,v1,v3),(v1,v2,v3);
    # one wholly inside keeps (v0,v1,v2),(v0,v2,v3). Smooth colours show the diagonal.
    check(textwrap.dedent(OFFSCREEN).format(x=x), f"offscreen-quad{x}")
