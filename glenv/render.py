"""`glenv render`: a reflective object in an environment, to PNG or EXR, in one command.

    glenv render                                  # teapot in the built-in studio -> glenv-render.png
    glenv render --object torus --mapping latlong --evaluation vertex -o torus.png
    glenv render scene.toml other.toml            # scene files (TOML); paths relative to each file
    glenv render --frames 36 -o orbit/%04d.png    # the camera orbits the target

A scene is data (`Scene`): object (sphere, teapot, torus, cube or a Wavefront .obj), the
environment (a file or folder in any layout glenv.envmap.load reads, or the built-in one),
the mapping (sphere: GL_SPHERE_MAP built for the camera; cube: a world-space cube map looked
up by the reflected ray; latlong: Blinn & Newell's map; cylinder: the two-part S/O mapping
through an intermediate cylinder, cube or sphere, O-mapped by reflected ray, normal or
centroid; with a base texture the two-part mapping maps that texture, as Bier & Sloan's
S/O mapping does, else the environment's cylindrical image), evaluation (vertex: the coordinate is computed per vertex and interpolated, as
GL's texgen; fragment: per fragment), background (skybox | colour | transparent), camera,
size, supersampling, a base texture with a texenv mode, and the output path.

The object and sky are drawn by the small GLSL programs in shaders/render/ (mapping.glsl,
object.vert/.frag, sky.vert/.frag) on the moderngl context of a glenv.Context: lat-long and
the two-part mappings are no GL texgen mode. The geometry is freeglut's (glenv.shapes, recorded
from its draw calls), so `glenv render --object teapot` reflects on the same teapot that
glutSolidTeapot draws.

TOML scene keys (all optional; the CLI options override them):

    object = "teapot"            # sphere | teapot | torus | cube | path/to/model.obj
    mapping = "cube"             # sphere | cube | latlong | cylinder
    intermediate = "cylinder"    # cylinder | cube | sphere    (mapping = "cylinder")
    omap = "reflected"           # reflected | normal | centroid
    evaluation = "fragment"      # vertex | fragment
    environment = "env.hdr"      # or a folder of six faces; absent: the built-in studio
    environment_layout = "latlong"
    background = "skybox"        # skybox | transparent | "#rrggbb" | [r, g, b]
    size = [640, 480]
    supersampling = 2
    base_texture = "wood.png"
    texenv = "modulate"          # replace | modulate | decal | add | blend
    reflectivity = 0.6           # decal's blend factor
    color = [1, 1, 1]
    tessellation = 0             # sphere/torus slices (0: a default per object)
    engine = "glsl"              # glsl | gl (glenv.gl fixed function: sphere and cube mappings)
    output = "out.png"           # .png or .exr
    [camera]
    eye = [0, 1.0, 3.4]
    target = [0, 0, 0]
    up = [0, 1, 0]
    fov = 40
"""
from __future__ import annotations

import dataclasses
import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .runner import RunError

OBJECTS = ("sphere", "teapot", "torus", "cube")
MAPPINGS = {"sphere": 1, "cube": 2, "latlong": 3, "cylinder": 4}
INTERMEDIATES = {"cylinder": 1, "cube": 2, "sphere": 3}
OMAPS = {"reflected": 1, "normal": 2, "centroid": 3}
TEXENVS = {"replace": 1, "modulate": 2, "decal": 3, "add": 4, "blend": 5}
OUTPUT_EXTS = (".png", ".exr")
ENGINES = ("glsl", "gl")
DEFAULT_OUTPUT = "glenv-render.png"
DATA_DIR = Path(__file__).resolve().parent / "data"
BUILTIN_ENV = DATA_DIR / "studio_latlong.png"


class RenderError(RunError):
    """Bad scene or input: one line, exit status 2 by default."""

    def __init__(self, message, code=2):
        super().__init__(message, code)


# -- the built-in environment --------------------------------------------------------------

_PANEL_COLORS = np.array([
    [0.90, 0.15, 0.12], [0.95, 0.55, 0.10], [0.95, 0.85, 0.15], [0.20, 0.75, 0.25],
    [0.10, 0.70, 0.80], [0.15, 0.30, 0.90], [0.55, 0.20, 0.80], [0.90, 0.25, 0.65]])
SUN_DIRECTION = np.array([-0.45, 0.55, 0.70]) / np.linalg.norm([-0.45, 0.55, 0.70])


def studio_environment(directions):
    """The built-in environment as a function of world directions (..., 3) -> RGB in [0, 1].

    y is up. Sky: a horizon-to-zenith blue gradient with a sun toward (-0.45, 0.55, 0.70).
    Ground (y < 0): a checkerboard on the plane y = -1 (squares of 1/2) fading to haze at the
    horizon. Horizon band (0 < elevation < 10 deg): eight coloured panels, one per 45 deg of
    azimuth, panel k centred on azimuth atan2(x, -z) = k * 45 deg (red at -z, green near +x...),
    separated by dark gaps. Everything is smooth except the checker and panel edges, so a
    reflection in it is easy to read and easy to predict.
    """
    d = np.asarray(directions, np.float64)
    d = d / np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-300)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    up = np.clip(y, 0, 1)[..., None]
    horizon, zenith = np.array([0.78, 0.86, 0.95]), np.array([0.16, 0.36, 0.78])
    sky = horizon + (zenith - horizon) * up ** 0.6
    cos_sun = np.clip(d @ SUN_DIRECTION, -1, 1)
    sun = np.exp(-(1 - cos_sun) / 0.0012)[..., None] + 0.25 * np.exp(-(1 - cos_sun) / 0.02)[..., None]
    sky = np.clip(sky + sun * np.array([1.0, 0.9, 0.6]), 0, 1)
    # ground: checker on y = -1
    below = np.minimum(y, -1e-6)
    gx, gz = 2 * x / -below, 2 * z / -below
    checker = ((np.floor(gx) + np.floor(gz)) % 2)[..., None]
    ground = np.where(checker > 0, np.array([0.85, 0.82, 0.74]), np.array([0.22, 0.24, 0.30]))
    haze = np.exp(-np.sqrt(gx * gx + gz * gz) / 12.0)[..., None]
    ground = ground * haze + np.array([0.62, 0.64, 0.66]) * (1 - haze)
    color = np.where((y >= 0)[..., None], sky, ground)
    # horizon panels
    elevation = np.degrees(np.arctan2(y, np.sqrt(x * x + z * z)))
    azimuth = np.degrees(np.arctan2(x, -z)) % 360.0
    k = np.floor((azimuth + 22.5) / 45.0).astype(np.int64) % 8
    offset = (azimuth + 22.5) % 45.0
    band = (elevation > 0.0) & (elevation < 10.0)
    in_panel = band & (offset > 4.0) & (offset < 41.0)
    in_gap = band & ~in_panel
    color = np.where(in_panel[..., None], _PANEL_COLORS[k], color)
    color = np.where(in_gap[..., None], np.array([0.08, 0.08, 0.09]), color)
    return color.astype(np.float32)


def write_builtin_environment(path=BUILTIN_ENV, width=2048, samples=3):
    """Write the built-in environment as an 8-bit lat-long PNG (what ships in glenv/data),
    each texel the mean of samples x samples evaluations (the checker edges antialiased)."""
    from .envmap import EnvMap, LatLong

    height = width // 2
    param = LatLong()
    offsets = (np.arange(samples) + 0.5) / samples
    image = np.zeros((height, width, 3), np.float64)
    for top in range(0, height, 64):
        rows = np.arange(top, min(top + 64, height))
        v = (rows[:, None] + offsets[None, :]).ravel() / height
        u = (np.arange(width)[:, None] + offsets[None, :]).ravel() / width
        uv = np.stack(np.broadcast_arrays(u[None, :], v[:, None]), -1)
        values = studio_environment(param.to_direction(uv)).astype(np.float64)
        image[rows] = values.reshape(len(rows), samples, width, samples, 3).mean(axis=(1, 3))
    EnvMap(image.astype(np.float32), "latlong").save(path)
    return path


_builtin_cache = []


def builtin_environment():
    """The built-in studio environment (glenv/data/studio_latlong.png, lat-long 2048x1024),
    read once per process (treat it as read-only)."""
    from .envmap import EnvMap, load

    if not _builtin_cache:
        if BUILTIN_ENV.is_file():
            _builtin_cache.append(load(BUILTIN_ENV, layout="latlong"))
        else:  # a broken install still renders
            _builtin_cache.append(EnvMap.from_function(studio_environment, "latlong", 256))
    return _builtin_cache[0]


_halved_cache = {}


def _builtin_rgb():
    """The built-in map in GL row order (made once: every render of the default scene uses it)."""
    if len(_builtin_cache) < 2:
        builtin_environment()
        _builtin_cache.append(np.ascontiguousarray(_builtin_cache[0].gl_image()[..., :3]))
    return _builtin_cache[1]


def _halve(image):
    """Box-filter an (H, W, C) image to half size (H, W even)."""
    h, w = image.shape[:2]
    return image.reshape(h // 2, 2, w // 2, 2, -1).mean(axis=(1, 3))


# -- geometry ------------------------------------------------------------------------------

@dataclass
class Mesh:
    positions: np.ndarray   # (N, 3) float32
    normals: np.ndarray     # (N, 3) float32
    texcoords: np.ndarray   # (N, 2) float32
    indices: np.ndarray     # (T, 3) uint32

    def fitted(self):
        """Centred on its bounding box, scaled to a bounding radius of 1."""
        lo, hi = self.positions.min(0), self.positions.max(0)
        centre = (lo + hi) / 2
        p = self.positions - centre
        radius = float(np.sqrt((p * p).sum(1)).max()) or 1.0
        return Mesh((p / radius).astype(np.float32), self.normals, self.texcoords, self.indices)


class _GeometryRecorder:
    """Stands in for the GL module of glenv.shapes and records the triangles it draws."""

    def __init__(self):
        self.v = self.n = self.t = None
        self.positions, self.normals, self.texcoords, self.triangles = [], [], [], []
        self.count = 0

    def glEnableClientState(self, cap):
        pass

    def glDisableClientState(self, cap):
        from . import enums as E

        if cap == E.GL_TEXTURE_COORD_ARRAY:
            self.t = None

    def glVertexPointer(self, size, type_, stride, pointer):
        self.v = np.asarray(pointer, np.float32).reshape(-1, size)[:, :3]

    def glNormalPointer(self, type_, stride, pointer):
        self.n = np.asarray(pointer, np.float32).reshape(-1, 3)

    def glTexCoordPointer(self, size, type_, stride, pointer):
        self.t = np.asarray(pointer, np.float32).reshape(-1, size)[:, :2]

    def glDrawArrays(self, mode, first, count):
        self._emit(mode, np.arange(first, first + count))

    def glDrawElements(self, mode, count, type_, indices):
        self._emit(mode, np.asarray(indices).astype(np.int64)[:count])

    def _emit(self, mode, idx):
        from . import enums as E

        base = self.count
        self.positions.append(self.v[idx])
        self.normals.append(self.n[idx])
        self.texcoords.append(self.t[idx] if self.t is not None else np.full((len(idx), 2), np.nan, np.float32))
        local = np.arange(len(idx))
        if mode == E.GL_TRIANGLES:
            tris = local[: len(local) // 3 * 3].reshape(-1, 3)
        elif mode == E.GL_TRIANGLE_STRIP:
            i = np.arange(len(local) - 2)
            tris = np.stack([i, i + 1, i + 2], 1)
            tris[1::2, :2] = tris[1::2, 1::-1]  # odd triangles swap to keep the winding
        else:
            raise RenderError(f"unsupported primitive {mode:#x} in the recorded geometry")
        self.triangles.append(tris + base)
        self.count += len(idx)

    def mesh(self):
        positions = np.concatenate(self.positions)
        normals = np.concatenate(self.normals)
        texcoords = np.concatenate(self.texcoords)
        tris = np.concatenate(self.triangles)
        p = positions[tris]
        degenerate = (np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1) == 0)
        return Mesh(positions, normals, _fill_texcoords(positions, texcoords),
                    tris[~degenerate].astype(np.uint32))


def _fill_texcoords(positions, texcoords):
    """Missing texture coordinates (NaN) -> spherical (u, v) around y."""
    missing = np.isnan(texcoords[:, 0])
    if missing.any():
        p = positions[missing]
        u = 0.5 + np.arctan2(p[:, 0], -p[:, 2]) / (2 * np.pi)
        v = 0.5 + np.arctan2(p[:, 1], np.hypot(p[:, 0], p[:, 2])) / np.pi
        texcoords = texcoords.copy()
        texcoords[missing] = np.stack([u, v], 1)
    return texcoords.astype(np.float32)


def shape_mesh(name, tessellation=0):
    """freeglut's solid `name` (sphere, teapot, torus, cube) as a Mesh, fitted to radius 1."""
    from . import shapes

    recorder = _GeometryRecorder()
    saved, saved_arrays = shapes._gl, shapes.USE_CLIENT_ARRAYS
    shapes._gl, shapes.USE_CLIENT_ARRAYS = recorder, True
    try:
        if name == "sphere":
            n = tessellation or 64
            shapes.glutSolidSphere(1.0, n, max(2, n // 2))
        elif name == "teapot":
            shapes.glutSolidTeapot(1.0)
        elif name == "torus":
            n = tessellation or 96
            shapes.glutSolidTorus(0.35, 0.9, max(3, n // 2), n)
        elif name == "cube":
            shapes.glutSolidCube(1.6)
        else:
            raise RenderError(f"unknown object {name!r}: choose {', '.join(OBJECTS)} or a .obj file")
    finally:
        shapes._gl, shapes.USE_CLIENT_ARRAYS = saved, saved_arrays
    return recorder.mesh().fitted()


def load_obj(path):
    """A Wavefront .obj (v, vt, vn, f; polygons as fans; negative indices) as a fitted Mesh.
    Faces without normals get area-weighted smooth vertex normals."""
    positions, texcoords, normals, corners = [], [], [], []
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                parts = line.split()
                if not parts or parts[0].startswith("#"):
                    continue
                try:
                    if parts[0] == "v":
                        positions.append([float(c) for c in parts[1:4]])
                    elif parts[0] == "vt":
                        texcoords.append([float(c) for c in (parts[1:3] + ["0"])[:2]])
                    elif parts[0] == "vn":
                        normals.append([float(c) for c in parts[1:4]])
                    elif parts[0] == "f":
                        face = []
                        for item in parts[1:]:
                            refs = (item.split("/") + ["", ""])[:3]
                            face.append(tuple(int(r) if r else 0 for r in refs))
                        if len(face) >= 3:
                            for k in range(1, len(face) - 1):
                                corners.append((face[0], face[k], face[k + 1]))
                except ValueError:
                    raise RenderError(f"{path} line {number}: cannot read {line.strip()[:40]!r}") from None
    except OSError as exc:
        raise RenderError(f"{path}: {exc.strerror or exc}") from None
    if not positions or not corners:
        raise RenderError(f"{path}: no faces in this .obj file")
    P, T, N = (np.asarray(a, np.float64) for a in (positions, texcoords or [[0, 0]], normals or [[0, 0, 1]]))

    def resolve(index, count):
        return index - 1 if index > 0 else count + index

    out_p, out_t, out_n, has_n = [], [], [], True
    for tri in corners:
        for vi, ti, ni in tri:
            vi = resolve(vi, len(positions))
            if not 0 <= vi < len(positions):
                raise RenderError(f"{path}: face refers to vertex {vi + 1} of {len(positions)}")
            out_p.append(P[vi])
            out_t.append(T[resolve(ti, len(texcoords))] if ti and texcoords else [np.nan, np.nan])
            if ni and normals:
                out_n.append(N[resolve(ni, len(normals))])
            else:
                has_n = False
                out_n.append([0, 0, 0])
    positions = np.asarray(out_p, np.float32)
    indices = np.arange(len(positions), dtype=np.uint32).reshape(-1, 3)
    if has_n:
        normals = np.asarray(out_n, np.float32)
    else:
        normals = _smooth_normals(positions, indices)
    return Mesh(positions, normals, _fill_texcoords(positions, np.asarray(out_t, np.float32)), indices).fitted()


def _smooth_normals(positions, indices):
    keys = np.round(positions, 6)
    _, vertex_id = np.unique(keys, axis=0, return_inverse=True)
    vertex_id = vertex_id.ravel()
    p = positions[indices]
    face_n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    acc = np.zeros((vertex_id.max() + 1, 3))
    for corner in range(3):
        np.add.at(acc, vertex_id[indices[:, corner]], face_n)
    n = acc[vertex_id]
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-20)
    return n.astype(np.float32)


# -- scenes --------------------------------------------------------------------------------

@dataclass
class Camera:
    eye: tuple = (0.0, 1.0, 3.4)
    target: tuple = (0.0, 0.0, 0.0)
    up: tuple = (0.0, 1.0, 0.0)
    fov: float = 40.0


@dataclass
class Scene:
    object: str = "teapot"
    mapping: str = "cube"
    intermediate: str = "cylinder"
    omap: str = "reflected"
    evaluation: str = "fragment"
    environment: str | None = None
    environment_layout: str | None = None
    background: object = "skybox"
    size: tuple = (640, 480)
    supersampling: int = 2
    base_texture: str | None = None
    texenv: str = "modulate"
    reflectivity: float = 0.6
    color: tuple = (1.0, 1.0, 1.0)
    tessellation: int = 0
    output: str = DEFAULT_OUTPUT
    camera: Camera = field(default_factory=Camera)
    engine: str = "glsl"       # glsl: shaders/render programs; gl: glenv.gl's fixed function
    env_size: int = 0          # resolution of converted maps (0: chosen from the output size)
    source: str | None = None  # the scene file, for messages

    def validated(self):
        """A copy with normalized values; RenderError (one line) for anything invalid."""
        s = dataclasses.replace(self, camera=dataclasses.replace(self.camera))
        where = f"{s.source}: " if s.source else ""

        def choose(name, value, options):
            value = str(value).lower()
            if value not in options:
                raise RenderError(f"{where}{name} {value!r} is not one of {', '.join(options)}")
            return value

        s.mapping = choose("mapping", s.mapping, MAPPINGS)
        s.intermediate = choose("intermediate", s.intermediate, INTERMEDIATES)
        s.omap = choose("omap", s.omap, OMAPS)
        s.evaluation = choose("evaluation", s.evaluation, ("vertex", "fragment"))
        s.texenv = choose("texenv", s.texenv, TEXENVS)
        s.engine = choose("engine", s.engine, ENGINES)
        if s.engine == "gl" and s.mapping not in ("sphere", "cube"):
            raise RenderError(f"{where}engine gl: GL 1.x texgen has sphere and cube mappings only, not "
                              f"{s.mapping} (use engine glsl)")
        if s.object.lower() in OBJECTS:
            s.object = s.object.lower()
        elif not s.object.lower().endswith(".obj"):
            raise RenderError(f"{where}object {s.object!r}: choose {', '.join(OBJECTS)} or a .obj file")
        elif not os.path.isfile(s.object):
            raise RenderError(f"{where}object {s.object}: no such file")
        try:
            w, h = (int(v) for v in s.size)
        except (TypeError, ValueError):
            raise RenderError(f"{where}size must be [width, height], got {s.size!r}") from None
        if not (0 < w <= 8192 and 0 < h <= 8192):
            raise RenderError(f"{where}size {w}x{h}: width and height must be 1..8192")
        s.size = (w, h)
        if not (isinstance(s.supersampling, int) and 1 <= s.supersampling <= 8):
            raise RenderError(f"{where}supersampling must be an integer 1..8, got {s.supersampling!r}")
        if w * s.supersampling > 16384 or h * s.supersampling > 16384:
            raise RenderError(f"{where}size x supersampling exceeds 16384 pixels")
        s.background = _parse_background(s.background, where)
        for name in ("environment", "base_texture"):
            value = getattr(s, name)
            if type(value).__name__ == "EnvMap" and name == "environment":  # Python API: an EnvMap
                continue
            if isinstance(value, np.ndarray) and name == "base_texture":  # Python API: an image array
                if value.ndim not in (2, 3) or value.size == 0:
                    raise RenderError(f"{where}{name}: an image array must be (H, W) or (H, W, C)")
                continue
            if value is not None and not os.path.exists(value):
                raise RenderError(f"{where}{name} {value}: no such file or folder")
        if isinstance(s.base_texture, str) and os.path.isdir(s.base_texture):
            raise RenderError(f"{where}base_texture {s.base_texture} is a folder, not an image")
        ext = Path(str(s.output)).suffix.lower()
        if ext not in OUTPUT_EXTS:
            raise RenderError(f"{where}output {s.output}: write .png or .exr, not {ext or 'no extension'}")
        cam = s.camera
        try:
            cam.eye, cam.target, cam.up = (tuple(float(c) for c in v) for v in (cam.eye, cam.target, cam.up))
            cam.fov = float(cam.fov)
        except (TypeError, ValueError):
            raise RenderError(f"{where}camera: eye, target and up are [x, y, z], fov a number") from None
        if len(cam.eye) != 3 or len(cam.target) != 3 or len(cam.up) != 3:
            raise RenderError(f"{where}camera: eye, target and up need three numbers each")
        if not 1.0 <= cam.fov <= 170.0:
            raise RenderError(f"{where}camera fov {cam.fov} must be between 1 and 170 degrees")
        forward = np.subtract(cam.target, cam.eye)
        if np.linalg.norm(forward) == 0 or np.linalg.norm(np.cross(forward, cam.up)) < 1e-9:
            raise RenderError(f"{where}camera: eye equals target, or up is parallel to the view")
        try:
            s.color = tuple(float(c) for c in s.color)[:3]
            s.reflectivity = float(s.reflectivity)
            s.tessellation = int(s.tessellation)
        except (TypeError, ValueError):
            raise RenderError(f"{where}color, reflectivity or tessellation is not a number") from None
        return s


def _parse_background(value, where=""):
    if isinstance(value, str):
        v = value.strip().lower()
        if v in ("skybox", "transparent"):
            return v
        if v.startswith("#") and len(v) in (4, 7):
            digits = v[1:] if len(v) == 7 else "".join(c * 2 for c in v[1:])
            try:
                return tuple(int(digits[i:i + 2], 16) / 255 for i in (0, 2, 4))
            except ValueError:
                pass
        names = {"black": (0, 0, 0), "white": (1, 1, 1), "grey": (0.5, 0.5, 0.5), "gray": (0.5, 0.5, 0.5)}
        if v in names:
            return tuple(float(c) for c in names[v])
        if "," in v:
            value = v.split(",")
        else:
            raise RenderError(f"{where}background {value!r}: skybox, transparent, a colour '#rrggbb' or r,g,b")
    try:
        rgb = tuple(float(c) for c in value)
    except (TypeError, ValueError):
        raise RenderError(f"{where}background {value!r}: skybox, transparent, '#rrggbb' or [r, g, b]") from None
    if len(rgb) != 3:
        raise RenderError(f"{where}background colour needs three components, got {len(rgb)}")
    return rgb


_SCENE_KEYS = {f.name for f in dataclasses.fields(Scene)} - {"source", "camera"}


def load_scene(path):
    """A Scene from a TOML file; relative paths in it are relative to the file."""
    import tomllib

    path = os.fspath(path)
    if not os.path.isfile(path):
        raise RenderError(f"{path}: no such scene file")
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except tomllib.TOMLDecodeError as exc:
        raise RenderError(f"{path}: not a valid TOML scene ({exc})") from None
    except OSError as exc:
        raise RenderError(f"{path}: {exc.strerror or exc}") from None
    return scene_from_dict(data, os.path.dirname(os.path.abspath(path)), source=path)


# what a TOML scene value must be, where the type is not checked with the value itself
_SCENE_TYPES = {
    **{key: (str, "a name (a string)") for key in ("object", "mapping", "intermediate", "omap", "evaluation",
                                                  "texenv", "engine", "environment_layout")},
    **{key: (str, "a path (a string)") for key in ("environment", "base_texture", "output")},
    **{key: ((int, float), "a number") for key in ("reflectivity",)},
    **{key: (int, "an integer") for key in ("supersampling", "tessellation", "env_size")},
    **{key: (list, "a list of numbers") for key in ("size", "color")},
}


def scene_from_dict(data, base_dir=".", source=None):
    data = dict(data)
    where = f"{source}: " if source else ""
    camera = data.pop("camera", {})
    env = data.get("environment")
    if isinstance(env, dict):  # [environment] path = ..., layout = ...
        data["environment"] = env.get("path")
        if "layout" in env:
            data["environment_layout"] = env["layout"]
    unknown = sorted(set(data) - _SCENE_KEYS)
    if unknown:
        raise RenderError(f"{where}unknown scene key(s) {', '.join(unknown)}; known: "
                          + ", ".join(sorted(_SCENE_KEYS | {'camera'})))
    if not isinstance(camera, dict) or set(camera) - {"eye", "target", "up", "fov"}:
        raise RenderError(f"{where}[camera] takes eye, target, up and fov")
    for key, value in data.items():
        expected = _SCENE_TYPES.get(key)
        if expected is not None and not isinstance(value, expected[0]):
            raise RenderError(f"{where}{key} must be {expected[1]}, not {type(value).__name__} {value!r}")
    for key in ("environment", "base_texture", "output"):
        if isinstance(data.get(key), str):
            data[key] = os.path.join(base_dir, os.path.expanduser(data[key]))
    if isinstance(data.get("object"), str) and data["object"].lower().endswith(".obj"):
        data["object"] = os.path.join(base_dir, data["object"])
    scene = Scene(**data, camera=Camera(**camera), source=source)
    if "output" not in data and source:
        scene.output = Path(source).stem + ".png"
    return scene


# -- rendering -----------------------------------------------------------------------------

def look_at(eye, target, up):
    """World -> eye 4x4 (row-major numpy; gluLookAt's matrix)."""
    eye, target, up = (np.asarray(v, np.float64) for v in (eye, target, up))
    f = target - eye
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.identity(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov, aspect, near, far):
    f = 1 / math.tan(math.radians(fov) / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2], m[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    m[3, 2] = -1
    return m


def _gl_matrix(m):
    return np.ascontiguousarray(np.asarray(m, np.float32).T).tobytes()  # column-major


def shader_root():
    here = Path(__file__).resolve().parent
    for root in (here / "shaders" / "render", here.parent / "shaders" / "render"):
        if (root / "mapping.glsl").is_file():
            return root
    raise FileNotFoundError(f"shaders/render is missing next to {here}: reinstall glenv")


def _source(name, defines):
    root = shader_root()
    lines = ["#version 330"] + [f"#define {k} {v}" for k, v in defines.items()]
    return "\n".join(lines + [(root / "mapping.glsl").read_text(), (root / name).read_text()])


@dataclass
class RenderReport:
    image: np.ndarray = None                             # (H, W, 4) float32, top row first
    shader_keys: list = field(default_factory=list)      # glenv ShaderKeys (fixed-function draws)
    render_programs: list = field(default_factory=list)  # descriptions of shaders/render programs
    seconds: float = 0.0


class SceneRenderer:
    """Everything one scene needs on one context: textures, programs, geometry. render(angle)
    draws one frame with the camera rotated by `angle` degrees about the target's y axis."""

    def __init__(self, scene, ctx=None):
        self.scene = scene = scene.validated()
        w, h = scene.size
        ss = scene.supersampling
        self.width, self.height = w * ss, h * ss
        self.environment = self._load_environment()
        info = self.environment.info
        self.low_dynamic_range = (self.environment is builtin_environment()
                                  or (info.get("bits") == 8 and not info.get("float")))
        self.mesh = load_obj(scene.object) if scene.object.endswith(".obj") else shape_mesh(scene.object, scene.tessellation)
        self.base_image = self._load_base() if scene.base_texture is not None else None
        self.own_ctx = ctx is None
        if ctx is None:
            from .context import Context

            ctx = Context(self.width, self.height)
        self.ctx = ctx
        self.mgl = ctx.mgl
        self.programs = {}
        self.textures = []
        self._setup()

    # inputs
    def _load_environment(self):
        from .envmap import EnvMap, EnvMapError, load

        scene = self.scene
        if scene.environment is None:
            return builtin_environment()
        if isinstance(scene.environment, EnvMap):  # the Python API takes an EnvMap too
            return scene.environment
        try:
            return load(scene.environment, layout=scene.environment_layout)
        except (EnvMapError, ValueError, OSError, ImportError) as exc:
            text = _one_line(exc)
            if not text.startswith(str(scene.environment)):
                text = f"{scene.environment}: {text}"
            raise RenderError(f"environment {text}") from None

    def _load_base(self):
        from .envmap import read_image

        base = self.scene.base_texture
        if isinstance(base, np.ndarray):  # top row first, uint8 or float in [0, 1]
            image = base.astype(np.float32) / 255 if base.dtype == np.uint8 else base
        else:
            try:
                image, _ = read_image(base)
            except Exception as exc:  # Pillow / codecs raise many kinds for an unreadable file
                raise RenderError(f"base_texture {base}: {_one_line(exc)}") from None
        image = np.asarray(image, np.float32)
        if image.ndim == 2:
            image = image[..., None]
        if image.shape[2] == 1:
            image = np.repeat(image, 3, axis=2)
        return np.ascontiguousarray(image[::-1, :, :3])  # GL rows: bottom first (t up)

    # GPU objects
    def _pixels(self, image):
        """(bytes, moderngl dtype): 8-bit for 8-bit sources (nothing to lose, and llvmpipe
        builds their mipmaps fastest), half floats otherwise (HDR up to 65504 survives)."""
        if self.low_dynamic_range and 0 <= image.min() and image.max() <= 1:
            return np.ascontiguousarray(np.round(image * 255), np.uint8).tobytes(), "f1"
        return np.ascontiguousarray(np.clip(image, -65504, 65504), np.float16).tobytes(), "f2"

    def _texture2d(self, image, repeat_x, mipmap=True):
        import moderngl

        h, w, c = image.shape
        data, dtype = self._pixels(np.asarray(image, np.float32))
        tex = self.mgl.texture((w, h), c, data, dtype=dtype)
        tex.repeat_x, tex.repeat_y = repeat_x, False
        if mipmap:
            tex.build_mipmaps()
            tex.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
        else:
            tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
        # no anisotropic filtering: llvmpipe's speckles isolated 2x2 quads with coarse mip levels
        self.textures.append(tex)
        return tex

    def _texture_cube(self, env):
        import moderngl

        data = env.data[..., :3] if env.channels >= 3 else np.repeat(env.data, 3, -1)
        data, dtype = self._pixels(data)
        tex = self.mgl.texture_cube((env.size, env.size), 3, data, dtype=dtype)
        tex.build_mipmaps()
        tex.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
        self.textures.append(tex)
        return tex

    def _env_as(self, param, size, filter="bilinear", samples=4):
        """The environment in `param` at face height `size` (converted on the CPU, float64)."""
        from .envmap import EnvMap

        env = self.environment
        if env.param.name == getattr(param, "name", param) and getattr(param, "rotation", None) is None:
            return env
        if env.param.name == "latlong":  # a source far finer than the target only costs time
            data = env.data[0]
            while data.shape[1] > 8 * size and data.shape[0] % 2 == 0 and data.shape[1] % 2 == 0:
                data = _halve(data)
            if data is not env.data[0]:
                env = EnvMap(data.astype(np.float32), "latlong")
        try:  # glenv.envmap's GPU converter on this context: ~10x less CPU than the float64 path
            converted = env.convert(param, size=size, device="gpu", ctx=self.mgl, filter=filter, samples=samples)
        except Exception:  # noqa: BLE001 - any GPU failure: the CPU path computes the same map
            converted = env.convert(param, size=size, device="cpu", filter=filter, samples=samples)
        self.ctx.make_current()  # the converter bound its own framebuffer and program
        return converted

    def _rgb(self, env):
        if env is builtin_environment():
            return _builtin_rgb()
        img = env.gl_image()
        if img.shape[-1] == 1:
            img = np.repeat(img, 3, -1)
        return img[..., :3]

    def _limited(self, image):
        """Halved (box filter) while wider than both 1024 and 8 texels per output pixel: smaller
        textures mipmap much faster, and even a flat mirror (which magnifies the map: one
        pixel spans about fov / width of it) keeps a texel per pixel at fields of view of 45
        degrees and more."""
        key = (id(image), image.shape, max(1024, 8 * self.width))
        if key in _halved_cache:
            return _halved_cache[key][1]
        source = image
        while (image.shape[1] > max(1024, 8 * self.width) and image.shape[0] % 2 == 0
               and image.shape[1] % 2 == 0):
            image = _halve(image)
        if source is _builtin_rgb():
            _halved_cache[key] = (source, image)  # the source is kept, so its id stays unique
        return image

    def map_size(self):
        return self.scene.env_size or int(min(1024, max(128, 2 ** math.ceil(math.log2(max(self.width, self.height) / 2)))))

    def _program(self, vert, frag, defines, label):
        key = (vert, frag, tuple(sorted(defines.items())))
        if key not in self.programs:
            program = self.mgl.program(vertex_shader=_source(vert, defines), fragment_shader=_source(frag, defines))
            self.programs[key] = (program, label + " " + " ".join(f"{k}={v}" for k, v in defines.items()))
        return self.programs[key][0]

    def _setup(self):
        import moderngl

        scene, mgl = self.scene, self.mgl
        mapping = MAPPINGS[scene.mapping]
        defines = {"MAPPING": mapping, "INTERMEDIATE": INTERMEDIATES[scene.intermediate],
                   "OMAP": OMAPS[scene.omap], "EVAL_FRAGMENT": int(scene.evaluation == "fragment"),
                   "HAS_BASE": int(self.base_image is not None and scene.mapping != "cylinder"),
                   "TEXENV": TEXENVS[scene.texenv]}
        self.object_program = self._program("object.vert", "object.frag", defines, "object")
        size = self.map_size()
        self.sphere_env = None
        if scene.mapping == "cube":
            self.env_texture = self._texture_cube(self._env_as("cube", size // 2))
        elif scene.mapping == "latlong":
            self.env_texture = self._texture2d(self._limited(self._rgb(self._env_as("latlong", size))), True)
        elif scene.mapping == "cylinder":
            if self.base_image is not None:  # the two-part mapping of a texture (Bier & Sloan)
                self.env_texture = self._texture2d(self.base_image, True)
            else:
                self.env_texture = self._texture2d(self._rgb(self._env_as("cylindrical", size)), True)
        else:
            self.env_texture = None  # built per camera in render(): a sphere map is view-dependent
        self.base_texture = (self._texture2d(self.base_image, True)
                             if self.base_image is not None and scene.mapping != "cylinder" else None)
        self.sky_program = self.sky_texture = None
        if scene.background == "skybox":
            if self.environment.param.name == "latlong":
                sky = 3
                self.sky_texture = self._texture2d(self._limited(self._rgb(self.environment)), True)
            else:
                sky = 2
                self.sky_texture = (self.env_texture if scene.mapping == "cube"
                                    else self._texture_cube(self._env_as("cube", size // 2)))
            self.sky_program = self._program("sky.vert", "sky.frag",
                                             {"MAPPING": 3, "INTERMEDIATE": 1, "OMAP": 1, "SKY": sky}, "sky")
            self.sky_vao = mgl.vertex_array(self.sky_program, [])
        m = self.mesh
        self.vbo = mgl.buffer(np.concatenate([m.positions, m.normals, m.texcoords], 1).astype("f4").tobytes())
        self.ibo = mgl.buffer(m.indices.astype("u4").tobytes())
        names = [n for n in ("in_position", "in_normal", "in_texcoord") if n in self.object_program]
        layout = " ".join({"in_position": "3f", "in_normal": "3f", "in_texcoord": "2f"}[n] if n in names
                          else {"in_position": "3x4", "in_normal": "3x4", "in_texcoord": "2x4"}[n]
                          for n in ("in_position", "in_normal", "in_texcoord"))
        self.vao = mgl.vertex_array(self.object_program, [(self.vbo, layout, *names)], self.ibo)
        self.color = mgl.texture((self.width, self.height), 4, dtype="f4")
        self.depth = mgl.depth_renderbuffer((self.width, self.height))
        self.fbo = mgl.framebuffer([self.color], self.depth)
        self._moderngl = moderngl

    def camera_eye(self, angle):
        cam = self.scene.camera
        eye, target = np.asarray(cam.eye), np.asarray(cam.target)
        if angle:
            a = math.radians(angle)
            rot = np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])
            eye = target + rot @ (eye - target)
        return eye

    def render(self, angle=0.0):
        """One frame: (H, W, 4) float32, top row first, downsampled from the supersampled frame."""
        scene, mgl = self.scene, self.mgl
        cam = scene.camera
        eye = self.camera_eye(angle)
        view = look_at(eye, cam.target, cam.up)
        distance = np.linalg.norm(eye - np.asarray(cam.target))
        near, far = max(1e-3, (distance - 1.5) * 0.5), distance + 2.0
        proj = perspective(cam.fov, self.width / self.height, near, far)
        eye_to_world = view[:3, :3].T
        if scene.mapping == "sphere":
            from .envmap import SphereMap

            if self.env_texture is not None:
                self.env_texture.release()
                self.textures.remove(self.env_texture)
            sphere = self._env_as(SphereMap(rotation=view[:3, :3]), self.map_size(), "supersampled", 2)
            self.env_texture = self._texture2d(self._rgb(sphere), False)
        self.fbo.use()
        mgl.viewport = (0, 0, self.width, self.height)
        background = scene.background
        if isinstance(background, tuple):
            self.fbo.clear(*background, 1.0, depth=1.0)
        else:
            self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        mgl.disable(self._moderngl.CULL_FACE | self._moderngl.BLEND)
        if self.sky_program is not None:
            mgl.disable(self._moderngl.DEPTH_TEST)
            self.sky_program["u_inverse_projection"].write(_gl_matrix(np.linalg.inv(proj)))
            self.sky_program["u_eye_to_world"].write(np.ascontiguousarray(eye_to_world.T, np.float32).tobytes())
            self.sky_program["u_sky"] = 0
            self.sky_texture.use(0)
            self.sky_vao.render(self._moderngl.TRIANGLES, vertices=3)
        mgl.enable(self._moderngl.DEPTH_TEST)
        p = self.object_program
        model = np.identity(4)
        modelview = view @ model
        normal_matrix = np.linalg.inv(modelview[:3, :3]).T
        uniforms = {
            "u_modelview": _gl_matrix(modelview), "u_projection": _gl_matrix(proj),
            "u_normal_matrix": np.ascontiguousarray(normal_matrix.T, np.float32).tobytes(),
            "u_eye_to_world": np.ascontiguousarray(eye_to_world.T, np.float32).tobytes(),
        }
        for name, data in uniforms.items():
            if name in p:
                p[name].write(data)
        lo, hi = self.mesh.positions.min(0), self.mesh.positions.max(0)
        centre, half = (lo + hi) / 2, (hi - lo) / 2
        radius = float(np.sqrt(((self.mesh.positions[:, [0, 2]] - centre[[0, 2]]) ** 2).sum(1)).max())
        if scene.intermediate in ("cube", "sphere"):
            radius = float(np.sqrt(((self.mesh.positions - centre) ** 2).sum(1)).max())
        values = {"u_centroid": tuple(centre), "u_extent": (radius * 1.05, max(half[1], 1e-3) * 1.05, radius * 1.05),
                  "u_eye_object": tuple(np.linalg.inv(model)[:3] @ np.append(eye, 1)),
                  "u_material": (*scene.color, scene.reflectivity), "u_env_color": (1.0, 1.0, 1.0, 1.0),
                  "u_env": 0, "u_base": 1}
        for name, value in values.items():
            if name in p:
                p[name].value = value
        self.env_texture.use(0)
        if self.base_texture is not None:
            self.base_texture.use(1)
        self.vao.render(self._moderngl.TRIANGLES)
        mgl.finish()
        data = np.frombuffer(self.fbo.read(components=4, dtype="f4"), np.float32)
        image = data.reshape(self.height, self.width, 4)[::-1]
        ss = scene.supersampling
        if ss > 1:
            image = image.reshape(self.height // ss, ss, self.width // ss, ss, 4).mean(axis=(1, 3))
        return np.ascontiguousarray(image, np.float32)

    def descriptions(self):
        return [label for _, label in self.programs.values()]

    def _forget_converter(self):
        """Drop what glenv.envmap's GPU converter keeps for this context (it is closing)."""
        try:
            from .envmap import gpu

            gpu.release(self.mgl)
            gpu.Converter._per_context.pop(id(self.mgl), None)
        except Exception:  # noqa: BLE001 - nothing kept, or an older converter: nothing to free
            pass

    def release(self):
        self._forget_converter()
        for tex in self.textures:
            tex.release()
        self.textures = []
        for program, _ in self.programs.values():
            program.release()
        self.programs = {}
        for obj in (self.vbo, self.ibo, self.fbo, self.color, self.depth):
            obj.release()
        if self.own_ctx:
            self.ctx.close()


class FixedFunctionRenderer(SceneRenderer):
    """engine = "gl": the same scene through glenv.gl, as a GL 1.x program draws it.

    Sphere mapping: glTexGeni(GL_S/GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP) with a sphere map
    built for the camera. Cube mapping: GL_REFLECTION_MAP on S, T, R with the inverse view
    rotation in the texture matrix (camera compensation). Skybox: a cube around the eye with
    glTexCoord3f corners. Base texture on unit 0 (GL_MODULATE), the environment on unit 0 or 1
    with the texenv mode (DECAL through an RGBA map whose alpha is the reflectivity, BLEND with
    a white GL_TEXTURE_ENV_COLOR). Evaluation: glHint(GLENV_TEXGEN_HINT, GL_FASTEST / GL_NICEST).
    The frame is the context's RGBA8 colour buffer: 8 bits per channel, also in an EXR.
    """

    _TEXENV = {"replace": "GL_REPLACE", "modulate": "GL_MODULATE", "decal": "GL_DECAL", "add": "GL_ADD",
               "blend": "GL_BLEND"}

    def _setup(self):
        from . import gl

        self.gl = gl
        scene = self.scene
        size = self.map_size()
        self.cube_name = self.sphere_name = self.base_name = None
        if scene.mapping == "cube" or scene.background == "skybox":
            faces = self._env_as("cube", size).data  # also the sky: no smaller than the frame needs
            self.cube_name = self._gl_texture(gl.GL_TEXTURE_CUBE_MAP, list(faces), cube=True)
        if self.base_image is not None:
            self.base_name = self._gl_texture(gl.GL_TEXTURE_2D, [self.base_image], repeat=True)
        self.programs = {}

    def _u8(self, image, alpha=None):
        rgb = np.round(np.clip(np.asarray(image, np.float64)[..., :3], 0, 1) * 255).astype(np.uint8)
        if alpha is None:
            return np.ascontiguousarray(rgb)
        a = np.full(rgb.shape[:2] + (1,), int(round(255 * min(max(alpha, 0.0), 1.0))), np.uint8)
        return np.ascontiguousarray(np.concatenate([rgb, a], -1))

    def _gl_texture(self, target, images, cube=False, repeat=False, name=None):
        gl = self.gl
        if name is None:
            name = int(gl.glGenTextures(1))
        gl.glBindTexture(target, name)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexParameteri(target, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
        env_alpha = self.scene.reflectivity if (self.scene.texenv == "decal" and not repeat) else None
        for i, image in enumerate(images):
            pixels = self._u8(image, env_alpha)
            fmt = gl.GL_RGBA if env_alpha is not None else gl.GL_RGB
            face = gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i if cube else target
            gl.glTexImage2D(face, 0, fmt, pixels.shape[1], pixels.shape[0], 0, fmt, gl.GL_UNSIGNED_BYTE, pixels)
        wrap = gl.GL_REPEAT if repeat else gl.GL_CLAMP_TO_EDGE
        for pname, value in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR),
                             (gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR),
                             (gl.GL_TEXTURE_WRAP_S, wrap), (gl.GL_TEXTURE_WRAP_T, wrap)):
            gl.glTexParameteri(target, pname, value)
        return name

    def _skybox(self, eye, half):
        gl = self.gl
        gl.glBegin(gl.GL_QUADS)
        for axis in range(3):
            for sign in (-1.0, 1.0):
                corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
                for a, b in corners if sign > 0 else corners[::-1]:
                    p = [0.0, 0.0, 0.0]
                    p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = sign, float(a), float(b)
                    gl.glTexCoord3f(*p)
                    gl.glVertex3f(eye[0] + half * p[0], eye[1] + half * p[1], eye[2] + half * p[2])
        gl.glEnd()

    def render(self, angle=0.0):
        gl, scene = self.gl, self.scene
        cam = scene.camera
        self.ctx.make_current()
        eye = self.camera_eye(angle)
        view = look_at(eye, cam.target, cam.up)
        distance = np.linalg.norm(eye - np.asarray(cam.target))
        near, far = max(1e-3, (distance - 1.5) * 0.5), distance + 2.0
        eye_to_world = view[:3, :3].T
        gl.glViewport(0, 0, self.width, self.height)
        background = scene.background
        gl.glClearColor(*(background if isinstance(background, tuple) else (0.0, 0.0, 0.0)),
                        0.0 if background == "transparent" else 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixf(np.asarray(perspective(cam.fov, self.width / self.height, near, far).T, np.float32).ravel())
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadMatrixf(np.asarray(view.T, np.float32).ravel())
        gl.glHint(gl.GLENV_TEXGEN_HINT, gl.GL_NICEST if scene.evaluation == "fragment" else gl.GL_FASTEST)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_DEPTH_TEST)
        if background == "skybox":
            gl.glActiveTexture(gl.GL_TEXTURE0)
            gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, self.cube_name)
            gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
            gl.glDepthMask(gl.GL_FALSE)
            self._skybox(eye, far / 2)  # corners at far * sqrt(3) / 2: inside the frustum's far plane
            gl.glDepthMask(gl.GL_TRUE)
            gl.glDisable(gl.GL_TEXTURE_CUBE_MAP)
        unit = 0
        if self.base_name is not None:
            gl.glActiveTexture(gl.GL_TEXTURE0)
            gl.glBindTexture(gl.GL_TEXTURE_2D, self.base_name)
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
            unit = 1
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        if scene.mapping == "sphere":
            from .envmap import SphereMap

            sphere = self._env_as(SphereMap(rotation=view[:3, :3]), self.map_size(), "supersampled", 2)
            self.sphere_name = self._gl_texture(gl.GL_TEXTURE_2D, [sphere.gl_image()], name=self.sphere_name)
            gl.glEnable(gl.GL_TEXTURE_2D)
            coords = (gl.GL_S, gl.GL_T)
            mode = gl.GL_SPHERE_MAP
        else:
            gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, self.cube_name)
            gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
            coords = (gl.GL_S, gl.GL_T, gl.GL_R)
            mode = gl.GL_REFLECTION_MAP
            m = np.identity(4)
            m[:3, :3] = eye_to_world  # camera compensation: eye-space reflections to world space
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glLoadMatrixf(np.asarray(m.T, np.float32).ravel())
            gl.glMatrixMode(gl.GL_MODELVIEW)
        for coord in coords:
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, mode)
        for cap in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R)[:len(coords)]:
            gl.glEnable(cap)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, self._TEXENV[scene.texenv]))
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (1.0, 1.0, 1.0, 1.0))
        gl.glColor4f(*scene.color, 1.0)
        m = self.mesh
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, m.positions)
        gl.glNormalPointer(gl.GL_FLOAT, 0, m.normals)
        if self.base_name is not None:
            gl.glClientActiveTexture(gl.GL_TEXTURE0)
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
            gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, m.texcoords)
        gl.glDrawElements(gl.GL_TRIANGLES, m.indices.size, gl.GL_UNSIGNED_INT, m.indices)
        for cap in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY):
            gl.glDisableClientState(cap)
        for cap in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R, gl.GL_TEXTURE_2D,
                    gl.GL_TEXTURE_CUBE_MAP):
            gl.glDisable(cap)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        if self.base_name is not None:
            gl.glActiveTexture(gl.GL_TEXTURE0)
            gl.glDisable(gl.GL_TEXTURE_2D)
        image = self.ctx.read_pixels().astype(np.float32) / 255
        ss = scene.supersampling
        if ss > 1:
            image = image.reshape(self.height // ss, ss, self.width // ss, ss, 4).mean(axis=(1, 3))
        return np.ascontiguousarray(image, np.float32)

    def descriptions(self):
        return []

    def release(self):
        self._forget_converter()
        if self.own_ctx:
            self.ctx.close()


def make_renderer(scene, ctx=None):
    """The renderer of `scene.engine`: SceneRenderer (glsl) or FixedFunctionRenderer (gl)."""
    engine = str(getattr(scene, "engine", "glsl")).lower()
    return (FixedFunctionRenderer if engine == "gl" else SceneRenderer)(scene, ctx)


def _one_line(exc):
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


def render_scene(scene, angle=0.0, inspect=False):
    """Render one frame of `scene`; returns a RenderReport (image + the programs it used)."""
    start = time.perf_counter()
    renderer = make_renderer(scene)
    try:
        image = renderer.render(angle)
        report = RenderReport(image=image, render_programs=renderer.descriptions())
        report.shader_keys = list(renderer.ctx.renderer.programs.programs)
    finally:
        renderer.release()
    report.seconds = time.perf_counter() - start
    return report


def save_image(path, image):
    """PNG (8-bit, alpha kept) or EXR (float), atomically."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise RenderError(f"output {path}: folder {folder} does not exist")
    if path.lower().endswith(".exr"):
        from .envmap import write_image

        try:
            write_image(path, image)
        except ImportError as exc:
            raise RenderError(f"output {path}: {_one_line(exc)}") from None
    else:
        from .imagediff import save_png

        save_png(path, np.clip(image, 0.0, 1.0))
    return path


# -- command line --------------------------------------------------------------------------

class _Progress:
    """A one-line progress bar on stderr (only for more than one frame or scene)."""

    def __init__(self, total, stream=None):
        self.total, self.done = total, 0
        self.stream = stream or sys.stderr
        self.start = time.perf_counter()

    def step(self, label):
        self.done += 1
        if self.total <= 1:
            return
        width = 24
        filled = int(width * self.done / self.total)
        elapsed = time.perf_counter() - self.start
        self.stream.write(f"\rglenv render [{'#' * filled}{'-' * (width - filled)}] {self.done}/{self.total} "
                          f"{elapsed:5.1f}s {label[:40]:<40}")
        if self.done == self.total:
            self.stream.write("\n")
        self.stream.flush()


def add_parser(subparsers):
    p = subparsers.add_parser(
        "render", help="render a reflective object in an environment to PNG/EXR",
        description="Render a reflective object in an environment map. With no arguments: a teapot "
                    f"in the built-in studio environment, written to ./{DEFAULT_OUTPUT}. "
                    "Scene files (TOML) may be given; options override their values.")
    p.add_argument("scenes", nargs="*", metavar="SCENE.toml", help="scene files (default: the built-in scene)")
    p.add_argument("--object", help="sphere | teapot | torus | cube | FILE.obj")
    p.add_argument("--environment", "--env", dest="environment",
                   help="environment map: a file or a folder of six faces (default: built-in studio)")
    p.add_argument("--layout", dest="environment_layout", help="environment layout (latlong, cross-h, sphere...)")
    p.add_argument("--mapping", choices=tuple(MAPPINGS), help="reflection mapping (default cube)")
    p.add_argument("--intermediate", choices=tuple(INTERMEDIATES), help="two-part mapping: intermediate surface")
    p.add_argument("--omap", choices=tuple(OMAPS), help="two-part mapping: O-mapping")
    p.add_argument("--evaluation", choices=("vertex", "fragment"), help="per-vertex (GL) or per-fragment")
    p.add_argument("--engine", choices=ENGINES,
                   help="glsl: glenv's render shaders (all mappings, float output; default); "
                        "gl: glenv.gl's fixed-function texgen (sphere and cube mappings)")
    p.add_argument("--background", help="skybox | transparent | #rrggbb | r,g,b")
    p.add_argument("--eye", help="camera position x,y,z")
    p.add_argument("--target", help="camera target x,y,z")
    p.add_argument("--fov", type=float, help="vertical field of view in degrees")
    p.add_argument("--size", help="WIDTHxHEIGHT (default 640x480)")
    p.add_argument("--supersampling", "--ss", type=int, help="samples per pixel side (default 2)")
    p.add_argument("--base-texture", dest="base_texture", help="an image applied with the object's texcoords")
    p.add_argument("--texenv", choices=tuple(TEXENVS), help="how the environment combines with the base colour")
    p.add_argument("--reflectivity", type=float, help="decal blend factor (default 0.6)")
    p.add_argument("--tessellation", type=int, help="sphere/torus slices")
    p.add_argument("--frames", type=int, default=1, help="frames of a camera orbit (output needs %%04d)")
    p.add_argument("-o", "--output", help=f".png or .exr (default {DEFAULT_OUTPUT}; a scene's own output)")
    p.set_defaults(handler=main)
    return p


def _triple(text, name):
    try:
        values = tuple(float(v) for v in str(text).split(","))
    except ValueError:
        raise RenderError(f"--{name} must be x,y,z numbers, got {text!r}") from None
    if len(values) != 3:
        raise RenderError(f"--{name} needs three comma-separated numbers, got {text!r}")
    return values


def scenes_from_args(args):
    """The validated scenes the command line asks for (options applied over each file)."""
    from .runner import parse_size

    scenes = [load_scene(path) for path in args.scenes] or [Scene()]
    overrides = {k: getattr(args, k) for k in ("object", "environment", "environment_layout", "mapping",
                                                "intermediate", "omap", "evaluation", "background",
                                                "supersampling", "base_texture", "texenv", "reflectivity",
                                                "tessellation", "engine")
                 if getattr(args, k) is not None}
    if args.size:
        try:
            overrides["size"] = parse_size(args.size)
        except RunError as exc:
            raise RenderError(str(exc)) from None
    if args.output and len(scenes) > 1:
        raise RenderError("-o names one output: with several scene files, set output in each file")
    out = []
    for scene in scenes:
        scene = dataclasses.replace(scene, **overrides)
        if args.output:
            scene.output = args.output
        if args.eye:
            scene.camera.eye = _triple(args.eye, "eye")
        if args.target:
            scene.camera.target = _triple(args.target, "target")
        if args.fov is not None:
            scene.camera.fov = args.fov
        out.append(scene.validated())
    return out


def _frame_path(output, index, frames):
    if "%" in output:
        return output % index
    if frames == 1:
        return output
    stem, ext = os.path.splitext(output)
    return f"{stem}_{index:04d}{ext}"


def main(args):
    if args.frames < 1:
        raise RenderError(f"--frames must be at least 1, got {args.frames}")
    scenes = scenes_from_args(args)
    for scene in scenes:
        if "%" in scene.output:
            try:
                scene.output % 0
            except (TypeError, ValueError):
                raise RenderError(f"output {scene.output}: a frame pattern needs one integer field such as %04d") from None
        folder = os.path.dirname(os.path.abspath(_frame_path(scene.output, 0, args.frames)))
        if not os.path.isdir(folder) and "%" not in scene.output:  # a frame pattern's folder is made
            raise RenderError(f"output {scene.output}: folder {folder} does not exist")
    progress = _Progress(len(scenes) * args.frames)
    written = []
    for scene in scenes:
        renderer = make_renderer(scene)
        try:
            images = []
            for i in range(args.frames):
                images.append(renderer.render(360.0 * i / args.frames))
                progress.step(os.path.basename(scene.source or _frame_path(scene.output, i, args.frames)))
        finally:
            renderer.release()
        for i, image in enumerate(images):  # written after the whole scene rendered
            path = _frame_path(scene.output, i, args.frames)
            if "%" in scene.output:
                os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
            written.append(save_image(path, image))
    for scene in scenes:
        w, h = scene.size
        what = (f"{scene.object}, {scene.mapping} mapping ({scene.evaluation}), {w}x{h}"
                f"{f' x{scene.supersampling} supersampled' if scene.supersampling > 1 else ''}")
        first = _frame_path(scene.output, 0, args.frames)
        more = f" and {args.frames - 1} more frame(s)" if args.frames > 1 else ""
        print(f"glenv render: wrote {os.path.abspath(first)}{more} ({what})", file=sys.stderr)
    return 0

