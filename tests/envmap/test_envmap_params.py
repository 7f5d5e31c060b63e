"""Parameterizations: conventions, round trips, extremes (REFERENCE §3, §5, §6)."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from glenv.envmap import params as P

ALL = sorted(P.PARAMETERIZATIONS)
EPS32 = np.finfo(np.float32).eps


def unit(rng, n):
    d = rng.normal(size=(n, 3))
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def round_trip(p, d):
    face, uv = p.locate(d)
    return p.to_direction(uv, face)


def in_cylinder_band(d, height=2.0):
    return np.abs(d[..., 1]) <= 0.5 * height * np.hypot(d[..., 0], d[..., 2])


def extreme_directions():
    """Poles, seam with both zero signs, axes, cube edges and corners, the sphere-map pole."""
    z, nz = 0.0, -0.0
    d = [(0, 1, 0), (0, -1, 0), (z, 1, z), (nz, -1, nz), (z, 0.5, 1), (nz, 0.5, 1), (z, 0, 1), (nz, 0, 1),
         (1, 0, 0), (-1, 0, 0), (0, 0, -1), (0, 0, 1), (1, 1, 0), (1, -1, 0), (0, 1, 1), (1, 0, -1),
         (1, 1, 1), (-1, 1, -1), (1, -1, 1), (-1, -1, -1), (1e-7, 1, 0), (1, 1e-7, 1e-7),
         (1e-4, 1e-4, -1), (1e-9, 0, -1), (0.3, -0.2, 1e-8)]
    d = np.array(d, np.float64)
    return d / np.linalg.norm(d, axis=1, keepdims=True)


@pytest.mark.parametrize("name", ALL)
def test_round_trip_float64_random_and_extreme(name, rng):
    p = P.get(name)
    d = np.concatenate([unit(rng, 5000), extreme_directions()])
    back = round_trip(p, d)
    err = np.linalg.norm(back - d, axis=1)
    if name == "cylindrical":
        err = err[in_cylinder_band(d)]
    # sphere-like maps are singular at their rim direction: allow the conditioning there
    tol = 1e-6 if name in ("sphere", "mirrorball") else 1e-12
    assert err.max() < tol, (name, err.max())
    assert np.all(np.isfinite(back))


@pytest.mark.parametrize("name", ALL)
def test_float32_stays_float32_and_close(name, rng):
    p = P.get(name)
    d = np.concatenate([unit(rng, 2000), extreme_directions()])
    f64, uv64 = p.locate(d)
    f32, uv32 = p.locate(d.astype(np.float32))
    assert uv32.dtype == np.float32
    same = f32 == f64  # a direction within an ulp of a face boundary may pick the other face
    assert same.mean() > 0.99
    assert np.abs(uv32[same] - uv64[same]).max() < 16 * EPS32
    back32 = p.to_direction(uv32, f32)
    assert back32.dtype == np.float32 and np.all(np.isfinite(back32))
    err = np.linalg.norm(back32.astype(np.float64) - d, axis=1)
    if name == "cylindrical":
        err = err[in_cylinder_band(d)]
    if name in ("sphere", "mirrorball", "angular"):
        # near the rim direction the map compresses angles without bound: judge away from it
        err = err[d[:, 2] > -0.999] if name != "angular" else err[d[:, 2] < 0.999]
    assert err.max() < 64 * EPS32, (name, err.max())


@pytest.mark.parametrize("name", ALL)
def test_no_nan_anywhere(name):
    p = P.get(name)
    d = np.concatenate([extreme_directions(), np.zeros((1, 3)), [[-0.0, -0.0, -0.0]]])
    face, uv = p.locate(d)
    assert np.all(np.isfinite(uv)) and np.all((uv >= 0) & (uv <= 1))
    grid = np.stack(np.meshgrid(np.linspace(-0.5, 1.5, 41), np.linspace(-0.5, 1.5, 41)), -1)
    for f in range(p.faces):
        out = p.to_direction(grid, np.full(grid.shape[:2], f))
        assert np.all(np.isfinite(out))
        np.testing.assert_allclose(np.linalg.norm(out, axis=-1), 1, atol=1e-12)


# --- cube: REFERENCE §3 table, tie rule, zero vector

@pytest.mark.parametrize("r,face,s,t", [
    ((1, 0.2, 0.4), 0, (-0.4 + 1) / 2, (-0.2 + 1) / 2),
    ((-1, 0.2, 0.4), 1, (0.4 + 1) / 2, (-0.2 + 1) / 2),
    ((0.2, 1, 0.4), 2, (0.2 + 1) / 2, (0.4 + 1) / 2),
    ((0.2, -1, 0.4), 3, (0.2 + 1) / 2, (-0.4 + 1) / 2),
    ((0.2, 0.4, 1), 4, (0.2 + 1) / 2, (-0.4 + 1) / 2),
    ((0.2, 0.4, -1), 5, (-0.2 + 1) / 2, (-0.4 + 1) / 2),
])
def test_cube_table(r, face, s, t):
    f, ss, tt = P.cube_face_st(np.array([r], float) * 3.0)  # |ma| divides out
    assert f[0] == face
    assert ss[0] == pytest.approx(s, abs=1e-15) and tt[0] == pytest.approx(t, abs=1e-15)


def test_cube_ties_prefer_z_then_y_and_sign_bit():
    d = np.array([[1, 1, 1], [1, 1, -1], [1, 1, 0], [1, -1, 0], [-1, 1, 0.5], [0.0, 0, -0.0],
                  [0.0, -0.0, 0.0], [-0.0, 0.0, 0.0], [1, 0, 0]], float)
    face, s, t = P.cube_face_st(d)
    assert list(face[:5]) == [4, 5, 2, 3, 2]
    # the zero vector gives the centre of +Z, whatever its zero signs
    assert list(face[5:8]) == [4, 4, 4] and np.all(s[5:8] == 0.5) and np.all(t[5:8] == 0.5)
    # a -0.0 major axis picks the negative face
    f2, _, _ = P.cube_face_st(np.array([[0.5, 0.5, -0.5], [0.0, -0.0, 0.0]]))
    assert f2[0] == 5


def test_cube_edges_and_corners_are_continuous():
    cube = P.CubeMap()
    # a direction exactly on an edge/corner and its neighbours map to (almost) the same point
    for d in ([1, 1, 0], [1, 1, 1], [-1, 1, -1], [0, -1, 1]):
        d = np.array(d, float)
        near = d + 1e-9 * np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]])
        back = cube.to_direction(*reversed(cube.locate(near)))
        np.testing.assert_allclose(back, near / np.linalg.norm(near, axis=1, keepdims=True), atol=1e-12)


# --- sphere map (GL_SPHERE_MAP)

def test_sphere_map_gl_formula_and_pole():
    r = np.array([[0.3, -0.4, 0.5], [0, 0, -1], [0, 0, 1], [1e-4, 0, -1]])
    s, t = P.sphere_map_st(r)
    m = 2 * np.sqrt(0.3 ** 2 + 0.4 ** 2 + 1.5 ** 2)
    assert s[0] == pytest.approx(0.3 / m + 0.5) and t[0] == pytest.approx(-0.4 / m + 0.5)
    assert (s[1], t[1]) == (0.5, 0.5)  # Mesa's TNL value at r = (0,0,-1), never NaN
    assert (s[2], t[2]) == (0.5, 0.5)
    # 3-term form: 1e-4 from the pole, s sits near the rim (2-term form would be off by ~1e-2)
    assert s[3] == pytest.approx(1.0, abs=1e-3)
    s32, _ = P.sphere_map_st(np.array([[2.4e-4, 0, -1]], np.float32))
    assert np.isfinite(s32[0]) and abs(s32[0] - 1) < 1e-3
    # image v runs down: GL t = 1 - v
    _, uv = P.SphereMap().locate(r[:2])
    assert uv[0, 1] == pytest.approx(1 - t[0])
    # reading a stored map, -z is on the rim, not at the centre texgen gives
    assert tuple(uv[1]) == (1.0, 0.5)
    np.testing.assert_allclose(P.SphereMap().to_direction(uv[1:2]), [[0, 0, -1]], atol=1e-15)


def test_sphere_map_inverse_is_reference_formula():
    uv = np.array([[0.6, 0.3]])
    x, y = 2 * 0.6 - 1, 1 - 2 * 0.3
    z = np.sqrt(1 - x * x - y * y)
    np.testing.assert_allclose(P.SphereMap().to_direction(uv)[0], [2 * z * x, 2 * z * y, 2 * z * z - 1])
    # the rim (and outside the disc) is the direction straight away from the viewer
    np.testing.assert_allclose(P.SphereMap().to_direction(np.array([[1.0, 0.5], [0.99, 0.01]])),
                               [[0, 0, -1], [0, 0, -1]], atol=1e-12)


def test_sphere_map_for_a_view_direction():
    rot = P.look_rotation(forward=(1, 0, 0))
    sm = P.SphereMap(rotation=rot)
    # looking along +x, the direction back at the viewer (-x) is the disc centre
    _, uv = sm.locate(np.array([[-1.0, 0, 0]]))
    np.testing.assert_allclose(uv, [[0.5, 0.5]], atol=1e-15)
    with pytest.raises(ValueError, match="parallel"):
        P.look_rotation(forward=(0, 1, 0), up=(0, 1, 0))


# --- lat-long

def test_latlong_axis_convention():
    ll = P.LatLong()
    d = np.array([[0, 0, -1], [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], float)
    _, uv = ll.locate(d)
    np.testing.assert_allclose(uv, [[0.5, 0.5], [0.75, 0.5], [0.25, 0.5], [0.5, 0], [0.5, 1]], atol=1e-15)


def test_latlong_seam_signed_zero_and_pole_precision():
    ll = P.LatLong()
    _, uv = ll.locate(np.array([[0.0, 0.2, 1.0], [-0.0, 0.2, 1.0]]))
    assert {uv[0, 0], uv[1, 0]} == {0.0, 1.0}  # both are the seam column under repeat
    # 1e-4 rad from the pole in float32, where y rounds to 1 and asin(y) would give the pole
    # itself: atan2(y, sqrt(x^2 + z^2)) keeps the latitude to ~1e-7 rad
    a = 1e-4
    d = np.array([[np.sin(a), np.cos(a), 0]], np.float32)
    assert d[0, 1] == 1.0
    _, uv = ll.locate(d)
    assert abs(float(uv[0, 1]) * np.pi - a) < 2e-7


# --- dual paraboloid, octahedral

def test_dual_paraboloid_hemispheres_and_sign_bit():
    dp = P.DualParaboloid()
    face, uv = dp.locate(np.array([[0, 0, 1], [0, 0, -1], [1, 0, 0.0], [1, 0, -0.0]], float))
    assert list(face) == [0, 1, 0, 1]
    np.testing.assert_allclose(uv[:2], [[0.5, 0.5], [0.5, 0.5]])
    # the equator is the rim of both discs; looking along -z, +x is on the right of face 1
    assert uv[2, 0] == pytest.approx(0.0) and uv[3, 0] == pytest.approx(1.0)


def test_octahedral_fold_and_corners():
    oc = P.Octahedral()
    _, uv = oc.locate(np.array([[0, 0, 1], [0, 0, -1], [1, 0, 0], [0, 1, 0]], float))
    np.testing.assert_allclose(uv[0], [0.5, 0.5])
    assert uv[1, 0] in (0.0, 1.0) and uv[1, 1] in (0.0, 1.0)  # -z is a corner
    np.testing.assert_allclose(uv[2:], [[1, 0.5], [0.5, 0]])
    # all four corners are -z
    corners = oc.to_direction(np.array([[0, 0], [1, 0], [0, 1], [1, 1.0]]))
    np.testing.assert_allclose(corners, np.tile([0, 0, -1.0], (4, 1)), atol=1e-15)


def test_cylinder_clamps_beyond_its_height():
    cy = P.Cylindrical(height=2.0)
    _, uv = cy.locate(np.array([[0, 1, 0], [0, -1, 0], [0, 1, -1], [0, 5, -1]], float))
    assert list(uv[:, 1]) == [0.0, 1.0, 0.0, 0.0]
    with pytest.raises(ValueError):
        P.Cylindrical(height=0)


def test_get_names_and_aliases():
    assert P.get("equirect").name == "latlong" and P.get("lightprobe").name == "angular"
    with pytest.raises(ValueError, match="unknown parameterization"):
        P.get("mercator")


@settings(max_examples=200, deadline=None)
@given(st.tuples(*[st.floats(-1e3, 1e3, allow_nan=False, width=32)] * 3).filter(
    lambda v: sum(x * x for x in v) > 1e-12),
    st.sampled_from(["cube", "latlong", "octahedral", "dualparaboloid", "angular"]))
def test_round_trip_property(v, name):
    d = np.array([v], np.float64)
    d /= np.linalg.norm(d)
    back = round_trip(P.get(name), d)
    assert np.linalg.norm(back - d) < 1e-12


def test_importable_and_usable_without_moderngl():
    import os
    import subprocess
    import sys

    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    code = ("import sys; sys.modules['moderngl'] = None\n"
            "import numpy as np, glenv.envmap as E\n"
            "env = E.EnvMap.from_function(lambda d: d * 0 + 0.5, 'latlong', 4)\n"
            "out = env.convert('cube', size=2, device='cpu')\n"
            "assert out.data.shape == (6, 2, 2, 3) and 'moderngl' not in [m for m in sys.modules if sys.modules[m]]\n"
            "print('ok')")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, PYTHONPATH=repo))
    assert proc.returncode == 0 and proc.stdout.strip() == "ok", proc.stderr
