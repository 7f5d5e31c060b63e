"""User clip planes against Mesa: planes given under different modelviews (eye space at the
call), several at once, with lighting and texgen, display lists, push/pop of GL_TRANSFORM_BIT,
glGetClipPlane values, and the raster position they invalidate."""
import pytest

from test_core_oracle import check

pytestmark = pytest.mark.usefixtures("needs_oracle")

SCENES = {
    "one-plane": """
        perspective()
        glEnable(GL_DEPTH_TEST)
        glClipPlane(GL_CLIP_PLANE0, (1.0, 0.5, 0.0, 0.2))
        glEnable(GL_CLIP_PLANE0)
        sphere(1.3, 32, 24, colored=True)
        record('plane0', glGetClipPlane(GL_CLIP_PLANE0))
    """,
    "planes-under-transforms": """
        perspective()
        glEnable(GL_DEPTH_TEST)
        light_on(0)
        glPushMatrix()
        glRotatef(30, 0, 0, 1); glTranslatef(0.3, 0, 0)
        glClipPlane(GL_CLIP_PLANE1, (-1.0, 0.0, 0.0, 0.5))
        glPopMatrix()
        glScalef(1, -1, 1)
        glClipPlane(GL_CLIP_PLANE3, (0.0, 1.0, 0.3, 0.4))
        glLoadIdentity(); glTranslatef(0, 0, -5)
        glEnable(GL_CLIP_PLANE1); glEnable(GL_CLIP_PLANE3)
        sphere(1.3, 32, 24)
        record('plane1', glGetClipPlane(GL_CLIP_PLANE1))
        record('plane3', glGetClipPlane(GL_CLIP_PLANE3))
        record('enabled', [glIsEnabled(GL_CLIP_PLANE0 + i) for i in range(6)])
    """,
    "lists-attrib-rasterpos": """
        perspective()
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        glClipPlane(GL_CLIP_PLANE2, (0.0, -1.0, 0.0, 0.3))
        glEnable(GL_CLIP_PLANE2)
        glEndList()
        glPushAttrib(GL_TRANSFORM_BIT | GL_ENABLE_BIT)
        glCallList(lst)
        grid(10)
        glRasterPos3f(0.0, 0.9, 0.0)
        record('raster-valid-clipped', glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID))
        glPopAttrib()
        record('after-pop', glGetClipPlane(GL_CLIP_PLANE2))
        glRasterPos3f(0.0, 0.9, 0.0)
        record('raster-valid-after', glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID))
        glTranslatef(0.5, 0, 0.5)
        glColor3f(1, 0, 0)
        glBegin(GL_LINES); glVertex3f(-1, -1, 0); glVertex3f(1, 1, 0); glEnd()
    """,
}


@pytest.mark.parametrize("name", list(SCENES))
def test_clip_planes(name):
    check(SCENES[name], f"clip-{name}")
