"""Multitexture: a base texture on unit 0, a sphere-map reflection added on unit 1.

Unit 0 holds assets/marble.png (loaded with Pillow through a path relative to this file's
folder, as tutorials do) modulated by lighting; unit 1 holds a procedural sphere map with
texgen and GL_ADD. A floor quad gets explicit per-unit coordinates (glMultiTexCoord2f); the
teapot uses freeglut's texture coordinates on unit 0.
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
from PIL import Image

textures = []


def load_texture(path):
    image = np.asarray(Image.open(path).convert("RGB"))[::-1].copy()  # GL rows: bottom first
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, image.shape[1], image.shape[0], 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    return name


def sphere_map(n=64):
    s, t = np.meshgrid((np.arange(n) + 0.5) / n, (np.arange(n) + 0.5) / n)
    glow = np.exp(-((s - 0.6) ** 2 + (t - 0.65) ** 2) / 0.03)
    image = np.stack([0.25 * glow, 0.3 * glow, 0.45 * glow + 0.1 * t], -1)
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, n, n, 0, GL_RGB, GL_FLOAT, image.astype(np.float32))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    return name


def init():
    glClearColor(0.05, 0.05, 0.08, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 2.0, 3.0, 0.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    glActiveTexture(GL_TEXTURE0)
    textures.append(load_texture("assets/marble.png"))
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glActiveTexture(GL_TEXTURE1)
    textures.append(sphere_map())
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glActiveTexture(GL_TEXTURE0)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h or 1), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glNormal3f(0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for s, t, x, z in ((0, 0, -3, 2), (3, 0, 3, 2), (3, 3, 3, -3), (0, 3, -3, -3)):
        glMultiTexCoord2f(GL_TEXTURE0, s, t)
        glMultiTexCoord2f(GL_TEXTURE1, 0.5, 0.5)
        glVertex3f(x, -1.0, z)
    glEnd()
    glPushMatrix()
    glRotatef(20.0, 0.0, 1.0, 0.0)
    glutSolidTeapot(1.0)
    glPopMatrix()
    glutSwapBuffers()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"multitexture")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
