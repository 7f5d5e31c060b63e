"""A star field scattered with Python's random and numpy.random at import, re-armed by a
0 ms timer (glutTimerFunc(int(1.0 / 33.0), ...), as many real programs write it) that twinkles
the stars from random.random() each round."""
import random
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

STARS = np.random.uniform(-1.0, 1.0, (120, 2))
SIZES = [random.choice((1.0, 2.0, 3.0)) for _ in range(len(STARS))]
twinkle = [1.0] * len(STARS)
ticks = 0


def display():
    glClearColor(0.0, 0.0, 0.05, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    for (x, y), size, light in zip(STARS, SIZES, twinkle):
        glPointSize(size)
        glColor3f(light, light, 0.6 + 0.4 * light)
        glBegin(GL_POINTS)
        glVertex2f(x, y)
        glEnd()
    glColor3f(1.0, 0.3, 0.3)
    glRectf(-1.0, -1.0, -1.0 + 0.05 * ticks, -0.95)
    glutSwapBuffers()


def update(value):
    global ticks
    ticks += 1
    for i in range(len(twinkle)):
        twinkle[i] = 0.4 + 0.6 * random.random()
    glutPostRedisplay()
    glutTimerFunc(int(1.0 / 33.0), update, 0)  # 0 ms: fires once per round, never twice


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(128, 96)
glutCreateWindow(b"stars")
glutDisplayFunc(display)
glutTimerFunc(0, update, 0)
glutMainLoop()
