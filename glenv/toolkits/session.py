"""What a headless GLFW or pygame window does: the frame count, the scripted input, the clock.

One Session drives one program run (glenv.glut.HeadlessSession is GLUT's counterpart; the
options mean the same): `frames` swaps are captured, `on_frame(index, rgba)` gets each one,
`size` overrides the window size the program asks for, `events` are the scripted input, `fps`
the simulated frame rate.

The input script, the same for every toolkit: `events`, in order, as glenv.runner parses
--keys / --special / --mouse: ("key", b"a"), ("special", GLUT_KEY_UP), ("mouse", button,
GLUT_DOWN or GLUT_UP, x, y), ("motion", x, y), ("wheel", +1 or -1, x, y); buttons in GLUT's
numbering (0 left, 1 middle, 2 right), x, y window pixels from the top left. (`keys` and
`special` are shorthands for the first events.) The program's event pumps (glfw.poll_events,
pygame.event.get...) deliver one step each; a step is one event. A key pressed at one pump is
released at the next, so it is held for one frame: programs that poll the key state
(glfw.get_key, pygame.key.get_pressed) see it as well as those that handle events.

A blocking wait with no scripted event left does not block (nothing would ever come): it
reports an expose (GLFW's refresh callback, pygame's VIDEOEXPOSE), so a program that draws on
events goes on to its --frames; one that waits on without showing a frame is closed after
IDLE_WAITS such waits.

The clock: clock_ms = swaps of the main window * 1000 / fps, plus what the program waited
(pygame.time.delay/wait). Nothing sleeps; a run is the same frame for frame every time.

The backend makes the GL context of each window and reads its frames. GlenvBackend (the
default) gives each window a glenv.Context; glenv.toolkits.reference's gives real windows on
Mesa's GLX, so the same toolkit code makes the reference frames.
"""
import threading

from ..enums import GLUT_DOWN

# blocking waits (glfw.wait_events, pygame.event.wait) with nothing left to deliver get an expose
# instead of blocking; after this many in a row without a frame shown, the window closes
IDLE_WAITS = 3
BUFFER_OPTIONS = ("depth_bits", "stencil_bits", "alpha_bits", "double_buffer")  # glenv.Context's

# US layout: the unshifted key a shifted character is typed with
US_SHIFTED = dict(zip('~!@#$%^&*()_+{}|:"<>?', "`1234567890-=[]\\;',./"))


class ScriptError(ValueError):
    """The run's input asks for what a GLFW or pygame window does not offer (a --menu entry)."""


class StopProgram(BaseException):
    """Raised in a program that goes on drawing well after its last frame: the run is over.

    A BaseException so that the program's own `except Exception` does not swallow it.
    """


class GlenvBackend:
    """Windows as glenv Contexts. A context belongs to the thread that first makes it
    current (glenv contexts are per thread), so a program may render from another thread."""

    def __init__(self, create_context=None):
        self.create_context = create_context
        self.contexts = []  # every window's context, in creation order (closed by the caller)

    def create(self, width, height, attributes, **window):
        """A window's context, made when first current. attributes: its buffers as glenv.Context
        takes them (BUFFER_OPTIONS) and the toolkit's own request ("glfw": hints, "sdl": GL
        attributes); window: the toolkit's other arguments (title, share, flags), for backends
        that open real windows."""
        return _LazyContext(width, height, attributes)

    def make_current(self, native):
        from .. import context as _context

        if native is None:
            _context.release_current()
            return
        if native.context is None:
            options = {key: native.attributes[key] for key in BUFFER_OPTIONS}
            if self.create_context is not None:
                native.context = self.create_context(native.width, native.height, options)
            else:
                native.context = _context.Context(native.width, native.height, **options)
            self.contexts.append(native.context)
        else:
            native.context.make_current()

    def read_frame(self, native):
        if native.context is None:
            return None  # never current: nothing was drawn into it
        if native.context.owner_thread != threading.get_ident():
            raise RuntimeError("swap_buffers: glenv reads a window's frame in the thread its context "
                               "is current in; swap from the rendering thread")
        return native.context.read_pixels()

    def swap(self, native):
        pass

    def resize(self, native, width, height):
        """The window has a new size; its context keeps its GL state."""
        native.width, native.height = width, height
        if native.context is not None:
            native.context.resize(width, height)

    def pump(self):
        pass

    def destroy(self, native):
        """The window is gone; its context stays open until the run ends (`contexts`), as
        glenv.glut's windows' do: the caller may still inspect it."""
        from .. import context as _context

        if native.context is not None and _context.current_context() is native.context:
            _context.release_current()

    def get_proc_address(self, name):
        from .. import context as _context

        ctx = _context.current_context()
        return (ctx.raw._load(name) or 0) if ctx is not None else 0


class _LazyContext:
    def __init__(self, width, height, attributes):
        self.width, self.height, self.attributes = width, height, dict(attributes)
        self.context = None


def script_steps(events):
    """The input script as steps, one per event pump: each a list of ("key", key, pressed) /
    ("special", code, pressed) / ("button", b, pressed) / ("move", x, y) / ("scroll", dx, dy)."""
    steps, release = [], []
    for event in events:
        step, release = release, []
        kind = event[0]
        if kind in ("key", "special"):
            step.append((kind, event[1], True))
            release = [(kind, event[1], False)]
        elif kind == "mouse":
            _, button, state, x, y = event
            step += [("move", float(x), float(y)), ("button", int(button), state == GLUT_DOWN)]
        elif kind == "motion":
            step.append(("move", float(event[1]), float(event[2])))
        elif kind == "wheel":
            step += [("move", float(event[2]), float(event[3])), ("scroll", 0.0, float(event[1]))]
        elif kind == "menu":
            raise ScriptError("--menu selects GLUT menu entries; GLFW and pygame windows have no GLUT menus")
        else:
            raise ScriptError(f"unknown input event {event!r}")
        steps.append(step)
    if release:
        steps.append(release)
    return steps


class Session:
    def __init__(self, frames=1, size=None, keys=(), special=(), events=(), fps=60.0, on_frame=None,
                 backend=None):
        if int(frames) < 0:
            raise ValueError(f"frames must be >= 0, got {frames}")
        if not fps > 0:
            raise ValueError(f"fps must be > 0, got {fps}")
        self.frames = int(frames)
        self.size = None if size is None else (int(size[0]), int(size[1]))
        keys = [k if isinstance(k, bytes) else str(k).encode("latin-1") for k in keys]
        self.events = [("key", k) for k in keys] + [("special", int(k)) for k in special] + \
            [tuple(e) for e in events]
        self.fps = float(fps)
        self.on_frame = on_frame
        self.backend = backend or GlenvBackend()
        self._steps = None
        self.pumps = 0
        self.swaps = 0  # of the main window
        self.captured = 0
        self.waited_ms = 0.0
        self.idle_waits = 0
        self.last_frame = None
        self.lock = threading.Lock()  # a render thread swaps while the main thread pumps events

    @property
    def clock_ms(self):
        return self.swaps * 1000.0 / self.fps + self.waited_ms

    def wait(self, ms):
        self.waited_ms += max(0.0, float(ms))

    @property
    def steps(self):
        """The script's steps, made at the first pump (so that a bad event is the program's
        error, reported as the run's)."""
        if self._steps is None:
            self._steps = script_steps(self.events)
        return self._steps

    @property
    def contexts(self):
        return getattr(self.backend, "contexts", [])

    def waited_idle(self):
        """A blocking wait found nothing to deliver; True when the window is to close."""
        self.idle_waits += 1
        return self.done or self.idle_waits > IDLE_WAITS

    def next_events(self):
        """The events of the next pump (empty once the script is done)."""
        steps = self.steps
        with self.lock:
            index = self.pumps
            self.pumps += 1
        return steps[index] if index < len(steps) else []

    @property
    def done(self):
        """All frames have been shown: the window is to close."""
        return self.swaps >= self.frames

    def swapped(self, rgba):
        """The main window showed a frame; captured while within --frames. A program that keeps
        drawing after one more frame (time to see the close request) is stopped."""
        with self.lock:
            self.swaps += 1
            self.idle_waits = 0
            index = self.swaps - 1
        if index < self.frames:
            if rgba is not None:
                self.last_frame = rgba
                self.captured += 1
                if self.on_frame is not None:
                    self.on_frame(index, rgba)
        elif index > self.frames:
            raise StopProgram(f"the program went on drawing after its {self.frames} frame(s)")
