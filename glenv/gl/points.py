"""Point parameters: glPointParameter (GL 1.4 / ARB_point_parameters, ARB_point_sprite's
coordinate origin) and their glGet values (Mesa's points.c).

Distance attenuation gives each vertex its own size (a ShaderKey bit: only draws that use it
compute it); GL_POINT_SMOOTH and GL_POINT_SPRITE (with glTexEnv GL_COORD_REPLACE per unit)
are enables the renderer turns into their point variants (Renderer._point_key).
"""

from .. import enums as E
from .._lazy import lazy_numpy
from ._entry import _fail, _recorded, _scalar_or_vector

np = lazy_numpy(__name__)

_SCALARS = {E.GL_POINT_SIZE_MIN: "point_size_min", E.GL_POINT_SIZE_MAX: "point_size_max",
            E.GL_POINT_FADE_THRESHOLD_SIZE: "point_fade_threshold"}


@_recorded
def _point_parameter(ctx, function, pname, values):
    state = ctx.state
    pname = int(pname)
    if pname in _SCALARS:
        if values[0] < 0.0:
            _fail(E.GL_INVALID_VALUE, function, f"{pname:#x} must not be negative")
        setattr(state, _SCALARS[pname], float(values[0]))
    elif pname == E.GL_POINT_DISTANCE_ATTENUATION:
        if len(values) < 3:
            raise TypeError(f"{function}(GL_POINT_DISTANCE_ATTENUATION) needs 3 values")
        state.point_attenuation = tuple(float(v) for v in values[:3])
    elif pname == E.GL_POINT_SPRITE_COORD_ORIGIN:
        origin = int(values[0])
        if origin not in (E.GL_LOWER_LEFT, E.GL_UPPER_LEFT):
            _fail(E.GL_INVALID_VALUE, function, f"{origin:#x} is not GL_LOWER_LEFT or GL_UPPER_LEFT")
        state.point_sprite_origin = origin
    else:
        _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a point parameter")


def glPointParameterf(pname, param):
    _point_parameter("glPointParameterf", pname, (float(param),))


def glPointParameteri(pname, param):
    _point_parameter("glPointParameteri", pname, (float(param),))


def glPointParameterfv(pname, params):
    _point_parameter("glPointParameterfv", pname, _scalar_or_vector(params))


def glPointParameteriv(pname, params):
    _point_parameter("glPointParameteriv", pname, _scalar_or_vector(np.asarray(params, np.int64)))


__all__ = ["glPointParameterf", "glPointParameterfv", "glPointParameteri", "glPointParameteriv"]
