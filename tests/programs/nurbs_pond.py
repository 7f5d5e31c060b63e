"""A rippling NURBS surface with two holes, lit with GL_AUTO_NORMAL, over a sphere.

The surface is a bicubic NURBS on a 12x12 control net whose heights follow a travelling
ripple; it is trimmed by a piecewise-linear outer boundary, a triangular hole
(gluPwlCurve) and a round hole made of a closed NURBS trim curve (gluNurbsCurve with
GLU_MAP1_TRIM_2). Each idle step rebuilds the surface inside a display list (GL_COMPILE),
as GLU programs often do; a gluSphere below shows through the holes. 'o' switches
GLU_DISPLAY_MODE to GLU_OUTLINE_POLYGON.
"""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

width, height = 320, 240
N = 12
ORDER = 4
phase = 0.0
surface_list = 0
nurb = None
quadric = None
outline = False

knots = [0.0] * ORDER + [i / (N - ORDER + 1) for i in range(1, N - ORDER + 1)] + [1.0] * ORDER
boundary = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]
triangle_hole = [[0.25, 0.3], [0.32, 0.42], [0.39, 0.3], [0.25, 0.3]]  # clockwise
ring = [[0.66 + 0.07 * math.cos(-2 * math.pi * k / 12), 0.62 + 0.07 * math.sin(-2 * math.pi * k / 12)]
        for k in range(12)]
ring = ring + ring[:3]
ring_knots = [k / (len(ring) + 3.0) for k in range(len(ring) + 4)]


def control_net(t):
    net = []
    for i in range(N):
        row = []
        for j in range(N):
            x, y = -1.0 + 2.0 * i / (N - 1), -1.0 + 2.0 * j / (N - 1)
            r = math.hypot(x, y)
            row.append([x, y, 0.25 * math.exp(-r * r) * math.cos(6.0 * r - t)])
        net.append(row)
    return net


def build_surface(t):
    global surface_list
    if surface_list:
        glDeleteLists(surface_list, 1)
    surface_list = glGenLists(1)
    glNewList(surface_list, GL_COMPILE)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, knots, knots, control_net(t), GL_MAP2_VERTEX_3)
    gluBeginTrim(nurb)
    gluPwlCurve(nurb, boundary, GLU_MAP1_TRIM_2)
    gluEndTrim(nurb)
    gluBeginTrim(nurb)
    gluPwlCurve(nurb, triangle_hole, GLU_MAP1_TRIM_2)
    gluEndTrim(nurb)
    gluBeginTrim(nurb)
    gluNurbsCurve(nurb, ring_knots, ring, GLU_MAP1_TRIM_2)
    gluEndTrim(nurb)
    gluEndSurface(nurb)
    glEndList()


def init():
    global nurb, quadric
    glClearColor(0.05, 0.05, 0.08, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, -1.0, 4.0, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0)
    glEnable(GL_AUTO_NORMAL)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 4.0)
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_FILL)
    quadric = gluNewQuadric()
    build_surface(phase)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, width / float(height), 0.5, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.2)
    glRotatef(-40.0, 1.0, 0.0, 0.0)
    glRotatef(phase * 10.0, 0.0, 0.0, 1.0)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.8, 0.75, 0.6, 1.0))
    glCallList(surface_list)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))
    glTranslatef(0.0, 0.0, -1.2)
    gluSphere(quadric, 0.6, 24, 16)
    glutSwapBuffers()


def idle():
    global phase
    phase = glutGet(GLUT_ELAPSED_TIME) / 500.0
    build_surface(phase)
    glutPostRedisplay()


def keyboard(key, x, y):
    global outline
    if key == b"o":
        outline = not outline
        gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON if outline else GLU_FILL)
        build_surface(phase)
    glutPostRedisplay()


def reshape(w, h):
    global width, height
    width, height = max(w, 1), max(h, 1)
    glViewport(0, 0, width, height)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(width, height)
glutCreateWindow(b"NURBS pond")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(idle)
glutMainLoop()
