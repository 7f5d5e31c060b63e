"""GLFW with a rendering thread: the main thread creates the window and pumps events; another
thread makes the context current there and draws every frame (animated by glfw.get_time)."""
import threading

import glfw
from OpenGL.GL import *

glfw.init()
window = glfw.create_window(80, 80, "render thread", None, None)


def render():
    glfw.make_context_current(window)
    while not glfw.window_should_close(window):
        t = glfw.get_time()
        glClearColor(0.1, 0.2, 0.1, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glLoadIdentity()
        glRotatef(200.0 * t, 0, 0, 1)
        glBegin(GL_QUADS)
        glColor3f(1, 0, 0); glVertex2f(-0.6, -0.6)
        glColor3f(0, 1, 0); glVertex2f(0.6, -0.6)
        glColor3f(0, 0, 1); glVertex2f(0.6, 0.6)
        glColor3f(1, 1, 1); glVertex2f(-0.6, 0.6)
        glEnd()
        glfw.swap_buffers(window)
    glfw.make_context_current(None)


thread = threading.Thread(target=render)
thread.start()
while thread.is_alive():
    glfw.wait_events_timeout(0.01)
thread.join()
glfw.terminate()
