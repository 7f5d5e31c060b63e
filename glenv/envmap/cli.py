"""`glenv convert`: environment-map conversion from the command line.

glenv/cli.py registers it with add_parser(subparsers) and calls run(args);
`python -m glenv.envmap.cli IN OUT --to cube` is the same command.
"""
import argparse
import os
import sys
import time

from ..errors import ContextError
from . import layout as L
from . import params as P
from .envmap import SINGLE_IMAGE, default_size, detect_layout, load
from .files import TONEMAPS, EnvMapError, MissingExtraError, read_image
from .sampling import FILTERS

LAYOUTS = SINGLE_IMAGE + ("cube",) + L.CUBE_LAYOUTS[:5]
PROGRESS_MIN_TEXELS = 1 << 20  # show the bar when the output has at least this many texels


def add_arguments(p):
    p.add_argument("input", metavar="IN", help="image file, six-face folder or '{face}' pattern")
    p.add_argument("output", metavar="OUT", nargs="?", help="output file, folder or '{face}' pattern")
    p.add_argument("--info", action="store_true", help="print layout, size, dtype and range of IN, then exit")
    p.add_argument("--from", dest="src", metavar="LAYOUT", help=f"input layout (default: from the shape); {', '.join(LAYOUTS)}")
    p.add_argument("--to", dest="dst", metavar="LAYOUT", help="output layout (same names)")
    p.add_argument("--size", type=int, help="output face height in texels (default: keep the texel density)")
    p.add_argument("--filter", default="bilinear", help=f"{', '.join(FILTERS)} (default bilinear)")
    p.add_argument("--samples", type=int, default=4, help="k for --filter supersampled: k*k samples per texel")
    p.add_argument("--jitter", action="store_true", help="jittered instead of stratified supersamples")
    p.add_argument("--bits", type=int, choices=(8, 16), help="png/tif output depth (default: the input's, else 8)")
    p.add_argument("--tonemap", choices=TONEMAPS, help="tone-map float data for 8/16-bit output (named operator)")
    p.add_argument("--face-names", default="posx", choices=tuple(L.FACE_NAME_SETS), help="six-file output naming")
    p.add_argument("--flip-x", action="store_true", help="input cube faces are mirrored in x (some tools)")
    p.add_argument("--flip-y", action="store_true", help="input cube faces are mirrored in y")
    p.add_argument("--view", metavar="X,Y,Z", help="viewing direction of a sphere/mirrorball/angular "
                   "output (default 0,0,-1: eye space)")
    p.add_argument("--device", default="gpu", choices=("gpu", "cpu"), help="gpu (moderngl) or the float64 cpu path")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


def add_parser(subparsers):
    p = subparsers.add_parser("convert", help="convert environment maps between layouts",
                              description="Convert environment maps between parameterizations and layouts.")
    add_arguments(p)
    p.set_defaults(func=run)
    return p


class Progress:
    """A one-line text bar on stderr, redrawn in place."""

    def __init__(self, label, enabled, stream=None):
        self.label, self.enabled, self.stream, self.t0 = label, enabled, stream, time.time()

    def __call__(self, done, total):
        if not self.enabled:
            return
        stream = self.stream or sys.stderr  # looked up late: tests and callers redirect it
        n = int(24 * done / total)
        stream.write(f"\r{self.label} [{'#' * n}{'.' * (24 - n)}] {done}/{total} {time.time() - self.t0:.1f}s")
        if done == total:
            stream.write("\n")
        stream.flush()


def info_lines(path):
    if os.path.isdir(path) or "{face}" in path:
        env = load(path)
        return [f"{path}: cube map, six files ({', '.join(os.path.basename(f) for f in env.info['files'])})",
                *_stats(env.data, env.info)]
    image, meta = read_image(path)
    h, w, c = image.shape
    guess = detect_layout(h, w)
    if guess is None:
        guess = ("1:1, one of sphere, mirrorball, angular, octahedral (name it with --from)" if w == h
                 else "unknown (no layout has this shape)")
    return [f"{path}: {w}x{h}, {c} channel{'s' if c > 1 else ''}, {meta['format']} "
            f"{'float' if meta['float'] else 'uint'}{meta['bits']}",
            f"  layout: {guess}", *_stats(image, meta)]


def _stats(data, meta):
    flat = data.reshape(-1, data.shape[-1])
    ranges = ", ".join(f"[{lo:.6g}, {hi:.6g}]" for lo, hi in zip(flat.min(0), flat.max(0)))
    return [f"  in memory: float32 {'x'.join(map(str, data.shape))}", f"  range per channel: {ranges}"]


def _target(dst, output):
    """(parameterization, output layout) for --to."""
    dst = L.layout_name(dst)
    if dst in L.GRID or dst == "faces":
        return P.get("cube"), dst
    if dst == "cube":
        return P.get("cube"), "faces" if ("{face}" in output or os.path.isdir(output)) else "cross-h"
    return P.get(dst), None


def _with_view(param, text):
    if param.name not in ("sphere", "mirrorball", "angular"):
        raise EnvMapError(f"--view applies to sphere, mirrorball and angular outputs, not {param.name}")
    try:
        forward = [float(v) for v in text.split(",")]
    except ValueError:
        forward = []
    if len(forward) != 3 or not any(forward):
        raise EnvMapError(f"--view needs three numbers X,Y,Z, not all 0; got {text!r}")
    up = (0.0, 0.0, 1.0) if abs(forward[1]) > 0.99 * max(abs(v) for v in forward) else (0.0, 1.0, 0.0)
    return type(param)(rotation=P.look_rotation(forward, up))


def run(args):
    """Run `glenv convert` from parsed arguments; 0 on success, 2 on bad input (one stderr line)."""
    try:
        if args.info:
            for line in info_lines(args.input):
                print(line)
            return 0
        if not args.output or not args.dst:
            raise EnvMapError("need IN OUT --to LAYOUT (or --info IN)")
        if os.path.abspath(args.input) == os.path.abspath(args.output):
            raise EnvMapError(f"{args.output}: output would overwrite the input")
        src_layout = L.layout_name(args.src) if args.src else None
        if src_layout and src_layout not in LAYOUTS:
            raise EnvMapError(f"unknown --from {args.src!r}; choose one of {', '.join(LAYOUTS)}")
        quiet = args.quiet
        env = load(args.input, src_layout, args.flip_x, args.flip_y,
                   progress=Progress(f"reading {os.path.basename(args.input.rstrip(os.sep))}", not quiet))
        to, out_layout = _target(args.dst, args.output)
        if args.view:
            to = _with_view(to, args.view)
        size = args.size or default_size(env, to)
        h, w = to.face_shape(size)
        label = f"{os.path.basename(args.input)} -> {os.path.basename(args.output)}"
        big = max(to.faces * h * w, env.data[..., 0].size) >= PROGRESS_MIN_TEXELS
        progress = Progress(label, big and not quiet)
        out = env.convert(to, size=size, filter=args.filter, samples=args.samples, jitter=args.jitter,
                          device=args.device, progress=progress)
        bits = args.bits
        ext = os.path.splitext(args.output)[1].lower() or ".png"  # a folder gets .png faces
        if bits is None and env.info.get("bits") == 16 and ext in (".png", ".tif", ".tiff"):
            bits = 16  # keep a 16-bit input's depth where the output format can hold it
        out.save(args.output, layout=out_layout, bits=bits, tonemap=args.tonemap, face_names=args.face_names,
                 progress=Progress(f"writing {os.path.basename(args.output)}", not quiet))
        return 0
    except (ValueError, MissingExtraError, OSError, ContextError) as e:  # EnvMapError is a ValueError
        print(f"glenv convert: error: {e}", file=sys.stderr)
        return 2


def main(argv=None):
    parser = add_arguments(argparse.ArgumentParser(prog="glenv convert",
                                                   description="Convert environment maps between layouts."))
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
