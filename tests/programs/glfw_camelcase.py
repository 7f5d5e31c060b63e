"""GLFW in the C spelling (glfw.GLFW): a square moved by the arrow keys, read with
glfwGetKey each frame (held keys), lit by a light that follows glfwGetTime."""
import math

from glfw.GLFW import *
from OpenGL.GL import *

glfwInit()
glfwWindowHint(GLFW_DEPTH_BITS, 24)
window = glfwCreateWindow(128, 96, "camel", None, None)
glfwMakeContextCurrent(window)
assert glfwGetCurrentContext() == window
mode = glfwGetVideoMode(glfwGetPrimaryMonitor())
assert mode.size.width >= 640 and mode.refresh_rate > 0
x = y = 0.0
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glEnable(GL_COLOR_MATERIAL)
glEnable(GL_DEPTH_TEST)
while not glfwWindowShouldClose(window):
    glfwPollEvents()
    if glfwGetKey(window, GLFW_KEY_LEFT) == GLFW_PRESS:
        x -= 0.3
    if glfwGetKey(window, GLFW_KEY_UP) == GLFW_PRESS:
        y += 0.3
    if glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS:
        x += 0.1
    w, h = glfwGetFramebufferSize(window)
    glViewport(0, 0, w, h)
    glClearColor(0.2, 0.2, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    t = glfwGetTime()
    glLightfv(GL_LIGHT0, GL_POSITION, (math.cos(6 * t), math.sin(6 * t), 1.0, 0.0))
    glTranslatef(x, y, -3)
    glRotatef(40, 1, 1, 0)
    glColor3f(0.9, 0.6, 0.2)
    glBegin(GL_QUADS)
    for normal, corners in (((0, 0, 1), ((-.5, -.5, .5), (.5, -.5, .5), (.5, .5, .5), (-.5, .5, .5))),
                            ((1, 0, 0), ((.5, -.5, .5), (.5, -.5, -.5), (.5, .5, -.5), (.5, .5, .5))),
                            ((0, 1, 0), ((-.5, .5, .5), (.5, .5, .5), (.5, .5, -.5), (-.5, .5, -.5)))):
        glNormal3f(*normal)
        for corner in corners:
            glVertex3f(*corner)
    glEnd()
    glfwSwapBuffers(window)
glfwTerminate()
