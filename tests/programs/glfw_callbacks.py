"""GLFW (snake_case): key, char, mouse-button, cursor, scroll and framebuffer-size callbacks
steer what is drawn; the rotation follows glfw.get_time(); the background is random (seeded
by glenv run, and by the reference the same way)."""
import random

import glfw
from OpenGL.GL import *

state = {"color": 0, "angle": 0.0, "clicks": [], "zoom": 1.0, "text": ""}
COLORS = [(1.0, 0.3, 0.2), (0.2, 0.9, 0.3), (0.3, 0.4, 1.0)]


def on_key(window, key, scancode, action, mods):
    if action == glfw.PRESS and key == glfw.KEY_C:
        state["color"] = (state["color"] + 1) % len(COLORS)
    if action == glfw.PRESS and key == glfw.KEY_RIGHT:
        state["angle"] += 30.0
    if action == glfw.PRESS and key == glfw.KEY_ESCAPE:
        glfw.set_window_should_close(window, True)


def on_char(window, codepoint):
    state["text"] += chr(codepoint)


def on_button(window, button, action, mods):
    if button == glfw.MOUSE_BUTTON_LEFT and action == glfw.PRESS:
        state["clicks"].append(glfw.get_cursor_pos(window))


def on_scroll(window, dx, dy):
    state["zoom"] *= 1.25 ** dy


def on_resize(window, width, height):
    glViewport(0, 0, width, height)


def main():
    if not glfw.init():
        raise SystemExit("glfw.init failed")
    glfw.window_hint(glfw.DEPTH_BITS, 24)
    window = glfw.create_window(160, 120, "callbacks", None, None)
    glfw.make_context_current(window)
    glfw.swap_interval(1)
    glfw.set_key_callback(window, on_key)
    glfw.set_char_callback(window, on_char)
    glfw.set_mouse_button_callback(window, on_button)
    glfw.set_scroll_callback(window, on_scroll)
    glfw.set_framebuffer_size_callback(window, on_resize)
    width, height = glfw.get_framebuffer_size(window)
    glViewport(0, 0, width, height)
    glEnable(GL_DEPTH_TEST)
    background = [0.3 * random.random() for _ in range(3)]
    while not glfw.window_should_close(window):
        glfw.poll_events()
        width, height = glfw.get_window_size(window)
        glClearColor(*background, 1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(-1.5, 1.5, -1.2, 1.2, -2, 2)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glPushMatrix()
        glRotatef(state["angle"] + 90.0 * glfw.get_time(), 0, 0, 1)
        glScalef(state["zoom"], state["zoom"], 1)
        glBegin(GL_TRIANGLES)
        glColor3f(*COLORS[state["color"]])
        glVertex3f(-0.8, -0.6, 0)
        glColor3f(1, 1, 1)
        glVertex3f(0.8, -0.6, 0)
        glColor3f(*COLORS[(state["color"] + 1) % 3])
        glVertex3f(0.0, 0.8, 0)
        glEnd()
        glPopMatrix()
        # a square where each click was, in window pixels (y down)
        glColor3f(1.0, 1.0, 0.0)
        for x, y in state["clicks"]:
            px, py = x / width * 3.0 - 1.5, 1.2 - y / height * 2.4
            glRectf(px - 0.1, py - 0.1, px + 0.1, py + 0.1)
        # one bar per typed character
        for i, ch in enumerate(state["text"]):
            glColor3f((ord(ch) % 7) / 7.0, 0.5, 1.0)
            glRectf(-1.4 + 0.12 * i, 1.0, -1.32 + 0.12 * i, 1.15)
        glfw.swap_buffers(window)
    glfw.terminate()


main()
