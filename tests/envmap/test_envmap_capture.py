"""capture_cube: the six views a scene is rendered with, checked by ray-casting an environment."""
import numpy as np
import pytest

from glenv.envmap import EnvMapError, capture_cube, cube_view_matrices, evaluate, perspective_90
from glenv.envmap.accuracy import analytic_env


def ray_caster(size, env=analytic_env, position=np.zeros(3), flip=False):
    """A render_view callback: per pixel, the world ray through it, looked up in `env`."""

    def render_view(face, view, projection):
        inverse = np.linalg.inv(projection @ view)
        y, x = np.mgrid[0:size, 0:size]  # row 0 = bottom of the window, as glReadPixels
        ndc = np.stack([(x + 0.5) / size * 2 - 1, (y + 0.5) / size * 2 - 1,
                        np.ones((size, size)), np.ones((size, size))], -1)
        far = ndc @ inverse.T
        ray = far[..., :3] / far[..., 3:] - position
        rgb = env(ray / np.linalg.norm(ray, axis=-1, keepdims=True))
        frame = np.concatenate([rgb, np.ones((size, size, 1))], -1)
        return frame[::-1] if flip else frame

    return render_view


def test_capture_orientation_matches_the_face_table():
    size = 8
    cube = capture_cube(ray_caster(size), size)
    assert cube.param.name == "cube" and cube.data.shape == (6, size, size, 4)
    np.testing.assert_allclose(cube.data[..., :3], evaluate(analytic_env, "cube", size), atol=1e-6)


def test_capture_from_a_point_and_top_row_first_frames():
    size, pos = 6, np.array([2.0, -1.0, 0.5])
    cube = capture_cube(ray_caster(size, position=pos, flip=True), size, position=pos, origin="upper")
    np.testing.assert_allclose(cube.data[..., :3], evaluate(analytic_env, "cube", size), atol=1e-6)


def test_view_matrices_are_rotations_with_the_gl_axes():
    views = cube_view_matrices((1.0, 2.0, 3.0))
    forward = [-v[2, :3] for v in views]
    np.testing.assert_allclose(forward, [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
                               atol=1e-15)
    for v in views:
        np.testing.assert_allclose(v[:3, :3] @ v[:3, :3].T, np.eye(3), atol=1e-15)
        np.testing.assert_allclose(v @ [1.0, 2.0, 3.0, 1.0], [0, 0, 0, 1], atol=1e-12)
    p = perspective_90(0.5, 10)
    clip = p @ [0.0, 0.0, -0.5, 1.0]
    assert clip[2] / clip[3] == pytest.approx(-1.0)


def test_capture_rejects_wrong_frame_size():
    with pytest.raises(EnvMapError, match="expected 8x8"):
        capture_cube(lambda face, view, proj: np.zeros((8, 9, 4)), 8)
    with pytest.raises(EnvMapError, match="near"):
        perspective_90(0, 1)
