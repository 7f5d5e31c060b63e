"""glenv.gle (the GLE port) against the real libgle, and GLE programs on glenv against Mesa.

- tests/gle_oracle.py draws every scene of tests/gle_cases.py with libgle (PyOpenGL's
  OpenGL.GLE) and with the port (drawing through PyOpenGL's GL) on one Mesa context, and
  reports both GL feedback buffers: every join style and entry point, end caps and cut-join
  caps included (glenv.glu.tess is libGLU's tessellator), must emit the same triangles,
  normals, colours and texture coordinates, bit for bit, and the frames must agree.
- Scenes in the corpus programs' style run on glenv (the port drawing through glenv.gl)
  and on Mesa with libgle, frames compared at the project tolerance.
- tests/programs/gle_tubes.py runs through `glenv run` and on Mesa with libgle.

The libgle tests skip, saying why, when PyOpenGL, Mesa's EGL or libgle (Debian: libgle3) is
missing.
"""
import ctypes.util
import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import glenv.gle as gle
from glenv import compat, imagediff
from glenv import oracle as O
from glenv.gle import port

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from gle_cases import CASES  # noqa: E402

ORACLE_SCRIPT = os.path.join(HERE, "gle_oracle.py")
NO_ORACLE = 77


def needs_libgle():
    if ctypes.util.find_library("gle") is None:
        pytest.skip("libgle (Debian package libgle3) is not installed: no GLE oracle")


# -- without a GL: the API surface ----------------------------------------------------------

class Recorder:
    """A GL module that records the calls the port makes (lighting reported on)."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        def call(*args):
            self.calls.append((name, args))
            return 1 if name == "glIsEnabled" else None
        return call


@pytest.fixture
def recorded(monkeypatch):
    rec = Recorder()
    monkeypatch.setattr(port, "_gl", rec)
    saved = gle.gleGetJoinStyle(), gle.gleGetNumSides()
    yield rec
    gle.gleSetJoinStyle(saved[0])
    gle.gleSetNumSides(saved[1])


def test_constants_and_state():
    assert (gle.TUBE_JN_RAW, gle.TUBE_JN_ANGLE, gle.TUBE_JN_CUT, gle.TUBE_JN_ROUND) == (1, 2, 3, 4)
    assert (gle.TUBE_JN_CAP, gle.TUBE_NORM_FACET, gle.TUBE_NORM_EDGE, gle.TUBE_NORM_PATH_EDGE,
            gle.TUBE_CONTOUR_CLOSED, gle.GLE_TEXTURE_ENABLE) == (0x10, 0x100, 0x200, 0x400, 0x1000, 0x10000)
    style = gle.gleGetJoinStyle()
    gle.gleSetJoinStyle(gle.TUBE_JN_ROUND | gle.TUBE_NORM_EDGE)
    assert gle.gleGetJoinStyle() == gle.TUBE_JN_ROUND | gle.TUBE_NORM_EDGE
    gle.gleSetJoinStyle(style)
    sides = gle.gleGetNumSides()
    gle.gleSetNumSides(9)
    assert gle.gleGetNumSides() == 9
    gle.gleSetNumSides(sides)
    names = set(gle.__all__)
    assert {"glePolyCone", "gleHelicoid", "gleTextureMode", "TUBE_JN_CAP"} <= names


def test_pyopengl_constants_agree():
    constants = pytest.importorskip("OpenGL.raw.GLE.constants", reason="PyOpenGL is needed to compare")
    for name in constants.__all__:
        if name.startswith(("TUBE_", "GLE_")):
            assert int(getattr(gle, name)) == int(getattr(constants, name)), name


def test_opengl_gle_maps_to_glenv_gle():
    assert compat.glenv_name("OpenGL.GLE") == "glenv.gle"
    with compat.pyopengl_modules():
        from OpenGL import GLE
        assert GLE is gle


def test_polycylinder_is_a_tube_of_the_radius(recorded):
    """With no cap, every vertex lies `radius` from the path (in each segment's local frame: z is the axis).

    GLE draws the segments between the second and the second-last points: 5 points, 2 segments.
    """
    gle.gleSetJoinStyle(gle.TUBE_JN_RAW | gle.TUBE_NORM_EDGE)
    gle.gleSetNumSides(8)
    gle.glePolyCylinder([(0, 0, 1), (0, 0, 0), (0, 0, -1), (1, 0, -3), (1, 1, -5)], None, 0.5)
    vertices = np.array([args for name, args in recorded.calls if name == "glVertex3d"])
    strips = [args for name, args in recorded.calls if name == "glBegin"]
    assert len(strips) == 2 and len(vertices) == 2 * 2 * (8 + 1)  # 2 segments, closed 8-gon strips
    np.testing.assert_allclose(np.hypot(vertices[:, 0], vertices[:, 1]), 0.5, atol=1e-12)
    normals = np.array([args for name, args in recorded.calls if name == "glNormal3d"])
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-12)


def test_no_normals_without_lighting(monkeypatch, recorded):
    rec = Recorder()
    rec.__class__ = type("Unlit", (Recorder,), {
        "__getattr__": lambda self, name: (lambda *a: self.calls.append((name, a)) or 0)})
    monkeypatch.setattr(port, "_gl", rec)
    gle.gleSetJoinStyle(gle.TUBE_JN_ANGLE | gle.TUBE_NORM_EDGE)
    gle.glePolyCylinder([(0, 0, 0), (0, 0, -1), (1, 0, -3), (1, 1, -5)], None, 0.5)
    names = {name for name, _ in rec.calls}
    assert "glVertex3d" in names and "glNormal3d" not in names


def test_caps_skip_collinear_points_and_tessellate(recorded):
    """Caps take GLE's DELICATE_TESSELATOR walk (collinear points dropped), then GLU's tessellator."""
    loop = np.array([(0, 0, 0), (1, 0, 0), (2, 0, 0), (2, 1, 0), (1, 1, 0), (1, 2, 0), (0, 2, 0)], dtype=float)
    kept = port.delicate_loop(loop)
    assert [tuple(p) for p in kept] == [tuple(p) for p in np.delete(loop, 1, axis=0)]
    port.tess_polygon(loop, delicate=True)
    begins = [args[0] for name, args in recorded.calls if name == "glBegin"]
    vertices = {args for name, args in recorded.calls if name == "glVertex3d"}
    assert begins and recorded.calls[-1][0] == "glEnd"
    assert vertices == {tuple(map(float, p)) for p in kept}


# -- the port against libgle, both on Mesa ---------------------------------------------------

@pytest.fixture(scope="module")
def gle_oracle(needs_oracle):
    pytest.importorskip("OpenGL", reason="PyOpenGL is needed for the libgle oracle")
    needs_libgle()
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [os.path.dirname(HERE), env.get("PYTHONPATH")]))
    proc = subprocess.run([sys.executable, ORACLE_SCRIPT], capture_output=True, text=True, env=env, timeout=240)
    if proc.returncode == NO_ORACLE:
        pytest.skip(f"GLE oracle unavailable: {proc.stderr.strip()[-500:]}")
    assert proc.returncode == 0, f"GLE oracle failed:\n{proc.stderr[-4000:]}"
    return {case["name"]: case for case in json.loads(proc.stdout)["cases"]}


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_port_matches_libgle(case, gle_oracle):
    result = gle_oracle[case["name"]]
    assert result["gl_error"] == 0
    assert result["drawn"] > 300, "the scene must cover pixels to prove anything"
    assert result["vertices_ref"] > 50
    # the same GL calls: the same feedback (window coordinates, lit colours, normals as texgen'd
    # texture coordinates, GLE's texture coordinates), bit for bit
    assert result["fb_len_port"] == result["fb_len_ref"]
    assert result["fb_max_diff"] == 0.0
    assert result["vertex_sets_equal"]
    assert result["rms"] == 0.0 and result["frame_off8"] == 0


# -- GLE on glenv against libgle on Mesa ------------------------------------------------------

W, H = 160, 160
PRELUDE = '''
from OpenGL.GL import *
from OpenGL.GLE import *

def scene(spin_x, spin_y):
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-9.0, 9.0, -9.0, 9.0, 50.0, 150.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, (40.0, 40, 100.0, 0.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.99, 0.99, 0.99, 1.0))
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT1, GL_POSITION, (-40.0, 40, 100.0, 0.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.99, 0.99, 0.99, 1.0))
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glTranslatef(0.0, 0.0, -80.0)
    glRotatef(spin_x, 0.0, 1.0, 0.0)
    glRotatef(spin_y, 1.0, 0.0, 0.0)
'''

SCENES = {
    # cone.py's kind of call: a closed square path of cones, per-point colours and radii
    "polycone": '''
        scene(30.0, 20.0)
        gleSetJoinStyle(TUBE_NORM_EDGE | TUBE_JN_ANGLE | TUBE_JN_CAP)
        glePolyCone(((-6, 5, 0), (6, 6, 0), (5, -6, 0), (-6, -5, 0), (-6, 5, 0), (6, 6, 0)),
                    ((0, 0, 0), (0.1, 0.8, 0.3), (0.8, 0.3, 0), (0.2, 0.3, 0.9), (0.2, 0.8, 0.5), (0, 0, 0)),
                    (1, 1.5, 3, 0.5, 2, 1))
    ''',
    # helix.py's kind of call: a helicoid, colour from glColor
    "helicoid": '''
        scene(121.0, 121.0)
        gleSetJoinStyle(TUBE_NORM_EDGE | TUBE_JN_ANGLE | TUBE_JN_CAP)
        glColor3f(0.6, 0.8, 0.3)
        gleHelicoid(1.2, 5.0, 1.5, -4.0, 3.0, None, None, 20.0, 900.0)
    ''',
    # texas.py's kind of call: a closed concave contour with facet normals along a bent path
    "extrusion": '''
        scene(35.0, 50.0)
        gleSetJoinStyle(TUBE_NORM_FACET | TUBE_JN_ANGLE | TUBE_CONTOUR_CLOSED | TUBE_JN_CAP)
        contour = [(-2.0, -2.0), (2.0, -2.0), (2.0, -0.5), (-0.5, -0.5), (-0.5, 2.0), (-2.0, 2.0)]
        normals = [(0.0, -1.0), (1.0, 0.0), (0.0, 1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)]
        spine = [(-9, -6, 0), (-6, -4, 0), (-1, 2, 2), (4, 3, 0), (8, 6, -2), (10, 8, -3)]
        colours = [(i * 0.15, 1.0 - i * 0.12, 0.3 + i * 0.1) for i in range(len(spine))]
        gleExtrusion(contour, normals, None, spine, colours)
    ''',
}
for join in ("RAW", "CUT", "ROUND"):
    SCENES[f"polycylinder-{join.lower()}"] = f'''
        scene(40.0, 30.0)
        gleSetJoinStyle(TUBE_NORM_EDGE | TUBE_JN_{join} | TUBE_JN_CAP)
        glePolyCylinder([(-9, -4, 0), (-6, -3, 0), (-2, 1, 1), (2, 2, 1), (6, 0, -1), (8, -1, 0), (10, 0, 1)],
                        [(1, 0.2, 0.2), (0.9, 0.6, 0.1), (0.2, 0.9, 0.3), (0.1, 0.5, 0.9), (0.7, 0.2, 0.9),
                         (0.9, 0.9, 0.2), (1, 1, 1)], 1.5)
    '''


@pytest.mark.parametrize("name", sorted(SCENES))
def test_gle_on_glenv_matches_mesa(name, needs_oracle):
    needs_libgle()
    source = PRELUDE + "\n\ndef draw():\n" + textwrap.indent(textwrap.dedent(SCENES[name]), "    ")
    comparison = O.compare_programs(source, W, H)
    assert comparison.oracle.error is None, comparison.oracle.error
    comparison.assert_close(name=f"gle-{name}")
    assert np.count_nonzero(comparison.oracle.frame[..., :3].any(axis=-1)) > 0.03 * W * H


def test_gle_program_through_glenv_run(tmp_path, needs_oracle):
    """tests/programs/gle_tubes.py: keys change the join style and normals, a timer spins it."""
    needs_libgle()
    from test_run import ORACLE_SHIM, PROGRAMS, run_on_glenv
    from glenv import runner

    frames, inputs = 4, [("keys", "jjn")]
    events = runner.script_events(inputs)
    source = ORACLE_SHIM.format(frames=frames, events=events, path=str(PROGRAMS / "gle_tubes.py"))
    w, h = 96, 72
    mesa = O.run_oracle(source, w, h).check()
    assert mesa.records["captured"] == frames
    ours = run_on_glenv(tmp_path, "gle_tubes.py", frames, inputs=inputs, size=(w, h))
    assert len(np.unique(ours[..., :3].reshape(-1, 3), axis=0)) > 20
    # RGB only: a GLUT_RGB window has no alpha (glenv reads 1), the oracle's FBO keeps the clear's 0
    imagediff.assert_images_close(ours[..., :3], mesa.frame[..., :3], max_bad_fraction=0.005, threshold=8,
                                  rms=6.0, name="run-gle_tubes")
