"""view.c: uview_direction / uviewpoint, the matrix putting a tube segment's local frame in place.

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
Matrices are C's row-major double m[4][4]; glMultMatrixd reads them column-major.
"""
import math

import numpy as np

from .intersect import vec_dot, vec_length, vec_perp


def _rot_y_cs(cosine, sine):
    """ROTY_CS (rot.h)."""
    m = np.eye(4)
    m[0, 0], m[0, 2] = cosine, -sine
    m[2, 0], m[2, 2] = sine, cosine
    return m


def _rot_z_cs(cosine, sine):
    """ROTZ_CS (rot.h)."""
    m = np.eye(4)
    m[0, 0], m[0, 1] = cosine, sine
    m[1, 0], m[1, 1] = -sine, cosine
    return m


def _product_4x4(a, b):
    """MATRIX_PRODUCT_4X4: each element summed left to right, as the C macro does."""
    c = np.zeros((4, 4))
    for i in range(4):
        for j in range(4):
            c[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j] + a[i, 3] * b[3, j]
    return c


def uview_direction(v21, up):
    """The rotation taking the local -z axis along v21 and the local y axis towards up."""
    v_hat_21 = np.array(v21, dtype=np.float64)
    length = vec_length(v_hat_21)
    if length != 0.0:
        v_hat_21 *= 1.0 / length
        sine = math.sqrt(1.0 - v_hat_21[2] * v_hat_21[2])
        amat = _rot_y_cs(-v_hat_21[2], -sine)
    else:
        amat = np.eye(4)

    v_xy = np.array([v21[0], v21[1], 0.0])
    length = vec_length(v_xy)
    if length != 0.0:
        v_xy *= 1.0 / length
        cmat = _product_4x4(amat, _rot_z_cs(v_xy[0], v_xy[1]))
    else:
        cmat = amat.copy()

    # make up perpendicular to the direction, in case the caller did not
    up_proj = vec_perp(np.asarray(up, dtype=np.float64), v_hat_21)
    length = vec_length(up_proj)
    if length == 0.0:
        return cmat  # up indeterminate: keep the partial rotation
    up_proj = up_proj * (1.0 / length)
    cosine = vec_dot(cmat[1, :3], up_proj)
    sine = vec_dot(cmat[0, :3], up_proj)
    return _product_4x4(_rot_z_cs(cosine, -sine), cmat)


def uviewpoint(v1, v2, up):
    """uview_direction(v2 - v1, up) followed by the translation to v1."""
    rot_mat = uview_direction(np.asarray(v2, dtype=np.float64) - v1, up)
    trans_mat = np.eye(4)
    trans_mat[3, :3] = v1
    return _product_4x4(rot_mat, trans_mat)
