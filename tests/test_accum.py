"""The accumulation buffer against Mesa.

Mesa's EGL pbuffer configs (the oracle's) have no accumulation buffer, so there the oracle checks
what a context without one does (errors, glClear, the clear value's state); a GLUT program
asking for GLUT_ACCUM is compared with a real freeglut window on Mesa's GLX (Xvfb), whose visual
has the 16-bit accumulation buffer.
"""
import numpy as np
import pytest

from glenv import oracle as O
from test_core_oracle import program
from test_run import freeglut_reference, run_on_glenv, xvfb  # noqa: F401  (xvfb: the fixture)


@pytest.mark.parametrize("variant", ["motion", "dof", "ops", "scissor"])
def test_accum_program_matches_glx(variant, xvfb, tmp_path):  # noqa: F811
    theirs, _ = freeglut_reference(xvfb, tmp_path, "accum_blur.py", size=(96, 72), args=[variant])
    ours = run_on_glenv(tmp_path, "accum_blur.py", 1, size=(96, 72), args=[variant])
    assert len(np.unique(theirs[0][..., :3].reshape(-1, 3), axis=0)) > 10  # something accumulated
    diff = np.abs(ours.astype(int) - theirs[0].astype(int))
    assert diff.max() <= 1, f"{variant}: {int((diff > 1).sum())} values differ by up to {diff.max()}"


@pytest.mark.usefixtures("needs_oracle")
def test_without_accumulation_buffer_as_mesa():
    body = """
        record('bits', [int(glGetIntegerv(p)) for p in (GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS,
                                                          GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS)])
        record('clear0', glGetFloatv(GL_ACCUM_CLEAR_VALUE))
        glClearAccum(2.0, -3.0, 0.5, 0.25)
        record('clamped', glGetFloatv(GL_ACCUM_CLEAR_VALUE))
        glPushAttrib(GL_ACCUM_BUFFER_BIT)
        glClearAccum(0.1, 0.2, 0.3, 0.4)
        record('set', glGetFloatv(GL_ACCUM_CLEAR_VALUE))
        glPopAttrib()
        record('popped', glGetFloatv(GL_ACCUM_CLEAR_VALUE))
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE); glClearAccum(-0.5, 0.5, -0.25, 1.0); glEndList()
        record('compiled', glGetFloatv(GL_ACCUM_CLEAR_VALUE))
        glCallList(lst)
        record('listed', glGetFloatv(GL_ACCUM_CLEAR_VALUE))
        glClearColor(0.2, 0.4, 0.6, 1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)   # no accumulation buffer: no error
        record('error', glGetError())
    """
    comparison = O.compare_programs(program(body), 32, 24, error_checking=False)
    comparison.assert_close(name="accum-none")
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert list(ours) == list(mesa)
    for key in mesa:
        np.testing.assert_allclose(np.asarray(ours[key], float), np.asarray(mesa[key], float), rtol=1e-6, err_msg=key)
    assert mesa["bits"] == [0, 0, 0, 0]


def _wrap(x):
    return (np.asarray(x, np.int64) + 32768) % 65536 - 32768


def test_accum_integer_arithmetic():
    """Mesa's accum.c arithmetic, value for value: 16-bit integers that truncate toward zero and
    wrap around, FLOAT_TO_SHORT clears, the sRGB unpack and pack, the scissor box."""
    import glenv
    from glenv import gl as G

    f32 = np.float32
    c = np.arange(256) / 255.0
    srgb = np.float32(np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4))
    color = srgb[[128, 64, 255]].tolist() + [f32(1.0)]  # glClearColor(0.5, 0.25, 1, 1)'s bytes, linear
    trunc = lambda v: np.trunc(np.asarray(v, np.float32)).astype(np.int64)  # noqa: E731
    with glenv.Context(16, 8, accum_bits=16) as ctx:
        G.glClearColor(0.5, 0.25, 1.0, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        G.glClearAccum(0.1, -0.2, 0.3, 1.0)
        G.glClear(G.GL_ACCUM_BUFFER_BIT)
        acc = np.array([3276, -6554, 9829, 32767])  # FLOAT_TO_SHORT
        assert ctx.accum_buffer.read()[0, 0].tolist() == acc.tolist()
        G.glAccum(G.GL_ACCUM, 0.5)
        acc = _wrap(acc + trunc(np.float32(color) * f32(f32(0.5) * f32(32767))))
        assert acc[3] < 0  # alpha wrapped past 32767
        assert ctx.accum_buffer.read()[0, 0].tolist() == acc.tolist()
        G.glAccum(G.GL_MULT, 3.0)
        G.glAccum(G.GL_ADD, 0.25)
        acc = _wrap(_wrap(trunc(acc * f32(3.0))) + 8191)
        assert ctx.accum_buffer.read()[0, 0].tolist() == acc.tolist()
        G.glEnable(G.GL_SCISSOR_TEST)
        G.glScissor(0, 0, 4, 4)
        G.glAccum(G.GL_LOAD, 1.0)
        G.glDisable(G.GL_SCISSOR_TEST)
        values = ctx.accum_buffer.read()
        loaded = trunc(np.float32(color) * f32(32767))
        assert values[0, 0].tolist() == loaded.tolist() and values[6, 10].tolist() == acc.tolist()
        G.glAccum(G.GL_RETURN, 1.5)
        frame = ctx.read_pixels()
        for got, integers in ((frame[-1, 0], loaded), (frame[0, 10], acc)):
            linear = np.clip(integers * (1.5 / 32767), 0, 1)
            encoded = np.where(linear <= 0.0031308, linear * 12.92, 1.055 * linear ** (1 / 2.4) - 0.055)
            expected = np.round(np.append(encoded[:3], linear[3]) * 255)
            assert np.abs(got.astype(int) - expected).max() <= 1, (got, expected)
