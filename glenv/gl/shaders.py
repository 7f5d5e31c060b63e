"""OpenGL.GL.shaders: PyOpenGL's GLSL helpers (compileShader, compileProgram, ShaderProgram…).

glenv does not run GLSL programs yet: the module imports, its names exist, and each call
raises NullFunctionError naming GLSL as the missing feature (the GL 2.0 entry points are
null functions, as PyOpenGL's are on a driver without them).
"""
from .. import enums as E
from ..errors import NullFunctionError
from ._entry import NullFunction
from .extensions import EXTENSIONS, VERSIONS

FEATURE = "GLSL shaders, OpenGL.GL.shaders"


class ShaderCompilationError(RuntimeError):
    """Raised by PyOpenGL's compileShader when a shader does not compile."""


class ShaderValidationError(RuntimeError):
    """Raised by PyOpenGL's compileProgram when a program does not validate."""


class ShaderLinkError(RuntimeError):
    """Raised by PyOpenGL's compileProgram when a program does not link."""


class ShaderProgram(int):
    """PyOpenGL's linked program object (an int with use() and check_validate())."""

    def __new__(cls, *args, **named):
        raise NullFunctionError(f"ShaderProgram: not emulated by glenv ({FEATURE})")


compileShader = NullFunction("compileShader", FEATURE)
compileProgram = NullFunction("compileProgram", FEATURE)

# GL 2.0's entry points and the ARB shader extensions' core names, as PyOpenGL's module has them
_NAMES = set(VERSIONS["GL_2_0"].split())
for _extension in ("GL_ARB_shader_objects", "GL_ARB_vertex_shader", "GL_ARB_fragment_shader"):
    _NAMES.update(name[:-3] if name.endswith("ARB") else name[:-4] if name.endswith("_ARB") else name
                  for name in EXTENSIONS[_extension].split())
for _name in sorted(_NAMES):
    if _name.startswith("gl"):
        globals()[_name] = NullFunction(_name, FEATURE)
globals().update((name, value) for name, value in vars(E).items() if name.startswith("GL_"))

__all__ = sorted(name for name in globals() if name.startswith(("gl", "GL_")) or name in (
    "compileShader", "compileProgram", "ShaderProgram", "ShaderCompilationError", "ShaderValidationError",
    "ShaderLinkError"))
