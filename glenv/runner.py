"""`glenv run SCRIPT.py`: an unmodified PyOpenGL GLUT program, headless, frames to PNG.

    glenv run teapot.py --frames 30 -o frames/%04d.png --size 320x240 --keys "ab" --special UP

The program's `import OpenGL.GL` / `OpenGL.GLU` / `OpenGL.GLUT` resolve to glenv's modules
for this run only (glenv.compat.pyopengl_modules); it runs in its own folder (relative texture
paths work) with sys.argv = [SCRIPT, *args]; glenv.glut's headless loop (see its module
comment) drives the callbacks. Frames are kept in memory and written at the end, each file
atomically (temp file + os.replace), so a run that fails writes nothing and leaves existing
files as they were.

This module imports neither moderngl nor PyOpenGL: `execute_program` also runs a program on
Mesa's real GL in the test oracle (only OpenGL.GLUT mapped to glenv.glut there).
"""
from __future__ import annotations

import codecs
import contextlib
import os
import sys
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


@contextlib.contextmanager
def _program_environment(path, argv):
    """cwd = the program's folder, sys.path[0] = it, sys.argv = [path, *argv]; restored after."""
    folder = os.path.dirname(path)
    saved_cwd, saved_argv, saved_path = os.getcwd(), sys.argv, list(sys.path)
    saved_modules = set(sys.modules)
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


def execute_program(path, session, modules=None, argv=()):
    """Run the program file at `path` as __main__ with glenv.glut.session = `session`.

    modules: None -> glenv.compat.pyopengl_modules() (OpenGL.* are glenv's); a dict -> those
    sys.modules entries for the run (the oracle maps only OpenGL.GLUT to glenv.glut).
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
    try:
        with _program_environment(path, argv), mapping:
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


def run(script, frames=1, output=None, size=None, keys=(), special=(), fps=60.0, argv=(),
        backend=None, texgen=None, inspect=None, create_context=None):
    """Run `script` headlessly; returns RunResult, raises RunError (one line, exit code).

    output: a .png path (the last frame), a pattern with %d (every frame), or None.
    inspect: called with the glenv Context once the program has run, before it is closed.
    create_context(width, height): the program's context; one it returns stays open (glenv.batch
    reuses one per worker). Default: a new glenv.Context, closed after the run.
    """
    from . import glut

    script = os.path.abspath(os.fspath(script))
    if not os.path.isfile(script):
        raise RunError(f"{script}: no such file", 2)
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

    own_context = create_context is None

    def new_context(width, height):
        from .context import Context

        kwargs = {}
        if backend:
            kwargs["backend"] = backend
        if texgen:
            kwargs["texgen"] = texgen
        return Context(width, height, **kwargs)

    session = glut.HeadlessSession(frames=frames, size=size, keys=keys, special=special, fps=fps,
                                   on_frame=on_frame, create_context=create_context or new_context)
    name = os.path.basename(script)
    try:
        execute_program(script, session, None, argv)
    except SystemExit as exc:
        code = exc.code
        if code is None or code == 0:
            result.message = f"{name} called sys.exit() after {result.captured} frame(s)"
        elif isinstance(code, int):
            raise RunError(f"{name} exited with status {code} (sys.exit({code}))", code) from None
        else:
            raise RunError(f"{name} exited: {code}", 1) from None
    except KeyboardInterrupt:
        raise RunError(f"{name}: interrupted", 130) from None
    except RunError:
        raise
    except BaseException as exc:
        raise RunError(f"{name} raised {describe_exception(exc, script)}", 1) from None
    finally:
        if inspect is not None and session.context is not None:
            inspect(session.context)
        if own_context and session.context is not None and hasattr(session.context, "close"):
            try:
                session.context.close()
            except Exception:
                pass
    if result.captured == 0:
        if result.message:
            raise RunError(f"{name} called sys.exit() before drawing a frame", 1)
        if session.window == 0:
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


def add_parser(subparsers):
    p = subparsers.add_parser(
        "run", help="run an unmodified PyOpenGL GLUT program headlessly and save its frames",
        description="Run a PyOpenGL GLUT program on glenv without a window: reshape, the "
                    "--keys, then --frames display/idle iterations; saves the last frame "
                    "(-o out.png) or every frame (-o frames/%%04d.png).")
    p.add_argument("script", help="the program (.py)")
    p.add_argument("args", nargs="*", help="arguments passed to the program (its sys.argv[1:])")
    p.add_argument("--frames", "-n", type=int, default=1, help="display iterations (default 1)")
    p.add_argument("-o", "--output", default=None,
                   help="PNG of the last frame, or a pattern such as frames/%%04d.png for every frame "
                        "(default: SCRIPT's name with .png, in the current folder)")
    p.add_argument("--size", default=None, help="window size WIDTHxHEIGHT (overrides the program's)")
    p.add_argument("--keys", default="", help="keyboard characters delivered before the frames "
                                               "(Python escapes: '\\x1b' is Escape)")
    p.add_argument("--special", default="", help="special keys, comma-separated: UP,LEFT,F1,PAGE_UP...")
    p.add_argument("--fps", type=float, default=60.0, help="simulated frame rate for glutGet(GLUT_ELAPSED_TIME)")
    p.add_argument("--texgen", choices=("vertex", "fragment"), default=None,
                   help="evaluate sphere/reflection texgen per vertex (GL) or per fragment")
    p.set_defaults(handler=main)
    return p


def main(args):
    size = parse_size(args.size) if args.size else None
    keys = parse_keys(args.keys)
    special = parse_special(args.special)
    output = args.output
    if output is None:
        output = Path(args.script).stem + ".png"
    if not args.fps > 0:
        raise RunError(f"--fps must be > 0, got {args.fps}", 2)
    result = run(args.script, frames=args.frames, output=output, size=size, keys=keys,
                 special=special, fps=args.fps, argv=args.args, texgen=args.texgen)
    if result.message:
        print(f"glenv run: {result.message}", file=sys.stderr)
    if len(result.written) == 1:
        print(f"glenv run: wrote {result.written[0]} (frame {result.frames[-1][0]} of {result.captured})",
              file=sys.stderr)
    else:
        print(f"glenv run: wrote {len(result.written)} frames to {os.path.dirname(output) or '.'}",
              file=sys.stderr)
    return 0
