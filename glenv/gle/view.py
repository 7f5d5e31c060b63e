"""view.c: uview_direction / uviewpoint, the matrix putting a tube segment's local frame in place.

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).

The C code composes rotations about z and y; the result is the rotation taking the local -z
axis to v21 and the local y axis to up's part perpendicular to v21, which is built here
directly from that basis (the rows of the C matrix; glMultMatrixd reads it column-major).
"""
import numpy as np

from .intersect import vec_length, vec_perp


def uview_direction(v21, up):
    """4x4 row-major m: rows are the images of the local x, y, z axes (z = -v21/|v21|)."""
    m = np.eye(4)
    length = vec_length(v21)
    if length == 0.0:
        return m
    v_hat_21 = np.asarray(v21, dtype=np.float64) / length
    z = -v_hat_21
    up_proj = vec_perp(np.asarray(up, dtype=np.float64), v_hat_21)
    ulen = vec_length(up_proj)
    if ulen == 0.0:
        # indeterminate up: any frame around the direction (the C code keeps its partial rotation)
        helper = np.array([0.0, 1.0, 0.0]) if abs(z[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
        up_proj = vec_perp(helper, v_hat_21)
        ulen = vec_length(up_proj)
    y = up_proj / ulen
    x = np.cross(y, z)
    m[0, :3], m[1, :3], m[2, :3] = x, y, z
    return m


def uviewpoint(v1, v2, up):
    """uviewpoint: uview_direction(v2 - v1, up) followed by the translation to v1."""
    m = uview_direction(np.asarray(v2, dtype=np.float64) - v1, up)
    m[3, :3] = v1
    return m
