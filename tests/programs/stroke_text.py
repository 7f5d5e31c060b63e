"""Stroke text in both freeglut stroke fonts: glutStrokeString with a newline (the glyphs
advance the modelview with glTranslatef), glutStrokeCharacter, and a line of width
glutStrokeLength under it; glutStrokeHeight / glutStrokeWidth place them."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, w, 0, h, -1, 1)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    for i, font in enumerate((GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN)):
        scale = 0.16
        glLoadIdentity()
        glTranslatef(4.0, 150.0 - 70.0 * i, 0.0)
        glScalef(scale, scale, 1.0)
        glColor3f(1.0, 0.8 - 0.5 * i, 0.3 + 0.5 * i)
        glutStrokeString(font, b"Glenv 3x\nAbc")
        glLoadIdentity()
        glTranslatef(4.0 + scale * glutStrokeLength(font, b"Glenv 3x"), 150.0 - 70.0 * i, 0.0)
        glScalef(scale, scale, 1.0)
        for ch in b"%@":
            glutStrokeCharacter(font, ch)
        glLoadIdentity()
        glBegin(GL_LINES)
        y = 150.0 - 70.0 * i - 4.0
        glVertex2f(4.0, y)
        glVertex2f(4.0 + scale * glutStrokeLength(font, b"Glenv 3x\nAbc"), y)
        w = scale * glutStrokeWidth(font, ord("W"))
        glVertex2f(4.0, y - 3.0)
        glVertex2f(4.0 + w, y - 3.0)
        h = scale * glutStrokeHeight(font)
        glVertex2f(190.0, 150.0 - 70.0 * i)
        glVertex2f(190.0, 150.0 - 70.0 * i + h)
        glEnd()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(200, 180)
glutCreateWindow(b"stroke text")
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
