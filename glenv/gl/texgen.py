"""glTexGen: texture-coordinate generation (Mesa's texgen.c)."""

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..matrix import safe_inverse
from ._entry import _entry, _fail, _output, _outside_begin, _padded, _recorded, _scalar_or_vector, _unit

np = lazy_numpy(__name__)


_COORDS = {E.GL_S: 0, E.GL_T: 1, E.GL_R: 2, E.GL_Q: 3}
_TEXGEN_MODES = (E.GL_OBJECT_LINEAR, E.GL_EYE_LINEAR, E.GL_SPHERE_MAP, E.GL_REFLECTION_MAP, E.GL_NORMAL_MAP)


@_recorded
def _tex_gen(ctx, function, coord, pname, values, vector):
    index = _COORDS.get(int(coord))
    if index is None:
        _fail(E.GL_INVALID_ENUM, function, f"{int(coord):#x} is not a texture coordinate")
    pname = int(pname)
    texgen = _unit(ctx).texgen[index]
    if pname == E.GL_TEXTURE_GEN_MODE:
        mode = int(values[0])
        legal = mode in (E.GL_OBJECT_LINEAR, E.GL_EYE_LINEAR)
        legal = legal or (mode == E.GL_SPHERE_MAP and index < 2)
        legal = legal or (mode in (E.GL_REFLECTION_MAP, E.GL_NORMAL_MAP) and index < 3)
        if not legal:
            _fail(E.GL_INVALID_ENUM, function, f"texgen mode {mode:#x} is not allowed for coordinate "
                                               f"{'STRQ'[index]}")
        texgen.mode = mode
    elif pname in (E.GL_OBJECT_PLANE, E.GL_EYE_PLANE):
        if not vector:
            _fail(E.GL_INVALID_ENUM, function, "planes need the vector form")
        # a short plane: GL's initial plane of the coordinate for the rest
        values = _padded(values, ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0))[index] if index < 2 else (0.0,) * 4,
                         function)
        plane = np.asarray(values[:4], np.float64)
        if pname == E.GL_OBJECT_PLANE:
            texgen.object_plane = tuple(float(v) for v in plane)
        else:
            # the plane is taken into eye space now, through the current inverse modelview
            texgen.eye_plane = tuple(float(v) for v in plane @ safe_inverse(ctx.state.modelview.top))
    else:
        _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a texgen parameter")


def glTexGeni(coord, pname, param):
    _tex_gen("glTexGeni", coord, pname, (float(param),), False)


def glTexGenf(coord, pname, param):
    _tex_gen("glTexGenf", coord, pname, (float(param),), False)


glTexGend = glTexGenf


def glTexGeniv(coord, pname, params):
    _tex_gen("glTexGeniv", coord, pname, _scalar_or_vector(params), True)


def glTexGenfv(coord, pname, params):
    """glTexGen with a vector (a plane); a vector shorter than GL reads gets GL's default for the missing components
    (PyOpenGL passes the short array on and Mesa reads past it)."""
    _tex_gen("glTexGenfv", coord, pname, _scalar_or_vector(params), True)


glTexGendv = glTexGenfv


def glTexGen(coord, pname, params):
    if np.ndim(params) == 0:
        glTexGenf(coord, pname, params)
    else:
        glTexGenfv(coord, pname, params)


def _get_tex_gen(function, coord, pname):
    ctx = current()
    _outside_begin(ctx, function)
    index = _COORDS.get(int(coord))
    if index is None:
        _fail(E.GL_INVALID_ENUM, function, f"{int(coord):#x} is not a texture coordinate")
    texgen = _unit(ctx).texgen[index]
    pname = int(pname)
    if pname == E.GL_TEXTURE_GEN_MODE:
        return texgen.mode
    if pname == E.GL_OBJECT_PLANE:
        return texgen.object_plane
    if pname == E.GL_EYE_PLANE:
        return texgen.eye_plane
    _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a texgen parameter")


@_output
@_entry
def glGetTexGenfv(coord, pname):
    value = _get_tex_gen("glGetTexGenfv", coord, pname)
    return np.asarray(value, np.float32) if isinstance(value, tuple) else np.float32(value)


@_output
@_entry
def glGetTexGendv(coord, pname):
    value = _get_tex_gen("glGetTexGendv", coord, pname)
    return np.asarray(value, np.float64) if isinstance(value, tuple) else np.float64(value)


@_output
@_entry
def glGetTexGeniv(coord, pname):
    value = _get_tex_gen("glGetTexGeniv", coord, pname)
    return np.asarray(np.round(value), np.int32) if isinstance(value, tuple) else np.int32(value)
