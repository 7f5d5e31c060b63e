"""Reference frames of a GLFW or pygame program: the real toolkit's window on Mesa's GLX.

    frames = reference_frames("prog.py", frames=3, size=(160, 120), keys=[b"c"])

runs the unmodified program in a child process on a private Xvfb (`Xvfb -displayfd`, DISPLAY
for the child only, stopped by its pid) with the real `glfw` / `pygame` and PyOpenGL. Only the
loop is glenv's: the toolkit modules of glenv.toolkits run with a backend that opens real
windows (RealGLFW, RealPygame below), so the same scripted input, simulated clock and frame
count reach the program as under `glenv run`; each swap reads GL_BACK before the real
swap. The result: the captured frames of the main window, and the last frame of each window.

Command line (what the corpus tool can call), glenv run's options and outputs:
    python -m glenv.toolkits.reference PROG.py --frames 3 --keys c -o ref/%04d.png
"""
import contextlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
from dataclasses import dataclass, field


class ReferenceError(RuntimeError):
    """No reference frame: Xvfb, the toolkit or PyOpenGL missing, or the program failed."""


@dataclass
class Reference:
    frames: list = field(default_factory=list)  # (index, rgba) of the main window
    windows: list = field(default_factory=list)  # the last frame of each window, in creation order
    error: str = ""  # the program's exception, when it raised one after some frames

    @property
    def last_frame(self):
        return self.frames[-1][1] if self.frames else None


@contextlib.contextmanager
def xvfb_display(screen="1024x768x24"):
    """A private Xvfb server for the block; yields its DISPLAY (':N'). Stopped by its pid."""
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        raise ReferenceError("Xvfb is not installed (apt-get install xvfb)")
    read_fd, write_fd = os.pipe()
    # -displayfd: the server picks a free display and writes its number to the pipe
    server = subprocess.Popen([xvfb, "-displayfd", str(write_fd), "-screen", "0", screen, "-nolisten", "tcp"],
                              pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    try:
        with os.fdopen(read_fd) as pipe:
            number = pipe.readline().strip()
        if not number:
            raise ReferenceError("Xvfb did not start")
        yield ":" + number
    finally:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()


def reference_frames(script, frames=1, size=None, keys=(), special=(), events=(), fps=60.0, argv=(),
                     seed=0, timeout=120, display=None):
    """Run `script` in the real toolkit's window on Xvfb (or on `display`); returns Reference.
    Raises ReferenceError with one line when no frame could be made."""
    import numpy as np

    spec = {"script": os.path.abspath(script), "frames": int(frames), "size": size,
            "keys": [k.decode("latin-1") if isinstance(k, bytes) else k for k in keys],
            "special": list(special), "fps": fps,
            "events": [[e[0], e[1].decode("latin-1") if isinstance(e[1], bytes) else e[1], *e[2:]] for e in events],
            "argv": list(argv), "seed": seed}
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    with tempfile.TemporaryDirectory(prefix="glenv-ref-") as folder, contextlib.ExitStack() as stack:
        if display is None:
            display = stack.enter_context(xvfb_display())
        out = os.path.join(folder, "frames.npz")
        with open(os.path.join(folder, "spec.json"), "w") as f:
            json.dump(spec, f)
        env = dict(os.environ, DISPLAY=display, PYOPENGL_PLATFORM="glx", SDL_VIDEODRIVER="x11",
                   SDL_AUDIODRIVER="dummy", PYGAME_HIDE_SUPPORT_PROMPT="1",
                   PYTHONPATH=os.pathsep.join([root] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
        env.pop("EGL_PLATFORM", None)
        try:
            proc = subprocess.run([sys.executable, "-m", "glenv.toolkits.reference", "--child",
                                   os.path.join(folder, "spec.json"), out], env=env, capture_output=True,
                                  text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            raise ReferenceError(f"{os.path.basename(script)}: no reference within {timeout} s") from None
        if proc.returncode != 0 or not os.path.exists(out):
            lines = (proc.stderr or proc.stdout).strip().splitlines() or [f"exit status {proc.returncode}"]
            raise ReferenceError(f"{os.path.basename(script)} on Xvfb: {lines[-1]}")
        data = np.load(out)
        result = Reference(error=str(data["error"]) if "error" in data else "")
        result.frames = sorted((int(k[5:]), data[k]) for k in data.files if k.startswith("frame"))
        result.windows = [data[k] for k in sorted((k for k in data.files if k.startswith("window")),
                                                  key=lambda k: int(k[6:]))]
    return result


def _read_back(width, height):
    """The back buffer now (top row first), before the swap shows it."""
    import numpy as np
    from OpenGL import GL

    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glReadBuffer(GL.GL_BACK)
    data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1].copy()


def _address(pointer):
    import ctypes

    return ctypes.cast(pointer, ctypes.c_void_p).value if pointer else None


class RealGLFW:
    """glenv.toolkits.session's backend protocol over the real `glfw` package."""

    sdl_video_driver = None

    def __init__(self):
        import glfw

        self.glfw = glfw
        self.windows = []
        self.local = threading.local()

    def create(self, width, height, attributes, title=None, share=None, **window):
        g = self.glfw
        if not g.init():
            raise ReferenceError("glfw.init failed on Xvfb")
        g.default_window_hints()
        for hint, value in attributes["glfw"].items():
            g.window_hint(hint, value)
        native = g.create_window(width, height, title or "", None, share)
        if not native:
            raise ReferenceError(f"glfw.create_window({width}, {height}) failed on Xvfb")
        for _ in range(3):
            g.poll_events()  # mapped at its size before the first frame
        self.windows.append((native, width, height))
        return native

    def make_current(self, native):
        self.glfw.make_context_current(native)

    def read_frame(self, native):
        g = self.glfw
        width, height = g.get_framebuffer_size(native)
        current = g.get_current_context()
        same = _address(current) == _address(native)
        if not same:
            g.make_context_current(native)
        try:
            return _read_back(width, height)
        finally:
            if not same:
                g.make_context_current(current)

    def swap(self, native):
        self.glfw.swap_buffers(native)

    def resize(self, native, width, height):
        g = self.glfw
        g.set_window_size(native, width, height)
        while g.get_window_size(native) != (width, height):  # a round trip: the server has it
            g.poll_events()
        # Mesa's software GLX picks up a drawable's new size after a swap; one here, between
        # the program's frames, so that the next frame is drawn at the new size as glenv's is
        g.swap_buffers(native)

    def pump(self):
        if threading.current_thread() is threading.main_thread():
            self.glfw.poll_events()  # GLFW's events belong to the main thread

    def destroy(self, native):
        self.glfw.destroy_window(native)

    def get_proc_address(self, name):
        return self.glfw.get_proc_address(name)


class _PygameWindow:
    def __init__(self, surface, size, flags):
        self.surface, self.size, self.flags = surface, size, flags


class RealPygame:
    """The backend protocol over the real pygame.display (SDL's x11 driver on Xvfb)."""

    sdl_video_driver = "x11"

    def __init__(self):
        import pygame

        self.display, self.event = pygame.display, pygame.event  # the real ones, before install

    def create(self, width, height, attributes, flags=0, **window):
        self.display.init()
        for flag, value in attributes["sdl"].items():
            self.display.gl_set_attribute(flag, value)
        surface = self.display.set_mode((width, height), flags)
        self.event.pump()
        return _PygameWindow(surface, (width, height), flags)

    def make_current(self, native):
        pass  # set_mode made it current

    def read_frame(self, native):
        return _read_back(*native.size)

    def swap(self, native):
        self.display.flip()

    def resize(self, native, width, height):
        native.surface = self.display.set_mode((width, height), native.flags)
        native.size = (width, height)

    def pump(self):
        self.event.pump()  # keeps the window alive; its events are not the program's

    def destroy(self, native):
        pass

    def get_proc_address(self, name):
        return self.display.gl_get_proc_address(name)


def _child(spec_path, out):
    """In the child (DISPLAY set): run the program with the real toolkit; frames to `out`."""
    import numpy as np

    from .. import glut, runner
    from . import detect, toolkit_modules
    from .session import Session, StopProgram

    with open(spec_path) as f:
        spec = json.load(f)
    script = spec["script"]
    toolkits = detect(script)
    if "glfw" in toolkits:
        backend = RealGLFW()
    elif "pygame" in toolkits:
        backend = RealPygame()
    else:
        raise ReferenceError(f"{os.path.basename(script)} imports neither glfw nor pygame")
    frames = {}
    session = Session(frames=spec["frames"], size=spec["size"], keys=[k.encode("latin-1") for k in spec["keys"]],
                      special=spec["special"], fps=spec["fps"], backend=backend,
                      events=[(e[0], e[1].encode("latin-1") if e[0] == "key" else e[1], *e[2:]) for e in spec["events"]],
                      on_frame=lambda index, rgba: frames.__setitem__(f"frame{index}", rgba))
    error = ""
    windows = []
    with toolkit_modules(toolkits, session):
        try:
            runner.execute_program(script, glut.HeadlessSession(), {}, spec["argv"], seed=spec["seed"])
        except (StopProgram, SystemExit):
            pass
        except Exception as exc:  # frames drawn before it still count; the caller sees why
            error = runner.describe_exception(exc, script)
        if "glfw" in toolkits:
            from . import glfw as shim

            windows = [w.last_frame for w in shim._state.windows]
    if not frames and error:
        raise ReferenceError(error)
    arrays = dict(frames)
    arrays.update({f"window{i}": w for i, w in enumerate(windows) if w is not None})
    if error:
        arrays["error"] = np.array(error)
    np.savez(out, **arrays)


def main(argv=None):
    """`python -m glenv.toolkits.reference PROGRAM.py [glenv run's options]`: the reference
    frames, saved as `glenv run` saves its own (-o out.png, -o frames/%04d.png)."""
    import argparse

    from .. import runner

    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["--child"]:
        _child(argv[1], argv[2])
        return 0
    parser = argparse.ArgumentParser(prog="python -m glenv.toolkits.reference")
    runner.add_parser(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(["run", *argv])
    try:
        output = args.output or os.path.splitext(os.path.basename(args.script))[0] + "-reference.png"
        every = "%" in output
        result = reference_frames(runner.check_script(args.script), frames=args.frames,
                                  size=runner.parse_size(args.size) if args.size else None,
                                  events=runner.script_events(args.input_events or []), fps=args.fps,
                                  argv=args.args, seed=runner.parse_seed(args.seed),
                                  timeout=runner.parse_timeout(args.timeout))
        if not result.frames:
            raise ReferenceError(f"{os.path.basename(args.script)} showed no frame on Xvfb")
        written = runner.write_frames(output, result.frames if every else result.frames[-1:], every)
    except (ReferenceError, runner.RunError) as error:
        print(f"glenv reference: {error}", file=sys.stderr)
        return getattr(error, "code", 1)
    print(f"glenv reference: wrote {len(written)} frame(s) ({output})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
