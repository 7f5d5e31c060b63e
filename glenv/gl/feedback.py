"""Feedback and the render modes: glRenderMode, glFeedbackBuffer, glPassThrough (Mesa's feedback.c).

In GL_SELECT and GL_FEEDBACK nothing is drawn: the renderer hands each batch to the mode's sink
(ctx.render_sink), which runs it through the pipeline Mesa's state tracker uses for these modes
(st_cb_feedback.c on gallium's draw module) on the CPU: the vertex stage itself by transform
feedback (Renderer.vertex_outputs: lighting, texgen, texture matrix), then in float32 as draw
does: primitives split as draw_decompose splits them, clipping against the view volume and the
enabled user planes (draw_pipe_clip.c, its vertex order and its interpolation), the viewport,
culling, two-sided colour, polygon mode (draw_pipe_unfilled.c). Selection (select.py) turns the
surviving primitives' window depths into hit records; feedback writes tokens and vertices.
"""
from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..errors import GLError
from ..geometry import LINES, POINTS, TRIANGLES
from ..state import MAX_CLIP_PLANES
from ._entry import _Silenced, _entry, _fail, _outside_begin, _recorded

np = lazy_numpy(__name__)


# Mesa's draw module: the view-volume planes in clip space, in its clip-mask bit order
_VIEW_PLANES = ((-1, 0, 0, 1), (1, 0, 0, 1), (0, -1, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (0, 0, -1, 1))

# glFeedbackBuffer type -> (window coordinates per vertex, colour, texture coordinates)
FEEDBACK_TYPES = {E.GL_2D: (2, False, False), E.GL_3D: (3, False, False), E.GL_3D_COLOR: (3, True, False),
                  E.GL_3D_COLOR_TEXTURE: (3, True, True), E.GL_4D_COLOR_TEXTURE: (4, True, True)}


class Vertex:
    """One vertex of a parsed feedback buffer, as PyOpenGL's OpenGL.GL.feedback.Vertex."""

    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self):
        return f"Vertex({self.vertex!r}, {self.color!r}, {self.texture!r})"


def parse_feedback(buffer, count, feedback_type):
    """The first `count` values of a feedback buffer as PyOpenGL's glRenderMode returns them: a list
    of (token, Vertex...) tuples, (GL_PASS_THROUGH_TOKEN, value), (GL_POLYGON_TOKEN, Vertex...)."""
    size, color, texture = FEEDBACK_TYPES[feedback_type]
    width = size + 4 * color + 4 * texture
    values = np.asarray(buffer)[:count]

    def vertex(at):
        v = values[at:at + width]
        return Vertex(v[:size], v[size:size + 4] if color else None, v[size + 4:size + 8] if texture else None)

    out, at = [], 0
    singles = (E.GL_POINT_TOKEN, E.GL_BITMAP_TOKEN, E.GL_DRAW_PIXEL_TOKEN, E.GL_COPY_PIXEL_TOKEN)
    while at < count:
        token = int(values[at])
        at += 1
        if token in singles:
            out.append((token, vertex(at)))
            at += width
        elif token in (E.GL_LINE_TOKEN, E.GL_LINE_RESET_TOKEN):
            out.append((token, vertex(at), vertex(at + width)))
            at += 2 * width
        elif token == E.GL_PASS_THROUGH_TOKEN:
            out.append((token, values[at]))
            at += 1
        elif token == E.GL_POLYGON_TOKEN:
            n = int(values[at])
            out.append((token, *(vertex(at + 1 + k * width) for k in range(n))))
            at += 1 + n * width
        else:
            raise ValueError(f"unrecognised token {token!r} in the feedback buffer")
    return out


def _client_view(buffer, dtype):
    """A writable numpy view of a client buffer (numpy array or ctypes array)."""
    if isinstance(buffer, np.ndarray):
        return buffer.reshape(-1).view(dtype) if buffer.dtype.itemsize == np.dtype(dtype).itemsize else buffer
    return np.ctypeslib.as_array(buffer).reshape(-1).view(dtype)


# -- the pipeline ---------------------------------------------------------------------------

class _Vertices:
    """Per-vertex float32 rows (clip position, front colour, back colour, texcoord 0) and user clip
    distances; clipping appends interpolated vertices (the arrays grow by doubling)."""

    def __init__(self, clip, color, back, texcoord, distances):
        self.count = len(clip)
        self._rows = np.empty((max(2 * self.count, 16), 16), np.float32)
        self._rows[:self.count] = np.concatenate([clip, color, back, texcoord], axis=1)
        self._distances = np.empty((len(self._rows), distances.shape[1]), np.float32)
        self._distances[:self.count] = distances
        self.edgeflag = [True] * self.count

    def table(self):
        return self._rows[:self.count], self._distances[:self.count]

    def interpolate(self, rows, distances, t, out, inside, edgeflag):
        """Mesa's interp(): out + t * (in - out) for every attribute (float32)."""
        if self.count == len(self._rows):
            self._rows = np.concatenate([self._rows, np.empty_like(self._rows)])
            self._distances = np.concatenate([self._distances, np.empty_like(self._distances)])
        t = np.float32(t)
        self._rows[self.count] = rows[out] + t * (rows[inside] - rows[out])
        self._distances[self.count] = distances[out] + t * (distances[inside] - distances[out])
        self.edgeflag.append(edgeflag)
        self.count += 1
        return self.count - 1

    def copy_colours(self, index, source):
        """copy_flat: GL_FLAT's provoking colours onto a clipped line end."""
        self._rows[index, 4:12] = self._rows[source, 4:12]


def _clip_distance(rows, distances, vertex, plane):
    if plane < 6:
        p = rows[vertex, :4]
        v = _VIEW_PLANES[plane]
        return np.float32(np.float32(p[0] * v[0] + p[1] * v[1]) + np.float32(p[2] * v[2] + p[3] * v[3]))
    return distances[vertex, plane - 6]


def _clip_polygon(verts, tri, edges, mask):
    """draw_pipe_clip.c's do_clip_tri: the triangle's polygon after every plane in `mask`, as vertex
    indices (new vertices appended to `verts`) and per vertex whether its edge is real."""
    inlist, inedges = list(tri), list(edges)
    for plane in range(6 + MAX_CLIP_PLANES):
        if not mask >> plane & 1 or len(inlist) < 3:
            continue
        rows, distances = verts.table()
        outlist, outedges = [], []
        prev, edge_prev = inlist[0], inedges[0]
        dp_prev = _clip_distance(rows, distances, prev, plane)
        if not np.isfinite(dp_prev):
            return [], []
        for vert, edge in zip(inlist[1:] + inlist[:1], inedges[1:] + inedges[:1]):
            dp = _clip_distance(rows, distances, vert, plane)
            if not np.isfinite(dp):
                return [], []
            if dp_prev >= 0.0:
                outedges.append(edge_prev)
                outlist.append(prev)
                different = dp < 0.0
            else:
                different = not dp < 0.0
            if different:
                denom = np.float32(dp - dp_prev)
                if dp < 0.0:  # going out: no edge along a view-volume plane, one along a user plane
                    flag = plane >= 6
                    if -dp < dp_prev:
                        new = verts.interpolate(rows, distances, dp / denom, vert, prev, flag)
                    else:
                        new = verts.interpolate(rows, distances, -dp_prev / denom, prev, vert, flag)
                    outedges.append(True if plane >= 6 else edge_prev)
                else:  # coming back in
                    if -dp_prev < dp:
                        new = verts.interpolate(rows, distances, -dp_prev / denom, prev, vert, verts.edgeflag[prev])
                    else:
                        new = verts.interpolate(rows, distances, dp / denom, vert, prev, verts.edgeflag[prev])
                    outedges.append(edge_prev)
                outlist.append(new)
            prev, edge_prev, dp_prev = vert, edge, dp
        inlist, inedges = outlist, outedges
    return inlist, inedges


def _clip_line(verts, rows, distances, a, b, masks, flat):
    """draw_pipe_clip.c's do_clip_line: the segment's ends after clipping, or None."""
    mask = int(masks[a] | masks[b])
    t0 = t1 = np.float32(0.0)
    for plane in range(6 + MAX_CLIP_PLANES):
        if not mask >> plane & 1:
            continue
        dp0, dp1 = _clip_distance(rows, distances, a, plane), _clip_distance(rows, distances, b, plane)
        if not (np.isfinite(dp0) and np.isfinite(dp1)):
            return None
        if dp1 < 0.0:
            t1 = max(t1, np.float32(dp1 / np.float32(dp1 - dp0)))
        if dp0 < 0.0:
            t0 = max(t0, np.float32(dp0 / np.float32(dp0 - dp1)))
        if t0 + t1 >= 1.0:
            return None
    ends = []
    for end, other, t in ((a, b, t0), (b, a, t1)):
        if masks[end]:
            new = verts.interpolate(rows, distances, t, end, other, True)
            if flat:  # GL_FLAT: the provoking (last) vertex's colours
                verts.copy_colours(new, b)
            ends.append(new)
        else:
            ends.append(end)
    return ends


def _mvp_clip(state, positions):
    """Clip coordinates in float32 as Mesa gets them: the float32 MVP, a multiply-add chain."""
    mvp = state.projection.top.astype(np.float32) @ state.modelview.top.astype(np.float32)
    p = positions.astype(np.float32)
    return ((p[:, 0:1] * mvp[:, 0] + p[:, 1:2] * mvp[:, 1]) + p[:, 2:3] * mvp[:, 2]) + p[:, 3:4] * mvp[:, 3]


def _window(state, rows):
    """Viewport transform of clip rows (draw's emit: x * (1/w) * scale + translate), w = clip w."""
    x, y, width, height = state.viewport
    near, far = state.depth_range
    scale = np.array([width * 0.5, height * 0.5, (far - near) * 0.5], np.float32)
    translate = np.array([x + width * 0.5, y + height * 0.5, near + (far - near) * 0.5], np.float32)
    w = rows[:, 3:4]
    oow = np.float32(1.0) / np.where(w == 0.0, np.float32(1e-30), w)
    xyz = rows[:, :3] * oow * scale + translate
    return np.concatenate([xyz, np.float32(1.0) / oow], axis=1)


def primitives(ctx, state, batch, depths_only=False):
    """The batch's primitives after clipping, culling and polygon mode, in Mesa's order:
    yields (kind, vertices, reset) with vertices as rows (window x, y, z, w, colour, texcoord 0);
    kind is POINTS, LINES or "polygon"; reset marks a polygon edge that restarts the stipple.

    depths_only (GL_SELECT): just the window depths of the surviving primitives' vertices, as one
    array; no vertex stage beyond the position, the unclipped primitives culled all at once."""
    if batch.kind not in (POINTS, LINES):
        batch = batch.split_for_pipeline()
    n = len(batch.positions)
    if depths_only:
        color = back = texcoord = np.zeros((n, 4))
    else:
        _, color, back, units = ctx.renderer.vertex_outputs(state, batch.positions, batch.normals, batch.colors,
                                                            batch.texcoords, untextured_matrix=False)
        back = color if back is None else back
        texcoord = units[0]
    clip = _mvp_clip(state, batch.positions)
    eye = batch.positions.astype(np.float64) @ np.asarray(state.modelview.top, np.float64).T
    planes = [i for i in range(MAX_CLIP_PLANES) if state.enables.get(E.GL_CLIP_PLANE0 + i)]
    distances = np.zeros((n, MAX_CLIP_PLANES))
    for i in planes:
        distances[:, i] = eye @ np.asarray(state.clip_planes[i], np.float64)
    verts = _Vertices(clip, color, back, texcoord, distances)
    rows, dists = verts.table()
    inside = np.concatenate([(rows[:, :4] @ np.array(_VIEW_PLANES, np.float32).T) < 0.0, dists < 0.0], axis=1)
    masks = (inside * (1 << np.arange(6 + MAX_CLIP_PLANES))).sum(axis=1)
    masks &= 0x3F | sum(1 << (6 + i) for i in planes)
    indices, edges = batch.indices, batch.edge_mask() if batch.kind not in (POINTS, LINES) else None
    if depths_only and (batch.kind != TRIANGLES or state.polygon_mode == (E.GL_FILL, E.GL_FILL)):
        m = masks[indices]
        simple = np.bitwise_or.reduce(m, axis=1) == 0
        window = _window(state, rows)
        kept = indices[simple]
        if batch.kind not in (POINTS, LINES) and state.enables.get(E.GL_CULL_FACE):
            kept = kept[~_culled(state, window, kept)]
        rest = ~simple & (np.bitwise_and.reduce(m, axis=1) == 0)
        out = _clip_all(batch.kind, indices[rest], None if edges is None else edges[rest], verts, masks,
                        state.shade_model == E.GL_FLAT)
        rows, _ = verts.table()
        clipped = [row[2] for _, vertices, _ in _faces(state, out, rows, _window(state, rows), verts.edgeflag)
                   for row in vertices]
        return np.concatenate([window[kept.ravel(), 2], np.asarray(clipped, np.float32)])
    out = _clip_all(batch.kind, indices, edges, verts, masks, state.shade_model == E.GL_FLAT)
    rows, _ = verts.table()
    prims = _faces(state, out, rows, _window(state, rows), verts.edgeflag)
    return np.array([row[2] for _, vertices, _ in prims for row in vertices], np.float32) if depths_only else prims


def _clip_all(kind, indices, edges, verts, masks, flat):
    """Each primitive not wholly outside, clipped where it crosses a plane (draw_pipe_clip.c)."""
    rows, dists = verts.table()
    out = []
    if kind == POINTS:
        for (a,) in indices:
            if not masks[a]:
                out.append((POINTS, [a], False))
    elif kind == LINES:
        for a, b in indices:
            if masks[a] & masks[b]:
                continue
            if masks[a] | masks[b]:
                ends = _clip_line(verts, rows, dists, a, b, masks, flat)
                if ends is not None:
                    out.append((LINES, ends, False))
            else:
                out.append((LINES, [a, b], False))
    else:
        for tri, tri_edges in zip(indices, edges):
            m = masks[tri]
            if m[0] & m[1] & m[2]:
                continue
            # RESET_STIPPLE: draw_decompose sets it on a primitive's first triangle, the one whose
            # edge v2->v0 is a real edge (TRIANGLES/STRIP/FAN: every one; QUADS: the first half)
            if not (m[0] | m[1] | m[2]):
                out.append(("polygon", list(tri), list(tri_edges), bool(tri_edges[2])))
                continue
            polygon, polygon_edges = _clip_polygon(verts, list(tri), list(tri_edges), int(m[0] | m[1] | m[2]))
            # emit_poly: a fan (v[i-1], v[i], v[0]) keeping the winding; the first one resets
            for i in range(2, len(polygon)):
                flags = [polygon_edges[i - 1], polygon_edges[i] if i == len(polygon) - 1 else False,
                         polygon_edges[0] if i == 2 else False]
                out.append(("polygon", [polygon[i - 1], polygon[i], polygon[0]], flags, i == 2))
    return out


def _determinant(window, tris):
    """draw_pipe_cull.c's determinant of window-space triangles, in float32; > 0 is CCW (y up)."""
    a, b, c = (window[tris[:, i]] for i in range(3))
    return (a[:, 0] - c[:, 0]) * (b[:, 1] - c[:, 1]) - (a[:, 1] - c[:, 1]) * (b[:, 0] - c[:, 0])


def _culled(state, window, tris):
    """Which triangles GL_CULL_FACE discards (zero-area ones too, as the cull stage does)."""
    det = _determinant(window, tris)
    front = (det > 0.0) == (state.front_face == E.GL_CCW)
    mode = state.cull_face_mode
    return (det == 0.0) | (mode == E.GL_FRONT_AND_BACK) | ((mode == E.GL_FRONT) == front)


def _faces(state, prims, rows, window, edgeflag):
    """Cull, two-sided colour and polygon mode (draw's cull, twoside and unfilled stages)."""
    two_side = bool(state.enables.get(E.GL_LIGHTING)) and state.light_model_two_side
    front_rows = np.concatenate([window, rows[:, 4:8], rows[:, 12:16]], axis=1)
    back_rows = np.concatenate([window, rows[:, 8:12], rows[:, 12:16]], axis=1) if two_side else front_rows
    polygons = [prim for prim in prims if prim[0] == "polygon"]
    if polygons:  # every triangle's facing and culling at once
        tris = np.array([prim[1] for prim in polygons]).reshape(-1, 3)
        fronts = iter(((_determinant(window, tris) > 0.0) == (state.front_face == E.GL_CCW)).tolist())
        culled = iter((_culled(state, window, tris) if state.enables.get(E.GL_CULL_FACE)
                       else np.zeros(len(tris), bool)).tolist())
    for prim in prims:
        kind, indices = prim[0], prim[1]
        if kind != "polygon":
            yield kind, [front_rows[i] for i in indices], False
            continue
        _, tri, flags, reset = prim
        front = next(fronts)
        if next(culled):
            continue
        out = front_rows if front else back_rows
        mode = state.polygon_mode[0 if front else 1]
        if mode == E.GL_FILL:
            yield "polygon", [out[i] for i in tri], False
        elif mode == E.GL_LINE:
            for edge in (2, 0, 1):  # draw_pipe_unfilled.c: v2->v0, v0->v1, v1->v2
                start, end = tri[edge], tri[(edge + 1) % 3]
                if flags[edge] and edgeflag[start]:
                    yield LINES, [out[start], out[end]], reset
                    reset = False
        else:
            for edge in range(3):
                if flags[edge] and edgeflag[tri[edge]]:
                    yield POINTS, [out[tri[edge]]], False


# -- the sinks ------------------------------------------------------------------------------

class Feedback:
    """GL_FEEDBACK: glFeedbackBuffer's buffer and the values written (Mesa's gl_feedback)."""

    def __init__(self):
        self.type = E.GL_2D
        self.size = 0
        self.buffer = None
        self.count = 0

    def token(self, value):
        self.extend([value])

    def extend(self, values):
        """Write values at the count, as far as the buffer reaches; the count goes on (overflow)."""
        room = max(min(len(values), self.size - self.count), 0)
        if room:
            self.buffer[self.count:self.count + room] = values[:room]
        self.count += len(values)

    def _layout(self):
        """The columns of a pipeline vertex row (x y z w, rgba, strq) that this type writes."""
        size, color, texture = FEEDBACK_TYPES[self.type]
        return list(range(size)) + ([4, 5, 6, 7] if color else []) + ([8, 9, 10, 11] if texture else [])

    def vertex(self, row):
        """_mesa_feedback_vertex: window x, y (z, w), colour, texcoord as the type asks."""
        self.extend(np.asarray(row)[self._layout()].tolist())

    def draw(self, state, batch):
        columns = self._layout()
        values = []
        for kind, vertices, reset in primitives(current(), state, batch):
            if kind == POINTS:
                values.append(E.GL_POINT_TOKEN)
            elif kind == LINES:
                values.append(E.GL_LINE_RESET_TOKEN if reset else E.GL_LINE_TOKEN)
            else:
                values += [E.GL_POLYGON_TOKEN, len(vertices)]
            for row in vertices:
                values += row[columns].tolist()
        self.extend(values)

    def pixels(self, state, token):
        """glBitmap / glDrawPixels / glCopyPixels: their token and the raster position."""
        raster = state.raster
        self.token(token)
        self.vertex(np.array(raster.window + (raster.clip_w,) + tuple(raster.color) + tuple(raster.texcoords[0]),
                             np.float32))

    def raster_position(self, state):
        pass  # a hit in GL_SELECT only


SINKS = {E.GL_FEEDBACK: Feedback}  # render mode -> its sink's class (select.py adds GL_SELECT's)


def render_modes(ctx):
    """The context's selection and feedback state (made on first use): mode -> sink, and "mode"."""
    if ctx.render_modes is None:
        ctx.render_modes = {mode: sink() for mode, sink in SINKS.items()}
        ctx.render_modes["mode"] = E.GL_RENDER
    return ctx.render_modes


@_entry
def glRenderMode(mode):
    """Mesa's _mesa_RenderMode: the value count (GL_FEEDBACK) or hit count (GL_SELECT) of the mode
    left, returned as PyOpenGL's wrapper returns it: 0 from GL_RENDER, the parsed hit records or
    feedback values otherwise, GLError(GL_STACK_OVERFLOW) when the buffer overflowed."""
    ctx = current()
    _outside_begin(ctx, "glRenderMode")
    mode = int(mode)
    if mode not in (E.GL_RENDER, E.GL_SELECT, E.GL_FEEDBACK):
        # checked before the old mode's results are taken (Mesa takes them first, then fails)
        _fail(E.GL_INVALID_ENUM, "glRenderMode", f"{mode:#x} is not GL_RENDER, GL_SELECT or GL_FEEDBACK")
    modes = render_modes(ctx)
    old = modes["mode"]
    selection, feedback = modes[E.GL_SELECT], modes[E.GL_FEEDBACK]
    if old == E.GL_SELECT:
        result = selection.finish()
        records = selection.records(result)
    elif old == E.GL_FEEDBACK:
        result = -1 if feedback.count > feedback.size else feedback.count
        records = parse_feedback(feedback.buffer, result, feedback.type) if result >= 0 else None
        feedback.count = 0
    modes["mode"] = mode
    ctx.render_sink = modes.get(mode)  # None: GL_RENDER draws
    if mode != E.GL_RENDER and modes[mode].size == 0:
        try:  # Mesa sets the mode anyway, then reports the missing buffer
            _fail(E.GL_INVALID_OPERATION, "glRenderMode",
                  f"{'glSelectBuffer' if mode == E.GL_SELECT else 'glFeedbackBuffer'} has not given a buffer")
        except _Silenced:
            pass  # glGetError mode: the error is kept and the old mode's result still returned
    if old == E.GL_RENDER:
        return 0
    if result < 0:
        which = "glSelectBuffer" if old == E.GL_SELECT else "glFeedbackBuffer"
        raise GLError(E.GL_STACK_OVERFLOW, "glRenderMode", f"{which} too small to hold selection results")
    return records


@_entry
def glFeedbackBuffer(size, type, buffer=None):
    """Mesa's _mesa_FeedbackBuffer; returns the buffer (a new float32 array of `size` by default),
    as PyOpenGL's glFeedbackBuffer does."""
    ctx = current()
    _outside_begin(ctx, "glFeedbackBuffer")
    modes = render_modes(ctx)
    size, type = int(size), int(type)
    if modes["mode"] == E.GL_FEEDBACK:
        _fail(E.GL_INVALID_OPERATION, "glFeedbackBuffer", "called in GL_FEEDBACK mode")
    if size < 0:
        _fail(E.GL_INVALID_VALUE, "glFeedbackBuffer", "negative size")
    if type not in FEEDBACK_TYPES:
        _fail(E.GL_INVALID_ENUM, "glFeedbackBuffer", f"{type:#x} is not a feedback type")
    if buffer is None:
        buffer = np.zeros(size, np.float32)
    feedback = modes[E.GL_FEEDBACK]
    feedback.type, feedback.size, feedback.count = type, size, 0
    feedback.buffer = _client_view(buffer, np.float32)
    return buffer


@_recorded
def glPassThrough(ctx, token):
    modes = ctx.render_modes
    if modes is not None and modes["mode"] == E.GL_FEEDBACK:
        modes[E.GL_FEEDBACK].token(E.GL_PASS_THROUGH_TOKEN)
        modes[E.GL_FEEDBACK].token(float(token))


def render_mode(ctx):
    return E.GL_RENDER if ctx.render_modes is None else ctx.render_modes["mode"]


# glGet of the render-mode state (query.py adds these)
QUERIES = {
    E.GL_RENDER_MODE: lambda ctx, state: (render_mode(ctx),),
    E.GL_FEEDBACK_BUFFER_SIZE: lambda ctx, state: (render_modes(ctx)[E.GL_FEEDBACK].size,),
    E.GL_FEEDBACK_BUFFER_TYPE: lambda ctx, state: (render_modes(ctx)[E.GL_FEEDBACK].type,),
}

__all__ = ["glFeedbackBuffer", "glPassThrough", "glRenderMode"]
