"""A small GLUT program in the style of the classic NeHe lesson 5 (glenv's own code): a
smooth-coloured pyramid and a cube side by side, rotating in the idle callback, double
buffered with a depth buffer. benchmarks/bench_startup.py times whole processes of it."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0


def init(width, height):
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    reshape(width, height)


def reshape(width, height):
    glViewport(0, 0, width, max(height, 1))
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / float(max(height, 1)), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


PYRAMID = [  # apex colour red, base corners green and blue, four sides
    ((0.0, 1.0, 0.0), (-1.0, -1.0, 1.0), (1.0, -1.0, 1.0)),
    ((0.0, 1.0, 0.0), (1.0, -1.0, 1.0), (1.0, -1.0, -1.0)),
    ((0.0, 1.0, 0.0), (1.0, -1.0, -1.0), (-1.0, -1.0, -1.0)),
    ((0.0, 1.0, 0.0), (-1.0, -1.0, -1.0), (-1.0, -1.0, 1.0)),
]
CUBE = [  # colour, four corners per face
    ((0.0, 1.0, 0.0), ((1, 1, -1), (-1, 1, -1), (-1, 1, 1), (1, 1, 1))),
    ((1.0, 0.5, 0.0), ((1, -1, 1), (-1, -1, 1), (-1, -1, -1), (1, -1, -1))),
    ((1.0, 0.0, 0.0), ((1, 1, 1), (-1, 1, 1), (-1, -1, 1), (1, -1, 1))),
    ((1.0, 1.0, 0.0), ((1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1))),
    ((0.0, 0.0, 1.0), ((-1, 1, 1), (-1, 1, -1), (-1, -1, -1), (-1, -1, 1))),
    ((1.0, 0.0, 1.0), ((1, 1, -1), (1, 1, 1), (1, -1, 1), (1, -1, -1))),
]


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(-1.5, 0.0, -6.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glBegin(GL_TRIANGLES)
    for apex, left, right in PYRAMID:
        glColor3f(1.0, 0.0, 0.0)
        glVertex3f(*apex)
        glColor3f(0.0, 1.0, 0.0)
        glVertex3f(*left)
        glColor3f(0.0, 0.0, 1.0)
        glVertex3f(*right)
    glEnd()
    glLoadIdentity()
    glTranslatef(1.5, 0.0, -7.0)
    glRotatef(angle, 1.0, 1.0, 1.0)
    glBegin(GL_QUADS)
    for colour, corners in CUBE:
        glColor3f(*colour)
        for corner in corners:
            glVertex3f(*corner)
    glEnd()
    glutSwapBuffers()


def idle():
    global angle
    angle += 2.0
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutInitWindowPosition(0, 0)
    glutCreateWindow(b"pyramid and cube")
    glutDisplayFunc(display)
    glutIdleFunc(idle)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    init(320, 240)
    glutMainLoop()


if __name__ == "__main__":
    main()
