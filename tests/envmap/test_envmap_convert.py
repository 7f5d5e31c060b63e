"""Conversions: the float64 path, the GPU path against it, seams, filters, 8-bit accuracy."""
import numpy as np
import pytest

from glenv.envmap import EnvMap, EnvMapError, evaluate, look_rotation
from glenv.envmap import params as P
from glenv.envmap import sampling as S
from glenv.envmap.accuracy import analytic_env, exact_mean
from glenv.envmap.gpu import convert_gpu

NAMES = ("cube", "latlong", "sphere", "angular", "dualparaboloid", "octahedral", "cylindrical")


def rms(a, b=0.0):
    return float(np.sqrt(np.mean((np.asarray(a, np.float64) - b) ** 2)))


@pytest.mark.parametrize("name", ["cube", "latlong", "octahedral", "cylindrical"])
def test_identity_nearest_is_exact(name, mgl):
    data = evaluate(analytic_env, name, 8)
    np.testing.assert_array_equal(S.convert_cpu(data, name, name, 8, "nearest"), data)
    np.testing.assert_allclose(convert_gpu(data, name, name, 8, "nearest", ctx=mgl), data, atol=1e-6)


PAIRS = [("latlong", "cube"), ("cube", "latlong"), ("octahedral", "dualparaboloid"),
         ("dualparaboloid", "angular"), ("sphere", "cylindrical"), ("cylindrical", "octahedral"),
         ("angular", "latlong"), ("cube", "sphere")]


@pytest.mark.parametrize("src,dst", PAIRS)
@pytest.mark.parametrize("filter", ["bilinear", "supersampled", "area"])
def test_gpu_matches_float64_path(src, dst, filter, mgl):
    data = evaluate(analytic_env, src, 32)
    cpu = S.convert_cpu(data, src, dst, 16, filter, samples=3, jitter=True, seed=7)
    gpu = convert_gpu(data, src, dst, 16, filter, samples=3, jitter=True, seed=7, ctx=mgl)
    assert gpu.dtype == np.float32 and gpu.shape == cpu.shape
    # float32 against float64; sphere-like rims amplify rounding, so judge RMS and the bulk
    assert rms(gpu, cpu) < 2e-4, rms(gpu, cpu)
    assert np.quantile(np.abs(gpu - cpu), 0.99) < 1e-5


def test_gpu_nearest_matches_except_at_texel_ties(mgl):
    data = evaluate(analytic_env, "latlong", 32)
    cpu = S.convert_cpu(data, "latlong", "cube", 16, "nearest")
    gpu = convert_gpu(data, "latlong", "cube", 16, "nearest", ctx=mgl)
    # texel centres that fall exactly on a source texel edge may round either way in float32
    assert np.mean(np.abs(gpu - cpu).max(-1) > 1e-6) < 0.05
    exact = evaluate(analytic_env, "cube", 16)
    assert rms(gpu, exact) == pytest.approx(rms(cpu, exact), rel=0.1)


def test_view_rotation_reaches_the_shader(mgl):
    sphere = P.SphereMap(rotation=look_rotation(forward=(0.3, 0.2, 1.0)))
    data = evaluate(analytic_env, "cube", 16)
    cpu = S.convert_cpu(data, "cube", sphere, 16, "bilinear")
    gpu = convert_gpu(data, "cube", sphere, 16, "bilinear", ctx=mgl)
    unrotated = S.convert_cpu(data, "cube", "sphere", 16, "bilinear")
    assert rms(gpu, cpu) < 1e-4 and rms(unrotated, cpu) > 1e-2


def test_no_nan_from_any_conversion(mgl):
    for src in NAMES:
        data = evaluate(analytic_env, src, 4)
        for dst in NAMES:
            out = convert_gpu(data, src, dst, 3, "bilinear", ctx=mgl)
            assert np.all(np.isfinite(out)), (src, dst)
            assert np.all(np.isfinite(S.convert_cpu(data, src, dst, 3, "area")))


def test_only_a_bounded_source_skips_checking_its_conversion(mgl):
    """A map whose sum of squares is finite (every |value| < 1.8e19) converts without a second
    finiteness pass, since averages cannot overflow; a finite map beyond that bound gets its
    result checked, and a result that overflowed is an error, not an Inf in the data."""
    bounded = EnvMap(evaluate(analytic_env, "cube", 4), "cube")
    out = bounded.convert("latlong", size=4, ctx=mgl)
    assert bounded._bounded and out._bounded and np.all(np.isfinite(out.data))
    huge = evaluate(analytic_env, "cube", 4)
    huge[::2] = 3e38  # +X, +Y, +Z faces
    huge[1::2] = -3e38
    wild = EnvMap(huge, "cube")
    assert not wild._bounded  # finite, accepted, but its squares overflow
    with pytest.raises(EnvMapError, match="Inf"):
        wild.convert("latlong", size=8, ctx=mgl)  # texels across face edges: -3e38 + t * 6e38


SEAM_PAIRS = [("latlong", "cube"), ("cube", "latlong"), ("cube", "cube"), ("octahedral", "octahedral"),
              ("latlong", "latlong")]


def source_seam_texels(src, dst, size, src_size):
    """Target texels whose bilinear footprint in the source crosses a border of a source face
    (lat-long seam and poles, cube edges and corners, octahedral folds)."""
    face, uv = P.get(src).locate(evaluate(lambda v: v, dst, size))
    h, w = P.get(src).face_shape(src_size)
    x, y = uv[..., 0] * w, uv[..., 1] * h
    return (x < 0.5) | (x > w - 0.5) | (y < 0.5) | (y > h - 0.5)


def seam_error_ratio(src, dst, convert, **kw):
    size, src_size = 24, (17 if src == dst else 32)  # odd sizes: borders fall inside target texels
    out = convert(evaluate(analytic_env, src, src_size), src, dst, size, "bilinear", **kw)
    err = np.abs(np.asarray(out, np.float64) - evaluate(analytic_env, dst, size)).max(-1)
    seam = source_seam_texels(src, dst, size, src_size)
    assert seam.sum() > 10 and (~seam).sum() > 10
    return rms(err[seam]) / rms(err[~seam])


@pytest.mark.parametrize("src,dst", SEAM_PAIRS)
def test_no_line_at_seams_cpu(src, dst):
    assert seam_error_ratio(src, dst, S.convert_cpu) < 1.5


@pytest.mark.parametrize("src,dst", SEAM_PAIRS)
def test_no_line_at_seams_gpu(src, dst, mgl):
    assert seam_error_ratio(src, dst, convert_gpu, ctx=mgl) < 1.5


def test_seam_metric_sees_a_clamped_border(monkeypatch):
    """The metric above is sensitive: plain clamping at the source borders fails it."""
    for name in ("latlong", "cube", "octahedral"):
        monkeypatch.setattr(type(P.get(name)), "wrap", "clamp")
    for src, dst in SEAM_PAIRS:
        assert seam_error_ratio(src, dst, S.convert_cpu) > 1.5, (src, dst)


def test_supersampled_within_one_level_for_8bit(mgl):
    for dst in ("cube", "latlong", "octahedral", "dualparaboloid", "sphere"):
        data = evaluate(analytic_env, "latlong", 64)
        out = convert_gpu(data, "latlong", dst, 32, "supersampled", samples=4, ctx=mgl)
        exact = exact_mean(analytic_env, dst, 32)
        assert rms(out, exact) < 1 / 255, dst
        assert rms(np.round(out * 255) / 255, exact) < 1 / 255, dst


def busy_env(d):
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    return np.stack([0.5 + 0.4 * np.sin(60 * x) * np.cos(50 * y + 40 * z)] * 3, -1)


@pytest.mark.parametrize("device", ["cpu", "gpu"])
def test_area_filter_does_not_alias_when_downsizing(device, request):
    data = evaluate(busy_env, "latlong", 256)
    exact = exact_mean(busy_env, "cube", 8, k=32)
    if device == "gpu":
        ctx = request.getfixturevalue("mgl")
        area = convert_gpu(data, "latlong", "cube", 8, "area", ctx=ctx)
        bilinear = convert_gpu(data, "latlong", "cube", 8, "bilinear", ctx=ctx)
    else:
        area = S.convert_cpu(data, "latlong", "cube", 8, "area")
        bilinear = S.convert_cpu(data, "latlong", "cube", 8, "bilinear")
    assert rms(area, exact) < 0.5 * rms(bilinear, exact)


def test_sphere_map_for_a_view_and_back():
    """The seed's method: each texel's reflection direction looks the environment up."""
    forward = np.array([0.4, -0.3, -1.0])
    sphere = P.SphereMap(rotation=look_rotation(forward))
    env = EnvMap.from_function(analytic_env, "latlong", 64)
    sm = env.convert(sphere, size=64, filter="bilinear", device="cpu")
    # the disc centre reflects straight back at the viewer: direction -forward
    centre = sm.data[0, 31:33, 31:33].mean(axis=(0, 1))
    np.testing.assert_allclose(centre, analytic_env(-forward / np.linalg.norm(forward)), atol=5e-3)
    back = sm.convert("latlong", size=32, filter="bilinear", device="cpu")
    exact = evaluate(analytic_env, "latlong", 32)
    d = evaluate(lambda v: v, "latlong", 32)
    f = forward / np.linalg.norm(forward)
    visible = (d @ f) < 0.5  # away from the rim direction (+forward), which the disc squeezes
    assert rms(back.data[visible], exact[visible]) < 2e-3


def test_convert_accepts_an_object_with_mgl(mgl):
    class GlenvLike:
        pass

    holder = GlenvLike()
    holder.mgl = mgl
    env = EnvMap.from_function(analytic_env, "latlong", 8)
    a = env.convert("cube", size=4, ctx=holder)
    b = env.convert("cube", size=4, ctx=mgl)
    np.testing.assert_array_equal(a.data, b.data)


def test_upload_gives_gl_textures(mgl):
    cube = EnvMap.from_function(analytic_env, "cube", 4)
    tex = cube.upload(mgl)
    assert tex.size == (4, 4) and type(tex).__name__ == "TextureCube"
    face0 = np.frombuffer(tex.read(0), np.float32).reshape(4, 4, 3)
    np.testing.assert_array_equal(face0, cube.data[0])
    ll = EnvMap.from_function(analytic_env, "latlong", 4)
    t2 = ll.upload(mgl, dtype="f1")
    rows = np.frombuffer(t2.read(), np.uint8).reshape(4, 8, 3)
    # GL rows run bottom-up: row 0 of the texture is the bottom (-y) row of the image
    np.testing.assert_array_equal(rows[0], np.round(ll.data[0, -1] * 255).astype(np.uint8))
    tex.release()
    t2.release()


def test_bad_arguments():
    env = EnvMap.from_function(analytic_env, "latlong", 4)
    with pytest.raises(ValueError, match="unknown filter"):
        env.convert("cube", size=4, filter="cubic", device="cpu")
    with pytest.raises(ValueError, match="size"):
        env.convert("cube", size=0, device="cpu")
    with pytest.raises(ValueError, match="device"):
        env.convert("cube", size=4, device="tpu")


def test_to_gl_hands_over_images_in_upload_order():
    from glenv import enums

    cube = EnvMap.from_function(analytic_env, "cube", 4)
    gl = cube.to_gl()
    assert gl["target"] == enums.GL_TEXTURE_CUBE_MAP
    assert [t for t, _ in gl["images"]] == [enums.GL_TEXTURE_CUBE_MAP_POSITIVE_X + i for i in range(6)]
    np.testing.assert_array_equal(gl["images"][3][1], cube.data[3])
    ll = EnvMap.from_function(analytic_env, "latlong", 4).to_gl()
    assert ll["target"] == enums.GL_TEXTURE_2D and ll["images"][0][1].shape == (4, 8, 3)
    assert len(cube.face_list()) == 6 and np.array_equal(cube.face_list(flip_x=True)[0], cube.data[0][:, ::-1])


def test_sphere_map_helper_matches_explicit_rotation():
    env = EnvMap.from_function(analytic_env, "cube", 16)
    a = env.sphere_map(forward=(0.2, 0.1, -1), size=8, device="cpu")
    b = env.convert(P.SphereMap(rotation=look_rotation((0.2, 0.1, -1))), size=8, device="cpu")
    np.testing.assert_array_equal(a.data, b.data)


def test_caller_state_survives_and_does_not_leak_in(mgl):
    import moderngl

    own = mgl.simple_framebuffer((8, 8))
    own.use()
    mgl.enable(moderngl.BLEND | moderngl.DEPTH_TEST)
    mgl.blend_func = moderngl.ONE, moderngl.ONE
    try:
        data = evaluate(analytic_env, "latlong", 8)
        out = convert_gpu(data, "latlong", "cube", 4, "bilinear", ctx=mgl)
        np.testing.assert_allclose(out, S.convert_cpu(data, "latlong", "cube", 4, "bilinear"), atol=1e-5)
        # the GL binding is the caller's framebuffer again: a clear lands there
        mgl.clear(0.25, 0.5, 0.75, 1.0)
        assert tuple(own.read(components=3)[:3]) == (64, 128, 191)
    finally:
        mgl.disable(moderngl.BLEND | moderngl.DEPTH_TEST)
        mgl.blend_func = moderngl.DEFAULT_BLENDING
        mgl.screen.use() if mgl.screen is not None else None
        own.release()


def test_lookup_and_default_size():
    env = EnvMap.from_function(analytic_env, "latlong", 64)
    d = np.array([[0.3, 0.4, -0.5], [0, 1, 0], [0, 0, 1.0]])
    np.testing.assert_allclose(env.lookup(d), analytic_env(d), atol=2e-3)
    assert env.convert("cube", device="cpu", filter="nearest").size == 32  # 128 wide / 4
    cube = EnvMap.from_function(analytic_env, "cube", 16)
    assert cube.convert("latlong", device="cpu", filter="nearest").data.shape[1:3] == (32, 64)


def test_beyond_the_texture_size_limit_is_a_clear_error(mgl):
    limit = mgl.info["GL_MAX_TEXTURE_SIZE"]
    data = np.zeros((1, 2, 4, 3), np.float32)
    with pytest.raises(ValueError, match="texture size limit"):
        convert_gpu(data, "latlong", "latlong", limit, "nearest", ctx=mgl)


def test_glenv_context_keeps_working_around_conversions(mgl):
    import glenv
    from glenv import gl

    try:
        gctx = glenv.Context(8, 8)
    except glenv.ContextError as e:
        pytest.skip(f"no glenv.Context here: {e}")
    try:
        gl.glClearColor(0.2, 0.4, 0.6, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        data = evaluate(analytic_env, "latlong", 8)
        expected = S.convert_cpu(data, "latlong", "cube", 4, "bilinear")
        on_glenv = convert_gpu(data, "latlong", "cube", 4, "bilinear", ctx=gctx)
        standalone = convert_gpu(data, "latlong", "cube", 4, "bilinear")  # while gctx is current
        np.testing.assert_allclose(on_glenv, expected, atol=1e-5)
        np.testing.assert_allclose(standalone, expected, atol=1e-5)
        assert glenv.current_context() is gctx
        assert tuple(gctx.read_pixels()[0, 0]) == (51, 102, 153, 255)
        gl.glClearColor(1.0, 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # still lands in glenv's own framebuffer
        assert tuple(gctx.read_pixels()[3, 3]) == (255, 0, 0, 255)
    finally:
        gctx.close()


@pytest.mark.parametrize("filter", ["nearest", "bilinear", "area"])
def test_one_texel_maps(filter, mgl):
    """REFERENCE §6: tiny textures. A 1x1 cube face / 1x2 lat-long in and out stays finite and
    holds the mean-ish value of a constant environment exactly."""
    for src in ("cube", "octahedral"):
        data = evaluate(lambda d: np.full(d.shape[:-1] + (3,), 0.25), src, 1)
        for dst in ("latlong", "sphere"):
            gpu = convert_gpu(data, src, dst, 1, filter, ctx=mgl)
            cpu = S.convert_cpu(data, src, dst, 1, filter)
            np.testing.assert_allclose(gpu, 0.25, atol=1e-6)
            np.testing.assert_allclose(cpu, 0.25, atol=1e-12)
