"""Mesa's real fixed-function pipeline as a test oracle, and the same program on glenv.

A differential test runs one PyOpenGL program twice: on Mesa's compatibility-profile
context (REFERENCE.md §7) in a worker subprocess, and on glenv in this process with the
`OpenGL` module names mapped to glenv's. The program is Python source defining `draw()`;
its namespace also holds `record(name, value)` (keeps a picklable copy) and `WIDTH`,
`HEIGHT`.

    from glenv.oracle import run_oracle, compare_programs
    result = run_oracle(SOURCE, 64, 48)        # OracleResult(frame, records, error, ...)
    cmp = compare_programs(SOURCE, 64, 48)     # both results + imagediff.DiffStats
    cmp.assert_close()

The worker (`python -c` running `_worker_main`; `python -m glenv.oracle` does the same by
hand) imports PyOpenGL with PYOPENGL_PLATFORM=egl and
EGL_PLATFORM=surfaceless and never imports moderngl: two GL libraries with their own
current contexts must not share a process. This module imports neither at import time.

Each request gets a fresh GL context (about 2-3 ms on llvmpipe), so no GL state leaks
between programs; the pbuffer is kept and recreated only when the size changes. Before
`draw()` both sides set glViewport(0, 0, w, h) and clear colour, depth and stencil with the
default clear values (0,0,0,0 / 1 / 0), so a program that never clears still starts from a
defined frame and the clear values it sees are still the defaults.

Error checking: PyOpenGL reads PYOPENGL_ERROR_CHECKING once, when OpenGL is imported, so
there is one worker per setting. With error_checking=True (PyOpenGL's default) a GL error
raises OpenGL.error.GLError inside draw(); with False, calls never raise and the program
reads glGetError() itself. Errors still pending when draw() returns are drained and come
back in `pending_errors` on both sides.
"""
from __future__ import annotations

import atexit
import contextlib
import ctypes
import importlib.util
import io
import linecache
import os
import pickle
import select
import struct
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = [
    "Comparison",
    "Oracle",
    "OracleError",
    "OracleResult",
    "OracleTimeout",
    "compare_programs",
    "get_oracle",
    "glenv_available",
    "oracle_available",
    "run_glenv",
    "run_oracle",
    "shutdown",
]

PROGRAM_FILENAME = "<glenv program>"
DEFAULT_TIMEOUT = 60.0  # seconds for one request; llvmpipe draws are milliseconds
START_TIMEOUT = 60.0
_HEADER = struct.Struct("!Q")
_MAX_PENDING_ERRORS = 16  # Mesa keeps one error flag; this bounds a misbehaving glGetError


class OracleError(RuntimeError):
    """The oracle itself failed (no EGL, worker crashed or hung), not the program it ran."""


class OracleTimeout(OracleError):
    """A request ran past its timeout; the worker was killed."""


@dataclass
class OracleResult:
    """What one run of a program produced (on Mesa or on glenv).

    frame: (H, W, 4) uint8, top row first; None when the program raised.
    records: what the program passed to record(), in call order.
    error: the program's traceback text, or None.
    error_code: the `.err` of the exception when it was a GLError (either library's), else None.
    pending_errors: GL error codes still queued when draw() returned (error_checking=False).
    output: what the program printed (on the oracle also any Mesa messages).
    """

    frame: np.ndarray | None
    records: dict
    error: str | None
    error_code: int | None = None
    pending_errors: tuple = ()
    output: str = ""

    @property
    def ok(self):
        return self.error is None

    def check(self):
        """Return self, or raise AssertionError carrying the program's traceback."""
        if self.error is not None:
            raise AssertionError(f"the program raised:\n{self.error}")
        return self


# -- helpers shared by both sides ----------------------------------------------------------

def _snapshot(value):
    """A detached, picklable copy of a recorded value.

    int and float subclasses (PyOpenGL's IntConstant: record("mode", GL_SPHERE_MAP)) become
    plain int / float, inside lists, tuples and dicts too: unpickling them would import
    PyOpenGL into the parent, and glenv's side would hold plain numbers anyway.
    """
    if isinstance(value, bool):
        return value
    if isinstance(value, int) and not isinstance(value, np.integer):
        return int(value)
    if isinstance(value, float) and not isinstance(value, np.floating):
        return float(value)
    if type(value) in (list, tuple):
        return type(value)(_snapshot(item) for item in value)
    if type(value) is dict:
        return {_snapshot(key): _snapshot(item) for key, item in value.items()}
    if isinstance(value, np.ndarray):
        return np.array(value, copy=True)
    if isinstance(value, ctypes.Array):
        return np.ctypeslib.as_array(value).copy()
    if isinstance(value, (bytearray, memoryview)):
        return bytes(value)
    try:
        return pickle.loads(pickle.dumps(value))
    except Exception as exc:
        raise TypeError(f"record(): a {type(value).__name__} cannot be recorded "
                        f"(it must pickle: numpy arrays, numbers, bytes, lists...): {exc}") from exc


def _recorder(records):
    def record(name, value):
        if not isinstance(name, str):
            raise TypeError(f"record(name, value): name must be a str, got {type(name).__name__}")
        records[name] = _snapshot(value)
    return record


def _compile(source):
    # Registering the text lets tracebacks show the program's lines.
    linecache.cache[PROGRAM_FILENAME] = (len(source), None, source.splitlines(True), PROGRAM_FILENAME)
    return compile(source, PROGRAM_FILENAME, "exec")


def _exec_program(code, records, width, height):
    namespace = {"__name__": "__glenv_program__", "record": _recorder(records),
                 "WIDTH": width, "HEIGHT": height}
    exec(code, namespace)
    draw = namespace.get("draw")
    if not callable(draw):
        raise NameError("the program defines no draw() function")
    draw()


def _format_program_error(exc):
    """Traceback text starting at the program's first frame (the harness frames are noise)."""
    tb = exc.__traceback__
    while tb is not None and tb.tb_frame.f_code.co_filename != PROGRAM_FILENAME:
        tb = tb.tb_next
    return "".join(traceback.format_exception(type(exc), exc, tb))


def _gl_code(exc):
    err = getattr(exc, "err", None)
    return int(err) if isinstance(err, (int, np.integer)) and not isinstance(err, bool) else None


def _drain_errors(get_error):
    codes = []
    for _ in range(_MAX_PENDING_ERRORS):
        code = int(get_error())
        if code == 0:
            break
        codes.append(code)
    return tuple(codes)


# -- the worker (runs in the subprocess; PyOpenGL only) --------------------------------------

class _EglPbuffer:
    """EGL display, an RGBA8/depth24/stencil8 pbuffer config, and a pbuffer of the frame size."""

    def __init__(self):
        import OpenGL.raw.EGL._errors as egl_errors

        # PyOpenGL 3.1.x bug: with ERROR_CHECKING off, raw/EGL/_errors.py sets `_ErrorChecker`
        # instead of `_error_checker`, and importing OpenGL.EGL fails. None means "unchecked",
        # which is what that setting asks for; every EGL return value is checked here anyway.
        if not hasattr(egl_errors, "_error_checker"):
            egl_errors._error_checker = None
        from OpenGL import EGL

        self.EGL = EGL
        # PyOpenGL >= 4.0 checks errors through a GL_KHR_debug callback that it installs in the
        # context current at the first checked call, and must be told of every context change
        # (OpenGL.dispatch.make_current / forget_context). Untold, the next context has no
        # callback and its errors pass until a periodic glGetError audit raises one at a later
        # call. 3.1 calls glGetError after every call and has no such module.
        try:
            from OpenGL import dispatch
        except ImportError:
            dispatch = None
        self.dispatch = dispatch
        self.display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
        if not self.display:
            raise RuntimeError("eglGetDisplay(EGL_DEFAULT_DISPLAY) returned no display")
        major, minor = EGL.EGLint(), EGL.EGLint()
        if not EGL.eglInitialize(self.display, ctypes.pointer(major), ctypes.pointer(minor)):
            raise RuntimeError("eglInitialize failed")
        self.egl_version = f"{major.value}.{minor.value}"
        # Without EGL_DEPTH_SIZE the config may have no depth buffer and GL_DEPTH_TEST silently
        # does nothing (REFERENCE.md §7).
        attributes = [
            EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT,
            EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
            EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8, EGL.EGL_ALPHA_SIZE, 8,
            EGL.EGL_DEPTH_SIZE, 24, EGL.EGL_STENCIL_SIZE, 8,
            EGL.EGL_SAMPLES, 0,
            EGL.EGL_NONE,
        ]
        config, count = EGL.EGLConfig(), EGL.EGLint()
        ok = EGL.eglChooseConfig(self.display, (EGL.EGLint * len(attributes))(*attributes),
                                 ctypes.pointer(config), 1, ctypes.pointer(count))
        if not ok or count.value < 1:
            raise RuntimeError("no EGL config with pbuffer, desktop GL, RGBA8, depth 24, stencil 8")
        self.config = config
        self.config_sizes = {name: self._config_attribute(name) for name in
                             ("EGL_RED_SIZE", "EGL_ALPHA_SIZE", "EGL_DEPTH_SIZE", "EGL_STENCIL_SIZE")}
        if self.config_sizes["EGL_DEPTH_SIZE"] < 24 or self.config_sizes["EGL_STENCIL_SIZE"] < 8:
            raise RuntimeError(f"EGL config lacks depth 24 / stencil 8: {self.config_sizes}")
        if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
            raise RuntimeError("eglBindAPI(EGL_OPENGL_API) failed: no desktop GL in this EGL")
        self.size = None
        self.surface = None

    def _config_attribute(self, name):
        value = self.EGL.EGLint()
        self.EGL.eglGetConfigAttrib(self.display, self.config, getattr(self.EGL, name),
                                    ctypes.pointer(value))
        return value.value

    def surface_for(self, width, height):
        EGL = self.EGL
        if self.size != (width, height):
            if self.surface is not None:
                EGL.eglDestroySurface(self.display, self.surface)
                self.surface, self.size = None, None
            attributes = (EGL.EGLint * 5)(EGL.EGL_WIDTH, width, EGL.EGL_HEIGHT, height, EGL.EGL_NONE)
            surface = EGL.eglCreatePbufferSurface(self.display, self.config, attributes)
            if not surface or surface == EGL.EGL_NO_SURFACE:
                raise RuntimeError(f"eglCreatePbufferSurface({width}x{height}) failed")
            self.surface, self.size = surface, (width, height)
        return self.surface

    def fresh_context(self, width, height):
        """A new compatibility context made current on the pbuffer of this size."""
        EGL = self.EGL
        surface = self.surface_for(width, height)
        context = EGL.eglCreateContext(self.display, self.config, EGL.EGL_NO_CONTEXT, None)
        if not context or context == EGL.EGL_NO_CONTEXT:
            raise RuntimeError("eglCreateContext failed")
        if not EGL.eglMakeCurrent(self.display, surface, surface, context):
            EGL.eglDestroyContext(self.display, context)
            raise RuntimeError("eglMakeCurrent failed")
        if self.dispatch is not None:
            self.dispatch.make_current(context, "GL")
        return context

    def drop_context(self, context):
        EGL = self.EGL
        if self.dispatch is not None:
            # While it is still current: this removes PyOpenGL's debug callback from it and
            # closes a glBegin block the program left open.
            self.dispatch.forget_context(context)
        else:
            _end_open_block()
        EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
        EGL.eglDestroyContext(self.display, context)
        if self.dispatch is not None:
            self.dispatch.make_current(None)


def _end_open_block():
    """PyOpenGL 3.1: a program that raised between glBegin and glEnd leaves error checking
    suspended for the process (the checker skips glGetError until glEnd); resume it, since
    the next program gets a fresh context anyway. Outside a block onEnd changes nothing."""
    from OpenGL.raw.GL import _errors

    if _errors._error_checker:
        _errors._error_checker.onEnd()


def _read_frame(GL, width, height):
    """The default framebuffer's colour as (H, W, 4) uint8, top row first, whatever the
    program left bound or set in pack / pixel-transfer state (the context is dropped after)."""
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glBindBuffer(GL.GL_PIXEL_PACK_BUFFER, 0)
    GL.glReadBuffer(int(GL.glGetIntegerv(GL.GL_DRAW_BUFFER)))  # read what was drawn
    for name, value in ((GL.GL_PACK_ALIGNMENT, 1), (GL.GL_PACK_ROW_LENGTH, 0),
                        (GL.GL_PACK_SKIP_ROWS, 0), (GL.GL_PACK_SKIP_PIXELS, 0),
                        (GL.GL_PACK_SWAP_BYTES, 0), (GL.GL_PACK_LSB_FIRST, 0)):
        GL.glPixelStorei(name, value)
    # glReadPixels applies the compatibility pixel-transfer stage: make it the identity.
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_FALSE)
    for scale, bias in ((GL.GL_RED_SCALE, GL.GL_RED_BIAS), (GL.GL_GREEN_SCALE, GL.GL_GREEN_BIAS),
                        (GL.GL_BLUE_SCALE, GL.GL_BLUE_BIAS), (GL.GL_ALPHA_SCALE, GL.GL_ALPHA_BIAS)):
        GL.glPixelTransferf(scale, 1.0)
        GL.glPixelTransferf(bias, 0.0)
    data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    # Without ERROR_CHECKING a failed readback would pass garbage on silently.
    code = GL.glGetError()
    if code:
        raise RuntimeError(f"reading the frame back raised GL error {code:#x}")
    if isinstance(data, (bytes, bytearray)):
        pixels = np.frombuffer(data, dtype=np.uint8)
    else:
        pixels = np.asarray(data, dtype=np.uint8)
    return pixels.reshape(height, width, 4)[::-1].copy()  # GL rows are bottom first


def _serve_request(egl, GL, request):
    width, height, source = int(request["width"]), int(request["height"]), request["source"]
    records = {}
    result = {"frame": None, "records": records, "error": None, "error_code": None,
              "pending_errors": ()}
    context = egl.fresh_context(width, height)
    try:
        GL.glViewport(0, 0, width, height)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
        try:
            _exec_program(_compile(source), records, width, height)
        except (Exception, SystemExit) as exc:  # the program's failure is a result, not ours
            result["error"] = _format_program_error(exc)
            result["error_code"] = _gl_code(exc)
            return result
        result["pending_errors"] = _drain_errors(GL.glGetError)
        GL.glFinish()
        result["frame"] = _read_frame(GL, width, height)
        return result
    finally:
        sys.stdout.flush()
        egl.drop_context(context)


def _send(stream, message):
    data = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
    view = memoryview(_HEADER.pack(len(data)) + data)
    while view:  # an unbuffered pipe may take a write in parts
        written = stream.write(view)
        view = view[written if written is not None else len(view):]
    stream.flush()


def _recv_blocking(stream):
    header = stream.read(_HEADER.size)
    if len(header) < _HEADER.size:
        return None
    (size,) = _HEADER.unpack(header)
    data = stream.read(size)
    if len(data) < size:
        return None
    return pickle.loads(data)


def _worker_main():
    # The protocol gets private copies of stdin/stdout; fd 1 then goes to stderr and fd 0 to
    # /dev/null, so a program's print() or input() cannot corrupt the message stream.
    proto_in = os.fdopen(os.dup(0), "rb")
    proto_out = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)
    devnull = os.open(os.devnull, os.O_RDONLY)
    os.dup2(devnull, 0)
    os.close(devnull)

    os.environ["PYOPENGL_PLATFORM"] = "egl"  # before OpenGL is imported: it picks the platform then
    os.environ["EGL_PLATFORM"] = "surfaceless"
    try:
        import OpenGL
        from OpenGL import GL

        egl = _EglPbuffer()
        context = egl.fresh_context(16, 16)
        info = {
            "pid": os.getpid(),
            "error_checking": bool(OpenGL.ERROR_CHECKING),
            "gl_version": GL.glGetString(GL.GL_VERSION).decode(),
            "gl_renderer": GL.glGetString(GL.GL_RENDERER).decode(),
            "depth_bits": int(GL.glGetIntegerv(GL.GL_DEPTH_BITS)),
            "stencil_bits": int(GL.glGetIntegerv(GL.GL_STENCIL_BITS)),
            "egl_version": egl.egl_version,
            "egl_config": egl.config_sizes,
            "moderngl_loaded": "moderngl" in sys.modules,
            "pyopengl_version": OpenGL.__version__,
            "pyopengl_path": os.path.dirname(OpenGL.__file__),
            # 4.0: "debug-output" (a GL_KHR_debug callback) or "get-error"; 3.1 always polls
            "error_mode": (egl.dispatch.error_checking_mode() if egl.dispatch is not None
                           else "get-error" if OpenGL.ERROR_CHECKING else "off"),
        }
        egl.drop_context(context)
    except Exception:
        _send(proto_out, {"ok": False, "error": traceback.format_exc()})
        return 1
    _send(proto_out, {"ok": True, "info": info})

    while True:
        request = _recv_blocking(proto_in)
        if request is None or request.get("op") == "quit":
            return 0
        _send(proto_out, {"ack": True})
        try:
            reply = _serve_request(egl, GL, request)
        except Exception:
            # A harness step failed (context creation, readback): say so, keep serving.
            reply = {"frame": None, "records": {}, "error_code": None, "pending_errors": (),
                     "error": "oracle harness failed:\n" + traceback.format_exc()}
        _send(proto_out, reply)


# -- the parent side -------------------------------------------------------------------------

def _package_root():
    return str(Path(__file__).resolve().parent.parent)


# `-c` rather than `-m glenv.oracle`: -m would put the cwd first on sys.path, and a cwd
# holding another glenv checkout would run that one's worker.
_WORKER_BOOT = ("import sys; sys.path.insert(0, {root!r}); "
                "from glenv.oracle import _worker_main; sys.exit(_worker_main())")


class Oracle:
    """One worker process serving requests in order; thread-safe; restarts itself if it died.

    error_checking: PyOpenGL's ERROR_CHECKING inside the worker (fixed for its lifetime).
    timeout: default seconds per request; a hung worker is killed (OracleTimeout).
    """

    def __init__(self, *, error_checking=True, timeout=DEFAULT_TIMEOUT):
        self.error_checking = bool(error_checking)
        self.timeout = timeout
        self.info = None
        self.starts = 0
        self._proc = None
        self._stderr_reader = None
        self._lock = threading.RLock()

    # lifetime
    @property
    def alive(self):
        return self._proc is not None and self._proc.poll() is None

    @property
    def pid(self):
        return self._proc.pid if self._proc is not None else None

    def start(self):
        """Start the worker if it is not running; return self. Raises OracleError."""
        with self._lock:
            if self.alive:
                return self
            self._discard()
            if importlib.util.find_spec("OpenGL") is None:
                raise OracleError("PyOpenGL is not installed (pip install PyOpenGL)")
            env = dict(os.environ)
            env.update(PYOPENGL_PLATFORM="egl", EGL_PLATFORM="surfaceless",
                       PYOPENGL_ERROR_CHECKING="1" if self.error_checking else "0")
            # stderr goes to an unlinked temp file (O_APPEND for the worker, a separate read
            # handle for us) so its tail can explain a crash and each request's output.
            fd, path = tempfile.mkstemp(prefix="glenv-oracle-", suffix=".log")
            try:
                write_fd = os.open(path, os.O_WRONLY | os.O_APPEND)
                self._stderr_reader = fd
            finally:
                os.unlink(path)
            try:
                self._proc = subprocess.Popen(
                    [sys.executable, "-c", _WORKER_BOOT.format(root=_package_root())],
                    stdin=subprocess.PIPE,
                    stdout=subprocess.PIPE, stderr=write_fd, env=env, bufsize=0, close_fds=True)
            finally:
                os.close(write_fd)
            self.starts += 1
            hello = self._receive(time.monotonic() + START_TIMEOUT, what="starting")
            if not hello.get("ok"):
                self._discard()
                raise OracleError("the oracle could not create Mesa's EGL compatibility context:\n"
                                  + hello.get("error", ""))
            self.info = hello["info"]
            if self.info["error_checking"] != self.error_checking:
                self._discard()
                raise OracleError(f"worker came up with ERROR_CHECKING={self.info['error_checking']}")
            return self

    def close(self):
        """Ask the worker to quit (kill it if it does not); safe to call twice."""
        with self._lock:
            if self.alive:
                # A worker that cannot be asked politely is killed by _discard below.
                with contextlib.suppress(OSError, subprocess.TimeoutExpired):
                    _send(self._proc.stdin, {"op": "quit"})
                    self._proc.wait(timeout=5)
            self._discard()

    def kill(self):
        """Kill the worker now (for tests of recovery); the next request restarts it."""
        with self._lock:
            if self._proc is not None and self._proc.poll() is None:
                self._proc.kill()
                self._proc.wait()

    def _discard(self):
        if self._proc is not None:
            if self._proc.poll() is None:
                self._proc.kill()
            self._proc.wait()
            for stream in (self._proc.stdin, self._proc.stdout):
                if stream is not None:
                    stream.close()
            self._proc = None
        if self._stderr_reader is not None:
            os.close(self._stderr_reader)
            self._stderr_reader = None

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.close()

    # worker stderr
    def _stderr_size(self):
        return os.fstat(self._stderr_reader).st_size if self._stderr_reader is not None else 0

    def _stderr_since(self, offset, limit=1 << 20):
        size = self._stderr_size()
        start = max(offset, size - limit)
        if size <= start:
            return ""
        return os.pread(self._stderr_reader, size - start, start).decode(errors="replace")

    def stderr_tail(self, chars=4000):
        return self._stderr_since(max(0, self._stderr_size() - chars))

    # messages
    def _died(self, what):
        tail = self.stderr_tail()
        code = self._proc.wait() if self._proc is not None else None
        self._discard()
        return OracleError(f"the oracle worker died while {what} (exit code {code}); "
                           f"its stderr ends:\n{tail}")

    def _receive(self, deadline, what):
        fd = self._proc.stdout.fileno()
        chunks, need, header_done = [], _HEADER.size, False
        while True:
            while need > 0:
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    tail = self.stderr_tail()
                    self._discard()
                    raise OracleTimeout(f"the oracle worker did not answer while {what} "
                                        f"(killed it); its stderr ends:\n{tail}")
                ready, _, _ = select.select([fd], [], [], remaining)
                if not ready:
                    continue
                chunk = os.read(fd, min(need, 1 << 20))
                if not chunk:
                    raise self._died(what)
                chunks.append(chunk)
                need -= len(chunk)
            data = b"".join(chunks)
            if header_done:
                return pickle.loads(data)
            (need,), chunks, header_done = _HEADER.unpack(data), [], True

    def _submit(self, source, width, height):
        """Send one request (starting the worker if needed); returns the stderr offset."""
        width, height = int(width), int(height)
        if width < 1 or height < 1:
            raise ValueError(f"frame size must be positive, got {width}x{height}")
        if not isinstance(source, str):
            raise TypeError(f"source must be Python text, got {type(source).__name__}")
        request = {"op": "run", "source": source, "width": width, "height": height}
        # The worker acknowledges a request before running it, so a worker killed between
        # requests (dead, or still dying when we wrote) is told apart from one the program
        # crashed: nothing ran, and the request goes to a new worker, once.
        retried = False
        while True:
            self.start()
            offset = self._stderr_size()
            try:
                _send(self._proc.stdin, request)
            except BrokenPipeError:
                error = self._died("receiving a request")
            else:
                try:
                    self._receive(time.monotonic() + START_TIMEOUT, what="receiving a request")
                    return offset
                except OracleTimeout:
                    raise
                except OracleError as exc:
                    error = exc
            if retried:
                raise error
            retried = True

    def _collect(self, offset, timeout):
        deadline = time.monotonic() + (self.timeout if timeout is None else timeout)
        reply = self._receive(deadline, what="running a program")
        return OracleResult(frame=reply["frame"], records=reply["records"], error=reply["error"],
                            error_code=reply["error_code"],
                            pending_errors=tuple(reply["pending_errors"]),
                            output=self._stderr_since(offset))

    def run(self, source, width, height, *, timeout=None):
        """Run `source`'s draw() on Mesa at width × height; returns an OracleResult.

        A program exception is a result (`.error`); OracleError means the oracle failed.
        """
        with self._lock:
            return self._collect(self._submit(source, width, height), timeout)


# -- module-level workers --------------------------------------------------------------------

_workers = {}
_workers_lock = threading.Lock()
_availability = None


def get_oracle(error_checking=True):
    """The shared Oracle for this error-checking setting (created lazily, started on use)."""
    key = bool(error_checking)
    with _workers_lock:
        if key not in _workers:
            _workers[key] = Oracle(error_checking=key)
        return _workers[key]


def run_oracle(source, width, height, *, error_checking=True, timeout=None):
    """Run a PyOpenGL program on Mesa's fixed-function pipeline; see Oracle.run."""
    return get_oracle(error_checking).run(source, width, height, timeout=timeout)


def shutdown():
    """Stop the shared workers (registered with atexit)."""
    with _workers_lock:
        workers = list(_workers.values())
    for worker in workers:
        worker.close()


atexit.register(shutdown)


def oracle_available():
    """(True, "renderer, version") when the oracle runs here, else (False, why). Starts the
    default worker (about 0.5 s once); the answer is cached for the process."""
    global _availability
    if _availability is None:
        if importlib.util.find_spec("OpenGL") is None:
            _availability = (False, "PyOpenGL is not installed (pip install PyOpenGL)")
        else:
            try:
                info = get_oracle(True).start().info
            except OracleError as exc:
                _availability = (False, f"Mesa's EGL compatibility context is unavailable: {exc}")
            else:
                _availability = (True, f"{info['gl_renderer']}, {info['gl_version']}")
    return _availability


# -- the glenv side --------------------------------------------------------------------------

def glenv_available():
    """(True, "") when glenv can run programs (glenv.compat imports), else (False, why)."""
    try:
        import glenv.compat  # noqa: F401
        import glenv.gl  # noqa: F401
    except ImportError as exc:
        return False, f"glenv.compat is not importable yet ({exc})"
    return True, ""


def run_glenv(source, width, height, *, error_checking=True, texgen=None):
    """Run the same program on glenv, in this process; returns an OracleResult.

    The program's `OpenGL`, `OpenGL.GL`, `OpenGL.GLU`, `OpenGL.GLUT` imports resolve to
    glenv's modules for this run only (glenv.compat.pyopengl_modules). A fresh
    glenv.Context(width, height[, texgen=texgen]) is current while it runs; the previously
    current glenv context is current again afterwards. error_checking=False sets
    glenv.gl.error_checking for the run (glGetError semantics), as PyOpenGL's flag does.
    """
    import glenv
    import glenv.compat
    import glenv.gl as gl
    from glenv import enums

    width, height = int(width), int(height)
    code = _compile(source)
    previous = glenv.current_context()
    kwargs = {} if texgen is None else {"texgen": texgen}
    records, output = {}, io.StringIO()
    result = OracleResult(frame=None, records=records, error=None)
    saved_checking = gl.error_checking
    ctx = glenv.Context(width, height, **kwargs)
    try:
        gl.error_checking = bool(error_checking)
        gl.glViewport(0, 0, width, height)
        gl.glClear(enums.GL_COLOR_BUFFER_BIT | enums.GL_DEPTH_BUFFER_BIT | enums.GL_STENCIL_BUFFER_BIT)
        try:
            with glenv.compat.pyopengl_modules(), contextlib.redirect_stdout(output):
                _exec_program(code, records, width, height)
        except (Exception, SystemExit) as exc:  # the program's failure is a result
            result.error = _format_program_error(exc)
            result.error_code = _gl_code(exc)
        else:
            result.pending_errors = _drain_errors(gl.glGetError)
            result.frame = ctx.read_pixels()
    finally:
        gl.error_checking = saved_checking
        ctx.close()
        if previous is not None and not previous.closed:
            previous.make_current()
    result.output = output.getvalue()
    return result


# -- differential comparison -----------------------------------------------------------------

@dataclass
class Comparison:
    """One program on Mesa (`oracle`) and on glenv (`glenv`); `stats` compares glenv's frame
    (actual) with Mesa's (expected), None unless both ran without error."""

    oracle: OracleResult
    glenv: OracleResult
    stats: object
    tolerances: dict = field(default_factory=dict)

    @property
    def ok(self):
        """Both ran, and the frames agree within the tolerances."""
        if self.stats is None:
            return False
        t = self.tolerances
        return (not self.stats.nonfinite and self.stats.rms <= t["rms"]
                and self.stats.bad_fraction <= t["max_bad_fraction"])

    def assert_close(self, name=None, output_dir=None):
        """Raise AssertionError unless both ran and the frames are close (images written on
        failure, see imagediff.assert_images_close); returns the DiffStats."""
        from .imagediff import assert_images_close

        self._assert_both_ran()
        return assert_images_close(self.glenv.frame, self.oracle.frame, name=name,
                                   output_dir=output_dir, **self.tolerances)

    def assert_same_records(self):
        """Raise AssertionError unless both ran and glenv's record() calls gave what Mesa's did
        (names, order of first use and values); returns Mesa's records, for the values a test pins."""
        self._assert_both_ran()
        if self.glenv.records != self.oracle.records:
            differ = {name: (self.glenv.records.get(name), self.oracle.records.get(name))
                      for name in {*self.glenv.records, *self.oracle.records}
                      if self.glenv.records.get(name, object()) != self.oracle.records.get(name, object())}
            raise AssertionError(f"records differ (name: (glenv, Mesa)): {differ}")
        return self.oracle.records

    def _assert_both_ran(self):
        failures = [f"{side} raised:\n{result.error}" for side, result in
                    (("Mesa (oracle)", self.oracle), ("glenv", self.glenv)) if result.error]
        if failures:
            raise AssertionError("\n".join(failures))

    def __str__(self):
        if self.stats is None:
            sides = ", ".join(f"{side} {'raised' if r.error else 'ran'}"
                              for side, r in (("oracle", self.oracle), ("glenv", self.glenv)))
            return f"no frame comparison ({sides})"
        return f"glenv vs Mesa: {self.stats}"


def compare_programs(source, width, height, *, error_checking=True, texgen=None,
                     rms=2.0, max_bad_fraction=0.005, threshold=8, timeout=None):
    """Run `source` on Mesa and on glenv (concurrently: the oracle draws in its process while
    glenv draws here) and compare the frames; returns a Comparison."""
    from .imagediff import compare

    oracle = get_oracle(error_checking)
    with oracle._lock:
        offset = oracle._submit(source, width, height)
        try:
            glenv_result = run_glenv(source, width, height, error_checking=error_checking,
                                     texgen=texgen)
        finally:
            # Always collect the reply, or the next request would read this one's.
            oracle_result = oracle._collect(offset, timeout)
    stats = None
    if oracle_result.error is None and glenv_result.error is None:
        stats = compare(glenv_result.frame, oracle_result.frame, threshold=threshold)
    return Comparison(oracle_result, glenv_result, stats,
                      dict(rms=rms, max_bad_fraction=max_bad_fraction, threshold=threshold))


if __name__ == "__main__":
    sys.exit(_worker_main())
