"""Every PyOpenGL GL module and OpenGL.GL name under glenv (glenv/gl/extensions.py, from
glenv/data/pyopengl_*.json.gz): unemulated extensions import as on a driver without them,
a star import of glenv.gl has all of OpenGL.GL's names, and the typed image functions
(glenv/gl/typed.py) behave as PyOpenGL's on Mesa."""
import gzip
import importlib
import importlib.util
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import glenv
import glenv.gl as gl
from glenv import cli
from glenv.compat import pyopengl_modules
from glenv.errors import NullFunctionError
from glenv.gl import extensions
from glenv.imagediff import load_png

ROOT = Path(__file__).resolve().parent.parent
# the modules real programs import, none of them emulated (each failed with ModuleNotFoundError)
UNEMULATED = ("EXT.framebuffer_object", "ARB.framebuffer_object", "ARB.vertex_program",
              "NV.fog_distance", "ARB.imaging", "ARB.occlusion_query",
              "ARB.texture_compression", "ARB.depth_texture", "ARB.shadow",
              "EXT.framebuffer_blit", "ATI.texture_float", "APPLE.vertex_array_object", "SGIX.shadow",
              "MESA.window_pos", "KHR.debug", "IBM.rasterpos_clip")
HAS_PYOPENGL = importlib.util.find_spec("OpenGL") is not None
needs_pyopengl = pytest.mark.skipif(not HAS_PYOPENGL, reason="PyOpenGL is not installed (the names' source)")


def _star(module):
    namespace = {}
    exec(f"from {module} import *", namespace)
    return namespace


def _pyopengl_dump(modules):
    """What real PyOpenGL's modules export (a child process: PyOpenGL never meets glenv's mapping)."""
    code = textwrap.dedent("""
        import importlib, json, sys
        out = {}
        for name in ["OpenGL.GL"] + [f"OpenGL.GL.{m}" for m in json.loads(sys.argv[1])]:
            try:
                module = importlib.import_module(name)
            except RuntimeError:  # 3.1.10's ARB.vertex_array_object: "Double wrapping of output parameter"
                continue
            # the functions and the constants (not PyOpenGL's glget module, nor GL_CHAR's type)
            out[name] = {n: (int(v) if n.startswith("GL_") else None) for n, v in vars(module).items()
                         if n.startswith("gl") and callable(v) or n.startswith("GL_") and isinstance(v, int)}
        json.dump(out, sys.stdout)
    """)
    done = subprocess.run([sys.executable, "-c", code, json.dumps(modules)], capture_output=True, text=True,
                          timeout=120, cwd="/")
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


@pytest.mark.parametrize("module", UNEMULATED)
def test_an_unemulated_module_imports_with_null_functions_and_init_false(module):
    family, short = module.split(".")
    with pyopengl_modules():
        imported = importlib.import_module(f"OpenGL.GL.{module}")
        namespace = _star(f"OpenGL.GL.{module}")
    inits = [name for name in namespace if name.startswith("glInit")]
    assert len(inits) == 1 and namespace[inits[0]]() is False, inits
    functions = [name for name in namespace if name.startswith("gl") and name not in inits]
    for name in functions:
        function = namespace[name]
        assert not function and getattr(imported, name) is function
        with pytest.raises(NullFunctionError, match=f"{name}: .*GL_{family}_{short}"):
            function(0)
    assert all(isinstance(namespace[n], int) for n in namespace if n.startswith("GL_"))
    assert f"GL_{family}_{short}".encode() not in extensions.extension_string()


def test_import_forms_and_package_modules_made_on_demand():
    with pyopengl_modules():
        import OpenGL.GL.NV.fog_distance
        from OpenGL.GL.EXT import framebuffer_object
        from OpenGL.GL.NV import fog_distance
        import OpenGL.GL.VERSION.GL_3_0 as gl30

        assert OpenGL.GL.NV.fog_distance is fog_distance is sys.modules["glenv.gl.NV.fog_distance"]
        assert fog_distance.GL_EYE_RADIAL_NV == 0x855B and not fog_distance.glInitFogDistanceNV()
        assert framebuffer_object.GL_FRAMEBUFFER_EXT == 0x8D40
        assert not gl30.glInitGl30VERSION() and not gl30.glBeginConditionalRender  # glenv reports GL 2.0
        assert gl30.glGenerateMipmap is gl.glGenerateMipmap  # the GL 3.0 calls glenv.gl has
        import OpenGL.GL.VERSION.GL_2_1 as gl21  # not in the tables either: from the data
        assert not gl21.glInitGl21VERSION() and gl21.GL_SRGB == 0x8C40
    assert "glenv.gl.NV" in sys.modules and sys.modules["glenv.gl.NV"].__path__ == []


def test_pyopengl_helper_modules_give_glenvs_names():
    with pyopengl_modules():
        from OpenGL.GL.framebufferobjects import (GL_FRAMEBUFFER, glBindFramebuffer, glGenFramebuffersEXT,
                                                  glInitFramebufferObjectEXT)
        from OpenGL.GL.images import glReadPixelsub
    assert GL_FRAMEBUFFER == 0x8D40 and glInitFramebufferObjectEXT() is False
    assert glBindFramebuffer is gl.glBindFramebuffer and glReadPixelsub is gl.glReadPixelsub
    with pytest.raises(NullFunctionError, match="glGenFramebuffersEXT: .*OpenGL.GL.framebufferobjects"):
        glGenFramebuffersEXT(1)


@pytest.mark.parametrize("name", ["OpenGL.GL.NV.no_such_extension", "OpenGL.GL.EXT.no_such_extension",
                                  "OpenGL.GL.NOFAMILY", "OpenGL.GL.NOFAMILY.thing", "OpenGL.GL.NV.fog_distance.x"])
def test_a_name_pyopengl_does_not_have_is_still_not_a_module(name):
    with pyopengl_modules():
        with pytest.raises(ModuleNotFoundError):
            importlib.import_module(name)


def test_emulated_extensions_keep_their_behaviour_and_the_extension_string():
    with pyopengl_modules():
        from OpenGL.GL.ARB.multitexture import glActiveTextureARB, glInitMultitextureARB
        from OpenGL.GL.ARB.imaging import glInitImagingARB
        from OpenGL.GL import glInitImagingARB as from_gl, glInitGl20VERSION, glInitGl21VERSION
    assert glInitMultitextureARB() is True and glActiveTextureARB is gl.glActiveTexture
    assert glInitImagingARB() is False and from_gl() is False
    assert glInitGl20VERSION() is True and glInitGl21VERSION() is False
    assert extensions.extension_string() == " ".join(sorted(extensions.EMULATED)).encode()


@pytest.mark.parametrize("module,init,function,core", [
    ("EXT.compiled_vertex_array", "glInitCompiledVertexArrayEXT", "glLockArraysEXT", "glLockArraysEXT"),
    ("ARB.window_pos", "glInitWindowPosARB", "glWindowPos3fARB", "glWindowPos3f"),
    ("ARB.vertex_array_object", "glInitVertexArrayObjectARB", "glBindVertexArray", "glBindVertexArray"),
    ("EXT.stencil_wrap", "glInitStencilWrapEXT", "GL_INCR_WRAP_EXT", "GL_INCR_WRAP"),
])
def test_extensions_glenv_emulates_resolve_to_its_entry_points(module, init, function, core):
    with pyopengl_modules():
        namespace = _star(f"OpenGL.GL.{module}")
    assert namespace[init]() is True
    assert namespace[function] is getattr(gl, core)
    assert f"GL_{module.replace('.', '_')}" in extensions.EMULATED


def test_star_import_adds_null_functions_naming_their_gl_version():
    namespace = _star("glenv.gl")
    for name, feature in (("glBindFramebuffer", "GL 3.0"), ("glDispatchCompute", "GL 4.3"),
                          ("glColorTable", "GL 1.2")):
        assert not namespace[name]
        with pytest.raises(NullFunctionError, match=f"{name}: not emulated by glenv \\({feature}\\)"):
            namespace[name]()
    assert namespace["glVertex3f"] is gl.glVertex3f and "np" not in namespace and "texture" not in namespace
    assert gl.glBlitFramebuffer is namespace["glBlitFramebuffer"]  # the attribute, too
    with pytest.raises(AttributeError):
        gl.glNoSuchFunction  # noqa: B018


def test_import_glenv_gl_reads_no_data_and_a_star_import_does():
    code = ("import sys, glenv.gl, glenv.gl.extensions as x; print(x.pyopengl_names.cache_info().currsize);"
            "from glenv.gl import *; print(x.pyopengl_names.cache_info().currsize)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["0", "1"]  # the small OpenGL.GL file only, not the extensions'


@needs_pyopengl
def test_star_import_has_every_gl_name_pyopengl_has_with_its_values():
    pyopengl = _pyopengl_dump([])["OpenGL.GL"]
    namespace = _star("glenv.gl")
    missing = sorted(name for name in pyopengl if name not in namespace)
    assert not missing, missing[:20]
    differ = {name: (namespace[name], value) for name, value in pyopengl.items()
              if value is not None and namespace[name] != value}
    # PyOpenGL 4.0.0 gives GL_TIMEOUT_IGNORED as -1, 3.1.10 and glenv 0xFFFFFFFFFFFFFFFF less one
    differ.pop("GL_TIMEOUT_IGNORED", None)
    assert not differ, differ


@needs_pyopengl
def test_module_names_and_constants_equal_pyopengls():
    pyopengl = _pyopengl_dump(list(UNEMULATED) + ["VERSION.GL_3_3"])
    assert len(pyopengl) >= len(UNEMULATED)  # at most one module PyOpenGL itself cannot import
    for module in UNEMULATED + ("VERSION.GL_3_3",):
        names = pyopengl.get(f"OpenGL.GL.{module}")
        if names is None:
            continue
        with pyopengl_modules():
            ours = {n: v for n, v in vars(importlib.import_module(f"OpenGL.GL.{module}")).items()
                    if n.startswith(("gl", "GL_"))}
        # the recorded names are the union over PyOpenGL 3.1.10 and 4.0.0: this one's, or more
        assert not set(names) - set(ours), (module, sorted(set(names) - set(ours)))
        assert {n: v for n, v in names.items() if v is not None and n != "GL_TIMEOUT_IGNORED"} == \
            {n: ours[n] for n, v in names.items() if v is not None and n != "GL_TIMEOUT_IGNORED"}, module


@needs_pyopengl
def test_the_recorded_names_cover_the_installed_pyopengl(tmp_path):
    """tools/pyopengl_names.py run on this PyOpenGL: every name and value it finds is in the
    checked-in files (which hold the union with the other versions recorded)."""
    done = subprocess.run([sys.executable, str(ROOT / "tools" / "pyopengl_names.py"), "--out-dir", str(tmp_path)],
                          capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert done.returncode == 0, done.stderr
    for part in ("gl", "extensions"):
        fresh = json.loads(gzip.decompress((tmp_path / f"pyopengl_{part}.json.gz").read_bytes()))
        stored = extensions.pyopengl_names(part)
        assert set(fresh["versions"]) <= set(stored["versions"])
        constants = {**extensions.pyopengl_names("gl")["constants"],
                     **extensions.pyopengl_names("extensions")["constants"]}
        assert {n: v for n, v in fresh["constants"].items() if n != "GL_TIMEOUT_IGNORED"} == \
            {n: constants[n] for n in fresh["constants"] if n != "GL_TIMEOUT_IGNORED"}
        for key in ("functions", "modules"):
            for group, names in fresh.get(key, {}).items():
                assert group in stored[key] and set(names.split()) <= set(stored[key][group].split()), group


def test_the_data_files_ship_in_the_package_data():
    for part in ("gl", "extensions"):
        assert (ROOT / "glenv" / "data" / f"pyopengl_{part}.json.gz").is_file()
    assert 'glenv = ["data/*"]' in (ROOT / "pyproject.toml").read_text()


def test_a_glut_program_takes_its_fallback_path(tmp_path, capsys):
    out = tmp_path / "frame.png"
    assert cli.main(["run", str(ROOT / "tests" / "programs" / "unemulated_extensions.py"), "--frames", "1",
                     "-o", str(out)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "framebuffer objects: False radial fog: False" in lines
    assert "constants: 0x8d40 0x855a 0x855b" in lines
    assert "null: glGenFramebuffersEXT: not emulated by glenv (GL_EXT_framebuffer_object)" in lines
    frame = load_png(out)[..., :3].astype(int)
    left, right = frame[:, :48], frame[:, 48:]
    green = (left[..., 1] > 150) & (left[..., 0] < 100)
    assert 100 < green.sum() < left.shape[0] * left.shape[1] - 100  # the triangle over the floor
    assert (left[..., 2] == 76).any()  # the clear colour (0, 0, 0.3) around it
    # the right half is the texture copied from a 32x32 render of the same scene
    assert np.abs(right.mean((0, 1)) - left.mean((0, 1))).max() < 12


# -- the typed image functions --------------------------------------------------------------
TYPED_PROGRAM = """
import numpy as np
from OpenGL.GL import *

def draw():
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    for suffix in ("b", "f", "i", "s", "ub", "ui", "us"):
        value = globals()["glReadPixels" + suffix](0, 0, 3, 2, GL_RGBA)
        record("read" + suffix, value if isinstance(value, bytes) else (value.shape, str(value.dtype), value))
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexImage2Db(GL_TEXTURE_2D, 0, GL_RGBA, 0, GL_RGBA, np.full((2, 4, 4), 100, np.int8))
    glTexSubImage2Dub(GL_TEXTURE_2D, 0, 1, 0, GL_RGBA, np.full((1, 2, 4), 7, np.uint8))
    for suffix in ("f", "ub", "us"):
        value = globals()["glGetTexImage" + suffix](GL_TEXTURE_2D, 0, GL_RGBA)
        record("get" + suffix, value if isinstance(value, bytes) else (value.shape, str(value.dtype), value))
    glTexImage1Df(GL_TEXTURE_1D, 0, GL_RGB, 0, GL_RGB, np.linspace(0, 1, 12, dtype=np.float32).reshape(4, 3))
    record("1d", glGetTexImage(GL_TEXTURE_1D, 0, GL_RGB, GL_UNSIGNED_BYTE))
    glTexImage3Dus(GL_TEXTURE_3D, 0, GL_RGBA, 0, GL_RGBA, np.full((2, 2, 2, 4), 30000, np.uint16))
    record("3d", glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE))
    glRasterPos2f(-1, -1)
    glDrawPixelsf(GL_RGBA, np.full((4, 2, 4), 0.75, np.float32))  # (width, height, channels)
    record("drawn", glReadPixels(0, 0, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE))
"""


def _close(ours, mesa):
    if isinstance(mesa, bytes):
        return isinstance(ours, bytes) and ours == mesa
    (shape, dtype, values), (our_shape, our_dtype, our_values) = mesa, ours
    if dtype == "float32":  # glenv converts texels in float64: at most an ulp from Mesa's float32
        return shape == our_shape and dtype == our_dtype and np.allclose(values, our_values, rtol=0, atol=1e-6)
    return shape == our_shape and dtype == our_dtype and np.array_equal(values, our_values)


def test_typed_image_functions_match_mesa(needs_oracle):
    from glenv.oracle import compare_programs

    result = compare_programs(TYPED_PROGRAM, 8, 8)
    mesa, ours = result.oracle.check().records, result.glenv.check().records
    assert sorted(ours) == sorted(mesa)
    for name in mesa:
        assert _close(ours[name], mesa[name]), (name, ours[name], mesa[name])
    result.assert_close()


def test_typed_readers_default_their_type_and_reject_double():
    with glenv.Context(8, 8):
        gl.glClearColor(1.0, 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        assert gl.glReadPixelsub(0, 0, 2, 1, gl.GL_RGB) == b"\xff\x00\x00" * 2
        assert gl.glReadPixelsub(0, 0, 1, 1, gl.GL_RGB, gl.GL_FLOAT).dtype == np.float32  # type still settable
        with pytest.raises(glenv.GLError, match="GL_INVALID_ENUM"):
            gl.glReadPixelsd(0, 0, 1, 1, gl.GL_RGB)
        with pytest.raises(TypeError, match="glTexImage2Dub"):
            gl.glTexImage2Dub(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, gl.GL_RGB, np.zeros(3, np.uint8))
