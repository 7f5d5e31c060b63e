"""Image files in and out: float32 arrays, nothing lost silently, nothing half-written.

PNG/JPEG/TIFF 8-bit and 16-bit grey through Pillow; 16-bit colour PNG through a small codec
here (Pillow reads those as 8-bit without a word); 16-bit colour TIFF, Radiance .hdr (imagecodecs)
and OpenEXR .exr (OpenEXR) through the `hdr` extra. Integer files become float32 in [0, 1];
float files stay float. Writing never changes the destination until the whole file exists
(temporary file next to it, then os.replace).
"""
import contextlib
import os
import struct
import zlib

import numpy as np

HDR_EXTS = (".hdr", ".pic", ".rgbe")
EXR_EXTS = (".exr",)
PILLOW_EXTS = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp", ".tga", ".webp")
TONEMAPS = ("clip", "reinhard", "aces")
EXTRA_HINT = "pip install 'glenv[hdr]'"


class EnvMapError(ValueError):
    """Bad input: the message names the file and what is wrong with it."""


class MissingExtraError(ImportError):
    """An optional dependency is missing; the message says what to pip install."""


def _need(module, what):
    try:
        return __import__(module)
    except ImportError:
        raise MissingExtraError(f"{what} needs the {module} package: {EXTRA_HINT}") from None


def ext_of(path):
    return os.path.splitext(str(path))[1].lower()


# ---------------------------------------------------------------- reading

def read_image(path):
    """(H, W, C) float32 and an info dict {format, bits, float}; raises EnvMapError on bad input."""
    path = os.fspath(path)
    ext = ext_of(path)
    if not os.path.isfile(path):
        raise EnvMapError(f"{path}: no such file")
    if ext in HDR_EXTS:
        data, info = _read_hdr(path), {"format": "hdr", "bits": 32, "float": True}
    elif ext in EXR_EXTS:
        data, info = _read_exr(path), {"format": "exr", "bits": 32, "float": True}
    elif ext in PILLOW_EXTS:
        data, info = _read_pillow(path)
    else:
        raise EnvMapError(f"{path}: unknown image type {ext!r} (png, jpg, tif, hdr, exr)")
    if data.ndim == 2:
        data = data[..., None]
    if data.shape[0] == 0 or data.shape[1] == 0:
        raise EnvMapError(f"{path}: empty image")
    data = np.ascontiguousarray(data, np.float32)
    check_finite(data, path)
    return data, info


def check_finite(data, name):
    """EnvMapError naming how many NaN/Inf values there are and where the first one is.

    Returns True when the sum of squares is finite: then every |value| is below sqrt(max
    float), about 1.8e19 for float32, so no weighted mean of the values (every conversion
    filter is one) can overflow; False when the data is finite but not that bounded."""
    data = np.asarray(data)
    flat = data.ravel()
    with np.errstate(over="ignore", invalid="ignore"):
        if np.isfinite(np.dot(flat, flat)):
            return True  # finite only if every term is: one BLAS pass instead of a mask
    bad = ~np.isfinite(data)
    if bad.any():
        n_nan = int(np.isnan(data).sum())
        n_inf = int(bad.sum()) - n_nan
        first = np.argwhere(bad)[0]
        where = f"row {first[-3]}, column {first[-2]}" if data.ndim >= 3 else f"index {tuple(first)}"
        raise EnvMapError(f"{name}: {n_nan} NaN and {n_inf} Inf values (first at {where}); "
                          "fix or clamp the source, glenv does not propagate them")
    return False


def _read_hdr(path):
    imagecodecs = _need("imagecodecs", "reading Radiance .hdr")
    with open(path, "rb") as f:
        raw = f.read()
    try:
        return np.asarray(imagecodecs.rgbe_decode(raw), np.float32)
    except Exception as e:  # imagecodecs raises its own RgbeError/ValueError types
        raise EnvMapError(f"{path}: corrupt or truncated Radiance HDR ({e})") from None


def _read_exr(path):
    OpenEXR = _need("OpenEXR", "reading OpenEXR .exr")
    try:
        with OpenEXR.File(path) as f:
            channels = f.channels()
            if "RGBA" in channels or "RGB" in channels:
                pixels = channels["RGBA" if "RGBA" in channels else "RGB"].pixels
            else:
                names = [n for n in ("R", "G", "B", "A", "Y") if n in channels]
                if not names:
                    raise EnvMapError(f"{path}: no R/G/B/A/Y channels (has {sorted(channels)})")
                pixels = np.stack([channels[n].pixels for n in names], axis=-1)
    except EnvMapError:
        raise
    except Exception as e:  # OpenEXR raises RuntimeError/OSError for damaged files
        raise EnvMapError(f"{path}: corrupt or truncated OpenEXR ({e})") from None
    return np.asarray(pixels, np.float32)


def _png_header(path):
    with open(path, "rb") as f:
        head = f.read(33)
    if len(head) < 33 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise EnvMapError(f"{path}: not a PNG file (bad signature or header)")
    width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", head[16:29])
    return width, height, depth, colour, interlace


def _read_pillow(path):
    from PIL import Image

    ext = ext_of(path)
    if ext == ".png" and _png_header(path)[2] == 16:
        return read_png16(path), {"format": "png", "bits": 16, "float": False}
    try:
        with Image.open(path) as im:
            im.load()
            if ext in (".tif", ".tiff"):
                bits = im.tag_v2.get(258, (8,))
                bits = bits if isinstance(bits, tuple) else (bits,)
                if im.mode not in ("I;16", "I;16B", "F", "I") and max(bits) > 8:
                    return _read_tiff_hdr(path)
            return _pillow_to_float(im, path)
    except EnvMapError:
        raise
    except Image.DecompressionBombError as e:
        raise EnvMapError(f"{path}: {e}; raise PIL.Image.MAX_IMAGE_PIXELS if the file is trusted") from None
    except (OSError, SyntaxError, ValueError) as e:  # Pillow's errors for damaged files
        raise EnvMapError(f"{path}: corrupt or truncated image ({e})") from None


def _pillow_to_float(im, path):
    fmt = (im.format or ext_of(path)[1:]).lower()
    if im.mode in ("I;16", "I;16B", "I;16L"):
        return np.asarray(im, np.uint16).astype(np.float32) / 65535, {"format": fmt, "bits": 16, "float": False}
    if im.mode == "F":
        return np.asarray(im, np.float32), {"format": fmt, "bits": 32, "float": True}
    if im.mode == "I":
        a = np.asarray(im)
        if a.min() < 0 or a.max() > 65535:
            raise EnvMapError(f"{path}: 32-bit integer image is not supported (convert to 16-bit or float)")
        return a.astype(np.float32) / 65535, {"format": fmt, "bits": 16, "float": False}
    if im.mode not in ("L", "LA", "RGB", "RGBA"):
        im = im.convert("RGBA" if "transparency" in im.info or im.mode.endswith("A") else "RGB")
    return np.asarray(im, np.uint8).astype(np.float32) / 255, {"format": fmt, "bits": 8, "float": False}


def _read_tiff_hdr(path):
    imagecodecs = _need("imagecodecs", "reading 16-bit/float colour TIFF (Pillow would truncate it to 8 bits)")
    with open(path, "rb") as f:
        raw = f.read()
    try:
        a = np.asarray(imagecodecs.tiff_decode(raw))
    except Exception as e:  # imagecodecs.TiffError and friends
        raise EnvMapError(f"{path}: corrupt or truncated TIFF ({e})") from None
    if a.dtype.kind == "f":
        return a.astype(np.float32), {"format": "tiff", "bits": 32, "float": True}
    scale = np.iinfo(a.dtype).max
    return a.astype(np.float32) / scale, {"format": "tiff", "bits": a.dtype.itemsize * 8, "float": False}


_PNG_CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}


def read_png16(path):
    """A 16-bit PNG as (H, W, C) float32 in [0, 1]: non-interlaced grey/GA/RGB/RGBA, CRCs checked."""
    width, height, depth, colour, interlace = _png_header(path)
    if colour not in _PNG_CHANNELS or interlace:
        raise EnvMapError(f"{path}: 16-bit PNG with colour type {colour}, interlace {interlace} "
                          "is not supported (save it non-interlaced)")
    with open(path, "rb") as f:
        raw = f.read()
    pos, idat = 8, []
    while True:
        if pos + 8 > len(raw):
            raise EnvMapError(f"{path}: truncated PNG (no IEND chunk)")
        length, kind = struct.unpack(">I4s", raw[pos:pos + 8])
        body = raw[pos + 8:pos + 8 + length]
        crc = raw[pos + 8 + length:pos + 12 + length]
        if len(body) < length or len(crc) < 4:
            raise EnvMapError(f"{path}: truncated PNG ({kind.decode('latin1')} chunk cut short)")
        if zlib.crc32(kind + body) != struct.unpack(">I", crc)[0]:
            raise EnvMapError(f"{path}: corrupt PNG (CRC mismatch in {kind.decode('latin1')} chunk)")
        if kind == b"IDAT":
            idat.append(body)
        if kind == b"IEND":
            break
        pos += 12 + length
    channels = _PNG_CHANNELS[colour]
    bpp = 2 * channels
    stride = width * bpp
    try:
        data = zlib.decompress(b"".join(idat))
    except zlib.error as e:
        raise EnvMapError(f"{path}: corrupt PNG image data ({e})") from None
    if len(data) != height * (stride + 1):
        raise EnvMapError(f"{path}: truncated PNG image data ({len(data)} of {height * (stride + 1)} bytes)")
    rows = np.frombuffer(data, np.uint8).reshape(height, stride + 1)
    out = np.zeros((height, stride), np.uint8)
    prior = np.zeros(stride, np.int32)
    for y in range(height):
        out[y] = prior = _unfilter(rows[y, 0], rows[y, 1:].astype(np.int32), prior, bpp, path)
    return out.view(">u2").reshape(height, width, channels).astype(np.float32) / 65535


def _unfilter(kind, line, prior, bpp, path):
    if kind == 0:
        return line
    if kind == 2:
        return (line + prior) & 0xFF
    if kind == 1:  # Sub: a running sum per byte position within the pixel
        return np.cumsum(line.reshape(-1, bpp), axis=0).ravel() & 0xFF
    if kind not in (3, 4):
        raise EnvMapError(f"{path}: corrupt PNG (filter type {kind})")
    out = line.copy()
    left = np.zeros(bpp, np.int32)
    up_left = np.zeros(bpp, np.int32)
    for x in range(0, len(line), bpp):  # Average and Paeth depend on the byte just decoded
        up = prior[x:x + bpp]
        if kind == 3:
            cur = (line[x:x + bpp] + ((left + up) >> 1)) & 0xFF
        else:
            p = left + up - up_left
            pa, pb, pc = np.abs(p - left), np.abs(p - up), np.abs(p - up_left)
            pred = np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, up, up_left))
            cur = (line[x:x + bpp] + pred) & 0xFF
        out[x:x + bpp] = cur
        left, up_left = cur, up
    return out


# ---------------------------------------------------------------- writing

def tonemap(data, operator, exposure=1.0):
    """Display values in [0, 1] from linear radiance: 'clip', 'reinhard' x/(1+x), or 'aces'
    (Narkowicz's fit); each followed by the sRGB transfer curve. Alpha passes through clipped."""
    if operator not in TONEMAPS:
        raise EnvMapError(f"unknown tone-mapping operator {operator!r}; choose one of {', '.join(TONEMAPS)}")
    x = np.maximum(np.asarray(data, np.float64) * exposure, 0)
    colour = x[..., :3] if x.shape[-1] >= 3 else x[..., :1]
    if operator == "reinhard":
        colour = colour / (1 + colour)
    elif operator == "aces":
        colour = (colour * (2.51 * colour + 0.03)) / (colour * (2.43 * colour + 0.59) + 0.14)
    colour = np.clip(colour, 0, 1)
    colour = np.where(colour <= 0.0031308, 12.92 * colour, 1.055 * colour ** (1 / 2.4) - 0.055)
    out = np.array(x)
    out[..., :colour.shape[-1]] = colour
    return np.clip(out, 0, 1).astype(np.float32)


def _quantize(data, bits, name, operator):
    if operator is not None:
        data = tonemap(data, operator)
    lo, hi = float(np.min(data)), float(np.max(data))
    if lo < 0 or hi > 1:
        raise EnvMapError(f"{name}: values span [{lo:.4g}, {hi:.4g}], outside [0, 1]: a {bits}-bit file "
                          f"would clip them. Write .hdr/.exr, or ask for tone mapping ({', '.join(TONEMAPS)})")
    scale = (1 << bits) - 1
    return np.round(np.asarray(data, np.float64) * scale).astype(np.uint16 if bits == 16 else np.uint8)


@contextlib.contextmanager
def atomic_output(path):
    """glenv.atomic's atomic_output, with a missing folder reported as an EnvMapError."""
    from ..atomic import atomic_output as atomic

    folder = os.path.dirname(os.path.abspath(os.fspath(path)))
    if not os.path.isdir(folder):
        raise EnvMapError(f"{os.fspath(path)}: folder {folder} does not exist")
    with atomic(path) as tmp:
        yield tmp


def write_image(path, data, bits=None, tonemap_op=None):
    """Write (H, W, C) float data. .hdr/.exr keep float; .png/.tif take bits 8 or 16 (default 8),
    .jpg 8. Values outside [0, 1] in an integer file need `tonemap_op` (see tonemap)."""
    path = os.fspath(path)
    data = np.asarray(data, np.float32)
    if data.ndim == 2:
        data = data[..., None]
    check_finite(data, f"{path} (data to write)")
    with atomic_output(path) as tmp:
        write_image_to(tmp, ext_of(path), data, bits, tonemap_op, path)


def write_image_to(tmp, ext, data, bits, tonemap_op, name):
    """The encoding half of write_image, into the file `tmp`, with the format of `ext`."""
    if ext in HDR_EXTS:
        imagecodecs = _need("imagecodecs", "writing Radiance .hdr")
        if tonemap_op:
            raise EnvMapError(f"{name}: tone mapping applies to 8/16-bit files, not .hdr")
        rgb = data[..., :3] if data.shape[-1] >= 3 else np.repeat(data[..., :1], 3, axis=-1)
        if rgb.min() < 0:
            raise EnvMapError(f"{name}: Radiance HDR cannot hold negative values (min {rgb.min():.4g})")
        with open(tmp, "wb") as f:
            f.write(imagecodecs.rgbe_encode(np.ascontiguousarray(rgb)))
        return
    if ext in EXR_EXTS:
        OpenEXR = _need("OpenEXR", "writing OpenEXR .exr")
        names = {1: "Y", 2: None, 3: "RGB", 4: "RGBA"}
        if data.shape[-1] == 2:
            channels = {"Y": data[..., 0].copy(), "A": data[..., 1].copy()}
        else:
            channels = {names[data.shape[-1]]: np.ascontiguousarray(data if data.shape[-1] > 1 else data[..., 0])}
        header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
        with OpenEXR.File(header, channels) as f:
            f.write(tmp)
        return
    if ext not in PILLOW_EXTS:
        raise EnvMapError(f"{name}: unknown image type {ext!r}")
    bits = 8 if bits is None else int(bits)
    if bits not in (8, 16) or (bits == 16 and ext not in (".png", ".tif", ".tiff")):
        raise EnvMapError(f"{name}: {bits}-bit {ext} is not supported (8 for all, 16 for png/tif)")
    q = _quantize(data, bits, name, tonemap_op)
    if bits == 16 and ext == ".png":
        write_png16(tmp, q)
        return
    if bits == 16 and q.shape[-1] > 1:
        imagecodecs = _need("imagecodecs", "writing 16-bit colour TIFF")
        with open(tmp, "wb") as f:
            f.write(imagecodecs.tiff_encode(q))
        return
    from PIL import Image

    fmt = {".jpg": "JPEG", ".jpeg": "JPEG", ".tif": "TIFF", ".tiff": "TIFF"}.get(ext, ext[1:].upper())
    if fmt == "JPEG" and q.shape[-1] in (2, 4):
        raise EnvMapError(f"{name}: JPEG has no alpha channel; write PNG or drop alpha")
    arr = q[..., 0] if q.shape[-1] == 1 else q
    Image.fromarray(arr).save(tmp, format=fmt, **({"quality": 95} if fmt == "JPEG" else {}))


def write_png16(path, q):
    """A 16-bit PNG from (H, W, C) uint16."""
    from ..imagediff import png_bytes

    with open(path, "wb") as f:
        f.write(png_bytes(q.astype(np.uint16, copy=False)))
