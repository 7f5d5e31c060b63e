"""glenv's pytest plugin: baseline images, failure output, and the GL fixtures.

Registered through the `pytest11` entry point, so pytest imports it in every run: it imports
only pytest and the standard library here; numpy, Pillow, moderngl and PyOpenGL load inside
the fixtures that need them.

Options:
  --glenv-baseline-generate   write tests/baseline/<name>.png instead of comparing with it
  --glenv-output DIR          where failing comparisons write their images (sets
                              $GLENV_TEST_OUTPUT for the run; default ./test-output/)
Fixtures:
  glenv_ctx       a glenv.Context(192, 160), closed after the test
  image_compare   image_compare(actual, name, **tolerances) against the stored baseline
  oracle          namespace: run_oracle, run_glenv, compare_programs, info (skips if no oracle)
  needs_oracle    skips where Mesa's oracle cannot run
Marker:
  oracle          every test that uses `needs_oracle` (directly, through `oracle` or another
                  fixture) gets it: `pytest -m oracle` runs the tests that need Mesa's real
                  pipeline through PyOpenGL (CI runs them under each PyOpenGL it supports)
"""
from __future__ import annotations

import os
import types
from pathlib import Path, PurePosixPath

import pytest

BASELINE_DIR = "baseline"
OUTPUT_ENV = "GLENV_TEST_OUTPUT"
_WRITTEN = pytest.StashKey[list]()
_SAVED_ENV = pytest.StashKey[object]()


def pytest_addoption(parser):
    group = parser.getgroup("glenv", "glenv image comparison")
    group.addoption("--glenv-baseline-generate", action="store_true", default=False,
                    help="write baseline images (tests/baseline/<name>.png) instead of comparing")
    group.addoption("--glenv-output", metavar="DIR", default=None,
                    help="directory for the expected/actual/diff images of failing comparisons "
                         f"(default: ${OUTPUT_ENV} or ./test-output)")


def pytest_configure(config):
    config.stash[_WRITTEN] = []
    config.addinivalue_line("markers", "oracle: needs Mesa's fixed-function pipeline through "
                            "PyOpenGL (set on every test that uses the needs_oracle fixture)")
    output = config.getoption("glenv_output", None)
    if output:
        # The environment reaches assert_images_close calls made outside image_compare too.
        config.stash[_SAVED_ENV] = os.environ.get(OUTPUT_ENV)
        os.environ[OUTPUT_ENV] = str(Path(output).resolve())


def pytest_collection_modifyitems(items):
    # A marker, not only the fixture, so that `-m oracle` selects the tests before they run.
    for item in items:
        if "needs_oracle" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.oracle)


def pytest_unconfigure(config):
    if _SAVED_ENV in config.stash:
        saved = config.stash[_SAVED_ENV]
        if saved is None:
            os.environ.pop(OUTPUT_ENV, None)
        else:
            os.environ[OUTPUT_ENV] = saved


def pytest_terminal_summary(terminalreporter, config):
    written = config.stash.get(_WRITTEN, [])
    if written:
        terminalreporter.write_sep("-", f"glenv: wrote {len(written)} baseline image(s)")
        for path in written:
            terminalreporter.write_line(str(path))


def _output_dir(config):
    output = config.getoption("glenv_output", None)
    if output:
        return Path(output)
    return Path(os.environ.get(OUTPUT_ENV) or "test-output")


def _baseline_name(name):
    # Names may use "/" for subfolders of baseline/, but must stay inside it.
    if not isinstance(name, str) or not name:
        raise ValueError(f"baseline name must be a non-empty str, got {name!r}")
    parts = PurePosixPath(name).parts
    if name.startswith("/") or any(part in ("..", ".") for part in parts) or "\\" in name:
        raise ValueError(f"baseline name {name!r} must be a relative path inside baseline/")
    return name[:-4] if name.endswith(".png") else name


@pytest.fixture
def glenv_ctx():
    """A fresh glenv.Context(192, 160), current for the test and closed after it."""
    try:
        from glenv.context import Context
    except ImportError as exc:
        pytest.skip(f"glenv.context is not importable: {exc}")
    ctx = Context(192, 160)
    yield ctx
    ctx.close()


@pytest.fixture
def image_compare(request):
    """image_compare(actual, name, **tolerances) → DiffStats, against
    <test file's folder>/baseline/<name>.png. Tolerances are assert_images_close's (rms,
    max_bad_fraction, threshold). With --glenv-baseline-generate it writes the baseline."""
    from glenv.imagediff import assert_images_close, load_png, save_png

    config = request.config
    generate = config.getoption("glenv_baseline_generate")
    baseline_dir = Path(request.node.path).parent / BASELINE_DIR
    output_dir = _output_dir(config)

    def compare(actual, name, **tolerances):
        name = _baseline_name(name)
        path = baseline_dir / f"{name}.png"
        if generate:
            save_png(path, actual)
            config.stash[_WRITTEN].append(path)
        elif not path.exists():
            pytest.fail(f"baseline image {path} is missing: run pytest with "
                        "--glenv-baseline-generate to create it, then review and commit it",
                        pytrace=False)
        # When generating this checks the PNG round trip (e.g. float quantization) too.
        return assert_images_close(actual, load_png(path), name=name.replace("/", "-"),
                                   output_dir=output_dir, **tolerances)

    return compare


@pytest.fixture(scope="session")
def needs_oracle():
    """Skips, saying why, where Mesa's fixed-function oracle cannot run (no PyOpenGL, no EGL
    compatibility context); `pytestmark = pytest.mark.usefixtures("needs_oracle")` for a module."""
    from glenv import oracle as module

    available, reason = module.oracle_available()
    if not available:
        pytest.skip(f"the Mesa oracle is unavailable: {reason}")


@pytest.fixture(scope="session")
def oracle(needs_oracle):
    """Mesa's fixed-function pipeline (glenv.oracle): `.run_oracle`, `.run_glenv`,
    `.compare_programs`, `.info`. Skips when PyOpenGL or Mesa's EGL is missing."""
    from glenv import oracle as module

    return types.SimpleNamespace(
        run_oracle=module.run_oracle, run_glenv=module.run_glenv,
        compare_programs=module.compare_programs, info=module.get_oracle(True).info,
        glenv_available=module.glenv_available)
