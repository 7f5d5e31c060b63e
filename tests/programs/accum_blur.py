"""The accumulation buffer: `accum_blur.py motion|dof|ops|scissor` (GLUT_ACCUM).

motion: six positions of a smooth-shaded triangle averaged (GL_LOAD, then GL_ACCUM by 1/6);
dof: four jittered frustums of two quads at different depths, the depth test on;
ops: GL_LOAD, GL_MULT and GL_ADD with values > 1 and < 0, GL_ACCUM with a negative value, and
GL_RETURN by 2.5 (clamped to white where the sum passes 1);
scissor: glClear of the accumulation buffer and glAccum limited by the scissor box, and a
GL_RETURN under a colour mask."""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

variant = sys.argv[1] if len(sys.argv) > 1 else "motion"


def triangle(dx, dy=0.0):
    glBegin(GL_TRIANGLES)
    glColor3f(1.0, 0.2, 0.1); glVertex3f(-0.6 + dx, -0.5 + dy, 0.0)
    glColor3f(0.1, 1.0, 0.3); glVertex3f(0.2 + dx, -0.6 + dy, 0.0)
    glColor3f(0.2, 0.3, 1.0); glVertex3f(-0.2 + dx, 0.6 + dy, 0.0)
    glEnd()


def quad(x0, y0, x1, y1, z, color):
    glColor3f(*color)
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z)
    glEnd()


def clear():
    glClearColor(0.1, 0.15, 0.2, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)


def motion():
    for i in range(6):
        clear()
        triangle(0.12 * i, 0.05 * i)
        glAccum(GL_LOAD if i == 0 else GL_ACCUM, 1.0 / 6)
    glAccum(GL_RETURN, 1.0)


def dof():
    glEnable(GL_DEPTH_TEST)
    for i, (jx, jy) in enumerate([(-0.03, -0.02), (0.03, -0.01), (-0.01, 0.03), (0.02, 0.02)]):
        clear()
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glFrustum(-0.5 + jx, 0.5 + jx, -0.4 + jy, 0.4 + jy, 1.0, 10.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glTranslatef(-jx * 3.0, -jy * 3.0, -3.0)
        quad(-1.2, -0.8, 0.6, 0.9, -1.5, (0.9, 0.8, 0.2))
        quad(-0.3, -0.9, 1.1, 0.4, 0.8, (0.2, 0.5, 1.0))
        glAccum(GL_ACCUM if i else GL_LOAD, 0.25)
    glAccum(GL_RETURN, 1.0)


def ops():
    clear()
    triangle(0.0)
    glAccum(GL_LOAD, 0.5)
    glAccum(GL_MULT, 1.7)
    glAccum(GL_ADD, 0.1)
    clear()
    triangle(0.4, 0.2)
    glAccum(GL_ACCUM, -0.3)
    glAccum(GL_ADD, -0.05)
    glAccum(GL_MULT, 0.9)
    glAccum(GL_RETURN, 2.5)


def scissor():
    clear()
    triangle(0.0)
    glClearAccum(0.3, -0.5, 0.8, 1.0)
    glClear(GL_ACCUM_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)
    glScissor(10, 8, 40, 30)
    glClearAccum(0.9, 0.6, 0.1, 1.0)
    glClear(GL_ACCUM_BUFFER_BIT)
    glScissor(30, 20, 50, 40)
    glAccum(GL_ACCUM, 0.7)
    glDisable(GL_SCISSOR_TEST)
    clear()
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE)
    glAccum(GL_RETURN, 1.2)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)


def display():
    {"motion": motion, "dof": dof, "ops": ops, "scissor": scissor}[variant]()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_ACCUM)
glutInitWindowSize(96, 72)
glutCreateWindow(b"accumulation")
glutDisplayFunc(display)
glutMainLoop()
