"""ex_angle.c: extrusions with angle joins (each segment cut by the bisecting planes), and their caps.

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
"""
import sys

import numpy as np

from . import tube_gc
from .intersect import (bisecting_plane, find_non_degenerate_point, intersect, mat_dot_vec_2x3,
                        mat_dot_vec_3x3, norm_xform_2x2, vec_normalize, vec_perp, vec_reflect)
from .port import C3F, MULTMATRIX, N3F, POPMATRIX, PUSHMATRIX, tess_polygon
from .segment import draw_segment
from .view import uviewpoint


def draw_angle_style_front_cap(ncp, bi, point_array):
    """The front cap: the loop as given, its normal the bisector turned towards +z."""
    if bi[2] < 0.0:
        bi *= -1.0
    N3F(bi)
    tess_polygon(point_array[:ncp], delicate=True)


def draw_angle_style_back_cap(ncp, bi, point_array):
    """The back cap: the loop reversed, its normal the bisector turned towards -z."""
    if bi[2] > 0.0:
        bi *= -1.0
    N3F(bi)
    tess_polygon(point_array[:ncp][::-1], delicate=True)


def up_sanity_check(up, npoints, point_array):
    """ex_raw.c's up_sanity_check: up made perpendicular to the first non-degenerate segment."""
    diff = point_array[1] - point_array[0]
    length = float(np.linalg.norm(diff))
    if length == 0.0:
        sys.stderr.write("Extrusion: Warning: initial segment zero length \n")
        for i in range(1, npoints - 2):
            diff = point_array[i + 1] - point_array[i]
            length = float(np.linalg.norm(diff))
            if length != 0.0:
                break
    diff = diff * (1.0 / length) if length != 0.0 else diff * np.inf
    up[:] = vec_perp(up, diff)
    if float(np.linalg.norm(up)) == 0.0:
        sys.stderr.write("Extrusion: Warning: contour up vector parallel to tubing direction \n")
        up[:] = diff


def extrusion_angle_join(ncp, contour, cont_normal, up, npoints, point_array, color_array, xform_array):
    yup = np.array([0.0, 1.0, 0.0]) if up is None else np.array(up, dtype=np.float64)
    up_sanity_check(yup, npoints, point_array)
    origin = np.zeros(3)
    neg_z = np.array([0.0, 0.0, 1.0])

    i = 1
    inext, length, _ = find_non_degenerate_point(i, npoints, point_array)
    len_seg = length

    bi_0 = bisecting_plane(point_array[0], point_array[1], point_array[inext])
    yup = vec_reflect(yup, bi_0)

    front_loop = np.zeros((ncp, 3))
    back_loop = np.zeros((ncp, 3))
    front_norm = np.zeros((ncp, 3))
    back_norm = np.zeros((ncp, 3))
    norm_loop = front_norm

    if cont_normal is not None:
        if xform_array is None:
            norm_loop[:, :2] = cont_normal[:ncp]
        else:
            for j in range(ncp):
                front_norm[j] = norm_xform_2x2(xform_array[inext - 1], cont_normal[j])

    path_edge = tube_gc.path_edge_normals()
    first_time = True
    while inext < npoints - 1:
        inextnext, length, _ = find_non_degenerate_point(inext, npoints, point_array)
        bi_1 = bisecting_plane(point_array[i], point_array[inext], point_array[inextnext])

        m = uviewpoint(point_array[i], point_array[inext], yup)
        PUSHMATRIX()
        MULTMATRIX(m)
        bisector_0 = mat_dot_vec_3x3(m, bi_0)
        bisector_1 = mat_dot_vec_3x3(m, bi_1)
        neg_z[2] = -len_seg

        for j in range(ncp):
            if cont_normal is not None:
                if xform_array is not None:
                    back_norm[j] = norm_xform_2x2(xform_array[inext], cont_normal[j])
                if path_edge:
                    if xform_array is None:
                        back_norm[j, :2] = cont_normal[j]
                    front_norm[j, 2] = 0.0
                    front_norm[j] = vec_perp(front_norm[j], bisector_0)
                    vec_normalize(front_norm[j])
                    back_norm[j, 2] = 0.0
                    back_norm[j] = vec_perp(back_norm[j], bisector_1)
                    vec_normalize(back_norm[j])

            if xform_array is None:
                end_point_0 = np.array([contour[j][0], contour[j][1], 0.0])
                end_point_1 = np.array([contour[j][0], contour[j][1], 0.0])
            else:
                end_point_0 = mat_dot_vec_2x3(xform_array[inext - 1], contour[j])
                end_point_1 = mat_dot_vec_2x3(xform_array[inext - 1], contour[j])
            end_point_0[2] = 0.0
            end_point_1[2] = -len_seg
            intersect(front_loop[j], origin, bisector_0, end_point_0, end_point_1)

            if xform_array is not None:
                end_point_0[:2] = mat_dot_vec_2x3(xform_array[inext], contour[j])[:2]
                end_point_1[:2] = mat_dot_vec_2x3(xform_array[inext], contour[j])[:2]
            intersect(back_loop[j], neg_z, bisector_1, end_point_0, end_point_1)

        if tube_gc.draw_cap():
            if first_time:
                if color_array is not None:
                    C3F(color_array[inext - 1])
                first_time = False
                draw_angle_style_front_cap(ncp, bisector_0, front_loop)
            if inext == npoints - 2:
                if color_array is not None:
                    C3F(color_array[inext])
                draw_angle_style_back_cap(ncp, bisector_1, back_loop)

        colors = None if color_array is None else (color_array[inext - 1], color_array[inext])
        draw_segment(ncp, front_loop, back_loop, front_norm, back_norm,
                     None if cont_normal is None else norm_loop, colors, inext, len_seg,
                     binorm=xform_array is not None or path_edge)

        POPMATRIX()
        len_seg = length
        i = inext
        inext = inextnext
        bi_0 = bi_1.copy()
        front_norm, back_norm = back_norm, front_norm
        yup = vec_reflect(yup, bi_0)
