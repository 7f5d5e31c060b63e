"""Picking with the mouse: a click runs the scene in GL_SELECT under gluPickMatrix at the mouse
position, the nearest hit's names choose what is highlighted, and the hits are printed.

Three overlapping cubes at different depths (names 1..3 under a group name 10), a quad named 4
half outside the view; back faces culled, lit. Each left click picks; the display draws the picked
object yellow and the hit count as that many small squares."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

picked = []
hit_count = 0


def cube(s):
    faces = [((0, 0, 1), [(-s, -s, s), (s, -s, s), (s, s, s), (-s, s, s)]),
             ((0, 0, -1), [(-s, -s, -s), (-s, s, -s), (s, s, -s), (s, -s, -s)]),
             ((1, 0, 0), [(s, -s, -s), (s, s, -s), (s, s, s), (s, -s, s)]),
             ((-1, 0, 0), [(-s, -s, -s), (-s, -s, s), (-s, s, s), (-s, s, -s)]),
             ((0, 1, 0), [(-s, s, -s), (-s, s, s), (s, s, s), (s, s, -s)]),
             ((0, -1, 0), [(-s, -s, -s), (s, -s, -s), (s, -s, s), (-s, -s, s)])]
    glBegin(GL_QUADS)
    for normal, vertices in faces:
        glNormal3f(*normal)
        for v in vertices:
            glVertex3f(*v)
    glEnd()


OBJECTS = [(1, (-0.7, 0.0, 0.0), 0.5, (0.8, 0.2, 0.2)), (2, (0.0, 0.2, -1.0), 0.6, (0.2, 0.8, 0.2)),
           (3, (0.6, -0.1, -2.5), 0.7, (0.2, 0.3, 0.9))]


def projection(pick=None):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    viewport = glGetIntegerv(GL_VIEWPORT)
    if pick is not None:
        gluPickMatrix(pick[0], viewport[3] - pick[1], 6, 6, viewport)
    gluPerspective(45.0, viewport[2] / viewport[3], 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def scene(selecting):
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(25, 1, 1, 0)
    if selecting:
        glPushName(10)
    for name, position, size, color in OBJECTS:
        if selecting:
            glPushName(name)
        glColor3f(*((1.0, 1.0, 0.0) if name in picked else color))
        glPushMatrix()
        glTranslatef(*position)
        cube(size)
        glPopMatrix()
        if selecting:
            glPopName()
    if selecting:
        glLoadName(4)
    glColor3f(*((1.0, 1.0, 0.0) if 4 in picked else (0.6, 0.6, 0.6)))
    glBegin(GL_QUADS)
    glVertex3f(1.0, 1.0, 0.5); glVertex3f(4.0, 1.0, 0.5); glVertex3f(4.0, 2.0, 0.5); glVertex3f(1.0, 2.0, 0.5)
    glEnd()


def mouse(button, state, x, y):
    global picked, hit_count
    if button != GLUT_LEFT_BUTTON or state != GLUT_DOWN:
        return
    glSelectBuffer(128)
    glRenderMode(GL_SELECT)
    glInitNames()
    projection(pick=(x, y))
    scene(True)
    hits = glRenderMode(GL_RENDER)
    projection()
    hit_count = len(hits)
    print("hits", [(round(h.near, 6), round(h.far, 6), list(h.names)) for h in hits])
    picked = list(min(hits, key=lambda h: h.near).names) if hits else []
    glutPostRedisplay()


def display():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    projection()
    scene(False)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 96, 0, 72, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1.0, 1.0, 1.0)
    for i in range(hit_count):
        glRectf(2 + 5 * i, 2, 5 + 5 * i, 5)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(96, 72)
glutCreateWindow(b"pick")
glEnable(GL_DEPTH_TEST)
glEnable(GL_CULL_FACE)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glEnable(GL_COLOR_MATERIAL)
glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 1.5, 1.0, 1.0))
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutMainLoop()
