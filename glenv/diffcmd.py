"""`glenv diff A B`: compare two images, or two folders of images matched by name.

    glenv diff expected.png actual.png                 # exit 1 if they differ at all
    glenv diff ref/ out/ --rms 2 --bad 0.005 -o diffs/ --json diff.json

The figures are glenv.imagediff's (RMS, max, PSNR, share of pixels with a channel off by more
than --threshold levels, all in 8-bit levels). Exit status:
  0  every pair within the budgets (no budget given: every pair identical);
  1  a budget exceeded (or, without budgets, any difference), or an image missing on one side;
  2  bad input: A or B missing, an unreadable image, images of different sizes, nothing to compare.
-o DIR writes, per pair that differs, NAME-diff.png (heat map of each pixel's largest channel
difference, white at >= 2 x threshold) and NAME-signed.png (128 + 4 x (B - A): grey is equal).
"""
from __future__ import annotations

import json
import math
import os
import sys
from dataclasses import dataclass

IMAGE_EXTS = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".ppm", ".pgm", ".tga")
OK, OVER, MISSING, BAD_INPUT = "ok", "over budget", "missing", "unreadable"


class DiffError(Exception):
    """The comparison cannot be made at all: one line, exit status 2."""


@dataclass
class PairResult:
    name: str
    status: str
    stats: object = None   # glenv.imagediff.DiffStats
    error: str = ""

    def row(self):
        out = {"name": self.name, "status": self.status}
        if self.stats is not None:
            s = self.stats
            out.update(rms=round(s.rms, 4), max=s.max_abs, psnr=None if math.isinf(s.psnr) else round(s.psnr, 3),
                       bad_fraction=s.bad_fraction, bad_pixels=s.bad_pixels, pixels=s.pixels,
                       shape=list(s.shape))
        if self.error:
            out["error"] = self.error
        return out


def _load(path):
    from .imagediff import load_png

    try:
        return load_png(path)
    except FileNotFoundError:
        raise DiffError(f"{path}: no such file") from None
    except Exception as exc:  # noqa: BLE001 - Pillow raises many kinds for a file it cannot read
        text = str(exc).strip().splitlines()
        raise DiffError(f"{path}: cannot read the image ({text[0] if text else type(exc).__name__})") from None


def _same_channels(a, b):
    """An RGB image against an RGBA one whose alpha is opaque everywhere: compare the RGB."""
    a = a[..., None] if a.ndim == 2 else a
    b = b[..., None] if b.ndim == 2 else b
    for x, y in ((a, b), (b, a)):
        if x.shape[2] == 4 and y.shape[2] == 3 and (x[..., 3] == 255).all():
            if x is a:
                return a[..., :3], b
            return a, b[..., :3]
    return a, b


def budgets_exceeded(stats, rms=None, bad=None):
    """The budgets `stats` exceeds, as text; with no budget, any difference is one."""
    problems = []
    if rms is None and bad is None:
        if stats.max_abs > 0:
            problems.append("images differ")
        return problems
    if rms is not None and stats.rms > rms:
        problems.append(f"RMS {stats.rms:.3f} > {rms:g}")
    if bad is not None and stats.bad_fraction > bad:
        problems.append(f"{stats.bad_fraction:.3%} of pixels off by > {stats.threshold:g} > {bad:.3%}")
    return problems


def _write_images(a, b, name, folder, threshold):
    from .imagediff import _error_map, _pair, heatmap, save_png, signed_diff_image

    x, y = _pair(b, a)
    safe = name.replace(os.sep, "__").replace("/", "__")
    stem = os.path.splitext(safe)[0]
    paths = [os.path.join(folder, f"{stem}-diff.png"), os.path.join(folder, f"{stem}-signed.png")]
    save_png(paths[0], heatmap(_error_map(x, y), vmax=max(2.0 * threshold, 1.0)))
    save_png(paths[1], signed_diff_image(b, a))
    return paths


def compare_files(path_a, path_b, name=None, threshold=8, rms=None, bad=None, output=None):
    """PairResult of two image files; DiffError when one is missing or unreadable."""
    from .imagediff import compare

    a, b = _same_channels(_load(path_a), _load(path_b))
    name = name or os.path.basename(path_b)
    if a.shape != b.shape:
        return PairResult(name, BAD_INPUT, error=f"sizes differ: {a.shape[1]}x{a.shape[0]}x{a.shape[2]} "
                                                  f"vs {b.shape[1]}x{b.shape[0]}x{b.shape[2]}")
    stats = compare(b, a, threshold)
    problems = budgets_exceeded(stats, rms, bad)
    result = PairResult(name, OVER if problems else OK, stats, "; ".join(problems))
    if output is not None and stats.max_abs > 0:
        _write_images(a, b, name, output, threshold)
    return result


def _images(folder):
    found = {}
    for root, _, files in os.walk(folder):
        for f in files:
            if f.lower().endswith(IMAGE_EXTS) and not f.startswith("."):
                path = os.path.join(root, f)
                found[os.path.relpath(path, folder).replace(os.sep, "/")] = path
    return found


def compare_folders(a, b, threshold=8, rms=None, bad=None, output=None):
    """PairResults of the images of folders a and b matched by relative path, sorted by name."""
    left, right = _images(a), _images(b)
    if not left and not right:
        raise DiffError(f"no images in {a} or {b}")
    results = []
    for name in sorted(set(left) | set(right)):
        if name not in right:
            results.append(PairResult(name, MISSING, error=f"missing in {b}"))
        elif name not in left:
            results.append(PairResult(name, MISSING, error=f"missing in {a}"))
        else:
            try:
                results.append(compare_files(left[name], right[name], name, threshold, rms, bad, output))
            except DiffError as exc:
                results.append(PairResult(name, BAD_INPUT, error=str(exc)))
    return results


def exit_status(results):
    if any(r.status == BAD_INPUT for r in results):
        return 2
    if any(r.status in (OVER, MISSING) for r in results):
        return 1
    return 0


def _fmt(value, spec):
    return "-" if value is None else format(value, spec)


def print_table(results, stream):
    width = max([len(r.name) for r in results] + [4])
    stream.write(f"{'name':<{width}}  {'RMS':>8} {'max':>5} {'PSNR dB':>8} {'over':>8}  status\n")
    for r in results:
        s = r.stats
        psnr = None if s is None else ("inf" if math.isinf(s.psnr) else f"{s.psnr:.1f}")
        stream.write(f"{r.name:<{width}}  {_fmt(s and s.rms, '8.3f') if s else '-':>8} "
                     f"{_fmt(s.max_abs, '5.0f') if s else '-':>5} {psnr or '-':>8} "
                     f"{format(s.bad_fraction, '.3%') if s else '-':>8}  {r.status}"
                     f"{': ' + r.error if r.error else ''}\n")


def add_parser(subparsers):
    p = subparsers.add_parser(
        "diff", help="compare two images or two folders of images (RMS, max, PSNR, share over a threshold)",
        description="Compare image A with image B, or the images of folder A with those of folder B "
                    "matched by relative path. Exit status 0: within the budgets (no budget: identical); "
                    "1: a budget exceeded, any difference without budgets, or an image missing on one "
                    "side; 2: bad input (missing or unreadable file, sizes differ).")
    p.add_argument("a", metavar="A", help="the expected image or folder")
    p.add_argument("b", metavar="B", help="the actual image or folder")
    p.add_argument("--rms", type=float, default=None, help="RMS budget in 8-bit levels (e.g. 2)")
    p.add_argument("--bad", type=float, default=None,
                   help="budget for the share of pixels off by more than --threshold (e.g. 0.005)")
    p.add_argument("--threshold", type=float, default=8.0, help="levels a pixel may be off before it counts (default 8)")
    p.add_argument("-o", "--output", metavar="DIR", default=None,
                   help="write NAME-diff.png (heat map) and NAME-signed.png for each pair that differs")
    p.add_argument("--json", metavar="F.json", default=None, help="write every pair's figures as JSON")
    p.set_defaults(handler=main)
    return p


def _check_args(args):
    for name in ("rms", "bad"):
        value = getattr(args, name)
        if value is not None and not (value >= 0 and math.isfinite(value)):
            raise DiffError(f"--{name} must be a number >= 0, got {value}")
    if args.bad is not None and args.bad > 1:
        raise DiffError(f"--bad is a share of pixels between 0 and 1 (0.005 is 0.5%), got {args.bad}")
    if not (args.threshold >= 0 and math.isfinite(args.threshold)):
        raise DiffError(f"--threshold must be a number >= 0, got {args.threshold}")
    for path in (args.a, args.b):
        if not os.path.exists(path):
            raise DiffError(f"{path}: no such file or folder")
    if os.path.isdir(args.a) != os.path.isdir(args.b):
        raise DiffError(f"compare a file with a file or a folder with a folder ({args.a} and {args.b})")
    if args.json and not os.path.isdir(os.path.dirname(os.path.abspath(args.json))):
        raise DiffError(f"--json {args.json}: folder {os.path.dirname(os.path.abspath(args.json))} does not exist")
    if args.output:
        try:
            os.makedirs(args.output, exist_ok=True)
        except OSError as exc:
            raise DiffError(f"-o {args.output}: {exc.strerror or exc}") from None


def main(args, stream=None):
    from .atomic import atomic_output

    stream = stream or sys.stdout
    try:
        _check_args(args)
        if os.path.isdir(args.a):
            results = compare_folders(args.a, args.b, args.threshold, args.rms, args.bad, args.output)
        else:
            results = [compare_files(args.a, args.b, os.path.basename(args.b), args.threshold, args.rms,
                                     args.bad, args.output)]
    except DiffError as exc:
        print(f"glenv diff: {exc}", file=sys.stderr)
        return 2
    code = exit_status(results)
    if len(results) == 1 and not os.path.isdir(args.a):
        r = results[0]
        text = str(r.stats) if r.stats is not None else r.error
        stream.write(f"{args.a} vs {args.b}: {text}\n")
        if r.stats is not None and r.error:
            stream.write(f"glenv diff: {r.error}\n")
    else:
        print_table(results, stream)
        counts = {status: sum(r.status == status for r in results) for status in (OK, OVER, MISSING, BAD_INPUT)}
        stream.write(f"{len(results)} image(s): " + ", ".join(f"{n} {s}" for s, n in counts.items() if n) + "\n")
    if args.json:
        report = {"a": args.a, "b": args.b, "threshold": args.threshold, "rms_budget": args.rms,
                  "bad_budget": args.bad, "exit_status": code, "pairs": [r.row() for r in results]}
        with atomic_output(args.json) as tmp:
            with open(tmp, "w", encoding="utf-8") as f:
                json.dump(report, f, indent=1)
    return code
