"""A "modern OpenGL" course assignment in PyOpenGL + GLUT: the GL 3.3 style.

Two vertex array objects, each with its own vertex buffer and element buffer (a textured,
rotating cube and a colour-per-vertex ground quad), switched per draw; `#version 330 core`
shaders with `layout(location = N)` inputs and an `out vec4` output; a texture whose levels
come from glGenerateMipmap, read through a sampler2D uniform; the MVP matrix built with numpy
and passed with glUniformMatrix4fv (row-major, transpose = GL_TRUE). A fixed-function
wireframe outline is drawn over it with glUseProgram(0), as such programs often do for a
debug overlay. The idle callback turns the cube; 'r' reverses it.
"""
import ctypes
import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GL.shaders import compileProgram, compileShader
from OpenGL.GLUT import *

VERTEX = """#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
layout(location = 2) in vec2 uv;
uniform mat4 mvp;
out vec3 v_tint;
out vec2 v_uv;
void main() {
    v_tint = color;
    v_uv = uv;
    gl_Position = mvp * vec4(position, 1.0);
}
"""
FRAGMENT = """#version 330 core
in vec3 v_tint;
in vec2 v_uv;
uniform sampler2D image;
uniform float textured;
out vec4 frag_color;
void main() {
    vec4 texel = texture(image, v_uv);
    frag_color = vec4(mix(v_tint, texel.rgb * v_tint, textured), 1.0);
}
"""

state = {"angle": 20.0, "step": 3.0, "size": (1, 1)}


def perspective(fovy, aspect, near, far):
    f = 1.0 / math.tan(math.radians(fovy) / 2)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1, 0]], np.float32)


def rotation(degrees, x, y, z):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    axis = np.array([x, y, z], np.float64) / math.sqrt(x * x + y * y + z * z)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) * c + s * k + (1 - c) * np.outer(axis, axis)
    return m.astype(np.float32)


def translation(x, y, z):
    m = np.eye(4, dtype=np.float32)
    m[:3, 3] = (x, y, z)
    return m


def make_vao(vertices, indices):
    vao = glGenVertexArrays(1)
    glBindVertexArray(vao)
    vbo = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, vbo)
    glBufferData(GL_ARRAY_BUFFER, vertices.nbytes, vertices, GL_STATIC_DRAW)
    ebo = glGenBuffers(1)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo)
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.nbytes, indices, GL_STATIC_DRAW)
    stride = 8 * 4
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, ctypes.c_void_p(0))
    glEnableVertexAttribArray(0)
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, ctypes.c_void_p(12))
    glEnableVertexAttribArray(1)
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, ctypes.c_void_p(24))
    glEnableVertexAttribArray(2)
    glBindVertexArray(0)  # the element buffer stays with the VAO
    glBindBuffer(GL_ARRAY_BUFFER, 0)
    return vao, len(indices)


def cube():
    faces = [((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
             ((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1))]
    tints = [(1, 1, 1), (1, 0.6, 0.6), (0.6, 1, 0.6), (0.6, 0.6, 1), (1, 1, 0.5), (0.5, 1, 1)]
    vertices, indices = [], []
    for n, ((nx, ny, nz), u, v) in enumerate(faces):
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [0.5 * (c + su * a + sv * b) for c, a, b in zip((nx, ny, nz), u, v)]
            vertices.append(p + list(tints[n]) + [(su + 1) / 2, (sv + 1) / 2])
        indices += [4 * n + i for i in (0, 1, 2, 0, 2, 3)]
    return np.array(vertices, np.float32), np.array(indices, np.uint32)


def ground():
    vertices = np.array([[-1.5, -0.8, -1.5, 0.2, 0.5, 0.2, 0, 0], [1.5, -0.8, -1.5, 0.2, 0.2, 0.6, 1, 0],
                         [1.5, -0.8, 1.5, 0.6, 0.6, 0.2, 1, 1], [-1.5, -0.8, 1.5, 0.5, 0.2, 0.2, 0, 1]], np.float32)
    return vertices, np.array([0, 1, 2, 0, 2, 3], np.uint16)


def make_texture():
    i, j = np.indices((64, 64))
    pixels = np.zeros((64, 64, 4), np.uint8)
    pixels[..., 0] = 255 - 3 * i
    pixels[..., 1] = np.where((i // 8 + j // 8) % 2 == 0, 230, 40)
    pixels[..., 2] = 4 * j
    pixels[..., 3] = 255
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glGenerateMipmap(GL_TEXTURE_2D)
    return texture


def init():
    global program, cube_vao, ground_vao, texture, locations
    program = compileProgram(compileShader(VERTEX, GL_VERTEX_SHADER), compileShader(FRAGMENT, GL_FRAGMENT_SHADER))
    locations = {name: glGetUniformLocation(program, name) for name in ("mvp", "image", "textured")}
    cube_vao = make_vao(*cube())
    ground_vao = make_vao(*ground())
    texture = make_texture()
    glEnable(GL_DEPTH_TEST)
    glClearColor(0.08, 0.08, 0.12, 1.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    width, height = state["size"]
    projection = perspective(45.0, width / height, 0.5, 20.0)
    view = translation(0, 0, -3.6) @ rotation(25, 1, 0, 0)
    glUseProgram(program)
    glActiveTexture(GL_TEXTURE0)
    glBindTexture(GL_TEXTURE_2D, texture)
    glUniform1i(locations["image"], 0)
    for (vao, count), model, textured, index_type in (
            (ground_vao, np.eye(4, dtype=np.float32), 0.0, GL_UNSIGNED_SHORT),
            (cube_vao, rotation(state["angle"], 0.3, 1, 0.2), 1.0, GL_UNSIGNED_INT)):
        glUniformMatrix4fv(locations["mvp"], 1, GL_TRUE, projection @ view @ model)
        glUniform1f(locations["textured"], textured)
        glBindVertexArray(vao)
        glDrawElements(GL_TRIANGLES, count, index_type, None)
    glBindVertexArray(0)
    glUseProgram(0)
    # a fixed-function overlay: the ground's outline, with the same matrices
    glMatrixMode(GL_PROJECTION)
    glLoadMatrixf(projection.T)
    glMatrixMode(GL_MODELVIEW)
    glLoadMatrixf(view.T)
    glColor3f(1.0, 0.9, 0.2)
    glBegin(GL_LINE_LOOP)
    for x, z in ((-1.5, -1.5), (1.5, -1.5), (1.5, 1.5), (-1.5, 1.5)):
        glVertex3f(x, -0.79, z)
    glEnd()
    glutSwapBuffers()


def reshape(width, height):
    state["size"] = (width, max(height, 1))
    glViewport(0, 0, width, height)


def keyboard(key, x, y):
    if key == b"r":
        state["step"] = -state["step"]
    elif key == b"\x1b":
        sys.exit(0)


def idle():
    state["angle"] += state["step"]
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"modern VAO")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutIdleFunc(idle)
    glutMainLoop()


if __name__ == "__main__":
    main()
