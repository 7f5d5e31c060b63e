"""A model viewer driven by the mouse and a menu: a left drag rotates the model (motion
callback), the wheel zooms (glutMouseWheelFunc), passive motion moves a marker; a menu with
a sub-menu, attached to the right button, picks the model, its colour and wireframe; entry
and visibility callbacks tint the background."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

state = {"spin_x": 20.0, "spin_y": 30.0, "drag": None, "zoom": 6.0, "model": 0, "wire": False,
         "colour": (0.8, 0.5, 0.2), "marker": (0, 0), "entered": False, "visible": False, "menu_used": 0}
COLOURS = {10: (0.8, 0.5, 0.2), 11: (0.2, 0.6, 0.9), 12: (0.4, 0.9, 0.3)}


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(35.0, w / float(h or 1), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    tint = 0.15 if state["entered"] else 0.0
    glClearColor(0.05 + tint, 0.05, 0.1 if state["visible"] else 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLoadIdentity()
    gluLookAt(0, 0, state["zoom"], 0, 0, 0, 0, 1, 0)
    glRotatef(state["spin_x"], 1, 0, 0)
    glRotatef(state["spin_y"], 0, 1, 0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, state["colour"] + (1.0,))
    solid = [glutSolidTeapot, glutSolidTorus, glutSolidCube][state["model"]]
    wire = [glutWireTeapot, glutWireTorus, glutWireCube][state["model"]]
    args = [(1.0,), (0.3, 0.9, 12, 24), (1.4,)][state["model"]]
    (wire if state["wire"] else solid)(*args)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    # the passive-motion marker, in window pixels (GLUT's y runs down)
    w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    glOrtho(0, w, h, 0, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1.0, 1.0, 0.0)
    x, y = state["marker"]
    glRectf(x - 3, y - 3, x + 3, y + 3)
    glColor3f(0.0, 1.0, 1.0)
    glRectf(2, 2, 2 + 4 * state["menu_used"], 6)
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glutSwapBuffers()


def mouse(button, button_state, x, y):
    if button == GLUT_LEFT_BUTTON:
        state["drag"] = (x, y) if button_state == GLUT_DOWN else None


def motion(x, y):
    if state["drag"] is not None:
        x0, y0 = state["drag"]
        state["spin_y"] += (x - x0) * 0.8
        state["spin_x"] += (y - y0) * 0.8
        state["drag"] = (x, y)


def passive(x, y):
    state["marker"] = (x, y)


def wheel(number, direction, x, y):
    state["zoom"] -= 0.5 * direction


def entry(how):
    state["entered"] = how == GLUT_ENTERED


def visibility(how):
    state["visible"] = how == GLUT_VISIBLE


def model_menu(value):
    state["model"] = value
    state["menu_used"] += 1


def main_menu(value):
    state["menu_used"] += 1
    if value in COLOURS:
        state["colour"] = COLOURS[value]
    elif value == 20:
        state["wire"] = not state["wire"]
        glutSetMenu(top)
        glutChangeToMenuEntry(3, "Solid" if state["wire"] else "Wireframe", 20)
    elif value == 99:
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"mouse and menu viewer")
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutPassiveMotionFunc(passive)
glutMouseWheelFunc(wheel)
glutEntryFunc(entry)
glutVisibilityFunc(visibility)
models = glutCreateMenu(model_menu)
glutAddMenuEntry("Teapot", 0)
glutAddMenuEntry("Torus", 1)
glutAddMenuEntry("Cube", 2)
top = glutCreateMenu(main_menu)
glutAddSubMenu("Model", models)
glutAddMenuEntry("Blue", 11)
glutAddMenuEntry("Wireframe", 20)
glutAddMenuEntry("Green", 12)
glutAddMenuEntry("Quit", 99)
glutRemoveMenuItem(5)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutMainLoop()
