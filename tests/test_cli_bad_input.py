"""The glenv command line under bad input: every failure is one line on stderr, a non-zero
exit status, no partial or corrupted output, and an existing output file left untouched.

Runs `glenv.cli.main(argv)` in process (and the `glenv` console script once). Disk-full is
simulated by a mocked os.replace / a write that fails half-way, and for real in a tiny tmpfs
where this process may mount one.
"""
import errno
import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

cli = pytest.importorskip("glenv.cli", reason="glenv/cli.py (the command line) does not exist yet")
main = cli.main

SENTINEL = b"an existing output file that a failed command must not touch\n"

PROGRAM = """\
from OpenGL.GLUT import *
from OpenGL.GL import *

def display():
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()

glutInit()
glutInitWindowSize(8, 8)
glutCreateWindow(b"bad input")
glutDisplayFunc(display)
glutMainLoop()
"""


@pytest.fixture
def work(tmp_path, monkeypatch):
    """A folder with good and bad inputs and an existing output; the cwd for the test."""
    from PIL import Image

    monkeypatch.chdir(tmp_path)
    rng = np.random.default_rng(7)
    Image.fromarray((rng.random((16, 32, 3)) * 255).astype(np.uint8)).save(tmp_path / "good.png")
    data = (tmp_path / "good.png").read_bytes()
    (tmp_path / "truncated.png").write_bytes(data[: len(data) // 2])
    (tmp_path / "garbage.png").write_bytes(b"this is not an image at all")
    (tmp_path / "garbage.hdr").write_bytes(b"#?RADIANCE\nFORMAT=nonsense\n\n-Y x +X y\n")
    (tmp_path / "empty.png").write_bytes(b"")
    (tmp_path / "prog.py").write_text(PROGRAM)
    (tmp_path / "raises.py").write_text("raise RuntimeError('the program itself fails')\n")
    (tmp_path / "bad.toml").write_text("this is [not toml\n")
    (tmp_path / "afile").write_text("a file where a folder is expected\n")
    (tmp_path / "adir.png").mkdir()
    (tmp_path / "existing.png").write_bytes(SENTINEL)
    return tmp_path


def snapshot(folder):
    """Every file under folder with a hash of its bytes (temp files included)."""
    return {str(p.relative_to(folder)): (hashlib.sha1(p.read_bytes()).hexdigest() if p.is_file() else "dir")
            for p in sorted(Path(folder).rglob("*"))}


def run_cli(capsys, argv):
    capsys.readouterr()
    try:
        code = main(list(argv))
    except SystemExit as exit_:  # argparse's --help/--version only; a failure must return
        code = exit_.code
    captured = capsys.readouterr()
    return code, captured.err.strip().splitlines(), captured.out


def assert_fails_cleanly(capsys, folder, argv, code=None, says=()):
    """The command fails: non-zero status, one line on stderr, the folder exactly as before."""
    before = snapshot(folder)
    status, err, out = run_cli(capsys, argv)
    assert status not in (0, None), f"glenv {' '.join(argv)} succeeded on bad input"
    if code is not None:
        assert status == code, f"exit status {status}, expected {code}: {err}"
    assert len(err) == 1, f"expected one line on stderr, got {len(err)}: {err}"
    assert err[0].startswith("glenv"), err
    assert "Traceback" not in err[0]
    for word in says:
        assert word.lower() in err[0].lower(), f"{word!r} not in {err[0]!r}"
    assert snapshot(folder) == before, "a failed command changed files"
    return err[0]


# -- unknown options ---------------------------------------------------------------------
UNKNOWN = [
    ["--bogus"],
    ["nosuchcommand"],
    ["render", "--bogus"],
    ["render", "--size"],  # option without its value
    ["run", "prog.py", "--bogus"],
    ["run", "prog.py", "--frames", "many"],
    ["convert", "good.png", "out.png", "--to", "cube", "--bogus"],
    ["convert", "good.png", "out.png", "--to", "cube", "--samples", "x"],
    ["info", "--bogus"],
    ["info", "--backend", "vulkan"],
    ["bench", "--bogus"],
]


@pytest.mark.parametrize("argv", UNKNOWN, ids=" ".join)
def test_unknown_options(capsys, work, argv):
    assert_fails_cleanly(capsys, work, argv, code=2)


# -- missing files -----------------------------------------------------------------------
MISSING = [
    (["render", "missing.toml"], "missing.toml"),
    (["render", "--size", "8x8", "--environment", "missing.hdr", "-o", "out.png"], "missing.hdr"),
    (["render", "--size", "8x8", "--base-texture", "missing.png", "-o", "out.png"], "missing.png"),
    (["run", "missing.py", "-o", "out.png"], "missing.py"),
    (["convert", "missing.png", "out.png", "--to", "cube"], "missing.png"),
    (["convert", "--info", "missing.png"], "missing.png"),
    (["info", "--shaders", "missing.toml"], "missing.toml"),
]


@pytest.mark.parametrize("argv, name", MISSING, ids=[" ".join(a) for a, _ in MISSING])
def test_missing_files(capsys, work, argv, name):
    assert_fails_cleanly(capsys, work, argv, code=2, says=(name,))


# -- unreadable, truncated or wrong inputs -----------------------------------------------
BAD_INPUTS = [
    ["render", "--size", "8x8", "--environment", "truncated.png", "-o", "out.png"],
    ["render", "--size", "8x8", "--environment", "garbage.png", "-o", "out.png"],
    ["render", "--size", "8x8", "--environment", "empty.png", "-o", "out.png"],
    ["render", "--size", "8x8", "--base-texture", "truncated.png", "-o", "out.png"],
    ["render", "--size", "8x8", "--base-texture", "garbage.png", "-o", "out.png"],
    ["render", "bad.toml", "-o", "out.png"],
    ["render", "--size", "0x8", "-o", "out.png"],
    ["render", "--size", "abc", "-o", "out.png"],
    ["convert", "truncated.png", "out.png", "--to", "cube"],
    ["convert", "garbage.png", "out.png", "--to", "cube"],
    ["convert", "empty.png", "out.png", "--to", "cube"],
    ["convert", "garbage.hdr", "out.png", "--to", "cube"],
    ["convert", "--info", "truncated.png"],
    ["run", "garbage.png", "-o", "out.png"],
    ["run", "raises.py", "-o", "out.png"],
]


@pytest.mark.parametrize("argv", BAD_INPUTS, ids=" ".join)
def test_unreadable_or_truncated_inputs(capsys, work, argv):
    assert_fails_cleanly(capsys, work, argv)


def test_scene_with_a_wrong_value_type_names_the_key(capsys, work):
    (work / "wrong.toml").write_text('[object]\nshape = "nonexistent"\n')
    line = assert_fails_cleanly(capsys, work, ["render", "wrong.toml", "-o", "out.png"], code=2)
    assert "Error:" not in line  # a sentence about the scene, not an exception's name


# -- outputs that cannot be written ------------------------------------------------------
def _render(output):
    return ["render", "--size", "8x8", "--ss", "1", "-o", output]


def _run(output):
    return ["run", "prog.py", "-o", output]


def _convert(output):
    return ["convert", "good.png", output, "--to", "sphere", "--size", "8", "--quiet"]


COMMANDS = {"render": _render, "run": _run, "convert": _convert}
UNWRITABLE = ["afile/out.png", "nofolder/out.png", "adir.png"]


@pytest.mark.parametrize("output", UNWRITABLE)
@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_unwritable_outputs(capsys, work, command, output):
    assert_fails_cleanly(capsys, work, COMMANDS[command](output))


def test_unsupported_output_extension(capsys, work):
    assert_fails_cleanly(capsys, work, _render("out.txt"), code=2, says=(".txt",))


# -- disk full ---------------------------------------------------------------------------
def _no_space(*args, **kwargs):
    raise OSError(errno.ENOSPC, "No space left on device")


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_disk_full_at_the_rename_keeps_the_existing_output(capsys, work, monkeypatch, command):
    monkeypatch.setattr(os, "replace", _no_space)
    assert_fails_cleanly(capsys, work, COMMANDS[command]("existing.png"), says=("space",))
    assert (work / "existing.png").read_bytes() == SENTINEL


@pytest.mark.parametrize("command", ["render", "run"])
def test_disk_full_half_way_through_the_write_keeps_the_existing_output(capsys, work, monkeypatch, command):
    from glenv import imagediff

    def half_then_full(fp, data):
        fp.write(b"\x89PNG\r\n\x1a\n half an image")
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(imagediff, "_write_png", half_then_full)
    assert_fails_cleanly(capsys, work, COMMANDS[command]("existing.png"), says=("space",))
    assert (work / "existing.png").read_bytes() == SENTINEL


@pytest.fixture
def tiny_disk(tmp_path):
    """A 64 KiB tmpfs, filled up but for an existing output file; skipped where mounting is not allowed."""
    mount = tmp_path / "tiny"
    mount.mkdir()
    if os.geteuid() != 0 or shutil.which("mount") is None:
        pytest.skip("a real full disk needs root to mount a tmpfs; the mocked disk-full tests cover it")
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mount)], capture_output=True,
                          text=True)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({done.stderr.strip()}); the mocked disk-full tests cover it")
    try:
        (mount / "existing.png").write_bytes(SENTINEL)
        with open(mount / "filler", "wb", buffering=0) as filler:
            try:
                while True:
                    filler.write(b"\0" * 4096)
            except OSError as error:
                assert error.errno == errno.ENOSPC
        yield mount
    finally:
        subprocess.run(["umount", str(mount)], check=True)


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_really_full_disk_keeps_the_existing_output(capsys, work, tiny_disk, command):
    argv = COMMANDS[command](str(tiny_disk / "existing.png"))
    before = snapshot(tiny_disk)
    status, err, _ = run_cli(capsys, argv)
    assert status not in (0, None) and len(err) == 1 and "space" in err[0].lower(), err
    assert snapshot(tiny_disk) == before  # no temp file left, the old output intact
    assert (tiny_disk / "existing.png").read_bytes() == SENTINEL


# -- several output files: all or nothing ------------------------------------------------
def _fail_on_call(number):
    real = os.replace
    calls = []

    def replace(src, dst):
        calls.append(dst)
        if len(calls) >= number:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(src, dst)
    return replace


def test_six_face_output_is_all_or_nothing(capsys, work, monkeypatch):
    (work / "faces").mkdir()
    monkeypatch.setattr(os, "replace", _fail_on_call(3))
    assert_fails_cleanly(capsys, work, ["convert", "good.png", "faces/{face}.png", "--to", "cube", "--quiet"])


def test_frame_sequence_output_is_all_or_nothing(capsys, work, monkeypatch):
    monkeypatch.setattr(os, "replace", _fail_on_call(2))
    assert_fails_cleanly(capsys, work, ["run", "prog.py", "-n", "3", "-o", "frames/%04d.png"])


# -- the console script ------------------------------------------------------------------
def test_console_script_bad_option_is_one_line_and_status_2(work):
    script = shutil.which("glenv")
    command = [script] if script else [sys.executable, "-m", "glenv.cli"]
    done = subprocess.run(command + ["render", "--bogus"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "--bogus" in done.stderr
    assert done.stdout == ""
    done = subprocess.run(command + ["run", "missing.py"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1 and "missing.py" in done.stderr
