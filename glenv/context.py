"""Headless GL contexts (EGL by default, OSMesa as fallback), the framebuffer and readback.

A glenv Context owns a moderngl core-profile context, an RGBA8 + depth24/stencil8
framebuffer, the fixed-function State that glenv.gl mutates, and the program cache.
"""
import ctypes
import ctypes.util
import os
import threading

from . import enums as E
from .errors import ContextError
from .rawgl import RawGL
from .state import CLIENT_CAPS, EDGE_FLAG_SLOT, FOG_COORD_SLOT, SECONDARY_COLOR_SLOT, State

BACKENDS = ("egl", "osmesa")
_INSTALL_HINT = {
    "egl": "Mesa's EGL (Debian/Ubuntu: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)",
    "osmesa": "OSMesa (Debian/Ubuntu: apt-get install libosmesa6)",
}


class _NoContext:
    """Stands in for the current state while no context is current: any GL call says so."""

    def __getattr__(self, name):
        raise ContextError("no current glenv context: create one with glenv.Context(width, height) "
                           "(or glutCreateWindow) before calling GL functions")


_NO_CONTEXT = _NoContext()
_local = threading.local()


def current_context():
    """The glenv Context current on this thread, or None."""
    return getattr(_local, "context", None)


def current():
    """The current Context, or a stand-in whose every attribute raises ContextError."""
    return getattr(_local, "context", None) or _NO_CONTEXT


def _egl_context():
    import moderngl

    libegl = ctypes.util.find_library("EGL") or "libEGL.so.1"
    egl = ctypes.CDLL(libegl)
    get_proc = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_char_p)(("eglGetProcAddress", egl))
    mgl = moderngl.create_standalone_context(backend="egl", require=330)
    return mgl, lambda name: get_proc(name.encode()), None


class _OSMesaLoader:
    """moderngl's loader protocol over an OSMesa core-profile context rendering to client memory."""

    OSMESA_FORMAT, OSMESA_DEPTH_BITS, OSMESA_STENCIL_BITS = 0x22, 0x30, 0x31
    OSMESA_PROFILE, OSMESA_CORE_PROFILE = 0x33, 0x34
    OSMESA_CONTEXT_MAJOR_VERSION, OSMESA_CONTEXT_MINOR_VERSION = 0x36, 0x37
    OSMESA_RGBA = 0x1908

    def __init__(self, lib):
        self.lib = lib
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint, ctypes.c_int,
                                          ctypes.c_int]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
        attribs = (ctypes.c_int * 13)(
            self.OSMESA_FORMAT, self.OSMESA_RGBA, self.OSMESA_DEPTH_BITS, 24, self.OSMESA_STENCIL_BITS, 8,
            self.OSMESA_PROFILE, self.OSMESA_CORE_PROFILE, self.OSMESA_CONTEXT_MAJOR_VERSION, 3,
            self.OSMESA_CONTEXT_MINOR_VERSION, 3, 0)
        self.handle = lib.OSMesaCreateContextAttribs(attribs, None)
        if not self.handle:
            raise RuntimeError("OSMesaCreateContextAttribs failed")
        # We render into our own framebuffer object; this 1×1 buffer only satisfies MakeCurrent.
        self.buffer = (ctypes.c_ubyte * 4)()
        self.__enter__()

    def load_opengl_function(self, name):
        return self.lib.OSMesaGetProcAddress(name.encode()) or 0

    def __enter__(self):
        if not self.lib.OSMesaMakeCurrent(self.handle, self.buffer, E.GL_UNSIGNED_BYTE, 1, 1):
            raise RuntimeError("OSMesaMakeCurrent failed")

    def __exit__(self, *args):
        pass

    def release(self):
        if self.handle:
            self.lib.OSMesaDestroyContext(self.handle)
            self.handle = None


def _osmesa_context():
    import moderngl

    name = ctypes.util.find_library("OSMesa") or "libOSMesa.so.8"
    loader = _OSMesaLoader(ctypes.CDLL(name))
    moderngl.init_context(loader)
    mgl = moderngl.get_context()
    return mgl, loader.load_opengl_function, loader


_FACTORIES = {"egl": _egl_context, "osmesa": _osmesa_context}


def _create_backend(backend):
    if backend is not None:
        order = [backend]
    elif os.environ.get("GLENV_BACKEND"):
        order = [os.environ["GLENV_BACKEND"]]
    else:
        order = list(BACKENDS)
    failures = []
    for name in order:
        if name not in _FACTORIES:
            raise ValueError(f"unknown glenv backend {name!r}: choose one of {', '.join(BACKENDS)}")
        try:
            return name, _FACTORIES[name]()
        except ImportError as error:  # moderngl itself is missing: no backend can work, say so
            if "moderngl" in str(error) or getattr(error, "name", None) == "moderngl":
                raise ContextError(f"glenv needs the moderngl package, which cannot be imported ({error}); "
                                   "install it: pip install moderngl") from None
            failures.append(f"{name}: {error}".strip().splitlines()[0])
        except Exception as error:  # each backend fails in its own way; report them all together
            failures.append(f"{name}: {error}".strip().splitlines()[0])
    hints = " or ".join(_INSTALL_HINT[name] for name in order)
    raise ContextError(f"no headless GL context could be created ({'; '.join(failures)}); install {hints}")


# (depth_bits, stencil_bits, alpha_bits) -> colour format, depth/stencil format, its attachment
_FORMATS = {
    (d, s, a): (E.GL_RGBA8 if a else E.GL_RGB8, fmt, attach)
    for (d, s), (fmt, attach) in {
        (24, 8): (E.GL_DEPTH24_STENCIL8, E.GL_DEPTH_STENCIL_ATTACHMENT),
        (24, 0): (E.GL_DEPTH_COMPONENT24, E.GL_DEPTH_ATTACHMENT),
        (32, 0): (E.GL_DEPTH_COMPONENT32, E.GL_DEPTH_ATTACHMENT),
        (0, 8): (E.GL_STENCIL_INDEX8, E.GL_STENCIL_ATTACHMENT),
        (0, 0): (None, None),
    }.items()
    for a in (0, 8)
}


class Context:
    """A headless GL context with a framebuffer of width × height: RGBA8 + depth24/stencil8 by
    default; depth_bits (0, 24, 32), stencil_bits (0, 8), alpha_bits (0, 8) choose others (a
    GLUT window's glutInitDisplayMode); double_buffer is what GL_DOUBLEBUFFER reports (frames are
    read from the one colour buffer either way): True a double-buffered window (draws and reads
    GL_BACK), False a single-buffered one (GL_FRONT only, GL_BACK is GL_INVALID_OPERATION), None
    (the default) an offscreen surface as the oracle's EGL pbuffer: not double-buffered, yet it
    draws to GL_BACK, reads GL_FRONT and takes both (Mesa's pbuffers); accum_bits=16
    adds an accumulation buffer (none by default, as the oracle's pbuffer has none).

    It is made current for glenv.gl on creation; `make_current()` switches back to it.
    `texgen` is the default evaluation of sphere/reflection/normal-map texgen: "vertex" (GL's
    behaviour) or "fragment" (accurate); glHint(GLENV_TEXGEN_HINT, ...) overrides it.
    """

    def __init__(self, width, height, backend=None, texgen="vertex", depth_bits=24, stencil_bits=8,
                 alpha_bits=8, double_buffer=None, accum_bits=0):
        width, height = int(width), int(height)
        if width < 1 or height < 1:
            raise ValueError(f"context size must be positive, got {width}x{height}")
        if texgen not in ("vertex", "fragment"):
            raise ValueError(f"texgen must be 'vertex' or 'fragment', got {texgen!r}")
        if (depth_bits, stencil_bits, alpha_bits) not in _FORMATS:
            raise ValueError(f"unsupported buffers depth_bits={depth_bits}, stencil_bits={stencil_bits}, "
                             f"alpha_bits={alpha_bits}: depth 0/24/32, stencil 0/8, alpha 0/8 "
                             "(stencil 8 goes with depth 0 or 24)")
        self.width, self.height, self.texgen = width, height, texgen
        # the window's buffers (glutInitDisplayMode): a missing depth / stencil buffer makes
        # those tests pass everything; without alpha, destination alpha reads 1
        self.depth_bits, self.stencil_bits, self.alpha_bits = depth_bits, stencil_bits, alpha_bits
        self.double_buffer = bool(double_buffer)
        self.has_back_buffer = double_buffer is not False  # glDrawBuffer(GL_BACK) is valid
        if accum_bits not in (0, 16):
            raise ValueError(f"unsupported accum_bits={accum_bits}: 0 or 16 (Mesa's 16-bit accumulation buffer)")
        # an accumulation buffer only when asked for, as Mesa's GLX visual (GLUT_ACCUM) gives one
        # and its EGL pbuffer configs (the test oracle's) never do; made on first use (gl/accum.py)
        self.accum_bits, self.accum_buffer = accum_bits, None
        self.backend, (self.mgl, load, self._osmesa) = _create_backend(backend)
        self.raw = RawGL(load)
        self.owner_thread = threading.get_ident()
        self.closed = False
        self._initial_state()
        self._make_framebuffer()
        from .renderer import Renderer  # the renderer needs a live context to exist
        from .texture import TextureRegistry

        self.textures = TextureRegistry(self)
        self.renderer = Renderer(self)
        _local.context = self

    def _initial_state(self):
        self.state = State()
        # the stencil masks start as all ones of this framebuffer's 8 stencil bits (Mesa reads back 0xFF)
        self.state.stencil_func = (E.GL_ALWAYS, 0, 0xFF)
        self.state.stencil_writemask = 0xFF
        self.state.stencil_back_func, self.state.stencil_back_writemask = self.state.stencil_func, 0xFF
        self.state.draw_buffer = E.GL_BACK if self.has_back_buffer else E.GL_FRONT
        self.state.read_buffer = E.GL_BACK if self.double_buffer else E.GL_FRONT
        self.state.viewport = (0, 0, self.width, self.height)
        self.state.scissor_box = (0, 0, self.width, self.height)
        # per-context GL bookkeeping that is not fixed-function state (the glenv.gl chapters own it)
        self.gl_error = E.GL_NO_ERROR
        self.immediate = None  # the glBegin in progress
        self.compiler = None  # the display list being compiled
        self.lists = {}
        self.next_list = 1
        self.list_base = 0
        self.client_arrays = {}
        self.client_enables = set()
        self.client_attrib_stack = []  # glPushClientAttrib's saved groups
        self.array_lock = (0, 0)  # glLockArraysEXT's (first, count); count 0: unlocked
        # glRenderMode (glenv/gl/feedback.py): the selection and feedback state, made on first use,
        # and while GL_SELECT or GL_FEEDBACK the one of them that the renderer hands draws to
        self.render_modes = None
        self.render_sink = None
        self.buffers = None  # buffer objects (glenv.gl.buffers), made on first use
        self.vertex_arrays = None  # vertex array objects (glenv.gl.vao), made on first use
        self.generic_normalized = {}  # glVertexAttribPointer's normalized flags (the bound VAO's)
        self.generic_divisors = {}  # glVertexAttribDivisor's (the bound VAO's)

    def reset(self, texgen=None):
        """Back to the GL state of a new context of this size and buffers (objects deleted,
        colour, depth and stencil cleared to zero), keeping the compiled programs: glenv.batch
        runs program after program on one context without a context or shader compile each."""
        from .texture import TextureRegistry

        self.make_current()
        for display_list in self.lists.values():
            if display_list is not None:
                display_list.release()
        for texture in list(self.textures.objects.values()) + list(self.textures.defaults.values()):
            texture.release()
        self.textures = TextureRegistry(self)
        if self.accum_buffer is not None:
            self.accum_buffer.release()
            self.accum_buffer = None
        if texgen is not None:
            self.texgen = texgen
        self._initial_state()
        raw = self.raw
        for cap in (E.GL_SCISSOR_TEST, E.GL_STENCIL_TEST, E.GL_DEPTH_TEST, E.GL_BLEND):
            raw.glDisable(cap)
        raw.glColorMask(1, 1, 1, 1)
        raw.glDepthMask(1)
        raw.glStencilMask(0xFF)
        raw.glClearColor(0.0, 0.0, 0.0, 0.0)
        raw.glClearDepth(1.0)
        raw.glClearStencil(0)
        raw.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT)
        self.renderer.invalidate()
        return self

    def _make_framebuffer(self):
        raw = self.raw
        color, depth, attachment = _FORMATS[(self.depth_bits, self.stencil_bits, self.alpha_bits)]
        self._formats = (color, depth)
        names = (ctypes.c_uint * 2)()
        raw.glGenRenderbuffers(2, names)
        self._renderbuffers = (names[0], names[1])
        self._allocate()
        fbo = ctypes.c_uint()
        raw.glGenFramebuffers(1, ctypes.byref(fbo))
        self.framebuffer = fbo.value
        raw.glBindFramebuffer(E.GL_FRAMEBUFFER, self.framebuffer)
        raw.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, E.GL_COLOR_ATTACHMENT0, E.GL_RENDERBUFFER, names[0])
        if depth is not None:
            raw.glFramebufferRenderbuffer(E.GL_FRAMEBUFFER, attachment, E.GL_RENDERBUFFER, names[1])
        status = raw.glCheckFramebufferStatus(E.GL_FRAMEBUFFER)
        if status != E.GL_FRAMEBUFFER_COMPLETE:
            raise ContextError(f"framebuffer incomplete (status {status:#x})")

    def _allocate(self):
        for name, internal_format in zip(self._renderbuffers, self._formats):
            if internal_format is not None:
                self.raw.glBindRenderbuffer(E.GL_RENDERBUFFER, name)
                self.raw.glRenderbufferStorage(E.GL_RENDERBUFFER, internal_format, self.width, self.height)

    def resize(self, width, height):
        """New buffers of width × height (contents undefined, as a resized window's); GL state,
        the viewport included, is kept."""
        width, height = int(width), int(height)
        if width < 1 or height < 1:
            raise ValueError(f"context size must be positive, got {width}x{height}")
        if (width, height) == (self.width, self.height):
            return
        if current_context() is not self:
            self.make_current()
        self.width, self.height = width, height
        self._allocate()

    def client_enabled(self):
        """The GL client-array capabilities enabled now (texture arrays of the client-active unit)."""
        keys = {"texcoord": ("texcoord", self.state.client_active_texture), "fogcoord": ("texcoord", FOG_COORD_SLOT),
                "secondarycolor": ("texcoord", SECONDARY_COLOR_SLOT), "edge": ("texcoord", EDGE_FLAG_SLOT)}  # as array_key
        return {cap for cap, kind in CLIENT_CAPS.items() if keys.get(kind, kind) in self.client_enables}

    def check_usable(self):
        if self.closed:
            raise ContextError("this glenv context is closed")
        if threading.get_ident() != self.owner_thread:
            raise ContextError("this glenv context belongs to another thread: create one context per thread")

    def make_current(self):
        self.check_usable()
        self.mgl.__enter__()
        self.raw.glBindFramebuffer(E.GL_FRAMEBUFFER, self.framebuffer)
        self.renderer.invalidate()
        _local.context = self
        return self

    def read_pixels(self):
        """The colour buffer as an (H, W, 4) uint8 array, top row first."""
        self.check_usable()
        if current_context() is not self:
            self.make_current()
        return self.renderer.read_pixels(0, 0, self.width, self.height)[::-1].copy()

    def close(self):
        if self.closed:
            return
        if threading.get_ident() != self.owner_thread:
            # its GL objects can only be released where its GL context is current
            raise ContextError("this glenv context belongs to another thread: close it in the thread that created it")
        previous = current_context()
        if previous is not self:
            self.mgl.__enter__()  # release our objects in our GL context...
        for display_list in self.lists.values():
            if display_list is not None:
                display_list.release()
        self.renderer.release()
        self.textures.release()
        if self.accum_buffer is not None:
            self.accum_buffer.release()
        self.mgl.release()
        if self._osmesa is not None:
            self._osmesa.release()
        self.closed = True
        if previous is self:
            _local.context = None
        elif previous is not None and not previous.closed:
            previous.make_current()  # ...then give the GL binding back to the context current before

    def __enter__(self):
        return self.make_current()

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        status = "closed" if self.closed else self.backend
        return f"<glenv.Context {self.width}x{self.height} {status}>"


def release_current():
    """No glenv context is current on this thread any more (GLFW's make_context_current(None))."""
    _local.context = None
