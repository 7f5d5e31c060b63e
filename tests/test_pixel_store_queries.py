"""glGetIntegerv answers the pixel-store state and texture limits as Mesa does."""
import pytest

from glenv.oracle import compare_programs

pytestmark = pytest.mark.usefixtures("needs_oracle")

SOURCE = """
from OpenGL.GL import *
def draw():
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2)
    glPixelStorei(GL_PACK_ALIGNMENT, 8)
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 17)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5)
    for name in ("GL_UNPACK_ALIGNMENT", "GL_PACK_ALIGNMENT", "GL_UNPACK_ROW_LENGTH",
                 "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS", "GL_PACK_ROW_LENGTH",
                 "GL_MAX_3D_TEXTURE_SIZE"):
        record(name, int(glGetIntegerv(globals()[name])))
"""


def test_pixel_store_and_limits_match_mesa():
    comparison = compare_programs(SOURCE, 16, 16)
    assert comparison.oracle.error is None and comparison.glenv.error is None
    assert comparison.glenv.records == comparison.oracle.records
    assert comparison.glenv.records["GL_UNPACK_ROW_LENGTH"] == 17
