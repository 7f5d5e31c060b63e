"""Line and polygon stipple: glLineStipple, glPolygonStipple, glGetPolygonStipple (Mesa's
lines.c and polygon.c).

Core GL has neither. A stippled polygon draw compiles a fragment test of the window-aligned
32x32 pattern (ShaderKey.polygon_stipple, only when enabled); stippled lines are cut into their
"on" runs on the CPU exactly as Mesa's stipple stage cuts them (renderer._stippled_lines), so
their shaders are the unstippled ones.
"""

from .._lazy import lazy_numpy
from ..context import current
from ._entry import _entry, _outside_begin, _recorded
from .drawpix import _unpack_bitmap

np = lazy_numpy(__name__)


@_recorded
def glLineStipple(ctx, factor, pattern):
    # GL clamps the repeat factor to [1, 256] and keeps the low 16 bits of the pattern
    ctx.state.line_stipple = (min(max(int(factor), 1), 256), int(pattern) & 0xFFFF)


@_recorded
def _polygon_stipple(ctx, rows):
    ctx.state.polygon_stipple = rows


@_entry
def glPolygonStipple(mask):
    """The 32x32 pattern, unpacked under the pixel-unpack state when the call is made (also
    while compiling a display list, as Mesa's save_PolygonStipple)."""
    ctx = current()
    bits = _unpack_bitmap(32, 32, mask, ctx.textures.unpack)
    weights = np.left_shift(np.uint64(1), np.arange(31, -1, -1, dtype=np.uint64))
    _polygon_stipple(tuple(int(w) for w in (bits.astype(np.uint64) * weights).sum(axis=1)))


@_entry
def glGetPolygonStipple():
    """The pattern as 128 bytes (32 rows of 4, bottom row first) under the pack state's bit order."""
    ctx = current()
    _outside_begin(ctx, "glGetPolygonStipple")
    rows = np.array(ctx.state.polygon_stipple, np.uint32)
    bits = (rows[:, None] >> np.arange(31, -1, -1, dtype=np.uint32)) & 1
    order = "little" if ctx.textures.pack["lsb_first"] else "big"
    return np.packbits(bits.astype(np.uint8), axis=1, bitorder=order).ravel()


__all__ = ["glGetPolygonStipple", "glLineStipple", "glPolygonStipple"]
