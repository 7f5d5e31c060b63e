"""GLUT solids, two lights, keyboard/special keys, a timer and the elapsed-time clock.

A row of freeglut solids (teapot, icosahedron, cone, dodecahedron) lit by two coloured
lights. 'r' stops the rotation, the UP / DOWN special keys move the camera, '+' zooms in; a
timer counts ticks that tint the background; the idle callback reads
glutGet(GLUT_ELAPSED_TIME) and glutGet(GLUT_WINDOW_WIDTH / HEIGHT).
"""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

rotate = True
angle = 0.0
camera_y = 0.5
distance = 8.0
ticks = 0


def init():
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 0.85, 0.7, 1.0))
    glLightfv(GL_LIGHT0, GL_POSITION, (3.0, 4.0, 5.0, 0.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.3, 0.4, 0.9, 1.0))
    glLightfv(GL_LIGHT1, GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-4.0, 1.0, 2.0, 1.0))
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.05)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h or 1), 1.0, 40.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    shade = min(ticks, 10) / 40.0
    glClearColor(0.1 + shade, 0.1, 0.12, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, camera_y, distance, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    solids = [lambda: glutSolidTeapot(0.6), glutSolidIcosahedron,
              lambda: glutSolidCone(0.6, 1.2, 16, 4), lambda: glutSolidDodecahedron()]
    for i, draw in enumerate(solids):
        glPushMatrix()
        glTranslatef(-2.4 + 1.6 * i, 0.0, 0.0)
        glRotatef(angle * (1 + 0.3 * i), 0.3, 1.0, 0.0)
        if i == 3:
            glScalef(0.45, 0.45, 0.45)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.4 + 0.15 * i, 0.7 - 0.1 * i, 0.5, 1.0))
        draw()
        glPopMatrix()
    glutSwapBuffers()


def idle():
    global angle
    if rotate:
        angle = 0.09 * glutGet(GLUT_ELAPSED_TIME)
    if glutGet(GLUT_WINDOW_WIDTH) <= 0 or glutGet(GLUT_WINDOW_HEIGHT) <= 0:
        raise RuntimeError("the window has no size")
    glutPostRedisplay()


def timer(value):
    global ticks
    ticks = value
    glutTimerFunc(100, timer, value + 1)


def keyboard(key, x, y):
    global rotate, distance
    if key == b"r":
        rotate = not rotate
    elif key == b"+":
        distance -= 1.0
    elif key == b"\x1b":
        sys.exit(0)


def special(key, x, y):
    global camera_y
    if key == GLUT_KEY_UP:
        camera_y += 1.0
    elif key == GLUT_KEY_DOWN:
        camera_y -= 1.0


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"solids, keys and a timer")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutIdleFunc(idle)
    glutKeyboardFunc(keyboard)
    glutSpecialFunc(special)
    glutTimerFunc(100, timer, 1)
    glutMainLoop()


if __name__ == "__main__":
    main()
