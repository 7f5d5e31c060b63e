"""glMaterial between glBegin and glEnd against Mesa: the new material lights the vertices
after it. Programs change it between faces or patches; glenv draws each primitive with its
provoking vertex's material, which is GL's result when the change falls between primitives."""
import textwrap

import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

SCENES = {
    "a-material-per-quad": """
        perspective()
        glEnable(GL_DEPTH_TEST)
        light_on(0, (1.0, 2.0, 4.0, 1.0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.7, 0.7, 0.7, 1)); glMaterialf(GL_FRONT, GL_SHININESS, 20)
        glBegin(GL_QUADS)
        glNormal3f(0, 0, 1)
        for i in range(4):
            for j in range(4):
                glMaterialfv(GL_FRONT, GL_DIFFUSE, (i / 3.0, j / 3.0, 1 - i / 3.0, 1.0))
                glMaterialfv(GL_FRONT, GL_EMISSION, (0.05 * i, 0.0, 0.05 * j, 1.0))
                x0, y0 = -1.6 + 0.8 * i, -1.2 + 0.6 * j
                glVertex3f(x0, y0, 0); glVertex3f(x0 + 0.75, y0, 0); glVertex3f(x0 + 0.75, y0 + 0.55, 0)
                glVertex3f(x0, y0 + 0.55, 0)
        glEnd()
        record('diffuse-after', glGetMaterialfv(GL_FRONT, GL_DIFFUSE))
    """,
    "strip-and-two-sided": """
        perspective()
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
        light_on(0, (0.0, 0.0, 5.0, 1.0))
        glRotatef(60, 0, 1, 0)
        glBegin(GL_TRIANGLES)
        for k in range(6):
            glMaterialfv(GL_FRONT_AND_BACK if k % 2 else GL_BACK, GL_AMBIENT_AND_DIFFUSE,
                         (0.2 + 0.15 * k, 0.9 - 0.1 * k, 0.4, 1.0))
            x = -1.5 + 0.5 * k
            glNormal3f(0, 0, 1)
            glVertex3f(x, -0.8, 0); glVertex3f(x + 0.45, -0.8, 0); glVertex3f(x + 0.2, 0.8, 0)
        glEnd()
    """,
}


@pytest.mark.parametrize("name", list(SCENES))
def test_material_between_begin_and_end(name):
    check(textwrap.dedent(SCENES[name]), f"material-{name}")
