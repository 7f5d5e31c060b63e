"""A lit, animated surface of bicubic Bezier patches drawn with GL evaluators.

A 3x3 set of 4x4-point patches follows a travelling wave; each frame sets the points with
glMap2f(GL_MAP2_VERTEX_3), lets GL_AUTO_NORMAL make the normals and tessellates with
glMapGrid2f/glEvalMesh2(GL_FILL). The control net is drawn over it with glEvalMesh2's
sibling, a GL_MAP1 curve per row (glMap1f + glEvalMesh1(GL_LINE)). The idle callback
advances the wave with glutGet(GLUT_ELAPSED_TIME); 'w' toggles the wireframe mesh.
"""
import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

width, height = 320, 240
phase = 0.0
wire = False
DIVISIONS = 8


def patch_points(pi, pj, t):
    pts = np.zeros((4, 4, 3), np.float32)
    for i in range(4):
        for j in range(4):
            x = -1.5 + pi + i / 3.0
            y = -1.5 + pj + j / 3.0
            pts[i, j] = (x, y, 0.25 * math.sin(2.2 * x + t) * math.cos(1.7 * y - 0.5 * t))
    return pts


def init():
    glClearColor(0.05, 0.05, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 3.0, 0.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.3, 0.6, 0.9, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0)
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / float(height), 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, -4.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
    for pi in range(3):
        for pj in range(3):
            glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch_points(pi, pj, phase))
            glMapGrid2f(DIVISIONS, 0.0, 1.0, DIVISIONS, 0.0, 1.0)
            glEvalMesh2(GL_LINE if wire else GL_FILL, 0, DIVISIONS, 0, DIVISIONS)
    # the rows of the middle patch's control net as evaluated curves
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 0.8, 0.2)
    glEnable(GL_MAP1_VERTEX_3)
    net = patch_points(1, 1, phase)
    for row in net:
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, row + np.float32([0.0, 0.0, 0.05]))
        glMapGrid1f(12, 0.0, 1.0)
        glEvalMesh1(GL_LINE, 0, 12)
    glDisable(GL_MAP1_VERTEX_3)
    glEnable(GL_LIGHTING)
    glutSwapBuffers()


def idle():
    global phase
    phase = glutGet(GLUT_ELAPSED_TIME) / 400.0
    glutPostRedisplay()


def keyboard(key, x, y):
    global wire
    if key == b"w":
        wire = not wire
    glutPostRedisplay()


def reshape(w, h):
    global width, height
    width, height = max(w, 1), max(h, 1)
    glViewport(0, 0, width, height)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(width, height)
glutCreateWindow(b"Bezier wave")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(idle)
glutMainLoop()
