"""texgen.c: gleTextureMode, texture coordinates generated from the vertices or normals GLE emits.

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
The hooks run before each glVertex3dv (and glNormal3dv / glBegin) of the tube segments, as
the AUTO_TEXTURE build's macros do; caps go through the tessellator and get none, as in C.
"""
import math

from . import tube_gc
from .constants import (GLE_TEXTURE_ENABLE, GLE_TEXTURE_NORMAL_CYL, GLE_TEXTURE_NORMAL_FLAT,
                        GLE_TEXTURE_NORMAL_MODEL_CYL, GLE_TEXTURE_NORMAL_MODEL_FLAT,
                        GLE_TEXTURE_NORMAL_MODEL_SPH, GLE_TEXTURE_NORMAL_SPH, GLE_TEXTURE_STYLE_MASK,
                        GLE_TEXTURE_VERTEX_CYL, GLE_TEXTURE_VERTEX_FLAT, GLE_TEXTURE_VERTEX_MODEL_CYL,
                        GLE_TEXTURE_VERTEX_MODEL_FLAT, GLE_TEXTURE_VERTEX_MODEL_SPH,
                        GLE_TEXTURE_VERTEX_SPH)
from .port import BACK, FRONT, T2F

_saved_normal = [0.0, 0.0, 0.0]


def save_normal(v):
    _saved_normal[:] = [float(v[0]), float(v[1]), float(v[2])]


def bgn_sphere_texgen(inext, length):
    gc = tube_gc.gc()
    gc.segment_number = inext - 1
    gc.segment_length = length
    gc.num_vert = 0


def _wrap(prev, value):
    """If the coordinate jumped by more than 0.6, it wrapped around: unwrap it."""
    if prev - value > 0.6:
        return value + 1.0
    if prev - value < -0.6:
        return value - 1.0
    return value


def sphere_texgen(x, y, z, jcnt, which_end):
    gc = tube_gc.gc()
    phi = 0.5 * math.atan2(x, y) / math.pi + 0.5
    theta = 1.0 - math.acos(z) / math.pi
    if gc.num_vert == 0:
        gc.prev_x, gc.prev_y = phi, theta
        gc.num_vert += 1
    else:
        theta = _wrap(gc.prev_y, theta)
        gc.prev_y = theta
        phi = _wrap(gc.prev_x, phi)
        gc.prev_x = phi
    T2F(phi, theta)


def vertex_sphere_texgen_v(v, jcnt, which_end):
    x, y, z = float(v[0]), float(v[1]), float(v[2])
    r = 1.0 / math.sqrt(x * x + y * y + z * z)
    sphere_texgen(x * r, y * r, z * r, jcnt, which_end)


def normal_sphere_texgen_v(v, jcnt, which_end):
    sphere_texgen(*_saved_normal, jcnt, which_end)


def vertex_sphere_model_v(v, jcnt, which_end):
    gc = tube_gc.gc()
    x, y, z = float(gc.contour[jcnt][0]), float(gc.contour[jcnt][1]), float(v[2])
    r = 1.0 / math.sqrt(x * x + y * y + z * z)
    sphere_texgen(x * r, y * r, z * r, jcnt, which_end)


def normal_sphere_model_v(v, jcnt, which_end):
    gc = tube_gc.gc()
    if gc.cont_normal is None:
        return
    sphere_texgen(float(gc.cont_normal[jcnt][0]), float(gc.cont_normal[jcnt][1]), 0.0, jcnt, which_end)


def bgn_z_texgen(inext, length):
    gc = tube_gc.gc()
    gc.accum_seg_len += gc.segment_length
    gc.segment_number = inext - 1
    gc.segment_length = length
    if 1 >= gc.segment_number:
        gc.accum_seg_len = 0.0
    gc.num_vert = 0


def cylinder_texgen(x, y, z, jcnt, which_end):
    gc = tube_gc.gc()
    phi = 0.5 * math.atan2(x, y) / math.pi + 0.5
    if gc.num_vert == 0:
        gc.prev_x = phi
        gc.num_vert += 1
    else:
        phi = _wrap(gc.prev_x, phi)
        gc.prev_x = phi
    if which_end == FRONT:
        T2F(phi, gc.accum_seg_len)
    if which_end == BACK:
        T2F(phi, gc.accum_seg_len + gc.segment_length)


def vertex_cylinder_texgen_v(v, jcnt, which_end):
    x, y, z = float(v[0]), float(v[1]), float(v[2])
    r = 1.0 / math.sqrt(x * x + y * y)
    cylinder_texgen(x * r, y * r, z, jcnt, which_end)


def normal_cylinder_texgen_v(v, jcnt, which_end):
    cylinder_texgen(*_saved_normal, jcnt, which_end)


def vertex_cylinder_model_v(v, jcnt, which_end):
    gc = tube_gc.gc()
    x, y, z = float(gc.contour[jcnt][0]), float(gc.contour[jcnt][1]), float(v[2])
    r = 1.0 / math.sqrt(x * x + y * y)
    cylinder_texgen(x * r, y * r, z, jcnt, which_end)


def normal_cylinder_model_v(v, jcnt, which_end):
    gc = tube_gc.gc()
    if gc.cont_normal is None:
        return
    cylinder_texgen(float(gc.cont_normal[jcnt][0]), float(gc.cont_normal[jcnt][1]), 0.0, jcnt, which_end)


def flat_texgen(x, y, z, jcnt, which_end):
    gc = tube_gc.gc()
    if which_end == FRONT:
        T2F(x, gc.accum_seg_len)
    if which_end == BACK:
        T2F(x, gc.accum_seg_len + gc.segment_length)


def vertex_flat_texgen_v(v, jcnt, which_end):
    flat_texgen(float(v[0]), float(v[1]), float(v[2]), jcnt, which_end)


def normal_flat_texgen_v(v, jcnt, which_end):
    flat_texgen(*_saved_normal, jcnt, which_end)


def vertex_flat_model_v(v, jcnt, which_end):
    gc = tube_gc.gc()
    flat_texgen(float(gc.contour[jcnt][0]), float(gc.contour[jcnt][1]), float(v[2]), jcnt, which_end)


def normal_flat_model_v(v, jcnt, which_end):
    gc = tube_gc.gc()
    if gc.cont_normal is None:
        return
    flat_texgen(float(gc.cont_normal[jcnt][0]), float(gc.cont_normal[jcnt][1]), 0.0, jcnt, which_end)


# style -> (bgn hook, vertex hook, normal hook)
_MODES = {
    GLE_TEXTURE_VERTEX_FLAT: (bgn_z_texgen, vertex_flat_texgen_v, None),
    GLE_TEXTURE_NORMAL_FLAT: (bgn_z_texgen, normal_flat_texgen_v, save_normal),
    GLE_TEXTURE_VERTEX_MODEL_FLAT: (bgn_z_texgen, vertex_flat_model_v, None),
    GLE_TEXTURE_NORMAL_MODEL_FLAT: (bgn_z_texgen, normal_flat_model_v, None),
    GLE_TEXTURE_VERTEX_CYL: (bgn_z_texgen, vertex_cylinder_texgen_v, None),
    GLE_TEXTURE_NORMAL_CYL: (bgn_z_texgen, normal_cylinder_texgen_v, save_normal),
    GLE_TEXTURE_VERTEX_MODEL_CYL: (bgn_z_texgen, vertex_cylinder_model_v, None),
    GLE_TEXTURE_NORMAL_MODEL_CYL: (bgn_z_texgen, normal_cylinder_model_v, None),
    GLE_TEXTURE_VERTEX_SPH: (bgn_sphere_texgen, vertex_sphere_texgen_v, None),
    GLE_TEXTURE_NORMAL_SPH: (bgn_sphere_texgen, normal_sphere_texgen_v, save_normal),
    GLE_TEXTURE_VERTEX_MODEL_SPH: (bgn_sphere_texgen, vertex_sphere_model_v, None),
    GLE_TEXTURE_NORMAL_MODEL_SPH: (bgn_sphere_texgen, normal_sphere_model_v, None),
}


def gleTextureMode(mode):
    gc = tube_gc.gc()
    mode = int(mode)
    # restore the saved hooks (texturing enabled), then pick the style's
    gc.bgn_gen_texture = gc.save_bgn_gen_texture
    gc.n3d_gen_texture = gc.save_n3d_gen_texture
    gc.v3d_gen_texture = gc.save_v3d_gen_texture
    gc.end_gen_texture = gc.save_end_gen_texture
    hooks = _MODES.get(mode & GLE_TEXTURE_STYLE_MASK)
    if hooks is not None:
        gc.bgn_gen_texture, gc.v3d_gen_texture, gc.n3d_gen_texture = hooks
    if not mode & GLE_TEXTURE_ENABLE:
        # disabled: remember the style for a later enable, and draw without hooks
        gc.save_bgn_gen_texture = gc.bgn_gen_texture
        gc.save_n3d_gen_texture = gc.n3d_gen_texture
        gc.save_v3d_gen_texture = gc.v3d_gen_texture
        gc.save_end_gen_texture = gc.end_gen_texture
        gc.bgn_gen_texture = gc.n3d_gen_texture = gc.v3d_gen_texture = gc.end_gen_texture = None
