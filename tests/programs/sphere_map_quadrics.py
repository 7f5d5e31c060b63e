"""Quadrics and GLUT solids under GL_SPHERE_MAP (the classic 'chrome' tutorial).

A sphere map painted procedurally (sky above, ground below, a sun) is applied with
glTexGeni(GL_S/GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP) to a gluSphere, a gluCylinder and
a glutSolidTorus; lighting modulates the reflection. The idle callback spins the objects
with glutGet(GLUT_ELAPSED_TIME).
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

width, height = 320, 240
angle = 0.0
quadric = None


def sphere_map_image(n=128):
    s, t = np.meshgrid((np.arange(n) + 0.5) / n, (np.arange(n) + 0.5) / n)
    x, y = 2 * s - 1, 2 * t - 1
    inside = x * x + y * y <= 1
    z = np.sqrt(np.clip(1 - x * x - y * y, 0, 1))
    ry = 2 * z * y  # the reflected direction's y (eye space)
    sky = np.stack([0.35 + 0.3 * ry, 0.55 + 0.3 * ry, 0.95 + 0.0 * ry], -1)
    ground = np.stack([0.45 + 0.2 * ry, 0.35 + 0.15 * ry, 0.2 + 0.1 * ry], -1)
    image = np.where((ry >= 0)[..., None], sky, ground)
    sun = np.exp(-((x - 0.35) ** 2 + (y - 0.4) ** 2) / 0.02)[..., None]
    image = np.clip(image + sun, 0, 1) * inside[..., None]
    return (image * 255).round().astype(np.uint8)


def init():
    global quadric
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    image = sphere_map_image()
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, image.shape[1], image.shape[0], 0, GL_RGB,
                 GL_UNSIGNED_BYTE, image)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_2D)
    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h or 1), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 1.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glPushMatrix()
    glTranslatef(-2.0, 0.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    gluSphere(quadric, 1.0, 32, 24)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.3, -0.9, 0.0)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    gluCylinder(quadric, 0.6, 0.3, 1.8, 24, 4)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(2.2, 0.0, 0.0)
    glRotatef(angle, 1.0, 0.0, 0.0)
    glutSolidTorus(0.3, 0.8, 20, 32)
    glPopMatrix()
    glutSwapBuffers()


def idle():
    global angle
    angle = 0.3 * glutGet(GLUT_ELAPSED_TIME)
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(width, height)
    glutCreateWindow(b"sphere map: quadrics and solids")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutIdleFunc(idle)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
