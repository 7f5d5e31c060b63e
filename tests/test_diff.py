"""`glenv diff A B`: files and folders, budgets, exit codes 0 / 1 / 2, diff images, JSON."""
import json

import numpy as np
import pytest

from glenv import cli
from glenv.imagediff import compare, load_png, save_png


def image(value=100, size=(16, 12), channels=3):
    return np.full((size[1], size[0], channels), value, np.uint8)


def diff(*args):
    return cli.main(["diff", *[str(a) for a in args]])


@pytest.fixture
def pair(tmp_path):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    base = image()
    changed = base.copy()
    changed[0, :4] = 140  # 4 of 192 pixels off by 40 levels
    save_png(a, base)
    save_png(b, changed)
    return a, b, compare(changed, base)


def test_equal_files_exit_0(tmp_path, capsys):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    save_png(a, image())
    save_png(b, image())
    assert diff(a, b) == 0
    assert "RMS 0.000" in capsys.readouterr().out


def test_different_files_and_budgets(pair, capsys):
    a, b, stats = pair
    assert diff(a, b) == 1  # no budget: any difference fails, as diff(1) does
    out = capsys.readouterr().out
    assert f"RMS {stats.rms:.3f}" in out and "max 40" in out
    assert diff(a, b, "--rms", stats.rms + 0.01) == 0
    assert diff(a, b, "--rms", stats.rms - 0.01) == 1
    assert diff(a, b, "--bad", 0.03) == 0  # 4/192 = 2.1%
    assert diff(a, b, "--bad", 0.02) == 1
    assert diff(a, b, "--bad", 0.0, "--threshold", 40) == 0  # off by exactly 40: not over 40
    assert diff(a, b, "--bad", 0.0, "--threshold", 39) == 1


def test_output_writes_heatmap_and_signed_images(pair, tmp_path):
    a, b, _ = pair
    out = tmp_path / "diffs"
    assert diff(a, b, "--rms", 100, "-o", out) == 0
    heat, signed = load_png(out / "b-diff.png"), load_png(out / "b-signed.png")
    assert heat.shape == (12, 16, 3) and heat[0, 0].max() == 255 and heat[5, 5].max() == 0
    assert signed[0, 0, 0] == 255 and signed[5, 5, 0] == 128  # 128 + 4 x 40, clipped; grey where equal


def test_mismatched_sizes_exit_2(tmp_path, capsys):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    save_png(a, image(size=(16, 12)))
    save_png(b, image(size=(12, 16)))
    assert diff(a, b) == 2
    assert "sizes differ" in capsys.readouterr().out


def test_unreadable_and_missing_inputs_exit_2(tmp_path, capsys):
    a, junk = tmp_path / "a.png", tmp_path / "junk.png"
    save_png(a, image())
    junk.write_bytes(b"not a png at all")
    assert diff(a, junk) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cannot read the image" in err[0]
    assert diff(a, tmp_path / "nothing.png") == 2
    assert "no such file" in capsys.readouterr().err
    assert diff(a, tmp_path) == 2  # a file against a folder
    assert diff(a, a, "--bad", 5) == 2  # a share above 1


def test_rgb_against_opaque_rgba_compares_the_colours(tmp_path):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    save_png(a, image(channels=3))
    rgba = image(channels=4)
    rgba[..., 3] = 255
    save_png(b, rgba)
    assert diff(a, b) == 0


def test_folders_table_json_missing_and_unreadable(tmp_path, capsys):
    left, right = tmp_path / "expected", tmp_path / "actual"
    for folder in (left, right):
        (folder / "scene").mkdir(parents=True)
        save_png(folder / "scene" / "0000.png", image())
        save_png(folder / "same.png", image(50))
    save_png(left / "changed.png", image(50))
    save_png(right / "changed.png", image(53))
    save_png(left / "only-left.png", image())
    report = tmp_path / "report.json"
    assert diff(left, right, "--rms", 1, "--json", report) == 1  # changed.png over budget, one file missing
    out = capsys.readouterr().out
    assert "only-left.png" in out and "missing in" in out and "scene/0000.png" in out
    data = json.loads(report.read_text())
    status = {p["name"]: p["status"] for p in data["pairs"]}
    assert status == {"changed.png": "over budget", "only-left.png": "missing", "same.png": "ok",
                      "scene/0000.png": "ok"}
    assert data["exit_status"] == 1
    changed = next(p for p in data["pairs"] if p["name"] == "changed.png")
    assert changed["rms"] == 3.0 and changed["max"] == 3 and changed["psnr"] == pytest.approx(38.59, abs=0.01)
    assert diff(left, right, "--rms", 5) == 1  # still missing a file
    (left / "only-left.png").unlink()
    assert diff(left, right, "--rms", 5) == 0
    (right / "broken.png").write_bytes(b"junk")
    save_png(left / "broken.png", image())
    assert diff(left, right, "--rms", 5, "--json", report) == 2
    assert json.loads(report.read_text())["exit_status"] == 2


def test_empty_folders_exit_2(tmp_path, capsys):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    assert diff(tmp_path / "a", tmp_path / "b") == 2
    assert "no images" in capsys.readouterr().err
