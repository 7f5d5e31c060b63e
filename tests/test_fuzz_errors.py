"""Differential fuzzing of GL error semantics: glenv against Mesa's compatibility pipeline.

Hypothesis draws random sequences of GL 1.x calls, valid and invalid (enums from a pool of
real GL enums plus junk, extreme values, calls between glBegin/glEnd and inside display
lists, stack overflow and underflow). Each sequence becomes one PyOpenGL program that records
glGetError() after every call; glenv.oracle runs it on Mesa and on glenv, both with plain
glGetError semantics (error_checking=False). The error codes must agree call by call, and at
the end the queried glGet* state and the frame must agree.

CI runs a fixed (derandomized) number of examples; more with
    GLENV_FUZZ_EXAMPLES=2000 python3 -m pytest tests/test_fuzz_errors.py
and GLENV_FUZZ_RANDOM=1 draws a new random stream each run instead of the fixed one.
"""
import os

import numpy as np
import pytest

from glenv import enums as E
from glenv import oracle as O

hypothesis = pytest.importorskip("hypothesis", reason="hypothesis is not installed (pip install hypothesis)")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

EXAMPLES = int(os.environ.get("GLENV_FUZZ_EXAMPLES", "25"))
RANDOM = os.environ.get("GLENV_FUZZ_RANDOM", "") not in ("", "0")
WIDTH = HEIGHT = 24

FUZZ_SETTINGS = settings(max_examples=EXAMPLES, deadline=None, derandomize=not RANDOM, database=None,
                         suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@pytest.fixture(scope="module")
def need_oracle(needs_oracle):
    available, reason = O.glenv_available()
    if not available:
        pytest.skip(reason)


# -- the enum pool -----------------------------------------------------------------------
def _e(*names):
    return tuple(getattr(E, name) for name in names)


CAPS = _e("GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT7", "GL_COLOR_MATERIAL", "GL_NORMALIZE",
          "GL_RESCALE_NORMAL", "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_BLEND", "GL_ALPHA_TEST", "GL_SCISSOR_TEST",
          "GL_FOG", "GL_DITHER", "GL_POLYGON_OFFSET_FILL", "GL_LINE_SMOOTH", "GL_POINT_SMOOTH",
          "GL_TEXTURE_2D", "GL_TEXTURE_1D", "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T", "GL_CLIP_PLANE0",
          "GL_COLOR_LOGIC_OP", "GL_MULTISAMPLE", "GL_STENCIL_TEST")
CLIENT_CAPS = _e("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_TEXTURE_COORD_ARRAY")
MATRIX_MODES = _e("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE")
PRIMITIVES = _e("GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
                "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
COMPARE = _e("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS")
BLEND = _e("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA",
           "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_COLOR", "GL_SRC_ALPHA_SATURATE", "GL_CONSTANT_COLOR")
FACES = _e("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
POLYGON_MODES = _e("GL_POINT", "GL_LINE", "GL_FILL")
SHADE = _e("GL_FLAT", "GL_SMOOTH")
WINDING = _e("GL_CW", "GL_CCW")
HINT_TARGETS = _e("GL_PERSPECTIVE_CORRECTION_HINT", "GL_FOG_HINT", "GL_LINE_SMOOTH_HINT", "GL_GENERATE_MIPMAP_HINT")
HINT_MODES = _e("GL_FASTEST", "GL_NICEST", "GL_DONT_CARE")
FOG_PARAMS = _e("GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END")
FOG_MODES = _e("GL_LINEAR", "GL_EXP", "GL_EXP2")
LIGHTS = _e("GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT7") + (E.GL_LIGHT0 + 8,)
LIGHT_SCALARS = _e("GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                   "GL_QUADRATIC_ATTENUATION")
LIGHT_VECTORS = _e("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION")
MATERIAL_PARAMS = _e("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS",
                     "GL_AMBIENT_AND_DIFFUSE")
LIGHT_MODEL = _e("GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_AMBIENT",
                 "GL_LIGHT_MODEL_COLOR_CONTROL")
STENCIL_OPS = _e("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT")
LIST_MODES = _e("GL_COMPILE", "GL_COMPILE_AND_EXECUTE")
# glenv has 4 texture units, Mesa (llvmpipe) 8 coordinate / 192 image units: GL_TEXTURE4..191 are
# valid for glActiveTexture on Mesa only (a documented difference, docs/reliability.md): not drawn.
UNITS = (E.GL_TEXTURE0, E.GL_TEXTURE0 + 1, E.GL_TEXTURE0 + 3, E.GL_TEXTURE0 + 192)
MESA_ONLY_UNITS = range(E.GL_TEXTURE0 + 4, E.GL_TEXTURE0 + 192)  # llvmpipe: 192 combined image units
ATTRIB_MASKS = _e("GL_CURRENT_BIT", "GL_ENABLE_BIT", "GL_LIGHTING_BIT", "GL_TRANSFORM_BIT", "GL_VIEWPORT_BIT",
                  "GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT", "GL_POLYGON_BIT", "GL_FOG_BIT",
                  "GL_ALL_ATTRIB_BITS")
CLEAR_MASKS = (E.GL_COLOR_BUFFER_BIT, E.GL_DEPTH_BUFFER_BIT, E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT,
               E.GL_STENCIL_BUFFER_BIT, 0, 0x1, E.GL_COLOR_BUFFER_BIT | 0x8, 0xFFFFFFFF)
JUNK = (0, 1, 0x1234, 0x0BFF, 0xFFFF, 0x7FFFFFFF)

# Every real enum the generator knows, plus some unrelated real ones, plus junk: any enum slot
# draws from here a third of the time, so wrong-but-real enums are tried everywhere.
POOL = tuple(sorted(set(CAPS + CLIENT_CAPS + MATRIX_MODES + PRIMITIVES + COMPARE + BLEND + FACES + POLYGON_MODES
                        + SHADE + WINDING + HINT_TARGETS + HINT_MODES + FOG_PARAMS + FOG_MODES + LIGHTS
                        + LIGHT_SCALARS + LIGHT_VECTORS + MATERIAL_PARAMS + LIGHT_MODEL + STENCIL_OPS
                        + LIST_MODES + UNITS[:3] + JUNK
                        + _e("GL_RGBA", "GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_TEXTURE_ENV", "GL_SPHERE_MAP",
                             "GL_REPEAT", "GL_NEAREST", "GL_MODELVIEW_MATRIX", "GL_COLOR_INDEXES",
                             "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_3D"))))
NAMES = {}
for _name in sorted(dir(E)):
    if _name.startswith("GL_") and isinstance(getattr(E, _name), int):
        NAMES.setdefault(getattr(E, _name), _name)
NAMES[0] = "GL_NO_ERROR"


def enum(*choices):
    return st.one_of(st.sampled_from(choices), st.sampled_from(choices), st.sampled_from(POOL))


# -- values ------------------------------------------------------------------------------
# Scalars that entry points validate (sizes, exponents, cut-offs, densities): extremes welcome.
SCALAR = st.one_of(st.sampled_from((0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 90.0, 90.5, 128.0, 128.5, 180.0, 179.0,
                                    -1e-30, 1e-30, 1e30, -1e30, 3.0e38, -3.0e38)),
                   st.floats(-200.0, 200.0, allow_nan=False, width=32))
# Values that go into matrices: bounded, so float32 (Mesa) and float64 (glenv) arithmetic
# cannot overflow differently; zero and negative still included.
TRANSFORM = st.one_of(st.sampled_from((0.0, -0.0, 1.0, -1.0, 0.5, 2.0)),
                      st.floats(-8.0, 8.0, allow_nan=False, width=32))
FRUSTUM = st.sampled_from((0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 10.0, 1e-3, -10.0))
UNIT_FLOAT = st.one_of(st.sampled_from((0.0, 1.0, -1.0, 2.0, 0.5)), st.floats(-0.5, 1.5, allow_nan=False, width=32))
COLOR4 = st.tuples(UNIT_FLOAT, UNIT_FLOAT, UNIT_FLOAT, UNIT_FLOAT)
VECTOR4 = st.tuples(SCALAR, SCALAR, SCALAR, SCALAR)
SIZE_INT = st.one_of(st.sampled_from((-1, 0, 1, 8, 16, 24, 100000, -100000)), st.integers(-30, 40))
BOOL = st.sampled_from((0, 1, 2))
LIST_NAME = st.sampled_from((0, 1, 2, 3, 7))
VERTEX = st.tuples(st.floats(-1.5, 1.5, width=32), st.floats(-1.5, 1.5, width=32), st.floats(-1.0, 1.0, width=32))

# name -> argument strategies. Argument shapes are always right (Python-level TypeErrors are
# not GL errors); only the values and enums are random.
CALLS = {
    "glEnable": (enum(*CAPS),),
    "glDisable": (enum(*CAPS),),
    "glIsEnabled": (enum(*CAPS),),
    "glEnableClientState": (enum(*CLIENT_CAPS),),
    "glDisableClientState": (enum(*CLIENT_CAPS),),
    # Mesa also takes GL_TEXTURE0..7 as a matrix mode (EXT_direct_state_access leaking into
    # glMatrixMode); the spec and glenv say INVALID_ENUM (docs/reliability.md): not drawn.
    "glMatrixMode": (enum(*MATRIX_MODES).filter(lambda mode: mode not in range(E.GL_TEXTURE0, E.GL_TEXTURE0 + 8)),),
    "glLoadIdentity": (),
    "glPushMatrix": (),
    "glPopMatrix": (),
    "glTranslatef": (TRANSFORM, TRANSFORM, TRANSFORM),
    "glScalef": (TRANSFORM, TRANSFORM, TRANSFORM),
    "glRotatef": (st.floats(-720, 720, width=32), TRANSFORM, TRANSFORM, TRANSFORM),
    "glFrustum": (FRUSTUM,) * 6,
    "glOrtho": (FRUSTUM,) * 6,
    "glViewport": (SIZE_INT,) * 4,
    "glScissor": (SIZE_INT,) * 4,
    "glDepthRange": (UNIT_FLOAT, UNIT_FLOAT),
    "glClearColor": (UNIT_FLOAT,) * 4,
    "glClearDepth": (UNIT_FLOAT,),
    "glClear": (st.sampled_from(CLEAR_MASKS),),
    "glDepthFunc": (enum(*COMPARE),),
    "glDepthMask": (BOOL,),
    "glColorMask": (BOOL,) * 4,
    "glBlendFunc": (enum(*BLEND), enum(*BLEND)),
    "glAlphaFunc": (enum(*COMPARE), UNIT_FLOAT),
    "glCullFace": (enum(*FACES),),
    "glFrontFace": (enum(*WINDING),),
    "glShadeModel": (enum(*SHADE),),
    "glPolygonMode": (enum(*FACES), enum(*POLYGON_MODES)),
    "glPolygonOffset": (TRANSFORM, TRANSFORM),
    "glLineWidth": (SCALAR,),
    "glPointSize": (SCALAR,),
    "glHint": (enum(*HINT_TARGETS), enum(*HINT_MODES)),
    "glFogf": (enum(*FOG_PARAMS), st.one_of(SCALAR, st.sampled_from(FOG_MODES))),
    "glFogi": (enum(*FOG_PARAMS), st.one_of(st.sampled_from(FOG_MODES), st.integers(-3, 3))),
    "glFogfv": (enum(E.GL_FOG_COLOR, *FOG_PARAMS), COLOR4),
    "glLightf": (enum(*LIGHTS), enum(*LIGHT_SCALARS), SCALAR),
    "glLightfv": (enum(*LIGHTS), enum(*LIGHT_VECTORS, *LIGHT_SCALARS), VECTOR4),
    # glMaterialf with a colour pname reads past its one value on Mesa (garbage): not compared
    "glMaterialf": (enum(*FACES), enum(E.GL_SHININESS).filter(lambda p: p not in MATERIAL_PARAMS[:4] + (
        E.GL_AMBIENT_AND_DIFFUSE,)), SCALAR),
    "glMaterialfv": (enum(*FACES), enum(*MATERIAL_PARAMS), COLOR4),
    "glLightModeli": (enum(*LIGHT_MODEL[:2], LIGHT_MODEL[3]),
                      st.one_of(BOOL, st.sampled_from(_e("GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR")))),
    "glLightModelfv": (enum(E.GL_LIGHT_MODEL_AMBIENT), COLOR4),
    "glColorMaterial": (enum(*FACES), enum(*MATERIAL_PARAMS)),
    "glStencilFunc": (enum(*COMPARE), st.integers(-2, 300), st.sampled_from((0, 0xFF, 0xFFFFFFFF))),
    "glStencilOp": (enum(*STENCIL_OPS), enum(*STENCIL_OPS), enum(*STENCIL_OPS)),
    "glStencilMask": (st.sampled_from((0, 0xFF, 0xFFFFFFFF)),),
    "glPushAttrib": (st.sampled_from(ATTRIB_MASKS),),
    "glPopAttrib": (),
    "glActiveTexture": (enum(*UNITS).filter(lambda unit: unit not in MESA_ONLY_UNITS),),
    "glClientActiveTexture": (enum(*UNITS),),
    "glColor3f": (UNIT_FLOAT,) * 3,
    "glColor4f": (UNIT_FLOAT,) * 4,
    "glNormal3f": (TRANSFORM,) * 3,
    "glTexCoord2f": (TRANSFORM,) * 2,
    "glMultiTexCoord2f": (enum(*UNITS), TRANSFORM, TRANSFORM),
    "glVertex3f": VERTEX,
    "glBegin": (enum(*PRIMITIVES),),
    "glEnd": (),
    "glGenLists": (st.sampled_from((-1, 0, 1, 2)),),
    "glNewList": (LIST_NAME, enum(*LIST_MODES)),
    "glEndList": (),
    "glCallList": (LIST_NAME,),
    "glDeleteLists": (LIST_NAME, st.sampled_from((-1, 0, 1, 3))),
    "glIsList": (LIST_NAME,),
    "glListBase": (st.sampled_from((0, 1, -1)),),
    "glFinish": (),
    "glFlush": (),
}
# Texture entry points (glenv.gl.texture), when this glenv has them.
TEX_TARGETS = _e("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP")
TEX_PARAMS = _e("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T",
                "GL_TEXTURE_WRAP_R", "GL_GENERATE_MIPMAP", "GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL")
TEX_VALUES = _e("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_LINEAR", "GL_REPEAT",
                "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT") + (0, 1, -1, 1000)
TEX_ENV_PARAMS = _e("GL_TEXTURE_ENV_MODE", "GL_COMBINE_RGB", "GL_COMBINE_ALPHA", "GL_RGB_SCALE", "GL_ALPHA_SCALE")
TEX_ENV_VALUES = _e("GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_REPLACE", "GL_ADD", "GL_COMBINE", "GL_INTERPOLATE",
                    "GL_ADD_SIGNED", "GL_DOT3_RGB") + (1, 2, 4, 3)
TEX_COORDS = _e("GL_S", "GL_T", "GL_R", "GL_Q")
TEXGEN_MODES = _e("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP", "GL_REFLECTION_MAP", "GL_NORMAL_MAP")
IMAGE_FORMATS = _e("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA", "GL_BGRA")
INTERNAL_FORMATS = IMAGE_FORMATS[:5] + _e("GL_INTENSITY", "GL_RGBA8", "GL_RGB8") + (1, 3, 4, 5)
# PyOpenGL itself raises KeyError for a pixel type it does not know: types come from its table only
PIXEL_TYPES = _e("GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_UNSIGNED_SHORT", "GL_BYTE")
TEXTURE_NAME = st.sampled_from((0, 1, 2, 5))
TEX_SIZE = st.sampled_from((0, 1, 2, 3, 4, -1, 16384, 16385))
HAVE_TEXTURES = O.glenv_available()[0] and hasattr(__import__("glenv.gl").gl, "glTexImage2D")
if HAVE_TEXTURES:
    CALLS.update({
        "glBindTexture": (enum(*TEX_TARGETS), TEXTURE_NAME),
        "glDeleteTextures": (st.lists(TEXTURE_NAME, min_size=1, max_size=2).map(tuple),),
        "glIsTexture": (TEXTURE_NAME,),
        "glTexParameteri": (enum(*TEX_TARGETS), enum(*TEX_PARAMS), st.sampled_from(TEX_VALUES)),
        "glTexEnvi": (enum(E.GL_TEXTURE_ENV), enum(*TEX_ENV_PARAMS), st.sampled_from(TEX_ENV_VALUES)),
        "glTexGeni": (enum(*TEX_COORDS), enum(E.GL_TEXTURE_GEN_MODE), enum(*TEXGEN_MODES)),
        "glTexGenfv": (enum(*TEX_COORDS), enum(E.GL_OBJECT_PLANE, E.GL_EYE_PLANE), VECTOR4),
        "glTexImage2D": (enum(E.GL_TEXTURE_2D, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, E.GL_TEXTURE_1D),
                         st.sampled_from((0, 1, -1, 15)), enum(*INTERNAL_FORMATS), TEX_SIZE, TEX_SIZE,
                         st.sampled_from((0, 1, 2)), enum(*IMAGE_FORMATS), st.sampled_from(PIXEL_TYPES),
                         st.just(None)),
    })

# Client arrays. The data are module-level bytes in the program (DATA[type], INDICES[type]),
# large enough that no size/stride/first/count drawn here reads past them (Mesa would read
# memory that is not there); only types PyOpenGL knows are drawn (it raises KeyError otherwise).


class Raw(str):
    """An argument written into the program as is (a name defined there)."""


ARRAY_TYPES = _e("GL_FLOAT", "GL_SHORT", "GL_INT", "GL_DOUBLE", "GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_INT",
                 "GL_UNSIGNED_SHORT")
INDEX_TYPES = _e("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT", "GL_FLOAT", "GL_INT")
INTERLEAVED = _e("GL_V2F", "GL_V3F", "GL_C4UB_V2F", "GL_C3F_V3F", "GL_N3F_V3F", "GL_T2F_V3F", "GL_T2F_C4F_N3F_V3F")
STRIDE = st.sampled_from((0, 0, 4, 12, 32, -1))


def _array_data(kind):
    return st.sampled_from(ARRAY_TYPES).map(lambda t: (t, Raw(f"{kind}[{t}]")))


def _pointer(name, sizes):
    def make(args):
        size, (type_, data), stride = args
        return (name, (size, type_, stride, data) if sizes else (type_, stride, data))
    return st.tuples(st.sampled_from(sizes or (0,)), _array_data("DATA"), STRIDE).map(make)


ARRAY_CALLS = {
    "glVertexPointer": _pointer("glVertexPointer", (2, 3, 4, 1, 5)),
    "glColorPointer": _pointer("glColorPointer", (3, 4, 2)),
    "glNormalPointer": _pointer("glNormalPointer", None),
    "glTexCoordPointer": _pointer("glTexCoordPointer", (1, 2, 4, 5)),
    "glDrawArrays": st.tuples(st.just("glDrawArrays"), st.tuples(enum(*PRIMITIVES), st.sampled_from((0, 1, 3, -1)),
                                                                st.sampled_from((0, 1, 3, 4, 6, 16, -1)))),
    "glDrawElements": st.tuples(st.sampled_from(INDEX_TYPES), st.sampled_from((0, 3, 4, 6, 16, -1)),
                                enum(*PRIMITIVES)).map(
        lambda a: ("glDrawElements", (a[2], a[1], a[0], Raw(f"INDICES[{a[0]}]")))),
    "glArrayElement": st.tuples(st.just("glArrayElement"), st.tuples(st.integers(0, 10))),
    "glInterleavedArrays": st.tuples(st.just("glInterleavedArrays"),
                                     st.tuples(enum(*INTERLEAVED), st.sampled_from((0, 0, 64, -1)),
                                               st.just(Raw("DATA[GL_FLOAT]")))),
}
CALLS.update(ARRAY_CALLS)

PROGRAM_HEAD = """import numpy as np
from OpenGL.GL import *

_VALUES = np.sin(np.arange(2048) * 0.7) * 0.9  # 2048 values in [-0.9, 0.9]
DATA = {t: (_VALUES if t in (GL_FLOAT, GL_DOUBLE) else np.round(_VALUES * 2)).astype(d).tobytes() for t, d in (
    (GL_FLOAT, np.float32), (GL_DOUBLE, np.float64), (GL_SHORT, np.int16), (GL_INT, np.int32),
    (GL_UNSIGNED_BYTE, np.uint8), (GL_BYTE, np.int8), (GL_UNSIGNED_INT, np.uint32), (GL_UNSIGNED_SHORT, np.uint16))}
INDICES = {t: (np.arange(32) % 12).astype(d).tobytes() for t, d in (
    (GL_UNSIGNED_BYTE, np.uint8), (GL_UNSIGNED_SHORT, np.uint16), (GL_UNSIGNED_INT, np.uint32), (GL_FLOAT, np.float32),
    (GL_INT, np.int32))}
"""

# Every client array starts pointing at real data: an enabled array without a pointer makes
# Mesa read address 0 (glEnableClientState(GL_VERTEX_ARRAY); glArrayElement(0) segfaults it).
PROGRAM_PROLOGUE = """\
    for unit in range(4):
        glClientActiveTexture(GL_TEXTURE0 + unit)
        glTexCoordPointer(4, GL_FLOAT, 0, DATA[GL_FLOAT])
    glClientActiveTexture(GL_TEXTURE0)
    glVertexPointer(4, GL_FLOAT, 0, DATA[GL_FLOAT])
    glColorPointer(4, GL_FLOAT, 0, DATA[GL_FLOAT])
    glNormalPointer(GL_FLOAT, 0, DATA[GL_FLOAT])
"""

# A few calls return a value worth comparing too.
RETURNS = {"glIsEnabled", "glIsList", "glGenLists", "glIsTexture"}


def _call(name):
    if name in ARRAY_CALLS:
        return ARRAY_CALLS[name]  # a strategy for the whole (name, args) call
    args = CALLS[name]
    if isinstance(args, tuple):
        return st.tuples(st.just(name), st.tuples(*args))
    return st.tuples(st.just(name), args)


ANY_CALL = st.one_of([_call(name) for name in sorted(CALLS)])
VERTEX_CALL = st.one_of(_call("glVertex3f"), _call("glColor3f"), _call("glNormal3f"), _call("glTexCoord2f"))


@st.composite
def primitive_block(draw):
    """glBegin(mode), vertices and attributes (now and then a stray call), glEnd()."""
    calls = [("glBegin", (draw(st.sampled_from(PRIMITIVES)),))]
    for _ in range(draw(st.integers(0, 8))):
        calls.append(draw(st.one_of(VERTEX_CALL, VERTEX_CALL, VERTEX_CALL, ANY_CALL)))
    calls.append(("glEnd", ()))
    return calls


@st.composite
def stack_abuse(draw):
    """Push or pop one stack past its limit (matrix stacks: 32/32/10 deep in Mesa; attrib: 16)."""
    kind = draw(st.sampled_from(("glPushMatrix", "glPopMatrix", "glPushAttrib", "glPopAttrib")))
    count = draw(st.sampled_from((2, 11, 17, 33)))
    calls = []
    if kind.endswith("Matrix"):
        calls.append(("glMatrixMode", (draw(st.sampled_from(MATRIX_MODES)),)))
    args = (draw(st.sampled_from(ATTRIB_MASKS)),) if kind == "glPushAttrib" else ()
    calls.extend([(kind, args)] * count)
    return calls


@st.composite
def call_sequences(draw):
    pieces = draw(st.lists(st.one_of(ANY_CALL.map(lambda c: [c]), ANY_CALL.map(lambda c: [c]),
                                     primitive_block(), stack_abuse()), min_size=2, max_size=24))
    calls = [call for piece in pieces for call in piece]
    # glCallList between glBegin and glEnd is left out: GL allows it (the list's vertices join the
    # primitive), glenv does not (GL_INVALID_OPERATION, docs/reliability.md), and while a list is
    # being compiled Mesa (llvmpipe here) crashes on it (SIGSEGV in the oracle worker).
    inside = _inside_begin(calls)
    return [call for index, call in enumerate(calls) if not (call[0] == "glCallList" and inside[index])]


# -- the program -------------------------------------------------------------------------
def _literal(value):
    if isinstance(value, Raw):
        return str(value)
    if value is None:
        return "None"
    if isinstance(value, float):
        return repr(float(value))
    if isinstance(value, tuple):
        return "[" + ", ".join(_literal(v) for v in value) + "]"
    return hex(value) if value >= 16 else repr(value)


def render_call(name, args):
    return f"{name}({', '.join(_literal(a) for a in args)})"


# glGet* queried at the end: the values PyOpenGL knows the size of, and every enable.
STATE_QUERIES = _e(
    "GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX", "GL_MODELVIEW_STACK_DEPTH",
    "GL_PROJECTION_STACK_DEPTH", "GL_TEXTURE_STACK_DEPTH", "GL_ATTRIB_STACK_DEPTH", "GL_MATRIX_MODE", "GL_VIEWPORT",
    "GL_DEPTH_RANGE", "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS", "GL_COLOR_CLEAR_VALUE",
    "GL_DEPTH_CLEAR_VALUE", "GL_DEPTH_FUNC", "GL_DEPTH_WRITEMASK", "GL_COLOR_WRITEMASK", "GL_BLEND_SRC",
    "GL_BLEND_DST", "GL_ALPHA_TEST_FUNC", "GL_ALPHA_TEST_REF", "GL_CULL_FACE_MODE", "GL_FRONT_FACE",
    "GL_SCISSOR_BOX", "GL_SHADE_MODEL", "GL_POLYGON_MODE", "GL_LINE_WIDTH", "GL_POINT_SIZE", "GL_FOG_MODE",
    "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_COLOR", "GL_LIGHT_MODEL_AMBIENT",
    "GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE", "GL_COLOR_MATERIAL_FACE",
    "GL_COLOR_MATERIAL_PARAMETER", "GL_ACTIVE_TEXTURE", "GL_CLIENT_ACTIVE_TEXTURE", "GL_LIST_BASE",
    "GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_FAIL", "GL_STENCIL_WRITEMASK",
    "GL_PERSPECTIVE_CORRECTION_HINT", "GL_FOG_HINT", "GL_POLYGON_OFFSET_FACTOR", "GL_POLYGON_OFFSET_UNITS",
    "GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_TYPE", "GL_VERTEX_ARRAY_STRIDE", "GL_COLOR_ARRAY_SIZE",
    "GL_COLOR_ARRAY_TYPE", "GL_COLOR_ARRAY_STRIDE", "GL_NORMAL_ARRAY_TYPE", "GL_NORMAL_ARRAY_STRIDE",
    "GL_TEXTURE_COORD_ARRAY_SIZE", "GL_TEXTURE_COORD_ARRAY_TYPE", "GL_TEXTURE_COORD_ARRAY_STRIDE")
LIGHT_QUERIES = LIGHT_VECTORS + LIGHT_SCALARS
MATERIAL_QUERIES = MATERIAL_PARAMS[:5]

PROGRAM_TAIL = f"""
    # close what the sequence left open, then read the state back
    glEnd(); record("close_begin", glGetError())
    glEndList(); record("close_list", glGetError())
    for unit in (0, 1):
        glActiveTexture(GL_TEXTURE0 + unit)
        for cap in {CAPS + CLIENT_CAPS!r}:
            record(f"enabled:{{unit}}:{{cap}}", bool(glIsEnabled(cap)))
        record(f"texture_matrix:{{unit}}", glGetFloatv(GL_TEXTURE_MATRIX))
    record("active_texture_error", glGetError())
    for pname in {STATE_QUERIES!r}:
        record(f"get:{{pname}}", glGetFloatv(pname))
        record(f"get_error:{{pname}}", glGetError())
    for light in (GL_LIGHT0, GL_LIGHT1, GL_LIGHT7):
        for pname in {LIGHT_QUERIES!r}:
            record(f"light:{{int(light)}}:{{pname}}", glGetLightfv(light, pname))
    for face in (GL_FRONT, GL_BACK):
        for pname in {MATERIAL_QUERIES!r}:
            record(f"material:{{int(face)}}:{{pname}}", glGetMaterialfv(face, pname))
    record("lists", [bool(glIsList(n)) for n in range(1, 9)])
    if {HAVE_TEXTURES!r}:
        glActiveTexture(GL_TEXTURE0)
        record("texture_binding_2d", glGetIntegerv(GL_TEXTURE_BINDING_2D))
        record("texture_names", [bool(glIsTexture(n)) for n in range(1, 6)])
        record("texenv_mode", glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE))
        for coord in (GL_S, GL_T, GL_R, GL_Q):
            record(f"texgen_mode:{{int(coord)}}", glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE))
        for pname in (GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T):
            record(f"texparam:{{int(pname)}}", glGetTexParameteriv(GL_TEXTURE_2D, pname))
        record("texture_error", glGetError())
    record("final_error", glGetError())
    # a fixed draw at the end shows the raster state in the frame
    glMatrixMode(GL_MODELVIEW)
    glBegin(GL_TRIANGLES)
    glVertex3f(-0.9, -0.9, 0.0); glVertex3f(0.9, -0.9, 0.0); glVertex3f(0.0, 0.9, 0.0)
    glEnd()
    record("draw_error", glGetError())
"""


def _begin_states(calls):
    """For each call, (executing_begin, compiled_begin) in force after it, by a static model of
    glBegin/glEnd and glNewList/glEndList (a compiled glBegin under GL_COMPILE does not execute)."""
    executing_begin = compiled_begin = False
    list_mode = None
    states = []
    for name, args in calls:
        if name == "glNewList":
            if list_mode is None and not executing_begin and args[0] != 0 and args[1] in LIST_MODES:
                list_mode = args[1]
        elif name == "glEndList":
            if list_mode is not None and not executing_begin:
                list_mode, compiled_begin = None, False
        elif name == "glBegin" and args[0] in PRIMITIVES:
            if list_mode is not None:
                compiled_begin = True
            if list_mode != E.GL_COMPILE:
                executing_begin = True
        elif name == "glEnd":
            compiled_begin = False
            if list_mode != E.GL_COMPILE:
                executing_begin = False
        states.append((executing_begin, compiled_begin))
    return states


def _inside_begin(calls):
    """For each call: was a glBegin (executing or being compiled) open when it was made?"""
    before = [(False, False)] + _begin_states(calls)[:-1]
    return [executing or compiled for executing, compiled in before]


def _recorded_calls(calls):
    """The indices after which the program reads glGetError.

    Not between an executing glBegin and glEnd: there glGetError is itself an error (Mesa flags
    GL_INVALID_OPERATION and returns 0), which would mask what the calls inside do; their
    first error shows at the next read after glEnd instead. A static model of begin/list
    state decides (_begin_states); where it is wrong both sides still run the same program.
    """
    return {index for index, (executing, _) in enumerate(_begin_states(calls)) if not executing}


def program(calls):
    lines = [PROGRAM_HEAD, "", "def draw():", PROGRAM_PROLOGUE]
    recorded = _recorded_calls(calls)
    for index, (name, args) in enumerate(calls):
        text = render_call(name, args)
        if name in RETURNS and index in recorded:
            lines.append(f"    record('ret:{index}', {text})")
        else:
            lines.append(f"    {text}")
        if index in recorded:
            lines.append(f"    record('err:{index}', glGetError())")
    return "\n".join(lines) + "\n" + PROGRAM_TAIL


def _describe(code):
    return NAMES.get(code, hex(code)) if isinstance(code, int) else repr(code)


def _same(a, b):
    if a is None or b is None:
        return a is b
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        return a.size == b.size == 1 and np.allclose(a.ravel(), b.ravel())
    finite = np.isfinite(a) & np.isfinite(b)
    if not (np.isfinite(a) == np.isfinite(b)).all() or not (a[~finite] == b[~finite]).all():
        return False
    return np.allclose(a[finite], b[finite], rtol=1e-4, atol=1e-5)


_ARRAY_PNAMES = {
    "glVertexPointer": _e("GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_TYPE", "GL_VERTEX_ARRAY_STRIDE"),
    "glColorPointer": _e("GL_COLOR_ARRAY_SIZE", "GL_COLOR_ARRAY_TYPE", "GL_COLOR_ARRAY_STRIDE"),
    "glNormalPointer": _e("GL_NORMAL_ARRAY_TYPE", "GL_NORMAL_ARRAY_STRIDE"),
    "glTexCoordPointer": _e("GL_TEXTURE_COORD_ARRAY_SIZE", "GL_TEXTURE_COORD_ARRAY_TYPE",
                            "GL_TEXTURE_COORD_ARRAY_STRIDE"),
}


def _mesa_bug_keys(calls):
    """State Mesa gets wrong: a gl*Pointer with a negative stride raises GL_INVALID_VALUE on Mesa
    and still stores its type and stride (the erroring call has a side effect; glenv's has none,
    as GL says). That array's size/type/stride read-back is not compared after such a call."""
    keys = set()
    pushed_current = False
    for name, args in calls:
        if name in _ARRAY_PNAMES and args[-2] < 0:
            keys.update(f"get:{pname}" for pname in _ARRAY_PNAMES[name])
        if name == "glPushAttrib" and args[0] & E.GL_CURRENT_BIT:
            pushed_current = True
        if name == "glPopAttrib" and pushed_current:
            # Mesa bug: glPopAttrib(GL_CURRENT_BIT) restores ctx->Current but not vbo's copy, so
            # the next glFlush or glBegin/glEnd brings the popped colour back
            # (glPushAttrib(GL_CURRENT_BIT); glColor3f(0, .5, .4); glPopAttrib(); glFlush()
            # leaves the colour (0, .5, .4)). The current attributes and the frame (drawn in the
            # current colour) are not compared after it.
            keys.update(f"get:{int(pname)}" for pname in _e("GL_CURRENT_COLOR", "GL_CURRENT_NORMAL",
                                                              "GL_CURRENT_TEXTURE_COORDS"))
            keys.add("frame")
    return keys


def disagreements(calls, comparison):
    """The differences between Mesa's records and glenv's, one line each (empty when they agree)."""
    mesa, ours = comparison.oracle, comparison.glenv
    problems = []
    skipped = _mesa_bug_keys(calls)
    for side, result in (("Mesa", mesa), ("glenv", ours)):
        if result.error:
            problems.append(f"{side} raised: {result.error.strip().splitlines()[-1]}")
    if problems:
        return problems
    for index, (name, args) in enumerate(calls):
        theirs, mine = mesa.records.get(f"err:{index}"), ours.records.get(f"err:{index}")
        if theirs != mine or (f"err:{index}" in mesa.records) != (f"err:{index}" in ours.records):
            problems.append(f"call {index} {render_call(name, args)}: Mesa {_describe(theirs)}, glenv {_describe(mine)}")
        if f"ret:{index}" in mesa.records:
            theirs, mine = mesa.records[f"ret:{index}"], ours.records.get(f"ret:{index}")
            if not _same(theirs, mine):
                problems.append(f"call {index} {render_call(name, args)} returned {theirs!r} on Mesa, {mine!r} on glenv")
    for key in mesa.records:
        if key.startswith(("err:", "ret:")) or key in skipped:
            continue
        if not _same(mesa.records[key], ours.records.get(key)):
            label = ":".join(_describe(int(part)) if part.isdigit() and int(part) > 8 else part
                             for part in key.split(":"))
            problems.append(f"state {label}: Mesa {mesa.records[key]!r}, glenv {ours.records.get(key)!r}")
    if tuple(mesa.pending_errors) != tuple(ours.pending_errors):
        problems.append(f"pending errors: Mesa {mesa.pending_errors}, glenv {ours.pending_errors}")
    if not problems and comparison.stats is not None and not comparison.ok and "frame" not in skipped:
        problems.append(f"frames differ: {comparison.stats}")
    return problems


def run_sequence(calls):
    source = program(calls)
    # Frames: up to 2 of the 576 pixels may differ. Mesa draws GL_POINT/GL_LINE polygon modes
    # after clipping, so it shows points/edges at the vertices clipping creates on the frame
    # border; glenv draws the original vertices (a known difference, docs/reliability.md).
    comparison = O.compare_programs(source, WIDTH, HEIGHT, error_checking=False, rms=16.0,
                                    max_bad_fraction=2.5 / (WIDTH * HEIGHT))
    return source, comparison


# -- the tests ---------------------------------------------------------------------------
@pytest.mark.usefixtures("need_oracle")
@FUZZ_SETTINGS
@given(call_sequences())
def test_random_call_sequences_agree_with_mesa(calls):
    source, comparison = run_sequence(calls)
    problems = disagreements(calls, comparison)
    assert not problems, "glenv and Mesa disagree:\n  " + "\n  ".join(problems[:12]) + "\n\nprogram:\n" + source


KNOWN_ERRORS = [
    # (calls, index of the call that errs, its code): each pinned on both sides
    ([("glEnable", (0x1234,))], 0, E.GL_INVALID_ENUM),
    ([("glMatrixMode", (E.GL_LIGHTING,))], 0, E.GL_INVALID_ENUM),
    ([("glPopMatrix", ())], 0, E.GL_STACK_UNDERFLOW),
    ([("glMatrixMode", (E.GL_TEXTURE,))] + [("glPushMatrix", ())] * 10, 10, E.GL_STACK_OVERFLOW),
    ([("glPushAttrib", (E.GL_ENABLE_BIT,))] * 17, 16, E.GL_STACK_OVERFLOW),
    ([("glPopAttrib", ())], 0, E.GL_STACK_UNDERFLOW),
    ([("glViewport", (0, 0, -1, 4))], 0, E.GL_INVALID_VALUE),
    ([("glLineWidth", (0.0,))], 0, E.GL_INVALID_VALUE),
    ([("glLightf", (E.GL_LIGHT0, E.GL_SPOT_CUTOFF, 91.0))], 0, E.GL_INVALID_VALUE),
    ([("glMaterialf", (E.GL_FRONT, E.GL_SHININESS, 129.0))], 0, E.GL_INVALID_VALUE),
    ([("glFrustum", (0.0, 0.0, -1.0, 1.0, 1.0, 2.0))], 0, E.GL_INVALID_VALUE),
    ([("glBegin", (E.GL_TRIANGLES,)), ("glEnable", (E.GL_LIGHTING,)), ("glEnd", ())], 2, E.GL_INVALID_OPERATION),
    ([("glEnd", ())], 0, E.GL_INVALID_OPERATION),
    ([("glBegin", (0x1234,))], 0, E.GL_INVALID_ENUM),
    ([("glNewList", (0, E.GL_COMPILE))], 0, E.GL_INVALID_VALUE),
    ([("glEndList", ())], 0, E.GL_INVALID_OPERATION),
    ([("glActiveTexture", (E.GL_TEXTURE0 + 192,))], 0, E.GL_INVALID_ENUM),
    ([("glClear", (0x1,))], 0, E.GL_INVALID_VALUE),
    # regressions: disagreements the fuzzer found, fixed in glenv.gl
    ([("glNewList", (1, E.GL_COMPILE)), ("glFrustum", (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)), ("glEndList", ()),
      ("glCallList", (1,))], 3, E.GL_INVALID_VALUE),  # validated when the list runs, not when compiled
    ([("glCallList", (0,))], 0, E.GL_INVALID_VALUE),
    ([("glNewList", (1, E.GL_COMPILE)), ("glNewList", (2, 0x1E02))], 1, E.GL_INVALID_OPERATION),
    ([("glNewList", (1, E.GL_COMPILE)), ("glEnd", ()), ("glEndList", ()), ("glCallList", (1,))], 3,
     E.GL_INVALID_OPERATION),  # a compiled stray glEnd fails where the list runs
    ([("glNewList", (1, E.GL_COMPILE)), ("glBegin", (E.GL_POINTS,)), ("glFinish", ()), ("glEnd", ()),
      ("glEndList", ())], 2, E.GL_NO_ERROR),  # a compiled glBegin is not an executing one
    ([("glBegin", (E.GL_TRIANGLES,)), ("glClientActiveTexture", (E.GL_TEXTURE0,)), ("glEnd", ())], 2,
     E.GL_INVALID_OPERATION),
    ([("glBegin", (E.GL_TRIANGLES,)), ("glMaterialfv", (E.GL_FRONT, E.GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))),
      ("glEnd", ())], 2, E.GL_NO_ERROR),
    ([("glEnable", (E.GL_VERTEX_ARRAY,)), ("glIsEnabled", (E.GL_VERTEX_ARRAY,))], 1, E.GL_NO_ERROR),
    ([("glIsEnabled", (0x1234,))], 0, E.GL_INVALID_ENUM),
    ([("glLightModeli", (E.GL_LIGHT_MODEL_AMBIENT, 33273))], 0, E.GL_NO_ERROR),  # an integer colour
    ([("glVertexPointer", (1, E.GL_BYTE, 0, Raw("DATA[GL_BYTE]")))], 0, E.GL_INVALID_ENUM),  # type before size
    ([("glEnableClientState", (E.GL_VERTEX_ARRAY,)), ("glDrawArrays", (E.GL_TRIANGLES, -1, 3))], 1, E.GL_NO_ERROR),
    ([("glMultiTexCoord2f", (E.GL_TEXTURE_2D, 0.5, 0.25))], 0, E.GL_NO_ERROR),  # Mesa: unit = target & 7
    ([("glViewport", (100000, -100000, 8, 8)), ("glStencilFunc", (E.GL_LESS, 300, 0xFFFFFFFF)),
      ("glStencilMask", (0xFFFFFFFF,))], 2, E.GL_NO_ERROR),
    ([("glEnable", (E.GL_COLOR_MATERIAL,)), ("glColor4f", (0.1, 0.2, 0.3, 0.4)),
      ("glDisable", (E.GL_COLOR_MATERIAL,))], 2, E.GL_NO_ERROR),  # the material keeps the tracked colour
    ([("glTexImage2D", (E.GL_TEXTURE_2D, 0, E.GL_RGBA, 2, 0, 1, 3, E.GL_FLOAT, None))], 0,
     E.GL_INVALID_ENUM),  # the client format is checked before the dimensions' legality
    ([("glNewList", (1, E.GL_COMPILE)), ("glTexImage2D", (E.GL_TEXTURE_2D, 0, E.GL_RGBA, 0, 0, 0, 0,
                                                           E.GL_UNSIGNED_BYTE, None)),
      ("glEndList", ()), ("glCallList", (1,))], 3, E.GL_INVALID_ENUM),  # compiled as is, fails when run
]


@pytest.mark.usefixtures("need_oracle")
@pytest.mark.parametrize("calls, index, code", KNOWN_ERRORS, ids=lambda v: render_call(*v[-1]) if isinstance(v, list) else None)
def test_known_error_cases_agree_with_mesa(calls, index, code):
    source, comparison = run_sequence(calls)
    assert comparison.oracle.records[f"err:{index}"] == code, "the oracle's own expectation is wrong"
    problems = disagreements(calls, comparison)
    assert not problems, "\n".join(problems)


# -- error_checking=True: the erroring call raises and changes nothing --------------------
RAISING_CASES = [
    ("glEnable", (0x1234,), E.GL_INVALID_ENUM),
    ("glMatrixMode", (E.GL_LIGHTING,), E.GL_INVALID_ENUM),
    ("glPopMatrix", (), E.GL_STACK_UNDERFLOW),
    ("glPopAttrib", (), E.GL_STACK_UNDERFLOW),
    ("glViewport", (0, 0, -5, 3), E.GL_INVALID_VALUE),
    ("glScissor", (1, 1, 3, -3), E.GL_INVALID_VALUE),
    ("glLineWidth", (-1.0,), E.GL_INVALID_VALUE),
    ("glPointSize", (0.0,), E.GL_INVALID_VALUE),
    ("glBlendFunc", (E.GL_ONE, 0x1234), E.GL_INVALID_ENUM),
    ("glDepthFunc", (E.GL_RGBA,), E.GL_INVALID_ENUM),
    ("glPolygonMode", (E.GL_FRONT, E.GL_FRONT), E.GL_INVALID_ENUM),
    ("glLightf", (E.GL_LIGHT0, E.GL_SPOT_EXPONENT, 129.0), E.GL_INVALID_VALUE),
    ("glLightfv", (E.GL_LIGHT0 + 8, E.GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0)), E.GL_INVALID_ENUM),
    ("glMaterialf", (E.GL_FRONT, E.GL_SHININESS, -1.0), E.GL_INVALID_VALUE),
    ("glMaterialfv", (E.GL_FRONT, E.GL_POSITION, (1.0, 0.0, 0.0, 1.0)), E.GL_INVALID_ENUM),
    ("glFogf", (E.GL_FOG_DENSITY, -1.0), E.GL_INVALID_VALUE),
    ("glFogi", (E.GL_FOG_MODE, E.GL_LINEAR + 1), E.GL_INVALID_ENUM),
    ("glFrustum", (-1.0, 1.0, -1.0, 1.0, -1.0, 10.0), E.GL_INVALID_VALUE),
    ("glOrtho", (-1.0, 1.0, 2.0, 2.0, -1.0, 1.0), E.GL_INVALID_VALUE),
    ("glHint", (E.GL_FOG_HINT, E.GL_RGBA), E.GL_INVALID_ENUM),
    ("glActiveTexture", (E.GL_TEXTURE0 + 192,), E.GL_INVALID_ENUM),
    ("glClear", (0x1,), E.GL_INVALID_VALUE),
    ("glNewList", (0, E.GL_COMPILE), E.GL_INVALID_VALUE),
    ("glEndList", (), E.GL_INVALID_OPERATION),
    ("glEnd", (), E.GL_INVALID_OPERATION),
    ("glBegin", (0x1234,), E.GL_INVALID_ENUM),
    ("glColorMaterial", (E.GL_FRONT, E.GL_SHININESS), E.GL_INVALID_ENUM),
]


def _plain(value, depth=0):
    """A comparable copy of a state object graph: numbers, strings, lists and dicts only."""
    assert depth < 12, "state graph too deep to snapshot"
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {repr(k): _plain(v, depth + 1) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset)):
        items = sorted(value, key=repr) if isinstance(value, (set, frozenset)) else value
        return [_plain(v, depth + 1) for v in items]
    if value is None or isinstance(value, (bool, int, float, str, bytes, np.number)):
        return value
    fields = getattr(value, "__dict__", None)
    if fields is None and hasattr(value, "__slots__"):
        fields = {name: getattr(value, name) for name in value.__slots__ if hasattr(value, name)}
    if fields is None:
        return f"<{type(value).__name__}>"
    return {"type": type(value).__name__, **{k: _plain(v, depth + 1) for k, v in fields.items()}}


def _snapshot_state(ctx, gl):
    """Everything an erroring call could have touched, as comparable plain data."""
    return _plain(dict(state=ctx.state.__dict__, gl_error=ctx.gl_error, immediate=ctx.immediate is not None,
                       compiling=ctx.compiler is not None, lists=sorted(ctx.lists), next_list=ctx.next_list,
                       list_base=ctx.list_base, client_enables=ctx.client_enables))


@pytest.fixture
def glenv_ctx_for_errors():
    import glenv
    import glenv.gl as gl

    try:
        ctx = glenv.Context(8, 8)
    except glenv.ContextError as error:
        pytest.skip(f"no headless GL context here: {error}")
    saved = gl.error_checking
    gl.error_checking = True
    try:
        yield ctx, gl
    finally:
        gl.error_checking = saved
        ctx.close()


@pytest.mark.parametrize("name, args, code", RAISING_CASES, ids=[render_call(n, a) for n, a, _ in RAISING_CASES])
def test_error_checking_raises_with_the_mesa_code_and_changes_nothing(glenv_ctx_for_errors, name, args, code):
    import glenv

    ctx, gl = glenv_ctx_for_errors
    # a state that is not the default, so "unchanged" means something
    gl.glMatrixMode(E.GL_MODELVIEW)
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glEnable(E.GL_LIGHTING)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glLineWidth(2.0)
    before = _snapshot_state(ctx, gl)
    with pytest.raises(glenv.GLError) as raised:
        getattr(gl, name)(*args)
    assert raised.value.err == code, f"{name}: raised {_describe(raised.value.err)}, Mesa gives {_describe(code)}"
    # the message names the entry point (or its family: glLight for glLightf) and says what is wrong
    assert raised.value.function and name.startswith(raised.value.function) and raised.value.message
    assert _snapshot_state(ctx, gl) == before, f"{render_call(name, args)} changed the state although it raised"
    assert gl.glGetError() == E.GL_NO_ERROR  # raising mode leaves nothing pending


@pytest.mark.usefixtures("need_oracle")
def test_raising_codes_are_mesas():
    """The codes RAISING_CASES expects are what Mesa's glGetError gives for the same call."""
    calls = [(name, args) for name, args, _ in RAISING_CASES]
    source, comparison = run_sequence(calls)
    for index, (name, args, code) in enumerate(RAISING_CASES):
        assert comparison.oracle.records[f"err:{index}"] == code, f"Mesa: {render_call(name, args)}"
