"""Demo 1: texture mapping versus environment mapping on the same object, side by side.

Left: a texture glued to the surface (freeglut's teapot texture coordinates, GL_MODULATE with
lighting). Right: the same teapot environment-mapped (GL_SPHERE_MAP texgen, a sphere map of
the built-in studio built for this camera). A texture moves with the surface; the reflection
depends only on the normal and the view: spin a sphere about its centre and the
environment-mapped image does not change at all, while the textured one does.

    python demos/demo1_texture_vs_envmap.py      # writes docs/gallery/demo1_texture_vs_envmap.png
"""
import numpy as np

from common import *  # noqa: F401,F403
from glenv.glut import glutSolidSphere, glutSolidTeapot

EYE = (0.0, 1.6, 5.0)


def checker_texture(n=128, squares=8):
    i, j = np.meshgrid(np.arange(n), np.arange(n))
    check = ((i * squares // n + j * squares // n) % 2)[..., None]
    warm, cool = np.array([0.95, 0.75, 0.35]), np.array([0.25, 0.35, 0.65])
    return np.where(check > 0, warm, cool)


def draw_object(obj, spin):
    glPushMatrix()
    glRotatef(spin, 0.0, 1.0, 0.0)
    if obj == "teapot":
        glutSolidTeapot(1.2)
    else:
        glutSolidSphere(1.4, 64, 48)
    glPopMatrix()


def view(width, height):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / height, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    return look(EYE)


def textured(width, height, obj="teapot", spin=0.0):
    def draw():
        glClearColor(0.12, 0.12, 0.14, 1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glEnable(GL_DEPTH_TEST)
        view(width, height)
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
        if obj != "teapot":  # glutSolidSphere has no texture coordinates: generate them
            glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
            glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
            glTexGenfv(GL_S, GL_OBJECT_PLANE, (0.5, 0.0, 0.2, 0.5))
            glTexGenfv(GL_T, GL_OBJECT_PLANE, (0.0, 0.5, 0.0, 0.5))
            glEnable(GL_TEXTURE_GEN_S)
            glEnable(GL_TEXTURE_GEN_T)
        texture_2d(checker_texture())
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
        glEnable(GL_TEXTURE_2D)
        draw_object(obj, spin)
    return frame(width, height, draw)


def environment_mapped(width, height, obj="teapot", spin=0.0, size=256):
    def draw():
        glClearColor(0.12, 0.12, 0.14, 1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glEnable(GL_DEPTH_TEST)
        eye_to_world = view(width, height)
        texture_2d(sphere_map(studio, size, eye_to_world), wrap=GL_CLAMP_TO_EDGE)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
        glEnable(GL_TEXTURE_GEN_S)
        glEnable(GL_TEXTURE_GEN_T)
        glEnable(GL_TEXTURE_2D)
        draw_object(obj, spin)
    return frame(width, height, draw)


def make(width=360, height=280, obj="teapot", spin=0.0):
    return {"texture": textured(width, height, obj, spin), "environment": environment_mapped(width, height, obj, spin)}


def main():
    images = make()
    path = save(panels([images["texture"], images["environment"]],
                       ["texture mapping", "environment mapping (GL_SPHERE_MAP)"]), "demo1_texture_vs_envmap")
    print(path)


if __name__ == "__main__":
    main()
