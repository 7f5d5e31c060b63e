"""Prints (one JSON line) what glutGet, glutDeviceGet, glutLayerGet and glGetIntegerv's
buffer sizes answer for a window of
display mode `glut_queries.py [depth] [stencil] [alpha] [accum] [single]`."""
import json
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

words = set(sys.argv[1:])
mode = GLUT_RGB | (GLUT_SINGLE if "single" in words else GLUT_DOUBLE)
for word, bit in (("depth", GLUT_DEPTH), ("stencil", GLUT_STENCIL), ("alpha", GLUT_ALPHA), ("accum", GLUT_ACCUM)):
    if word in words:
        mode |= bit
GETS = ["GLUT_WINDOW_WIDTH", "GLUT_WINDOW_HEIGHT", "GLUT_WINDOW_DOUBLEBUFFER", "GLUT_WINDOW_RGBA",
        "GLUT_WINDOW_DEPTH_SIZE", "GLUT_WINDOW_STENCIL_SIZE", "GLUT_WINDOW_RED_SIZE", "GLUT_WINDOW_ALPHA_SIZE",
        "GLUT_WINDOW_BUFFER_SIZE", "GLUT_WINDOW_ACCUM_RED_SIZE", "GLUT_WINDOW_ACCUM_ALPHA_SIZE",
        "GLUT_WINDOW_NUM_SAMPLES", "GLUT_WINDOW_STEREO", "GLUT_WINDOW_COLORMAP_SIZE", "GLUT_WINDOW_PARENT",
        "GLUT_WINDOW_NUM_CHILDREN", "GLUT_WINDOW_CURSOR", "GLUT_INIT_DISPLAY_MODE", "GLUT_SCREEN_WIDTH",
        "GLUT_SCREEN_HEIGHT", "GLUT_SCREEN_WIDTH_MM", "GLUT_DISPLAY_MODE_POSSIBLE", "GLUT_INIT_STATE"]
DEVICE = ["GLUT_HAS_KEYBOARD", "GLUT_HAS_MOUSE", "GLUT_HAS_SPACEBALL", "GLUT_HAS_JOYSTICK", "GLUT_HAS_TABLET",
          "GLUT_DEVICE_IGNORE_KEY_REPEAT", "GLUT_DEVICE_KEY_REPEAT"]
GL_BITS = ["GL_RED_BITS", "GL_ALPHA_BITS", "GL_DEPTH_BITS", "GL_STENCIL_BITS", "GL_DOUBLEBUFFER"]
LAYER = ["GLUT_OVERLAY_POSSIBLE", "GLUT_LAYER_IN_USE", "GLUT_HAS_OVERLAY", "GLUT_NORMAL_DAMAGED"]


def display():
    answers = {name: glutGet(globals()[name]) for name in GETS}
    answers.update({name: glutDeviceGet(globals()[name]) for name in DEVICE})
    answers.update({name: glutLayerGet(globals()[name]) for name in LAYER})
    answers.update({name: int(glGetIntegerv(globals()[name])) for name in GL_BITS})
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()
    print(json.dumps(answers, sort_keys=True))


glutInit(sys.argv)
glutInitDisplayMode(mode)
glutInitWindowSize(64, 48)
glutCreateWindow(b"queries")
glutDisplayFunc(display)
glutMainLoop()
