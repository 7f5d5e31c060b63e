"""glenv.oracle: Mesa's fixed-function pipeline in a worker process, and the glenv side."""
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from glenv import oracle as O

ROOT = Path(__file__).resolve().parent.parent


pytestmark = pytest.mark.usefixtures("needs_oracle")


def program(body, imports="from OpenGL.GL import *"):
    return f"{imports}\n\ndef draw():\n{textwrap.indent(textwrap.dedent(body), '    ')}"


BACKGROUND = (51, 102, 153, 255)  # glClearColor(0.2, 0.4, 0.6, 1)

# A red triangle over the lower-left half of the bottom half: (-1,-1), (1,-1), (-1,0) in NDC.
RED_TRIANGLE = program("""
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3f(1.0, 0.0, 0.0)
    glBegin(GL_TRIANGLES)
    glVertex2f(-1.0, -1.0); glVertex2f(1.0, -1.0); glVertex2f(-1.0, 0.0)
    glEnd()
""")


def test_red_triangle_over_cleared_background():
    result = O.run_oracle(RED_TRIANGLE, 64, 48)
    assert result.error is None and result.ok
    frame = result.frame
    assert frame.shape == (48, 64, 4) and frame.dtype == np.uint8
    red = (frame == (255, 0, 0, 255)).all(axis=2)
    background = (frame == BACKGROUND).all(axis=2)
    assert (red | background).all()  # flat colour, no blending or dithering
    assert red[47, 2] and red[30, 2]  # bottom-left is inside: rows come top first
    assert background[2, 2] and background[40, 62] and background[20, 32]
    assert abs(red.mean() - 0.25) < 0.02  # the triangle is a quarter of the frame


def test_depth_test_really_works():
    # Near green first, far red second: with a depth buffer the red quad is hidden.
    source = program("""
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        if DEPTH: glEnable(GL_DEPTH_TEST)
        for z, colour in ((-0.5, (0, 1, 0)), (0.5, (1, 0, 0))):
            glColor3f(*colour)
            glBegin(GL_QUADS)
            glVertex3f(-1, -1, z); glVertex3f(1, -1, z); glVertex3f(1, 1, z); glVertex3f(-1, 1, z)
            glEnd()
        record("depth_bits", glGetIntegerv(GL_DEPTH_BITS))
    """)
    on = O.run_oracle("DEPTH = True\n" + source, 16, 16)
    off = O.run_oracle("DEPTH = False\n" + source, 16, 16)
    assert int(on.records["depth_bits"]) == 24
    assert (on.frame == (0, 255, 0, 255)).all()
    assert (off.frame == (255, 0, 0, 255)).all()  # the control: order alone gives red


def test_records_round_trip():
    result = O.run_oracle(program("""
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glTranslatef(1.0, 2.0, 3.0)
        record("mv", glGetFloatv(GL_MODELVIEW_MATRIX))
        record("size", (WIDTH, HEIGHT))
        record("misc", [1, 2.5, b"raw", {"k": None}])
        record("viewport", glGetIntegerv(GL_VIEWPORT))
        record("constants", [GL_SPHERE_MAP, {"mode": GL_REFLECTION_MAP}])
    """), 20, 10)
    assert result.error is None
    mv = result.records["mv"]
    assert isinstance(mv, np.ndarray) and mv.shape == (4, 4)
    expected = np.eye(4, dtype=np.float32)
    expected[3, :3] = (1, 2, 3)  # column-major: the translation is the 4th column = last row here
    np.testing.assert_array_equal(mv, expected)
    assert result.records["size"] == (20, 10)
    assert result.records["misc"] == [1, 2.5, b"raw", {"k": None}]
    assert list(result.records["viewport"]) == [0, 0, 20, 10]
    # PyOpenGL's IntConstant arrives as a plain int (unpickling it would import PyOpenGL here)
    constants = result.records["constants"]
    assert constants == [0x2402, {"mode": 0x8512}] and type(constants[0]) is int
    assert type(constants[1]["mode"]) is int


def test_unpicklable_record_is_a_program_error():
    result = O.run_oracle(program('record("f", lambda: 0)'), 4, 4)
    assert result.frame is None
    assert "cannot be recorded" in result.error


def test_program_exception_comes_back_and_worker_survives():
    worker = O.get_oracle(True)
    worker.start()
    pid = worker.pid
    result = O.run_oracle(program("""
        record("before", 7)
        x = 1 / 0
    """), 8, 8)
    assert result.frame is None
    assert "ZeroDivisionError" in result.error
    assert 'File "<glenv program>", line 6, in draw' in result.error
    assert "x = 1 / 0" in result.error  # the program's own line is shown
    assert "_worker_main" not in result.error  # harness frames are trimmed
    assert result.records == {"before": 7}
    assert result.error_code is None
    missing = O.run_oracle("x = 1\n", 8, 8)
    assert "defines no draw()" in missing.error
    after = O.run_oracle(RED_TRIANGLE, 8, 8)
    assert after.error is None and worker.pid == pid


def test_gl_error_raises_with_error_checking():
    result = O.run_oracle(program("glEnable(12345)"), 4, 4)
    assert result.error_code == 1280  # GL_INVALID_ENUM, from OpenGL.error.GLError.err
    assert "GLError" in result.error


# Raises at the bad call itself, or records which later call raised instead.
BAD_ENABLE_FIRST = program("""
    try:
        glEnable(0x1234)
    except GLError as exc:
        record("raised_at", ("glEnable", int(exc.err)))
        return
    try:
        for _ in range(100):  # past PyOpenGL 4.0's periodic glGetError audit (every 64 calls)
            glGetFloatv(GL_CURRENT_COLOR)
    except GLError as exc:
        record("raised_at", ("glGetFloatv", int(exc.err)))
    else:
        record("raised_at", None)
""", imports="from OpenGL.GL import *\nfrom OpenGL.error import GLError")


def test_error_raises_at_its_call_in_every_fresh_context():
    # PyOpenGL 4.0 checks errors through a debug callback in the context current at its first
    # check; the oracle tells it of each new context, so the first bad call of every request
    # raises there, whichever PyOpenGL is installed. A new worker: this must be its first request.
    with O.Oracle(error_checking=True) as oracle:
        for _ in range(3):
            assert oracle.run(BAD_ENABLE_FIRST, 8, 8).records == {"raised_at": ("glEnable", 0x500)}


def test_error_checking_resumes_after_a_program_raised_inside_glbegin():
    # PyOpenGL suspends checking from glBegin until glEnd; a program that raised in between
    # must not leave the next program's errors unchecked.
    abandoned = program("""
        glBegin(GL_TRIANGLES)
        raise RuntimeError("left inside glBegin")
    """)
    with O.Oracle(error_checking=True) as oracle:
        assert "left inside glBegin" in oracle.run(abandoned, 8, 8).error
        assert oracle.run(BAD_ENABLE_FIRST, 8, 8).records == {"raised_at": ("glEnable", 0x500)}


def test_worker_imports_the_pyopengl_this_sys_path_finds():
    # CI runs the oracle tests under an older PyOpenGL put first on PYTHONPATH; the worker
    # (a subprocess with its own sys.path set-up) must import that one, not site-packages'.
    import importlib.util

    info = O.get_oracle(True).start().info
    origin = Path(importlib.util.find_spec("OpenGL").origin).resolve().parent
    assert Path(info["pyopengl_path"]).resolve() == origin
    assert info["error_mode"] in ("get-error", "debug-output")
    assert O.get_oracle(False).start().info["error_mode"] == "off"


def test_glgeterror_codes_without_error_checking():
    result = O.run_oracle(program("""
        glEnable(12345)
        record("first", glGetError())
        record("then", glGetError())
        glMatrixMode(GL_MODELVIEW)
        glPopMatrix()
    """), 4, 4, error_checking=False)
    assert result.error is None
    assert result.records == {"first": 1280, "then": 0}
    assert result.pending_errors == (1284,)  # GL_STACK_UNDERFLOW, left queued by the program
    assert result.frame.shape == (4, 4, 4)
    assert O.get_oracle(False).info["error_checking"] is False


def test_size_changes_between_requests():
    for width, height in ((32, 16), (17, 29), (32, 16), (1, 1)):
        result = O.run_oracle(program("""
            glClearColor(0.2, 0.4, 0.6, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            record("viewport", glGetIntegerv(GL_VIEWPORT))
            record("size", (WIDTH, HEIGHT))
        """), width, height)
        assert result.frame.shape == (height, width, 4)
        assert (result.frame == BACKGROUND).all()
        assert list(result.records["viewport"]) == [0, 0, width, height]
        assert result.records["size"] == (width, height)


def test_each_request_starts_from_default_state():
    dirty = O.run_oracle(program("""
        glClearColor(1, 1, 1, 1); glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_DEPTH_TEST); glEnable(GL_TEXTURE_GEN_S)
        glMatrixMode(GL_MODELVIEW); glTranslatef(5, 0, 0)
    """), 8, 8)
    assert (dirty.frame == 255).all()
    clean = O.run_oracle(program("""
        record("depth_test", bool(glIsEnabled(GL_DEPTH_TEST)))
        record("texgen_s", bool(glIsEnabled(GL_TEXTURE_GEN_S)))
        record("clear", glGetFloatv(GL_COLOR_CLEAR_VALUE))
        record("mv", glGetFloatv(GL_MODELVIEW_MATRIX))
    """), 8, 8)
    assert clean.records["depth_test"] is False and clean.records["texgen_s"] is False
    np.testing.assert_array_equal(clean.records["clear"], [0, 0, 0, 0])
    np.testing.assert_array_equal(clean.records["mv"], np.eye(4))
    assert (clean.frame == 0).all()  # a program that never clears sees the harness's clear


def test_readback_ignores_pack_and_pixel_transfer_state():
    result = O.run_oracle(program("""
        glClearColor(0.2, 0.4, 0.6, 1.0); glClear(GL_COLOR_BUFFER_BIT)
        glPixelStorei(GL_PACK_ALIGNMENT, 8)
        glPixelStorei(GL_PACK_ROW_LENGTH, 99)
        glPixelTransferf(GL_RED_SCALE, 0.0)
    """), 7, 5)
    assert (result.frame == BACKGROUND).all()


def test_program_output_does_not_corrupt_the_stream():
    result = O.run_oracle(program("""
        import sys, os
        print("to stdout" * 1000)
        os.write(1, b"raw fd 1\\n")
        sys.stderr.write("to stderr\\n")
    """), 4, 4)
    assert result.error is None and result.frame.shape == (4, 4, 4)
    assert "to stdout" in result.output and "raw fd 1" in result.output
    assert "to stderr" in result.output


def test_worker_restarts_after_being_killed():
    with O.Oracle() as worker:
        first = worker.run(RED_TRIANGLE, 8, 8)
        pid = worker.pid
        os.kill(pid, signal.SIGKILL)  # dies between requests
        second = worker.run(RED_TRIANGLE, 8, 8)  # dead or still dying: either way restarted
        np.testing.assert_array_equal(first.frame, second.frame)
        assert worker.pid != pid and worker.starts == 2
        worker.kill()
        assert not worker.alive
        np.testing.assert_array_equal(worker.run(RED_TRIANGLE, 8, 8).frame, first.frame)
        # dies during a request: OracleError with the exit code, then the next run restarts
        with pytest.raises(O.OracleError, match=r"died while running a program \(exit code 3\)"):
            worker.run(program("import os; os._exit(3)"), 8, 8)
        assert not worker.alive
        third = worker.run(RED_TRIANGLE, 8, 8)
        np.testing.assert_array_equal(first.frame, third.frame)
        assert worker.starts == 4
    assert not worker.alive


def test_hung_program_times_out_and_worker_recovers():
    with O.Oracle() as worker:
        with pytest.raises(O.OracleTimeout):
            worker.run(program("while True: pass"), 4, 4, timeout=0.5)
        assert not worker.alive
        assert worker.run(RED_TRIANGLE, 4, 4).error is None


def test_worker_and_parent_keep_gl_libraries_apart():
    assert O.get_oracle(True).info["moderngl_loaded"] is False
    assert "Compatibility Profile" in O.get_oracle(True).info["gl_version"]
    code = "import sys, glenv.oracle; print('OpenGL' in sys.modules, 'moderngl' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": str(ROOT)}, check=True)
    assert out.stdout.split() == ["False", "False"]


def test_bad_requests_are_refused_before_reaching_the_worker():
    with pytest.raises(ValueError, match="positive"):
        O.run_oracle(RED_TRIANGLE, 0, 4)
    with pytest.raises(TypeError, match="Python text"):
        O.run_oracle(b"def draw(): pass", 4, 4)


# -- the glenv side (needs glenv.compat, written in parallel) ------------------------------

@pytest.fixture
def glenv_side():
    pytest.importorskip("glenv.compat", reason="glenv.compat (PyOpenGL module mapping) is not "
                                               "importable yet; run_glenv needs it")
    available, reason = O.glenv_available()
    if not available:
        pytest.skip(reason)


def test_compare_programs_red_triangle(glenv_side, tmp_path):
    comparison = O.compare_programs(RED_TRIANGLE, 64, 48)
    assert comparison.oracle.error is None, comparison.oracle.error
    assert comparison.glenv.error is None, comparison.glenv.error
    assert comparison.glenv.frame.shape == (48, 64, 4)
    stats = comparison.assert_close(name="red-triangle", output_dir=tmp_path)
    assert comparison.ok and stats.bad_fraction <= 0.005


def test_run_glenv_reports_errors_like_the_oracle(glenv_side):
    raised = O.run_glenv(program("glEnable(12345)"), 4, 4)
    assert raised.frame is None and raised.error_code == 1280
    queued = O.run_glenv(program('glEnable(12345)\nrecord("err", glGetError())'), 4, 4,
                         error_checking=False)
    assert queued.error is None and queued.records == {"err": 1280}
    import glenv.gl
    assert glenv.gl.error_checking is True  # restored after the run


def test_run_glenv_restores_modules_and_current_context(glenv_side):
    import glenv

    before = sys.modules.get("OpenGL")
    previous = glenv.Context(8, 8)
    try:
        result = O.run_glenv(program("""
            from OpenGL.GL import glBegin
            record("gl", glBegin.__module__)
        """, imports=""), 4, 4)
        assert result.records["gl"] == "glenv.gl.immediate"  # the program saw glenv's modules (a chapter of glenv.gl)
        assert sys.modules.get("OpenGL") is before  # and this process gets its own back
        assert glenv.current_context() is previous
    finally:
        previous.close()


# -- compare_programs' plumbing, with the glenv side replaced by a known answer -----------

def test_compare_programs_compares_glenv_frame_with_mesa(monkeypatch, tmp_path):
    reference = O.run_oracle(RED_TRIANGLE, 32, 24).frame
    shifted = np.roll(reference, 3, axis=1)  # a glenv that draws 3 pixels to the right
    calls = []

    def fake_run_glenv(source, width, height, *, error_checking, texgen):
        calls.append((width, height, error_checking, texgen))
        return O.OracleResult(frame=shifted, records={}, error=None)

    monkeypatch.setattr(O, "run_glenv", fake_run_glenv)
    comparison = O.compare_programs(RED_TRIANGLE, 32, 24, texgen="fragment", threshold=4)
    assert calls == [(32, 24, True, "fragment")]
    np.testing.assert_array_equal(comparison.oracle.frame, reference)
    assert comparison.stats.bad_pixels == int((shifted != reference).any(axis=2).sum()) > 0
    assert not comparison.ok
    with pytest.raises(AssertionError, match="images not close"):
        comparison.assert_close(name="shifted", output_dir=tmp_path)
    assert (tmp_path / "shifted-diff.png").exists()


def test_compare_programs_keeps_the_worker_in_step_when_glenv_fails(monkeypatch):
    def broken_run_glenv(*args, **kwargs):
        raise ImportError("no glenv.compat")

    monkeypatch.setattr(O, "run_glenv", broken_run_glenv)
    with pytest.raises(ImportError):
        O.compare_programs(program('record("which", "first")'), 4, 4)
    # The reply to the first program was collected: this one gets its own.
    assert O.run_oracle(program('record("which", "second")'), 4, 4).records == {"which": "second"}


def test_comparison_reports_a_program_error_on_either_side(monkeypatch):
    monkeypatch.setattr(O, "run_glenv", lambda *a, **k: O.OracleResult(None, {}, "Traceback: boom"))
    comparison = O.compare_programs(RED_TRIANGLE, 8, 8)
    assert comparison.stats is None and not comparison.ok
    assert str(comparison) == "no frame comparison (oracle ran, glenv raised)"
    with pytest.raises(AssertionError, match="glenv raised:\nTraceback: boom"):
        comparison.assert_close()


def test_assert_same_records_names_what_differs_and_who_raised():
    """Comparison.assert_same_records passes only when both sides ran and recorded alike."""
    same = O.OracleResult(frame=None, records={"a": 1, "b": [2]}, error=None)
    other = O.OracleResult(frame=None, records={"a": 1, "b": [3]}, error=None)
    failed = O.OracleResult(frame=None, records={}, error="Traceback: boom")
    assert O.Comparison(same, same, None).assert_same_records() == {"a": 1, "b": [2]}
    with pytest.raises(AssertionError, match=r"'b': \(\[3\], \[2\]\)"):
        O.Comparison(same, other, None).assert_same_records()
    with pytest.raises(AssertionError, match="glenv raised:\nTraceback: boom"):
        O.Comparison(same, failed, None).assert_same_records()
