"""Selection: glSelectBuffer and the name stack, glInitNames, glPushName, glPopName, glLoadName
(the selection half of Mesa's feedback.c).

A primitive that survives clipping and culling in GL_SELECT (feedback.primitives) sets the hit
flag and widens the hit's window-depth range with each of its vertices; glRasterPos and
glWindowPos do the same with the raster position. A name-stack change or leaving the mode writes
the pending hit record: the name count, the minimum and maximum depth as Mesa scales them
((GLuint)(4294967296.0f * z) in float32, so depth 1.0 wraps to 0 on x86-64, as it does there),
then the names.
"""

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ._entry import _entry, _fail, _outside_begin, _recorded
from .feedback import SINKS, _client_view, primitives, render_modes

np = lazy_numpy(__name__)

MAX_NAME_STACK_DEPTH = 64


class GLSelectRecord:
    """One hit record as PyOpenGL's glRenderMode returns it: near and far depth as floats
    (the record's integers / (2^32 - 1)) and the names."""

    __slots__ = ("near", "far", "names")

    def __init__(self, near, far, names):
        self.near, self.far, self.names = near / 4294967295.0, far / 4294967295.0, names

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        return getattr(self, key)

    def __repr__(self):
        return f"GLSelectRecord({self.near!r}, {self.far!r}, {self.names!r})"


def _scaled(z):
    return int(np.float32(4294967296.0) * np.float32(z)) & 0xFFFFFFFF


class Selection:
    """GL_SELECT: the buffer, the name stack and the pending hit (Mesa's gl_selection)."""

    def __init__(self):
        self.buffer = None
        self.size = 0
        self.count = 0
        self.hits = 0
        self.names = []
        self.hit, self.min_z, self.max_z = False, 1.0, 0.0

    def write(self, value):
        if self.count < self.size:
            self.buffer[self.count] = value
        self.count += 1

    def hit_at(self, z):
        z = np.float32(z)
        self.hit = True
        self.min_z, self.max_z = min(self.min_z, z), max(self.max_z, z)

    def flush(self):
        """update_hit_record: write the pending hit, if any."""
        if not self.hit:
            return
        for value in (len(self.names), _scaled(self.min_z), _scaled(self.max_z), *self.names):
            self.write(value)
        self.hit, self.min_z, self.max_z = False, 1.0, -1.0
        self.hits += 1

    def reset_names(self):
        self.names = []
        self.hit, self.min_z, self.max_z = False, 1.0, 0.0

    def finish(self):
        """Leaving GL_SELECT: the hit count, or -1 when the buffer overflowed."""
        self.flush()
        result = -1 if self.count > self.size else self.hits
        self.count = self.hits = 0
        self.reset_names()
        return result

    def records(self, result):
        values = [int(v) for v in np.asarray(self.buffer)[:self.size]] if result > 0 else []
        out, at = [], 0
        for _ in range(max(result, 0)):
            count = values[at]
            out.append(GLSelectRecord(values[at + 1], values[at + 2], values[at + 3:at + 3 + count]))
            at += 3 + count
        return out

    def draw(self, state, batch):
        depths = primitives(current(), state, batch, depths_only=True)
        if len(depths):
            self.hit_at(depths.min())
            self.hit_at(depths.max())

    def pixels(self, state, token):
        pass  # GL says: nothing (the raster position made its hit when it was set)

    def raster_position(self, state):
        self.hit_at(state.raster.window[2])


SINKS[E.GL_SELECT] = Selection


def _selecting(ctx):
    return ctx.render_modes is not None and ctx.render_modes["mode"] == E.GL_SELECT


@_entry
def glSelectBuffer(size, buffer=None):
    """Mesa's _mesa_SelectBuffer; returns the buffer (a new uint32 array of `size` by default), as
    PyOpenGL's glSelectBuffer does."""
    ctx = current()
    _outside_begin(ctx, "glSelectBuffer")
    size = int(size)
    if size < 0:
        _fail(E.GL_INVALID_VALUE, "glSelectBuffer", "negative size")
    if _selecting(ctx):
        _fail(E.GL_INVALID_OPERATION, "glSelectBuffer", "called in GL_SELECT mode")
    if buffer is None:
        buffer = np.zeros(size, np.uint32)
    selection = render_modes(ctx)[E.GL_SELECT]
    selection.buffer, selection.size, selection.count = _client_view(buffer, np.uint32), size, 0
    selection.hit, selection.min_z, selection.max_z = False, 1.0, 0.0
    return buffer


# Outside GL_SELECT the name-stack commands are ignored (GL 1.x §5.2), errors included.
@_recorded
def glInitNames(ctx):
    if _selecting(ctx):
        selection = ctx.render_modes[E.GL_SELECT]
        selection.flush()
        selection.reset_names()


@_recorded
def glLoadName(ctx, name):
    if not _selecting(ctx):
        return
    selection = ctx.render_modes[E.GL_SELECT]
    if not selection.names:
        _fail(E.GL_INVALID_OPERATION, "glLoadName", "the name stack is empty")
    selection.flush()
    selection.names[-1] = int(name) & 0xFFFFFFFF


@_recorded
def glPushName(ctx, name):
    if not _selecting(ctx):
        return
    selection = ctx.render_modes[E.GL_SELECT]
    if len(selection.names) >= MAX_NAME_STACK_DEPTH:
        _fail(E.GL_STACK_OVERFLOW, "glPushName", f"the name stack holds {MAX_NAME_STACK_DEPTH} names")
    selection.flush()
    selection.names.append(int(name) & 0xFFFFFFFF)


@_recorded
def glPopName(ctx):
    if not _selecting(ctx):
        return
    selection = ctx.render_modes[E.GL_SELECT]
    if not selection.names:
        _fail(E.GL_STACK_UNDERFLOW, "glPopName", "the name stack is empty")
    selection.flush()
    selection.names.pop()


QUERIES = {
    E.GL_NAME_STACK_DEPTH: lambda ctx, state: (len(render_modes(ctx)[E.GL_SELECT].names),),
    E.GL_MAX_NAME_STACK_DEPTH: lambda ctx, state: (MAX_NAME_STACK_DEPTH,),
    E.GL_SELECTION_BUFFER_SIZE: lambda ctx, state: (render_modes(ctx)[E.GL_SELECT].size,),
}

__all__ = ["GLSelectRecord", "glInitNames", "glLoadName", "glPopName", "glPushName", "glSelectBuffer"]
