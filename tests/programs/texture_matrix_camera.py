"""Texture-matrix camera compensation: a world-fixed cube map on an orbiting camera.

GL_REFLECTION_MAP gives eye-space reflection vectors, so a moving camera would drag the
environment along. The classic fix loads the inverse of the view rotation into the texture
matrix: after gluLookAt the program reads GL_MODELVIEW_MATRIX, transposes its 3x3 rotation
into a (GLfloat * 16) array and glLoadMatrixf's it under glMatrixMode(GL_TEXTURE). The
skybox (glTexCoord3f) and the teapot's reflection then agree for every camera position.
The LEFT / RIGHT special keys move the camera, the idle callback orbits it further.
"""
import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

azimuth = 30.0
elevation = 15.0
FACES = [(1.0, 0.35, 0.3), (0.3, 0.9, 0.35), (0.95, 0.95, 0.85), (0.35, 0.3, 0.25), (0.3, 0.45, 1.0), (1.0, 0.85, 0.3)]


def face(color, n=32):
    u, v = np.meshgrid((np.arange(n) + 0.5) / n, (np.arange(n) + 0.5) / n)
    ramp = 0.5 + 0.5 * (1 - v) * (0.7 + 0.3 * u)
    return (np.clip(np.asarray(color) * ramp[..., None], 0, 1) * 255).round().astype(np.uint8)


def init():
    glEnable(GL_DEPTH_TEST)
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture)
    for i, color in enumerate(FACES):
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     face(color))
    for name, value in ((GL_TEXTURE_MIN_FILTER, GL_LINEAR), (GL_TEXTURE_MAG_FILTER, GL_LINEAR),
                        (GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE), (GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)):
        glTexParameteri(GL_TEXTURE_CUBE_MAP, name, value)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_CUBE_MAP)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, w / float(h or 1), 0.5, 50.0)
    glMatrixMode(GL_MODELVIEW)


def camera_compensation():
    """The inverse of the view's rotation, as a (GLfloat * 16) texture matrix."""
    view = np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX), dtype=np.float64).reshape(16)
    m = (GLfloat * 16)()
    for col in range(3):
        for row in range(3):
            m[col * 4 + row] = view[row * 4 + col]  # transpose of the 3x3 (column-major both)
    m[15] = 1.0
    return m


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    a, e = math.radians(azimuth), math.radians(elevation)
    gluLookAt(4.0 * math.cos(e) * math.sin(a), 4.0 * math.sin(e), 4.0 * math.cos(e) * math.cos(a),
              0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    compensation = camera_compensation()
    # skybox: texture coordinates are world directions already
    glDepthMask(GL_FALSE)
    glBegin(GL_QUADS)
    for axis in range(3):
        for sign in (-1.0, 1.0):
            corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
            for c1, c2 in corners if sign > 0 else corners[::-1]:
                p = [0.0, 0.0, 0.0]
                p[axis] = sign
                p[(axis + 1) % 3] = float(c1)
                p[(axis + 2) % 3] = float(c2)
                glTexCoord3f(*p)
                glVertex3f(10.0 * p[0], 10.0 * p[1], 10.0 * p[2])
    glEnd()
    glDepthMask(GL_TRUE)
    glMatrixMode(GL_TEXTURE)
    glPushMatrix()
    glLoadMatrixf(compensation)
    glMatrixMode(GL_MODELVIEW)
    for coord in (GL_S, GL_T, GL_R):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_GEN_R)
    glutSolidTeapot(1.0)
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_GEN_T)
    glDisable(GL_TEXTURE_GEN_R)
    glMatrixMode(GL_TEXTURE)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glutSwapBuffers()


def special(key, x, y):
    global azimuth, elevation
    if key == GLUT_KEY_LEFT:
        azimuth -= 20.0
    elif key == GLUT_KEY_RIGHT:
        azimuth += 20.0
    elif key == GLUT_KEY_UP:
        elevation = min(80.0, elevation + 10.0)
    elif key == GLUT_KEY_DOWN:
        elevation = max(-80.0, elevation - 10.0)
    glutPostRedisplay()


def idle():
    global azimuth
    azimuth += 7.0
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"texture matrix camera compensation")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutSpecialFunc(special)
    glutIdleFunc(idle)
    glutMainLoop()


if __name__ == "__main__":
    main()
