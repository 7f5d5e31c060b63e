"""Display lists: recorded commands and merged vertex batches, replayed by glCallList.

While a list compiles, the context's current vertex attributes are a shadow that starts
"inherited" (NaN): attributes a list never sets come from the current state each time the
list runs, as in GL. Geometry is uploaded once per list (per shading variant).
"""
import math

from . import enums as E
from ._lazy import lazy_numpy
from .geometry import Batch

np = lazy_numpy(__name__)

INHERIT_COLOR = (float("nan"),) * 4
INHERIT_NORMAL = (float("nan"),) * 3
INHERIT_TEXCOORD = (float("nan"),) * 4


class DrawOp:
    """A recorded batch; attributes still NaN are filled from the state when it runs.

    Consecutive draws merge into one op; their batches are concatenated once, when the op is
    first drawn (merging one glBegin/glEnd at a time would copy the growing arrays each time).
    """

    __slots__ = ("parts", "_batch", "inherit", "filled")

    def __init__(self, batch, parts=None, inherit=None):
        self.parts = parts or [batch]
        self._batch = batch
        self.inherit = inherit or {
            "normals": bool(np.isnan(batch.normals).any()),
            "colors": bool(np.isnan(batch.colors).any()),
            "texcoords": bool(np.isnan(batch.texcoords).any()),
        }
        self.filled = {}

    @property
    def batch(self):
        if self._batch is None:
            self._batch = Batch.concatenate(self.parts).welded()  # compiled once: worth welding
            for part in self.parts:
                part.release()
            self.parts = [self._batch]
        return self._batch

    def batch_for(self, state):
        if not any(self.inherit.values()):
            return self.batch
        key = (state.normal if self.inherit["normals"] else None,
               state.color if self.inherit["colors"] else None,
               tuple(state.texcoords) if self.inherit["texcoords"] else None)
        batch = self.filled.get(key)
        if batch is None:
            if len(self.filled) > 8:  # a list replayed under many colours: keep memory bounded
                self.release_filled()
            b = self.batch
            normals = np.where(np.isnan(b.normals), np.float32(state.normal), b.normals)
            colors = np.where(np.isnan(b.colors), np.float32(state.color), b.colors)
            current = np.asarray(state.texcoords, dtype=np.float32)[:b.texcoords.shape[0], None, :]
            texcoords = np.where(np.isnan(b.texcoords), current, b.texcoords)
            batch = Batch(b.kind, b.positions, normals, colors, texcoords, b.indices, b.provoking, b.edges,
                          b.pipeline_split, attribs=b.attribs)
            self.filled[key] = batch
        return batch

    def can_merge(self, other):
        return self.parts[0].can_merge(other.parts[0])

    def merged(self, other):
        inherit = {name: self.inherit[name] or other.inherit[name] for name in self.inherit}
        return DrawOp(None, self.parts + other.parts, inherit)

    def reads(self, current_args):
        """Whether this draw takes an attribute from the state that `_set_current(*current_args)` sets."""
        color, normal, texcoords = current_args
        return ((self.inherit["colors"] and not math.isnan(color[0]))
                or (self.inherit["normals"] and not math.isnan(normal[0]))
                or (self.inherit["texcoords"] and any(not math.isnan(t[0]) for t in texcoords)))

    def release_filled(self):
        for batch in self.filled.values():
            batch.release()
        self.filled.clear()

    def release(self):
        for part in self.parts:
            part.release()
        self.release_filled()


def _sets_current(op):
    return isinstance(op, tuple) and getattr(op[0], "sets_current", False)


def _combined_current(old, new):
    """Two consecutive current-attribute ops as one (the later value wins where it sets one)."""
    pick = lambda a, b: a if math.isnan(b[0]) else b  # noqa: E731
    return (pick(old[0], new[0]), pick(old[1], new[1]), tuple(pick(a, b) for a, b in zip(old[2], new[2])))


class DisplayList:
    __slots__ = ("ops",)

    def __init__(self):
        self.ops = []  # DrawOp, or (function, args) replayed as function(context, *args)

    def add(self, op):
        """Append an op, merging where replay cannot tell the difference: consecutive draws
        become one draw call, also across the current-attribute op each glEnd leaves, when the
        later draw does not read the attributes that op sets (the op then runs after both)."""
        ops = self.ops
        last = ops[-1] if ops else None
        if _sets_current(op) and _sets_current(last):
            ops[-1] = (op[0], _combined_current(last[1], op[1]))
            return
        if isinstance(op, DrawOp):
            if isinstance(last, DrawOp) and last.can_merge(op):
                ops[-1] = last.merged(op)
                return
            if (_sets_current(last) and len(ops) >= 2 and isinstance(ops[-2], DrawOp)
                    and ops[-2].can_merge(op) and not op.reads(last[1])):
                ops[-2] = ops[-2].merged(op)
                return
        ops.append(op)

    def release(self):
        for op in self.ops:
            if isinstance(op, DrawOp):
                op.release()
        self.ops.clear()


class ListCompiler:
    """The list being compiled (if any) and the shadow of the current vertex attributes."""

    __slots__ = ("name", "mode", "list", "saved_current")

    def __init__(self, name, mode, state):
        self.name, self.mode, self.list = name, mode, DisplayList()
        self.saved_current = (state.color, state.normal, list(state.texcoords))
        state.color, state.normal = INHERIT_COLOR, INHERIT_NORMAL
        state.texcoords = [INHERIT_TEXCOORD] * len(state.texcoords)

    @property
    def executes(self):
        return self.mode == E.GL_COMPILE_AND_EXECUTE

    def swap_current(self, state):
        """Exchange the shadow attributes with the real ones (around executing an op)."""
        shadow = (state.color, state.normal, state.texcoords)
        state.color, state.normal, state.texcoords = self.saved_current
        self.saved_current = shadow

    def finish(self, state):
        """End compilation: the shadow's explicitly set values become a trailing op."""
        shadow = (state.color, state.normal, state.texcoords)
        state.color, state.normal, state.texcoords = self.saved_current[0], self.saved_current[1], \
            list(self.saved_current[2])
        return shadow
