"""EnvMap: float32 texels plus the parameterization they are in; load, save, convert, upload."""
import os

import numpy as np

from . import layout as L
from . import params as P
from . import sampling as S
from .files import EnvMapError, check_finite, ext_of, read_image, write_image, write_image_to

SINGLE_IMAGE = ("latlong", "sphere", "mirrorball", "angular", "octahedral", "cylindrical", "dualparaboloid")


class EnvMap:
    """An environment map: `data` (faces, H, W, C) float32 in `param`'s (u, v) convention.

    Cube maps hold 6 faces in GL order, dual paraboloids 2, everything else 1; every face is an
    image in file order (row 0 on top). `info` records where it came from (path, layout, bits).
    """

    def __init__(self, data, param, info=None, *, bounded=False):
        """bounded=True: the data is known to be finite with every |value| below 1.8e19 (a
        conversion of a map that was: its filters average), so the check's pass is skipped."""
        param = P.get(param)
        data = np.asarray(data)
        if data.ndim == 3:
            data = data[None]
        if data.ndim != 4 or data.shape[0] != param.faces:
            raise EnvMapError(f"{param.name} map needs ({param.faces}, H, W, C) data, got shape {data.shape}")
        h, w = data.shape[1:3]
        if param.face_shape(h) != (h, w):
            raise EnvMapError(f"{param.name} faces must be {param.face_shape(h)[1]}x{h} for height {h}, got {w}x{h}")
        if not 1 <= data.shape[3] <= 4:
            raise EnvMapError(f"1 to 4 channels supported, got {data.shape[3]}")
        self.data = np.ascontiguousarray(data, np.float32)
        self._bounded = bounded or check_finite(self.data, "environment map")
        self.param = param
        self.info = dict(info or {})

    # --- shape
    @property
    def faces(self):
        return self.data.shape[0]

    @property
    def size(self):
        """Face height in texels (the --size of conversions)."""
        return self.data.shape[1]

    @property
    def channels(self):
        return self.data.shape[3]

    def __repr__(self):
        return (f"EnvMap({self.param.name}, {self.faces}x{self.data.shape[2]}x{self.size}x{self.channels}, "
                f"range [{self.data.min():.4g}, {self.data.max():.4g}])")

    # --- constructors
    @classmethod
    def from_function(cls, fn, param, size):
        """The exact map of `fn(directions (..., 3)) -> (..., C)` at every texel centre."""
        return cls(S.evaluate(fn, param, size), param)

    @classmethod
    def from_image(cls, image, layout, name="image", flip_x=False, flip_y=False):
        """One (H, W, C) array in `layout` (a parameterization name or a cube layout)."""
        image = np.asarray(image, np.float32)
        image = image[..., None] if image.ndim == 2 else image
        layout = L.layout_name(layout)
        if layout == "cube":
            layout = L.detect_cube_layout(*image.shape[:2])
            if layout is None:
                raise EnvMapError(f"{name}: {image.shape[1]}x{image.shape[0]} is no cube layout "
                                  "(cross 4:3 or 3:4, strip 6:1 or 1:6)")
        if layout in L.GRID:
            return cls(L.split_cube(image, layout, name, flip_x, flip_y), "cube", {"layout": layout})
        param = P.get(layout)
        h, w = image.shape[:2]
        if param.name == "dualparaboloid":
            if w != 2 * h:
                raise EnvMapError(f"{name}: a dual paraboloid image is two square discs side by side "
                                  f"(2:1); got {w}x{h}")
            data = np.stack([image[:, :h], image[:, h:]])
        else:
            want = param.face_shape(h)[1]
            if w != want:
                ratio = "2:1" if param.aspect == 2 else "1:1"
                raise EnvMapError(f"{name}: a {param.name} image must be {ratio}; got {w}x{h}")
            data = image[None]
        return cls(data, param, {"layout": param.name})

    @classmethod
    def from_faces(cls, arrays, flip_x=False, flip_y=False, name="faces"):
        """A cube from six arrays in GL order (+X,-X,+Y,-Y,+Z,-Z)."""
        return cls(L.stack_faces(arrays, name, flip_x, flip_y), "cube", {"layout": "list"})

    # --- conversion
    def convert(self, to, size=None, filter="bilinear", samples=4, jitter=False, seed=0,
                device="gpu", ctx=None, progress=None):
        """This map resampled into parameterization `to` (a name or a Parameterization).

        size: output face height (default: same texel density as far as it goes, see
        default_size). device 'gpu' renders on `ctx` (a moderngl.Context, an object with .mgl,
        or None for a standalone EGL context); 'cpu' is the float64 reference.
        """
        to = P.get(to)
        size = default_size(self, to) if size is None else int(size)
        if size < 1:
            raise EnvMapError(f"output size must be >= 1, got {size}")
        if samples < 1:
            raise EnvMapError(f"samples must be >= 1, got {samples}")
        if device == "cpu":
            data = S.convert_cpu(self.data, self.param, to, size, filter, samples, jitter, seed, progress)
        elif device == "gpu":
            from .gpu import convert_gpu

            data = convert_gpu(self.data, self.param, to, size, filter, samples, jitter, seed, ctx, progress)
        else:
            raise EnvMapError(f"device must be 'gpu' or 'cpu', got {device!r}")
        return EnvMap(data.astype(np.float32, copy=False), to,
                      {"converted_from": self.param.name, "filter": filter}, bounded=self._bounded)

    def lookup(self, directions, filter="bilinear"):
        """float64 values at world directions (..., 3), with the converters' filtering."""
        d = np.asarray(directions, np.float64)
        face, uv = self.param.locate(d)
        fetch = S.fetch_nearest if S.filter_name(filter) == "nearest" else S.fetch_bilinear
        return fetch(self.data.astype(np.float64), self.param, face, uv)

    # --- GL
    def gl_image(self):
        """Pixels in glTexImage2D order: cube faces (6, N, N, C) as they are (GL's cube table is
        written for row 0 on top); 2D maps flipped so that GL's t = 1 - v (t up, as texgen gives).
        A dual paraboloid becomes its side-by-side image first."""
        if self.param.name == "cube":
            return self.data
        return np.ascontiguousarray(self.image()[::-1])

    def to_gl(self):
        """What glTexImage2D needs, free of any GL library: {'target': GL_TEXTURE_CUBE_MAP or
        GL_TEXTURE_2D, 'images': [(image target, (H, W, C) float32), ...]} in gl_image order."""
        from .. import enums

        pixels = self.gl_image()
        if self.param.name == "cube":
            return {"target": enums.GL_TEXTURE_CUBE_MAP,
                    "images": [(enums.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, pixels[i]) for i in range(6)]}
        return {"target": enums.GL_TEXTURE_2D, "images": [(enums.GL_TEXTURE_2D, pixels)]}

    def face_list(self, flip_x=False, flip_y=False):
        """The faces as a list of (H, W, C) arrays (GL order for a cube), optionally mirrored."""
        return [L._orient(f, flip_x, flip_y).copy() for f in self.data]

    def sphere_map(self, forward=(0.0, 0.0, -1.0), up=(0.0, 1.0, 0.0), size=None, **kwargs):
        """The GL sphere map a viewer looking along `forward` would use: each texel holds the
        environment in its reflection direction (convert() it back for the inverse)."""
        return self.convert(P.SphereMap(rotation=P.look_rotation(forward, up)), size=size, **kwargs)

    def upload(self, ctx, dtype="f4"):
        """moderngl texture of this map on `ctx` (moderngl.Context or object with .mgl):
        texture_cube for cube maps, a 2D texture (gl_image orientation) otherwise."""
        mgl = getattr(ctx, "mgl", ctx)
        pixels = self.gl_image()
        if dtype == "f1":
            pixels = np.round(np.clip(pixels, 0, 1) * 255).astype(np.uint8)
        elif dtype == "f2":
            pixels = pixels.astype(np.float16)
        elif dtype != "f4":
            raise EnvMapError(f"dtype must be f1, f2 or f4, got {dtype!r}")
        if self.param.name == "cube":
            return mgl.texture_cube((self.size, self.size), self.channels, pixels.tobytes(), dtype=dtype)
        h, w = pixels.shape[:2]
        return mgl.texture((w, h), self.channels, pixels.tobytes(), dtype=dtype)

    # --- files
    def image(self, layout=None, flip_x=False, flip_y=False):
        """One (H, W, C) array: a cube in `layout` (default: its loaded layout or cross-h)."""
        if self.param.name == "cube":
            layout = L.layout_name(layout or self.info.get("layout") or "cross-h")
            if layout not in L.GRID:
                layout = "cross-h"
            return L.join_cube(self.data, layout, flip_x, flip_y)
        if self.param.name == "dualparaboloid":
            return np.concatenate([self.data[0], self.data[1]], axis=1)
        return self.data[0]

    def save(self, path, layout=None, bits=None, tonemap=None, face_names="posx", flip_x=False,
             flip_y=False, progress=None):
        """Write to `path`. Cube layouts: cross-h/cross-v/strip-h/strip-v into one file, or
        'faces' into six files (`path` a '{face}' pattern or a folder, `face_names` posx|px|right).
        bits: 8 or 16 for png/tif; tonemap: None, 'clip', 'reinhard' or 'aces' (integer files only)."""
        layout = L.layout_name(layout) if layout else None
        if self.param.name == "cube" and layout is None and ("{face}" in os.fspath(path) or os.path.isdir(path)):
            layout = "faces"
        if self.param.name == "cube" and layout == "faces":
            paths = L.face_file_names(path, face_names)
            faces = [L._orient(f, flip_x, flip_y) for f in self.data]
            write_all(paths, faces, bits, tonemap, progress)
            return paths
        if layout and self.param.name != "cube" and layout not in (self.param.name, "image"):
            raise EnvMapError(f"a {self.param.name} map cannot be saved as layout {layout!r}: convert it first")
        write_image(path, self.image(layout, flip_x, flip_y), bits, tonemap)
        return [os.fspath(path)]


def write_all(paths, images, bits=None, tonemap=None, progress=None):
    """Write several files so that either all of them are replaced or none is."""
    from ..atomic import atomic_outputs

    for p in paths:
        folder = os.path.dirname(os.path.abspath(os.fspath(p)))
        if not os.path.isdir(folder):
            raise EnvMapError(f"{os.fspath(p)}: folder {folder} does not exist")
    with atomic_outputs(paths) as tmps:
        for n, (tmp, p, img) in enumerate(zip(tmps, paths, images)):
            check_finite(np.asarray(img), f"{p} (data to write)")
            write_image_to(tmp, ext_of(p), np.asarray(img, np.float32), bits, tonemap, p)
            if progress:
                progress(n + 1, len(paths))


def default_size(env, to):
    """Output face height keeping the source's texels per radian along the equator: lat-long
    width W -> cube faces W/4, sphere-like discs W/2 high, lat-long from a cube 2N high."""
    to = P.get(to)
    src = env.param.name
    # texels per 90 degrees of the source, along its best-sampled axis
    quarter = {"cube": env.size, "latlong": env.data.shape[2] / 4, "cylindrical": env.data.shape[2] / 4,
               "dualparaboloid": env.size / 2}.get(src, env.size / 4)
    per_target = {"cube": 1, "latlong": 2, "cylindrical": 2, "dualparaboloid": 2}.get(to.name, 4)
    return max(1, int(round(quarter * per_target)))


def load(path, layout=None, flip_x=False, flip_y=False, progress=None):
    """Read an environment map from `path`.

    layout: a parameterization (latlong, sphere, mirrorball, angular, octahedral, cylindrical,
    dualparaboloid), a cube layout (cross-h, cross-v, strip-h, strip-v, faces), 'cube' (any of
    those, by shape), or None: six files or a folder -> faces; 4:3, 3:4, 6:1, 1:6 -> cube;
    2:1 -> latlong; a file named like a cube face (sky_posx.png) with its five siblings ->
    faces; anything else must be named. flip_x/flip_y mirror every cube face (for tools
    that store them mirrored). progress(done, total) is called per file of a six-file cube.
    """
    path = os.fspath(path)
    layout = L.layout_name(layout) if layout else None
    if layout == "faces" or (layout in (None, "cube") and (os.path.isdir(path) or "{face}" in path
                                                          or L.is_face_file(path))):
        files = L.find_face_files(path)
        loaded = []
        for f in files:
            loaded.append(read_image(f))
            if progress:
                progress(len(loaded), len(files))
        arrays, infos = zip(*loaded)
        env = EnvMap.from_faces(arrays, flip_x, flip_y, name=path)
        env.info.update(infos[0], path=path, layout="faces", files=list(files))
        return env
    if layout is None and not os.path.isfile(path):
        raise EnvMapError(f"{path}: no such file")
    image, info = read_image(path)
    h, w = image.shape[:2]
    if layout is None:
        layout = detect_layout(h, w)
        if layout is None and L.looks_like_face_file(path):
            L.find_face_files(path)  # raises, naming the missing siblings
        if layout is None:
            raise EnvMapError(f"{path}: cannot tell the layout of a {w}x{h} image; pass one of "
                              + ", ".join(SINGLE_IMAGE + L.CUBE_LAYOUTS[:4]))
    env = EnvMap.from_image(image, layout, path, flip_x, flip_y)
    env.info.update(info, path=path)
    return env


def detect_layout(h, w):
    """Layout from the shape alone: cube crosses/strips, 2:1 lat-long; 1:1 is ambiguous (None)."""
    cube = L.detect_cube_layout(h, w)
    if cube:
        return cube
    return "latlong" if w == 2 * h else None
