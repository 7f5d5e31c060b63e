"""The buffers glutInitDisplayMode asks for: `display_modes.py [depth] [stencil] [alpha] [single]`.

A near quad then a far quad over it with GL_DEPTH_TEST on (without a depth buffer the far one,
drawn last, covers it); a stencil mask limits a stripe (without a stencil buffer the stripe
fills its whole quad); a quad blended with GL_DST_ALPHA over a background cleared to alpha
0.25 (without destination alpha it reads 1); single-buffered programs draw to the front."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

words = set(sys.argv[1:])
mode = GLUT_RGB | (GLUT_SINGLE if "single" in words else GLUT_DOUBLE)
for word, bit in (("depth", GLUT_DEPTH), ("stencil", GLUT_STENCIL), ("alpha", GLUT_ALPHA)):
    if word in words:
        mode |= bit


def quad(x0, y0, x1, y1, z):
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z)
    glVertex3f(x1, y0, z)
    glVertex3f(x1, y1, z)
    glVertex3f(x0, y1, z)
    glEnd()


def display():
    glClearColor(0.2, 0.3, 0.4, 0.25)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glColor3f(1.0, 0.0, 0.0)
    quad(-0.9, -0.9, 0.1, 0.1, -0.5)   # near
    glColor3f(0.0, 1.0, 0.0)
    quad(-0.5, -0.5, 0.5, 0.5, 0.5)    # far, drawn last
    glDisable(GL_DEPTH_TEST)
    # stencil: a mask quad, then a stripe where the mask is
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    quad(0.55, -0.9, 0.75, 0.9, 0.0)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    glColor3f(1.0, 1.0, 0.0)
    quad(0.5, -0.2, 0.95, 0.2, 0.0)
    glDisable(GL_STENCIL_TEST)
    # destination alpha
    glEnable(GL_BLEND)
    glBlendFunc(GL_DST_ALPHA, GL_ZERO)
    glColor3f(1.0, 1.0, 1.0)
    quad(-0.9, 0.5, -0.1, 0.9, 0.0)
    glDisable(GL_BLEND)
    if "single" in words:
        glFlush()
    else:
        glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(mode)
glutInitWindowSize(64, 48)
glutCreateWindow(b"display modes")
glutDisplayFunc(display)
glutMainLoop()
