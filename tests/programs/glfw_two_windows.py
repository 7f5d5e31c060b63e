"""Two GLFW windows, each its own context and state: make_context_current switches between
them every frame; a key typed into the first recolours the second's drawing. The second has
no alpha buffer (ALPHA_BITS 0): its half-transparent triangle reads back opaque."""
import glfw
from OpenGL.GL import *

glfw.init()
first = glfw.create_window(96, 72, "first", None, None)
glfw.window_hint(glfw.ALPHA_BITS, 0)
second = glfw.create_window(64, 64, "second", None, None)
tint = [0.2, 0.8, 0.9]


def on_key(window, key, scancode, action, mods):
    if action == glfw.PRESS and key == glfw.KEY_R:
        tint[:] = [1.0, 0.1, 0.1]


glfw.set_key_callback(first, on_key)
glfw.make_context_current(second)
glClearColor(0.0, 0.0, 0.3, 1.0)   # state of the second context only
glfw.make_context_current(first)
glClearColor(0.3, 0.0, 0.0, 0.5)  # the first window keeps alpha: it reads 128
frame = 0
while not glfw.window_should_close(first):
    glfw.poll_events()
    glfw.make_context_current(first)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(15 * frame, 0, 0, 1)
    glColor3f(1, 1, 0)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glfw.swap_buffers(first)
    glfw.make_context_current(second)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    glColor4f(*tint, 0.5)
    glVertex2f(-0.9, -0.9)
    glVertex2f(0.9, -0.9)
    glVertex2f(0.0, 0.9)
    glEnd()
    glfw.swap_buffers(second)
    frame += 1
glfw.destroy_window(second)
glfw.terminate()
