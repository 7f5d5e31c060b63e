"""intersect.h / intersect.c and the vvector.h macros they use: planes, intersections, degeneracy.

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
Vectors are numpy float64 arrays; the macros that write into an argument in C do so here too.
"""
import math

import numpy as np

DEGENERATE_TOLERANCE = 0.000002


def vec_length(v):
    return math.sqrt(float(v[0]) * v[0] + float(v[1]) * v[1] + float(v[2]) * v[2])


def vec_dot(a, b):
    return float(a[0]) * b[0] + float(a[1]) * b[1] + float(a[2]) * b[2]


def vec_normalize(v):
    """VEC_NORMALIZE: in place; a zero vector stays zero."""
    length = vec_length(v)
    if length != 0.0:
        v *= 1.0 / length


def vec_perp(v, n):
    """VEC_PERP: the part of v perpendicular to the unit vector n."""
    return v - vec_dot(v, n) * n


def vec_reflect(v, n):
    """VEC_REFLECT: v reflected in the plane of unit normal n."""
    return v - 2.0 * vec_dot(v, n) * n


def mat_dot_vec_2x3(m, v):
    """MAT_DOT_VEC_2X3: the 2D affine xform m (2 x 3) applied to the 2D point v, z = 0."""
    return np.array([m[0][0] * v[0] + m[0][1] * v[1] + m[0][2],
                     m[1][0] * v[0] + m[1][1] * v[1] + m[1][2], 0.0])


def mat_dot_vec_3x3(m, v):
    """MAT_DOT_VEC_3X3: m's upper 3x3 times v (a world vector into a segment's local frame)."""
    return np.array([m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] for i in range(3)])


def norm_xform_2x2(m, v):
    """NORM_XFORM_2X2: a 2D normal through the inverse transpose of m's 2x2 part, renormalized."""
    if m[0][1] != 0.0 or m[1][0] != 0.0 or m[0][0] != m[1][1]:
        p0 = m[1][1] * v[0] - m[1][0] * v[1]
        p1 = -m[0][1] * v[0] + m[0][0] * v[1]
        scale = 1.0 / math.sqrt(p0 * p0 + p1 * p1)
        return np.array([p0 * scale, p1 * scale, 0.0])
    return np.array([v[0], v[1], 0.0])


def intersect(sect, p, n, v1, v2):
    """INTERSECT: sect = the line v1-v2 meets the plane through p with normal n.

    A line in the plane gives sect = 0 and, as the C macro does, copies v1 into n.
    """
    deno = (v1[0] - v2[0]) * n[0] + (v1[1] - v2[1]) * n[1] + (v1[2] - v2[2]) * n[2]
    if deno == 0.0:
        sect[:] = 0.0
        n[:] = v1
        return
    numer = (p[0] - v2[0]) * n[0] + (p[1] - v2[1]) * n[1] + (p[2] - v2[2]) * n[2]
    t = numer / deno
    omt = 1.0 - t
    sect[0] = t * v1[0] + omt * v2[0]
    sect[1] = t * v1[1] + omt * v2[1]
    sect[2] = t * v1[2] + omt * v2[2]


def bisecting_plane(v1, v2, v3):
    """BISECTING_PLANE: the unit normal of the plane through v2 halving the angle v1-v2-v3."""
    v21 = np.asarray(v2, dtype=np.float64) - v1
    v32 = np.asarray(v3, dtype=np.float64) - v2
    len21 = vec_length(v21)
    len32 = vec_length(v32)
    if len21 <= DEGENERATE_TOLERANCE * len32:
        if len32 == 0.0:
            return np.zeros(3)
        return v32 * (1.0 / len32)
    if len32 <= DEGENERATE_TOLERANCE * len21:
        return v21 * (1.0 / len21)
    v21 = v21 * (1.0 / len21)
    v32 = v32 * (1.0 / len32)
    dot = vec_dot(v32, v21)
    if dot >= 1.0 - DEGENERATE_TOLERANCE or dot <= -1.0 + DEGENERATE_TOLERANCE:
        return v21.copy()
    n = dot * (v32 + v21) - v32 - v21
    vec_normalize(n)
    return n


def cutting_plane(v1, v2, v3):
    """CUTTING_PLANE: (valid, unit normal of the plane cutting the v1-v2-v3 corner)."""
    v21 = np.asarray(v2, dtype=np.float64) - v1
    v32 = np.asarray(v3, dtype=np.float64) - v2
    len21 = vec_length(v21)
    len32 = vec_length(v32)
    if len21 <= DEGENERATE_TOLERANCE * len32:
        if len32 == 0.0:
            return False, np.zeros(3)
        return True, v32 * (1.0 / len32)
    if len32 <= DEGENERATE_TOLERANCE * len21:
        return True, v21 * (1.0 / len21)
    v21 = v21 * (1.0 / len21)
    v32 = v32 * (1.0 / len32)
    n = v21 - v32
    lendiff = vec_length(n)
    if lendiff < DEGENERATE_TOLERANCE:
        return False, np.zeros(3)
    return True, n * (1.0 / lendiff)


def colinear(v1, v2, v3):
    """COLINEAR: the three points lie on one line (two coinciding points count)."""
    v21 = np.asarray(v2, dtype=np.float64) - v1
    v32 = np.asarray(v3, dtype=np.float64) - v2
    len21 = vec_dot(v21, v21)
    len32 = vec_dot(v32, v32)
    if len32 <= DEGENERATE_TOLERANCE * len21 or len21 <= DEGENERATE_TOLERANCE * len32:
        return True
    dot = vec_dot(v21, v32)
    return len21 * len32 - dot * dot <= len21 * len32 * DEGENERATE_TOLERANCE * DEGENERATE_TOLERANCE


def find_non_degenerate_point(inext, npoints, point_array):
    """FIND_NON_DEGENERATE_POINT: (inext, len, diff) after skipping zero-length segments."""
    while True:
        diff = point_array[inext + 1] - point_array[inext]
        length = vec_length(diff)
        slen = vec_length(point_array[inext + 1] + point_array[inext]) * DEGENERATE_TOLERANCE
        inext += 1
        if not (length <= slen and inext < npoints - 1):
            return inext, length, diff
