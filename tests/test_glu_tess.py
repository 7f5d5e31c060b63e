"""glenv.glu's tessellator against the real libGLU.

tests/glu_tess_oracle.py holds the cases (convex and concave contours, holes, every
winding rule on self-intersecting stars and overlapping squares, boundary-only, edge
flags, gluTessNormal, coincident vertices, more than the 100-vertex cache, the _DATA
callbacks, the legacy gluBeginPolygon/gluNextContour, random polygons on a grid, the
error callbacks) and runs them, in its own process, on PyOpenGL's GLU (libGLU): every
callback in order, with the vertex data, the combine coordinates, inputs and weights.
Here the same cases run on glenv.glu.tess and must give the same events exactly.

Then one frame: a program that tessellates through glBegin/glVertex3dv/glEnd callbacks
drawn on Mesa and on glenv.  The last tests need no libGLU: they check what can be
checked by hand (areas covered per winding rule, PyOpenGL's calling conventions).
"""
import importlib.util
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import glenv.glu as glu
from glenv import enums

HERE = os.path.dirname(os.path.abspath(__file__))
ORACLE = os.path.join(HERE, "glu_tess_oracle.py")
_spec = importlib.util.spec_from_file_location("glu_tess_oracle", ORACLE)
cases = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(cases)


@pytest.fixture(scope="module")
def libglu_events():
    pytest.importorskip("OpenGL", reason="PyOpenGL is needed for the libGLU oracle")
    env = dict(os.environ, PYOPENGL_PLATFORM="egl")
    proc = subprocess.run([sys.executable, ORACLE], capture_output=True, text=True, env=env, timeout=120)
    if proc.returncode == cases.NO_ORACLE:
        pytest.skip(f"libGLU unavailable: {proc.stderr.strip()[-300:]}")
    assert proc.returncode == 0, proc.stderr[-4000:]
    return json.loads(proc.stdout)


def _events(case):
    # through JSON, as the oracle's were: tuples become lists, floats stay exact
    return json.loads(json.dumps(cases.run_case(glu, case)))


@pytest.mark.parametrize("name", sorted(cases.CASES))
def test_same_callbacks_as_libglu(libglu_events, name):
    expected = libglu_events[name]
    got = _events(cases.CASES[name])
    for i, (a, b) in enumerate(zip(got, expected)):
        assert a == b, f"{name}: event {i} differs: glenv {a}, libGLU {b}"
    assert len(got) == len(expected), f"{name}: {len(got)} events, libGLU {len(expected)}"


def test_cases_exercise_every_path(libglu_events):
    """The oracle's answers use fans, strips, lonely triangles, loops, combine and errors,
    so the comparison above covers each of them."""
    kinds = {json.dumps(ev[:2]) for evs in libglu_events.values() for ev in evs if ev[0] == "begin"}
    for mode in (enums.GL_TRIANGLES, enums.GL_TRIANGLE_FAN, enums.GL_TRIANGLE_STRIP, enums.GL_LINE_LOOP):
        assert json.dumps(["begin", mode]) in kinds
    every = [ev[0] for evs in libglu_events.values() for ev in evs]
    assert "combine" in every and "edge" in every and "error" in every


def test_a_nudged_vertex_changes_the_events(libglu_events):
    """The comparison can fail: one coordinate moved by an ulp changes a combine result."""
    case = dict(cases.CASES["star5_100130"])
    contour = list(case["contours"][0])
    x, y, z = contour[1]
    contour[1] = (np.nextafter(x, 2.0), y, z)
    case["contours"] = [contour]
    assert _events(case) != libglu_events["star5_100130"]


TESS_FRAME = '''
from OpenGL.GL import *
from OpenGL.GLU import *
import math

def draw():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.3, 1.3, -1.1, 1.1, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    tess = gluNewTess()
    gluTessCallback(tess, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tess, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tess, GLU_TESS_END, glEnd)
    gluTessCallback(tess, GLU_TESS_COMBINE, lambda c, d, w: (c[0], c[1], c[2]))
    for rule, dx, color in ((GLU_TESS_WINDING_ODD, -0.6, (1, 0.5, 0)), (GLU_TESS_WINDING_NONZERO, 0.6, (0, 0.8, 1))):
        gluTessProperty(tess, GLU_TESS_WINDING_RULE, rule)
        glColor3f(*color)
        gluTessBeginPolygon(tess, None)
        gluTessBeginContour(tess)
        pts = [(dx + 0.55 * math.cos(0.3 + 4 * math.pi * i / 5), 0.3 + 0.55 * math.sin(0.3 + 4 * math.pi * i / 5), 0.0)
               for i in range(5)]
        for p in pts:
            gluTessVertex(tess, p, p)
        gluTessEndContour(tess)
        gluTessEndPolygon(tess)
    # a square with a hole, through the legacy interface
    glColor3f(0.9, 0.9, 0.2)
    gluBeginPolygon(tess)
    for p in ((-0.9, -1.0, 0), (0.9, -1.0, 0), (0.9, -0.3, 0), (-0.9, -0.3, 0)):
        gluTessVertex(tess, p, p)
    gluNextContour(tess, GLU_INTERIOR)
    for p in ((-0.3, -0.8, 0), (0.3, -0.8, 0), (0.3, -0.5, 0), (-0.3, -0.5, 0)):
        gluTessVertex(tess, p, p)
    gluEndPolygon(tess)
    gluDeleteTess(tess)
'''


def test_tessellated_frame_matches_mesa(oracle):
    comparison = oracle.compare_programs(TESS_FRAME, 160, 128)
    comparison.assert_close(name="glu-tess-frame")
    assert comparison.oracle.frame[..., 0].max() > 200, "Mesa drew nothing"


# -- no libGLU needed ----------------------------------------------------------------------


def _triangles(contours, props=()):
    """The triangles glenv emits, as coordinate triples (fans and strips expanded)."""
    tris, prim = [], []
    state = {}
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, lambda t: (state.__setitem__("mode", t), prim.clear()))
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, prim.append)
    glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, lambda c, d, w: tuple(c))

    def end():
        mode, v = state["mode"], list(prim)
        if mode == enums.GL_TRIANGLES:
            tris.extend(v[i:i + 3] for i in range(0, len(v), 3))
        elif mode == enums.GL_TRIANGLE_FAN:
            tris.extend([v[0], v[i], v[i + 1]] for i in range(1, len(v) - 1))
        elif mode == enums.GL_TRIANGLE_STRIP:
            tris.extend(([v[i], v[i + 1], v[i + 2]] if i % 2 == 0 else [v[i + 1], v[i], v[i + 2]])
                        for i in range(len(v) - 2))
    glu.gluTessCallback(tess, glu.GLU_TESS_END, end)
    for which, value in dict(props).items():
        glu.gluTessProperty(tess, which, value)
    glu.gluTessBeginPolygon(tess, None)
    for contour in contours:
        glu.gluTessBeginContour(tess)
        for p in contour:
            glu.gluTessVertex(tess, p, tuple(p))
        glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    return tris


def _signed_area(t):
    (ax, ay, _), (bx, by, _), (cx, cy, _) = t
    return 0.5 * ((bx - ax) * (cy - ay) - (cx - ax) * (by - ay))


@pytest.mark.parametrize("rule, area", [
    (glu.GLU_TESS_WINDING_ODD, 4.0 + 4.0 - 2 * 1.0),       # overlap (winding 2) left out
    (glu.GLU_TESS_WINDING_NONZERO, 7.0),
    (glu.GLU_TESS_WINDING_POSITIVE, 7.0),
    (glu.GLU_TESS_WINDING_NEGATIVE, 0.0),
    (glu.GLU_TESS_WINDING_ABS_GEQ_TWO, 1.0),
])
def test_winding_rules_cover_the_right_area(rule, area):
    a = [(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0)]
    b = [(1, 1, 0), (3, 1, 0), (3, 3, 0), (1, 3, 0)]
    tris = _triangles([a, b], {glu.GLU_TESS_WINDING_RULE: rule})
    assert all(_signed_area(t) >= 0 for t in tris), "no clockwise triangle (libGLU may emit collinear ones)"
    assert sum(_signed_area(t) for t in tris) == pytest.approx(area)


def test_hole_is_left_out():
    outer = [(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)]
    hole = [(1, 1, 0), (3, 1, 0), (3, 3, 0), (1, 3, 0)]
    assert sum(_signed_area(t) for t in _triangles([outer, hole])) == pytest.approx(12.0)


def test_pyopengl_conventions():
    """Vertex data comes back as passed; combine gets (coords, data[4], weight) arrays;
    _DATA callbacks get the polygon data last; an unknown callback is a ValueError."""
    seen = []
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN_DATA, lambda t, d: seen.append(("begin", t, d)))
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX_DATA, lambda v, d: seen.append(("vertex", v, d)))
    glu.gluTessCallback(tess, glu.GLU_TESS_END_DATA, lambda d: seen.append(("end", d)))

    def combine(coords, data, weight, poly):
        seen.append(("combine", type(coords), coords.dtype, data, weight.dtype, poly))
        return "new"
    glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE_DATA, combine)
    marker = object()
    glu.gluTessBeginPolygon(tess, marker)
    glu.gluTessBeginContour(tess)
    for p, name in (((0, 0, 0), "a"), ((2, 2, 0), "b"), ((2, 0, 0), "c"), ((0, 2, 0), "d")):  # a bow tie
        glu.gluTessVertex(tess, p, name)
    glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    combine_calls = [s for s in seen if s[0] == "combine"]
    assert combine_calls and combine_calls[0][1] is np.ndarray and combine_calls[0][2] == np.float64
    assert sorted(combine_calls[0][3]) == ["a", "b", "c", "d"] and combine_calls[0][4] == np.float32
    assert combine_calls[0][5] is marker
    assert ("vertex", "new", marker) in seen and seen[-1] == ("end", marker)
    with pytest.raises(ValueError):
        glu.gluTessCallback(tess, glu.GLU_NURBS_VERTEX, print)
    with pytest.raises(ValueError):
        glu.gluTessVertex(tess, (1.0, 2.0), "two coordinates")


def test_no_callbacks_no_output_and_no_error():
    tess = glu.gluNewTess()
    glu.gluTessBeginPolygon(tess, None)
    glu.gluTessBeginContour(tess)
    for p in ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0.5, 0.2, 0), (0, 1, 0)):
        glu.gluTessVertex(tess, p, p)
    glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    assert glu.gluGetTessProperty(tess, glu.GLU_TESS_WINDING_RULE) == glu.GLU_TESS_WINDING_ODD
