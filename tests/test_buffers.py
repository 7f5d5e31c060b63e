"""Buffer objects (glenv/gl/buffers.py, OpenGL.arrays.vbo): frames and GL error codes, each
the same program on Mesa (PyOpenGL) and on glenv."""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O

W, H = 64, 48

HEADER = '''
import ctypes
import numpy as np
from OpenGL.GL import *
from OpenGL.arrays import vbo

def draw():
'''

# positions (x, y, z) and colours (r, g, b) of a quad as two triangles, interleaved float32
QUAD = '''
    data = np.array([(-0.8, -0.8, 0, 1, 0, 0), (0.8, -0.8, 0, 0, 1, 0), (0.8, 0.8, 0, 0, 0, 1),
                     (-0.8, 0.8, 0, 1, 1, 0)], np.float32)
    index = np.array([0, 1, 2, 0, 2, 3], np.uint8)
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
'''


def program(body, *, quad=True):
    return HEADER + (QUAD if quad else "") + textwrap.indent(textwrap.dedent(body), "    ")


SCENES = {
    # vertex and colour pointers as byte offsets into one GL_ARRAY_BUFFER, indices in client memory
    "array-buffer-offsets": '''
        name = glGenBuffers(1)
        glBindBuffer(GL_ARRAY_BUFFER, name)
        glBufferData(GL_ARRAY_BUFFER, data.nbytes, data, GL_STATIC_DRAW)
        glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 24, None)
        glColorPointer(3, GL_FLOAT, 24, ctypes.c_void_p(12))
        glBindBuffer(GL_ARRAY_BUFFER, 0)  # the pointers keep their buffer
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, index)
        record("binding", int(glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING)))
        record("bound", int(glGetIntegerv(GL_ARRAY_BUFFER_BINDING)))
    ''',
    # indices from a GL_ELEMENT_ARRAY_BUFFER at an offset, the data updated after the pointers
    "element-buffer-and-sub-data": '''
        vertices, elements = glGenBuffers(2)
        glBindBuffer(GL_ARRAY_BUFFER, vertices)
        glBufferData(GL_ARRAY_BUFFER, data, GL_DYNAMIC_DRAW)
        glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 24, ctypes.c_void_p(0))
        glColorPointer(3, GL_FLOAT, 24, ctypes.c_void_p(12))
        glBufferSubData(GL_ARRAY_BUFFER, 12, 12, np.array([1, 1, 1], np.float32))  # read when drawn
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements)
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, 8 + index.nbytes, None, GL_STATIC_DRAW)
        glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 8, index.nbytes, index)
        glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_BYTE, ctypes.c_void_p(8))
        record("size", int(glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE)))
        back = glGetBufferSubData(GL_ARRAY_BUFFER, 12, 12)
        record("back", [float(v) for v in np.frombuffer(bytes(back), np.float32)])
    ''',
    # plain ints as byte offsets: PyOpenGL 4.0 (and glenv) take them so; 3.1 takes an int as data
    "int-pointer-offsets": '''
        name = glGenBuffers(1)
        glBindBuffer(GL_ARRAY_BUFFER, name)
        glBufferData(GL_ARRAY_BUFFER, data, GL_STATIC_DRAW)
        glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 24, 0)
        glColorPointer(3, GL_FLOAT, 24, 12)
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    ''',
    # PyOpenGL's VBO helper, bound as a context manager, with `vbo + offset`
    "vbo-helper": '''
        buffer = vbo.VBO(data)
        with buffer:
            glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY)
            glVertexPointer(3, GL_FLOAT, 24, buffer)
            glColorPointer(3, GL_FLOAT, 24, buffer + 12)
            glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
        record("unbound", int(glGetIntegerv(GL_ARRAY_BUFFER_BINDING)))
    ''',
    # a slice assigned after the first bind reaches the GL at the next bind (glBufferSubData)
    "vbo-slice-update": '''
        buffer = vbo.VBO(data, usage=GL_STREAM_DRAW)
        buffer.bind()
        buffer[1:3] = np.array([(0.9, -0.6, 0, 1, 1, 1), (0.6, 0.9, 0, 1, 0, 1)], np.float32)
        buffer.bind()
        glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 24, buffer)
        glColorPointer(3, GL_FLOAT, 24, buffer + 12)
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
        buffer.unbind()
        record("size", len(buffer))
    ''',
    # writes through glMapBuffer's pointer, interleaved arrays from the buffer
    "map-and-interleaved": '''
        name = glGenBuffers(1)
        glBindBuffer(GL_ARRAY_BUFFER, name)
        glBufferData(GL_ARRAY_BUFFER, data.nbytes, None, GL_STREAM_DRAW)
        address = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY)
        ctypes.memmove(address, data.ctypes.data, data.nbytes)
        record("mapped", int(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED)))
        record("unmap", int(glUnmapBuffer(GL_ARRAY_BUFFER)))
        c3f = np.concatenate([data[:, 3:], data[:, :3]], 1)  # GL_C3F_V3F puts the colour first
        glBufferSubData(GL_ARRAY_BUFFER, 0, c3f.nbytes, c3f)
        glInterleavedArrays(GL_C3F_V3F, 0, None)
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    ''',
}


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_buffer_scene_matches_mesa(scene, oracle, tmp_path):
    if scene == "int-pointer-offsets" and oracle.info["pyopengl_version"].startswith("3."):
        pytest.skip("PyOpenGL 3.1 passes a plain int pointer as data, not as a buffer offset "
                    "(4.0 and glenv take it as the offset; README: PyOpenGL 3.1 and 4.0)")
    comparison = oracle.compare_programs(program(SCENES[scene]), W, H)
    assert comparison.oracle.error is None, comparison.oracle.error
    assert comparison.glenv.error is None, comparison.glenv.error
    assert comparison.glenv.records == comparison.oracle.records
    frame = comparison.glenv.frame
    assert len(np.unique(frame[..., :3].reshape(-1, 3), axis=0)) > 20  # a shaded quad, not a blank frame
    comparison.assert_close(name=f"buffers-{scene}", output_dir=tmp_path)


# each bad call after its setup, its glGetError code recorded: Mesa's codes, in Mesa's order
ERRORS = '''
    def code(name, call):
        call()
        record(name, int(glGetError()))
    name = glGenBuffers(1)
    code("bind-bad-target", lambda: glBindBuffer(GL_TEXTURE_2D, name))
    code("data-nothing-bound", lambda: glBufferData(GL_ARRAY_BUFFER, 16, None, GL_STATIC_DRAW))
    record("is-before-bind", int(glIsBuffer(name)))
    glBindBuffer(GL_ARRAY_BUFFER, name)
    record("is-after-bind", int(glIsBuffer(name)))
    code("data-negative-size", lambda: glBufferData(GL_ARRAY_BUFFER, -1, None, GL_STATIC_DRAW))
    code("data-bad-usage", lambda: glBufferData(GL_ARRAY_BUFFER, 16, None, GL_TEXTURE_2D))
    code("data-bad-target", lambda: glBufferData(GL_TEXTURE_2D, 16, None, GL_STATIC_DRAW))
    glBufferData(GL_ARRAY_BUFFER, 16, None, GL_STATIC_DRAW)
    code("sub-past-end", lambda: glBufferSubData(GL_ARRAY_BUFFER, 8, 12, np.zeros(3, np.float32)))
    code("sub-negative-offset", lambda: glBufferSubData(GL_ARRAY_BUFFER, -4, 4, np.zeros(1, np.float32)))
    code("map-bad-access", lambda: glMapBuffer(GL_ARRAY_BUFFER, GL_STATIC_DRAW))
    code("unmap-not-mapped", lambda: glUnmapBuffer(GL_ARRAY_BUFFER))
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE)
    code("map-twice", lambda: glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY))
    code("sub-while-mapped", lambda: glBufferSubData(GL_ARRAY_BUFFER, 0, 4, np.zeros(1, np.float32)))
    record("access", int(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS)))
    glUnmapBuffer(GL_ARRAY_BUFFER)
    code("parameter-bad-pname", lambda: glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_TEXTURE_2D))
    code("delete-negative", lambda: glDeleteBuffers(-1, np.zeros(1, np.uint32)))
    glDeleteBuffers(1, np.array([name], np.uint32))
    record("bound-after-delete", int(glGetIntegerv(GL_ARRAY_BUFFER_BINDING)))
    record("is-after-delete", int(glIsBuffer(name)))
    code("unmap-nothing-bound", lambda: glUnmapBuffer(GL_ARRAY_BUFFER))
    code("begin-end", lambda: (glBegin(GL_POINTS), glBindBuffer(GL_ARRAY_BUFFER, 0), glEnd()))
'''


def test_buffer_errors_are_mesas(oracle):
    source = program(ERRORS, quad=False)
    mesa = O.compare_programs(source, 8, 8, error_checking=False).assert_same_records()
    assert mesa["data-nothing-bound"] == 0x502 and mesa["sub-past-end"] == 0x501
