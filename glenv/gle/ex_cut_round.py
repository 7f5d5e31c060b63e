"""ex_cut_round.c: extrusions with cut (bevelled) or round joins, with their fillets and join caps.

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
"""
import numpy as np

from . import tube_gc
from .constants import TUBE_CONTOUR_CLOSED
from .ex_angle import draw_angle_style_back_cap, draw_angle_style_front_cap, up_sanity_check
from .intersect import (bisecting_plane, cutting_plane, find_non_degenerate_point, intersect,
                        mat_dot_vec_2x3, mat_dot_vec_3x3, norm_xform_2x2, vec_reflect)
from .port import BGNTMESH, C3F, ENDTMESH, FILLET, MULTMATRIX, N3F, POPMATRIX, PUSHMATRIX, V3F, tess_polygon
from .round_cap import draw_round_style_cap_callback
from .segment import draw_segment
from .view import uviewpoint

INVALID_BUG_NEEDS_FIXING = 0  # the contour index C passes for fillet vertices


def draw_cut_style_cap_callback(iloop, cap, face_color, cut_vector, bisect_vector, norms, frontwards):
    """A flat cap over the cut; its normal the cut vector, turned outwards (in place)."""
    if face_color is not None:
        C3F(face_color)
    if frontwards:
        if cut_vector is not None:
            if cut_vector[2] < 0.0:
                cut_vector *= -1.0
            N3F(cut_vector)
        tess_polygon(cap[:iloop], delicate=True)
    else:
        if cut_vector is not None:
            if cut_vector[2] > 0.0:
                cut_vector *= -1.0
            N3F(cut_vector)
        tess_polygon(cap[:iloop][::-1], delicate=True)


def null_cap_callback(iloop, cap, face_color, cut_vector, bisect_vector, norms, frontwards):
    pass


def draw_fillet_triangle_plain(va, vb, vc, face, front_color, back_color):
    if front_color is not None:
        C3F(front_color)
    BGNTMESH(-5, 0.0)
    first, second = (va, vb) if face else (vb, va)
    V3F(first, INVALID_BUG_NEEDS_FIXING, FILLET)
    V3F(second, INVALID_BUG_NEEDS_FIXING, FILLET)
    V3F(vc, INVALID_BUG_NEEDS_FIXING, FILLET)
    ENDTMESH()


def draw_fillet_triangle_n_norms(va, vb, vc, face, front_color, back_color, na, nb):
    if front_color is not None:
        C3F(front_color)
    BGNTMESH(-5, 0.0)
    if tube_gc.facet_normals():
        N3F(na)
        first, second = (va, vb) if face else (vb, va)
        V3F(first, INVALID_BUG_NEEDS_FIXING, FILLET)
        V3F(second, INVALID_BUG_NEEDS_FIXING, FILLET)
    elif face:
        N3F(na)
        V3F(va, INVALID_BUG_NEEDS_FIXING, FILLET)
        N3F(nb)
        V3F(vb, INVALID_BUG_NEEDS_FIXING, FILLET)
    else:
        N3F(nb)
        V3F(vb, INVALID_BUG_NEEDS_FIXING, FILLET)
        N3F(na)
        V3F(va, INVALID_BUG_NEEDS_FIXING, FILLET)
        N3F(nb)
    V3F(vc, INVALID_BUG_NEEDS_FIXING, FILLET)
    ENDTMESH()


def _drop_to_plane(point, bis_origin, bis_vector):
    """The point where the line from `point` along bis_vector meets the bisecting plane."""
    sect = np.zeros(3)
    intersect(sect, bis_origin, bis_vector, point, point + bis_vector)
    return sect


def draw_fillets_and_join(ncp, trimmed_loop, untrimmed_loop, is_trimmed, bis_origin, bis_vector, normals,
                          front_color, back_color, cut_vector, face, cap_callback):
    """draw_fillets_and_join_plain (normals None) and draw_fillets_and_join_n_norms in one walk.

    Walks the contour: each run of untrimmed points becomes a join cap, each change between
    trimmed and untrimmed a fillet triangle. The two C versions differ only where marked.
    """
    gc = tube_gc.gc()
    with_norms = normals is not None
    cap_loop, norm_loop = [], []
    save_style = gc.join_style
    was_trimmed = False
    icnt = 0
    icnt_prev = 0

    def add(point, normal_index):
        cap_loop.append(np.array(point, dtype=np.float64))
        if with_norms:
            norm_loop.append(np.array(normals[normal_index], dtype=np.float64))

    def fillet(va, vb, sect, na, nb):
        if with_norms:
            draw_fillet_triangle_n_norms(va, vb, sect, face, front_color, back_color, normals[na], normals[nb])
        else:
            draw_fillet_triangle_plain(va, vb, sect, face, front_color, back_color)

    def call_cap():
        cap_callback(len(cap_loop), np.array(cap_loop), front_color, cut_vector, bis_vector,
                     np.array(norm_loop) if with_norms else None, face)

    cut_open = tube_gc.cut_join() and not save_style & TUBE_CONTOUR_CLOSED
    if not is_trimmed[0]:
        if cut_open:
            add(_drop_to_plane(trimmed_loop[0], bis_origin, bis_vector), 0)
        add(trimmed_loop[0], 0)
        icnt_prev = icnt
        icnt += 1
    else:
        was_trimmed = True
        while is_trimmed[icnt]:
            icnt_prev = icnt
            icnt += 1
            if icnt >= ncp:
                return  # everything was trimmed

    istop = ncp if tube_gc.close_contour() else ncp - 1
    # partial joins must not close up
    gc.join_style = save_style & ~TUBE_CONTOUR_CLOSED

    while icnt_prev < istop:
        prev_t, cur_t = is_trimmed[icnt_prev], is_trimmed[icnt]
        if prev_t and not cur_t:
            sect = np.zeros(3)
            intersect(sect, bis_origin, bis_vector, untrimmed_loop[icnt_prev], trimmed_loop[icnt])
            fillet(trimmed_loop[icnt_prev], trimmed_loop[icnt], sect, icnt_prev, icnt)
            add(sect, icnt_prev)
            add(trimmed_loop[icnt], icnt)
        if not prev_t and not cur_t:
            add(trimmed_loop[icnt], icnt)
        if not prev_t and cur_t:
            was_trimmed = True
            sect = np.zeros(3)
            intersect(sect, bis_origin, bis_vector, trimmed_loop[icnt_prev], untrimmed_loop[icnt])
            fillet(trimmed_loop[icnt_prev], trimmed_loop[icnt], sect, icnt_prev, icnt)
            # n_norms: facet normals come out right with the previous point's normal
            add(sect, icnt_prev if tube_gc.facet_normals() else icnt)
            if len(cap_loop) >= 3:
                call_cap()
            cap_loop.clear()
            norm_loop.clear()
        icnt_prev += 1
        icnt = (icnt + 1) % ncp

    icnt = (icnt - 1 + ncp) % ncp
    if not is_trimmed[icnt] and len(cap_loop) >= 2:
        # _plain always drops the last edge to the plane; _n_norms only for open cut contours
        if not with_norms or cut_open:
            add(_drop_to_plane(trimmed_loop[icnt], bis_origin, bis_vector), icnt)
        if not was_trimmed:
            gc.join_style = save_style  # nothing trimmed: close the cap as the caller asked
        call_cap()

    gc.join_style = save_style


def extrusion_round_or_cut_join(ncp, contour, cont_normal, up, npoints, point_array, color_array, xform_array):
    join_style_is_cut = tube_gc.cut_join()
    cap_callback = draw_cut_style_cap_callback if join_style_is_cut else draw_round_style_cap_callback
    tmp_cap_callback = None

    yup = np.array([0.0, 1.0, 0.0]) if up is None else np.array(up, dtype=np.float64)
    up_sanity_check(yup, npoints, point_array)
    origin = np.zeros(3)
    neg_z = np.array([0.0, 0.0, 1.0])

    front_loop = np.zeros((ncp, 3))
    back_loop = np.zeros((ncp, 3))
    front_cap = np.zeros((ncp, 3))
    back_cap = np.zeros((ncp, 3))
    front_is_trimmed = [False] * ncp
    back_is_trimmed = [False] * ncp

    i = 1
    inext, seg_len, _ = find_non_degenerate_point(i, npoints, point_array)
    tube_len = seg_len

    norm_loop = None
    front_norm = back_norm = None
    if cont_normal is not None:
        if xform_array is None:
            # one array serves front, back and the segment: the normals never change
            norm_loop = np.zeros((ncp, 3))
            norm_loop[:, :2] = cont_normal[:ncp]
            front_norm = back_norm = norm_loop
        else:
            front_norm = np.zeros((ncp, 3))
            back_norm = np.zeros((ncp, 3))
            for j in range(ncp):
                front_norm[j] = norm_xform_2x2(xform_array[inext - 1], cont_normal[j])

    bi_0 = bisecting_plane(point_array[i - 1], point_array[i], point_array[inext])
    valid_cut_0, cut_0 = cutting_plane(point_array[i - 1], point_array[i], point_array[inext])
    yup = vec_reflect(yup, bi_0)

    first_time = True
    while inext < npoints - 1:
        inextnext, seg_len, _ = find_non_degenerate_point(inext, npoints, point_array)
        bi_1 = bisecting_plane(point_array[i], point_array[inext], point_array[inextnext])
        valid_cut_1, cut_1 = cutting_plane(point_array[i], point_array[inext], point_array[inextnext])

        m = uviewpoint(point_array[i], point_array[inext], yup)
        PUSHMATRIX()
        MULTMATRIX(m)
        lcut_0 = mat_dot_vec_3x3(m, cut_0)
        lcut_1 = mat_dot_vec_3x3(m, cut_1)
        bisector_0 = mat_dot_vec_3x3(m, bi_0)
        bisector_1 = mat_dot_vec_3x3(m, bi_1)
        neg_z[2] = -tube_len

        for j in range(ncp):
            if xform_array is None:
                end_point_0 = np.array([contour[j][0], contour[j][1], 0.0])
                end_point_1 = end_point_0.copy()
                torsion_point_0 = end_point_0.copy()
                torsion_point_1 = end_point_0.copy()
            else:
                end_point_0 = mat_dot_vec_2x3(xform_array[inext - 1], contour[j])
                torsion_point_0 = mat_dot_vec_2x3(xform_array[inext], contour[j])
                end_point_1 = mat_dot_vec_2x3(xform_array[inext], contour[j])
                torsion_point_1 = mat_dot_vec_2x3(xform_array[inext - 1], contour[j])
                if cont_normal is not None:
                    back_norm[j] = norm_xform_2x2(xform_array[inext], cont_normal[j])
            end_point_0[2] = 0.0
            torsion_point_0[2] = 0.0
            end_point_1[2] = -tube_len
            torsion_point_1[2] = -tube_len

            # the near end: cut by the previous corner's cutting plane (cut joins), then trimmed
            # by the bisecting plane where the neighbouring tube would overlap this one
            isect_point = np.zeros(3)
            if valid_cut_0 and join_style_is_cut:
                intersect(isect_point, origin, lcut_0, end_point_0, end_point_1)
                if lcut_0[2] < 0.0:
                    lcut_0 *= -1.0
                dot = lcut_0[0] * end_point_0[0]
                dot += lcut_0[1] * end_point_0[1]
                front_loop[j] = isect_point
            else:
                dot = 1.0
                front_loop[j] = end_point_0
            intersect(isect_point, origin, bisector_0, end_point_0, torsion_point_1)
            if dot <= 0.0 or isect_point[2] < front_loop[j, 2]:
                front_cap[j] = front_loop[j]
                front_loop[j] = isect_point
                front_is_trimmed[j] = True
            else:
                front_is_trimmed[j] = False
            if front_loop[j, 2] < -tube_len:
                front_loop[j] = end_point_1

            # the far end, likewise against the next corner
            isect_point = np.zeros(3)
            if valid_cut_1 and join_style_is_cut:
                intersect(isect_point, neg_z, lcut_1, end_point_1, end_point_0)
                if lcut_1[2] > 0.0:
                    lcut_1 *= -1.0
                dot = lcut_1[0] * end_point_1[0]
                dot += lcut_1[1] * end_point_1[1]
                back_loop[j] = isect_point
            else:
                dot = 1.0
                back_loop[j] = end_point_1
            intersect(isect_point, neg_z, bisector_1, torsion_point_0, end_point_1)
            if dot <= 0.0 or isect_point[2] > back_loop[j, 2]:
                back_cap[j] = back_loop[j]
                back_loop[j] = isect_point
                back_is_trimmed[j] = True
            else:
                back_is_trimmed[j] = False
            if back_loop[j, 2] > 0.0:
                back_loop[j] = end_point_0

        colors = None if color_array is None else (color_array[inext - 1], color_array[inext])
        draw_segment(ncp, front_loop, back_loop, front_norm, back_norm,
                     None if cont_normal is None else (norm_loop if xform_array is None else front_norm),
                     colors, inext, seg_len, binorm=xform_array is not None)

        if first_time:
            first_time = False
            tmp_cap_callback = cap_callback
            cap_callback = null_cap_callback
            if tube_gc.draw_cap():
                if color_array is not None:
                    C3F(color_array[inext - 1])
                draw_angle_style_front_cap(ncp, bisector_0, front_loop)

        front_color, back_color = (None, None) if colors is None else colors
        draw_fillets_and_join(ncp, front_loop, front_cap, front_is_trimmed, origin, bisector_0,
                              front_norm, front_color, back_color, lcut_0 if valid_cut_0 else None,
                              True, cap_callback)
        if inext == npoints - 2:
            if tube_gc.draw_cap():
                if color_array is not None:
                    C3F(color_array[inext])
                draw_angle_style_back_cap(ncp, bisector_1, back_loop)
                cap_callback = null_cap_callback
        else:
            cap_callback = tmp_cap_callback
        draw_fillets_and_join(ncp, back_loop, back_cap, back_is_trimmed, neg_z, bisector_1,
                              back_norm, back_color, front_color, lcut_1 if valid_cut_1 else None,
                              False, cap_callback)

        POPMATRIX()
        front_norm, back_norm = back_norm, front_norm
        tube_len = seg_len
        i = inext
        inext = inextnext
        bi_0 = bi_1.copy()
        cut_0 = cut_1.copy()
        valid_cut_0 = valid_cut_1
        yup = vec_reflect(yup, bi_0)
