"""GLUT in PyOpenGL's spelling (freeglut's API, OpenGL.GLUT.freeglut's names included):
freeglut's solids (glenv.shapes), its bitmap and stroke fonts (glenv.glut.fonts), menus, and a
headless window loop.

The headless window loop
------------------------
There is no window system: glutCreateWindow makes a context (`session.create_context(w, h,
context_options(mode))`, by default a glenv.Context with the buffers glutInitDisplayMode
asked for), and glutMainLoop runs a fixed script instead of waiting for events:

  1. every window's reshape callback with its size (or glViewport(0, 0, w, h) without one),
     in creation order, then visibility (GLUT_VISIBLE) / window status (GLUT_FULLY_RETAINED);
  2. `session.events`, in order, to the first top-level window (see `deliver`):
       ("key", b"a")           keyboard (b"a", x, y), then keyboard-up
       ("special", code)       special (GLUT_KEY_UP, x, y), then special-up
       ("mouse", b, s, x, y)   mouse (button, GLUT_DOWN/GLUT_UP, x, y); a press of a button
                               with an attached menu opens the menu instead (as freeglut):
                               till that button's release, motion and clicks are the menu's
       ("motion", x, y)        motion while a button is held, passive motion otherwise
       ("wheel", dir, x, y)    mouse-wheel (0, +1 up / -1 down, x, y); without one, the mouse
                               callback gets button 3 (up) / 4 (down) pressed and released
       ("menu", value)         the entry of that value (an int) or label (a str) in the menus
                               attached to the window, searched button by button, depth
                               first: its menu's callback(value), between menu-status calls
     x, y are the last mouse position (0, 0 at first); entry (GLUT_ENTERED) comes before
     the first mouse event;
  3. `session.frames` rounds of: clock = i * 1000 / fps ms; sizes asked for by
     glutReshapeWindow / glutFullScreen are applied (reshape callback); due timers fire (the
     rule below); every window's display, hidden ones too, in creation order; the first
     top-level window's frame is captured at each of its glutSwapBuffers, or after its
     display when that did not swap (a single-buffered program: what it drew; tools/corpus.py
     reads Mesa's frame at the same points); the idle callback.

Timers: a round fires, in order of due time then registration, exactly the timers that were
registered before the round began and are due by its clock. A timer registered during a round
(from a timer, display, idle or input callback), whatever its delay, 0 ms included, waits for
the next round: the clock does not move within a round, so anything else lets a timer that
re-arms itself with 0 ms spin forever. With freeglut's real clock such a timer is bounded by
the millisecond clock moving on (fg_main.c fghCheckTimers); here by the round.

glutLeaveMainLoop / glutDestroyWindow of the last top-level window end the loop after the
current step; glutMainLoop then returns (freeglut's GLUT_ACTION_CONTINUE_EXECUTION behaviour).
glutMainLoopEvent runs the script one round per call (the first call does steps 1 and 2
too; idle is glutMainLoop's, not glutMainLoopEvent's); a call after the last round raises
ScriptDone, which `glenv run` treats as a normal end. glutGet(GLUT_ELAPSED_TIME) reads the
simulated clock, so animations are reproducible frame by frame.

Sub-windows get their own context (their drawing never reaches the saved frame, as a child X
window's does not reach its parent's buffer); glutSetWindow makes a window's context current.
glutReshapeWindow / glutFullScreen resize the window at the next round's start (the context's
buffers take the new size, so later saved frames have it), whatever size the session gave
the window first (`glenv run --size` is the size glutCreateWindow makes).

The loop talks to GL only through `session.gl` (glenv.gl by default), so the same module
drives a program on Mesa's real GL in the test oracle. `glenv run` installs a session with
its options (glenv.runner); a script that imports glenv.glut itself gets the default one:
glutMainLoop draws one frame, and `glenv.glut.session.last_frame` holds it (H, W, 4).
"""
import sys as _sys
import time as _time

from ..enums import *  # noqa: F401,F403  (GLUT_ constants, as OpenGL.GLUT exports them)
from ..shapes import *  # noqa: F401,F403
from . import fonts as _fonts
from .. import enums as _E
from .fonts import (GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_HELVETICA_10,  # noqa: F401
                    GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18, GLUT_BITMAP_TIMES_ROMAN_10,
                    GLUT_BITMAP_TIMES_ROMAN_24, GLUT_STROKE_MONO_ROMAN, GLUT_STROKE_ROMAN)

# freeglut 3.4's values (freeglut_std.h / freeglut_ext.h) where PyOpenGL's table lacks or differs
GLUT_KEY_NUM_LOCK, GLUT_KEY_BEGIN, GLUT_KEY_DELETE = 0x006D, 0x006E, 0x006F
GLUT_KEY_SHIFT_L, GLUT_KEY_SHIFT_R, GLUT_KEY_CTRL_L, GLUT_KEY_CTRL_R = 0x0070, 0x0071, 0x0072, 0x0073
GLUT_KEY_ALT_L, GLUT_KEY_ALT_R, GLUT_KEY_SUPER_L, GLUT_KEY_SUPER_R = 0x0074, 0x0075, 0x0076, 0x0077
GLUT_ACTIVE_SUPER = 0x0008
GLUT_WINDOW_BORDER_HEIGHT, GLUT_VERSION = 0x01FB, 0x01FC
GLUT_DIRECT_RENDERING, GLUT_FULL_SCREEN = 0x01FE, 0x01FF
GLUT_SKIP_STALE_MOTION_EVENTS, GLUT_GEOMETRY_VISUALIZE_NORMALS = 0x0204, 0x0205
GLUT_STROKE_FONT_DRAW_JOIN_DOTS, GLUT_ALLOW_NEGATIVE_WINDOW_POSITION = 0x0206, 0x0207
GLUT_WINDOW_SRGB = 0x007D
GLUT_HAS_MULTI = 1
GLUT_APPSTATUS_PAUSE, GLUT_APPSTATUS_RESUME = 0x0001, 0x0002

FREEGLUT_VERSION = 30400  # glutGet(GLUT_VERSION): the freeglut whose behaviour this follows
SCREEN_SIZE = (1024, 768)  # the reference's Xvfb screen (REFERENCE.md §9)
SCREEN_SIZE_MM = (260, 195)  # what that Xvfb screen reports


class ScriptDone(BaseException):
    """glutMainLoopEvent called after the script's last round: the run is over (not an error)."""


class ScriptError(RuntimeError):
    """The run's script asks for something the program does not offer (e.g. a --menu entry)."""


def context_options(mode):
    """The buffers of a window of display mode `mode`, as Mesa's GLX visual on Xvfb gives them
    through freeglut (measured with glGetIntegerv and glutGet): GLUT_STENCIL gives depth 24 +
    stencil 8 (GLUT_DEPTH or not: Mesa has no stencil-only visual), GLUT_DEPTH alone depth 32,
    neither no depth and no stencil buffer; destination alpha 8 only with GLUT_ALPHA (it reads
    1 otherwise); accumulation 16 bits per channel (alpha too) with GLUT_ACCUM."""
    mode = int(mode)
    stencil = 8 if mode & _E.GLUT_STENCIL else 0
    depth = 24 if stencil else 32 if mode & _E.GLUT_DEPTH else 0
    return {"depth_bits": depth, "stencil_bits": stencil, "alpha_bits": 8 if mode & _E.GLUT_ALPHA else 0,
            "accum_bits": 16 if mode & _E.GLUT_ACCUM else 0,
            "double_buffer": bool(mode & _E.GLUT_DOUBLE)}


class Window:
    def __init__(self, number, title, size, position, mode, parent=0):
        self.number, self.title, self.parent = number, title, parent
        self.size, self.position, self.mode = size, position, mode
        self.icon_title = title
        self.callbacks = {}
        self.menus = {}  # button -> menu id
        self.context = None
        self.shown = True
        self.full_screen = False
        self.pending_size = None  # glutReshapeWindow's request, applied at the next round
        self.cursor = _E.GLUT_CURSOR_INHERIT
        self.data = None


class Menu:
    def __init__(self, number, callback):
        self.number, self.callback = number, callback
        self.entries = []  # [label, value, submenu id or None]
        self.data = None


class HeadlessSession:
    """What glutMainLoop does, and where frames go. `glenv.glut.session` is the active one.

    frames: display rounds; size: (w, h) overriding glutInitWindowSize; events: the input
    script (see the module comment); keys / special: shorthand for leading ("key", k) /
    ("special", code) events; fps: simulated frame rate; mouse: the initial pointer position.
    on_frame(index, rgba): called with each captured frame ((H, W, 4) uint8, top row first).
    create_context(w, h[, options]): makes the GL context of a window (default glenv.Context
    with `context_options(display mode)`); read_frame(): reads the current frame (default the
    glenv context's read_pixels).
    """

    def __init__(self, frames=1, size=None, keys=(), special=(), fps=60.0, on_frame=None,
                 create_context=None, read_frame=None, gl=None, mouse=(0, 0), events=()):
        if int(frames) < 0:
            raise ValueError(f"frames must be >= 0, got {frames}")
        self.frames = int(frames)
        self.size = None if size is None else (int(size[0]), int(size[1]))
        keys = [k if isinstance(k, bytes) else str(k).encode("latin-1") for k in keys]
        self.events = ([("key", k) for k in keys] + [("special", int(k)) for k in special]
                       + [tuple(e) for e in events])
        if not fps > 0:
            raise ValueError(f"fps must be > 0, got {fps}")
        self.fps = float(fps)
        self.on_frame = on_frame
        self.create_context = create_context
        self.read_frame = read_frame
        self.gl = gl
        self.initial_mouse = (int(mouse[0]), int(mouse[1]))
        self.reset()

    def reset(self):
        self.window_size = (300, 300)  # freeglut's default window size
        self.window_position = (-1, -1)
        self.display_mode = _E.GLUT_RGBA | _E.GLUT_SINGLE | _E.GLUT_DEPTH  # freeglut's default
        self.context_version = (1, 0)
        self.context_profile = 0
        self.context_flags = 0
        self.options = {_E.GLUT_ACTION_ON_WINDOW_CLOSE: _E.GLUT_ACTION_EXIT, GLUT_DIRECT_RENDERING: 1}
        self.windows = {}  # number -> Window
        self.contexts = []  # every window's context, in creation order (closed by the caller)
        self.window = 0  # the current window
        self.next_window = 1
        self.menus = {}
        self.menu = 0  # the current menu
        self.next_menu = 1
        self.global_callbacks = {}  # Idle, MenuStatus, MenuState
        self.timers = []  # [due_ms, order, func, value]
        self.timer_order = 0
        self.clock_ms = 0.0
        self.leave = False
        self.redisplay = False
        self.started = False
        self.round = 0
        self.frame_index = 0
        self.swapped = False
        self.captured = 0
        self.in_main_loop = False
        self.last_frame = None
        self.mouse = self.initial_mouse
        self.buttons = set()  # mouse buttons held down
        self.menu_open = None  # the button holding a menu open
        self.entered = False
        self.start_time = _time.monotonic()

    # -- helpers
    def GL(self):
        if self.gl is None:
            from .. import gl as _gl

            self.gl = _gl
        return self.gl

    @property
    def main(self):
        """The first top-level window still open (its frames are the saved ones), or None."""
        for window in self.windows.values():
            if window.parent == 0:
                return window
        return None

    @property
    def context(self):
        """The first window's context (None before glutCreateWindow)."""
        return self.contexts[0] if self.contexts else None

    @property
    def callbacks(self):
        current = self.windows.get(self.window)
        return current.callbacks if current is not None else {}

    def release_program(self):
        """Drop what references the program (callbacks, timers, menus), so that its objects are
        collected now, while its GL context is still current (a texture class whose __del__
        calls glDeleteTextures then runs as it would in a live window)."""
        for window in self.windows.values():
            window.callbacks.clear()
        self.global_callbacks.clear()
        self.timers.clear()
        self.menus.clear()
        self.events = []

    def capture(self):
        main = self.main
        if self.read_frame is not None:
            frame = self.read_frame()
        elif main is not None and main.context is not None:
            frame = main.context.read_pixels()
        else:
            frame = None
        if frame is not None and not main.mode & _E.GLUT_ALPHA:
            frame = frame.copy()
            frame[..., 3] = 255  # no destination alpha: the window shows it opaque
        self.last_frame = frame
        if self.on_frame is not None and frame is not None:
            self.on_frame(self.captured, frame)
        self.captured += 1


session = HeadlessSession()


def _need_window(name):
    if session.window == 0 or session.window not in session.windows:
        raise RuntimeError(f"{name}: no current window (call glutCreateWindow first)")
    return session.windows[session.window]


def _make_current(window):
    session.window = window.number
    context = window.context
    if context is not None and hasattr(context, "make_current") and not getattr(context, "closed", False):
        from ..context import current_context

        if current_context() is not context:
            context.make_current()


# -- initialisation ------------------------------------------------------------------------

def glutInit(*args):
    """Accepts PyOpenGL's forms (glutInit(), glutInit(sys.argv), glutInit(argc, argv), str or
    bytes arguments); returns the argument list without the GLUT options freeglut consumes."""
    if len(args) == 1 and isinstance(args[0], (list, tuple)):
        argv = list(args[0])
    elif len(args) == 2 and isinstance(args[1], (list, tuple)):
        argv = list(args[1])
    elif args:
        argv = [a for a in args]
    else:
        argv = list(_sys.argv)
    out, skip = [], 0
    for arg in argv:
        text = arg.decode("latin-1") if isinstance(arg, bytes) else str(arg)
        if skip:
            skip -= 1
            continue
        if text in ("-display", "-geometry"):  # freeglut's options with a value
            skip = 1
            continue
        if text in ("-direct", "-indirect", "-iconic", "-gldebug", "-sync"):
            continue
        out.append(arg)
    return out


def glutInitDisplayMode(mode):
    session.display_mode = int(mode)


def glutInitDisplayString(string):
    pass  # freeglut parses it only for a few visual criteria; the headless window is RGBA


def glutInitWindowSize(width, height):
    session.window_size = (int(width), int(height))


def glutInitWindowPosition(x, y):
    session.window_position = (int(x), int(y))


def glutSetOption(what, value):
    session.options[int(what)] = int(value)


def glutInitContextVersion(major, minor):
    session.context_version = (int(major), int(minor))


def glutInitContextProfile(profile):
    session.context_profile = int(profile)


def glutInitContextFlags(flags):
    session.context_flags = int(flags)


def glutInitErrorFunc(func):
    pass


def glutInitWarningFunc(func):
    pass


def _make_context(width, height, mode):
    if session.create_context is not None:
        try:
            return session.create_context(width, height, context_options(mode))
        except TypeError as exc:  # a two-argument factory (the test oracle's)
            if "positional argument" not in str(exc):
                raise
            return session.create_context(width, height)
    from ..context import Context

    return Context(width, height, **context_options(mode))


def _new_window(title, size, position, parent):
    if size[0] < 1 or size[1] < 1:
        raise ValueError(f"glutCreateWindow: the window size must be positive, got {size[0]}x{size[1]}")
    number = session.next_window
    session.next_window += 1
    window = Window(number, title, size, position, session.display_mode, parent)
    window.context = _make_context(size[0], size[1], session.display_mode)
    session.contexts.append(window.context)
    session.windows[number] = window
    session.window = number
    return number


def glutCreateWindow(title=b""):
    """Creates a headless window (its size, or the session's --size); returns its number."""
    size = session.size if session.size is not None and session.main is None else session.window_size
    return _new_window(title, tuple(size), session.window_position, 0)


def glutCreateSubWindow(window, x, y, width, height):
    """A child window with its own context; its drawing does not reach the saved frame."""
    if int(window) not in session.windows:
        raise RuntimeError(f"glutCreateSubWindow: no window {window}")
    return _new_window(b"", (int(width), int(height)), (int(x), int(y)), int(window))


def _close(window):
    """Drops the window and its sub-windows (their contexts stay open until the run ends:
    `session.contexts`)."""
    for child in [w for w in session.windows.values() if w.parent == window.number]:
        _close(child)
    session.windows.pop(window.number, None)
    if "Close" in window.callbacks:
        window.callbacks["Close"]()


def glutDestroyWindow(window):
    target = session.windows.get(int(window))
    if target is None:
        return
    _close(target)
    if session.window == target.number:
        session.window = 0
    if not any(w.parent == 0 for w in session.windows.values()):
        session.leave = True


def glutGetWindow():
    return session.window if session.window in session.windows else 0


def glutSetWindow(window):
    target = session.windows.get(int(window))
    if target is None:
        raise RuntimeError(f"glutSetWindow: no window {window}")
    _make_current(target)


def glutSetWindowTitle(title):
    _need_window("glutSetWindowTitle").title = title


def glutSetIconTitle(title):
    _need_window("glutSetIconTitle").icon_title = title


def glutReshapeWindow(width, height):
    """The window takes the size at the next round (before its timers), with a reshape call."""
    if int(width) < 1 or int(height) < 1:
        raise ValueError(f"glutReshapeWindow: the size must be positive, got {width}x{height}")
    _need_window("glutReshapeWindow").pending_size = (int(width), int(height))


def glutPositionWindow(x, y):
    window = _need_window("glutPositionWindow")
    window.position = (int(x), int(y))
    window.full_screen = False


def glutFullScreen():
    window = _need_window("glutFullScreen")
    window.full_screen = True
    window.pending_size = SCREEN_SIZE


def glutLeaveFullScreen():
    _need_window("glutLeaveFullScreen").full_screen = False


def glutFullScreenToggle():
    window = _need_window("glutFullScreenToggle")
    (glutLeaveFullScreen if window.full_screen else glutFullScreen)()


def _set_shown(shown, status):
    window = _need_window("glutShowWindow")
    window.shown = shown
    callbacks = window.callbacks
    if "WindowStatus" in callbacks:
        callbacks["WindowStatus"](status)
    if "Visibility" in callbacks:
        callbacks["Visibility"](_E.GLUT_VISIBLE if shown else _E.GLUT_NOT_VISIBLE)


def glutShowWindow():
    _set_shown(True, _E.GLUT_FULLY_RETAINED)


def glutHideWindow():
    _set_shown(False, _E.GLUT_HIDDEN)


def glutIconifyWindow():
    _set_shown(False, _E.GLUT_HIDDEN)


def glutPushWindow():
    pass  # stacking order: nothing overlaps a headless window


def glutPopWindow():
    pass


def glutSetCursor(cursor):
    _need_window("glutSetCursor").cursor = int(cursor)


def glutWarpPointer(x, y):
    session.mouse = (int(x), int(y))


def glutIgnoreKeyRepeat(ignore):
    session.options["ignore_key_repeat"] = int(bool(ignore))


def glutSetKeyRepeat(mode):
    session.options["key_repeat"] = int(mode)


def glutSetWindowData(data):
    _need_window("glutSetWindowData").data = data


def glutGetWindowData():
    return _need_window("glutGetWindowData").data


def glutSetColor(index, red, green, blue):
    pass  # colour-index mode: the headless window is RGBA


def glutGetColor(index, component):
    return -1.0  # freeglut's answer for an RGBA window


def glutCopyColormap(window):
    pass


def glutEstablishOverlay():
    pass


def glutRemoveOverlay():
    pass


def glutUseLayer(layer):
    pass


def glutPostOverlayRedisplay():
    pass


def glutPostWindowOverlayRedisplay(window):
    pass


def glutShowOverlay():
    pass


def glutHideOverlay():
    pass


def glutLayerGet(what):
    what = int(what)
    if what == _E.GLUT_LAYER_IN_USE:
        return _E.GLUT_NORMAL
    if what == _E.GLUT_TRANSPARENT_INDEX:
        return -1  # no overlay
    return 0  # GLUT_OVERLAY_POSSIBLE, GLUT_HAS_OVERLAY, GLUT_NORMAL_DAMAGED, GLUT_OVERLAY_DAMAGED


def glutReportErrors():
    pass


def glutForceJoystickFunc():
    pass


def glutVideoResizeGet(what):
    return 0  # no video resizing (freeglut's answer on X11)


def glutSetupVideoResizing():
    pass


def glutStopVideoResizing():
    pass


def glutVideoResize(x, y, width, height):
    pass


def glutVideoPan(x, y, width, height):
    pass


def glutExtensionSupported(name):
    """Whether the current context's GL_EXTENSIONS lists `name` (as freeglut answers)."""
    _need_window("glutExtensionSupported")
    name = name.decode() if isinstance(name, bytes) else str(name)
    try:
        extensions = session.GL().glGetString(_E.GL_EXTENSIONS) or b""
    except Exception:
        return 0
    if isinstance(extensions, bytes):
        extensions = extensions.decode("latin-1")
    return int(name in str(extensions).split())


def glutGetProcAddress(name):
    name = name.decode() if isinstance(name, bytes) else str(name)
    return globals().get(name) or getattr(session.GL(), name, None)


def glutGetModeValues(mode):
    """The values a display-mode criterion can take (GLUT_MULTISAMPLE: none headless)."""
    return []


GLUT_GUARD_CALLBACKS = False  # PyOpenGL's flag; callbacks here are plain Python calls


def glutGameModeString(string):
    pass


def glutEnterGameMode():
    return glutCreateWindow(b"GameMode")


def glutLeaveGameMode():
    pass


def glutGameModeGet(what):
    what = int(what)
    if what == _E.GLUT_GAME_MODE_POSSIBLE:
        return 1
    if what == _E.GLUT_GAME_MODE_WIDTH:
        return SCREEN_SIZE[0]
    if what == _E.GLUT_GAME_MODE_HEIGHT:
        return SCREEN_SIZE[1]
    if what == _E.GLUT_GAME_MODE_PIXEL_DEPTH:
        return 24
    return 0


# -- callbacks -----------------------------------------------------------------------------

_GLOBAL_CALLBACKS = ("Idle", "MenuStatus", "MenuState")


def _callback_setter(name):
    def setter(func, *args):
        if func is not None and not callable(func):
            raise TypeError(f"glut{name}Func: {func!r} is not callable")
        if name in _GLOBAL_CALLBACKS:
            table = session.global_callbacks
        else:
            table = _need_window(f"glut{name}Func").callbacks
        if func is None:
            table.pop(name, None)
        else:
            table[name] = func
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
glutMouseWheelFunc = _callback_setter("MouseWheel")
glutVisibilityFunc = _callback_setter("Visibility")
glutWindowStatusFunc = _callback_setter("WindowStatus")
glutEntryFunc = _callback_setter("Entry")
glutCloseFunc = _callback_setter("Close")
glutWMCloseFunc = glutCloseFunc
glutPositionFunc = _callback_setter("Position")
glutOverlayDisplayFunc = _callback_setter("OverlayDisplay")
glutMenuStatusFunc = _callback_setter("MenuStatus")
glutMenuStateFunc = _callback_setter("MenuState")
glutMenuDestroyFunc = _callback_setter("MenuDestroy")
# devices a headless run has none of: the callbacks are kept and never called
glutSpaceballMotionFunc = _callback_setter("SpaceballMotion")
glutSpaceballRotateFunc = _callback_setter("SpaceballRotate")
glutSpaceballButtonFunc = _callback_setter("SpaceballButton")
glutButtonBoxFunc = _callback_setter("ButtonBox")
glutDialsFunc = _callback_setter("Dials")
glutTabletMotionFunc = _callback_setter("TabletMotion")
glutTabletButtonFunc = _callback_setter("TabletButton")
glutMultiEntryFunc = _callback_setter("MultiEntry")
glutMultiButtonFunc = _callback_setter("MultiButton")
glutMultiMotionFunc = _callback_setter("MultiMotion")
glutMultiPassiveFunc = _callback_setter("MultiPassive")
glutInitContextFunc = _callback_setter("InitContext")
glutAppStatusFunc = _callback_setter("AppStatus")


def glutJoystickFunc(func, interval):
    _need_window("glutJoystickFunc").callbacks["Joystick"] = func


def glutTimerFunc(msecs, func, value):
    """Calls func(value) once the simulated clock has advanced by msecs, in a later round
    than the one registering it (the rule in the module comment)."""
    if not callable(func):
        raise TypeError(f"glutTimerFunc: {func!r} is not callable")
    session.timer_order += 1
    session.timers.append([session.clock_ms + max(0.0, float(msecs)), session.timer_order, func, value])


def glutPostRedisplay():
    session.redisplay = True


def glutPostWindowRedisplay(window):
    session.redisplay = True


def glutSwapBuffers():
    """Captures the frame when the current window is the first top-level one."""
    window = _need_window("glutSwapBuffers")
    if window is session.main:
        session.swapped = True
        session.capture()


# -- menus ---------------------------------------------------------------------------------

def _need_menu(name):
    menu = session.menus.get(session.menu)
    if menu is None:
        raise RuntimeError(f"{name}: no current menu (call glutCreateMenu first)")
    return menu


def _label(label):
    return label.decode("latin-1") if isinstance(label, bytes) else str(label)


def glutCreateMenu(func):
    """A new menu calling func(value) on a selection; it becomes the current menu."""
    if not callable(func):
        raise TypeError(f"glutCreateMenu: {func!r} is not callable")
    number = session.next_menu
    session.next_menu += 1
    session.menus[number] = Menu(number, func)
    session.menu = number
    return number


def glutDestroyMenu(menu):
    target = session.menus.pop(int(menu), None)
    if target is None:
        return
    for window in session.windows.values():
        window.menus = {b: m for b, m in window.menus.items() if m != target.number}
    if session.menu == target.number:
        session.menu = 0
    destroy = session.callbacks.get("MenuDestroy")
    if destroy is not None:
        destroy()


def glutGetMenu():
    return session.menu if session.menu in session.menus else 0


def glutSetMenu(menu):
    if int(menu) not in session.menus:
        raise RuntimeError(f"glutSetMenu: no menu {menu}")
    session.menu = int(menu)


def glutAddMenuEntry(label, value):
    _need_menu("glutAddMenuEntry").entries.append([_label(label), int(value), None])


def glutAddSubMenu(label, submenu):
    if int(submenu) not in session.menus:
        raise RuntimeError(f"glutAddSubMenu: no menu {submenu}")
    _need_menu("glutAddSubMenu").entries.append([_label(label), None, int(submenu)])


def _item(name, item):
    menu = _need_menu(name)
    if not 1 <= int(item) <= len(menu.entries):
        raise RuntimeError(f"{name}: the current menu has no item {item} (it has {len(menu.entries)})")
    return menu


def glutChangeToMenuEntry(item, label, value):
    _item("glutChangeToMenuEntry", item).entries[int(item) - 1] = [_label(label), int(value), None]


def glutChangeToSubMenu(item, label, submenu):
    if int(submenu) not in session.menus:
        raise RuntimeError(f"glutChangeToSubMenu: no menu {submenu}")
    _item("glutChangeToSubMenu", item).entries[int(item) - 1] = [_label(label), None, int(submenu)]


def glutRemoveMenuItem(item):
    del _item("glutRemoveMenuItem", item).entries[int(item) - 1]


def glutAttachMenu(button):
    _need_window("glutAttachMenu").menus[int(button)] = _need_menu("glutAttachMenu").number


def glutDetachMenu(button):
    _need_window("glutDetachMenu").menus.pop(int(button), None)


def glutSetMenuData(data):
    _need_menu("glutSetMenuData").data = data


def glutGetMenuData():
    return _need_menu("glutGetMenuData").data


def glutSetMenuFont(menu, font):
    pass  # nothing is drawn of a headless menu


def _find_entry(menu, wanted, seen):
    if menu.number in seen:
        return None
    seen.add(menu.number)
    for label, value, submenu in menu.entries:
        if submenu is None and (value == wanted if isinstance(wanted, int) else label == wanted):
            return menu, value
        if submenu is not None and submenu in session.menus:
            found = _find_entry(session.menus[submenu], wanted, seen)
            if found:
                return found
    return None


def _describe_menus(window):
    items = []
    for button in sorted(window.menus):
        menu = session.menus.get(window.menus[button])
        if menu is not None:
            items += [f"{value} {label!r}" for label, value, sub in menu.entries if sub is None]
    return ", ".join(items) or "none"


def select_menu(window, wanted):
    """Selects the entry of value `wanted` (int) or label (str) in `window`'s attached menus."""
    found = None
    for button in sorted(window.menus):
        menu = session.menus.get(window.menus[button])
        if menu is not None:
            found = _find_entry(menu, wanted, set())
            if found:
                break
    if found is None:
        what = "no menu attached to the window" if not window.menus else \
            f"entries of the attached menus: {_describe_menus(window)}"
        raise ScriptError(f"--menu {wanted}: no such menu entry ({what})")
    menu, value = found
    x, y = session.mouse
    status, state = session.global_callbacks.get("MenuStatus"), session.global_callbacks.get("MenuState")
    if status is not None:
        status(_E.GLUT_MENU_IN_USE, x, y)
    elif state is not None:
        state(_E.GLUT_MENU_IN_USE)
    previous = session.menu
    session.menu = menu.number  # glutGetMenu() in the callback is the menu selected from
    try:
        menu.callback(value)
    finally:
        if previous in session.menus:
            session.menu = previous
    if session.leave:
        return
    if status is not None:
        status(_E.GLUT_MENU_NOT_IN_USE, x, y)
    elif state is not None:
        state(_E.GLUT_MENU_NOT_IN_USE)


# -- queries -------------------------------------------------------------------------------

def _window_get(window, what):
    w, h = window.size
    options = context_options(window.mode)
    alpha = options["alpha_bits"]
    accum = options["accum_bits"]
    table = {
        _E.GLUT_WINDOW_WIDTH: w, _E.GLUT_WINDOW_HEIGHT: h,
        _E.GLUT_WINDOW_X: window.position[0], _E.GLUT_WINDOW_Y: window.position[1],
        _E.GLUT_WINDOW_DOUBLEBUFFER: int(options["double_buffer"]),
        _E.GLUT_WINDOW_DEPTH_SIZE: options["depth_bits"], _E.GLUT_WINDOW_STENCIL_SIZE: options["stencil_bits"],
        _E.GLUT_WINDOW_RED_SIZE: 8, _E.GLUT_WINDOW_GREEN_SIZE: 8, _E.GLUT_WINDOW_BLUE_SIZE: 8,
        _E.GLUT_WINDOW_ALPHA_SIZE: alpha, _E.GLUT_WINDOW_BUFFER_SIZE: 24 + alpha,
        _E.GLUT_WINDOW_ACCUM_RED_SIZE: accum, _E.GLUT_WINDOW_ACCUM_GREEN_SIZE: accum,
        _E.GLUT_WINDOW_ACCUM_BLUE_SIZE: accum, _E.GLUT_WINDOW_ACCUM_ALPHA_SIZE: accum,
        _E.GLUT_WINDOW_RGBA: 1, _E.GLUT_WINDOW_COLORMAP_SIZE: 0, _E.GLUT_WINDOW_NUM_SAMPLES: 0,
        _E.GLUT_WINDOW_STEREO: 0, GLUT_WINDOW_SRGB: 0,
        _E.GLUT_WINDOW_PARENT: window.parent,
        _E.GLUT_WINDOW_NUM_CHILDREN: sum(1 for c in session.windows.values() if c.parent == window.number),
        _E.GLUT_WINDOW_CURSOR: window.cursor, _E.GLUT_WINDOW_FORMAT_ID: 0,
        _E.GLUT_WINDOW_BORDER_WIDTH: 0, GLUT_WINDOW_BORDER_HEIGHT: 0,  # no window manager on Xvfb
        GLUT_FULL_SCREEN: int(window.full_screen),
    }
    return table.get(what)


def glutGet(what):
    """freeglut's answers for a headless window on the reference's Xvfb screen."""
    what = int(what)
    if what == _E.GLUT_ELAPSED_TIME:
        return int(session.clock_ms)
    window = session.windows.get(session.window)
    if window is not None:
        value = _window_get(window, what)
        if value is not None:
            return value
    elif what in (_E.GLUT_WINDOW_WIDTH, _E.GLUT_WINDOW_HEIGHT, _E.GLUT_WINDOW_X, _E.GLUT_WINDOW_Y):
        return 0
    init = {
        _E.GLUT_SCREEN_WIDTH: SCREEN_SIZE[0], _E.GLUT_SCREEN_HEIGHT: SCREEN_SIZE[1],
        _E.GLUT_SCREEN_WIDTH_MM: SCREEN_SIZE_MM[0], _E.GLUT_SCREEN_HEIGHT_MM: SCREEN_SIZE_MM[1],
        _E.GLUT_INIT_WINDOW_WIDTH: session.window_size[0], _E.GLUT_INIT_WINDOW_HEIGHT: session.window_size[1],
        _E.GLUT_INIT_WINDOW_X: session.window_position[0], _E.GLUT_INIT_WINDOW_Y: session.window_position[1],
        _E.GLUT_INIT_DISPLAY_MODE: session.display_mode, _E.GLUT_INIT_STATE: 1,
        _E.GLUT_DISPLAY_MODE_POSSIBLE: 1, GLUT_VERSION: FREEGLUT_VERSION,
        _E.GLUT_MENU_NUM_ITEMS: len(session.menus[session.menu].entries) if session.menu in session.menus else 0,
        _E.GLUT_INIT_MAJOR_VERSION: session.context_version[0],
        _E.GLUT_INIT_MINOR_VERSION: session.context_version[1],
        _E.GLUT_INIT_FLAGS: session.context_flags, _E.GLUT_INIT_PROFILE: session.context_profile,
        _E.GLUT_RENDERING_CONTEXT: session.options.get(_E.GLUT_RENDERING_CONTEXT, _E.GLUT_CREATE_NEW_CONTEXT),
        GLUT_DIRECT_RENDERING: session.options.get(GLUT_DIRECT_RENDERING, 1),
        _E.GLUT_ACTION_ON_WINDOW_CLOSE: session.options[_E.GLUT_ACTION_ON_WINDOW_CLOSE],
        _E.GLUT_MULTISAMPLE: session.options.get(_E.GLUT_MULTISAMPLE, 4),
        GLUT_SKIP_STALE_MOTION_EVENTS: session.options.get(GLUT_SKIP_STALE_MOTION_EVENTS, 0),
        GLUT_GEOMETRY_VISUALIZE_NORMALS: session.options.get(GLUT_GEOMETRY_VISUALIZE_NORMALS, 0),
        GLUT_STROKE_FONT_DRAW_JOIN_DOTS: session.options.get(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 0),
        GLUT_ALLOW_NEGATIVE_WINDOW_POSITION: session.options.get(GLUT_ALLOW_NEGATIVE_WINDOW_POSITION, 0),
    }
    return init.get(what, -1)  # freeglut: "glutGet(): missing enum handle", -1


def glutDeviceGet(what):
    what = int(what)
    table = {_E.GLUT_HAS_KEYBOARD: 1, _E.GLUT_HAS_MOUSE: 1, _E.GLUT_NUM_MOUSE_BUTTONS: 3,
             _E.GLUT_DEVICE_IGNORE_KEY_REPEAT: session.options.get("ignore_key_repeat", 0),
             _E.GLUT_DEVICE_KEY_REPEAT: session.options.get("key_repeat", _E.GLUT_KEY_REPEAT_ON)}
    return table.get(what, 0)  # spaceball, dials, tablet, joystick: none


def glutGetModifiers():
    return 0  # the scripted keys and clicks come without Shift / Ctrl / Alt


def glutLeaveMainLoop():
    session.leave = True


# -- the loop ------------------------------------------------------------------------------

def _fire_timers():
    """The round's timers: registered before it began (order <= the snapshot), due by now."""
    snapshot = session.timer_order
    while not session.leave:
        due = [t for t in session.timers if t[0] <= session.clock_ms and t[1] <= snapshot]
        if not due:
            return
        timer = min(due, key=lambda t: (t[0], t[1]))
        session.timers.remove(timer)
        timer[2](timer[3])


def _reshape(window, size):
    window.size = size
    if window.context is not None and hasattr(window.context, "resize"):
        window.context.resize(*size)
    _make_current(window)
    reshape = window.callbacks.get("Reshape")
    if reshape is not None:
        reshape(*size)
    else:
        session.GL().glViewport(0, 0, *size)


def _windows_in_order():
    return [w for w in list(session.windows.values()) if w.number in session.windows]


def deliver(event):
    """One scripted input event to the first top-level window (see the module comment)."""
    window = session.main
    if window is None:
        return
    _make_current(window)
    cb = window.callbacks
    kind, *args = event
    x, y = session.mouse
    if kind == "key":
        for name in ("Keyboard", "KeyboardUp"):
            if name in cb and not session.leave:
                cb[name](args[0], x, y)
        return
    if kind == "special":
        for name in ("Special", "SpecialUp"):
            if name in cb and not session.leave:
                cb[name](int(args[0]), x, y)
        return
    if kind == "menu":
        select_menu(window, args[0])
        return
    if not session.entered:
        session.entered = True
        if "Entry" in cb:
            cb["Entry"](_E.GLUT_ENTERED)
            if session.leave:
                return
    if kind == "mouse":
        button, state, x, y = (int(a) for a in args)
        session.mouse = (x, y)
        if button in window.menus or session.menu_open is not None:
            # the press opens the attached menu: motion and buttons are the menu's till the release
            if session.menu_open is None and state == _E.GLUT_DOWN:
                session.menu_open = button
            elif session.menu_open == button and state == _E.GLUT_UP:
                session.menu_open = None
            return
        if state == _E.GLUT_DOWN:
            session.buttons.add(button)
        else:
            session.buttons.discard(button)
        if "Mouse" in cb:
            cb["Mouse"](button, state, x, y)
    elif kind == "motion":
        x, y = (int(a) for a in args)
        session.mouse = (x, y)
        if session.menu_open is not None:
            return
        name = "Motion" if session.buttons else "PassiveMotion"
        if name in cb:
            cb[name](x, y)
    elif kind == "wheel":
        direction, x, y = (int(a) for a in args)
        session.mouse = (x, y)
        if "MouseWheel" in cb:
            cb["MouseWheel"](0, direction, x, y)
        elif "Mouse" in cb:
            button = 3 if direction > 0 else 4
            cb["Mouse"](button, _E.GLUT_DOWN, x, y)
            if not session.leave:
                cb["Mouse"](button, _E.GLUT_UP, x, y)
    else:
        raise ValueError(f"unknown scripted event {event!r}")


def _start():
    """Steps 1 and 2 of the script: reshape, visibility, the input events."""
    session.started = True
    for window in _windows_in_order():
        if session.leave:
            return
        _reshape(window, window.size)
        cb = window.callbacks
        if "Visibility" in cb and not session.leave:
            cb["Visibility"](_E.GLUT_VISIBLE)
        if "WindowStatus" in cb and not session.leave:
            cb["WindowStatus"](_E.GLUT_FULLY_RETAINED)
    for event in session.events:
        if session.leave:
            return
        deliver(event)


def _round(index):
    """Step 3 of the script, once: resizes asked for, timers, display of every window."""
    session.frame_index = index
    session.clock_ms = index * 1000.0 / session.fps
    for window in _windows_in_order():
        if window.pending_size is not None and not session.leave:
            size, window.pending_size = window.pending_size, None
            if size != window.size:
                _reshape(window, size)
    _fire_timers()
    main = session.main
    for window in _windows_in_order():
        if session.leave:
            return
        display = window.callbacks.get("Display")
        if display is None:
            raise RuntimeError(f"glutMainLoop: no display callback registered for window {window.number} "
                               "(glutDisplayFunc)")
        _make_current(window)
        if window is main:
            session.redisplay = False
            session.swapped = False
        display()
        if window is main and not session.swapped and window.number in session.windows:
            session.capture()  # what display drew (tools/corpus.py reads GL_BACK / GL_FRONT then)
    if main is not None and main.number in session.windows:
        _make_current(main)


def glutMainLoop():
    """Runs the headless script (see the module comment), then returns."""
    _need_window("glutMainLoop")
    if session.in_main_loop:
        raise RuntimeError("glutMainLoop: already running")
    session.in_main_loop = True
    try:
        if not session.started:
            _start()
        while session.round < session.frames and not session.leave:
            index = session.round
            session.round += 1
            _round(index)
            idle = session.global_callbacks.get("Idle")
            if idle is not None and not session.leave:
                idle()
    finally:
        session.in_main_loop = False


def glutMainLoopEvent():
    """One round of the script per call (the first also reshapes and delivers the input)."""
    if session.in_main_loop or not session.windows:
        return
    if session.round >= session.frames or session.leave:
        raise ScriptDone()
    if not session.started:
        _start()
    index = session.round
    session.round += 1
    _round(index)


def glutCheckLoop():
    glutMainLoopEvent()


def glutExit():
    session.leave = True


# -- text ----------------------------------------------------------------------------------

def glutBitmapCharacter(font, character):
    """freeglut's glyph through glBitmap at the raster position (glenv.glut.fonts)."""
    _fonts.bitmap_character(session.GL(), font, character)


def glutBitmapString(font, string):
    _fonts.bitmap_string(session.GL(), font, string)


def glutBitmapWidth(font, character):
    return _fonts.bitmap_width(font, character)


def glutBitmapLength(font, string):
    return _fonts.bitmap_length(font, string)


def glutBitmapHeight(font):
    return _fonts.bitmap_height(font)


def glutStrokeCharacter(font, character):
    """freeglut's strokes as GL_LINE_STRIPs, then glTranslatef by the advance."""
    _fonts.stroke_character(session.GL(), font, character)


def glutStrokeString(font, string):
    _fonts.stroke_string(session.GL(), font, string)


def glutStrokeWidthf(font, character):
    return _fonts.stroke_width_f(font, character)


def glutStrokeWidth(font, character):
    return int(_fonts.stroke_width_f(font, character) + 0.5)


def glutStrokeLengthf(font, string):
    return _fonts.stroke_length_f(font, string)


def glutStrokeLength(font, string):
    return int(_fonts.stroke_length_f(font, string) + 0.5)


def glutStrokeHeight(font):
    return _fonts.stroke_height(font)


# `from OpenGL.GLUT import *` gives a program the GLUT names only (not the loop's helpers).
__all__ = [name for name in dir() if name.startswith(("glut", "GLUT"))]
