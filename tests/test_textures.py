"""Textures against Mesa's fixed-function pipeline: texenv × base format, filters, wraps,
mipmaps, pixel store, copies, queries and errors (issue 3).

Every scene is one PyOpenGL program (SCENE below, specialised by a parameter dict) run on
the oracle and on glenv; frames must agree within 0.5% of pixels off by > 8 levels and RMS ≤ 2.
"""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O

W, H = 192, 160


pytestmark = pytest.mark.usefixtures("needs_oracle")


# One template: a textured quad, tilted in perspective when TILT, with per-vertex colours.
SCENE = '''
from OpenGL.GL import *
import numpy as np

def pattern(w, h, n, seed=0):
    y, x = np.mgrid[0:h, 0:w]
    channels = [(x * 255 // max(w - 1, 1)), (y * 255 // max(h - 1, 1)), ((x + y + seed) % 2) * 200 + 30,
                ((x * 3 + y * 5 + seed) % 7) * 36 + 20]
    return np.stack(channels[:n] if n > 1 else [channels[3]], axis=-1).astype(np.uint8)

def quad(s0=0.0, s1=1.0, t0=0.0, t1=1.0, q=1.0):
    colors = ((1, 0.8, 0.6, 0.9), (0.5, 1, 0.7, 0.6), (0.9, 0.6, 1, 0.3), (1, 1, 1, 1))
    corners = ((s0, t0, -1, -1), (s1, t0, 1, -1), (s1, t1, 1, 1), (s0, t1, -1, 1))
    glBegin(GL_QUADS)
    for (s, t, x, y), c in zip(corners, colors):
        glColor4f(*c)
        glTexCoord4f(s * q, t * q, 0.0, q)
        glVertex3f(x, y, 0.0)
    glEnd()

def draw():
    P = PARAMS
    glClearColor(0.1, 0.2, 0.3, 0.5)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.1, 0.1, -0.08, 0.08, 0.1, 50.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -2.6)
    if P.get("tilt"):
        glTranslatef(0, 0.2, -P["tilt"] * 0.8)
        glRotatef(-P["tilt"] * 25.0, 1, 0, 0)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    n = {"GL_LUMINANCE": 1, "GL_ALPHA": 1, "GL_LUMINANCE_ALPHA": 2, "GL_RGB": 3, "GL_RGBA": 4}[P.get("format", "GL_RGBA")]
    size = P.get("size", (8, 8))
    if P.get("align"):
        glPixelStorei(GL_UNPACK_ALIGNMENT, P["align"])
    data = pattern(size[0], size[1], n)
    if P.get("float"):
        data = data.astype(np.float32) / 255.0
    if P.get("row_length"):
        glPixelStorei(GL_UNPACK_ROW_LENGTH, size[0] + 3)
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 2)
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1)
        big = pattern(size[0] + 3, size[1] + 2, n, seed=1)
        data = big
    elif P.get("align", 4) != 1 and (size[0] * n) % 4:
        pad = (-(size[0] * n)) % 4
        data = np.concatenate([data.reshape(size[1], -1), np.zeros((size[1], pad), np.uint8)], axis=1)
    gltype = GL_FLOAT if P.get("float") else GL_UNSIGNED_BYTE
    glTexImage2D(GL_TEXTURE_2D, 0, eval(P.get("internal", "GL_RGBA")), size[0], size[1], 0,
                 eval(P.get("format", "GL_RGBA")), gltype, data)
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0); glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
    if P.get("levels"):  # explicit mipmap levels, each a flat colour so the chosen level shows
        w, h, level = size[0], size[1], 0
        colours = ((255, 0, 0, 255), (0, 255, 0, 200), (0, 0, 255, 150), (255, 255, 0, 100), (0, 255, 255, 255),
                   (255, 0, 255, 255), (128, 128, 128, 255), (255, 255, 255, 255), (0, 0, 0, 255))
        while w > 1 or h > 1:
            w, h, level = max(1, w // 2), max(1, h // 2), level + 1
            img = np.empty((h, w, 4), np.uint8); img[...] = colours[level]
            img[::2, ::2] //= 2
            glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    for pname, value in P.get("params", ()):
        if isinstance(value, tuple):
            glTexParameterfv(GL_TEXTURE_2D, eval(pname), value)
        elif isinstance(value, float):
            glTexParameterf(GL_TEXTURE_2D, eval(pname), value)
        else:
            glTexParameteri(GL_TEXTURE_2D, eval(pname), eval(value))
    if P.get("generate"):
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size[0], size[1], 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     pattern(size[0], size[1], 4, seed=3))
    if P.get("sub"):
        glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE,
                        np.full((2, 3, 4), (255, 255, 255, 255), np.uint8))
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, eval(P.get("env", "GL_MODULATE")))
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.9, 0.3, 0.1, 0.6))
    for pname, value in P.get("combine", ()):
        if isinstance(value, float):
            glTexEnvf(GL_TEXTURE_ENV, eval(pname), value)
        else:
            glTexEnvi(GL_TEXTURE_ENV, eval(pname), eval(value))
    glEnable(GL_TEXTURE_2D)
    quad(*P.get("range", (0.0, 1.0, 0.0, 1.0)), q=P.get("q", 1.0))
'''

NEAREST = (("GL_TEXTURE_MIN_FILTER", "GL_NEAREST"), ("GL_TEXTURE_MAG_FILTER", "GL_NEAREST"))
LINEAR = (("GL_TEXTURE_MIN_FILTER", "GL_LINEAR"), ("GL_TEXTURE_MAG_FILTER", "GL_LINEAR"))
BASE_FORMATS = {  # internal format, source format
    "alpha": ("GL_ALPHA", "GL_ALPHA"), "luminance": ("GL_LUMINANCE", "GL_LUMINANCE"),
    "luminance_alpha": ("GL_LUMINANCE_ALPHA", "GL_LUMINANCE_ALPHA"), "intensity": ("GL_INTENSITY", "GL_RGBA"),
    "rgb": ("GL_RGB", "GL_RGB"), "rgba": ("GL_RGBA", "GL_RGBA"),
}
ENV_MODES = ("GL_MODULATE", "GL_REPLACE", "GL_DECAL", "GL_BLEND", "GL_ADD")

SCENES = {}
for _env in ENV_MODES:
    for _name, (_internal, _format) in BASE_FORMATS.items():
        SCENES[f"env-{_env[3:].lower()}-{_name}"] = dict(env=_env, internal=_internal, format=_format,
                                                        params=LINEAR, size=(8, 6))
for _min in ("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
             "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"):
    SCENES[f"min-{_min[3:].lower()}"] = dict(size=(64, 64), levels=True, tilt=2.0, range=(0, 6, 0, 6),
                                             params=(("GL_TEXTURE_MIN_FILTER", _min),))
for _mag in ("GL_NEAREST", "GL_LINEAR"):
    SCENES[f"mag-{_mag[3:].lower()}"] = dict(size=(5, 4), params=(("GL_TEXTURE_MIN_FILTER", _mag),
                                                                   ("GL_TEXTURE_MAG_FILTER", _mag)))
for _wrap in ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT"):
    for _filter in ("GL_NEAREST", "GL_LINEAR"):
        SCENES[f"wrap-{_wrap[3:].lower()}-{_filter[3:].lower()}"] = dict(
            size=(4, 4), range=(-0.6, 1.7, -0.4, 1.3),
            params=(("GL_TEXTURE_MIN_FILTER", _filter), ("GL_TEXTURE_MAG_FILTER", _filter),
                    ("GL_TEXTURE_WRAP_S", _wrap), ("GL_TEXTURE_WRAP_T", _wrap),
                    ("GL_TEXTURE_BORDER_COLOR", (0.2, 0.9, 0.4, 0.7))))
SCENES.update({
    "wrap-clamp-mixed": dict(size=(4, 4), range=(-0.6, 1.7, -0.4, 1.3),
                             params=(("GL_TEXTURE_MIN_FILTER", "GL_LINEAR"), ("GL_TEXTURE_WRAP_S", "GL_CLAMP"),
                                     ("GL_TEXTURE_WRAP_T", "GL_MIRRORED_REPEAT"))),
    "border-luminance-clamp": dict(size=(4, 4), internal="GL_LUMINANCE", format="GL_LUMINANCE",
                                   range=(-0.6, 1.7, -0.4, 1.3),
                                   params=LINEAR + (("GL_TEXTURE_WRAP_S", "GL_CLAMP_TO_BORDER"),
                                                    ("GL_TEXTURE_WRAP_T", "GL_CLAMP"),
                                                    ("GL_TEXTURE_BORDER_COLOR", (0.8, 0.1, 0.1, 0.3)))),
    "mipmap-generate": dict(size=(32, 32), generate=True, tilt=2.0, range=(0, 5, 0, 5),
                            params=(("GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_LINEAR"),)),
    "mipmap-base-max-level": dict(size=(64, 64), levels=True, tilt=2.0, range=(0, 6, 0, 6),
                                  params=(("GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_NEAREST"),
                                          ("GL_TEXTURE_BASE_LEVEL", "1"), ("GL_TEXTURE_MAX_LEVEL", "3"))),
    "mipmap-lod-clamp": dict(size=(64, 64), levels=True, tilt=2.0, range=(0, 6, 0, 6),
                             params=(("GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_LINEAR"),
                                     ("GL_TEXTURE_MIN_LOD", 1.5), ("GL_TEXTURE_MAX_LOD", 2.5))),
    "mipmap-lod-bias": dict(size=(64, 64), levels=True, tilt=2.0, range=(0, 6, 0, 6),
                            params=(("GL_TEXTURE_MIN_FILTER", "GL_NEAREST_MIPMAP_LINEAR"),
                                    ("GL_TEXTURE_LOD_BIAS", 1.0))),
    "incomplete-default-min-filter": dict(size=(8, 8)),  # no mipmaps: the unit is disabled
    "incomplete-missing-level": dict(size=(64, 64), levels=True, params=(
        ("GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_LINEAR"), ("GL_TEXTURE_BASE_LEVEL", "0"),
        ("GL_TEXTURE_MAX_LEVEL", "12"))),
    "npot-rgb-align1": dict(size=(7, 5), internal="GL_RGB", format="GL_RGB", align=1, params=NEAREST),
    "npot-rgb-align4-padded": dict(size=(7, 5), internal="3", format="GL_RGB", params=NEAREST),
    "unpack-row-length-skip": dict(size=(6, 5), align=1, row_length=True, params=NEAREST),
    "float-source": dict(size=(6, 6), float=True, params=LINEAR),
    "internal-1": dict(size=(8, 8), internal="1", params=LINEAR),
    "internal-2": dict(size=(8, 8), internal="2", params=LINEAR, env="GL_REPLACE"),
    "internal-4-sized-rgba8": dict(size=(8, 8), internal="GL_RGBA8", params=LINEAR, env="GL_DECAL"),
    "luminance8-from-rgba": dict(size=(8, 8), internal="GL_LUMINANCE8", format="GL_RGBA", params=LINEAR,
                                 env="GL_REPLACE"),
    "rgb-from-luminance": dict(size=(8, 8), internal="GL_RGB", format="GL_LUMINANCE", params=LINEAR,
                               env="GL_REPLACE"),
    "sub-image": dict(size=(8, 8), sub=True, params=NEAREST),
    "projective-q": dict(size=(8, 8), q=2.5, params=LINEAR, tilt=1.0),
})


# GL_COMBINE (ARB_texture_env_combine): each combiner, operand and scale
_COMBINES = {
    "defaults": (),
    "replace-texture-alpha-primary": (("GL_COMBINE_RGB", "GL_REPLACE"), ("GL_COMBINE_ALPHA", "GL_REPLACE"),
                                      ("GL_SOURCE0_ALPHA", "GL_PRIMARY_COLOR")),
    "add-signed-scale2": (("GL_COMBINE_RGB", "GL_ADD_SIGNED"), ("GL_RGB_SCALE", 2.0),
                          ("GL_COMBINE_ALPHA", "GL_ADD"), ("GL_ALPHA_SCALE", 1.0)),
    "interpolate-by-primary-alpha": (("GL_COMBINE_RGB", "GL_INTERPOLATE"), ("GL_SOURCE1_RGB", "GL_CONSTANT"),
                                     ("GL_SOURCE2_RGB", "GL_PRIMARY_COLOR"), ("GL_OPERAND2_RGB", "GL_SRC_ALPHA"),
                                     ("GL_COMBINE_ALPHA", "GL_INTERPOLATE"), ("GL_SOURCE2_ALPHA", "GL_TEXTURE")),
    "subtract-one-minus": (("GL_COMBINE_RGB", "GL_SUBTRACT"), ("GL_OPERAND1_RGB", "GL_ONE_MINUS_SRC_COLOR"),
                           ("GL_COMBINE_ALPHA", "GL_SUBTRACT"), ("GL_OPERAND0_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")),
    "dot3-rgb": (("GL_COMBINE_RGB", "GL_DOT3_RGB"), ("GL_SOURCE1_RGB", "GL_PRIMARY_COLOR")),
    "dot3-rgba-scale4": (("GL_COMBINE_RGB", "GL_DOT3_RGBA"), ("GL_SOURCE1_RGB", "GL_CONSTANT"), ("GL_RGB_SCALE", 4.0)),
    "modulate-alpha-operands": (("GL_OPERAND0_RGB", "GL_SRC_ALPHA"), ("GL_OPERAND1_RGB", "GL_ONE_MINUS_SRC_ALPHA"),
                                ("GL_COMBINE_ALPHA", "GL_MODULATE"), ("GL_ALPHA_SCALE", 4.0)),
}
for _name, _settings in _COMBINES.items():
    SCENES[f"combine-{_name}"] = dict(env="GL_COMBINE", combine=_settings, params=LINEAR, size=(8, 6))
SCENES["combine-luminance-alpha-texture"] = dict(env="GL_COMBINE", internal="GL_LUMINANCE_ALPHA",
                                                 format="GL_LUMINANCE_ALPHA", params=LINEAR, size=(8, 6),
                                                 combine=_COMBINES["interpolate-by-primary-alpha"])


@pytest.mark.parametrize("name", sorted(SCENES))
def test_scene_matches_mesa(name):
    source = SCENE.replace("PARAMS", repr(SCENES[name]))
    comparison = O.compare_programs(source, W, H)
    comparison.assert_close(name=f"textures-{name}")
    assert comparison.stats.rms <= 2.0 and comparison.stats.bad_fraction <= 0.005


def test_scenes_are_not_trivial():
    """The textured scenes differ from the untextured one: the tests above see the texture."""
    plain = O.run_glenv(SCENE.replace("PARAMS", repr(dict(SCENES["incomplete-default-min-filter"]))), W, H)
    textured = O.run_glenv(SCENE.replace("PARAMS", repr(SCENES["env-modulate-rgba"])), W, H)
    assert np.abs(plain.frame.astype(int) - textured.frame.astype(int)).max() > 50


def program(body):
    return "from OpenGL.GL import *\nimport numpy as np\n\ndef draw():\n" + textwrap.indent(
        textwrap.dedent(body), "    ")


def _records_equal(comparison, tolerant=()):
    """Records equal on both sides; `tolerant` keys (pixels read from rendered frames) within 2 levels."""
    for side in (comparison.oracle, comparison.glenv):
        assert side.error is None, side.error
    oracle, ours = comparison.oracle.records, comparison.glenv.records
    assert sorted(oracle) == sorted(ours)
    for key in oracle:
        a, b = oracle[key], ours[key]
        if key in tolerant:
            a, b = (np.frombuffer(v, np.uint8) if isinstance(v, bytes) else np.asarray(v) for v in (a, b))
            assert a.shape == b.shape and np.abs(a.astype(int) - b.astype(int)).max() <= 2, key
        elif isinstance(a, bytes) or isinstance(b, bytes):
            assert bytes(a) == bytes(b), key
        else:
            np.testing.assert_allclose(np.asarray(a, np.float64).ravel(), np.asarray(b, np.float64).ravel(),
                                       atol=1e-6, err_msg=key)
    return oracle


COPY = program("""
    glClearColor(0.0, 0.0, 0.4, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(-1, -1); glColor3f(0, 1, 0); glVertex2f(1, -1)
    glColor3f(1, 1, 1); glVertex2f(0, 1)
    glEnd()
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glCopyTexImage2D(GL_TEXTURE_2D, 0, INTERNAL, 40, 30, 64, 64, 0)
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 150, 120, 16, 16)  # partly outside? no: inside
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glClearColor(0.3, 0.3, 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glColor3f(1, 1, 1)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-0.9, -0.7); glTexCoord2f(1, 0); glVertex2f(0.5, -0.9)
    glTexCoord2f(1, 1); glVertex2f(0.9, 0.9); glTexCoord2f(0, 1); glVertex2f(-0.7, 0.6)
    glEnd()
    record("width", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH))
""")


@pytest.mark.parametrize("internal", ["GL_RGB", "GL_RGBA", "GL_LUMINANCE"])
def test_copy_tex_image(internal):
    comparison = O.compare_programs(COPY.replace("INTERNAL", internal), W, H)
    comparison.assert_close(name=f"textures-copy-{internal}")
    assert _records_equal(comparison)["width"] == 64


QUERIES = program("""
    a = glGenTextures(1)
    names = glGenTextures(3)
    record("n", len(names))
    record("is_before_bind", glIsTexture(a))
    glBindTexture(GL_TEXTURE_2D, a)
    record("is_after_bind", glIsTexture(a))
    img = (np.arange(5 * 3 * 4) * 13 % 256).astype(np.uint8).reshape(3, 5, 4)
    for fmt, internal in (("rgba", GL_RGBA), ("lum", GL_LUMINANCE), ("alpha", GL_ALPHA),
                          ("la", GL_LUMINANCE_ALPHA), ("int", GL_INTENSITY), ("rgb", 3)):
        glTexImage2D(GL_TEXTURE_2D, 0, internal, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
        record(fmt + "_rgba", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE))
        record(fmt + "_lum", glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE))
        record(fmt + "_internal", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT))
        for size in ("RED", "ALPHA", "LUMINANCE", "INTENSITY"):
            record(fmt + "_" + size, glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, eval("GL_TEXTURE_%s_SIZE" % size)))
    glPixelStorei(GL_PACK_ALIGNMENT, 8)
    record("packed8", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE))
    glPixelStorei(GL_PACK_ALIGNMENT, 4)
    record("float", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT))
    record("w", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH))
    record("h", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT))
    record("missing_w", glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH))
    record("missing_internal", glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_INTERNAL_FORMAT))
    record("min_default", glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER))
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (0.25, 0.5, 2.0, -1.0))
    record("border", glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR))
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    record("env", glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE))
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.5, 2.0, -1.0, 0.25))
    record("env_color", glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR))
    glDeleteTextures([a])
    record("is_after_delete", glIsTexture(a))
    record("binding_after_delete", glGetIntegerv(GL_TEXTURE_BINDING_2D))
""")


def test_queries_match_mesa():
    records = _records_equal(O.compare_programs(QUERIES, 16, 16))
    assert records["is_after_bind"] and not records["is_before_bind"] and not records["is_after_delete"]
    assert records["w"] == 5 and records["missing_w"] == 0


ERRORS = program("""
    def check(name, fn, *args):
        try:
            fn(*args)
        except Exception:
            pass
        record(name, glGetError())
    check("ok", glGetError)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    img = np.zeros((4, 4, 4), np.uint8)
    check("bad_target", glTexImage2D, GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    check("neg_level", glTexImage2D, GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    check("bad_internal", glTexImage2D, GL_TEXTURE_2D, 0, 7, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    check("bad_format", glTexImage2D, GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_VERTEX_ARRAY, GL_UNSIGNED_BYTE, img)
    check("bad_border", glTexImage2D, GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, img)
    check("neg_size", glTexImage2D, GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    cube = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube)
    check("cube_not_square", glTexImage2D, GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 2, 0, GL_RGBA,
          GL_UNSIGNED_BYTE, img)
    check("wrong_target_bind", glBindTexture, GL_TEXTURE_2D, cube)
    check("bind_bad_target", glBindTexture, GL_VERTEX_ARRAY, 0)
    check("sub_no_image", glTexSubImage2D, GL_TEXTURE_2D, 2, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    check("sub_outside", glTexSubImage2D, GL_TEXTURE_2D, 0, 2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img)
    check("param_bad_pname", glTexParameteri, GL_TEXTURE_2D, GL_VERTEX_ARRAY, 0)
    check("param_bad_filter", glTexParameteri, GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    check("param_bad_wrap", glTexParameteri, GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR)
    check("param_neg_base", glTexParameteri, GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1)
    check("param_bad_target", glTexParameteri, GL_VERTEX_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    record("mag_after_errors", glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER))
    record("wrap_after_errors", glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S))
    check("env_bad_mode", glTexEnvi, GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR)
    check("env_bad_target", glTexEnvi, GL_VERTEX_ARRAY, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    check("env_bad_pname", glTexEnvi, GL_TEXTURE_ENV, GL_VERTEX_ARRAY, GL_MODULATE)
    record("env_after_errors", glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE))
    check("combine_ok", glTexEnvi, GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB)
    check("combine_alpha_dot3", glTexEnvi, GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB)
    check("combine_bad_operand", glTexEnvi, GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR)
    check("combine_bad_scale", glTexEnvf, GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0)
    record("combine_rgb", glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB))
    record("operand2_default", glGetTexEnviv(GL_TEXTURE_ENV, GL_OPERAND2_RGB))
    record("scale_default", glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE))
    check("gen_sphere_r", glTexGeni, GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    check("gen_sphere_q", glTexGeni, GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    check("gen_reflection_q", glTexGeni, GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
    check("gen_normal_r_ok", glTexGeni, GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)
    check("gen_bad_coord", glTexGeni, GL_VERTEX_ARRAY, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    check("gen_bad_mode", glTexGeni, GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR)
    check("gen_bad_pname", glTexGeni, GL_S, GL_VERTEX_ARRAY, GL_SPHERE_MAP)
    record("gen_r_mode", glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE))
    record("gen_q_mode", glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE))
    check("store_bad_alignment", glPixelStorei, GL_UNPACK_ALIGNMENT, 3)
    check("store_bad_pname", glPixelStorei, GL_VERTEX_ARRAY, 1)
    check("store_negative", glPixelStorei, GL_UNPACK_ROW_LENGTH, -1)
    check("copy_bad_level", glCopyTexImage2D, GL_TEXTURE_2D, -1, GL_RGBA, 0, 0, 4, 4, 0)
    check("copysub_outside", glCopyTexSubImage2D, GL_TEXTURE_2D, 0, 3, 3, 0, 0, 4, 4)
    glBegin(GL_TRIANGLES)
    try:
        glBindTexture(GL_TEXTURE_2D, tex)
    except Exception:
        pass
    glEnd()
    record("bind_inside_begin", glGetError())
""")


def test_errors_match_mesa():
    comparison = O.compare_programs(ERRORS, 16, 16, error_checking=False)
    records = _records_equal(comparison)
    assert records["bad_target"] == 0x0500 and records["neg_level"] == 0x0501  # INVALID_ENUM, _VALUE
    assert records["wrong_target_bind"] == 0x0502 and records["gen_sphere_r"] == 0x0500
    assert records["gen_normal_r_ok"] == 0 and records["gen_r_mode"] == 0x8511  # GL_NORMAL_MAP was set


DISPLAY_LIST = program("""
    img = np.zeros((2, 2, 4), np.uint8); img[0, 0] = img[1, 1] = (255, 200, 0, 255); img[0, 1] = (0, 80, 255, 255)
    tex = glGenTextures(1)
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEndList()
    img[...] = 0  # compiled lists hold the image as it was
    glCallList(lst)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-1, -1); glTexCoord2f(3, 0); glVertex2f(1, -1)
    glTexCoord2f(3, 3); glVertex2f(1, 1); glTexCoord2f(0, 3); glVertex2f(-1, 1)
    glEnd()
""")


def test_texture_commands_in_display_lists():
    comparison = O.compare_programs(DISPLAY_LIST, W, H)
    comparison.assert_close(name="textures-display-list")
    assert comparison.glenv.frame[..., 2].max() == 255  # the blue texel shows


MULTITEXTURE = program("""
    def make(unit, data, fmt, env):
        glActiveTexture(GL_TEXTURE0 + unit)
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexImage2D(GL_TEXTURE_2D, 0, fmt, data.shape[1], data.shape[0], 0,
                     GL_RGBA if data.shape[2] == 4 else GL_LUMINANCE, GL_UNSIGNED_BYTE, data)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env)
        glEnable(GL_TEXTURE_2D)
    y, x = np.mgrid[0:8, 0:8]
    base = np.stack([x * 32, y * 32, (x ^ y) * 32, np.full_like(x, 255)], -1).astype(np.uint8)
    light = ((x + y) % 3 * 100 + 50).astype(np.uint8)[..., None]
    make(0, base, GL_RGBA, GL_MODULATE)
    make(1, light, GL_LUMINANCE, GL_MODULATE)
    make(2, base[::-1], GL_RGB, GL_ADD)
    make(3, light, GL_INTENSITY, GL_BLEND)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.2, 0.4, 1.0, 1.0))
    glColor3f(0.6, 0.6, 0.6)
    glBegin(GL_TRIANGLE_STRIP)
    for s, t, vx, vy in ((0, 0, -0.9, -0.9), (1, 0, 0.9, -0.8), (0, 1, -0.8, 0.9), (1, 1, 0.9, 0.9)):
        glMultiTexCoord2f(GL_TEXTURE0, s, t)
        glMultiTexCoord2f(GL_TEXTURE1, 2 * s, t)
        glMultiTexCoord2f(GL_TEXTURE2, t, s)
        glMultiTexCoord2f(GL_TEXTURE3, s + 0.5, 3 * t)
        glVertex2f(vx, vy)
    glEnd()
""")


def test_four_units_multitexture():
    comparison = O.compare_programs(MULTITEXTURE, W, H)
    comparison.assert_close(name="textures-multitexture")
    assert comparison.stats.rms <= 2.0


ONE_D = program("""
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_1D, tex)
    ramp = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255]], np.uint8)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT)
    glEnable(GL_TEXTURE_1D)
    # a 2D texture on the same unit wins over 1D (target priority) once it is complete
    if TWO_D:
        t2 = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, t2)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                     np.array([[40, 220], [220, 40]], np.uint8))
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    glTexCoord2f(-1, 0); glVertex2f(-1, -1); glTexCoord2f(2, 0); glVertex2f(1, -1)
    glTexCoord2f(2, 1); glVertex2f(1, 1); glTexCoord2f(-1, 1); glVertex2f(-1, 1)
    glEnd()
""")


@pytest.mark.parametrize("two_d", [False, True])
def test_1d_texture_and_target_priority(two_d):
    comparison = O.compare_programs(ONE_D.replace("TWO_D", str(two_d)), W, H)
    comparison.assert_close(name=f"textures-1d-{two_d}")
    frame = comparison.glenv.frame
    grey = (frame[..., 0] == frame[..., 1]).all() and (frame[..., 1] == frame[..., 2]).all()
    assert grey == two_d  # the luminance 2D texture wins over the coloured 1D ramp


def test_shader_cache_counts_distinct_keys():
    """N frames of one scene compile one program per distinct ShaderKey, and no more."""
    import glenv
    import glenv.gl as gl

    ctx = glenv.Context(64, 48)
    try:
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(12))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        for frame in range(12):
            for textured in (False, True):
                (gl.glEnable if textured else gl.glDisable)(gl.GL_TEXTURE_2D)
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE,
                             gl.GL_MODULATE if frame % 2 else gl.GL_DECAL)
                gl.glBegin(gl.GL_TRIANGLES)
                gl.glVertex2f(-1, -1); gl.glVertex2f(1, -1); gl.glVertex2f(0, 1)
                gl.glEnd()
        stats = ctx.renderer.programs.stats
        keys = set(ctx.renderer.programs.programs)
        assert stats["compiled"] == len(keys) == 3  # untextured, DECAL, MODULATE
        assert stats["hits"] == 12 * 2 - 3
    finally:
        ctx.close()


GLU_MIPMAPS = program("""
    from OpenGL.GLU import gluBuild2DMipmaps, gluBuild1DMipmaps, gluScaleImage
    def image(w, h, n, seed):
        return ((np.arange(w * h * n).reshape(h, w, n) * (37 + seed) + seed * 11) % 251).astype(np.uint8)
    for name, (w, h, fmt, n, internal, align) in CASES.items():
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glPixelStorei(GL_UNPACK_ALIGNMENT, align)
        data = image(w, h, n, len(name))
        if align == 4 and (w * n) % 4:
            data = np.concatenate([data.reshape(h, w * n), np.zeros((h, (-(w * n)) % 4), np.uint8)], 1)
        record(name + "_rc", gluBuild2DMipmaps(GL_TEXTURE_2D, internal, w, h, fmt, GL_UNSIGNED_BYTE, data))
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
        level = 0
        while glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH) > 0 and level < 16:
            record("%s_%d_size" % (name, level), (glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH),
                                                 glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT)))
            record("%s_%d" % (name, level), glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE))
            level += 1
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_1D, tex)
    record("1d_rc", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 11, GL_RGB, GL_UNSIGNED_BYTE, image(11, 1, 3, 5)))
    for level in range(5):
        record("1d_%d" % level, glGetTexImage(GL_TEXTURE_1D, level, GL_RGB, GL_UNSIGNED_BYTE))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 1)
    out = np.zeros(12 * 3 * 3, np.uint8)
    record("scaled_rc", gluScaleImage(GL_RGB, 7, 5, GL_UNSIGNED_BYTE, image(7, 5, 3, 2), 12, 3, GL_UNSIGNED_BYTE, out))
    record("scaled", out)
    out = np.zeros(4 * 2, np.uint8)
    gluScaleImage(GL_LUMINANCE, 9, 9, GL_UNSIGNED_BYTE, image(9, 9, 1, 4), 4, 2, GL_UNSIGNED_BYTE, out)
    record("scaled_down", out)
""")
GLU_CASES = {
    "rgba16x8": (16, 8, "GL_RGBA", 4, "GL_RGBA", 4), "rgb13x7": (13, 7, "GL_RGB", 3, "GL_RGB", 1),
    "rgb6x6": (6, 6, "GL_RGB", 3, "3", 4), "lum5x3": (5, 3, "GL_LUMINANCE", 1, "GL_LUMINANCE", 1),
    "la3x12": (3, 12, "GL_LUMINANCE_ALPHA", 2, "GL_LUMINANCE_ALPHA", 2), "rgb2x8": (2, 8, "GL_RGB", 3, "GL_RGB", 4),
    "rgba1x1": (1, 1, "GL_RGBA", 4, "GL_RGBA", 4),
}


def test_glu_mipmaps_match_libglu_levels():
    cases = "{" + ", ".join(f"{k!r}: ({w}, {h}, {f}, {n}, {i}, {a})" for k, (w, h, f, n, i, a) in GLU_CASES.items()) + "}"
    source = GLU_MIPMAPS.replace("CASES", cases)
    comparison = O.compare_programs(source, 16, 16)
    records = _records_equal(comparison)
    assert records["rgb13x7_0_size"] == (16, 8) and records["rgb6x6_0_size"] == (8, 8)  # 3·2^k rounds up
    assert records["rgba16x8_4_size"] == (1, 1) and "rgba16x8_5_size" not in records


GLU_SCENE = program("""
    from OpenGL.GLU import gluBuild2DMipmaps
    y, x = np.mgrid[0:40, 0:50]
    img = np.stack([(x * 5) % 256, (y * 6) % 256, ((x // 5 + y // 5) % 2) * 255], -1).astype(np.uint8)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 50, 40, GL_RGB, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glEnable(GL_TEXTURE_2D)
    glMatrixMode(GL_PROJECTION); glFrustum(-0.1, 0.1, -0.08, 0.08, 0.1, 50.0); glMatrixMode(GL_MODELVIEW)
    glTranslatef(0, -0.3, -3); glRotatef(-70, 1, 0, 0)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-2, -4); glTexCoord2f(8, 0); glVertex2f(2, -4)
    glTexCoord2f(8, 16); glVertex2f(2, 12); glTexCoord2f(0, 16); glVertex2f(-2, 12)
    glEnd()
""")


def test_glu_mipmaps_in_perspective():
    comparison = O.compare_programs(GLU_SCENE, W, H)
    comparison.assert_close(name="textures-glu-mipmaps")


MORE_ENTRY_POINTS = program("""
    for name, args in (("fits", (GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32)), ("too_big", (GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 15, 4)),
                       ("level3", (GL_PROXY_TEXTURE_2D, 3, GL_LUMINANCE, 2048, 2048)),
                       ("level3_big", (GL_PROXY_TEXTURE_2D, 3, GL_RGB, 4096, 8)),
                       ("cube", (GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGB, 16, 16))):
        glTexImage2D(*args, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
        for pname in ("WIDTH", "HEIGHT", "INTERNAL_FORMAT", "RED_SIZE"):
            record(name + pname, glGetTexLevelParameteriv(args[0], args[1], eval("GL_TEXTURE_" + pname)))
    glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 100, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
    record("proxy1d", glGetTexLevelParameteriv(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH))
    tex = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, tex[0]); glBindTexture(GL_TEXTURE_1D, tex[1])
    glPrioritizeTextures(2, tex, (0.25, 2.0))
    glBindTexture(GL_TEXTURE_2D, tex[0])
    record("priority0", glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY))
    record("priority1", glGetTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_PRIORITY))
    record("resident", bool(np.all(glAreTexturesResident(tex))))
    # glCopyTexImage1D / glCopyTexSubImage1D from a drawn row, then drawn as a 1D texture
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(-1, -1); glColor3f(0, 0, 1); glVertex2f(1, -1); glColor3f(0, 1, 0); glVertex2f(0, 1)
    glEnd()
    glBindTexture(GL_TEXTURE_1D, tex[1])
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 20, 5, 128, 0)
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 100, 60, 70, 28)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    record("copied", glGetTexImage(GL_TEXTURE_1D, 0, GL_RGB, GL_UNSIGNED_BYTE))
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_1D)
    glColor3f(1, 1, 1)
    glBegin(GL_QUADS)
    glTexCoord1f(0); glVertex2f(-1, -1); glTexCoord1f(1); glVertex2f(1, -1); glTexCoord1f(1); glVertex2f(1, 1)
    glTexCoord1f(0); glVertex2f(-1, 1)
    glEnd()
""")


def test_proxies_priorities_and_1d_copies():
    comparison = O.compare_programs(MORE_ENTRY_POINTS, W, H)
    records = _records_equal(comparison, tolerant=("copied",))
    comparison.assert_close(name="textures-1d-copy")
    assert records["fitsWIDTH"] == 64 and records["too_bigWIDTH"] == 0 and records["level3WIDTH"] == 2048
    assert records["level3_bigWIDTH"] == 0 and records["resident"]


UNIT_LOD_BIAS = SCENE.replace("    quad(", "    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.5)\n"
                              "    record('bias', glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS))\n"
                              "    quad(")


def test_unit_lod_bias_adds_to_the_texture_bias():
    params = dict(SCENES["mipmap-lod-bias"])
    comparison = O.compare_programs(UNIT_LOD_BIAS.replace("PARAMS", repr(params)), W, H)
    comparison.assert_close(name="textures-unit-lod-bias")
    assert _records_equal(comparison)["bias"] == 1.5
    plain = O.run_glenv(SCENE.replace("PARAMS", repr(params)), W, H).frame
    assert np.abs(plain.astype(int) - comparison.glenv.frame.astype(int)).max() > 30  # the bias shows


SOURCE_TYPES = program("""
    base = (np.arange(4 * 3 * 4).reshape(3, 4, 4) * 21 % 256).astype(np.float64) / 255.0
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for name, gltype, dtype, scale in (("ubyte", GL_UNSIGNED_BYTE, np.uint8, 255), ("ushort", GL_UNSIGNED_SHORT, np.uint16, 65535),
                                       ("short", GL_SHORT, np.int16, 32767), ("byte", GL_BYTE, np.int8, 127),
                                       ("uint", GL_UNSIGNED_INT, np.uint32, 4294967295), ("float", GL_FLOAT, np.float32, 1.0)):
        data = np.round(base * scale).astype(dtype)
        for fmt, n, sub in (("rgba", GL_RGBA, slice(0, 4)), ("bgr", GL_BGR, slice(0, 3)), ("la", GL_LUMINANCE_ALPHA, slice(0, 2)),
                            ("green", GL_GREEN, slice(1, 2))):
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 3, 0, n, gltype, np.ascontiguousarray(data[..., sub]))
            record(name + "_" + fmt, glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE))
    swapped = np.round(base * 65535).astype(np.uint16).byteswap()
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 3, 0, GL_RGBA, GL_UNSIGNED_SHORT, swapped)
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0)
    record("swapped", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE))
    # a bordered image: Mesa keeps the inner 4x2 texels
    bordered = (np.arange(6 * 4 * 4).reshape(4, 6, 4) * 9 % 256).astype(np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, bordered)
    record("border_w", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH))
    record("border_h", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT))
    record("border_b", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER))
    record("border", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE))
""")


def test_source_types_formats_swap_bytes_and_borders():
    """Every client type and a few formats convert as Mesa's pixel transfer does (±1 level:
    Mesa rounds 16/32-bit and signed sources through its own fixed-point paths)."""
    comparison = O.compare_programs(SOURCE_TYPES, 16, 16)
    keys = [k for k in comparison.oracle.records if not k.startswith("border_")]
    records = _records_equal(comparison, tolerant=keys)
    assert records["border_w"] == 4 and records["border_h"] == 2


PUSH_POP = program("""
    y, x = np.mgrid[0:8, 0:8]
    tex = glGenTextures(2)
    for name, seed in zip(tex, (0, 3)):
        glBindTexture(GL_TEXTURE_2D, name)
        img = np.stack([x * 32 + seed * 20, y * 32, (x ^ y) * 30 + seed * 40, np.full_like(x, 255)], -1).astype(np.uint8)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glBindTexture(GL_TEXTURE_2D, tex[0])
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (0.5, 0.0, 0.0, 0.5))
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_2D)
    glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT)
    glBindTexture(GL_TEXTURE_2D, tex[1])
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (2.0, 0.0, 0.0, 0.0))
    glDisable(GL_TEXTURE_GEN_S)
    glActiveTexture(GL_TEXTURE1)
    glEnable(GL_TEXTURE_2D)
    glPopAttrib()
    record("active", glGetIntegerv(GL_ACTIVE_TEXTURE))
    record("binding", glGetIntegerv(GL_TEXTURE_BINDING_2D))
    record("plane", glGetTexGenfv(GL_S, GL_OBJECT_PLANE))
    glColor3f(1, 0.8, 0.6)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-1, -1); glTexCoord2f(1, 0); glVertex2f(1, -1)
    glTexCoord2f(1, 1); glVertex2f(1, 1); glTexCoord2f(0, 1); glVertex2f(-1, 1)
    glEnd()
""")


def test_push_pop_texture_bit():
    comparison = O.compare_programs(PUSH_POP, W, H)
    comparison.assert_close(name="textures-push-pop")
    records = _records_equal(comparison)
    assert records["active"] == 0x84C0 and records["binding"] == 1


THREE_D = program("""
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_3D, tex)
    z, y, x = np.mgrid[0:4, 0:4, 0:4]
    vol = np.stack([x * 80, y * 80, z * 80, np.full_like(x, 255)], -1).astype(np.uint8)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameteri(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, GL_TRUE)
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol)
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 2, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                    np.full((1, 2, 2, 4), 255, np.uint8))
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, MINF)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, WRAPR)
    glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, (1.0, 0.0, 0.5, 1.0))
    record("depth", glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH))
    record("depth1", glGetTexLevelParameteriv(GL_TEXTURE_3D, 1, GL_TEXTURE_DEPTH))
    record("image", glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE))
    glEnable(GL_TEXTURE_3D)
    t2 = glGenTextures(1)   # a complete 2D texture on the same unit: 3D has priority
    glBindTexture(GL_TEXTURE_2D, t2)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 1, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, bytes((90,)))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glMatrixMode(GL_PROJECTION); glFrustum(-0.1, 0.1, -0.08, 0.08, 0.1, 10); glMatrixMode(GL_MODELVIEW)
    glTranslatef(0, 0, -2.5); glRotatef(-50, 1, 0, 0)
    glBegin(GL_QUADS)
    glTexCoord3f(-0.2, -0.2, -0.4); glVertex2f(-1, -1); glTexCoord3f(1.2, -0.2, 0.3); glVertex2f(1, -1)
    glTexCoord3f(1.2, 1.2, 1.4); glVertex2f(1, 1); glTexCoord3f(-0.2, 1.2, 0.6); glVertex2f(-1, 1)
    glEnd()
""")


@pytest.mark.parametrize("minf,wrapr", [("GL_LINEAR", "GL_CLAMP"), ("GL_LINEAR_MIPMAP_LINEAR", "GL_MIRRORED_REPEAT")])
def test_3d_textures(minf, wrapr):
    comparison = O.compare_programs(THREE_D.replace("MINF", minf).replace("WRAPR", wrapr), W, H)
    comparison.assert_close(name=f"textures-3d-{minf}-{wrapr}")
    records = _records_equal(comparison)
    assert records["depth"] == 4 and records["depth1"] == 2
    assert not (comparison.glenv.frame[..., :3] == 90).all(-1).any()  # never the 2D texture


CROSSBAR = program("""
    y, x = np.mgrid[0:8, 0:8]
    def make(unit, data, env=GL_MODULATE):
        glActiveTexture(GL_TEXTURE0 + unit)
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, data)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env)
        glEnable(GL_TEXTURE_2D)
    a = np.stack([x * 32, y * 32, (x ^ y) * 30, (x + y) * 16], -1).astype(np.uint8)
    b = np.stack([255 - y * 32, x * 20, np.full_like(x, 200), np.full_like(x, 255)], -1).astype(np.uint8)
    make(0, a, GL_REPLACE)
    make(1, b, GL_COMBINE)
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE1)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE0)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE0)
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA)
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE0)
    if LATER:  # a unit reading a later unit's texture
        make(2, a[::-1].copy(), GL_COMBINE)
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE)
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE3)
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS)
        make(3, b[:, ::-1].copy(), GL_ADD)
    glColor4f(0.6, 0.7, 0.8, 1.0)
    glBegin(GL_QUADS)
    for s, t, vx, vy in ((0, 0, -0.9, -0.9), (1, 0, 0.9, -0.8), (1, 1, 0.9, 0.9), (0, 1, -0.8, 0.9)):
        for unit in range(4):
            glMultiTexCoord2f(GL_TEXTURE0 + unit, s * (unit + 1), t)
        glVertex2f(vx, vy)
    glEnd()
""")


@pytest.mark.parametrize("later", [False, True])
def test_combine_crossbar_sources(later):
    comparison = O.compare_programs(CROSSBAR.replace("LATER", str(later)), W, H)
    comparison.assert_close(name=f"textures-crossbar-{later}")
