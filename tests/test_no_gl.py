"""No GL at all: importing glenv works, and creating a context says in one line what is
missing and what to install. Simulated two ways: backend factories that fail (in process),
and a subprocess whose dynamic loader finds broken libEGL / libOSMesa files first."""
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import glenv
from glenv import context as C

ROOT = Path(__file__).resolve().parent.parent


def _fails(message, exc=OSError):
    def factory():
        raise exc(message)
    return factory


@pytest.fixture
def no_backends(monkeypatch):
    monkeypatch.delenv("GLENV_BACKEND", raising=False)
    monkeypatch.setitem(C._FACTORIES, "egl", _fails("libEGL.so.1: cannot open shared object file: No such file"))
    monkeypatch.setitem(C._FACTORIES, "osmesa", _fails("libOSMesa.so.8: cannot open shared object file"))


def test_no_backend_gives_one_line_naming_each_and_how_to_install(no_backends):
    with pytest.raises(glenv.ContextError) as raised:
        glenv.Context(8, 8)
    message = str(raised.value)
    assert "\n" not in message
    assert "libEGL.so.1" in message and "libOSMesa.so.8" in message  # what is missing
    assert "apt-get install" in message and "libegl" in message and "libosmesa6" in message  # what to install
    assert glenv.current_context() is None  # nothing half-made is left current


def test_a_backend_error_spanning_lines_still_gives_one_line(monkeypatch, no_backends):
    monkeypatch.setitem(C._FACTORIES, "egl", _fails("eglInitialize failed\n  (details on a second line)"))
    with pytest.raises(glenv.ContextError) as raised:
        glenv.Context(8, 8)
    assert "\n" not in str(raised.value) and "eglInitialize failed" in str(raised.value)


def test_a_named_backend_reports_only_itself(monkeypatch, no_backends):
    monkeypatch.setenv("GLENV_BACKEND", "egl")
    with pytest.raises(glenv.ContextError) as raised:
        glenv.Context(8, 8)
    assert "libEGL" in str(raised.value) and "osmesa" not in str(raised.value).lower()
    with pytest.raises(ValueError, match="unknown glenv backend"):
        glenv.Context(8, 8, backend="vulkan")


def test_missing_moderngl_says_pip_install_moderngl(monkeypatch, no_backends):
    error = ModuleNotFoundError("No module named 'moderngl'", name="moderngl")
    monkeypatch.setitem(C._FACTORIES, "egl", _fails(error.msg, lambda m: error))
    with pytest.raises(glenv.ContextError) as raised:
        glenv.Context(8, 8)
    assert "\n" not in str(raised.value) and "pip install moderngl" in str(raised.value)


def test_egl_missing_falls_back_to_osmesa(monkeypatch):
    if C.ctypes.util.find_library("OSMesa") is None:
        pytest.skip("OSMesa is not installed here (apt-get install libosmesa6), so there is no fallback to test")
    monkeypatch.delenv("GLENV_BACKEND", raising=False)
    monkeypatch.setitem(C._FACTORIES, "egl", _fails("libEGL.so.1: cannot open shared object file"))
    import glenv.gl as gl

    with glenv.Context(8, 8) as ctx:
        assert ctx.backend == "osmesa"
        gl.glClearColor(0.0, 1.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        assert (ctx.read_pixels() == (0, 255, 0, 255)).all()


def _run(code, env_extra):
    env = dict(os.environ, **env_extra)
    env.pop("GLENV_BACKEND", None)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env, capture_output=True, text=True,
                          timeout=60, cwd=ROOT)


PROBE = """
    import glenv, glenv.gl, glenv.enums, glenv.errors   # all importable without GL
    print("imported")
    try:
        glenv.Context(8, 8)
    except glenv.ContextError as error:
        print("ContextError:", error)
    else:
        print("a context was created")
"""


def test_broken_gl_libraries_in_a_real_process(tmp_path):
    # The loader finds these first; each is not a library, as after a broken or partial install.
    for name in ("libEGL.so", "libEGL.so.1", "libOSMesa.so", "libOSMesa.so.8", "libGL.so.1"):
        (tmp_path / name).write_bytes(b"not a shared library")
    result = _run(PROBE, {"LD_LIBRARY_PATH": str(tmp_path)})
    lines = result.stdout.splitlines()
    assert result.returncode == 0, result.stderr
    assert lines[0] == "imported"
    assert len(lines) == 2 and lines[1].startswith("ContextError: no headless GL context could be created"), lines
    assert "libEGL" in lines[1] and "libOSMesa" in lines[1] and "apt-get install" in lines[1]


def test_without_moderngl_in_a_real_process():
    code = "import sys; sys.modules['moderngl'] = None\n" + textwrap.dedent(PROBE)
    result = _run(code, {})
    lines = result.stdout.splitlines()
    assert result.returncode == 0, result.stderr
    assert lines == ["imported", lines[1]] and "pip install moderngl" in lines[1], lines
