"""extrude.c: the GLE entry points, all built on gleSuperExtrusion.

Ported from GLE 3.1, Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>, under the IBM
example source code licence (free use, distribution and modification; no warranty).
Arguments arrive as numpy arrays (extrude.c's C arrays); glenv.gle's __init__ converts
PyOpenGL's Python calling conventions.
"""
import math

import numpy as np

from . import tube_gc
from .constants import (TUBE_CONTOUR_CLOSED, TUBE_JN_ANGLE, TUBE_JN_CUT, TUBE_JN_MASK, TUBE_JN_RAW,
                        TUBE_JN_ROUND, TUBE_NORM_PATH_EDGE)
from .ex_angle import extrusion_angle_join
from .ex_cut_round import extrusion_round_or_cut_join
from .ex_raw import extrusion_raw_join
from .intersect import find_non_degenerate_point
from .port import IS_LIGHTING_ON


def gleSetJoinStyle(style):
    tube_gc.gc().join_style = int(style)


def gleGetJoinStyle():
    return tube_gc.gc().join_style


def gleSetNumSides(slices):
    tube_gc.setup_circle(tube_gc.gc(), int(slices))


def gleGetNumSides():
    return tube_gc.gc().slices


def gleSuperExtrusion(ncp, contour, cont_normal, up, npoints, point_array, color_array, xform_array):
    gc = tube_gc.gc()
    gc.ncp, gc.contour, gc.cont_normal = ncp, contour, cont_normal
    gc.npoints = npoints
    style = gc.join_style & TUBE_JN_MASK
    if style == TUBE_JN_RAW:
        extrusion_raw_join(ncp, contour, cont_normal, up, npoints, point_array, color_array, xform_array)
    elif style == TUBE_JN_ANGLE:
        extrusion_angle_join(ncp, contour, cont_normal, up, npoints, point_array, color_array, xform_array)
    elif style in (TUBE_JN_CUT, TUBE_JN_ROUND):
        extrusion_round_or_cut_join(ncp, contour, cont_normal, up, npoints, point_array, color_array,
                                    xform_array)


def gleExtrusion(ncp, contour, cont_normal, up, npoints, point_array, color_array):
    gleSuperExtrusion(ncp, contour, cont_normal, up, npoints, point_array, color_array, None)


def gen_polycone(npoints, point_array, color_array, radius, xform_array):
    gc = tube_gc.gc()
    nslices = gc.slices
    norm = gc.norm
    if xform_array is not None:
        radius = 1.0
    circle = radius * norm

    # the first non-degenerate segment decides the up vector
    i = 0
    i, _, v21 = find_non_degenerate_point(i, npoints, point_array)
    if i == npoints:
        return
    if v21[0] == 0.0 and v21[2] == 0.0:
        up = np.array([1.0, 1.0, 1.0])
    else:
        up = np.array([0.0, 1.0, 0.0])

    saved_style = gc.join_style
    gc.join_style |= TUBE_CONTOUR_CLOSED
    try:
        gleSuperExtrusion(nslices, circle, norm if IS_LIGHTING_ON() else None, up, npoints, point_array,
                          color_array, xform_array)
    finally:
        gc.join_style = saved_style


def glePolyCylinder(npoints, point_array, color_array, radius):
    gen_polycone(npoints, point_array, color_array, radius, None)


def glePolyCone(npoints, point_array, color_array, radius_array):
    xforms = np.zeros((npoints, 2, 3))
    xforms[:, 0, 0] = radius_array[:npoints]
    xforms[:, 1, 1] = radius_array[:npoints]
    gen_polycone(npoints, point_array, color_array, 1.0, xforms)


def gleTwistExtrusion(ncp, contour, cont_normal, up, npoints, point_array, color_array, twist_array):
    xforms = np.zeros((npoints, 2, 3))
    for j in range(npoints):
        angle = (math.pi / 180.0) * twist_array[j]
        si, co = math.sin(angle), math.cos(angle)
        xforms[j, 0, 0], xforms[j, 0, 1] = co, -si
        xforms[j, 1, 0], xforms[j, 1, 1] = si, co
    gleSuperExtrusion(ncp, contour, cont_normal, up, npoints, point_array, color_array, xforms)


def gleSpiral(ncp, contour, cont_normal, up, startRadius, drdTheta, startZ, dzdTheta, startXform,
              dXformdTheta, startTheta, sweepTheta):
    """Sweep the contour along a helix by parallel transport (the first and last points hidden)."""
    gc = tube_gc.gc()
    npoints = int((float(gc.slices) / 360.0) * abs(sweepTheta)) + 4
    pts = np.zeros((npoints, 3))
    xforms = None if startXform is None else np.zeros((npoints, 2, 3))

    deltaAngle = (math.pi / 180.0) * sweepTheta / float(npoints - 3)
    startTheta = startTheta * math.pi / 180.0 - deltaAngle
    cprev, sprev = math.cos(startTheta), math.sin(startTheta)
    cdelta, sdelta = math.cos(deltaAngle), math.sin(deltaAngle)

    delta = deltaAngle / (2.0 * math.pi)
    dzdTheta *= delta
    drdTheta *= delta
    startZ -= dzdTheta
    startRadius -= drdTheta

    for i in range(npoints):
        pts[i] = (startRadius * cprev, startRadius * sprev, startZ)
        startZ += dzdTheta
        startRadius += drdTheta
        ccurr = cprev * cdelta - sprev * sdelta
        scurr = cprev * sdelta + sprev * cdelta
        cprev, sprev = ccurr, scurr

    if startXform is not None:
        start = np.asarray(startXform, dtype=np.float64).reshape(2, 3)
        if dXformdTheta is None:
            xforms[:] = start
        else:
            dx = np.asarray(dXformdTheta, dtype=np.float64).reshape(2, 3)
            delta_trans = delta * dx[:, 2]
            trans = start[:, 2].copy()
            # exp of the tangent matrix by (1 + x/32) ** 32: five squarings
            delta /= 32.0
            mA = np.array([[1.0 + delta * dx[0, 0], delta * dx[0, 1]],
                           [delta * dx[1, 0], 1.0 + delta * dx[1, 1]]])
            mB = _product_2x2(mA, mA)
            mA = _product_2x2(mB, mB)
            mB = _product_2x2(mA, mA)
            mA = _product_2x2(mB, mB)
            mB = _product_2x2(mA, mA)
            run = start[:, :2].copy()
            xforms[0] = start
            for i in range(1, npoints):
                xforms[i, :, :2] = run
                run = _product_2x2(mB, run)
                xforms[i, :, 2] = trans
                trans = trans + delta_trans

    saved_style = gc.join_style
    gc.join_style = (gc.join_style & ~TUBE_JN_MASK) | TUBE_JN_ANGLE
    try:
        gleSuperExtrusion(ncp, contour, cont_normal, up, npoints, pts, None, xforms)
    finally:
        gc.join_style = saved_style


def _product_2x2(a, b):
    """MATRIX_PRODUCT_2X2, term by term as the C macro sums."""
    return np.array([[a[0][0] * b[0][0] + a[0][1] * b[1][0], a[0][0] * b[0][1] + a[0][1] * b[1][1]],
                     [a[1][0] * b[0][0] + a[1][1] * b[1][0], a[1][0] * b[0][1] + a[1][1] * b[1][1]]])


def gleLathe(ncp, contour, cont_normal, up, startRadius, drdTheta, startZ, dzdTheta, startXform,
             dXformdTheta, startTheta, sweepTheta):
    """gleSpiral with the radius and z changes moved into the contour's affine translation."""
    up = np.array([0.0, 1.0, 0.0]) if up is None else np.asarray(up, dtype=np.float64)
    if up[1] != 0.0:
        localup = np.array([up[0], 0.0, up[2]])
        length = float(np.linalg.norm(localup))
        if length != 0.0:
            # the C code scales twice (by hand, then VEC_SCALE): kept
            length = 1.0 / length
            localup[0] *= length
            localup[2] *= length
            localup *= length
        else:
            localup = np.array([0.0, 0.0, 1.0])
    else:
        localup = up.copy()

    trans = (localup[2] * drdTheta - localup[0] * dzdTheta,
             localup[0] * drdTheta + localup[2] * dzdTheta)
    if startXform is not None:
        if dXformdTheta is not None:
            delt = np.array(dXformdTheta, dtype=np.float64).reshape(2, 3)
            delt[0, 2] += trans[0]
            delt[1, 2] += trans[1]
        else:
            delt = np.array([[0.0, 0.0, trans[0]], [0.0, 0.0, trans[1]]])
        gleSpiral(ncp, contour, cont_normal, up, startRadius, 0.0, startZ, 0.0, startXform, delt,
                  startTheta, sweepTheta)
    else:
        start = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        delt = np.array([[0.0, 0.0, trans[0]], [0.0, 0.0, trans[1]]])
        gleSpiral(ncp, contour, cont_normal, up, startRadius, 0.0, startZ, 0.0, start, delt,
                  startTheta, sweepTheta)


def super_helix(rToroid, startRadius, drdTheta, startZ, dzdTheta, startXform, dXformdTheta, startTheta,
                sweepTheta, helix_callback):
    gc = tube_gc.gc()
    nslices = gc.slices
    norm = gc.norm
    circle = rToroid * norm
    up = np.array([1.0, 0.0, 0.0])
    saved_style = gc.join_style
    gc.join_style |= TUBE_CONTOUR_CLOSED | TUBE_NORM_PATH_EDGE
    try:
        helix_callback(nslices, circle, norm if IS_LIGHTING_ON() else None, up, startRadius, drdTheta,
                       startZ, dzdTheta, startXform, dXformdTheta, startTheta, sweepTheta)
    finally:
        gc.join_style = saved_style


def gleHelicoid(rToroid, startRadius, drdTheta, startZ, dzdTheta, startXform, dXformdTheta, startTheta,
                sweepTheta):
    super_helix(rToroid, startRadius, drdTheta, startZ, dzdTheta, startXform, dXformdTheta, startTheta,
                sweepTheta, gleSpiral)


def gleToroid(rToroid, startRadius, drdTheta, startZ, dzdTheta, startXform, dXformdTheta, startTheta,
              sweepTheta):
    super_helix(rToroid, startRadius, drdTheta, startZ, dzdTheta, startXform, dXformdTheta, startTheta,
                sweepTheta, gleLathe)


def gleScrew(ncp, contour, cont_normal, up, startz, endz, twist):
    numsegs = int(abs(twist / 18.0)) + 4
    path = np.zeros((numsegs, 3))
    twarr = np.zeros(numsegs)
    delta = (endz - startz) / float(numsegs - 3)
    currz = startz - delta
    delang = twist / float(numsegs - 3)
    currang = -delang
    for i in range(numsegs):
        path[i, 2] = currz
        currz += delta
        twarr[i] = currang
        currang += delang
    gleTwistExtrusion(ncp, contour, cont_normal, up, numsegs, path, None, twarr)
