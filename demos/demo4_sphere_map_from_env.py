"""Demo 4: a sphere map built from an environment texel by texel, applied with GL_SPHERE_MAP.

Each texel (s, t) of the sphere map is a point of the image of a mirror ball: x = 2s - 1,
y = 2t - 1, z = sqrt(1 - x^2 - y^2), whose reflection direction r = 2z(x, y, z) - (0, 0, 1)
(eye space, turned to world space for the camera) looks the environment up. The map is then
applied with glTexGeni(GL_S/GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP). Seen from far away
(orthographic view) a mirror sphere shows its own sphere map texel for texel: that is the
check the test makes, plus a perspective teapot for the gallery.

    python demos/demo4_sphere_map_from_env.py
"""
import numpy as np

from common import *  # noqa: F401,F403
from glenv.glut import glutSolidSphere, glutSolidTeapot

EYE = (0.0, 1.2, 5.0)


def build(size):
    """(sphere map, eye->world) for the gallery camera."""
    eye_to_world = render.look_at(EYE, (0, 0, 0), (0, 1, 0))[:3, :3].T
    return sphere_map(studio, size, eye_to_world), eye_to_world


def apply_sphere_map(image):
    texture_2d(image, wrap=GL_CLAMP_TO_EDGE)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_2D)


def distant_sphere(image, size, slices=96, texgen="vertex"):
    """A unit mirror sphere 1000 units away under an orthographic view: every eye vector is
    (0, 0, -1) to 1e-3, the sphere-map formula's own assumption."""
    def draw():
        glEnable(GL_DEPTH_TEST)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(-1.0, 1.0, -1.0, 1.0, 998.0, 1002.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glTranslatef(0.0, 0.0, -1000.0)
        apply_sphere_map(image)
        glutSolidSphere(1.0, slices, slices)
    return frame(size, size, draw, texgen=texgen)


def teapot(image, width, height):
    def draw():
        start_view(width, height)
        look(EYE)
        apply_sphere_map(image)
        glutSolidTeapot(1.2)
    return frame(width, height, draw)


def make(size=256, width=360, height=280):
    image, _ = build(size)
    return {"sphere_map": image, "ball": distant_sphere(image, size), "teapot": teapot(image, width, height)}


def main():
    images = make()
    h = images["teapot"].shape[0]
    from PIL import Image

    square = lambda im: np.asarray(Image.fromarray(to_uint8(im)[..., :3]).resize((h, h), Image.BILINEAR))
    path = save(panels([square(images["sphere_map"][::-1]), square(images["ball"]), images["teapot"]],
                       ["sphere map, texel by texel", "mirror ball (orthographic)", "GL_SPHERE_MAP teapot"]),
                "demo4_sphere_map_from_env")
    print(path)


if __name__ == "__main__":
    main()
