#!/usr/bin/env python3
"""Run every GLUT program of a folder on Mesa (real freeglut on a private Xvfb) and under
`glenv run`, compare the frames, and write docs/corpus.md + docs/corpus.json.

    python tools/corpus.py                       # the PyPI corpus, this tree's glenv
    python tools/corpus.py --glenv /work/main --jobs 2 --reference-cache ~/.cache/glenv-corpus

For each program (a .py file whose source, or a sibling module it imports, calls
glutCreateWindow or glutMainLoop; other files are listed as "not GLUT"):

1. Mesa, twice: a child process imports the real PyOpenGL + freeglut (DISPLAY of the private
   Xvfb for the child only) and replaces only GLUT's loop with the script `glenv run` follows
   (glenv/glut's module comment): every window's reshape(w, h), visibility and window status,
   then per round: the simulated clock moves to i * 1000 / fps ms, pending glutReshapeWindow /
   glutFullScreen sizes apply, the timers registered before the round and due by then fire,
   every window's display, then idle; glutMainLoopEvent runs one round per call. The first
   top-level window's frame is read before each of its glutSwapBuffers (GL_BACK), or after its
   display when it did not swap (GL_FRONT after glFinish for a single-buffered visual); the
   last one read is the program's frame. glutGet(GLUT_ELAPSED_TIME) reads the simulated clock;
   random and numpy.random are seeded with 0. The second run starts its loop 0.5 s later, so
   that a program animated by the wall clock shows it: two frames that differ (the thresholds
   below) make the program "nondeterministic".
2. glenv: `python -m glenv.cli run PROGRAM --size WxH --frames N -o OUT.png` with the glenv
   tree of --glenv first on PYTHONPATH.
3. glenv.imagediff on RGB (a window shows no alpha): pass = RMS <= 2 and <= 0.5 % of pixels
   off by more than 8 levels.

A hang is a status: each child gets --timeout seconds. Mesa frames can be cached across runs
(--reference-cache DIR), keyed by the program's source and its folder's modules it imports, the
options, PyOpenGL's version, libgle's presence and this file's harness.
"""
from __future__ import annotations

import argparse
import concurrent.futures
import contextlib
import fnmatch
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
DEFAULT_CORPUS = "/work/corpus/PyOpenGL-Demo-3.1.1"
RMS_LIMIT, BAD_LIMIT, THRESHOLD = 2.0, 0.005, 8
WALL_CLOCK_DELAY = 0.5  # seconds the second Mesa run waits before its loop
GLUT_CALL = re.compile(rb"\bglut(CreateWindow|MainLoop)\b")
STATUSES = ("pass", "differs", "glenv error", "glenv hang", "mesa error", "nondeterministic",
            "not GLUT")


# -- the Mesa child ------------------------------------------------------------------------
# Runs in its own process: `python tools/corpus.py --mesa-child SPEC.json`. Everything it needs
# is imported before the program's folder goes on sys.path, so a program's own select.py (or
# any module named like a standard one) cannot break the harness.

def _mesa_child(spec_path):
    import ctypes
    import random
    import traceback

    import numpy
    from PIL import Image, PngImagePlugin  # noqa: F401  (the PNG writer, imported before the program's folder)

    import OpenGL.GLUT as GLUT
    import OpenGL.GLUT.freeglut as FREEGLUT
    import OpenGL.GL  # noqa: F401  (the program imports it anyway; load it before its folder)

    with open(spec_path) as f:
        spec = json.load(f)
    program, (width, height) = spec["program"], spec["size"]  # the first window's size
    frames, fps = spec["frames"], spec["fps"]
    result = {"ok": False, "error": "", "captured": 0, "window": None, "visual": None}

    libgl = ctypes.CDLL("libGL.so.1")  # raw GL: our reads neither check nor clear the program's errors
    GL_BACK, GL_FRONT, GL_READ_BUFFER, GL_RGBA, GL_UNSIGNED_BYTE = 0x0405, 0x0404, 0x0C02, 0x1908, 0x1401
    GL_PACK = (0x0D02, 0x0D03, 0x0D04, 0x0D05, 0x0D00, 0x0D01)  # ROW_LENGTH SKIP_ROWS SKIP_PIXELS ALIGNMENT SWAP LSB
    GL_PACK_BUFFER_BINDING, GL_PIXEL_PACK_BUFFER, GL_DOUBLEBUFFER = 0x88ED, 0x88EB, 0x0C32

    real = {name: getattr(GLUT, name) for name in dir(GLUT) if name.startswith("glut")}

    class ScriptDone(BaseException):
        """glutMainLoopEvent after the last round: a normal end, as under glenv."""

    # The windows as glenv's loop sees them: number -> {"size", "parent", "callbacks", "pending"},
    # in creation order; the first open top-level one is "main" (its frames are the saved ones).
    windows = {}
    GLOBAL_CALLBACKS = ("Idle", "MenuStatus", "MenuState")
    state = {"global": {}, "timers": [], "order": 0, "clock": 0.0, "leave": False, "started": False,
             "round": 0, "in_loop": False, "swapped": False, "frame": None, "double": False,
             "init_size": (300, 300)}

    def main_window():
        return next((n for n, w in windows.items() if w["parent"] == 0), None)

    def read(buffer):
        w, h = windows[main_window()]["size"]
        if buffer == GL_FRONT:
            libgl.glFinish()
        get = ctypes.c_int()
        libgl.glGetIntegerv(GL_READ_BUFFER, ctypes.byref(get))
        saved_read = get.value
        saved = []
        for pname in GL_PACK:
            libgl.glGetIntegerv(pname, ctypes.byref(get))
            saved.append(get.value)
            libgl.glPixelStorei(pname, 4 if pname == 0x0D05 else 0)
        libgl.glGetIntegerv(GL_PACK_BUFFER_BINDING, ctypes.byref(get))
        pack_buffer = get.value
        if pack_buffer:
            libgl.glBindBuffer(GL_PIXEL_PACK_BUFFER, 0)
        libgl.glReadBuffer(buffer)
        data = numpy.zeros((h, w, 4), numpy.uint8)
        libgl.glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, data.ctypes.data_as(ctypes.c_void_p))
        libgl.glReadBuffer(saved_read)
        for pname, value in zip(GL_PACK, saved):
            libgl.glPixelStorei(pname, value)
        if pack_buffer:
            libgl.glBindBuffer(GL_PIXEL_PACK_BUFFER, pack_buffer)
        state["frame"] = data[::-1].copy()
        result["captured"] += 1

    def read_main():
        read(GL_BACK if state["double"] else GL_FRONT)

    def recorder(name):
        def register(func, *args):
            if name in GLOBAL_CALLBACKS:
                table = state["global"]
            else:
                table = current_window(f"glut{name}Func")["callbacks"]
            if func is None:
                table.pop(name, None)
            else:
                table[name] = func
        return register

    def pump(size=None):
        """Let freeglut handle the X events (map, configure) until the window has `size`."""
        for _ in range(50):
            real["glutMainLoopEvent"]()
            if size is None or (real["glutGet"](GLUT.GLUT_WINDOW_WIDTH),
                                real["glutGet"](GLUT.GLUT_WINDOW_HEIGHT)) == tuple(size):
                return
            time.sleep(0.02)

    def new_window(number, size, parent):
        real["glutDisplayFunc"](lambda: None)  # freeglut aborts without a display callback
        for _ in range(4):
            real["glutMainLoopEvent"]()
            time.sleep(0.02)
        pump(size)
        windows[number] = {"size": tuple(size), "parent": parent, "callbacks": {}, "pending": None}
        if number == main_window() and result["window"] is None:
            double = ctypes.c_ubyte()
            libgl.glGetBooleanv(GL_DOUBLEBUFFER, ctypes.byref(double))  # what the visual has, not what was asked
            state["double"] = bool(double.value)
            bits = ctypes.c_int()
            result["visual"] = {"double": state["double"]}
            for name, pname in (("alpha", 0x0D55), ("depth", 0x0D56), ("stencil", 0x0D57), ("samples", 0x80A9)):
                libgl.glGetIntegerv(pname, ctypes.byref(bits))
                result["visual"][name] = bits.value
            result["window"] = [real["glutGet"](GLUT.GLUT_WINDOW_WIDTH), real["glutGet"](GLUT.GLUT_WINDOW_HEIGHT)]
        return number

    def glutInitWindowSize(w, h):
        state["init_size"] = (int(w), int(h))
        real["glutInitWindowSize"](w, h)

    def glutCreateWindow(title=b""):
        size = (width, height) if main_window() is None else state["init_size"]  # --size: the first window
        real["glutInitWindowSize"](*size)
        return new_window(real["glutCreateWindow"](title), size, 0)

    def glutCreateSubWindow(window, x, y, w, h):
        return new_window(real["glutCreateSubWindow"](window, x, y, w, h), (int(w), int(h)), int(window))

    def close(number):
        for child in [n for n, w in windows.items() if w["parent"] == number]:
            close(child)
        window = windows.pop(number, None)
        if window and "Close" in window["callbacks"]:
            window["callbacks"]["Close"]()

    def glutDestroyWindow(number):  # the GL context stays (as glenv's): only the loop forgets it
        if int(number) in windows:
            close(int(number))
            if main_window() is None:
                state["leave"] = True

    def glutTimerFunc(msecs, func, value):
        state["order"] += 1
        state["timers"].append([state["clock"] + max(0.0, float(msecs)), state["order"], func, value])

    def glutGet(what):
        if int(what) == int(GLUT.GLUT_ELAPSED_TIME):
            return int(state["clock"])
        return real["glutGet"](what)

    def glutSwapBuffers():
        if real["glutGetWindow"]() == main_window():
            state["swapped"] = True
            read_main()
        real["glutSwapBuffers"]()

    def current_window(name):
        window = windows.get(real["glutGetWindow"]())
        if window is None:
            raise RuntimeError(f"{name}: no current window")
        return window

    def glutReshapeWindow(w, h):  # applied at the next round, as glenv does
        current_window("glutReshapeWindow")["pending"] = (int(w), int(h))

    def glutFullScreen():
        current_window("glutFullScreen")["pending"] = (real["glutGet"](GLUT.GLUT_SCREEN_WIDTH),
                                                       real["glutGet"](GLUT.GLUT_SCREEN_HEIGHT))

    def shown(visible, status):  # the window stays mapped (glenv's displays hidden windows too)
        callbacks = current_window("glutShowWindow")["callbacks"]
        if "WindowStatus" in callbacks:
            callbacks["WindowStatus"](status)
        if "Visibility" in callbacks:
            callbacks["Visibility"](GLUT.GLUT_VISIBLE if visible else GLUT.GLUT_NOT_VISIBLE)

    def leave(*args):
        state["leave"] = True

    def reshape(number, size, resize):
        window = windows[number]
        real["glutSetWindow"](number)
        if resize:
            real["glutReshapeWindow"](*size)
            pump(size)
        window["size"] = tuple(size)
        if "Reshape" in window["callbacks"]:
            window["callbacks"]["Reshape"](*size)
        else:
            OpenGL.GL.glViewport(0, 0, *size)

    def fire_timers():
        due = sorted((t for t in state["timers"] if t[0] <= state["clock"]), key=lambda t: (t[0], t[1]))
        for timer in due:  # only those registered before the round: one registered now waits
            if state["leave"]:
                return
            state["timers"].remove(timer)
            timer[2](timer[3])

    def start():
        state["started"] = True
        time.sleep(spec["delay"])  # the second run starts later: a frame drawn from the wall clock shows it
        for number in list(windows):
            if state["leave"] or number not in windows:
                return
            reshape(number, windows[number]["size"], False)
            callbacks = windows[number]["callbacks"]
            if "Visibility" in callbacks and not state["leave"]:
                callbacks["Visibility"](GLUT.GLUT_VISIBLE)
            if "WindowStatus" in callbacks and not state["leave"]:
                callbacks["WindowStatus"](GLUT.GLUT_FULLY_RETAINED)

    def one_round(index):
        state["clock"] = index * 1000.0 / fps
        for number in list(windows):
            window = windows.get(number)
            if window and window["pending"] is not None and not state["leave"]:
                size, window["pending"] = window["pending"], None
                if size != window["size"]:
                    reshape(number, size, True)
        fire_timers()
        main = main_window()
        for number in list(windows):
            if state["leave"]:
                return
            if number not in windows:
                continue
            display = windows[number]["callbacks"].get("Display")
            if display is None:
                raise RuntimeError(f"glutMainLoop: no display callback registered for window {number} "
                                   "(glutDisplayFunc)")
            real["glutSetWindow"](number)
            if number == main:
                state["swapped"] = False
            display()
            if number == main and not state["swapped"] and number in windows:
                read_main()
        if main in windows:
            real["glutSetWindow"](main)

    def glutMainLoop():
        if state["in_loop"]:
            raise RuntimeError("glutMainLoop: already running")
        state["in_loop"] = True
        try:
            if not state["started"]:
                start()
            while state["round"] < frames and not state["leave"]:
                state["round"] += 1
                one_round(state["round"] - 1)
                idle = state["global"].get("Idle")
                if idle is not None and not state["leave"]:
                    idle()
        finally:
            state["in_loop"] = False

    def glutMainLoopEvent():  # one round per call, as glenv's
        if state["in_loop"] or not windows:
            return
        if state["round"] >= frames or state["leave"]:
            raise ScriptDone()
        if not state["started"]:
            start()
        state["round"] += 1
        one_round(state["round"] - 1)

    patch = {name: recorder(name[4:-4]) for name in real if name.endswith("Func") and name != "glutTimerFunc"}
    patch["glutWMCloseFunc"] = recorder("Close")
    patch.update(glutInitWindowSize=glutInitWindowSize, glutCreateWindow=glutCreateWindow,
                 glutCreateSubWindow=glutCreateSubWindow, glutDestroyWindow=glutDestroyWindow,
                 glutTimerFunc=glutTimerFunc, glutGet=glutGet, glutSwapBuffers=glutSwapBuffers,
                 glutReshapeWindow=glutReshapeWindow, glutFullScreen=glutFullScreen,
                 glutMainLoop=glutMainLoop, glutMainLoopEvent=glutMainLoopEvent,
                 glutCheckLoop=glutMainLoopEvent, glutLeaveMainLoop=leave, glutExit=leave,
                 glutShowWindow=lambda: shown(True, GLUT.GLUT_FULLY_RETAINED),
                 glutHideWindow=lambda: shown(False, GLUT.GLUT_HIDDEN),
                 glutIconifyWindow=lambda: shown(False, GLUT.GLUT_HIDDEN),
                 glutPositionWindow=lambda x, y: None, glutPushWindow=lambda: None, glutPopWindow=lambda: None)
    for module in (GLUT, FREEGLUT):
        for name, value in patch.items():
            if hasattr(module, name):
                setattr(module, name, value)

    def finish():
        if state["frame"] is not None:
            Image.fromarray(state["frame"], "RGBA").save(spec["output"])
            result["ok"] = True
        elif not result["error"]:
            result["error"] = ("drew no frame: it never called glutCreateWindow" if result["window"] is None
                               else "drew no frame: it never entered glutMainLoop")
        with open(spec["result"], "w") as f:
            json.dump(result, f)
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(0)  # no freeglut / interpreter teardown: the frame is saved

    folder = os.path.dirname(program)
    # The program's own modules win over what the harness loaded, as in `python program.py`
    # (a select.py of its own is the one it imports); the harness keeps its references.
    own = {n[:-3] for n in os.listdir(folder) if n.endswith(".py")}
    own |= {n for n in os.listdir(folder) if os.path.isfile(os.path.join(folder, n, "__init__.py"))}
    for name in list(sys.modules):
        if name.partition(".")[0] in own - {"OpenGL"} and name not in sys.builtin_module_names:
            del sys.modules[name]
    sys.path[:] = [folder] + [p for p in sys.path if os.path.abspath(p or ".") != HERE]
    os.chdir(folder)
    sys.argv = [program]
    random.seed(0)
    numpy.random.seed(0)
    with open(program, "rb") as f:
        code = compile(f.read(), program, "exec")
    try:
        exec(code, {"__name__": "__main__", "__file__": program, "__builtins__": __builtins__})
    except ScriptDone:
        pass
    except SystemExit as exc:  # as glenv run: sys.exit(0) after a frame is fine, another status is not
        if exc.code not in (None, 0):
            result["error"], state["frame"] = f"exited with status {exc.code}", None
        elif state["frame"] is None:
            result["error"] = "called sys.exit() before drawing a frame"
    except BaseException as exc:
        lines = str(exc).strip().splitlines()
        where = [fr for fr in traceback.extract_tb(exc.__traceback__) if fr.filename == program]
        at = f" (at line {where[-1].lineno})" if where else ""
        result["error"] = f"{type(exc).__name__}: {lines[0] if lines else ''}{at}"
        state["frame"] = None  # a program that raised has no frame, as under glenv run
    finish()


# -- discovery -----------------------------------------------------------------------------

_IMPORT = re.compile(rb"^\s*(?:from\s+(\w+)\s+import|import\s+(\w+))", re.M)


def _imports(source):
    return {a or b for a, b in _IMPORT.findall(source)}


_RANDOM = re.compile(rb"^\s*(?:import\s+random|from\s+random\s|import\s+numpy|from\s+numpy\.random\s)|\brandom\.\w+\(",
                     re.M)


def _program_sources(path):
    """The program's source and those of the modules of its folder that it imports."""
    with open(path, "rb") as f:
        source = f.read()
    sources = [source]
    folder = os.path.dirname(path)
    for name in _imports(source):
        sibling = os.path.join(folder, name.decode() + ".py")
        if os.path.isfile(sibling) and os.path.abspath(sibling) != os.path.abspath(path):
            with open(sibling, "rb") as f:
                sources.append(f.read())
    return sources


def uses_random(path):
    """The program (or a module of its folder it imports) calls Python's or numpy's random."""
    return any(_RANDOM.search(src) and re.search(rb"\brandom\b", src) for src in _program_sources(path))


def is_glut_program(path):
    """The file calls glutCreateWindow/glutMainLoop, or imports a sibling module that does."""
    return any(GLUT_CALL.search(src) for src in _program_sources(path))


def discover(root, only=None):
    """[(relative path, absolute path, is GLUT)] of every .py file under root, sorted."""
    found = []
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and d != "__pycache__")
        for name in sorted(files):
            if not name.endswith(".py"):
                continue
            path = os.path.join(folder, name)
            rel = os.path.relpath(path, root)
            if only and not any(fnmatch.fnmatch(rel, g) for g in only):
                continue
            found.append((rel, path, is_glut_program(path)))
    return sorted(found)


# -- Xvfb ------------------------------------------------------------------------------------

@contextlib.contextmanager
def private_xvfb():
    """A private `Xvfb -screen 0 1024x768x24` on a display it picks itself (-displayfd, so two
    runs at once can never share one); yields ':N'. Stopped by its own pid."""
    if shutil.which("Xvfb") is None:
        raise SystemExit("corpus: Xvfb is not installed (Debian: apt-get install xvfb)")
    read, write = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, stdin=subprocess.DEVNULL,
                            start_new_session=True, pass_fds=(write,))
    os.close(write)
    with os.fdopen(read) as pipe:
        number = pipe.readline().strip()  # written once the server accepts connections
    if not number.isdigit():
        proc.kill()
        proc.wait()
        raise SystemExit("corpus: could not start Xvfb")
    n = int(number)
    try:
        yield f":{n}"
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


# -- running one side ----------------------------------------------------------------------

def _run_child(cmd, env, timeout, cwd=None):
    """(returncode or None on timeout, stdout+stderr text, seconds)."""
    start = time.monotonic()
    proc = subprocess.Popen(cmd, env=env, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, start_new_session=True)
    try:
        out, _ = proc.communicate(timeout=timeout)
        code = proc.returncode
    except subprocess.TimeoutExpired:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)  # the child's own session: it and what it started
        out, _ = proc.communicate()
        code = None
    return code, out.decode("utf-8", "replace"), time.monotonic() - start


def _printed(text):
    """' (it printed: "...")' with the program's last line of output, or ''."""
    lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.startswith("glenv run:")]
    return f' (it printed: "{lines[-1][:100]}")' if lines else ""


def _last_line(text):
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    return lines[-1] if lines else ""


def run_mesa(path, opts, display, workdir, tag):
    """One reference run: {'ok', 'error', 'png', 'seconds'}."""
    spec = {"program": path, "size": list(opts.size), "frames": opts.frames, "fps": opts.fps,
            "delay": WALL_CLOCK_DELAY if tag == 2 else 0.0,
            "output": os.path.join(workdir, f"mesa{tag}.png"),
            "result": os.path.join(workdir, f"mesa{tag}.json")}
    spec_path = os.path.join(workdir, f"mesa{tag}-spec.json")
    with open(spec_path, "w") as f:
        json.dump(spec, f)
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "PYTHONPATH")}
    env["DISPLAY"] = display
    code, out, seconds = _run_child([sys.executable, os.path.abspath(__file__), "--mesa-child", spec_path],
                                    env, opts.timeout)
    if code is None:
        return {"ok": False, "error": f"hang: no result after {opts.timeout:g} s", "seconds": seconds}
    try:
        with open(spec["result"]) as f:
            result = json.load(f)
    except (OSError, ValueError):
        return {"ok": False, "error": _last_line(out) or f"died with status {code}", "seconds": seconds}
    error = result["error"]
    if not result["ok"] and ("before drawing" in error or "drew no frame" in error or error.startswith("exited")):
        error += _printed(out)
    return {"ok": result["ok"], "error": error, "png": spec["output"] if result["ok"] else None,
            "window": result["window"], "visual": result["visual"], "seconds": seconds}


def run_glenv(path, opts, workdir):
    out_png = os.path.join(workdir, "glenv.png")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "PYOPENGL_PLATFORM")}
    env["PYTHONPATH"] = os.pathsep.join([opts.glenv] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    cmd = [sys.executable, "-m", "glenv.cli", "run", path, "--size", f"{opts.size[0]}x{opts.size[1]}",
           "--frames", str(opts.frames), "--fps", str(opts.fps), "-o", out_png]
    code, out, seconds = _run_child(cmd, env, opts.timeout, cwd=workdir)
    if code is None:
        return {"status": "hang", "error": f"no result after {opts.timeout:g} s", "seconds": seconds}
    if code != 0 or not os.path.isfile(out_png):
        error = first_error_line(out) or f"exit status {code}"
        if "sys.exit()" in error or "drew no frame" in error:
            error += _printed(out)
        # `glenv run --timeout` (issue 10) ends a program that loops forever with a message
        hung = re.search(r"\btimed? ?out\b", error, re.I) and "raised" not in error
        return {"status": "hang" if hung else "error", "error": error, "seconds": seconds}
    return {"status": "ok", "png": out_png, "error": "", "seconds": seconds}


def first_error_line(text):
    """glenv run's one-line error ('glenv run: ...'), else the last line of a traceback."""
    for line in text.splitlines():
        if line.startswith("glenv ") and " wrote " not in line:
            return line.strip()
    return _last_line(text)


# -- comparing -------------------------------------------------------------------------------

def _load(path):
    from glenv.imagediff import load_png

    return load_png(path)


def compare(a_png, b_png):
    """DiffStats of the RGB channels, and whether the alpha channels differ."""
    from glenv.imagediff import compare as diff

    a, b = _load(a_png), _load(b_png)
    if a.shape[:2] != b.shape[:2]:
        return None, False
    rgb = lambda x: x[..., :3] if x.ndim == 3 and x.shape[2] >= 3 else x  # noqa: E731
    alpha = lambda x: x[..., 3] if x.ndim == 3 and x.shape[2] == 4 else None  # noqa: E731
    aa, ab = alpha(a), alpha(b)
    alpha_differs = not (aa is None and ab is None) and (
        aa is None or ab is None or bool((aa.astype(int) - ab.astype(int) != 0).any()))
    return diff(rgb(a), rgb(b), THRESHOLD), alpha_differs


def passes(stats):
    return stats is not None and not stats.nonfinite and stats.rms <= RMS_LIMIT and stats.bad_fraction <= BAD_LIMIT


# -- reasons ---------------------------------------------------------------------------------

_REASONS = [
    (r"No module named '([\w.]+)'", "missing module {0}"),
    (r"'([\w.]+)' is not a package", "missing module ({0} is not a package)"),
    (r"cannot import name '(\w+)' from '([\w.]+)'", "missing name {0} in {1}"),
    (r"name '(\w+)' is not defined", "missing name {0}"),
    (r"module '([\w.]+)' has no attribute '(\w+)'", "missing name {1} in {0}"),
    (r"has no attribute '(\w+)'", "missing attribute {0}"),
    (r"GLError|invalid (enum|value|operation)", "GL error"),
    (r"TypeError: (.*?)(?: \(at \S+ line|$)", "call form: {0}"),
    (r"ValueError: (.*?)(?: \(at \S+ line|$)", "bad value: {0}"),
    (r"NotImplementedError", "not implemented"),
    (r"drew no frame", "no frame"),
    (r"sys\.exit\(\) before drawing a frame \(it printed: \"(.*)\"\)", "the program gave up: \"{0}\""),
    (r"sys\.exit\(\) before drawing a frame", "the program called sys.exit()"),
]


def classify_error(line):
    """A short class of glenv's error line ('missing module OpenGL._bytes'), for the reason column."""
    for pattern, text in _REASONS:
        m = re.search(pattern, line)
        if m:
            return text.format(*(g.strip()[:80] for g in m.groups() if g is not None))
    m = re.search(r"raised (\w+)", line)
    return f"other error ({m.group(1)})" if m else "other error"


# -- one program ----------------------------------------------------------------------------

HARNESS_VERSION = None


def _harness_version():
    global HARNESS_VERSION
    if HARNESS_VERSION is None:
        import inspect

        import OpenGL

        import ctypes.util

        # the harness, PyOpenGL, and whether libgle is there (GLE programs fail on Mesa without it)
        src = inspect.getsource(_mesa_child) + OpenGL.__version__ + str(ctypes.util.find_library("gle"))
        HARNESS_VERSION = hashlib.sha256(src.encode()).hexdigest()[:16]
    return HARNESS_VERSION


def cache_key(path, opts):
    h = hashlib.sha256()
    h.update(f"{_harness_version()} {opts.size} {opts.frames} {opts.fps}\n".encode())
    for source in _program_sources(path):  # the program and the modules of its folder it imports
        h.update(hashlib.sha256(source).digest())
    return h.hexdigest()[:24]


def reference(path, opts, display, workdir):
    """Two Mesa runs (or the cached pair): {'ok', 'error', 'png', 'png2', 'cached'}."""
    cache = opts.reference_cache
    key = cache_key(path, opts) if cache else None
    if cache:
        meta = os.path.join(cache, key + ".json")
        if os.path.isfile(meta):
            with open(meta) as f:
                ref = json.load(f)
            for k in ("png", "png2"):
                if ref.get(k):
                    ref[k] = os.path.join(cache, ref[k])
            if all(ref.get(k) is None or os.path.isfile(ref[k]) for k in ("png", "png2")):
                ref["cached"] = True
                return ref
    first = run_mesa(path, opts, display, workdir, 1)
    window = first.get("window")
    if first["ok"] and window and tuple(window) != tuple(opts.size):
        first["ok"], first["error"] = False, f"the window is {window[0]}x{window[1]}, not the size asked for"
    ref = {"ok": first["ok"], "error": first["error"], "png": first.get("png"), "png2": None,
           "window": first.get("window"), "visual": first.get("visual"), "seconds": first["seconds"],
           "cached": False}
    if first["ok"]:
        second = run_mesa(path, opts, display, workdir, 2)
        ref["seconds"] += second["seconds"]
        if second["ok"]:
            ref["png2"] = second["png"]
        else:
            ref["ok"], ref["error"] = False, "second run: " + second["error"]
    if cache:
        os.makedirs(cache, exist_ok=True)
        stored = dict(ref)
        for k in ("png", "png2"):
            if ref.get(k):
                stored[k] = f"{key}-{k}.png"
                shutil.copyfile(ref[k], os.path.join(cache, stored[k]))
        _write_atomic(os.path.join(cache, key + ".json"), json.dumps(stored))
    return ref


def load_notes(path):
    """{program: note} from a notes file: 'PROGRAM: what a person found', '#' comments."""
    notes = {}
    if path and os.path.isfile(path):
        with open(path, encoding="utf-8") as f:
            for line in f:
                line = line.strip()
                if line and not line.startswith("#") and ":" in line:
                    program, note = line.split(":", 1)
                    notes[program.strip()] = note.strip()
    return notes


def new_row(program, **fields):
    """One row of the table (and of the JSON)."""
    row = {"program": program, "status": None, "rms": None, "bad": None, "error": "", "reason": "",
           "mesa_seconds": None, "glenv_seconds": None, "mesa_visual": None}
    row.update(fields)
    return row


def run_program(rel, path, opts, display):
    row = new_row(rel)
    with tempfile.TemporaryDirectory(prefix="glenv-corpus-") as workdir:
        ref = reference(path, opts, display, workdir)
        gl = run_glenv(path, opts, workdir)
        row["mesa_seconds"] = None if ref.get("cached") else round(ref["seconds"], 2)
        row["glenv_seconds"] = round(gl["seconds"], 2)
        row["error"] = gl["error"]
        row["mesa_visual"] = visual = ref.get("visual")
        stats = None
        if gl["status"] == "ok" and ref.get("png"):
            stats, alpha_differs = compare(gl["png"], ref["png"])
            if stats is not None:
                row["rms"], row["bad"] = round(stats.rms, 3), round(100 * stats.bad_fraction, 3)
        if not ref["ok"]:
            row["status"] = "mesa error"
            row["reason"] = "Mesa: " + ref["error"]
        else:
            twice, _ = compare(ref["png2"], ref["png"])
            if not passes(twice):
                row["status"] = "nondeterministic"
                row["reason"] = ("two Mesa runs differ: " +
                                 (f"RMS {twice.rms:.2f}, {100 * twice.bad_fraction:.2f} %" if twice else "sizes"))
            elif gl["status"] == "hang":
                row["status"], row["reason"] = "glenv hang", "hang"
            elif gl["status"] == "error":
                row["status"], row["reason"] = "glenv error", classify_error(gl["error"])
            elif stats is None:
                row["status"], row["reason"] = "differs", "frame size differs"
            elif passes(stats):
                row["status"] = "pass"
                if alpha_differs:
                    row["reason"] = "RGB matches; alpha differs"
            else:
                row["status"], row["reason"] = "differs", "wrong frame"
        if gl["status"] == "hang" and not row["reason"].startswith("hang"):
            row["reason"] += "; glenv hangs"
        if row["status"] == "differs" and visual:  # the window freeglut gave, where glenv's may differ
            if visual.get("samples"):
                row["reason"] += f"; Mesa's window is multisampled ({visual['samples']} samples, GLUT_MULTISAMPLE)"
            if not visual.get("depth"):
                row["reason"] += "; Mesa's window has no depth buffer (no GLUT_DEPTH)"
        if row["status"] == "differs" and not opts.glenv_seeds and uses_random(path):
            row["reason"] += "; uses random numbers, which glenv run does not seed"
        if row["status"] != "pass" and rel in opts.notes:
            row["reason"] += "; note: " + opts.notes[rel]
        if opts.out:
            dest = os.path.join(opts.out, re.sub(r"[^A-Za-z0-9_.+-]+", "_", rel[:-3]))
            second = ref.get("png2") if row["status"] == "nondeterministic" else None
            for kind, src in (("expected", ref.get("png")), ("expected2", second), ("actual", gl.get("png"))):
                if src and os.path.isfile(src):
                    os.makedirs(opts.out, exist_ok=True)
                    shutil.copyfile(src, f"{dest}-{kind}.png")
            if stats is not None and row["status"] != "pass":
                from glenv.imagediff import _error_map, heatmap, save_png

                a, e = (_load(p)[..., :3].astype(float) for p in (gl["png"], ref["png"]))
                save_png(f"{dest}-diff.png", heatmap(_error_map(a, e), vmax=2.0 * THRESHOLD))
    return row


# -- the report ------------------------------------------------------------------------------

def _write_atomic(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".corpus.", dir=folder)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def summary(rows):
    glut = [r for r in rows if r["status"] != "not GLUT"]
    det = [r for r in glut if r["status"] not in ("mesa error", "nondeterministic")]
    passed = [r for r in det if r["status"] == "pass"]
    share = 100.0 * len(passed) / len(det) if det else 0.0
    return {"programs": len(rows), "glut": len(glut), "deterministic": len(det), "pass": len(passed),
            "pass_percent": round(share, 1),
            "counts": {s: sum(r["status"] == s for r in rows) for s in STATUSES}}


def _cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown(rows, info):
    s = info["summary"]
    lines = [
        "# The corpus: real PyOpenGL GLUT programs, glenv against Mesa",
        "",
        f"**{s['programs']} programs ({s['glut']} GLUT), {s['deterministic']} Mesa-deterministic, "
        f"{s['pass']} pass = {s['pass_percent']:.1f} %.**",
        "",
        f"Corpus `{info['corpus']}`; glenv `{info['glenv']}` ({info['glenv_commit']}); "
        f"{info['size'][0]}x{info['size'][1]}, {info['frames']} frame(s) at {info['fps']:g} fps; "
        f"PyOpenGL {info['pyopengl']} on Mesa (freeglut, Xvfb); {info['date']}; "
        f"{info['seconds']:.0f} s with --jobs {info['jobs']}.",
        "",
        "Made by `python tools/corpus.py` (README: *The corpus tool*). Pass: RMS <= 2 and <= 0.5 % "
        "of pixels off by more than 8 levels, on RGB. Mesa errors and programs whose two Mesa "
        "frames differ are left out of the score.",
        "",
        "Counts: " + ", ".join(f"{k} {v}" for k, v in s["counts"].items() if v) + ".",
        "",
    ]
    failing = {}
    for r in rows:
        if r["status"] in ("differs", "glenv error", "glenv hang"):
            failing.setdefault(r["reason"].split("; note:")[0], []).append(r["program"])
    if failing:
        lines += ["Why the Mesa-deterministic programs that do not pass fail, most programs first:", "",
                  "| reason | programs | which |", "|---|---|---|"]
        for reason, programs in sorted(failing.items(), key=lambda kv: (-len(kv[1]), kv[0])):
            names = ", ".join(programs)
            lines.append(f"| {_cell(reason)} | {len(programs)} | {_cell(names)} |")
        lines.append("")
    lines += [
        "| program | status | RMS | bad % | first error line (glenv) | reason |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        rms = "" if r["rms"] is None else f"{r['rms']:.2f}"
        bad = "" if r["bad"] is None else f"{r['bad']:.2f}"
        error = r["error"] if len(r["error"]) <= 160 else r["error"][:157] + "..."
        lines.append(f"| {_cell(r['program'])} | {r['status']} | {rms} | {bad} | {_cell(error)} | "
                     f"{_cell(r['reason'])} |")
    return "\n".join(lines) + "\n"


def _git_commit(tree):
    try:
        out = subprocess.run(["git", "-C", tree, "log", "-1", "--format=%h %cs"], capture_output=True,
                             text=True, timeout=10)
        return out.stdout.strip() or "not a git tree"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def parse_args(argv):
    p = argparse.ArgumentParser(prog="tools/corpus.py", description=__doc__.split("\n\n")[0])
    p.add_argument("corpus", nargs="?", default=DEFAULT_CORPUS, help=f"folder of programs (default {DEFAULT_CORPUS})")
    p.add_argument("--size", default="320x240", help="window size WxH (default 320x240)")
    p.add_argument("--frames", type=int, default=1, help="frames per program (default 1)")
    p.add_argument("--fps", type=float, default=60.0, help="simulated frame rate (default 60, as glenv run)")
    p.add_argument("--jobs", "-j", type=int, default=2, help="programs run in parallel (default 2)")
    p.add_argument("--timeout", type=float, default=30.0, help="seconds per child process (default 30)")
    p.add_argument("--only", action="append", default=None, metavar="GLOB",
                   help="programs whose path (relative to the corpus) matches; repeatable")
    p.add_argument("--glenv", default=REPO, help="the glenv tree to test (default: this repository)")
    p.add_argument("--reference-cache", default=None, metavar="DIR", help="reuse Mesa frames stored here")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="write expected/actual/diff PNGs here (never inside the repository)")
    p.add_argument("--notes", default=os.path.join(HERE, "corpus_notes.txt"),
                   help="what people found per program ('PROGRAM: note' lines), shown in the reason "
                        "column while the program does not pass (default tools/corpus_notes.txt)")
    p.add_argument("--report", default=os.path.join(REPO, "docs", "corpus.md"),
                   help="the Markdown table (default docs/corpus.md; the JSON goes beside it)")
    opts = p.parse_args(argv)
    try:
        w, h = (int(v) for v in opts.size.lower().split("x"))
        assert w > 0 and h > 0
    except (ValueError, AssertionError):
        p.error(f"--size must be WxH, got {opts.size!r}")
    opts.size = (w, h)
    if opts.frames < 1 or opts.jobs < 1 or not opts.timeout > 0 or not opts.fps > 0:
        p.error("--frames and --jobs must be >= 1, --timeout and --fps > 0")
    opts.corpus = os.path.abspath(opts.corpus)
    opts.glenv = os.path.abspath(opts.glenv)
    if not os.path.isdir(opts.corpus):
        p.error(f"{opts.corpus}: no such folder")
    if not os.path.isfile(os.path.join(opts.glenv, "glenv", "cli.py")):
        p.error(f"--glenv {opts.glenv}: no glenv/cli.py there")
    if opts.out:
        opts.out = os.path.abspath(opts.out)
        if (opts.out + os.sep).startswith(REPO + os.sep):
            p.error(f"--out {opts.out}: corpus images must stay outside the repository")
    if opts.reference_cache:
        opts.reference_cache = os.path.abspath(opts.reference_cache)
    return opts


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["--mesa-child"]:
        return _mesa_child(argv[1])
    opts = parse_args(argv)
    opts.notes = load_notes(opts.notes)
    with open(os.path.join(opts.glenv, "glenv", "runner.py"), encoding="utf-8") as f:
        opts.glenv_seeds = "seed" in f.read()  # `glenv run --seed` (issue 10) seeds as the reference does
    sys.path.insert(0, REPO)  # glenv.imagediff of this tree (the tree under test runs in children)
    programs = discover(opts.corpus, opts.only)
    if not programs:
        raise SystemExit(f"corpus: no .py files under {opts.corpus}" + (f" match {opts.only}" if opts.only else ""))
    start = time.monotonic()
    commit = _git_commit(opts.glenv)
    rows = {}
    glut = [(rel, path) for rel, path, is_glut in programs if is_glut]
    for rel, path, is_glut in programs:
        if not is_glut:
            rows[rel] = new_row(rel, status="not GLUT", reason="never calls glutCreateWindow/glutMainLoop")
    with private_xvfb() as display, concurrent.futures.ThreadPoolExecutor(opts.jobs) as pool:
        futures = {pool.submit(run_program, rel, path, opts, display): rel for rel, path in glut}
        for n, future in enumerate(concurrent.futures.as_completed(futures), 1):
            row = future.result()
            rows[row["program"]] = row
            print(f"[{n}/{len(glut)}] {row['program']}: {row['status']}"
                  + (f" ({row['reason']})" if row["reason"] else ""), file=sys.stderr, flush=True)
    seconds = time.monotonic() - start
    import OpenGL

    ordered = [rows[rel] for rel, _, _ in programs]
    if _git_commit(opts.glenv) != commit:  # the tree moved under the run: the rows mix two versions
        print(f"corpus: warning: {opts.glenv} changed during the run ({commit} -> {_git_commit(opts.glenv)}); "
              "run again", file=sys.stderr)
        commit += f" (changed during the run to {_git_commit(opts.glenv)}: rerun)"
    info = {"corpus": opts.corpus, "glenv": opts.glenv, "glenv_commit": commit,
            "size": list(opts.size), "frames": opts.frames, "fps": opts.fps, "jobs": opts.jobs,
            "pyopengl": OpenGL.__version__, "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
            "seconds": round(seconds, 1), "summary": summary(ordered)}
    os.makedirs(os.path.dirname(os.path.abspath(opts.report)), exist_ok=True)
    json_path = os.path.splitext(opts.report)[0] + ".json"
    _write_atomic(opts.report, markdown(ordered, info))
    _write_atomic(json_path, json.dumps({**info, "programs": ordered}, indent=1) + "\n")
    s = info["summary"]
    print(f"corpus: {s['programs']} programs, {s['deterministic']} Mesa-deterministic, {s['pass']} pass "
          f"({s['pass_percent']:.1f} %) in {seconds:.0f} s; wrote {opts.report} and {json_path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
