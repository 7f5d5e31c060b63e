"""GLE, the OpenGL Tubing and Extrusion library, in PyOpenGL's spelling.

`from glenv.gle import *` works like `from OpenGL.GLE import *`: the TUBE_ / GLE_TEXTURE_
constants and gleSetJoinStyle, gleGetJoinStyle, gleSetNumSides, gleGetNumSides,
glePolyCylinder, glePolyCone, gleExtrusion, gleTwistExtrusion, gleSuperExtrusion,
gleSpiral, gleLathe, gleHelicoid, gleToroid, gleScrew and gleTextureMode, with PyOpenGL's
argument lists (the C counts ncp / npoints come from the arrays; colours, normals, up
vectors and xforms may be None).

The geometry is a port of GLE 3.1's C sources (one module per C file: extrude.c,
ex_raw.c, ex_angle.c, ex_cut_round.c, round_cap.c, segment.c, intersect.c, view.c,
texgen.c, port.h, tube_gc.h), Copyright (C) 1991-2003 Linas Vepstas <linas@linas.org>,
used under the IBM example source code licence GLE's sources are offered under (free use,
free distribution, free modification; disclaimer of warranty). It emits the same
triangle strips, normals, colours and texture coordinates through GL as libgle, end caps
included (they go through glenv.glu.tess, the port of libGLU's tessellator, as libgle's go
through libGLU).
"""
import numpy as _np

from . import extrude as _ex
from .constants import *  # noqa: F401,F403
from .constants import __all__ as _constants_all
from .texgen import gleTextureMode

gleSetJoinStyle = _ex.gleSetJoinStyle
gleGetJoinStyle = _ex.gleGetJoinStyle
gleSetNumSides = _ex.gleSetNumSides
gleGetNumSides = _ex.gleGetNumSides


def _points(array, width):
    """A sequence or array of points as a contiguous (n, width) float64 array."""
    return _np.ascontiguousarray(_np.asarray(array, dtype=_np.float64).reshape(-1, width))


def _optional(array, width):
    return None if array is None else _points(array, width)


def _colors(array):
    # gleColor is float[3]
    return None if array is None else _np.asarray(array, dtype=_np.float32).reshape(-1, 3)


def _xform(array):
    return None if array is None else _np.asarray(array, dtype=_np.float64).reshape(2, 3)


def _up(up):
    return None if up is None else _np.asarray(up, dtype=_np.float64).reshape(3).copy()


def glePolyCylinder(point_array, color_array, radius):
    points = _points(point_array, 3)
    _ex.glePolyCylinder(len(points), points, _colors(color_array), float(radius))


def glePolyCone(point_array, color_array, radius_array):
    points = _points(point_array, 3)
    _ex.glePolyCone(len(points), points, _colors(color_array),
                    _np.asarray(radius_array, dtype=_np.float64).reshape(-1))


def gleExtrusion(contour, cont_normal, up, point_array, color_array):
    contour, points = _points(contour, 2), _points(point_array, 3)
    _ex.gleExtrusion(len(contour), contour, _optional(cont_normal, 2), _up(up), len(points), points,
                     _colors(color_array))


def gleTwistExtrusion(contour, cont_normal, up, point_array, color_array, twist_array):
    contour, points = _points(contour, 2), _points(point_array, 3)
    _ex.gleTwistExtrusion(len(contour), contour, _optional(cont_normal, 2), _up(up), len(points), points,
                          _colors(color_array), _np.asarray(twist_array, dtype=_np.float64).reshape(-1))


def gleSuperExtrusion(contour, cont_normal, up, point_array, color_array, xform_array):
    contour, points = _points(contour, 2), _points(point_array, 3)
    xforms = None if xform_array is None else _np.asarray(xform_array, dtype=_np.float64).reshape(-1, 2, 3)
    _ex.gleSuperExtrusion(len(contour), contour, _optional(cont_normal, 2), _up(up), len(points), points,
                          _colors(color_array), xforms)


def gleSpiral(contour, cont_normal, up, startRadius, drdTheta, startZ, dzdTheta, startXform, dXformdTheta,
              startTheta, sweepTheta):
    contour = _points(contour, 2)
    _ex.gleSpiral(len(contour), contour, _optional(cont_normal, 2), _up(up), float(startRadius),
                  float(drdTheta), float(startZ), float(dzdTheta), _xform(startXform), _xform(dXformdTheta),
                  float(startTheta), float(sweepTheta))


def gleLathe(contour, cont_normal, up, startRadius, drdTheta, startZ, dzdTheta, startXform, dXformdTheta,
             startTheta, sweepTheta):
    contour = _points(contour, 2)
    _ex.gleLathe(len(contour), contour, _optional(cont_normal, 2), _up(up), float(startRadius),
                 float(drdTheta), float(startZ), float(dzdTheta), _xform(startXform), _xform(dXformdTheta),
                 float(startTheta), float(sweepTheta))


def gleHelicoid(rToroid, startRadius, drdTheta, startZ, dzdTheta, startXform, dXformdTheta, startTheta,
                sweepTheta):
    _ex.gleHelicoid(float(rToroid), float(startRadius), float(drdTheta), float(startZ), float(dzdTheta),
                    _xform(startXform), _xform(dXformdTheta), float(startTheta), float(sweepTheta))


def gleToroid(rToroid, startRadius, drdTheta, startZ, dzdTheta, startXform, dXformdTheta, startTheta,
              sweepTheta):
    _ex.gleToroid(float(rToroid), float(startRadius), float(drdTheta), float(startZ), float(dzdTheta),
                  _xform(startXform), _xform(dXformdTheta), float(startTheta), float(sweepTheta))


def gleScrew(contour, cont_normal, up, startz, endz, twist):
    contour = _points(contour, 2)
    _ex.gleScrew(len(contour), contour, _optional(cont_normal, 2), _up(up), float(startz), float(endz),
                 float(twist))


__all__ = list(_constants_all) + [
    "gleSetJoinStyle", "gleGetJoinStyle", "gleSetNumSides", "gleGetNumSides", "glePolyCylinder",
    "glePolyCone", "gleExtrusion", "gleTwistExtrusion", "gleSuperExtrusion", "gleSpiral", "gleLathe",
    "gleHelicoid", "gleToroid", "gleScrew", "gleTextureMode",
]
