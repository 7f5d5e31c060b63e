"""glenv.imagediff (metrics, diff images, PNG I/O, the assertion) and glenv.pytest_plugin."""
import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from glenv import imagediff
from glenv.imagediff import (DiffStats, abs_diff_image, assert_images_close, bad_fraction,
                             compare, heatmap, load_png, max_abs, psnr, rms, save_png,
                             signed_diff_image)

pytest_plugins = ["pytester"]

ROOT = Path(__file__).resolve().parent.parent


def gradient(h=12, w=10, c=3):
    y, x = np.mgrid[0:h, 0:w]
    image = np.stack([(x * 20) % 256, (y * 15) % 256, ((x + y) * 7) % 256, np.full_like(x, 255)], -1)
    return image[:, :, :c].astype(np.uint8)


# -- metrics -------------------------------------------------------------------------------

def test_identical_images_have_zero_error_and_infinite_psnr():
    a = gradient()
    stats = compare(a, a.copy())
    assert isinstance(stats, DiffStats)
    assert (stats.rms, stats.max_abs, stats.bad_fraction, stats.bad_pixels) == (0.0, 0.0, 0.0, 0)
    assert math.isinf(stats.psnr) and math.isinf(psnr(a, a))
    assert stats.identical and not stats.nonfinite
    assert "PSNR inf dB" in str(stats)


def test_one_pixel_off():
    a = gradient(10, 10, 3)
    b = a.copy()
    b[3, 4, 0] = int(a[3, 4, 0]) + 30 if a[3, 4, 0] < 200 else int(a[3, 4, 0]) - 30
    stats = compare(b, a, threshold=8)
    assert stats.max_abs == 30.0 == max_abs(b, a)
    assert stats.rms == pytest.approx(math.sqrt(30.0**2 / 300)) == rms(b, a)
    assert stats.bad_pixels == 1 and stats.bad_fraction == pytest.approx(0.01)
    assert stats.psnr == pytest.approx(20 * math.log10(255 / math.sqrt(3.0)))
    # "more than threshold": a difference equal to the threshold is not bad
    assert bad_fraction(b, a, threshold=30) == 0.0
    assert bad_fraction(b, a, threshold=29) == pytest.approx(0.01)
    assert "1/100" in str(stats)


def test_constant_offset_gives_exact_rms():
    a = np.full((8, 9, 4), 100, np.uint8)
    stats = compare(a + 3, a)
    assert stats.rms == 3.0 and stats.max_abs == 3.0 and stats.bad_fraction == 0.0
    assert compare(a + 9, a).bad_fraction == 1.0


def test_float_images_are_measured_in_8_bit_levels():
    expected = np.full((4, 4, 3), 128, np.uint8)
    actual = np.full((4, 4, 3), 0.5)
    assert max_abs(actual, expected) == pytest.approx(0.5)  # 0.5·255 = 127.5 vs 128
    assert rms(np.full((2, 2), 0.25), np.full((2, 2), 0.5)) == pytest.approx(63.75)


def test_grey_2d_and_single_channel_compare_alike():
    a = gradient(6, 6, 1)
    assert compare(a[:, :, 0], a).identical


def test_shape_and_integer_dtype_mismatch_raise():
    with pytest.raises(ValueError, match=r"shape mismatch: actual \(4, 5, 3\) vs expected \(5, 4, 3\)"):
        compare(np.zeros((4, 5, 3), np.uint8), np.zeros((5, 4, 3), np.uint8))
    with pytest.raises(ValueError, match="integer dtypes differ"):
        compare(np.zeros((2, 2, 3), np.uint8), np.zeros((2, 2, 3), np.uint16))


def test_nan_and_inf_are_reported_not_compared():
    expected = np.zeros((5, 5, 3))
    actual = expected.copy()
    actual[1, 1, 0] = np.nan
    actual[2, 2, 1] = np.inf
    stats = compare(actual, expected)
    assert stats.nonfinite and not stats.identical
    assert (stats.nan_actual, stats.inf_actual, stats.nan_expected, stats.inf_expected) == (1, 1, 0, 0)
    assert stats.max_abs == 0.0  # the finite pixels agree; the others are counted, not diffed
    assert "actual has 1 NaN and 1 Inf values" in str(stats)


# -- diff images ---------------------------------------------------------------------------

def test_signed_and_abs_diff_images():
    a = np.full((2, 3, 3), 100, np.uint8)
    b = a.copy()
    b[0, 0] = 90  # a − b = +10
    signed = signed_diff_image(a, b, gain=4)
    assert signed.dtype == np.uint8 and signed.shape == a.shape
    assert signed[0, 0].tolist() == [168, 168, 168] and signed[1, 2].tolist() == [128] * 3
    assert signed_diff_image(b, a, gain=20)[0, 0, 0] == 0  # clipped, not wrapped
    absolute = abs_diff_image(a, b, gain=8)
    assert absolute[0, 0].tolist() == [80] * 3 and absolute[1, 1].tolist() == [0] * 3


def test_heatmap_ramp_and_nonfinite_colour():
    err = np.array([[0.0, 5.0, 10.0, 50.0, np.nan]])
    hm = heatmap(err, vmax=10.0)
    assert hm.shape == (1, 5, 3) and hm.dtype == np.uint8
    assert hm[0, 0].tolist() == [0, 0, 0]
    assert hm[0, 2].tolist() == [255, 255, 255] == hm[0, 3].tolist()  # saturates at vmax
    assert hm[0, 1, 0] == 255 and hm[0, 1, 2] == 0  # midway: red/yellow, no blue
    assert hm[0, 4].tolist() == list(imagediff.NONFINITE_COLOR)
    assert heatmap(np.array([[0.0, 4.0]]))[0, 1].tolist() == [255, 255, 255]  # vmax = max


# -- PNG I/O -------------------------------------------------------------------------------

@pytest.mark.parametrize("channels", [1, 2, 3, 4])
def test_png_round_trip(tmp_path, channels):
    image = gradient(7, 5, 4)[:, :, :channels]
    path = save_png(tmp_path / "sub" / "x.png", image)
    loaded = load_png(path)
    np.testing.assert_array_equal(loaded.reshape(image.shape), image)
    assert loaded.ndim == (2 if channels == 1 else 3)
    save_png(path, image[::-1].copy())  # replacing an existing file works too
    np.testing.assert_array_equal(load_png(path).reshape(image.shape), image[::-1])
    assert sorted(p.name for p in path.parent.iterdir()) == ["x.png"]  # no temp files left


def test_save_png_float_quantizes_and_refuses_nan(tmp_path):
    image = np.array([[[0.0, 0.5, 1.0], [2.0, -1.0, 0.25]]])
    save_png(tmp_path / "f.png", image)
    assert load_png(tmp_path / "f.png").tolist() == [[[0, 128, 255], [255, 0, 64]]]
    image[0, 0, 0] = np.nan
    with pytest.raises(ValueError, match="1 NaN"):
        save_png(tmp_path / "nan.png", image)
    assert not (tmp_path / "nan.png").exists()
    save_png(tmp_path / "nan.png", image, nonfinite_color=(0, 255, 255))
    assert load_png(tmp_path / "nan.png")[0, 0].tolist() == [0, 255, 255]


# -- assert_images_close -------------------------------------------------------------------

def test_assert_images_close_passes_within_tolerance(tmp_path):
    a = gradient()
    stats = assert_images_close(np.clip(a.astype(int) + 1, 0, 255).astype(np.uint8), a,
                                output_dir=tmp_path)
    assert stats.max_abs == 1.0 and stats.rms <= 1.0
    assert list(tmp_path.iterdir()) == []  # nothing written on success


def test_failure_writes_three_pngs_and_names_them(tmp_path):
    expected = gradient(20, 30, 4)
    actual = expected.copy()
    actual[5:10, 5:10, :3] = 255 - actual[5:10, 5:10, :3]  # 25 of 600 pixels badly off
    with pytest.raises(AssertionError) as info:
        assert_images_close(actual, expected, name="quad", output_dir=tmp_path)
    message = str(info.value)
    stats = compare(actual, expected)
    assert f"RMS {stats.rms:.3f} > 2" in message
    assert "4.167% of pixels off by > 8 levels > 0.500% allowed" in message
    paths = {kind: tmp_path / f"quad-{kind}.png" for kind in ("expected", "actual", "diff")}
    for kind, path in paths.items():
        assert str(path.resolve()) in message, kind
        assert path.exists(), kind
    np.testing.assert_array_equal(load_png(paths["expected"]), expected)
    np.testing.assert_array_equal(load_png(paths["actual"]), actual)
    diff = load_png(paths["diff"])
    assert diff.shape == (20, 30, 3)
    changed = (actual != expected).any(axis=2)
    assert (diff[~changed] == 0).all() and (diff[changed].max(axis=1) > 0).all()


def test_only_the_exceeded_limits_are_named(tmp_path):
    a = np.full((10, 10, 3), 50, np.uint8)
    with pytest.raises(AssertionError) as info:
        assert_images_close(a + 5, a, rms=2.0, output_dir=tmp_path, name="offset")
    assert "RMS 5.000 > 2" in str(info.value) and "allowed" not in str(info.value)
    assert_images_close(a + 5, a, rms=5.0, output_dir=tmp_path)  # the same pair within a looser limit


def test_default_output_dir_and_name_follow_env(tmp_path, monkeypatch):
    monkeypatch.setenv("GLENV_TEST_OUTPUT", str(tmp_path / "out"))
    monkeypatch.setenv("PYTEST_CURRENT_TEST", "tests/sub/test_x.py::Test::test_thing[a/b-1] (call)")
    a = np.zeros((3, 3, 3), np.uint8)
    with pytest.raises(AssertionError, match="test_x-Test-test_thing_a_b-1-diff.png"):
        assert_images_close(a + 100, a)
    assert (tmp_path / "out" / "test_x-Test-test_thing_a_b-1-actual.png").exists()


def test_shape_mismatch_fails_clearly(tmp_path):
    with pytest.raises(AssertionError) as info:
        assert_images_close(np.zeros((4, 6, 4), np.uint8), np.zeros((4, 5, 4), np.uint8),
                            name="shape", output_dir=tmp_path)
    message = str(info.value)
    assert "shape mismatch: actual (4, 6, 4) vs expected (4, 5, 4)" in message
    assert str((tmp_path / "shape-actual.png").resolve()) in message
    assert load_png(tmp_path / "shape-actual.png").shape == (4, 6, 4)


def test_float_input_with_nan_is_reported(tmp_path):
    expected = np.full((6, 6, 3), 0.5)
    actual = expected.copy()
    actual[2, 3, 1] = np.nan
    with pytest.raises(AssertionError) as info:
        assert_images_close(actual, expected, rms=1e9, max_bad_fraction=1.0, name="nan",
                            output_dir=tmp_path)
    assert "actual has 1 NaN and 0 Inf values" in str(info.value)
    diff = load_png(tmp_path / "nan-diff.png")
    assert diff[2, 3].tolist() == list(imagediff.NONFINITE_COLOR)
    assert load_png(tmp_path / "nan-actual.png")[2, 3].tolist() == list(imagediff.NONFINITE_COLOR)


# -- the pytest plugin ---------------------------------------------------------------------

def test_plugin_imports_without_numpy_or_gl():
    code = ("import sys, glenv.pytest_plugin; "
            "print(sorted(m for m in ('numpy', 'PIL', 'moderngl', 'OpenGL') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": str(ROOT)}, check=True)
    assert out.stdout.strip() == "[]", (
        f"importing glenv.pytest_plugin pulled in {out.stdout.strip()}: pytest loads the plugin "
        "in every run, so it (and glenv/__init__) must import these lazily")


BASELINE_TEST = textwrap.dedent("""
    import os
    import numpy as np

    def frame():
        image = np.zeros((16, 20, 4), np.uint8)
        image[..., 3] = 255
        image[4:8, 5:9, 0] = 200
        if os.environ.get("GLENV_CHANGE"):
            image[0:8, 0:8, 1] = 255
        return image

    def test_frame(image_compare):
        stats = image_compare(frame(), "sub/frame")
        assert stats.identical
""")


@pytest.fixture
def plugin_pytester(pytester, monkeypatch):
    # Load the plugin by module name only: with glenv installed its entry point would
    # register the same module a second time.
    monkeypatch.setenv("PYTEST_DISABLE_PLUGIN_AUTOLOAD", "1")
    monkeypatch.delenv("GLENV_TEST_OUTPUT", raising=False)
    monkeypatch.delenv("GLENV_CHANGE", raising=False)
    return pytester


def run_inner(pytester, *args):
    return pytester.runpytest("-p", "glenv.pytest_plugin", "-p", "no:cacheprovider", *args)


def test_baseline_generate_then_compare_then_fail_on_change(plugin_pytester, monkeypatch):
    pytester = plugin_pytester
    pytester.makepyfile(test_inner=BASELINE_TEST)
    baseline = pytester.path / "baseline" / "sub" / "frame.png"

    missing = run_inner(pytester)
    missing.assert_outcomes(failed=1)
    missing.stdout.fnmatch_lines(["*baseline image*frame.png is missing*--glenv-baseline-generate*"])
    assert not baseline.exists()

    generated = run_inner(pytester, "--glenv-baseline-generate")
    generated.assert_outcomes(passed=1)
    generated.stdout.fnmatch_lines(["*glenv: wrote 1 baseline image*", f"*{baseline}"])
    assert load_png(baseline).shape == (16, 20, 4)

    run_inner(pytester).assert_outcomes(passed=1)

    monkeypatch.setenv("GLENV_CHANGE", "1")
    out_dir = pytester.path / "failures"
    changed = run_inner(pytester, "--glenv-output", str(out_dir))
    changed.assert_outcomes(failed=1)
    changed.stdout.fnmatch_lines(["*images not close (sub-frame)*", "*diff:*sub-frame-diff.png"])
    assert sorted(p.name for p in out_dir.iterdir()) == [
        "sub-frame-actual.png", "sub-frame-diff.png", "sub-frame-expected.png"]
    assert "GLENV_TEST_OUTPUT" not in os.environ  # the option's env change was undone


def test_image_compare_rejects_names_escaping_baseline(plugin_pytester):
    plugin_pytester.makepyfile(test_inner="""
        import numpy as np, pytest
        def test_escape(image_compare):
            with pytest.raises(ValueError, match="inside baseline"):
                image_compare(np.zeros((2, 2, 3), np.uint8), "../outside")
    """)
    run_inner(plugin_pytester, "--glenv-baseline-generate").assert_outcomes(passed=1)
    assert not (plugin_pytester.path / "outside.png").exists()


def test_glenv_ctx_fixture_gives_a_192x160_context(plugin_pytester):
    glenv_context = pytest.importorskip("glenv.context", reason="glenv.context is not importable")
    try:
        glenv_context.Context(4, 4).close()
    except glenv_context.ContextError as exc:
        pytest.skip(f"no headless GL context here: {exc}")
    plugin_pytester.makepyfile(test_inner="""
        def test_ctx(glenv_ctx):
            assert (glenv_ctx.width, glenv_ctx.height) == (192, 160)
            assert glenv_ctx.read_pixels().shape == (160, 192, 4)
    """)
    run_inner(plugin_pytester).assert_outcomes(passed=1)
