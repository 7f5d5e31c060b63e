"""Numerical extremes (REFERENCE.md §6), each through the whole pipeline (glenv.gl on llvmpipe)
and through glenv.reference: finite output, no NaN, and the documented value.

Most GPU checks draw one GL_POINTS vertex into a 1×1 frame under glOrtho(-1,1,-1,1,-10,10)
and read which texel it sampled: the "coordinate textures" below store their own texel
indices (R = column, G = row, B = face), so a pixel says exactly where the lookup landed,
and glenv.reference.sample on the same texture says where it should land.
"""
import math

import numpy as np
import pytest

from glenv import reference as R
from glenv.envmap.params import LatLong, cube_face_st, sphere_map_st

glenv = pytest.importorskip("glenv")
try:
    _probe_ctx = glenv.Context(1, 1)
    _probe_ctx.close()
except Exception as exc:  # pragma: no cover - no EGL here
    pytest.skip(f"no headless GL context: {exc}", allow_module_level=True)

import glenv.gl as gl  # noqa: E402
from glenv.shadergen import GLENV_TEXGEN_HINT  # noqa: E402

COORD_2D = np.zeros((256, 256, 4), np.uint8)
COORD_2D[..., 0] = np.arange(256)[None, :]
COORD_2D[..., 1] = np.arange(256)[:, None]
COORD_2D[..., 2] = 77
COORD_2D[..., 3] = 255
CUBE_N = 64
COORD_CUBE = np.zeros((6, CUBE_N, CUBE_N, 4), np.uint8)
COORD_CUBE[..., 0] = (np.arange(CUBE_N) * 4)[None, None, :]
COORD_CUBE[..., 1] = (np.arange(CUBE_N) * 4)[None, :, None]
COORD_CUBE[..., 2] = (np.arange(6) * 40 + 20)[:, None, None]
COORD_CUBE[..., 3] = 255
FACES = (gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_X, gl.GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
         gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, gl.GL_TEXTURE_CUBE_MAP_POSITIVE_Z, gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)


def _texture_2d(image=COORD_2D, wrap=gl.GL_CLAMP_TO_EDGE):
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA8, image.shape[1], image.shape[0], 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(image))
    for pname, value in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST), (gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST),
                         (gl.GL_TEXTURE_WRAP_S, wrap), (gl.GL_TEXTURE_WRAP_T, wrap)):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, value)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)


def _texture_cube():
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for face, target in enumerate(FACES):
        gl.glTexImage2D(target, 0, gl.GL_RGBA8, CUBE_N, CUBE_N, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        np.ascontiguousarray(COORD_CUBE[face]))
    for pname, value in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST), (gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST),
                         (gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE), (gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE),
                         (gl.GL_TEXTURE_WRAP_R, gl.GL_CLAMP_TO_EDGE)):
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, pname, value)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)


def _sphere_texgen():
    for coord, cap in ((gl.GL_S, gl.GL_TEXTURE_GEN_S), (gl.GL_T, gl.GL_TEXTURE_GEN_T)):
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glEnable(cap)


def probe(setup, vertex=(0.0, 0.0, -1.0, 1.0), normal=(0.0, 0.0, 1.0), texcoord=None, fragment=False):
    """The RGBA pixel of one point drawn under `setup()` (clear colour (0, 0, 0, 0))."""
    ctx = glenv.Context(1, 1)
    try:
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-1, 1, -1, 1, -10, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        if fragment:
            gl.glHint(GLENV_TEXGEN_HINT, gl.GL_NICEST)
        setup()
        gl.glBegin(gl.GL_POINTS)
        gl.glNormal3f(*normal)
        if texcoord is not None:
            gl.glTexCoord4f(*texcoord)
        gl.glVertex4f(*vertex)
        gl.glEnd()
        return ctx.read_pixels()[0, 0].astype(int)
    finally:
        ctx.close()


def expected_2d(s, t, wrap="clamp"):
    """What the reference's GL_NEAREST lookup of COORD_2D returns at (s, t)."""
    face = np.zeros(1, np.int64)
    return R.sample([COORD_2D[None]], face, np.array([s], float), np.array([t], float), "nearest",
                    wrap=(wrap, wrap))[0] * 255.0


def expected_cube(r):
    face, s, t = R.coordinates("cube", np.asarray([r], np.float64))
    return R.sample([COORD_CUBE], face, s, t, "nearest")[0] * 255.0


def sphere_st_of(pe, n):
    return sphere_map_st(R.reflection(np.asarray(pe, float), np.asarray(n, float)))


# -- sphere map at and near r = (0, 0, -1) ----------------------------------------------------

@pytest.mark.parametrize("fragment", [False, True], ids=["vertex", "fragment"])
def test_sphere_map_pole_is_centre(fragment):
    # u = (0,0,-1), n = (1,0,0): r = u exactly = (0,0,-1), where m = 0 (Mesa's ffvertex gives NaN)
    s, t = sphere_st_of((0, 0, -1), (1, 0, 0))
    assert (float(s), float(t)) == (0.5, 0.5)
    pixel = probe(_sphere_texgen_2d, normal=(1.0, 0.0, 0.0), fragment=fragment)
    assert pixel[3] == 255, "the point was not drawn"
    assert tuple(pixel[:3]) == (128, 128, 77) == tuple(expected_2d(0.5, 0.5)[:3].astype(int))


def _sphere_texgen_2d():
    _texture_2d()
    _sphere_texgen()


@pytest.mark.parametrize("delta", [1e-4, 1e-2])
def test_sphere_map_near_pole(delta):
    # n = normalize(1, 0, delta): r is within ~2·delta rad of (0,0,-1); s → 1, t = 0.5 (the rim)
    gl.glEnable  # noqa: B018 (module attribute exists)
    n = np.array([1.0, 0.0, delta]) / math.hypot(1.0, delta)
    s, t = sphere_st_of((0, 0, -1), n)
    assert np.isfinite(s) and np.isfinite(t) and abs(float(t) - 0.5) < 1e-12 and float(s) > 0.99

    def setup():
        gl.glEnable(gl.GL_NORMALIZE)
        _sphere_texgen_2d()

    pixel = probe(setup, normal=(1.0, 0.0, delta))
    want = expected_2d(float(s), float(t))
    assert pixel[3] == 255
    assert abs(pixel[0] - want[0]) <= 1 and pixel[1] == want[1] == 128


def test_eye_position_at_origin():
    # pe = 0: u stays 0 (no NaN), r = 0, m = 2: (0.5, 0.5)
    s, t = sphere_st_of((0, 0, 0), (0, 0, 1))
    assert (float(s), float(t)) == (0.5, 0.5)
    pixel = probe(_sphere_texgen_2d, vertex=(0.0, 0.0, 0.0, 1.0), normal=(0.3, 0.4, 0.5))
    assert tuple(pixel) == (128, 128, 77, 255)


# -- zero and unnormalized normals, NORMALIZE / RESCALE_NORMAL on and off ------------------

@pytest.mark.parametrize("mode", ["off", "normalize", "rescale"])
@pytest.mark.parametrize("normal", [(0.0, 0.0, 0.0), (0.6, 0.0, 2.0), (0.2, -0.3, 0.4)])
def test_normals_zero_and_unnormalized(mode, normal):
    scale = 2.0  # a uniformly scaled modelview: RESCALE_NORMAL undoes it, NORMALIZE too

    def setup():
        if mode == "normalize":
            gl.glEnable(gl.GL_NORMALIZE)
        elif mode == "rescale":
            gl.glEnable(gl.GL_RESCALE_NORMAL)
        gl.glScalef(scale, scale, scale)
        _sphere_texgen_2d()

    n = np.asarray(normal) / scale  # inverse-transpose of the scale
    if mode == "normalize":
        n = n / np.linalg.norm(n) if np.any(n) else n
    elif mode == "rescale":
        n = n * scale
    vertex = (0.05, -0.1, -0.5, 1.0)
    pe = np.asarray(vertex[:3]) * scale
    s, t = sphere_st_of(pe, n)
    assert np.isfinite(s) and np.isfinite(t)
    pixel = probe(setup, vertex=vertex, normal=normal)
    want = expected_2d(float(s), float(t))
    assert pixel[3] == 255
    assert abs(pixel[0] - want[0]) <= 1 and abs(pixel[1] - want[1]) <= 1, (pixel, want, (s, t))


# -- vertices with w != 1 and w < 0 -------------------------------------------------------------

def test_w_not_one_scales_out_of_the_sphere_map():
    # Mesa normalizes pe.xyz without dividing by w: w = 2 doubles pe.xyz, same u, same (s, t)
    n = (0.3, 0.1, 0.9)
    base = probe(_sphere_texgen_2d, vertex=(0.1, 0.2, -0.5, 1.0), normal=n)
    doubled = probe(_sphere_texgen_2d, vertex=(0.2, 0.4, -1.0, 2.0), normal=n)
    s, t = sphere_st_of((0.1, 0.2, -0.5), np.asarray(n))
    assert base[3] == doubled[3] == 255
    assert tuple(base) == tuple(doubled)
    want = expected_2d(float(s), float(t))
    assert abs(base[0] - want[0]) <= 1 and abs(base[1] - want[1]) <= 1


def test_negative_w_point_is_clipped_not_nan():
    # every clip coordinate negated: outside -w <= x,y,z <= w, so no fragment: the clear colour stays
    pixel = probe(_sphere_texgen_2d, vertex=(-0.1, -0.2, 0.5, -1.0), normal=(0.0, 0.0, 1.0))
    assert tuple(pixel) == (0, 0, 0, 0)


# -- eye planes under translated, mirrored and singular modelviews ---------------------------

@pytest.mark.parametrize("kind", ["translated", "mirrored", "singular"])
def test_eye_plane_modelviews(kind):
    matrices = {"translated": lambda: gl.glTranslatef(0.25, 0.0, 0.0),
                "mirrored": lambda: gl.glScalef(-1.0, 1.0, 1.0),
                "singular": lambda: gl.glScalef(0.0, 1.0, 1.0)}
    plane_s, plane_t = (0.5, 0.0, 0.0, 0.5), (0.0, 0.5, 0.0, 0.5)

    def setup():
        _texture_2d()
        matrices[kind]()
        for coord, cap, plane in ((gl.GL_S, gl.GL_TEXTURE_GEN_S, plane_s), (gl.GL_T, gl.GL_TEXTURE_GEN_T, plane_t)):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
            gl.glTexGenfv(coord, gl.GL_EYE_PLANE, plane)
            gl.glEnable(cap)
        gl.glLoadIdentity()  # the plane keeps the inverse taken at glTexGen time

    # P' = P · MV^-1 at glTexGen time; a singular MV gets the identity inverse (documented, as Mesa)
    mv = {"translated": np.array([[1, 0, 0, 0.25], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]),
          "mirrored": np.diag([-1.0, 1, 1, 1]), "singular": None}[kind]
    inverse = np.eye(4) if mv is None else np.linalg.inv(mv)
    pe = np.array([0.3, -0.2, -1.0, 1.0])
    s, t = np.asarray(plane_s) @ inverse @ pe, np.asarray(plane_t) @ inverse @ pe
    pixel = probe(setup, vertex=tuple(pe))
    want = expected_2d(s, t)
    assert pixel[3] == 255 and np.isfinite([s, t]).all()
    assert abs(pixel[0] - want[0]) <= 1 and abs(pixel[1] - want[1]) <= 1, (pixel, want)


# -- texture matrix with projective rows, q = 0 and q < 0 -----------------------------------

@pytest.mark.parametrize("q", [2.0, -1.0, 0.0])
def test_projective_texture_coordinates(q):
    # The whole (s,t,r,q) goes through the texture matrix, the lookup divides by q (REPEAT wrap);
    # glenv uses the coordinates undivided where q = 0 (undefined in GL), so no Inf reaches a sampler.
    tc = (0.3, 0.6, 0.0, 1.0)
    matrix = np.eye(4)
    matrix[3] = (0.0, 0.0, 0.0, q)  # q row: q' = q · tc.q

    def setup():
        _texture_2d(wrap=gl.GL_REPEAT)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadMatrixd(matrix.T.ravel())
        gl.glMatrixMode(gl.GL_MODELVIEW)

    pixel = probe(setup, texcoord=tc)
    qq = q * tc[3]
    s, t = (tc[0] / qq, tc[1] / qq) if qq != 0 else (tc[0], tc[1])
    want = expected_2d(s, t, wrap="repeat")
    assert pixel[3] == 255
    assert abs(pixel[0] - want[0]) <= 1 and abs(pixel[1] - want[1]) <= 1, (pixel, want)


# -- cube directions on edges, corners, ±0.0, the zero vector -------------------------------

CUBE_CASES = {
    "edge+x+y": (1.0, 1.0, 0.0), "edge-x+z": (-1.0, 0.0, 1.0), "edge+y-z": (0.0, 1.0, -1.0),
    "corner+++": (1.0, 1.0, 1.0), "corner---": (-1.0, -1.0, -1.0), "corner+-+": (1.0, -1.0, 1.0),
    "minus-zero-minor": (-0.0, 0.5, -1.0), "axis-x": (-2.0, 0.0, -0.0),
}


@pytest.mark.parametrize("name", list(CUBE_CASES))
def test_cube_edges_and_corners(name):
    r = CUBE_CASES[name]
    face, s, t = cube_face_st(np.asarray(r))
    # ties prefer z over y over x (llvmpipe), and the face is the major axis' sign
    ax = np.abs(r)
    major = 2 if ax[2] >= max(ax[0], ax[1]) else (1 if ax[1] >= ax[0] else 0)
    assert int(face) == 2 * major + (1 if np.signbit(r[major]) else 0)
    pixel = probe(_texture_cube, texcoord=(*r, 1.0))
    want = expected_cube(r)
    assert pixel[3] == 255
    assert tuple(pixel[:3]) == tuple(want[:3].astype(int)), (pixel, want)


@pytest.mark.parametrize("zero", [(0.0, 0.0, 0.0), (-0.0, -0.0, -0.0)], ids=["+0", "-0"])
def test_cube_zero_vector(zero):
    face, s, t = cube_face_st(np.asarray(zero))
    assert (int(face), float(s), float(t)) == (4, 0.5, 0.5)  # the centre of +Z (documented)
    pixel = probe(_texture_cube, texcoord=(*zero, 1.0))
    assert pixel[3] == 255
    # llvmpipe: the centre texel of +Z for either sign (the -0.0 is lost in the texture matrix)
    assert tuple(pixel[:3]) == (128, 128, 180)


def test_reflection_map_zero_normal_and_origin_finite():
    # REFLECTION_MAP with the eye at the vertex and a zero normal: r = 0, the +Z centre
    def setup():
        _texture_cube()
        for coord, cap in ((gl.GL_S, gl.GL_TEXTURE_GEN_S), (gl.GL_T, gl.GL_TEXTURE_GEN_T),
                           (gl.GL_R, gl.GL_TEXTURE_GEN_R)):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP)
            gl.glEnable(cap)

    r = R.reflection(np.zeros(3), np.zeros(3))
    assert np.all(r == 0)
    for fragment in (False, True):
        pixel = probe(setup, vertex=(0.0, 0.0, 0.0, 1.0), normal=(0.0, 0.0, 0.0), fragment=fragment)
        assert tuple(pixel) == (128, 128, 180, 255)


# -- lat-long: poles, the seam at ±0.0, mipmaps ---------------------------------------------

def test_latlong_poles_and_seam_reference():
    param = LatLong()
    _, uv = param.locate(np.array([[0.0, 1.0, 0.0], [0.0, -1.0, 0.0], [0.0, 1.0, -0.0], [1e-30, 1.0, 0.0]]))
    assert np.isfinite(uv).all()
    assert uv[0].tolist() == [0.5, 0.0] and uv[1].tolist() == [0.5, 1.0] and uv[2].tolist() == [0.5, 0.0]
    assert abs(uv[3, 1]) < 1e-15
    # the seam: +0.0 and -0.0 in x behind the viewer give u = 1 and u = 0, one column under REPEAT
    _, seam = param.locate(np.array([[0.0, 0.2, 1.0], [-0.0, 0.2, 1.0]]))
    assert seam[0, 0] == 1.0 and seam[1, 0] == 0.0
    levels = R.texture_levels("latlong", 16, True)
    face = np.zeros(2, np.int64)
    for filt in ("nearest", "linear"):
        a = R.sample(levels, face, seam[:, 0], seam[:, 1], filt, wrap=R.WRAPS["latlong"])
        assert np.isfinite(a).all() and np.abs(a[0] - a[1]).max() < 1e-12


def test_latlong_seam_and_poles_on_the_gpu_with_mipmaps():
    # The bench sphere's reflection crosses the seam (r = +z at the disc centre) and both poles:
    # with implicit derivatives the seam would read the coarsest level; the two-u-set trick keeps
    # it at the reference's level.
    from glenv.bench import Cell, error_stats, render_cell

    cell = Cell("sphere", "latlong", "fragment", 64, 64, "trilinear", 1)
    timing, frame, stats, tris = render_cell(cell, 128, 128, warmup=0, runs=1)
    ref = R.render(cell.scene(128, 128), "trilinear")
    err = np.abs(frame[..., :3].astype(float) - ref.image[..., :3] * 255).max(axis=-1)
    mask = ref.mask & (frame[..., 3] == 255)
    # the seam runs vertically through the middle of the disc, between the two poles (which sit
    # on it near the top and bottom rim, where u turns all the way round and llvmpipe's own ρ
    # approximation shows: left out here, as the silhouette is)
    band = mask.copy()
    band[:28] = band[100:] = False
    band[:, :60] = band[:, 68:] = False
    assert band.sum() > 400
    assert err[band].max() < 12.0 and err[band].mean() < 2.0, (err[band].max(), err[band].mean())
    assert error_stats(frame, ref)["rms"] < 6.0


# -- tiny (1×1) and maximum-size textures -------------------------------------------------------

def test_one_texel_texture():
    texel = np.array([[[10, 200, 30, 255]]], np.uint8)
    pixel = probe(lambda: (_texture_2d(texel), _sphere_texgen()), normal=(0.2, 0.1, 1.0))
    assert tuple(pixel) == (10, 200, 30, 255)
    ref = R.sample([texel[None]], np.zeros(3, np.int64), np.array([0.0, 0.5, 1.0]), np.array([0.3, 0.5, 0.99]),
                   "linear")
    assert np.allclose(ref * 255, [10, 200, 30, 255])


def test_maximum_width_texture():
    size = int(np.asarray(gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE)).ravel()[0]) if glenv.current_context() else 0
    ctx = glenv.Context(1, 1)
    try:
        size = int(np.asarray(gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE)).ravel()[0])
    finally:
        ctx.close()
    assert size >= 2048
    row = np.zeros((1, size, 4), np.uint8)
    row[0, :, 0] = np.arange(size) % 256
    row[0, :, 1] = np.arange(size) // 256 % 256
    row[0, :, 3] = 255
    s = (size - 0.5) / size  # the last texel's centre
    pixel = probe(lambda: _texture_2d(row), texcoord=(s, 0.5, 0.0, 1.0))
    want = R.sample([row[None]], np.zeros(1, np.int64), np.array([s]), np.array([0.5]), "nearest")[0] * 255
    assert tuple(pixel) == tuple(want.astype(int)) == ((size - 1) % 256, (size - 1) // 256 % 256, 0, 255)

    ctx = glenv.Context(1, 1)
    try:
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        with pytest.raises(glenv.GLError) as info:
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA8, 2 * size, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                            np.zeros((1, 2 * size, 4), np.uint8))
        assert info.value.err == gl.GL_INVALID_VALUE
    finally:
        ctx.close()


# -- huge translations and tiny near planes (whole frames against the reference) -------------

def _sphere_frame(offset=0.0, near=0.5, size=96):
    from glenv import bench_mesa as BM
    import glenv.glu as glu

    cam = R.Camera(eye=(offset, -2.2, 2.4), target=(offset, 0.0, 0.0), near=near)
    spec = {"width": size, "height": size, "mapping": "sphere", "filter": "linear",
            "camera": {"fovy": cam.fovy, "eye": cam.eye, "target": cam.target, "up": cam.up,
                       "near": cam.near, "far": cam.far}}
    ctx = glenv.Context(size, size, texgen="fragment")
    try:
        positions, normals, tris = BM.mesh("sphere", 64)
        levels = R.texture_levels("sphere", 64)
        # the object itself sits at `offset`: the model translation puts it there
        lst = BM.setup_scene(gl, glu, spec, (positions, normals, tris), levels)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glPushMatrix()
        gl.glTranslated(offset, 0.0, 0.0)
        gl.glCallList(lst)
        gl.glPopMatrix()
        frame = ctx.read_pixels()
    finally:
        ctx.close()
    return frame, cam


@pytest.mark.parametrize("offset,near", [(1e6, 0.5), (0.0, 1e-5)], ids=["translation-1e6", "near-1e-5"])
def test_huge_translation_and_tiny_near_plane(offset, near):
    frame, cam = _sphere_frame(offset, near)
    # the reference: the same view, the sphere at the origin of a camera-relative frame
    rel = R.Camera(eye=(0.0, -2.2, 2.4), near=near)
    ref = R.render(R.Scene("sphere", "sphere", 96, 96, 64, rel), "linear")
    mask = ref.mask & (frame[..., 3] == 255)
    assert mask.sum() > 0.95 * ref.mask.sum()  # the depth test still works, nothing lost
    diff = frame[..., :3].astype(float)[mask] - ref.image[..., :3][mask] * 255
    # glenv composes the modelview in float64: the 1e6 cancels before float32 sees it
    assert np.sqrt((diff ** 2).mean()) < 2.0


def test_reference_frames_are_finite_everywhere():
    for obj in R.OBJECTS:
        for mapping in R.MAPPINGS:
            ref = R.render(R.Scene(obj, mapping, 32, 32, 16), "trilinear", ss=2)
            assert np.isfinite(ref.image).all() and ref.mask.any()
            assert ((ref.image >= 0) & (ref.image <= 1)).all()


# -- float32 study of the singular points -------------------------------------------------------

def test_float32_study_sphere_map_and_latlong():
    study = R.float32_study()
    by = {row["formula"]: row for row in study}
    # the 3-term sphere map stays within a few float32 ulps of s everywhere near the pole
    assert by["sphere map, 3-term m"]["worst"] < 1e-5
    # the 2-term shortcut breaks down there (REFERENCE §2: ~1e-2 at 1e-3 rad, infinite below 2.4e-4)
    assert not by["sphere map, 2-term m"]["worst"] < 1e-3
    # lat-long: the atan2 form holds ~1e-7 rad at the poles, asin(y) loses ~1e-4 rad or more
    assert by["lat-long, atan2 form"]["worst"] < 1e-6
    assert by["lat-long, asin(y) form"]["worst"] > 1e-5
    for row in study:
        assert row["where"]
