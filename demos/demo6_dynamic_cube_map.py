"""Demo 6: a dynamic cube map captured from a rendered scene, reflected by a mirror sphere.

Every frame the scene around the sphere (a checker floor and four coloured cubes orbiting
it) is rendered six times from the sphere's centre, with a 90-degree frustum per cube face
(glenv.envmap.cube_view_matrices: the GL capture axes), into the corner of the framebuffer;
glCopyTexImage2D copies each view into its face of the cube map. Then the frame is drawn
from the camera with the sphere under GL_REFLECTION_MAP and the inverse view rotation in the
texture matrix. The cubes move from frame to frame and their reflections follow.

    python demos/demo6_dynamic_cube_map.py        # a short sequence, docs/gallery/demo6_*.png
"""
import math

import numpy as np

from common import *  # noqa: F401,F403
from glenv.envmap import cube_view_matrices, perspective_90
from glenv.glut import glutSolidCube, glutSolidSphere

EYE = (0.0, 2.4, 7.5)
FOV = 34.0
ORBIT = 2.4
CUBE_COLORS = [(0.95, 0.15, 0.1), (0.15, 0.8, 0.2), (0.2, 0.35, 0.95), (0.95, 0.85, 0.15)]


def cube_positions(phase):
    """World positions of the four cubes at animation phase (radians)."""
    return [np.array([ORBIT * math.sin(phase + k * math.pi / 2), 0.0, ORBIT * math.cos(phase + k * math.pi / 2)])
            for k in range(4)]


def draw_surroundings(phase):
    """Everything but the mirror: lit cubes and an unlit checker floor."""
    glDisable(GL_TEXTURE_CUBE_MAP)
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_GEN_T)
    glDisable(GL_TEXTURE_GEN_R)
    glDisable(GL_LIGHTING)
    glBegin(GL_QUADS)
    for i in range(-8, 8):
        for j in range(-8, 8):
            glColor3f(*((0.85, 0.82, 0.75) if (i + j) % 2 else (0.25, 0.27, 0.32)))
            for di, dj in ((0, 0), (0, 1), (1, 1), (1, 0)):
                glVertex3f(2.0 * (i + di), -1.2, 2.0 * (j + dj))
    glEnd()
    s = 16.0  # a sky box, unlit: deep blue overhead, pale at the horizon
    glBegin(GL_QUADS)
    for axis in range(3):
        for sign in (-1.0, 1.0):
            if axis == 1 and sign < 0:
                continue
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = sign * s, a * s, b * s
                top = p[1] > 0
                glColor3f(*((0.12, 0.25, 0.6) if top else (0.85, 0.88, 0.95)))
                glVertex3f(p[0], max(p[1], -1.2), p[2])
    glEnd()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.3, 1.0, 0.5, 0.0))
    for position, color in zip(cube_positions(phase), CUBE_COLORS):
        glPushMatrix()
        glTranslatef(*position)
        glRotatef(math.degrees(phase) * 2, 0.0, 1.0, 0.0)
        glColor3f(*color)
        glutSolidCube(0.7)
        glPopMatrix()
    glDisable(GL_COLOR_MATERIAL)
    glDisable(GL_LIGHTING)


def capture(cube_texture, face_size, phase):
    """Six views from the origin into the framebuffer corner, copied into the cube faces."""
    glViewport(0, 0, face_size, face_size)
    glMatrixMode(GL_PROJECTION)
    glLoadMatrixf((GLfloat * 16)(*perspective_90(0.1, 100.0).T.ravel()))
    glMatrixMode(GL_MODELVIEW)
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_texture)
    for face, view in enumerate(cube_view_matrices((0.0, 0.0, 0.0))):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glLoadMatrixf((GLfloat * 16)(*view.T.ravel()))
        draw_surroundings(phase)
        glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGB, 0, 0, face_size, face_size, 0)


def draw_frame(width, height, phase, face_size):
    glEnable(GL_DEPTH_TEST)
    cube_texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_texture)
    for pname, value in ((GL_TEXTURE_MIN_FILTER, GL_LINEAR), (GL_TEXTURE_MAG_FILTER, GL_LINEAR),
                         (GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE), (GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)):
        glTexParameteri(GL_TEXTURE_CUBE_MAP, pname, value)
    capture(cube_texture, face_size, phase)
    glViewport(0, 0, width, height)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(FOV, width / height, 0.5, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    eye_to_world = look(EYE)
    draw_surroundings(phase)
    m = np.identity(4)
    m[:3, :3] = eye_to_world
    glMatrixMode(GL_TEXTURE)
    glLoadMatrixf((GLfloat * 16)(*m.T.ravel()))
    glMatrixMode(GL_MODELVIEW)
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_texture)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    for coord in (GL_S, GL_T, GL_R):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_GEN_R)
    glEnable(GL_TEXTURE_CUBE_MAP)
    glutSolidSphere(1.0, 64, 48)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)


def make(width=320, height=240, frames=4, face_size=64):
    """The sequence: `frames` frames, the cubes a quarter of their orbit further each time
    over the whole sequence (a full orbit)."""
    phases = [2 * math.pi * k / frames / 4 + 0.3 for k in range(frames)]
    out = []
    for phase in phases:
        out.append(frame(width, height, lambda: draw_frame(width, height, phase, face_size), texgen="fragment"))
    return {"frames": out, "phases": phases}


def reflection_pixel(target, width, height):
    """The pixel (row, col) where the mirror sphere reflects the direction of `target` (a
    world point) as a centre-captured cube map sees it: the sphere point whose normal halves
    the angle between that direction and the direction to the eye."""
    d = np.asarray(target, np.float64)
    d /= np.linalg.norm(d)
    n = d
    for _ in range(50):
        v = np.asarray(EYE) - n
        n = d + v / np.linalg.norm(v)
        n /= np.linalg.norm(n)
    view = render.look_at(EYE, (0, 0, 0), (0, 1, 0))
    proj = render.perspective(FOV, width / height, 0.5, 100.0)
    clip = proj @ view @ np.append(n, 1.0)
    x, y = clip[:2] / clip[3]
    return int((1 - y) / 2 * height), int((x + 1) / 2 * width)


def main():
    result = make(320, 240, frames=4, face_size=128)
    labels = [f"frame {k}" for k in range(len(result["frames"]))]
    path = save(panels(result["frames"], labels, columns=2), "demo6_dynamic_cube_map")
    print(path)


if __name__ == "__main__":
    main()
