"""The nine demos (demos/), each run small, each frame checked for what the demo shows."""
import importlib
import math
import sys
from pathlib import Path

import numpy as np
import pytest

DEMOS = Path(__file__).resolve().parent.parent / "demos"
sys.path.insert(0, str(DEMOS))

from glenv import render  # noqa: E402
from glenv.imagediff import compare  # noqa: E402

common = importlib.import_module("common")


def demo(name):
    return importlib.import_module(name)


def levels(a, b):
    """Per-pixel max channel difference in 8-bit levels (float images in [0, 1] or uint8)."""
    to = lambda x: x[..., :3].astype(np.float64) * (1.0 if x.dtype == np.uint8 else 255.0)
    return np.abs(to(a) - to(b)).max(-1)


def test_demo1_texture_sticks_reflection_does_not():
    d = demo("demo1_texture_vs_envmap")
    still = d.make(96, 96, obj="sphere", spin=0.0)
    spun = d.make(96, 96, obj="sphere", spin=40.0)
    # a sphere spun about its centre: same normals at every pixel -> same reflection ...
    assert compare(still["environment"], spun["environment"]).bad_fraction < 0.005
    # ... while the texture turns with the surface
    assert compare(still["texture"], spun["texture"]).bad_fraction > 0.1
    assert compare(still["texture"], still["environment"]).bad_fraction > 0.3


def test_demo2_cylindrical_and_spherical_s_mapping_coordinates():
    """A gradient texture (red = u, green = t) reads back the (u, v) each pixel got: for the
    cylinder, (theta / 2pi, z) of the point projected from the centroid; for the sphere
    intermediate, its longitude and latitude."""
    d = demo("demo2_two_part_mapping")
    w, h = 96, 72
    texture = d.gradient_texture()
    cam = render.Camera(eye=(0.0, 0.9, 2.7))
    rays = common.camera_rays(w, h, cam.fov, cam.eye)
    hit, _, n, facing = common.mirror_sphere(rays, cam.eye)
    theta_u = 0.5 + np.arctan2(n[..., 0], -n[..., 2]) / (2 * np.pi)
    rxz = np.hypot(n[..., 0], n[..., 2])
    inside = hit & (facing > 0.3) & (np.abs(theta_u - 0.5) < 0.45)
    for intermediate, t_expected in (("cylinder", 0.5 + 0.5 * n[..., 1] / np.maximum(rxz, 1e-9)),
                                     ("sphere", 0.5 + np.arctan2(n[..., 1], rxz) / np.pi)):
        scene = d.scene("sphere", texture, intermediate, "centroid", w, h, supersampling=1,
                        camera=cam, tessellation=128)
        image = render.render_scene(scene).image
        ok = inside & (t_expected > 0.05) & (t_expected < 0.95)
        assert ok.sum() > 400
        assert np.median(np.abs(image[..., 0] - theta_u)[ok]) < 0.01, intermediate
        assert np.median(np.abs(image[..., 1] - t_expected)[ok]) < 0.01, intermediate


def test_demo3_per_vertex_latlong_fails_at_the_seam():
    d = demo("demo3_latlong")
    w, h = 120, 90
    frames = {ev: render.render_scene(d.scene("sphere", ev, w, h, tessellation=24, supersampling=1)).image
              for ev in ("vertex", "fragment")}
    on, seam_deg, r = d.seam_distance(w, h)
    band, rest = on & (seam_deg < 20), on & (seam_deg > 60)
    assert band.sum() > 30 and rest.sum() > 300
    # on one mesh the two evaluations differ by the texgen interpolation only: near the seam
    # per-vertex u runs back through the whole map, elsewhere it is close
    diff = levels(frames["vertex"], frames["fragment"])
    wild = lambda region: (diff[region] > 48).mean()  # colours from elsewhere in the map
    assert wild(band) > 0.05 and wild(band) > 5 * wild(rest), (wild(band), wild(rest))
    # and per fragment the seam is not special: it matches the analytic colour there too
    # (means over the band: robust to the map's filtering of the checker)
    expected = common.studio(r)
    assert np.abs(frames["fragment"][..., :3][band].mean(0) - expected[band].mean(0)).max() * 255 < 8


def test_demo4_distant_mirror_ball_shows_its_sphere_map():
    d = demo("demo4_sphere_map_from_env")
    size = 96
    image, _ = d.build(size)
    ball = d.distant_sphere(image, size)
    # pixel (row, col) of the orthographic frame sees normal x = 2(col + 1/2)/size - 1: the
    # sphere map's own texel grid (rows flipped: the frame is top row first, t is up)
    c = (np.arange(size) + 0.5) / size * 2 - 1
    x, y = np.meshgrid(c, c)
    disc = (x * x + y * y) < 0.9 ** 2
    err = levels(ball[::-1], common.to_uint8(image))[disc]
    assert np.median(err) < 2 and np.percentile(err, 99) < 24
    outside = (x * x + y * y) > 1.05
    assert (ball[::-1][outside][:, :3] == 0).all()


def test_demo5_cube_map_from_six_files_matches_sky_and_reflection():
    d = demo("demo5_cube_map_skybox")
    w, h = 96, 72
    result = d.make(w, h, face_size=64, obj="sphere")
    assert result["files"] == ["posx.png", "negx.png", "posy.png", "negy.png", "posz.png", "negz.png"]
    frame = result["frame"]
    rays = common.camera_rays(w, h, d.FOV, d.EYE)
    hit, r, _, facing = common.mirror_sphere(rays, d.EYE)
    sky = ~common.mirror_sphere(rays, d.EYE, radius=1.05)[0]
    assert np.median(levels(frame, common.studio(rays))[sky]) < 4       # the skybox
    on = hit & (facing > 0.3)
    assert np.median(levels(frame, common.studio(r))[on]) < 6            # the reflection


def test_demo6_dynamic_cube_map_follows_the_cubes():
    d = demo("demo6_dynamic_cube_map")
    w, h = 240, 180
    result = d.make(w, h, frames=2, face_size=64)
    f0, f1 = result["frames"]
    rays = common.camera_rays(w, h, d.FOV, d.EYE)
    hit, _, _, facing = common.mirror_sphere(rays, d.EYE)
    assert compare(f0, f1).bad_fraction > 0.02 and levels(f0, f1)[hit].mean() > 1
    checked = 0
    for frame, phase in zip(result["frames"], result["phases"]):
        for position, color in zip(d.cube_positions(phase), d.CUBE_COLORS):
            row, col = d.reflection_pixel(position, w, h)
            if not (0 <= row < h and 0 <= col < w) or facing[row, col] < 0.5:
                continue  # reflected near the rim: too thin to sample
            patch = frame[row - 1:row + 2, col - 1:col + 2, :3].reshape(-1, 3).astype(int)
            dominant = int(np.argmax(color))
            others = [c for c in range(3) if color[c] < 0.5]
            best = patch[np.argmax(patch[:, dominant] - patch[:, others].max(1))]
            assert best[dominant] > best[others].max() + 25, (phase, color, best)
            checked += 1
    assert checked >= 3


def test_demo7_photo_mirror_ball_round_trip():
    pytest.importorskip("skimage", reason="demo 7 needs scikit-image (the demos extra)")
    d = demo("demo7_photo_environment")
    result = d.make(96, 72, pano_height=128)
    rng = np.random.default_rng(0)
    v = rng.normal(size=(4000, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    front = v[v[:, 2] > -0.5]  # within 120 deg of the ball's view axis (+z); the rim is -z
    a = result["ball_read"].lookup(front)[..., :3]
    b = result["latlong"].lookup(front)[..., :3]
    assert np.median(np.abs(a - b)) < 0.03
    assert np.corrcoef(a.ravel(), b.ravel())[0, 1] > 0.9
    other = render.render_scene(d.scene(None, 96, 72)).image  # the built-in studio instead
    near = np.abs(result["ball_teapot"] - result["latlong_teapot"])[..., :3].mean()
    far = np.abs(other - result["latlong_teapot"])[..., :3].mean()
    assert near < 0.4 * far
    assert result["sphere_map"][..., :3].std() > 20  # the photo is on the teapot


def test_demo8_per_vertex_error_shrinks_with_tessellation():
    d = demo("demo8_vertex_vs_fragment")
    result = d.make(size=96, map_size=128)
    n = d.TESSELLATIONS
    interp = [result["interpolation_interior"][k] for k in n]
    vertex = [result["errors"][("vertex", k)] for k in n]
    assert all(a > b for a, b in zip(interp, interp[1:])), interp
    assert all(a > b for a, b in zip(vertex, vertex[1:])), vertex
    assert vertex[0] > 10 * vertex[-1]
    # at the finest mesh what is left of per-vertex texgen sits at the silhouette
    assert result["interpolation_rim"][n[-1]] > 3 * result["interpolation_interior"][n[-1]]


def test_demo9_no_self_reflection_and_flat_mirrors():
    d = demo("demo9_limits")
    w, h = 120, 90
    result = d.make(w, h)
    torus = result["torus"]
    share = torus["self"].sum() / torus["hit"].sum()
    assert share > 0.03
    frame = torus["frame"][..., :3] * 255
    # the environment-mapped torus is the single bounce (checked where the sky is smooth) ...
    smooth = torus["hit"] & (torus["facing"] > 0.3) & (torus["r"][..., 1] > 0.25)
    assert smooth.sum() > 300
    assert np.median(levels(torus["frame"], torus["one_bounce"])[smooth]) < 4
    # ... its own hole included: there the frame averages to the single bounce, while a real
    # mirror (two bounces) shows something else (means: robust to the map's filtering)
    mirrored = torus["self"]
    assert mirrored.sum() > 50
    one, two = torus["one_bounce"][mirrored].mean(0) * 255, torus["two_bounce"][mirrored].mean(0) * 255
    assert np.abs(frame[mirrored].mean(0) - one).max() < 6
    assert np.abs(two - one).max() > 15
    # flat versus curved: a pixel of the flat face spans the camera's own angular step, a
    # pixel of the sphere many times that
    step = 40.0 / h  # the vertical field of view over the height, roughly one pixel's ray step
    assert 0.5 * step < result["flat_degrees_per_pixel"] < 1.5 * step
    assert result["sphere_degrees_per_pixel"] > 4 * result["flat_degrees_per_pixel"]
    face = result["flat_mask"]
    assert np.median(levels(result["cube"], common.studio(result["flat_r"]))[face]) < 6


def test_make_gallery_writes_images(tmp_path, monkeypatch):
    monkeypatch.setenv("GLENV_GALLERY", str(tmp_path))
    gallery = demo("make_gallery")
    assert gallery.main(["4"]) == 0
    assert (tmp_path / "demo4_sphere_map_from_env.png").stat().st_size > 1000
    assert gallery.main(["12"]) == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["demo4_sphere_map_from_env.png"]
