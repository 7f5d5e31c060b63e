"""Regenerate docs/gallery/*.png, the images the README shows, from the nine demos.

    python demos/make_gallery.py            # all of them, and glenv-render.png (`glenv render`)
    python demos/make_gallery.py 3 7        # only demos 3 and 7 (0 is the default render)

Demo 7 needs scikit-image (the `demos` extra: pip install 'glenv[demos]'); without it that
image is skipped with a message and the others are still written. Each image is written
atomically, so an interrupted run leaves the previous image in place.
"""
import importlib
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

DEMOS = {
    0: "make_gallery",  # the README's first command, `glenv render`: render_default() below
    1: "demo1_texture_vs_envmap",
    2: "demo2_two_part_mapping",
    3: "demo3_latlong",
    4: "demo4_sphere_map_from_env",
    5: "demo5_cube_map_skybox",
    6: "demo6_dynamic_cube_map",
    7: "demo7_photo_environment",
    8: "demo8_vertex_vs_fragment",
    9: "demo9_limits",
}


def render_default():
    """docs/gallery/glenv-render.png: what `glenv render` with no arguments writes."""
    import os

    from common import GALLERY
    from glenv import cli

    folder = Path(os.environ.get("GLENV_GALLERY", GALLERY))
    folder.mkdir(parents=True, exist_ok=True)
    if cli.main(["render", "-o", str(folder / "glenv-render.png")]) != 0:
        raise RuntimeError("glenv render failed")


def main(argv):
    try:
        wanted = [int(a) for a in argv] or sorted(DEMOS)
    except ValueError:
        print(f"make_gallery: arguments are demo numbers 0-9 (0: glenv render), got {' '.join(argv)}",
              file=sys.stderr)
        return 2
    unknown = [n for n in wanted if n not in DEMOS]
    if unknown:
        print(f"make_gallery: no demo {unknown[0]} (0-9)", file=sys.stderr)
        return 2
    failed = 0
    for number in wanted:
        start = time.perf_counter()
        try:
            if number == 0:
                render_default()
            else:
                importlib.import_module(DEMOS[number]).main()
        except ImportError as exc:
            print(f"demo {number}: skipped ({exc}; pip install 'glenv[demos]')", file=sys.stderr)
            continue
        except Exception as exc:
            failed += 1
            print(f"demo {number}: failed: {type(exc).__name__}: {exc}", file=sys.stderr)
            continue
        print(f"demo {number}: {time.perf_counter() - start:.1f}s", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
