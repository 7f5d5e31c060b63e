"""Vertex array objects (glenv/gl/vao.py) against Mesa's compatibility profile: what a VAO holds
(generic and fixed-function arrays, their enables, the element buffer), the error codes and the
state left after them, glPushClientAttrib and display lists, and frames drawn through VAOs."""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O

W, H = 64, 48

HEADER = '''
import ctypes
import numpy as np
from OpenGL.GL import *

def draw():
    def code(name, call):
        call()
        record(name, int(glGetError()))
    def binding():
        return int(glGetIntegerv(GL_VERTEX_ARRAY_BINDING))
    def attrib(index, pname):
        return int(np.ravel(glGetVertexAttribiv(index, pname))[0])
    def element():
        return int(glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING))
'''


def program(body):
    return HEADER + textwrap.indent(textwrap.dedent(body), "    ")


STATE = '''
    a, b = (int(n) for n in glGenVertexArrays(2))
    record("names-differ", a != b and a != 0)
    record("is-before-bind", int(glIsVertexArray(a)))
    record("is-zero", int(glIsVertexArray(0)))
    code("gen-negative", lambda: glGenVertexArrays(-1, np.zeros(1, np.uint32)))
    code("bind-unknown", lambda: glBindVertexArray(a + b + 100))
    record("binding-after-bad-bind", binding())
    glBindVertexArray(a)
    record("is-after-bind", int(glIsVertexArray(a)))
    record("binding-a", binding())
    buffers = glGenBuffers(3)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[0])
    glBindBuffer(GL_ARRAY_BUFFER, buffers[1])
    glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, 8, None)
    glEnableVertexAttribArray(3)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, ctypes.c_void_p(16))
    glBindVertexArray(b)
    record("b-element", element())
    record("b-array-buffer", int(glGetIntegerv(GL_ARRAY_BUFFER_BINDING)))  # not VAO state
    record("b-attrib3", attrib(3, GL_VERTEX_ATTRIB_ARRAY_ENABLED))
    record("b-color-array", int(glIsEnabled(GL_COLOR_ARRAY)))
    record("b-vertex-binding", int(glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING)))
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2])
    glBindVertexArray(0)
    record("zero-element", element())
    glBindVertexArray(a)
    record("a-element", element())
    record("a-attrib3", attrib(3, GL_VERTEX_ATTRIB_ARRAY_ENABLED))
    record("a-attrib3-size", attrib(3, GL_VERTEX_ATTRIB_ARRAY_SIZE))
    record("a-attrib3-buffer", attrib(3, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING))
    record("a-color-array", int(glIsEnabled(GL_COLOR_ARRAY)))
    record("a-vertex-binding", int(glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING)))
    record("a-vertex-stride", int(glGetIntegerv(GL_VERTEX_ARRAY_STRIDE)))
    glBindVertexArray(b)
    record("b-element-again", element())
    code("delete-negative", lambda: glDeleteVertexArrays(-1, np.zeros(1, np.uint32)))
    glDeleteVertexArrays(1, np.array([b, 0, 9999], np.uint32))  # the bound one, 0, an unknown name
    record("binding-after-delete", binding())
    record("is-deleted", int(glIsVertexArray(b)))
    code("bind-deleted", lambda: glBindVertexArray(b))
    record("element-after-delete", element())
    code("begin-end", lambda: (glBegin(GL_POINTS), glBindVertexArray(a), glEnd()))
    record("binding-after-begin", binding())
    code("is-begin-end", lambda: (glBegin(GL_POINTS), glIsVertexArray(a), glEnd()))
    # display lists: the VAO commands execute at once while compiling (GL_COMPILE too)
    glNewList(1, GL_COMPILE)
    glBindVertexArray(a)
    glEndList()
    record("binding-after-compile", binding())
    glBindVertexArray(0)
    glCallList(1)
    record("binding-after-call", binding())
    # glPushClientAttrib saves the binding and the arrays with it
    glBindVertexArray(a)
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
    glDisableVertexAttribArray(3)
    glDisableClientState(GL_COLOR_ARRAY)
    glBindVertexArray(0)
    glEnableClientState(GL_NORMAL_ARRAY)
    glPopClientAttrib()
    record("pop-binding", binding())
    record("pop-attrib3", attrib(3, GL_VERTEX_ATTRIB_ARRAY_ENABLED))
    record("pop-color-array", int(glIsEnabled(GL_COLOR_ARRAY)))
    record("pop-element", element())
    glBindVertexArray(0)
    record("zero-normal-array", int(glIsEnabled(GL_NORMAL_ARRAY)))
    # popping a VAO deleted since: Mesa restores none of the arrays
    c = int(glGenVertexArrays(1))
    glBindVertexArray(c)
    glEnableClientState(GL_VERTEX_ARRAY)
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
    glDeleteVertexArrays(1, np.array([c], np.uint32))
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    glPopClientAttrib()
    record("pop-deleted-binding", binding())
    record("pop-deleted-texcoord-array", int(glIsEnabled(GL_TEXTURE_COORD_ARRAY)))
    record("pop-deleted-vertex-array", int(glIsEnabled(GL_VERTEX_ARRAY)))
    # deleting a buffer unbinds it from the bound VAO's element binding
    glBindVertexArray(a)
    glDeleteBuffers(1, np.array([buffers[0]], np.uint32))
    record("element-after-buffer-delete", element())
    record("error-at-end", int(glGetError()))
'''


def test_vao_state_and_errors_are_mesas(needs_oracle):
    source = program(STATE)
    mesa = O.compare_programs(source, 8, 8, error_checking=False).assert_same_records()
    # the cases that pin something, as Mesa answered them
    assert mesa["bind-unknown"] == 0x502 and mesa["gen-negative"] == 0x501
    assert mesa["is-before-bind"] == 0 and mesa["is-after-bind"] == 1
    assert mesa["a-element"] != mesa["b-element-again"]


SCENES = {
    # two VAOs, each with its buffer, pointers and element buffer, switched per draw; the
    # fixed-function arrays are VAO state as the generic ones are
    "fixed-function-two-vaos": '''
        quad = np.array([(-0.9, -0.9, 0, 1, 0, 0), (0.0, -0.9, 0, 0, 1, 0), (0.0, 0.0, 0, 0, 0, 1),
                         (-0.9, 0.0, 0, 1, 1, 0)], np.float32)
        tri = np.array([(0.1, 0.1, 0, 1, 1, 1), (0.9, 0.1, 0, 1, 0, 1), (0.5, 0.9, 0, 0, 1, 1)], np.float32)
        vaos = glGenVertexArrays(2)
        for vao, data, index in ((vaos[0], quad, [0, 1, 2, 0, 2, 3]), (vaos[1], tri, [2, 1, 0])):
            glBindVertexArray(vao)
            vbo, ebo = glGenBuffers(2)
            glBindBuffer(GL_ARRAY_BUFFER, vbo)
            glBufferData(GL_ARRAY_BUFFER, data.nbytes, data, GL_STATIC_DRAW)
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo)
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, np.array(index, np.uint16), GL_STATIC_DRAW)
            glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY)
            glVertexPointer(3, GL_FLOAT, 24, None)
            glColorPointer(3, GL_FLOAT, 24, ctypes.c_void_p(12))
        glBindVertexArray(0)
        glBindBuffer(GL_ARRAY_BUFFER, 0)
        glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
        glBindVertexArray(vaos[0]); glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, None)
        glBindVertexArray(vaos[1]); glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, None)
        glBindVertexArray(0)
        record("default-vertex-array", int(glIsEnabled(GL_VERTEX_ARRAY)))
        # the default VAO's client arrays still draw from client memory
        glEnableClientState(GL_VERTEX_ARRAY)
        glVertexPointer(2, GL_FLOAT, 0, np.array([(0.2, -0.9), (0.9, -0.9), (0.9, -0.2)], np.float32))
        glColor3f(1.0, 0.5, 0.0)
        glDrawArrays(GL_TRIANGLES, 0, 3)
    ''',
    # generic attributes with a 330 core program, and fixed function drawing beside it
    "core-program-and-fixed-function": '''
        vs = """#version 330 core
        layout(location = 0) in vec2 pos;
        layout(location = 2) in vec3 col;
        out vec3 c;
        uniform mat4 mvp;
        void main() { c = col; gl_Position = mvp * vec4(pos, 0.0, 1.0); }"""
        fs = """#version 330 core
        in vec3 c;
        out vec4 frag;
        uniform float gain;
        void main() { frag = vec4(c * gain, 1.0); }"""
        def shader(kind, text):
            s = glCreateShader(kind); glShaderSource(s, text); glCompileShader(s)
            assert glGetShaderiv(s, GL_COMPILE_STATUS), glGetShaderInfoLog(s)
            return s
        prog = glCreateProgram()
        glAttachShader(prog, shader(GL_VERTEX_SHADER, vs)); glAttachShader(prog, shader(GL_FRAGMENT_SHADER, fs))
        glLinkProgram(prog)
        assert glGetProgramiv(prog, GL_LINK_STATUS), glGetProgramInfoLog(prog)
        record("pos", glGetAttribLocation(prog, "pos")); record("col", glGetAttribLocation(prog, "col"))
        data = np.array([(-0.9, -0.9, 1, 0, 0), (0.3, -0.9, 0, 1, 0), (-0.3, 0.9, 0, 0, 1)], np.float32)
        vao = glGenVertexArrays(1); glBindVertexArray(vao)
        vbo = glGenBuffers(1); glBindBuffer(GL_ARRAY_BUFFER, vbo)
        glBufferData(GL_ARRAY_BUFFER, data.nbytes, data, GL_STATIC_DRAW)
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 20, None); glEnableVertexAttribArray(0)
        glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 20, ctypes.c_void_p(8)); glEnableVertexAttribArray(2)
        glBindVertexArray(0); glBindBuffer(GL_ARRAY_BUFFER, 0)
        glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
        glUseProgram(prog)
        # a row-major matrix given with transpose (a shift right), from numpy and from a list
        shift = np.array([[1, 0, 0, 0.1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], np.float32)
        glUniformMatrix4fv(glGetUniformLocation(prog, "mvp"), 1, GL_TRUE, shift)
        glUniform1f(glGetUniformLocation(prog, "gain"), 0.9)
        glBindVertexArray(vao); glDrawArrays(GL_TRIANGLES, 0, 3)
        glUniformMatrix4fv(glGetUniformLocation(prog, "mvp"), 1, GL_FALSE,
                           [0.4, 0, 0, 0, 0, 0.4, 0, 0, 0, 0, 1, 0, 0.5, 0.5, 0, 1])
        glDrawArrays(GL_TRIANGLES, 0, 3)
        mvp = np.zeros(16, np.float32)
        glGetUniformfv(prog, glGetUniformLocation(prog, "mvp"), mvp)
        record("mvp", [round(float(v), 4) for v in mvp])
        glBindVertexArray(0)
        glUseProgram(0)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 1, 0); glVertex2f(0.4, -0.9); glVertex2f(0.9, -0.9); glVertex2f(0.9, -0.3)
        glEnd()
    ''',
}


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_vao_scene_matches_mesa(scene, needs_oracle, tmp_path):
    comparison = O.compare_programs(program(SCENES[scene]), W, H)
    assert comparison.oracle.error is None, comparison.oracle.error
    assert comparison.glenv.error is None, comparison.glenv.error
    assert comparison.glenv.records == comparison.oracle.records
    frame = comparison.glenv.frame
    assert len(np.unique(frame[..., :3].reshape(-1, 3), axis=0)) > 20  # shaded primitives, not a blank frame
    comparison.assert_close(name=f"vao-{scene}", output_dir=tmp_path)
