"""ex_raw.c: extrusions with raw joins (segments cut square, each one capped on its own if asked).

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
"""
import numpy as np

from . import tube_gc
from .ex_angle import up_sanity_check
from .intersect import bisecting_plane, find_non_degenerate_point, mat_dot_vec_2x3, norm_xform_2x2, vec_reflect
from .port import BACK, BGNTMESH, C3F, ENDTMESH, FRONT, MULTMATRIX, N3F, POPMATRIX, PUSHMATRIX, V3F, tess_polygon
from .segment import draw_segment
from .view import uviewpoint


def draw_raw_style_end_cap(ncp, contour, zval, frontwards):
    pts = np.zeros((ncp, 3))
    pts[:, :2] = contour[:ncp]
    pts[:, 2] = zval
    tess_polygon(pts if frontwards else pts[::-1])


def draw_front_contour_cap(ncp, contour):
    tess_polygon(contour[:ncp])


def draw_back_contour_cap(ncp, contour):
    tess_polygon(contour[:ncp][::-1])


def _raw_segment(ncp, contour, cont_normal, color_array, inext, length):
    """draw_raw_segment_{plain,color,edge_n,c_and_edge_n,facet_n,c_and_facet_n} in one walk.

    The vertex, normal and colour order of each C variant is kept: edge normals once per
    contour point (again before the back vertex when there are colours), facet normals once
    per quad (re-sent before every vertex when there are colours).
    """
    facet = cont_normal is not None and tube_gc.facet_normals()
    cols = color_array is not None
    closed = tube_gc.close_contour()

    def point(j, z):
        return np.array([contour[j][0], contour[j][1], z])

    def norm(j):
        return np.array([cont_normal[j][0], cont_normal[j][1], 0.0])

    BGNTMESH(inext, length)
    if not facet:
        order = list(range(ncp)) + ([0] if closed else [])
        for j in order:
            if cols:
                C3F(color_array[inext - 1])
            if cont_normal is not None:
                N3F(norm(j))
            V3F(point(j, 0.0), j, FRONT)
            if cols:
                C3F(color_array[inext])
                if cont_normal is not None:
                    N3F(norm(j))
            V3F(point(j, -length), j, BACK)
    else:
        quads = [(j, j + 1) for j in range(ncp - 1)] + ([(ncp - 1, 0)] if closed else [])
        for a, b in quads:
            for k, z, which, colour in ((a, 0.0, FRONT, inext - 1), (a, -length, BACK, inext),
                                        (b, 0.0, FRONT, inext - 1), (b, -length, BACK, inext)):
                if cols:
                    C3F(color_array[colour])
                    # C re-reads the normal at the closing quad's far edge: cont_normal[0] there
                    N3F(norm(b if (b == 0 and k == b) else a))
                elif k == a and z == 0.0:
                    N3F(norm(a))
                V3F(point(k, z), k, which)
    ENDTMESH()

    if tube_gc.draw_cap():
        if cols:
            C3F(color_array[inext - 1])
        if cont_normal is not None:
            N3F(np.array([0.0, 0.0, 1.0]))
        draw_raw_style_end_cap(ncp, contour, 0.0, True)
        if cols:
            C3F(color_array[inext])
        if cont_normal is not None:
            N3F(np.array([0.0, 0.0, -1.0]))
        draw_raw_style_end_cap(ncp, contour, -length, False)


def extrusion_raw_join(ncp, contour, cont_normal, up, npoints, point_array, color_array, xform_array):
    yup = np.array([0.0, 1.0, 0.0]) if up is None else np.array(up, dtype=np.float64)
    up_sanity_check(yup, npoints, point_array)

    i = 1
    inext, length, _ = find_non_degenerate_point(i, npoints, point_array)

    if xform_array is not None:
        front_loop = np.zeros((ncp, 3))
        back_loop = np.zeros((ncp, 3))
        front_norm = np.zeros((ncp, 3))
        back_norm = np.zeros((ncp, 3))
        for j in range(ncp):
            front_loop[j] = mat_dot_vec_2x3(xform_array[inext - 1], contour[j])
        if cont_normal is not None:
            for j in range(ncp):
                front_norm[j] = norm_xform_2x2(xform_array[inext - 1], cont_normal[j])

    while inext < npoints - 1:
        bi_0 = bisecting_plane(point_array[i - 1], point_array[i], point_array[inext])
        yup = vec_reflect(yup, bi_0)
        m = uviewpoint(point_array[i], point_array[inext], yup)
        PUSHMATRIX()
        MULTMATRIX(m)

        if xform_array is None:
            _raw_segment(ncp, contour, cont_normal, color_array, inext, length)
        else:
            for j in range(ncp):
                back_loop[j] = mat_dot_vec_2x3(xform_array[inext], contour[j])
                back_loop[j, 2] = -length
                front_loop[j, 2] = 0.0
            if cont_normal is not None:
                for j in range(ncp):
                    back_norm[j] = norm_xform_2x2(xform_array[inext], cont_normal[j])
            colors = None if color_array is None else (color_array[inext - 1], color_array[inext])
            draw_segment(ncp, front_loop, back_loop, front_norm, back_norm,
                         None if cont_normal is None else front_norm, colors, inext, length, binorm=True)
            if tube_gc.draw_cap():
                if colors is not None:
                    C3F(colors[0])
                N3F(np.array([0.0, 0.0, 1.0]))
                draw_front_contour_cap(ncp, front_loop)
                if colors is not None:
                    C3F(colors[1])
                N3F(np.array([0.0, 0.0, -1.0]))
                draw_back_contour_cap(ncp, back_loop)

        POPMATRIX()
        if xform_array is not None:
            front_loop, back_loop = back_loop, front_loop
            front_norm, back_norm = back_norm, front_norm
        i = inext
        inext, length, _ = find_non_degenerate_point(inext, npoints, point_array)
