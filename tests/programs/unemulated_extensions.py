"""Extensions the driver may lack, tested as demos do: imports EXT.framebuffer_object and
NV.fog_distance, asks glInit…() and bool(function), and takes its fallback path where they
are missing: the scene drawn into the back buffer and copied to a texture (glCopyTexImage2D)
instead of rendered into a framebuffer object, and plain eye-plane fog instead of radial fog.

The left half shows the scene (a green triangle in grey fog over a dark blue floor), the right
half the texture copied from it. Prints which path it took.
"""
import sys

from OpenGL.error import NullFunctionError
from OpenGL.GL import *
from OpenGL.GL.EXT.framebuffer_object import *
from OpenGL.GL.NV.fog_distance import *
from OpenGL.GLUT import *

SIZE = 32
state = {}


def init():
    fbo = bool(glInitFramebufferObjectEXT()) and bool(glGenFramebuffersEXT)
    radial = bool(glInitFogDistanceNV())
    print("framebuffer objects:", fbo, "radial fog:", radial)
    print("constants:", hex(GL_FRAMEBUFFER_EXT), hex(GL_FOG_DISTANCE_MODE_NV), hex(GL_EYE_RADIAL_NV))
    try:
        glGenFramebuffersEXT(1)
    except NullFunctionError as exc:
        print("null:", exc)
    state["fbo"], state["radial"] = fbo, radial
    state["texture"] = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, state["texture"])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    if fbo:  # the path a driver with the extension takes (never on glenv)
        state["framebuffer"] = glGenFramebuffersEXT(1)


def scene():
    glClearColor(0.0, 0.0, 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 5.0)
    glFogfv(GL_FOG_COLOR, (0.5, 0.5, 0.5, 1.0))
    if state["radial"]:
        glFogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(0.0, 1.0, 0.0)
    glBegin(GL_TRIANGLES)
    glVertex3f(-1.0, -1.0, -2.0)
    glVertex3f(1.0, -1.0, -2.0)
    glVertex3f(0.0, 1.0, -3.0)
    glEnd()
    glDisable(GL_FOG)


def display():
    width, height = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
    glViewport(0, 0, SIZE, SIZE)
    scene()
    glBindTexture(GL_TEXTURE_2D, state["texture"])
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, SIZE, SIZE, 0)  # the fallback for render-to-texture
    glViewport(0, 0, width // 2, height)
    scene()
    glViewport(width // 2, 0, width - width // 2, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_TEXTURE_2D)
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        glTexCoord2f(s, t)
        glVertex2f(2 * s - 1, 2 * t - 1)
    glEnd()
    glDisable(GL_TEXTURE_2D)
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(96, 48)
glutCreateWindow(b"unemulated extensions")
init()
glutDisplayFunc(display)
glutMainLoop()
