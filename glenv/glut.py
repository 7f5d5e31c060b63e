"""GLUT in PyOpenGL's spelling: freeglut's solids (glenv.shapes) and a headless window loop."""
from .enums import *  # noqa: F401,F403  (GLUT_ constants, as OpenGL.GLUT exports them)
from .shapes import *  # noqa: F401,F403

# The headless window loop.
#
# There is no window system: glutCreateWindow makes a glenv.Context of the window size (or
# whatever `session.create_context` does), and glutMainLoop runs a fixed script instead of
# waiting for events:
#
#   1. the reshape callback with the window size (or glViewport(0, 0, w, h) without one);
#   2. each key of `session.keys` to the keyboard callback (b"a", x, y), each of
#      `session.special` to the special callback (GLUT_KEY_UP, x, y), in order;
#   3. `session.frames` iterations of: clock = i * 1000 / fps ms; timers due by then fire;
#      display; the frame is captured (at glutSwapBuffers, or after display for a
#      single-buffered program that never swaps); the idle callback.
#
# glutLeaveMainLoop / glutDestroyWindow end the loop after the current step; glutMainLoop then
# returns (freeglut's GLUT_ACTION_CONTINUE_EXECUTION behaviour). glutGet(GLUT_ELAPSED_TIME)
# reads the simulated clock, so animations are reproducible frame by frame.
#
# The loop talks to GL only through `session.gl` (glenv.gl by default), so the same module
# drives a program on Mesa's real GL in the test oracle. `glenv run` installs a session with
# its options (glenv.runner); a script that imports glenv.glut itself gets the default one:
# glutMainLoop draws one frame, and `glenv.glut.session.last_frame` holds it (H, W, 4).
import sys as _sys
import time as _time

from . import enums as _E


class HeadlessSession:
    """What glutMainLoop does, and where frames go. `glenv.glut.session` is the active one.

    frames: display iterations; size: (w, h) overriding glutInitWindowSize; keys: a str or a
    sequence of 1-char str / bytes; special: GLUT_KEY_* codes; fps: simulated frame rate.
    on_frame(index, rgba): called with each captured frame ((H, W, 4) uint8, top row first).
    create_context(w, h): makes the GL context for glutCreateWindow (default glenv.Context);
    read_frame(): reads the current frame (default the glenv context's read_pixels).
    """

    def __init__(self, frames=1, size=None, keys=(), special=(), fps=60.0, on_frame=None,
                 create_context=None, read_frame=None, gl=None, mouse=(0, 0)):
        if int(frames) < 0:
            raise ValueError(f"frames must be >= 0, got {frames}")
        self.frames = int(frames)
        self.size = None if size is None else (int(size[0]), int(size[1]))
        self.keys = [k if isinstance(k, bytes) else str(k).encode("latin-1") for k in keys]
        self.special = [int(k) for k in special]
        if not fps > 0:
            raise ValueError(f"fps must be > 0, got {fps}")
        self.fps = float(fps)
        self.on_frame = on_frame
        self.create_context = create_context
        self.read_frame = read_frame
        self.gl = gl
        self.mouse = mouse
        self.reset()

    def reset(self):
        self.window_size = (300, 300)  # freeglut's default window size
        self.window_position = (-1, -1)
        self.display_mode = 0
        self.title = None
        self.window = 0
        self.context = None
        self.callbacks = {}
        self.timers = []  # [due_ms, order, func, value]
        self.timer_order = 0
        self.clock_ms = 0.0
        self.leave = False
        self.redisplay = False
        self.frame_index = 0
        self.swapped = False
        self.captured = 0
        self.in_main_loop = False
        self.last_frame = None
        self.start_time = _time.monotonic()

    # -- helpers
    def GL(self):
        if self.gl is None:
            from . import gl as _gl

            self.gl = _gl
        return self.gl

    def capture(self):
        if self.read_frame is not None:
            frame = self.read_frame()
        elif self.context is not None:
            frame = self.context.read_pixels()
        else:
            frame = None
        self.last_frame = frame
        if self.on_frame is not None and frame is not None:
            self.on_frame(self.captured, frame)
        self.captured += 1


session = HeadlessSession()


def _need_window(name):
    if session.window == 0:
        raise RuntimeError(f"{name}: no current window (call glutCreateWindow first)")


# -- initialisation ------------------------------------------------------------------------

def glutInit(*args):
    """Accepts PyOpenGL's forms (glutInit(), glutInit(sys.argv)); returns the argument list."""
    if len(args) == 1 and isinstance(args[0], (list, tuple)):
        return list(args[0])
    if len(args) == 2 and isinstance(args[1], (list, tuple)):  # glutInit(argc, argv)
        return list(args[1])
    return [str(a) for a in args] or list(_sys.argv)


def glutInitDisplayMode(mode):
    session.display_mode = int(mode)


def glutInitDisplayString(string):
    pass


def glutInitWindowSize(width, height):
    session.window_size = (int(width), int(height))


def glutInitWindowPosition(x, y):
    session.window_position = (int(x), int(y))


def glutSetOption(what, value):
    pass


def glutInitContextVersion(major, minor):
    pass


def glutInitContextProfile(profile):
    pass


def glutInitContextFlags(flags):
    pass


def _make_context(width, height):
    if session.create_context is not None:
        return session.create_context(width, height)
    from .context import Context

    return Context(width, height)


def glutCreateWindow(title=b""):
    """Creates the headless context (the window size, or the session's --size); returns 1."""
    if session.window:
        raise RuntimeError("glutCreateWindow: glenv's headless GLUT has one window; "
                           "this program creates a second")
    if session.size is not None:
        session.window_size = session.size
    session.title = title
    session.context = _make_context(*session.window_size)
    session.window = 1
    return 1


def glutDestroyWindow(window):
    session.leave = True


def glutGetWindow():
    return session.window


def glutSetWindow(window):
    pass


def glutSetWindowTitle(title):
    session.title = title


def glutSetIconTitle(title):
    pass


def glutReshapeWindow(width, height):
    pass  # the headless window keeps its size (the saved frames all have one size)


def glutPositionWindow(x, y):
    session.window_position = (int(x), int(y))


def glutFullScreen():
    pass


def glutShowWindow():
    pass


def glutHideWindow():
    pass


def glutSetCursor(cursor):
    pass


def glutWarpPointer(x, y):
    session.mouse = (int(x), int(y))


def glutIgnoreKeyRepeat(ignore):
    pass


# -- callbacks -----------------------------------------------------------------------------

def _callback_setter(name):
    def setter(func):
        if func is None:
            session.callbacks.pop(name, None)
        elif not callable(func):
            raise TypeError(f"glut{name}Func: {func!r} is not callable")
        else:
            session.callbacks[name] = func
    setter.__name__ = f"glut{name}Func"
    setter.__doc__ = f"Registers the {name.lower()} callback (None removes it)."
    return setter


glutDisplayFunc = _callback_setter("Display")
glutReshapeFunc = _callback_setter("Reshape")
glutIdleFunc = _callback_setter("Idle")
glutKeyboardFunc = _callback_setter("Keyboard")
glutKeyboardUpFunc = _callback_setter("KeyboardUp")
glutSpecialFunc = _callback_setter("Special")
glutSpecialUpFunc = _callback_setter("SpecialUp")
glutMouseFunc = _callback_setter("Mouse")
glutMotionFunc = _callback_setter("Motion")
glutPassiveMotionFunc = _callback_setter("PassiveMotion")
glutVisibilityFunc = _callback_setter("Visibility")
glutEntryFunc = _callback_setter("Entry")
glutCloseFunc = _callback_setter("Close")
glutWMCloseFunc = glutCloseFunc


def glutTimerFunc(msecs, func, value):
    """Calls func(value) once the simulated clock has advanced by msecs."""
    if not callable(func):
        raise TypeError(f"glutTimerFunc: {func!r} is not callable")
    session.timer_order += 1
    session.timers.append([session.clock_ms + max(0.0, float(msecs)), session.timer_order, func, value])


def glutPostRedisplay():
    session.redisplay = True


def glutPostWindowRedisplay(window):
    session.redisplay = True


def glutSwapBuffers():
    """Captures the frame (what a window would now show)."""
    _need_window("glutSwapBuffers")
    session.swapped = True
    session.capture()


def glutGet(what):
    what = int(what)
    w, h = session.window_size
    if what == _E.GLUT_ELAPSED_TIME:
        return int(session.clock_ms)
    if what == _E.GLUT_WINDOW_WIDTH:
        return w
    if what == _E.GLUT_WINDOW_HEIGHT:
        return h
    if what == _E.GLUT_WINDOW_X:
        return max(session.window_position[0], 0)
    if what == _E.GLUT_WINDOW_Y:
        return max(session.window_position[1], 0)
    if what == _E.GLUT_SCREEN_WIDTH:
        return max(1920, w)
    if what == _E.GLUT_SCREEN_HEIGHT:
        return max(1080, h)
    if what == _E.GLUT_INIT_WINDOW_WIDTH:
        return w
    if what == _E.GLUT_INIT_WINDOW_HEIGHT:
        return h
    if what == _E.GLUT_WINDOW_DOUBLEBUFFER:
        return int(bool(session.display_mode & _E.GLUT_DOUBLE))
    if what == _E.GLUT_INIT_DISPLAY_MODE:
        return session.display_mode
    if what == _E.GLUT_WINDOW_DEPTH_SIZE:
        return 24
    if what == _E.GLUT_WINDOW_STENCIL_SIZE:
        return 8
    if what in (_E.GLUT_WINDOW_RED_SIZE, _E.GLUT_WINDOW_GREEN_SIZE, _E.GLUT_WINDOW_BLUE_SIZE,
                _E.GLUT_WINDOW_ALPHA_SIZE):
        return 8
    return 0


def glutGetModifiers():
    return 0


def glutLeaveMainLoop():
    session.leave = True


def glutMainLoopEvent():
    pass


# -- the loop ------------------------------------------------------------------------------

def _fire_timers():
    while not session.leave:
        due = [t for t in session.timers if t[0] <= session.clock_ms]
        if not due:
            return
        timer = min(due, key=lambda t: (t[0], t[1]))
        session.timers.remove(timer)
        timer[2](timer[3])


def glutMainLoop():
    """Runs the headless script (see the module comment), then returns."""
    _need_window("glutMainLoop")
    if session.in_main_loop:
        raise RuntimeError("glutMainLoop: already running")
    session.in_main_loop = True
    try:
        w, h = session.window_size
        x, y = session.mouse
        cb = session.callbacks
        if "Reshape" in cb:
            cb["Reshape"](w, h)
        else:
            session.GL().glViewport(0, 0, w, h)
        if "Visibility" in cb and not session.leave:
            cb["Visibility"](_E.GLUT_VISIBLE)
        for key in session.keys:
            if session.leave:
                break
            if "Keyboard" in cb:
                cb["Keyboard"](key, x, y)
            if "KeyboardUp" in cb and not session.leave:
                cb["KeyboardUp"](key, x, y)
        for key in session.special:
            if session.leave:
                break
            if "Special" in cb:
                cb["Special"](key, x, y)
            if "SpecialUp" in cb and not session.leave:
                cb["SpecialUp"](key, x, y)
        for i in range(session.frames):
            if session.leave:
                break
            session.frame_index = i
            session.clock_ms = i * 1000.0 / session.fps
            _fire_timers()
            if session.leave:
                break
            display = cb.get("Display")
            if display is None:
                raise RuntimeError("glutMainLoop: no display callback registered (glutDisplayFunc)")
            session.redisplay = False
            session.swapped = False
            display()
            if not session.swapped:
                session.capture()  # a single-buffered program shows what display drew
            if "Idle" in cb and not session.leave:
                cb["Idle"]()
    finally:
        session.in_main_loop = False
    if "Close" in session.callbacks:
        session.callbacks["Close"]()


# -- text (headless: nothing to rasterize fonts with; widths as freeglut's fixed fonts) ----

def glutBitmapCharacter(font, character):
    pass


def glutBitmapString(font, string):
    pass


def glutBitmapWidth(font, character):
    return 8


def glutStrokeCharacter(font, character):
    pass


def glutStrokeString(font, string):
    pass


def glutStrokeWidth(font, character):
    return 104


def glutBitmapLength(font, string):
    return 8 * len(string)


# Font handles (pointers in PyOpenGL; freeglut's numbering here): text draws nothing headless.
GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN = 0, 1
GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13 = 2, 3
GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24 = 4, 5
GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18 = 6, 7, 8


# `from OpenGL.GLUT import *` gives a program the GLUT names only (not the loop's helpers).
__all__ = [name for name in dir() if name.startswith(("glut", "GLUT"))]
