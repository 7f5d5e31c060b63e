"""tube_gc.h and the GC half of texgen.c: the GLE graphics context (join style, circle tessellation).

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
"""
import math

import numpy as np

from .constants import (TUBE_CONTOUR_CLOSED, TUBE_JN_ANGLE, TUBE_JN_CAP, TUBE_JN_CUT, TUBE_JN_MASK,
                        TUBE_JN_RAW, TUBE_JN_ROUND, TUBE_NORM_FACET, TUBE_NORM_PATH_EDGE)

_POLYCYL_TESS = 20


class GleGC:
    """gleGC: what gleCreateGC sets up, plus the texture hooks gleTextureMode installs."""

    def __init__(self):
        self.join_style = TUBE_JN_ANGLE | TUBE_JN_CAP | TUBE_NORM_FACET
        self.slices = 0
        self.circle = np.zeros((0, 2))
        self.norm = np.zeros((0, 2))
        setup_circle(self, _POLYCYL_TESS)
        # the texture-generation hooks (None = off) and their saved copies
        self.bgn_gen_texture = self.n3d_gen_texture = self.v3d_gen_texture = self.end_gen_texture = None
        self.save_bgn_gen_texture = self.save_n3d_gen_texture = None
        self.save_v3d_gen_texture = self.save_end_gen_texture = None
        # the arguments of the extrusion being drawn (the model texture modes read them)
        self.ncp = 0
        self.contour = None
        self.cont_normal = None
        self.npoints = 0
        # texturing scratch
        self.num_vert = 0
        self.segment_number = 0
        self.segment_length = 0.0
        self.accum_seg_len = 0.0
        self.prev_x = 0.0
        self.prev_y = 0.0


def setup_circle(gc, nslices):
    """The unit circle of `nslices` normals, by the C code's rotation recursion."""
    if nslices < 0 or nslices == gc.slices:
        return
    s = math.sin(2.0 * math.pi / nslices)
    c = math.cos(2.0 * math.pi / nslices)
    norm = np.zeros((nslices, 2))
    norm[0] = (1.0, 0.0)
    for i in range(1, nslices):
        norm[i, 0] = norm[i - 1, 0] * c - norm[i - 1, 1] * s
        norm[i, 1] = norm[i - 1, 0] * s + norm[i - 1, 1] * c
    gc.norm = norm
    gc.circle = np.zeros((nslices, 2))
    gc.slices = nslices


_gc = None


def gc():
    """INIT_GC(): the one context, created on first use."""
    global _gc
    if _gc is None:
        _gc = GleGC()
    return _gc


def style():
    return gc().join_style


def close_contour():
    return bool(style() & TUBE_CONTOUR_CLOSED)


def draw_cap():
    return bool(style() & TUBE_JN_CAP)


def facet_normals():
    return bool(style() & TUBE_NORM_FACET)


def path_edge_normals():
    return bool(style() & TUBE_NORM_PATH_EDGE)


def join():
    return style() & TUBE_JN_MASK


def cut_join():
    return (style() & TUBE_JN_MASK) == TUBE_JN_CUT


__all__ = ["GleGC", "gc", "setup_circle", "TUBE_JN_RAW", "TUBE_JN_ROUND"]
