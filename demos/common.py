"""Shared helpers of the demos: a headless frame, textures, sphere maps, panels, the studio.

The demos draw with glenv.gl exactly as a PyOpenGL program would (`from glenv.gl import *`),
or with glenv.render for the mappings GL 1.x has no texgen mode for.
"""
import os
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:  # `python demos/demo1_....py` from a checkout
    sys.path.insert(0, str(ROOT))

import glenv  # noqa: E402
from glenv import render  # noqa: E402
from glenv.gl import *  # noqa: E402,F401,F403
from glenv.glu import *  # noqa: E402,F401,F403

GALLERY = ROOT / "docs" / "gallery"
studio = render.studio_environment  # world direction (..., 3) -> RGB in [0, 1], y up


def frame(width, height, draw, texgen="vertex"):
    """Run draw() on a fresh glenv.Context(width, height); return its (H, W, 4) uint8 frame."""
    ctx = glenv.Context(width, height, texgen=texgen)
    try:
        glViewport(0, 0, width, height)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        draw()
        return ctx.read_pixels()
    finally:
        ctx.close()


def to_uint8(image):
    image = np.asarray(image)
    if image.dtype == np.uint8:
        return image
    return (np.clip(image, 0, 1) * 255 + 0.5).astype(np.uint8)


def texture_2d(image, wrap=GL_REPEAT, filter=GL_LINEAR):
    """Upload an (H, W, 3) image (row 0 = t = 0, GL's order) as the bound GL_TEXTURE_2D."""
    image = np.ascontiguousarray(to_uint8(image)[..., :3])
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, image.shape[1], image.shape[0], 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
    return name


def texture_cube(faces):
    """Upload six (N, N, 3) faces in GL order (+X, -X, +Y, -Y, +Z, -Z; row 0 on top, as the
    cube-map table is written) as the bound GL_TEXTURE_CUBE_MAP."""
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, name)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for i, face in enumerate(faces):
        face = np.ascontiguousarray(to_uint8(face)[..., :3])
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, GL_RGB, face.shape[1], face.shape[0], 0, GL_RGB,
                     GL_UNSIGNED_BYTE, face)
    for pname, value in ((GL_TEXTURE_MIN_FILTER, GL_LINEAR), (GL_TEXTURE_MAG_FILTER, GL_LINEAR),
                         (GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE), (GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE),
                         (GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE)):
        glTexParameteri(GL_TEXTURE_CUBE_MAP, pname, value)
    return name


def sphere_map_directions(size):
    """Eye-space reflection direction of every sphere-map texel centre (REFERENCE §5):
    x = 2s - 1, y = 2t - 1, z = sqrt(1 - x^2 - y^2), r = 2z(x, y, z) - (0, 0, 1). Texels outside
    the disc take the rim's direction, (0, 0, -1). Rows are t (row 0 = t = 0, GL's order)."""
    c = (np.arange(size) + 0.5) / size * 2 - 1
    x, y = np.meshgrid(c, c)
    rho2 = x * x + y * y
    scale = np.where(rho2 > 1, 1 / np.sqrt(np.maximum(rho2, 1e-300)), 1.0)
    x, y = x * scale, y * scale
    z = np.sqrt(np.clip(1 - x * x - y * y, 0, 1))
    r = np.stack([2 * z * x, 2 * z * y, 2 * z * z - 1], -1)
    r[rho2 >= 1] = (0.0, 0.0, -1.0)  # exactly, not the rim's rounding noise
    return r


def sphere_map(environment, size, eye_to_world=np.identity(3)):
    """A sphere map built texel by texel: each texel's reflection direction (eye space, turned
    to world space by `eye_to_world`) looks `environment(directions)` up."""
    return environment(sphere_map_directions(size) @ np.asarray(eye_to_world).T)


def cube_faces(environment, size):
    """Six GL-ordered faces of `environment`, each texel looked up along its direction."""
    from glenv.envmap import EnvMap

    return EnvMap.from_function(environment, "cube", size).data


def start_view(width, height, clear_color=(0.1, 0.1, 0.12, 1.0), fovy=40.0):
    """Clear colour and depth, depth test on, gluPerspective(fovy) and an identity modelview."""
    glClearColor(*clear_color)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(fovy, width / height, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def look(eye, target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0)):
    """gluLookAt(eye, target, up) on the current matrix; returns the 3x3 eye -> world rotation."""
    gluLookAt(*eye, *target, *up)
    return render.look_at(eye, target, up)[:3, :3].T


def camera_rays(width, height, fov, eye, target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0)):
    """World-space unit rays through each pixel centre (top row first) of a gluPerspective(fov)
    camera at `eye` looking at `target`."""
    view = render.look_at(eye, target, up)
    f = 1 / np.tan(np.radians(fov) / 2)
    x = ((np.arange(width) + 0.5) / width * 2 - 1) * (width / height) / f
    y = (1 - (np.arange(height) + 0.5) / height * 2) / f
    d = np.stack(np.broadcast_arrays(x[None, :], y[:, None], -np.ones((height, width))), -1) @ view[:3, :3]
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def mirror_sphere(rays, eye, centre=(0.0, 0.0, 0.0), radius=1.0):
    """Where `rays` from `eye` hit a sphere: (hit mask, reflected direction, normal, facing)."""
    o = np.asarray(eye, np.float64) - np.asarray(centre, np.float64)
    b = rays @ o
    disc = b * b - (o @ o - radius * radius)
    hit = disc > 0
    t = -b - np.sqrt(np.where(hit, disc, 0))
    n = (o + t[..., None] * rays) / radius
    r = rays - 2 * np.sum(rays * n, -1, keepdims=True) * n
    return hit, r, n, -np.sum(rays * n, -1)


def label(image, text):
    """The image with `text` in its top-left corner (white on a dark strip)."""
    from PIL import Image, ImageDraw

    pil = Image.fromarray(to_uint8(image)[..., :3])
    draw = ImageDraw.Draw(pil)
    box = draw.textbbox((4, 3), text)
    draw.rectangle((0, 0, box[2] + 4, box[3] + 3), fill=(0, 0, 0))
    draw.text((4, 3), text, fill=(255, 255, 255))
    return np.asarray(pil)


def panels(images, labels=None, columns=None, gap=4):
    """Images side by side (rows of `columns`), optionally labelled, on a dark background;
    each image keeps its own size, rows are as tall as their tallest image."""
    images = [to_uint8(im)[..., :3] for im in images]
    if labels:
        images = [label(im, text) for im, text in zip(images, labels)]
    columns = columns or len(images)
    rows = [images[i:i + columns] for i in range(0, len(images), columns)]
    width = max(sum(im.shape[1] for im in row) + gap * (len(row) - 1) for row in rows)
    strips = []
    for row in rows:
        h = max(im.shape[0] for im in row)
        strip = np.full((h, width, 3), 24, np.uint8)
        x = 0
        for im in row:
            strip[:im.shape[0], x:x + im.shape[1]] = im
            x += im.shape[1] + gap
        strips.append(strip)
    out = strips[0]
    for strip in strips[1:]:
        out = np.concatenate([out, np.full((gap, width, 3), 24, np.uint8), strip])
    return out


def save(image, name, folder=None):
    """Write docs/gallery/<name>.png (or folder/<name>.png) atomically; returns the path."""
    from glenv.imagediff import save_png

    folder = Path(folder or os.environ.get("GLENV_GALLERY", GALLERY))
    folder.mkdir(parents=True, exist_ok=True)

    return save_png(folder / f"{name}.png", to_uint8(image))


def heat(error, vmax):
    """An error map (H, W) as a heat map image (black -> red -> yellow -> white)."""
    from glenv.imagediff import heatmap

    return heatmap(np.asarray(error, np.float64), vmax=vmax)
