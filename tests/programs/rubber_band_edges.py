"""A drag-to-select viewer: a textured, lit sphere with GL_SEPARATE_SPECULAR_COLOR (the highlight
stays white over the texture), an outlined polygon whose hidden edges are cleared with glEdgeFlag,
an edge-flagged quad array, and the selection rectangle drawn as an XOR rubber band
(GL_COLOR_LOGIC_OP) on GL_FRONT_AND_BACK while the left button is held. The motion callback
erases and redraws the band on GL_FRONT only, as rubber-band programs do between frames."""
import math

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 96, 72
drag = {"start": None, "end": None}


def make_texture():
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    checker = np.zeros((16, 16, 3), np.uint8)
    checker[...] = (60, 110, 200)
    checker[(np.add.outer(np.arange(16), np.arange(16)) // 4) % 2 == 0] = (230, 200, 90)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker.tobytes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    return texture


def init():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    make_texture()


def band(start, end):
    """The selection rectangle in window coordinates, XORed in white."""
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluOrtho2D(0, WIDTH, 0, HEIGHT)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT)
    glDisable(GL_DEPTH_TEST)
    glDisable(GL_LIGHTING)
    glDisable(GL_TEXTURE_2D)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_XOR)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE)  # the window's alpha stays as it was
    glColor3f(1.0, 1.0, 1.0)
    (x0, y0), (x1, y1) = start, end
    glBegin(GL_LINE_LOOP)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        glVertex2f(x + 0.5, HEIGHT - y - 0.5)
    glEnd()
    glPopAttrib()
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)


def display():
    glDrawBuffer(GL_BACK)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    # the lit, textured sphere
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    quadric = gluNewQuadric()
    gluQuadricTexture(quadric, GL_TRUE)
    glPushMatrix()
    glTranslatef(-0.9, 0.0, 0.0)
    glRotatef(-70.0, 1.0, 0.0, 0.0)
    gluSphere(quadric, 1.0, 24, 16)
    glPopMatrix()
    gluDeleteQuadric(quadric)
    glDisable(GL_TEXTURE_2D)
    glDisable(GL_LIGHTING)
    # an outlined hexagon: the edges between clear-flagged vertices are not drawn
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glColor3f(0.3, 1.0, 0.5)
    glBegin(GL_POLYGON)
    for i in range(6):
        a = math.pi / 3 * i
        glEdgeFlag(i % 2 == 0)
        glVertex3f(1.3 + 0.8 * math.cos(a), 0.6 + 0.8 * math.sin(a), 0.0)
    glEnd()
    glEdgeFlag(GL_TRUE)
    # two quads from arrays, each missing an edge
    vertices = np.array([[0.6, -1.6, 0], [1.4, -1.6, 0], [1.4, -0.6, 0], [0.6, -0.6, 0],
                         [1.6, -1.6, 0], [2.3, -1.6, 0], [2.3, -0.6, 0], [1.6, -0.6, 0]], np.float32)
    flags = np.array([1, 1, 0, 1, 0, 1, 1, 1], np.uint8)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_EDGE_FLAG_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, vertices)
    glEdgeFlagPointer(0, flags.tobytes())  # bytes: PyOpenGL 3.1 and 4.0 pass them alike
    glColor3f(1.0, 0.6, 0.2)
    glDrawArrays(GL_QUADS, 0, 8)
    glDisableClientState(GL_EDGE_FLAG_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    if drag["start"] is not None:
        glDrawBuffer(GL_FRONT_AND_BACK)
        band(drag["start"], drag["end"])
        glDrawBuffer(GL_BACK)
    glutSwapBuffers()


def reshape(width, height):
    global WIDTH, HEIGHT
    WIDTH, HEIGHT = width, height
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / max(height, 1), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def mouse(button, state, x, y):
    if button == GLUT_LEFT_BUTTON:
        drag["start"] = drag["end"] = (x, y) if state == GLUT_DOWN else None
        glutPostRedisplay()


def motion(x, y):
    if drag["start"] is None:
        return
    glDrawBuffer(GL_FRONT)  # erase the old band and draw the new one, on screen
    band(drag["start"], drag["end"])
    drag["end"] = (x, y)
    band(drag["start"], drag["end"])
    glFlush()
    glDrawBuffer(GL_BACK)


glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(WIDTH, HEIGHT)
glutCreateWindow(b"rubber band and edges")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutMainLoop()
