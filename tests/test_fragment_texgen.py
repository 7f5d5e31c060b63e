"""Per-fragment texgen (GLENV_TEXGEN_HINT = GL_NICEST) evaluates GL's own formulas at each pixel.

The fragment stage computes the reflection without normalizing (k·e − 2(n·e)n, with k = n·n when
GL_NORMALIZE renormalizes the interpolated normal, 1 otherwise) and skips the length entirely
for a cube map looked up along it. These tests pin that it is still GL's r = u − 2(n·u)n: one
large triangle in eye space with non-unit, differing vertex normals, textures whose every texel
has its own colour (nearest filtering), and the texel each pixel fetched compared with a float64
model that intersects the pixel's ray with the triangle and interpolates the normal there.
A wrong scale (k), a missed renormalization or a lost texture matrix moves most pixels by many
texels; the model and GL disagree only where a pixel sits on a texel boundary.
"""
import numpy as np
import pytest

from glenv.envmap.params import cube_face_st, sphere_map_st

W = H = 128
SIZE_2D, SIZE_CUBE = 64, 32
TRIANGLE = np.array([(-3.0, -2.6, -3.0), (3.0, -2.6, -3.6), (0.0, 3.2, -3.3)])
NORMALS = np.array([(0.3, 0.2, 0.5), (-0.4, 0.1, 0.6), (0.1, -0.5, 0.4)])  # lengths 0.62, 0.73, 0.65
# a quarter turn about y and a shift: with the shift, a cube lookup depends on r's length too
ROTATE_SHIFT = np.array([[0, 0, 1, 0.4], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]], float)


def _model(normals, normalize, kind, texture_matrix=None):
    """(covered mask, expected texel code) per pixel, bottom row first."""
    ys, xs = np.mgrid[0:H, 0:W]
    rays = np.stack([(xs + 0.5) / W * 2 - 1, (ys + 0.5) / H * 2 - 1, -np.ones((H, W))], -1)  # frustum ±1 at 1
    a, b, c = TRIANGLE
    plane = np.cross(b - a, c - a)
    eye = rays * (plane @ a / (rays @ plane))[..., None]
    weights = eye @ np.linalg.inv(TRIANGLE)  # barycentric: eye = weights @ TRIANGLE
    covered = np.all(weights > 1e-3, axis=-1)
    unit = lambda v: v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-300)  # noqa: E731
    # GL_NORMALIZE: unit vertex normals, interpolated, renormalized (a zero normal stays zero)
    n = weights @ (unit(normals) if normalize else normals)
    if normalize:
        n = unit(n)
    u = unit(eye)
    r = u - 2 * np.sum(n * u, -1, keepdims=True) * n
    if kind == "sphere":
        st = np.stack(sphere_map_st(r), -1)
    elif kind == "reflection2d":  # (s, t) = (rx, ry) through the texture matrix
        st = (np.concatenate([r, np.ones(r.shape[:-1] + (1,))], -1) @ texture_matrix.T)[..., :2]
    if kind != "cube":
        texel = np.clip(np.floor(st * SIZE_2D), 0, SIZE_2D - 1).astype(int)
        return covered, texel[..., 0] * 1000 + texel[..., 1]
    if texture_matrix is not None:
        r = r @ texture_matrix[:3, :3].T + texture_matrix[:3, 3]
    face, s, t = cube_face_st(r)
    texel = np.clip(np.floor(np.stack([s, t], -1) * SIZE_CUBE), 0, SIZE_CUBE - 1).astype(int)
    return covered, face * 1000000 + texel[..., 0] * 1000 + texel[..., 1]


def _render(normals, normalize, kind, texture_matrix=None):
    import glenv
    import glenv.gl as gl
    from glenv.shadergen import GLENV_TEXGEN_HINT

    ctx = glenv.Context(W, H)
    try:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-1, 1, -1, 1, 1, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glClearColor(1, 1, 1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        if normalize:
            gl.glEnable(gl.GL_NORMALIZE)
        gl.glHint(GLENV_TEXGEN_HINT, gl.GL_NICEST)
        gl.glBindTexture(*((gl.GL_TEXTURE_CUBE_MAP,) if kind == "cube" else (gl.GL_TEXTURE_2D,)), gl.glGenTextures(1))
        if kind == "cube":
            target, mode, coords = gl.GL_TEXTURE_CUBE_MAP, gl.GL_REFLECTION_MAP, "STR"
            j, i = np.mgrid[0:SIZE_CUBE, 0:SIZE_CUBE]  # row j is t, column i is s
            for face in range(6):
                image = np.stack([i * 8, j * 8, np.full_like(i, 40 * face)], -1).astype(np.uint8)
                gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, gl.GL_RGB, SIZE_CUBE, SIZE_CUBE, 0,
                                gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(image))
        else:
            target, coords = gl.GL_TEXTURE_2D, "ST"
            mode = gl.GL_SPHERE_MAP if kind == "sphere" else gl.GL_REFLECTION_MAP
            j, i = np.mgrid[0:SIZE_2D, 0:SIZE_2D]
            image = np.stack([i * 4, j * 4, np.zeros_like(i)], -1).astype(np.uint8)
            gl.glTexImage2D(target, 0, gl.GL_RGB, SIZE_2D, SIZE_2D, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                            np.ascontiguousarray(image))
            for wrap in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
                gl.glTexParameteri(target, wrap, gl.GL_CLAMP_TO_EDGE)
        for name in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(target, name, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(target)
        for coord in coords:
            gl.glTexGeni(getattr(gl, "GL_" + coord), gl.GL_TEXTURE_GEN_MODE, mode)
            gl.glEnable(getattr(gl, "GL_TEXTURE_GEN_" + coord))
        if texture_matrix is not None:
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glLoadMatrixd(texture_matrix.T.ravel().tolist())
            gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glBegin(gl.GL_TRIANGLES)
        for vertex, normal in zip(TRIANGLE, normals):
            gl.glNormal3d(*normal)
            gl.glVertex3d(*vertex)
        gl.glEnd()
        frame = ctx.read_pixels()[::-1].astype(int)  # bottom row first
    finally:
        ctx.close()
    if kind == "cube":
        return frame[..., 2] != 255, frame[..., 2] // 40 * 1000000 + frame[..., 0] // 8 * 1000 + frame[..., 1] // 8
    return frame[..., 2] != 255, frame[..., 0] // 4 * 1000 + frame[..., 1] // 4


CASES = {
    "sphere-normalized": (NORMALS, True, "sphere", None),
    "sphere-raw-normals": (NORMALS, False, "sphere", None),
    "sphere-zero-normals": (np.zeros((3, 3)), True, "sphere", None),
    "cube-normalized": (NORMALS, True, "cube", None),
    "cube-raw-normals": (NORMALS, False, "cube", None),
    "cube-zero-normals": (np.zeros((3, 3)), True, "cube", None),
    "cube-texture-matrix": (NORMALS, True, "cube", ROTATE_SHIFT),
    "reflection-2d-texture-matrix": (NORMALS, True, "reflection2d",
                                     np.array([[.5, 0, 0, .5], [0, .5, 0, .5], [0, 0, 1, 0], [0, 0, 0, 1]])),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_per_fragment_texgen_fetches_gl_formulas_texel(case):
    normals, normalize, kind, matrix = CASES[case]
    covered, expected = _model(normals, normalize, kind, matrix)
    drawn, fetched = _render(normals, normalize, kind, matrix)
    inside = covered & drawn
    assert inside.sum() > 0.9 * covered.sum() > 3000, (inside.sum(), covered.sum())
    distinct = len(np.unique(expected[inside]))
    assert distinct > 100, distinct  # the case spreads over many texels, so a wrong formula shows
    mismatched = np.mean(fetched[inside] != expected[inside])
    assert mismatched < 0.02, f"{case}: {mismatched:.1%} of pixels fetched another texel than GL's formula"
