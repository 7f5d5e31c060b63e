"""Shared by test_glfw.py and test_pygame.py: a program under glenv's headless toolkit and the
same program in the real toolkit's window on Xvfb (glenv.toolkits.reference)."""
import shutil
from pathlib import Path

import numpy as np
import pytest

from glenv import imagediff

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


def run_headless(name, frames, keys=(), special=(), events=(), size=None):
    """The program under glenv's toolkit modules: ({index: rgba}, the toolkit session)."""
    from glenv import glut, runner
    from glenv.toolkits import detect, toolkit_modules
    from glenv.toolkits.session import Session, StopProgram

    path = PROGRAMS / name
    frames_seen = {}
    session = Session(frames=frames, size=size, keys=[k.encode() if isinstance(k, str) else k for k in keys],
                      special=special, events=events, on_frame=frames_seen.__setitem__)
    with toolkit_modules(detect(path), session):
        try:
            runner.execute_program(path, glut.HeadlessSession(), None, ())
        except StopProgram:
            pass
    return frames_seen, session


def reference(display, name, frames, keys=(), special=(), events=(), size=None):
    from glenv.toolkits.reference import reference_frames

    return reference_frames(PROGRAMS / name, frames=frames, keys=[k.encode() if isinstance(k, str) else k for k in keys],
                            special=special, events=events, size=size, display=display)


def assert_same_frames(ours, mesa_frames, channels=4):
    """Every frame the reference captured, glenv captured too, within the oracle's thresholds."""
    assert sorted(ours) == [index for index, _ in mesa_frames]
    for index, mesa in mesa_frames:
        assert ours[index].shape == mesa.shape
        imagediff.assert_images_close(ours[index][..., :channels], mesa[..., :channels], max_bad_fraction=0.005,
                                      threshold=8, rms=2.0, name=f"frame {index}")


def differs(a, b):
    return bool((np.abs(a.astype(int) - b.astype(int)) > 8).any())
