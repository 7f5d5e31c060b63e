"""`glenv render`: the default command, scenes (TOML), every mapping checked against the
analytic reflection of the built-in environment, options, outputs and bad input."""
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from glenv import cli, render
from glenv.envmap import EnvMap, read_image
from glenv.imagediff import compare, load_png

W, H = 96, 72


def run_cli(*args):
    return cli.main(["render", *[str(a) for a in args]])


def rays(scene, offset=(0.0, 0.0)):
    """World-space unit rays through each pixel centre (+ offset pixels) of `scene`'s camera."""
    cam = scene.camera
    w, h = scene.size
    view = render.look_at(cam.eye, cam.target, cam.up)
    f = 1 / np.tan(np.radians(cam.fov) / 2)
    x = ((np.arange(w) + 0.5 + offset[0]) / w * 2 - 1) * (w / h) / f
    y = (1 - (np.arange(h) + 0.5 + offset[1]) / h * 2) / f
    d_eye = np.stack(np.broadcast_arrays(x[None, :], y[:, None], -np.ones((h, w))), -1)
    d = d_eye @ view[:3, :3]  # eye -> world: multiply by the rotation's transpose
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def sphere_reflection(scene, offset=(0.0, 0.0)):
    """Hit mask, the reflected world direction and cos(view, normal) for the unit sphere."""
    d = rays(scene, offset)
    o = np.asarray(scene.camera.eye, np.float64)
    b = d @ o
    c = o @ o - 1.0
    disc = b * b - c
    hit = disc > 0
    t = -b - np.sqrt(np.where(hit, disc, 0))
    p = o + t[..., None] * d
    n = p
    r = d - 2 * np.sum(d * n, -1, keepdims=True) * n
    return hit, r, -np.sum(d * n, -1)


def analytic_image(scene):
    """The expected frame of a mirror sphere in the built-in studio, and where it is reliable
    (on the sphere, away from the rim, and where the environment is smooth at pixel scale)."""
    hit, r, facing = sphere_reflection(scene)
    expected = render.studio_environment(r)
    spread = np.zeros(hit.shape)
    for offset in ((-0.75, -0.75), (0.75, -0.75), (-0.75, 0.75), (0.75, 0.75)):  # the pixel's footprint
        _, r2, _ = sphere_reflection(scene, offset)
        spread = np.maximum(spread, np.abs(render.studio_environment(r2) - expected).max(-1))
    reliable = hit & (facing > 0.35) & (spread < 0.02)
    return expected, reliable


def sphere_scene(**kw):
    base = dict(object="sphere", tessellation=96, size=(W, H), supersampling=1, background=(0.0, 0.0, 0.0),
                camera=render.Camera(eye=(0.4, 0.7, 3.2)), output="x.png")
    base.update(kw)
    return render.Scene(**base)


@pytest.mark.parametrize("mapping", ["cube", "latlong", "sphere"])
def test_mirror_sphere_matches_the_analytic_reflection(mapping):
    scene = sphere_scene(mapping=mapping, evaluation="fragment", env_size=512)
    image = render.render_scene(scene).image
    expected, reliable = analytic_image(scene.validated())
    assert reliable.sum() > 600
    error = np.abs(image[..., :3] - expected)[reliable] * 255
    assert np.median(error) < 3.0, np.median(error)
    assert np.percentile(error, 90) < 10.0, np.percentile(error, 90)
    # off the sphere: the background colour
    hit, _, _ = sphere_reflection(scene.validated())
    assert np.abs(image[~hit][:, :3]).max() < 0.02


def test_default_render_command(tmp_path):
    """README's first command: `glenv render` alone writes ./glenv-render.png (a teapot in the
    built-in studio), and says where."""
    done = subprocess.run([sys.executable, "-m", "glenv.cli", "render"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    out = tmp_path / "glenv-render.png"
    assert str(out) in done.stderr
    image = load_png(out)
    assert image.shape == (480, 640, 4)
    # the teapot sits in the middle, surrounded by the skybox: the centre is no sky colour,
    # the top rows are the studio's sky/horizon and the bottom rows its checker floor
    floor = image[-40:, :, :3].reshape(-1, 3).astype(int)
    assert len(np.unique(floor // 32, axis=0)) >= 2
    assert image[..., 3].min() == 255
    centre = image[200:300, 280:360, :3].astype(int)
    assert centre.std() > 10


def test_vertex_and_fragment_differ_where_expected():
    """Per-vertex lat-long coordinates interpolate across the seam (u 1 -> 0) on a coarse
    sphere: a visible band the per-fragment evaluation does not have."""
    coarse = dict(tessellation=12, env_size=256)
    vertex = render.render_scene(sphere_scene(mapping="latlong", evaluation="vertex", **coarse)).image
    fragment = render.render_scene(sphere_scene(mapping="latlong", evaluation="fragment", **coarse)).image
    expected, reliable = analytic_image(sphere_scene(**coarse).validated())
    err_v = np.abs(vertex[..., :3] - expected).max(-1)[reliable]
    err_f = np.abs(fragment[..., :3] - expected).max(-1)[reliable]
    assert np.mean(err_v) > 1.5 * np.mean(err_f)
    assert compare(vertex, fragment).bad_fraction > 0.02


def test_two_part_mapping_normal_and_centroid_agree_on_a_sphere(monkeypatch):
    monkeypatch.setattr(sys.modules[__name__], "W", 64)
    monkeypatch.setattr(sys.modules[__name__], "H", 48)
    """For a sphere centred on the intermediate surface's centre, the O-mapping by normal (ray
    P + tN) and by centroid (ray C + t(P - C)) hit the same point; the reflected ray does not."""
    frames = {omap: render.render_scene(sphere_scene(mapping="cylinder", omap=omap)).image
              for omap in ("normal", "centroid", "reflected")}
    assert compare(frames["normal"], frames["centroid"]).bad_fraction < 0.01
    assert compare(frames["normal"], frames["reflected"]).bad_fraction > 0.05
    teapot = {omap: render.render_scene(sphere_scene(object="teapot", mapping="cylinder", omap=omap)).image
              for omap in ("normal", "centroid")}
    assert compare(teapot["normal"], teapot["centroid"]).bad_fraction > 0.02


def test_transparent_background_base_texture_and_texenv(tmp_path, monkeypatch):
    monkeypatch.setattr(sys.modules[__name__], "W", 64)
    monkeypatch.setattr(sys.modules[__name__], "H", 48)
    base = tmp_path / "base.png"
    stripes = np.zeros((16, 16, 3), np.float32)
    stripes[:, ::4] = (1.0, 0.2, 0.2)
    stripes[:, 1::4] = (1.0, 0.2, 0.2)
    from glenv.imagediff import save_png

    save_png(base, stripes)
    frames = {}
    for texenv in ("replace", "modulate", "add", "decal"):
        scene = sphere_scene(background="transparent", base_texture=str(base), texenv=texenv, mapping="latlong")
        frames[texenv] = render.render_scene(scene).image
    alpha = frames["replace"][..., 3]
    hit, _, _ = sphere_reflection(sphere_scene().validated())
    assert (alpha[~hit] == 0).all() and (alpha[hit] > 0.99).mean() > 0.97
    img = {k: v[..., :3][hit] for k, v in frames.items()}
    # REPLACE ignores the base; MODULATE only darkens it (black stripes go black), ADD only
    # brightens it, DECAL blends the base in
    plain = render.render_scene(sphere_scene(background="transparent", mapping="latlong")).image[..., :3][hit]
    assert np.abs(img["replace"] - plain).max() < 2e-3
    assert (img["modulate"] <= img["replace"] + 2e-3).all()
    assert (img["add"] >= img["replace"] - 2e-3).all()
    dark = lambda x: (x.max(-1) < 0.02).mean()
    assert dark(img["modulate"]) > 0.2 and dark(img["replace"]) < 0.05
    assert compare(frames["decal"], frames["replace"]).bad_fraction > 0.05


def test_toml_scene_relative_paths_obj_and_exr(tmp_path, monkeypatch):
    pytest.importorskip("OpenEXR", reason="writing .exr needs the hdr extra (pip install 'glenv[hdr]')")
    folder = tmp_path / "scene"
    folder.mkdir()
    (folder / "tetra.obj").write_text(textwrap.dedent("""
        # a tetrahedron, no normals (smooth ones are computed)
        v 1 1 1
        v -1 -1 1
        v -1 1 -1
        v 1 -1 -1
        f 1 2 3
        f 1 4 2
        f 1 3 4
        f 2 4 3
    """))
    env = EnvMap.from_function(lambda d: np.stack([0.5 + 0.5 * d[..., 0], 0.5 + 0.5 * d[..., 1],
                                                   2.0 + 0 * d[..., 2]], -1), "latlong", 32)
    env.save(folder / "env.exr")
    (folder / "s.toml").write_text(textwrap.dedent("""
        object = "tetra.obj"
        environment = "env.exr"
        mapping = "latlong"
        size = [48, 36]
        supersampling = 2
        background = "#102030"
        output = "out/render.exr"
        [camera]
        eye = [0, 0.5, 3]
        fov = 45
    """))
    (folder / "out").mkdir()
    monkeypatch.chdir(tmp_path)
    assert run_cli(folder / "s.toml") == 0
    data, info = read_image(folder / "out" / "render.exr")
    assert info["float"] and data.shape[:2] == (36, 48)
    # HDR kept: the environment's blue channel is 2.0 everywhere, the background 0x30/255
    assert (data[..., 2] > 1.95).mean() > 0.05 and data[..., 2].max() < 2.05
    assert np.allclose(data[0, 0, :3], (0x10 / 255, 0x20 / 255, 0x30 / 255), atol=1e-3)


def test_frames_and_several_scenes_progress(tmp_path, capsys):
    for name, obj in (("a", "torus"), ("b", "cube")):
        (tmp_path / f"{name}.toml").write_text(f'object = "{obj}"\nsize = [32, 24]\nsupersampling = 1\n'
                                              f'mapping = "sphere"\noutput = "{name}_%02d.png"\n')
    assert run_cli(tmp_path / "a.toml", tmp_path / "b.toml", "--frames", 2) == 0
    err = capsys.readouterr().err
    assert "4/4" in err and "[" in err
    files = sorted(p.name for p in tmp_path.glob("*.png"))
    assert files == [f"{n}_{i:02d}.png" for n in "ab" for i in range(2)]
    a0, a1 = load_png(tmp_path / "a_00.png"), load_png(tmp_path / "a_01.png")
    assert compare(a0, a1).bad_fraction > 0.05  # the camera orbits


def test_info_shaders_lists_the_programs(tmp_path, capsys):
    (tmp_path / "s.toml").write_text('object = "sphere"\nsize = [16, 12]\nmapping = "latlong"\n'
                                     'evaluation = "vertex"\n')
    assert cli.main(["info", "--shaders", str(tmp_path / "s.toml")]) == 0
    out = capsys.readouterr().out
    assert "MAPPING=3" in out and "EVAL_FRAGMENT=0" in out and "sky" in out


@pytest.mark.parametrize("args, message", [
    (["--environment", "nope.hdr"], "no such file"),
    (["--environment", "BROKEN"], "broken.png"),
    (["--object", "dodecahedron"], "object"),
    (["--object", "missing.obj"], "no such file"),
    (["--mapping", "planar"], "invalid choice"),
    (["--size", "10"], "WIDTHxHEIGHT"),
    (["--supersampling", "0"], "supersampling"),
    (["-o", "out.jpg"], ".png or .exr"),
    (["-o", "no/such/folder/x.png"], "does not exist"),
    (["--eye", "0,0"], "three"),
    (["--background", "plaid"], "background"),
    (["--frames", "0"], "--frames"),
    (["--wat"], "unrecognized"),
    (["SCENE_BAD_KEY"], "unknown scene key"),
    (["SCENE_BAD_TOML"], "not a valid TOML"),
    (["missing.toml"], "no such scene file"),
])
def test_bad_input(args, message, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "broken.png").write_bytes(b"\x89PNG\r\n\x1a\n not really")
    (tmp_path / "bad_key.toml").write_text('objekt = "teapot"\n')
    (tmp_path / "bad.toml").write_text('object = "teapot\n')
    existing = tmp_path / "glenv-render.png"
    existing.write_bytes(b"keep me")
    replace = {"BROKEN": "broken.png", "SCENE_BAD_KEY": "bad_key.toml", "SCENE_BAD_TOML": "bad.toml"}
    before = sorted(p.name for p in tmp_path.iterdir())
    code = run_cli(*[replace.get(a, a) for a in args], "--size", "16x12") if "--size" not in args else run_cli(*args)
    err = capsys.readouterr().err.strip()
    assert code != 0
    assert len(err.splitlines()) == 1 and message in err, err
    assert existing.read_bytes() == b"keep me"
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_builtin_environment_file_matches_its_function():
    env = render.builtin_environment()
    assert env.param.name == "latlong" and env.data.shape[1:3] == (1024, 2048)
    rng = np.random.default_rng(1)
    d = rng.normal(size=(2000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    got = env.lookup(d)[..., :3]
    want = render.studio_environment(d)
    assert np.median(np.abs(got - want)) < 2 / 255


@pytest.mark.parametrize("mapping, evaluation, texenv", [("sphere", "vertex", "modulate"),
                                                         ("cube", "vertex", "modulate"),
                                                         ("cube", "fragment", "decal")])
def test_fixed_function_engine_matches_the_glsl_engine(mapping, evaluation, texenv):
    """engine = "gl" draws the scene through glenv.gl (GL_SPHERE_MAP / GL_REFLECTION_MAP
    texgen, texture-matrix camera compensation, two texture units): the same picture as
    glenv's own render shaders, which are checked against the analytic reflection above."""
    base = np.zeros((8, 8, 3), np.float32)
    base[:, :4] = (1.0, 0.5, 0.2)
    base[:, 4:] = (0.2, 0.6, 1.0)
    frames = {engine: render.render_scene(render.Scene(
        object="teapot", mapping=mapping, evaluation=evaluation, engine=engine, size=(W, H),
        supersampling=1, background="black", texenv=texenv, reflectivity=0.5,
        base_texture=base if texenv == "decal" else None, output="x.png")).image
        for engine in ("glsl", "gl")}
    stats = compare(frames["gl"], frames["glsl"])
    assert stats.bad_fraction < 0.01, stats
    assert frames["gl"][..., :3].std() > 0.1  # a teapot, not an empty frame


def test_info_shaders_of_a_fixed_function_scene(tmp_path, capsys):
    (tmp_path / "s.toml").write_text('object = "sphere"\nsize = [16, 12]\nmapping = "cube"\nengine = "gl"\n'
                                     'background = "black"\n')
    assert cli.main(["info", "--shaders", str(tmp_path / "s.toml")]) == 0
    out = capsys.readouterr().out
    assert "1 fixed-function program(s)" in out and "texgen=RRR" in out


SCENES = sorted((Path(__file__).resolve().parent.parent / "demos" / "scenes").glob("*.toml"))


@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_example_scenes(path, tmp_path):
    """The example scenes load and validate; each renders (small) to its own output name."""
    scene = render.load_scene(path).validated()
    assert scene.output.endswith(f"{path.stem}.png")
    scene.size, scene.supersampling = (32, 24), 1
    image = render.render_scene(scene).image
    assert image.shape == (24, 32, 4) and image[..., :3].std() > 0.02
