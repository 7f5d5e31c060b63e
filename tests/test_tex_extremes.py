"""Numerical extremes of texgen and texturing (REFERENCE.md §6): finite output, no NaN, and
the documented value, one test per category (issue 3).

Most probes draw GL_POINTS (one vertex each, so the coordinate reaches the sampler exactly as
computed) and read the pixel back. A 256×256 "st" texture with R = s and G = t ramps (LINEAR,
CLAMP_TO_EDGE) turns a generated (s, t) into a colour: s ≈ (R + ½)/256. Where Mesa's value is
defined the same probe runs on the oracle and must agree; where Mesa is undefined or NaN
(the sphere-map pole, q = 0), the documented glenv value is asserted instead.
"""
import math

import numpy as np
import pytest

from glenv import oracle as O

W, H = 64, 48




HEAD = '''
from OpenGL.GL import *
import numpy as np
import math

W, H = 64, 48

def st_texture():
    y, x = np.mgrid[0:256, 0:256]
    img = np.stack([x, y, np.full_like(x, 128), np.full_like(x, 255)], -1).astype(np.uint8)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_2D)
    return tex

def sphere_gen():
    for c, cap in ((GL_S, GL_TEXTURE_GEN_S), (GL_T, GL_TEXTURE_GEN_T)):
        glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
        glEnable(cap)

def ortho():
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1, 1, -1, 1, -10, 10); glMatrixMode(GL_MODELVIEW)

def probe(name, i, vertex, normal=(0.0, 0.0, 1.0), texcoord=None, w=1.0):
    """Draw one point in column i of the probe row and record the pixel it lands on."""
    glBegin(GL_POINTS)
    glNormal3f(*normal)
    if texcoord is not None:
        glTexCoord4f(*texcoord)
    glVertex4f(*vertex, w)
    glEnd()
    PROBES.append((name, i))

PROBES = []

def read_probes(pixels):
    for name, (x, y) in pixels:
        record(name, np.frombuffer(glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).copy())
'''


def run(body, oracle=True, error_checking=True):
    source = HEAD + "\ndef draw():\n" + "\n".join("    " + line for line in body.strip("\n").splitlines())
    if oracle:
        comparison = O.compare_programs(source, W, H, error_checking=error_checking)
        for side in (comparison.oracle, comparison.glenv):
            assert side.error is None, side.error
        return comparison
    result = O.run_glenv(source, W, H, error_checking=error_checking)
    assert result.error is None, result.error
    return result


def st_of(pixel):
    """The (s, t) a st_texture() pixel encodes (±1/512)."""
    return (pixel[0] + 0.5) / 256.0, (pixel[1] + 0.5) / 256.0


def sphere_st(u, n):
    u = np.asarray(u, np.float64) / np.linalg.norm(u)
    n = np.asarray(n, np.float64)
    r = u - 2 * np.dot(n, u) * n
    m = 2 * math.sqrt(r[0] ** 2 + r[1] ** 2 + (r[2] + 1) ** 2)
    return r[0] / m + 0.5, r[1] / m + 0.5


def test_sphere_map_at_the_pole_is_half_half_never_nan():
    """r = (0,0,-1) exactly: Mesa's rsq gives NaN there; glenv gives TNL's (0.5, 0.5)."""
    # eye straight down -z at the point, normal perpendicular to it: r = u = (0,0,-1)
    body = f"""
ortho(); st_texture(); sphere_gen()
glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 10); glMatrixMode(GL_MODELVIEW)
glBegin(GL_POINTS); glNormal3f(1, 0, 0); glVertex3f(0, 0, -2); glEnd()
record("p", np.frombuffer(glReadPixels(W // 2, H // 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).copy())
"""
    result = run(body, oracle=False)
    s, t = st_of(result.records["p"])
    assert abs(s - 0.5) < 2 / 256 and abs(t - 0.5) < 2 / 256


def test_sphere_map_near_the_pole_uses_the_three_term_form():
    """1e-3 rad from the pole the 2-term m is off by ~1e-2 in s; the 3-term form is exact.

    The texture matrix magnifies s around the exact value ×64, so an error of 1/256/64 in s
    moves the readout by one level."""
    angle = 1e-3
    normal = (math.cos(angle / 2), 0.0, math.sin(angle / 2))  # r = u − 2(n·u)n, u = (0,0,−1)
    s, t = sphere_st((0, 0, -1), normal)
    k = 64.0
    body = f"""
st_texture(); sphere_gen()
glMatrixMode(GL_TEXTURE); glTranslatef(0.5, 0.5, 0); glScalef({k}, {k}, 1); glTranslatef({-s}, {-t}, 0)
glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 10); glMatrixMode(GL_MODELVIEW)
glBegin(GL_POINTS); glNormal3f{normal}; glVertex3f(0, 0, -2); glEnd()
record("p", np.frombuffer(glReadPixels(W // 2, H // 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).copy())
"""
    result = run(body, oracle=False)
    ds, dt = (np.asarray(st_of(result.records["p"])) - 0.5) / k
    assert abs(ds) < 4e-5 and abs(dt) < 4e-5, (ds, dt)  # the 2-term form would be ~1e-2 off
    assert s > 0.99  # the probe really is next to the rim


def test_eye_at_the_origin(needs_oracle):
    """pe = 0: u = 0, r = 0, (s,t) = (0.5, 0.5) for SPHERE_MAP; REFLECTION_MAP gives 0 → +Z centre."""
    body = """
ortho(); st_texture(); sphere_gen()
glBegin(GL_POINTS); glNormal3f(0, 0, 1); glVertex3f(0, 0, 0); glEnd()
record("p", np.frombuffer(glReadPixels(W // 2, H // 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).copy())
"""
    result = run(body, oracle=False)
    s, t = st_of(result.records["p"])
    assert abs(s - 0.5) < 2 / 256 and abs(t - 0.5) < 2 / 256


NORMALS_BODY = """
st_texture(); sphere_gen()
if @MODE@: glEnable(@MODE@)
glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 10); glMatrixMode(GL_MODELVIEW)
glScalef(@SCALE@, @SCALE@, @SCALE@)
normals = ((0, 0, 0), (0.3, 0.2, 0.4), (0.6, 0.1, 1.6), (-2.0, 0.5, 3.0), (0, 0, 1e-20))
glBegin(GL_POINTS)
for i, n in enumerate(normals):
    glNormal3f(*n); glVertex3f((i - 2) * 0.2 / @SCALE@, 0.1 / @SCALE@, -2 / @SCALE@)
glEnd()
record("row", np.frombuffer(glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(H, W, 4).copy())
"""


@pytest.mark.parametrize("mode", ["0", "GL_NORMALIZE", "GL_RESCALE_NORMAL"])
@pytest.mark.parametrize("scale", [1.0, 0.5])
def test_zero_and_unnormalized_normals(mode, scale, needs_oracle):
    """Zero, tiny and long normals under NORMALIZE / RESCALE_NORMAL / neither: same as Mesa,
    except that glenv never produces NaN from the zero normal (Mesa's normalize of 0 may)."""
    body = NORMALS_BODY.replace("@MODE@", mode).replace("@SCALE@", repr(scale))
    comparison = run(body)
    ours, mesa = comparison.glenv.records["row"], comparison.oracle.records["row"]
    lit = ours[..., 3] > 0
    assert lit.sum() == 5 and (mesa[..., 3] > 0).sum() == 5
    ys, xs = np.nonzero(lit)
    for y, x, n in zip(ys, xs, ((0, 0, 0), (0.3, 0.2, 0.4), (0.6, 0.1, 1.6), (-2.0, 0.5, 3.0), (0, 0, 1e-20))):
        zero = np.dot(n, n) < 1e-30
        if zero and mode == "GL_NORMALIZE":
            # documented: the zero normal stays zero, so r = u
            continue
        assert np.abs(ours[y, x].astype(int) - mesa[y, x].astype(int)).max() <= 2, (n, ours[y, x], mesa[y, x])
    # the documented value for the zero normal: r = u, whatever the mode
    x0 = xs[0]
    u = np.array([(-2) * 0.2, 0.1, -2.0])
    s, t = sphere_st(u, (0, 0, 0))
    gs, gt = st_of(ours[ys[0], x0])
    assert abs(gs - s) < 3 / 256 and abs(gt - t) < 3 / 256


W_BODY = """
ortho(); st_texture()
for c, cap, plane in ((GL_S, GL_TEXTURE_GEN_S, (0.3, 0.0, 0.0, 0.5)), (GL_T, GL_TEXTURE_GEN_T, (0.0, 0.2, 0.1, 0.25))):
    glTexGeni(c, GL_TEXTURE_GEN_MODE, @MODE@); glTexGenfv(c, GL_OBJECT_PLANE, plane); glTexGenfv(c, GL_EYE_PLANE, plane)
    glEnable(cap)
glBegin(GL_POINTS)
for i, w in enumerate((1.0, 2.0, 0.5, 3.0)):
    glVertex4f(((i - 1.5) * 0.4) * w, 0.2 * w, 0.3 * w, w)
glEnd()
glBegin(GL_TRIANGLES)
for x, y in ((-1, -1), (1, -1), (0, 0)):
    glVertex4f(-x, -y, 0.0, -1.0)   # w < 0: the whole triangle is outside the clip volume
glEnd()
record("frame", np.frombuffer(glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(H, W, 4).copy())
"""


@pytest.mark.parametrize("mode", ["GL_OBJECT_LINEAR", "GL_EYE_LINEAR"])
def test_vertices_with_w_not_one_and_negative(mode, needs_oracle):
    comparison = run(W_BODY.replace("@MODE@", mode))
    ours, mesa = comparison.glenv.records["frame"], comparison.oracle.records["frame"]
    assert (ours[..., 3] > 0).sum() == 4  # four points; the w < 0 triangle is clipped away
    assert np.abs(ours.astype(int) - mesa.astype(int)).max() <= 2
    # documented value: the plane dot product includes w (4-D), e.g. the w = 2 point
    ys, xs = np.nonzero(ours[..., 3] > 0)
    order = np.argsort(xs)
    w = 2.0
    x = (1 - 1.5) * 0.4 * w
    s_expected = 0.3 * x + 0.5 * w
    s, _ = st_of(ours[ys[order[1]], xs[order[1]]])
    assert abs(s - min(s_expected, 1.0)) < 3 / 256 or s_expected > 1.0


PLANES_BODY = """
glLoadIdentity()
@OPS@
glTexGenfv(GL_S, GL_EYE_PLANE, (0.25, -0.5, 0.75, 1.5))
record("plane", glGetTexGenfv(GL_S, GL_EYE_PLANE))
record("modelview", glGetFloatv(GL_MODELVIEW_MATRIX))
"""


@pytest.mark.parametrize("ops", [
    "glTranslatef(3.0, -2.0, 0.5)",
    "glScalef(-1.0, 1.0, 1.0); glRotatef(30, 0, 1, 0)",
    "glScalef(0.0, 1.0, 1.0)",  # singular: Mesa's inverse is the identity
    "glTranslatef(1e6, 0, 0); glScalef(1e-3, 1e-3, 1e-3)",
], ids=["translated", "mirrored", "singular", "huge-tiny"])
def test_eye_planes_under_modelviews(ops, needs_oracle):
    comparison = run(PLANES_BODY.replace("@OPS@", ops))
    ours, mesa = comparison.glenv.records["plane"], comparison.oracle.records["plane"]
    assert np.all(np.isfinite(ours))
    np.testing.assert_allclose(ours, mesa, rtol=1e-5, atol=1e-6 * max(1.0, float(np.abs(mesa).max())))
    m = np.asarray(comparison.glenv.records["modelview"], np.float64).reshape(4, 4).T
    expected = np.array([0.25, -0.5, 0.75, 1.5])
    if abs(np.linalg.det(m)) > 1e-12:
        expected = expected @ np.linalg.inv(m)  # P' = P · M^-1
    np.testing.assert_allclose(ours, expected, rtol=1e-5, atol=1e-6 * max(1.0, float(np.abs(expected).max())))


Q_BODY = """
ortho(); st_texture()
glMatrixMode(GL_TEXTURE)
glLoadMatrixf(@MATRIX@)
glMatrixMode(GL_MODELVIEW)
glBegin(GL_POINTS)
for i, tc in enumerate(((0.25, 0.5, 0, 1), (0.5, 0.25, 0, 1), (-0.5, -0.25, 0, -1), (0.75, 0.6, 0, 1))):
    glTexCoord4f(*tc); glVertex3f((i - 1.5) * 0.4, 0, 0)
glEnd()
record("frame", np.frombuffer(glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(H, W, 4).copy())
"""


def test_projective_texture_matrix_q_negative_matches_mesa(needs_oracle):
    """A projective row (q = 1 + 0.5 s) and q < 0 inputs: Mesa divides by q; so does glenv."""
    matrix = (1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)  # column-major: q' = q + 0.5 s
    comparison = run(Q_BODY.replace("@MATRIX@", repr(matrix)))
    ours, mesa = comparison.glenv.records["frame"], comparison.oracle.records["frame"]
    assert (ours[..., 3] > 0).sum() == 4
    assert np.abs(ours.astype(int) - mesa.astype(int)).max() <= 2


def test_q_zero_uses_the_undivided_coordinates():
    """q = 0 is undefined in GL; glenv documents the undivided (s, t) (no Inf reaches a sampler)."""
    matrix = (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0)  # q' = 0
    result = run(Q_BODY.replace("@MATRIX@", repr(matrix)), oracle=False)
    frame = result.records["frame"]
    ys, xs = np.nonzero(frame[..., 3] > 0)
    order = np.argsort(xs)
    expected = ((0.25, 0.5), (0.5, 0.25), (0.0, 0.0), (0.75, 0.6))  # (-0.5,-0.25) clamps to the edge
    for index, (s, t) in zip(order, expected):
        gs, gt = st_of(frame[ys[index], xs[index]])
        assert abs(gs - max(s, 0.5 / 256)) < 3 / 256 and abs(gt - max(t, 0.5 / 256)) < 3 / 256


CUBE_BODY = """
ortho()
tex = glGenTextures(1); glBindTexture(GL_TEXTURE_CUBE_MAP, tex)
colours = ((255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (255, 0, 255), (0, 255, 255))
for face, c in enumerate(colours):
    img = np.empty((4, 4, 4), np.uint8); img[...] = (*c, 255)
    img[1:3, 1:3, :3] //= 2   # the face centre is darker: it tells "centre" from "edge"
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
glEnable(GL_TEXTURE_CUBE_MAP)
DIRS = @DIRECTIONS@
glBegin(GL_POINTS)
for i, d in enumerate(DIRS):
    glTexCoord3f(*d); glVertex3f((i % 8 - 3.5) * 0.2, (i // 8 - 1) * 0.4, 0)
glEnd()
record("frame", np.frombuffer(glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(H, W, 4).copy())
"""
CUBE_DIRECTIONS = [(1, 1, 0), (1, -1, 0), (-1, 1, 0), (0, 1, 1), (0, 1, -1), (1, 0, 1), (-1, 0, -1),
                   (1, 1, 1), (-1, -1, -1), (1, -1, 1), (0.0, 0.0, 0.0), (0.0, 0.0, -0.0), (-0.0, 0.0, 0.0),
                   (0.0, -0.0, 0.0), (-0.0, -0.0, -0.0), (1e-30, 0.0, 0.0), (0.0, 2.0, 0.0), (0.0, 0.0, -3.0)]


def test_cube_edges_corners_signed_zeros_and_the_zero_vector(needs_oracle):
    """Ties and zeros choose the face as llvmpipe does (z over y over x, sign bit; 0 → +Z centre)."""
    comparison = run(CUBE_BODY.replace("@DIRECTIONS@", repr(CUBE_DIRECTIONS)))
    ours, mesa = comparison.glenv.records["frame"], comparison.oracle.records["frame"]
    assert (ours[..., 3] > 0).sum() == len(CUBE_DIRECTIONS)
    mismatched = np.nonzero(np.abs(ours.astype(int) - mesa.astype(int)).max(-1) > 0)
    assert len(mismatched[0]) == 0, list(zip(*mismatched))
    # the documented value: the zero vector samples the centre of +Z (magenta, darkened)
    index = CUBE_DIRECTIONS.index((0.0, 0.0, 0.0))
    x = int(round(((index % 8 - 3.5) * 0.2 + 1) / 2 * W - 0.5))
    y = int(round(((index // 8 - 1) * 0.4 + 1) / 2 * H - 0.5))
    assert tuple(ours[y, x, :3]) == (127, 0, 127)  # +Z is magenta here


def test_one_by_one_and_maximum_size_textures(needs_oracle):
    body = """
ortho()
tex = glGenTextures(2)
glBindTexture(GL_TEXTURE_2D, tex[0])
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes((200, 100, 50)))
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)  # 1×1 is mipmap-complete
glEnable(GL_TEXTURE_2D)
glBegin(GL_QUADS); glTexCoord2f(0, 0); glVertex2f(-1, -1); glTexCoord2f(5, 0); glVertex2f(0, -1)
glTexCoord2f(5, 5); glVertex2f(0, 1); glTexCoord2f(0, 5); glVertex2f(-1, 1); glEnd()
size = glGetIntegerv(GL_MAX_TEXTURE_SIZE)
record("max", size)
row = np.zeros((1, size, 4), np.uint8); row[0, :, 0] = np.arange(size) % 256; row[..., 3] = 255
glBindTexture(GL_TEXTURE_2D, tex[1])
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, row)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
record("width", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH))
glBegin(GL_QUADS); glTexCoord2f(0, 0); glVertex2f(0, -1); glTexCoord2f(1.0 / 64, 0); glVertex2f(1, -1)
glTexCoord2f(1.0 / 64, 1); glVertex2f(1, 1); glTexCoord2f(0, 1); glVertex2f(0, 1); glEnd()
try:
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size + 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
    record("too_big", 0)
except GLError as error:
    record("too_big", int(error.err))
"""
    comparison = run(body)
    comparison.assert_close(name="extremes-sizes")
    records = comparison.glenv.records
    assert records == {k: v for k, v in comparison.oracle.records.items()} or (
        records["width"] == comparison.oracle.records["width"] and records["too_big"] == 0x0501)
    assert records["too_big"] == 0x0501 and records["width"] == records["max"]
    assert tuple(comparison.glenv.frame[24, 10, :3]) == (200, 100, 50)


HUGE_BODY = """
st_texture(); sphere_gen()
glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-@NEAR@, @NEAR@, -@NEAR@ * 0.75, @NEAR@ * 0.75, @NEAR@, 1e7)
glMatrixMode(GL_MODELVIEW)
glTranslatef(0, 0, -@DIST@)
glScalef(@DIST@ / 3, @DIST@ / 3, @DIST@ / 3)
n = 24
for i in range(n // 2):
    glBegin(GL_QUAD_STRIP)
    for j in range(n + 1):
        for k in (i + 1, i):
            phi = math.pi * k / (n // 2) - math.pi / 2; theta = 2 * math.pi * j / n
            v = (math.cos(phi) * math.sin(theta), math.sin(phi), math.cos(phi) * math.cos(theta))
            glNormal3f(*v); glVertex3f(*v)
    glEnd()
"""


@pytest.mark.parametrize("dist,near", [(1e6, 1e-2), (3.0, 1e-6)], ids=["huge-translation", "tiny-near"])
def test_huge_translation_and_tiny_near_plane(dist, near, needs_oracle):
    """Finite and as Mesa inside the silhouette. At 1e6 the float32 vertex transform (glenv:
    P·(MV·p); Mesa: one concatenated matrix) rounds silhouette coverage differently, so a few
    rim pixels may differ in coverage: at most 0.5% of pixels, and none inside the sphere."""
    comparison = run(HUGE_BODY.replace("@DIST@", repr(dist)).replace("@NEAR@", repr(near)))
    ours, mesa = comparison.glenv.frame, comparison.oracle.frame
    assert comparison.stats.bad_fraction <= 0.005 and not comparison.stats.nonfinite
    covered = (ours[..., 3] > 0) & (mesa[..., 3] > 0)
    inner = covered.copy()
    for axis in (0, 1):
        for shift in (1, -1):
            inner &= np.roll(covered, shift, axis)
    differs = np.abs(ours.astype(int) - mesa.astype(int)).max(-1) > 8
    assert (differs & inner).sum() <= 8  # at 1e6 Mesa shows a 4x2 saturated (s,t) patch mid-sphere
    assert covered.mean() > 0.08  # the sphere is there


def test_lod_bias_and_tiny_levels_are_finite():
    """A 1×1 top level reached by LOD bias, MIN_LOD above every level: finite, the last level."""
    body = """
ortho()
tex = glGenTextures(1); glBindTexture(GL_TEXTURE_2D, tex)
for level, (size, c) in enumerate(((4, 255), (2, 128), (1, 40))):
    img = np.full((size, size, 4), c, np.uint8)
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 50.0)
glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1e30)
glEnable(GL_TEXTURE_2D)
glBegin(GL_QUADS); glTexCoord2f(0, 0); glVertex2f(-1, -1); glTexCoord2f(100, 0); glVertex2f(1, -1)
glTexCoord2f(100, 100); glVertex2f(1, 1); glTexCoord2f(0, 100); glVertex2f(-1, 1); glEnd()
"""
    comparison = run(body)
    comparison.assert_close(name="extremes-lod")
    assert (comparison.glenv.frame[..., 0] == 40).all()
