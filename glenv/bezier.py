"""Bezier curves and surfaces, evaluated as Mesa's math/m_eval.c does, in float64 with numpy.

The GL evaluators (glenv.gl.eval) and GLU's NURBS (glenv.glu.nurbs) share this.  Points are
arrays shaped (order, dim) for a curve and (uorder, vorder, dim) for a surface, parameters
already mapped to [0, 1] (Mesa's uu = (u - u1) / (u2 - u1)); every function takes arrays of
parameters and returns one row per parameter.
"""
import math

from ._lazy import lazy_numpy

np = lazy_numpy(__name__)


def _bernstein(order, t):
    """(len(t), order): the Bernstein polynomials of degree order-1 at each t."""
    t = np.asarray(t, dtype=np.float64).reshape(-1, 1)
    n = order - 1
    i = np.arange(order, dtype=np.float64)
    binom = np.array([math.comb(n, k) for k in range(order)], dtype=np.float64)
    return binom * t ** i * (1.0 - t) ** (n - i)


def _bernstein_derivative(order, t):
    """(len(t), order): d/dt of the Bernstein polynomials, divided by the degree (m_eval.c's
    de Casteljau gives the derivative without that factor; only its direction is used)."""
    t = np.asarray(t, dtype=np.float64).reshape(-1)
    out = np.zeros((t.size, order))
    if order < 2:
        return out
    lower = _bernstein(order - 1, t)  # degree n-1
    out[:, :-1] -= lower
    out[:, 1:] += lower
    return out


def curve(points, t):
    """Points of a Bezier curve: (len(t), dim)."""
    points = np.asarray(points, dtype=np.float64)
    return _bernstein(points.shape[0], t) @ points


def surface(points, u, v):
    """Points of a Bezier surface at the pairs (u[i], v[i]): (len(u), dim)."""
    points = np.asarray(points, dtype=np.float64)
    bu = _bernstein(points.shape[0], u)
    bv = _bernstein(points.shape[1], v)
    return np.einsum("ni,nj,ijk->nk", bu, bv, points)


def surface_partials(points, u, v):
    """(point, d/du, d/dv) at each (u[i], v[i]), each (len(u), dim)."""
    points = np.asarray(points, dtype=np.float64)
    bu = _bernstein(points.shape[0], u)
    bv = _bernstein(points.shape[1], v)
    du = _bernstein_derivative(points.shape[0], u)
    dv = _bernstein_derivative(points.shape[1], v)
    p = np.einsum("ni,nj,ijk->nk", bu, bv, points)
    pu = np.einsum("ni,nj,ijk->nk", du, bv, points)
    pv = np.einsum("ni,nj,ijk->nk", bu, dv, points)
    return p, pu, pv


def auto_normal(p, pu, pv):
    """GL_AUTO_NORMAL's normal: the unit cross product of the partials (for 4-component
    points the partials of the projected surface, up to a common factor, as Mesa's
    vbo_exec_do_EvalCoord2f takes them); a zero cross product stays zero."""
    if p.shape[1] == 4:
        w = p[:, 3:4]
        pu = pu[:, :3] * w - pu[:, 3:4] * p[:, :3]
        pv = pv[:, :3] * w - pv[:, 3:4] * p[:, :3]
    n = np.cross(pu[:, :3], pv[:, :3])
    length = np.sqrt(np.einsum("ij,ij->i", n, n))
    safe = np.where(length > 0, length, 1.0)
    return n / safe[:, None]
