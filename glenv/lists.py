"""Display lists: recorded commands and merged vertex batches, replayed by glCallList.

While a list compiles, the context's current vertex attributes are a shadow that starts
"inherited" (NaN): attributes a list never sets come from the current state each time the
list runs, as in GL. Geometry is uploaded once per list (per shading variant).
"""
import numpy as np

from . import enums as E
from .geometry import Batch

INHERIT_COLOR = (float("nan"),) * 4
INHERIT_NORMAL = (float("nan"),) * 3
INHERIT_TEXCOORD = (float("nan"),) * 4


class DrawOp:
    """A recorded batch; attributes still NaN are filled from the state when it runs."""

    __slots__ = ("batch", "inherit", "filled")

    def __init__(self, batch):
        self.batch = batch
        self.inherit = {
            "normals": bool(np.isnan(batch.normals).any()),
            "colors": bool(np.isnan(batch.colors).any()),
            "texcoords": bool(np.isnan(batch.texcoords).any()),
        }
        self.filled = {}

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
            batch = Batch(b.kind, b.positions, normals, colors, texcoords, b.indices, b.provoking, b.edges)
            self.filled[key] = batch
        return batch

    def can_merge(self, other):
        return self.batch.can_merge(other.batch)

    def merged(self, other):
        return DrawOp(self.batch.merged(other.batch))

    def release_filled(self):
        for batch in self.filled.values():
            batch.release()
        self.filled.clear()

    def release(self):
        self.batch.release()
        self.release_filled()


class DisplayList:
    __slots__ = ("ops",)

    def __init__(self):
        self.ops = []  # DrawOp, or (function, args) replayed as function(context, *args)

    def add(self, op):
        last = self.ops[-1] if self.ops else None
        if isinstance(op, DrawOp) and isinstance(last, DrawOp) and last.can_merge(op):
            self.ops[-1] = last.merged(op)  # one draw call for consecutive primitives
            last.release()
        else:
            self.ops.append(op)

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
