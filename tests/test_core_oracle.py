"""Differential scenes: the same PyOpenGL program on Mesa's fixed-function pipeline and on glenv.

Each scene is the body of draw() (PRELUDE's helpers in scope); the frames must agree within
the issue's tolerance (RMS <= 2 levels, <= 0.5% of pixels off by more than 8 levels) at
192x160. Scenes are compact on purpose: one idea each, parametrized where they only differ
in an enum.
"""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O

W, H = 192, 160


pytestmark = pytest.mark.usefixtures("needs_oracle")


PRELUDE = '''
import math
import numpy as np
from OpenGL.GL import *

def perspective(fovy=40.0, near=1.0, far=20.0):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    top = near * math.tan(math.radians(fovy) / 2)
    aspect = WIDTH / HEIGHT
    glFrustum(-top * aspect, top * aspect, -top, top, near, far)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)

def flat2d():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.2, 1.2, -1.0, 1.0, -2.0, 2.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

def sphere(radius=1.0, slices=24, stacks=16, normal_scale=1.0, colored=False):
    """A lat-long sphere of QUAD_STRIPs with normals (optionally scaled) and colours."""
    for j in range(stacks):
        t0, t1 = math.pi * j / stacks - math.pi / 2, math.pi * (j + 1) / stacks - math.pi / 2
        glBegin(GL_QUAD_STRIP)
        for i in range(slices + 1):
            p = 2 * math.pi * i / slices
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                if colored:
                    glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 + 0.5 * z)
                glNormal3f(x * normal_scale, y * normal_scale, z * normal_scale)
                glVertex3f(radius * x, radius * y, radius * z)
        glEnd()

def grid(n=8, z=0.0):
    """An n x n grid of QUADS over [-1, 1]^2 facing +z, with a normal each."""
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    for i in range(n):
        for j in range(n):
            x0, y0 = -1 + 2 * i / n, -1 + 2 * j / n
            x1, y1 = x0 + 2 / n, y0 + 2 / n
            glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z)
    glEnd()

def rgb_quad(x0, y0, x1, y1, z=0.0, alpha=1.0):
    glBegin(GL_QUADS)
    glColor4f(1, 0, 0, alpha); glVertex3f(x0, y0, z)
    glColor4f(0, 1, 0, alpha); glVertex3f(x1, y0, z)
    glColor4f(0, 0, 1, alpha); glVertex3f(x1, y1, z)
    glColor4f(1, 1, 0, alpha); glVertex3f(x0, y1, z)
    glEnd()

def light_on(index=0, position=(2.0, 3.0, 4.0, 1.0), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1)):
    glEnable(GL_LIGHTING)
    light = GL_LIGHT0 + index
    glEnable(light)
    glLightfv(light, GL_POSITION, position)
    glLightfv(light, GL_DIFFUSE, diffuse)
    glLightfv(light, GL_SPECULAR, specular)
'''


def program(body):
    return PRELUDE + "\n\ndef draw():\n" + textwrap.indent(textwrap.dedent(body), "    ")


def check(body, name, **tolerances):
    comparison = O.compare_programs(program(body), W, H, **tolerances)
    stats = comparison.assert_close(name=f"core-{name}")
    # a scene that draws nothing proves nothing: Mesa's frame must not be all clear colour
    assert comparison.oracle.frame[..., :3].any(), f"{name}: Mesa drew nothing"
    assert_records_equal(comparison)
    return stats


def assert_records_equal(comparison):
    """What the program record()ed (glGet results) is the same on both sides."""
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert list(ours) == list(mesa)
    for key, expected in mesa.items():
        np.testing.assert_allclose(np.asarray(ours[key], dtype=np.float64), np.asarray(expected, dtype=np.float64),
                                   rtol=1e-6, atol=1e-6, err_msg=key)


# -- primitives, smooth and flat (provoking vertex per primitive) ----------------------------
# Vertex lists chosen so every primitive mode covers pixels; colours differ per vertex.
PRIMITIVE_VERTICES = {
    "GL_POINTS": [(-0.9 + 0.2 * i, 0.6 * math_sign, 0) for i in range(10) for math_sign in (-1, 1)],
    "GL_LINES": [(-1, -0.8, 0), (1, 0.7, 0), (-1, 0.5, 0), (0.9, -0.9, 0), (0, -1, 0), (0.1, 1, 0)],
    "GL_LINE_STRIP": [(-1, -0.8, 0), (-0.5, 0.8, 0), (0, -0.8, 0), (0.5, 0.8, 0), (1, -0.8, 0)],
    "GL_LINE_LOOP": [(-0.9, -0.8, 0), (0.9, -0.8, 0), (0.8, 0.8, 0), (-0.7, 0.6, 0)],
    "GL_TRIANGLES": [(-1, -1, 0), (0, -1, 0), (-0.5, 0.9, 0), (0, 0.9, 0), (1, 0.9, 0), (0.6, -0.9, 0)],
    "GL_TRIANGLE_STRIP": [(-1, -0.8, 0), (-1, 0.8, 0), (-0.3, -0.8, 0), (-0.2, 0.9, 0), (0.4, -0.9, 0),
                          (0.5, 0.8, 0), (1, -0.7, 0)],
    "GL_TRIANGLE_FAN": [(0, 0, 0), (1, 0, 0), (0.7, 0.8, 0), (-0.2, 0.9, 0), (-0.9, 0.3, 0),
                        (-0.8, -0.6, 0), (0.1, -0.9, 0)],
    "GL_QUADS": [(-1, -0.9, 0), (-0.1, -0.8, 0), (-0.2, 0.7, 0), (-0.9, 0.9, 0),
                 (0.1, -0.9, 0), (1, -0.7, 0), (0.9, 0.9, 0), (0.2, 0.6, 0)],
    "GL_QUAD_STRIP": [(-1, -0.8, 0), (-1, 0.8, 0), (-0.3, -0.9, 0), (-0.4, 0.7, 0), (0.3, -0.7, 0),
                      (0.4, 0.9, 0), (1, -0.8, 0), (1, 0.8, 0)],
    "GL_POLYGON": [(0.1, -0.9, 0), (0.9, -0.4, 0), (1, 0.5, 0), (0.3, 0.95, 0), (-0.6, 0.8, 0),
                   (-1, 0.1, 0), (-0.7, -0.7, 0)],
}
COLOURS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1), (0.5, 0.2, 0.9)]


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("mode", list(PRIMITIVE_VERTICES))
def test_primitive_modes(mode, shade):
    lines = ["flat2d()", f"glShadeModel({shade})", "glPointSize(5.0)", f"glBegin({mode})"]
    lines += [f"glColor3f{COLOURS[i % len(COLOURS)]}; glVertex3f{tuple(map(float, v))}"
              for i, v in enumerate(PRIMITIVE_VERTICES[mode])]
    lines += ["glEnd()", "record('shade', glGetIntegerv(GL_SHADE_MODEL))"]
    comparison_stats = check("\n".join(lines), f"{mode}-{shade}")
    assert comparison_stats.rms <= 2.0


# -- lighting --------------------------------------------------------------------------------
LIGHTING = {
    "eight-lights": """
        perspective()
        glEnable(GL_LIGHTING)
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1))
        for i in range(8):
            a = 2 * math.pi * i / 8
            pos = (3 * math.cos(a), 3 * math.sin(a), 2.0, 1.0 if i % 2 else 0.0)
            c = ((i & 1) * 0.6 + 0.1, ((i >> 1) & 1) * 0.6 + 0.1, ((i >> 2) & 1) * 0.6 + 0.1, 1)
            glEnable(GL_LIGHT0 + i)
            glLightfv(GL_LIGHT0 + i, GL_POSITION, pos)
            glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, c)
            glLightfv(GL_LIGHT0 + i, GL_SPECULAR, (0.3, 0.3, 0.3, 1))
            glLightfv(GL_LIGHT0 + i, GL_AMBIENT, (0.02 * i, 0.01, 0.0, 1))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
        sphere(1.3, 32, 24)
    """,
    "attenuation-spot": """
        perspective()
        glEnable(GL_DEPTH_TEST)
        light_on(0, (0.0, 0.0, 3.0, 1.0))
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5)
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2)
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05)
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (0.1, 0.0, -1.0))
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25.0)
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0)
        light_on(1, (-1.0, 1.0, 0.5, 0.0), diffuse=(0.2, 0.2, 0.5, 1))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 10.0)
        glScalef(1.6, 1.6, 1.0)
        grid(24)
    """,
    "local-viewer-two-side": """
        perspective()
        light_on(0, (1.0, 2.0, 3.0, 1.0))
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.3, 0.2, 1))
        glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.4, 0.9, 1))
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (1, 1, 1, 1))
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0)
        glRotatef(60, 1, 0.3, 0)
        glScalef(1.5, 1.5, 1.5)
        glBegin(GL_QUAD_STRIP)  # a curved ribbon showing both faces
        for i in range(33):
            a = math.pi * i / 32
            glNormal3f(math.cos(a), 0, math.sin(a))
            glVertex3f(math.cos(a), -1, math.sin(a)); glVertex3f(math.cos(a), 1, math.sin(a))
        glEnd()
    """,
    "normalize-scaled": """
        perspective()
        light_on(0, (1.0, 1.0, 1.0, 0.0))
        glEnable(GL_NORMALIZE)
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
        glTranslatef(-1.1, 0, 0); glScalef(0.4, 0.9, 0.6)
        sphere(1.0, normal_scale=2.5)
        glLoadIdentity(); glTranslatef(1.1, 0, -5)
        glScalef(0.8, 0.8, 0.8)
        sphere(1.0, normal_scale=0.3)
    """,
    "rescale-normal-uniform": """
        perspective()
        light_on(0, (1.0, 1.0, 1.0, 0.0))
        glEnable(GL_RESCALE_NORMAL)
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
        glScalef(0.5, 0.5, 0.5)
        sphere(3.0)
    """,
    "unnormalized-normals": """
        perspective()
        light_on(0, (1.0, 1.0, 1.0, 0.0))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
        glTranslatef(-1.1, 0, 0)
        sphere(0.9, normal_scale=1.8)   # too long: saturates, as GL says
        glTranslatef(2.2, 0, 0)
        glScalef(1.5, 1.5, 1.5)         # scaled modelview without NORMALIZE: darker
        sphere(0.6)
    """,
    "emission-ambient": """
        perspective()
        light_on(0, (0.0, 0.0, 1.0, 0.0), diffuse=(0.4, 0.4, 0.4, 1))
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.3, 0.2, 0.1, 1))
        glMaterialfv(GL_FRONT, GL_EMISSION, (0.1, 0.0, 0.2, 1))
        glMaterialfv(GL_FRONT, GL_AMBIENT, (0.8, 0.9, 0.2, 1))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.7, 0.6, 0.5))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.2, 0.2, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 5.0)
        sphere(1.4)
    """,
    "spot-local-two-side-colormaterial-front": """
        perspective()
        glEnable(GL_DEPTH_TEST)
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
        light_on(0, (0.5, 1.0, 2.5, 1.0))
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (-0.2, -0.4, -1.0))
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 40.0); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0)
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.1)
        light_on(3, (-2.0, -1.0, -3.0, 1.0), diffuse=(0.3, 0.9, 0.3, 1))
        glMaterialfv(GL_BACK, GL_DIFFUSE, (0.6, 0.1, 0.8, 1))
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.9, 0.9, 0.9, 1)); glMaterialf(GL_BACK, GL_SHININESS, 5.0)
        glColorMaterial(GL_FRONT, GL_DIFFUSE); glEnable(GL_COLOR_MATERIAL)
        glRotatef(-50, 1, 0.2, 0)
        glBegin(GL_QUAD_STRIP)              # a half cylinder: outside front, inside back
        for i in range(25):
            a = math.pi * i / 24
            glColor3f(i / 24, 0.5, 1 - i / 24)
            glNormal3f(math.cos(a), 0, -math.sin(a))
            glVertex3f(1.4 * math.cos(a), -1.2, -1.4 * math.sin(a)); glVertex3f(1.4 * math.cos(a), 1.2, -1.4 * math.sin(a))
        glEnd()
    """,
    "rescale-normal-nonuniform": """
        perspective()
        light_on(0, (1.0, 1.0, 1.0, 0.0))
        glEnable(GL_RESCALE_NORMAL)        # Mesa rescales by the third row of MV^-1: not NORMALIZE
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1)); glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
        glTranslatef(-1.1, 0, 0); glScalef(0.5, 0.9, 0.7)
        sphere(1.2)
        glLoadIdentity(); glTranslatef(1.1, 0, -5); glRotatef(30, 0, 0, 1); glScalef(1.0, 0.5, 2.0)
        sphere(0.9)
    """,
    "zero-shininess-attenuated-and-plain": """
        perspective()
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1))   # shininess stays 0
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.3, 0.6, 1))
        light_on(0, (-1.0, 1.0, 2.0, 1.0), specular=(1, 0.6, 0.2, 1))
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2)   # Mesa: specular factor (n.L)^(n.L)
        glPushMatrix(); glTranslatef(-1.1, 0, 0); sphere(0.9); glPopMatrix()
        glDisable(GL_LIGHT0)
        light_on(1, (1.0, 1.0, 2.0, 0.0), specular=(0.2, 0.6, 1, 1))   # plain: factor 1 where n.L > 0
        glPushMatrix(); glTranslatef(1.1, 0, 0); sphere(0.9); glPopMatrix()
    """,
    "lit-flat-lines-points-polygon": """
        perspective()
        light_on(0, (1.0, 1.0, 2.0, 0.0))
        glShadeModel(GL_FLAT)
        glLineWidth(3.0); glPointSize(4.0)
        glBegin(GL_LINE_STRIP)
        for i in range(20):
            a = i / 19 * 6.28
            glNormal3f(math.cos(a), math.sin(a), 0.3); glVertex3f(1.5 * math.cos(a), 0.8 * math.sin(a), 0)
        glEnd()
        glBegin(GL_POINTS)                  # each point lit with its own normal
        for i in range(20):
            a = i / 19 * 6.28
            glNormal3f(-math.cos(a), math.sin(a), 0.5); glVertex3f(0.7 * math.cos(a), 0.4 * math.sin(a), 0)
        glEnd()
        glBegin(GL_POLYGON)                 # flat: lit at its first vertex
        for i in range(7):
            a = i / 7 * 6.28
            glNormal3f(math.cos(a), math.sin(a), 1); glVertex3f(0.3 * math.cos(a) - 1.2, 0.3 * math.sin(a) + 0.8, 0)
        glEnd()
    """,
    "argument-types": """
        perspective()
        light_on(0, (1.0, 1.0, 2.0, 0.0))
        glEnable(GL_COLOR_MATERIAL)
        pts = np.float32([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]])
        nrm = np.float64([[0, 0, 1], [0.3, 0, 1], [0, 0.3, 1], [-0.3, -0.3, 1]])
        glBegin(GL_QUADS)                   # numpy rows and scalars, ubyte colours
        for i in range(4):
            glColor4ubv(np.uint8([255, 60 * i, 0, 255])); glNormal3dv(nrm[i]); glVertex3fv(pts[i])
        glEnd()
        glBegin(GL_TRIANGLES)               # integer normals are normalized: (0, 0, 1) is nearly zero
        glColor3d(0.2, 0.9, 0.4); glNormal3i(0, 0, 1); glVertex2i(-2, 1); glVertex2d(-1.2, 1.0); glVertex3s(-2, 2, 0)
        glColor3b(100, 50, 127); glNormal3b(10, 20, 127); glVertex2f(1.2, 1.0); glVertex2f(2, 1); glVertex4d(1.5, 2, 0, 1)
        glEnd()
    """,
    "lit-flat-shading": """
        perspective()
        glShadeModel(GL_FLAT)
        light_on(0, (2.0, 2.0, 3.0, 1.0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.7, 0.7, 0.7, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 15.0)
        glRotatef(20, 1, 1, 0)
        sphere(1.4, 16, 10)
    """,
}


@pytest.mark.parametrize("name", list(LIGHTING))
def test_lighting(name):
    check(LIGHTING[name], f"light-{name}")


@pytest.mark.parametrize("mode", ["GL_AMBIENT_AND_DIFFUSE", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR",
                                  "GL_EMISSION"])
def test_color_material(mode):
    check(f"""
        perspective()
        light_on(0, (1.0, 2.0, 3.0, 0.0))
        glLightfv(GL_LIGHT0, GL_AMBIENT, (0.4, 0.4, 0.4, 1))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.3, 0.3, 0.3, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 12.0)
        glColorMaterial(GL_FRONT, {mode})
        glEnable(GL_COLOR_MATERIAL)
        sphere(1.4, colored=True)
    """, f"colormaterial-{mode}")


# -- per-fragment operations ------------------------------------------------------------------
RASTER = {
    "depth-func-mask": """
        flat2d()
        glClearDepth(0.6)
        glClear(GL_DEPTH_BUFFER_BIT)
        glEnable(GL_DEPTH_TEST)
        glDepthFunc(GL_GREATER)
        rgb_quad(-1, -1, 0.5, 0.5, z=0.3)      # depth 0.425: fails GREATER against 0.6
        rgb_quad(-0.5, -0.8, 1, 1, z=-0.8)     # depth 0.7 passes
        glDepthMask(GL_FALSE)
        glDepthFunc(GL_LEQUAL)
        glColor3f(1, 1, 1)
        glBegin(GL_TRIANGLES); glVertex3f(-1, 1, -0.4); glVertex3f(1, -1, -0.4); glVertex3f(1, 1, -0.4); glEnd()
        record("mask", glGetBooleanv(GL_DEPTH_WRITEMASK))
    """,
    "cull-front-face": """
        flat2d()
        glEnable(GL_CULL_FACE)
        glCullFace(GL_FRONT)
        glFrontFace(GL_CW)
        rgb_quad(-1, -1, 0, 1)                  # CCW on screen = back here: kept
        glBegin(GL_TRIANGLES)
        glColor3f(1, 1, 1); glVertex2f(0.1, -1); glVertex2f(0.1, 1); glVertex2f(1, -1)  # CW = front: culled
        glColor3f(0, 1, 1); glVertex2f(0.1, -1); glVertex2f(1, -1); glVertex2f(1, 1)   # CCW: kept
        glEnd()
    """,
    "blend": """
        flat2d()
        glClearColor(0.2, 0.3, 0.4, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_BLEND)
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        rgb_quad(-1, -1, 0.4, 0.6, alpha=0.6)
        glBlendFunc(GL_ONE, GL_ONE)
        rgb_quad(-0.4, -0.6, 1, 1, alpha=0.3)
        glBlendFunc(GL_DST_COLOR, GL_ZERO)
        glColor4f(0.5, 1.0, 0.5, 1.0)
        glBegin(GL_TRIANGLES); glVertex2f(-1, 1); glVertex2f(0, 1); glVertex2f(-1, 0); glEnd()
    """,
    "color-mask": """
        flat2d()
        glClearColor(0.5, 0.5, 0.5, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE)
        rgb_quad(-1, -1, 0.3, 1)
        glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE)
        rgb_quad(-0.3, -1, 1, 1)
        record("mask", glGetBooleanv(GL_COLOR_WRITEMASK))
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    """,
    "alpha-test": """
        flat2d()
        glEnable(GL_ALPHA_TEST)
        glAlphaFunc(GL_GREATER, 0.45)
        glBegin(GL_QUADS)
        glColor4f(1, 0, 0, 0.0); glVertex2f(-1, -1)
        glColor4f(0, 1, 0, 1.0); glVertex2f(1, -1)
        glColor4f(0, 0, 1, 1.0); glVertex2f(1, 1)
        glColor4f(1, 1, 0, 0.0); glVertex2f(-1, 1)
        glEnd()
    """,
    "scissor": """
        flat2d()
        glEnable(GL_SCISSOR_TEST)
        glScissor(30, 20, 100, 90)
        glClearColor(0.1, 0.6, 0.1, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glScissor(60, 40, 110, 100)
        rgb_quad(-1, -1, 1, 1)
        glDisable(GL_SCISSOR_TEST)
        record("box", glGetIntegerv(GL_SCISSOR_BOX))
    """,
    "stencil": """
        flat2d()
        glClearStencil(1)
        glClear(GL_STENCIL_BUFFER_BIT)
        glEnable(GL_STENCIL_TEST)
        glStencilFunc(GL_ALWAYS, 3, 0xFF)
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
        glBegin(GL_TRIANGLES); glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1); glEnd()
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
        glStencilMask(0x04)
        glBegin(GL_TRIANGLES); glVertex2f(-1, 1); glVertex2f(1, 1); glVertex2f(0, -1); glEnd()
        glStencilMask(0xFF)
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
        glStencilFunc(GL_EQUAL, 3, 0xFF)
        rgb_quad(-1.2, -1, 1.2, 1)
        glStencilFunc(GL_LESS, 4, 0x07)       # 4 < (stencil & 7): only where INCR... set bit 2 beyond
        glColor3f(1, 1, 1)
        glBegin(GL_QUADS); glVertex2f(-1.2, -1); glVertex2f(0, -1); glVertex2f(0, 1); glVertex2f(-1.2, 1); glEnd()
        glStencilFunc(GL_NOTEQUAL, 1, 0xFF)
        glColor3f(0.3, 0.3, 0.3)
        glBegin(GL_QUADS); glVertex2f(0, -1); glVertex2f(1.2, -1); glVertex2f(1.2, 0); glVertex2f(0, 0); glEnd()
    """,
    "polygon-mode": """
        flat2d()
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        rgb_quad(-1, -0.9, -0.1, 0.9)
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
        glPointSize(3.0)
        rgb_quad(0.1, -0.9, 1.0, 0.9)
        record("mode", glGetIntegerv(GL_POLYGON_MODE))
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    """,
    "polygon-mode-faces-cull": """
        perspective()
        glPolygonMode(GL_FRONT, GL_LINE)
        glPolygonMode(GL_BACK, GL_POINT)
        glPointSize(2.0)
        glLineWidth(2.0)
        glPushMatrix(); glTranslatef(-1.1, 0, 0); glRotatef(35, 1, 1, 0); sphere(0.9, 10, 6, colored=True)
        glPopMatrix()
        glEnable(GL_CULL_FACE)                 # culled before the polygon mode applies
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glShadeModel(GL_FLAT)
        glPushMatrix(); glTranslatef(1.1, 0, 0); glRotatef(-25, 1, 0, 0); sphere(0.9, 10, 6, colored=True)
        glPopMatrix()
        record("modes", glGetIntegerv(GL_POLYGON_MODE))
    """,
    "polygon-mode-points-flat-lit": """
        perspective()
        glShadeModel(GL_FLAT)
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)   # points where edges start, provoking colour
        glPointSize(4.0)
        glPushMatrix(); glTranslatef(-1.1, 0, 0); sphere(0.9, 10, 6, colored=True); glPopMatrix()
        light_on(0, (1.0, 1.0, 2.0, 0.0))
        glPushMatrix(); glTranslatef(1.1, 0, 0); sphere(0.9, 10, 6); glPopMatrix()
    """,
    "stencil-ops": """
        flat2d()
        glClearStencil(0x80)
        glClear(GL_STENCIL_BUFFER_BIT)
        glEnable(GL_STENCIL_TEST)
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
        ops = [GL_INVERT, GL_DECR, GL_INCR_WRAP, GL_ZERO, GL_DECR_WRAP, GL_INCR]
        for i, op in enumerate(ops):
            glStencilFunc(GL_ALWAYS, 0, 0xFF)
            glStencilOp(GL_KEEP, GL_KEEP, op)
            x0 = -1.2 + 0.4 * i
            glBegin(GL_QUADS); glVertex2f(x0, -1); glVertex2f(x0 + 0.4, -1); glVertex2f(x0 + 0.4, 1); glVertex2f(x0, 1)
            glEnd()
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
        for ref, func, colour in ((0x7F, GL_EQUAL, (1, 0, 0)), (0x81, GL_EQUAL, (0, 1, 0)), (0, GL_EQUAL, (0, 0, 1)),
                                  (0x80, GL_LESS, (1, 1, 0)), (0x7F, GL_GEQUAL, (0.5, 0.5, 0.5))):
            glStencilFunc(func, ref, 0xFF)
            glColor3f(*colour)
            glBegin(GL_TRIANGLES); glVertex2f(-1.2, -1); glVertex2f(1.2, -1); glVertex2f(0, 1.5); glEnd()
    """,
    "rect-w-and-depth-range": """
        flat2d()
        glEnable(GL_DEPTH_TEST)
        glDepthRange(0.2, 0.6)
        glColor3f(0.9, 0.2, 0.1); glRectf(-1.0, -0.9, 0.2, 0.5)
        glColor3f(0.1, 0.8, 0.3); glRecti(0, 0, 1, 1)
        glDepthRange(0.0, 1.0)
        glBegin(GL_TRIANGLES)                  # homogeneous vertices: w = 2 and w = 0.5
        glColor3f(1, 1, 1); glVertex4f(-2.0, 2.0, 0.0, 2.0); glVertex4f(0.5, 0.9, 0.0, 1.0)
        glColor3f(0, 0, 1); glVertex4f(-0.45, -0.2, -0.1, 0.5)
        glEnd()
    """,
    "depth-funcs-all": """
        flat2d()
        glEnable(GL_DEPTH_TEST)
        glClearDepth(0.5); glClear(GL_DEPTH_BUFFER_BIT)
        funcs = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS]
        for i, func in enumerate(funcs):
            glDepthFunc(func)
            x0 = -1.2 + 0.3 * i
            for z, colour in ((0.5, (1, 0, 0)), (0.0, (0, 1, 0)), (-0.5, (0, 0, 1))):  # depth 0.375, 0.5, 0.625
                glColor3f(*colour)
                y0 = {0.5: -1.0, 0.0: -0.33, -0.5: 0.33}[z]
                glRectf(x0, y0, x0 + 0.28, y0 + 0.6)
                glBegin(GL_TRIANGLES); glVertex3f(x0, y0, z); glVertex3f(x0 + 0.28, y0, z); glVertex3f(x0, y0 + 0.6, z); glEnd()
    """,
    "alpha-funcs-all": """
        flat2d()
        funcs = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS]
        glEnable(GL_ALPHA_TEST)
        for i, func in enumerate(funcs):
            glAlphaFunc(func, 0.5)
            x0 = -1.2 + 0.3 * i
            glBegin(GL_QUADS)
            glColor4f(1, 0.2, 0.2, 0.0); glVertex2f(x0, -1); glVertex2f(x0 + 0.28, -1)
            glColor4f(0.2, 1, 0.2, 1.0); glVertex2f(x0 + 0.28, 1); glVertex2f(x0, 1)
            glEnd()
            glColor4f(0.2, 0.2, 1, 0.5)         # exactly the reference: EQUAL / LEQUAL / GEQUAL keep it
            glRectf(x0 + 0.05, -0.1, x0 + 0.23, 0.1)
    """,
    "blend-more": """
        flat2d()
        glClearColor(0.3, 0.6, 0.2, 0.4); glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_BLEND)
        pairs = [(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA), (GL_SRC_ALPHA_SATURATE, GL_ONE), (GL_ZERO, GL_SRC_COLOR),
                 (GL_ONE_MINUS_DST_COLOR, GL_ONE_MINUS_SRC_COLOR), (GL_DST_ALPHA, GL_ONE_MINUS_SRC_ALPHA)]
        for i, (src, dst) in enumerate(pairs):
            glBlendFunc(src, dst)
            x0 = -1.2 + 0.48 * i
            rgb_quad(x0, -1, x0 + 0.46, 1, alpha=0.3 + 0.1 * i)
    """,
    "viewport-scissor-clear-masks": """
        glViewport(20, 10, 120, 90)
        flat2d()
        rgb_quad(-1.2, -1, 1.2, 1)
        glEnable(GL_SCISSOR_TEST); glScissor(40, 30, 100, 100)
        glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE)
        glClearColor(0.9, 0.1, 0.9, 1); glClear(GL_COLOR_BUFFER_BIT)   # clears obey scissor and masks
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE); glDisable(GL_SCISSOR_TEST)
        glViewport(100, 60, 80, 90)
        glColor3f(1, 1, 1); glBegin(GL_TRIANGLES); glVertex2f(-1.2, -1); glVertex2f(1.2, -1); glVertex2f(0, 1); glEnd()
        record("vp", glGetIntegerv(GL_VIEWPORT))
    """,
    "frontface-cw-two-side": """
        perspective()
        glFrontFace(GL_CW)
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
        light_on(0, (1.0, 1.0, 2.0, 0.0))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 0.3, 0.2, 1)); glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.4, 1, 1))
        glColorMaterial(GL_BACK, GL_AMBIENT); glEnable(GL_COLOR_MATERIAL); glColor3f(0.2, 0.9, 0.2)
        glPushMatrix(); glTranslatef(-1.1, 0, 0); sphere(0.9); glPopMatrix()     # CCW outside = back now
        glFrontFace(GL_CCW)
        glPushMatrix(); glTranslatef(1.1, 0, 0); sphere(0.9); glPopMatrix()
    """,
    "line-width-point-size": """
        flat2d()
        glLineWidth(1.0)
        glBegin(GL_LINES)
        for i in range(8):
            glColor3f(1, i / 8, 0); glVertex2f(-1, -0.9 + 0.25 * i); glVertex2f(-0.1, -0.7 + 0.2 * i)
        glEnd()
        glLineWidth(3.0)
        glBegin(GL_LINE_STRIP)
        glColor3f(0.2, 0.4, 1); glVertex2f(-1.1, 0.95); glColor3f(1, 1, 1); glVertex2f(0.0, 0.75)
        glVertex2f(1.1, 0.9)
        glEnd()
        record("width", glGetFloatv(GL_LINE_WIDTH))
        glPointSize(7.0)
        glBegin(GL_POINTS)
        for i in range(6):
            glColor3f(0, 1, i / 6); glVertex2f(0.3 + 0.12 * i, -0.6 + 0.25 * i)
        glEnd()
        record("size", glGetFloatv(GL_POINT_SIZE))
    """,
}


@pytest.mark.parametrize("name", list(RASTER))
def test_raster_state(name):
    check(RASTER[name], f"raster-{name}")


@pytest.mark.parametrize("mode, params", [
    ("GL_LINEAR", "glFogf(GL_FOG_START, 3.5); glFogf(GL_FOG_END, 7.0)"),
    ("GL_EXP", "glFogf(GL_FOG_DENSITY, 0.25)"),
    ("GL_EXP2", "glFogf(GL_FOG_DENSITY, 0.18)"),
])
def test_fog(mode, params):
    check(f"""
        perspective(60.0)
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_FOG)
        glFogi(GL_FOG_MODE, {mode})
        glFogfv(GL_FOG_COLOR, (0.7, 0.6, 0.5, 1.0))
        {params}
        glRotatef(-70, 1, 0, 0)
        glScalef(3, 6, 1)
        glColor3f(0.1, 0.3, 0.9)
        grid(16)
    """, f"fog-{mode}")


# -- client arrays ---------------------------------------------------------------------------
ARRAYS = {
    "draw-arrays": """
        perspective()
        light_on(0, (1.0, 1.0, 2.0, 0.0))
        glEnable(GL_COLOR_MATERIAL)
        n = 40
        a = np.linspace(0, 2 * np.pi, n)
        verts = np.stack([np.cos(a), np.sin(a), np.zeros(n)], 1).astype(np.float32)
        strip = np.empty((2 * n, 3), np.float32)
        strip[0::2] = verts * 1.5; strip[1::2] = verts * 0.7 + (0, 0, 0.4)
        normals = np.tile(np.float32([0, 0, 1]), (2 * n, 1)) + strip * (0.3, 0.3, 0)
        colors = (np.abs(strip) / 1.5).astype(np.float32)
        glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, strip)
        glEnableClientState(GL_NORMAL_ARRAY); glNormalPointer(GL_FLOAT, 0, normals.astype(np.float32))
        glEnableClientState(GL_COLOR_ARRAY); glColorPointer(3, GL_FLOAT, 0, colors)
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * n)
        glDisableClientState(GL_NORMAL_ARRAY); glDisableClientState(GL_COLOR_ARRAY)
        glDisableClientState(GL_VERTEX_ARRAY)
    """,
    "draw-elements-ubyte-colors": """
        flat2d()
        verts = np.float32([[-1, -1], [0, -0.9], [1, -1], [-0.9, 0], [0, 0.1], [1, 0], [-1, 1], [0, 0.9], [1, 1]])
        colors = np.uint8([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255],
                           [255, 255, 255, 255], [0, 255, 255, 255], [255, 0, 255, 255], [90, 40, 200, 255],
                           [20, 120, 60, 255]])
        idx = np.uint16([0, 1, 4, 3, 1, 2, 5, 4, 3, 4, 7, 6, 4, 5, 8, 7])
        glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, verts)
        glEnableClientState(GL_COLOR_ARRAY); glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors)
        glDrawElements(GL_QUADS, 12, GL_UNSIGNED_SHORT, idx)
        glShadeModel(GL_FLAT)
        glTranslatef(0, 0, 0.1)
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, np.uint32([4, 5, 8]))
        glDisableClientState(GL_COLOR_ARRAY); glDisableClientState(GL_VERTEX_ARRAY)
    """,
    "interleaved": """
        perspective()
        light_on(0, (0.0, 1.0, 2.0, 0.0))
        data = []
        for i in range(12):
            a = 2 * math.pi * i / 12
            data += [0.5 + 0.5 * math.cos(a), 0.5, 0.5 - 0.5 * math.cos(a), 1.0,
                     math.cos(a), math.sin(a), 0.6, 1.5 * math.cos(a), 1.5 * math.sin(a), 0.0]
        glEnable(GL_COLOR_MATERIAL)
        glInterleavedArrays(GL_C4F_N3F_V3F, 0, np.float32(data))
        glDrawArrays(GL_POLYGON, 0, 12)
        glDisableClientState(GL_VERTEX_ARRAY); glDisableClientState(GL_NORMAL_ARRAY)
        glDisableClientState(GL_COLOR_ARRAY)
    """,
    "strided-bytes-first-arrayelement": """
        perspective()
        light_on(0, (1.0, 1.0, 2.0, 0.0)); glEnable(GL_COLOR_MATERIAL)
        n = 16
        data = np.zeros(2 * n, dtype=[("pos", np.float32, 3), ("pad", np.float32), ("col", np.uint8, 4), ("nrm", np.int8, 3), ("pad2", np.int8)])
        a = np.linspace(0, np.pi, n)
        data["pos"][0::2] = np.stack([1.5 * np.cos(a), -1 + 0 * a, -np.sin(a)], 1)
        data["pos"][1::2] = np.stack([1.5 * np.cos(a), 1 + 0 * a, -np.sin(a)], 1)
        data["col"][:, 0] = np.repeat(np.linspace(0, 255, n), 2); data["col"][:, 1] = 128; data["col"][:, 3] = 255
        data["nrm"][0::2] = np.stack([127 * np.cos(a), 0 * a, 127 * np.sin(a)], 1).astype(np.int8)
        data["nrm"][1::2] = data["nrm"][0::2]
        stride = data.dtype.itemsize
        raw = data.tobytes()
        glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, stride, raw)
        glEnableClientState(GL_COLOR_ARRAY); glColorPointer(3, GL_UNSIGNED_BYTE, stride, raw[16:])
        glEnableClientState(GL_NORMAL_ARRAY); glNormalPointer(GL_BYTE, stride, raw[20:])
        glDrawArrays(GL_QUAD_STRIP, 2, 2 * n - 2)
        glDisableClientState(GL_NORMAL_ARRAY); glDisableClientState(GL_COLOR_ARRAY)
        glBegin(GL_POINTS); glArrayElement(0); glArrayElement(5); glEnd()
        glDisableClientState(GL_VERTEX_ARRAY)
    """,
    "elements-ubyte-strip-ushort-polygon": """
        flat2d()
        verts = np.float32([[-1, -1], [-1, 1], [0, -1], [0, 1], [1, -1], [1, 1]])
        cols = np.float32([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1]])
        glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, verts)
        glEnableClientState(GL_COLOR_ARRAY); glColorPointer(3, GL_FLOAT, 0, cols)
        glDrawElements(GL_TRIANGLE_STRIP, 6, GL_UNSIGNED_BYTE, np.uint8([0, 1, 2, 3, 4, 5]))
        glShadeModel(GL_FLAT)
        glTranslatef(0, 0, 0.5); glScalef(0.5, 0.5, 1)
        glDrawElements(GL_POLYGON, 5, GL_UNSIGNED_SHORT, np.uint16([0, 2, 4, 5, 1]))
        glDisableClientState(GL_COLOR_ARRAY); glDisableClientState(GL_VERTEX_ARRAY)
    """,
}


@pytest.mark.parametrize("name", list(ARRAYS))
def test_client_arrays(name):
    check(ARRAYS[name], f"arrays-{name}")


# -- display lists ---------------------------------------------------------------------------
LISTS = {
    "compile-nested-state": """
        perspective()
        base = glGenLists(3)
        glNewList(base, GL_COMPILE)          # geometry only: colour inherited from current state
        glBegin(GL_TRIANGLES)
        glVertex3f(-0.5, -0.5, 0); glVertex3f(0.5, -0.5, 0); glVertex3f(0, 0.5, 0)
        glEnd()
        glEndList()
        glNewList(base + 1, GL_COMPILE)      # state changes and a nested call
        glPushMatrix()
        glTranslatef(-1.2, 0.6, 0)
        glColor3f(1, 0.5, 0)
        glCallList(base)
        glPopMatrix()
        glEndList()
        glColor3f(0.2, 0.8, 1.0)
        glCallList(base)                     # cyan
        glCallList(base + 1)                 # orange, up left
        glTranslatef(1.2, -0.6, 0)
        glCallList(base)                     # orange too: the list's glColor stayed current
        record("color", glGetFloatv(GL_CURRENT_COLOR))
        record("islist", (glIsList(base), glIsList(base + 2)))
    """,
    "compile-and-execute-lit": """
        perspective()
        light_on(0, (1.0, 2.0, 3.0, 0.0))
        glEnable(GL_DEPTH_TEST)
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE_AND_EXECUTE)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.4, 0.3, 1))
        glPushMatrix(); glTranslatef(-1.0, 0, 0)
        sphere(0.8, 16, 12)
        glPopMatrix()
        glEndList()
        glTranslatef(1.3, 0, -1)
        glCallList(lst)
    """,
    "call-lists-base": """
        flat2d()
        base = glGenLists(4)
        for i in range(4):
            glNewList(base + i, GL_COMPILE)
            glColor3f(*[(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)][i])
            glBegin(GL_QUADS)
            glVertex2f(0, 0); glVertex2f(0.4, 0); glVertex2f(0.4, 0.4); glVertex2f(0, 0.4)
            glEnd()
            glTranslatef(0.45, 0.1, 0)
            glEndList()
        glTranslatef(-1.1, -0.5, 0)
        glListBase(base)
        glCallLists([0, 2, 1, 3, 3])
        glLoadIdentity(); glTranslatef(-1.1, 0.3, 0)
        glCallLists(3, GL_UNSIGNED_BYTE, bytes([1, 0, 2]))
        record("base", glGetIntegerv(GL_LIST_BASE))
    """,
    "merged-draws-inherit-then-set": """
        flat2d()
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)           # draw 1 inherits the colour, draw 2 sets it, draw 3 keeps it
        glBegin(GL_QUADS); glVertex2f(-1, -1); glVertex2f(-0.4, -1); glVertex2f(-0.4, 0.9); glVertex2f(-1, 0.9); glEnd()
        glBegin(GL_TRIANGLES); glColor3f(1, 0.5, 0); glVertex2f(-0.3, -1); glVertex2f(0.3, -1); glVertex2f(0, 0.9); glEnd()
        glBegin(GL_TRIANGLES); glVertex2f(0.4, -1); glVertex2f(1, -1); glVertex2f(0.7, 0.9); glEnd()
        glNormal3f(0, 1, 0)
        glEndList()
        glColor3f(0.2, 0.4, 1.0)
        glPushMatrix(); glScalef(1, 0.5, 1); glTranslatef(0, 0.9, 0); glCallList(lst); glPopMatrix()
        record("after-first", glGetFloatv(GL_CURRENT_COLOR))
        glColor3f(0.0, 1.0, 0.3)
        glPushMatrix(); glScalef(1, 0.5, 1); glTranslatef(0, -1.0, 0); glCallList(lst); glPopMatrix()
        record("after-second", glGetFloatv(GL_CURRENT_COLOR))
        record("normal", glGetFloatv(GL_CURRENT_NORMAL))
    """,
    "arrays-and-attrib-in-lists": """
        perspective()
        light_on(0, (1.0, 1.0, 2.0, 0.0))
        verts = np.float32([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]])
        normals = np.float32([[0, 0, 1], [0.5, 0, 1], [0, 0.5, 1], [-0.5, -0.5, 1]])
        glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, verts)
        glEnableClientState(GL_NORMAL_ARRAY); glNormalPointer(GL_FLOAT, 0, normals)
        lst = glGenLists(2)
        glNewList(lst, GL_COMPILE)            # the arrays' contents are captured now
        glPushAttrib(GL_LIGHTING_BIT)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.8, 0.1, 1))
        glDrawArrays(GL_QUADS, 0, 4)
        glPopAttrib()
        glEndList()
        verts[:] = 0                          # changing them afterwards changes nothing
        glDisableClientState(GL_VERTEX_ARRAY); glDisableClientState(GL_NORMAL_ARRAY)
        glNewList(lst + 1, GL_COMPILE_AND_EXECUTE)
        glPushMatrix(); glTranslatef(-1.2, 0.3, -1); glScalef(0.6, 0.6, 1); glCallList(lst); glPopMatrix()
        glEndList()
        glTranslatef(1.0, -0.3, 0); glScalef(0.7, 0.7, 1); glCallList(lst)
        record("diffuse", glGetMaterialfv(GL_FRONT, GL_DIFFUSE))
    """,
    "attributes-inherited-flat": """
        flat2d()
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glBegin(GL_TRIANGLE_FAN)
        glVertex2f(0, 0); glVertex2f(0.5, 0); glVertex2f(0.4, 0.4); glVertex2f(0, 0.5); glVertex2f(-0.4, 0.3)
        glEnd()
        glEndList()
        glShadeModel(GL_FLAT)
        for i, c in enumerate([(1, 0, 0), (0, 1, 0), (0.3, 0.3, 1)]):
            glColor3f(*c)
            glPushMatrix(); glTranslatef(-0.7 + 0.7 * i, -0.2 * i, 0); glCallList(lst); glPopMatrix()
    """,
    "overwrite-delete-calllists-types": """
        flat2d()
        a = glGenLists(3)
        glNewList(a, GL_COMPILE); glColor3f(1, 0, 0); glRectf(-1, -1, -0.5, -0.5); glEndList()
        glNewList(a, GL_COMPILE); glColor3f(0, 1, 0); glRectf(-1, -1, -0.5, -0.5); glEndList()   # replaces
        glNewList(a + 1, GL_COMPILE); glTranslatef(0.6, 0, 0); glCallList(a); glEndList()
        glNewList(a + 2, GL_COMPILE); glPushAttrib(GL_ALL_ATTRIB_BITS); glColor3f(0, 0, 1); glShadeModel(GL_FLAT)
        glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); glRectf(-0.2, 0, 0.4, 0.6); glPopAttrib(); glEndList()
        glCallList(a + 1); glCallList(a + 2)
        glDeleteLists(a, 1)
        glCallList(a)          # deleted: nothing
        glListBase(a)
        glCallLists(2, GL_SHORT, np.int16([1, 2]))
        glCallLists(2, GL_UNSIGNED_INT, np.uint32([2, 1]))
        record("blend", glIsEnabled(GL_BLEND)); record("color", glGetFloatv(GL_CURRENT_COLOR))
    """,
}


@pytest.mark.parametrize("name", list(LISTS))
def test_display_lists(name):
    check(LISTS[name], f"lists-{name}")


def test_push_pop_attrib_scene():
    check("""
        perspective()
        glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT | GL_CURRENT_BIT | GL_POLYGON_BIT)
        light_on(0, (1.0, 1.0, 2.0, 0.0), diffuse=(1, 0.3, 0.3, 1))
        glShadeModel(GL_FLAT)
        glEnable(GL_CULL_FACE)
        glColor3f(0, 1, 0)
        glPushMatrix(); glTranslatef(-1.1, 0, 0); sphere(0.9, 12, 8); glPopMatrix()
        glPopAttrib()                    # lighting, flat, cull, green all undone
        glPushAttrib(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE)
        glPopAttrib()
        glTranslatef(1.1, 0, 0)
        sphere(0.9, 12, 8, colored=True)  # smooth, unlit, unblended
        record("lighting", glIsEnabled(GL_LIGHTING))
    """, "pushattrib")


# -- GLU and GLUT shapes ---------------------------------------------------------------------
def _shapes_importable():
    try:
        import glenv.glu  # noqa: F401
        import glenv.shapes  # noqa: F401
    except ImportError as exc:
        return str(exc)
    return None


@pytest.mark.skipif(_shapes_importable() is not None, reason="glenv.glu / glenv.shapes not importable yet")
def test_glu_quadrics():
    # Mesa's side runs the real libGLU; glenv's the port.
    check("""
        from OpenGL.GLU import gluNewQuadric, gluSphere, gluCylinder, gluDisk, gluDeleteQuadric, gluPerspective
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40.0, WIDTH / HEIGHT, 1.0, 20.0)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -6)
        glEnable(GL_DEPTH_TEST)
        light_on(0, (1.0, 2.0, 3.0, 0.0))
        q = gluNewQuadric()
        glPushMatrix(); glTranslatef(-1.2, 0, 0); gluSphere(q, 1.0, 24, 16); glPopMatrix()
        glPushMatrix(); glTranslatef(1.2, -0.8, 0); glRotatef(-80, 1, 0, 0); gluCylinder(q, 0.7, 0.3, 1.6, 20, 4)
        gluDisk(q, 0.2, 0.7, 20, 2); glPopMatrix()
        gluDeleteQuadric(q)
    """, "glu-quadrics")


@pytest.mark.skipif(_shapes_importable() is not None, reason="glenv.glu / glenv.shapes not importable yet")
def test_glut_teapot_torus():
    # freeglut's solids need glutInit (a display) on the oracle, so both sides draw glenv's
    # port of them, through PyOpenGL on Mesa and through glenv.gl here: this tests the
    # pipeline on freeglut's geometry (its exactness is tests/test_glu_shapes.py's business).
    check("""
        import OpenGL.GL as G
        import glenv.shapes as S
        S._gl = G
        perspective()
        glEnable(GL_DEPTH_TEST)
        light_on(0, (1.0, 2.0, 3.0, 0.0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.7, 0.7, 0.7, 1)); glMaterialf(GL_FRONT, GL_SHININESS, 25.0)
        glPushMatrix(); glTranslatef(-1.0, 0.2, 0); glRotatef(30, 1, 0, 0); S.glutSolidTeapot(0.8); glPopMatrix()
        glPushMatrix(); glTranslatef(1.3, 0, 0); glRotatef(60, 1, 0, 0); S.glutSolidTorus(0.25, 0.6, 16, 24)
        glPopMatrix()
        S._gl = None
    """, "glut-teapot-torus")
