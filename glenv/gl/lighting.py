"""Lights, materials, the light model and glColorMaterial, with their glGet* (Mesa's light.c)."""
import copy

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..state import MAX_LIGHTS
from .immediate import note_material
from ._entry import (_FACES, _entry, _enum, _fail, _int_to_float, _output, _outside_begin, _padded, _recorded,
                     _recorded_anywhere, _scalar_or_vector)

np = lazy_numpy(__name__)


_LIGHT_VECTOR = {E.GL_AMBIENT: 4, E.GL_DIFFUSE: 4, E.GL_SPECULAR: 4, E.GL_POSITION: 4, E.GL_SPOT_DIRECTION: 3}
_LIGHT_SCALAR = (E.GL_SPOT_EXPONENT, E.GL_SPOT_CUTOFF, E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION,
                 E.GL_QUADRATIC_ATTENUATION)


def _light_default(index, pname):
    """GL's initial value of a light vector (light 0 is white, the others black)."""
    white = (1.0, 1.0, 1.0, 1.0) if index == 0 else (0.0, 0.0, 0.0, 1.0)
    return {E.GL_AMBIENT: (0.0, 0.0, 0.0, 1.0), E.GL_DIFFUSE: white, E.GL_SPECULAR: white,
            E.GL_POSITION: (0.0, 0.0, 1.0, 0.0), E.GL_SPOT_DIRECTION: (0.0, 0.0, -1.0)}[pname]


@_recorded
def _light(ctx, light, pname, params):
    index = int(light) - E.GL_LIGHT0
    if not 0 <= index < MAX_LIGHTS:
        _fail(E.GL_INVALID_ENUM, "glLight", f"{int(light):#x} is not a light")
    pname = int(pname)
    if pname not in _LIGHT_VECTOR and pname not in _LIGHT_SCALAR:
        _fail(E.GL_INVALID_ENUM, "glLight", f"{pname:#x} is not a light parameter")
    if pname in _LIGHT_VECTOR:  # a short vector: GL's default for the rest
        params = _padded(params, _light_default(index, pname), "glLight")
    value = params[0]
    if pname == E.GL_SPOT_EXPONENT and not 0 <= value <= 128:
        _fail(E.GL_INVALID_VALUE, "glLight", "GL_SPOT_EXPONENT must be in [0, 128]")
    if pname == E.GL_SPOT_CUTOFF and not (0 <= value <= 90 or value == 180):
        _fail(E.GL_INVALID_VALUE, "glLight", "GL_SPOT_CUTOFF must be in [0, 90] or 180")
    if pname in (E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION, E.GL_QUADRATIC_ATTENUATION) and value < 0:
        _fail(E.GL_INVALID_VALUE, "glLight", "attenuation must not be negative")
    target = ctx.state.lights[index]
    if pname == E.GL_POSITION:
        # transformed by the modelview in force now, as GL does at call time
        target.position = tuple(float(v) for v in ctx.state.modelview.top @ np.asarray(params[:4]))
    elif pname == E.GL_SPOT_DIRECTION:
        target.spot_direction = tuple(float(v) for v in ctx.state.modelview.top[:3, :3] @ np.asarray(params[:3]))
    elif pname in _LIGHT_VECTOR:
        setattr(target, {E.GL_AMBIENT: "ambient", E.GL_DIFFUSE: "diffuse", E.GL_SPECULAR: "specular"}[pname],
                tuple(params[:4]))
    elif pname == E.GL_SPOT_EXPONENT:
        target.spot_exponent = value
    elif pname == E.GL_SPOT_CUTOFF:
        target.spot_cutoff = value
    else:
        k = list(target.attenuation)
        k[(E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION, E.GL_QUADRATIC_ATTENUATION).index(pname)] = value
        target.attenuation = tuple(k)


def glLightf(light, pname, param):
    # Mesa's _mesa_Lightf: the value padded to four with zeros, so vector pnames are accepted too
    _light(light, pname, (float(param), 0.0, 0.0, 0.0))


def glLightfv(light, pname, params):
    """glLight with a vector; a vector shorter than GL reads gets GL's default for the missing components
    (PyOpenGL passes the short array on and Mesa reads past it)."""
    _light(light, pname, _scalar_or_vector(params))


def glLightiv(light, pname, params):
    values = _scalar_or_vector(params)
    if int(pname) in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR):
        values = _int_to_float(values)  # integer colours map [-2^31, 2^31) to [-1, 1]
    _light(light, pname, values)


def glLighti(light, pname, param):
    glLightiv(light, pname, (int(param), 0, 0, 0))  # Mesa's _mesa_Lighti: through Lightiv


def glLight(light, pname, params):
    if isinstance(params, (int, float, np.number)):
        glLightf(light, pname, params)
    else:
        glLightfv(light, pname, params)


_MATERIAL_VECTOR = {E.GL_AMBIENT: "ambient", E.GL_DIFFUSE: "diffuse", E.GL_SPECULAR: "specular",
                    E.GL_EMISSION: "emission"}


_MATERIAL_DEFAULTS = {E.GL_AMBIENT: (0.2, 0.2, 0.2, 1.0), E.GL_DIFFUSE: (0.8, 0.8, 0.8, 1.0),
                      E.GL_SPECULAR: (0.0, 0.0, 0.0, 1.0), E.GL_EMISSION: (0.0, 0.0, 0.0, 1.0)}


@_recorded_anywhere
def _material(ctx, face, pname, params):
    # Between glBegin and glEnd the change holds from the next vertex on: immediate mode records
    # it (immediate.note_material) and draws each primitive with its provoking vertex's material.
    face = _enum(face, _FACES, "glMaterial", "face")
    pname = int(pname)
    if pname not in _MATERIAL_VECTOR and pname not in (E.GL_SHININESS, E.GL_AMBIENT_AND_DIFFUSE,
                                                       E.GL_COLOR_INDEXES):
        _fail(E.GL_INVALID_ENUM, "glMaterial", f"{pname:#x} is not a material parameter")
    if pname == E.GL_SHININESS and not 0 <= params[0] <= 128:
        _fail(E.GL_INVALID_VALUE, "glMaterial", "GL_SHININESS must be in [0, 128]")
    if pname != E.GL_SHININESS and pname != E.GL_COLOR_INDEXES:  # a short colour: GL's default for the rest
        params = _padded(params, _MATERIAL_DEFAULTS.get(pname, (0.2, 0.2, 0.2, 1.0)), "glMaterial")
    state = ctx.state
    before = (copy.copy(state.front_material), copy.copy(state.back_material))
    targets = {E.GL_FRONT: (state.front_material,), E.GL_BACK: (state.back_material,),
               E.GL_FRONT_AND_BACK: (state.front_material, state.back_material)}[face]
    for material in targets:
        if pname == E.GL_SHININESS:
            material.shininess = params[0]
        elif pname == E.GL_AMBIENT_AND_DIFFUSE:
            material.ambient = material.diffuse = tuple(params[:4])
        elif pname in _MATERIAL_VECTOR:
            setattr(material, _MATERIAL_VECTOR[pname], tuple(params[:4]))
    if ctx.immediate is not None and ctx.compiler is None:
        note_material(ctx, before)


def glMaterialf(face, pname, param):
    # vector pnames read (param, 0, 0, 0): glenv's pick (Mesa reads past the one value)
    _material(face, pname, (float(param), 0.0, 0.0, 0.0))


def glMaterialfv(face, pname, params):
    """glMaterial with a vector; a vector shorter than GL reads gets GL's default for the missing components
    (PyOpenGL passes the short array on and Mesa reads past it)."""
    _material(face, pname, _scalar_or_vector(params))


glMateriali = glMaterialf


def glMaterialiv(face, pname, params):
    values = _scalar_or_vector(params)
    if int(pname) in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_AMBIENT_AND_DIFFUSE):
        values = _int_to_float(values)
    _material(face, pname, values)


def glMaterial(face, pname, params):
    if isinstance(params, (int, float, np.number)):
        glMaterialf(face, pname, params)
    else:
        glMaterialfv(face, pname, params)


@_recorded
def _light_model(ctx, pname, params):
    state = ctx.state
    if pname == E.GL_LIGHT_MODEL_AMBIENT:
        params = _padded(params, (0.2, 0.2, 0.2, 1.0), "glLightModel")
        state.light_model_ambient = tuple(params[:4])
    elif pname == E.GL_LIGHT_MODEL_LOCAL_VIEWER:
        state.light_model_local_viewer = params[0] != 0.0
    elif pname == E.GL_LIGHT_MODEL_TWO_SIDE:
        state.light_model_two_side = params[0] != 0.0
    elif pname == E.GL_LIGHT_MODEL_COLOR_CONTROL:
        state.light_model_color_control = _enum(params[0], (E.GL_SINGLE_COLOR, E.GL_SEPARATE_SPECULAR_COLOR),
                                                "glLightModel")
    else:
        _fail(E.GL_INVALID_ENUM, "glLightModel", f"{int(pname):#x} is not a light model parameter")


def glLightModelf(pname, param):
    _light_model(int(pname), (float(param), 0.0, 0.0, 0.0))  # padded as Mesa's _mesa_LightModelf


def glLightModelfv(pname, params):
    """glLightModel with a vector; a vector shorter than GL reads gets GL's default for the missing components
    (PyOpenGL passes the short array on and Mesa reads past it)."""
    _light_model(int(pname), _scalar_or_vector(params))


def glLightModeli(pname, param):
    glLightModeliv(pname, (int(param), 0, 0, 0))  # Mesa's _mesa_LightModeli: through LightModeliv


def glLightModeliv(pname, params):
    values = _scalar_or_vector(params)
    _light_model(int(pname), _int_to_float(values) if int(pname) == E.GL_LIGHT_MODEL_AMBIENT else values)


def glLightModel(pname, params):
    if isinstance(params, (int, float, np.number)):
        glLightModelf(pname, params)
    else:
        glLightModelfv(pname, params)


@_recorded
def glColorMaterial(ctx, face, mode):
    face = _enum(face, _FACES, "glColorMaterial", "face")
    mode = _enum(mode, (E.GL_EMISSION, E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_AMBIENT_AND_DIFFUSE),
                 "glColorMaterial", "mode")
    tracking = ctx.state.enabled(E.GL_COLOR_MATERIAL)
    if tracking:
        _track_color_material(ctx)  # the properties tracked so far keep the last colour
    ctx.state.color_material_face, ctx.state.color_material_mode = face, mode
    if tracking:
        _track_color_material(ctx)


def _track_color_material(ctx):
    """Copy the current colour into the material properties GL_COLOR_MATERIAL tracks.

    GL's materials follow the current colour while tracking is on and keep the last one after
    (Mesa's _mesa_update_color_material): done when tracking starts, stops or changes target,
    and before glGetMaterial reads it; the shaders track per vertex in between.
    """
    state = ctx.state
    mode = state.color_material_mode
    names = ("ambient", "diffuse") if mode == E.GL_AMBIENT_AND_DIFFUSE else (_MATERIAL_VECTOR[mode],)
    faces = {E.GL_FRONT: (state.front_material,), E.GL_BACK: (state.back_material,),
             E.GL_FRONT_AND_BACK: (state.front_material, state.back_material)}[state.color_material_face]
    for material in faces:
        for name in names:
            setattr(material, name, tuple(state.color))


@_output
@_entry
def glGetLightfv(light, pname):
    ctx = current()
    _outside_begin(ctx, "glGetLightfv")
    index = int(light) - E.GL_LIGHT0
    if not 0 <= index < MAX_LIGHTS:
        _fail(E.GL_INVALID_ENUM, "glGetLightfv", f"{int(light):#x} is not a light")
    target = ctx.state.lights[index]
    values = {E.GL_AMBIENT: target.ambient, E.GL_DIFFUSE: target.diffuse, E.GL_SPECULAR: target.specular,
              E.GL_POSITION: target.position, E.GL_SPOT_DIRECTION: target.spot_direction,
              E.GL_SPOT_EXPONENT: target.spot_exponent, E.GL_SPOT_CUTOFF: target.spot_cutoff,
              E.GL_CONSTANT_ATTENUATION: target.attenuation[0], E.GL_LINEAR_ATTENUATION: target.attenuation[1],
              E.GL_QUADRATIC_ATTENUATION: target.attenuation[2]}
    if int(pname) not in values:
        _fail(E.GL_INVALID_ENUM, "glGetLightfv", f"{int(pname):#x} is not a light parameter")
    value = np.asarray(values[int(pname)], dtype=np.float32)
    return value if value.ndim else np.float32(value)


@_output
@_entry
def glGetMaterialfv(face, pname):
    ctx = current()
    _outside_begin(ctx, "glGetMaterialfv")
    face = _enum(face, (E.GL_FRONT, E.GL_BACK), "glGetMaterialfv", "face")
    if ctx.state.enabled(E.GL_COLOR_MATERIAL):
        _track_color_material(ctx)
    material = ctx.state.front_material if face == E.GL_FRONT else ctx.state.back_material
    values = {E.GL_AMBIENT: material.ambient, E.GL_DIFFUSE: material.diffuse, E.GL_SPECULAR: material.specular,
              E.GL_EMISSION: material.emission, E.GL_SHININESS: material.shininess}
    if int(pname) not in values:
        _fail(E.GL_INVALID_ENUM, "glGetMaterialfv", f"{int(pname):#x} is not a material parameter")
    value = np.asarray(values[int(pname)], dtype=np.float32)
    return value if value.ndim else np.float32(value)


_COLOR_PNAMES = (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION)


def _as_integers(pname, value):
    """glGet*iv: colours as Mesa's FLOAT_TO_INT (truncated), other values rounded."""
    if value is None:
        return None
    v = np.asarray(value, dtype=np.float64)
    v = np.trunc(v * 2147483647.0) if int(pname) in _COLOR_PNAMES else np.round(v)
    v = v.clip(-2**31, 2**31 - 1).astype(np.int32)
    return v if v.ndim else np.int32(v)


@_output
def glGetLightiv(light, pname):
    return _as_integers(pname, glGetLightfv(light, pname))


@_output
def glGetMaterialiv(face, pname):
    return _as_integers(pname, glGetMaterialfv(face, pname))
