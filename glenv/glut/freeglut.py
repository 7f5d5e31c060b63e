"""`OpenGL.GLUT.freeglut`: PyOpenGL's module of freeglut's extensions. glenv.glut is freeglut's
whole API already, so this module gives the same names (absolute import: under `glenv run`
this file may be loaded as OpenGL.GLUT.freeglut)."""
from glenv.glut import *  # noqa: F401,F403
from glenv.glut import __all__  # noqa: F401
