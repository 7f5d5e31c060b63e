"""GLUT in PyOpenGL's spelling: freeglut's solids (glenv.shapes) and a headless window loop."""
from .enums import *  # noqa: F401,F403  (GLUT_ constants, as OpenGL.GLUT exports them)
from .shapes import *  # noqa: F401,F403
