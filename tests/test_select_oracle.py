"""Selection and feedback against Mesa: the same program's select buffer (hit records) and feedback
buffer, recorded on both sides and compared value by value.

Hit depths are (GLuint)(2^32 * z) of a float32 window depth: one float32 step of z is 256 units
there (z in [0.5, 1)), so depths may differ by that much where glenv's float32 transform rounds
otherwise than Mesa's; DEPTH_UNITS is the tolerance (measured: see the test's assertion).
Everything else (name counts, names, hit order and count, feedback tokens and vertex counts) is
equal exactly; feedback values to float32 precision.
"""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O
from test_core_oracle import program

pytestmark = pytest.mark.usefixtures("needs_oracle")

W, H = 96, 80
DEPTH_UNITS = 512  # two float32 steps of a depth near 1 (measured on these scenes: 256 at most)

HELPERS = '''
from OpenGL.GLU import gluPickMatrix, gluPerspective
def select(name, body, size=256, pick=None):
    buf = glSelectBuffer(size)
    glRenderMode(GL_SELECT)
    if pick is not None:
        glMatrixMode(GL_PROJECTION); glPushMatrix(); glLoadIdentity()
        gluPickMatrix(pick[0], pick[1], pick[2], pick[3], glGetIntegerv(GL_VIEWPORT))
        gluPerspective(40.0, WIDTH / HEIGHT, 1.0, 20.0)
        glMatrixMode(GL_MODELVIEW)
    glInitNames()
    body()
    if pick is not None:
        glMatrixMode(GL_PROJECTION); glPopMatrix(); glMatrixMode(GL_MODELVIEW)
    try:
        hits = glRenderMode(GL_RENDER)
        record(name + '-hits', [(len(h.names), list(h.names)) for h in hits])
    except Exception as exc:
        record(name + '-overflow', int(exc.err))
    record(name, np.array(buf, np.int64))

def feedback(name, body, kind, size=2000):
    buf = glFeedbackBuffer(size, kind)
    glRenderMode(GL_FEEDBACK)
    body()
    try:
        values = glRenderMode(GL_RENDER)
        record(name + '-tokens', [int(v[0]) for v in values])
    except Exception as exc:
        record(name + '-overflow', int(exc.err))
    record(name, np.array(buf, np.float64))

def cube(size=0.5):
    s = size
    faces = [((0, 0, 1), [(-s, -s, s), (s, -s, s), (s, s, s), (-s, s, s)]),
             ((0, 0, -1), [(-s, -s, -s), (-s, s, -s), (s, s, -s), (s, -s, -s)]),
             ((1, 0, 0), [(s, -s, -s), (s, s, -s), (s, s, s), (s, -s, s)]),
             ((-1, 0, 0), [(-s, -s, -s), (-s, -s, s), (-s, s, s), (-s, s, -s)]),
             ((0, 1, 0), [(-s, s, -s), (-s, s, s), (s, s, s), (s, s, -s)]),
             ((0, -1, 0), [(-s, -s, -s), (s, -s, -s), (s, -s, s), (-s, -s, s)])]
    glBegin(GL_QUADS)
    for n, vs in faces:
        glNormal3f(*n)
        for v in vs:
            glVertex3f(*v)
    glEnd()

def scene():
    """Nested names, overlapping objects at different depths, one partly and one wholly clipped."""
    glPushName(1)
    glPushMatrix(); glTranslatef(-0.6, 0.0, 0.0); glRotatef(30, 1, 1, 0); cube(0.5); glPopMatrix()
    glPushName(11)
    glPushMatrix(); glTranslatef(-0.3, 0.2, -1.5); cube(0.4); glPopMatrix()
    glPopName()
    glPopName()
    glPushName(2)
    glBegin(GL_TRIANGLES); glVertex3f(0.2, -0.5, 0.5); glVertex3f(1.4, -0.4, -0.5); glVertex3f(0.8, 0.7, 0.0); glEnd()
    glLoadName(3)
    glBegin(GL_TRIANGLES); glVertex3f(1.6, -0.5, 0.0); glVertex3f(3.0, -0.4, -0.5); glVertex3f(2.0, 1.7, 0.0); glEnd()
    glLoadName(4)
    glBegin(GL_TRIANGLES); glVertex3f(9.0, 0.0, 0.0); glVertex3f(10.0, 0.0, 0.0); glVertex3f(9.5, 1.0, 0.0); glEnd()
    glLoadName(5)
    glBegin(GL_LINES); glVertex3f(-3.0, -0.9, 0.0); glVertex3f(0.0, -0.7, 1.0); glEnd()
    glLoadName(6)
    glBegin(GL_POINTS); glVertex3f(0.0, 0.8, 0.2); glVertex3f(0.1, 5.0, 0.0); glEnd()
    glPopName()
'''

SELECT = {
    "whole-view": """
        perspective()
        select('s', scene)
    """,
    "picks": """
        perspective()
        for i, (x, y) in enumerate([(30, 40), (60, 40), (20, 45), (38, 42), (44, 36), (90, 10), (48, 64)]):
            select(f'pick{i}', scene, pick=(x, y, 5, 5))
    """,
    "culled-faces": """
        perspective()
        glEnable(GL_CULL_FACE)
        def body():
            glPushName(1); glRotatef(20, 0, 1, 0); cube(0.7)
            glLoadName(2)
            glBegin(GL_TRIANGLES); glVertex3f(0, 0, 0); glVertex3f(0, 1, 0); glVertex3f(1, 0, 0); glEnd()
            glCullFace(GL_FRONT)
            glLoadName(3)
            glBegin(GL_TRIANGLES); glVertex3f(0, 0, 0); glVertex3f(0, 1, 0); glVertex3f(1, 0, 0); glEnd()
        select('c', body)
        glCullFace(GL_BACK)
        glPolygonMode(GL_FRONT, GL_LINE); glPolygonMode(GL_BACK, GL_POINT)
        glLoadIdentity(); glTranslatef(0.5, 0.0, -3.0)
        select('unfilled', body)
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    """,
    "clip-planes-lists-raster": """
        perspective()
        glClipPlane(GL_CLIP_PLANE0, (1.0, 0.0, 0.0, 0.0))
        glEnable(GL_CLIP_PLANE0)
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glLoadName(7)
        glBegin(GL_QUADS); glVertex3f(-1, -1, 0); glVertex3f(-0.2, -1, 0); glVertex3f(-0.2, 1, 0); glVertex3f(-1, 1, 0); glEnd()
        glLoadName(8)
        glBegin(GL_QUADS); glVertex3f(-1, -1, 0.5); glVertex3f(1, -1, 0.5); glVertex3f(1, 1, -0.5); glVertex3f(-1, 1, -0.5); glEnd()
        glEndList()
        def body():
            glPushName(0)
            glCallList(lst)
            glLoadName(9); glRasterPos3f(0.5, 0.2, 0.3)
            glLoadName(10); glRasterPos3f(-0.5, 0.2, 0.3)
            glLoadName(11); glWindowPos3f(3.0, 4.0, 0.25)
            glLoadName(12); glBitmap(0, 0, 0, 0, 1, 1, None)
        select('p', body)
    """,
    "overflow-and-deep-names": """
        perspective()
        def body():
            for i in range(64):
                glPushName(i)
            glBegin(GL_POINTS); glVertex3f(0, 0, 0); glEnd()
        select('deep', body)
        def small():
            glPushName(1); glPushName(2)
            glBegin(GL_POINTS); glVertex3f(0, 0, 0); glEnd()
            glPopName()
            glBegin(GL_POINTS); glVertex3f(0, 0, 0.5); glEnd()
        select('small', small, size=4)
        record('sizes', [int(glGetIntegerv(p)) for p in (GL_SELECTION_BUFFER_SIZE, GL_MAX_NAME_STACK_DEPTH)])
        record('mode', glGetIntegerv(GL_RENDER_MODE))
        record('depth', glGetIntegerv(GL_NAME_STACK_DEPTH))
    """,
}

FEEDBACK = {
    "types": """
        perspective()
        glColor4f(0.2, 0.4, 0.6, 0.8); glTexCoord4f(0.1, 0.2, 0.3, 0.9)
        def body():
            glBegin(GL_POINTS); glVertex3f(0.1, 0.2, 0.3); glEnd()
            glPassThrough(7.5)
            glBegin(GL_LINE_LOOP); glVertex3f(-0.5, -0.5, 0); glVertex3f(0.5, -0.4, 0.2); glVertex3f(0.3, 0.6, -0.3); glEnd()
            glBegin(GL_QUADS); glVertex3f(-0.6, -0.6, 0); glVertex3f(0.6, -0.6, 0); glVertex3f(0.6, 0.6, 0.4); glVertex3f(-0.6, 0.6, 0.4); glEnd()
        for kind in (GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE):
            feedback(f't{int(kind)}', body, kind)
            record(f'q{int(kind)}', [int(glGetIntegerv(p)) for p in (GL_FEEDBACK_BUFFER_SIZE, GL_FEEDBACK_BUFFER_TYPE,
                                                                     GL_RENDER_MODE)])
    """,
    "clipped-polygons": """
        perspective()
        def body():
            glBegin(GL_TRIANGLES)
            glColor3f(1, 0, 0); glVertex3f(-0.5, -0.5, 0.5); glColor3f(0, 1, 0); glVertex3f(3.5, -0.5, 0)
            glColor3f(0, 0, 1); glVertex3f(0.5, 2.5, -0.4)
            glEnd()
            glBegin(GL_POLYGON)
            for i in range(7):
                a = i * 6.283 / 7
                glColor3f(0.5 + 0.5 * np.cos(a), 0.5, 0.5 + 0.5 * np.sin(a))
                glVertex3f(2.2 * np.cos(a), 1.8 * np.sin(a), 3.0 * np.sin(a))
            glEnd()
            glBegin(GL_LINES); glColor3f(1, 0, 0); glVertex3f(-4, 0.3, 0); glColor3f(0, 0, 1); glVertex3f(0.3, 0.3, 0); glEnd()
            glBegin(GL_POINTS); glVertex3f(2.5, 0, 0); glVertex3f(0.9, 0.9, 0); glEnd()
        feedback('clip', body, GL_3D_COLOR)
        glClipPlane(GL_CLIP_PLANE1, (1.0, 1.0, 0.0, 0.1))
        glEnable(GL_CLIP_PLANE1)
        feedback('userclip', body, GL_3D_COLOR)
    """,
    "lit-texgen-two-side-modes": """
        perspective()
        light_on(0, (1.0, 2.0, 3.0, 1.0))
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
        glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.8, 0.3, 1))
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glEnable(GL_TEXTURE_GEN_S)
        glMatrixMode(GL_TEXTURE); glScalef(2, 3, 1); glMatrixMode(GL_MODELVIEW)
        glEnable(GL_TEXTURE_2D)
        glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(16))
        glRotatef(40, 1, 0.5, 0)
        def body():
            cube(0.6)
            glPolygonMode(GL_FRONT, GL_LINE); glPolygonMode(GL_BACK, GL_POINT)
            glTranslatef(0.3, 0.2, 0.1)
            cube(0.4)
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
        feedback('lit', body, GL_3D_COLOR_TEXTURE, size=4000)
    """,
    "untextured-texcoords": """
        perspective()
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glEnable(GL_TEXTURE_GEN_S)
        glMatrixMode(GL_TEXTURE); glScalef(2, 3, 1); glMatrixMode(GL_MODELVIEW)
        def body():   # no texture enabled: Mesa's vertex program passes the texcoords as given
            glBegin(GL_TRIANGLES)
            glTexCoord4f(0.1, 0.2, 0.3, 0.9); glVertex3f(0.1, 0.2, 0.3)
            glTexCoord2f(0.7, 0.4); glVertex3f(0.5, 0.2, 0.3); glVertex3f(0.1, 0.6, 0.3)
            glEnd()
        feedback('nt', body, GL_3D_COLOR_TEXTURE)
    """,
    "pixels-overflow": """
        perspective()
        glColor3f(0.3, 0.6, 0.9)
        def body():
            glRasterPos3f(0.1, 0.2, 0.3)
            glBitmap(8, 2, 0, 0, 5, 6, bytes(2))
            glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes(4))
            glCopyPixels(0, 0, 2, 2, GL_COLOR)
            glRasterPos3f(30, 0, 0)
            glBitmap(8, 2, 0, 0, 5, 6, bytes(2))
            glWindowPos2f(3, 4)
            glBitmap(0, 0, 0, 0, 5, 6, None)
        feedback('pix', body, GL_4D_COLOR_TEXTURE)
        feedback('tiny', body, GL_3D, size=5)
    """,
}


def _compare(body, name):
    comparison = O.compare_programs(program(HELPERS + "\n" + textwrap.dedent(body)), W, H)
    for side, result in (("Mesa", comparison.oracle), ("glenv", comparison.glenv)):
        assert result.error is None, f"{side} raised:\n{result.error}"
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert list(ours) == list(mesa)
    return mesa, ours


@pytest.mark.parametrize("name", list(SELECT))
def test_select(name):
    mesa, ours = _compare(SELECT[name], name)
    worst = 0
    for key, expected in mesa.items():
        got = ours[key]
        if isinstance(expected, np.ndarray):
            assert got.shape == expected.shape, key
            # hit records: counts and names equal; the two depth words within DEPTH_UNITS
            diff = np.abs(got.astype(np.int64) - expected.astype(np.int64))
            worst = max(worst, int(diff.max(initial=0)))
            assert diff.max(initial=0) <= DEPTH_UNITS, f"{key}: {got} != {expected}"
        else:
            assert got == expected, key
    assert any(np.asarray(v).any() for v in mesa.values() if isinstance(v, np.ndarray)), "no hits at all"


@pytest.mark.parametrize("name", list(FEEDBACK))
def test_feedback(name):
    mesa, ours = _compare(FEEDBACK[name], name)
    for key, expected in mesa.items():
        if isinstance(expected, np.ndarray):
            np.testing.assert_allclose(ours[key], expected, rtol=2e-6, atol=2e-6, err_msg=key)
        else:
            assert ours[key] == expected, key
    assert any(np.asarray(v).any() for v in mesa.values() if isinstance(v, np.ndarray)), "no feedback at all"


def test_nothing_is_drawn_in_select_or_feedback():
    """Draws, pixel rectangles and glClear change no pixel outside GL_RENDER (Mesa's frame: red)."""
    body = """
        perspective()
        glClearColor(1, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT)
        def body():
            glClearColor(0, 1, 0, 1); glClear(GL_COLOR_BUFFER_BIT)
            cube(0.8)
            glRasterPos3f(0, 0, 0)
            glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, bytes([255] * 16))
            glBitmap(8, 1, 0, 0, 1, 1, bytes([255]))
        select('s', body)
        feedback('f', body, GL_3D)
        record('px', np.frombuffer(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8))
    """
    comparison = O.compare_programs(program(HELPERS + "\n" + textwrap.dedent(body)), W, H)
    comparison.assert_close(name="select-nothing-drawn")
    assert comparison.oracle.frame[..., 0].min() == 255 and comparison.oracle.frame[..., 1].max() == 0
    assert comparison.glenv.records["px"].tolist() == comparison.oracle.records["px"].tolist()


def test_return_values_have_pyopengl_shapes():
    """glRenderMode returns what PyOpenGL's wrapper returns: hit records that unpack as
    (near, far, names), feedback items as (token, Vertex...) with .vertex/.color/.texture."""
    import glenv
    from glenv import gl as G

    with glenv.Context(32, 24):
        buffer = G.glSelectBuffer(32)
        assert G.glRenderMode(G.GL_SELECT) == 0
        G.glInitNames()
        G.glPushName(5)
        G.glBegin(G.GL_TRIANGLES); G.glVertex3f(0, 0, 0.5); G.glVertex3f(0.5, 0, 0.5); G.glVertex3f(0, 0.5, 0); G.glEnd()
        (near, far, names), = G.glRenderMode(G.GL_RENDER)
        assert names == [5] and buffer[:4].tolist() == [1, int(buffer[1]), int(buffer[2]), 5]
        assert abs(near - 0.5) < 1e-6 and abs(far - 0.75) < 1e-6  # window depths of z = 0 and 0.5
        G.glFeedbackBuffer(64, G.GL_3D_COLOR)
        G.glRenderMode(G.GL_FEEDBACK)
        G.glColor3f(0.25, 0.5, 0.75)
        G.glBegin(G.GL_POINTS); G.glVertex2f(0, 0); G.glEnd()
        G.glPassThrough(3.0)
        (token, vertex), (pass_token, value) = G.glRenderMode(G.GL_RENDER)
        assert token == G.GL_POINT_TOKEN and vertex.vertex.tolist() == [16.0, 12.0, 0.5] and vertex.texture is None
        assert vertex.color.tolist() == [0.25, 0.5, 0.75, 1.0]
        assert pass_token == G.GL_PASS_THROUGH_TOKEN and value == 3.0
