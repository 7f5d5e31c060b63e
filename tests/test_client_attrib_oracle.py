"""glPushClientAttrib / glPopClientAttrib against Mesa: the pixel store and the vertex arrays
(pointers, enables, the client-active unit) come back after a pop; the depth queries agree."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

SCENE = """
    flat2d()
    quad = np.array([(-1, -0.8), (0.5, -0.8), (0.5, 0.8), (-1, 0.8)], np.float32)
    other = np.array([(0.6, -0.5), (1.1, -0.5), (1.1, 0.5), (0.6, 0.5)], np.float32)
    colors = np.array([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)], np.float32)
    glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, quad)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2)
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)
    record('depth-pushed', glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH))
    glVertexPointer(2, GL_FLOAT, 0, other)
    glEnableClientState(GL_COLOR_ARRAY); glColorPointer(3, GL_FLOAT, 0, colors)
    glClientActiveTexture(GL_TEXTURE1)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8)
    glDrawArrays(GL_QUADS, 0, 4)
    glPopClientAttrib()
    record('alignment', glGetIntegerv(GL_UNPACK_ALIGNMENT))
    record('color-array', glIsEnabled(GL_COLOR_ARRAY))
    record('client-unit', glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE))
    record('depth', glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH))
    glColor3f(0.4, 0.4, 1.0)
    glDrawArrays(GL_QUADS, 0, 4)  # the first quad again, one colour
"""


def test_push_pop_client_attrib():
    check(textwrap.dedent(SCENE), "client-attrib")
