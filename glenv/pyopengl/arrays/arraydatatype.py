"""`OpenGL.arrays.arraydatatype`: the same handlers as OpenGL.arrays."""
from ...gl.datatypes import *  # noqa: F401,F403
