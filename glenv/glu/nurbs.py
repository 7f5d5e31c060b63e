"""GLU NURBS curves and surfaces, sampled as SGI libGLU's libnurbs does and drawn through the GL
evaluators (glMap1/glMap2, glMapGrid, glEvalMesh, glEvalCoord), as libGLU's renderer does.

Not a port of libnurbs (a large C++ library): the parts that decide what reaches the screen
are followed, the rest is done more simply.

* Each NURBS is split into Bezier pieces at its knots; a piece is one glMap1f/glMap2f.
* Sampling (GLU_PATH_LENGTH, the default, with GLU_SAMPLING_TOLERANCE in pixels): the
  piece's control points go through the sampling matrix (modelview x projection x half
  the viewport, z dropped; loaded from GL at gluEnd* with GLU_AUTO_LOAD_MATRIX) and the
  largest projected control-polygon step bounds the speed (mapdesc's calcPartialVelocity).
  A curve piece gets nu = 1 + int(range / (tolerance / speed)) segments (subdivider.cc,
  halved while the step is below range / GLU_U_STEP); a surface piece gets libGLU's grid:
  steps tolerance / (2 speed) in each direction, interior grid lines as slicer.cc's
  triangulateRectGen places them, boundary points as arctess.cc's pwl_* do.
  GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE and the OBJECT_* methods follow patch.cc's and
  curve.cc's formulas the same way.
* The interior of a piece is one glMapGrid2f/glEvalMesh2(GL_FILL); the ring between it and
  the boundary is stitched with triangles (libGLU's evalUStrip/evalVStrip, simplified).
* Trimmed surfaces: pieces inside the trim region are drawn as above (their sides along
  trim edges keep only the trim's points, as libGLU keeps them); in pieces the trim curves
  cross, each triangle of that triangulation is kept, dropped or cut by the trim loops with
  glenv.glu.tess (libGLU's sampleMonoPoly triangulates there differently, so pixels along
  the trim curves can differ).
* GLU_NURBS_TESSELLATOR mode evaluates the same tessellation on the CPU and hands the
  vertices (and normals, colours, texture coordinates of the other maps) to the
  GLU_NURBS_* callbacks, PyOpenGL's way (arrays; the _DATA forms get the user data).

tests/test_glu_nurbs.py measures the frames against real libGLU on Mesa.
"""
import math

import numpy as np

from .. import bezier
from .. import enums as E
from ..errors import GLUError
from . import tess as _tess

__all__ = [
    "GLUnurbs", "GLUnurbsObj", "gluNewNurbsRenderer", "gluDeleteNurbsRenderer", "gluNurbsProperty",
    "gluGetNurbsProperty", "gluLoadSamplingMatrices", "gluNurbsCallback", "gluNurbsCallbackData",
    "gluNurbsCallbackDataEXT", "gluBeginCurve", "gluEndCurve", "gluNurbsCurve", "gluBeginSurface",
    "gluEndSurface", "gluNurbsSurface", "gluBeginTrim", "gluEndTrim", "gluPwlCurve", "GLUError",
]

MAX_ORDER = 8  # libGLU's MAXORDER (PyOpenGL checks it too)
_MAX_SUBDIVISIONS = 6  # renderhints' default maxsubdivisions

# The GL module to draw through: glenv.glu sets this to its own getter (which honours
# glenv.glu._gl), so tests can run the same code on PyOpenGL's GL.
_gl_getter = None


def _GL():
    return _gl_getter()


_CURVE_TYPES = {E.GL_MAP1_VERTEX_3: 3, E.GL_MAP1_VERTEX_4: 4, E.GL_MAP1_INDEX: 1, E.GL_MAP1_COLOR_4: 4,
                E.GL_MAP1_NORMAL: 3, E.GL_MAP1_TEXTURE_COORD_1: 1, E.GL_MAP1_TEXTURE_COORD_2: 2,
                E.GL_MAP1_TEXTURE_COORD_3: 3, E.GL_MAP1_TEXTURE_COORD_4: 4}
_SURFACE_TYPES = {t + (E.GL_MAP2_COLOR_4 - E.GL_MAP1_COLOR_4): k for t, k in _CURVE_TYPES.items()}
_TRIM_TYPES = {E.GLU_MAP1_TRIM_2: 2, E.GLU_MAP1_TRIM_3: 3}
_VERTEX_TYPES = (E.GL_MAP1_VERTEX_3, E.GL_MAP1_VERTEX_4, E.GL_MAP2_VERTEX_3, E.GL_MAP2_VERTEX_4)

_DEFAULTS = {
    E.GLU_SAMPLING_METHOD: float(E.GLU_PATH_LENGTH),
    E.GLU_SAMPLING_TOLERANCE: 50.0,
    E.GLU_PARAMETRIC_TOLERANCE: 0.5,
    E.GLU_U_STEP: 100.0,
    E.GLU_V_STEP: 100.0,
    E.GLU_DISPLAY_MODE: float(E.GLU_FILL),
    E.GLU_CULLING: 0.0,
    E.GLU_AUTO_LOAD_MATRIX: 1.0,
    E.GLU_NURBS_MODE: float(E.GLU_NURBS_RENDERER),
}
_SAMPLING_METHODS = (E.GLU_PATH_LENGTH, E.GLU_PARAMETRIC_ERROR, E.GLU_DOMAIN_DISTANCE,
                     E.GLU_OBJECT_PATH_LENGTH, E.GLU_OBJECT_PARAMETRIC_ERROR)
_DISPLAY_MODES = (E.GLU_FILL, E.GLU_OUTLINE_POLYGON, E.GLU_OUTLINE_PATCH)

_CALLBACKS = {
    E.GLU_NURBS_BEGIN: "begin", E.GLU_NURBS_VERTEX: "vertex", E.GLU_NURBS_NORMAL: "normal",
    E.GLU_NURBS_COLOR: "color", E.GLU_NURBS_TEXTURE_COORD: "texcoord", E.GLU_NURBS_END: "end",
    E.GLU_NURBS_BEGIN_DATA: "beginData", E.GLU_NURBS_VERTEX_DATA: "vertexData",
    E.GLU_NURBS_NORMAL_DATA: "normalData", E.GLU_NURBS_COLOR_DATA: "colorData",
    E.GLU_NURBS_TEXTURE_COORD_DATA: "texcoordData", E.GLU_NURBS_END_DATA: "endData",
    E.GLU_NURBS_ERROR: "error",
}

# libGLU's error numbers (nurbsconsts / the GLU_NURBS_ERRORn strings of glenv.glu)
_ERR_BEGIN_CURVE_END, _ERR_END_CURVE = 6, 7
_ERR_GEOMETRY = 8
_ERR_END_TRIM_SURFACE, _ERR_BEGIN_SURFACE_END = 12, 27
_ERR_TRIM_OUTSIDE = 15
_ERR_END_TRIM, _ERR_BEGIN_TRIM = 16, 17
_ERR_PWL_OUTSIDE = 19
_ERR_END_SURFACE = 13  # "gluBeginSurface() must precede gluEndSurface()"


class GLUnurbs:
    """One NURBS renderer (libGLU's GLUnurbs)."""

    def __init__(self):
        self.props = dict(_DEFAULTS)
        self.callbacks = dict.fromkeys(_CALLBACKS.values())
        self.user_data = None
        self.matrices = None  # (modelview, projection, viewport) from gluLoadSamplingMatrices
        self.state = None  # None, "curve", "surface", "trim"
        self.curves = []
        self.surfaces = []
        self.trims = []
        self.trim = None

    def error(self, number):
        fn = self.callbacks["error"]
        if fn is not None:
            fn(E.GLU_NURBS_ERROR1 + number - 1)

    def prop(self, name):
        return self.props[name]


GLUnurbsObj = GLUnurbs


def gluNewNurbsRenderer():
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb):
    nurb.state = None


def _post_error(nurb, code):
    fn = nurb.callbacks["error"]
    if fn is not None:
        fn(code)


def gluNurbsProperty(nurb, property, value):
    prop = int(property)
    value = float(value)
    if prop in (E.GLU_SAMPLING_TOLERANCE, E.GLU_PARAMETRIC_TOLERANCE, E.GLU_U_STEP, E.GLU_V_STEP):
        pass  # libGLU 9.0 stores any value here, even zero or negative ones
    elif prop == E.GLU_SAMPLING_METHOD:
        if int(value) not in _SAMPLING_METHODS:
            return _post_error(nurb, E.GLU_INVALID_VALUE)
    elif prop == E.GLU_DISPLAY_MODE:
        if int(value) not in _DISPLAY_MODES:
            return _post_error(nurb, E.GLU_INVALID_VALUE)
    elif prop == E.GLU_NURBS_MODE:
        if int(value) not in (E.GLU_NURBS_RENDERER, E.GLU_NURBS_TESSELLATOR):
            return _post_error(nurb, E.GLU_INVALID_VALUE)
    elif prop in (E.GLU_CULLING, E.GLU_AUTO_LOAD_MATRIX):
        value = 1.0 if value else 0.0
    else:
        return _post_error(nurb, E.GLU_INVALID_ENUM)
    nurb.props[prop] = value


def gluGetNurbsProperty(nurb, property, value=None):
    """The property as a float, as PyOpenGL returns it."""
    prop = int(property)
    if prop not in nurb.props:
        _post_error(nurb, E.GLU_INVALID_ENUM)
        result = 0.0
    else:
        result = nurb.props[prop]
    if value is not None:
        np.asarray(value).reshape(-1)[0] = result
    return result


def gluLoadSamplingMatrices(nurb, model, perspective, view):
    nurb.matrices = (np.asarray(model, np.float64).reshape(16), np.asarray(perspective, np.float64).reshape(16),
                     [int(v) for v in np.asarray(view).reshape(-1)[:4]])


def gluNurbsCallback(nurb, which, function):
    name = _CALLBACKS.get(int(which))
    if name is None:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    nurb.callbacks[name] = function


def gluNurbsCallbackData(nurb, userData):
    nurb.user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


# -- knots, B-splines and their Bezier pieces ----------------------------------------------


def _check_order(order, knot_count, name):
    if order < 1:
        raise GLUError(f"{name} should be 1 or more, is {order}")
    if order > MAX_ORDER:
        raise GLUError(f"{name} should be {MAX_ORDER} or less, is {order}")
    if knot_count < 2 * order:
        raise GLUError(f"Knotcount must be at least 2x {name} is {knot_count} should be at least {2 * order}")


def _check_knots(knots, name):
    if np.any(np.diff(knots) < 0):
        raise GLUError(f"{name} has a decreasing knot")


def _basis(knots, order, span, t):
    """The order nonzero B-spline basis values at t, for the knot span [knots[span], knots[span+1]]."""
    n = np.zeros(order)
    n[0] = 1.0
    left = np.zeros(order)
    right = np.zeros(order)
    for j in range(1, order):
        left[j] = t - knots[span + 1 - j]
        right[j] = knots[span + j] - t
        saved = 0.0
        for r in range(j):
            denom = right[r + 1] + left[j - r]
            temp = n[r] / denom if denom != 0 else 0.0
            n[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        n[j] = saved
    return n


def _spans(knots, order, ncontrol):
    """(span index, a, b) for each nonempty knot interval of the valid range."""
    out = []
    for i in range(order - 1, ncontrol):
        if knots[i] < knots[i + 1]:
            out.append((i, knots[i], knots[i + 1]))
    return out


def _bezier_matrix(knots, order, span, a, b):
    """(order, order) matrix M with bezier_points = M @ control[span-order+1 : span+1]: the
    piece over [a, b] (inside the span) in Bernstein form, from exact samples."""
    ts = np.linspace(0.0, 1.0, order) if order > 1 else np.array([0.0])
    rows = np.array([_basis(knots, order, span, a + (b - a) * t) for t in ts])
    bern = bezier._bernstein(order, ts)
    return np.linalg.solve(bern, rows)


def _curve_pieces(knots, order, ctrl, breaks):
    """[(a, b, points (order, k))] for consecutive breakpoints."""
    ncontrol = len(ctrl)
    spans = _spans(knots, order, ncontrol)
    pieces = []
    for a, b in zip(breaks[:-1], breaks[1:]):
        span = next((s for s, lo, hi in spans if lo <= a and b <= hi), None)
        if span is None:
            continue
        m = _bezier_matrix(knots, order, span, a, b)
        pieces.append((a, b, m @ ctrl[span - order + 1:span + 1]))
    return pieces


def _breakpoints(knots, order, ncontrol):
    spans = _spans(knots, order, ncontrol)
    if not spans:
        return []
    return [spans[0][1]] + [b for _, _, b in spans]


# -- sampling --------------------------------------------------------------------------------


def _sampling_matrix(nurb):
    """libGLU's smat (row-vector convention): clip coordinates scaled to pixels, z dropped."""
    if nurb.prop(E.GLU_AUTO_LOAD_MATRIX) or nurb.matrices is None:
        gl = _GL()
        mv = np.asarray(gl.glGetDoublev(E.GL_MODELVIEW_MATRIX), np.float64).reshape(16)
        pr = np.asarray(gl.glGetDoublev(E.GL_PROJECTION_MATRIX), np.float64).reshape(16)
        vp = [int(v) for v in np.asarray(gl.glGetIntegerv(E.GL_VIEWPORT)).reshape(-1)[:4]]
    else:
        mv, pr, vp = nurb.matrices
    vmat = mv.reshape(4, 4) @ pr.reshape(4, 4)  # grabGLMatrix: modelview then projection
    smat = vmat.copy()
    smat[:, 0] *= 0.5 * vp[2]
    smat[:, 1] *= 0.5 * vp[3]
    smat[:, 2] = 0.0
    return smat


def _to_sampling_space(points, smat, object_space):
    """Projected (inhomogeneous) control points, or None where w changes sign (libGLU's
    project() fails and falls back on the step counts)."""
    k = points.shape[-1]
    flat = points.reshape(-1, k)
    if object_space:
        if k == 4:
            w = flat[:, 3:4]
            if np.any(np.sign(w) != np.sign(w[0])):
                return None
            return (flat[:, :3] / w).reshape(points.shape[:-1] + (3,))
        return points
    if k == 4:
        h = flat @ smat
    else:
        h = np.hstack([flat[:, :3], np.ones((len(flat), 1))]) @ smat
    w = h[:, 3]
    if np.any(np.sign(w) != np.sign(w[0])) or w[0] == 0:
        return None
    return (h[:, :3] / w[:, None]).reshape(points.shape[:-1] + (3,))


def _method(nurb):
    return int(nurb.prop(E.GLU_SAMPLING_METHOD))


def _curve_segments(nurb, pts, a, b, smat, depth=0):
    """[(a, b, nu)]: the grids of one curve piece (subdivider.cc's samplingSplit)."""
    rng = b - a
    method = _method(nurb)
    maxrate = nurb.prop(E.GLU_U_STEP)
    if method == E.GLU_DOMAIN_DISTANCE:
        step = rng / (maxrate * rng) if maxrate * rng >= 1.0 else rng
        return [(a, b, 1 + int(rng / step))]
    proj = _to_sampling_space(pts, smat, method in (E.GLU_OBJECT_PATH_LENGTH, E.GLU_OBJECT_PARAMETRIC_ERROR))
    if proj is None:
        step = rng / maxrate if maxrate >= 1.0 else rng
        minstep = step
    else:
        if method in (E.GLU_PARAMETRIC_ERROR, E.GLU_OBJECT_PARAMETRIC_ERROR):
            tol = nurb.prop(E.GLU_PARAMETRIC_TOLERANCE)
            d = _velocity(proj, 2, rng)
            step = math.sqrt(8.0 * tol / d) if d > 0 else rng
        else:
            tol = nurb.prop(E.GLU_SAMPLING_TOLERANCE)
            d = _velocity(proj, 1, rng)
            step = tol / d if d > 0 else rng
        minstep = rng / maxrate if maxrate > 0 else 0.0
    if step < minstep and depth < _MAX_SUBDIVISIONS:
        mid = (a + b) * 0.5
        lo, hi = _split_curve(pts)
        return _curve_segments(nurb, lo, a, mid, smat, depth + 1) + _curve_segments(nurb, hi, mid, b, smat, depth + 1)
    return [(a, b, 1 + int(rng / step))]


def _velocity(proj, partial, rng):
    """mapdescv.cc's calcPartialVelocity for a curve: the largest `partial`-th difference."""
    d = np.asarray(proj, np.float64)
    order = len(d)
    for _ in range(partial):
        d = d[1:] - d[:-1]
    if len(d) == 0:
        return 0.0
    fac = 1.0
    for t in range(order - 1, order - 1 - partial, -1):
        fac *= t / rng
    return fac * math.sqrt(float(np.max(np.einsum("ij,ij->i", d, d))))


def _split_curve(pts):
    """de Casteljau at 1/2: the two halves' control points."""
    pts = np.asarray(pts, np.float64)
    left, right = [pts[0]], [pts[-1]]
    cur = pts
    while len(cur) > 1:
        cur = 0.5 * (cur[1:] + cur[:-1])
        left.append(cur[0])
        right.append(cur[-1])
    return np.array(left), np.array(right[::-1])


def _surface_velocity(proj, spartial, tpartial, srange, trange):
    """calcPartialVelocity for a patch: (max, (first edge, last edge))."""
    d = np.asarray(proj, np.float64)
    nrows, ncols = d.shape[:2]
    for _ in range(spartial):
        d = d[1:] - d[:-1]
    for _ in range(tpartial):
        d = d[:, 1:] - d[:, :-1]
    mag = np.einsum("ijk,ijk->ij", d, d)
    fac = 1.0
    for s in range(nrows - 1, nrows - 1 - spartial, -1):
        fac *= s / srange
    for t in range(ncols - 1, ncols - 1 - tpartial, -1):
        fac *= t / trange
    top = fac * math.sqrt(float(mag.max())) if mag.size else 0.0
    if spartial:  # side 0: the first and last columns (t at its ends)
        sides = (fac * math.sqrt(float(mag[:, 0].max())), fac * math.sqrt(float(mag[:, -1].max())))
    else:  # side 1: the first and last rows
        sides = (fac * math.sqrt(float(mag[0, :].max())), fac * math.sqrt(float(mag[-1, :].max())))
    return top, sides


class _Spec:
    """One direction of a patch (patch.h's Patchspec): step and the two side steps, and the
    smallest step before the patch is halved instead."""

    def __init__(self, rng):
        self.range = rng
        self.minstep = 0.0
        self.single()

    @property
    def needs_subdivision(self):
        return self.step < self.minstep

    def single(self):
        self.step = self.side0 = self.side1 = abs(self.range)

    def rate(self, maxrate):
        self.step = self.range / maxrate if maxrate >= 1.0 else self.range
        self.side0 = self.side1 = self.step


def _patch_steps(nurb, pts, srange, trange, smat):
    """patch.cc's Patch::getstepsize: the (s, t) specs of one patch."""
    s, t = _Spec(srange), _Spec(trange)
    method = _method(nurb)
    smax, tmax = nurb.prop(E.GLU_U_STEP), nurb.prop(E.GLU_V_STEP)
    if method == E.GLU_DOMAIN_DISTANCE:
        s.rate(smax * srange)
        t.rate(tmax * trange)
        return s, t
    proj = _to_sampling_space(pts, smat, method in (E.GLU_OBJECT_PATH_LENGTH, E.GLU_OBJECT_PARAMETRIC_ERROR))
    if proj is None:
        s.rate(smax)
        t.rate(tmax)
        return s, t
    s.minstep = srange / smax if smax > 0 else 0.0
    t.minstep = trange / tmax if tmax > 0 else 0.0
    if method in (E.GLU_PARAMETRIC_ERROR, E.GLU_OBJECT_PARAMETRIC_ERROR):
        t2 = nurb.prop(E.GLU_PARAMETRIC_TOLERANCE)
        ss, ssv = _surface_velocity(proj, 2, 0, srange, trange)
        st, _ = _surface_velocity(proj, 1, 1, srange, trange)
        tt, ttv = _surface_velocity(proj, 0, 2, srange, trange)
        if ss != 0 and tt != 0:
            ttq, ssq = math.sqrt(ss), math.sqrt(tt)
            ds = math.sqrt(4 * t2 * ttq / (ss * ttq + st * ssq))
            dt = math.sqrt(4 * t2 * ssq / (tt * ssq + st * ttq))
            s.step, t.step = min(ds, srange), min(dt, trange)
            sc, tc = 2.0 * t2 / (srange * srange), 2.0 * t2 / (trange * trange)
            s.side0 = math.sqrt(2.0 * t2 / ssv[0]) if ssv[0] > sc else srange
            s.side1 = math.sqrt(2.0 * t2 / ssv[1]) if ssv[1] > sc else srange
            t.side0 = math.sqrt(2.0 * t2 / ttv[0]) if ttv[0] > tc else trange
            t.side1 = math.sqrt(2.0 * t2 / ttv[1]) if ttv[1] > tc else trange
        elif ss != 0:
            x = trange * st
            s.step = min((math.sqrt(x * x + 8.0 * t2 * ss) - x) / ss, srange)
            sc = 2.0 * t2 / (srange * srange)
            s.side0 = math.sqrt(2.0 * t2 / ssv[0]) if ssv[0] > sc else srange
            s.side1 = math.sqrt(2.0 * t2 / ssv[1]) if ssv[1] > sc else srange
        elif tt != 0:
            x = srange * st
            t.step = min((math.sqrt(x * x + 8.0 * t2 * tt) - x) / tt, trange)
            tc = 2.0 * t2 / (trange * trange)
            t.side0 = math.sqrt(2.0 * t2 / ttv[0]) if ttv[0] > tc else trange
            t.side1 = math.sqrt(2.0 * t2 / ttv[1]) if ttv[1] > tc else trange
        elif 4.0 * t2 <= st * srange * trange:
            area = 4.0 * t2 / st
            s.step = min(math.sqrt(area * srange / trange), srange)
            t.step = min(math.sqrt(area * trange / srange), trange)
    else:
        t1 = nurb.prop(E.GLU_SAMPLING_TOLERANCE)
        ms, msv = _surface_velocity(proj, 1, 0, srange, trange)
        mt, mtv = _surface_velocity(proj, 0, 1, srange, trange)
        if ms != 0 and mt != 0:
            s.step = min(t1 / (2.0 * ms), srange)
            t.step = min(t1 / (2.0 * mt), trange)
        elif ms != 0:
            s.step = t1 / ms if t1 < ms * srange else srange
        elif mt != 0:
            t.step = t1 / mt if t1 < mt * trange else trange
        if ms != 0:
            s.side0 = t1 / msv[0] if msv[0] * srange > t1 else srange
            s.side1 = t1 / msv[1] if msv[1] * srange > t1 else srange
        if mt != 0:
            t.side0 = t1 / mtv[0] if mtv[0] * trange > t1 else trange
            t.side1 = t1 / mtv[1] if mtv[1] * trange > t1 else trange
    return s, t


def _pwl_steps(length, rate):
    """arctess.cc's steps_function."""
    return max(1, 1 + int(length / rate)) if rate > 0 else 1


# -- output: GL evaluators or the GLU_NURBS_TESSELLATOR callbacks -------------------------------


class _GLOut:
    """libGLU's OpenGL backends (glcurveval.cc, glsurfeval.cc)."""

    def __init__(self, nurb):
        self.gl = _GL()
        # GLU_OUTLINE_POLYGON draws the interior grid as lines (Backend::surfmesh's wireframe quads)
        self.mesh_mode = E.GL_LINE if int(nurb.prop(E.GLU_DISPLAY_MODE)) == E.GLU_OUTLINE_POLYGON else E.GL_FILL
        # glenv's GL evaluates many coordinates at once; on another GL, one glEvalCoord each
        self.eval_coords = getattr(getattr(self.gl, "eval", None), "eval_coords", None)
        self.triangles = []

    def begin(self):
        self.gl.glPushAttrib(E.GL_EVAL_BIT)

    def end(self):
        self.flush()
        self.gl.glPopAttrib()

    def flush(self):
        """libGLU's fans and separate triangles go out as one GL_TRIANGLES: the same triangles,
        vertices and provoking vertices, in fewer draws."""
        if self.triangles:
            coords, self.triangles = self.triangles, []
            self._emit(E.GL_TRIANGLES, coords)

    def maps(self, maps):
        self.flush()
        gl = self.gl
        for target, domain, points in maps:
            pts = np.ascontiguousarray(points, dtype=np.float32)
            if len(domain) == 2:
                gl.glMap1f(target, domain[0], domain[1], pts)
            else:
                gl.glMap2f(target, domain[0], domain[1], domain[2], domain[3], pts)
            gl.glEnable(target)

    def mesh1(self, nu, a, b):
        self.gl.glMapGrid1f(nu, a, b)
        self.gl.glEvalMesh1(E.GL_LINE, 0, nu)

    def mesh2(self, us, vs):
        self.flush()
        # libGLU's grid runs v downwards so glEvalMesh2's strips come out counter-clockwise
        gl = self.gl
        gl.glMapGrid2f(len(us) - 1, us[0], us[-1], len(vs) - 1, vs[-1], vs[0])
        gl.glEvalMesh2(self.mesh_mode, 0, len(us) - 1, 0, len(vs) - 1)

    def prim(self, mode, coords):
        if mode == E.GL_TRIANGLE_FAN:
            for k in range(1, len(coords) - 1):
                self.triangles += (coords[0], coords[k], coords[k + 1])
        elif mode == E.GL_TRIANGLE_STRIP:
            for k in range(len(coords) - 2):
                self.triangles += (coords[k], coords[k + 1], coords[k + 2]) if k % 2 == 0 else \
                    (coords[k + 1], coords[k], coords[k + 2])
        elif mode == E.GL_TRIANGLES:
            self.triangles += coords
        else:  # quads and lines keep their primitive (GL_LINE polygon mode draws their edges)
            self.flush()
            self._emit(mode, coords)

    def _emit(self, mode, coords):
        gl = self.gl
        gl.glBegin(mode)
        if self.eval_coords is not None and coords:
            cols = list(zip(*coords))
            self.eval_coords(cols[0], cols[1] if len(cols) > 1 else None)
        elif coords and len(coords[0]) == 1:
            for (u,) in coords:
                gl.glEvalCoord1f(u)
        else:
            for u, v in coords:
                gl.glEvalCoord2f(u, v)
        gl.glEnd()


class _CallbackOut:
    """GLU_NURBS_TESSELLATOR: the same primitives, evaluated here, through the callbacks."""

    _KIND = {E.GL_MAP1_VERTEX_3: "vertex", E.GL_MAP1_VERTEX_4: "vertex", E.GL_MAP1_NORMAL: "normal",
             E.GL_MAP1_COLOR_4: "color", E.GL_MAP1_TEXTURE_COORD_1: "texcoord",
             E.GL_MAP1_TEXTURE_COORD_2: "texcoord", E.GL_MAP1_TEXTURE_COORD_3: "texcoord",
             E.GL_MAP1_TEXTURE_COORD_4: "texcoord"}

    def __init__(self, nurb):
        self.nurb = nurb
        self.current = []

    def begin(self):
        pass

    def end(self):
        pass

    def maps(self, maps):
        self.current = maps

    def _call(self, kind, *args):
        cb = self.nurb.callbacks
        if cb[kind + "Data"] is not None:
            cb[kind + "Data"](*args, self.nurb.user_data)
        elif cb[kind] is not None:
            cb[kind](*args)

    def _emit(self, mode, us, vs=None):
        values = {}
        for target, domain, points in self.current:
            kind = self._KIND[target if target < E.GL_MAP2_COLOR_4 else target - (E.GL_MAP2_COLOR_4 - E.GL_MAP1_COLOR_4)]
            pts = np.asarray(points, np.float64)
            if vs is None:
                uu = (np.asarray(us) - domain[0]) / (domain[1] - domain[0])
                values[kind] = bezier.curve(pts, uu)
            else:
                uu = (np.asarray(us) - domain[0]) / (domain[1] - domain[0])
                vv = (np.asarray(vs) - domain[2]) / (domain[3] - domain[2])
                if kind == "vertex":
                    p, pu, pv = bezier.surface_partials(pts, uu, vv)
                    values["vertex"] = p
                    values.setdefault("normal", bezier.auto_normal(p, pu, pv))
                else:
                    values[kind] = bezier.surface(pts, uu, vv)
        if "vertex" not in values:
            return
        v = values["vertex"][:, :3]  # libGLU hands over a GL_MAP*_VERTEX_4 point's x, y, z undivided
        self._call("begin", mode)
        for i in range(len(v)):
            for kind in ("normal", "color", "texcoord"):
                if kind in values:
                    self._call(kind, values[kind][i].astype(np.float32))
            self._call("vertex", v[i].astype(np.float32))
        self._call("end")

    def mesh1(self, nu, a, b):
        self._emit(E.GL_LINE_STRIP, [a + (b - a) * i / nu for i in range(nu + 1)])

    def mesh2(self, us, vs):
        # glsurfeval.cc's mapmesh2f: quad strips along the longer side of the grid
        if len(us) >= len(vs):
            for i in range(len(us) - 1):
                self.prim(E.GL_QUAD_STRIP, [(u, v) for v in vs for u in (us[i], us[i + 1])])
        else:
            top = vs[::-1]
            for i in range(len(vs) - 1):
                self.prim(E.GL_QUAD_STRIP, [(u, v) for u in reversed(us) for v in (top[i + 1], top[i])])

    def prim(self, mode, coords):
        if not coords:
            return
        if len(coords[0]) == 1:
            self._emit(mode, [c[0] for c in coords])
        else:
            self._emit(mode, [c[0] for c in coords], [c[1] for c in coords])


def _output(nurb):
    if int(nurb.prop(E.GLU_NURBS_MODE)) == E.GLU_NURBS_TESSELLATOR:
        return _CallbackOut(nurb)
    return _GLOut(nurb)


# -- curves ----------------------------------------------------------------------------------


def gluBeginCurve(nurb):
    if nurb.state == "curve":
        nurb.error(_ERR_BEGIN_CURVE_END)
        return
    nurb.state = "curve"
    nurb.curves = []


def _as_control(control, name):
    try:
        return np.array(control, dtype=np.float32).astype(np.float64)
    except (TypeError, ValueError):
        raise GLUError(f"{name}: control points must be numbers") from None


def gluNurbsCurve(nurb, *args):
    """gluNurbsCurve(nurb, knots, control, type) as PyOpenGL's (order and stride from the
    shapes), or the C form gluNurbsCurve(nurb, knotCount, knots, stride, control, order, type)."""
    if len(args) == 3:
        knots, control, type_ = args
        knots = np.array(knots, dtype=np.float32).astype(np.float64).ravel()
        ctrl = _as_control(control, "gluNurbsCurve")
        if ctrl.ndim != 2:
            raise GLUError("Need a 2-dimensional control array")
        order = len(knots) - len(ctrl)
    elif len(args) == 6:
        count, knots, stride, control, order, type_ = args
        knots = np.array(knots, dtype=np.float32).astype(np.float64).ravel()[:int(count)]
        flat = _as_control(control, "gluNurbsCurve").ravel()
        order = int(order)
        k = _TRIM_TYPES.get(int(type_)) or _CURVE_TYPES.get(int(type_), 1)
        n = len(knots) - order
        ctrl = np.array([flat[i * int(stride):i * int(stride) + k] for i in range(n)])
    else:
        raise TypeError("gluNurbsCurve(nurb, knots, control, type) or the C form")
    _check_order(order, len(knots), "order of NURBS curve")
    _check_knots(knots, "knots of NURBS curve")
    type_ = int(type_)
    if nurb.state == "trim":
        if type_ not in _TRIM_TYPES:
            nurb.error(14)  # curve of improper type passed as trim curve
            return
        nurb.trim.append(("nurbs", knots, order, ctrl[:, :_TRIM_TYPES[type_]]))
        return
    if nurb.state != "curve":
        nurb.error(_ERR_GEOMETRY if nurb.state is None else 14)
        return
    if type_ not in _CURVE_TYPES:
        nurb.error(14)
        return
    nurb.curves.append((type_, knots, order, ctrl[:, :_CURVE_TYPES[type_]]))


def gluEndCurve(nurb):
    if nurb.state != "curve":
        nurb.error(_ERR_END_CURVE)
        return
    nurb.state = None
    curves, nurb.curves = nurb.curves, []
    vertex = [c for c in curves if c[0] in _VERTEX_TYPES]
    if not vertex:
        nurb.error(_ERR_GEOMETRY)
        return
    _draw_curves(nurb, vertex[-1], [c for c in curves if c[0] not in _VERTEX_TYPES])


def _draw_curves(nurb, vertex, others):
    type_, knots, order, ctrl = vertex
    breaks = _breakpoints(knots, order, len(ctrl))
    for _, k2, o2, c2 in others:
        breaks = sorted(set(breaks) | set(_breakpoints(k2, o2, len(c2))))
    breaks = [b for b in breaks if breaks[0] <= b <= breaks[-1]]
    smat = _sampling_matrix(nurb)
    out = _output(nurb)
    out.begin()
    for a, b, pts in _curve_pieces(knots, order, ctrl, breaks):
        maps = [(type_, (a, b), pts)]
        for t2, k2, o2, c2 in others:
            piece = _curve_pieces(k2, o2, c2, [a, b])
            if piece:
                maps.append((t2, (a, b), piece[0][2]))
        out.maps(maps)
        for lo, hi, nu in _curve_segments(nurb, pts, a, b, smat):
            out.mesh1(nu, lo, hi)
    out.end()


# -- surfaces and trims ----------------------------------------------------------------------


def gluBeginSurface(nurb):
    if nurb.state == "surface":
        nurb.error(_ERR_BEGIN_SURFACE_END)
        return
    nurb.state = "surface"
    nurb.surfaces = []
    nurb.trims = []


def gluNurbsSurface(nurb, *args):
    """gluNurbsSurface(nurb, sKnots, tKnots, control, type) as PyOpenGL's, or the C form
    (nurb, sKnotCount, sKnots, tKnotCount, tKnots, sStride, tStride, control, sOrder, tOrder, type)."""
    if len(args) == 4:
        sknots, tknots, control, type_ = args
        sknots = np.array(sknots, dtype=np.float32).astype(np.float64).ravel()
        tknots = np.array(tknots, dtype=np.float32).astype(np.float64).ravel()
        ctrl = _as_control(control, "gluNurbsSurface")
        if ctrl.ndim != 3:
            raise GLUError("Need a 3-dimensional control array")
        sorder, torder = len(sknots) - ctrl.shape[0], len(tknots) - ctrl.shape[1]
    elif len(args) == 10:
        scount, sknots, tcount, tknots, sstride, tstride, control, sorder, torder, type_ = args
        sknots = np.array(sknots, dtype=np.float32).astype(np.float64).ravel()[:int(scount)]
        tknots = np.array(tknots, dtype=np.float32).astype(np.float64).ravel()[:int(tcount)]
        sorder, torder = int(sorder), int(torder)
        flat = _as_control(control, "gluNurbsSurface").ravel()
        k = _SURFACE_TYPES.get(int(type_), 1)
        ns, nt = len(sknots) - sorder, len(tknots) - torder
        ctrl = np.array([[flat[i * int(sstride) + j * int(tstride):i * int(sstride) + j * int(tstride) + k]
                          for j in range(nt)] for i in range(ns)])
    else:
        raise TypeError("gluNurbsSurface(nurb, sKnots, tKnots, control, type) or the C form")
    _check_order(sorder, len(sknots), "sOrder of NURBS surface")
    _check_order(torder, len(tknots), "tOrder of NURBS surface")
    _check_knots(sknots, "sKnots of NURBS surface")
    _check_knots(tknots, "tKnots of NURBS surface")
    type_ = int(type_)
    if nurb.state != "surface":
        nurb.error(_ERR_GEOMETRY)
        return
    if type_ not in _SURFACE_TYPES:
        nurb.error(14)
        return
    nurb.surfaces.append((type_, sknots, sorder, tknots, torder, ctrl[..., :_SURFACE_TYPES[type_]]))


def gluBeginTrim(nurb):
    if nurb.state != "surface":
        nurb.error(_ERR_TRIM_OUTSIDE)
        return
    nurb.state = "trim"
    nurb.trim = []


def gluPwlCurve(nurb, *args):
    """gluPwlCurve(nurb, data, type) as PyOpenGL's, or (nurb, count, data, stride, type)."""
    if len(args) == 2:
        data, type_ = args
        count, stride = None, None
    elif len(args) == 4:
        count, data, stride, type_ = args
    else:
        raise TypeError("gluPwlCurve(nurb, data, type) or (nurb, count, data, stride, type)")
    type_ = int(type_)
    if type_ not in _TRIM_TYPES:
        raise ValueError(f"Unrecognised type constant: {type_}")
    k = _TRIM_TYPES[type_]
    flat = np.array(data, dtype=np.float32).astype(np.float64).ravel()
    stride = k if stride is None else int(stride)
    count = len(flat) // k if count is None else int(count)
    pts = np.array([flat[i * stride:i * stride + k] for i in range(count)])
    if nurb.state != "trim":
        nurb.error(_ERR_PWL_OUTSIDE)
        return
    if k == 3:
        pts = pts[:, :2] / pts[:, 2:3]
    nurb.trim.append(("pwl", pts))


def gluEndTrim(nurb):
    if nurb.state != "trim":
        nurb.error(_ERR_END_TRIM)
        return
    nurb.state = "surface"
    if nurb.trim:
        nurb.trims.append(nurb.trim)
    nurb.trim = None


def gluEndSurface(nurb):
    if nurb.state == "trim":
        nurb.error(_ERR_END_TRIM_SURFACE)
        nurb.state = "surface"
    if nurb.state != "surface":
        nurb.error(_ERR_END_SURFACE)
        return
    nurb.state = None
    surfaces, trims = nurb.surfaces, nurb.trims
    nurb.surfaces, nurb.trims = [], []
    vertex = [s for s in surfaces if s[0] in _VERTEX_TYPES]
    if not vertex:
        nurb.error(_ERR_GEOMETRY)
        return
    _draw_surface(nurb, vertex[-1], [s for s in surfaces if s[0] not in _VERTEX_TYPES], trims)


def _surface_pieces(surface, sbreaks, tbreaks):
    """{(i, j): points} of a surface over the breakpoint grid."""
    _, sknots, sorder, tknots, torder, ctrl = surface
    sspans = _spans(sknots, sorder, ctrl.shape[0])
    tspans = _spans(tknots, torder, ctrl.shape[1])
    pieces = {}
    for i, (sa, sb) in enumerate(zip(sbreaks[:-1], sbreaks[1:])):
        ss = next((s for s, lo, hi in sspans if lo <= sa and sb <= hi), None)
        if ss is None:
            continue
        ms = _bezier_matrix(sknots, sorder, ss, sa, sb)
        rows = np.einsum("ai,ijk->ajk", ms, ctrl[ss - sorder + 1:ss + 1])
        for j, (ta, tb) in enumerate(zip(tbreaks[:-1], tbreaks[1:])):
            ts = next((s for s, lo, hi in tspans if lo <= ta and tb <= hi), None)
            if ts is None:
                continue
            mt = _bezier_matrix(tknots, torder, ts, ta, tb)
            pieces[(i, j)] = np.einsum("bj,ajk->abk", mt, rows[:, ts - torder + 1:ts + 1])
    return pieces


def _trim_loops(nurb, trims, step):
    """Each trim loop as one closed polyline in (u, v)."""
    loops = []
    for trim in trims:
        pts = []
        for piece in trim:
            if piece[0] == "pwl":
                seg = [tuple(p) for p in piece[1]]
            else:
                _, knots, order, ctrl = piece
                seg = []
                breaks = _breakpoints(knots, order, len(ctrl))
                for a, b, bez in _curve_pieces(knots, order, ctrl, breaks):
                    homog = bez.shape[1] == 3
                    xy = bez[:, :2] / bez[:, 2:3] if homog else bez
                    size = max(np.ptp(xy[:, 0]), np.ptp(xy[:, 1]))
                    vel = _velocity(xy, 1, 1.0)
                    arc_step = 1.0 / vel if vel > 1.0 else 1.0
                    n = max(1, int(size / (step * arc_step)))
                    ev = bezier.curve(bez, np.linspace(0.0, 1.0, n + 1))
                    if homog:
                        ev = ev[:, :2] / ev[:, 2:3]
                    seg.extend(tuple(p) for p in (ev if not seg else ev[1:]))
            if pts and seg and np.allclose(pts[-1], seg[0]):
                seg = seg[1:]
            pts.extend(seg)
        if len(pts) > 1 and np.allclose(pts[0], pts[-1]):
            pts = pts[:-1]
        if len(pts) >= 3:
            loops.append(np.array(pts, np.float64))
    return loops


def _winding(loops, u, v):
    w = 0
    for loop in loops:
        x0, y0 = loop[:, 0], loop[:, 1]
        x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
        up = (y0 <= v) & (y1 > v)
        down = (y0 > v) & (y1 <= v)
        cross = (x1 - x0) * (v - y0) - (u - x0) * (y1 - y0)
        w += int(np.sum(up & (cross > 0))) - int(np.sum(down & (cross < 0)))
    return w


def _segments_touch_rect(loops, u0, u1, v0, v1):
    """Whether any trim edge meets the rectangle (its bounding box test, then a clip)."""
    for loop in loops:
        a, b = loop, np.roll(loop, -1, axis=0)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        near = (hi[:, 0] >= u0) & (lo[:, 0] <= u1) & (hi[:, 1] >= v0) & (lo[:, 1] <= v1)
        if np.any(near):
            return True
    return False


def _eval_u_strip(out, n_upper, v_upper, upper, n_lower, v_lower, lower):
    """glsurfeval.cc's evalUStrip: fans between two rows of u values (upper above lower)."""
    if upper[0] <= lower[0]:
        i, j, left = 1, 0, (upper[0], v_upper)
    else:
        i, j, left = 0, 1, (lower[0], v_lower)
    while True:
        if i >= n_upper:
            if j < n_lower - 1:
                out.prim(E.GL_TRIANGLE_FAN, [left] + [(lower[k], v_lower) for k in range(j, n_lower)])
            return
        if j >= n_lower:
            if i < n_upper - 1:
                out.prim(E.GL_TRIANGLE_FAN, [left] + [(upper[k], v_upper) for k in range(n_upper - 1, i - 1, -1)])
            return
        if upper[i] <= lower[j]:
            k = i
            while k < n_upper and upper[k] <= lower[j]:
                k += 1
            k -= 1
            out.prim(E.GL_TRIANGLE_FAN, [(lower[j], v_lower)] + [(upper[m], v_upper) for m in range(k, i - 1, -1)]
                     + [left])
            i = k + 1
            left = (upper[k], v_upper)
        else:
            fan = [(upper[i], v_upper), left]
            k = j
            while k < n_lower and lower[k] < upper[i]:
                fan.append((lower[k], v_lower))
                k += 1
            out.prim(E.GL_TRIANGLE_FAN, fan)
            j = k
            left = (lower[j - 1], v_lower)


def _eval_v_strip(out, n_left, u_left, left_vals, n_right, u_right, right_vals):
    """glsurfeval.cc's evalVStrip: fans between two columns of v values (left of right)."""
    if left_vals[0] <= right_vals[0]:
        i, j, bot = 1, 0, (u_left, left_vals[0])
    else:
        i, j, bot = 0, 1, (u_right, right_vals[0])
    while True:
        if i >= n_left:
            if j < n_right - 1:
                out.prim(E.GL_TRIANGLE_FAN, [bot] + [(u_right, right_vals[k]) for k in range(j, n_right)])
            return
        if j >= n_right:
            if i < n_left - 1:
                out.prim(E.GL_TRIANGLE_FAN, [bot] + [(u_left, left_vals[k]) for k in range(n_left - 1, i - 1, -1)])
            return
        if left_vals[i] <= right_vals[j]:
            k = i
            while k < n_left and left_vals[k] <= right_vals[j]:
                k += 1
            k -= 1
            out.prim(E.GL_TRIANGLE_FAN, [(u_right, right_vals[j])]
                     + [(u_left, left_vals[m]) for m in range(k, i - 1, -1)] + [bot])
            i = k + 1
            bot = (u_left, left_vals[k])
        else:
            fan = [(u_left, left_vals[i]), bot]
            k = j
            while k < n_right and right_vals[k] < left_vals[i]:
                fan.append((u_right, right_vals[k]))
                k += 1
            out.prim(E.GL_TRIANGLE_FAN, fan)
            j = k
            bot = (u_right, right_vals[j - 1])


_f32 = np.float32  # libGLU's REAL: the accumulated parameters round as there


def _arc_points(lo, hi, rate):
    """arctess.cc's pwl_bottom/pwl_right: lo to hi in steps_function(hi, lo, rate) steps,
    accumulated in float as there."""
    n = _pwl_steps(hi - lo, rate)
    step = _f32(_f32(hi) - _f32(lo)) / _f32(n)
    pts, x = [], _f32(lo)
    for _ in range(n):
        pts.append(float(x))
        x = _f32(x + step)
    return pts + [hi]


def _arc_points_down(hi, lo, rate):
    """pwl_top/pwl_left: from hi down to lo, the points placed from lo upwards."""
    n = _pwl_steps(hi - lo, rate)
    step = _f32(_f32(hi) - _f32(lo)) / _f32(n)
    pts = [0.0] * (n + 1)
    x = _f32(lo)
    for i in range(n, 0, -1):
        pts[i] = float(x)
        x = _f32(x + step)
    pts[0] = hi
    return pts


def _rect_aux(out, top, bot, left, right):
    """slicer.cc's triangulateRectAux over four arcs of (u, v) points (loop order)."""
    prim = out.prim
    if len(top) == 2:
        prim(E.GL_TRIANGLE_FAN, [top[0]] + left + bot[1:len(bot) - 1])
        prim(E.GL_TRIANGLE_FAN, [bot[len(bot) - 2]] + right)
        return
    if len(bot) == 2:
        prim(E.GL_TRIANGLE_FAN, [bot[0]] + right + top[1:len(top) - 1])
        prim(E.GL_TRIANGLE_FAN, [top[len(top) - 2]] + left)
        return
    d = len(left) // 2
    prim(E.GL_TRIANGLE_FAN, [top[-2]] + left[:d + 1])
    prim(E.GL_TRIANGLE_FAN, [bot[1], top[-2]] + left[d:])
    d = len(right) // 2
    if d < len(right) - 1:
        prim(E.GL_TRIANGLE_FAN, [top[1]] + right[d:])
    prim(E.GL_TRIANGLE_FAN, [bot[-2]] + right[:d + 1] + [top[1]])
    topd_left, topd_right = len(top) - 2, 1
    botd_left, botd_right = 1, len(bot) - 2
    if len(top) < len(bot):
        delta = len(bot) - len(top)
        u = delta // 2
        botd_left = 1 + u
        botd_right = len(bot) - 2 - (delta - u)
        if botd_left > 1:
            prim(E.GL_TRIANGLE_FAN, [top[-2]] + bot[1:botd_left + 1])
        if botd_right < len(bot) - 2:
            prim(E.GL_TRIANGLE_FAN, [top[1]] + bot[botd_right:len(bot) - 1])
    elif len(top) > len(bot):
        delta = len(top) - len(bot)
        u = delta // 2
        topd_left = len(top) - 2 - u
        topd_right = 1 + delta - u
        if topd_left < len(top) - 2:
            prim(E.GL_TRIANGLE_FAN, [bot[1]] + top[topd_left:len(top) - 1])
        if topd_right > 1:
            prim(E.GL_TRIANGLE_FAN, [bot[-2]] + top[1:topd_right + 1])
    if topd_left <= topd_right:
        return
    strip = []
    j = botd_left
    for i in range(topd_left, topd_right - 1, -1):
        strip += [top[i], bot[j]]
        j += 1
    prim(E.GL_QUAD_STRIP, strip)


def _rect_patch(out, s, t, s0, s1, t0, t1, ulinear=False, vlinear=False, sides=None):
    """One patch rectangle as slicer.cc's slice_new does a rectangular loop: an interior grid
    (glEvalMesh2) stitched to the four boundary arcs (triangulateRectGen), or with too few
    grid lines the arcs alone (triangulateRect)."""
    # the loop's arcs, counter-clockwise: bottom left to right, right upwards, top right to
    # left, left downwards (arctess.cc's pwl_bottom/right/top/left)
    sides = sides or {}
    bot_u = sides.get("bottom") or _arc_points(s0, s1, s.side0)
    right_v = sides.get("right") or _arc_points(t0, t1, t.side1)
    top_u = sides.get("top") or _arc_points_down(s1, s0, s.side1)
    left_v = sides.get("left") or _arc_points_down(t1, t0, t.side0)
    bot = [(u, t0) for u in bot_u]
    right = [(s1, v) for v in right_v]
    top = [(u, t1) for u in top_u]
    left = [(s0, v) for v in left_v]
    rng_u, rng_v = s1 - s0, t1 - t0
    num_u = 2 if s.step > rng_u else 3 + int(rng_u / s.step)
    num_v = 2 if t.step >= rng_v else 2 + int(rng_v / t.step)
    if num_u <= 2 or num_v <= 2:
        if vlinear:
            _rect_aux(out, top, bot, left, right)
        elif ulinear:
            _rect_aux(out, left, right, bot, top)
        elif len(top) + len(bot) < len(left) + len(right):
            _rect_aux(out, left, right, bot, top)
        else:
            _rect_aux(out, top, bot, left, right)
        return
    n_u, n_v = num_u - 2, num_v - 2
    du = _f32(_f32(s1) - _f32(s0)) / _f32(n_u + 1)
    dv = _f32(_f32(t1) - _f32(t0)) / _f32(n_v + 1)
    us, x = [], _f32(_f32(s0) + du)
    for _ in range(n_u):
        us.append(float(x))
        x = _f32(x + du)
    vs, x = [], _f32(_f32(t0) + dv)
    for _ in range(n_v):
        vs.append(float(x))
        x = _f32(x + dv)
    # triangulateRectTopGen for top, bottom, left, right, then the centre
    _eval_u_strip(out, len(top), t1, [p[0] for p in reversed(top)], n_u, vs[-1], us)
    _eval_u_strip(out, n_u, vs[0], us, len(bot), t0, [p[0] for p in bot])
    _eval_v_strip(out, len(left), s0, [p[1] for p in reversed(left)], n_v, us[0], vs)
    _eval_v_strip(out, n_v, us[-1], vs, len(right), s1, [p[1] for p in right])
    if n_u > 1 and n_v > 1:
        out.mesh2(us, vs)


_EPS = 1e-9


def _crosses_interior(loops, u0, u1, v0, v1):
    """Whether a trim edge passes through the open rectangle (not only along its sides)."""
    for loop in loops:
        for p, q in zip(loop, np.roll(loop, -1, axis=0)):
            # Liang-Barsky: the part of pq inside the closed rectangle
            t0, t1 = 0.0, 1.0
            d = q - p
            ok = True
            for pk, qk in ((-d[0], p[0] - u0), (d[0], u1 - p[0]), (-d[1], p[1] - v0), (d[1], v1 - p[1])):
                if pk == 0:
                    if qk < 0:
                        ok = False
                        break
                    continue
                r = qk / pk
                if pk < 0:
                    t0 = max(t0, r)
                else:
                    t1 = min(t1, r)
                if t0 > t1:
                    ok = False
                    break
            if not ok:
                continue
            for tm in (t0, t1, (t0 + t1) / 2):
                x, y = p + tm * d
                if u0 + _EPS < x < u1 - _EPS and v0 + _EPS < y < v1 - _EPS:
                    return True
    return False


def _side_points(loops, axis, fixed, lo, hi):
    """Where trim edges run along a side (the coordinate `axis` constant at `fixed`, the other
    from lo to hi): the side's points are then the corners and the trim's vertices on it, as
    libGLU keeps a trim's own points; None when no trim edge lies along the side."""
    other = 1 - axis
    covered = False
    values = {lo, hi}
    for loop in loops:
        for p, q in zip(loop, np.roll(loop, -1, axis=0)):
            if abs(p[axis] - fixed) < _EPS and abs(q[axis] - fixed) < _EPS:
                a, b = sorted((p[other], q[other]))
                if b - a > _EPS and a < hi - _EPS and b > lo + _EPS:
                    covered = True
                    values.update(x for x in (a, b) if lo < x < hi)
    return sorted(values) if covered else None


def _trimmed_rect(out, s, t, s0, s1, t0, t1, loops, ulinear, vlinear):
    """A patch rectangle of a trimmed surface: skipped outside the trim region, drawn as a
    rectangle inside it (its sides along trim edges keep only the trim's points), or, where
    trim curves cross it, cut by them: the whole grid cells inside stay, the rest is the
    tessellation of (rectangle with its boundary points) x (trim region) - (those cells)."""
    if not _crosses_interior(loops, s0, s1, t0, t1):
        if _winding(loops, (s0 + s1) / 2, (t0 + t1) / 2) <= 0:
            return
        sides = {}
        bottom = _side_points(loops, 1, t0, s0, s1)
        top = _side_points(loops, 1, t1, s0, s1)
        left = _side_points(loops, 0, s0, t0, t1)
        right = _side_points(loops, 0, s1, t0, t1)
        if bottom:
            sides["bottom"] = bottom
        if right:
            sides["right"] = right
        if top:
            sides["top"] = top[::-1]
        if left:
            sides["left"] = left[::-1]
        _rect_patch(out, s, t, s0, s1, t0, t1, ulinear, vlinear, sides)
        return
    sides = {}
    for side, axis, fixed, lo, hi in (("bottom", 1, t0, s0, s1), ("right", 0, s1, t0, t1),
                                      ("top", 1, t1, s0, s1), ("left", 0, s0, t0, t1)):
        points = _side_points(loops, axis, fixed, lo, hi)
        if points:
            sides[side] = points[::-1] if side in ("top", "left") else points
    # the untrimmed triangulation, then each triangle kept, dropped or cut by the trims
    shapes = _Shapes()
    _rect_patch(shapes, s, t, s0, s1, t0, t1, ulinear, vlinear, sides)
    keep = []
    for tri in shapes.triangles:
        xs, ys = [p[0] for p in tri], [p[1] for p in tri]
        if not _segments_touch_rect(loops, min(xs), max(xs), min(ys), max(ys)):
            if _winding(loops, sum(xs) / 3, sum(ys) / 3) > 0:
                keep += tri
            continue
        _tessellate_region(out, [list(tri)] + [c for c in (_clip_convex(loop, tri) for loop in loops) if len(c) >= 3])
    if keep:
        out.prim(E.GL_TRIANGLES, keep)


class _Shapes:
    """An output that only collects the counter-clockwise triangles it is given."""

    def __init__(self):
        self.triangles = []

    def mesh2(self, us, vs):
        for i in range(len(us) - 1):
            for j in range(len(vs) - 1):
                a, b, c, d = us[i], us[i + 1], vs[j], vs[j + 1]
                self.triangles += [((a, c), (b, c), (b, d)), ((a, c), (b, d), (a, d))]

    def prim(self, mode, coords):
        c = [tuple(x) for x in coords]
        if mode == E.GL_TRIANGLE_FAN:
            tris = [(c[0], c[k], c[k + 1]) for k in range(1, len(c) - 1)]
        elif mode == E.GL_QUAD_STRIP:
            tris = []
            for k in range(0, len(c) - 3, 2):
                tris += [(c[k], c[k + 1], c[k + 3]), (c[k], c[k + 3], c[k + 2])]
        else:
            tris = [tuple(c[k:k + 3]) for k in range(0, len(c) - 2, 3)]
        for tri in tris:
            (ax, ay), (bx, by), (cx, cy) = tri
            area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
            if area > 0:
                self.triangles.append(tri)
            elif area < 0:
                self.triangles.append((tri[0], tri[2], tri[1]))


def _clip_convex(loop, poly):
    """Sutherland-Hodgman of a loop against a convex counter-clockwise polygon."""
    pts = [tuple(p) for p in loop]
    for k in range(len(poly)):
        if not pts:
            break
        (ax, ay), (bx, by) = poly[k], poly[(k + 1) % len(poly)]

        def side(p):
            return (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax)
        out = []
        for m in range(len(pts)):
            p, q = pts[m - 1], pts[m]
            sp, sq = side(p), side(q)
            if sq >= 0:
                if sp < 0:
                    w = sp / (sp - sq)
                    out.append((p[0] + w * (q[0] - p[0]), p[1] + w * (q[1] - p[1])))
                out.append(q)
            elif sp >= 0:
                w = sp / (sp - sq)
                out.append((p[0] + w * (q[0] - p[0]), p[1] + w * (q[1] - p[1])))
        pts = out
    return pts


def _tessellate_region(out, contours):
    """glenv.glu.tess over a counter-clockwise outline, the trim loops clipped to it (+1
    inside the trim region) and clockwise holes: winding 2 is what is drawn."""
    if len(contours) < 2:
        return
    prims = []
    tess = _tess.gluNewTess()
    _tess.gluTessCallback(tess, E.GLU_TESS_BEGIN, lambda mode: prims.append((mode, [])))
    _tess.gluTessCallback(tess, E.GLU_TESS_VERTEX, lambda uv: prims[-1][1].append(uv))
    _tess.gluTessCallback(tess, E.GLU_TESS_COMBINE, lambda xyz, data, w: (float(xyz[0]), float(xyz[1])))
    _tess.gluTessProperty(tess, E.GLU_TESS_WINDING_RULE, E.GLU_TESS_WINDING_ABS_GEQ_TWO)
    _tess.gluTessNormal(tess, 0.0, 0.0, 1.0)
    _tess.gluTessBeginPolygon(tess, None)
    for contour in contours:
        _tess.gluTessBeginContour(tess)
        for p in contour:
            _tess.gluTessVertex(tess, (p[0], p[1], 0.0), (float(p[0]), float(p[1])))
        _tess.gluTessEndContour(tess)
    _tess.gluTessEndPolygon(tess)
    for mode, coords in prims:
        out.prim(mode, coords)


def _split_patch(pts, param):
    """de Casteljau at 1/2 across `param` (0: s, 1: t): the lower and upper halves."""
    pts = np.asarray(pts, np.float64)
    moved = np.moveaxis(pts, param, 0)
    lo, hi = [], []
    for line in np.moveaxis(moved, 1, 0):  # each curve across param
        a, b = _split_curve(line)
        lo.append(a)
        hi.append(b)
    lo = np.moveaxis(np.array(lo), 0, 1)
    hi = np.moveaxis(np.array(hi), 0, 1)
    return np.moveaxis(lo, 0, param), np.moveaxis(hi, 0, param)


def _sampled_rects(nurb, pts, s0, s1, t0, t1, smat, subdivisions=_MAX_SUBDIVISIONS, param=0):
    """subdivider.cc's samplingSplit: [(s0, s1, t0, t1, s_spec, t_spec)], halving the patch
    while its step is below range / GLU_U_STEP (or V)."""
    s, t = _patch_steps(nurb, pts, s1 - s0, t1 - t0, smat)
    if (s.needs_subdivision or t.needs_subdivision) and subdivisions > 0:
        if not s.needs_subdivision:
            param = 1
        elif not t.needs_subdivision:
            param = 0
        else:
            param = 1 - param
        lo, hi = _split_patch(pts, param)
        if param == 0:
            mid = (s0 + s1) * 0.5
            return (_sampled_rects(nurb, lo, s0, mid, t0, t1, smat, subdivisions - 1, param)
                    + _sampled_rects(nurb, hi, mid, s1, t0, t1, smat, subdivisions - 1, param))
        mid = (t0 + t1) * 0.5
        return (_sampled_rects(nurb, lo, s0, s1, t0, mid, smat, subdivisions - 1, param)
                + _sampled_rects(nurb, hi, s0, s1, mid, t1, smat, subdivisions - 1, param))
    return [(s0, s1, t0, t1, s, t)]


_DEF_PATCH_STEPSIZE = 0.4


def _trim_rate(pieces, sbreaks, tbreaks, rects):
    """quilt.cc's findRates: the step (per unit of patch size) trim curves are cut at."""
    rate = [_DEF_PATCH_STEPSIZE * (sbreaks[-1] - sbreaks[0]), _DEF_PATCH_STEPSIZE * (tbreaks[-1] - tbreaks[0])]
    for (i, j) in pieces:
        s, t = rects[(i, j)][0][4], rects[(i, j)][0][5]
        len_s = min(abs(sbreaks[i + 1] - sbreaks[i]), 1.0)
        len_t = min(abs(tbreaks[j + 1] - tbreaks[j]), 1.0)
        rate[0] = min(rate[0], s.step / len_s)
        rate[1] = min(rate[1], t.step / len_t)
    return min(rate)


def _draw_surface(nurb, vertex, others, trims):
    type_, sknots, sorder, tknots, torder, ctrl = vertex
    sbreaks = _breakpoints(sknots, sorder, ctrl.shape[0])
    tbreaks = _breakpoints(tknots, torder, ctrl.shape[1])
    for o in others:
        sbreaks = sorted(set(sbreaks) | set(_breakpoints(o[1], o[2], o[5].shape[0])))
        tbreaks = sorted(set(tbreaks) | set(_breakpoints(o[3], o[4], o[5].shape[1])))
    if len(sbreaks) < 2 or len(tbreaks) < 2:
        return
    smat = _sampling_matrix(nurb)
    pieces = _surface_pieces(vertex, sbreaks, tbreaks)
    other_pieces = [(o[0], _surface_pieces(o, sbreaks, tbreaks)) for o in others]
    rects = {key: _sampled_rects(nurb, pts, sbreaks[key[0]], sbreaks[key[0] + 1], tbreaks[key[1]],
                                 tbreaks[key[1] + 1], smat) for key, pts in pieces.items()}
    loops = []
    if trims:
        step = _trim_rate(pieces, sbreaks, tbreaks, rects)
        loops = _trim_loops(nurb, trims, step)
    mode = int(nurb.prop(E.GLU_DISPLAY_MODE))
    out = _output(nurb)
    gl_polygon_mode = None
    if isinstance(out, _GLOut) and mode == E.GLU_OUTLINE_POLYGON:
        gl_polygon_mode = out.gl.glGetIntegerv(E.GL_POLYGON_MODE)
        out.gl.glPolygonMode(E.GL_FRONT_AND_BACK, E.GL_LINE)
    out.begin()
    try:
        for (i, j), pts in sorted(pieces.items()):
            s0, s1, t0, t1 = sbreaks[i], sbreaks[i + 1], tbreaks[j], tbreaks[j + 1]
            maps = [(type_, (s0, s1, t0, t1), pts)]
            maps += [(t2, (s0, s1, t0, t1), p2[(i, j)]) for t2, p2 in other_pieces if (i, j) in p2]
            out.maps(maps)
            for r0, r1, q0, q1, s, t in rects[(i, j)]:
                if mode == E.GLU_OUTLINE_PATCH:
                    _outline_patch(out, s, t, r0, r1, q0, q1, loops)
                    continue
                if loops:
                    _trimmed_rect(out, s, t, r0, r1, q0, q1, loops, sorder == 2, torder == 2)
                    continue
                _rect_patch(out, s, t, r0, r1, q0, q1, sorder == 2, torder == 2)
    finally:
        out.end()
        if gl_polygon_mode is not None:
            front, back = (list(np.asarray(gl_polygon_mode).reshape(-1)) + [E.GL_FILL, E.GL_FILL])[:2]
            out.gl.glPolygonMode(E.GL_FRONT, int(front))
            out.gl.glPolygonMode(E.GL_BACK, int(back))


def _outline_patch(out, s, t, s0, s1, t0, t1, loops):
    """GLU_OUTLINE_PATCH: the patch's boundary and the trim curves inside it, as lines."""
    edges = ([(u, t0) for u in _arc_points(s0, s1, s.side0)], [(s1, v) for v in _arc_points(t0, t1, t.side1)],
             [(u, t1) for u in _arc_points_down(s1, s0, s.side1)], [(s0, v) for v in _arc_points_down(t1, t0, t.side0)])
    for edge in edges:
        if not loops or all(_winding(loops, (p[0] + q[0]) / 2, (p[1] + q[1]) / 2) > 0
                            for p, q in zip(edge[:-1], edge[1:])):
            out.prim(E.GL_LINE_STRIP, edge)
    for loop in loops:
        inside = [tuple(p) for p in loop if s0 <= p[0] <= s1 and t0 <= p[1] <= t1]
        if len(inside) >= 2:
            out.prim(E.GL_LINE_STRIP, inside)
