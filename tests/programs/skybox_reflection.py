"""A skybox drawn with glTexCoord3f around a GL_REFLECTION_MAP sphere (cube map tutorial).

Six faces are generated (one hue per face, a gradient and a soft grid), uploaded with
glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, ...). The skybox is a cube whose texture
coordinates are its own corners (glTexCoord3f(x, y, z)); the sphere gets S, T, R from
GL_REFLECTION_MAP texgen. The camera stays at the origin, so the eye-space reflection is
also the world-space one.
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

FACE_COLORS = [(0.9, 0.3, 0.2), (0.2, 0.8, 0.3), (0.9, 0.9, 0.9), (0.3, 0.25, 0.2), (0.2, 0.4, 0.9), (0.9, 0.8, 0.2)]
cube_texture = None
quadric = None


def face_image(color, n=64):
    u, v = np.meshgrid((np.arange(n) + 0.5) / n, (np.arange(n) + 0.5) / n)
    shade = 0.55 + 0.45 * v
    grid = 0.85 + 0.15 * np.cos(2 * np.pi * 3 * u) * np.cos(2 * np.pi * 3 * v)
    image = np.asarray(color)[None, None, :] * (shade * grid)[..., None]
    return (np.clip(image, 0, 1) * 255).round().astype(np.uint8)


def init():
    global cube_texture, quadric
    glEnable(GL_DEPTH_TEST)
    cube_texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_texture)
    for i, color in enumerate(FACE_COLORS):
        image = face_image(color)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, GL_RGB, 64, 64, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    quadric = gluNewQuadric()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / float(h or 1), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def skybox(size=20.0):
    s = size
    faces = [((1, -1, -1), (1, -1, 1), (1, 1, 1), (1, 1, -1)),
             ((-1, -1, 1), (-1, -1, -1), (-1, 1, -1), (-1, 1, 1)),
             ((-1, 1, -1), (1, 1, -1), (1, 1, 1), (-1, 1, 1)),
             ((-1, -1, 1), (1, -1, 1), (1, -1, -1), (-1, -1, -1)),
             ((-1, -1, 1), (-1, 1, 1), (1, 1, 1), (1, -1, 1)),
             ((1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, -1))]
    glBegin(GL_QUADS)
    for face in faces:
        for x, y, z in face:
            glTexCoord3f(x, y, z)
            glVertex3f(s * x, s * y, s * z)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glEnable(GL_TEXTURE_CUBE_MAP)
    glDepthMask(GL_FALSE)
    skybox()
    glDepthMask(GL_TRUE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_GEN_R)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -4.0)
    gluSphere(quadric, 1.3, 40, 30)
    glPopMatrix()
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_GEN_T)
    glDisable(GL_TEXTURE_GEN_R)
    glDisable(GL_TEXTURE_CUBE_MAP)
    glutSwapBuffers()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"skybox and reflection map")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
