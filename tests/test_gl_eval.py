"""Evaluators (glenv.gl.eval) against Mesa: frames of evaluated curves and surfaces, and the
state glGetMap / glGet report, on both sides of the oracle.

Scenes: a lit Bezier surface with GL_AUTO_NORMAL (GL_FILL), a rational one (GL_MAP2_VERTEX_4),
a textured surface (GL_MAP2_TEXTURE_COORD_2), colours and normals from their own maps, the
GL_LINE and GL_POINT meshes, glEvalCoord/glEvalPoint inside glBegin, 1D curves with colour
maps, and a display list that defines its map and mesh under GL_COMPILE.  The records compare
glGetMap's GL_COEFF/GL_ORDER/GL_DOMAIN, the grid queries, the enables across glPushAttrib
(GL_EVAL_BIT) and Mesa's error codes (with the state unchanged after each).
"""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O

W, H = 160, 128

pytestmark = pytest.mark.usefixtures("needs_oracle")

PRELUDE = '''
import math
import numpy as np
from OpenGL.GL import *

def view():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6, 0.6, -0.48, 0.48, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.0)
    glRotatef(-55.0, 1.0, 0.0, 0.0)
    glRotatef(20.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)

def lit():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.8, 0.6, 0.3, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)

def patch(n=4, height=0.8):
    """n x n control points over [-1.5, 1.5]^2 with a bump (float32, as PyOpenGL sends them)."""
    pts = np.zeros((n, n, 3), np.float32)
    for i in range(n):
        for j in range(n):
            x, y = -1.5 + 3.0 * i / (n - 1), -1.5 + 3.0 * j / (n - 1)
            pts[i, j] = (x, y, height * math.sin(1.7 * x) * math.cos(1.3 * y))
    return pts
'''


def program(body):
    return PRELUDE + "\n\ndef draw():\n" + textwrap.indent(textwrap.dedent(body), "    ")


def check(body, name, **tolerances):
    comparison = O.compare_programs(program(body), W, H, **tolerances)
    comparison.assert_close(name=f"eval-{name}")
    assert comparison.oracle.frame[..., :3].astype(int).sum() > 20000, f"{name}: Mesa drew (almost) nothing"
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert list(ours) == list(mesa)
    for key, expected in mesa.items():
        np.testing.assert_allclose(np.asarray(ours[key], dtype=np.float64), np.asarray(expected, dtype=np.float64),
                                   rtol=1e-6, atol=1e-6, err_msg=key)


SCENES = {
    "lit_auto_normal": '''
        view(); lit()
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(4))
        glEnable(GL_MAP2_VERTEX_3)
        glEnable(GL_AUTO_NORMAL)
        glMapGrid2f(12, 0.0, 1.0, 10, 0.0, 1.0)
        glEvalMesh2(GL_FILL, 0, 12, 0, 10)
    ''',
    "lit_order6_sub_domain": '''
        view(); lit()
        glMap2d(GL_MAP2_VERTEX_3, -1.0, 2.0, 0.5, 3.0, patch(6, 1.1).astype(np.float64))
        glEnable(GL_MAP2_VERTEX_3)
        glEnable(GL_AUTO_NORMAL)
        glEnable(GL_NORMALIZE)
        glMapGrid2d(20, -1.0, 2.0, 16, 0.5, 3.0)
        glEvalMesh2(GL_FILL, 2, 18, 0, 16)
    ''',
    "rational_auto_normal": '''
        view(); lit()
        p = patch(3)
        pts = np.zeros((3, 3, 4), np.float32)
        w = np.array([[1.0, 0.5, 1.0], [2.0, 1.0, 0.7], [1.0, 1.5, 1.0]], np.float32)
        pts[..., :3] = p * w[..., None]
        pts[..., 3] = w
        glMap2f(GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, pts)
        glEnable(GL_MAP2_VERTEX_4)
        glEnable(GL_AUTO_NORMAL)
        glMapGrid2f(14, 0.0, 1.0, 14, 0.0, 1.0)
        glEvalMesh2(GL_FILL, 0, 14, 0, 14)
    ''',
    "textured_surface": '''
        view()
        img = np.zeros((16, 16, 3), np.uint8)
        img[...] = np.where(((np.arange(16)[:, None] // 2 + np.arange(16)[None, :] // 2) % 2)[..., None] > 0,
                            (250, 220, 40), (30, 90, 200))
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glEnable(GL_TEXTURE_2D)
        tc = np.array([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]], np.float32)
        glMap2f(GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, tc)
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(4))
        glEnable(GL_MAP2_TEXTURE_COORD_2)
        glEnable(GL_MAP2_VERTEX_3)
        glMapGrid2f(10, 0.0, 1.0, 10, 0.0, 1.0)
        glEvalMesh2(GL_FILL, 0, 10, 0, 10)
    ''',
    "color_and_normal_maps": '''
        view(); lit()
        glEnable(GL_COLOR_MATERIAL)
        col = np.array([[[1, 0, 0, 1], [0, 1, 0, 1]], [[0, 0, 1, 1], [1, 1, 0, 1]]], np.float32)
        nrm = np.array([[[-0.5, -0.5, 1], [-0.5, 0.5, 1]], [[0.5, -0.5, 1], [0.5, 0.5, 1]]], np.float32)
        glMap2f(GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, col)
        glMap2f(GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0, nrm)
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(3))
        for cap in (GL_MAP2_COLOR_4, GL_MAP2_NORMAL, GL_MAP2_VERTEX_3, GL_NORMALIZE):
            glEnable(cap)
        glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 1.0)
        glEvalMesh2(GL_FILL, 0, 8, 0, 8)
        glDisable(GL_LIGHTING)
        glNormal3f(0.0, 0.0, 1.0)
        record("current normal after the mesh", glGetFloatv(GL_CURRENT_NORMAL))
    ''',
    "line_and_point_meshes": '''
        view()
        glColor3f(0.9, 0.9, 0.3)
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(4))
        glEnable(GL_MAP2_VERTEX_3)
        glMapGrid2f(10, 0.0, 1.0, 8, 0.0, 1.0)
        glEvalMesh2(GL_LINE, 0, 10, 0, 8)
        glPointSize(3.0)
        glColor3f(1.0, 0.2, 0.2)
        glTranslatef(0.0, 0.0, 0.6)
        glEvalMesh2(GL_POINT, 1, 9, 2, 7)
    ''',
    "eval_coord_and_point": '''
        view()
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(4))
        glEnable(GL_MAP2_VERTEX_3)
        glMapGrid2f(6, 0.0, 1.0, 6, 0.0, 1.0)
        glColor3f(0.3, 0.9, 0.5)
        for j in range(6):
            glBegin(GL_QUAD_STRIP)
            for i in range(7):
                glEvalPoint2(i, j)
                glEvalCoord2f(i / 6.0, (j + 1) / 6.0)
            glEnd()
    ''',
    "curves": '''
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1.2, 1.2, -1.0, 1.0, -1, 1)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        glLineWidth(2.0)
        ctrl = np.array([[-1.0, -0.8, 0], [-0.5, 0.9, 0], [0.4, -0.9, 0], [1.0, 0.7, 0]], np.float32)
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, ctrl)
        col = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], np.float32)
        glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, col)
        glEnable(GL_MAP1_VERTEX_3)
        glEnable(GL_MAP1_COLOR_4)
        glMapGrid1f(30, 0.0, 1.0)
        glEvalMesh1(GL_LINE, 0, 30)
        glDisable(GL_MAP1_COLOR_4)
        glColor3f(1, 1, 1)
        glPointSize(4.0)
        glEvalMesh1(GL_POINT, 0, 30)
        w = np.array([1.0, 3.0, 0.5, 1.0], np.float32)
        rat = np.zeros((4, 4), np.float32)
        rat[:, :3] = (ctrl * 0.6 + np.float32([0, 0.2, 0])) * w[:, None]
        rat[:, 3] = w
        glMap1f(GL_MAP1_VERTEX_4, -1.0, 1.0, rat)
        glEnable(GL_MAP1_VERTEX_4)
        glColor3f(1.0, 0.5, 0.0)
        glBegin(GL_LINE_STRIP)
        for i in range(41):
            glEvalCoord1f(-1.0 + i / 20.0)
        glEnd()
    ''',
    "display_list": '''
        view(); lit()
        glEnable(GL_AUTO_NORMAL)
        glEnable(GL_MAP2_VERTEX_3)
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(4, 1.0))
        glMapGrid2f(10, 0.0, 1.0, 10, 0.0, 1.0)
        glEvalMesh2(GL_FILL, 0, 10, 0, 10)
        glEndList()
        # the list's map and grid are in place only once it has run
        order = np.zeros(2, np.float32)
        glGetMapfv(GL_MAP2_VERTEX_3, GL_ORDER, order)
        record("order before", order.copy())
        glCallList(lst)
        glGetMapfv(GL_MAP2_VERTEX_3, GL_ORDER, order)
        record("order after", order)
        record("grid after", glGetIntegerv(GL_MAP2_GRID_SEGMENTS))
    ''',
    "display_list_eval_coords": '''
        view(); lit()
        glEnable(GL_AUTO_NORMAL)
        # as libGLU's NURBS compile into a list: the list sets up and evaluates its own maps
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glPushAttrib(GL_EVAL_BIT)
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch(4, 0.9))
        glEnable(GL_MAP2_VERTEX_3)
        for j in range(8):
            glBegin(GL_TRIANGLE_STRIP)
            for i in range(9):
                glEvalCoord2f(i / 8.0, j / 8.0)
                glEvalCoord2f(i / 8.0, (j + 1) / 8.0)
            glEnd()
        glPopAttrib()
        glEndList()
        record("vertex map enabled before", glIsEnabled(GL_MAP2_VERTEX_3))
        glCallList(lst)
        record("vertex map enabled after", glIsEnabled(GL_MAP2_VERTEX_3))
    ''',
}


@pytest.mark.parametrize("name", sorted(SCENES))
def test_evaluated_frames_match_mesa(name):
    check(SCENES[name], name)


STATE = '''
import numpy as np
from OpenGL.GL import *

def draw():
    def err(fn, *args):
        try:
            fn(*args)
            return 0
        except Exception as e:  # GLError on both sides, .err its code
            return int(e.err)
    def getmap(target, query, n=32):
        for f, dt in ((glGetMapfv, np.float32), (glGetMapdv, np.float64), (glGetMapiv, np.int32)):
            v = np.zeros(n, dt)
            f(target, query, v)
            record(f"{f.__name__} {target:#x} {query:#x}", v)
    for target in (GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_INDEX, GL_MAP1_COLOR_4, GL_MAP1_NORMAL,
                   GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_TEXTURE_COORD_2,
                   GL_MAP2_COLOR_4):
        for query in (GL_COEFF, GL_ORDER, GL_DOMAIN):
            getmap(target, query)
    pts = (np.arange(2 * 3 * 3, dtype=np.float32).reshape(2, 3, 3) - 4.4) / 3.0
    glMap2f(GL_MAP2_VERTEX_3, -1.0, 2.5, 0.25, 4.0, pts)
    glMap1d(GL_MAP1_TEXTURE_COORD_2, 3.0, -1.0, np.array([[0.2, 1.6], [2.5, -3.5], [4.0, 0.5]]))
    for target in (GL_MAP2_VERTEX_3, GL_MAP1_TEXTURE_COORD_2):
        for query in (GL_COEFF, GL_ORDER, GL_DOMAIN):
            getmap(target, query)
    glMapGrid1f(7, -2.0, 3.0)
    glMapGrid2d(5, 0.5, 1.5, 9, -1.0, 0.0)
    for pname in (GL_MAP1_GRID_DOMAIN, GL_MAP1_GRID_SEGMENTS, GL_MAP2_GRID_DOMAIN, GL_MAP2_GRID_SEGMENTS,
                  GL_MAX_EVAL_ORDER):
        record(f"get {pname:#x}", glGetFloatv(pname))
    # errors, the state unchanged after each
    bad = {
        "u1 == u2": lambda: glMap2f(GL_MAP2_VERTEX_3, 1.0, 1.0, 0.0, 1.0, pts),
        "v1 == v2": lambda: glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 2.0, 2.0, pts),
        "target": lambda: glMap2f(GL_TEXTURE_2D, 0.0, 1.0, 0.0, 1.0, pts),
        "map1 target to map2": lambda: glMap2f(GL_MAP1_VERTEX_3, 0.0, 1.0, 0.0, 1.0, pts),
        "stride": lambda: glMap2f(GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, pts),
        "order 31": lambda: glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((31, 3), np.float32)),
        "map1 u1 == u2": lambda: glMap1f(GL_MAP1_VERTEX_3, 2.0, 2.0, np.zeros((3, 3), np.float32)),
        "grid1 0": lambda: glMapGrid1f(0, 0.0, 1.0),
        "grid2 vn 0": lambda: glMapGrid2f(3, 0.0, 1.0, 0, 0.0, 1.0),
        "mesh1 fill": lambda: glEvalMesh1(GL_FILL, 0, 3),
        "mesh2 mode": lambda: glEvalMesh2(GL_TRIANGLES, 0, 3, 0, 3),
        "getmap query": lambda: glGetMapfv(GL_MAP2_VERTEX_3, GL_TEXTURE_2D, np.zeros(4, np.float32)),
        "getmap target": lambda: glGetMapfv(GL_TEXTURE_2D, GL_ORDER, np.zeros(4, np.float32)),
    }
    for what, call in bad.items():
        record("error " + what, err(call))
    glActiveTexture(GL_TEXTURE1)
    record("error active texture 1", err(lambda: glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, pts)))
    glActiveTexture(GL_TEXTURE0)
    getmap(GL_MAP2_VERTEX_3, GL_COEFF)
    getmap(GL_MAP2_VERTEX_3, GL_DOMAIN)
    record("grid2 after errors", glGetFloatv(GL_MAP2_GRID_DOMAIN))
    # GL_EVAL_BIT keeps the enables and the grids, not the maps
    glEnable(GL_MAP2_VERTEX_3)
    glPushAttrib(GL_EVAL_BIT)
    glDisable(GL_MAP2_VERTEX_3)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_MAP1_COLOR_4)
    glMapGrid1f(3, 0.0, 9.0)
    glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, np.ones((2, 4), np.float32) * 0.5)
    glPopAttrib()
    for cap in (GL_MAP2_VERTEX_3, GL_AUTO_NORMAL, GL_MAP1_COLOR_4):
        record(f"enabled {cap:#x}", glIsEnabled(cap))
    record("grid1 popped", glGetFloatv(GL_MAP1_GRID_DOMAIN))
    getmap(GL_MAP1_COLOR_4, GL_COEFF)
    glPushAttrib(GL_ENABLE_BIT)
    glDisable(GL_MAP2_VERTEX_3)
    glPopAttrib()
    record("enable bit", glIsEnabled(GL_MAP2_VERTEX_3))
'''


def test_map_state_and_errors_match_mesa():
    mesa = O.run_oracle(STATE, 16, 16)
    assert mesa.error is None, mesa.error
    ours = O.run_glenv(STATE, 16, 16)
    assert ours.error is None, ours.error
    assert list(ours.records) == list(mesa.records)
    for key, expected in mesa.records.items():
        np.testing.assert_allclose(np.asarray(ours.records[key], dtype=np.float64),
                                   np.asarray(expected, dtype=np.float64), rtol=1e-6, atol=1e-6, err_msg=key)
    assert mesa.records["error stride"] == 0x501 and mesa.records["error target"] == 0x500


# -- no oracle needed ------------------------------------------------------------------------


def test_errors_inside_begin_leave_the_map(glenv_ctx):
    """glMap2f, glMapGrid2f and glEvalMesh2 between glBegin and glEnd: GL_INVALID_OPERATION,
    the map untouched (PyOpenGL defers errors inside glBegin, so Mesa is not asked here)."""
    import glenv.gl as gl
    from glenv.errors import GLError

    pts = np.arange(2 * 2 * 3, dtype=np.float32).reshape(2, 2, 3)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, pts)
    gl.glBegin(gl.GL_POINTS)
    for call in (lambda: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 2.0, 0.0, 1.0, pts * 2),
                 lambda: gl.glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0),
                 lambda: gl.glEvalMesh2(gl.GL_FILL, 0, 1, 0, 1)):
        with pytest.raises(GLError) as info:
            call()
        assert info.value.err == gl.GL_INVALID_OPERATION
    gl.glEnd()
    assert np.array_equal(gl.glGetMapfv(gl.GL_MAP2_VERTEX_3, gl.GL_COEFF), pts.ravel())
    assert list(gl.glGetMapfv(gl.GL_MAP2_VERTEX_3, gl.GL_DOMAIN)) == [0.0, 1.0, 0.0, 1.0]
    assert list(gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)) == [1, 1]


def test_eval_coord_restores_the_current_attributes(glenv_ctx):
    """An evaluated colour and normal belong to that vertex only (Mesa's vbo restores them)."""
    import glenv.gl as gl

    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.array([[0, 0, 0], [1, 1, 0]], np.float32))
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, np.array([[1, 0, 0, 1], [0, 0, 1, 1]], np.float32))
    gl.glMap1f(gl.GL_MAP1_NORMAL, 0.0, 1.0, np.array([[1, 0, 0], [0, 1, 0]], np.float32))
    for cap in (gl.GL_MAP1_VERTEX_3, gl.GL_MAP1_COLOR_4, gl.GL_MAP1_NORMAL):
        gl.glEnable(cap)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glEvalCoord1f(0.0)
    gl.glEvalCoord1f(1.0)
    gl.glEnd()
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), (0.25, 0.5, 0.75, 1.0))
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), (0.0, 0.0, 1.0))
