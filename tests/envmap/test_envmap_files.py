"""Image files: 8/16-bit PNG/TIFF, HDR/EXR, tone mapping, corrupt input, atomic output."""
import os
import struct
import sys
import zlib

import numpy as np
import pytest

from glenv.envmap import EnvMap, EnvMapError, MissingExtraError, load, read_image, tonemap, write_image
from glenv.envmap import files as F


def smooth(h=16, w=24, c=3):
    y, x = np.mgrid[0:h, 0:w]
    chans = [0.5 + 0.45 * np.sin(x / 5 + k) * np.cos(y / 7 - k) for k in range(c)]
    return np.stack(chans, -1).astype(np.float32)


def has(module):
    try:
        __import__(module)
        return True
    except ImportError:
        return False


needs_imagecodecs = pytest.mark.skipif(not has("imagecodecs"), reason="imagecodecs (the hdr extra) not installed")
needs_openexr = pytest.mark.skipif(not has("OpenEXR"), reason="OpenEXR (the hdr extra) not installed")


@pytest.mark.parametrize("ext,bits,channels", [(".png", 8, 3), (".png", 16, 3), (".png", 16, 1), (".png", 16, 4),
                                               (".png", 16, 2), (".tif", 8, 3), (".tif", 16, 1)])
def test_integer_round_trip(tmp_path, ext, bits, channels):
    a = smooth(c=channels)
    path = tmp_path / f"x{ext}"
    write_image(path, a, bits=bits)
    b, info = read_image(path)
    assert info["bits"] == bits and b.dtype == np.float32 and b.shape == a.shape
    assert np.abs(b - a).max() <= 0.5 / ((1 << bits) - 1) + 1e-7


@needs_imagecodecs
def test_16bit_colour_tiff(tmp_path):
    a = smooth()
    write_image(tmp_path / "x.tif", a, bits=16)
    b, info = read_image(tmp_path / "x.tif")
    assert info["bits"] == 16 and np.abs(b - a).max() <= 0.5 / 65535 + 1e-7


def _png16_all_filters(path, q):
    """A 16-bit RGB PNG whose rows use filter types 0..4 in turn (what libpng may emit)."""
    h, w, c = q.shape
    raw = q.astype(">u2").view(np.uint8).reshape(h, w * c * 2).astype(np.int32)
    bpp, out = c * 2, []
    prior = np.zeros(raw.shape[1], np.int32)
    for y in range(h):
        kind, line = y % 5, raw[y]
        left = np.concatenate([np.zeros(bpp, np.int32), line[:-bpp]])
        up_left = np.concatenate([np.zeros(bpp, np.int32), prior[:-bpp]])
        if kind == 1:
            line = line - left
        elif kind == 2:
            line = line - prior
        elif kind == 3:
            line = line - ((left + prior) >> 1)
        elif kind == 4:
            p = left + prior - up_left
            pa, pb, pc = np.abs(p - left), np.abs(p - prior), np.abs(p - up_left)
            line = line - np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, prior, up_left))
        out.append(np.concatenate([[kind], line & 0xFF]).astype(np.uint8))
        prior = raw[y]

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(np.concatenate(out).tobytes())) + chunk(b"IEND", b""))


def test_png16_decoder_all_filter_types(tmp_path, rng):
    q = rng.integers(0, 65536, size=(11, 7, 3)).astype(np.uint16)
    _png16_all_filters(tmp_path / "f.png", q)
    np.testing.assert_array_equal(np.round(F.read_png16(tmp_path / "f.png") * 65535).astype(np.uint16), q)


@needs_imagecodecs
def test_hdr_round_trip_stays_float(tmp_path):
    a = smooth() * 40  # well above 1: nothing clipped or tone-mapped
    write_image(tmp_path / "x.hdr", a)
    b, info = read_image(tmp_path / "x.hdr")
    assert info["float"] and b.max() > 30
    # RGBE: 8 mantissa bits under one exponent shared by the three channels
    assert np.all(np.abs(b - a) <= a.max(axis=-1, keepdims=True) / 128)


@needs_openexr
def test_exr_round_trip_exact(tmp_path):
    a = smooth(c=4) * 1000
    write_image(tmp_path / "x.exr", a)
    b, info = read_image(tmp_path / "x.exr")
    np.testing.assert_array_equal(b, a)


def test_missing_extra_names_the_pip_install(tmp_path, monkeypatch):
    (tmp_path / "x.hdr").write_bytes(b"#?RADIANCE\n")
    monkeypatch.setitem(sys.modules, "imagecodecs", None)  # import now raises ImportError
    with pytest.raises(MissingExtraError, match=r"pip install 'glenv\[hdr\]'") as e:
        read_image(tmp_path / "x.hdr")
    assert "\n" not in str(e.value)


def test_nan_in_float_tiff_is_named(tmp_path):
    """Radiance RGBE cannot hold NaN/Inf at all; float TIFF (Pillow, always there) and EXR can."""
    from PIL import Image

    a = smooth(c=1)[..., 0]
    a[5, 9] = np.nan
    Image.fromarray(a, mode="F").save(tmp_path / "nan.tif")
    with pytest.raises(EnvMapError, match=r"1 NaN and 0 Inf values \(first at row 5, column 9\)"):
        read_image(tmp_path / "nan.tif")


@needs_openexr
def test_nan_in_exr_is_named_not_propagated(tmp_path):
    a = smooth()
    a[2, 5, 1] = np.nan
    a[7, 1, 0] = -np.inf
    import OpenEXR

    with OpenEXR.File({"type": OpenEXR.scanlineimage}, {"RGB": a}) as f:
        f.write(str(tmp_path / "nan.exr"))
    with pytest.raises(EnvMapError, match=r"1 NaN and 1 Inf values \(first at row 2, column 5\)"):
        load(tmp_path / "nan.exr", layout="octahedral")


@pytest.mark.parametrize("ext", [".png", ".jpg", ".tif"])
def test_truncated_file_is_a_clear_error(tmp_path, ext):
    path = tmp_path / f"t{ext}"
    write_image(path, smooth(64, 64))
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(EnvMapError, match="corrupt or truncated|truncated"):
        read_image(path)


def test_corrupt_png16_crc(tmp_path):
    path = tmp_path / "c.png"
    write_image(path, smooth(), bits=16)
    data = bytearray(path.read_bytes())
    data[60] ^= 0xFF  # inside IDAT
    path.write_bytes(bytes(data))
    with pytest.raises(EnvMapError, match="CRC"):
        read_image(path)


def test_not_an_image(tmp_path):
    (tmp_path / "n.png").write_bytes(b"hello")
    with pytest.raises(EnvMapError, match="not a PNG"):
        read_image(tmp_path / "n.png")
    with pytest.raises(EnvMapError, match="no such file"):
        read_image(tmp_path / "missing.png")


def test_hdr_values_into_8bit_need_a_named_tonemap(tmp_path):
    a = smooth() * 8
    with pytest.raises(EnvMapError, match="clip"):
        write_image(tmp_path / "o.png", a)
    assert not os.path.exists(tmp_path / "o.png")
    write_image(tmp_path / "o.png", a, tonemap_op="reinhard")
    b, _ = read_image(tmp_path / "o.png")
    np.testing.assert_allclose(b, tonemap(a, "reinhard"), atol=0.5 / 255 + 1e-6)
    with pytest.raises(EnvMapError, match="operator"):
        tonemap(a, "filmic")


def test_tonemap_operators():
    x = np.array([[[0.0, 0.5, 4.0]]])
    for op in ("clip", "reinhard", "aces"):
        y = tonemap(x, op)
        assert np.all((y >= 0) & (y <= 1)) and y[0, 0, 0] == 0
    assert tonemap(x, "clip")[0, 0, 2] == 1 and tonemap(x, "reinhard")[0, 0, 2] < 1


def test_failed_write_leaves_existing_file_and_no_temp(tmp_path, monkeypatch):
    path = tmp_path / "keep.png"
    path.write_bytes(b"old contents")

    def broken(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(F, "write_png16", broken)
    with pytest.raises(OSError, match="disk full"):
        write_image(path, smooth(), bits=16)
    assert path.read_bytes() == b"old contents"
    assert os.listdir(tmp_path) == ["keep.png"]


def test_nan_data_is_never_written(tmp_path):
    a = smooth()
    a[0, 0, 0] = np.nan
    with pytest.raises(EnvMapError, match="NaN"):
        write_image(tmp_path / "n.exr", a)
    assert os.listdir(tmp_path) == []


def test_six_file_write_is_all_or_nothing(tmp_path):
    env = EnvMap.from_function(lambda d: 0.5 + 2 * d, "cube", 4)  # values beyond [0, 1]
    with pytest.raises(EnvMapError, match="outside"):
        env.save(str(tmp_path / "{face}.png"), layout="faces")
    assert os.listdir(tmp_path) == []


def test_layout_detection_and_aspect_errors(tmp_path):
    write_image(tmp_path / "ll.png", smooth(16, 32))
    assert load(tmp_path / "ll.png").param.name == "latlong"
    write_image(tmp_path / "sq.png", smooth(16, 16))
    with pytest.raises(EnvMapError, match="cannot tell"):
        load(tmp_path / "sq.png")
    assert load(tmp_path / "sq.png", layout="sphere").param.name == "sphere"
    with pytest.raises(EnvMapError, match="2:1"):
        load(tmp_path / "sq.png", layout="latlong")
    with pytest.raises(EnvMapError, match="no cube layout"):
        load(tmp_path / "sq.png", layout="cube")


def test_decompression_bomb_is_a_clear_error(tmp_path, monkeypatch):
    from PIL import Image

    write_image(tmp_path / "big.png", smooth(64, 64))
    monkeypatch.setattr(Image, "MAX_IMAGE_PIXELS", 100)  # 4096 pixels > 2 x 100: Pillow refuses
    with pytest.raises(EnvMapError, match="MAX_IMAGE_PIXELS"):
        read_image(tmp_path / "big.png")
