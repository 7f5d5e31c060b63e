"""Bitmap text in every freeglut bitmap font: glRasterPos2f + glutBitmapString (with a
newline) and glutBitmapCharacter, coloured by the colour current at glRasterPos; the widths,
lengths and heights the fonts report place the lines."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

FONTS = [GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24,
         GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18]
sizes = []


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, w, 0, h, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def display():
    glClearColor(0.1, 0.1, 0.2, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    h = glutGet(GLUT_WINDOW_HEIGHT)
    y = h - 4
    for i, font in enumerate(FONTS):
        y -= glutBitmapHeight(font)
        glColor3f(1.0, 0.4 + 0.08 * i, 0.2 * (i % 3))
        glRasterPos2f(3.5, y)
        glutBitmapString(font, b"Ag{}~" + bytes([0xe9]) + str(i).encode())
        x = 6 + glutBitmapLength(font, b"Ag{}~" + bytes([0xe9]) + str(i).encode())
        glColor3f(0.3, 1.0, 0.6)
        glRasterPos2i(int(x), int(y))
        for ch in b"Wq!":
            glutBitmapCharacter(font, ch)
            x += glutBitmapWidth(font, ch)
        sizes.append((glutBitmapHeight(font), glutBitmapLength(font, b"two\nlines"), x))
    glColor3f(0.9, 0.9, 0.9)
    glRasterPos2f(150.0, 40.0)
    glutBitmapString(GLUT_BITMAP_9_BY_15, b"one\ntwo")
    glFlush()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(200, 150)
glutCreateWindow(b"bitmap text")
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
