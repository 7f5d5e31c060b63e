"""glTexEnv: texture environment modes and GL_COMBINE (Mesa's texenv.c)."""

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..state import COMBINE_DEFAULTS, COMBINE_ORDER, MAX_TEXTURE_UNITS, combine_state  # noqa: F401 (exported)
from ._entry import _entry, _enum, _fail, _output, _outside_begin, _padded, _recorded, _scalar_or_vector, _unit

np = lazy_numpy(__name__)


_ENV_MODES = (E.GL_MODULATE, E.GL_REPLACE, E.GL_DECAL, E.GL_BLEND, E.GL_ADD, E.GL_COMBINE)

# GL_COMBINE (ARB_texture_env_combine, GL 1.3): pname -> (field, allowed values); per unit
_COMBINE_RGB_MODES = (E.GL_REPLACE, E.GL_MODULATE, E.GL_ADD, E.GL_ADD_SIGNED, E.GL_INTERPOLATE, E.GL_SUBTRACT,
                      E.GL_DOT3_RGB, E.GL_DOT3_RGBA)
_COMBINE_ALPHA_MODES = (E.GL_REPLACE, E.GL_MODULATE, E.GL_ADD, E.GL_ADD_SIGNED, E.GL_INTERPOLATE, E.GL_SUBTRACT)
_COMBINE_SOURCES = (E.GL_TEXTURE, E.GL_CONSTANT, E.GL_PRIMARY_COLOR, E.GL_PREVIOUS)
_RGB_OPERANDS = (E.GL_SRC_COLOR, E.GL_ONE_MINUS_SRC_COLOR, E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
_ALPHA_OPERANDS = (E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
_COMBINE_PNAMES = {E.GL_COMBINE_RGB: ("rgb", _COMBINE_RGB_MODES), E.GL_COMBINE_ALPHA: ("alpha", _COMBINE_ALPHA_MODES)}
for _k in range(3):
    _COMBINE_PNAMES[E.GL_SOURCE0_RGB + _k] = (f"src{_k}_rgb", _COMBINE_SOURCES)
    _COMBINE_PNAMES[E.GL_SOURCE0_ALPHA + _k] = (f"src{_k}_alpha", _COMBINE_SOURCES)
    _COMBINE_PNAMES[E.GL_OPERAND0_RGB + _k] = (f"op{_k}_rgb", _RGB_OPERANDS)
    _COMBINE_PNAMES[E.GL_OPERAND0_ALPHA + _k] = (f"op{_k}_alpha", _ALPHA_OPERANDS)


def _set_combine(unit, function, pname, value):
    combine = dict(combine_state(unit))
    if pname in (E.GL_RGB_SCALE, E.GL_ALPHA_SCALE):
        if value not in (1.0, 2.0, 4.0):
            _fail(E.GL_INVALID_VALUE, function, f"scale must be 1, 2 or 4, got {value}")
        combine["rgb_scale" if pname == E.GL_RGB_SCALE else "alpha_scale"] = float(value)
    else:
        field, allowed = _COMBINE_PNAMES[pname]
        value = int(value)
        if field.startswith("src") and E.GL_TEXTURE0 <= value < E.GL_TEXTURE0 + MAX_TEXTURE_UNITS:
            combine[field] = value  # ARB_texture_env_crossbar: another unit's texture
        else:
            combine[field] = _enum(value, allowed, function, "combine parameter")
    unit.combine = combine


@_recorded
def _tex_env(ctx, function, target, pname, values, vector, integer):
    target, pname = int(target), int(pname)
    unit = _unit(ctx)
    if target == E.GL_TEXTURE_ENV:
        if pname == E.GL_TEXTURE_ENV_MODE:
            unit.env_mode = _enum(int(values[0]), _ENV_MODES, function, "texture environment mode")
        elif pname in _COMBINE_PNAMES or pname in (E.GL_RGB_SCALE, E.GL_ALPHA_SCALE):
            _set_combine(unit, function, pname, values[0])
        elif pname == E.GL_TEXTURE_ENV_COLOR:
            if not vector:
                _fail(E.GL_INVALID_ENUM, function, "GL_TEXTURE_ENV_COLOR needs the vector form")
            values = _padded(values, (0.0, 0.0, 0.0, 0.0), function)  # short: GL's default for the rest
            color = [v / 2147483647.0 for v in values[:4]] if integer else values[:4]
            unit.env_color = tuple(min(max(float(v), 0.0), 1.0) for v in color)
        else:
            _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a texture environment parameter")
    elif target == E.GL_TEXTURE_FILTER_CONTROL:
        if pname != E.GL_TEXTURE_LOD_BIAS:
            _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a filter-control parameter")
        unit.lod_bias = float(values[0])  # kept for glGetTexEnv; the per-texture bias is what samples
    elif target == E.GL_POINT_SPRITE:
        if pname != E.GL_COORD_REPLACE:
            _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a point-sprite parameter")
        unit.coord_replace = bool(values[0])
    else:
        _fail(E.GL_INVALID_ENUM, function, f"{target:#x} is not a texture environment target")


def glTexEnvi(target, pname, param):
    _tex_env("glTexEnvi", target, pname, (float(param),), False, True)


def glTexEnvf(target, pname, param):
    _tex_env("glTexEnvf", target, pname, (float(param),), False, False)


def glTexEnviv(target, pname, params):
    _tex_env("glTexEnviv", target, pname, _scalar_or_vector(params), True, True)


def glTexEnvfv(target, pname, params):
    """glTexEnv with a vector; a vector shorter than GL reads gets GL's default for the missing components
    (PyOpenGL passes the short array on and Mesa reads past it)."""
    _tex_env("glTexEnvfv", target, pname, _scalar_or_vector(params), True, False)


def glTexEnv(target, pname, params):
    if np.ndim(params) == 0:
        glTexEnvf(target, pname, params)
    else:
        glTexEnvfv(target, pname, params)


def _get_tex_env(function, target, pname):
    ctx = current()
    _outside_begin(ctx, function)
    target, pname = int(target), int(pname)
    unit = _unit(ctx)
    if target == E.GL_TEXTURE_ENV:
        if pname == E.GL_TEXTURE_ENV_MODE:
            return unit.env_mode
        if pname == E.GL_TEXTURE_ENV_COLOR:
            return unit.env_color
        if pname in _COMBINE_PNAMES:
            return combine_state(unit)[_COMBINE_PNAMES[pname][0]]
        if pname in (E.GL_RGB_SCALE, E.GL_ALPHA_SCALE):
            return combine_state(unit)["rgb_scale" if pname == E.GL_RGB_SCALE else "alpha_scale"]
        _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a texture environment parameter")
    if target == E.GL_TEXTURE_FILTER_CONTROL and pname == E.GL_TEXTURE_LOD_BIAS:
        return getattr(unit, "lod_bias", 0.0)
    if target == E.GL_POINT_SPRITE and pname == E.GL_COORD_REPLACE:
        return int(unit.coord_replace)
    _fail(E.GL_INVALID_ENUM, function, f"{target:#x}/{pname:#x} is not a texture environment query")


@_output
@_entry
def glGetTexEnvfv(target, pname):
    value = _get_tex_env("glGetTexEnvfv", target, pname)
    return np.asarray(value, np.float32) if isinstance(value, tuple) else np.float32(value)


@_output
@_entry
def glGetTexEnviv(target, pname):
    value = _get_tex_env("glGetTexEnviv", target, pname)
    if isinstance(value, tuple):  # colours map [0,1] to the integer range
        return np.asarray(np.round(np.asarray(value) * 2147483647.0), np.int64).clip(-2**31, 2**31 - 1).astype(np.int32)
    return np.int32(value)


glGetTexEnvf, glGetTexEnvi = glGetTexEnvfv, glGetTexEnviv
