"""glPushAttrib(GL_TEXTURE_BIT) saves and glPopAttrib restores the bound textures' parameters."""
import pytest

from glenv.oracle import compare_programs

pytestmark = pytest.mark.usefixtures("needs_oracle")

SOURCE = """
from OpenGL.GL import *
import numpy as np
def draw():
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    img = (np.indices((4, 4)).sum(0) % 2 * 255).astype(np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glPushAttrib(GL_TEXTURE_BIT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glPopAttrib()
    record("mag", int(glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER)))
    record("wrap", int(glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S)))
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        glTexCoord2f(s * 1.5, t * 1.5); glVertex2f(s * 2 - 1, t * 2 - 1)
    glEnd()
"""


def test_texture_parameters_restored_as_mesa():
    comparison = compare_programs(SOURCE, 64, 64)
    assert comparison.glenv.error is None, comparison.glenv.error
    assert comparison.glenv.records == comparison.oracle.records
    assert comparison.glenv.records["wrap"] == 0x2901  # GL_REPEAT again after the pop
    comparison.assert_close()
