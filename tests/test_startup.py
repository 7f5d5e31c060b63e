"""Start-up: what `glenv run` and `import glenv.gl` load (no timings: benchmarks/bench_startup.py
measures them). A module a run never needs must not load at start, nor Pillow for the PNG."""
import ast
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
PROGRAM = ROOT / "benchmarks" / "programs" / "pyramid_cube.py"
HEAVY = ("glenv.render", "glenv.envmap", "glenv.bench", "glenv.reference", "glenv.mipmaps", "PIL")


def _among(loaded, names):
    return sorted(m for m in loaded if any(m == name or m.startswith(name + ".") for name in names))


def _loaded_after(code, *args):
    done = subprocess.run([sys.executable, "-c", code, *map(str, args)], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)
    assert done.returncode == 0, done.stderr
    return set(done.stdout.split())


def test_glenv_run_loads_neither_other_commands_nor_pillow(tmp_path):
    out = tmp_path / "frame.png"
    loaded = _loaded_after("import sys; from glenv import cli; status = cli.main(['run', sys.argv[1], '--frames', '1', "
                           "'--size', '32x24', '-o', sys.argv[2]]); print(*sys.modules) if status == 0 else sys.exit(status)",
                           PROGRAM, out)
    assert "glenv.gl" in loaded and "glenv.runner" in loaded
    assert not _among(loaded, HEAVY + ("numpy.random",))  # seeded when a program loads it
    from glenv.imagediff import load_png

    frame = load_png(out)  # the built-in PNG writer's file, read back by Pillow
    assert frame.shape == (24, 32, 4) and frame[..., :3].any()


def test_numpy_random_is_seeded_when_the_program_first_loads_it(tmp_path):
    program = tmp_path / "draws_random.py"
    program.write_text("import sys\nfrom numpy.random import rand\nprint(repr(rand()))\n"
                       "from OpenGL.GLUT import *\nglutInit(sys.argv); glutCreateWindow(b'r')\n"
                       "glutDisplayFunc(lambda: None); glutMainLoop()\n")
    out = subprocess.run([sys.executable, "-m", "glenv.cli", "run", str(program), "--seed", "7", "-o",
                          str(tmp_path / "r.png")], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert out.returncode == 0, out.stderr
    np.random.seed(7)
    assert float(out.stdout.split()[0]) == np.random.rand()


def test_import_glenv_gl_loads_no_gl_library_or_renderer():
    loaded = _loaded_after("import sys, glenv.gl; print(*sys.modules)")
    assert not _among(loaded, ("moderngl", "glcontext", "glenv.renderer") + HEAVY)


def test_import_glenv_gl_loads_no_numpy():
    for code, module in (("import glenv.gl", "glenv._lazy"), ("from glenv.gl import *", "glenv.gl.immediate"),
                         ("import glenv", "glenv"), ("import glenv; glenv.Context", "glenv.context")):
        loaded = _loaded_after(f"import sys; {code}; print(*sys.modules)")
        assert module in loaded and not _among(loaded, ("numpy",)), code
    loaded = _loaded_after("from glenv.gl import *; print(*dir())")
    assert "glVertex3f" in loaded and "np" not in loaded  # PyOpenGL's GL exports no numpy either


def test_numpy_loads_on_first_draw_and_no_proxy_remains():
    code = """
import sys
import glenv
from glenv import _lazy
from glenv.gl import *
assert "numpy" not in sys.modules
with glenv.Context(8, 8) as ctx:
    glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_QUADS); glColor3f(1, 0, 0)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex2f(x, y)
    glEnd()
    pixel = glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE)
numpy = sys.modules["numpy"]
held = [name for name, module in list(sys.modules.items()) if vars(module).get("np") is _lazy._PROXY]
wrong = [name for name in _lazy.registered() if sys.modules[name].np is not numpy]
print(repr((list(bytes(pixel)), len(_lazy.registered()), held, wrong)))
"""
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert done.returncode == 0, done.stderr
    pixel, registered, held, wrong = ast.literal_eval(done.stdout)
    assert pixel == [255, 0, 0, 255]
    assert registered >= 20 and held == [] and wrong == []


def test_numpy_already_loaded_is_bound_directly():
    loaded = _loaded_after("import numpy, glenv.gl.immediate as m; print(m.np is numpy)")
    assert loaded == {"True"}


def test_two_threads_racing_for_numpy_import_it_once():
    # a finder that counts numpy's imports and slows the first, so the second thread arrives mid-import
    code = """
import importlib.abc, sys, threading, time, types
from glenv._lazy import lazy_numpy
finds = []
class Slow(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name == "numpy":
            finds.append(name)
            time.sleep(0.3)
sys.meta_path.insert(0, Slow())
racer = sys.modules["racer"] = types.ModuleType("racer")
racer.np = proxy = lazy_numpy("racer")
start, got = threading.Barrier(2), []
def first_use():
    start.wait()
    got.append(proxy.ndarray)
threads = [threading.Thread(target=first_use) for _ in range(2)]
for t in threads: t.start()
for t in threads: t.join()
import numpy
print(len(finds), len(got), all(g is numpy.ndarray for g in got), racer.np is numpy)
"""
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["1", "2", "True", "True"]


def test_help_still_lists_every_command():
    done = subprocess.run([sys.executable, "-m", "glenv.cli", "--help"], capture_output=True, text=True, cwd=ROOT,
                          timeout=60)
    for command in ("render", "run", "convert", "bench", "info"):
        assert f"    {command}" in done.stdout


def test_png_writer_round_trips_every_channel_count_and_depth(tmp_path):
    from PIL import Image

    from glenv.imagediff import png_bytes

    rng = np.random.default_rng(0)
    for channels in (1, 2, 3, 4):
        for dtype, high in ((np.uint8, 256), (np.uint16, 65536)):
            data = rng.integers(0, high, (7, 5, channels)).astype(dtype)
            path = tmp_path / f"{channels}-{dtype.__name__}.png"
            path.write_bytes(png_bytes(data))
            with Image.open(path) as image:
                image.load()
                back = np.asarray(image)
            if dtype == np.uint16 and channels > 1:
                continue  # Pillow reads 16-bit colour as 8 bits; glenv.envmap.files.read_png16 reads it
            np.testing.assert_array_equal(back.reshape(data.shape), data)
