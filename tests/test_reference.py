"""glenv.reference (the float64 yardstick) on its own, against the GPU path, and glenv bench."""
import json
import math

import numpy as np
import pytest

from glenv import bench as B
from glenv import bench_mesa as BM
from glenv import reference as R
from glenv.envmap.params import LatLong


# -- the model on its own ----------------------------------------------------------------------

def test_camera_matches_glu_matrices():
    from glenv import matrix as M

    cam = R.Camera()
    origin, d = cam.rays(8, 6)
    assert d.shape == (6, 8, 3) and np.allclose(np.linalg.norm(d, axis=-1), 1)
    # every ray projects back onto its own pixel centre
    pm = cam.projection(8 / 6) @ cam.view()
    p = np.concatenate([origin + 3 * d, np.ones((6, 8, 1))], axis=-1) @ pm.T
    ndc = p[..., :2] / p[..., 3:]
    assert np.allclose(ndc[0, 0], [-1 + 1 / 8, 1 - 1 / 6]) and np.allclose(ndc[-1, -1], [1 - 1 / 8, -1 + 1 / 6])
    assert np.allclose(cam.view(), M.look_at(cam.eye, cam.target, cam.up))


@pytest.mark.parametrize("obj", ["sphere", "torus"])
def test_hits_lie_on_the_surface_with_unit_normals(obj):
    cam = R.Camera()
    origin, d = cam.rays(64, 64)
    t, p, n = R.intersect(obj, origin, d.reshape(-1, 3))
    hit = np.isfinite(t)
    assert 0.2 < hit.mean() < 0.9
    p, n = p[hit], n[hit]
    assert np.allclose(np.linalg.norm(n, axis=-1), 1)
    if obj == "sphere":
        assert np.abs(np.linalg.norm(p, axis=-1) - 1).max() < 1e-12
        assert np.allclose(n, p)
    else:
        ring = np.linalg.norm(p[:, :2], axis=-1)
        tube = np.hypot(ring - R.TORUS_MAJOR, p[:, 2])
        assert np.abs(tube - R.TORUS_MINOR).max() < 1e-9
    # the nearest hit: the normal faces the camera
    assert (np.sum(n * (origin - p), axis=-1) > 0).all()


def test_mappings_agree_on_one_environment():
    # three parameterizations of one environment: the same picture up to texture resolution
    images = {m: R.render(R.Scene("sphere", m, 96, 96, 256), "linear") for m in ("cube", "latlong")}
    _, hit, r = R.shade(R.Scene("sphere", "cube", 96, 96, 256))
    exact = R.environment(r)
    for m, ref in images.items():
        k = ref.mask
        assert np.abs(ref.image[k][:, :3] - exact.reshape(96, 96, 4)[k][:, :3]).max() * 255 < 3, m
    assert images["cube"].seconds > 0


def test_nearest_and_linear_sampling_semantics():
    img = np.zeros((1, 2, 4, 4), np.uint8)
    img[0, :, :, 0] = [[0, 100, 200, 250], [0, 100, 200, 250]]
    face = np.zeros(3, np.int64)
    s = np.array([0.125, 0.3, 0.99])
    t = np.array([0.5, 0.5, 0.5])
    near = R.sample([img], face, s, t, "nearest")[:, 0] * 255
    assert near.tolist() == [0, 100, 250]
    lin = R.sample([img], face, s, t, "linear")[:, 0] * 255
    # s = 0.3: texel space 1.2 - 0.5 = 0.7 → 0.3·texel0 + 0.7·texel1; s = 0.99: clamped at the edge
    assert np.allclose(lin, [0, 70, 250])
    rep = R.sample([img], face, np.array([0.0]), np.array([0.5]), "linear", wrap=("repeat", "clamp"))[0, 0] * 255
    assert np.isclose(rep, 125)  # half of the last texel, half of the first


def test_trilinear_level_of_detail_from_quad_derivatives():
    # s = x · k / W0 across the frame: ρ = k texels per pixel, λ = log2 k
    H, W, W0 = 4, 8, 64
    for k in (1.0, 4.0, 8.0):
        x = np.arange(W)[None, :].repeat(H, 0)
        s = (x + 0.5) * k / W0
        t = np.full((H, W), 0.5)
        lam = R.quad_lod("sphere", None, np.zeros((H, W), np.int64), s, t, np.ones((H, W), bool), (W0, W0))
        assert np.allclose(lam, math.log2(k))
    levels = R.texture_levels("sphere", 16, mipmaps=True)
    assert [lv.shape[1] for lv in levels] == [16, 8, 4, 2, 1]
    one = R.sample(levels, np.zeros(1, np.int64), np.array([0.3]), np.array([0.6]), "trilinear", lod=np.array([99.0]))
    assert np.allclose(one * 255, levels[-1][0, 0, 0])  # λ past the chain: the 1×1 level


def test_latlong_derivatives_wrap_at_the_seam():
    # u jumps 1 → 0 between two pixels: the derivative is the short way round, not −1
    s = np.array([[0.999, 0.001], [0.999, 0.001]])
    t = np.full((2, 2), 0.5)
    lam = R.quad_lod("latlong", None, np.zeros((2, 2), np.int64), s, t, np.ones((2, 2), bool), (512, 256))
    assert np.allclose(lam, math.log2(0.002 * 512))
    assert LatLong().locate(np.array([0.0, 0.0, 1.0]))[1][0] == 1.0


def test_render_rejects_unmodelled_objects():
    with pytest.raises(ValueError, match="teapot"):
        R.Scene("cow", "sphere")
    with pytest.raises(ValueError):
        R.render(R.Scene(), filter="anisotropic")
    with pytest.raises(ValueError, match="cast_mesh"):
        R.intersect("teapot", np.zeros(3), np.ones((1, 3)))


def test_teapot_mesh_cast():
    positions, normals, tris = R.teapot_mesh(R.TEAPOT_SIZE)
    assert tris.shape[1] == 3 and tris.max() < len(positions)
    assert np.allclose(np.linalg.norm(normals, axis=-1), 1, atol=1e-5)
    extent = positions.max(0) - positions.min(0)
    assert extent[2] < extent[0] and extent[0] < 2.2  # upright (+z) and about sphere-sized
    # a single triangle seen head-on: hits inside, none outside, barycentric normals
    tri = (np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0, 0.5, 0]], np.float32),
           np.array([[0, 0, 1], [0, 0, 1], [0, 0.6, 0.8]], np.float32), np.array([[0, 1, 2]], np.uint32))
    cam = R.Camera(eye=(0.0, 0.0, 3.0), up=(0.0, 1.0, 0.0))
    hit, p, n = R.cast_mesh(tri, cam, 32, 32)
    assert 50 < hit.sum() < 32 * 32 / 2
    assert np.abs(p[hit][:, 2]).max() < 1e-12 and np.allclose(np.linalg.norm(n[hit], axis=-1), 1)
    assert not hit[0, 0] and not hit[-1, -1] and hit[16, 16]
    ref = R.render(R.Scene("teapot", "cube", 48, 48, 16), "linear")
    assert ref.mask.mean() > 0.2 and np.isfinite(ref.image).all()


def test_supersampled_coverage():
    ref = R.render(R.Scene("torus", "sphere", 48, 48, 32), "linear", ss=2)
    assert ref.image.shape == (48, 48, 4)
    partial = (ref.coverage > 0) & (ref.coverage < 1)
    assert partial.any() and not ref.mask[partial].any()
    assert np.allclose(ref.image[..., 3], ref.coverage)


# -- against the GPU path ------------------------------------------------------------------------

try:
    import glenv

    glenv.Context(1, 1).close()
    HAVE_GL = True
except Exception:  # pragma: no cover
    HAVE_GL = False
needs_gl = pytest.mark.skipif(not HAVE_GL, reason="no headless GL context (EGL/OSMesa) here")


@needs_gl
@pytest.mark.parametrize("obj,mapping,bound", [("sphere", "sphere", 1.2), ("sphere", "cube", 1.2),
                                               ("sphere", "latlong", 1.2), ("torus", "cube", 2.0)])
def test_per_fragment_gpu_within_a_level_of_the_reference(obj, mapping, bound):
    # small frames have a larger share of silhouette pixels, where tessellation shows; the
    # torus' inner silhouette doubles that (its 64 sides are longer than the sphere's)
    cell = B.Cell(obj, mapping, "fragment", 64, 128, "linear", 1)
    timing, frame, stats, tris = B.render_cell(cell, 128, 128, warmup=0, runs=1)
    ref = R.render(cell.scene(128, 128), "linear")
    err = B.error_stats(frame, ref)
    assert err["covered"] > 0.9 * ref.mask.sum()
    assert err["rms"] < bound, err
    assert stats["compiled"] >= 1 and tris == len(BM.mesh(obj, 64)[2])


@needs_gl
def test_teapot_per_fragment_matches_its_exact_mesh_reference():
    # the reference casts the very mesh glenv draws: per fragment only float32 and rasterization
    # differ; per vertex the sphere map's interpolation artefacts show
    errs = {}
    for ev in ("vertex", "fragment"):
        cell = B.Cell("teapot", "sphere", ev, B.TEAPOT_SEGMENTS, 64, "linear", 1)
        _, frame, _, tris = B.render_cell(cell, 96, 96, warmup=0, runs=1)
        errs[ev] = B.error_stats(frame, R.render(cell.scene(96, 96), "linear"))
    assert errs["fragment"]["rms"] < 1.5, errs
    assert errs["vertex"]["rms"] > 3 * errs["fragment"]["rms"], errs


@needs_gl
def test_reference_sees_the_per_vertex_silhouette_artefact():
    # per-vertex sphere-map coordinates interpolate through the disc near the rim: the reference
    # must tell the two modes apart on a coarse torus
    errs = {}
    for ev in ("vertex", "fragment"):
        cell = B.Cell("torus", "sphere", ev, 32, 64, "linear", 1)
        _, frame, _, _ = B.render_cell(cell, 96, 96, warmup=0, runs=1)
        errs[ev] = B.error_stats(frame, R.render(cell.scene(96, 96), "linear"))["rms"]
    assert errs["vertex"] > 1.2 * errs["fragment"], errs


@needs_gl
def test_mesa_glenv_and_reference_agree_per_vertex():
    pytest.importorskip("OpenGL", reason="PyOpenGL runs Mesa's compat pipeline")
    cell = B.Cell("sphere", "cube", "vertex", 64, 64, "nearest", 1)
    with BM.MesaWorker() as mesa:
        try:
            mesa.setup(B._spec(cell, 96, 96))
        except RuntimeError as exc:
            pytest.skip(f"Mesa's compat pipeline is not available here: {exc}")
        assert len(mesa.time(2)) == 2
        mesa_frame = mesa.image()
    _, frame, _, _ = B.render_cell(cell, 96, 96, warmup=0, runs=1)
    ref = R.render(cell.scene(96, 96), "nearest")
    print("Mesa vs reference", B.error_stats(mesa_frame, ref), "glenv", B.error_stats(frame, ref))
    assert B.error_stats(mesa_frame, ref)["rms"] < 3
    both = (frame[..., 3] == 255) & (mesa_frame[..., 3] == 255)
    diff = np.abs(frame.astype(int) - mesa_frame.astype(int))[both]
    assert both.sum() > 1000 and np.mean(diff.max(axis=-1) <= 2) > 0.99


# -- glenv bench ---------------------------------------------------------------------------------

@needs_gl
def test_bench_small_grid_json_plot_and_budget(tmp_path, capsys):
    out, png, md = tmp_path / "b.json", tmp_path / "b.png", tmp_path / "b.md"
    rc = B.main(["--size", "48", "--object", "sphere", "--mapping", "sphere,latlong", "--segments", "16",
                 "--env-size", "32", "--filter", "linear", "--ss", "1", "--runs", "2", "--warmup", "0",
                 "--no-mesa", "--quiet", "--json", str(out), "--plot", str(png), "--markdown", str(md),
                 "--budget-rms", "1000"])
    assert rc == 0
    text = capsys.readouterr().out
    assert "cheapest cell within RMS 1000" in text and "RMS" in text
    data = json.loads(out.read_text())
    assert len(data["cells"]) == 4 and not data["errors"]
    for row in data["cells"]:
        assert row["ms"] > 0 and row["programs"] >= 1 and row["mtri_s"] > 0 and math.isfinite(row["rms"])
    assert {r["eval"] for r in data["cells"]} == {"vertex", "fragment"}
    assert all("x_vertex" in r for r in data["cells"] if r["eval"] == "fragment")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert md.read_text().startswith("| object")
    pick = B.cheapest(data["cells"], 1000)
    assert B.cost(pick) == min(r["cpu_ms"] for r in data["cells"])
    assert B.cheapest(data["cells"], -1) is None


def test_pareto_front_and_table():
    rows = [{"ms": 1.0, "rms": 5.0}, {"ms": 2.0, "rms": 1.0}, {"ms": 3.0, "rms": 2.0}, {"ms": 4.0, "rms": 0.5}]
    assert [r["ms"] for r in B.pareto(rows)] == [1.0, 2.0, 4.0]
    cells = B.cells_of(B.QUICK_GRID)
    assert len(cells) == 6 and len({c.id for c in cells}) == 6
    assert len(B.cells_of(B.GRID)) == 288 + 72  # the teapot has one tessellation
    assert "×Mesa" in B.format_table([])
