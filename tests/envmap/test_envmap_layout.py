"""Cube layouts: crosses, strips, six files, lists; explicit flips; bad shapes."""
import os

import numpy as np
import pytest

from glenv.envmap import EnvMap, EnvMapError, evaluate, load
from glenv.envmap import layout as L


def directions_cube(n):
    return evaluate(lambda d: d, "cube", n)  # each texel holds its own direction


@pytest.mark.parametrize("layout", ["cross-h", "cross-v", "strip-h", "strip-v"])
def test_split_join_round_trip(layout):
    faces = directions_cube(4)
    image = L.join_cube(faces, layout)
    cols, rows, _ = L.GRID[layout]
    assert image.shape == (rows * 4, cols * 4, 3)
    np.testing.assert_array_equal(L.split_cube(image, layout), faces)
    assert L.detect_cube_layout(*image.shape[:2]) == layout


@pytest.mark.parametrize("layout", ["cross-h", "cross-v"])
def test_cross_folds_into_a_cube(layout):
    """Texels that touch across a cell edge in the cross are neighbours on the sphere."""
    n = 8
    image = L.join_cube(directions_cube(n), layout)
    cols, rows, cells = L.GRID[layout]
    occupied = {(c, r) for c, r, _ in cells}
    step = 0.2  # one texel at n = 8 is < 0.2 rad; a wrong fold is ~1 rad or more
    checked = 0
    for c, r in occupied:
        if (c + 1, r) in occupied:
            a, b = image[r * n:(r + 1) * n, (c + 1) * n - 1], image[r * n:(r + 1) * n, (c + 1) * n]
            assert np.linalg.norm(a - b, axis=-1).max() < step
            checked += 1
        if (c, r + 1) in occupied:
            a, b = image[(r + 1) * n - 1, c * n:(c + 1) * n], image[(r + 1) * n, c * n:(c + 1) * n]
            assert np.linalg.norm(a - b, axis=-1).max() < step
            checked += 1
    assert checked == 5


def test_flips_only_when_asked():
    faces = directions_cube(4)
    image = L.join_cube(faces, "strip-h")
    np.testing.assert_array_equal(L.split_cube(image, "strip-h"), faces)
    mirrored = L.split_cube(image, "strip-h", flip_x=True)
    np.testing.assert_array_equal(mirrored, faces[:, :, ::-1])
    np.testing.assert_array_equal(L.split_cube(image, "strip-h", flip_y=True), faces[:, ::-1])


@pytest.mark.parametrize("layout,shape", [("cross-h", (300, 401)), ("cross-v", (400, 299)),
                                          ("strip-h", (64, 390)), ("strip-v", (390, 64))])
def test_wrong_aspect_is_a_clear_error(layout, shape):
    with pytest.raises(EnvMapError, match=layout):
        L.split_cube(np.zeros(shape + (3,)), layout)


def test_list_of_arrays_checks_faces():
    good = [np.zeros((4, 4, 3))] * 6
    assert EnvMap.from_faces(good).data.shape == (6, 4, 4, 3)
    with pytest.raises(EnvMapError, match="6 faces"):
        EnvMap.from_faces(good[:5])
    with pytest.raises(EnvMapError, match="not square"):
        EnvMap.from_faces(good[:5] + [np.zeros((4, 5, 3))])
    with pytest.raises(EnvMapError, match="differ"):
        EnvMap.from_faces(good[:5] + [np.zeros((8, 8, 3))])


@pytest.mark.parametrize("names", ["posx", "px", "right"])
def test_six_files_written_and_found(tmp_path, names):
    env = EnvMap.from_function(lambda d: 0.5 + 0.4 * d, "cube", 8)
    paths = env.save(str(tmp_path / "sky_{face}.png"), layout="faces", face_names=names, bits=16)
    assert [os.path.basename(p) for p in paths] == [f"sky_{t}.png" for t in L.FACE_NAME_SETS[names]]
    for source in (tmp_path, paths[3]):  # the folder, or any one of the six files
        back = load(str(source))
        assert back.info["layout"] == "faces"
        np.testing.assert_allclose(back.data, env.data, atol=1 / 65535)


def test_six_files_missing_one(tmp_path):
    env = EnvMap.from_function(lambda d: 0.5 + 0.4 * d, "cube", 4)
    paths = env.save(str(tmp_path / "{face}.png"), layout="faces")
    os.remove(paths[5])
    with pytest.raises(EnvMapError, match="negz"):
        load(paths[0])


def test_six_files_of_unequal_size(tmp_path):
    env = EnvMap.from_function(lambda d: 0.5 + 0.4 * d, "cube", 4)
    paths = env.save(str(tmp_path / "{face}.png"), layout="faces")
    EnvMap.from_function(lambda d: 0.5 + 0.4 * d, "latlong", 4).save(paths[2])  # 8x4, not square
    with pytest.raises(EnvMapError, match=r"\+Y is not square"):
        load(str(tmp_path))


def test_cube_image_layouts_load_back(tmp_path):
    env = EnvMap.from_function(lambda d: 0.5 + 0.4 * d, "cube", 8)
    for layout in ("cross-h", "cross-v", "strip-h", "strip-v"):
        path = tmp_path / f"{layout}.png"
        env.save(path, layout=layout, bits=16)
        back = load(path)
        assert back.info["layout"] == layout
        np.testing.assert_allclose(back.data, env.data, atol=1 / 65535)


def test_face_pattern_or_folder_means_six_files(tmp_path):
    env = EnvMap.from_function(lambda d: 0.5 + 0.4 * d, "cube", 4)
    paths = env.save(str(tmp_path / "s_{face}.png"))
    assert len(paths) == 6 and all(os.path.isfile(p) for p in paths)
    (tmp_path / "dir").mkdir()
    assert len(env.save(tmp_path / "dir")) == 6
    with pytest.raises(EnvMapError, match="cannot be saved as layout"):
        EnvMap.from_function(lambda d: 0.5 + 0.4 * d, "latlong", 4).save(tmp_path / "x.png", layout="cross-h")
