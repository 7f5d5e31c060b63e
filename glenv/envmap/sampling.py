"""The float64 numpy conversion path: where each output texel samples, and how a source is read.

This is the yardstick for the GPU path (gpu.py and shaders/envmap/convert.frag do the same
math): the sample positions, the jitter hash, the texel wrap rules at borders and seams, the
bilinear weights and the mip-level rule are defined here once and mirrored in GLSL.
"""
import numpy as np

from . import params as P

FILTERS = ("nearest", "bilinear", "supersampled", "area")
FILTER_ALIASES = {"linear": "bilinear", "mipmap": "area", "mipmapped": "area", "ss": "supersampled",
                  "supersample": "supersampled"}


def filter_name(name):
    name = FILTER_ALIASES.get(str(name).lower(), str(name).lower())
    if name not in FILTERS:
        raise ValueError(f"unknown filter {name!r}; choose one of {', '.join(FILTERS)}")
    return name


def hash32(x):
    """A 32-bit integer hash (Wellons' lowbias32); the shader has the same lines."""
    x = np.asarray(x, np.uint32)
    with np.errstate(over="ignore"):
        x = x ^ (x >> np.uint32(16))
        x = x * np.uint32(0x7FEB352D)
        x = x ^ (x >> np.uint32(15))
        x = x * np.uint32(0x846CA68B)
        x = x ^ (x >> np.uint32(16))
    return x


def sample_offsets(face, rows, cols, k, jitter, seed=0):
    """Offsets in [0,1)^2 inside each texel for the k*k samples: (k*k, ..., 2).

    Stratified: cell centres ((a + 0.5)/k, (b + 0.5)/k). Jittered: a hashed uniform point in each
    cell, so every output texel gets its own pattern and the GPU reproduces it exactly.
    """
    out = []
    for b in range(k):
        for a in range(k):
            if jitter:
                with np.errstate(over="ignore"):
                    h = hash32(np.uint32(seed) ^ hash32(cols.astype(np.uint32) + hash32(
                        rows.astype(np.uint32) + hash32(face.astype(np.uint32) * np.uint32(k * k)
                                                        + np.uint32(b * k + a)))))
                jx = (h & np.uint32(0xFFFF)).astype(np.float64) / 65536.0
                jy = (h >> np.uint32(16)).astype(np.float64) / 65536.0
            else:
                jx = np.full(cols.shape, 0.5)
                jy = jx
            out.append(np.stack([(a + jx) / k, (b + jy) / k], axis=-1))
    return np.stack(out)


def wrap_texels(param, face, i, j, h, w):
    """Map integer texel indices that may lie one texel outside a face onto the texel they mean.

    clamp: edge texel. latlong: columns repeat, a row past a pole is the row on the other side
    of the pole, half way round. cylindrical: columns repeat, rows clamp. octahedral: a texel
    past an edge is the mirrored texel on that edge. cube: the texel centre's direction,
    re-located (lands on the neighbouring face, as seamless cube filtering does).
    """
    rule = param.wrap
    if rule == "latlong":
        over = i < 0
        under = i >= h
        i = np.where(over, -1 - i, np.where(under, 2 * h - 1 - i, i))
        j = np.where(over | under, j + w // 2, j)
        return face, np.clip(i, 0, h - 1), np.mod(j, w)
    if rule == "cylindrical":
        return face, np.clip(i, 0, h - 1), np.mod(j, w)
    if rule == "octahedral":
        for _ in range(2):  # a corner tap is folded once per axis
            fold_i = (i < 0) | (i >= h)
            i = np.where(i < 0, -1 - i, np.where(i >= h, 2 * h - 1 - i, i))
            j = np.where(fold_i, w - 1 - j, j)
            fold_j = (j < 0) | (j >= w)
            j = np.where(j < 0, -1 - j, np.where(j >= w, 2 * w - 1 - j, j))
            i = np.where(fold_j, h - 1 - i, i)
        return face, np.clip(i, 0, h - 1), np.clip(j, 0, w - 1)
    if rule == "cube":
        out = (i < 0) | (i >= h) | (j < 0) | (j >= w)
        if np.any(out):
            uv = np.stack([(j[out] + 0.5) / w, (i[out] + 0.5) / h], axis=-1)
            f2, uv2 = param.locate(param.to_direction(uv, face[out]))
            face, i, j = face.copy(), i.copy(), j.copy()
            face[out] = f2
            i[out] = np.floor(uv2[..., 1] * h).astype(np.int64)
            j[out] = np.floor(uv2[..., 0] * w).astype(np.int64)
        return face, np.clip(i, 0, h - 1), np.clip(j, 0, w - 1)
    return face, np.clip(i, 0, h - 1), np.clip(j, 0, w - 1)


def ring_texels(data, param):
    """The one-texel ring around each face: (top row, bottom row, left column, right column),
    each (F, n, C), holding the texels `wrap_texels` says lie there. Rows run from column -1 to
    W (corners included), columns from row 0 to H-1."""
    f, h, w, c = data.shape
    ring_i = np.concatenate([np.full(w + 2, -1), np.full(w + 2, h), np.arange(h), np.arange(h)])
    ring_j = np.concatenate([np.arange(-1, w + 1), np.arange(-1, w + 1), np.full(h, -1), np.full(h, w)])
    values = np.stack([data[wrap_texels(param, np.full(ring_i.shape, face), ring_i, ring_j, h, w)]
                       for face in range(f)])
    return np.split(values, [w + 2, 2 * w + 4, 2 * w + 4 + h], axis=1)


def pad_faces(data, param):
    """(F, H+2, W+2, C): each face inside its ring_texels, so that clamped bilinear on the padded
    face equals wrapped bilinear on the face (what the GPU path samples)."""
    top, bottom, left, right = ring_texels(data, param)
    out = np.empty((data.shape[0], data.shape[1] + 2, data.shape[2] + 2, data.shape[3]), data.dtype)
    out[:, 1:-1, 1:-1] = data
    out[:, 0], out[:, -1], out[:, 1:-1, 0], out[:, 1:-1, -1] = top, bottom, left, right
    return out


def fetch_nearest(data, param, face, uv):
    _, h, w, _ = data.shape
    i = np.floor(uv[..., 1] * h).astype(np.int64)
    j = np.floor(uv[..., 0] * w).astype(np.int64)
    face, i, j = wrap_texels(param, face, i, j, h, w)
    return data[face, i, j]


def fetch_bilinear(data, param, face, uv):
    _, h, w, _ = data.shape
    x = uv[..., 0] * w - 0.5
    y = uv[..., 1] * h - 0.5
    j0 = np.floor(x)
    i0 = np.floor(y)
    fx = (x - j0)[..., None]
    fy = (y - i0)[..., None]
    j0 = j0.astype(np.int64)
    i0 = i0.astype(np.int64)
    acc = 0
    for di, dj, wt in ((0, 0, (1 - fx) * (1 - fy)), (0, 1, fx * (1 - fy)),
                       (1, 0, (1 - fx) * fy), (1, 1, fx * fy)):
        acc = acc + wt * _tap(data, param, face, i0 + di, j0 + dj, h, w)
    return acc


def _tap(data, param, face, i, j, h, w):
    f, wi, wj = wrap_texels(param, face, i, j, h, w)
    value = data[f, wi, wj]
    if param.wrap == "cube":
        # GL seamless cube filtering: a tap past a corner (outside in both directions) is the
        # mean of the three texels that meet there.
        corner = ((i < 0) | (i >= h)) & ((j < 0) | (j >= w))
        if np.any(corner):
            fc, ic, jc = face[corner], i[corner], j[corner]
            own = data[fc, np.clip(ic, 0, h - 1), np.clip(jc, 0, w - 1)]
            fa, ia, ja = wrap_texels(param, fc, np.clip(ic, 0, h - 1), jc, h, w)
            fb, ib, jb = wrap_texels(param, fc, ic, np.clip(jc, 0, w - 1), h, w)
            value = value.copy()
            value[corner] = (own + data[fa, ia, ja] + data[fb, ib, jb]) / 3
    return value


def build_mips_shapes(shape):
    """(H, W) of each mip level: halving while both sides are even and the short side > 1
    (GL's own chain for such sizes; odd sizes stop the chain so CPU and GPU agree)."""
    h, w = shape[1:3]
    shapes = [(h, w)]
    while min(h, w) > 1 and h % 2 == 0 and w % 2 == 0:
        h, w = h // 2, w // 2
        shapes.append((h, w))
    return shapes


def build_mips(data):
    """Mip chain of a (F, H, W, C) array: 2x2 box averages (see build_mips_shapes)."""
    levels = [data]
    for _ in build_mips_shapes(data.shape)[1:]:
        d = levels[-1]
        levels.append(0.25 * (d[:, 0::2, 0::2] + d[:, 1::2, 0::2] + d[:, 0::2, 1::2] + d[:, 1::2, 1::2]))
    return levels


def _angle(a, b):
    # atan2 of |a x b| and a.b: accurate for tiny angles, unlike acos.
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1))


def texel_angle(param, face, uv, h, w):
    """Angular size (radians) of one texel of a (h, w) face at uv: max over the two axes.

    The step goes towards the face centre so it never leaves the domain.
    """
    d0 = param.to_direction(uv, face)
    step_u = np.where(uv[..., 0] < 0.5, 1.0 / w, -1.0 / w)
    step_v = np.where(uv[..., 1] < 0.5, 1.0 / h, -1.0 / h)
    du = param.to_direction(np.stack([uv[..., 0] + step_u, uv[..., 1]], axis=-1), face)
    dv = param.to_direction(np.stack([uv[..., 0], uv[..., 1] + step_v], axis=-1), face)
    return np.maximum(_angle(d0, du), _angle(d0, dv))


def mip_lod(src, src_shape, dst, dst_face, dst_uv, dst_shape, directions):
    """Level of detail for area filtering: log2(output texel angle / source texel angle) >= 0."""
    a_out = texel_angle(dst, dst_face, dst_uv, *dst_shape)
    f, uv = src.locate(directions)
    a_src = texel_angle(src, f, uv, *src_shape)
    ratio = a_out / np.maximum(a_src, 1e-30)
    return np.log2(np.maximum(ratio, 1.0)), f, uv


def texel_grid(face_index, h, w):
    rows, cols = np.meshgrid(np.arange(h), np.arange(w), indexing="ij")
    return np.full(rows.shape, face_index, np.int64), rows, cols


def convert_cpu(data, src, dst, size, filter="bilinear", samples=4, jitter=False, seed=0,
                progress=None):
    """Resample (F, H, W, C) `data` in parameterization `src` into `dst` at face height `size`.

    float64 throughout; returns (F_dst, size, width, C) float64.
    """
    src, dst = P.get(src), P.get(dst)
    filter = filter_name(filter)
    data = np.asarray(data, np.float64)
    sh, sw = data.shape[1:3]
    dh, dw = dst.face_shape(size)
    k = samples if filter == "supersampled" else 1
    mips = build_mips(data) if filter == "area" else None
    out = np.empty((dst.faces, dh, dw, data.shape[3]))
    for f in range(dst.faces):
        face, rows, cols = texel_grid(f, dh, dw)
        offs = sample_offsets(face, rows, cols, k, jitter and k > 1, seed)
        acc = 0
        for o in offs:
            uv = np.stack([(cols + o[..., 0]) / dw, (rows + o[..., 1]) / dh], axis=-1)
            d = dst.to_direction(uv, face)
            if filter == "area":
                acc = acc + sample_trilinear(mips, src, (sh, sw), dst, face, uv, (dh, dw), d)
                continue
            sf, suv = src.locate(d)
            fetch = fetch_nearest if filter == "nearest" else fetch_bilinear
            acc = acc + fetch(data, src, sf, suv)
        out[f] = acc / len(offs)
        if progress:
            progress(f + 1, dst.faces)
    return out


def sample_trilinear(mips, src, src_shape, dst, face, uv, dst_shape, d):
    lod, sf, suv = mip_lod(src, src_shape, dst, face, uv, dst_shape, d)
    lod = np.minimum(lod, len(mips) - 1)
    lo = np.floor(lod).astype(np.int64)
    frac = (lod - lo)[..., None]
    result = np.zeros(lod.shape + (mips[0].shape[3],))
    for level in np.unique(lo):
        m = lo == level
        a = fetch_bilinear(mips[level], src, sf[m], suv[m])
        b = fetch_bilinear(mips[min(level + 1, len(mips) - 1)], src, sf[m], suv[m])
        result[m] = a + frac[m] * (b - a)
    return result


def evaluate(fn, param, size):
    """The exact map: `fn(directions) -> (..., C)` at every texel centre of `param` at `size`."""
    param = P.get(param)
    h, w = param.face_shape(size)
    faces = []
    for f in range(param.faces):
        face, rows, cols = texel_grid(f, h, w)
        uv = np.stack([(cols + 0.5) / w, (rows + 0.5) / h], axis=-1)
        faces.append(fn(param.to_direction(uv, face)))
    return np.stack(faces)
