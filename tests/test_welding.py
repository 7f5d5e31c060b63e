"""Display lists weld identical vertices: same picture, fewer vertices."""
import numpy as np

from glenv import enums as E
from glenv.geometry import Batch


def _grid_quads(n):
    """An n×n grid of quads with shared corners repeated per quad (as glDrawElements lists give them)."""
    corners = []
    for i in range(n):
        for j in range(n):
            corners += [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
    xy = np.array(corners, np.float32)
    positions = np.c_[xy, np.zeros(len(xy)), np.ones(len(xy))]
    normals = np.tile([0, 0, 1], (len(xy), 1))
    colors = np.c_[xy / n, np.zeros(len(xy)), np.ones(len(xy))]
    texcoords = np.zeros((1, len(xy), 4))
    return Batch.from_primitive(E.GL_QUADS, positions, normals, colors, texcoords)


def test_welded_batch_draws_the_same_triangles_from_fewer_vertices():
    batch = _grid_quads(4)
    welded = batch.welded()
    assert len(batch.positions) == 64 and len(welded.positions) == 25
    for name in ("positions", "normals", "colors"):
        np.testing.assert_array_equal(getattr(welded, name)[welded.indices], getattr(batch, name)[batch.indices])
    np.testing.assert_array_equal(welded.colors[welded.provoking], batch.colors[batch.provoking])


def test_vertices_differing_in_any_attribute_stay_apart():
    batch = _grid_quads(2)
    assert len(batch.welded().positions) == 9
    batch.colors = batch.colors.copy()
    batch.colors[1, 2] = 0.5  # corner (1, 0) of the first quad, shared with the second, now differs
    assert len(batch.welded().positions) == 10
