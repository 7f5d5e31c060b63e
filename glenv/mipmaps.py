"""gluBuild1DMipmaps, gluBuild2DMipmaps and gluScaleImage, as libGLU (SGI's mipmap.c) does them.

Same arithmetic, same order, same float32 rounding and truncations, so the levels come out
byte-identical to Mesa's libGLU: sizes round to libGLU's "nearest power of two" (3·2^k rounds
up), a non-power-of-two image is box-filtered to that size (scale_internal_ubyte), each next
level is the 2×2 average plus 2 over 4 (integer), a 1-pixel-wide level averages pairs (truncated).
gluBuild1DMipmaps and gluScaleImage go through libGLU's 16-bit intermediate (×257, +0.5 rounding,
>> 8). The levels are handed to glenv's glTexImage* under the pixel-store settings libGLU uses
(skip/row length reset, the caller's alignment kept), and the caller's settings come back after.

Types: UNSIGNED_BYTE, BYTE, UNSIGNED_SHORT, SHORT, UNSIGNED_INT, INT and FLOAT; formats
ALPHA, LUMINANCE, LUMINANCE_ALPHA, RGB, RGBA, BGR, BGRA, RED, GREEN, BLUE.
glenv.glu re-exports these three functions.
"""
import math

import numpy as np

from . import enums as E

GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_INVALID_OPERATION = 100904

_F = np.float32
_COMPONENTS = {E.GL_RED: 1, E.GL_GREEN: 1, E.GL_BLUE: 1, E.GL_ALPHA: 1, E.GL_LUMINANCE: 1,
               E.GL_LUMINANCE_ALPHA: 2, E.GL_RGB: 3, E.GL_BGR: 3, E.GL_RGBA: 4, E.GL_BGRA: 4}
_DTYPES = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_BYTE: np.int8, E.GL_UNSIGNED_SHORT: np.uint16,
           E.GL_SHORT: np.int16, E.GL_UNSIGNED_INT: np.uint32, E.GL_INT: np.int32, E.GL_FLOAT: np.float32}


def nearest_power(value):
    """libGLU's nearestPower: the power of two nearest `value`, where 3·2^k rounds up."""
    value, i = int(value), 1
    if value <= 0:
        return -1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def compute_log(value):
    value = int(value)
    return value.bit_length() - 1 if value > 0 and value & (value - 1) == 0 else -1


def _check(internal_format, fmt, gl_type):
    from .texture import BASE_FORMATS

    if int(internal_format) not in BASE_FORMATS:
        return GLU_INVALID_ENUM
    if int(fmt) not in _COMPONENTS or int(gl_type) not in _DTYPES:
        return GLU_INVALID_ENUM
    return 0


def _user_elements(data, dtype):
    from .gl.pixels import _source_bytes

    raw = _source_bytes(data, dtype)
    size = np.dtype(dtype).itemsize
    raw = raw[:len(raw) - len(raw) % size]
    return np.frombuffer(raw, dtype)


def _row_elements(groups_per_line, group_size, alignment, element_size):
    rowsize = groups_per_line * group_size
    padding = rowsize % alignment
    if padding:
        rowsize += alignment - padding
    return rowsize


class _Reader:
    """Element reads at byte offsets into the caller's image (past its end reads 0, as a
    weight-0 read past a C buffer contributes nothing)."""

    def __init__(self, elements, start_bytes, element_size):
        self.elements = elements
        self.start = start_bytes // element_size
        self.size = element_size

    def __call__(self, offset_bytes):
        index = self.start + offset_bytes // self.size
        return self.elements[index] if 0 <= index < self.elements.size else 0


def _halve(components, width, height, read, ysize, group_size, element_size, is_float):
    """halveImage_<type> / halve1Dimage_<type>: (out array h×w×c, new width, new height)."""
    es = element_size
    if width == 1 or height == 1:
        half_w, half_h = max(width // 2, 1), max(height // 2, 1)
        out = []
        if height == 1:
            for j in range(width // 2):
                for k in range(components):
                    a, b = read(j * 2 * group_size + k * es), read(j * 2 * group_size + group_size + k * es)
                    out.append(_F(_F(a) + _F(b)) / _F(2) if is_float else _cdiv(int(a) + int(b), 2))
        else:
            for i in range(height // 2):
                for k in range(components):
                    a, b = read(i * 2 * ysize + k * es), read(i * 2 * ysize + ysize + k * es)
                    out.append(_F(_F(a) + _F(b)) / _F(2) if is_float else _cdiv(int(a) + int(b), 2))
        return out, half_w, half_h
    new_w, new_h = width // 2, height // 2
    out = []
    for i in range(new_h):
        row = 2 * i * ysize
        for j in range(new_w):
            base = row + 2 * j * group_size
            for k in range(components):
                o = base + k * es
                a, b, c, d = read(o), read(o + group_size), read(o + ysize), read(o + ysize + group_size)
                if is_float:
                    out.append(_F(_F(_F(_F(a) + _F(b)) + _F(c)) + _F(d)) / _F(4))
                else:
                    out.append(_cdiv(int(a) + int(b) + int(c) + int(d) + 2, 4))
    return out, new_w, new_h


def _cdiv(a, b):
    """C integer division (truncates towards zero)."""
    q = abs(a) // b
    return q if a >= 0 else -q


def _scale_typed(components, widthin, heightin, read, widthout, heightout, ysize, group_size,
                 element_size, is_float):
    """scale_internal_<type>: libGLU's box filter for a size change, float32 throughout."""
    if widthin == widthout * 2 and heightin == heightout * 2:
        return _halve(components, widthin, heightin, read, ysize, group_size, element_size, is_float)[0]
    es = element_size
    one = _F(1)
    convy = _F(heightin) / _F(heightout)
    convx = _F(widthin) / _F(widthout)
    convy_int = int(math.floor(convy))
    convy_float = _F(convy - _F(convy_int))
    convx_int = int(math.floor(convx))
    convx_float = _F(convx - _F(convx_int))
    area = _F(convx * convy)
    lowy_int, lowy_float = 0, _F(0)
    highy_int, highy_float = convy_int, convy_float
    out = [0] * (widthout * heightout * components)
    for i in range(heightout):
        if highy_int >= heightin:  # libGLU clamps here so as not to read past the image
            highy_int = heightin - 1
        lowx_int, lowx_float = 0, _F(0)
        highx_int, highx_float = convx_int, convx_float
        for j in range(widthout):
            totals = [_F(0)] * components
            xindex = lowx_int * group_size

            def add(offset, weight):
                for k in range(components):
                    totals[k] = _F(totals[k] + _F(_F(read(offset + k * es)) * weight))

            if highy_int > lowy_int and highx_int > lowx_int:
                y_percent = _F(one - lowy_float)
                temp = xindex + lowy_int * ysize
                add(temp, _F(y_percent * _F(one - lowx_float)))
                left = temp
                for _ in range(lowx_int + 1, highx_int):
                    temp += group_size
                    add(temp, y_percent)
                temp += group_size
                right = temp
                add(temp, _F(y_percent * highx_float))
                y_percent = highy_float
                temp = xindex + highy_int * ysize
                add(temp, _F(y_percent * _F(one - lowx_float)))
                for _ in range(lowx_int + 1, highx_int):
                    temp += group_size
                    add(temp, y_percent)
                temp += group_size
                add(temp, _F(y_percent * highx_float))
                for _ in range(lowy_int + 1, highy_int):
                    left += ysize
                    right += ysize
                    for k in range(components):
                        term = _F(_F(_F(read(left + k * es)) * _F(one - lowx_float))
                                  + _F(_F(read(right + k * es)) * highx_float))
                        totals[k] = _F(totals[k] + term)
            elif highy_int > lowy_int:
                x_percent = _F(highx_float - lowx_float)
                temp = xindex + lowy_int * ysize
                add(temp, _F(_F(one - lowy_float) * x_percent))
                for _ in range(lowy_int + 1, highy_int):
                    temp += ysize
                    add(temp, x_percent)
                temp += ysize
                add(temp, _F(x_percent * highy_float))
            elif highx_int > lowx_int:
                y_percent = _F(highy_float - lowy_float)
                temp = xindex + lowy_int * ysize
                add(temp, _F(_F(one - lowx_float) * y_percent))
                for _ in range(lowx_int + 1, highx_int):
                    temp += group_size
                    add(temp, y_percent)
                temp += group_size
                add(temp, _F(y_percent * highx_float))
            else:
                add(xindex + lowy_int * ysize, _F(_F(highy_float - lowy_float) * _F(highx_float - lowx_float)))
            temp0 = xindex + group_size + (lowy_int + 1) * ysize
            for _ in range(lowy_int + 1, highy_int):
                temp = temp0
                for _ in range(lowx_int + 1, highx_int):
                    add(temp, one)
                    temp += group_size
                temp0 += ysize
            index = (j + i * widthout) * components
            for k in range(components):
                value = _F(totals[k] / area)
                out[index + k] = value if is_float else int(value)  # C's float → integer truncation
            lowx_int, lowx_float = highx_int, highx_float
            highx_int += convx_int
            highx_float = _F(highx_float + convx_float)
            if highx_float > one:
                highx_float = _F(highx_float - one)
                highx_int += 1
        lowy_int, lowy_float = highy_int, highy_float
        highy_int += convy_int
        highy_float = _F(highy_float + convy_float)
        if highy_float > one:
            highy_float = _F(highy_float - one)
            highy_int += 1
    return out


def _scale_ushort(components, widthin, heightin, datain, widthout, heightout):
    """scale_internal: libGLU's 16-bit box filter (gluScaleImage, gluBuild1DMipmaps)."""
    if widthin == widthout * 2 and heightin == heightout * 2:
        out, delta = [], widthin * components
        for i in range(heightout):
            for j in range(widthout):
                for k in range(components):
                    t = (2 * i * widthin + 2 * j) * components + k
                    out.append((datain[t] + datain[t + components] + datain[t + delta]
                                + datain[t + delta + components] + 2) // 4)
        return out
    convy = _F(heightin) / _F(heightout)
    convx = _F(widthin) / _F(widthout)
    halfconvx, halfconvy = _F(convx / _F(2)), _F(convy / _F(2))
    out = [0] * (widthout * heightout * components)
    for i in range(heightout):
        y = _F(float(convy) * (i + 0.5))
        if heightin > heightout:
            highy, lowy = _F(y + halfconvy), _F(y - halfconvy)
        else:
            highy, lowy = _F(float(y) + 0.5), _F(float(y) - 0.5)
        for j in range(widthout):
            x = _F(float(convx) * (j + 0.5))
            if widthin > widthout:
                highx, lowx = _F(x + halfconvx), _F(x - halfconvx)
            else:
                highx, lowx = _F(float(x) + 0.5), _F(float(x) - 0.5)
            totals = [_F(0)] * components
            area = _F(0)
            y = lowy
            yint = int(math.floor(y))
            while y < highy:
                yindex = (yint + heightin) % heightin
                ypercent = _F(highy - y) if highy < yint + 1 else _F(_F(yint + 1) - y)
                x = lowx
                xint = int(math.floor(x))
                while x < highx:
                    xindex = (xint + widthin) % widthin
                    xpercent = _F(highx - x) if highx < xint + 1 else _F(_F(xint + 1) - x)
                    percent = _F(xpercent * ypercent)
                    area = _F(area + percent)
                    temp = (xindex + yindex * widthin) * components
                    for k in range(components):
                        totals[k] = _F(totals[k] + _F(_F(datain[temp + k]) * percent))
                    xint += 1
                    x = _F(xint)
                yint += 1
                y = _F(yint)
            temp = (j + i * widthout) * components
            for k in range(components):
                out[temp + k] = int((float(totals[k]) + 0.5) / float(area))
    return out


def _to_ushort(elements, gl_type):
    """fill_image's conversion of one component to libGLU's 16-bit intermediate."""
    if gl_type == E.GL_UNSIGNED_BYTE:
        return [int(v) * 257 for v in elements]
    if gl_type == E.GL_BYTE:
        return [(int(v) * 516) & 0xFFFF for v in elements]
    if gl_type in (E.GL_UNSIGNED_SHORT, E.GL_SHORT):
        return [int(v) & 0xFFFF for v in elements]
    if gl_type in (E.GL_UNSIGNED_INT, E.GL_INT):
        return [(int(v) >> 16) & 0xFFFF for v in elements]
    return [int(np.float32(v) * np.float32(65535)) & 0xFFFF for v in elements]


def _from_ushort(values, gl_type):
    if gl_type == E.GL_UNSIGNED_BYTE:
        return np.asarray([v >> 8 for v in values], np.uint8)
    if gl_type == E.GL_BYTE:
        return np.asarray([(v >> 9) for v in values], np.int8)
    if gl_type in (E.GL_UNSIGNED_SHORT, E.GL_SHORT):
        return np.asarray(values, np.uint16).astype(_DTYPES[gl_type])
    if gl_type in (E.GL_UNSIGNED_INT, E.GL_INT):
        return np.asarray([(v << 16) | v for v in values], np.uint32).astype(_DTYPES[gl_type])
    return np.asarray([v / 65535.0 for v in values], np.float32)


def _fill_image(store, width, height, fmt, gl_type, data):
    """The caller's image under the unpack state as libGLU's 16-bit components, tight."""
    dtype = _DTYPES[gl_type]
    components, size = _COMPONENTS[fmt], np.dtype(dtype).itemsize
    group = components * size
    rowsize = _row_elements(store["row_length"] or width, group, store["alignment"], size)
    if size >= store["alignment"]:
        rowsize = (store["row_length"] or width) * group
    elements = _user_elements(data, dtype)
    read = _Reader(elements, store["skip_rows"] * rowsize + store["skip_pixels"] * group, size)
    values = [read(i * rowsize + j * size) for i in range(height) for j in range(width * components)]
    return _to_ushort(values, gl_type)


def _pack_rows(values, width, height, components, dtype, store, pack_alignment_key="alignment"):
    array = np.asarray(values).astype(dtype).reshape(height, width * components)
    size = np.dtype(dtype).itemsize
    rowsize = _row_elements(width, components * size, store[pack_alignment_key], size)
    out = bytearray(rowsize * height)
    for i in range(height):
        out[i * rowsize:i * rowsize + width * components * size] = array[i].tobytes()
    return bytes(out)


def gluScaleImage(format, widthin, heightin, typein, datain, widthout, heightout, typeout, dataout=None):
    """Scale an image as libGLU: returns the scaled image (bytes for GL_UNSIGNED_BYTE, else an
    array), or fills `dataout` and returns 0. An error returns libGLU's code (GLU_INVALID_*)."""
    from .context import current

    if 0 in (widthin, heightin, widthout, heightout):
        return 0
    if min(widthin, heightin, widthout, heightout) < 0:
        return GLU_INVALID_VALUE
    fmt, typein, typeout = int(format), int(typein), int(typeout)
    if fmt not in _COMPONENTS or typein not in _DTYPES or typeout not in _DTYPES:
        return GLU_INVALID_ENUM
    textures = current().textures
    before = _fill_image(textures.unpack, int(widthin), int(heightin), fmt, typein, datain)
    components = _COMPONENTS[fmt]
    after = _scale_ushort(components, int(widthin), int(heightin), before, int(widthout), int(heightout))
    values = _from_ushort(after, typeout)
    data = _pack_rows(values, int(widthout), int(heightout), components, _DTYPES[typeout], textures.pack)
    if dataout is not None:
        target = np.frombuffer(data, np.uint8)
        view = np.asarray(dataout).reshape(-1).view(np.uint8)
        view[:target.size] = target
        return 0
    if typeout == E.GL_UNSIGNED_BYTE:
        return data
    return np.frombuffer(data, _DTYPES[typeout]).copy()


def _closest_fit(width, height):
    from .gl.texture import MAX_SIZE

    return min(nearest_power(width), MAX_SIZE), min(nearest_power(height), MAX_SIZE)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """libGLU's gluBuild2DMipmaps: every level through glTexImage2D; 0 or a GLU error code."""
    from . import gl
    from .context import current

    width, height, fmt, gl_type = int(width), int(height), int(format), int(type)
    error = _check(internalFormat, fmt, gl_type)
    if error:
        return error
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    ctx = current()
    unpack = ctx.textures.unpack
    saved = dict(unpack)
    wp2, hp2 = _closest_fit(width, height)
    levels = max(compute_log(wp2), compute_log(hp2))
    dtype = _DTYPES[gl_type]
    is_float = gl_type == E.GL_FLOAT
    components, element_size = _COMPONENTS[fmt], np.dtype(dtype).itemsize
    group_size = components * element_size
    rowsize = _row_elements(saved["row_length"] or width, group_size, saved["alignment"], element_size)
    elements = _user_elements(data, dtype)
    start = saved["skip_rows"] * rowsize + saved["skip_pixels"] * group_size
    read = _Reader(elements, start, element_size)

    def upload(level, w, h, values, row_bytes=None):
        pixels = np.asarray(values).astype(dtype).tobytes()
        if row_bytes is not None:  # libGLU pads rows itself when the alignment asks for it
            tight = w * group_size
            padded = bytearray(row_bytes * h)
            for i in range(h):
                padded[i * row_bytes:i * row_bytes + tight] = pixels[i * tight:(i + 1) * tight]
            pixels = bytes(padded)
        gl.glTexImage2D(target, level, internalFormat, w, h, 0, fmt, gl_type, pixels)

    try:
        unpack.update(skip_rows=0, skip_pixels=0, row_length=0)
        level = 0
        if width == wp2 and height == hp2:
            unpack["row_length"] = saved["row_length"]
            user_bytes = np.frombuffer(np.ascontiguousarray(elements).tobytes()[start:], np.uint8)
            gl.glTexImage2D(target, level, internalFormat, width, height, 0, fmt, gl_type, user_bytes.tobytes())
            unpack["row_length"] = 0
            if levels == 0:
                return 0
            src, new_w, new_h = _halve(components, width, height, read, rowsize, group_size, element_size,
                                       is_float)
            level = 1
        else:
            src = _scale_typed(components, width, height, read, wp2, hp2, rowsize, group_size, element_size,
                               is_float)
            new_w, new_h = wp2, hp2
        rowsize = new_w * group_size
        unpack["swap_bytes"] = False
        upload(level, new_w, new_h, src)
        for level in range(level + 1, levels + 1):
            flat = np.asarray(src).astype(dtype)
            tight_read = _Reader(flat, 0, element_size)
            src, _, _ = _halve(components, new_w, new_h, tight_read, rowsize, group_size, element_size, is_float)
            if new_w > 1:
                new_w //= 2
                rowsize //= 2
            if new_h > 1:
                new_h //= 2
            pad = rowsize % saved["alignment"]
            upload(level, new_w, new_h, src, None if pad == 0 else rowsize + saved["alignment"] - pad)
        return 0
    finally:
        unpack.update(alignment=saved["alignment"], skip_rows=saved["skip_rows"],
                      skip_pixels=saved["skip_pixels"], row_length=saved["row_length"],
                      swap_bytes=saved["swap_bytes"])


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    """libGLU's gluBuild1DMipmaps (through its 16-bit intermediate); 0 or a GLU error code."""
    from . import gl
    from .context import current

    width, fmt, gl_type = int(width), int(format), int(type)
    error = _check(internalFormat, fmt, gl_type)
    if error:
        return error
    if width < 1:
        return GLU_INVALID_VALUE
    ctx = current()
    unpack = ctx.textures.unpack
    saved = dict(unpack)
    new_width = min(nearest_power(width), _closest_fit(width, 1)[0])
    levels = compute_log(new_width)
    image = _fill_image(saved, width, 1, fmt, gl_type, data)
    image_width = width
    components = _COMPONENTS[fmt]
    try:
        unpack.update(alignment=2, skip_rows=0, skip_pixels=0, row_length=0, swap_bytes=False)
        for level in range(0, levels + 1):
            if image_width != new_width:
                image = _scale_ushort(components, image_width, 1, image, new_width, 1)
                image_width = new_width
            gl.glTexImage1D(target, level, internalFormat, image_width, 0, fmt, E.GL_UNSIGNED_SHORT,
                            np.asarray(image, np.uint16).tobytes())
            if new_width > 1:
                new_width //= 2
        return 0
    finally:
        unpack.update(alignment=saved["alignment"], skip_rows=saved["skip_rows"],
                      skip_pixels=saved["skip_pixels"], row_length=saved["row_length"],
                      swap_bytes=saved["swap_bytes"])
