"""`OpenGL.arrays`: PyOpenGL's array handlers (ArrayDatatype, GLfloatArray…) and `vbo`."""
from ...gl.datatypes import *  # noqa: F401,F403
from ...gl.datatypes import ArrayDatatype, GLintArray

EGLAttribArray = GLintArray
ADT = ArrayDatatype
