"""`OpenGL.extensions`: PyOpenGL's extension queries, answered from glenv's extension table."""
from ..gl.extensions import EMULATED, VERSION


def hasGLExtension(specifier):
    """True for an extension glenv emulates ("GL_ARB_multitexture") or a GL version it reaches
    ("GL_VERSION_1_5")."""
    name = specifier.decode() if isinstance(specifier, bytes) else str(specifier)
    if name.startswith("GL_VERSION_"):
        major, _, minor = name[len("GL_VERSION_"):].partition("_")
        return (int(major), int(minor or 0)) <= VERSION
    return name in EMULATED


hasExtension = hasGLExtension
