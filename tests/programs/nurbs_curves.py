"""NURBS curves: a rational circle (GL_MAP1_VERTEX_4 with weights sqrt(2)/2 at the corners of
its control square), a cubic through a colour NURBS (GL_MAP1_COLOR_4), and the control
polygons drawn as plain lines. The idle callback turns the picture; '+' and '-' change
GLU_SAMPLING_TOLERANCE, so the curves are sampled more or less densely.
"""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

width, height = 320, 240
angle = 0.0
tolerance = 6.0
nurb = None

W = math.sqrt(2.0) / 2.0
circle = [[0, 1, 0, 1], [W, W, 0, W], [1, 0, 0, 1], [W, -W, 0, W], [0, -1, 0, 1],
          [-W, -W, 0, W], [-1, 0, 0, 1], [-W, W, 0, W], [0, 1, 0, 1]]
circle_knots = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
wave = [[-1.6, -0.2, 0], [-1.0, 1.1, 0], [-0.3, -1.2, 0], [0.3, 1.2, 0], [1.0, -1.1, 0], [1.6, 0.2, 0]]
wave_colours = [[1, 0.2, 0.2, 1], [1, 1, 0.2, 1], [0.2, 1, 0.2, 1], [0.2, 1, 1, 1], [0.2, 0.2, 1, 1],
                [1, 0.2, 1, 1]]
wave_knots = [0, 0, 0, 0, 0.35, 0.65, 1, 1, 1, 1]


def init():
    global nurb
    glClearColor(0.0, 0.0, 0.0, 1.0)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, tolerance)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, width / float(height), 0.1, 50.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.0)
    glRotatef(angle, 0.0, 0.0, 1.0)
    glLineWidth(1.0)
    glColor3f(0.3, 0.6, 0.3)
    glBegin(GL_LINE_STRIP)
    for x, y, z, w in circle:
        glVertex3f(x / w, y / w, z / w)
    glEnd()
    glLineWidth(2.0)
    glColor3f(1.0, 1.0, 1.0)
    gluBeginCurve(nurb)
    gluNurbsCurve(nurb, circle_knots, circle, GL_MAP1_VERTEX_4)
    gluEndCurve(nurb)
    glPushMatrix()
    glScalef(0.8, 0.5, 1.0)
    gluBeginCurve(nurb)
    gluNurbsCurve(nurb, wave_knots, wave_colours, GL_MAP1_COLOR_4)
    gluNurbsCurve(nurb, wave_knots, wave, GL_MAP1_VERTEX_3)
    gluEndCurve(nurb)
    glPopMatrix()
    glutSwapBuffers()


def idle():
    global angle
    angle = glutGet(GLUT_ELAPSED_TIME) / 40.0
    glutPostRedisplay()


def keyboard(key, x, y):
    global tolerance
    if key == b"+":
        tolerance *= 2.0
    elif key == b"-":
        tolerance /= 2.0
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, tolerance)
    glutPostRedisplay()


def reshape(w, h):
    global width, height
    width, height = max(w, 1), max(h, 1)
    glViewport(0, 0, width, height)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(width, height)
glutCreateWindow(b"NURBS curves")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(idle)
glutMainLoop()
