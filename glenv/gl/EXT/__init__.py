"""OpenGL.GL.EXT: PyOpenGL's EXT modules, made from glenv.gl.extensions' tables."""
import glenv.gl as _api

from ..extensions import install

install(__name__, _api)
