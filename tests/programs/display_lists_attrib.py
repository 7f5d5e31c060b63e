"""Display lists and glPushAttrib: a lit 'molecule' compiled once, drawn several times.

The molecule (gluSphere atoms, gluCylinder bonds, a glutSolidCube core) is compiled into a
display list with its own materials; the program draws it three times with different
transforms, and draws highlighted copies inside glPushAttrib(GL_LIGHTING_BIT |
GL_CURRENT_BIT | GL_ENABLE_BIT | GL_POLYGON_BIT) blocks that change materials, enable
colour material and flat shading, and pop back. A timer advances the rotation; the 'l' key
toggles a second light, 'f' toggles flat shading.
"""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

molecule = 0
spin = 0.0
second_light = False
flat = False


def build_molecule():
    quadric = gluNewQuadric()
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.2, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    gluSphere(quadric, 0.45, 20, 14)
    for dx in (-1.0, 1.0):
        glPushMatrix()
        glTranslatef(dx, 0.0, 0.0)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))
        gluSphere(quadric, 0.3, 16, 12)
        glPopMatrix()
    glPushMatrix()
    glRotatef(90.0, 0.0, 1.0, 0.0)
    glTranslatef(0.0, 0.0, -1.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
    gluCylinder(quadric, 0.08, 0.08, 2.0, 12, 1)
    glPopMatrix()
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.8, 0.2, 1.0))
    glutSolidCube(0.25)
    glEndList()
    return name


def init():
    global molecule
    glClearColor(0.95, 0.95, 0.92, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.3, 0.5, 0.3, 1.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-3.0, -1.0, 1.0, 0.0))
    molecule = build_molecule()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-3.2 * w / float(h or 1), 3.2 * w / float(h or 1), -3.2, 3.2, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(20.0, 1.0, 0.0, 0.0)
    if second_light:
        glEnable(GL_LIGHT1)
    else:
        glDisable(GL_LIGHT1)
    glShadeModel(GL_FLAT if flat else GL_SMOOTH)
    for i, y in enumerate((1.6, 0.0, -1.6)):
        glPushMatrix()
        glTranslatef(-1.4, y, 0.0)
        glRotatef(spin + 40.0 * i, 0.0, 1.0, 0.0)
        glCallList(molecule)
        glPopMatrix()
    glPushAttrib(GL_LIGHTING_BIT | GL_CURRENT_BIT | GL_ENABLE_BIT | GL_POLYGON_BIT)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glShadeModel(GL_FLAT)
    glColor3f(0.2, 0.8, 0.4)
    glPushMatrix()
    glTranslatef(1.6, 0.8, 0.0)
    glRotatef(-spin, 0.0, 0.0, 1.0)
    glutSolidTorus(0.2, 0.7, 10, 18)
    glPopMatrix()
    glPushAttrib(GL_ENABLE_BIT)
    glDisable(GL_LIGHTING)
    glColor3f(0.1, 0.1, 0.1)
    glPushMatrix()
    glTranslatef(1.6, -1.2, 0.0)
    glRotatef(spin, 1.0, 1.0, 0.0)
    glutWireCube(1.0)
    glPopMatrix()
    glPopAttrib()
    glPopAttrib()
    # after the pops: lighting on, smooth shading, no colour material again
    glPushMatrix()
    glTranslatef(1.6, -1.2, 0.0)
    glutSolidSphere(0.3, 16, 12)
    glPopMatrix()
    glutSwapBuffers()


def timer(value):
    global spin
    spin += 15.0
    glutPostRedisplay()
    glutTimerFunc(50, timer, value + 1)


def keyboard(key, x, y):
    global second_light, flat
    if key == b"l":
        second_light = not second_light
    elif key == b"f":
        flat = not flat
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"display lists and glPushAttrib")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutTimerFunc(50, timer, 0)
    glutMainLoop()


if __name__ == "__main__":
    main()
