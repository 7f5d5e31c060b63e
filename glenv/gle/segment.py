"""segment.c: one tube segment as a triangle strip, with or without colours and normals.

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
Contours are (ncp, 3) arrays in the segment's local frame; the C code's six variants keep
their names and their exact call order (a normal re-sent before each vertex where C does).
"""
from . import tube_gc
from .port import BACK, BGNTMESH, C3F, ENDTMESH, FRONT, N3F, V3F


def draw_segment_plain(ncp, front_contour, back_contour, inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp):
        V3F(front_contour[j], j, FRONT)
        V3F(back_contour[j], j, BACK)
    if tube_gc.close_contour():
        V3F(front_contour[0], 0, FRONT)
        V3F(back_contour[0], 0, BACK)
    ENDTMESH()


def draw_segment_color(ncp, front_contour, back_contour, color_last, color_next, inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp):
        C3F(color_last)
        V3F(front_contour[j], j, FRONT)
        C3F(color_next)
        V3F(back_contour[j], j, BACK)
    if tube_gc.close_contour():
        C3F(color_last)
        V3F(front_contour[0], 0, FRONT)
        C3F(color_next)
        V3F(back_contour[0], 0, BACK)
    ENDTMESH()


def draw_segment_edge_n(ncp, front_contour, back_contour, norm_cont, inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp):
        N3F(norm_cont[j])
        V3F(front_contour[j], j, FRONT)
        V3F(back_contour[j], j, BACK)
    if tube_gc.close_contour():
        N3F(norm_cont[0])
        V3F(front_contour[0], 0, FRONT)
        V3F(back_contour[0], 0, BACK)
    ENDTMESH()


def draw_segment_c_and_edge_n(ncp, front_contour, back_contour, norm_cont, color_last, color_next,
                              inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp):
        C3F(color_last)
        N3F(norm_cont[j])
        V3F(front_contour[j], j, FRONT)
        C3F(color_next)
        N3F(norm_cont[j])
        V3F(back_contour[j], j, BACK)
    if tube_gc.close_contour():
        C3F(color_last)
        N3F(norm_cont[0])
        V3F(front_contour[0], 0, FRONT)
        C3F(color_next)
        N3F(norm_cont[0])
        V3F(back_contour[0], 0, BACK)
    ENDTMESH()


def draw_segment_facet_n(ncp, front_contour, back_contour, norm_cont, inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp - 1):
        N3F(norm_cont[j])
        V3F(front_contour[j], j, FRONT)
        V3F(back_contour[j], j, BACK)
        V3F(front_contour[j + 1], j + 1, FRONT)
        V3F(back_contour[j + 1], j + 1, BACK)
    if tube_gc.close_contour():
        N3F(norm_cont[ncp - 1])
        V3F(front_contour[ncp - 1], ncp - 1, FRONT)
        V3F(back_contour[ncp - 1], ncp - 1, BACK)
        V3F(front_contour[0], 0, FRONT)
        V3F(back_contour[0], 0, BACK)
    ENDTMESH()


def draw_segment_c_and_facet_n(ncp, front_contour, back_contour, norm_cont, color_last, color_next,
                               inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp - 1):
        for point, k, which, colour in ((front_contour[j], j, FRONT, color_last),
                                        (back_contour[j], j, BACK, color_next),
                                        (front_contour[j + 1], j + 1, FRONT, color_last),
                                        (back_contour[j + 1], j + 1, BACK, color_next)):
            C3F(colour)
            N3F(norm_cont[j])
            V3F(point, k, which)
    if tube_gc.close_contour():
        last = ncp - 1
        for point, k, which, colour in ((front_contour[last], last, FRONT, color_last),
                                        (back_contour[last], last, BACK, color_next),
                                        (front_contour[0], 0, FRONT, color_last),
                                        (back_contour[0], 0, BACK, color_next)):
            C3F(colour)
            N3F(norm_cont[last])
            V3F(point, k, which)
    ENDTMESH()


def draw_binorm_segment_edge_n(ncp, front_contour, back_contour, front_norm, back_norm, inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp):
        N3F(front_norm[j])
        V3F(front_contour[j], j, FRONT)
        N3F(back_norm[j])
        V3F(back_contour[j], j, BACK)
    if tube_gc.close_contour():
        N3F(front_norm[0])
        V3F(front_contour[0], 0, FRONT)
        N3F(back_norm[0])
        V3F(back_contour[0], 0, BACK)
    ENDTMESH()


def draw_binorm_segment_c_and_edge_n(ncp, front_contour, back_contour, front_norm, back_norm,
                                     color_last, color_next, inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp):
        C3F(color_last)
        N3F(front_norm[j])
        V3F(front_contour[j], j, FRONT)
        C3F(color_next)
        N3F(back_norm[j])
        V3F(back_contour[j], j, BACK)
    if tube_gc.close_contour():
        C3F(color_last)
        N3F(front_norm[0])
        V3F(front_contour[0], 0, FRONT)
        C3F(color_next)
        N3F(back_norm[0])
        V3F(back_contour[0], 0, BACK)
    ENDTMESH()


def draw_binorm_segment_facet_n(ncp, front_contour, back_contour, front_norm, back_norm, inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp - 1):
        N3F(front_norm[j])
        V3F(front_contour[j], j, FRONT)
        N3F(back_norm[j])
        V3F(back_contour[j], j, BACK)
        N3F(front_norm[j])
        V3F(front_contour[j + 1], j + 1, FRONT)
        N3F(back_norm[j])
        V3F(back_contour[j + 1], j + 1, BACK)
    if tube_gc.close_contour():
        last = ncp - 1
        N3F(front_norm[last])
        V3F(front_contour[last], last, FRONT)
        N3F(back_norm[last])
        V3F(back_contour[last], last, BACK)
        N3F(front_norm[last])
        V3F(front_contour[0], 0, FRONT)
        N3F(back_norm[last])
        V3F(back_contour[0], 0, BACK)
    ENDTMESH()


def draw_binorm_segment_c_and_facet_n(ncp, front_contour, back_contour, front_norm, back_norm,
                                      color_last, color_next, inext, length):
    BGNTMESH(inext, length)
    for j in range(ncp - 1):
        C3F(color_last)
        N3F(front_norm[j])
        V3F(front_contour[j], j, FRONT)
        C3F(color_next)
        N3F(back_norm[j])
        V3F(back_contour[j], j, BACK)
        C3F(color_last)
        N3F(front_norm[j])
        V3F(front_contour[j + 1], j + 1, FRONT)
        C3F(color_next)
        N3F(back_norm[j])
        V3F(back_contour[j + 1], j + 1, BACK)
    if tube_gc.close_contour():
        last = ncp - 1
        C3F(color_last)
        N3F(front_norm[last])
        V3F(front_contour[last], last, FRONT)
        C3F(color_next)
        N3F(back_norm[last])
        V3F(back_contour[last], last, BACK)
        C3F(color_last)
        N3F(front_norm[last])
        V3F(front_contour[0], 0, FRONT)
        C3F(color_next)
        N3F(back_norm[last])
        V3F(back_contour[0], 0, BACK)
    ENDTMESH()


def draw_segment(ncp, front_loop, back_loop, front_norm, back_norm, norm_loop, colors, inext, length,
                 binorm):
    """The six-way branch ex_angle.c and ex_cut_round.c share: colours x (none, facet, edge) normals.

    `binorm` picks the variants with separate front and back normals (affine xforms or
    path-edge normals); `colors` is (color_last, color_next) or None; normals None = none.
    """
    if colors is None:
        if norm_loop is None:
            draw_segment_plain(ncp, front_loop, back_loop, inext, length)
        elif not binorm:
            if tube_gc.facet_normals():
                draw_segment_facet_n(ncp, front_loop, back_loop, norm_loop, inext, length)
            else:
                draw_segment_edge_n(ncp, front_loop, back_loop, norm_loop, inext, length)
        elif tube_gc.facet_normals():
            draw_binorm_segment_facet_n(ncp, front_loop, back_loop, front_norm, back_norm, inext, length)
        else:
            draw_binorm_segment_edge_n(ncp, front_loop, back_loop, front_norm, back_norm, inext, length)
        return
    last, nxt = colors
    if norm_loop is None:
        draw_segment_color(ncp, front_loop, back_loop, last, nxt, inext, length)
    elif not binorm:
        if tube_gc.facet_normals():
            draw_segment_c_and_facet_n(ncp, front_loop, back_loop, norm_loop, last, nxt, inext, length)
        else:
            draw_segment_c_and_edge_n(ncp, front_loop, back_loop, norm_loop, last, nxt, inext, length)
    elif tube_gc.facet_normals():
        draw_binorm_segment_c_and_facet_n(ncp, front_loop, back_loop, front_norm, back_norm, last, nxt,
                                          inext, length)
    else:
        draw_binorm_segment_c_and_edge_n(ncp, front_loop, back_loop, front_norm, back_norm, last, nxt,
                                         inext, length)
