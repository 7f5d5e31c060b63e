"""round_cap.c: the rounded join between two segments of a TUBE_JN_ROUND extrusion.

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
urot_axis is GLE's rotation-matrix utility of the same name.
"""
import math

import numpy as np

from . import tube_gc
from .intersect import mat_dot_vec_3x3, vec_dot, vec_normalize, vec_perp
from .port import C3F
from .segment import draw_binorm_segment_edge_n, draw_binorm_segment_facet_n, draw_segment_plain

ROUND_TESS_PIECES = 5


def urot_axis(omega, axis):
    """The 4x4 rotation by omega radians about axis (assumed unit length: no check, as in C)."""
    m = np.zeros((4, 4))
    s = math.sin(omega / 2.0)
    c = math.cos(omega / 2.0)
    ssq = s * s
    csq = c * c
    m[0, 0] = m[1, 1] = m[2, 2] = csq - ssq
    ssq *= 2.0
    m[0, 0] += ssq * axis[0] * axis[0]
    m[1, 1] += ssq * axis[1] * axis[1]
    m[2, 2] += ssq * axis[2] * axis[2]
    m[0, 1] = m[1, 0] = axis[0] * axis[1] * ssq
    m[1, 2] = m[2, 1] = axis[1] * axis[2] * ssq
    m[2, 0] = m[0, 2] = axis[2] * axis[0] * ssq
    cts = 2.0 * c * s
    tmp = cts * axis[2]
    m[0, 1] += tmp
    m[1, 0] -= tmp
    tmp = cts * axis[0]
    m[1, 2] += tmp
    m[2, 1] -= tmp
    tmp = cts * axis[1]
    m[2, 0] += tmp
    m[0, 2] -= tmp
    m[3, 3] = 1.0
    return m


def _cross(a, b):
    """VEC_CROSS_PRODUCT, term by term."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def draw_round_style_cap_callback(ncp, cap, face_color, cut, bi, norms, frontwards):
    """Sweep the join's cap loop around the corner in ROUND_TESS_PIECES strips.

    `cut` and `bi` are flipped in place, as the C code does with its arguments.
    """
    if face_color is not None:
        C3F(face_color)
    if cut is None:
        return
    if cut[2] > 0.0:
        cut *= -1.0
    if bi[2] < 0.0:
        bi *= -1.0
    axis = _cross(cut, bi)
    if not frontwards:
        cut *= -1.0
    xycut = vec_perp(cut, np.array([0.0, 0.0, 1.0]))
    vec_normalize(xycut)
    theta = math.acos(vec_dot(xycut, cut)) / float(ROUND_TESS_PIECES)
    m = urot_axis(theta, axis)

    last_contour = np.zeros((ncp, 3))
    last_norm = np.zeros((ncp, 3))
    cap_z = np.zeros(ncp)
    if frontwards:
        last_contour[:] = cap[:ncp]
        cap_z[:] = cap[:ncp, 2]
        if norms is not None:
            last_norm[:] = norms[:ncp]
    else:
        # reversed so back faces stay back faces; facet normals are off by one against edges
        last_contour[:] = cap[:ncp][::-1]
        cap_z[:] = last_contour[:, 2]
        if norms is not None:
            if tube_gc.facet_normals():
                for j in range(ncp - 1):
                    last_norm[ncp - j - 2] = norms[j]
            else:
                last_norm[:] = norms[:ncp][::-1]

    for _ in range(ROUND_TESS_PIECES):
        next_contour = np.zeros((ncp, 3))
        for j in range(ncp):
            last_contour[j, 2] -= cap_z[j]
            next_contour[j] = mat_dot_vec_3x3(m, last_contour[j])
            next_contour[j, 2] += cap_z[j]
            last_contour[j, 2] += cap_z[j]
        next_norm = None
        if norms is not None:
            next_norm = np.array([mat_dot_vec_3x3(m, last_norm[j]) for j in range(ncp)])
        if norms is None:
            draw_segment_plain(ncp, next_contour, last_contour, 0, 0.0)
        elif tube_gc.facet_normals():
            draw_binorm_segment_facet_n(ncp, next_contour, last_contour, next_norm, last_norm, 0, 0.0)
        else:
            draw_binorm_segment_edge_n(ncp, next_contour, last_contour, next_norm, last_norm, 0, 0.0)
        last_contour = next_contour
        if next_norm is not None:
            last_norm = next_norm
