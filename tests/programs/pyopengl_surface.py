"""PyOpenGL's wider import surface and call forms, as real programs use them.

- `import OpenGL` with a flag set first; `from OpenGL._bytes import as_8_bit`;
  `from OpenGL.constants import GLfloat`; the ctypes array types (GLfloat_2, GLfloat_3);
- ARB_multitexture through its module: glInitMultitextureARB(), glActiveTextureARB,
  glMultiTexCoord2fARB, GL_TEXTURE0_ARB;
- output arrays (glGetFloatv(GL_LINE_WIDTH_RANGE, sizes)), short light vectors
  (glLightfv(GL_LIGHT0, GL_AMBIENT, (r, g, b)));
- buffer objects: an OpenGL.arrays.vbo.VBO of interleaved positions and colours drawn with
  `vbo + offset` pointers, an index buffer through glGenBuffers/glBufferData, glBufferSubData;
- the typed pointer variants glVertexPointerf / glColorPointerub and glDrawElementsus.
"""
import sys

import numpy as np

import OpenGL
OpenGL.ERROR_ON_COPY = True
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
from OpenGL.GL.ARB.multitexture import *
from OpenGL.arrays import vbo
from OpenGL.constants import GLfloat
from OpenGL._bytes import as_8_bit

state = {}


def checker(n=16):
    cells = (np.add.outer(np.arange(n) // 4, np.arange(n) // 4) % 2).astype(np.uint8)
    image = np.stack([200 * cells + 40, 120 + 0 * cells, 220 - 180 * cells], -1).astype(np.uint8)
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, n, n, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    return name


def init():
    if not glInitMultitextureARB():
        sys.exit("needs ARB_multitexture")
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    sizes = GLfloat_2()
    glGetFloatv(GL_LINE_WIDTH_RANGE, sizes)
    state["line_width"] = min(3.0, sizes[1])
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.3, 0.3, 0.3))  # three values: GL reads four
    glLightfv(GL_LIGHT0, GL_DIFFUSE, GLfloat_3(0.8, 0.8, 0.6))
    glLightfv(GL_LIGHT0, GL_POSITION, (GLfloat * 4)(1.0, 2.0, 3.0, 0.0))
    glActiveTextureARB(GL_TEXTURE0_ARB)
    state["texture"] = checker()
    # interleaved x, y, z, r, g, b (float32): a fan of four triangles
    corners = [(-0.9, -0.9), (0.9, -0.9), (0.9, 0.9), (-0.9, 0.9)]
    rows = [(0.0, 0.0, 0.2, 1.0, 1.0, 1.0)]
    rows += [(x, y, 0.2, (i + 1) % 2, 0.5, i / 3.0) for i, (x, y) in enumerate(corners)]
    state["fan"] = vbo.VBO(np.array(rows, np.float32))
    indices = np.array([0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1], np.uint16)
    state["ibo"] = glGenBuffers(1)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, state["ibo"])
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.nbytes, indices, GL_STATIC_DRAW)
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, np.array([0, 2, 1], np.uint16))  # flip the first triangle
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, width / float(height), 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    # the fan from the VBO, through its index buffer
    glPushMatrix()
    glTranslatef(-0.9, 0.5, 0.0)
    glScalef(0.8, 0.8, 0.8)
    fan = state["fan"]
    fan.bind()
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(3, GL_FLOAT, 24, fan)
    glColorPointer(3, GL_FLOAT, 24, fan + 12)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, state["ibo"])
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_SHORT, None)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)
    fan.unbind()
    glPopMatrix()
    # typed client arrays: a strip of quads in unsigned-byte colours
    strip = np.array([[x, y, 0.0] for x in np.linspace(-0.2, 1.6, 6) for y in (-1.4, -0.6)], np.float32)
    colours = np.array([[20 * i, 255 - 20 * i, 128] for i in range(12)], np.uint8)
    glVertexPointerf(strip)
    glColorPointerub(colours)
    glDrawElementsus(GL_TRIANGLE_STRIP, np.arange(12, dtype=np.uint16))
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    # a lit, textured quad with ARB multitexture coordinates
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, state["texture"])
    glNormal3f(0.0, 0.0, 1.0)
    glBegin(GL_QUADS)
    for s, t, x, y in ((0, 0, 0.3, 0.1), (2, 0, 1.6, 0.1), (2, 2, 1.6, 1.3), (0, 2, 0.3, 1.3)):
        glMultiTexCoord2fARB(GL_TEXTURE0_ARB, s, t)
        glVertex3f(x, y, 0.0)
    glEnd()
    glDisable(GL_TEXTURE_2D)
    glDisable(GL_LIGHTING)
    glLineWidth(state["line_width"])
    glColor3f(1.0, 1.0, 0.2)
    glBegin(GL_LINES)
    glVertex3f(-1.8, -1.6, 0.0)
    glVertex3f(-0.4, -0.2, 0.0)
    glEnd()
    glutSwapBuffers()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(as_8_bit("PyOpenGL surface"))
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
