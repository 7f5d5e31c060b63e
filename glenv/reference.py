"""glenv.reference: a float64 numpy model of the benchmark scenes, the accuracy yardstick.

**Slow, and meant to be**: pure numpy, one ray per (super)sample, about 0.1-3 s for a 512²
frame on two cores (the torus solves one quartic per pixel, the teapot casts ~3k triangles). Use it for tests and for
`glenv bench`, never in a render loop.

What it models, all in float64 on the *same* texture data the GPU gets:
- the camera exactly as gluPerspective + gluLookAt build it (glenv.matrix), pixel centres
  at window (x + ½, y + ½), frames returned top row first like Context.read_pixels;
- analytic objects ray-cast per sample: a sphere (radius 1 at the origin) and a torus in the
  xy plane (glutSolidTorus' placement) with exact normals; and the teapot as the very triangle
  mesh glenv.shapes' glutSolidTeapot draws (freeglut's patches, 8×8 per patch), ray-cast in
  float64 with interpolated, normalized normals: for it the reference is exact per-fragment
  evaluation of the same geometry, so only the evaluation (and float32) differs;
- the eye-space reflection of REFERENCE.md §2 (u = normalize(pe), r = u − 2(n·u)n) and the
  lookups of glenv.envmap.params (sphere_map_st, cube_face_st, LatLong): one piece of code per
  formula, imported, not re-derived;
- GL's texture sampling: GL_NEAREST, GL_LINEAR, and GL_LINEAR_MIPMAP_LINEAR with the level
  of detail from coarse 2×2-quad derivatives (one λ per quad, as llvmpipe does; the spec's
  exact ρ = max(|∂(u,v)/∂x|, |∂(u,v)/∂y|) in texels); CLAMP_TO_EDGE for the sphere map and the
  (non-seamless, GL's default) cube faces, REPEAT × CLAMP_TO_EDGE for lat-long;
- supersampling: `ss`×`ss` samples per pixel, box-averaged, as glenv bench renders it.

It does not model llvmpipe's shortcuts (8-bit filter weights, approximate ρ, "brilinear"
mip blending), so trilinear cells differ by a little more than the others.

    scene = Scene("sphere", "cube", 128, 128, env_size=64)
    ref = render(scene, filter="linear")      # ref.image (H,W,4) float64, ref.mask (H,W) bool
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from . import matrix as M
from .envmap.params import CubeMap, LatLong, SphereMap, cube_face_st, sphere_map_st

__all__ = ["Camera", "Scene", "ReferenceImage", "OBJECTS", "MAPPINGS", "FILTERS", "environment",
           "teapot_mesh", "cast_mesh", "float32_study", "coordinates", "shade", "quad_lod",
           "texture_levels", "quantize", "reflection", "render", "sample", "intersect",
           "TORUS_MAJOR", "TORUS_MINOR"]

OBJECTS = ("sphere", "torus", "teapot")
MAPPINGS = ("sphere", "cube", "latlong")
FILTERS = ("nearest", "linear", "trilinear")
TORUS_MAJOR, TORUS_MINOR = 0.7, 0.3  # glutSolidTorus(innerRadius=0.3, outerRadius=0.7)
TEAPOT_SIZE = 0.6  # glutSolidTeapot(0.6): about as wide as the unit sphere


@dataclass(frozen=True)
class Camera:
    """gluPerspective(fovy, w/h, near, far) then gluLookAt(eye, target, up); model = identity."""

    fovy: float = 40.0
    eye: tuple = (0.0, -2.2, 2.4)
    target: tuple = (0.0, 0.0, 0.0)
    up: tuple = (0.0, 0.0, 1.0)
    near: float = 0.5
    far: float = 20.0

    def projection(self, aspect):
        return M.perspective(self.fovy, aspect, self.near, self.far)

    def view(self):
        return M.look_at(self.eye, self.target, self.up)

    def rays(self, width, height):
        """World-space origins (3,) and unit directions (height, width, 3), top row first."""
        inverse = np.linalg.inv(self.projection(width / height) @ self.view())
        x = (np.arange(width) + 0.5) * (2.0 / width) - 1.0
        y = 1.0 - (np.arange(height) + 0.5) * (2.0 / height)  # row 0 is the top of the frame
        ndc = np.empty((height, width, 4))
        ndc[..., 0], ndc[..., 1], ndc[..., 3] = x[None, :], y[:, None], 1.0
        ndc[..., 2] = 1.0
        far = ndc @ inverse.T
        far = far[..., :3] / far[..., 3:]
        origin = np.asarray(self.eye, np.float64)
        d = far - origin
        return origin, d / np.linalg.norm(d, axis=-1, keepdims=True)


@dataclass(frozen=True)
class Scene:
    """One benchmark scene: object, environment mapping, frame size, env-map size, camera."""

    object: str = "sphere"
    mapping: str = "sphere"
    width: int = 512
    height: int = 512
    env_size: int = 256
    camera: Camera = field(default_factory=Camera)

    def __post_init__(self):
        if self.object not in OBJECTS:
            raise ValueError(f"reference objects are {OBJECTS}, got {self.object!r}")
        if self.mapping not in MAPPINGS:
            raise ValueError(f"mapping must be one of {MAPPINGS}, got {self.mapping!r}")

    def levels(self, mipmaps=False):
        return texture_levels(self.mapping, self.env_size, mipmaps)


@dataclass
class ReferenceImage:
    image: np.ndarray  # (H, W, 4) float64 in [0, 1]; alpha = coverage
    mask: np.ndarray  # (H, W) bool: every sample of the pixel hits the object
    coverage: np.ndarray  # (H, W) fraction of samples that hit
    seconds: float  # wall time of render()


# -- the environment: one smooth, seam-free function of direction ------------------------------

def environment(d):
    """RGBA in [0, 1] for world/eye directions d (..., 3): smooth bands (no seams, no poles), so
    an error in the direction shows up in proportion to its size."""
    d = np.asarray(d, np.float64)
    d = d / np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-300)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    r = 0.5 + 0.40 * np.sin(5.0 * x + 1.3 * y + 0.4)
    g = 0.5 + 0.40 * np.sin(4.0 * y - 2.1 * z + 1.1)
    b = 0.5 + 0.25 * np.sin(6.0 * z + 2.0 * x) + 0.15 * y
    return np.stack([r, g, b, np.ones_like(x)], axis=-1).clip(0.0, 1.0)


def quantize(x):
    """Float [0, 1] -> uint8 as glTexImage2D's float-to-unorm conversion would (round to nearest)."""
    return np.round(np.clip(x, 0.0, 1.0) * 255.0).astype(np.uint8)


def _texel_grid(h, w):
    s = (np.arange(w) + 0.5) / w
    t = (np.arange(h) + 0.5) / h
    return np.stack(np.broadcast_arrays(s[None, :], t[:, None]), axis=-1)  # (h, w, 2): (s, t)


def _box_down(a):
    """2×2 box average of (F, H, W, C) (the mip chain rule: both sides even, to 1×1)."""
    f, h, w, c = a.shape
    return a.reshape(f, h // 2, 2, w // 2, 2, c).mean(axis=(2, 4))


@lru_cache(maxsize=32)
def texture_levels(mapping, size, mipmaps=False):
    """The environment as GL texture images: a tuple of uint8 (F, H, W, 4) levels.

    Row 0 of each image is GL's first row (t = 0 for the sphere map and cube faces, as
    glTexImage2D stores it); faces F = 6 in GL order +X,-X,+Y,-Y,+Z,-Z for the cube, else 1.
    Sphere map: size², in eye space. Cube: six size² faces. Lat-long: size × 2·size, row 0 the
    +y pole (the image order of envmap.LatLong, sampled with t = v). Mip levels are 2×2 box
    averages of the float level above, each quantized on its own (power-of-two sizes).
    """
    if mapping == "sphere":
        st = _texel_grid(size, size)
        uv = np.stack([st[..., 0], 1.0 - st[..., 1]], axis=-1)  # envmap v runs down, GL t up
        data = environment(SphereMap().to_direction(uv))[None]
    elif mapping == "cube":
        st = _texel_grid(size, size)
        cube = CubeMap()
        data = np.stack([environment(cube.to_direction(st, np.full(st.shape[:2], f))) for f in range(6)])
    elif mapping == "latlong":
        uv = _texel_grid(size, 2 * size)
        data = environment(LatLong().to_direction(uv))[None]
    else:
        raise ValueError(f"unknown mapping {mapping!r}")
    levels = [data]
    if mipmaps:
        while levels[-1].shape[1] > 1 and levels[-1].shape[2] > 1:
            levels.append(_box_down(levels[-1]))
        # the long side of a lat-long map goes on to 1 alone: GL halves each side down to 1
        while levels[-1].shape[2] > 1:
            f, h, w, c = levels[-1].shape
            levels.append(levels[-1].reshape(f, h, w // 2, 2, c).mean(axis=3))
    return tuple(quantize(level) for level in levels)


# -- ray casting -------------------------------------------------------------------------------

def _intersect_sphere(o, d, radius=1.0):
    b = d @ o
    c = o @ o - radius * radius
    disc = b * b - c
    hit = disc >= 0
    root = np.sqrt(np.where(hit, disc, 0.0))
    # the near root in the stable form (c / q), then the far one if the near is behind
    q = -b - root
    t = np.where(q > 0, q, -b + root)
    t = np.where(hit & (t > 0), t, np.inf)
    return t


def _torus_f(p, R, r):
    s = np.sum(p * p, axis=-1) + R * R - r * r
    return s * s - 4 * R * R * (p[..., 0] ** 2 + p[..., 1] ** 2)


def _intersect_torus(o, d, R=TORUS_MAJOR, r=TORUS_MINOR):
    """Smallest positive root of the torus quartic per ray (companion-matrix eigenvalues,
    then Newton in float64)."""
    t_out = np.full(d.shape[0], np.inf)
    bound = _intersect_sphere(o, d, R + r)  # only rays that meet the bounding sphere
    idx = np.nonzero(np.isfinite(bound))[0]
    if idx.size == 0:
        return t_out
    dd = d[idx]
    G = o @ o + R * R - r * r
    h = dd @ o
    dxy2 = dd[:, 0] ** 2 + dd[:, 1] ** 2
    oxy = o[0] * dd[:, 0] + o[1] * dd[:, 1]
    c3 = 4 * h
    c2 = 4 * h * h + 2 * G - 4 * R * R * dxy2
    c1 = 4 * h * G - 8 * R * R * oxy
    c0 = np.full_like(h, G * G - 4 * R * R * (o[0] ** 2 + o[1] ** 2))
    comp = np.zeros((idx.size, 4, 4))
    comp[:, 0, :] = -np.stack([c3, c2, c1, c0], axis=-1)
    comp[:, 1, 0] = comp[:, 2, 1] = comp[:, 3, 2] = 1.0
    roots = np.linalg.eigvals(comp)
    real = np.abs(roots.imag) < 1e-6 * np.maximum(1.0, np.abs(roots.real))
    cand = np.where(real & (roots.real > 1e-9), roots.real, np.inf)
    t = cand.min(axis=-1)
    ok = np.isfinite(t)

    def poly(t):
        return (((t + c3) * t + c2) * t + c1) * t + c0

    def dpoly(t):
        return ((4 * t + 3 * c3) * t + 2 * c2) * t + c1

    tt = np.where(ok, t, 0.0)
    for _ in range(4):
        der = dpoly(tt)
        step = np.where(np.abs(der) > 1e-300, poly(tt) / np.where(der == 0, 1, der), 0.0)
        tt = tt - np.clip(step, -1e-2, 1e-2)  # never jump to another root
    t_out[idx] = np.where(ok, tt, np.inf)
    return t_out


def intersect(obj, origin, directions):
    """Hit distance (inf where missed), world hit points and unit normals for flat (N, 3) rays."""
    if obj == "sphere":
        t = _intersect_sphere(origin, directions)
    elif obj == "torus":
        t = _intersect_torus(origin, directions)
    else:
        raise ValueError(f"intersect() ray-casts the analytic sphere and torus, got {obj!r} "
                         f"(the teapot mesh goes through cast_mesh)")
    hit = np.isfinite(t)
    p = origin + directions * np.where(hit, t, 0.0)[:, None]
    if obj == "sphere":
        n = p.copy()
    else:
        ring = p.copy()
        ring[:, 2] = 0.0
        rl = np.linalg.norm(ring, axis=-1, keepdims=True)
        n = p - TORUS_MAJOR * ring / np.where(rl > 0, rl, 1.0)
    n /= np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-300)
    return t, p, n


@lru_cache(maxsize=4)
def teapot_mesh(size=1.0):
    """glutSolidTeapot(size)'s triangles from glenv.shapes (freeglut's Bezier patches and
    normals, float32), turned upright for the bench camera: the teapot's +y becomes +z
    ((x, y, z) -> (x, -z, y), a rotation). Returns positions (N, 3) float32, unit normals
    (N, 3) float32 and uint32 triangles (M, 3)."""
    from .shapes import teapot_mesh as freeglut_teapot

    vertices, normals, _, tris = freeglut_teapot(size)
    turn = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], np.float32)
    return (np.ascontiguousarray(vertices @ turn.T), np.ascontiguousarray(normals @ turn.T),
            np.ascontiguousarray(tris, np.uint32))


def cast_mesh(mesh, camera, width, height, chunk=1 << 21):
    """Ray-cast a triangle mesh per pixel centre in float64 (Möller–Trumbore on the pixels of
    each triangle's screen bounding box, nearest hit wins, like the depth test). Returns hit
    (H, W) bool, points and interpolated, normalized normals (H, W, 3), top row first."""
    positions, normals, tris = (np.asarray(a) for a in mesh)
    v = positions.astype(np.float64)
    nv = normals.astype(np.float64)
    tris = tris.astype(np.int64)
    origin, d = camera.rays(width, height)
    pm = camera.projection(width / height) @ camera.view()
    clip = np.concatenate([v, np.ones((len(v), 1))], axis=1) @ pm.T
    if np.any(clip[:, 3] <= 0):
        raise ValueError("cast_mesh: the mesh crosses the camera plane")
    ndc = clip[:, :2] / clip[:, 3:]
    xw = (ndc[:, 0] + 1) * 0.5 * width
    yi = (1 - ndc[:, 1]) * 0.5 * height
    xs, ys = xw[tris], yi[tris]
    j0 = np.clip(np.ceil(xs.min(1) - 0.5).astype(np.int64) - 1, 0, width - 1)
    j1 = np.clip(np.floor(xs.max(1) - 0.5).astype(np.int64) + 1, 0, width - 1)
    i0 = np.clip(np.ceil(ys.min(1) - 0.5).astype(np.int64) - 1, 0, height - 1)
    i1 = np.clip(np.floor(ys.max(1) - 0.5).astype(np.int64) + 1, 0, height - 1)
    nx, ny = np.maximum(j1 - j0 + 1, 0), np.maximum(i1 - i0 + 1, 0)
    count = nx * ny
    best_t = np.full(width * height, np.inf)
    best_tri = np.full(width * height, -1)
    best_uv = np.zeros((width * height, 2))
    a, b, c = v[tris[:, 0]], v[tris[:, 1]], v[tris[:, 2]]
    e1, e2 = b - a, c - a
    start = 0
    ends = np.cumsum(count)
    while start < len(tris):
        # triangles [start, stop) whose pixel pairs fit in one chunk
        stop = max(start + 1, int(np.searchsorted(ends, (ends[start - 1] if start else 0) + chunk)))
        stop = min(stop, len(tris))
        ids = np.arange(start, stop)
        cnt = count[ids]
        tid = np.repeat(ids, cnt)
        local = np.arange(tid.size) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        jj = j0[tid] + local % np.maximum(nx[tid], 1)
        ii = i0[tid] + local // np.maximum(nx[tid], 1)
        dd = d[ii, jj]
        pvec = np.cross(dd, e2[tid])
        det = np.sum(e1[tid] * pvec, axis=1)
        ok = np.abs(det) > 1e-300
        inv = 1.0 / np.where(ok, det, 1.0)
        tvec = origin - a[tid]
        u = np.sum(tvec * pvec, axis=1) * inv
        qvec = np.cross(tvec, e1[tid])
        w = np.sum(dd * qvec, axis=1) * inv
        t = np.sum(e2[tid] * qvec, axis=1) * inv
        eps = 1e-12
        ok &= (u >= -eps) & (w >= -eps) & (u + w <= 1 + eps) & (t > 0)
        k = (ii * width + jj)[ok]
        t, tid, u, w = t[ok], tid[ok], u[ok], w[ok]
        order = np.lexsort((t, k))
        k, t, tid, u, w = k[order], t[order], tid[order], u[order], w[order]
        first = np.ones(k.size, bool)
        first[1:] = k[1:] != k[:-1]
        k, t, tid, u, w = k[first], t[first], tid[first], u[first], w[first]
        better = t < best_t[k]
        k, t, tid, u, w = k[better], t[better], tid[better], u[better], w[better]
        best_t[k], best_tri[k] = t, tid
        best_uv[k, 0], best_uv[k, 1] = u, w
        start = stop
    hit = best_tri >= 0
    flat_d = d.reshape(-1, 3)
    p = origin + flat_d * np.where(hit, best_t, 0.0)[:, None]
    tri = tris[np.maximum(best_tri, 0)]
    u, w = best_uv[:, 0:1], best_uv[:, 1:2]
    n = (1 - u - w) * nv[tri[:, 0]] + u * nv[tri[:, 1]] + w * nv[tri[:, 2]]
    n /= np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-300)
    return hit.reshape(height, width), p.reshape(height, width, 3), n.reshape(height, width, 3)


def reflection(pe, n):
    """REFERENCE §2's eye-space reflection: u = normalize(pe.xyz) (zero stays zero), r = u − 2(n·u)n."""
    pe, n = np.asarray(pe, np.float64), np.asarray(n, np.float64)
    length = np.linalg.norm(pe, axis=-1, keepdims=True)
    u = np.where(length > 0, pe / np.where(length > 0, length, 1.0), 0.0)
    return u - 2.0 * np.sum(n * u, axis=-1, keepdims=True) * n


# -- texture coordinates and GL sampling -------------------------------------------------------

def coordinates(mapping, r):
    """(face, s, t) of eye-space directions r (..., 3) for a mapping, through glenv.envmap.params."""
    if mapping == "sphere":
        s, t = sphere_map_st(r)
        return np.zeros(s.shape, np.int64), s, t
    if mapping == "cube":
        return cube_face_st(r)
    if mapping == "latlong":
        _, uv = LatLong().locate(r)
        return np.zeros(uv.shape[:-1], np.int64), uv[..., 0], uv[..., 1]
    raise ValueError(f"unknown mapping {mapping!r}")


def _wrap(i, n, mode):
    return np.mod(i, n) if mode == "repeat" else np.clip(i, 0, n - 1)


def _fetch(level, face, s, t, linear, wrap):
    """GL_NEAREST / GL_LINEAR on one mip level (F, H, W, C), float64, returns (..., C)."""
    _, h, w, _ = level.shape
    ws, wt = wrap
    if not linear:
        i = _wrap(np.floor(t * h).astype(np.int64), h, wt)
        j = _wrap(np.floor(s * w).astype(np.int64), w, ws)
        return level[face, i, j]
    u = s * w - 0.5
    v = t * h - 0.5
    j0, i0 = np.floor(u), np.floor(v)
    a, b = (u - j0)[..., None], (v - i0)[..., None]
    j0, i0 = j0.astype(np.int64), i0.astype(np.int64)
    j1, i1 = _wrap(j0 + 1, w, ws), _wrap(i0 + 1, h, wt)
    j0, i0 = _wrap(j0, w, ws), _wrap(i0, h, wt)
    return ((1 - a) * (1 - b) * level[face, i0, j0] + a * (1 - b) * level[face, i0, j1]
            + (1 - a) * b * level[face, i1, j0] + a * b * level[face, i1, j1])


WRAPS = {"sphere": ("clamp", "clamp"), "cube": ("clamp", "clamp"), "latlong": ("repeat", "clamp")}


def sample(levels, face, s, t, filter="linear", lod=None, wrap=("clamp", "clamp")):
    """GL texture sampling in float64. levels: uint8 or float (F, H, W, C) arrays, level 0 first.

    filter "nearest" / "linear" read level 0; "trilinear" blends the two levels around λ = `lod`
    (mag filter GL_LINEAR where λ ≤ 0, as GL's c = 0 for that pair of filters).
    """
    data = [np.asarray(lv, np.float64) / (255.0 if np.asarray(lv).dtype == np.uint8 else 1.0) for lv in levels]
    if filter == "nearest":
        return _fetch(data[0], face, s, t, False, wrap)
    if filter == "linear" or lod is None or len(data) == 1:
        return _fetch(data[0], face, s, t, True, wrap)
    if filter != "trilinear":
        raise ValueError(f"filter must be one of {FILTERS}, got {filter!r}")
    lam = np.clip(np.nan_to_num(lod, nan=0.0, posinf=len(data) - 1), 0.0, len(data) - 1)
    base = np.minimum(np.floor(lam).astype(np.int64), len(data) - 1)
    frac = (lam - base)[..., None]
    out = np.zeros(np.shape(s) + (data[0].shape[-1],))
    for k in np.unique(base):
        sel = base == k
        lo = _fetch(data[k], face[sel], s[sel], t[sel], True, wrap)
        hi = _fetch(data[min(k + 1, len(data) - 1)], face[sel], s[sel], t[sel], True, wrap)
        out[sel] = lo + frac[sel] * (hi - lo)
    return out


def _face_st_on(r, face):
    """(s, t) of directions r projected onto given cube faces (for derivatives across an edge)."""
    axes = CubeMap.AXES[face]  # (..., 3 vectors, 3): centre, +s, +t directions
    ma = np.abs(np.sum(r * axes[..., 0, :], axis=-1))
    ma = np.where(ma > 0, ma, 1.0)
    s = (np.sum(r * axes[..., 1, :], axis=-1) / ma + 1) * 0.5
    t = (np.sum(r * axes[..., 2, :], axis=-1) / ma + 1) * 0.5
    return s, t


def quad_lod(mapping, r, face, s, t, hit, size):
    """λ per sample from coarse 2×2-quad derivatives (window quads: rows paired from the bottom).

    r, face, s, t, hit: (H, W[, 3]) arrays top row first; size: (level-0 width, height) in texels.
    A quad whose neighbour samples miss the object takes the other row / column; a quad with no
    pair of hits in a direction borrows the mean derivative of its neighbouring quads (the GPU
    extrapolates helper pixels along the triangle instead), else λ = 0.
    """
    hgt, wid = hit.shape
    W0, H0 = size
    lam = np.zeros(hit.shape)
    top = np.arange(hgt % 2, hgt - 1, 2)  # rows are paired from the bottom of the frame
    left = np.arange(0, wid - 1, 2)
    if top.size == 0 or left.size == 0:
        return lam
    bottom, right = top + 1, left + 1
    p00 = (bottom[:, None], left[None, :])  # the quad's first (window bottom-left) pixel
    p10 = (bottom[:, None], right[None, :])
    p01 = (top[:, None], left[None, :])
    p11 = (top[:, None], right[None, :])
    gx = _prefer(_diff(mapping, r, face, s, t, hit, p00, p10, p00), _diff(mapping, r, face, s, t, hit, p01, p11, p00))
    gy = _prefer(_diff(mapping, r, face, s, t, hit, p00, p01, p00), _diff(mapping, r, face, s, t, hit, p10, p11, p00))
    any_hit = hit[p00] | hit[p10] | hit[p01] | hit[p11]
    gx, gy = _borrow(gx, any_hit), _borrow(gy, any_hit)
    rho = np.fmax(np.hypot(gx[0] * W0, gx[1] * H0), np.hypot(gy[0] * W0, gy[1] * H0))
    q = np.where(np.isfinite(rho) & (rho > 0), np.log2(np.where(rho > 0, rho, 1.0)), 0.0)
    q = np.repeat(q, 2, axis=1)
    lam[top[0]:bottom[-1] + 1, :q.shape[1]] = np.repeat(q, 2, axis=0)
    return lam


def _prefer(a, b):
    ok = np.isfinite(a[0])
    return np.where(ok, a[0], b[0]), np.where(ok, a[1], b[1])


def _borrow(g, wanted, rounds=2):
    """Fill NaN quad derivatives that `wanted` from the mean of their finite 4-neighbours."""
    g = [np.array(c, dtype=np.float64) for c in g]
    for _ in range(rounds):
        missing = ~np.isfinite(g[0]) & wanted
        if not missing.any():
            break
        for k in range(2):
            c = g[k]
            pad = np.pad(c, 1, constant_values=np.nan)
            stack = np.stack([pad[:-2, 1:-1], pad[2:, 1:-1], pad[1:-1, :-2], pad[1:-1, 2:]])
            valid = np.isfinite(stack)
            mean = np.where(valid, stack, 0).sum(0) / np.maximum(valid.sum(0), 1)
            g[k] = np.where(missing & valid.any(0), mean, c)
    return g


def _diff(mapping, r, face, s, t, hit, p0, p1, ref):
    """(ds, dt) from sample p0 to p1 (index tuples); NaN where either misses."""
    ok = hit[p0] & hit[p1]
    if mapping == "cube":
        f = face[ref]
        s0, t0 = _face_st_on(r[p0], f)
        s1, t1 = _face_st_on(r[p1], f)
        ds, dt = s1 - s0, t1 - t0
    else:
        ds, dt = s[p1] - s[p0], t[p1] - t[p0]
        if mapping == "latlong":
            ds = (ds + 0.5) % 1.0 - 0.5  # the seam: u repeats
    return np.where(ok, ds, np.nan), np.where(ok, dt, np.nan)


# -- the whole frame ---------------------------------------------------------------------------

def shade(scene, filter="linear", ss=1, levels=None):
    """Per-sample colour, hit mask and eye-space reflection at ss× resolution (no averaging)."""
    W, H = scene.width * ss, scene.height * ss
    cam = scene.camera
    if scene.object == "teapot":
        hit, p, n = cast_mesh(teapot_mesh(TEAPOT_SIZE), cam, W, H)
        p, n = p.reshape(-1, 3), n.reshape(-1, 3)
    else:
        origin, d = cam.rays(W, H)
        t, p, n = intersect(scene.object, origin, d.reshape(-1, 3))
        hit = np.isfinite(t).reshape(H, W)
    view = cam.view()
    pe = (p @ view[:3, :3].T + view[:3, 3]).reshape(H, W, 3)
    # the modelview is rigid here, so the normal matrix is its rotation
    ne = (n @ view[:3, :3].T).reshape(H, W, 3)
    r = reflection(pe, ne)
    face, s, tt = coordinates(scene.mapping, r)
    if levels is None:
        levels = scene.levels(mipmaps=filter == "trilinear")
    lod = None
    if filter == "trilinear":
        lod = quad_lod(scene.mapping, r, face, s, tt, hit, (levels[0].shape[2], levels[0].shape[1]))
    color = sample(levels, face, s, tt, filter, lod, WRAPS[scene.mapping])
    color[~hit] = 0.0
    return color, hit, r


def render(scene, filter="linear", ss=1, levels=None):
    """The float64 reference frame of `scene` (slow: see the module docstring).

    Returns a ReferenceImage: image (H, W, 4) in [0, 1] (RGB of the texture under GL_REPLACE,
    alpha = coverage, black outside), mask (pixels whose every sample hits), coverage, seconds.
    """
    if filter not in FILTERS:
        raise ValueError(f"filter must be one of {FILTERS}, got {filter!r}")
    start = time.perf_counter()
    color, hit, _ = shade(scene, filter, ss, levels)
    color[..., 3] = hit
    H, W = scene.height, scene.width
    image = color.reshape(H, ss, W, ss, 4).mean(axis=(1, 3))
    coverage = hit.reshape(H, ss, W, ss).mean(axis=(1, 3))
    return ReferenceImage(image=image, mask=coverage == 1.0, coverage=coverage,
                          seconds=time.perf_counter() - start)


# -- float32 study of the singular points ------------------------------------------------------

def float32_study(samples=20000):
    """float32 against float64 for the sphere-map and lat-long formulas near their singular points.

    Directions at angle θ (1e-8 … 1e-1 rad, log-spaced, all azimuths) from r = (0,0,−1) for the
    sphere map and from the +y pole for lat-long; the float64 value of the exact direction is the
    truth, the float32 value starts from the direction rounded to float32 (what a shader has).
    Rows: formula, worst abs error (in s/t for the sphere map, radians of latitude for lat-long),
    where it happens, and the error at θ ≈ 1e-3 rad.
    """
    theta = np.logspace(-8, -1, samples)
    phi = np.arange(samples) * 2.399963229728653  # golden angle: every azimuth
    st, ct = np.sin(theta), np.cos(theta)
    rows = []

    def row(name, err, unit):
        err = np.where(np.isnan(err), np.inf, err)
        k = int(np.argmax(err))
        near = np.abs(np.log10(theta) + 3) < 0.05
        where = f"θ = {theta[k]:.3g} rad (azimuth {math.degrees(phi[k] % (2 * math.pi)):.0f}°)"
        if np.isinf(err[k]):
            where = f"infinite or NaN for θ up to {theta[np.isinf(err)].max():.3g} rad"
        return {"formula": name, "worst": float(err[k]), "unit": unit, "where": where,
                "theta": float(theta[k]), "at_1e-3": float(err[near].max())}

    r64 = np.stack([st * np.cos(phi), st * np.sin(phi), -ct], axis=-1)
    r32 = r64.astype(np.float32)
    s64, t64 = sphere_map_st(r64)
    s32, t32 = sphere_map_st(r32)
    rows.append(row("sphere map, 3-term m", np.maximum(np.abs(s32 - s64), np.abs(t32 - t64)), "s,t"))
    with np.errstate(divide="ignore", invalid="ignore"):
        x, y, z = r32[:, 0], r32[:, 1], r32[:, 2]
        m = np.float32(2) * np.sqrt(np.float32(2) * (z + np.float32(1)))
        s2, t2 = x / m + np.float32(0.5), y / m + np.float32(0.5)
        rows.append(row("sphere map, 2-term m", np.maximum(np.abs(s2 - s64), np.abs(t2 - t64)), "s,t"))

    d64 = np.stack([st * np.cos(phi), ct, st * np.sin(phi)], axis=-1)  # θ from the +y pole
    d32 = d64.astype(np.float32)
    lat_true = np.pi / 2 - theta
    _, uv32 = LatLong().locate(d32)
    lat32 = (0.5 - uv32[:, 1].astype(np.float64)) * np.pi
    rows.append(row("lat-long, atan2 form", np.abs(lat32 - lat_true), "rad"))
    n32 = d32 / np.sqrt(np.sum(d32 * d32, axis=-1, keepdims=True))
    v_asin = np.float32(0.5) - np.arcsin(np.clip(n32[:, 1], -1, 1)) / np.float32(np.pi)
    rows.append(row("lat-long, asin(y) form", np.abs((0.5 - v_asin.astype(np.float64)) * np.pi - lat_true), "rad"))
    return rows
