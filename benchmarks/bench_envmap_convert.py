"""Lat-long 4096x2048 -> cube 6x1024^2 -> lat-long, glenv (GPU path) against py360convert.

Both get the same float32 input (a smooth analytic environment), both use bilinear filtering;
errors are RMS against the input after the round trip (convention-free) and, for glenv, of the
cube against the exact analytic values. Timings are the best of --repeat warm runs (context
creation and shader compilation excluded, reported separately).

    python benchmarks/bench_envmap_convert.py [--width 4096] [--face 1024] [--repeat 3]
"""
import argparse
import os
import platform
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from glenv.envmap import EnvMap, evaluate  # noqa: E402
from glenv.envmap.accuracy import analytic_env  # noqa: E402


def best_of(n, fn):
    times, result = [], None
    for _ in range(n):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    return min(times), result


def rms(a, b):
    return float(np.sqrt(np.mean((np.asarray(a, np.float64) - np.asarray(b, np.float64)) ** 2)))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--width", type=int, default=4096)
    ap.add_argument("--face", type=int, default=1024)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    h, w, n = args.width // 2, args.width, args.face

    latlong = evaluate(analytic_env, "latlong", h).astype(np.float32)  # (1, h, w, 3)
    exact_cube = evaluate(analytic_env, "cube", n)
    env = EnvMap(latlong, "latlong")

    t = time.perf_counter()
    env.convert("cube", size=8)  # context + program compilation
    setup = time.perf_counter() - t
    try:
        import py360convert
    except ImportError:
        py360convert = None
        print("py360convert not installed (pip install py360convert): glenv timings only")
    image = latlong[0]

    def glenv_round_trip():
        cube = env.convert("cube", size=n, filter="bilinear")
        return cube, cube.convert("latlong", size=h, filter="bilinear")

    def p360_round_trip():
        faces = py360convert.e2c(image, face_w=n, mode="bilinear", cube_format="list")
        return py360convert.c2e(faces, h, w, mode="bilinear", cube_format="list")

    # Interleaved, best of each: other load on the machine slows both alike.
    # CPU seconds (this process, llvmpipe's threads included) are reported too: they do not
    # depend on what else the machine runs.
    t_glenv, t_p360, c_glenv, c_p360 = [], [], [], []
    for _ in range(args.repeat):
        t, c = time.perf_counter(), time.process_time()
        cube, back = glenv_round_trip()
        t_glenv.append(time.perf_counter() - t)
        c_glenv.append(time.process_time() - c)
        if py360convert:
            t, c = time.perf_counter(), time.process_time()
            p_back = p360_round_trip()
            t_p360.append(time.perf_counter() - t)
            c_p360.append(time.process_time() - c)
    print(f"machine: {platform.node()} {platform.machine()} {platform.processor() or ''}, {os.cpu_count()} cores, "
          f"load {os.getloadavg()[0]:.1f}, {time.strftime('%Y-%m-%d %H:%M')}")
    print(f"input: lat-long {w}x{h} float32 RGB; cube faces {n}^2; bilinear both ways")
    print(f"glenv    round trip {min(t_glenv):.3f} s wall, {min(c_glenv):.3f} s CPU "
          f"(first-call setup {setup:.2f} s, not included)")
    print(f"glenv    RMS cube vs exact {rms(cube.data, exact_cube):.2e}, round trip vs input {rms(back.data, latlong):.2e}")
    if not py360convert:
        return 0
    err_glenv, err_p360 = rms(back.data[0], image), rms(p_back, image)
    print(f"py360    round trip {min(t_p360):.3f} s wall, {min(c_p360):.3f} s CPU, "
          f"RMS round trip vs input {err_p360:.2e}")
    ratios = sorted(p / g for p, g in zip(t_p360, t_glenv))
    print(f"speed-up {min(t_p360) / min(t_glenv):.1f}x wall (best vs best; per-round median "
          f"{ratios[len(ratios) // 2]:.1f}x), {min(c_p360) / min(c_glenv):.1f}x CPU time "
          f"at {'equal or lower' if err_glenv <= err_p360 else 'HIGHER'} error ({err_glenv:.2e} vs {err_p360:.2e})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
