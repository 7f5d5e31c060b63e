"""Demo 2: the cylindrical mapping (u, v) = (theta / 2pi, z) and the two-part S/O mapping.

Bier & Sloan's two-part texture mapping: the S-mapping puts the 2D texture on a simple
intermediate surface (a cylinder: (u, v) = (theta / 2pi, z); a cube: one face image per side;
a sphere: latitude-longitude), the O-mapping carries it onto the object by a ray from each
object point: along the reflected view ray, along the surface normal, or from the object's
centroid through the point. The 3x3 table shows all nine on the teapot with a labelled grid
texture (glenv.render, mapping = "cylinder", intermediate / omap). With O-mapping by
reflected ray the texture behaves as an environment; by normal or centroid it is glued on.

    python demos/demo2_two_part_mapping.py
"""
import numpy as np

from common import *  # noqa: F401,F403
from glenv import render

INTERMEDIATES = ("cylinder", "cube", "sphere")
OMAPS = ("reflected", "normal", "centroid")


def grid_texture(width=256, height=128, cells=(8, 4)):
    """A colour grid (top row first): hue by column, brightness by row, dark grid lines."""
    v, u = np.meshgrid((np.arange(height) + 0.5) / height, (np.arange(width) + 0.5) / width, indexing="ij")
    cu, cv = np.floor(u * cells[0]), np.floor(v * cells[1])
    hue = cu / cells[0]
    rgb = np.stack([0.5 + 0.5 * np.cos(2 * np.pi * (hue - k / 3)) for k in range(3)], -1)
    rgb = rgb * (0.55 + 0.45 * (cv % 2))[..., None]
    lines = (np.abs(u * cells[0] - np.round(u * cells[0])) < 0.04) | (np.abs(v * cells[1] - np.round(v * cells[1])) < 0.06)
    rgb[lines] = 0.08
    return rgb.astype(np.float32)


def gradient_texture(width=256, height=128):
    """Red = u, green = t (1 at the top row): reads the (u, v) a pixel got back directly."""
    u = (np.arange(width) + 0.5) / width
    t = 1 - (np.arange(height) + 0.5) / height
    return np.stack(np.broadcast_arrays(u[None, :], t[:, None], np.zeros((height, width))), -1).astype(np.float32)


def scene(obj, texture, intermediate, omap, width, height, **kw):
    return render.Scene(object=obj, mapping="cylinder", intermediate=intermediate, omap=omap, base_texture=texture,
                        size=(width, height), supersampling=kw.pop("supersampling", 2),
                        camera=kw.pop("camera", render.Camera(eye=(0.0, 0.9, 2.7))),
                        background=kw.pop("background", (0.12, 0.12, 0.14)), output="unused.png", **kw)


def make(width=220, height=170, obj="teapot", texture=None):
    texture = grid_texture() if texture is None else texture
    table = {}
    for intermediate in INTERMEDIATES:
        for omap in OMAPS:
            table[(intermediate, omap)] = render.render_scene(scene(obj, texture, intermediate, omap, width, height)).image
    return {"texture": texture, "table": table}


def main():
    result = make()
    images, labels = [], []
    for intermediate in INTERMEDIATES:
        for omap in OMAPS:
            images.append(result["table"][(intermediate, omap)])
            labels.append(f"{intermediate} / O-map: {omap}")
    table = panels(images, labels, columns=3)
    from PIL import Image

    w = table.shape[1]
    tex = np.asarray(Image.fromarray(to_uint8(result["texture"])).resize((w // 2, w // 4)))
    strip = np.full((w // 4, w, 3), 24, np.uint8)
    strip[:, w // 4:w // 4 + w // 2] = label(tex, "the texture (S-mapped onto the intermediate)")
    path = save(np.concatenate([strip,
                                np.full((4, table.shape[1], 3), 24, np.uint8), table]), "demo2_two_part_mapping")
    print(path)


if __name__ == "__main__":
    main()
