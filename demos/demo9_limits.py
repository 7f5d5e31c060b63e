"""Demo 9: the limits environment mapping is known for.

1. No self-reflection. An environment map holds only what is far away: a mirror torus seen
   at an angle should reflect its own far side in its hole, but the map knows nothing of
   the torus. A small ray tracer (numpy, the exact torus) finds the pixels whose reflected
   ray hits the torus again (magenta in the middle panel) and shows what a real mirror
   would show there (two bounces, right); the environment-mapped frame shows the single
   bounce everywhere.
2. Curved versus flat. A curved mirror sweeps its reflected rays over a large part of the
   map: each pixel spans several degrees of it, detail compressed and convincing. A flat
   mirror reflects a narrow cone, no wider than the camera's own view of it: its whole face
   samples a small patch of the map, magnified, and without any parallax, which is exactly
   where the "infinitely far environment" assumption shows.

    python demos/demo9_limits.py
"""
import numpy as np

from common import *  # noqa: F401,F403
from glenv import render

TORUS_EYE = (0.0, 1.9, 2.4)
FLAT_EYE = (0.0, 0.35, 3.0)
# freeglut's glutSolidTorus(0.35, 0.9) (ring in the xy plane, axis z), fitted by glenv.render
# to a bounding radius of 1: both radii scaled by 1 / 1.25
RING, TUBE = 0.9 / 1.25, 0.35 / 1.25
CUBE_HALF = 1 / np.sqrt(3.0)  # glutSolidCube fitted: corners on the unit sphere


def torus_sdf(p):
    q = np.sqrt(p[..., 0] ** 2 + p[..., 1] ** 2) - RING
    return np.sqrt(q * q + p[..., 2] ** 2) - TUBE


def torus_normal(p):
    rxy = np.maximum(np.sqrt(p[..., 0] ** 2 + p[..., 1] ** 2), 1e-12)
    centre = np.stack([p[..., 0] / rxy * RING, p[..., 1] / rxy * RING, np.zeros(p.shape[:-1])], -1)
    n = p - centre
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def trace(origin, direction, far=8.0, steps=160):
    """Sphere tracing against the torus: (hit mask, hit points)."""
    t = np.zeros(direction.shape[:-1])
    alive = np.ones(t.shape, bool)
    hit = np.zeros(t.shape, bool)
    for _ in range(steps):
        p = origin + t[..., None] * direction
        d = torus_sdf(p)
        hit |= alive & (d < 1e-5)
        alive &= ~hit & (t < far)
        t = np.where(alive, t + d, t)
    return hit, origin + t[..., None] * direction


def torus_analysis(width, height):
    """Per pixel: on the torus, the single-bounce colour (what environment mapping shows),
    whether the reflected ray hits the torus again, and the two-bounce colour."""
    rays = camera_rays(width, height, 40.0, TORUS_EYE)
    eye = np.broadcast_to(np.asarray(TORUS_EYE, np.float64), rays.shape)
    hit, p = trace(eye, rays)
    n = torus_normal(p)
    facing = -np.sum(rays * n, -1)
    r = rays - 2 * np.sum(rays * n, -1, keepdims=True) * n
    again, p2 = trace(p + 2e-3 * n, r, far=4.0)
    n2 = torus_normal(p2)
    r2 = r - 2 * np.sum(r * n2, -1, keepdims=True) * n2
    one = studio(r)
    two = np.where(again[..., None], studio(r2), one)
    return {"hit": hit, "facing": facing, "self": hit & again, "one_bounce": one, "two_bounce": two, "r": r}


def scene(obj, eye, width, height, supersampling=1, tessellation=0):
    return render.Scene(object=obj, mapping="latlong", evaluation="fragment", size=(width, height),
                        supersampling=supersampling, tessellation=tessellation, background=(0.1, 0.1, 0.12),
                        camera=render.Camera(eye=eye), output="unused.png", env_size=512)


def degrees_per_pixel(directions, mask):
    """Mean angle (degrees) between the reflected directions of horizontally adjacent pixels
    inside `mask`: how much of the environment one pixel spans. A flat mirror spans what a
    camera ray spans (the field of view over the width); a curved one many times more."""
    both = mask[:, 1:] & mask[:, :-1]
    a, b = directions[:, 1:][both], directions[:, :-1][both]
    cos = np.sum(a * b, -1) / (np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1))
    return float(np.degrees(np.arccos(np.clip(cos, -1, 1))).mean())


def flat_face(width, height):
    """The cube's front face (z = CUBE_HALF): pixel mask and reflected directions."""
    rays = camera_rays(width, height, 40.0, FLAT_EYE)
    t = (CUBE_HALF - FLAT_EYE[2]) / rays[..., 2]
    p = np.asarray(FLAT_EYE) + t[..., None] * rays
    on = (t > 0) & (np.abs(p[..., 0]) < CUBE_HALF * 0.98) & (np.abs(p[..., 1]) < CUBE_HALF * 0.98)
    r = rays * np.array([1.0, 1.0, -1.0])
    return on, r


def curved(width, height):
    rays = camera_rays(width, height, 40.0, FLAT_EYE)
    hit, r, _, facing = mirror_sphere(rays, FLAT_EYE)
    return hit & (facing > 0.2), r


def make(width=240, height=180):
    torus = torus_analysis(width, height)
    torus["frame"] = render.render_scene(scene("torus", TORUS_EYE, width, height, tessellation=160)).image
    on, r_flat = flat_face(width, height)
    sphere_mask, r_sphere = curved(width, height)
    return {
        "torus": torus,
        "cube": render.render_scene(scene("cube", FLAT_EYE, width, height)).image,
        "sphere": render.render_scene(scene("sphere", FLAT_EYE, width, height, tessellation=128)).image,
        "flat_mask": on, "flat_r": r_flat, "sphere_mask": sphere_mask, "sphere_r": r_sphere,
        "flat_degrees_per_pixel": degrees_per_pixel(r_flat, on),
        "sphere_degrees_per_pixel": degrees_per_pixel(r_sphere, sphere_mask),
    }


def main():
    result = make(320, 240)
    torus = result["torus"]
    marked = to_uint8(torus["frame"][..., :3]).copy()
    marked[torus["self"]] = (255, 0, 255)
    truth = to_uint8(np.where(torus["self"][..., None], torus["two_bounce"], torus["frame"][..., :3]))
    share = torus["self"].sum() / max(torus["hit"].sum(), 1)
    images = [torus["frame"], marked, truth, result["cube"], result["sphere"]]
    labels = ["environment-mapped torus", f"reflects itself ({share:.0%} of it)", "a real mirror (2 bounces)",
              f"flat: {result['flat_degrees_per_pixel']:.2f} deg of environment/pixel",
              f"curved: {result['sphere_degrees_per_pixel']:.2f} deg/pixel"]
    path = save(panels(images, labels, columns=3), "demo9_limits")
    print(path)


if __name__ == "__main__":
    main()
