"""Accuracy table: every conversion, every filter, RMS against the exact analytic values.

    python -m glenv.envmap.accuracy [--size 64] [--device gpu|cpu] [--markdown]

The environment is a smooth analytic function of direction (analytic_env). Each source map
holds its exact texel-centre values at a resolution with the same texel density as the target;
the converted map is compared with the exact values at its own texel centres inside its domain
(the corners around a disc do not count; GL never samples them) (point filters:
nearest, bilinear) and with the exact texel means (16x16 stratified, for the averaging filters:
supersampled, area), since a filtered texel is meant to hold its footprint's mean.
"""
import argparse
import sys
import time

import numpy as np

from . import params as P
from . import sampling as S

NAMES = ("cube", "latlong", "sphere", "angular", "dualparaboloid", "octahedral", "cylindrical")


def analytic_env(d):
    """A smooth RGB environment in [0.05, 0.95]: low-order polynomials and sines of direction."""
    d = np.asarray(d, np.float64)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    r = 0.5 + 0.3 * x * y + 0.15 * z + 0.05 * np.sin(4 * x)
    g = 0.5 + 0.25 * np.sin(3 * x) * z + 0.2 * y * y - 0.05
    b = 0.5 + 0.2 * (x * x - z * z) + 0.25 * y
    return np.stack([r, g, b], axis=-1)


def exact_mean(fn, param, size, k=16):
    """Texel means of fn over each texel's footprint (k x k stratified samples)."""
    param = P.get(param)
    h, w = param.face_shape(size)
    out = []
    for f in range(param.faces):
        face, rows, cols = S.texel_grid(f, h, w)
        acc = 0
        for o in S.sample_offsets(face, rows, cols, k, False):
            uv = np.stack([(cols + o[..., 0]) / w, (rows + o[..., 1]) / h], axis=-1)
            acc = acc + fn(param.to_direction(uv, face))
        out.append(acc / (k * k))
    return np.stack(out)


def source_size(src, dst, size):
    """Source face height with about the target's texel density (texels per 90 degrees)."""
    per_quarter = {"cube": 1, "latlong": 0.5, "cylindrical": 0.5, "dualparaboloid": 0.5}
    return max(2, int(round(size * per_quarter.get(dst, 0.25) / per_quarter.get(src, 0.25))))


def table(size=64, device="gpu", samples=4, filters=S.FILTERS, names=NAMES, upsample=2):
    """Rows (source, target, {filter: rms}); the source has `upsample` times the target's density."""
    convert = S.convert_cpu
    if device == "gpu":
        from .gpu import convert_gpu as convert
    exact_point, exact_area = {}, {}
    rows = []
    for src in names:
        for dst in names:
            ss = source_size(src, dst, size) * upsample
            data = S.evaluate(analytic_env, src, ss)
            row = {}
            for flt in filters:
                kind = "point" if flt in ("nearest", "bilinear") else "area"
                cache = exact_point if kind == "point" else exact_area
                if dst not in cache:
                    cache[dst] = (S.evaluate(analytic_env, dst, size) if kind == "point"
                                  else exact_mean(analytic_env, dst, size))
                out = convert(data, src, dst, size, flt, samples=samples)
                valid = covered(dst, size, src)
                err = (np.asarray(out, np.float64) - cache[dst])[valid]
                row[flt] = float(np.sqrt(np.mean(err ** 2)))
            rows.append((src, dst, ss, row))
    return rows


def covered(dst, size, src):
    """Target texels that count: centre inside the target's domain (not the corners around a
    disc, which GL never samples) and a direction the source covers (the cylinder has no poles)."""
    dst = P.get(dst)
    h, w = dst.face_shape(size)
    uv = S.evaluate(lambda v: v, dst, size)  # only for the shape
    rows, cols = np.mgrid[0:h, 0:w]
    centres = np.stack([(cols + 0.5) / w, (rows + 0.5) / h], axis=-1)
    mask = np.broadcast_to(dst.inside(centres), uv.shape[:-1]).copy()
    if src == "cylindrical":
        d = uv
        mask &= np.abs(d[..., 1]) <= 0.5 * P.Cylindrical().height * np.hypot(d[..., 0], d[..., 2])
    return mask


def markdown(rows, filters=S.FILTERS, size=64, device="gpu", samples=4):
    lines = [f"RMS error against the exact values, target face height {size}, device {device}, "
             f"supersampled {samples}x{samples}; 1/255 = 3.9e-3.", "",
             "| source | target | source size | " + " | ".join(filters) + " |",
             "|---|---|---|" + "---|" * len(filters)]
    for src, dst, ss, row in rows:
        lines.append(f"| {src} | {dst} | {ss} | " + " | ".join(f"{row[f]:.2e}" for f in filters) + " |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description="RMS error of every environment-map conversion")
    ap.add_argument("--size", type=int, default=64)
    ap.add_argument("--samples", type=int, default=4)
    ap.add_argument("--device", default="gpu", choices=("gpu", "cpu"))
    args = ap.parse_args(argv)
    t = time.time()
    rows = table(args.size, args.device, args.samples)
    print(markdown(rows, size=args.size, device=args.device, samples=args.samples))
    print(f"\n({time.time() - t:.1f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
