"""Texture objects: names, level images, formats, parameters, completeness and binding.

Storage: every GL 1.x base format is kept as an RGBA8 GL texture holding the *expanded*
texel (REFERENCE.md §4): ALPHA (0,0,0,A), LUMINANCE (L,L,L,1), LUMINANCE_ALPHA (L,L,L,A),
INTENSITY (I,I,I,I), RGB (R,G,B,1). Filtering the expanded values is the same as filtering
the components and expanding afterwards, so texenv sees exactly the GL texel, the border
colour can be rebased the way Mesa does (st_translate_color), and no texture swizzle is needed.
The texture itself lives in core GL through rawgl (level by level, as GL 1.x specifies it);
this module keeps the Python-side description that completeness and queries need.

GL_CLAMP (not core): under LINEAR filtering it is CLAMP_TO_BORDER plus a [0,1] clamp of the
coordinate in the shader (`clamp_mask`, part of the ShaderKey); under NEAREST it samples as
CLAMP_TO_EDGE, which is what llvmpipe does for PIPE_TEX_WRAP_CLAMP with nearest filtering.
"""
import copy
import ctypes

from . import enums as E
from ._lazy import lazy_numpy

np = lazy_numpy(__name__)

CUBE_FACES = tuple(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6))
TARGETS = (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP)
MIPMAP_FILTERS = (E.GL_NEAREST_MIPMAP_NEAREST, E.GL_LINEAR_MIPMAP_NEAREST, E.GL_NEAREST_MIPMAP_LINEAR,
                  E.GL_LINEAR_MIPMAP_LINEAR)
MIN_FILTERS = (E.GL_NEAREST, E.GL_LINEAR) + MIPMAP_FILTERS
MAG_FILTERS = (E.GL_NEAREST, E.GL_LINEAR)
WRAP_MODES = (E.GL_REPEAT, E.GL_CLAMP, E.GL_CLAMP_TO_EDGE, E.GL_CLAMP_TO_BORDER, E.GL_MIRRORED_REPEAT)
_LINEAR_ISH = (E.GL_LINEAR, E.GL_LINEAR_MIPMAP_NEAREST, E.GL_LINEAR_MIPMAP_LINEAR)

# internal format -> base format (GL 1.x table 3.15 plus the 1-4 component counts)
BASE_FORMATS = {
    1: E.GL_LUMINANCE, 2: E.GL_LUMINANCE_ALPHA, 3: E.GL_RGB, 4: E.GL_RGBA,
    E.GL_ALPHA: E.GL_ALPHA, E.GL_ALPHA4: E.GL_ALPHA, E.GL_ALPHA8: E.GL_ALPHA, E.GL_ALPHA12: E.GL_ALPHA,
    E.GL_ALPHA16: E.GL_ALPHA,
    E.GL_LUMINANCE: E.GL_LUMINANCE, E.GL_LUMINANCE4: E.GL_LUMINANCE, E.GL_LUMINANCE8: E.GL_LUMINANCE,
    E.GL_LUMINANCE12: E.GL_LUMINANCE, E.GL_LUMINANCE16: E.GL_LUMINANCE,
    E.GL_LUMINANCE_ALPHA: E.GL_LUMINANCE_ALPHA, E.GL_LUMINANCE4_ALPHA4: E.GL_LUMINANCE_ALPHA,
    E.GL_LUMINANCE6_ALPHA2: E.GL_LUMINANCE_ALPHA, E.GL_LUMINANCE8_ALPHA8: E.GL_LUMINANCE_ALPHA,
    E.GL_LUMINANCE12_ALPHA4: E.GL_LUMINANCE_ALPHA, E.GL_LUMINANCE12_ALPHA12: E.GL_LUMINANCE_ALPHA,
    E.GL_LUMINANCE16_ALPHA16: E.GL_LUMINANCE_ALPHA,
    E.GL_INTENSITY: E.GL_INTENSITY, E.GL_INTENSITY4: E.GL_INTENSITY, E.GL_INTENSITY8: E.GL_INTENSITY,
    E.GL_INTENSITY12: E.GL_INTENSITY, E.GL_INTENSITY16: E.GL_INTENSITY,
    E.GL_RGB: E.GL_RGB, E.GL_R3_G3_B2: E.GL_RGB, E.GL_RGB4: E.GL_RGB, E.GL_RGB5: E.GL_RGB, E.GL_RGB8: E.GL_RGB,
    E.GL_RGB10: E.GL_RGB, E.GL_RGB12: E.GL_RGB, E.GL_RGB16: E.GL_RGB,
    E.GL_RGBA: E.GL_RGBA, E.GL_RGBA2: E.GL_RGBA, E.GL_RGBA4: E.GL_RGBA, E.GL_RGB5_A1: E.GL_RGBA,
    E.GL_RGBA8: E.GL_RGBA, E.GL_RGB10_A2: E.GL_RGBA, E.GL_RGBA12: E.GL_RGBA, E.GL_RGBA16: E.GL_RGBA,
}


def expand(rgba, base_format):
    """RGBA pixels (after GL's conversion to RGBA; floats in [0,1] or bytes) → the base
    format's texel, as RGBA of the same type.

    Table 3.15: LUMINANCE and INTENSITY take R; ALPHA keeps A; RGB drops A (reads 1)."""
    if base_format == E.GL_RGBA:
        return rgba
    one = 255 if rgba.dtype == np.uint8 else 1.0
    out = np.empty_like(rgba)
    r, a = rgba[..., 0], rgba[..., 3]
    if base_format == E.GL_ALPHA:
        out[..., :3] = 0
        out[..., 3] = a
    elif base_format == E.GL_LUMINANCE:
        out[..., :3] = r[..., None]
        out[..., 3] = one
    elif base_format == E.GL_LUMINANCE_ALPHA:
        out[..., :3] = r[..., None]
        out[..., 3] = a
    elif base_format == E.GL_INTENSITY:
        out[...] = r[..., None]
    else:  # RGB
        out[..., :3] = rgba[..., :3]
        out[..., 3] = one
    return out


def to_unorm8(values):
    """[0,1] floats → bytes, rounded to nearest as Mesa's _mesa_float_to_unorm."""
    return np.rint(np.clip(values, 0.0, 1.0) * 255.0).astype(np.uint8)


class LevelImage:
    __slots__ = ("width", "height", "internal_format", "base_format", "border", "depth")

    def __init__(self, width, height, internal_format, base_format, border=0, depth=1):
        self.width, self.height, self.depth = width, height, depth
        self.internal_format, self.base_format, self.border = internal_format, base_format, border


class TextureObject:
    """One texture object: its GL name, its level images (face 0 except for cube maps) and
    parameters. `bind(unit)` makes it current on a GL texture unit with its parameters."""

    def __init__(self, registry, name, target):
        self.registry = registry
        self.name = name
        self.target = target
        self.images = {}  # (face index, level) -> LevelImage
        self.min_filter = E.GL_NEAREST_MIPMAP_LINEAR
        self.mag_filter = E.GL_LINEAR
        self.wrap = [E.GL_REPEAT, E.GL_REPEAT, E.GL_REPEAT]
        self.border_color = (0.0, 0.0, 0.0, 0.0)
        self.min_lod, self.max_lod = -1000.0, 1000.0
        self.base_level, self.max_level = 0, 1000
        self.lod_bias = 0.0
        self.generate_mipmap = False
        self.immutable_levels = 0  # glTexStorage's level count (0: a mutable texture)
        self.priority = 1.0
        self.max_anisotropy = 1.0  # EXT_texture_filter_anisotropic
        self.glo = 0
        self._dirty = True
        self._applied_bias = 0.0

    # -- GL storage ------------------------------------------------------------------------
    @property
    def raw(self):
        return self.registry.context.raw

    def _gl_target(self):
        return self.target

    def ensure(self):
        if not self.glo:
            name = ctypes.c_uint()
            self.raw.glGenTextures(1, ctypes.byref(name))
            self.glo = name.value
        return self.glo

    def bind_for_update(self):
        raw = self.raw
        raw.glActiveTexture(E.GL_TEXTURE0)
        raw.glBindTexture(self.target, self.ensure())
        for pname, value in ((E.GL_UNPACK_ALIGNMENT, 1), (E.GL_UNPACK_ROW_LENGTH, 0),
                             (E.GL_UNPACK_SKIP_ROWS, 0), (E.GL_UNPACK_SKIP_PIXELS, 0),
                             (E.GL_PACK_ALIGNMENT, 1), (E.GL_PACK_ROW_LENGTH, 0),
                             (E.GL_PACK_SKIP_ROWS, 0), (E.GL_PACK_SKIP_PIXELS, 0)):
            raw.glPixelStorei(pname, value)

    def upload(self, face_target, level, width, height, pixels, internal_format, base_format, border=0, depth=1):
        """Define one level image from RGBA float/uint8 pixels (rows bottom first) already expanded."""
        self.bind_for_update()
        data = None
        if pixels is not None:
            pixels = np.ascontiguousarray(pixels if pixels.dtype == np.uint8 else to_unorm8(pixels))
            data = pixels.ctypes.data_as(ctypes.c_void_p)
        if self.target == E.GL_TEXTURE_1D:
            self.raw.glTexImage1D(face_target, level, E.GL_RGBA8, width, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data)
        elif self.target == E.GL_TEXTURE_3D:
            self.raw.glTexImage3D(face_target, level, E.GL_RGBA8, width, height, depth, 0, E.GL_RGBA,
                                  E.GL_UNSIGNED_BYTE, data)
        else:
            self.raw.glTexImage2D(face_target, level, E.GL_RGBA8, width, height, 0, E.GL_RGBA,
                                  E.GL_UNSIGNED_BYTE, data)
        face = face_target - E.GL_TEXTURE_CUBE_MAP_POSITIVE_X if self.target == E.GL_TEXTURE_CUBE_MAP else 0
        self.images[(face, level)] = LevelImage(width, height, internal_format, base_format, border, depth)
        self._dirty = True
        self.after_change(level)

    def upload_sub(self, face_target, level, x, y, width, height, pixels, z=0, depth=1):
        self.bind_for_update()
        pixels = np.ascontiguousarray(pixels if pixels.dtype == np.uint8 else to_unorm8(pixels))
        data = pixels.ctypes.data_as(ctypes.c_void_p)
        if self.target == E.GL_TEXTURE_1D:
            self.raw.glTexSubImage1D(face_target, level, x, width, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data)
        elif self.target == E.GL_TEXTURE_3D:
            self.raw.glTexSubImage3D(face_target, level, x, y, z, width, height, depth, E.GL_RGBA,
                                     E.GL_UNSIGNED_BYTE, data)
        else:
            self.raw.glTexSubImage2D(face_target, level, x, y, width, height, E.GL_RGBA, E.GL_UNSIGNED_BYTE, data)
        self.after_change(level)

    def after_change(self, level):
        """GL_GENERATE_MIPMAP: a change to the base level regenerates the levels above it."""
        if not self.generate_mipmap or level != self.base_level or not self.base_complete():
            return
        self.generate_levels()

    def generate_levels(self):
        """The levels above the base made from it by the driver (glGenerateMipmap's work)."""
        base = self.level(self.base_level)
        self.bind_for_update()
        self._apply_parameters()  # glGenerateMipmap honours BASE/MAX_LEVEL
        self.raw.glGenerateMipmap(self.target)
        width, height, depth = base.width, base.height, base.depth
        level = self.base_level
        for face in range(self.faces):
            w, h, d, lv = width, height, depth, level
            while (w > 1 or h > 1 or d > 1) and lv < self.last_level:
                w, h, d, lv = max(1, w // 2), max(1, h // 2), max(1, d // 2), lv + 1
                self.images[(face, lv)] = LevelImage(w, h if self.target != E.GL_TEXTURE_1D else 1,
                                                     base.internal_format, base.base_format, 0, d)

    def read(self, face_target, level):
        """The stored level as an (H, W, 4) uint8 array (rows bottom first)."""
        image = self.level(level, face_target)
        out = np.zeros((image.depth, image.height, image.width, 4), np.uint8)
        self.bind_for_update()
        self.raw.glGetTexImage(face_target, level, E.GL_RGBA, E.GL_UNSIGNED_BYTE, out.ctypes.data_as(ctypes.c_void_p))
        return out if self.target == E.GL_TEXTURE_3D else out[0]

    # -- description -----------------------------------------------------------------------
    @property
    def faces(self):
        return 6 if self.target == E.GL_TEXTURE_CUBE_MAP else 1

    def level(self, level, face_target=None):
        face = 0
        if face_target is not None and self.target == E.GL_TEXTURE_CUBE_MAP:
            face = face_target - E.GL_TEXTURE_CUBE_MAP_POSITIVE_X
        return self.images.get((face, level))

    @property
    def base_format(self):
        image = self.level(self.base_level)
        return image.base_format if image is not None else E.GL_RGBA

    def base_complete(self):
        first = self.images.get((0, self.base_level))
        if first is None or first.width == 0 or first.height == 0 or first.depth == 0:
            return False
        for face in range(1, self.faces):
            other = self.images.get((face, self.base_level))
            if (other is None or (other.width, other.height) != (first.width, first.height)
                    or other.base_format != first.base_format):
                return False
        if self.target == E.GL_TEXTURE_CUBE_MAP and first.width != first.height:
            return False
        return True

    @property
    def last_level(self):
        """GL_TEXTURE_MAX_LEVEL as sampling uses it: an immutable texture stops at its last level
        (Mesa's _MaxLevel clamp to ImmutableLevels - 1)."""
        return min(self.max_level, self.immutable_levels - 1) if self.immutable_levels else self.max_level

    @property
    def complete(self):
        """GL's texture completeness (as Mesa's _mesa_test_texobj_completeness)."""
        if self.base_level > self.max_level or not self.base_complete():
            return False
        if self.min_filter not in MIPMAP_FILTERS:
            return True
        first = self.images[(0, self.base_level)]
        width, height, depth = first.width, first.height, first.depth
        levels = max(width, height, depth).bit_length() - 1  # log2 of the largest dimension
        last = min(self.base_level + levels, self.last_level)
        for face in range(self.faces):
            w, h, d = width, height, depth
            for level in range(self.base_level + 1, last + 1):
                w, h, d = max(1, w // 2), max(1, h // 2), max(1, d // 2)
                image = self.images.get((face, level))
                if (image is None or image.width != w or (self.target != E.GL_TEXTURE_1D and image.height != h)
                        or image.depth != d or image.base_format != first.base_format):
                    return False
        return True

    @property
    def uses_linear(self):
        return self.mag_filter == E.GL_LINEAR or self.min_filter in _LINEAR_ISH

    @property
    def clamp_mask(self):
        """Bits (s=1, t=2, r=4) of the coordinates the shader clamps to [0,1] for GL_CLAMP."""
        if self.target == E.GL_TEXTURE_CUBE_MAP or not self.uses_linear:
            return 0
        return sum(1 << i for i, mode in enumerate(self.wrap) if mode == E.GL_CLAMP)

    def border_texel(self):
        """The border colour rebased to the base format (Mesa's st_translate_color)."""
        return tuple(float(v) for v in expand(np.asarray([self.border_color], np.float64),
                                              self.base_format)[0])

    # -- binding -----------------------------------------------------------------------------
    def _apply_parameters(self):
        raw, target = self.raw, self.target
        raw.glTexParameteri(target, E.GL_TEXTURE_MIN_FILTER, self.min_filter)
        raw.glTexParameteri(target, E.GL_TEXTURE_MAG_FILTER, self.mag_filter)
        for pname, mode in zip((E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T, E.GL_TEXTURE_WRAP_R), self.wrap):
            if mode == E.GL_CLAMP:
                mode = E.GL_CLAMP_TO_BORDER if self.uses_linear else E.GL_CLAMP_TO_EDGE
            raw.glTexParameteri(target, pname, mode)
        raw.glTexParameterfv(target, E.GL_TEXTURE_BORDER_COLOR, (ctypes.c_float * 4)(*self.border_texel()))
        raw.glTexParameterf(target, E.GL_TEXTURE_MIN_LOD, self.min_lod)
        raw.glTexParameterf(target, E.GL_TEXTURE_MAX_LOD, self.max_lod)
        raw.glTexParameteri(target, E.GL_TEXTURE_BASE_LEVEL, self.base_level)
        raw.glTexParameteri(target, E.GL_TEXTURE_MAX_LEVEL, self.last_level)
        raw.glTexParameterf(target, E.GL_TEXTURE_LOD_BIAS, self.lod_bias)
        raw.glTexParameterf(target, E.GL_TEXTURE_MAX_ANISOTROPY, self.max_anisotropy)
        self._applied_bias = self.lod_bias
        self._dirty = False

    def touch(self):
        self._dirty = True

    # what glPushAttrib(GL_TEXTURE_BIT) saves of a texture object
    SAVED_PARAMETERS = ("min_filter", "mag_filter", "wrap", "border_color", "min_lod", "max_lod",
                        "base_level", "max_level", "lod_bias", "generate_mipmap", "priority", "max_anisotropy")

    def parameters(self):
        return {name: copy.copy(getattr(self, name)) for name in self.SAVED_PARAMETERS}

    def set_parameters(self, parameters):
        for name, value in parameters.items():
            setattr(self, name, copy.copy(value))
        self.touch()

    def bind(self, unit):
        raw = self.raw
        raw.glActiveTexture(E.GL_TEXTURE0 + unit)
        raw.glBindTexture(self.target, self.ensure())
        # glTexEnv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) adds to the texture's own bias
        bias = self.lod_bias + getattr(self.registry.context.state.units[unit], "lod_bias", 0.0)
        if self._dirty or bias != self._applied_bias:
            self._apply_parameters()
            raw.glTexParameterf(self.target, E.GL_TEXTURE_LOD_BIAS, bias)
            self._applied_bias = bias

    def release(self):
        if self.glo:
            name = ctypes.c_uint(self.glo)
            self.raw.glDeleteTextures(1, ctypes.byref(name))
            self.glo = 0
        self.images.clear()


class TextureRegistry:
    """The context's texture objects by name; name 0 is each target's default object.

    Also the pixel-store state (glPixelStore) that image uploads and downloads obey."""

    def __init__(self, context):
        self.context = context
        self.objects = {}  # name > 0 -> TextureObject (its target fixed at first bind)
        self.defaults = {}  # target -> the default (name 0) object
        self.generated = set()  # names from glGenTextures not yet bound
        self.proxies = {}  # (proxy target, level) -> LevelImage, or None when it would not fit
        self.next_name = 1
        self.unpack = {"alignment": 4, "row_length": 0, "skip_rows": 0, "skip_pixels": 0,
                       "swap_bytes": False, "lsb_first": False, "image_height": 0, "skip_images": 0}
        self.pack = dict(self.unpack)

    def resolve(self, target, name):
        """The object bound as `name` on `target` (None for a name never bound to `target`)."""
        if name == 0:
            obj = self.defaults.get(target)
            if obj is None:
                obj = self.defaults[target] = TextureObject(self, 0, target)
            return obj
        obj = self.objects.get(name)
        return obj if obj is not None and obj.target == target else None

    def generate(self, count):
        names = []
        while len(names) < count:
            name = self.next_name
            self.next_name += 1
            if name not in self.objects and name not in self.generated:
                self.generated.add(name)
                names.append(name)
        return names

    def bind_name(self, target, name):
        """The object for binding `name` to `target`; None if `name` belongs to another target."""
        if name == 0:
            return self.resolve(target, 0)
        obj = self.objects.get(name)
        if obj is None:
            obj = self.objects[name] = TextureObject(self, name, target)
            self.generated.discard(name)
            self.next_name = max(self.next_name, name + 1)
        return obj if obj.target == target else None

    def delete(self, name):
        self.generated.discard(name)
        obj = self.objects.pop(name, None)
        if obj is not None:
            obj.release()
        return obj

    def bound_parameters(self, state):
        """(target, name, parameters) of every texture bound on any unit now."""
        saved = []
        for unit in state.units:
            for target, name in unit.bindings.items():
                texture = self.resolve(target, name)
                if texture is not None:
                    saved.append((target, name, texture.parameters()))
        return saved

    def restore_parameters(self, saved):
        for target, name, parameters in saved:
            texture = self.resolve(target, name)
            if texture is not None:  # deleted since the push: nothing to restore
                texture.set_parameters(parameters)

    def release(self):
        for obj in list(self.objects.values()) + list(self.defaults.values()):
            obj.images.clear()
        self.objects.clear()
        self.defaults.clear()
