"""Texture-coordinate generation and cube maps against Mesa, and the per-vertex /
per-fragment accuracy trade against a float64 model (issue 3).

The differential scenes share one template (a lit or unlit tessellated sphere, or a quad with
explicit glTexCoord3f), specialised by a parameter dict. The trade test renders a sphere-mapped
and a cube-mapped sphere at tessellations 8..128, per vertex (GL's way) and per fragment
(glHint(GLENV_TEXGEN_HINT, GL_NICEST)), and measures each against REFERENCE.md's formulas
evaluated per pixel in float64 on the analytic sphere; it writes docs/texgen_trade.md.
"""
import math
import pathlib

import numpy as np
import pytest

from glenv import oracle as O

W, H = 192, 160
ROOT = pathlib.Path(__file__).resolve().parent.parent




SCENE = '''
from OpenGL.GL import *
import numpy as np
import math

FACE_COLOURS = ((230, 40, 40), (40, 200, 60), (50, 80, 230), (230, 210, 40), (200, 60, 210), (40, 210, 220))

def smooth(w, h, seed):
    y, x = np.mgrid[0:h, 0:w] + 0.5
    r = 127 + 120 * np.sin(x * (0.35 + 0.05 * seed) + seed) * np.cos(y * 0.27)
    g = 127 + 120 * np.cos(x * 0.19 - y * (0.31 + 0.04 * seed))
    b = 255 * ((np.floor(x / 4) + np.floor(y / 4) + seed) % 2)
    return np.stack([r, g, b, np.full_like(r, 255)], -1).astype(np.uint8)

def cube_texture(size=16, mip=False):
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex)
    for face in range(6):
        level, s = 0, size
        while s >= 1:
            img = smooth(s, s, face).astype(np.float32)
            img[..., :3] = img[..., :3] * 0.5 + np.asarray(FACE_COLOURS[face]) * 0.5
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, GL_RGB, s, s, 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, img.astype(np.uint8))
            if not mip:
                break
            level, s = level + 1, s // 2
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR if mip else GL_LINEAR)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    return tex

def texture_2d(size=32, wrap=GL_REPEAT):
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, smooth(size, size, 1))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
    return tex

def sphere(n, radius=1.0, normal_scale=1.0):
    stacks = max(n // 2, 2)
    for i in range(stacks):
        glBegin(GL_QUAD_STRIP)
        for j in range(n + 1):
            for k in (i + 1, i):
                phi = math.pi * k / stacks - math.pi / 2
                theta = 2 * math.pi * j / n
                x, y, z = math.cos(phi) * math.sin(theta), math.sin(phi), math.cos(phi) * math.cos(theta)
                glNormal3f(x * normal_scale, y * normal_scale, z * normal_scale)
                glTexCoord2f(j / n, k / stacks)
                glVertex3f(x * radius, y * radius, z * radius)
        glEnd()

def draw():
    P = PARAMS
    glClearColor(0.05, 0.1, 0.15, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.06, 0.06, -0.05, 0.05, 0.1, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -3.2)
    for op, args in P.get("plane_modelview", ()):
        eval(op)(*args)
    for coord, mode in P.get("gen", {}).items():
        c = eval(coord)
        glTexGeni(c, GL_TEXTURE_GEN_MODE, eval(mode))
        glTexGenfv(c, GL_OBJECT_PLANE, P.get("planes", {}).get(coord, (0.5, 0.2, 0.1, 0.5)))
        glTexGenfv(c, GL_EYE_PLANE, P.get("planes", {}).get(coord, (0.4, -0.3, 0.2, 0.5)))
        glEnable(eval("GL_TEXTURE_GEN_" + coord[3:]))
    glLoadIdentity()
    glTranslatef(0, 0, -3.2)
    for op, args in P.get("modelview", ()):
        eval(op)(*args)
    if P.get("texture_matrix"):
        glMatrixMode(GL_TEXTURE)
        for op, args in P["texture_matrix"]:
            eval(op)(*args)
        glMatrixMode(GL_MODELVIEW)
    if P.get("lighting"):
        glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 0.8, 1.0, 0.0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0)); glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
    if P.get("normalize"):
        glEnable(eval(P["normalize"]))
    if P.get("seamless"):
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS)
    target = P.get("target", "2d")
    if target == "cube":
        cube_texture(P.get("cube_size", 16), P.get("mip", False))
        glEnable(GL_TEXTURE_CUBE_MAP)
    else:
        texture_2d(wrap=eval(P.get("wrap", "GL_REPEAT")))
        glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, eval(P.get("env", "GL_MODULATE")))
    if P.get("base"):  # unit 0 a base texture, unit 1 the reflection (moved there)
        glActiveTexture(GL_TEXTURE1)
        glEnable(GL_TEXTURE_CUBE_MAP)
        cube_texture(16)
        for coord in ("GL_S", "GL_T", "GL_R"):
            glTexGeni(eval(coord), GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
            glEnable(eval("GL_TEXTURE_GEN_" + coord[3:]))
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD)
        glActiveTexture(GL_TEXTURE0)
    glColor3f(0.85, 0.8, 0.75)
    if P.get("quad3"):  # explicit cube-map directions
        glBegin(GL_QUADS)
        for (x, y), d in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)), P["quad3"]):
            glTexCoord3f(*d)
            glVertex3f(x * 1.3, y * 1.1, 0.0)
        glEnd()
    else:
        sphere(P.get("n", 24), P.get("radius", 1.0), P.get("normal_scale", 1.0))
'''

STR = {"GL_S": "GL_SPHERE_MAP", "GL_T": "GL_SPHERE_MAP"}
REFLECT = {"GL_S": "GL_REFLECTION_MAP", "GL_T": "GL_REFLECTION_MAP", "GL_R": "GL_REFLECTION_MAP"}
NORMAL = {"GL_S": "GL_NORMAL_MAP", "GL_T": "GL_NORMAL_MAP", "GL_R": "GL_NORMAL_MAP"}
SCENES = {
    "object-linear-st": dict(gen={"GL_S": "GL_OBJECT_LINEAR", "GL_T": "GL_OBJECT_LINEAR"},
                             planes={"GL_S": (0.8, 0.1, 0.3, 0.5), "GL_T": (-0.2, 0.9, 0.1, 0.5)}),
    "object-linear-q-projective": dict(gen={"GL_Q": "GL_OBJECT_LINEAR", "GL_S": "GL_OBJECT_LINEAR"},
                                       planes={"GL_Q": (0.1, 0.2, 0.3, 1.5), "GL_S": (1.0, 0.0, 0.0, 0.5)}),
    "eye-linear-st": dict(gen={"GL_S": "GL_EYE_LINEAR", "GL_T": "GL_EYE_LINEAR"},
                          modelview=(("glRotatef", (30, 0, 1, 0)),)),
    "eye-linear-default-planes": dict(gen={"GL_S": "GL_EYE_LINEAR", "GL_T": "GL_EYE_LINEAR"},
                                      planes={"GL_S": (1, 0, 0, 0), "GL_T": (0, 1, 0, 0)}),
    "eye-plane-translated-modelview": dict(
        gen={"GL_S": "GL_EYE_LINEAR", "GL_T": "GL_EYE_LINEAR"},
        plane_modelview=(("glTranslatef", (0.7, -0.4, 0.5)), ("glRotatef", (40, 1, 1, 0)))),
    "eye-plane-mirrored-modelview": dict(
        gen={"GL_S": "GL_EYE_LINEAR", "GL_T": "GL_EYE_LINEAR"},
        plane_modelview=(("glScalef", (-1.0, 1.0, 1.0)), ("glTranslatef", (0.3, 0.2, 0.0)))),
    "sphere-map": dict(gen=STR, n=32),
    "sphere-map-coarse": dict(gen=STR, n=8),
    "sphere-map-rotated-object": dict(gen=STR, n=24, modelview=(("glRotatef", (50, 1, 0.3, 0)),)),
    "sphere-map-clamp-to-edge": dict(gen=STR, n=24, wrap="GL_CLAMP_TO_EDGE"),
    "sphere-map-lit-normalize-scaled": dict(gen=STR, n=24, lighting=True, normalize="GL_NORMALIZE",
                                            modelview=(("glScalef", (0.7, 0.7, 0.7)),), normal_scale=2.5),
    "sphere-map-rescale-normal": dict(gen=STR, n=24, normalize="GL_RESCALE_NORMAL",
                                      modelview=(("glScalef", (0.8, 0.8, 0.8)),)),
    "sphere-map-unnormalized-normals": dict(gen=STR, n=24, normal_scale=1.7),
    "reflection-map-cube": dict(gen=REFLECT, target="cube", n=32),
    "reflection-map-cube-mipmapped": dict(gen=REFLECT, target="cube", n=32, mip=True, cube_size=32),
    "reflection-map-cube-seamless": dict(gen=REFLECT, target="cube", n=32, seamless=True, cube_size=4),
    "reflection-map-cube-nonseamless": dict(gen=REFLECT, target="cube", n=32, cube_size=4),
    "reflection-map-lit": dict(gen=REFLECT, target="cube", n=24, lighting=True, normalize="GL_NORMALIZE",
                               env="GL_MODULATE"),
    "normal-map-cube": dict(gen=NORMAL, target="cube", n=24, modelview=(("glRotatef", (35, 0, 1, 0)),)),
    "normal-map-cube-replace": dict(gen=NORMAL, target="cube", n=16, env="GL_REPLACE"),
    "mixed-object-eye-sphere": dict(gen={"GL_S": "GL_OBJECT_LINEAR", "GL_T": "GL_SPHERE_MAP"}, n=24),
    "mixed-eye-s-texcoord-t": dict(gen={"GL_S": "GL_EYE_LINEAR"}, n=24),
    "mixed-reflection-st-normal-r": dict(gen={"GL_S": "GL_REFLECTION_MAP", "GL_T": "GL_REFLECTION_MAP",
                                              "GL_R": "GL_NORMAL_MAP"}, target="cube", n=24),
    "texture-matrix-sphere-map": dict(gen=STR, n=24, texture_matrix=(
        ("glTranslatef", (0.5, 0.5, 0)), ("glRotatef", (30, 0, 0, 1)), ("glScalef", (1.5, 1.5, 1)),
        ("glTranslatef", (-0.5, -0.5, 0)))),
    "texture-matrix-object-linear": dict(gen={"GL_S": "GL_OBJECT_LINEAR", "GL_T": "GL_OBJECT_LINEAR"},
                                         texture_matrix=(("glScalef", (2.0, 3.0, 1.0)),)),
    "texture-matrix-rotates-reflection": dict(gen=REFLECT, target="cube", n=24,
                                              texture_matrix=(("glRotatef", (60, 0, 1, 0)),)),
    "texture-matrix-projective-rows": dict(gen={"GL_S": "GL_OBJECT_LINEAR", "GL_T": "GL_OBJECT_LINEAR"},
                                           texture_matrix=(("glMultMatrixf", ((1, 0, 0, 0.3, 0, 1, 0, 0.2,
                                                                               0, 0, 1, 0, 0, 0, 0, 1.2),)),)),
    "cube-texcoord3f": dict(target="cube", quad3=((-1, -1, -1), (1, -0.5, -1), (1, 1, 0.3), (-0.4, 1, 1))),
    "cube-texcoord3f-faces": dict(target="cube", quad3=((1, 0.2, 0.1), (-1, 0.3, 0.2), (0.1, -1, 0.2),
                                                        (0.2, 0.1, 1))),
    "cube-texcoord3f-mipmapped": dict(target="cube", mip=True, cube_size=32,
                                      quad3=((-3, -1, -1), (3, -0.5, -1), (1, 3, 0.3), (-0.4, 1, 3))),
    "multitexture-base-plus-reflection": dict(base=True, n=24),
    "multitexture-base-plus-reflection-lit": dict(base=True, n=24, lighting=True, normalize="GL_NORMALIZE"),
}


@pytest.mark.parametrize("name", sorted(SCENES))
def test_texgen_scene_matches_mesa(name, needs_oracle):
    comparison = O.compare_programs(SCENE.replace("PARAMS", repr(SCENES[name])), W, H)
    comparison.assert_close(name=f"texgen-{name}")
    assert comparison.stats.rms <= 2.0 and comparison.stats.bad_fraction <= 0.005


def test_fragment_hint_keeps_linear_texgen_and_differs_for_sphere_map(needs_oracle):
    """Under GL_NICEST, OBJECT/EYE_LINEAR are unchanged (still match Mesa); a coarse sphere map changes."""
    linear = SCENE.replace("PARAMS", repr(SCENES["eye-plane-translated-modelview"]))
    O.compare_programs(linear, W, H, texgen="fragment").assert_close(name="texgen-hint-linear")
    coarse = SCENE.replace("PARAMS", repr(SCENES["sphere-map-coarse"]))
    assert O.compare_programs(coarse, W, H, texgen="fragment").stats.rms > 3.0


CUBE_COPY = '''
from OpenGL.GL import *
import numpy as np

def draw():
    # a dynamic environment map: six renders copied into the faces with glCopyTexImage2D
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex)
    colours = ((1, .2, .2), (.2, 1, .2), (.2, .2, 1), (1, 1, .2), (1, .2, 1), (.2, 1, 1))
    for face, colour in enumerate(colours):
        glClearColor(*colour, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 1, 1); glVertex2f(-1, -1); glColor3f(0, 0, 0); glVertex2f(1, -1); glVertex2f(-1, 1)
        glEnd()
        if face % 2:
            glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGB, 100, 60, 32, 32, 0)
        else:
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, None)
            glCopyTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, 0, 0, 100, 60, 32, 32)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_CUBE_MAP)
    for c in (GL_S, GL_T, GL_R):
        glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)
    glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T); glEnable(GL_TEXTURE_GEN_R)
    glMatrixMode(GL_PROJECTION); glOrtho(-1.5, 1.5, -1.25, 1.25, -5, 5); glMatrixMode(GL_MODELVIEW)
    glRotatef(30, 1, 0.6, 0.2)  # not about (1,1,0): that makes |nx| == |ny| ties along whole lines
    glColor3f(1, 1, 1)
    n = 24
    import math
    for i in range(n // 2):
        glBegin(GL_QUAD_STRIP)
        for j in range(n + 1):
            for k in (i + 1, i):
                phi = math.pi * k / (n // 2) - math.pi / 2; theta = 2 * math.pi * j / n
                v = (math.cos(phi) * math.sin(theta), math.sin(phi), math.cos(phi) * math.cos(theta))
                glNormal3f(*v); glVertex3f(*v)
        glEnd()
'''


def test_dynamic_cube_map_by_copy(needs_oracle):
    comparison = O.compare_programs(CUBE_COPY, W, H)
    comparison.assert_close(name="texgen-cube-copy")
    frame = comparison.glenv.frame
    assert len(np.unique(frame[::8, ::8, :3].reshape(-1, 3) // 64, axis=0)) >= 6  # faces all show


# -- the per-vertex / per-fragment trade -----------------------------------------------------
TESSELLATIONS = (8, 16, 32, 64, 128)
_FRUSTUM = (-0.06, 0.06, -0.05, 0.05, 0.1)  # left right bottom top near
_CENTRE, _RADIUS = np.array([0.0, 0.0, -3.2]), 1.0


def _env_colour(d):
    """A smooth environment, as a function of a unit direction (float64)."""
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    return np.stack([0.5 + 0.45 * np.sin(3.0 * x + 1.0) * np.cos(2.0 * y),
                     0.5 + 0.45 * np.cos(2.5 * z - 1.5 * x),
                     0.5 + 0.45 * np.sin(4.0 * y + z)], -1)


def _sphere_map_image(size):
    """Texel (s,t) → direction by REFERENCE.md §5's inverse, then the environment."""
    t, s = (np.mgrid[0:size, 0:size] + 0.5) / size
    x, y = 2 * s - 1, 2 * t - 1
    z = np.sqrt(np.clip(1 - x * x - y * y, 0.0, None))
    d = np.stack([2 * z * x, 2 * z * y, 2 * z * z - 1], -1)
    return _env_colour(d)


# face: (major axis, sign, sc axis/sign, tc axis/sign) per REFERENCE.md §3
_FACES = ((0, 1, (2, -1), (1, -1)), (0, -1, (2, 1), (1, -1)), (1, 1, (0, 1), (2, 1)),
          (1, -1, (0, 1), (2, -1)), (2, 1, (0, 1), (1, -1)), (2, -1, (0, -1), (1, -1)))


def _cube_images(size):
    t, s = (np.mgrid[0:size, 0:size] + 0.5) / size
    sc, tc = 2 * s - 1, 2 * t - 1
    faces = []
    for axis, sign, (sa, ss), (ta, ts) in _FACES:
        d = np.zeros((size, size, 3))
        d[..., axis] = sign
        d[..., sa] = sc * ss
        d[..., ta] = tc * ts
        faces.append(_env_colour(d / np.linalg.norm(d, axis=-1, keepdims=True)))
    return faces


def _bilinear(image, s, t):
    """GL LINEAR filtering with CLAMP_TO_EDGE, texel centres at (i + ½)/size, float64."""
    h, w = image.shape[:2]
    x, y = s * w - 0.5, t * h - 0.5
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = (x - x0)[..., None], (y - y0)[..., None]
    x0, y0 = x0.astype(int), y0.astype(int)
    cx = lambda i: np.clip(i, 0, w - 1)  # noqa: E731
    cy = lambda i: np.clip(i, 0, h - 1)  # noqa: E731
    a, b = image[cy(y0), cx(x0)], image[cy(y0), cx(x0 + 1)]
    c, d = image[cy(y0 + 1), cx(x0)], image[cy(y0 + 1), cx(x0 + 1)]
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy


def _cube_lookup(faces, r):
    out = np.zeros(r.shape[:-1] + (3,))
    absr = np.abs(r)
    # llvmpipe's tie order (z over y over x); ties do not occur on this sphere's interior
    major = np.where((absr[..., 2] >= absr[..., 1]) & (absr[..., 2] >= absr[..., 0]), 2,
                     np.where(absr[..., 1] >= absr[..., 0], 1, 0))
    for index, (axis, sign, (sa, ss), (ta, ts)) in enumerate(_FACES):
        mask = (major == axis) & ((r[..., axis] >= 0) == (sign > 0))
        if mask.any():
            m = np.maximum(absr[mask][:, axis], 1e-300)  # the zero vector (missed pixels)
            s = (r[mask][:, sa] * ss / m + 1) / 2
            t = (r[mask][:, ta] * ts / m + 1) / 2
            out[mask] = _bilinear(faces[index], s, t)
    return out


def _pixel_rays():
    left, right, bottom, top, near = _FRUSTUM
    py, px = np.mgrid[0:H, 0:W] + 0.5
    d = np.stack([left + (right - left) * px / W, bottom + (top - bottom) * py / H, np.full(px.shape, -near)], -1)
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def _sphere_hit(d):
    """Front hit of the rays from the eye on the analytic sphere: (points, mask)."""
    b = d @ _CENTRE
    disc = b * b - (_CENTRE @ _CENTRE - _RADIUS ** 2)
    hit = disc > 0
    k = b - np.sqrt(np.where(hit, disc, 0.0))
    return d * k[..., None], hit


def _facet_hit(d, n):
    """Front hit of the rays on the mesh glenv draws (n slices, n/2 stacks of planar trapezoids).

    Only the cells around the analytic hit are tried (3×3); rays that miss them are masked out."""
    stacks = n // 2
    p_sphere, hit = _sphere_hit(d)
    q = p_sphere - _CENTRE  # object space (the modelview only translates)
    theta = np.mod(np.arctan2(q[..., 0], q[..., 2]), 2 * np.pi)
    phi = np.arcsin(np.clip(q[..., 1] / _RADIUS, -1, 1))
    j0 = np.floor(theta / (2 * np.pi / n)).astype(int)
    k0 = np.clip(np.floor((phi + np.pi / 2) / (np.pi / stacks)).astype(int), 0, stacks - 1)
    best_t = np.full(d.shape[:-1], np.inf)
    best_p = np.zeros(d.shape)

    def vertex(j, k):
        ph = np.pi * k / stacks - np.pi / 2
        th = 2 * np.pi * j / n
        return np.stack([np.cos(ph) * np.sin(th), np.sin(ph), np.cos(ph) * np.cos(th)], -1) * _RADIUS

    for dj in (-1, 0, 1):
        for dk in (-1, 0, 1):
            j, k = j0 + dj, np.clip(k0 + dk, 0, stacks - 1)
            a, b, c = vertex(j, k), vertex(j + 1, k), vertex(j, k + 1)
            e = vertex(j + 1, k + 1)
            # a trapezoid's plane: through its two non-degenerate edges' vertices
            normal = np.where((k == 0)[..., None], np.cross(e - a, c - a), np.cross(b - a, c - a))
            denom = np.sum(normal * d, -1)
            with np.errstate(divide="ignore", invalid="ignore"):
                t = np.sum(normal * (a + _CENTRE), -1) / denom
            p = d * t[..., None] - _CENTRE
            az = np.mod(np.arctan2(p[..., 0], p[..., 2]), 2 * np.pi)
            j_mod = np.mod(j, n)
            lo, hi = 2 * np.pi * j_mod / n, 2 * np.pi * (j_mod + 1) / n
            y_lo, y_hi = np.minimum(a[..., 1], c[..., 1]), np.maximum(a[..., 1], c[..., 1])
            inside = (az >= lo - 1e-12) & (az <= hi + 1e-12) & (p[..., 1] >= y_lo - 1e-12) & (p[..., 1] <= y_hi + 1e-12)
            ok = hit & inside & np.isfinite(t) & (t > 0) & (t < best_t)
            best_t = np.where(ok, t, best_t)
            best_p = np.where(ok[..., None], d * t[..., None], best_p)
    return best_p, np.isfinite(best_t)


def _model(kind, texture, n=None):
    """Per-pixel float64 reference (bottom row first) and its mask.

    n=None: the analytic sphere (exact position and normal). n: the drawn mesh's facets, with
    the smooth-shading normal there (normals are affine in position on this mesh, so the
    interpolated normal is exactly normalize(p − centre) whatever the triangulation)."""
    d = _pixel_rays()
    p, hit = _sphere_hit(d) if n is None else _facet_hit(d, n)
    normal = p - _CENTRE
    normal /= np.maximum(np.linalg.norm(normal, axis=-1, keepdims=True), 1e-300)
    u = p / np.maximum(np.linalg.norm(p, axis=-1, keepdims=True), 1e-300)
    r = u - 2 * np.sum(normal * u, -1, keepdims=True) * normal
    if kind == "sphere":
        m = 2 * np.sqrt(r[..., 0] ** 2 + r[..., 1] ** 2 + (r[..., 2] + 1) ** 2)
        colour = _bilinear(texture, r[..., 0] / m + 0.5, r[..., 1] / m + 0.5)
    else:
        colour = _cube_lookup(texture, r)
    return colour * 255.0, hit


def _render(kind, n, fragment, sphere_tex, cube_faces):
    import glenv
    import glenv.gl as gl
    from glenv.shadergen import GLENV_TEXGEN_HINT

    ctx = glenv.Context(W, H)
    try:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(*_FRUSTUM, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(*_CENTRE)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_NORMALIZE)  # so the per-fragment normal is renormalized after interpolation
        gl.glHint(GLENV_TEXGEN_HINT, gl.GL_NICEST if fragment else gl.GL_FASTEST)
        to_bytes = lambda a: np.ascontiguousarray(np.rint(np.clip(a, 0, 1) * 255).astype(np.uint8))  # noqa
        tex = gl.glGenTextures(1)
        if kind == "sphere":
            gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
            size = sphere_tex.shape[0]
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, size, size, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                            to_bytes(sphere_tex))
            target, coords, mode = gl.GL_TEXTURE_2D, (gl.GL_S, gl.GL_T), gl.GL_SPHERE_MAP
            gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE)
            gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE)
        else:
            gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, tex)
            size = cube_faces[0].shape[0]
            for face, image in enumerate(cube_faces):
                gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, gl.GL_RGB, size, size, 0, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, to_bytes(image))
            target, coords, mode = gl.GL_TEXTURE_CUBE_MAP, (gl.GL_S, gl.GL_T, gl.GL_R), gl.GL_REFLECTION_MAP
        gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(target)
        for coord in coords:
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, mode)
            gl.glEnable({gl.GL_S: gl.GL_TEXTURE_GEN_S, gl.GL_T: gl.GL_TEXTURE_GEN_T,
                         gl.GL_R: gl.GL_TEXTURE_GEN_R}[coord])
        stacks = n // 2
        for i in range(stacks):
            gl.glBegin(gl.GL_QUAD_STRIP)
            for j in range(n + 1):
                for k in (i + 1, i):
                    phi = math.pi * k / stacks - math.pi / 2
                    theta = 2 * math.pi * j / n
                    v = (math.cos(phi) * math.sin(theta), math.sin(phi), math.cos(phi) * math.cos(theta))
                    gl.glNormal3f(*v)
                    gl.glVertex3f(*v)
            gl.glEnd()
        frame = ctx.read_pixels()[::-1]  # bottom row first, as the model
    finally:
        ctx.close()
    return frame


def _rms(frame, reference, mask):
    error = frame[..., :3].astype(np.float64)[mask] - reference[mask]
    return float(np.sqrt(np.mean(error ** 2)))


def trade_table():
    """RMS error (8-bit levels) per tessellation, per vertex and per fragment, against the
    float64 model on the drawn facets ("mesh") and on the analytic sphere ("sphere")."""
    sphere_tex = _sphere_map_image(128)
    cube_faces = _cube_images(32)
    rows = {}
    for kind, texture in (("sphere", sphere_tex), ("cube", cube_faces)):
        analytic, analytic_hit = _model(kind, texture)
        for n in TESSELLATIONS:
            facet, facet_hit = _model(kind, texture, n)
            for fragment in (False, True):
                frame = _render(kind, n, fragment, sphere_tex, cube_faces)
                covered = frame[..., 3] > 0
                rows[(kind, n, fragment)] = (_rms(frame, facet, covered & facet_hit),
                                             _rms(frame, analytic, covered & analytic_hit))
    return rows


def _markdown(rows):
    lines = ["| map | tessellation | per-vertex vs mesh model | per-fragment vs mesh model "
             "| per-vertex vs analytic sphere | per-fragment vs analytic sphere |",
             "|---|---:|---:|---:|---:|---:|"]
    for kind in ("sphere", "cube"):
        for n in TESSELLATIONS:
            v, f = rows[(kind, n, False)], rows[(kind, n, True)]
            lines.append(f"| {kind} | {n} | {v[0]:.2f} | {f[0]:.2f} | {v[1]:.2f} | {f[1]:.2f} |")
    return "\n".join(lines)


def test_per_fragment_error_stays_flat_while_per_vertex_grows():
    rows = trade_table()
    table = _markdown(rows)
    print("\n" + table)
    doc = ROOT / "docs" / "texgen_trade.md"
    text = DOC_HEAD + table + "\n" + DOC_TAIL
    try:
        if not doc.exists() or doc.read_text() != text:
            doc.write_text(text)
    except OSError as error:  # a read-only checkout still runs the assertions below
        print(f"docs/texgen_trade.md not written: {error}")
    for kind in ("sphere", "cube"):
        vertex = [rows[(kind, n, False)][0] for n in TESSELLATIONS]
        fragment = [rows[(kind, n, True)][0] for n in TESSELLATIONS]
        # per vertex: the error grows as the tessellation drops (8 is much worse than 128)
        assert vertex[0] > 3.0 * vertex[-1], (kind, vertex)
        assert all(a >= b * 0.9 for a, b in zip(vertex, vertex[1:])), (kind, vertex)
        # per fragment: flat (within a small factor), and far below per-vertex at coarse tessellation
        assert max(fragment) < 2.5 * min(fragment) + 1.0, (kind, fragment)
        assert fragment[0] < 0.5 * vertex[0], (kind, fragment, vertex)
        assert fragment[-1] < 2.0, (kind, fragment)  # fine tessellation: both close to the model


DOC_HEAD = """# Per-vertex vs per-fragment texgen: the accuracy trade

GL evaluates sphere-map and reflection-map texgen per vertex and interpolates the result
(REFERENCE.md §2); glenv does the same by default, and evaluates the same formulas per fragment
from the interpolated eye position and normal under `glHint(GLENV_TEXGEN_HINT, GL_NICEST)` or
`glenv.Context(..., texgen="fragment")`.

The table is written by `tests/test_texgen.py::test_per_fragment_error_stays_flat_while_per_vertex_grows`:
a unit sphere 3.2 in front of the eye (glFrustum(-0.06, 0.06, -0.05, 0.05, 0.1, 20)), 192×160,
tessellated into `n` slices and `n/2` stacks, GL_NORMALIZE on, textured by GL_REPLACE with a 128²
sphere map (2D, LINEAR, CLAMP_TO_EDGE) or a 32² cube map (REFLECTION_MAP, LINEAR). RMS error in
8-bit levels over the covered pixels, against two float64 models that apply REFERENCE.md's
formulas per pixel centre (reflect the eye ray, 3-term sphere map or the cube-face table,
bilinear filtering):

- **mesh model**: the ray hits the facet glenv rasterizes; position = that point, normal = the
  smooth-shading normal there (exactly `normalize(p − centre)` on this mesh). This isolates what
  texgen evaluation does: per fragment it stays flat at the 8-bit quantization level, per vertex
  it grows as the tessellation drops. The test asserts both trends on these columns.
- **analytic sphere**: the ray hits the true sphere, exact normal. This adds the tessellation's
  own geometric error (the facet is not the sphere), which no texgen evaluation can remove; it
  dominates both columns at coarse tessellations (per vertex and geometry errors partly cancel
  for the sphere map there).

"""

DOC_TAIL = """
Per vertex, the error grows as the tessellation drops: (s,t) is a non-linear function of the
position, and near the silhouette every vertex maps towards the one direction (0,0,−1), so a
triangle there interpolates through the disc's interior. Per fragment, the formula is evaluated
where the pixel is, so only float32 arithmetic and 8-bit output remain.
"""
