"""Pixel transfer: glPixelStore, client images decoded under the unpack state and packed under
the pack state, glReadPixels (Mesa's pixelstore.c, pack.c, unpack.c, readpix.c)."""
import ctypes

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..state import PIXEL_MAPS, PIXEL_TRANSFER_DEFAULTS
from ._entry import _entry, _enum, _fail, _into, _output, _outside_begin, _recorded
from .drawbuffer import check_read_colour

np = lazy_numpy(__name__)


# pixel formats: components and how they become RGBA (index into the group, or a constant)
_FORMATS = {
    E.GL_RED: (1, (0, 0.0, 0.0, 1.0)), E.GL_GREEN: (1, (0.0, 0, 0.0, 1.0)), E.GL_BLUE: (1, (0.0, 0.0, 0, 1.0)),
    E.GL_ALPHA: (1, (0.0, 0.0, 0.0, 0)), E.GL_RGB: (3, (0, 1, 2, 1.0)), E.GL_RGBA: (4, (0, 1, 2, 3)),
    E.GL_BGR: (3, (2, 1, 0, 1.0)), E.GL_BGRA: (4, (2, 1, 0, 3)),
    E.GL_LUMINANCE: (1, (0, 0, 0, 1.0)), E.GL_LUMINANCE_ALPHA: (2, (0, 0, 0, 1)),
}
# type -> (numpy dtype name, the value that maps to 1.0, lowest normalized value)
_TYPES = {
    E.GL_UNSIGNED_BYTE: ("uint8", 255.0, 0.0), E.GL_BYTE: ("int8", 127.0, -1.0),
    E.GL_UNSIGNED_SHORT: ("uint16", 65535.0, 0.0), E.GL_SHORT: ("int16", 32767.0, -1.0),
    E.GL_UNSIGNED_INT: ("uint32", 4294967295.0, 0.0), E.GL_INT: ("int32", 2147483647.0, -1.0),
    E.GL_FLOAT: ("float32", 1.0, None),
}
_PACKED_TYPES = (E.GL_UNSIGNED_BYTE_3_3_2, E.GL_UNSIGNED_SHORT_5_6_5, E.GL_UNSIGNED_SHORT_4_4_4_4,
                 E.GL_UNSIGNED_SHORT_5_5_5_1, E.GL_UNSIGNED_INT_8_8_8_8, E.GL_UNSIGNED_INT_10_10_10_2,
                 E.GL_BITMAP)


_PIXEL_STORE = {
    E.GL_UNPACK_ALIGNMENT: ("unpack", "alignment"), E.GL_UNPACK_ROW_LENGTH: ("unpack", "row_length"),
    E.GL_UNPACK_SKIP_ROWS: ("unpack", "skip_rows"), E.GL_UNPACK_SKIP_PIXELS: ("unpack", "skip_pixels"),
    E.GL_UNPACK_SWAP_BYTES: ("unpack", "swap_bytes"), E.GL_UNPACK_LSB_FIRST: ("unpack", "lsb_first"),
    E.GL_UNPACK_IMAGE_HEIGHT: ("unpack", "image_height"), E.GL_UNPACK_SKIP_IMAGES: ("unpack", "skip_images"),
    E.GL_PACK_ALIGNMENT: ("pack", "alignment"), E.GL_PACK_ROW_LENGTH: ("pack", "row_length"),
    E.GL_PACK_SKIP_ROWS: ("pack", "skip_rows"), E.GL_PACK_SKIP_PIXELS: ("pack", "skip_pixels"),
    E.GL_PACK_SWAP_BYTES: ("pack", "swap_bytes"), E.GL_PACK_LSB_FIRST: ("pack", "lsb_first"),
    E.GL_PACK_IMAGE_HEIGHT: ("pack", "image_height"), E.GL_PACK_SKIP_IMAGES: ("pack", "skip_images"),
}


@_entry
def glPixelStorei(pname, param):
    ctx = current()
    _outside_begin(ctx, "glPixelStorei")
    which = _PIXEL_STORE.get(int(pname))
    if which is None:
        _fail(E.GL_INVALID_ENUM, "glPixelStore", f"{int(pname):#x} is not a pixel-store parameter")
    group, field = which
    if field in ("swap_bytes", "lsb_first"):
        value = bool(param)
    else:
        value = int(round(float(param))) if not isinstance(param, (int, np.integer)) else int(param)
        if field == "alignment" and value not in (1, 2, 4, 8):
            _fail(E.GL_INVALID_VALUE, "glPixelStore", f"alignment must be 1, 2, 4 or 8, got {value}")
        if value < 0:
            _fail(E.GL_INVALID_VALUE, "glPixelStore", f"{field} must not be negative")
    getattr(ctx.textures, group)[field] = value


glPixelStoref = glPixelStorei
glPixelStore = glPixelStorei


def _row_stride(width, group_bytes, element_bytes, store):
    row_pixels = store["row_length"] or width
    row_bytes = row_pixels * group_bytes
    alignment = store["alignment"]
    if element_bytes >= alignment:
        return row_bytes
    return -(-row_bytes // alignment) * alignment


def _source_bytes(pixels, dtype):
    if isinstance(pixels, (bytes, bytearray, memoryview)):
        return bytes(pixels)
    if isinstance(pixels, str):
        return pixels.encode("latin-1")
    if isinstance(pixels, ctypes.Array):
        return bytes(pixels)
    array = np.asarray(pixels)
    if array.dtype != dtype:
        array = array.astype(dtype)  # PyOpenGL converts an array to the given type first
    return np.ascontiguousarray(array).tobytes()


def _check_format_type(function, fmt, gl_type):
    fmt = int(fmt)
    gl_type = int(gl_type)
    if fmt not in _FORMATS:
        if fmt in (E.GL_COLOR_INDEX, E.GL_DEPTH_COMPONENT, E.GL_STENCIL_INDEX):
            _fail(E.GL_INVALID_OPERATION, function, f"format {fmt:#x} does not fit a colour texture")
        _fail(E.GL_INVALID_ENUM, function, f"{fmt:#x} is not a pixel format")
    if gl_type not in _TYPES:
        if gl_type in _PACKED_TYPES:
            _fail(E.GL_INVALID_ENUM, function, f"packed pixel type {gl_type:#x} is not supported by glenv")
        _fail(E.GL_INVALID_ENUM, function, f"{gl_type:#x} is not a pixel type")
    return fmt, gl_type


def decode_pixels(pixels, width, height, fmt, gl_type, store, depth=None):
    """Client pixels under the unpack state → (height, width, 4) float64 RGBA, clamped to [0,1]
    ((depth, height, width, 4) when `depth` is given: IMAGE_HEIGHT and SKIP_IMAGES apply)."""
    count, mapping = _FORMATS[fmt]
    dtype, one, low = _TYPES[gl_type]
    size = np.dtype(dtype).itemsize
    group = count * size
    stride = _row_stride(width, group, size, store)
    start = store["skip_rows"] * stride + store["skip_pixels"] * group
    images = 1 if depth is None else depth
    image_stride = (store["image_height"] or height) * stride
    if depth is not None:
        start += store["skip_images"] * image_stride
    data = _source_bytes(pixels, dtype)
    needed = (start + (images - 1) * image_stride + (height - 1) * stride + width * group
              if height and width and images else 0)
    if len(data) < needed:
        # GL would read past the client's buffer (a common slip: rows not padded to
        # GL_UNPACK_ALIGNMENT); glenv reads zeros there instead of foreign memory
        data = data + bytes(needed - len(data))
    buffer = np.frombuffer(data, np.uint8)
    row_bytes = width * group
    if stride == row_bytes and image_stride == height * stride:  # tight: one slice of the buffer
        raw = buffer[start:start + images * height * row_bytes]
    else:
        rows = [buffer[start + z * image_stride + y * stride: start + z * image_stride + y * stride + row_bytes]
                for z in range(images) for y in range(height)]
        raw = np.concatenate(rows) if rows else np.zeros(0, np.uint8)
    values = raw.view(np.dtype(dtype).newbyteorder("S") if store["swap_bytes"] and size > 1 else dtype)
    shape = (height, width) if depth is None else (depth, height, width)
    if gl_type == E.GL_UNSIGNED_BYTE:  # the common case stays in bytes: no float copy of a big image
        values = values.reshape(shape + (count,))
        rgba = np.empty(shape + (4,), np.uint8)
        for channel, source in enumerate(mapping):
            rgba[..., channel] = values[..., source] if isinstance(source, int) else int(source * 255)
        return rgba
    values = values.astype(np.float64).reshape(shape + (count,))
    if one != 1.0:
        values = values / one
    if low is not None and low < 0:
        values = np.maximum(values, -1.0)
    rgba = np.empty(shape + (4,), np.float64)
    for channel, source in enumerate(mapping):
        rgba[..., channel] = values[..., source] if isinstance(source, int) else source
    return np.clip(rgba, 0.0, 1.0)


def _pack(rgba, fmt, gl_type, store):
    count, mapping = _FORMATS[fmt]
    dtype, one, _ = _TYPES[gl_type]
    height, width = rgba.shape[:2]
    groups = np.empty((height, width, count), np.float64)
    for channel, source in enumerate(mapping):
        if isinstance(source, int):
            groups[..., source] = rgba[..., channel]
    if fmt in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA):
        groups[..., 0] = rgba[..., 0]
        if fmt == E.GL_LUMINANCE_ALPHA:
            groups[..., 1] = rgba[..., 3]
    if gl_type == E.GL_FLOAT:
        values = groups.astype(np.float32)
    else:
        values = np.rint(np.clip(groups, 0.0, 1.0) * one).astype(dtype)
    size = np.dtype(dtype).itemsize
    group = count * size
    stride = _row_stride(width, group, size, store)
    start = store["skip_rows"] * stride + store["skip_pixels"] * group
    total = start + (height - 1) * stride + width * group if height and width else 0
    out = bytearray(total)
    flat = values.reshape(height, width * count)
    for y in range(height):
        offset = start + y * stride
        out[offset:offset + width * group] = flat[y].tobytes()
    return bytes(out), values


_READ_FORMATS = (E.GL_RGBA, E.GL_RGB, E.GL_RED, E.GL_GREEN, E.GL_BLUE, E.GL_ALPHA, E.GL_LUMINANCE,
                 E.GL_DEPTH_COMPONENT, E.GL_STENCIL_INDEX)


@_entry
def glReadPixels(x, y, width, height, format, type, array=None):
    """As PyOpenGL: bytes for GL_UNSIGNED_BYTE, else an ndarray shaped (width, height[, channels]);
    with `array`, the pixels are written into it and it is returned."""
    ctx = current()
    _outside_begin(ctx, "glReadPixels")
    fmt = _enum(format, _READ_FORMATS, "glReadPixels", "format")
    gl_type = _enum(type, tuple(_TYPES), "glReadPixels", "type")  # Mesa converts each, as for glGetTexImage
    if width < 0 or height < 0:
        _fail(E.GL_INVALID_VALUE, "glReadPixels", "negative width or height")
    if fmt not in (E.GL_DEPTH_COMPONENT, E.GL_STENCIL_INDEX):
        check_read_colour(ctx, "glReadPixels")
    pixels = ctx.renderer.read_pixels(int(x), int(y), int(width), int(height), fmt, np.dtype(_TYPES[gl_type][0]))
    if array is not None:  # PyOpenGL's output array, filled row by row from the bottom
        return _into(array, pixels)
    if gl_type == E.GL_UNSIGNED_BYTE:
        return pixels.tobytes()
    channels = pixels.shape[2]
    shape = (int(width), int(height)) + ((channels,) if channels > 1 else ())
    return pixels.reshape(shape)


# -- pixel zoom, transfer and maps (Mesa's pixel.c) ------------------------------------------
MAX_PIXEL_MAP_TABLE = 256  # Mesa's MAX_PIXEL_MAP_TABLE
_INDEX_MAPS = (E.GL_PIXEL_MAP_I_TO_I, E.GL_PIXEL_MAP_S_TO_S, E.GL_PIXEL_MAP_I_TO_R, E.GL_PIXEL_MAP_I_TO_G,
               E.GL_PIXEL_MAP_I_TO_B, E.GL_PIXEL_MAP_I_TO_A)


@_recorded
def glPixelZoom(ctx, xfactor, yfactor):
    ctx.state.pixel_zoom = (float(xfactor), float(yfactor))


@_recorded
def _pixel_transfer(ctx, pname, param):
    pname = int(pname)
    if pname not in PIXEL_TRANSFER_DEFAULTS:
        _fail(E.GL_INVALID_ENUM, "glPixelTransfer", f"{pname:#x} is not a pixel-transfer parameter")
    default = PIXEL_TRANSFER_DEFAULTS[pname]
    value = bool(param) if isinstance(default, bool) else type(default)(param)
    ctx.state.pixel_transfer = {**ctx.state.pixel_transfer, pname: value}


def glPixelTransferf(pname, param):
    _pixel_transfer(pname, float(param))


def glPixelTransferi(pname, param):
    _pixel_transfer(pname, int(param))


glPixelTransfer = glPixelTransferf


@_recorded
def _pixel_map(ctx, map_name, values):
    map_name = int(map_name)
    if map_name not in PIXEL_MAPS:
        _fail(E.GL_INVALID_ENUM, "glPixelMap", f"{map_name:#x} is not a pixel map")
    size = len(values)
    if not 1 <= size <= MAX_PIXEL_MAP_TABLE:
        _fail(E.GL_INVALID_VALUE, "glPixelMap", f"map size {size} is not in 1..{MAX_PIXEL_MAP_TABLE}")
    if map_name in _INDEX_MAPS and size & (size - 1):
        _fail(E.GL_INVALID_VALUE, "glPixelMap", f"an index map's size must be a power of two, got {size}")
    ctx.state.pixel_maps = {**ctx.state.pixel_maps, map_name: values}


def _map_values(function, mapsize, values, scale):
    if values is None:  # PyOpenGL's two-argument form: glPixelMapfv(map, values)
        values, mapsize = mapsize, None
    array = np.asarray(values, np.float64).ravel()
    count = array.size if mapsize is None else int(mapsize)
    if count > array.size:
        raise TypeError(f"{function}: mapsize {count} but only {array.size} values")
    return tuple(float(v) / scale for v in array[:count])


def glPixelMapfv(map, mapsize, values=None):
    """glPixelMapfv(map, mapsize, values), or PyOpenGL's glPixelMapfv(map, values)."""
    _pixel_map(map, _map_values("glPixelMapfv", mapsize, values, 1.0))


def glPixelMapuiv(map, mapsize, values=None):
    # colour maps read unsigned ints as fractions of 2^32 - 1; index maps keep integers
    scale = 1.0 if int(map) in (E.GL_PIXEL_MAP_I_TO_I, E.GL_PIXEL_MAP_S_TO_S) else 4294967295.0
    _pixel_map(map, _map_values("glPixelMapuiv", mapsize, values, scale))


def glPixelMapusv(map, mapsize, values=None):
    scale = 1.0 if int(map) in (E.GL_PIXEL_MAP_I_TO_I, E.GL_PIXEL_MAP_S_TO_S) else 65535.0
    _pixel_map(map, _map_values("glPixelMapusv", mapsize, values, scale))


@_output
@_entry
def glGetPixelMapfv(map):
    ctx = current()
    _outside_begin(ctx, "glGetPixelMapfv")
    values = ctx.state.pixel_maps.get(int(map))
    if values is None:
        _fail(E.GL_INVALID_ENUM, "glGetPixelMap", f"{int(map):#x} is not a pixel map")
    return np.asarray(values, np.float32)


@_output
@_entry
def _integer_map(map, dtype, one):
    values = glGetPixelMapfv(map)
    if values is None:
        return None
    if int(map) in (E.GL_PIXEL_MAP_I_TO_I, E.GL_PIXEL_MAP_S_TO_S):
        return values.astype(dtype)
    return np.rint(np.clip(values.astype(np.float64), 0.0, 1.0) * one).astype(dtype)  # fractions of the range


def glGetPixelMapuiv(map):
    return _integer_map(map, np.uint32, 4294967295.0)


def glGetPixelMapusv(map):
    return _integer_map(map, np.uint16, 65535.0)


def pixel_transfer(state, rgba):
    """glPixelTransfer's scale and bias, clamp, then the colour maps under GL_MAP_COLOR: the
    transfer every colour pixel rectangle goes through (GL 1.x §3.6.5). (h, w, 4) float."""
    t = state.pixel_transfer
    scale = np.array([t[E.GL_RED_SCALE], t[E.GL_GREEN_SCALE], t[E.GL_BLUE_SCALE], t[E.GL_ALPHA_SCALE]])
    bias = np.array([t[E.GL_RED_BIAS], t[E.GL_GREEN_BIAS], t[E.GL_BLUE_BIAS], t[E.GL_ALPHA_BIAS]])
    if (scale != 1.0).any() or (bias != 0.0).any():
        rgba = rgba * scale + bias
    rgba = np.clip(rgba, 0.0, 1.0)
    if t[E.GL_MAP_COLOR]:
        rgba = rgba.copy()
        for channel in range(4):
            table = np.asarray(state.pixel_maps[E.GL_PIXEL_MAP_R_TO_R + channel])
            rgba[..., channel] = table[np.rint(rgba[..., channel] * (len(table) - 1)).astype(np.intp)]
    return rgba


def depth_transfer(state, depth):
    t = state.pixel_transfer
    return np.clip(depth * t[E.GL_DEPTH_SCALE] + t[E.GL_DEPTH_BIAS], 0.0, 1.0)
