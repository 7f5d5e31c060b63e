"""pygame's window half, headless: pygame.display, event, key, mouse and time for `glenv run`.

The real pygame stays for everything else (Surface, image, font, draw, transform, mixer,
math): `install(pygame)` puts this module's `display`, `event`, `key`, `mouse` and `time`
modules in the real package's place for the run (SDL's dummy video driver underneath, so
Surface.convert works), `uninstall()` puts the real ones back.

`session` (glenv.toolkits.session) says what the window does: set_mode with OPENGL makes the
GL context of the window size (the session's size overriding); flip/update capture a frame;
each event pump (event.get, poll, wait, pump) delivers one step of the scripted input as
KEYDOWN/KEYUP (and TEXTINPUT), MOUSEMOTION, MOUSEBUTTONDOWN/UP and MOUSEWHEEL events, and
key.get_pressed / mouse.get_pos follow it; once `session.frames` frames are shown, the pumps
report QUIT. pygame.time reads the simulated clock; delay and wait advance it, nothing sleeps.
"""
import os
import types

from .. import enums as _E
from .session import US_SHIFTED, Session

session = Session()
_real = {}  # the real pygame submodules while installed, and the real package
_state = None

_SPECIAL_NAMES = {
    _E.GLUT_KEY_UP: "K_UP", _E.GLUT_KEY_DOWN: "K_DOWN", _E.GLUT_KEY_LEFT: "K_LEFT",
    _E.GLUT_KEY_RIGHT: "K_RIGHT", _E.GLUT_KEY_PAGE_UP: "K_PAGEUP", _E.GLUT_KEY_PAGE_DOWN: "K_PAGEDOWN",
    _E.GLUT_KEY_HOME: "K_HOME", _E.GLUT_KEY_END: "K_END", _E.GLUT_KEY_INSERT: "K_INSERT",
    **{getattr(_E, f"GLUT_KEY_F{i}"): f"K_F{i}" for i in range(1, 13)},
}
_CONTROL = {"\x1b": "K_ESCAPE", "\r": "K_RETURN", "\n": "K_RETURN", "\t": "K_TAB", "\x08": "K_BACKSPACE",
            "\x7f": "K_DELETE"}
# SDL's defaults for the GL attributes a program did not set (SDL_video.c)
_GL_DEFAULTS = {"GL_RED_SIZE": 3, "GL_GREEN_SIZE": 3, "GL_BLUE_SIZE": 2, "GL_ALPHA_SIZE": 0,
                "GL_DEPTH_SIZE": 16, "GL_STENCIL_SIZE": 0, "GL_DOUBLEBUFFER": 1,
                "GL_MULTISAMPLEBUFFERS": 0, "GL_MULTISAMPLESAMPLES": 0}


def buffers(asked):
    """The buffers SDL's window gets for these GL attributes on Mesa's GLX (Xvfb), as
    glenv.Context options: SDL takes the deepest depth buffer, 32 bits, unless a stencil
    buffer is asked for (24 + 8 then, even with GL_DEPTH_SIZE 0); no alpha unless asked."""
    depth, stencil = asked["GL_DEPTH_SIZE"], asked["GL_STENCIL_SIZE"]
    if stencil:
        depth_bits, stencil_bits = 24, 8
    else:
        depth_bits, stencil_bits = (32 if depth else 0), 0
    return {"depth_bits": depth_bits, "stencil_bits": stencil_bits, "alpha_bits": 8 if asked["GL_ALPHA_SIZE"] else 0,
            "double_buffer": bool(asked["GL_DOUBLEBUFFER"])}


def _pg():
    return _real["pygame"]


class _State:
    def __init__(self):
        self.display_init = False
        self.surface = None
        self.native = None
        self.flags = 0
        self.caption = ("pygame window", "pygame window")
        self.gl_attributes = {}
        self.buffers = None
        self.queue = []
        self.pressed = set()
        self.mods = 0
        self.mouse_pos = (0, 0)
        self.mouse_rel = (0, 0)
        self.buttons = [False] * 5
        self.quit_sent = False
        self.timers = {}  # event type -> [interval_ms, next_ms, loops left or 0, event]
        self.blocked = set()


def key_of(kind, key):
    """(pygame key, unicode, mods) for a script key: 1-char bytes or a GLUT_KEY_* code."""
    pg = _pg()
    if kind == "special":
        return getattr(pg, _SPECIAL_NAMES.get(key, "K_UNKNOWN")), "", 0
    ch = key.decode("latin-1")
    if ch in _CONTROL:
        return getattr(pg, _CONTROL[ch]), ch if ch in "\r\t\x08\x1b" else "", 0
    if ch in US_SHIFTED or ch.isupper():
        return ord(US_SHIFTED.get(ch, ch.lower())), ch, pg.KMOD_LSHIFT
    return ord(ch), ch, 0


# -- event delivery ------------------------------------------------------------------------

def _pump():
    """One step of the script into the queue (and QUIT once the frames are shown)."""
    pg = _pg()
    session.backend.pump()
    s = _state
    for event in session.next_events():
        kind = event[0]
        if kind in ("key", "special"):
            key, text, mods = key_of(kind, event[1])
            if event[2]:
                s.pressed.add(key)
                s.mods = mods
                _post(pg.event.Event(pg.KEYDOWN, key=key, mod=mods, unicode=text, scancode=0, window=None))
                if text and text.isprintable():
                    _post(pg.event.Event(pg.TEXTINPUT, text=text, window=None))
            else:
                s.pressed.discard(key)
                _post(pg.event.Event(pg.KEYUP, key=key, mod=mods, unicode=text, scancode=0, window=None))
                s.mods = 0
        elif kind == "move":
            pos = (int(event[1]), int(event[2]))
            if pos == s.mouse_pos:
                continue  # the pointer did not move: no event, as in a window
            rel = (pos[0] - s.mouse_pos[0], pos[1] - s.mouse_pos[1])
            s.mouse_pos, s.mouse_rel = pos, rel
            _post(pg.event.Event(pg.MOUSEMOTION, pos=pos, rel=rel, buttons=tuple(s.buttons[:3]),
                                 touch=False, window=None))
        elif kind == "button":
            button = {0: 1, 1: 2, 2: 3}.get(event[1], event[1] + 1)
            s.buttons[button - 1] = event[2]
            kind = pg.MOUSEBUTTONDOWN if event[2] else pg.MOUSEBUTTONUP
            _post(pg.event.Event(kind, pos=s.mouse_pos, button=button, touch=False, window=None))
        elif kind == "scroll":
            dx, dy = int(event[1]), int(event[2])
            _post(pg.event.Event(pg.MOUSEWHEEL, x=dx, y=dy, flipped=False, precise_x=float(dx),
                                 precise_y=float(dy), touch=False, window=None))
            if dy:  # SDL also reports the wheel as buttons 4 (up) and 5 (down)
                button = 4 if dy > 0 else 5
                for kind in (pg.MOUSEBUTTONDOWN, pg.MOUSEBUTTONUP):
                    _post(pg.event.Event(kind, pos=s.mouse_pos, button=button, touch=False, window=None))
    now = session.clock_ms
    for etype, timer in list(s.timers.items()):
        while timer[1] <= now:
            _post(timer[3])
            timer[1] += timer[0]
            if timer[2]:
                timer[2] -= 1
                if timer[2] == 0:
                    del s.timers[etype]
                    break
    if session.done and not s.quit_sent and s.native is not None:
        s.quit_sent = True  # the window is closing: as a click on its close button
        _post(pg.event.Event(pg.QUIT))


def _post(event):
    if event.type not in _state.blocked:
        _state.queue.append(event)


def _types(eventtype):
    if eventtype is None:
        return None
    return set(eventtype) if isinstance(eventtype, (list, tuple, set)) else {eventtype}


def event_get(eventtype=None, pump=True, exclude=None):
    if pump:
        _pump()
    wanted, excluded = _types(eventtype), _types(exclude) or set()
    taken = [e for e in _state.queue if (wanted is None or e.type in wanted) and e.type not in excluded]
    _state.queue = [e for e in _state.queue if not any(e is t for t in taken)]
    return taken


def event_poll():
    if not _state.queue:
        _pump()
    return _state.queue.pop(0) if _state.queue else _pg().event.Event(_pg().NOEVENT)


def event_wait(timeout=0):
    """The next event; with none scripted left, VIDEOEXPOSE (NOEVENT after `timeout` ms)
    rather than waiting forever, and QUIT once the frames are shown or the program waits on
    without drawing (glenv.toolkits.session)."""
    if not _state.queue:
        _pump()
    if _state.queue:
        return _state.queue.pop(0)
    pg = _pg()
    if session.waited_idle():
        _state.quit_sent = True
        return pg.event.Event(pg.QUIT)
    if timeout:
        session.wait(timeout)
        return pg.event.Event(pg.NOEVENT)
    return pg.event.Event(pg.VIDEOEXPOSE)


def event_pump():
    _pump()


def event_peek(eventtype=None, pump=True):
    if pump:
        _pump()
    wanted = _types(eventtype)
    if wanted is None:
        return bool(_state.queue)
    return any(e.type in wanted for e in _state.queue)


def event_clear(eventtype=None, pump=True):
    if pump:
        _pump()
    wanted = _types(eventtype)
    _state.queue = [e for e in _state.queue if wanted is not None and e.type not in wanted]


def event_post(event):
    _post(event)
    return True


def event_set_blocked(eventtype):
    if eventtype is None:
        _state.blocked.clear()  # pygame: None blocks nothing... as set_allowed(all)
    else:
        _state.blocked |= _types(eventtype)


def event_set_allowed(eventtype):
    if eventtype is None:
        _state.blocked.clear()
    else:
        _state.blocked -= _types(eventtype)


def event_get_blocked(eventtype):
    return bool(_types(eventtype) & _state.blocked)


def _noop(*args, **kwargs):
    return None


# -- display -------------------------------------------------------------------------------

def display_init():
    _real["display"].init()  # SDL's video (the dummy driver's) for Surface.convert and friends
    _state.display_init = True


def display_quit():
    if _state.native is not None:
        session.backend.destroy(_state.native)
    _state.native = None
    _state.surface = None
    _state.display_init = False


def display_get_init():
    return _state.display_init


def set_mode(size=(0, 0), flags=0, depth=0, display=0, vsync=0):
    """The window: with OPENGL, a GL context of `size` (the session's size overriding; (0, 0)
    the desktop's) made current; the returned Surface is the dummy driver's of that size. Called
    again, the window (and its GL context, textures and all) stays, resized, as SDL's does."""
    pg = _pg()
    display_init()
    size = tuple(int(v) for v in size) if size and size[0] and size[1] else get_desktop_sizes()[0]
    size = session.size or size
    if not flags & pg.OPENGL:
        raise _pg().error("glenv runs pygame programs that draw with OpenGL: "
                          "call pygame.display.set_mode(size, pygame.OPENGL | pygame.DOUBLEBUF)")
    if _state.native is not None:
        session.backend.resize(_state.native, *size)
        _state.surface = getattr(_state.native, "surface", None) or _dummy_surface(size)
        return _state.surface
    _state.buffers = buffers({name: _state.gl_attributes.get(getattr(pg, name), value)
                              for name, value in _GL_DEFAULTS.items()})
    attributes = dict(_state.buffers, sdl=dict(_state.gl_attributes))
    _state.native = session.backend.create(*size, attributes, flags=flags)
    session.backend.make_current(_state.native)
    # a real window's surface where the backend opened one; else the dummy driver's (convert() works)
    _state.surface = getattr(_state.native, "surface", None) or _dummy_surface(size)
    _state.flags = flags
    return _state.surface


def _dummy_surface(size):
    real = _real["display"]
    try:
        return real.set_mode(size)
    except _pg().error:  # SDL keeps a stale window across pygame.quit(); a fresh video start drops it
        real.quit()
        real.init()
        return real.set_mode(size)


def get_surface():
    return _state.surface


def flip():
    """Shows (captures) the frame."""
    if _state.native is None:
        raise _pg().error("video system not initialized")
    rgba = session.backend.read_frame(_state.native) if _state.flags & _pg().OPENGL else None
    session.backend.swap(_state.native)
    session.swapped(rgba)


def update(rectangle=None, *rects):
    flip()


def set_caption(title, icontitle=None):
    _state.caption = (title, icontitle if icontitle is not None else title)


def get_caption():
    return _state.caption


def gl_set_attribute(flag, value):
    _state.gl_attributes[int(flag)] = int(value)


def gl_get_attribute(flag):
    """What the window was made with (its buffers), else what was asked for."""
    pg = _pg()
    b = _state.buffers or buffers({name: _state.gl_attributes.get(getattr(pg, name), value)
                                   for name, value in _GL_DEFAULTS.items()})
    made = {pg.GL_RED_SIZE: 8, pg.GL_GREEN_SIZE: 8, pg.GL_BLUE_SIZE: 8, pg.GL_ALPHA_SIZE: b["alpha_bits"],
            pg.GL_DEPTH_SIZE: b["depth_bits"], pg.GL_STENCIL_SIZE: b["stencil_bits"],
            pg.GL_DOUBLEBUFFER: int(b["double_buffer"])}
    flag = int(flag)
    if flag in made:
        return made[flag]
    return _state.gl_attributes.get(flag, 0)


def get_window_size():
    return _state.surface.get_size() if _state.surface is not None else (0, 0)


def get_driver():
    return "glenv"


def get_active():
    return _state.native is not None


def mode_ok(size, flags=0, depth=0, display=0):
    return 32


def list_modes(depth=0, flags=0, display=0):
    return [(1920, 1080), (1600, 900), (1280, 1024), (1280, 720), (1024, 768), (800, 600), (640, 480)]


def get_desktop_sizes():
    return [(1920, 1080)]


def get_num_displays():
    return 1


def get_wm_info():
    return {}


def toggle_fullscreen():
    return 0


class VideoInfo:
    """pygame.display.Info(): a 32-bit 1920x1080 desktop, current_w/h the window's."""

    hw, wm, video_mem, bitsize, bytesize = 0, 1, 0, 32, 4
    blit_hw = blit_hw_CC = blit_hw_A = blit_sw = blit_sw_CC = blit_sw_A = 0
    masks, shifts, losses = (0xFF0000, 0xFF00, 0xFF, 0), (16, 8, 0, 0), (0, 0, 0, 8)

    def __init__(self):
        w, h = get_window_size() if _state.surface is not None else (1920, 1080)
        self.current_w, self.current_h = w, h

    def __repr__(self):
        return f"<VideoInfo(glenv headless, current_w = {self.current_w}, current_h = {self.current_h})>"


# -- key, mouse ----------------------------------------------------------------------------

class _Pressed:
    """pygame.key.get_pressed()'s result: indexable by any K_* constant."""

    def __init__(self, pressed):
        self._pressed = frozenset(pressed)

    def __getitem__(self, key):
        return int(key) in self._pressed

    def __len__(self):
        return 512

    def __iter__(self):
        return (i in self._pressed for i in range(512))


def key_get_pressed():
    return _Pressed(_state.pressed)


def key_get_mods():
    return _state.mods


def key_set_mods(mods):
    _state.mods = int(mods)


def key_get_focused():
    return _state.native is not None


def key_get_repeat():
    return (0, 0)


def mouse_get_pos():
    return _state.mouse_pos


def mouse_get_rel():
    rel, _state.mouse_rel = _state.mouse_rel, (0, 0)
    return rel


def mouse_get_pressed(num_buttons=3, desktop=False):
    return tuple(_state.buttons[:5 if num_buttons == 5 else 3])


def mouse_set_pos(*pos):
    pos = pos[0] if len(pos) == 1 else pos
    _state.mouse_pos = (int(pos[0]), int(pos[1]))


def mouse_get_focused():
    return _state.native is not None


def mouse_get_visible():
    return True


# -- time ----------------------------------------------------------------------------------

def get_ticks():
    """Milliseconds on the simulated clock (see glenv.toolkits.session)."""
    return int(session.clock_ms)


def delay(milliseconds):
    session.wait(milliseconds)
    return int(max(0, milliseconds))


def set_timer(event, millis, loops=0):
    etype = event if isinstance(event, int) else event.type
    if not millis:
        _state.timers.pop(etype, None)
        return
    obj = event if not isinstance(event, int) else _pg().event.Event(event)
    _state.timers[etype] = [float(millis), session.clock_ms + millis, int(loops), obj]


class Clock:
    """pygame.time.Clock on the simulated clock: tick() returns the simulated milliseconds
    since the last tick. tick(framerate) caps the frame rate as pygame's does, by moving the
    simulated clock on to 1000 / framerate ms after the last tick instead of sleeping."""

    def __init__(self):
        self._last = None
        self._time = 0
        self._times = []

    def tick(self, framerate=0):
        now = session.clock_ms
        if framerate and self._last is not None and now - self._last < 1000.0 / framerate:
            session.wait(1000.0 / framerate - (now - self._last))
            now = session.clock_ms
        self._time = int(now - self._last) if self._last is not None else 0
        self._last = now
        if self._time:
            self._times = (self._times + [self._time])[-10:]
        return self._time

    tick_busy_loop = tick

    def get_time(self):
        return self._time

    def get_rawtime(self):
        return self._time

    def get_fps(self):
        return 1000.0 * len(self._times) / sum(self._times) if self._times else 0.0


# -- the modules ---------------------------------------------------------------------------

def _module(module_name, doc, **members):
    module = types.ModuleType(f"pygame.{module_name}", doc)
    for key, value in members.items():
        setattr(module, key, value)
    real = getattr(_pg(), module_name)
    # what glenv does not replace is the real module's (pygame's C code calls e.g. time's init)
    module.__getattr__ = lambda attribute: getattr(real, attribute)
    return module


def _modules():
    pg = _pg()
    display = _module(
        "display", "glenv's headless pygame.display",
        init=display_init, quit=display_quit, get_init=display_get_init, set_mode=set_mode,
        get_surface=get_surface, flip=flip, update=update, set_caption=set_caption,
        get_caption=get_caption, gl_set_attribute=gl_set_attribute, gl_get_attribute=gl_get_attribute,
        get_window_size=get_window_size, get_driver=get_driver, get_active=get_active, mode_ok=mode_ok,
        list_modes=list_modes, get_desktop_sizes=get_desktop_sizes, get_num_displays=get_num_displays,
        get_wm_info=get_wm_info, toggle_fullscreen=toggle_fullscreen, Info=VideoInfo,
        set_icon=_noop, iconify=_noop, set_gamma=_noop, set_palette=_noop, set_allow_screensaver=_noop,
        gl_get_proc_address=lambda name: session.backend.get_proc_address(
            name.decode() if isinstance(name, bytes) else name))
    event = _module(
        "event", "glenv's headless pygame.event (pygame's own Event objects)",
        get=event_get, poll=event_poll, wait=event_wait, pump=event_pump, peek=event_peek,
        clear=event_clear, post=event_post, set_blocked=event_set_blocked,
        set_allowed=event_set_allowed, get_blocked=event_get_blocked, set_grab=_noop,
        get_grab=lambda: False, set_keyboard_grab=_noop, get_keyboard_grab=lambda: False,
        Event=pg.event.Event, EventType=pg.event.EventType, event_name=pg.event.event_name,
        custom_type=pg.event.custom_type)
    key = _module(
        "key", "glenv's headless pygame.key", get_pressed=key_get_pressed, get_mods=key_get_mods,
        set_mods=key_set_mods, get_focused=key_get_focused, set_repeat=_noop, get_repeat=key_get_repeat,
        name=pg.key.name, key_code=pg.key.key_code, start_text_input=_noop, stop_text_input=_noop,
        set_text_input_rect=_noop, ScancodeWrapper=_Pressed)
    mouse = _module(
        "mouse", "glenv's headless pygame.mouse", get_pos=mouse_get_pos, get_rel=mouse_get_rel,
        get_pressed=mouse_get_pressed, set_pos=mouse_set_pos, get_focused=mouse_get_focused,
        set_visible=lambda visible: True, get_visible=mouse_get_visible, set_cursor=_noop,
        get_cursor=_noop, set_system_cursor=_noop)
    time = _module(
        "time", "glenv's headless pygame.time, on the simulated clock", get_ticks=get_ticks,
        delay=delay, wait=delay, set_timer=set_timer, Clock=Clock)
    return {"display": display, "event": event, "key": key, "mouse": mouse, "time": time}


SUBMODULES = ("display", "event", "key", "mouse", "time")


def prepare_environment(video_driver="dummy"):
    """SDL's dummy drivers for the real pygame parts (no window, no sound device), set
    before pygame starts its video; returns the previous values for restore_environment."""
    names = ("SDL_VIDEODRIVER", "SDL_AUDIODRIVER", "PYGAME_HIDE_SUPPORT_PROMPT")
    saved = {name: os.environ.get(name) for name in names}
    os.environ.update(SDL_VIDEODRIVER=video_driver, SDL_AUDIODRIVER="dummy", PYGAME_HIDE_SUPPORT_PROMPT="1")
    return saved


def restore_environment(saved):
    for name, value in saved.items():
        if value is None:
            os.environ.pop(name, None)
        else:
            os.environ[name] = value


def install(pygame, new_session):
    """Put the headless submodules into the real `pygame` package for a run driven by
    `new_session`; returns the sys.modules entries to map (glenv.compat.mapped_modules)."""
    global session, _state
    uninstall()  # a run inside a run (a test's): the real modules are the ones to keep
    session, _state = new_session, _State()
    _real["pygame"] = pygame
    modules = _modules()
    for name, module in modules.items():
        _real[name] = getattr(pygame, name)
        setattr(pygame, name, module)
    return {f"pygame.{name}": module for name, module in modules.items()}


def uninstall():
    """The real submodules back; the window's context closed."""
    global _state
    pygame = _real.get("pygame")
    if pygame is None:
        return
    try:
        if _state is not None and _state.native is not None:
            session.backend.destroy(_state.native)
    finally:
        for name in SUBMODULES:
            setattr(pygame, name, _real[name])
        _real.clear()
        _state = None
