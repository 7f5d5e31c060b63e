"""Start-up, whole processes: glenv against PyOpenGL on Mesa, alternating, medians.

Two comparisons, each side a fresh Python process, the sides alternating round by round so
that other load on the machine slows both alike:

  import   `python -c "import glenv.gl"` against `python -c "import OpenGL.GL"`
  run      `glenv run PROGRAM --frames 1 --size 320x240 -o out.png` against the same program
           under PyOpenGL in a real freeglut window on Mesa (llvmpipe, GLX on a private Xvfb):
           glutMainLoop runs freeglut's own events until the first display callback has
           returned, then the frame is read back and written as a PNG (Pillow), as glenv does.

Wall time is perf_counter around the process; CPU time is the child's user + system time
(llvmpipe's threads included). --cold gives every process an empty Mesa shader cache
(MESA_SHADER_CACHE_DIR); the default uses the warm one in ~/.cache, as a user's second run.

    python benchmarks/bench_startup.py [--rounds 11] [--cold] [--program benchmarks/programs/pyramid_cube.py]
"""
import argparse
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_PROGRAM = os.path.join(ROOT, "benchmarks", "programs", "pyramid_cube.py")

# The Mesa side: the program unmodified, its glutMainLoop replaced by freeglut's event loop
# until one frame is displayed, then glReadPixels and a PNG.
MESA_CHILD = r"""
import runpy, sys
import OpenGL.GL as GL
import OpenGL.GLUT as GLUT
program, out = sys.argv[1], sys.argv[2]
shown = []
register = GLUT.glutDisplayFunc
def glutDisplayFunc(callback):
    def display():
        callback()
        shown.append(True)
    GLUT._bench_display = display  # kept alive: freeglut holds only a C pointer
    register(display)
def glutMainLoop():
    while not shown:
        GLUT.glutMainLoopEvent()
    GL.glFinish()
    GL.glReadBuffer(GL.GL_FRONT)
    w, h = GLUT.glutGet(GLUT.GLUT_WINDOW_WIDTH), GLUT.glutGet(GLUT.GLUT_WINDOW_HEIGHT)
    data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    from PIL import Image
    Image.frombytes("RGBA", (w, h), data).transpose(Image.FLIP_TOP_BOTTOM).save(out)
    sys.exit(0)
GLUT.glutDisplayFunc, GLUT.glutMainLoop = glutDisplayFunc, glutMainLoop
sys.argv = [program]
runpy.run_path(program, run_name="__main__")
"""


def start_xvfb():
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        raise SystemExit("bench_startup: Xvfb is not installed (apt-get install xvfb)")
    read_fd, write_fd = os.pipe()
    server = subprocess.Popen([xvfb, "-displayfd", str(write_fd), "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                              pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    with os.fdopen(read_fd) as pipe:
        display = pipe.readline().strip()
    if not display:
        server.kill()
        raise SystemExit("bench_startup: Xvfb did not start")
    return server, ":" + display


def timed_process(argv, env, cold, bytecode=True):
    """(wall s, CPU s) of one process; it must exit 0."""
    env = dict(env)
    if bytecode:
        # Bytecode as an installed package has it (pip compiles it): the uncounted first round
        # writes __pycache__ for a source tree where PYTHONDONTWRITEBYTECODE would recompile
        # every module in every process.
        env.pop("PYTHONDONTWRITEBYTECODE", None)
    else:
        env["PYTHONDONTWRITEBYTECODE"] = "1"
    cache = tempfile.mkdtemp(prefix="glenv-bench-cache-") if cold else None
    if cache:
        env["MESA_SHADER_CACHE_DIR"] = cache
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    # A neutral folder: `python -c` and `-m` put the working directory first on sys.path.
    proc = subprocess.run(argv, env=env, cwd=tempfile.gettempdir(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if cache:
        shutil.rmtree(cache, ignore_errors=True)
    if proc.returncode != 0:
        raise SystemExit(f"bench_startup: {' '.join(argv)} exited {proc.returncode}:\n{proc.stderr[-2000:]}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def compare(name, sides, rounds, cold, bytecode=True):
    """Run the sides ({label: (argv, env)}, the PyOpenGL one last) in turn, rotating the order
    each round; print each side's medians and its ratio to the last side."""
    times = {label: [] for label in sides}
    labels = list(sides)
    for index in range(rounds + 1):
        shift = index % len(labels)
        for label in labels[shift:] + labels[:shift]:
            result = timed_process(*sides[label], cold, bytecode)
            if index:  # round 0 warms the page cache and Mesa's shader cache; not counted
                times[label].append(result)
    med = {label: (statistics.median(t[0] for t in runs), statistics.median(t[1] for t in runs))
           for label, runs in times.items()}
    other = med[labels[-1]]
    for label in labels:
        wall, cpu = med[label]
        ratio = "" if label == labels[-1] else f" | {wall / other[0]:.2f}x wall, {cpu / other[1]:.2f}x CPU of {labels[-1]}"
        print(f"{name:7s} {label:22s} {wall * 1e3:6.0f} ms wall {cpu * 1e3:6.0f} ms CPU{ratio}", flush=True)
    return med


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=11, help="counted rounds per comparison (default 11)")
    ap.add_argument("--cold", action="store_true", help="an empty Mesa shader cache for every process")
    ap.add_argument("--program", default=DEFAULT_PROGRAM)
    ap.add_argument("--only", choices=("import", "run"), help="one comparison only")
    ap.add_argument("--no-bytecode", action="store_true",
                    help="PYTHONDONTWRITEBYTECODE=1: a source tree without __pycache__ compiles every "
                         "module in every process (site-packages keeps its bytecode)")
    ap.add_argument("--baseline", metavar="DIR",
                    help="also time the glenv of another source tree (e.g. `git archive` of an older commit)")
    args = ap.parse_args(argv)
    args.program = os.path.abspath(args.program)
    roots = {"glenv": ROOT}
    if args.baseline:
        roots = {f"glenv {os.path.basename(os.path.abspath(args.baseline))}": os.path.abspath(args.baseline), **roots}

    def glenv_env(root):
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [root, env.get("PYTHONPATH")]))
        return env

    if args.no_bytecode:  # PYTHONDONTWRITEBYTECODE stops writing, not reading: drop what is there
        for root in roots.values():
            for cache in Path(root, "glenv").rglob("__pycache__"):
                shutil.rmtree(cache)
    env = dict(os.environ)
    out = os.path.join(tempfile.mkdtemp(prefix="glenv-bench-startup-"), "frame.png")
    print(f"machine: {platform.node()} {platform.machine()}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}, "
          f"{time.strftime('%Y-%m-%d %H:%M')}; median of {args.rounds} alternating rounds; "
          f"Mesa shader cache {'cold (empty per process)' if args.cold else 'warm'}; "
          f"{'no bytecode for source trees' if args.no_bytecode else 'bytecode cached'}")
    if args.only in (None, "import"):
        sides = {label: ([sys.executable, "-c", "import glenv.gl"], glenv_env(root)) for label, root in roots.items()}
        sides["PyOpenGL"] = ([sys.executable, "-c", "import OpenGL.GL"], env)
        compare("import", sides, args.rounds, args.cold, not args.no_bytecode)
    if args.only in (None, "run"):
        server, display = start_xvfb()
        try:
            sides = {label: ([sys.executable, "-m", "glenv.cli", "run", args.program, "--frames", "1",
                              "--size", "320x240", "-o", out], glenv_env(root)) for label, root in roots.items()}
            sides["PyOpenGL+freeglut"] = ([sys.executable, "-c", MESA_CHILD, args.program, out], dict(env, DISPLAY=display))
            compare("run", sides, args.rounds, args.cold, not args.no_bytecode)
        finally:
            server.terminate()
            server.wait(timeout=10)
    shutil.rmtree(os.path.dirname(out), ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
