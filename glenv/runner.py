"""`glenv run SCRIPT.py`: an unmodified PyOpenGL GLUT program, headless, frames to PNG
(GLFW and pygame programs too: glenv.toolkits, chosen by the program's imports).

    glenv run teapot.py --frames 30 -o frames/%04d.png --size 320x240 --keys "ab" --special UP
    glenv run viewer.py --mouse "left down 10 20, move 30 40, left up 30 40" --menu 2 --seed 1

The program's `import OpenGL.GL` / `OpenGL.GLU` / `OpenGL.GLUT` resolve to glenv's modules
for this run only (glenv.compat.pyopengl_modules); it runs in its own folder (relative texture
paths work) with sys.argv = [SCRIPT, *args]; glenv.glut's headless loop (see its module
comment) drives the callbacks. Frames are kept in memory and written at the end, each file
atomically (temp file + os.replace), so a run that fails writes nothing and leaves existing
files as they were.

Every run is reproducible and bounded: Python's `random` and `numpy.random` are seeded
(--seed, default 0) just before the program starts, and a watchdog (--timeout, default 60 s)
ends a program that never finishes (in its loop, a callback or at import) with one line and
exit status 124. The program's folder is sys.path[0], as under `python SCRIPT`, so its own
modules win for its imports, even one named like a standard module (a select.py); what glenv
itself needs is imported before that, and such shadowed modules are hidden from sys.modules
only while the program runs, so glenv and the standard library keep the real ones.

The parts that do not depend on the toolkit (options, seeding, the watchdog, the program's
environment, writing frames) are separate from the GLUT session below them.

This module imports neither moderngl nor PyOpenGL: `execute_program` also runs a program on
Mesa's real GL in the test oracle (only OpenGL.GLUT mapped to glenv.glut there).
"""
from __future__ import annotations

import argparse
import codecs
import contextlib
import ctypes
import gc
import importlib
import importlib.machinery
import os
import random
import re
import signal
import sys
import threading
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from . import enums as E

SPECIAL_KEYS = {
    "UP": E.GLUT_KEY_UP, "DOWN": E.GLUT_KEY_DOWN, "LEFT": E.GLUT_KEY_LEFT, "RIGHT": E.GLUT_KEY_RIGHT,
    "PAGE_UP": E.GLUT_KEY_PAGE_UP, "PAGE_DOWN": E.GLUT_KEY_PAGE_DOWN, "HOME": E.GLUT_KEY_HOME,
    "END": E.GLUT_KEY_END, "INSERT": E.GLUT_KEY_INSERT,
    **{f"F{i}": getattr(E, f"GLUT_KEY_F{i}") for i in range(1, 13)},
}


class RunError(Exception):
    """A run that failed; `str()` is the one line to show, `code` the exit status."""

    def __init__(self, message, code=1):
        super().__init__(message)
        self.code = code


def parse_size(text):
    """'320x240' -> (320, 240)."""
    try:
        w, h = (int(part) for part in str(text).lower().split("x"))
    except ValueError:
        raise RunError(f"--size must be WIDTHxHEIGHT (e.g. 320x240), got {text!r}", 2) from None
    if not (0 < w <= 16384 and 0 < h <= 16384):
        raise RunError(f"--size {w}x{h}: width and height must be between 1 and 16384", 2)
    return w, h


def parse_keys(text):
    """Keyboard characters; Python escapes are understood ('\\x1b' is Escape, '\\r' Enter)."""
    if not text:
        return []
    try:
        decoded = codecs.decode(text, "unicode_escape")
    except UnicodeDecodeError as exc:
        raise RunError(f"--keys {text!r}: bad escape ({exc.reason})", 2) from None
    try:
        return [ch.encode("latin-1") for ch in decoded]
    except UnicodeEncodeError:
        raise RunError(f"--keys {text!r}: GLUT keys are single-byte (latin-1) characters", 2) from None


def parse_special(text):
    """'UP,LEFT,F1' -> [GLUT_KEY_UP, GLUT_KEY_LEFT, GLUT_KEY_F1]."""
    if not text:
        return []
    keys = []
    for name in str(text).split(","):
        name = name.strip().upper().removeprefix("GLUT_KEY_")
        if not name:
            continue
        if name not in SPECIAL_KEYS:
            raise RunError(f"--special: unknown key {name!r}; choose from " + ", ".join(SPECIAL_KEYS), 2)
        keys.append(SPECIAL_KEYS[name])
    return keys


MOUSE_BUTTONS = {"left": E.GLUT_LEFT_BUTTON, "middle": E.GLUT_MIDDLE_BUTTON, "right": E.GLUT_RIGHT_BUTTON}
MOUSE_SYNTAX = ("BUTTON down|up|click X Y (BUTTON: left, middle, right), move X Y, "
                "wheel up|down X Y; items separated by commas")


def parse_mouse(text):
    """'left down 10 20, move 30 40, left up 30 40' -> scripted mouse events (glenv.glut):
    ("mouse", button, GLUT_DOWN / GLUT_UP, x, y), ("motion", x, y), ("wheel", +1 / -1, x, y).
    x, y are window pixels from the top left, as GLUT reports them."""
    events = []
    for item in re.split(r"[,;]", str(text)):
        words = item.split()
        if not words:
            continue
        try:
            *head, x, y = words
            x, y = int(x), int(y)
        except ValueError:
            raise RunError(f"--mouse {item.strip()!r}: expected {MOUSE_SYNTAX}", 2) from None
        head = [w.lower() for w in head]
        if head == ["move"]:
            events.append(("motion", x, y))
        elif len(head) == 2 and head[0] == "wheel" and head[1] in ("up", "down"):
            events.append(("wheel", 1 if head[1] == "up" else -1, x, y))
        elif len(head) == 2 and head[0] in MOUSE_BUTTONS and head[1] in ("down", "up", "click"):
            button = MOUSE_BUTTONS[head[0]]
            if head[1] in ("down", "click"):
                events.append(("mouse", button, E.GLUT_DOWN, x, y))
            if head[1] in ("up", "click"):
                events.append(("mouse", button, E.GLUT_UP, x, y))
        else:
            raise RunError(f"--mouse {item.strip()!r}: expected {MOUSE_SYNTAX}", 2)
        if not (-(1 << 20) < x < 1 << 20 and -(1 << 20) < y < 1 << 20):
            raise RunError(f"--mouse {item.strip()!r}: coordinates out of range", 2)
    if not events:
        raise RunError(f"--mouse {text!r}: no events (expected {MOUSE_SYNTAX})", 2)
    return events


def parse_menu(text):
    """'3' -> ("menu", 3) (the entry of that value); 'Wireframe' -> ("menu", "Wireframe") (label)."""
    text = str(text).strip()
    if not text:
        raise RunError("--menu needs an entry's value (an integer) or its label", 2)
    try:
        return [("menu", int(text))]
    except ValueError:
        return [("menu", text)]


def parse_seed(value):
    try:
        seed = int(value)
    except (TypeError, ValueError):
        raise RunError(f"--seed must be an integer, got {value!r}", 2) from None
    if not 0 <= seed < 2 ** 32:
        raise RunError(f"--seed must be between 0 and 2**32 - 1 (numpy.random's range), got {seed}", 2)
    return seed


def parse_timeout(value):
    try:
        seconds = float(value)
    except (TypeError, ValueError):
        raise RunError(f"--timeout must be a number of seconds, got {value!r}", 2) from None
    if not seconds > 0:
        raise RunError(f"--timeout must be more than 0 seconds, got {value}", 2)
    if not seconds < 1e7:
        raise RunError(f"--timeout {value}: at most 10000000 seconds (setitimer's range)", 2)
    return seconds


def script_events(pairs):
    """[(option, text)] in command-line order -> the loop's input events, in that order."""
    parsers = {"keys": lambda t: [("key", k) for k in parse_keys(t)],
               "special": lambda t: [("special", k) for k in parse_special(t)],
               "mouse": parse_mouse, "menu": parse_menu}
    events = []
    for option, text in pairs:
        events += parsers[option](text)
    return events


@contextlib.contextmanager
def seeded_generators(seed):
    """random.seed(seed) and numpy.random.seed(seed), as the reference runs do. numpy loads
    numpy.random only when a program first touches it (~20 ms of start-up): where it is not
    loaded yet it is seeded the moment it is, which leaves the program the same state."""
    random.seed(seed)
    if "numpy.random" in sys.modules:
        sys.modules["numpy.random"].seed(seed)
        yield
        return
    finder = _SeedOnImport(seed)
    sys.meta_path.insert(0, finder)
    try:
        yield
    finally:
        if finder in sys.meta_path:
            sys.meta_path.remove(finder)


class _SeedOnImport:
    """A meta-path finder that finds nothing but makes numpy.random seed itself when loaded."""

    def __init__(self, seed):
        self.seed = seed

    def find_spec(self, name, path=None, target=None):
        if name != "numpy.random":
            return None
        sys.meta_path.remove(self)  # once: the real finders find the module
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is None or spec.loader is None:
            return spec
        load, seed = spec.loader.exec_module, self.seed

        def exec_module(module):
            load(module)
            module.seed(seed)

        spec.loader.exec_module = exec_module
        return spec


class RunTimeout(BaseException):
    """Raised into the program by the watchdog (a BaseException: `except Exception` does not
    swallow it)."""


STUCK_ALARMS = 3  # swallowed alarms, REALARM_S apart, before on_stuck is called
REALARM_S = 0.5


@contextlib.contextmanager
def watchdog(seconds, on_stuck=None):
    """Raise RunTimeout in this thread once `seconds` have passed (None: no limit).

    On the main thread a SIGALRM timer (it also interrupts time.sleep and blocking reads),
    raised again every REALARM_S should the program catch it and go on; after STUCK_ALARMS such
    tries, on_stuck() (the command line's: print the line, os._exit(124)). Elsewhere an
    asynchronous exception, repeated every second, which lands at the next bytecode."""
    if not seconds:
        yield
        return
    if threading.current_thread() is threading.main_thread() and hasattr(signal, "setitimer"):
        alarms = []

        def on_alarm(signum, frame):
            alarms.append(signum)
            signal.setitimer(signal.ITIMER_REAL, REALARM_S)  # again, should the program swallow it
            if len(alarms) > STUCK_ALARMS and on_stuck is not None:
                on_stuck()
            raise RunTimeout()

        previous = signal.signal(signal.SIGALRM, on_alarm)
        signal.setitimer(signal.ITIMER_REAL, float(seconds))
        try:
            yield
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
        return
    target, done = threading.get_ident(), threading.Event()

    def fire():
        wait = float(seconds)
        while not done.wait(wait):
            ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(target), ctypes.py_object(RunTimeout))
            wait = 1.0

    thread = threading.Thread(target=fire, daemon=True, name="glenv-run-watchdog")
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()


def _program_frame(exc, path):
    """(line, function) of the innermost traceback frame inside the program file."""
    where = None
    for frame in traceback.extract_tb(exc.__traceback__):
        if os.path.abspath(frame.filename) == path:
            where = (frame.lineno, frame.name)
    return where


def describe_exception(exc, path):
    """One line: 'NameError: name 'x' is not defined (at teapot.py line 12, in display)'."""
    message = str(exc).strip().splitlines()
    text = f"{type(exc).__name__}: {message[0]}" if message else type(exc).__name__
    where = _program_frame(exc, path)
    if where:
        line, name = where
        text += f" (at {os.path.basename(path)} line {line}" + (f", in {name})" if name != "<module>" else ")")
    return text


def _shadowed_modules(folder):
    """Top-level modules already imported that a module of the program's folder shadows on
    sys.path (builtin and frozen ones cannot be: Python's import finds them first)."""
    suffixes = importlib.machinery.all_suffixes()
    try:
        entries = set(os.listdir(folder))
    except OSError:
        return []
    names = []
    for name, module in list(sys.modules.items()):
        if "." in name or name == "__main__" or name in sys.builtin_module_names:
            continue
        if not (any(name + suffix in entries for suffix in suffixes) or name in entries and
                os.path.isfile(os.path.join(folder, name, "__init__.py"))):
            continue
        if (getattr(module, "__file__", None) or "").startswith(folder + os.sep):
            continue
        if importlib.machinery.FrozenImporter.find_spec(name) is not None:
            continue
        names.append(name)
    return names


@contextlib.contextmanager
def _program_environment(path, argv, preload=()):
    """cwd = the program's folder, sys.path[0] = it, sys.argv = [path, *argv]; restored after.

    `preload` (module names) are imported first, so that glenv's own imports never see the
    program's folder; modules the folder shadows are taken out of sys.modules for the run
    (the program imports its own) and put back after (see the module docstring)."""
    for name in preload:
        try:
            importlib.import_module(name)
        except ImportError:
            pass  # an optional backend; the run reports it if it is needed
    folder = os.path.dirname(path)
    saved_cwd, saved_argv, saved_path = os.getcwd(), sys.argv, list(sys.path)
    saved_modules = set(sys.modules)
    hidden = {}
    for name in _shadowed_modules(folder):
        for key in [k for k in sys.modules if k == name or k.startswith(name + ".")]:
            hidden[key] = sys.modules.pop(key)
    os.chdir(folder)
    sys.argv = [path, *argv]
    sys.path.insert(0, folder)
    try:
        yield
    finally:
        os.chdir(saved_cwd)
        sys.argv = saved_argv
        sys.path[:] = saved_path
        # the program's own helper modules go too: another program may have one of that name
        for name in set(sys.modules) - saved_modules:
            if (getattr(sys.modules[name], "__file__", None) or "").startswith(folder + os.sep):
                del sys.modules[name]
        for name in [k for k in sys.modules if k in hidden]:
            del sys.modules[name]
        sys.modules.update(hidden)


# what a GLUT run imports (glenv's modules and the context backend), before the program's folder
GLUT_PRELOAD = ("glenv.gl", "glenv.glu", "glenv.glut", "glenv.context", "glenv.renderer", "glenv.imagediff",
                "glenv.atomic", "numpy", "moderngl", "glcontext.egl")  # frames are PNGs without Pillow


def execute_program(path, session, modules=None, argv=(), seed=0, preload=None, timeout=None, on_stuck=None):
    """Run the program file at `path` as __main__ with glenv.glut.session = `session`.

    modules: None -> glenv.compat.pyopengl_modules() (OpenGL.* are glenv's); a dict -> those
    sys.modules entries for the run (the oracle maps only OpenGL.GLUT to glenv.glut).
    seed: seeds random and numpy.random just before the program (None: left as they are).
    preload: modules imported before the program's folder goes on sys.path (default: glenv's
    GLUT run with glenv's GL; with `modules` given, only glenv.glut's).
    timeout: seconds the program may run (the watchdog; glenv's own imports do not count);
    on_stuck: what the watchdog does when the program keeps swallowing its RunTimeout.
    Exceptions (SystemExit included) propagate; the session is returned otherwise.
    """
    from . import glut

    path = os.path.abspath(path)
    with open(path, "rb") as f:
        source = f.read()
    code = compile(source, path, "exec")
    namespace = {"__name__": "__main__", "__file__": path, "__builtins__": __builtins__}
    previous = glut.session
    glut.session = session
    from .compat import mapped_modules, pyopengl_modules

    mapping = pyopengl_modules() if modules is None else mapped_modules(modules)
    if preload is None:
        preload = GLUT_PRELOAD if modules is None else ("glenv.glut", "numpy")
    try:
        with _program_environment(path, argv, preload), mapping:
            seeding = seeded_generators(seed) if seed is not None else contextlib.nullcontext()
            with seeding, watchdog(timeout, on_stuck):
                exec(code, namespace)
    finally:
        glut.session = previous
    return session


@dataclass
class RunResult:
    frames: list = field(default_factory=list)  # (index, rgba) kept for writing
    captured: int = 0
    exit_code: int = 0
    written: list = field(default_factory=list)
    message: str = ""


def _is_pattern(output):
    return output is not None and "%" in str(output)


def _check_output(output):
    if output is None:
        return
    ext = Path(str(output)).suffix.lower()
    if ext != ".png":
        raise RunError(f"-o {output}: glenv run writes PNG files (.png), not {ext or 'no extension'}", 2)
    if _is_pattern(output):
        try:
            str(output) % 0
        except (TypeError, ValueError):
            raise RunError(f"-o {output}: a frame pattern needs one integer field such as %04d", 2) from None


DEFAULT_TIMEOUT = 60.0  # seconds; a real program draws its frames in far less


def check_script(script):
    script = os.path.abspath(os.fspath(script))
    if not os.path.isfile(script):
        raise RunError(f"{script}: no such file", 2)
    return script


def program_ended(exc, result, script, timeout, normal=(), bad_input=()):
    """Turn how the program's run ended into a RunError, or None for a normal end (recorded in
    result.message where worth saying). `normal` / `bad_input`: a toolkit's own exceptions
    that mean "the script is over" / "the run's options ask for what the program lacks"."""
    name = os.path.basename(script)
    if isinstance(exc, normal):
        return None
    if isinstance(exc, SystemExit):
        code = exc.code
        if code is None or code == 0:
            result.message = f"{name} called sys.exit() after {result.captured} frame(s)"
            return None
        if isinstance(code, int):
            return RunError(f"{name} exited with status {code} (sys.exit({code}))", code)
        return RunError(f"{name} exited: {code}", 1)
    if isinstance(exc, RunTimeout):
        where = _program_frame(exc, script)
        place = f" (it was at {name} line {where[0]}" + (f", in {where[1]})" if where[1] != "<module>" else ")") \
            if where else ""
        return RunError(f"{name} did not finish within {timeout:g} s{place}, after {result.captured} frame(s); "
                        "a longer --timeout lets it run on", 124)
    if isinstance(exc, KeyboardInterrupt):
        return RunError(f"{name}: interrupted", 130)
    if isinstance(exc, RunError):
        return exc
    if isinstance(exc, bad_input):
        return RunError(f"{name}: {exc}", 2)
    return RunError(f"{name} raised {describe_exception(exc, script)}", 1)


def run(script, frames=1, output=None, size=None, keys=(), special=(), fps=60.0, argv=(),
        backend=None, texgen=None, inspect=None, events=(), seed=0, timeout=DEFAULT_TIMEOUT, on_stuck=None,
        create_context=None):
    """Run the GLUT program `script` headlessly; returns RunResult, raises RunError (one line,
    exit code).

    output: a .png path (the last frame), a pattern with %d (every frame), or None.
    events: the input script (glenv.glut's module comment), after `keys` and `special`.
    seed: random / numpy.random seed (None: unseeded); timeout: seconds (None: no limit);
    on_stuck: called when the program swallows the watchdog's exception (see `watchdog`).
    inspect: called with the glenv Context once the program has run, before it is closed.
    create_context(width, height, options): the contexts of the program's windows; those it
    returns stay open (glenv.batch reuses them). Default: new glenv.Contexts, closed after.
    """
    from . import glut

    script = check_script(script)
    _check_output(output)
    if int(frames) < 1:
        raise RunError(f"--frames must be at least 1, got {frames}", 2)
    every = _is_pattern(output)
    result = RunResult()

    def on_frame(index, rgba):
        if every:
            result.frames.append((index, rgba))
        else:
            result.frames[:] = [(index, rgba)]
        result.captured = index + 1

    own_contexts = create_context is None

    def new_context(width, height, options):
        from .context import Context

        kwargs = {key: options[key] for key in ("depth_bits", "stencil_bits", "alpha_bits", "double_buffer",
                                                "accum_bits") if key in options}  # GLUT asks for accum_bits
        if backend:
            kwargs["backend"] = backend
        if texgen:
            kwargs["texgen"] = texgen
        return Context(width, height, **kwargs)

    session = glut.HeadlessSession(frames=frames, size=size, keys=keys, special=special, fps=fps,
                                   on_frame=on_frame, create_context=create_context or new_context, events=events)
    # a GLFW or pygame program: glenv.toolkits' window modules, the same options (GLUT's stay mapped)
    from . import toolkits

    toolkit = toolkits.session_for(script, frames=frames, size=size, keys=keys, special=special, fps=fps,
                                   on_frame=on_frame, create_context=create_context or new_context, events=events)
    name = os.path.basename(script)
    failure = None
    try:
        with toolkits.toolkit_modules(toolkit.toolkits, toolkit):
            execute_program(script, session, None, argv, seed=seed, timeout=timeout, on_stuck=on_stuck)
    except BaseException as exc:
        failure = program_ended(exc, result, script, timeout, normal=(glut.ScriptDone, toolkits.StopProgram),
                                bad_input=(glut.ScriptError, toolkits.ScriptError))
    finally:
        contexts = session.contexts + toolkit.contexts
        if inspect is not None and contexts:
            inspect(contexts[0])
        session.release_program()
        gc.collect()  # the program's objects go while a context is current (their __del__ may call GL)
        for context in reversed(contexts if own_contexts else []):
            if context is not None and hasattr(context, "close"):
                try:
                    context.close()
                except Exception:
                    pass
    if failure is not None:
        raise failure from None
    if result.captured == 0:
        if result.message:
            raise RunError(f"{name} called sys.exit() before drawing a frame", 1)
        if toolkit.toolkits and not session.contexts:
            raise RunError(f"{name} drew no frame: {toolkit.no_frame()}", 1)
        if not session.contexts:
            raise RunError(f"{name} drew no frame: it never called glutCreateWindow", 1)
        raise RunError(f"{name} drew no frame: it never entered glutMainLoop "
                       "(or left it before the first display)", 1)
    if output is not None:
        result.written = write_frames(output, result.frames, every)
    return result


def write_frames(output, frames, every):
    """Write the kept frames, all of them or none (a folder made for them goes too); returns the paths."""
    from .atomic import atomic_outputs
    from .imagediff import save_png

    output = str(output)
    folder = os.path.dirname(os.path.abspath(output % 0 if every else output))
    if not every and not os.path.isdir(folder):
        raise RunError(f"-o {output}: folder {folder} does not exist", 2)
    made_folder = not os.path.isdir(folder)
    paths = [output % index if every else output for index, _ in frames]
    try:
        os.makedirs(folder, exist_ok=True)
        with atomic_outputs(paths) as tmps:
            for tmp, (_, rgba) in zip(tmps, frames):
                save_png(tmp, rgba, atomic=False)
    except OSError as exc:
        if made_folder and os.path.isdir(folder) and not os.listdir(folder):
            os.rmdir(folder)
        raise RunError(f"cannot write {exc.filename or output}: {exc.strerror or exc}", 1) from None
    return paths


class _InOrder(argparse.Action):
    """--keys / --special / --mouse / --menu: kept together, in command-line order."""

    def __call__(self, parser, namespace, values, option_string=None):
        pairs = list(getattr(namespace, "input_events", None) or [])
        pairs.append((self.dest, values))
        namespace.input_events = pairs
        setattr(namespace, self.dest, values)


def add_parser(subparsers):
    from .toolkits import HELP as toolkits_help

    p = subparsers.add_parser(
        "run", help="run an unmodified PyOpenGL program (a GLUT, GLFW or pygame window) headlessly "
                    "and save its frames",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Run a PyOpenGL GLUT program on glenv without a window: reshape, the input "
                    "(--keys, --special, --mouse, --menu, in the order given), then --frames "
                    "rounds of timers, display and idle; saves the last frame (-o out.png) or "
                    "every frame (-o frames/%%04d.png).",
        epilog="mouse syntax (--mouse, repeatable), items separated by commas:\n"
               "  BUTTON down X Y | BUTTON up X Y | BUTTON click X Y   BUTTON: left, middle, right\n"
               "  move X Y           motion (a button held) or passive motion\n"
               "  wheel up X Y | wheel down X Y\n"
               "  X, Y: window pixels from the top left, as GLUT reports them. Example:\n"
               "  glenv run viewer.py --mouse \"left down 10 20, move 30 40, left up 30 40\"\n"
               "A press of a button the program attached a menu to opens that menu, as in freeglut; "
               "--menu VALUE\nthen selects an entry by its value (an integer) or its label.\n"
               + toolkits_help)
    p.add_argument("script", help="the program (.py)")
    p.add_argument("args", nargs="*", help="arguments passed to the program (its sys.argv[1:])")
    p.add_argument("--frames", "-n", type=int, default=1, help="display iterations (default 1)")
    p.add_argument("-o", "--output", default=None,
                   help="PNG of the last frame, or a pattern such as frames/%%04d.png for every frame "
                        "(default: SCRIPT's name with .png, in the current folder)")
    p.add_argument("--size", default=None, help="window size WIDTHxHEIGHT (overrides the program's)")
    p.add_argument("--keys", default="", action=_InOrder,
                   help="keyboard characters (Python escapes: '\\x1b' is Escape); repeatable")
    p.add_argument("--special", default="", action=_InOrder,
                   help="special keys, comma-separated: UP,LEFT,F1,PAGE_UP...; repeatable")
    p.add_argument("--mouse", default=None, action=_InOrder, metavar="EVENTS",
                   help="scripted clicks, drags and wheel turns (syntax below); repeatable")
    p.add_argument("--menu", default=None, action=_InOrder, metavar="VALUE",
                   help="select the menu entry of this value or label; repeatable")
    p.add_argument("--fps", type=float, default=60.0, help="simulated frame rate for glutGet(GLUT_ELAPSED_TIME)")
    p.add_argument("--seed", default="0",
                   help="seed of Python's random and numpy.random before the program starts (default 0)")
    p.add_argument("--timeout", default=str(DEFAULT_TIMEOUT), metavar="SECONDS",
                   help=f"end a program that runs longer, with exit status 124 (default {DEFAULT_TIMEOUT:g})")
    p.add_argument("--texgen", choices=("vertex", "fragment"), default=None,
                   help="evaluate sphere/reflection texgen per vertex (GL) or per fragment")
    p.set_defaults(handler=main, input_events=None)
    return p


def options_from_args(args):
    """run()'s keyword arguments from the command line's options (not the script, its
    arguments or -o): glenv.batch runs many programs with them."""
    size = parse_size(args.size) if args.size else None
    events = script_events(args.input_events or [])
    seed = parse_seed(args.seed)
    timeout = parse_timeout(args.timeout)
    if not args.fps > 0:
        raise RunError(f"--fps must be > 0, got {args.fps}", 2)
    return {"frames": args.frames, "size": size, "events": events, "fps": args.fps, "texgen": args.texgen,
            "seed": seed, "timeout": timeout}


def main(args):
    options = options_from_args(args)
    output = args.output
    if output is None:
        output = Path(args.script).stem + ".png"
    name = os.path.basename(args.script)

    def on_stuck():  # the program catches everything: end the process, writing nothing
        print(f"glenv run: {name} did not finish within {options['timeout']:g} s and ignores being stopped; "
              "a longer --timeout lets it run on", file=sys.stderr, flush=True)
        os._exit(124)

    result = run(args.script, output=output, argv=args.args, on_stuck=on_stuck, **options)
    if result.message:
        print(f"glenv run: {result.message}", file=sys.stderr)
    if len(result.written) == 1:
        print(f"glenv run: wrote {result.written[0]} (frame {result.frames[-1][0]} of {result.captured})",
              file=sys.stderr)
    else:
        print(f"glenv run: wrote {len(result.written)} frames to {os.path.dirname(output) or '.'}",
              file=sys.stderr)
    return 0
