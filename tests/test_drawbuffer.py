"""glDrawBuffer / glReadBuffer on single- and double-buffered contexts (Mesa's errors for a
window without a back buffer), colour-index state kept as Mesa keeps it, glSampleCoverage."""
import pytest

import glenv
from glenv import GLError
from glenv.gl import *  # noqa: F403


@pytest.fixture
def single():
    ctx = glenv.Context(16, 16, double_buffer=False)
    yield ctx
    ctx.close()


@pytest.fixture
def double():
    ctx = glenv.Context(16, 16, double_buffer=True)
    yield ctx
    ctx.close()


def test_single_buffered_window_has_only_front(single):
    assert glGetIntegerv(GL_DRAW_BUFFER) == GL_FRONT and glGetIntegerv(GL_READ_BUFFER) == GL_FRONT
    for call in (glDrawBuffer, glReadBuffer):
        with pytest.raises(GLError) as error:
            call(GL_BACK)
        assert error.value.err == GL_INVALID_OPERATION
    assert glGetIntegerv(GL_DRAW_BUFFER) == GL_FRONT
    glDrawBuffer(GL_FRONT_AND_BACK)
    assert glGetIntegerv(GL_DRAW_BUFFER) == GL_FRONT_AND_BACK


def test_double_buffered_starts_on_back(double):
    assert glGetIntegerv(GL_DRAW_BUFFER) == GL_BACK and glGetIntegerv(GL_READ_BUFFER) == GL_BACK
    glReadBuffer(GL_FRONT)
    assert glGetIntegerv(GL_READ_BUFFER) == GL_FRONT


def test_offscreen_context_is_a_pbuffer():
    ctx = glenv.Context(16, 16)  # as the oracle's EGL pbuffer: back buffer drawn, front read
    try:
        assert glGetIntegerv(GL_DOUBLEBUFFER) == 0
        assert glGetIntegerv(GL_DRAW_BUFFER) == GL_BACK and glGetIntegerv(GL_READ_BUFFER) == GL_FRONT
        glDrawBuffer(GL_BACK_LEFT)
        assert glGetIntegerv(GL_DRAW_BUFFER) == GL_BACK_LEFT
    finally:
        ctx.close()


def test_draw_buffer_none_writes_no_colour(double):
    glClearColor(0, 0, 1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glDrawBuffer(GL_NONE)
    glClearColor(1, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    assert tuple(double.renderer.read_pixels(4, 4, 1, 1)[0, 0]) == (0, 0, 255, 255)
    glDrawBuffer(GL_BACK)
    glClear(GL_COLOR_BUFFER_BIT)
    assert tuple(double.renderer.read_pixels(4, 4, 1, 1)[0, 0]) == (255, 0, 0, 255)


def test_colour_index_state_and_sample_coverage(double):
    assert glGetFloatv(GL_CURRENT_INDEX) == 1.0
    glIndexf(2.5)
    assert glGetFloatv(GL_CURRENT_INDEX) == 2.5
    glClearIndex(3.5)
    assert glGetIntegerv(GL_INDEX_CLEAR_VALUE) == 3
    glIndexMask(0x0F)
    assert glGetIntegerv(GL_INDEX_WRITEMASK) == 15
    glPushAttrib(GL_COLOR_BUFFER_BIT)
    glIndexMask(0)
    glPopAttrib()
    assert glGetIntegerv(GL_INDEX_WRITEMASK) == 15
    glSampleCoverage(2.0, GL_TRUE)
    assert glGetFloatv(GL_SAMPLE_COVERAGE_VALUE) == 1.0 and glGetIntegerv(GL_SAMPLE_COVERAGE_INVERT) == 1
    glPushAttrib(GL_MULTISAMPLE_BIT)
    glSampleCoverage(0.25, GL_FALSE)
    glPopAttrib()
    assert glGetIntegerv(GL_SAMPLE_COVERAGE_INVERT) == 1


def test_reset_restores_the_window_buffers(double):
    glDrawBuffer(GL_NONE)
    glReadBuffer(GL_FRONT)
    glLogicOp(GL_XOR)
    double.reset()
    assert glGetIntegerv(GL_DRAW_BUFFER) == GL_BACK and glGetIntegerv(GL_READ_BUFFER) == GL_BACK
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_COPY
