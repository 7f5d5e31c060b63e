"""glenv.Context: several contexts, switching, closing, readback layout, backends, errors."""
import ctypes.util
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import glenv
from glenv import gl
from glenv import oracle as O


def _clear(r, g, b, a=1.0):
    gl.glClearColor(r, g, b, a)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)


def test_several_contexts_keep_their_own_state_and_frames():
    a = glenv.Context(32, 24)
    b = glenv.Context(16, 8)
    try:
        assert glenv.current_context() is b  # made current on creation
        _clear(0, 1, 0)
        gl.glShadeModel(gl.GL_FLAT)
        a.make_current()
        assert glenv.current_context() is a
        _clear(1, 0, 0)
        assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_SMOOTH  # b's glShadeModel stayed in b
        assert tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)) == (0, 0, 32, 24)
        b.make_current()
        assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_FLAT
        assert tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)) == (0, 0, 16, 8)
        frame_a, frame_b = a.read_pixels(), b.read_pixels()
        assert frame_a.shape == (24, 32, 4) and frame_b.shape == (8, 16, 4)
        assert (frame_a == (255, 0, 0, 255)).all() and (frame_b == (0, 255, 0, 255)).all()
        # drawing after a switch lands in the right framebuffer
        a.make_current()
        gl.glColor3f(0, 0, 1)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-1, -1); gl.glVertex2f(3, -1); gl.glVertex2f(-1, 3)
        gl.glEnd()
        assert (a.read_pixels() == (0, 0, 255, 255)).all()
        assert (b.read_pixels() == (0, 255, 0, 255)).all()
    finally:
        a.close()
        b.close()


def test_close_and_context_manager():
    with glenv.Context(8, 8) as ctx:
        assert glenv.current_context() is ctx
        _clear(0.5, 0.5, 0.5)
    assert ctx.closed
    assert glenv.current_context() is None
    with pytest.raises(glenv.ContextError, match="no current glenv context"):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    with pytest.raises(glenv.ContextError, match="closed"):
        ctx.make_current()
    ctx.close()  # closing twice is harmless
    assert "closed" in repr(ctx)


def test_gl_call_without_current_context_says_how_to_make_one():
    if glenv.current_context() is not None:
        glenv.current_context().close()
    for call in (lambda: gl.glEnable(gl.GL_LIGHTING), lambda: gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX),
                 lambda: gl.glBegin(gl.GL_POINTS), lambda: gl.glVertex3f(0, 0, 0)):
        with pytest.raises(glenv.ContextError) as info:
            call()
        assert "glenv.Context(width, height)" in str(info.value)
        assert "\n" not in str(info.value)


def test_read_pixels_top_row_first_and_gl_read_pixels_bottom_first(glenv_ctx):
    width, height = glenv_ctx.width, glenv_ctx.height
    _clear(0, 0, 0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, width, 0, height, -1, 1)
    gl.glColor3f(1, 1, 1)
    gl.glBegin(gl.GL_QUADS)  # the bottom 10 rows
    gl.glVertex2f(0, 0); gl.glVertex2f(width, 0); gl.glVertex2f(width, 10); gl.glVertex2f(0, 10)
    gl.glEnd()
    frame = glenv_ctx.read_pixels()
    assert frame.shape == (height, width, 4) and frame.dtype == np.uint8
    assert (frame[-10:] == 255).all() and (frame[:-10, :, :3] == 0).all()
    data = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert isinstance(data, bytes) and len(data) == width * height * 4
    bottom_first = np.frombuffer(data, np.uint8).reshape(height, width, 4)
    np.testing.assert_array_equal(bottom_first, frame[::-1])
    floats = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_FLOAT)
    assert isinstance(floats, np.ndarray) and floats.dtype == np.float32
    np.testing.assert_allclose(floats.reshape(height, width, 4), bottom_first / 255.0, atol=1e-6)


@pytest.mark.usefixtures("needs_oracle")
def test_gl_read_pixels_types_and_shapes_as_pyopengl():
    source = textwrap.dedent("""
        import numpy as np
        from OpenGL.GL import *
        def draw():
            glClearColor(0.25, 0.5, 0.75, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            for fmt in (GL_RGBA, GL_RGB, GL_RED, GL_DEPTH_COMPONENT):
                for typ in (GL_UNSIGNED_BYTE, GL_FLOAT):
                    data = glReadPixels(1, 2, 5, 3, fmt, typ)
                    key = f"{int(fmt):#x}/{int(typ):#x}"
                    record(key + ":type", type(data).__name__)
                    record(key + ":shape", list(np.shape(data)) if not isinstance(data, bytes) else len(data))
                    record(key + ":values", np.frombuffer(data, np.uint8).tolist() if isinstance(data, bytes)
                           else np.asarray(data).ravel().tolist())
    """)
    comparison = O.compare_programs(source, 12, 10)
    assert comparison.oracle.error is None, comparison.oracle.error
    assert comparison.glenv.error is None, comparison.glenv.error
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert list(ours) == list(mesa)
    for key in mesa:
        if key.endswith(":values"):
            np.testing.assert_allclose(ours[key], mesa[key], atol=1e-6, err_msg=key)
        else:
            assert ours[key] == mesa[key], key


def test_second_identical_frame_compiles_nothing(glenv_ctx):
    def frame():
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(0, 0, 1)
        gl.glVertex2f(-1, -1); gl.glVertex2f(1, -1); gl.glVertex2f(0, 1)
        gl.glEnd()
        gl.glDisable(gl.GL_LIGHTING)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0, 0)
        gl.glEnd()

    programs = glenv_ctx.renderer.programs
    frame()
    first = dict(programs.stats)
    assert first["compiled"] == first["programs"] == 2  # lit triangles, unlit points
    frame()
    second = programs.stats
    assert second["compiled"] == first["compiled"]
    assert second["hits"] == first["hits"] + 2


def _osmesa_missing():
    return ctypes.util.find_library("OSMesa") is None


def _scene():
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glNormal3f(0, 0, 1)
    gl.glVertex3f(0, 0, 0)
    for i in range(13):
        a = 2 * np.pi * i / 12
        gl.glNormal3f(np.cos(a), np.sin(a), 0.5)
        gl.glVertex3f(0.9 * np.cos(a), 0.9 * np.sin(a), 0.0)
    gl.glEnd()


@pytest.mark.skipif(_osmesa_missing(), reason="libOSMesa is not installed (apt-get install libosmesa6)")
def test_osmesa_renders_the_same_frame_as_egl():
    with glenv.Context(48, 40, backend="osmesa") as ctx:
        assert ctx.backend == "osmesa"
        _scene()
        osmesa = ctx.read_pixels()
    with glenv.Context(48, 40, backend="egl") as ctx:
        assert ctx.backend == "egl"
        _scene()
        egl = ctx.read_pixels()
    assert osmesa[..., :3].any()
    np.testing.assert_array_equal(osmesa, egl)


@pytest.mark.skipif(_osmesa_missing(), reason="libOSMesa is not installed (apt-get install libosmesa6)")
def test_glenv_backend_environment_variable(monkeypatch):
    monkeypatch.setenv("GLENV_BACKEND", "osmesa")
    with glenv.Context(4, 4) as ctx:
        assert ctx.backend == "osmesa"
    monkeypatch.setenv("GLENV_BACKEND", "egl")
    with glenv.Context(4, 4) as ctx:
        assert ctx.backend == "egl"
    with glenv.Context(4, 4, backend="osmesa") as ctx:  # the argument wins over the variable
        assert ctx.backend == "osmesa"


@pytest.mark.parametrize("how", ["argument", "environment"])
def test_unknown_backend_is_a_one_line_error(how, monkeypatch):
    if how == "environment":
        monkeypatch.setenv("GLENV_BACKEND", "vulkan")
        kwargs = {}
    else:
        kwargs = {"backend": "vulkan"}
    with pytest.raises((ValueError, glenv.ContextError)) as info:
        glenv.Context(4, 4, **kwargs)
    message = str(info.value)
    assert "vulkan" in message and "egl" in message and "osmesa" in message
    assert "\n" not in message


def test_missing_backend_library_says_what_to_install():
    # a fresh interpreter where libOSMesa cannot be found: one line naming the package
    code = textwrap.dedent("""
        import ctypes.util, glenv
        ctypes.util.find_library = lambda name: None
        import ctypes
        real = ctypes.CDLL
        def cdll(name, *a, **k):
            if "OSMesa" in str(name):
                raise OSError(f"{name}: cannot open shared object file")
            return real(name, *a, **k)
        ctypes.CDLL = cdll
        try:
            glenv.Context(4, 4, backend="osmesa")
        except Exception as exc:
            print(type(exc).__name__, "|", exc)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60).stdout.strip()
    assert out.count("\n") == 0 and out.startswith("ContextError |"), out
    assert "libosmesa6" in out


def test_context_size_is_validated():
    with pytest.raises(ValueError):
        glenv.Context(0, 10)
