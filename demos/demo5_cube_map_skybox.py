"""Demo 5: a cube map from six images, applied with GL_REFLECTION_MAP, inside a skybox.

The built-in studio is written out as six face images (posx.png ... negz.png), read back as a
cube map with glenv.envmap.load(folder), uploaded face by face with
glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, ...), and used twice: the skybox (a cube
whose texture coordinates are its corners, glTexCoord3f) and a GL_REFLECTION_MAP teapot or
sphere. The camera orbits, so the texture matrix holds the inverse view rotation (camera
compensation), which keeps the reflection in world space, matching the sky.

    python demos/demo5_cube_map_skybox.py
"""
import tempfile
from pathlib import Path

import numpy as np

from common import *  # noqa: F401,F403
from glenv.glut import glutSolidSphere, glutSolidTeapot

EYE = (2.2, 1.0, 4.2)
FOV = 50.0


def write_faces(folder, size):
    """Six PNG files of the studio, GL face order, named posx.png, negx.png, ..."""
    from glenv.envmap import EnvMap

    env = EnvMap.from_function(studio, "cube", size)
    return env.save(Path(folder) / "{face}.png", layout="faces")


def load_faces(folder):
    from glenv.envmap import load

    env = load(folder)
    return env.data[..., :3]


def skybox(size=20.0):
    glBegin(GL_QUADS)
    for axis in range(3):
        for sign in (-1.0, 1.0):
            corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
            for a, b in corners if sign > 0 else corners[::-1]:
                p = [0.0, 0.0, 0.0]
                p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = sign, float(a), float(b)
                glTexCoord3f(*p)
                glVertex3f(size * p[0], size * p[1], size * p[2])
    glEnd()


def draw_scene(faces, width, height, obj):
    def draw():
        glEnable(GL_DEPTH_TEST)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(FOV, width / height, 0.5, 100.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        eye_to_world = look(EYE)
        texture_cube(faces)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
        glEnable(GL_TEXTURE_CUBE_MAP)
        glPushMatrix()
        glTranslatef(*EYE)  # the sky is centred on the eye: it is infinitely far away
        glDepthMask(GL_FALSE)
        skybox()
        glDepthMask(GL_TRUE)
        glPopMatrix()
        # camera compensation: the texture matrix turns eye-space reflections to world space
        m = np.identity(4)
        m[:3, :3] = eye_to_world
        glMatrixMode(GL_TEXTURE)
        glLoadMatrixf((GLfloat * 16)(*m.T.ravel()))
        glMatrixMode(GL_MODELVIEW)
        for coord in (GL_S, GL_T, GL_R):
            glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
        glEnable(GL_TEXTURE_GEN_S)
        glEnable(GL_TEXTURE_GEN_T)
        glEnable(GL_TEXTURE_GEN_R)
        if obj == "teapot":
            glutSolidTeapot(1.0)
        else:
            glutSolidSphere(1.0, 96, 64)
    return frame(width, height, draw, texgen="fragment")


def make(width=360, height=280, face_size=128, obj="teapot"):
    with tempfile.TemporaryDirectory() as folder:
        files = write_faces(folder, face_size)
        faces = load_faces(folder)
    return {"faces": faces, "files": [Path(f).name for f in files], "frame": draw_scene(faces, width, height, obj)}


def main():
    images = make(480, 360, 256)
    path = save(label(images["frame"], "cube map from six images + skybox (GL_REFLECTION_MAP)"),
                "demo5_cube_map_skybox")
    print(path)


if __name__ == "__main__":
    main()
