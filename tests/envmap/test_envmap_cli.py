"""`glenv convert` (glenv.envmap.cli): conversions, --info, bad input, no partial output."""
import argparse
import os
import subprocess
import sys

import numpy as np
import pytest

from glenv.envmap import EnvMap, SphereMap, evaluate, load, look_rotation
from glenv.envmap import cli
from glenv.envmap.accuracy import analytic_env

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture
def latlong_png(tmp_path):
    path = tmp_path / "sky.png"
    EnvMap.from_function(analytic_env, "latlong", 32).save(path, bits=16)
    return path


def run(*argv):
    return cli.main([str(a) for a in argv])


def test_convert_to_cube_cross_and_back(tmp_path, latlong_png, mgl):
    out = tmp_path / "cube.png"
    assert run(latlong_png, out, "--to", "cube", "--size", "16", "--quiet") == 0
    cube = load(out)
    assert cube.info["layout"] == "cross-h" and cube.info["bits"] == 16  # 16-bit input keeps 16 bits
    assert cube.size == 16
    back = tmp_path / "back.tif"  # float TIFF: float data without the hdr extra
    assert run(out, back, "--to", "latlong", "--filter", "supersampled", "--samples", "3", "--quiet") == 0
    env = load(back)
    assert env.param.name == "latlong" and env.data.dtype == np.float32


def test_convert_to_six_files_and_cpu_device(tmp_path, latlong_png):
    assert run(latlong_png, tmp_path / "face_{face}.jpg", "--to", "faces", "--face-names", "px",
               "--size", "8", "--device", "cpu") == 0
    names = sorted(os.listdir(tmp_path))
    assert [n for n in names if n.startswith("face_")] == sorted(f"face_{t}.jpg" for t in
                                                                 ("px", "nx", "py", "ny", "pz", "nz"))
    assert load(tmp_path).data.shape == (6, 8, 8, 3)


def test_info(latlong_png, capsys):
    assert run("--info", latlong_png) == 0
    out = capsys.readouterr().out
    assert "64x32" in out and "latlong" in out and "uint16" in out and "range per channel" in out


def test_bad_input_one_line_nonzero_output_untouched(tmp_path, latlong_png, capsys):
    existing = tmp_path / "out.png"
    existing.write_bytes(b"precious")
    square = tmp_path / "square.png"
    EnvMap.from_function(analytic_env, "sphere", 16).save(square)
    cases = [
        (square, existing, "--from", "latlong", "--to", "cube"),  # wrong aspect for the layout
        (tmp_path / "missing.png", existing, "--to", "cube"),
        (latlong_png, existing, "--to", "cube", "--filter", "cubic"),
        (latlong_png, existing, "--to", "mercator"),
    ]
    truncated = tmp_path / "cut.png"
    truncated.write_bytes(latlong_png.read_bytes()[:200])
    cases.append((truncated, existing, "--to", "cube"))
    for argv in cases:
        assert run(*argv) == 2, argv
        err = capsys.readouterr().err.strip()
        assert err.startswith("glenv convert: error:") and "\n" not in err, err
        assert existing.read_bytes() == b"precious"
    assert sorted(os.listdir(tmp_path)) == sorted(["out.png", "square.png", "cut.png", "sky.png"])


def test_hdr_to_8bit_needs_tonemap(tmp_path, mgl, capsys):
    pytest.importorskip("OpenEXR", reason="OpenEXR (the hdr extra) not installed")
    bright = tmp_path / "bright.exr"
    EnvMap.from_function(lambda d: 4 * analytic_env(d), "latlong", 16).save(bright)
    out = tmp_path / "ldr.png"
    assert run(bright, out, "--to", "cube", "--size", "8", "--quiet") == 2
    assert "tone mapping" in capsys.readouterr().err and not out.exists()
    assert run(bright, out, "--to", "cube", "--size", "8", "--tonemap", "aces", "--quiet") == 0
    assert out.exists()


def test_progress_bar_for_large_outputs(tmp_path, latlong_png, mgl, capsys, monkeypatch):
    monkeypatch.setattr(cli, "PROGRESS_MIN_TEXELS", 1)
    assert run(latlong_png, tmp_path / "c.png", "--to", "strip-v", "--size", "8") == 0
    err = capsys.readouterr().err
    assert "6/6" in err and "[" in err


def test_add_parser_registers_convert():
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers()
    cli.add_parser(sub)
    args = parser.parse_args(["convert", "a.hdr", "b.png", "--to", "cube", "--size", "64"])
    assert args.func is cli.run and args.size == 64 and args.dst == "cube"


def test_module_entry_point(tmp_path, latlong_png):
    env = dict(os.environ, PYTHONPATH=REPO + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.run([sys.executable, "-m", "glenv.envmap.cli", "--info", str(latlong_png)],
                          capture_output=True, text=True, env=env, timeout=60)
    assert proc.returncode == 0 and "latlong" in proc.stdout


def test_sphere_map_for_a_view_from_the_command_line(tmp_path, latlong_png, capsys):
    out = tmp_path / "sphere.png"
    assert run(latlong_png, out, "--to", "sphere", "--view", "1,0,0", "--size", "16",
               "--device", "cpu", "--quiet") == 0
    sm = load(out, layout="sphere")
    exact = evaluate(analytic_env, SphereMap(rotation=look_rotation((1, 0, 0))), 16)
    unrotated = evaluate(analytic_env, "sphere", 16)
    assert np.sqrt(np.mean((sm.data - exact) ** 2)) < 2 / 255
    assert np.sqrt(np.mean((sm.data - unrotated) ** 2)) > 10 / 255
    # looking along +x, the disc centre reflects back along -x
    centre = sm.data[0, 7:9, 7:9].mean(axis=(0, 1))
    np.testing.assert_allclose(centre, analytic_env(np.array([-1.0, 0, 0])), atol=0.02)
    assert run(latlong_png, tmp_path / "c.png", "--to", "cube", "--view", "1,0,0") == 2
    assert "--view applies" in capsys.readouterr().err


def test_glenv_main_dispatches_convert(latlong_png, capsys):
    from glenv.cli import main

    assert main(["convert", "--info", str(latlong_png)]) == 0
    assert "latlong" in capsys.readouterr().out


def test_progress_for_six_files(tmp_path, latlong_png, capsys):
    assert run(latlong_png, tmp_path / "{face}.png", "--to", "faces", "--size", "4", "--device", "cpu") == 0
    assert "writing {face}.png" in capsys.readouterr().err
    assert run(tmp_path, tmp_path / "back.png", "--to", "latlong", "--size", "4", "--device", "cpu") == 0
    err = capsys.readouterr().err
    assert "reading" in err and "6/6" in err
