"""glenv's core against Mesa's own compatibility pipeline (PyOpenGL), side by side.

    python benchmarks/bench_core.py            # 5 rounds, both benchmarks
    python benchmarks/bench_core.py --rounds 9 --only sphere

(a) sphere: a 16,384-triangle lit sphere (QUAD_STRIPs, glNormal3f + glVertex3f) compiled into
    a display list once, then per frame glClear + glCallList + glFinish at 512x512. Median
    frame time; goal: glenv <= 1.0x Mesa's.
(b) immediate: glBegin(GL_TRIANGLES), 30,000 glNormal3f + glVertex3f pairs, glEnd, glFinish,
    six timed attempts per process. Pairs per second; goal: glenv >= 2x PyOpenGL-on-Mesa (PyOpenGL's default settings, i.e.
    ERROR_CHECKING on; PyOpenGL skips the check between glBegin and glEnd anyway).

Each measurement runs in its own process (two GL libraries must not share one); glenv and
Mesa alternate, the order flipping every round. Printed per metric: the ratio of the medians
over rounds and the median of per-round ratios (neighbours in time, so slow load changes
cancel). Metrics: wall clock (median frame / attempt), CPU time of all threads (llvmpipe's
rasterizer threads included; steadier on a shared machine), and the best frame / attempt
(least disturbed by other processes, as timeit recommends).
"""
import argparse
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import time

SIZE = 512
SLICES, STACKS = 128, 64  # 2 * 128 * 64 = 16,384 triangles
PAIRS = 30_000
FRAMES = 60


def _sphere(gl):
    for j in range(STACKS):
        t0 = math.pi * j / STACKS - math.pi / 2
        t1 = t0 + math.pi / STACKS
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(SLICES + 1):
            p = 2 * math.pi * i / SLICES
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(x, y, z)
        gl.glEnd()


def _setup(gl):
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)


def bench_sphere(gl):
    _setup(gl)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    _sphere(gl)
    gl.glEndList()
    times, cpu = [], []
    for frame in range(FRAMES + 5):
        start, start_cpu = time.perf_counter(), time.process_time()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glCallList(lst)
        gl.glFinish()
        if frame >= 5:  # warm-up: program compilation, buffer upload
            times.append(time.perf_counter() - start)
            cpu.append(time.process_time() - start_cpu)  # all threads, llvmpipe's included
    pixels = gl.glReadPixels(0, 0, SIZE, SIZE, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    lit = sum(1 for i in range(0, len(pixels), 4) if pixels[i]) / (SIZE * SIZE)  # the sphere was drawn
    return {"frame_ms": statistics.median(times) * 1e3, "cpu_ms": statistics.median(cpu) * 1e3,
            "best_ms": min(times) * 1e3, "covered": lit}


def bench_immediate(gl):
    _setup(gl)
    normal, vertex = gl.glNormal3f, gl.glVertex3f
    rates, cpu_rates = [], []
    for attempt in range(7):
        start, start_cpu = time.perf_counter(), time.process_time()
        gl.glBegin(gl.GL_TRIANGLES)
        for i in range(PAIRS):
            normal(0.0, 0.0, 1.0)
            vertex(i * 1e-5, (i % 3) * 0.01, 0.0)
        gl.glEnd()
        gl.glFinish()
        if attempt:
            rates.append(PAIRS / (time.perf_counter() - start))
            cpu_rates.append(PAIRS / max(time.process_time() - start_cpu, 1e-9))
    return {"pairs_per_s": statistics.median(rates), "cpu_pairs_per_s": statistics.median(cpu_rates),
            "best_pairs_per_s": max(rates)}


BENCHES = {"sphere": bench_sphere, "immediate": bench_immediate}


def worker(side, bench):
    if side == "mesa":
        os.environ["PYOPENGL_PLATFORM"] = "egl"
        os.environ["EGL_PLATFORM"] = "surfaceless"
        from OpenGL import GL as gl

        from glenv.oracle import _EglPbuffer

        egl = _EglPbuffer()
        egl.fresh_context(SIZE, SIZE)
        renderer = gl.glGetString(gl.GL_RENDERER).decode()
    else:
        import glenv
        from glenv import gl

        ctx = glenv.Context(SIZE, SIZE)
        renderer = ctx.mgl.info["GL_RENDERER"]
    result = BENCHES[bench](gl)
    result["renderer"] = renderer
    print(json.dumps(result))


def run_worker(side, bench):
    out = subprocess.run([sys.executable, __file__, "--worker", side, bench], capture_output=True, text=True,
                         timeout=300)
    if out.returncode != 0:
        raise RuntimeError(f"{side} {bench} worker failed:\n{out.stderr}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--only", choices=list(BENCHES))
    parser.add_argument("--worker", nargs=2, metavar=("SIDE", "BENCH"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker(*args.worker)
        return 0
    benches = [args.only] if args.only else list(BENCHES)
    print(f"{time.strftime('%Y-%m-%d %H:%M')}  {platform.node()}  {os.cpu_count()} CPUs  python {platform.python_version()}")
    for bench in benches:
        results = {"glenv": [], "mesa": []}
        for round_ in range(args.rounds):
            order = ("glenv", "mesa") if round_ % 2 == 0 else ("mesa", "glenv")
            for side in order:
                results[side].append(run_worker(side, bench))
        renderer = results["mesa"][0]["renderer"]
        keys = ("frame_ms", "cpu_ms", "best_ms") if bench == "sphere" else (
            "pairs_per_s", "cpu_pairs_per_s", "best_pairs_per_s")
        for key in keys:
            med = {side: statistics.median(r[key] for r in rs) for side, rs in results.items()}
            for side in ("glenv", "mesa"):
                values = ", ".join(f"{r[key]:.3g}" for r in results[side])
                print(f"  {bench:9s} {side:5s} median {med[side]:.4g} {key}  [{values}]")
            ratio = med["glenv"] / med["mesa"]
            # each round's glenv and Mesa runs are neighbours in time: their ratio cancels slow
            # changes in machine load, so the median of per-round ratios is the steadier figure
            paired = statistics.median(g[key] / m[key] for g, m in zip(results["glenv"], results["mesa"]))
            print(f"  {bench:9s} median of per-round ratios {paired:.2f}x ({key})")
            clock = {"frame_ms": "wall clock, median frame", "pairs_per_s": "wall clock, median attempt",
                     "cpu_ms": "CPU time of all threads", "cpu_pairs_per_s": "CPU time of all threads",
                     "best_ms": "wall clock, best frame", "best_pairs_per_s": "wall clock, best attempt"}[key]
            if bench == "sphere":
                print(f"  sphere: glenv frame time = {ratio:.2f}x Mesa's ({clock}; {renderer}; goal <= 1.0x)")
            else:
                print(f"  immediate: glenv pairs/s = {ratio:.2f}x PyOpenGL-on-Mesa's ({clock}; goal >= 2x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
