"""Start-up: what `glenv run` and `import glenv.gl` load (no timings: benchmarks/bench_startup.py
measures them). A module a run never needs must not load at start, nor Pillow for the PNG."""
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
