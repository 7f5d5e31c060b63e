"""A headless GLFW in the `glfw` package's spelling (pyGLFW), and its `glfw.GLFW` C-style names.

While `glenv run` runs a GLFW program, `import glfw` gives this module and `glfw.GLFW` its
`GLFW` submodule (glfwCreateWindow, GLFW_KEY_A...). `session` (glenv.toolkits.session) says
what the windows do: each window is a context of its size (the session's size overriding);
swap_buffers on the first window captures a frame, and every window's window_should_close
becomes true after `session.frames` swaps; the event functions (poll_events, wait_events,
wait_events_timeout) deliver the session's scripted input, one step per call, to the
callbacks and to get_key / get_mouse_button / get_cursor_pos. When the window is not of the
size the program asked for, the first pump reports the new size (window-size and
framebuffer-size callbacks), as a window manager's resize would. get_time reads the
simulated clock. The current context is per thread, as in GLFW; a glenv context belongs to
the thread that first makes it current, so a window's context cannot move to another thread
later (glenv.ContextError says so).
"""
import collections
import sys as _sys
import threading
import time as _time
import types

from . import glfw_constants as _C
from .glfw_constants import *  # noqa: F401,F403
from .session import US_SHIFTED, Session, StopProgram
from .. import enums as _E

session = Session()
# pyGLFW's own settings (its module-level switches), for programs that set them
ERROR_REPORTING = "warn"
NORMALIZE_GAMMA_RAMPS = True



class GLFWError(UserWarning):
    """pyGLFW's error class (with ERROR_REPORTING "raise"); the headless GLFW reports errors
    to the error callback only."""

    def __init__(self, message, error_code=None):
        super().__init__(message)
        self.error_code = error_code


_vidmode = collections.namedtuple("GLFWvidmode", ["size", "bits", "refresh_rate"])
_Size = collections.namedtuple("Size", ["width", "height"])
_Bits = collections.namedtuple("Bits", ["red", "green", "blue"])

# GLFW's default framebuffer: 8 bits a channel, 24 depth, 8 stencil, double-buffered
_DEFAULT_HINTS = {
    _C.RED_BITS: 8, _C.GREEN_BITS: 8, _C.BLUE_BITS: 8, _C.ALPHA_BITS: 8, _C.DEPTH_BITS: 24,
    _C.STENCIL_BITS: 8, _C.DOUBLEBUFFER: 1, _C.SAMPLES: 0, _C.RESIZABLE: 1, _C.VISIBLE: 1,
    _C.DECORATED: 1, _C.FOCUSED: 1, _C.CONTEXT_VERSION_MAJOR: 1, _C.CONTEXT_VERSION_MINOR: 0,
    _C.CLIENT_API: _C.OPENGL_API, _C.OPENGL_PROFILE: _C.OPENGL_ANY_PROFILE,
}

_CONTEXT_ATTRIBS = {_C.CONTEXT_VERSION_MAJOR: 1, _C.CONTEXT_VERSION_MINOR: 5, _C.CONTEXT_REVISION: 0,
                    _C.OPENGL_PROFILE: _C.OPENGL_ANY_PROFILE, _C.CLIENT_API: _C.OPENGL_API}

_SPECIAL = {
    _E.GLUT_KEY_UP: _C.KEY_UP, _E.GLUT_KEY_DOWN: _C.KEY_DOWN, _E.GLUT_KEY_LEFT: _C.KEY_LEFT,
    _E.GLUT_KEY_RIGHT: _C.KEY_RIGHT, _E.GLUT_KEY_PAGE_UP: _C.KEY_PAGE_UP,
    _E.GLUT_KEY_PAGE_DOWN: _C.KEY_PAGE_DOWN, _E.GLUT_KEY_HOME: _C.KEY_HOME, _E.GLUT_KEY_END: _C.KEY_END,
    _E.GLUT_KEY_INSERT: _C.KEY_INSERT,
    **{getattr(_E, f"GLUT_KEY_F{i}"): getattr(_C, f"KEY_F{i}") for i in range(1, 13)},
}
_CONTROL = {"\x1b": _C.KEY_ESCAPE, "\r": _C.KEY_ENTER, "\n": _C.KEY_ENTER, "\t": _C.KEY_TAB,
            "\x08": _C.KEY_BACKSPACE, "\x7f": _C.KEY_DELETE}
# GLUT's button numbering (the script's) to GLFW's
_BUTTONS = {0: _C.MOUSE_BUTTON_LEFT, 1: _C.MOUSE_BUTTON_MIDDLE, 2: _C.MOUSE_BUTTON_RIGHT}


def key_of(kind, key):
    """(GLFW key, codepoint or None, mods) for a script key: 1-char bytes or a GLUT_KEY_* code."""
    if kind == "special":
        return _SPECIAL.get(key, _C.KEY_UNKNOWN), None, 0
    ch = key.decode("latin-1")
    if ch in _CONTROL:
        return _CONTROL[ch], None, 0
    base, mods = ch, 0
    if ch in US_SHIFTED or ch.isupper():
        base, mods = US_SHIFTED.get(ch, ch.lower()), _C.MOD_SHIFT
    code = ord(base.upper())
    if not (32 <= code <= 96):
        return _C.KEY_UNKNOWN, ord(ch), mods
    return code, ord(ch), mods


def buffers(hints):
    """The buffers GLFW's window gets for these hints on Mesa's GLX (Xvfb), as glenv.Context
    options: a stencil buffer comes with 24 depth bits whatever DEPTH_BITS says; no depth
    buffer only where neither is asked for; alpha when ALPHA_BITS is not 0."""
    depth, stencil = hints[_C.DEPTH_BITS], hints[_C.STENCIL_BITS]
    if stencil:
        depth_bits, stencil_bits = 24, 8
    else:
        depth_bits, stencil_bits = (0 if not depth else 24 if depth <= 24 else 32), 0
    return {"depth_bits": depth_bits, "stencil_bits": stencil_bits, "alpha_bits": 8 if hints[_C.ALPHA_BITS] else 0,
            "double_buffer": bool(hints[_C.DOUBLEBUFFER])}


class Monitor:
    def __init__(self):
        self.name = b"glenv headless"
        self.mode = _vidmode(_Size(1920, 1080), _Bits(8, 8, 8), 60)

    def __repr__(self):
        return "<glenv headless GLFW monitor>"


class Window:
    """A GLFW window: its context (through the session's backend), callbacks and input state."""

    def __init__(self, width, height, title, hints, share):
        self.requested = (width, height)
        self.size = session.size or (width, height)
        self.title = title
        self.hints = dict(hints)
        attributes = dict(buffers(self.hints), glfw=self.hints)
        self.native = session.backend.create(*self.size, attributes, title=title,
                                             share=share.native if share is not None else None)
        self.callbacks = {}
        self.keys = {}
        self.buttons = {}
        self.cursor = (0.0, 0.0)
        self.should_close = False
        self.swaps = 0
        self.last_frame = None
        self.user_pointer = None
        self.pos = (0, 0)
        self.input_modes = {_C.CURSOR: _C.CURSOR_NORMAL, _C.STICKY_KEYS: 0, _C.STICKY_MOUSE_BUTTONS: 0}
        self.opacity = 1.0
        self.destroyed = False
        self.close_notified = False
        self.resize_pending = self.size != self.requested

    def callback(self, name, *args):
        func = self.callbacks.get(name)
        if func is not None:
            func(self, *args)

    def __bool__(self):
        return True

    def __repr__(self):
        return f"<glenv headless GLFW window {self.size[0]}x{self.size[1]}>"


class _State:
    def __init__(self):
        self.initialized = False
        self.hints = dict(_DEFAULT_HINTS)
        self.windows = []
        self.error_callback = None
        self.time_offset = 0.0
        self.monitor = Monitor()
        self.local = threading.local()
        self.swap_interval = 0


_state = _State()


def begin(new_session):
    """Start a run: `new_session` drives the windows; no window, hint or callback is left over."""
    global session, _state
    session, _state = new_session, _State()


def end():
    """After a run: the windows are destroyed (their contexts are the backend's `contexts`)."""
    for window in list(_state.windows):
        if getattr(_state.local, "window", None) is window:
            make_context_current(None)
        window.destroyed = True


def _error(code, description):
    if _state.error_callback is not None:
        _state.error_callback(code, description.encode())


def _main_window():
    live = [w for w in _state.windows if not w.destroyed]
    return live[0] if live else None


# -- initialisation ------------------------------------------------------------------------

def init():
    _state.initialized = True
    return True


def terminate():
    for window in list(_state.windows):
        destroy_window(window)
    _state.initialized = False
    _state.hints = dict(_DEFAULT_HINTS)


def init_hint(hint, value):
    pass


def get_version():
    return (3, 4, 0)


def get_version_string():
    return b"3.4.0 glenv headless"


def get_error():
    return (0, None)


def set_error_callback(cbfun):
    previous, _state.error_callback = _state.error_callback, cbfun
    return previous


def get_platform():
    return _C.PLATFORM_NULL


def platform_supported(platform):
    return int(platform == _C.PLATFORM_NULL)


# -- windows -------------------------------------------------------------------------------

def default_window_hints():
    _state.hints = dict(_DEFAULT_HINTS)


def window_hint(hint, value):
    _state.hints[int(hint)] = int(value)


def window_hint_string(hint, value):
    pass


def create_window(width, height, title, monitor, share):
    if not _state.initialized:
        _error(_C.NOT_INITIALIZED, "The GLFW library is not initialized")
        return None
    if width <= 0 or height <= 0:
        _error(_C.INVALID_VALUE, f"Invalid window size {width}x{height}")
        return None
    title.encode("utf-8")  # a str, as pyGLFW requires (bytes fail there the same way)
    window = Window(int(width), int(height), title, _state.hints, share)
    _state.windows.append(window)
    return window


def destroy_window(window):
    if window.destroyed:
        return
    if getattr(_state.local, "window", None) is window:
        make_context_current(None)
    session.backend.destroy(window.native)
    window.destroyed = True


def window_should_close(window):
    return int(window.should_close or window.destroyed or window.swaps >= session.frames)


def set_window_should_close(window, value):
    window.should_close = bool(value)


def set_window_title(window, title):
    window.title = title


def get_window_title(window):
    return window.title


def get_window_size(window):
    return window.size


def get_framebuffer_size(window):
    return window.size


def get_window_frame_size(window):
    return (0, 0, 0, 0)


def get_window_content_scale(window):
    return (1.0, 1.0)


def set_window_size(window, width, height):
    """Resizes the window (not under --size, which fixes it): the size callbacks come at the
    next event pump, as from the window system."""
    if session.size is not None or (int(width), int(height)) == window.size:
        return
    window.size = (int(width), int(height))
    session.backend.resize(window.native, *window.size)
    window.resize_pending = True


def set_window_size_limits(window, minwidth, minheight, maxwidth, maxheight):
    pass


def set_window_aspect_ratio(window, numer, denom):
    pass


def get_window_pos(window):
    return window.pos


def set_window_pos(window, x, y):
    window.pos = (int(x), int(y))


def get_window_attrib(window, attrib):
    attrib = int(attrib)
    if attrib in (_C.FOCUSED, _C.VISIBLE, _C.HOVERED):
        return 1
    if attrib in (_C.ICONIFIED, _C.MAXIMIZED):
        return 0
    if attrib in _CONTEXT_ATTRIBS:  # the context glenv gives, whatever was asked (glGetString(GL_VERSION))
        return _CONTEXT_ATTRIBS[attrib]
    return window.hints.get(attrib, 0)


def set_window_attrib(window, attrib, value):
    window.hints[int(attrib)] = int(value)


def get_window_user_pointer(window):
    return window.user_pointer


def set_window_user_pointer(window, pointer):
    window.user_pointer = pointer


def get_window_opacity(window):
    return window.opacity


def set_window_opacity(window, opacity):
    window.opacity = float(opacity)


def get_window_monitor(window):
    return None


def set_window_monitor(window, monitor, xpos, ypos, width, height, refresh_rate):
    pass


def _noop(*args):
    pass


show_window = hide_window = focus_window = iconify_window = restore_window = _noop
maximize_window = request_window_attention = set_window_icon = set_cursor = _noop
set_clipboard_string = set_gamma = set_gamma_ramp = destroy_cursor = _noop


def get_clipboard_string(window):
    return b""


def create_standard_cursor(shape):
    return object()


def create_cursor(image, xhot, yhot):
    return object()


# -- contexts ------------------------------------------------------------------------------

def make_context_current(window):
    """Makes the window's context current on this thread (None: no context)."""
    session.backend.make_current(None if window is None else window.native)
    _state.local.window = window


def get_current_context():
    return getattr(_state.local, "window", None)


def swap_buffers(window):
    """Shows (captures) the frame; the first window's swaps are the run's frames."""
    if window.destroyed:  # a thread that draws on after the run (or the window) ended
        raise StopProgram("swap_buffers: the window was destroyed")
    rgba = session.backend.read_frame(window.native)
    window.last_frame = rgba if rgba is not None else window.last_frame
    session.backend.swap(window.native)
    window.swaps += 1
    if window is _main_window():
        session.swapped(rgba)


def swap_interval(interval):
    _state.swap_interval = int(interval)


def extension_supported(extension):
    return 0


def get_proc_address(procname):
    name = procname.decode() if isinstance(procname, bytes) else str(procname)
    return session.backend.get_proc_address(name)


# -- events --------------------------------------------------------------------------------

def _deliver(window, event):
    kind = event[0]
    mods = 0
    if kind in ("key", "special"):
        key, codepoint, key_mods = key_of(kind, event[1])
        action = _C.PRESS if event[2] else _C.RELEASE
        window.keys[key] = action
        window.callback("key", key, 0, action, mods | key_mods)
        if event[2] and codepoint is not None:
            window.callback("char", codepoint)
            window.callback("char_mods", codepoint, mods | key_mods)
    elif kind == "button":
        button = _BUTTONS.get(event[1], event[1])
        action = _C.PRESS if event[2] else _C.RELEASE
        window.buttons[button] = action
        window.callback("mouse_button", button, action, mods)
    elif kind == "move":
        if window.cursor == (event[1], event[2]):
            return  # the pointer did not move: no event, as in a window
        window.cursor = (event[1], event[2])
        window.callback("cursor_pos", event[1], event[2])
    elif kind == "scroll":
        window.callback("scroll", event[1], event[2])


def _pump():
    """Delivers the next step of the scripted input; False when there was none."""
    session.backend.pump()
    window = _main_window()
    if window is None:
        return False
    for w in _state.windows:
        if w.resize_pending and not w.destroyed:
            w.resize_pending = False
            w.callback("window_size", *w.size)
            w.callback("framebuffer_size", *w.size)
    events = session.next_events()
    for event in events:
        _deliver(window, event)
    if session.done:
        _close_all()
    return bool(events)


def _close_all():
    for w in _state.windows:
        if not w.destroyed and not w.close_notified:
            w.close_notified = True  # the window is closing: as a click on its close button
            w.callback("close")


def poll_events():
    """Delivers the next step of the scripted input to the windows' callbacks."""
    _pump()
    _time.sleep(0)  # let a rendering thread run: this loop never blocks


def wait_events():
    """poll_events; with nothing scripted left, an expose (the refresh callbacks) instead of
    blocking forever, and a program that waits on without drawing has its windows closed
    (glenv.toolkits.session). Left to the clock where another thread may be drawing."""
    if _pump() or threading.active_count() > 1:
        _time.sleep(0)
        return
    for w in _state.windows:
        if not w.destroyed:
            w.callback("refresh")
    if session.waited_idle():
        for w in _state.windows:
            w.should_close = True
        _close_all()


def wait_events_timeout(timeout):
    poll_events()


def post_empty_event():
    pass


def get_key(window, key):
    return window.keys.get(int(key), _C.RELEASE)


def get_key_name(key, scancode):
    key = int(key)
    return chr(key).lower().encode() if 32 < key <= 96 else None


def get_key_scancode(key):
    return 0


def get_mouse_button(window, button):
    return window.buttons.get(int(button), _C.RELEASE)


def get_cursor_pos(window):
    return window.cursor


def set_cursor_pos(window, xpos, ypos):
    window.cursor = (float(xpos), float(ypos))


def get_input_mode(window, mode):
    return window.input_modes.get(int(mode), 0)


def set_input_mode(window, mode, value):
    window.input_modes[int(mode)] = value


def raw_mouse_motion_supported():
    return 0


def vulkan_supported():
    return 0


def joystick_present(joy):
    return 0


def joystick_is_gamepad(joy):
    return 0


def get_joystick_axes(joy):
    return ([], 0)


def get_joystick_buttons(joy):
    return ([], 0)


def get_joystick_hats(joy):
    return ([], 0)


def get_joystick_name(joy):
    return None


def get_gamepad_state(joy):
    return None


def _callback_setter(name):
    def setter(window, cbfun):
        previous = window.callbacks.get(name)
        if cbfun is None:
            window.callbacks.pop(name, None)
        else:
            window.callbacks[name] = cbfun
        return previous
    setter.__name__ = f"set_{name}_callback"
    setter.__doc__ = f"Sets the window's {name.replace('_', '-')} callback; returns the previous one."
    return setter


set_key_callback = _callback_setter("key")
set_char_callback = _callback_setter("char")
set_char_mods_callback = _callback_setter("char_mods")
set_mouse_button_callback = _callback_setter("mouse_button")
set_cursor_pos_callback = _callback_setter("cursor_pos")
set_cursor_enter_callback = _callback_setter("cursor_enter")
set_scroll_callback = _callback_setter("scroll")
set_framebuffer_size_callback = _callback_setter("framebuffer_size")
set_window_size_callback = _callback_setter("window_size")
set_window_close_callback = _callback_setter("close")
set_window_refresh_callback = _callback_setter("refresh")
set_window_focus_callback = _callback_setter("focus")
set_window_pos_callback = _callback_setter("pos")
set_window_iconify_callback = _callback_setter("iconify")
set_window_maximize_callback = _callback_setter("maximize")
set_window_content_scale_callback = _callback_setter("content_scale")
set_drop_callback = _callback_setter("drop")


def set_monitor_callback(cbfun):
    return None


def set_joystick_callback(cbfun):
    return None


# -- time ----------------------------------------------------------------------------------

def get_time():
    """Seconds on the simulated clock (see glenv.toolkits.session)."""
    return session.clock_ms / 1000.0 + _state.time_offset


def set_time(time):
    _state.time_offset = float(time) - session.clock_ms / 1000.0


def get_timer_value():
    return int(get_time() * 1e6)


def get_timer_frequency():
    return 1000000


# -- monitors ------------------------------------------------------------------------------

def get_monitors():
    return [_state.monitor]


def get_primary_monitor():
    return _state.monitor


def get_monitor_name(monitor):
    return monitor.name


def get_monitor_pos(monitor):
    return (0, 0)


def get_monitor_workarea(monitor):
    return (0, 0, *monitor.mode.size)


def get_monitor_physical_size(monitor):
    return (508, 286)  # a 23" 16:9 screen, in mm


def get_monitor_content_scale(monitor):
    return (1.0, 1.0)


def get_video_mode(monitor):
    return monitor.mode


def get_video_modes(monitor):
    sizes = [(640, 480), (800, 600), (1024, 768), (1280, 720), (1280, 1024), (1600, 900), (1920, 1080)]
    return [_vidmode(_Size(w, h), _Bits(8, 8, 8), 60) for w, h in sizes]


def get_gamma_ramp(monitor):
    return None


def get_monitor_user_pointer(monitor):
    return None


def set_monitor_user_pointer(monitor, pointer):
    pass


# -- the C-style names: glfw.GLFW ----------------------------------------------------------

def _camel(name):
    return "glfw" + "".join(part.capitalize() for part in name.split("_"))


def _c_module():
    module = types.ModuleType("glfw.GLFW", "glenv's headless GLFW in the C spelling (glfwInit, GLFW_KEY_A)")
    this = _sys.modules[__name__]
    for name, value in vars(_C).items():
        if name.isupper():
            setattr(module, "GLFW_" + name, value)
    module.GLFW_ERROR_REPORTING, module.GLFW_NORMALIZE_GAMMA_RAMPS = ERROR_REPORTING, NORMALIZE_GAMMA_RAMPS
    for name in _API:
        setattr(module, _camel(name), getattr(this, name))
    module.__all__ = [n for n in vars(module) if n.startswith(("glfw", "GLFW_"))]
    return module


_API = [name for name, value in list(globals().items())
        if not name.startswith("_") and callable(value) and name.islower() and name not in ("key_of", "begin", "end")
        and getattr(value, "__module__", None) == __name__]
__all__ = [n for n in dir(_C) if n.isupper()] + _API + ["GLFWError"]
GLFW = _c_module()
