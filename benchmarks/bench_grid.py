"""The speed-versus-accuracy grid of `glenv bench`, runnable from a checkout.

    python benchmarks/bench_grid.py --quick
    python benchmarks/bench_grid.py --json docs/bench.json --plot docs/bench.png --markdown table.md

All options are `glenv bench`'s (glenv/bench.py); this file only forwards to it.
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))

from glenv.bench import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
