"""GLE tubes under GLUT, in the style of PyOpenGL-Demo's GLE demos (our own scene).

A coloured polycylinder with a sharp corner, a twisted concave extrusion and a toroid, lit
by two directional lights with colour material. Keys: 'j' cycles the join style (angle, cut,
round, raw), 'n' toggles facet / edge normals; the timer turns the scene a step each frame.
"""
import sys

from OpenGL.GL import *
from OpenGL.GLE import *
from OpenGL.GLUT import *

JOINS = [TUBE_JN_ANGLE, TUBE_JN_CUT, TUBE_JN_ROUND, TUBE_JN_RAW]
state = {"join": 0, "facet": False, "angle": 20.0}

PATH = ((-8.0, -5.0, 0.0), (-6.0, -4.0, 0.0), (-3.0, 1.0, 1.0), (1.0, 2.0, 1.0), (5.0, -1.0, -1.0),
        (8.0, 0.0, 0.0), (10.0, 1.0, 1.0))
COLOURS = ((1.0, 0.3, 0.2), (1.0, 0.6, 0.1), (0.3, 0.9, 0.3), (0.2, 0.6, 1.0), (0.8, 0.3, 1.0),
           (1.0, 1.0, 0.3), (1.0, 1.0, 1.0))
CONTOUR = ((-1.5, -1.5), (1.5, -1.5), (1.5, -0.4), (-0.4, -0.4), (-0.4, 1.5), (-1.5, 1.5))
NORMALS = ((0.0, -1.0), (1.0, 0.0), (0.0, 1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0))
SPINE = ((0.0, -8.0, 0.0), (0.0, -6.0, 0.0), (1.0, -2.0, 0.5), (0.0, 2.0, 0.0), (-1.0, 6.0, -0.5),
         (-1.0, 8.0, -1.0))
TWISTS = (0.0, 0.0, 40.0, 90.0, 140.0, 140.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    normals = TUBE_NORM_FACET if state["facet"] else TUBE_NORM_EDGE
    gleSetJoinStyle(JOINS[state["join"]] | normals | TUBE_JN_CAP)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -80.0)
    glRotatef(state["angle"], 0.0, 1.0, 0.0)
    glRotatef(25.0, 1.0, 0.0, 0.0)

    glPushMatrix()
    glTranslatef(0.0, 4.0, 0.0)
    glePolyCylinder(PATH, COLOURS, 1.3)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(-5.0, -3.0, 0.0)
    glColor3f(0.9, 0.7, 0.3)
    gleSetJoinStyle(JOINS[state["join"]] | normals | TUBE_JN_CAP | TUBE_CONTOUR_CLOSED)
    gleTwistExtrusion(CONTOUR, NORMALS, (0.0, 0.0, 1.0), SPINE, None, TWISTS)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(5.0, -5.0, 0.0)
    glColor3f(0.4, 0.8, 0.9)
    gleSetNumSides(12)
    gleToroid(0.8, 3.0, 0.0, 0.0, 0.0, None, None, 0.0, 300.0)
    gleSetNumSides(20)
    glPopMatrix()

    glPopMatrix()
    glutSwapBuffers()


def keyboard(key, x, y):
    if key == b"j":
        state["join"] = (state["join"] + 1) % len(JOINS)
    elif key == b"n":
        state["facet"] = not state["facet"]
    glutPostRedisplay()


def timer(value):
    state["angle"] += 15.0
    glutPostRedisplay()
    glutTimerFunc(100, timer, 0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"gle tubes")
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutTimerFunc(100, timer, 0)

    glClearColor(0.05, 0.05, 0.1, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glMatrixMode(GL_PROJECTION)
    glFrustum(-9.0, 9.0, -7.0, 7.0, 50.0, 150.0)
    glMatrixMode(GL_MODELVIEW)
    glLightfv(GL_LIGHT0, GL_POSITION, (40.0, 40.0, 100.0, 0.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.99, 0.99, 0.99, 1.0))
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT1, GL_POSITION, (-40.0, 40.0, 100.0, 0.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glutMainLoop()


main()
