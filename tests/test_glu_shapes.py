"""glenv.glu and glenv.shapes against the real libGLU and freeglut.

The oracle (tests/glu_shapes_oracle.py) runs in a subprocess, one per GL library:

* GLU: an EGL pbuffer compat context on Mesa (PYOPENGL_PLATFORM=egl, EGL_PLATFORM=
  surfaceless, depth 24 / stencil 8).  Each quadric case (sphere, cylinder, cones, disks,
  partial disks x every draw style x normals mode x orientation x texture on/off) is drawn
  by libGLU (``OpenGL.GLU``) and by the port (``glenv.glu._gl = OpenGL.GL``).
* GLUT: a real freeglut window (GLX) on a private Xvfb server; freeglut's solids and
  wires (and the teapot, at two sizes to cover its cache) against ``glenv.shapes``, both
  through client arrays and through the glBegin/glEnd fallback.

Each draw is compared two ways.  Exactly, through GL feedback (GL_4D_COLOR_TEXTURE with a
viewport that maps clip x/y to window x/y unchanged): window x and y, z through a
permuted modelview, the per-vertex normals through GL_NORMAL_MAP texgen and the texture
coordinates, for every primitive in order.  And as frames: lit (two-sided, specular),
textured with a gradient texture, read back; allowed: <= 1 level on <= 0.1% of pixels
(seen: identical).  A port nudged by one float32 ulp in a texcoord, a normal or a z must
fail the feedback comparison, which shows the comparison can fail.

The oracle tests skip, saying why, when PyOpenGL, EGL, libGLU, Xvfb or libglut is missing.
CI needs the apt package ``xvfb`` for the GLUT half (libglut3.12 and libglu1-mesa too).
The tests at the end need no GL at all: they drive the ports through a recording stand-in
for ``_gl`` and check what can be checked analytically (unit outward normals, closed
index sets, vertex counts from freeglut's formulas).
"""
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import glenv.glu as glu
import glenv.shapes as shapes
from glenv import enums

HERE = os.path.dirname(os.path.abspath(__file__))
ORACLE = os.path.join(HERE, "glu_shapes_oracle.py")
NO_ORACLE = 77  # the oracle's "cannot run here" exit status
READY = "ORACLE_CONTEXT_READY"  # the oracle's line once its context exists
FRAME_LEVELS, FRAME_FRACTION = 1, 0.001  # <= 0.1% of the pixels off by more than 1 level


def _oracle_env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [os.path.dirname(HERE), env.get("PYTHONPATH")]))
    return env


def _run_oracle(mode, env):
    proc = subprocess.run([sys.executable, ORACLE, mode], capture_output=True, text=True,
                          env=env, timeout=120)
    # NO_ORACLE, or a death before the context existed (freeglut exit()s when it cannot
    # open a window): nothing to compare against here
    if proc.returncode == NO_ORACLE or (proc.returncode != 0 and READY not in proc.stderr):
        pytest.skip(f"{mode} oracle unavailable: {proc.stderr.strip()[-500:]}")
    assert proc.returncode == 0, f"{mode} oracle failed:\n{proc.stderr[-4000:]}"
    return json.loads(proc.stdout)


@pytest.fixture(scope="module")
def glu_oracle(needs_oracle):  # PyOpenGL and Mesa's EGL, as glenv.oracle
    pytest.importorskip("OpenGL", reason="PyOpenGL is needed for the libGLU oracle")
    return _run_oracle("glu", _oracle_env())


@pytest.fixture(scope="module")
def glut_oracle(needs_oracle):  # PyOpenGL and Mesa's EGL, as glenv.oracle
    pytest.importorskip("OpenGL", reason="PyOpenGL is needed for the freeglut oracle")
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("Xvfb not installed (apt-get install xvfb): freeglut needs a window")
    read_fd, write_fd = os.pipe()
    # -displayfd: the server picks a free display and writes its number to the pipe
    server = subprocess.Popen([xvfb, "-displayfd", str(write_fd), "-screen", "0", "320x240x24",
                               "-nolisten", "tcp"], pass_fds=(write_fd,),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    try:
        with os.fdopen(read_fd) as pipe:
            display = pipe.readline().strip()
        if not display:
            pytest.skip("Xvfb did not start")
        env = _oracle_env()
        env["DISPLAY"] = ":" + display
        yield _run_oracle("glut", env)
    finally:
        server.terminate()
        server.wait(timeout=10)


def _failures(cases, zero_area=()):
    """Human-readable reasons why cases do not match; empty when all do."""
    bad = []
    for c in cases:
        why = []
        if c["fb_len_ref"] == 0:
            why.append("reference drew nothing in feedback")
        if not c["fb_equal"]:
            why.append(f"feedback differs (lengths {c['fb_len_ref']}/{c['fb_len_port']}, "
                       f"max {c['fb_max_diff']})")
        # frame_diff_pixels counts pixels off by more than FRAME_LEVELS (the oracle's "> 1")
        if c["frame_diff_pixels"] > FRAME_FRACTION * c["frame_pixels"]:
            why.append(f"frame differs: {c['frame_diff_pixels']} pixels, up to {c['frame_max_diff']} levels")
        if c["frame_drawn_pixels"] == 0 and not any(c["name"].startswith(z) for z in zero_area):
            why.append("frame is empty")
        if c["gl_error"]:
            why.append(f"GL error {c['gl_error']:#x}")
        if why:
            bad.append(f"{c['name']}: {'; '.join(why)}")
    return bad


GLU_SHAPES = ["sphere", "sphere_many_stacks", "cylinder", "cone", "cone_apex", "disk",
              "annulus", "partial", "partial_neg", "circle"]
GLU_CLAMPS = ["clamped_sphere", "clamped_stacks", "clamped_cylinder", "clamped_disk",
              "sweep_below_minus_360"]


@pytest.mark.parametrize("shape", GLU_SHAPES + GLU_CLAMPS)
def test_quadric_matches_libglu(glu_oracle, shape):
    cases = [c for c in glu_oracle["cases"] if c["name"].split("-")[0] == shape]
    assert len(cases) >= (2 if shape in GLU_CLAMPS else 24), f"only {len(cases)} cases for {shape}"
    # a circle (inner == outer) filled has no area: it rasterizes nothing, in libGLU too
    assert _failures(cases, zero_area=("circle-fill",)) == []


def test_quadric_cases_cover_every_mode(glu_oracle):
    names = {c["name"] for c in glu_oracle["cases"]}
    for part in ("-fill-", "-line-", "-sil-", "-point-", "-smooth-", "-flat-", "-none-",
                 "-out-", "-in-", "-tex", "-notex"):
        assert any(part in n for n in names), part


def test_glu_feedback_comparison_detects_one_ulp(glu_oracle):
    for what, case in glu_oracle["nudged"].items():
        assert case["fb_len_ref"] == case["fb_len_port"] > 0, what
        assert not case["fb_equal"], f"a one-ulp change in {what} went unnoticed"


@pytest.mark.parametrize("name", ["perspective", "perspective_wide", "ortho2d", "lookat",
                                  "lookat_down", "pick"])
def test_matrix_helpers_match_libglu(glu_oracle, name):
    result = glu_oracle["matrices"][name]
    assert result["changed"], "the call left the matrix as it was"
    assert result["equal"], f"matrix differs from libGLU's by {result['max_diff']}"


def test_project_unproject_match_libglu(glu_oracle):
    ref, got = glu_oracle["project"]["project"]
    assert got == pytest.approx(ref, rel=1e-12, abs=1e-12)
    ref, got = glu_oracle["project"]["unproject"]
    assert got == pytest.approx(ref, rel=1e-12, abs=1e-12)
    ref, got = glu_oracle["project"]["unproject4"]
    assert got == pytest.approx(ref, rel=1e-12, abs=1e-12)


def test_glu_strings_match_libglu(glu_oracle):
    for ref, got in glu_oracle["project"]["strings"] + glu_oracle["project"]["checks"]:
        assert got == ref


def test_error_strings_match_libglu(glu_oracle):
    errors = glu_oracle["errors"]
    assert errors["checked"] > 60
    assert errors["mismatches"] == []


GLUT_SHAPES = ["solid_sphere", "wire_sphere", "solid_sphere_2stacks", "solid_cube", "wire_cube",
               "solid_cube_unit", "solid_torus", "wire_torus", "solid_cone", "wire_cone",
               "solid_cylinder", "wire_cylinder", "solid_teapot", "solid_teapot_rescaled",
               "wire_teapot", "wire_teapot_rescaled", "solid_dodecahedron", "wire_dodecahedron",
               "solid_octahedron", "wire_octahedron", "solid_tetrahedron", "wire_tetrahedron",
               "solid_icosahedron", "wire_icosahedron", "solid_rhombic", "wire_rhombic",
               "solid_sponge", "wire_sponge"]


@pytest.mark.parametrize("shape", GLUT_SHAPES)
def test_shape_matches_freeglut(glut_oracle, shape):
    cases = [c for c in glut_oracle["cases"] if c["name"].rsplit("-", 1)[0] == shape]
    assert sorted(c["name"].rsplit("-", 1)[1] for c in cases) == ["arrays", "immediate"]
    assert _failures(cases) == []


def test_glut_feedback_comparison_detects_one_ulp(glut_oracle):
    assert set(glut_oracle["nudged"]) == {"glNormalPointer", "glVertexPointer",
                                          "glTexCoordPointer", "glNormal3f"}
    for what, case in glut_oracle["nudged"].items():
        assert not case["fb_equal"], f"a one-ulp change in {what} went unnoticed"


def test_shapes_leave_client_arrays_disabled(glut_oracle):
    # freeglut disables the vertex/normal/texcoord arrays it enabled; the port does the same
    assert glut_oracle["client_state_after"] == [False, False, False]


# ---------------------------------------------------------------------------------------
# Without GL: a recording stand-in for _gl


class Recorder:
    """Records GL calls; client-array draws are resolved into per-vertex tuples."""

    def __init__(self):
        self.calls = []
        self.arrays = {}
        self.prims = []   # (mode, [(vertex, normal, texcoord), ...])
        self._prim = None
        self._normal, self._tex = (0.0, 0.0, 1.0), (0.0, 0.0)

    def __getattr__(self, name):
        def record(*args):
            self.calls.append((name, args))
        return record

    # immediate mode
    def glBegin(self, mode):
        self._prim = (mode, [])

    def glEnd(self):
        self.prims.append(self._prim)
        self._prim = None

    def glNormal3f(self, x, y, z):
        self._normal = (x, y, z)

    def glTexCoord2f(self, s, t):
        self._tex = (s, t)

    def glVertex3f(self, x, y, z):
        self._prim[1].append(((x, y, z), self._normal, self._tex))

    # client arrays
    def glEnableClientState(self, cap):
        self.arrays.setdefault("enabled", set()).add(cap)

    def glDisableClientState(self, cap):
        self.arrays.setdefault("enabled", set()).discard(cap)

    def glVertexPointer(self, size, type_, stride, data):
        self.arrays["v"] = np.asarray(data).reshape(-1, 3).copy()

    def glNormalPointer(self, type_, stride, data):
        self.arrays["n"] = np.asarray(data).reshape(-1, 3).copy()

    def glTexCoordPointer(self, size, type_, stride, data):
        self.arrays["t"] = np.asarray(data).reshape(-1, 2).copy()

    def _emit(self, mode, indices):
        enabled = self.arrays.get("enabled", set())
        verts = []
        for k in indices:
            tex = tuple(self.arrays["t"][k]) if enums.GL_TEXTURE_COORD_ARRAY in enabled else self._tex
            verts.append((tuple(self.arrays["v"][k]), tuple(self.arrays["n"][k]), tex))
        self.prims.append((mode, verts))

    def glDrawArrays(self, mode, first, count):
        self._emit(mode, range(first, first + count))

    def glDrawElements(self, mode, count, type_, indices):
        assert type_ == enums.GL_UNSIGNED_SHORT
        self._emit(mode, np.asarray(indices)[:count].tolist())


class ImmediateRecorder(Recorder):
    """A GL without client arrays: the shapes must fall back to glBegin/glEnd."""

    def __getattribute__(self, name):
        if name in ("glDrawElements", "glDrawArrays", "glVertexPointer"):
            raise AttributeError(name)
        return object.__getattribute__(self, name)

    def __getattr__(self, name):
        if name.startswith("glDraw") or name.endswith("Pointer"):
            raise AttributeError(name)
        return Recorder.__getattr__(self, name)


def _triangles(prims):
    """Decompose triangle primitives as GL does; returns (3, 3) vertex arrays and normals."""
    tris = []
    for mode, verts in prims:
        if mode == enums.GL_TRIANGLES:
            tris += [verts[i:i + 3] for i in range(0, len(verts) - 2, 3)]
        elif mode == enums.GL_TRIANGLE_STRIP:
            for i in range(len(verts) - 2):
                a, b, c = verts[i:i + 3]
                tris.append([a, b, c] if i % 2 == 0 else [b, a, c])
        elif mode in (enums.GL_QUAD_STRIP,):
            for i in range(0, len(verts) - 3, 2):
                a, b, c, d = verts[i:i + 4]
                tris += [[a, b, d], [a, d, c]]
        elif mode == enums.GL_TRIANGLE_FAN:
            tris += [[verts[0], verts[i], verts[i + 1]] for i in range(1, len(verts) - 1)]
    return tris


def _check_closed_outward(tris, centre=(0.0, 0.0, 0.0), unit=True):
    """Winding counter-clockwise seen from outside and normals pointing away from centre."""
    centre = np.asarray(centre)
    nondegenerate = 0
    for tri in tris:
        p = np.array([v[0] for v in tri], np.float64)
        face = np.cross(p[1] - p[0], p[2] - p[0])
        if np.linalg.norm(face) < 1e-9:
            continue  # freeglut's strips repeat the pole vertex
        nondegenerate += 1
        outward = p.mean(axis=0) - centre
        assert face @ outward > 0, "triangle wound clockwise from outside"
        for v in tri:
            n = np.asarray(v[1], np.float64)
            if unit:
                assert abs(np.linalg.norm(n) - 1.0) < 1e-5
            assert n @ (np.asarray(v[0]) - centre) > -1e-6
    return nondegenerate


@pytest.fixture
def recorder(monkeypatch):
    rec = Recorder()
    monkeypatch.setattr(shapes, "_gl", rec)
    monkeypatch.setattr(glu, "_gl", rec)
    return rec


def test_star_import_gives_the_glu_api():
    namespace = {}
    exec("from glenv.glu import *", namespace)
    for name in ("gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk", "gluNewQuadric",
                 "gluPerspective", "gluLookAt", "gluOrtho2D", "gluErrorString"):
        assert callable(namespace[name]), name
    glu_names = [n for n in dir(enums) if n.startswith("GLU_")]
    assert len(glu_names) > 100
    for name in glu_names:
        assert namespace[name] == getattr(enums, name), name


def test_gl_module_defaults_to_glenv_gl(monkeypatch):
    # glenv.gl is imported on first use, not at import time of glu / shapes
    import glenv.gl

    for module in (glu, shapes):
        monkeypatch.setattr(module, "_gl", None)
        assert module._GL() is glenv.gl
        assert module._gl is glenv.gl


def test_error_string_is_bytes_or_none():
    assert glu.gluErrorString(enums.GL_INVALID_ENUM) == b"invalid enumerant"
    assert glu.gluErrorString(enums.GLU_INVALID_VALUE) == b"invalid value"
    assert glu.gluErrorString(12345) is None


def test_invalid_arguments_reach_the_error_callback_and_draw_nothing(recorder):
    errors = []
    q = glu.gluNewQuadric()
    glu.gluQuadricCallback(q, enums.GLU_ERROR, errors.append)
    glu.gluSphere(q, 1.0, 1, 4)            # slices < 2
    glu.gluCylinder(q, -1.0, 1.0, 1.0, 8, 2)  # negative radius
    glu.gluPartialDisk(q, 2.0, 1.0, 8, 2, 0.0, 90.0)  # inner > outer
    glu.gluQuadricDrawStyle(q, 12345)
    assert errors == [enums.GLU_INVALID_VALUE] * 3 + [enums.GLU_INVALID_ENUM]
    assert q.drawStyle == enums.GLU_FILL   # an invalid enum leaves the state alone
    assert recorder.prims == [] and recorder.calls == []


def test_glu_sphere_is_closed_with_unit_outward_normals(recorder):
    q = glu.gluNewQuadric()
    glu.gluSphere(q, 2.0, 12, 7)
    tris = _triangles(recorder.prims)
    # two fans of 12 and 5 quad strips of 12 quads
    assert len(tris) == 2 * 12 + 5 * 12 * 2
    assert _check_closed_outward(tris) >= 2 * 12 + 5 * 12 * 2 - 1


def test_glu_inside_orientation_flips_normals(recorder):
    q = glu.gluNewQuadric()
    glu.gluQuadricOrientation(q, enums.GLU_INSIDE)
    glu.gluCylinder(q, 1.0, 1.0, 2.0, 10, 1)
    verts = [v for _, vs in recorder.prims for v in vs]
    assert len(verts) == 2 * 11
    for pos, n, _ in verts:
        assert pos[0] * n[0] + pos[1] * n[1] < 0   # pointing to the axis


def test_glu_texture_coordinates_span_the_unit_square(recorder):
    q = glu.gluNewQuadric()
    glu.gluQuadricTexture(q, True)
    glu.gluSphere(q, 1.0, 8, 4)
    st = np.array([v[2] for _, vs in recorder.prims for v in vs])
    assert st.min() == 0.0 and st.max() == 1.0
    # s runs 1 - i/slices: the seam vertex carries s = 0 and s = 1 in the same ring
    assert sorted(set(np.round(st[:, 0], 6))) == [round(1 - i / 8, 6) for i in range(8, -1, -1)]


def test_glu_call_order_fill_disk(recorder):
    q = glu.gluNewQuadric()
    glu.gluDisk(q, 0.0, 1.0, 6, 2)
    modes = [m for m, _ in recorder.prims]
    # inner loop as a fan (centre + 7 rim points), then one quad strip of 2 x 7
    assert modes == [enums.GL_TRIANGLE_FAN, enums.GL_QUAD_STRIP]
    assert [len(v) for _, v in recorder.prims] == [8, 14]
    assert recorder.prims[0][1][0][0] == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("arrays", [True, False])
def test_glut_sphere_counts_and_normals(monkeypatch, arrays):
    rec = Recorder() if arrays else ImmediateRecorder()
    monkeypatch.setattr(shapes, "_gl", rec)
    shapes.glutSolidSphere(1.5, 10, 6)
    # the fallback touches no client-array state; the array path sets both pointers
    assert ("v" in rec.arrays and "n" in rec.arrays) if arrays else rec.arrays == {}
    # freeglut: one triangle strip of (slices+1)*2 indices per stack
    assert [len(v) for _, v in rec.prims] == [22] * 6
    tris = _triangles(rec.prims)
    assert _check_closed_outward(tris) == 10 * 2 + 10 * 4 * 2


def test_glut_torus_normals_point_away_from_the_tube_centre(recorder):
    shapes.glutSolidTorus(0.25, 1.0, 8, 12)
    tris = _triangles(recorder.prims)
    assert len(tris) == 8 * ((12 + 1) * 2 - 2)
    for tri in tris:
        for pos, n, _ in tri:
            ring_centre = np.array([pos[0], pos[1], 0.0])
            ring_centre /= np.linalg.norm(ring_centre)   # tube centre at radius 1
            assert abs(np.linalg.norm(n) - 1) < 1e-5
            assert np.dot(n, np.asarray(pos) - ring_centre) > 0


# freeglut's icosahedron and rhombic dodecahedron normals are not unit length (its data)
@pytest.mark.parametrize("solid,faces,unit", [("Cube", 12, True), ("Dodecahedron", 36, True),
                                              ("Octahedron", 8, True), ("Tetrahedron", 4, True),
                                              ("Icosahedron", 20, False),
                                              ("RhombicDodecahedron", 24, False)])
def test_glut_polyhedra_closed_and_outward(recorder, solid, faces, unit):
    getattr(shapes, "glutSolid" + solid)(*((1.0,) if solid == "Cube" else ()))
    tris = _triangles(recorder.prims)
    assert len(tris) == faces
    assert _check_closed_outward(tris, unit=unit) == faces


def test_glut_teapot_sizes_and_texcoords(recorder):
    shapes.glutSolidTeapot(1.0)
    (mode, verts), = recorder.prims
    assert mode == enums.GL_TRIANGLES
    assert len(verts) == 7 * 7 * 32 * 2 * 3   # freeglut: 32 patches of 8x8 samples
    n = np.array([v[1] for v in verts])
    assert np.all(np.isfinite(n)) and np.allclose(np.linalg.norm(n, axis=1), 1, atol=1e-5)
    st = np.array([v[2] for v in verts])
    assert st.min() == 0.0 and st.max() == 1.0
    recorder.prims.clear()
    shapes.glutWireTeapot(1.0)
    assert len(recorder.prims) == 32 * 10 * 2 and all(len(v) == 10 for _, v in recorder.prims)
    assert recorder.arrays["enabled"] == set()   # client state disabled again


def test_teapot_mesh_is_what_glut_solid_teapot_draws(recorder):
    shapes.glutSolidTeapot(2.0)
    (mode, drawn), = recorder.prims
    positions, normals, texcoords, triangles = shapes.teapot_mesh(2.0)
    order = triangles.ravel()
    assert np.array_equal(positions[order], np.array([v[0] for v in drawn], np.float32))
    assert np.array_equal(normals[order], np.array([v[1] for v in drawn], np.float32))
    assert np.array_equal(texcoords[order], np.array([v[2] for v in drawn], np.float32))


def test_glut_cone_side_normals_are_unit_and_tilted(recorder):
    shapes.glutSolidCone(1.0, 2.0, 8, 3)
    side = [v for mode, vs in recorder.prims[1:] for v in vs]
    expect_z = 1.0 / math.sqrt(5.0)   # sin of the half-angle for base 1, height 2
    for pos, n, _ in side:
        assert abs(np.linalg.norm(n) - 1) < 1e-6
        assert abs(n[2] - expect_z) < 1e-6


# ---------------------------------------------------------------------------------------
# End to end: the same PyOpenGL program on Mesa with the real libGLU, and on glenv
# (glenv.gl + glenv.glu) through glenv.oracle

_E2E_PROGRAM = '''
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *

def draw():
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40.0, WIDTH / HEIGHT, 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); gluLookAt(0.5, 1.5, 5.0, 0, 0, 0, 0, 1, 0)
    glEnable(GL_DEPTH_TEST); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.4, 0.7, 1.0, 0.0))
    if @TEXTURE@:
        s = np.linspace(0, 255, 16).astype(np.uint8)
        img = np.stack(np.broadcast_arrays(s[None, :], s[:, None], 255 - s[None, :]), -1).copy()
        glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
        # LINEAR: a texcoord a rounding away changes the colour a little, not by a texel
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
        glEnable(GL_TEXTURE_2D)
    q = gluNewQuadric()
    gluQuadricNormals(q, @NORMALS@)
    gluQuadricDrawStyle(q, @STYLE@)
    gluQuadricTexture(q, @TEXTURE@)
    glPushMatrix(); glTranslatef(-1.0, 0.0, 0.0); gluSphere(q, 0.8, 24, 12); glPopMatrix()
    glPushMatrix(); glTranslatef(1.0, -0.5, 0.0); glRotatef(-90, 1, 0, 0)
    gluCylinder(q, 0.6, 0.2, 1.2, 16, 3); glPopMatrix()
    glPushMatrix(); glTranslatef(0.0, -1.2, 0.0); glRotatef(-70, 1, 0, 0)
    gluPartialDisk(q, 0.2, 0.9, 20, 2, 30.0, 270.0); glPopMatrix()
    gluDeleteQuadric(q)
'''


@pytest.fixture(scope="module")
def glenv_oracle():
    oracle = pytest.importorskip("glenv.oracle", reason="glenv.oracle is needed for the end-to-end run")
    ok, why = oracle.oracle_available()
    if not ok:
        pytest.skip(why)
    ok, why = oracle.glenv_available()
    if not ok:
        pytest.skip(why)
    return oracle


@pytest.mark.parametrize("normals,style", [("GLU_SMOOTH", "GLU_FILL"), ("GLU_FLAT", "GLU_FILL"),
                                           ("GLU_SMOOTH", "GLU_LINE"), ("GLU_FLAT", "GLU_LINE"),
                                           ("GLU_SMOOTH", "GLU_POINT"), ("GLU_NONE", "GLU_POINT")])
@pytest.mark.parametrize("texture", [False, True])
def test_glenv_renders_quadrics_like_mesa_with_libglu(glenv_oracle, normals, style, texture):
    # (FLAT with POINT is left out: libGLU reads uninitialised normals there)
    source = (_E2E_PROGRAM.replace("@NORMALS@", normals).replace("@STYLE@", style)
              .replace("@TEXTURE@", repr(texture)))
    # the criterion is the pixel count; rms is left loose (one odd pixel can cost 255 levels)
    cmp = glenv_oracle.compare_programs(source, 128, 96, threshold=FRAME_LEVELS,
                                        max_bad_fraction=FRAME_FRACTION, rms=8.0)
    stats = cmp.assert_close(name=f"glu_e2e_{normals}_{style}_{texture}")
    assert stats.bad_fraction <= FRAME_FRACTION
    # the scene draws something: not everything is the cleared (zero) background
    drawn = np.count_nonzero(cmp.oracle.frame.any(axis=-1))
    assert drawn > 200
