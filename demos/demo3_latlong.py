"""Demo 3: Blinn & Newell's latitude-longitude reflection map.

Blinn and Newell (1976) indexed the environment by the reflected ray's longitude and
latitude: u = 1/2 + atan2(x, -z) / 2pi, v = 1/2 - atan2(y, sqrt(x^2 + z^2)) / pi
(glenv.envmap.LatLong's convention; the seam u = 0 | 1 lies at +z, behind the default camera).
GL 1.x has no such texgen mode; glenv.render evaluates it in GLSL (shaders/render/mapping.glsl),
per fragment (with derivatives taken across the seam), or per vertex as texgen would: then a
triangle straddling the seam interpolates u from ~1 back to ~0 through the whole map, the
artefact that made lat-long maps awkward for per-vertex hardware.

    python demos/demo3_latlong.py
"""
import numpy as np

from common import *  # noqa: F401,F403
from glenv import render

EYE = (0.0, 0.6, 3.2)


def scene(obj, evaluation, width, height, tessellation=0, supersampling=2):
    return render.Scene(object=obj, mapping="latlong", evaluation=evaluation, size=(width, height),
                        supersampling=supersampling, tessellation=tessellation, background=(0.1, 0.1, 0.12),
                        camera=render.Camera(eye=EYE), output="unused.png", env_size=512)


def seam_distance(width, height):
    """Per pixel of the unit sphere: hit mask and the reflected ray's angular distance (deg)
    from the seam half-plane (azimuth atan2(x, -z) = +-180 deg)."""
    rays = camera_rays(width, height, 40.0, EYE)
    hit, r, _, facing = mirror_sphere(rays, EYE)
    azimuth = np.degrees(np.arctan2(r[..., 0], -r[..., 2]))
    return hit & (facing > 0.25), 180.0 - np.abs(azimuth), r


def make(width=240, height=180, coarse=12):
    out = {}
    out["teapot"] = render.render_scene(scene("teapot", "fragment", width, height)).image
    for evaluation in ("vertex", "fragment"):
        out[f"sphere_{evaluation}"] = render.render_scene(
            scene("sphere", evaluation, width, height, tessellation=coarse, supersampling=1)).image
    out["map"] = render.builtin_environment().data[0, ::4, ::4, :3]
    return out


def main():
    result = make()
    h = result["teapot"].shape[0]
    from PIL import Image

    m = np.asarray(Image.fromarray(to_uint8(result["map"])).resize((2 * h, h)))
    path = save(panels([m, result["teapot"], result["sphere_vertex"], result["sphere_fragment"]],
                       ["the lat-long map (u: longitude, v: latitude)", "teapot, per fragment",
                        "sphere (12 slices), per vertex", "the same, per fragment"], columns=4),
                "demo3_latlong")
    print(path)


if __name__ == "__main__":
    main()
