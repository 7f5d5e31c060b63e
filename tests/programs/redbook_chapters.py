"""A redbook-style GLUT program of our own: the GL 1.x chapters a course's assignments use
beside texturing: bitmaps and a font from display lists at the raster position, glDrawPixels
with zoom, a user clip plane, line and polygon stipple, smooth points and lines, fog
coordinates and a lit, two-sided quad grid in GL_LINE mode. Keys: 'c' toggles the clip plane,
's' the stipples."""
import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

clip_on = True
stipple_on = True
font_base = 0

LETTER = bytes([0x00, 0xC3, 0xC3, 0xC3, 0xFF, 0xC3, 0xC3, 0x66, 0x3C, 0x18])  # an "A", bottom row first


def init():
    global font_base
    glClearColor(0.08, 0.08, 0.16, 1.0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    font_base = glGenLists(128)
    for code in range(65, 91):  # one bitmap per letter, advancing the raster position
        glNewList(font_base + code, GL_COMPILE)
        glBitmap(8, 10, 0.0, 0.0, 10.0 + (code % 3), 0.0, LETTER)
        glEndList()
    glListBase(font_base)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h or 1), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def window_coordinates():
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    viewport = glGetIntegerv(GL_VIEWPORT)
    gluOrtho2D(0, viewport[2], 0, viewport[3])
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()


def back_to_perspective():
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glLoadIdentity()
    gluLookAt(0.0, 1.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)

    # a lit, two-sided grid drawn in GL_LINE from the front, filled from the back
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 3.0, 2.0, 1.0))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.9, 0.3, 0.2, 1.0))
    glPolygonMode(GL_FRONT, GL_LINE)
    glPushMatrix()
    glRotatef(-70.0, 1.0, 0.0, 0.0)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    for i in range(6):
        for j in range(6):
            x0, y0 = -2.4 + 0.8 * i, -2.4 + 0.8 * j
            z = 0.15 * math.sin(i + j)
            glVertex3f(x0, y0, z); glVertex3f(x0 + 0.8, y0, z); glVertex3f(x0 + 0.8, y0 + 0.8, z)
            glVertex3f(x0, y0 + 0.8, z)
    glEnd()
    glPopMatrix()
    glPolygonMode(GL_FRONT, GL_FILL)
    glDisable(GL_LIGHTING)

    # a sphere cut by a user clip plane, polygon-stippled
    glPushMatrix()
    glTranslatef(-1.2, 0.6, 0.0)
    if clip_on:
        glClipPlane(GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.1))
        glEnable(GL_CLIP_PLANE0)
    if stipple_on:
        glPolygonStipple(bytes((0xAA if row % 2 else 0x55) for row in range(128)))
        glEnable(GL_POLYGON_STIPPLE)
    glColor3f(0.3, 0.8, 0.9)
    gluSphere(gluNewQuadric(), 0.7, 20, 14)
    glDisable(GL_POLYGON_STIPPLE)
    glDisable(GL_CLIP_PLANE0)
    glPopMatrix()

    # fogged by their own fog coordinates
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 0.0)
    glFogf(GL_FOG_END, 1.0)
    glFogfv(GL_FOG_COLOR, (0.08, 0.08, 0.16, 1.0))
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD)
    glBegin(GL_TRIANGLES)
    glColor3f(1.0, 0.9, 0.2)
    glFogCoordf(0.0); glVertex3f(0.4, 0.0, 0.5)
    glFogCoordf(0.6); glVertex3f(2.2, 0.2, 0.5)
    glFogCoordf(1.0); glVertex3f(1.2, 1.6, 0.5)
    glEnd()
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH)
    glDisable(GL_FOG)

    # smooth points and stippled smooth lines, blended
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glEnable(GL_POINT_SMOOTH)
    glPointSize(7.0)
    glBegin(GL_POINTS)
    for k in range(8):
        glColor4f(1.0, k / 7.0, 0.5, 0.8)
        glVertex3f(-2.0 + 0.55 * k, -1.2, 1.0)
    glEnd()
    glEnable(GL_LINE_SMOOTH)
    if stipple_on:
        glLineStipple(2, 0x1C47)
        glEnable(GL_LINE_STIPPLE)
    glLineWidth(2.0)
    glBegin(GL_LINE_STRIP)
    for k in range(12):
        glColor3f(0.4, 1.0, k / 11.0)
        glVertex3f(-2.2 + 0.4 * k, -1.7 + 0.2 * math.cos(k), 1.2)
    glEnd()
    glDisable(GL_LINE_STIPPLE)
    glDisable(GL_LINE_SMOOTH)
    glDisable(GL_POINT_SMOOTH)
    glDisable(GL_BLEND)

    # text and a zoomed image in window coordinates
    glDisable(GL_DEPTH_TEST)
    window_coordinates()
    glColor3f(1.0, 1.0, 1.0)
    glRasterPos2i(10, 10)
    glCallLists(b"GLENV")
    y, x = np.mgrid[0:12, 0:16]
    image = np.stack([x * 16, y * 20, (x + y) % 2 * 255], axis=-1).astype(np.uint8)
    glRasterPos2i(200, 150)
    glPixelZoom(2.0, 1.5)
    glDrawPixels(16, 12, GL_RGB, GL_UNSIGNED_BYTE, image)
    glPixelZoom(1.0, 1.0)
    back_to_perspective()
    glutSwapBuffers()


def keyboard(key, x, y):
    global clip_on, stipple_on
    if key == b"c":
        clip_on = not clip_on
    elif key == b"s":
        stipple_on = not stipple_on
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_ALPHA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(320, 240)
glutCreateWindow(b"redbook chapters")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
