"""Vertex batches: what one glBegin/glEnd, glDrawArrays or display list draws.

Every GL primitive is decomposed into triangles, lines or points exactly as Mesa does it
here (QUADS → (v0,v1,v2),(v0,v2,v3); POLYGON → a fan from v0), with the provoking vertex of
each source primitive kept for GL_FLAT. Vertex data lives in float32 arrays; GPU buffers are
made once per batch by the renderer and cached on it.
"""

from . import enums as E
from ._lazy import lazy_numpy

np = lazy_numpy(__name__)

TRIANGLES, LINES, POINTS = "triangles", "lines", "points"


def _strip_triangles(n):
    i = np.arange(max(n - 2, 0))
    even = (i % 2) == 0
    a = np.where(even, i, i + 1)
    b = np.where(even, i + 1, i)
    return np.stack([a, b, i + 2], axis=1), i + 2


def _fan_triangles(n):
    i = np.arange(max(n - 2, 0))
    return np.stack([np.zeros_like(i), i + 1, i + 2], axis=1), i + 2


def _quad_triangles(n):
    q = np.arange(n // 4) * 4
    tris = np.stack([np.stack([q, q + 1, q + 2], 1), np.stack([q, q + 2, q + 3], 1)], 1).reshape(-1, 3)
    return tris, np.repeat(q + 3, 2)


def _indexed_quad_triangles(n):
    # glDrawElements(GL_QUADS) on Mesa goes through gallium's u_indices, which splits each quad
    # along the other diagonal: (v0,v1,v3),(v1,v2,v3); the flat colour is still v3's
    q = np.arange(n // 4) * 4
    tris = np.stack([np.stack([q, q + 1, q + 3], 1), np.stack([q + 1, q + 2, q + 3], 1)], 1).reshape(-1, 3)
    return tris, np.repeat(q + 3, 2)


def _quad_strip_triangles(n):
    # quad k is (2k, 2k+1, 2k+3, 2k+2) in ring order; its provoking vertex is 2k+3
    k = np.arange(max(n // 2 - 1, 0)) * 2
    tris = np.stack([np.stack([k, k + 1, k + 3], 1), np.stack([k, k + 3, k + 2], 1)], 1).reshape(-1, 3)
    return tris, np.repeat(k + 3, 2)


def _polygon_triangles(n):
    tris, _ = _fan_triangles(n)
    return tris, np.zeros(len(tris), dtype=np.int64)  # POLYGON's flat colour is its first vertex


def decompose(mode, n, indexed=False):
    """(kind, index array of shape (primitives, vertices per primitive), provoking vertex per primitive).

    `indexed`: the vertices come from glDrawElements (Mesa splits QUADS differently there).
    """
    if mode == E.GL_POINTS:
        i = np.arange(n)
        return POINTS, i[:, None], i
    if mode == E.GL_LINES:
        i = np.arange(n // 2) * 2
        return LINES, np.stack([i, i + 1], 1), i + 1
    if mode in (E.GL_LINE_STRIP, E.GL_LINE_LOOP):
        i = np.arange(max(n - 1, 0))
        segments = np.stack([i, i + 1], 1)
        if mode == E.GL_LINE_LOOP and n >= 2:
            segments = np.vstack([segments, [[n - 1, 0]]])
        return LINES, segments, segments[:, 1]
    if mode == E.GL_TRIANGLES:
        i = np.arange(n // 3) * 3
        return TRIANGLES, np.stack([i, i + 1, i + 2], 1), i + 2
    builders = {
        E.GL_TRIANGLE_STRIP: _strip_triangles,
        E.GL_TRIANGLE_FAN: _fan_triangles,
        E.GL_QUADS: _quad_triangles,
        E.GL_QUAD_STRIP: _quad_strip_triangles,
        E.GL_POLYGON: _polygon_triangles,
    }
    if indexed and mode == E.GL_QUADS:
        tris, provoking = _indexed_quad_triangles(n)
    else:
        tris, provoking = builders[mode](n)
    return TRIANGLES, tris.reshape(-1, 3), provoking


def pipeline_decomposition(mode, n, indexed=False):
    """(triangles, edge flags) as Mesa's draw pipeline splits the primitive, or None where that is
    the decomposition `decompose` already gives. Mesa hands QUADS, QUAD_STRIP and POLYGON to its
    draw module whole when a pipeline stage is needed (renderer._needs_draw_pipeline: unfilled
    modes, polygon stipple; renderer._clips: a vertex to clip), which splits them as draw_decompose_tmp.h does with the last vertex provoking; the
    provoking vertices stay those of `decompose`."""
    if mode == E.GL_QUADS and not indexed:
        tris, _ = _indexed_quad_triangles(n)
        return tris, edge_flags(mode, n, indexed=True)
    if mode == E.GL_QUAD_STRIP:
        k = np.arange(max(n // 2 - 1, 0)) * 2
        tris = np.stack([np.stack([k + 2, k, k + 3], 1), np.stack([k, k + 1, k + 3], 1)], 1).reshape(-1, 3)
        return tris, np.tile(np.array([[1, 0, 1], [1, 1, 0]], dtype=bool), (len(k), 1))
    if mode == E.GL_POLYGON:
        i = np.arange(max(n - 2, 0))
        tris = np.stack([i + 1, i + 2, np.zeros_like(i)], axis=1)
        flags = np.zeros((len(i), 3), dtype=bool)
        flags[:, 0] = True
        if len(i):
            flags[0, 2] = flags[-1, 1] = True
        return tris, flags
    return None


def edge_flags(mode, n, indexed=False):
    """Which edges (v0-v1, v1-v2, v2-v0) of each decomposed triangle are edges of the GL primitive.

    glPolygonMode(GL_LINE) draws only those: a quad's or polygon's diagonals are not edges.
    None means every edge is (triangles, strips, fans).
    """
    if mode == E.GL_QUADS:
        pattern = [[1, 0, 1], [1, 1, 0]] if indexed else [[1, 1, 0], [0, 1, 1]]
        return np.tile(np.array(pattern, dtype=bool), (n // 4, 1))
    if mode == E.GL_QUAD_STRIP:
        return np.tile(np.array([[1, 1, 0], [0, 1, 1]], dtype=bool), (max(n // 2 - 1, 0), 1))
    if mode == E.GL_POLYGON:
        count = max(n - 2, 0)
        flags = np.zeros((count, 3), dtype=bool)
        flags[:, 1] = True
        if count:
            flags[0, 0] = flags[-1, 2] = True
        return flags
    return None


class Batch:
    """Vertices (positions (n,4), normals (n,3), colors (n,4), texcoords (units, n, 4)) and primitives.

    `indices` is (primitives, k) with k = 3, 2 or 1; `provoking` names each primitive's
    provoking vertex. `gpu` caches the renderer's buffers per shading variant.
    """

    __slots__ = ("kind", "positions", "normals", "colors", "texcoords", "indices", "provoking", "gpu",
                 "edges", "pipeline_split", "_pipeline_batch", "attribs", "__weakref__")

    def __init__(self, kind, positions, normals, colors, texcoords, indices, provoking, edges=None,
                 pipeline_split=None, attribs=None):
        self.kind = kind
        self.positions = np.ascontiguousarray(positions, dtype=np.float32)
        self.normals = np.ascontiguousarray(normals, dtype=np.float32)
        # colours and texcoords may be broadcast views (one value for all vertices): read-only
        self.colors = np.asarray(colors, dtype=np.float32)
        self.texcoords = np.asarray(texcoords, dtype=np.float32)
        self.indices = np.ascontiguousarray(indices, dtype=np.int32)
        self.provoking = np.ascontiguousarray(provoking, dtype=np.int32)
        self.edges = edges  # (triangles, 3) bool from edge_flags, or None: every edge is real
        # (triangles, edges) where Mesa's draw pipeline splits otherwise (pipeline_decomposition)
        self.pipeline_split = pipeline_split
        self._pipeline_batch = None
        # GLSL generic vertex attributes with per-vertex values: index -> (n, 4) float32
        self.attribs = {i: np.ascontiguousarray(a, dtype=np.float32) for i, a in (attribs or {}).items()}
        self.gpu = {}

    @classmethod
    def from_primitive(cls, mode, positions, normals, colors, texcoords, indexed=False):
        kind, indices, provoking = decompose(mode, len(positions), indexed)
        edges = edge_flags(mode, len(positions), indexed) if kind == TRIANGLES else None
        split = pipeline_decomposition(mode, len(positions), indexed) if kind == TRIANGLES else None
        return cls(kind, positions, normals, colors, texcoords, indices, provoking, edges, split)

    def split_for_pipeline(self):
        """This batch as Mesa's draw pipeline splits it (made once, released with this one)."""
        if self.pipeline_split is None:
            return self
        if self._pipeline_batch is None:
            indices, edges = self.pipeline_split
            self._pipeline_batch = Batch(self.kind, self.positions, self.normals, self.colors, self.texcoords,
                                         indices, self.provoking, edges, attribs=self.attribs)
        return self._pipeline_batch

    def _pipeline_parts(self):
        return self.pipeline_split or (self.indices, self.edge_mask())

    @property
    def empty(self):
        return len(self.indices) == 0

    def can_merge(self, other):
        return (self.kind == other.kind and self.texcoords.shape[0] == other.texcoords.shape[0]
                and self.attribs.keys() == other.attribs.keys())

    def merged(self, other):
        """One batch drawing self then other (display lists merge consecutive draws)."""
        offset = len(self.positions)
        return Batch(self.kind,
                     np.concatenate([self.positions, other.positions]),
                     np.concatenate([self.normals, other.normals]),
                     np.concatenate([self.colors, other.colors]),
                     np.concatenate([self.texcoords, other.texcoords], axis=1),
                     np.concatenate([self.indices, other.indices + offset]),
                     np.concatenate([self.provoking, other.provoking + offset]),
                     None if self.edges is None and other.edges is None else
                     np.concatenate([self.edge_mask(), other.edge_mask()]),
                     _joined_splits([self, other], [0, offset]),
                     {i: np.concatenate([a, other.attribs[i]]) for i, a in self.attribs.items()})

    @classmethod
    def concatenate(cls, batches):
        """One batch drawing `batches` in order (all of one kind and texture-unit count)."""
        if len(batches) == 1:
            return batches[0]
        offsets = np.cumsum([0] + [len(b.positions) for b in batches[:-1]])
        edges = None
        if any(b.edges is not None for b in batches):
            edges = np.concatenate([b.edge_mask() for b in batches])
        return cls(batches[0].kind,
                   np.concatenate([b.positions for b in batches]),
                   np.concatenate([b.normals for b in batches]),
                   np.concatenate([b.colors for b in batches]),
                   np.concatenate([b.texcoords for b in batches], axis=1),
                   np.concatenate([b.indices + o for b, o in zip(batches, offsets)]),
                   np.concatenate([b.provoking + o for b, o in zip(batches, offsets)]),
                   edges, _joined_splits(batches, offsets),
                   {i: np.concatenate([b.attribs[i] for b in batches]) for i in batches[0].attribs})

    def welded(self):
        """The same primitives with identical vertices stored once (a display list's meshes
        arrive de-indexed; welding them saves the vertex stage up to 6x on a grid mesh)."""
        n = len(self.positions)
        if n == 0 or self.attribs:
            return self
        rows = np.concatenate([self.positions, self.normals, self.colors,
                               self.texcoords.transpose(1, 0, 2).reshape(n, -1)], axis=1)
        rows = np.ascontiguousarray(rows, dtype=np.float32)
        keys = rows.view(np.dtype((np.void, rows.itemsize * rows.shape[1]))).ravel()  # bytes: NaN == NaN
        _, first, remap = np.unique(keys, return_index=True, return_inverse=True)
        if len(first) == n:
            return self
        remap = remap.ravel().astype(np.int32)
        split = None if self.pipeline_split is None else (remap[self.pipeline_split[0]], self.pipeline_split[1])
        return Batch(self.kind, self.positions[first], self.normals[first], self.colors[first],
                     self.texcoords[:, first], remap[self.indices], remap[self.provoking], self.edges, split)

    def edge_mask(self):
        return self.edges if self.edges is not None else np.ones(self.indices.shape, dtype=bool)

    def unfilled(self, modes):
        """glPolygonMode for a triangle batch: `modes` (GL_FILL / GL_LINE / GL_POINT, or 0 = culled)
        per triangle → the batches to draw instead (filled triangles, edge lines, vertex points)."""
        out = []
        edges = self.edge_mask()
        for mode in (E.GL_FILL, E.GL_LINE, E.GL_POINT):
            chosen = modes == mode
            if not chosen.any():
                continue
            tris, provoking = self.indices[chosen], self.provoking[chosen]
            if mode == E.GL_FILL:
                kind, indices, prov = TRIANGLES, tris, provoking
            elif mode == E.GL_LINE:
                # per triangle the edges v2->v0, v0->v1, v1->v2: the order of Mesa's unfilled
                # stage (draw_pipe_unfilled.c), so that depth ties between edges resolve alike
                order = [2, 0, 1]
                pairs = np.stack([tris, np.roll(tris, -1, axis=1)], axis=2)[:, order]  # (t, 3, 2)
                keep = edges[chosen][:, order]
                kind, indices = LINES, pairs[keep]
                prov = np.broadcast_to(provoking[:, None], keep.shape)[keep]
            else:
                # Mesa's unfilled stage draws vertex j where edge j (v_j -> v_j+1) is a real edge
                keep = edges[chosen]
                kind, indices = POINTS, tris[keep][:, None]
                prov = np.broadcast_to(provoking[:, None], keep.shape)[keep]
            out.append(Batch(kind, self.positions, self.normals, self.colors, self.texcoords, indices, prov,
                             attribs=self.attribs))
        return out

    def release(self):
        for gpu in self.gpu.values():
            gpu.release()
        self.gpu.clear()
        if self._pipeline_batch is not None:
            self._pipeline_batch.release()


def _joined_splits(batches, offsets):
    if all(b.pipeline_split is None for b in batches):
        return None
    parts = [b._pipeline_parts() for b in batches]
    return (np.concatenate([indices + o for (indices, _), o in zip(parts, offsets)]),
            np.concatenate([edges for _, edges in parts]))


class Immediate:
    """glBegin … glEnd accumulation, kept cheap per call: positions and normals go into flat
    float lists; colours and texture coordinates, which rarely change per vertex, as runs of
    (first vertex, value) started whenever the current value object changes.
    """

    __slots__ = ("mode", "vertices", "normals", "color_runs", "texcoord_runs", "color", "texcoords",
                 "material_runs", "attrib_runs")

    def __init__(self, mode):
        self.mode = mode
        self.vertices = []  # x, y, z, w per vertex (empty: nothing to draw)
        self.normals = []  # nx, ny, nz per vertex
        self.color_runs = []
        self.texcoord_runs = []
        self.color = self.texcoords = None  # the value objects of the current runs
        self.material_runs = None  # glMaterial inside: [(first vertex, (front, back))], see gl/immediate.py
        self.attrib_runs = None  # glVertexAttrib inside glBegin/glEnd: index -> runs

    def set_attrib(self, index, previous, value):
        """glVertexAttrib(index ≥ 1) between glBegin and glEnd: `value` from the next vertex on,
        `previous` (the current value at glBegin) before it."""
        runs = self.attrib_runs = self.attrib_runs or {}
        first = len(self.vertices) // 4
        runs.setdefault(index, [(0, previous)]).append((first, value))

    def add(self, state, x, y, z, w):
        """One vertex with the current attributes (glVertex's slow path; gl/immediate.py inlines this)."""
        self.vertices.extend((x, y, z, w))
        self.normals.extend(state.normal)
        if state.color is not self.color:
            self.color = state.color
            self.color_runs.append((len(self.normals) // 3 - 1, state.color))
        if state.texcoords is not self.texcoords:
            self.texcoords = state.texcoords
            self.texcoord_runs.append((len(self.normals) // 3 - 1, tuple(state.texcoords)))

    def to_batch(self, units):
        n = len(self.vertices) // 4
        try:
            positions = np.array(self.vertices, dtype=np.float32).reshape(n, 4)
            normals = np.array(self.normals, dtype=np.float32).reshape(n, 3)
        except (TypeError, ValueError) as exc:
            raise TypeError(f"glVertex/glNormal: coordinates must be numbers ({exc})") from None
        colors = _expand_runs(self.color_runs, n, lambda value: value)
        texcoords = _expand_runs(self.texcoord_runs, n, lambda value: value[:units])
        batch = Batch.from_primitive(self.mode, positions, normals, colors, texcoords.transpose(1, 0, 2))
        if self.attrib_runs:
            batch.attribs = {i: np.ascontiguousarray(_expand_runs(runs, n, lambda value: value), dtype=np.float32)
                             for i, runs in self.attrib_runs.items()}
        return batch


def _expand_runs(runs, n, pick):
    """Per-vertex values from [(first vertex, value), ...]."""
    starts = [start for start, _ in runs] + [n]
    values = np.array([pick(value) for _, value in runs], dtype=np.float32)
    if len(runs) == 1:  # one value for every vertex: a broadcast view, no copy
        return np.broadcast_to(values[0], (n,) + values.shape[1:])
    return np.repeat(values, np.diff(starts), axis=0)
