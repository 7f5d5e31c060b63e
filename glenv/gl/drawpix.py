"""Pixel rectangles at the raster position: glBitmap, glDrawPixels, glCopyPixels (Mesa's drawpix.c).

Their fragments go through texturing, fog and every per-fragment operation, as GL says: the
renderer draws a window-aligned quad under the draw's own ShaderKey with a PIXELS variant whose
fragment stage reads the image (renderer.draw_pixel_rect). Client images are unpacked when the
call is made, also while compiling a display list (Mesa's save_Bitmap / save_DrawPixels).
"""
import math

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..shadergen import PIXELS_BITMAP, PIXELS_DEPTH, PIXELS_IMAGE
from ..state import RasterPos
from ._entry import _entry, _fail, _recorded
from .drawbuffer import check_read_colour
from .pixels import _TYPES, _check_format_type, _source_bytes, decode_pixels, depth_transfer, pixel_transfer

np = lazy_numpy(__name__)


def _unpack_bitmap(width, height, bitmap, store):
    """A client bitmap under the unpack state → (height, width) bool, bottom row first."""
    if width <= 0 or height <= 0 or bitmap is None:
        return np.zeros((max(height, 0), max(width, 0)), bool)
    row_bits = store["row_length"] or width
    alignment = store["alignment"]
    row_bytes = -(-(-(-row_bits // 8)) // alignment) * alignment
    data = _source_bytes(bitmap, np.uint8)
    start = store["skip_rows"] * row_bytes
    needed = start + height * row_bytes
    if len(data) < needed:  # as decode_pixels: zeros where GL would read past the buffer
        data = data + bytes(needed - len(data))
    rows = np.frombuffer(data, np.uint8, height * row_bytes, start).reshape(height, row_bytes)
    bits = np.unpackbits(rows, axis=1, bitorder="little" if store["lsb_first"] else "big")
    skip = store["skip_pixels"]
    return bits[:, skip:skip + width].astype(bool)


def _advance(state, xmove, ymove):
    r = state.raster
    state.raster = RasterPos((r.window[0] + xmove, r.window[1] + ymove, r.window[2]), r.clip_w, r.valid,
                             r.color, r.texcoords, r.distance)


@_recorded
def _bitmap(ctx, width, height, xorig, yorig, xmove, ymove, mask):
    if width < 0 or height < 0:
        _fail(E.GL_INVALID_VALUE, "glBitmap", "negative width or height")
    state = ctx.state
    if not state.raster.valid:
        return  # an invalid raster position: no fragments and no move
    if ctx.render_sink is not None:  # GL_FEEDBACK: the token; GL_SELECT: nothing (then the move)
        ctx.render_sink.pixels(state, E.GL_BITMAP_TOKEN)
    elif mask.any():
        # Mesa's _mesa_Bitmap: the corner is floor(raster - origin + 1e-4)
        corner = (math.floor(state.raster.window[0] - xorig + 1e-4), math.floor(state.raster.window[1] - yorig + 1e-4))
        image = np.zeros(mask.shape + (4,), np.float32)
        image[..., 0] = mask
        ctx.renderer.draw_pixel_rect(state, PIXELS_BITMAP, image, corner)
    _advance(state, xmove, ymove)


@_entry
def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap):
    ctx = current()
    mask = _unpack_bitmap(int(width), int(height), bitmap, ctx.textures.unpack)
    _bitmap(int(width), int(height), float(xorig), float(yorig), float(xmove), float(ymove), mask)


def _corner(raster):
    """Mesa's _mesa_DrawPixels / CopyPixels: the raster position rounded to the nearest pixel."""
    return tuple(float(math.floor(c + 0.5)) if c >= 0 else float(math.ceil(c - 0.5)) for c in raster.window[:2])


def _draw_image(ctx, kind, image, token=E.GL_DRAW_PIXEL_TOKEN):
    state = ctx.state
    if ctx.render_sink is not None:
        if state.raster.valid:
            ctx.render_sink.pixels(state, token)
    elif state.raster.valid and image.size:
        ctx.renderer.draw_pixel_rect(state, kind, image, _corner(state.raster), state.pixel_zoom)


@_recorded
def _draw_pixels(ctx, width, height, kind, image):
    if width < 0 or height < 0:
        _fail(E.GL_INVALID_VALUE, "glDrawPixels", "negative width or height")
    if kind == PIXELS_DEPTH and not ctx.depth_bits:
        _fail(E.GL_INVALID_OPERATION, "glDrawPixels", "GL_DEPTH_COMPONENT without a depth buffer")
    state = ctx.state
    if kind == PIXELS_IMAGE:
        image = pixel_transfer(state, image)
    else:
        image = np.concatenate([depth_transfer(state, image[..., :1]), np.zeros(image.shape[:2] + (3,))], axis=2)
    _draw_image(ctx, kind, image.astype(np.float32))


def _depth_values(pixels, width, height, gl_type, store):
    """Client depth values (one component) → (height, width, 1) in [0, 1]."""
    dtype, one, _ = _TYPES[gl_type]
    size = np.dtype(dtype).itemsize
    row = width * size
    alignment = store["alignment"]
    stride = (store["row_length"] or width) * size
    if size < alignment:
        stride = -(-stride // alignment) * alignment
    start = store["skip_rows"] * stride + store["skip_pixels"] * size
    data = _source_bytes(pixels, dtype)
    needed = start + (height - 1) * stride + row if width and height else 0
    if len(data) < needed:
        data = data + bytes(needed - len(data))
    buffer = np.frombuffer(data, np.uint8)
    rows = [buffer[start + y * stride:start + y * stride + row].view(dtype) for y in range(height)]
    values = np.array(rows, np.float64).reshape(height, width, 1) / one
    return np.clip(values, 0.0, 1.0)


@_entry
def glDrawPixels(width, height, format, type, pixels):
    ctx = current()
    width, height, fmt, gl_type = int(width), int(height), int(format), int(type)
    store = ctx.textures.unpack
    if width < 0 or height < 0:
        _draw_pixels(width, height, PIXELS_IMAGE, None)  # the error, where Mesa reports it
        return
    if fmt == E.GL_DEPTH_COMPONENT:
        if gl_type not in _TYPES:
            _fail(E.GL_INVALID_ENUM, "glDrawPixels", f"{gl_type:#x} is not a pixel type")
        _draw_pixels(width, height, PIXELS_DEPTH, _depth_values(pixels, width, height, gl_type, store))
        return
    if fmt in (E.GL_STENCIL_INDEX, E.GL_COLOR_INDEX):
        _fail(E.GL_INVALID_OPERATION, "glDrawPixels",
              f"format {fmt:#x}: glenv draws colour and depth pixel rectangles only")
    fmt, gl_type = _check_format_type("glDrawPixels", fmt, gl_type)
    rgba = decode_pixels(pixels, width, height, fmt, gl_type, store)
    if rgba.dtype == np.uint8:
        rgba = rgba / 255.0
    _draw_pixels(width, height, PIXELS_IMAGE, rgba)


@_recorded
def glCopyPixels(ctx, x, y, width, height, type):
    type = int(type)
    if type not in (E.GL_COLOR, E.GL_DEPTH, E.GL_STENCIL):
        _fail(E.GL_INVALID_ENUM, "glCopyPixels", f"{type:#x} is not GL_COLOR, GL_DEPTH or GL_STENCIL")
    if width < 0 or height < 0:
        _fail(E.GL_INVALID_VALUE, "glCopyPixels", "negative width or height")
    if type == E.GL_STENCIL:
        _fail(E.GL_INVALID_OPERATION, "glCopyPixels", "glenv copies colour and depth pixel rectangles only")
    if type == E.GL_DEPTH and not ctx.depth_bits:
        _fail(E.GL_INVALID_OPERATION, "glCopyPixels", "GL_DEPTH without a depth buffer")
    if type == E.GL_COLOR:
        check_read_colour(ctx, "glCopyPixels")
    state = ctx.state
    if ctx.render_sink is not None:
        _draw_image(ctx, PIXELS_IMAGE, None, E.GL_COPY_PIXEL_TOKEN)
        return
    if not state.raster.valid or width == 0 or height == 0:
        return
    renderer = ctx.renderer
    if type == E.GL_COLOR:
        image = pixel_transfer(state, renderer.read_pixels(int(x), int(y), int(width), int(height), E.GL_RGBA,
                                                           np.float32).astype(np.float64))
        _draw_image(ctx, PIXELS_IMAGE, image.astype(np.float32))
    else:
        depth = renderer.read_pixels(int(x), int(y), int(width), int(height), E.GL_DEPTH_COMPONENT, np.float32)
        image = np.concatenate([depth_transfer(state, depth.astype(np.float64)),
                                np.zeros(depth.shape[:2] + (3,))], axis=2)
        _draw_image(ctx, PIXELS_DEPTH, image.astype(np.float32))


__all__ = ["glBitmap", "glCopyPixels", "glDrawPixels"]
