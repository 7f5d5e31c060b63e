"""Shared by test_glfw.py and test_pygame.py: a program under `glenv run` and the same program
in the real toolkit's window on Xvfb (glenv.toolkits.reference), with the same input."""
import shutil
from pathlib import Path

import numpy as np
import pytest

from glenv import cli, imagediff, runner

PROGRAMS = Path(__file__).parent / "programs"


@pytest.fixture(scope="module")
def display():
    """One private Xvfb for the module's reference runs."""
    pytest.importorskip("OpenGL", reason="PyOpenGL draws the reference frames")
    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb not installed (apt-get install xvfb): the reference needs a real window")
    from glenv.toolkits.reference import xvfb_display

    with xvfb_display() as name:
        yield name


def glenv_run(tmp_path, name, frames, inputs=(), size=None):
    """`glenv run` on the program, every frame kept: {index: rgba}. inputs: [(option, text)],
    as on the command line (("keys", "ca"), ("mouse", "left click 4 5"))."""
    args = ["run", str(PROGRAMS / name), "--frames", str(frames), "-o", str(tmp_path / "f%03d.png")]
    for option, text in inputs:
        args += [f"--{option}", text]
    if size:
        args += ["--size", f"{size[0]}x{size[1]}"]
    assert cli.main(args) == 0
    return {i: imagediff.load_png(tmp_path / f"f{i:03d}.png") for i in range(frames)}


def reference(display, name, frames, inputs=(), size=None):
    from glenv.toolkits.reference import reference_frames

    return reference_frames(PROGRAMS / name, frames=frames, events=runner.script_events(list(inputs)),
                            size=size, display=display)


def assert_same_frames(ours, mesa_frames):
    """Every frame the reference captured, glenv captured too, within the oracle's thresholds."""
    assert sorted(ours) == [index for index, _ in mesa_frames]
    for index, mesa in mesa_frames:
        assert ours[index].shape == mesa.shape
        imagediff.assert_images_close(ours[index], mesa, max_bad_fraction=0.005, threshold=8, rms=2.0,
                                      name=f"frame {index}")


def differs(a, b):
    return a.shape != b.shape or bool((np.abs(a.astype(int) - b.astype(int)) > 8).any())
