"""Texture objects: names, binding, images (1D/2D/3D/cube, copies, proxies), parameters and
readback (Mesa's texobj.c, teximage.c, texparam.c, texgetimage.c).

Each entry point validates first and raises GLError with the code Mesa's glGetError gives, with
no side effect, then mutates the texture objects (glenv.texture). Image data is decoded under the
glPixelStore unpack state (pixels.py), converted to RGBA as GL's pixel transfer does, and handed
to the texture object as its base-format texel.
"""

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..texture import BASE_FORMATS, CUBE_FACES, MAG_FILTERS, MIN_FILTERS, WRAP_MODES, LevelImage, expand
from ._entry import (_entry, _enum, _fail, _gen_names, _into, _names, _output, _outside_begin,
                     _padded, _recorded, _scalar_or_vector, _unit, _unit_of)
from .pixels import _FORMATS, _PIXEL_STORE, _TYPES, _check_format_type, _pack, decode_pixels

np = lazy_numpy(__name__)

MAX_TEXTURE_SIZE = 16384
MAX_ANISOTROPY = 16.0  # as llvmpipe

MAX_TEXTURE_LEVELS = 15  # 16384 = 2^14, as llvmpipe
MAX_SIZE = 1 << (MAX_TEXTURE_LEVELS - 1)

_BIND_TARGETS = (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP)
_PARAM_TARGETS = _BIND_TARGETS


def _bound(ctx, target):
    """The texture object bound to `target` (a cube face selects the cube map) on the active unit."""
    bind_target = E.GL_TEXTURE_CUBE_MAP if target in CUBE_FACES else target
    return ctx.textures.resolve(bind_target, _unit(ctx).bindings[bind_target])


@_recorded
def glActiveTexture(ctx, texture):
    ctx.state.active_texture = _unit_of(texture, "glActiveTexture")


@_entry
def glGenTextures(n, textures=None):
    """glGenTextures(1) → int; glGenTextures(n) → uint32 array; glGenTextures(n, array) fills it."""
    ctx = current()
    _outside_begin(ctx, "glGenTextures")
    n = int(n)
    if n < 0:
        _fail(E.GL_INVALID_VALUE, "glGenTextures", "negative count")
    return _gen_names(ctx.textures.generate(n), textures)


@_entry
def glDeleteTextures(*args):
    ctx = current()
    _outside_begin(ctx, "glDeleteTextures")
    for name in _names(args, "glDeleteTextures"):
        if name == 0:
            continue  # silently ignored, as GL
        obj = ctx.textures.objects.get(name)
        if obj is not None:
            for unit in ctx.state.units:  # deleting a bound texture binds 0 in its place
                if unit.bindings.get(obj.target) == name:
                    unit.bindings[obj.target] = 0
        ctx.textures.delete(name)


@_entry
def glIsTexture(texture):
    ctx = current()
    _outside_begin(ctx, "glIsTexture")
    name = int(texture)
    return E.GL_TRUE if name and name in ctx.textures.objects else E.GL_FALSE


@_recorded
def glBindTexture(ctx, target, texture):
    target = _enum(target, _BIND_TARGETS, "glBindTexture", "texture target")
    name = int(texture)
    if ctx.textures.bind_name(target, name) is None:
        _fail(E.GL_INVALID_OPERATION, "glBindTexture",
              f"texture {name} was created for another target")
    _unit(ctx).bindings[target] = name


def texture_query(ctx, pname):
    """glGet* values this module owns, as a tuple, or None: the pixel-store state and the
    texture size limits (for glenv.gl's query table to consult)."""
    which = _PIXEL_STORE.get(int(pname))
    if which is not None:
        group, field = which
        return (int(getattr(ctx.textures, group)[field]),)
    limits = {E.GL_MAX_3D_TEXTURE_SIZE: 1 << (MAX_3D_LEVELS - 1), E.GL_MAX_TEXTURE_LOD_BIAS: 16.0,
              E.GL_MAX_TEXTURE_MAX_ANISOTROPY: MAX_ANISOTROPY}
    value = limits.get(int(pname))
    return None if value is None else (value,)


def _internal_format(function, internal_format):
    try:
        value = int(internal_format)
    except (TypeError, ValueError):
        value = -1
    base = BASE_FORMATS.get(value)
    if base is None:
        _fail(E.GL_INVALID_VALUE, function, f"{value:#x} is not a texture internal format")
    return value, base


def _check_level(function, level):
    if not 0 <= int(level) < MAX_TEXTURE_LEVELS:
        _fail(E.GL_INVALID_VALUE, function, f"level {int(level)} outside [0, {MAX_TEXTURE_LEVELS - 1}]")
    return int(level)


def _check_size(function, level, border, *sizes):
    border = int(border)
    if border not in (0, 1):
        _fail(E.GL_INVALID_VALUE, function, f"border must be 0 or 1, got {border}")
    for size in sizes:
        size = int(size)
        if size < 2 * border or size - 2 * border > (MAX_SIZE >> level):
            _fail(E.GL_INVALID_VALUE, function, f"size {size} is out of range for level {level}")
    return border


def _define(ctx, function, target, level, internal_format, width, height, border, rgba, depth=1):
    """The shared tail of glTexImage*/glCopyTexImage*: the level image from RGBA pixels (or None)."""
    internal_format, base = _internal_format(function, internal_format)
    obj = _bound(ctx, target)
    if border:  # Mesa strips the border texels and keeps the inner image
        width, height = width - 2, (height - 2 if target != E.GL_TEXTURE_1D else 1)
        if target == E.GL_TEXTURE_3D:
            depth -= 2
            if rgba is not None:
                rgba = rgba[1:-1, 1:-1, 1:-1]
        elif rgba is not None:
            rgba = rgba[1:-1, 1:-1] if target != E.GL_TEXTURE_1D else rgba[:, 1:-1]
    pixels = None if rgba is None else expand(rgba, base)
    obj.upload(target, level, width, height, pixels, internal_format, base, depth=depth)


@_recorded
def _tex_image(ctx, function, target, level, internal_format, width, height, border, rgba, depth=1):
    _define(ctx, function, target, level, internal_format, width, height, border, rgba, depth)


@_recorded
def _tex_sub_image(ctx, function, target, level, x, y, width, height, rgba):
    obj = _bound(ctx, target)
    image = obj.level(level, target)
    if image is None:
        _fail(E.GL_INVALID_OPERATION, function, f"level {level} has no image to update")
    if x < 0 or y < 0 or x + width > image.width or y + height > image.height:
        _fail(E.GL_INVALID_VALUE, function, "the region lies outside the level image")
    if width and height:
        obj.upload_sub(target, level, x, y, width, height, expand(rgba, image.base_format))


_TARGETS_2D = (E.GL_TEXTURE_2D,) + CUBE_FACES


def _validate_image(ctx, function, target, targets, level, internal_format, width, height, border,
                    format_type=None):
    """Mesa's order (texture_error_check): target, level, border, negative sizes, then the
    client format and type (returned checked, when given), the internal format, and only then
    whether the dimensions are legal."""
    _outside_begin(ctx, function)
    target = _enum(target, targets, function, "texture target")
    level = _check_level(function, level)
    if int(border) not in (0, 1):
        _fail(E.GL_INVALID_VALUE, function, f"border must be 0 or 1, got {int(border)}")
    if int(width) < 0 or int(height) < 0:
        _fail(E.GL_INVALID_VALUE, function, "negative width or height")
    checked = _check_format_type(function, *format_type) if format_type is not None else None
    _internal_format(function, internal_format)
    border = _check_size(function, level, border, width, height)
    if target in CUBE_FACES and int(width) != int(height):
        _fail(E.GL_INVALID_VALUE, function, "cube map faces must be square")
    return target, level, border, checked


_PROXIES = (E.GL_PROXY_TEXTURE_1D, E.GL_PROXY_TEXTURE_2D, E.GL_PROXY_TEXTURE_CUBE_MAP, E.GL_PROXY_TEXTURE_3D)
MAX_3D_LEVELS = 12  # 2048³, as llvmpipe


def _proxy_image(ctx, function, target, level, internal_format, sizes, border, fmt, gl_type):
    """glTexImage* on a proxy target: the level parameters say whether the image would fit
    (all zero when it would not), with no image and no error for a size GL cannot hold."""
    level = _check_level(function, level)
    border = int(border)
    if border not in (0, 1):
        _fail(E.GL_INVALID_VALUE, function, f"border must be 0 or 1, got {border}")
    if any(int(size) < 0 for size in sizes):
        _fail(E.GL_INVALID_VALUE, function, "negative width or height")
    internal_format, base = _internal_format(function, internal_format)
    _check_format_type(function, fmt, gl_type)
    limit = (1 << (MAX_3D_LEVELS - 1)) if target == E.GL_PROXY_TEXTURE_3D else MAX_SIZE
    fits = all(2 * border <= int(size) and int(size) - 2 * border <= (limit >> level) for size in sizes)
    if target == E.GL_PROXY_TEXTURE_CUBE_MAP and len(set(int(v) for v in sizes)) != 1:
        fits = False
    width, height = (int(sizes[0]) - 2 * border, (int(sizes[1]) - 2 * border) if len(sizes) > 1 else 1)
    depth = int(sizes[2]) - 2 * border if len(sizes) > 2 else 1
    ctx.textures.proxies[(target, level)] = (
        LevelImage(width, height, internal_format, base, border, depth) if fits else None)


def _unpacked(ctx, pixels, width, height, fmt, gl_type):
    """The client image, decoded with the unpack state in force now, or None when there is none
    or the call's arguments cannot describe one (it then fails with its GL error when it runs)."""
    if pixels is None or int(fmt) not in _FORMATS or int(gl_type) not in _TYPES:
        return None
    if not (0 <= int(width) <= MAX_SIZE + 2 and 0 <= int(height) <= MAX_SIZE + 2):
        return None  # an illegal size: never allocate for it, the call fails when it runs
    return decode_pixels(pixels, int(width), int(height), int(fmt), int(gl_type), ctx.textures.unpack)


@_recorded
def _checked_tex_image(ctx, function, targets, target, level, internalformat, width, height, border, fmt, gl_type,
                       rgba):
    """glTexImage1D/2D once its pixels are decoded. Recorded as it stands while a list compiles:
    Mesa unpacks the image at compile time and validates the call when the list runs."""
    check_height = height if targets != (E.GL_TEXTURE_1D,) else 1 + 2 * int(border)
    target, level, border, _ = _validate_image(ctx, function, target, targets, level, internalformat, width,
                                               check_height, border, (fmt, gl_type))
    if _bound(ctx, target).immutable_levels:  # glTexStorage's levels cannot be redefined
        _fail(E.GL_INVALID_OPERATION, function, "the texture is immutable (glTexStorage)")
    _define(ctx, function, target, level, internalformat, int(width), int(height), border, rgba)


@_entry
def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels=None):
    ctx = current()
    if int(target) in (E.GL_PROXY_TEXTURE_2D, E.GL_PROXY_TEXTURE_CUBE_MAP):
        _outside_begin(ctx, "glTexImage2D")
        return _proxy_image(ctx, "glTexImage2D", int(target), level, internalformat, (width, height), border,
                            format, type)
    rgba = _unpacked(ctx, pixels, width, height, format, type)
    _checked_tex_image("glTexImage2D", _TARGETS_2D, target, level, internalformat, width, height, border,
                       format, type, rgba)


@_entry
def glTexImage1D(target, level, internalformat, width, border, format, type, pixels=None):
    ctx = current()
    if int(target) == E.GL_PROXY_TEXTURE_1D:
        _outside_begin(ctx, "glTexImage1D")
        return _proxy_image(ctx, "glTexImage1D", int(target), level, internalformat, (width,), border,
                            format, type)
    rgba = _unpacked(ctx, pixels, width, 1, format, type)
    _checked_tex_image("glTexImage1D", (E.GL_TEXTURE_1D,), target, level, internalformat, width, 1, border,
                       format, type, rgba)


def _validate_sub(ctx, function, target, targets, level, width, height):
    _outside_begin(ctx, function)
    target = _enum(target, targets, function, "texture target")
    level = _check_level(function, level)
    if int(width) < 0 or int(height) < 0:
        _fail(E.GL_INVALID_VALUE, function, "negative width or height")
    return target, level


@_entry
def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels):
    ctx = current()
    target, level = _validate_sub(ctx, "glTexSubImage2D", target, _TARGETS_2D, level, width, height)
    fmt, gl_type = _check_format_type("glTexSubImage2D", format, type)
    obj = _bound(ctx, target)
    if obj.level(level, target) is None:
        _fail(E.GL_INVALID_OPERATION, "glTexSubImage2D", f"level {level} has no image to update")
    width, height = int(width), int(height)
    rgba = decode_pixels(pixels, width, height, fmt, gl_type, ctx.textures.unpack)
    _tex_sub_image("glTexSubImage2D", target, level, int(xoffset), int(yoffset), width, height, rgba)


@_entry
def glTexSubImage1D(target, level, xoffset, width, format, type, pixels):
    ctx = current()
    target, level = _validate_sub(ctx, "glTexSubImage1D", target, (E.GL_TEXTURE_1D,), level, width, 1)
    fmt, gl_type = _check_format_type("glTexSubImage1D", format, type)
    if _bound(ctx, target).level(level) is None:
        _fail(E.GL_INVALID_OPERATION, "glTexSubImage1D", f"level {level} has no image to update")
    rgba = decode_pixels(pixels, int(width), 1, fmt, gl_type, ctx.textures.unpack)
    _tex_sub_image("glTexSubImage1D", target, level, int(xoffset), 0, int(width), 1, rgba)


@_entry
def glTexImage3D(target, level, internalformat, width, height, depth, border, format, type, pixels=None):
    ctx = current()
    _outside_begin(ctx, "glTexImage3D")
    if int(target) == E.GL_PROXY_TEXTURE_3D:
        return _proxy_image(ctx, "glTexImage3D", int(target), level, internalformat, (width, height, depth),
                            border, format, type)
    target = _enum(target, (E.GL_TEXTURE_3D,), "glTexImage3D", "texture target")
    level = int(level)
    if not 0 <= level < MAX_3D_LEVELS:
        _fail(E.GL_INVALID_VALUE, "glTexImage3D", f"level {level} outside [0, {MAX_3D_LEVELS - 1}]")
    border = int(border)
    if border not in (0, 1):
        _fail(E.GL_INVALID_VALUE, "glTexImage3D", f"border must be 0 or 1, got {border}")
    for size in (width, height, depth):
        if int(size) < 2 * border or int(size) - 2 * border > ((1 << (MAX_3D_LEVELS - 1)) >> level):
            _fail(E.GL_INVALID_VALUE, "glTexImage3D", f"size {int(size)} is out of range for level {level}")
    _internal_format("glTexImage3D", internalformat)
    fmt, gl_type = _check_format_type("glTexImage3D", format, type)
    width, height, depth = int(width), int(height), int(depth)
    rgba = None if pixels is None else decode_pixels(pixels, width, height, fmt, gl_type, ctx.textures.unpack,
                                                     depth=depth)
    _tex_image("glTexImage3D", target, level, internalformat, width, height, border, rgba, depth)


@_recorded
def _tex_sub_image_3d(ctx, level, x, y, z, width, height, depth, rgba):
    obj = _bound(ctx, E.GL_TEXTURE_3D)
    image = obj.level(level)
    if image is None:
        _fail(E.GL_INVALID_OPERATION, "glTexSubImage3D", f"level {level} has no image to update")
    if (min(x, y, z) < 0 or x + width > image.width or y + height > image.height
            or z + depth > image.depth):
        _fail(E.GL_INVALID_VALUE, "glTexSubImage3D", "the region lies outside the level image")
    if width and height and depth:
        obj.upload_sub(E.GL_TEXTURE_3D, level, x, y, width, height, expand(rgba, image.base_format), z, depth)


@_entry
def glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels):
    ctx = current()
    target, level = _validate_sub(ctx, "glTexSubImage3D", target, (E.GL_TEXTURE_3D,), level, width, height)
    if int(depth) < 0:
        _fail(E.GL_INVALID_VALUE, "glTexSubImage3D", "negative depth")
    fmt, gl_type = _check_format_type("glTexSubImage3D", format, type)
    if _bound(ctx, target).level(level) is None:
        _fail(E.GL_INVALID_OPERATION, "glTexSubImage3D", f"level {level} has no image to update")
    rgba = decode_pixels(pixels, int(width), int(height), fmt, gl_type, ctx.textures.unpack, depth=int(depth))
    _tex_sub_image_3d(level, int(xoffset), int(yoffset), int(zoffset), int(width), int(height), int(depth), rgba)


def _read_framebuffer(ctx, x, y, width, height):
    """Framebuffer pixels (bottom row first) as RGBA bytes; outside the buffer reads 0."""
    out = np.zeros((height, width, 4), np.uint8)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, ctx.width), min(y + height, ctx.height)
    if x1 > x0 and y1 > y0:
        ctx.raw.glBindFramebuffer(E.GL_FRAMEBUFFER, ctx.framebuffer)
        pixels = ctx.renderer.read_pixels(x0, y0, x1 - x0, y1 - y0)
        out[y0 - y:y1 - y, x0 - x:x1 - x] = pixels
    return out


@_recorded
def _copy_tex_image(ctx, target, level, internal_format, x, y, width, height, border):
    rgba = _read_framebuffer(ctx, x, y, width, height)
    _define(ctx, "glCopyTexImage2D", target, level, internal_format, width, height, border, rgba)


@_recorded
def _copy_tex_sub_image(ctx, target, level, xoffset, yoffset, x, y, width, height):
    obj = _bound(ctx, target)
    image = obj.level(level, target)
    if image is None:
        _fail(E.GL_INVALID_OPERATION, "glCopyTexSubImage2D", f"level {level} has no image to update")
    if xoffset < 0 or yoffset < 0 or xoffset + width > image.width or yoffset + height > image.height:
        _fail(E.GL_INVALID_VALUE, "glCopyTexSubImage2D", "the region lies outside the level image")
    if width and height:
        rgba = _read_framebuffer(ctx, x, y, width, height)
        obj.upload_sub(target, level, xoffset, yoffset, width, height, expand(rgba, image.base_format))


@_entry
def glCopyTexImage2D(target, level, internalformat, x, y, width, height, border):
    """Framebuffer → texture level (the context's colour buffer; also into cube faces)."""
    ctx = current()
    target, level, border, _ = _validate_image(ctx, "glCopyTexImage2D", target, _TARGETS_2D, level,
                                            internalformat, width, height, border)
    _copy_tex_image(target, level, internalformat, int(x), int(y), int(width), int(height), border)


@_entry
def glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height):
    ctx = current()
    target, level = _validate_sub(ctx, "glCopyTexSubImage2D", target, _TARGETS_2D, level, width, height)
    _copy_tex_sub_image(target, level, int(xoffset), int(yoffset), int(x), int(y), int(width), int(height))


@_recorded
def _copy_tex_image_1d(ctx, level, internal_format, x, y, width, border):
    rgba = _read_framebuffer(ctx, x, y, width, 1)
    _define(ctx, "glCopyTexImage1D", E.GL_TEXTURE_1D, level, internal_format, width, 1, border, rgba)


@_entry
def glCopyTexImage1D(target, level, internalformat, x, y, width, border):
    ctx = current()
    target, level, border, _ = _validate_image(ctx, "glCopyTexImage1D", target, (E.GL_TEXTURE_1D,), level,
                                            internalformat, width, 1 + 2 * int(border), border)
    _copy_tex_image_1d(level, internalformat, int(x), int(y), int(width), border)


@_recorded
def _copy_tex_sub_image_1d(ctx, level, xoffset, x, y, width):
    obj = _bound(ctx, E.GL_TEXTURE_1D)
    image = obj.level(level)
    if image is None:
        _fail(E.GL_INVALID_OPERATION, "glCopyTexSubImage1D", f"level {level} has no image to update")
    if xoffset < 0 or xoffset + width > image.width:
        _fail(E.GL_INVALID_VALUE, "glCopyTexSubImage1D", "the region lies outside the level image")
    if width:
        rgba = _read_framebuffer(ctx, x, y, width, 1)
        obj.upload_sub(E.GL_TEXTURE_1D, level, xoffset, 0, width, 1, expand(rgba, image.base_format))


@_entry
def glCopyTexSubImage1D(target, level, xoffset, x, y, width):
    ctx = current()
    target, level = _validate_sub(ctx, "glCopyTexSubImage1D", target, (E.GL_TEXTURE_1D,), level, width, 1)
    _copy_tex_sub_image_1d(level, int(xoffset), int(x), int(y), int(width))


@_entry
def glPrioritizeTextures(*args):
    """glPrioritizeTextures(textures, priorities) as PyOpenGL, or (n, textures, priorities)."""
    ctx = current()
    _outside_begin(ctx, "glPrioritizeTextures")
    if len(args) == 3:
        if int(args[0]) < 0:
            _fail(E.GL_INVALID_VALUE, "glPrioritizeTextures", "negative count")
        names = _names(args[:2], "glPrioritizeTextures")
        priorities = np.asarray(args[2], np.float64).ravel()[:len(names)]
    else:
        names = _names(args[:1], "glPrioritizeTextures")
        priorities = np.asarray(args[1], np.float64).ravel()
    for name, priority in zip(names, priorities):
        obj = ctx.textures.objects.get(name)
        if obj is not None:
            obj.priority = min(max(float(priority), 0.0), 1.0)


@_entry
def glAreTexturesResident(*args):
    """As PyOpenGL: (textures), (textures, output), (n, textures) or (n, textures, output);
    every texture is resident here, so the returned GLboolean array is all GL_TRUE."""
    ctx = current()
    _outside_begin(ctx, "glAreTexturesResident")
    output = None
    if len(args) == 1:
        names = _names(args, "glAreTexturesResident")
    elif len(args) == 2 and np.ndim(args[0]) == 0:
        names = _names(args, "glAreTexturesResident")
    elif len(args) == 2:
        names, output = _names(args[:1], "glAreTexturesResident"), args[1]
    elif len(args) == 3:
        names, output = _names(args[:2], "glAreTexturesResident"), args[2]
    else:
        raise TypeError("Expected 1 to 3 arguments to glAreTexturesResident")
    for name in names:
        if name == 0 or name not in ctx.textures.objects:
            _fail(E.GL_INVALID_VALUE, "glAreTexturesResident", f"{name} is not a texture")
    if output is None:
        return np.ones(len(names), np.uint8)
    for i in range(len(names)):
        output[i] = 1
    return output


def _texel_to_rgba(texel, base):
    """Stored (expanded) texel → the RGBA that glGetTexImage packs (GL 2.1 table 6.1)."""
    out = texel.astype(np.float64) / 255.0
    if base in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_INTENSITY):
        out[..., 1:3] = 0.0
        if base == E.GL_LUMINANCE:
            out[..., 3] = 1.0
        elif base == E.GL_INTENSITY:
            out[..., 3] = 1.0
    return out


@_entry
def glGetTexImage(target, level, format, type, array=None, outputType=bytes):
    """As PyOpenGL: bytes for GL_UNSIGNED_BYTE, else an array shaped (width, height[, components])."""
    ctx = current()
    _outside_begin(ctx, "glGetTexImage")
    target = _enum(target, (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D) + CUBE_FACES, "glGetTexImage",
                   "texture target")
    level = _check_level("glGetTexImage", level)
    fmt, gl_type = _check_format_type("glGetTexImage", format, type)
    obj = _bound(ctx, target)
    image = obj.level(level, target)
    if image is None:
        return b"" if gl_type == E.GL_UNSIGNED_BYTE else np.zeros((0, 0, _FORMATS[fmt][0]), _TYPES[gl_type][0])
    pack = ctx.textures.pack
    if array is None:
        # PyOpenGL's SetupPixelRead resets these (for the image's rank) before reading, and
        # they stay set: glenv does the same so later reads agree with PyOpenGL on Mesa
        pack.update(swap_bytes=False, lsb_first=False, alignment=1)
        if target == E.GL_TEXTURE_1D:
            pack.update(row_length=0, skip_rows=0)
        elif target != E.GL_TEXTURE_3D:
            pack.update(skip_images=0, image_height=0)
    texels = obj.read(target, level)
    if target == E.GL_TEXTURE_3D:  # the slices one after another, as rows of one tall image
        texels = texels.reshape(image.depth * image.height, image.width, 4)
    rgba = _texel_to_rgba(texels, image.base_format)
    data, values = _pack(rgba, fmt, gl_type, pack)
    if array is not None:  # PyOpenGL's output array: GL's packed bytes written into it
        return _into(array, np.frombuffer(data, values.dtype))
    if gl_type == E.GL_UNSIGNED_BYTE and outputType is bytes:
        return data
    # PyOpenGL allocates (width, height[, components]) and lets GL fill it row by row
    shape = (image.width,) + ((image.height,) if target != E.GL_TEXTURE_1D else ())
    shape += (image.depth,) if target == E.GL_TEXTURE_3D else ()
    shape += (values.shape[-1],) if values.shape[-1] > 1 else ()
    return values.reshape(shape)


_LEVEL_SIZES = {E.GL_TEXTURE_RED_SIZE: "r", E.GL_TEXTURE_GREEN_SIZE: "g", E.GL_TEXTURE_BLUE_SIZE: "b",
                E.GL_TEXTURE_ALPHA_SIZE: "a", E.GL_TEXTURE_LUMINANCE_SIZE: "l", E.GL_TEXTURE_INTENSITY_SIZE: "i",
                E.GL_TEXTURE_DEPTH_SIZE: "d"}
_CHANNELS = {E.GL_ALPHA: "a", E.GL_LUMINANCE: "l", E.GL_LUMINANCE_ALPHA: "la", E.GL_INTENSITY: "i",
             E.GL_RGB: "rgb", E.GL_RGBA: "rgba"}


def _level_parameter(function, target, level, pname):
    ctx = current()
    _outside_begin(ctx, function)
    target = _enum(target, (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D) + CUBE_FACES + _PROXIES, function,
                   "texture target")
    level = _check_level(function, level)
    pname = int(pname)
    known = (E.GL_TEXTURE_WIDTH, E.GL_TEXTURE_HEIGHT, E.GL_TEXTURE_DEPTH, E.GL_TEXTURE_INTERNAL_FORMAT,
             E.GL_TEXTURE_BORDER, E.GL_TEXTURE_COMPRESSED) + tuple(_LEVEL_SIZES)
    if pname not in known:
        _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a texture level parameter")
    if target in _PROXIES:
        image = ctx.textures.proxies.get((target, level))
    else:
        obj = _bound(ctx, target)
        image = obj.level(level, target) if obj is not None else None
    if image is None:
        return E.GL_RGBA if pname == E.GL_TEXTURE_INTERNAL_FORMAT else 0  # as Mesa for no image
    if pname == E.GL_TEXTURE_WIDTH:
        return image.width
    if pname == E.GL_TEXTURE_HEIGHT:
        return image.height
    if pname == E.GL_TEXTURE_DEPTH:
        return image.depth
    if pname == E.GL_TEXTURE_INTERNAL_FORMAT:
        return image.internal_format
    if pname in (E.GL_TEXTURE_BORDER, E.GL_TEXTURE_COMPRESSED):
        return 0
    return 8 if _LEVEL_SIZES[pname] in _CHANNELS[image.base_format] else 0


@_output
@_entry
def glGetTexLevelParameteriv(target, level, pname):
    return int(_level_parameter("glGetTexLevelParameteriv", target, level, pname))


@_output
@_entry
def glGetTexLevelParameterfv(target, level, pname):
    return float(_level_parameter("glGetTexLevelParameterfv", target, level, pname))


glGetTexLevelParameteri = glGetTexLevelParameteriv
glGetTexLevelParameterf = glGetTexLevelParameterfv


# -- texture parameters -------------------------------------------------------------------
_WRAP_PNAMES = {E.GL_TEXTURE_WRAP_S: 0, E.GL_TEXTURE_WRAP_T: 1, E.GL_TEXTURE_WRAP_R: 2}
_SCALAR_PNAMES = (E.GL_TEXTURE_MIN_FILTER, E.GL_TEXTURE_MAG_FILTER, E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T,
                  E.GL_TEXTURE_WRAP_R, E.GL_TEXTURE_MIN_LOD, E.GL_TEXTURE_MAX_LOD, E.GL_TEXTURE_BASE_LEVEL,
                  E.GL_TEXTURE_MAX_LEVEL, E.GL_GENERATE_MIPMAP, E.GL_TEXTURE_PRIORITY, E.GL_TEXTURE_LOD_BIAS,
                  E.GL_TEXTURE_MAX_ANISOTROPY)


@_recorded
def _tex_parameter(ctx, function, target, pname, values, vector, integer):
    target = _enum(target, _PARAM_TARGETS, function, "texture target")
    pname = int(pname)
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        if not vector:
            _fail(E.GL_INVALID_ENUM, function, "GL_TEXTURE_BORDER_COLOR needs the vector form")
        values = _padded(values, (0.0, 0.0, 0.0, 0.0), function)  # short: GL's default for the rest
        color = [v / 2147483647.0 for v in values[:4]] if integer else list(values[:4])
        setting = ("border_color", tuple(min(max(float(v), 0.0), 1.0) for v in color))
    elif pname in _SCALAR_PNAMES:
        value = values[0]
        if pname == E.GL_TEXTURE_MIN_FILTER:
            setting = ("min_filter", _enum(value, MIN_FILTERS, function, "minification filter"))
        elif pname == E.GL_TEXTURE_MAG_FILTER:
            setting = ("mag_filter", _enum(value, MAG_FILTERS, function, "magnification filter"))
        elif pname in _WRAP_PNAMES:
            setting = (pname, _enum(value, WRAP_MODES, function, "wrap mode"))
        elif pname in (E.GL_TEXTURE_BASE_LEVEL, E.GL_TEXTURE_MAX_LEVEL):
            if value < 0:
                _fail(E.GL_INVALID_VALUE, function, "texture levels must not be negative")
            setting = ("base_level" if pname == E.GL_TEXTURE_BASE_LEVEL else "max_level", int(value))
        elif pname == E.GL_TEXTURE_MIN_LOD:
            setting = ("min_lod", float(value))
        elif pname == E.GL_TEXTURE_MAX_LOD:
            setting = ("max_lod", float(value))
        elif pname == E.GL_TEXTURE_LOD_BIAS:
            setting = ("lod_bias", float(value))
        elif pname == E.GL_GENERATE_MIPMAP:
            setting = ("generate_mipmap", bool(value))
        elif pname == E.GL_TEXTURE_MAX_ANISOTROPY:
            if value < 1.0:  # as Mesa's set_tex_parameterf
                _fail(E.GL_INVALID_VALUE, function, "GL_TEXTURE_MAX_ANISOTROPY must be at least 1")
            setting = ("max_anisotropy", min(float(value), MAX_ANISOTROPY))
        else:
            setting = ("priority", min(max(float(value), 0.0), 1.0))
    else:
        _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a texture parameter")
    obj = ctx.textures.resolve(target, _unit(ctx).bindings[target])
    field, value = setting
    if isinstance(field, int):
        obj.wrap[_WRAP_PNAMES[field]] = value
    else:
        setattr(obj, field, value)
    obj.touch()


def glTexParameteri(target, pname, param):
    _tex_parameter("glTexParameteri", target, pname, (int(param),), False, True)


def glTexParameterf(target, pname, param):
    _tex_parameter("glTexParameterf", target, pname, (float(param),), False, False)


def glTexParameteriv(target, pname, params):
    _tex_parameter("glTexParameteriv", target, pname, _scalar_or_vector(params), True, True)


def glTexParameterfv(target, pname, params):
    """glTexParameter with a vector; a vector shorter than GL reads gets GL's default for the missing components
    (PyOpenGL passes the short array on and Mesa reads past it)."""
    _tex_parameter("glTexParameterfv", target, pname, _scalar_or_vector(params), True, False)


def glTexParameter(target, pname, params):
    """PyOpenGL's suffix-less form: a sequence is the vector form, a number the scalar one."""
    if np.ndim(params) == 0:
        (glTexParameteri if isinstance(params, (int, np.integer)) else glTexParameterf)(target, pname, params)
    else:
        glTexParameterfv(target, pname, params)


def _get_tex_parameter(function, target, pname):
    ctx = current()
    _outside_begin(ctx, function)
    target = _enum(target, _PARAM_TARGETS, function, "texture target")
    obj = ctx.textures.resolve(target, _unit(ctx).bindings[target])
    pname = int(pname)
    table = {
        E.GL_TEXTURE_MIN_FILTER: obj.min_filter, E.GL_TEXTURE_MAG_FILTER: obj.mag_filter,
        E.GL_TEXTURE_WRAP_S: obj.wrap[0], E.GL_TEXTURE_WRAP_T: obj.wrap[1], E.GL_TEXTURE_WRAP_R: obj.wrap[2],
        E.GL_TEXTURE_BORDER_COLOR: obj.border_color, E.GL_TEXTURE_MIN_LOD: obj.min_lod,
        E.GL_TEXTURE_MAX_LOD: obj.max_lod, E.GL_TEXTURE_BASE_LEVEL: obj.base_level,
        E.GL_TEXTURE_MAX_LEVEL: obj.max_level, E.GL_GENERATE_MIPMAP: int(obj.generate_mipmap),
        E.GL_TEXTURE_PRIORITY: obj.priority, E.GL_TEXTURE_LOD_BIAS: obj.lod_bias,
        E.GL_TEXTURE_RESIDENT: 1, E.GL_TEXTURE_MAX_ANISOTROPY: obj.max_anisotropy,
        E.GL_TEXTURE_IMMUTABLE_FORMAT: int(bool(obj.immutable_levels)), E.GL_TEXTURE_IMMUTABLE_LEVELS: obj.immutable_levels,
    }
    if pname not in table:
        _fail(E.GL_INVALID_ENUM, function, f"{pname:#x} is not a texture parameter")
    return table[pname]


@_output
@_entry
def glGetTexParameterfv(target, pname):
    value = _get_tex_parameter("glGetTexParameterfv", target, pname)
    return np.asarray(value, np.float32) if isinstance(value, tuple) else np.float32(value)


@_output
@_entry
def glGetTexParameteriv(target, pname):
    value = _get_tex_parameter("glGetTexParameteriv", target, pname)
    if isinstance(value, tuple):
        return np.asarray(np.round(np.asarray(value) * 2147483647.0), np.int64).astype(np.int32)
    return np.int32(round(value))


@_entry
def glGenerateMipmap(target):
    """GL 3.0: the levels above the base made from it (Mesa's genmipmap.c, its checks in its order);
    not compiled into display lists (Mesa's dlist.c has no save_GenerateMipmap)."""
    ctx = current()
    _outside_begin(ctx, "glGenerateMipmap")
    target = _enum(target, _BIND_TARGETS, "glGenerateMipmap", "texture target")
    obj = _bound(ctx, target)
    if obj.base_level >= obj.max_level:
        return  # nothing to do, no error
    if target == E.GL_TEXTURE_CUBE_MAP and not obj.base_complete():
        _fail(E.GL_INVALID_OPERATION, "glGenerateMipmap", "incomplete cube map")
    base = obj.level(obj.base_level, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X if target == E.GL_TEXTURE_CUBE_MAP else None)
    if base is None or base.width == 0:
        _fail(E.GL_INVALID_OPERATION, "glGenerateMipmap", "zero size base image")
    if base.base_format == E.GL_DEPTH_STENCIL:  # Mesa's _mesa_is_depthstencil_format (plain depth is fine)
        _fail(E.GL_INVALID_OPERATION, "glGenerateMipmap", "invalid internal format (depth-stencil)")
    obj.generate_levels()
    obj.touch()


# unsized internal formats: glTexStorage takes sized ones only (Mesa's _mesa_is_legal_tex_storage_format)
_UNSIZED = frozenset((1, 2, 3, 4, E.GL_ALPHA, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_INTENSITY, E.GL_RGB,
                      E.GL_RGBA, E.GL_RED, E.GL_RG, E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL))


@_entry
def glTexStorage2D(target, levels, internalformat, width, height):
    """GL 4.2 (ARB_texture_storage): all `levels` levels of a 2D or cube texture allocated at once
    and made immutable; Mesa's checks in its order (texstorage.c)."""
    ctx = current()
    _outside_begin(ctx, "glTexStorage2D")
    target = _enum(target, (E.GL_TEXTURE_2D, E.GL_TEXTURE_CUBE_MAP), "glTexStorage2D", "texture target")
    if int(internalformat) in _UNSIZED or int(internalformat) not in BASE_FORMATS:
        _fail(E.GL_INVALID_ENUM, "glTexStorage2D", f"{int(internalformat):#x} is not a sized internal format")
    width, height, levels = int(width), int(height), int(levels)
    if width < 1 or height < 1:
        _fail(E.GL_INVALID_VALUE, "glTexStorage2D", "width and height must be at least 1")
    if levels < 1:
        _fail(E.GL_INVALID_VALUE, "glTexStorage2D", "levels must be at least 1")
    if levels > MAX_TEXTURE_LEVELS or levels > max(width, height).bit_length():
        _fail(E.GL_INVALID_OPERATION, "glTexStorage2D", f"{levels} levels for a {width}x{height} image")
    if target == E.GL_TEXTURE_CUBE_MAP and width != height:
        _fail(E.GL_INVALID_VALUE, "glTexStorage2D", "cube map faces must be square")
    if width > MAX_SIZE or height > MAX_SIZE:
        _fail(E.GL_INVALID_VALUE, "glTexStorage2D", "size beyond GL_MAX_TEXTURE_SIZE")
    obj = _bound(ctx, target)
    if obj.name == 0:
        _fail(E.GL_INVALID_OPERATION, "glTexStorage2D", "the default texture object cannot be immutable")
    if obj.immutable_levels:
        _fail(E.GL_INVALID_OPERATION, "glTexStorage2D", "the texture is immutable already")
    base = BASE_FORMATS[int(internalformat)]
    faces = CUBE_FACES if target == E.GL_TEXTURE_CUBE_MAP else (target,)
    for level in range(levels):
        for face in faces:
            obj.upload(face, level, max(1, width >> level), max(1, height >> level), None, int(internalformat), base)
    obj.immutable_levels = levels
    obj.touch()
