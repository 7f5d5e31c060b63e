"""`glenv run`: real GLUT-style PyOpenGL programs (tests/programs/) headless on glenv, each
frame compared with the same program on Mesa's compatibility pipeline (glenv.oracle).

On Mesa the program runs unmodified too: only OpenGL.GLUT is mapped, to glenv.glut's
headless loop driving real PyOpenGL GL/GLU calls (freeglut needs a window; its solids come
from glenv.shapes drawing through OpenGL.GL). Same callbacks, same keys, same simulated
clock: the frames must agree within 0.5% of pixels off by more than 8 levels.
"""
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from glenv import cli, imagediff, runner
from glenv.glut import GLUT_CURSOR_CROSSHAIR, GLUT_ENTERED, GLUT_MENU_IN_USE, GLUT_MENU_NOT_IN_USE
from glenv.imagediff import load_png

PROGRAMS = Path(__file__).parent / "programs"
W, H = 96, 72

# name -> (frames, input options in command-line order): each program exercised through its callbacks
CASES = {
    "sphere_map_quadrics.py": (3, []),
    "skybox_reflection.py": (1, []),
    "texture_matrix_camera.py": (2, [("special", "LEFT,UP")]),
    "multitexture.py": (1, []),
    "display_lists_attrib.py": (4, [("keys", "lf")]),
    "solids_keys_timer.py": (5, [("keys", "+"), ("special", "UP")]),
    # a left drag, passive motion and the wheel; menu entries by value, by label, in a sub-menu
    "mouse_menu_viewer.py": (2, [("mouse", "move 40 30, left down 10 10, move 60 40, left up 60 40"),
                                 ("menu", "1"), ("mouse", "wheel up 5 5, right down 20 20, right up 20 20"),
                                 ("menu", "Blue"), ("menu", "20"), ("mouse", "move 100 90")]),
    "random_stars.py": (4, []),  # seeded generators, a 0 ms timer re-armed from itself
    # picking under the mouse: nothing, the quad half outside, then overlapping cubes (the nearest
    # is drawn yellow, one square per hit): the last frame shows what Mesa's selection chose
    "pick_mouse.py": (4, [("mouse", "left down 5 68, left up 5 68"), ("mouse", "left down 80 14, left up 80 14"),
                          ("mouse", "left down 40 36, left up 40 36")]),
    "bezier_wave.py": (2, []),
    "nurbs_pond.py": (2, []),
    "nurbs_curves.py": (2, [("keys", "-")]),
    "pyopengl_surface.py": (1, []),  # PyOpenGL's wider import surface, call forms and buffer objects
    "glsl_shaders.py": (3, [("keys", "t")]),
    # a drag: the XOR band over separate-specular and edge-flagged outlines
    "rubber_band_edges.py": (2, [("mouse", "left down 10 60, move 50 20, move 70 15")]),
    # bitmaps and a list font, glDrawPixels, a clip plane, stipples, smooth points and lines,
    # fog coordinates, a two-sided grid in GL_LINE mode; 'c' and 's' switch clip and stipple off
    "redbook_chapters.py": (2, [("keys", "cs")]),
    # the GL 3.3 style: VAOs with element buffers switched per draw, 330 core shaders, a
    # glGenerateMipmap texture, numpy matrices, a fixed-function overlay; 'r' turns it back
    "modern_vao.py": (3, [("keys", "r")]),
}

ORACLE_SHIM = textwrap.dedent("""
    import OpenGL.GL as _GL
    import glenv.shapes as _shapes
    from glenv import glut as _glut, runner as _runner

    def draw():
        _shapes._gl = _GL   # freeglut's solids through Mesa's GL
        session = _glut.HeadlessSession(frames={frames}, size=(WIDTH, HEIGHT), events={events!r},
                                        gl=_GL, create_context=lambda w, h: None,
                                        read_frame=lambda: None)
        try:
            _runner.execute_program({path!r}, session, {{"OpenGL.GLUT": _glut}})
        finally:
            _shapes._gl = None
        record("captured", session.captured)
""")


def run_cli(*args):
    return cli.main([str(a) for a in args])


def input_args(inputs):
    return [a for option, text in inputs for a in (f"--{option}", text)]


def run_on_glenv(tmp_path, name, frames, keys="", special="", inputs=(), size=(W, H), args=()):
    out = tmp_path / (Path(name).stem + ".png")
    inputs = list(inputs) + ([("keys", keys)] if keys else []) + ([("special", special)] if special else [])
    cli_args = ["run", PROGRAMS / name, *args, "--frames", frames, "--size", f"{size[0]}x{size[1]}", "-o", out]
    assert run_cli(*cli_args, *input_args(inputs)) == 0
    return load_png(out)


@pytest.mark.parametrize("name", sorted(CASES))
def test_program_matches_mesa(name, tmp_path, oracle):
    frames, inputs = CASES[name]
    events = runner.script_events(inputs)
    source = ORACLE_SHIM.format(frames=frames, events=events, path=str(PROGRAMS / name))
    mesa = oracle.run_oracle(source, W, H).check()
    assert mesa.records["captured"] == frames
    ours = run_on_glenv(tmp_path, name, frames, inputs=inputs)
    assert ours.shape == (H, W, 4)
    # a frame with something in it: not one flat colour
    assert len(np.unique(ours[..., :3].reshape(-1, 3), axis=0)) > 20
    stats = imagediff.compare(ours, mesa.frame, threshold=8)
    imagediff.assert_images_close(ours, mesa.frame, max_bad_fraction=0.005, threshold=8, rms=6.0,
                                  name=f"run-{Path(name).stem}")
    assert stats.bad_fraction <= 0.005


def test_callbacks_change_the_frame(tmp_path):
    """Keys and frames reach the program: 'l' (second light) and more frames change pixels."""
    frames = {}
    for label, count, keys in (("a", 1, ""), ("b", 1, "l"), ("c", 4, "")):
        (tmp_path / label).mkdir()
        frames[label] = run_on_glenv(tmp_path / label, "display_lists_attrib.py", count, keys, "")
    a, b, c = frames["a"], frames["b"], frames["c"]
    assert imagediff.compare(a, b).bad_fraction > 0.01   # the light changed the shading
    assert imagediff.compare(a, c).bad_fraction > 0.01   # the timer rotated the molecules


def test_every_frame_pattern(tmp_path):
    pattern = tmp_path / "frames" / "f%03d.png"
    assert run_cli("run", PROGRAMS / "sphere_map_quadrics.py", "--frames", 3, "--size", "48x36",
                   "-o", pattern) == 0
    files = sorted((tmp_path / "frames").iterdir())
    assert [f.name for f in files] == ["f000.png", "f001.png", "f002.png"]
    first, last = load_png(files[0]), load_png(files[2])
    assert first.shape == (36, 48, 4)
    assert imagediff.compare(first, last).bad_fraction > 0.01  # the idle callback animates
    assert not [f for f in (tmp_path / "frames").iterdir() if f.name.startswith(".")]  # no temp files


PROGRAM_HEADER = "from OpenGL.GL import *\nfrom OpenGL.GLUT import *\nimport sys\n"
WINDOW = ("glutInit(sys.argv)\nglutInitWindowSize(40, 30)\nglutCreateWindow(b'x')\n"
          "glutDisplayFunc(display)\n")


def write_program(tmp_path, body, window=True, main_loop=True, name="prog.py"):
    path = tmp_path / name
    path.write_text(PROGRAM_HEADER + textwrap.dedent(body) + (WINDOW if window else "")
                    + ("glutMainLoop()\n" if main_loop else ""))
    return path


def test_clock_timers_window_size_and_leave(tmp_path, capsys):
    path = write_program(tmp_path, """
        log = []
        def display():
            log.append(("display", glutGet(GLUT_ELAPSED_TIME), glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)))
            glClearColor(0.0, 1.0, 0.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glFlush()   # single-buffered: the frame is captured after display
        def timer(v):
            log.append(("timer", v, glutGet(GLUT_ELAPSED_TIME)))
            if v < 2:
                glutTimerFunc(20, timer, v + 1)
        def reshape(w, h):
            log.append(("reshape", w, h))
            glViewport(0, 0, w, h)
        def key(k, x, y):
            log.append(("key", k))
        def special(k, x, y):
            log.append(("special", k))
            if k == GLUT_KEY_F1: pass
        def idle():
            if glutGet(GLUT_ELAPSED_TIME) >= 50:
                glutLeaveMainLoop()
        glutInit(sys.argv)
        glutInitWindowSize(40, 30)
        glutCreateWindow(b'x')
        glutDisplayFunc(display); glutReshapeFunc(reshape); glutKeyboardFunc(key)
        glutSpecialFunc(special); glutIdleFunc(idle); glutTimerFunc(20, timer, 1)
        glutMainLoop()
        print(log)
    """, window=False, main_loop=False)
    out = tmp_path / "o.png"
    assert run_cli("run", path, "--frames", 10, "--fps", 50, "--size", "20x10", "--keys", "a\\x1b",
                   "--special", "F1", "-o", out) == 0
    log = eval(capsys.readouterr().out.strip().splitlines()[-1])
    assert log[0] == ("reshape", 20, 10)                      # --size wins over the program's 40x30
    assert log[1:4] == [("key", b"a"), ("key", b"\x1b"), ("special", 1)]
    displays = [e for e in log if e[0] == "display"]
    assert [d[1] for d in displays] == [0, 20, 40, 60]          # 50 fps clock; idle left at 60 ms
    assert all(d[2:] == (20, 10) for d in displays)
    assert [e for e in log if e[0] == "timer"] == [("timer", 1, 20), ("timer", 2, 40)]
    frame = load_png(out)
    assert frame.shape == (10, 20, 4) and (frame[..., :3] == (0, 255, 0)).all()


# -- bad input: one line, non-zero exit, nothing written, existing output untouched ----------

def assert_one_line_error(capsys, code, expected_code=None, contains=()):
    err = capsys.readouterr().err.strip()
    assert code != 0 if expected_code is None else code == expected_code
    assert len(err.splitlines()) == 1, err
    for text in contains:
        assert text in err, err
    return err


def test_program_that_raises(tmp_path, capsys):
    path = write_program(tmp_path, """
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
            1 / 0
    """)
    out = tmp_path / "o.png"
    out.write_bytes(b"old")
    code = run_cli("run", path, "-o", out)
    assert_one_line_error(capsys, code, 1, ("ZeroDivisionError", "prog.py line 7", "display"))
    assert out.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["o.png", "prog.py"]


def test_program_that_exits(tmp_path, capsys):
    path = write_program(tmp_path, """
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
            glutSwapBuffers()
            sys.exit(3)
    """)
    out = tmp_path / "o.png"
    code = run_cli("run", path, "-o", out)
    assert_one_line_error(capsys, code, 3, ("exited with status 3",))
    assert not out.exists()
    # sys.exit(0) after a frame: a normal end, the frame is saved
    path.write_text(path.read_text().replace("sys.exit(3)", "sys.exit(0)"))
    assert run_cli("run", path, "-o", out) == 0
    assert load_png(out).shape == (30, 40, 4)


def test_gl_error_in_program(tmp_path, capsys):
    path = write_program(tmp_path, """
        def display():
            glEnable(0x1234)
    """)
    code = run_cli("run", path, "-o", tmp_path / "o.png")
    assert_one_line_error(capsys, code, 1, ("GLError",))
    assert not (tmp_path / "o.png").exists()


@pytest.mark.parametrize("args, message", [
    (["run", "missing.py"], "no such file"),
    (["run", "PROG", "--size", "0x5"], "--size"),
    (["run", "PROG", "--size", "big"], "WIDTHxHEIGHT"),
    (["run", "PROG", "--special", "NOPE"], "unknown key"),
    (["run", "PROG", "-o", "out.jpg"], "PNG"),
    (["run", "PROG", "--frames", "0"], "--frames"),
    (["run", "PROG", "--bogus"], "unrecognized arguments"),
    (["run", "PROG", "-o", "nofolder/out.png"], "does not exist"),
])
def test_bad_arguments(args, message, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    prog = write_program(tmp_path, """
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
    """)
    code = run_cli(*[str(prog) if a == "PROG" else a for a in args])
    assert_one_line_error(capsys, code, None, (message,))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["prog.py"]


def test_no_main_loop(tmp_path, capsys):
    path = write_program(tmp_path, "def display():\n    pass\n", main_loop=False)
    code = run_cli("run", path, "-o", tmp_path / "o.png")
    assert_one_line_error(capsys, code, 1, ("never entered glutMainLoop",))


def test_console_script(tmp_path):
    """The installed `glenv` command end to end (one subprocess: the rest runs in-process)."""
    out = tmp_path / "s.png"
    exe = [sys.executable, "-m", "glenv.cli"]
    # -o is relative to the caller's folder, though the program runs in its own
    done = subprocess.run(exe + ["run", str(PROGRAMS / "solids_keys_timer.py"), "--size", "32x24", "-o", "s.png"],
                          capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert not (PROGRAMS / "s.png").exists()
    assert "wrote" in done.stderr and load_png(out).shape == (24, 32, 4)


def test_program_state_is_restored(tmp_path):
    """cwd, sys.argv, sys.path and the OpenGL module names are back after a run."""
    cwd, argv, path = os.getcwd(), list(sys.argv), list(sys.path)
    before = {name: sys.modules.get(name) for name in ("OpenGL", "OpenGL.GL", "OpenGL.GLUT")}
    prog = write_program(tmp_path, """
        import os
        assert os.getcwd() == os.path.dirname(os.path.abspath(__file__))
        assert sys.argv[1:] == ["one", "two"]
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
    """)
    assert run_cli("run", prog, "one", "two", "-o", tmp_path / "o.png") == 0
    assert (os.getcwd(), sys.argv, sys.path) == (cwd, argv, path)
    assert {name: sys.modules.get(name) for name in before} == before


# -- the other commands' plumbing ------------------------------------------------------------

def test_info_prints_backend_and_renderer(capsys):
    assert cli.main(["info"]) == 0
    out = capsys.readouterr().out
    assert "backend: " in out and "renderer: " in out and "glenv " in out


def test_info_shaders_of_a_program(capsys):
    assert cli.main(["info", "--shaders", str(PROGRAMS / "multitexture.py")]) == 0
    out = capsys.readouterr().out
    assert "fixed-function program(s)" in out
    assert "unit1:" in out and "lighting" in out  # the multitexture draw's key, described


def test_info_shaders_missing_scene(tmp_path, capsys):
    assert cli.main(["info", "--shaders", str(tmp_path / "nope.toml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "nope.toml: no such file" in err[0]


def test_bench_missing_is_one_line(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "glenv.bench", None)  # as if glenv.bench were not installed
    assert cli.main(["bench"]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "glenv.bench" in err


def test_bench_bad_option_is_one_line(capsys):
    assert cli.main(["bench", "--no-such-option"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "glenv bench" in err and "--no-such-option" in err


def test_convert_dispatches_to_envmap(tmp_path, capsys):
    from glenv.envmap import EnvMap

    src = tmp_path / "pano.png"
    EnvMap.from_function(lambda d: 0.5 + 0.5 * d, "latlong", 16).save(src)
    out = tmp_path / "cross.png"
    assert cli.main(["convert", str(src), str(out), "--to", "cube"]) == 0
    assert load_png(out).shape[:2] == (24, 32)  # a horizontal cross of 8x8 faces
    assert cli.main(["convert", str(tmp_path / "missing.png"), str(out), "--to", "cube"]) != 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "missing.png" in err[0]


def test_programs_import_their_own_helpers(tmp_path, capsys):
    """A program's folder is on sys.path for its run only, and its modules are dropped after:
    two programs with a helper module of the same name each get their own."""
    for name, colour in (("a", "1.0, 0.0, 0.0"), ("b", "0.0, 0.0, 1.0")):
        folder = tmp_path / name
        folder.mkdir()
        (folder / "helper.py").write_text(f"COLOUR = ({colour}, 1.0)\n")
        write_program(folder, """
            import helper
            def display():
                glClearColor(*helper.COLOUR)
                glClear(GL_COLOR_BUFFER_BIT)
        """)
        assert run_cli("run", folder / "prog.py", "-o", folder / "o.png") == 0
    assert tuple(load_png(tmp_path / "a" / "o.png")[0, 0]) == (255, 0, 0, 255)
    assert tuple(load_png(tmp_path / "b" / "o.png")[0, 0]) == (0, 0, 255, 255)
    assert "helper" not in sys.modules


# -- real freeglut on Xvfb: text, display modes and queries as freeglut itself gives them ----
#
# REFERENCE.md §9: the program's callbacks are driven by glenv.glut's loop script, but the
# window is a real freeglut one (GLX on a private Xvfb: Mesa's compatibility profile with the
# visual glutInitDisplayMode picks), so its buffers are Mesa's. With TEXT="freeglut" the text
# and query functions are libglut's own (through ctypes, on its font handles); with "glenv"
# they are glenv.glut's, drawing through PyOpenGL's GL.
FREEGLUT_REFERENCE = textwrap.dedent("""
    import ctypes, json, sys
    import numpy as np
    import OpenGL.GL as GL
    import OpenGL.GLUT as RG
    from OpenGL.platform import PLATFORM
    import glenv.shapes as shapes
    from glenv import glut, runner

    path, frames, width, height, events, text, out = sys.argv[1:8]
    frames, width, height = int(frames), int(width), int(height)
    RG.glutInit([b"reference"])
    shapes._gl = GL

    def create_context(w, h, options):
        RG.glutInitDisplayMode(glut.session.display_mode)
        RG.glutInitWindowSize(w, h)
        RG.glutCreateWindow(b"reference")
        RG.glutDisplayFunc(lambda: None)  # freeglut aborts without one
        for _ in range(5):
            RG.glutMainLoopEvent()
        return None

    def read_frame():
        GL.glFinish()
        GL.glReadBuffer(int(GL.glGetIntegerv(GL.GL_DRAW_BUFFER)))
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(bytes(data), np.uint8).reshape(height, width, 4)[::-1].copy()

    if text == "freeglut":
        lib = PLATFORM.GLUT
        symbols = {"GLUT_BITMAP_8_BY_13": "glutBitmap8By13", "GLUT_BITMAP_9_BY_15": "glutBitmap9By15",
                   "GLUT_BITMAP_TIMES_ROMAN_10": "glutBitmapTimesRoman10",
                   "GLUT_BITMAP_TIMES_ROMAN_24": "glutBitmapTimesRoman24",
                   "GLUT_BITMAP_HELVETICA_10": "glutBitmapHelvetica10",
                   "GLUT_BITMAP_HELVETICA_12": "glutBitmapHelvetica12",
                   "GLUT_BITMAP_HELVETICA_18": "glutBitmapHelvetica18",
                   "GLUT_STROKE_ROMAN": "glutStrokeRoman", "GLUT_STROKE_MONO_ROMAN": "glutStrokeMonoRoman"}
        handles = {getattr(glut, n): ctypes.addressof(ctypes.c_void_p.in_dll(lib, sym)) for n, sym in symbols.items()}
        P, I, S, F = ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_float
        for name, args, res in (("glutBitmapCharacter", [P, I], None), ("glutBitmapString", [P, S], None),
                                ("glutBitmapWidth", [P, I], I), ("glutBitmapLength", [P, S], I),
                                ("glutBitmapHeight", [P], I), ("glutStrokeCharacter", [P, I], None),
                                ("glutStrokeString", [P, S], None), ("glutStrokeWidth", [P, I], I),
                                ("glutStrokeLength", [P, S], I), ("glutStrokeHeight", [P], F)):
            f = getattr(lib, name)
            f.argtypes, f.restype = args, res
            setattr(glut, name, (lambda f: lambda font, *a: f(handles[font], *a))(f))
        for name in ("glutGet", "glutDeviceGet", "glutLayerGet"):
            f = getattr(lib, name)
            f.argtypes, f.restype = [ctypes.c_uint], I
            setattr(glut, name, (lambda f: lambda what: f(int(what)))(f))

    seen = []
    session = glut.HeadlessSession(frames=frames, size=(width, height), events=[tuple(e) for e in json.loads(events)],
                                   gl=GL, create_context=create_context, read_frame=read_frame,
                                   on_frame=lambda i, rgba: seen.append(rgba))
    runner.execute_program(path, session, {"OpenGL.GLUT": glut}, sys.argv[8:])
    np.save(out, np.stack(seen))
""")


@pytest.fixture(scope="module")
def xvfb():
    """A private Xvfb display for real freeglut windows; stopped by its own process id."""
    import ctypes.util
    import shutil

    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb): no real freeglut reference")
    if ctypes.util.find_library("glut") is None:
        pytest.skip("freeglut is not installed (apt-get install freeglut3-dev): no real freeglut reference")
    pytest.importorskip("OpenGL.GLUT", reason="PyOpenGL is not installed: no real freeglut reference")
    read, write = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                            pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    try:
        with os.fdopen(read) as pipe:
            number = pipe.readline().strip()
        if not number:
            pytest.skip("Xvfb did not start")
        yield f":{number}"
    finally:
        proc.terminate()
        proc.wait(timeout=30)


_REFERENCES = {}  # one real-freeglut run per program and options for the whole module


def freeglut_reference(display, tmp_path, name, frames=1, size=(W, H), inputs=(), text="freeglut", args=()):
    """The program's frames on a real freeglut window (see FREEGLUT_REFERENCE), and its stdout."""
    key = (display, name, frames, tuple(size), tuple(inputs), text, tuple(args))
    if key not in _REFERENCES:
        _REFERENCES[key] = _freeglut_reference(display, tmp_path, name, frames, size, inputs, text, args)
    frames_seen, stdout = _REFERENCES[key]
    return frames_seen.copy(), stdout


def _freeglut_reference(display, tmp_path, name, frames, size, inputs, text, args):
    script = tmp_path / "freeglut_reference.py"
    script.write_text(FREEGLUT_REFERENCE)
    out = tmp_path / f"reference-{text}.npy"
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "EGL_PLATFORM")}
    env.update(DISPLAY=display, PYTHONPATH=os.pathsep.join([str(Path(cli.__file__).parents[1]), env.get("PYTHONPATH", "")]))
    events = [list(e) if not isinstance(e[1], bytes) else [e[0], e[1].decode("latin-1")]
              for e in runner.script_events(inputs)]
    done = subprocess.run([sys.executable, str(script), str(PROGRAMS / name), str(frames), str(size[0]), str(size[1]),
                           json.dumps(events), text, str(out), *args],
                          capture_output=True, text=True, timeout=120, env=env)
    assert done.returncode == 0, done.stderr[-3000:]
    return np.load(out), done.stdout


@pytest.mark.parametrize("name, size", [("bitmap_text.py", (200, 150)), ("stroke_text.py", (200, 180))])
def test_text_is_freeglut_pixel_for_pixel(name, size, xvfb, tmp_path):
    """glenv.glut's text, through Mesa's GL, draws exactly what freeglut's own functions draw."""
    theirs, _ = freeglut_reference(xvfb, tmp_path, name, size=size, text="freeglut")
    ours, _ = freeglut_reference(xvfb, tmp_path, name, size=size, text="glenv")
    lit = (theirs[0, ..., :3] != theirs[0, 0, 0, :3]).any(axis=-1)
    assert lit.mean() > 0.02  # there is text in the frame
    assert np.array_equal(ours, theirs)


def test_stroke_text_on_glenv_matches_freeglut(xvfb, tmp_path):
    theirs, _ = freeglut_reference(xvfb, tmp_path, "stroke_text.py", size=(200, 180))
    ours = run_on_glenv(tmp_path, "stroke_text.py", 1, size=(200, 180))
    imagediff.assert_images_close(ours, theirs[0], max_bad_fraction=0.005, threshold=8, rms=2.0, name="run-stroke-text")


def test_bitmap_text_on_glenv_matches_freeglut(xvfb, tmp_path):
    from glenv import gl

    if not getattr(gl, "glBitmap", None) or not getattr(gl, "glRasterPos2f", None):  # null functions are false
        pytest.skip("glenv.gl has no glBitmap / glRasterPos yet: bitmap text is checked on Mesa's GL above")
    theirs, _ = freeglut_reference(xvfb, tmp_path, "bitmap_text.py", size=(200, 150))
    ours = run_on_glenv(tmp_path, "bitmap_text.py", 1, size=(200, 150))
    imagediff.assert_images_close(ours, theirs[0], max_bad_fraction=0.0, threshold=0, rms=0.0, name="run-bitmap-text")


@pytest.mark.parametrize("words", ["", "depth", "stencil alpha", "single depth stencil"])
def test_display_mode_buffers_match_glx(words, xvfb, tmp_path):
    """No depth buffer without GLUT_DEPTH (the far quad covers), no stencil without
    GLUT_STENCIL (the stripe is whole), destination alpha 1 and opaque frames without
    GLUT_ALPHA; GLUT_SINGLE draws to the front: each as Mesa's GLX visual."""
    args = words.split()
    theirs, _ = freeglut_reference(xvfb, tmp_path, "display_modes.py", size=(64, 48), args=args)
    ours = run_on_glenv(tmp_path, "display_modes.py", 1, size=(64, 48), args=args)
    assert np.array_equal(ours, theirs[0])
    assert (ours[..., 3] == 255).all() == ("alpha" not in args)


def test_glut_queries_match_freeglut(xvfb, tmp_path, capsys):
    """glutGet / glutDeviceGet / glutLayerGet answers (window, display mode, screen) as freeglut's."""
    theirs = {}
    for words in ("", "depth stencil alpha", "accum depth single"):
        _, stdout = freeglut_reference(xvfb, tmp_path, "glut_queries.py", size=(64, 48), args=words.split())
        theirs[words] = json.loads(stdout.strip().splitlines()[-1])
        run_on_glenv(tmp_path, "glut_queries.py", 1, size=(64, 48), args=words.split())
        ours = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
        assert ours == theirs[words], words
    assert theirs[""]["GLUT_WINDOW_DEPTH_SIZE"] == 0 and theirs["depth stencil alpha"]["GLUT_WINDOW_STENCIL_SIZE"] == 8


# -- the loop's rules, through `glenv run` ----------------------------------------------------

def run_log(tmp_path, capsys, body, *args, window=True, code=0):
    """Run a program whose last stdout line is repr(log); return the log."""
    path = write_program(tmp_path, body, window=window, main_loop=window)
    path.write_text(path.read_text() + "print(log)\n")
    assert run_cli("run", path, "-o", tmp_path / "o.png", *args) == code
    return eval(capsys.readouterr().out.strip().splitlines()[-1])


def test_timers_never_fire_in_the_round_that_registers_them(tmp_path, capsys):
    """A 0 ms timer re-armed from itself fires once per round; one registered from display or
    idle waits for the next round too; due times order a round's timers."""
    log = run_log(tmp_path, capsys, """
        log = []
        def again(v):
            log.append(("again", v, glutGet(GLUT_ELAPSED_TIME)))
            glutTimerFunc(int(1.0 / 33.0), again, v + 1)
        def later(v):
            log.append(("later", v))
        def display():
            log.append(("display", glutGet(GLUT_ELAPSED_TIME)))
            glutTimerFunc(0, later, "from display")
            glClear(GL_COLOR_BUFFER_BIT)
        def idle():
            glutTimerFunc(0, later, "from idle")
        glutInit(sys.argv)
        glutCreateWindow(b'x')
        glutDisplayFunc(display)
        glutIdleFunc(idle)
        glutTimerFunc(0, again, 0)
        glutTimerFunc(40, later, "40 ms")
        glutTimerFunc(20, later, "20 ms")
        glutMainLoop()
    """, "--frames", 4, "--fps", 50, window=False)
    assert log == [
        ("again", 0, 0), ("display", 0),
        ("again", 1, 20), ("later", "from display"), ("later", "from idle"), ("later", "20 ms"), ("display", 20),
        ("again", 2, 40), ("later", "from display"), ("later", "from idle"), ("later", "40 ms"), ("display", 40),
        ("again", 3, 60), ("later", "from display"), ("later", "from idle"), ("display", 60),
    ]


def test_input_script_order_menus_and_mouse(tmp_path, capsys):
    """--keys, --mouse and --menu reach the callbacks in command-line order; a drag calls motion,
    a move without a button passive motion; a button with a menu opens it; the wheel; menus
    changed, removed and searched through sub-menus; glutGetMenu in a menu callback."""
    log = run_log(tmp_path, capsys, """
        log = []
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
        glutInit(sys.argv)
        glutCreateWindow(b'x')
        glutDisplayFunc(display)
        glutKeyboardFunc(lambda k, x, y: log.append(("key", k, x, y)))
        glutMouseFunc(lambda b, s, x, y: log.append(("mouse", b, s, x, y)))
        glutMotionFunc(lambda x, y: log.append(("motion", x, y)))
        glutPassiveMotionFunc(lambda x, y: log.append(("passive", x, y)))
        glutEntryFunc(lambda s: log.append(("entry", s)))
        glutMenuStatusFunc(lambda s, x, y: log.append(("status", s)))
        sub = glutCreateMenu(lambda v: log.append(("sub", v, glutGetMenu())))
        glutAddMenuEntry("Deep", 7)
        top = glutCreateMenu(lambda v: log.append(("top", v, glutGetMenu())))
        glutAddMenuEntry("One", 1)
        glutAddMenuEntry("Two", 2)
        glutAddSubMenu("More", sub)
        glutChangeToMenuEntry(2, "Three", 3)
        glutAttachMenu(GLUT_MIDDLE_BUTTON)
        log.append(("menus", sub, top, glutGet(GLUT_MENU_NUM_ITEMS)))
        glutMainLoop()
    """, "--keys", "a", "--mouse", "move 5 6, left down 1 2, move 3 4, left up 3 4, middle down 9 9, move 8 8, middle up 8 8, "
        "move 7 7, wheel down 2 2",
        "--menu", "7", "--keys", "b", "--menu", "Three", window=False)
    assert log == [
        ("menus", 1, 2, 3),
        ("key", b"a", 0, 0),
        ("entry", GLUT_ENTERED), ("passive", 5, 6), ("mouse", 0, 0, 1, 2), ("motion", 3, 4), ("mouse", 0, 1, 3, 4),
        ("passive", 7, 7),             # middle's press, move and release went to its menu, not to callbacks
        ("mouse", 4, 0, 2, 2), ("mouse", 4, 1, 2, 2),           # no wheel callback: buttons 4 down, up
        ("status", GLUT_MENU_IN_USE), ("sub", 7, 1), ("status", GLUT_MENU_NOT_IN_USE),
        ("key", b"b", 2, 2),
        ("status", GLUT_MENU_IN_USE), ("top", 3, 2), ("status", GLUT_MENU_NOT_IN_USE),
    ]


def test_menu_entry_missing_is_one_line(tmp_path, capsys):
    path = write_program(tmp_path, """
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
        glutInit(sys.argv)
        glutCreateWindow(b'x')
        glutDisplayFunc(display)
        glutCreateMenu(lambda v: None)
        glutAddMenuEntry("Only", 1)
        glutAttachMenu(GLUT_RIGHT_BUTTON)
        glutMainLoop()
    """, window=False, main_loop=False)
    code = run_cli("run", path, "-o", tmp_path / "o.png", "--menu", "5")
    assert_one_line_error(capsys, code, 2, ("--menu 5", "1 'Only'"))
    assert not (tmp_path / "o.png").exists()


def test_window_functions_headless(tmp_path, capsys):
    """glutReshapeWindow resizes at the next round with a reshape call (the saved frame takes
    the size); sub-windows have their own context and never reach the frame; glutSetWindow;
    glutMainLoopEvent-driven programs end after --frames rounds; glutInit's argv forms."""
    log = run_log(tmp_path, capsys, """
        log = []
        def display():
            log.append(("display", glutGetWindow(), glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)))
            glClearColor(0.0, 0.0, 1.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            if [e[0] for e in log[2:]].count("display") == 1:
                glutReshapeWindow(24, 16)
            glutSwapBuffers()
        def sub_display():
            log.append(("sub", glutGetWindow(), glutGet(GLUT_WINDOW_PARENT)))
            glClearColor(1.0, 0.0, 0.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glutSwapBuffers()
        log.append(glutInit([b"prog", b"-display", b":9", b"-iconic", b"x"]))
        glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
        glutInitWindowSize(40, 30)
        main = glutCreateWindow(b'x')
        glutDisplayFunc(display)
        glutReshapeFunc(lambda w, h: log.append(("reshape", glutGetWindow(), w, h)))
        child = glutCreateSubWindow(main, 0, 0, 10, 10)
        glutDisplayFunc(sub_display)
        glutSetWindow(main)
        glutSetWindowTitle("renamed"); glutSetCursor(GLUT_CURSOR_CROSSHAIR); glutWarpPointer(3, 4)
        glutPositionWindow(5, 6); glutShowWindow(); glutInitContextVersion(2, 1)
        log.append(("main", main, child, glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_CURSOR),
                    glutGet(GLUT_WINDOW_NUM_CHILDREN), glutGet(GLUT_INIT_MAJOR_VERSION)))
        try:
            while True:
                glutMainLoopEvent()
        finally:
            print(log)
    """, "--frames", 2, window=False)
    assert log[0] == [b"prog", b"x"]
    assert log[1] == ("main", 1, 2, 5, GLUT_CURSOR_CROSSHAIR, 1, 2)
    assert log[2:] == [("reshape", 1, 40, 30), ("display", 1, 40, 30), ("sub", 2, 1),
                       ("reshape", 1, 24, 16), ("display", 1, 24, 16), ("sub", 2, 1)]
    frame = load_png(tmp_path / "o.png")
    assert frame.shape == (16, 24, 4) and (frame[..., :3] == (0, 0, 255)).all()


def test_seed_makes_random_programs_reproducible(tmp_path):
    """--seed seeds random and numpy.random before the program: the same seed, the same
    stars; another seed, other stars."""
    frames = {}
    for label, seed in (("a", "0"), ("b", "0"), ("c", "7")):
        (tmp_path / label).mkdir()
        frames[label] = run_on_glenv(tmp_path / label, "random_stars.py", 2, size=(64, 48), args=("--seed", seed))
    assert np.array_equal(frames["a"], frames["b"])
    assert imagediff.compare(frames["a"], frames["c"]).bad_fraction > 0.005


def test_program_with_its_own_select_module(tmp_path):
    """A program's select.py (and string.py) are the program's own modules, while glenv and the
    standard library keep the real ones, during the run and after it."""
    import select
    import string

    (tmp_path / "select.py").write_text("COLOUR = (0.0, 1.0, 0.0, 1.0)\n")
    (tmp_path / "string.py").write_text("RED = 0.5\n")
    write_program(tmp_path, """
        import select, string
        import subprocess   # the standard library's own imports still find the real modules
        assert subprocess.run([sys.executable, "-c", "pass"]).returncode == 0
        def display():
            glClearColor(string.RED, *select.COLOUR[1:])
            glClear(GL_COLOR_BUFFER_BIT)
    """)
    assert run_cli("run", tmp_path / "prog.py", "-o", tmp_path / "o.png") == 0
    assert tuple(load_png(tmp_path / "o.png")[0, 0]) == (128, 255, 0, 255)
    assert sys.modules["select"] is select and sys.modules["string"] is string
    assert hasattr(select, "select") and hasattr(string, "ascii_letters")


@pytest.mark.parametrize("where", ["display", "idle", "import", "sleep"])
def test_timeout_ends_a_program_that_never_finishes(where, tmp_path, capsys):
    bodies = {
        "display": "def display():\n    while True:\n        pass\n",
        "idle": "def display():\n    glClear(GL_COLOR_BUFFER_BIT)\n    glutSwapBuffers()\n"
                "def idle():\n    while True:\n        pass\nglutIdleFunc(idle)\n",
        "import": "while True:\n    pass\ndef display():\n    pass\n",
        "sleep": "import time\ndef display():\n    time.sleep(3600)\n",
    }
    path = tmp_path / "prog.py"
    body = bodies[where]
    if where == "idle":  # idle is registered after the window exists
        body, extra = body.split("glutIdleFunc")[0], "glutIdleFunc(idle)\n"
    else:
        extra = ""
    path.write_text(PROGRAM_HEADER + body + WINDOW + extra + "glutMainLoop()\n")
    out = tmp_path / "o.png"
    code = run_cli("run", path, "-o", out, "--timeout", "1", "--frames", "3")
    err = assert_one_line_error(capsys, code, 124, ("did not finish within 1 s", "--timeout"))
    assert ("in display" in err) == (where in ("display", "sleep"))
    assert not out.exists()


def test_timeout_of_a_program_that_swallows_it(tmp_path):
    """A loop that catches every exception: the command ends the process, with exit 124."""
    path = tmp_path / "prog.py"
    path.write_text(PROGRAM_HEADER + "def display():\n    while True:\n        try:\n            while True:\n"
                    "                pass\n        except BaseException:\n            pass\n" + WINDOW + "glutMainLoop()\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(Path(cli.__file__).parents[1]),
                                                       os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, "-m", "glenv.cli", "run", str(path), "--timeout", "0.5", "-o", "o.png"],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path, env=env)
    assert done.returncode == 124, done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "ignores being stopped" in done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["prog.py"]


@pytest.mark.parametrize("args, message", [
    (["--timeout", "soon"], "--timeout must be a number"),
    (["--timeout", "0"], "--timeout must be more than 0"),
    (["--timeout", "-3"], "--timeout must be more than 0"),
    (["--seed", "x"], "--seed must be an integer"),
    (["--seed", "-1"], "--seed must be between"),
    (["--mouse", "left sideways 1 2"], "--mouse 'left sideways 1 2': expected"),
    (["--mouse", "move 1"], "--mouse 'move 1': expected"),
    (["--mouse", "left down one 2"], "expected BUTTON down|up|click X Y"),
    (["--mouse", " , "], "no events"),
    (["--menu", " "], "--menu needs"),
    (["--menu", "3"], "no menu attached"),
    (["--menu"], "expected one argument"),
])
def test_bad_input_options(args, message, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    prog = write_program(tmp_path, """
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
    """)
    code = run_cli("run", prog, *args)
    assert_one_line_error(capsys, code, 2, (message,))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["prog.py"]


def test_run_help_documents_the_mouse_syntax(capsys):
    with pytest.raises(SystemExit):
        cli.main(["run", "--help"])
    out = capsys.readouterr().out
    assert "left down 10 20, move 30 40, left up 30 40" in out and "wheel up X Y" in out
    assert "--timeout" in out and "--seed" in out and "--menu" in out


def test_program_objects_are_released_while_the_context_lives(tmp_path, capsys):
    """A texture object whose __del__ calls glDeleteTextures (as font classes do) is collected
    after the run while the window's context is still current: no 'Exception ignored'."""
    write_program(tmp_path, """
        class Texture:
            def __init__(self):
                self.name = glGenTextures(1)
                self.me = self   # a cycle: only the collector frees it
            def __del__(self):
                glDeleteTextures([self.name])
                print("deleted", flush=True)
        textures = []
        def display():
            textures.append(Texture())   # made once the window exists
            glClear(GL_COLOR_BUFFER_BIT)
    """)
    assert run_cli("run", tmp_path / "prog.py", "-o", tmp_path / "o.png") == 0
    captured = capsys.readouterr()
    assert "deleted" in captured.out
    assert "Exception ignored" not in captured.err and len(captured.err.strip().splitlines()) == 1


def test_reshape_after_the_size_option_and_freeglut_module(tmp_path, capsys):
    """--size is the size glutCreateWindow makes; a later glutFullScreen resizes the window at
    the next round, as the reference's real window does; `from OpenGL.GLUT.freeglut import *`
    gives freeglut's extension names."""
    log = run_log(tmp_path, capsys, """
        from OpenGL.GLUT.freeglut import glutLeaveMainLoop as leave, GLUT_ACTION_ON_WINDOW_CLOSE
        log = []
        def display():
            log.append(("display", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)))
            glutFullScreen()
            glClear(GL_COLOR_BUFFER_BIT)
        glutInit(sys.argv)
        glutInitWindowSize(40, 30)
        glutCreateWindow(b'x')
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION)
        glutDisplayFunc(display)
        glutReshapeFunc(lambda w, h: log.append(("reshape", w, h)))
        glutIdleFunc(lambda: leave() if len(log) > 3 else None)
        glutMainLoop()
    """, "--size", "20x10", "--frames", 5, window=False)
    assert log == [("reshape", 20, 10), ("display", 20, 10), ("reshape", 1024, 768), ("display", 1024, 768)]
    assert load_png(tmp_path / "o.png").shape == (768, 1024, 4)


def test_frames_are_read_at_the_swap_or_after_display(tmp_path):
    """The frame is the buffer at glutSwapBuffers (what is drawn after the swap is not shown);
    a display that does not swap gives what it drew (the reference reads the same)."""
    path = write_program(tmp_path, """
        def display():
            glClearColor(1.0, 0.0, 0.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glutSwapBuffers()
            glClearColor(0.0, 0.0, 1.0, 1.0)   # drawn after the swap: in the next frame's buffer
            glClear(GL_COLOR_BUFFER_BIT)
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
        glutCreateWindow(b'x')
        glutDisplayFunc(display)
        glutMainLoop()
    """, window=False, main_loop=False)
    assert run_cli("run", path, "-o", tmp_path / "o.png", "--size", "8x8") == 0
    assert (load_png(tmp_path / "o.png")[..., :3] == (255, 0, 0)).all()
    path.write_text(path.read_text().replace("    glutSwapBuffers()\n", ""))
    assert run_cli("run", path, "-o", tmp_path / "p.png", "--size", "8x8") == 0
    assert (load_png(tmp_path / "p.png")[..., :3] == (0, 0, 255)).all()


def test_font_metrics_and_bad_fonts():
    """freeglut's metrics without drawing: newline rules of the lengths, NULL strings, and a
    font of the wrong kind named in one clear error."""
    from glenv import glut

    assert glut.glutBitmapHeight(glut.GLUT_BITMAP_8_BY_13) == 14  # fgFontFixed8x13's Height
    assert glut.glutBitmapWidth(glut.GLUT_BITMAP_9_BY_15, ord("W")) == 9
    assert glut.glutBitmapLength(glut.GLUT_BITMAP_8_BY_13, b"abc\nlonger") == 8 * 6
    assert glut.glutBitmapLength(glut.GLUT_BITMAP_8_BY_13, None) == 0
    assert glut.glutStrokeWidth(glut.GLUT_STROKE_MONO_ROMAN, ord("A")) == 105  # 104.762 rounded
    assert glut.glutStrokeLength(glut.GLUT_STROKE_MONO_ROMAN, "ab\nc") == round(2 * 104.762)
    assert abs(glut.glutStrokeHeight(glut.GLUT_STROKE_ROMAN) - 152.381) < 1e-3
    with pytest.raises(ValueError, match="not a bitmap font.*GLUT_BITMAP_8_BY_13"):
        glut.glutBitmapWidth(glut.GLUT_STROKE_ROMAN, 65)
    with pytest.raises(ValueError, match="not a stroke font"):
        glut.glutStrokeWidth(12345, 65)
