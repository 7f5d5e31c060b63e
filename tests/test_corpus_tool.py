"""tools/corpus.py on a folder of our own tiny programs: statuses, the report, the cache."""
import ctypes.util
import json
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
TOOL = REPO / "tools" / "corpus.py"

pytestmark = [
    pytest.mark.skipif(shutil.which("Xvfb") is None, reason="Xvfb is not installed (the Mesa reference runs on it)"),
    pytest.mark.skipif(ctypes.util.find_library("glut") is None, reason="freeglut (libglut) is not installed"),
]

HEADER = """\
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
"""

GOOD = HEADER + """
def display():
    glClearColor(0.2, 0.3, 0.4, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 0.5, 0.0)
    glBegin(GL_TRIANGLES)
    glVertex2f(-0.5, -0.5); glVertex2f(0.5, -0.5); glVertex2f(0.0, 0.5)
    glEnd()
    glutSwapBuffers()

glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(50, 50)
glutCreateWindow(b"good")
glutDisplayFunc(display)
glutMainLoop()
"""

# raises under glenv only: glenv maps OpenGL.GL to its own package
BAD = HEADER + """
import OpenGL.GL

def display():
    if OpenGL.GL.__name__.startswith("glenv"):
        raise RuntimeError("only under glenv")
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()

glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutCreateWindow(b"bad")
glutDisplayFunc(display)
glutMainLoop()
"""

# the clear colour follows the wall clock: the second Mesa run starts 0.5 s later. Not periodic in
# it (time % 1.0 was): the runs' start-up plus the delay can come to a whole second, in phase again
WALL_CLOCK = GOOD.replace("glClearColor(0.2, 0.3, 0.4, 1.0)",
                          "import random, time; clock = random.Random(time.time()); "
                          "glClearColor(clock.random(), clock.random(), clock.random(), 1.0)")

BROKEN = GOOD.replace("    glutSwapBuffers()", "    raise ValueError('broken everywhere')")

# loops forever under glenv only
HANG = BAD.replace('raise RuntimeError("only under glenv")', "import time\n        while True: time.sleep(0.05)")

# a timer re-armed with 0 ms from its own callback: one firing per round, on both sides
TIMER = HEADER + """
fired = [0]

def tick(value):
    fired[0] += 1
    glutTimerFunc(0, tick, value)

def display():
    glClearColor(0.1 * min(fired[0], 9), glutGet(GLUT_ELAPSED_TIME) / 100.0, 0.5, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()

glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutCreateWindow(b"timer")
glutDisplayFunc(display)
glutTimerFunc(0, tick, 0)
glutMainLoop()
"""

# a module with a main() nobody calls: GLUT by its source, no frame on either side
NO_FRAME = HEADER + "def main():\n    glutCreateWindow(b'x')\n    glutMainLoop()\n"

HELPER = "VALUE = 1  # a module, not a GLUT program\n"

# a module of the program's folder named like a standard one: the program imports its own
SHADOWED = "import select\nassert select.VALUE == 2, select\n" + GOOD


def run_tool(folder, report, *args):
    cmd = [sys.executable, str(TOOL), str(folder), "--report", str(report), "--size", "64x48", "--frames", "3",
           "--timeout", "6", "--jobs", "2", *map(str, args)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    with open(report.with_suffix(".json")) as f:
        return {row["program"]: row for row in json.load(f)["programs"]}, report.read_text()


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    folder = tmp_path_factory.mktemp("corpus")
    (folder / "sub").mkdir()
    (folder / "sub" / "good.py").write_text(GOOD)
    (folder / "bad.py").write_text(BAD)
    (folder / "helper.py").write_text(HELPER)
    (folder / "clock.py").write_text(WALL_CLOCK)
    (folder / "broken.py").write_text(BROKEN)
    (folder / "hang.py").write_text(HANG)
    (folder / "timer.py").write_text(TIMER)
    (folder / "no_frame.py").write_text(NO_FRAME)
    (folder / "shadow").mkdir()
    (folder / "shadow" / "select.py").write_text("VALUE = 2\n")
    (folder / "shadow" / "own_select.py").write_text(SHADOWED)
    return folder


@pytest.fixture(scope="module")
def first_run(corpus, tmp_path_factory):
    out = tmp_path_factory.mktemp("out")
    cache = out / "cache"
    rows, text = run_tool(corpus, out / "corpus.md", "--reference-cache", cache, "--out", out / "images")
    return rows, text, out, cache


def test_statuses(first_run):
    rows, _, _, _ = first_run
    assert rows["sub/good.py"]["status"] == "pass", rows["sub/good.py"]
    assert rows["sub/good.py"]["rms"] <= 2.0
    assert rows["bad.py"]["status"] == "glenv error", rows["bad.py"]
    assert "RuntimeError: only under glenv" in rows["bad.py"]["error"]
    assert rows["clock.py"]["status"] == "nondeterministic", rows["clock.py"]
    assert rows["broken.py"]["status"] == "mesa error", rows["broken.py"]
    assert "ValueError: broken everywhere" in rows["broken.py"]["reason"]
    assert rows["hang.py"]["status"] == "glenv hang", rows["hang.py"]  # 6 s, beside the others
    # the reference fires timers by glenv's rule: the third frame (33 ms) after three firings
    assert rows["timer.py"]["status"] == "pass", rows["timer.py"]
    assert rows["no_frame.py"]["status"] == "mesa error", rows["no_frame.py"]
    assert "drew no frame: it never called glutCreateWindow" in rows["no_frame.py"]["reason"]
    assert rows["helper.py"]["status"] == "not GLUT"
    assert rows["shadow/select.py"]["status"] == "not GLUT"
    # Mesa ran it with its own select.py (glenv's side is glenv's business)
    assert rows["shadow/own_select.py"]["status"] != "mesa error", rows["shadow/own_select.py"]


def test_report_and_images(first_run):
    rows, text, out, _ = first_run
    assert "**10 programs (8 GLUT), 5 Mesa-deterministic, " in text
    assert "| bad.py | glenv error |" in text
    images = {p.name for p in (out / "images").iterdir()}
    assert {"sub_good-expected.png", "sub_good-actual.png", "bad-expected.png"} <= images
    assert "bad-actual.png" not in images  # glenv wrote no frame


def test_reference_cache_is_reused(first_run, corpus):
    _, _, out, cache = first_run
    assert len(list(cache.glob("*.json"))) == 8  # one per GLUT program
    rows, _ = run_tool(corpus, out / "again.md", "--reference-cache", cache, "--only", "sub/*")
    assert set(rows) == {"sub/good.py"}
    assert rows["sub/good.py"]["status"] == "pass"
    assert rows["sub/good.py"]["mesa_seconds"] is None  # Mesa did not run again

