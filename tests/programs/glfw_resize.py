"""GLFW: the program resizes its own window when 'r' is typed; the framebuffer-size callback
sets the viewport, and a texture made before the resize is still there after it."""
import glfw
from OpenGL.GL import *


def on_key(window, key, scancode, action, mods):
    if key == glfw.KEY_R and action == glfw.PRESS:
        glfw.set_window_size(window, 96, 64)


def on_framebuffer(window, width, height):
    glViewport(0, 0, width, height)


glfw.init()
window = glfw.create_window(64, 48, "resize", None, None)
glfw.make_context_current(window)
glfw.set_key_callback(window, on_key)
glfw.set_framebuffer_size_callback(window, on_framebuffer)
texture = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, texture)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
checker = bytes(v for i in range(16) for v in ((255, 200, 0) if (i + i // 4) % 2 else (20, 40, 160)))
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker)
glEnable(GL_TEXTURE_2D)
while not glfw.window_should_close(window):
    glfw.poll_events()
    glClearColor(0.2, 0.2, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_QUADS)
    for u, v in ((0, 0), (1, 0), (1, 1), (0, 1)):
        glTexCoord2f(u, v)
        glVertex2f(1.4 * u - 0.7, 1.4 * v - 0.7)
    glEnd()
    glfw.swap_buffers(window)
glfw.terminate()
