"""Image comparison for tests: metrics, diff images, PNG I/O and `assert_images_close`.

numpy and Pillow only; nothing here touches GL.

Units: every figure is in 8-bit *levels*. Integer images are taken as they are (uint8:
0..255); float images are taken as nominal 0..1 and multiplied by 255, so one tolerance
works for a uint8 frame and a float reference alike. A (H, W) image is treated as (H, W, 1).

Non-finite values (NaN, ±Inf) in float images are never compared silently: `compare`
counts them and leaves them out of the metrics, `DiffStats.nonfinite` is then true, and
`assert_images_close` fails on them whatever the tolerances.
"""
from __future__ import annotations

import math
import os
import re
import struct
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = [
    "DiffStats",
    "abs_diff_image",
    "assert_images_close",
    "bad_fraction",
    "compare",
    "default_output_dir",
    "heatmap",
    "load_png",
    "max_abs",
    "psnr",
    "rms",
    "save_png",
    "signed_diff_image",
]

PEAK = 255.0  # the peak value of the level scale, for PSNR
NONFINITE_COLOR = (0, 255, 255)  # cyan: a colour the heat map never uses


# -- inputs ------------------------------------------------------------------------------

def _as_image(array, what):
    image = np.asarray(array)
    if image.ndim == 2:
        image = image[:, :, None]
    if image.ndim != 3:
        raise ValueError(f"{what} must be an (H, W) or (H, W, C) image, got shape {image.shape}")
    if not (np.issubdtype(image.dtype, np.number) or image.dtype == np.bool_):
        raise ValueError(f"{what} has non-numeric dtype {image.dtype}")
    return image


def _levels(image):
    """float64 copy of `image` in 8-bit levels (see the module docstring)."""
    if np.issubdtype(image.dtype, np.floating):
        return image.astype(np.float64) * 255.0
    if image.dtype == np.bool_:
        return image.astype(np.float64) * 255.0
    return image.astype(np.float64)


def _pair(actual, expected):
    """Both images in levels, after checking shapes and that integer dtypes agree."""
    a = _as_image(actual, "actual")
    e = _as_image(expected, "expected")
    if a.shape != e.shape:
        raise ValueError(f"image shape mismatch: actual {a.shape} vs expected {e.shape}")
    a_int = np.issubdtype(a.dtype, np.integer)
    e_int = np.issubdtype(e.dtype, np.integer)
    # uint8 vs uint16 would compare different scales; float vs uint8 is fine (both in levels).
    if a_int and e_int and a.dtype != e.dtype:
        raise ValueError(f"integer dtypes differ: actual {a.dtype} vs expected {e.dtype}")
    return _levels(a), _levels(e)


def _finite_mask(a, e):
    """Per-pixel mask where every channel of both images is finite."""
    return np.isfinite(a).all(axis=2) & np.isfinite(e).all(axis=2)


# -- metrics -----------------------------------------------------------------------------

def _metrics(a, e, threshold):
    """(rms, max_abs, psnr, bad_pixels, compared_pixels) over pixels finite in both."""
    finite = _finite_mask(a, e)
    diff = np.abs(a[finite] - e[finite])  # (N, C)
    if diff.size == 0:
        return 0.0, 0.0, math.inf, 0, 0
    rms_value = float(np.sqrt(np.mean(diff * diff)))
    max_value = float(diff.max())
    psnr_value = math.inf if rms_value == 0.0 else 20.0 * math.log10(PEAK / rms_value)
    bad = int(np.count_nonzero((diff > threshold).any(axis=1)))
    return rms_value, max_value, psnr_value, bad, diff.shape[0]


def rms(actual, expected):
    """Root mean square difference over all channels of all finite pixels, in levels."""
    return _metrics(*_pair(actual, expected), 0)[0]


def max_abs(actual, expected):
    """Largest absolute channel difference over finite pixels, in levels."""
    return _metrics(*_pair(actual, expected), 0)[1]


def psnr(actual, expected):
    """Peak signal-to-noise ratio in dB against a 255-level peak; inf when identical."""
    return _metrics(*_pair(actual, expected), 0)[2]


def bad_fraction(actual, expected, threshold=8):
    """Share of pixels where any channel differs by more than `threshold` levels."""
    a, e = _pair(actual, expected)
    bad = _metrics(a, e, threshold)[3]
    return bad / (a.shape[0] * a.shape[1])


@dataclass(frozen=True)
class DiffStats:
    """All metrics of one comparison. Figures are in levels; fractions are of all pixels."""

    rms: float
    max_abs: float
    psnr: float
    bad_fraction: float
    bad_pixels: int
    pixels: int
    threshold: float
    shape: tuple
    nan_actual: int = 0
    inf_actual: int = 0
    nan_expected: int = 0
    inf_expected: int = 0

    @property
    def nonfinite(self):
        """True when either image holds a NaN or an Inf value."""
        return bool(self.nan_actual or self.inf_actual or self.nan_expected or self.inf_expected)

    @property
    def identical(self):
        return self.max_abs == 0.0 and not self.nonfinite

    def nonfinite_text(self):
        parts = []
        for side, nan, inf in (("actual", self.nan_actual, self.inf_actual),
                               ("expected", self.nan_expected, self.inf_expected)):
            if nan or inf:
                parts.append(f"{side} has {nan} NaN and {inf} Inf values")
        return "; ".join(parts)

    def __str__(self):
        psnr_text = "inf" if math.isinf(self.psnr) else f"{self.psnr:.1f}"
        text = (f"RMS {self.rms:.3f}, max {self.max_abs:g} levels, PSNR {psnr_text} dB, "
                f"{self.bad_fraction:.3%} of pixels ({self.bad_pixels}/{self.pixels}) "
                f"off by > {self.threshold:g} levels")
        if self.nonfinite:
            text += f"; {self.nonfinite_text()} (left out of the figures)"
        return text


def compare(actual, expected, threshold=8):
    """Every metric at once as a DiffStats. Raises ValueError on a shape mismatch."""
    a, e = _pair(actual, expected)
    rms_value, max_value, psnr_value, bad, _ = _metrics(a, e, threshold)
    pixels = a.shape[0] * a.shape[1]
    return DiffStats(
        rms=rms_value, max_abs=max_value, psnr=psnr_value, bad_fraction=bad / pixels,
        bad_pixels=bad, pixels=pixels, threshold=threshold, shape=tuple(np.shape(actual)),
        nan_actual=int(np.isnan(a).sum()), inf_actual=int(np.isinf(a).sum()),
        nan_expected=int(np.isnan(e).sum()), inf_expected=int(np.isinf(e).sum()),
    )


# -- diff images -------------------------------------------------------------------------

def signed_diff_image(a, b, gain=4.0):
    """uint8 image of 128 + gain·(a − b) per channel (vispy's convention: grey means equal).

    Same channel count as the inputs; non-finite differences come out as 128.
    """
    x, y = _pair(a, b)
    with np.errstate(invalid="ignore"):
        d = 128.0 + gain * (x - y)
    d = np.where(np.isfinite(d), d, 128.0)
    return np.clip(np.rint(d), 0, 255).astype(np.uint8)


def abs_diff_image(a, b, gain=8.0):
    """uint8 image of gain·|a − b| per channel (black means equal); non-finite → 255."""
    x, y = _pair(a, b)
    with np.errstate(invalid="ignore"):
        d = gain * np.abs(x - y)
    d = np.where(np.isnan(d), 255.0, d)
    return np.clip(np.rint(d), 0, 255).astype(np.uint8)


# "hot": black → red → yellow → white, so any visible colour means error.
_HOT_STOPS = np.array([0.0, 1 / 3, 2 / 3, 1.0])
_HOT_COLORS = np.array([[0, 0, 0], [255, 0, 0], [255, 255, 0], [255, 255, 255]], dtype=np.float64)


def heatmap(error_2d, vmax=None):
    """(H, W) error → (H, W, 3) uint8 heat map, black at 0 and white at ≥ vmax.

    vmax defaults to the largest finite error (1 if there is none). Non-finite errors are
    painted cyan (NONFINITE_COLOR), which the colour ramp never produces.
    """
    err = np.asarray(error_2d, dtype=np.float64)
    if err.ndim != 2:
        raise ValueError(f"heatmap takes an (H, W) array, got shape {err.shape}")
    finite = np.isfinite(err)
    if vmax is None:
        vmax = float(err[finite].max()) if finite.any() else 1.0
    vmax = vmax if vmax > 0 else 1.0
    t = np.clip(np.where(finite, err, 0.0) / vmax, 0.0, 1.0)
    rgb = np.stack([np.interp(t, _HOT_STOPS, _HOT_COLORS[:, c]) for c in range(3)], axis=-1)
    rgb[~finite] = NONFINITE_COLOR
    return np.clip(np.rint(rgb), 0, 255).astype(np.uint8)


def _error_map(a, e):
    """Per-pixel largest channel difference in levels; NaN where either pixel is non-finite."""
    with np.errstate(invalid="ignore"):
        err = np.abs(a - e).max(axis=2)
    err[~_finite_mask(a, e)] = np.nan
    return err


# -- PNG I/O -----------------------------------------------------------------------------

_MODES = {1: "L", 2: "LA", 3: "RGB", 4: "RGBA"}


def _to_uint8(array, nonfinite_color=None):
    image = _as_image(array, "image")
    channels = image.shape[2]
    if channels not in _MODES:
        raise ValueError(f"PNG takes 1 to 4 channels, got {channels}")
    if np.issubdtype(image.dtype, np.floating):
        bad = ~np.isfinite(image).all(axis=2)
        if bad.any() and nonfinite_color is None:
            raise ValueError(f"image holds {int(np.isnan(image).sum())} NaN and "
                             f"{int(np.isinf(image).sum())} Inf values; pass nonfinite_color "
                             "to paint them")
        with np.errstate(invalid="ignore"):
            out = np.clip(np.rint(np.where(np.isfinite(image), image, 0.0) * 255.0), 0, 255)
        out = out.astype(np.uint8)
        if bad.any():
            # grey images get white; colour images get the colour; alpha becomes opaque
            fill = np.asarray(nonfinite_color, dtype=np.uint8)[:3] if channels >= 3 else 255
            out[bad, : 3 if channels >= 3 else 1] = fill
            if channels in (2, 4):
                out[bad, -1] = 255
        return out
    if image.dtype == np.uint8:
        return image
    if image.dtype == np.bool_:
        return image.astype(np.uint8) * 255
    if image.min() < 0 or image.max() > 255:
        raise ValueError(f"{image.dtype} image has values outside 0..255; convert it to uint8 first")
    return image.astype(np.uint8)


def _atomic_write(path, write):
    """Call write(file) on a temp file beside `path`, then move it into place (glenv.atomic)."""
    from .atomic import atomic_output

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_output(path) as tmp, open(tmp, "wb") as f:
        write(f)
    return path


def png_bytes(data):
    """A PNG file's bytes for (H, W, C) uint8 or uint16, C = 1 to 4 (grey, grey+alpha, RGB,
    RGBA), every row with the Up filter. zlib and struct only: writing a frame does not wait
    for Pillow to import (glenv run's start-up)."""
    h, w, c = data.shape
    depth = {np.dtype(np.uint8): 8, np.dtype(np.uint16): 16}[data.dtype]
    rows = np.ascontiguousarray(data.astype(">u2") if depth == 16 else data).view(np.uint8).reshape(h, -1)
    up = rows.copy()
    np.subtract(rows[1:], rows[:-1], out=up[1:])  # uint8 arithmetic wraps mod 256, as PNG's
    body = np.hstack([np.full((h, 1), 2, np.uint8), up]).tobytes()  # filter type 2 (Up) per row

    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload))

    colour = {1: 0, 2: 4, 3: 2, 4: 6}[c]
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(body, 6)) + chunk(b"IEND", b""))


def save_png(path, array, *, nonfinite_color=None, atomic=True):
    """Write an (H, W[, C]) image as PNG atomically; returns the Path.

    uint8 is written as is, float as round(255·clip(x, 0, 1)). A float image holding NaN
    or Inf raises ValueError unless `nonfinite_color` (an RGB tuple) says how to paint them.
    atomic=False writes `path` directly, for callers that hold a glenv.atomic temporary.
    """
    data = _to_uint8(array, nonfinite_color)
    if not atomic:
        with open(path, "wb") as f:
            _write_png(f, data)
        return Path(path)
    return _atomic_write(path, lambda f: _write_png(f, data))


def _write_png(f, data):
    f.write(png_bytes(data))


def load_png(path):
    """Read a PNG as uint8: (H, W) for grey, (H, W, 2/3/4) for LA/RGB/RGBA; other modes → RGBA."""
    from PIL import Image

    with Image.open(path) as pil:
        if pil.mode not in ("L", "LA", "RGB", "RGBA"):
            pil = pil.convert("RGBA")
        return np.array(pil, dtype=np.uint8)


# -- the assertion -----------------------------------------------------------------------

def default_output_dir():
    """Where failure images go: $GLENV_TEST_OUTPUT, else ./test-output/."""
    return Path(os.environ.get("GLENV_TEST_OUTPUT") or "test-output")


def _default_name():
    # PYTEST_CURRENT_TEST is "tests/test_x.py::test_y[p] (call)": name the files after the test.
    current = os.environ.get("PYTEST_CURRENT_TEST")
    if not current:
        return "image"
    nodeid = current.rsplit(" ", 1)[0]
    file_part, _, test_part = nodeid.partition("::")  # a parameter id may hold "/" too
    return _safe_name(f"{Path(file_part).stem}-{test_part.replace('::', '-')}")


def _safe_name(name):
    return re.sub(r"[^A-Za-z0-9_.+-]+", "_", name).strip("._") or "image"


def _write_triplet(actual, expected, name, output_dir, diff=None):
    out = Path(output_dir) if output_dir is not None else default_output_dir()
    paths = {"expected": out / f"{name}-expected.png", "actual": out / f"{name}-actual.png"}
    save_png(paths["expected"], expected, nonfinite_color=NONFINITE_COLOR)
    save_png(paths["actual"], actual, nonfinite_color=NONFINITE_COLOR)
    if diff is not None:
        paths["diff"] = out / f"{name}-diff.png"
        save_png(paths["diff"], diff)
    return paths


def _paths_text(paths):
    return "".join(f"\n  {kind + ':':9} {path.resolve()}" for kind, path in paths.items())


def assert_images_close(actual, expected, *, rms=2.0, max_bad_fraction=0.005, threshold=8,
                        name=None, output_dir=None):
    """Fail unless `actual` matches `expected` within the tolerances; return the DiffStats.

    Passes when the RMS difference is ≤ `rms` levels, the share of pixels with a channel
    off by more than `threshold` levels is ≤ `max_bad_fraction`, and neither image holds
    NaN or Inf. On failure writes <name>-expected.png, <name>-actual.png and <name>-diff.png
    (a heat map of each pixel's largest channel difference, white at ≥ 2·threshold levels,
    cyan where a value is not finite) into `output_dir` (default: default_output_dir()) and
    raises one AssertionError naming the figures, the limits and the three files.
    """
    name = _safe_name(name) if name else _default_name()
    try:
        a, e = _pair(actual, expected)
    except ValueError as exc:
        try:
            paths = _write_triplet(actual, expected, name, output_dir)
        except ValueError as write_exc:  # e.g. 5 channels: no PNG, but the message still stands
            raise AssertionError(f"{name}: {exc} (no images written: {write_exc})") from None
        raise AssertionError(f"{name}: {exc}; images written:{_paths_text(paths)}") from None
    stats = compare(actual, expected, threshold)
    problems = []
    if stats.nonfinite:
        problems.append(stats.nonfinite_text())
    if stats.rms > rms:
        problems.append(f"RMS {stats.rms:.3f} > {rms:g}")
    if stats.bad_fraction > max_bad_fraction:
        problems.append(f"{stats.bad_fraction:.3%} of pixels off by > {threshold:g} levels "
                        f"> {max_bad_fraction:.3%} allowed")
    if not problems:
        return stats
    diff = heatmap(_error_map(a, e), vmax=max(2.0 * threshold, 1.0))
    paths = _write_triplet(actual, expected, name, output_dir, diff)
    raise AssertionError(f"images not close ({name}): {'; '.join(problems)}\n  [{stats}]"
                         f"{_paths_text(paths)}")
