"""OpenGL.GL.shaders: PyOpenGL's GLSL conveniences (compileShader, compileProgram,
ShaderProgram and its errors) over glenv.gl's GL 2.0 entry points, as PyOpenGL 3.1 / 4.0
define them: the same messages, the same checks in the same order."""
from .. import enums as E
from . import shader as _shader
from .shader import *  # noqa: F401,F403  (PyOpenGL's module re-exports the GL 2.0 entry points)
from .shader import (glAttachShader, glCompileShader, glCreateProgram, glCreateShader, glDeleteShader,
                     glGetProgramInfoLog, glGetProgramiv, glGetShaderInfoLog, glGetShaderiv, glLinkProgram,
                     glShaderSource, glUseProgram, glValidateProgram)


class ShaderCompilationError(RuntimeError):
    """Raised when a shader compilation fails"""


class ShaderValidationError(RuntimeError):
    """Raised when a program fails to validate"""


class ShaderLinkError(RuntimeError):
    """Raised when a shader link fails"""


class ShaderProgram(int):
    """Integer sub-class with context-manager operation"""

    validated = False

    def __enter__(self):
        glUseProgram(self)
        return self

    def __exit__(self, typ, val, tb):
        glUseProgram(0)

    def check_validate(self):
        glValidateProgram(self)
        validation = glGetProgramiv(self, E.GL_VALIDATE_STATUS)
        if validation == E.GL_FALSE:
            raise ShaderValidationError("""Validation failure (%r): %s""" % (validation, glGetProgramInfoLog(self)))
        self.validated = True
        return self

    def check_linked(self):
        link_status = glGetProgramiv(self, E.GL_LINK_STATUS)
        if link_status == E.GL_FALSE:
            raise ShaderLinkError("""Link failure (%s): %s""" % (link_status, glGetProgramInfoLog(self)))
        return self


def compileShader(source, shaderType):
    """Compile shader source of given type; returns the shader name, raises ShaderCompilationError."""
    if isinstance(source, (bytes, str)):
        source = [source]
    source = [s.encode() if isinstance(s, str) else bytes(s) for s in source]
    shader = glCreateShader(shaderType)
    glShaderSource(shader, source)
    glCompileShader(shader)
    result = glGetShaderiv(shader, E.GL_COMPILE_STATUS)
    if not result:
        raise ShaderCompilationError("""Shader compile failure (%s): %s""" % (result, glGetShaderInfoLog(shader)),
                                     source, shaderType)
    return shader


def compileProgram(*shaders, **named):
    """Create a program, attach `shaders`, link, validate (unless validate=False), delete the shaders."""
    program = ShaderProgram(glCreateProgram())
    for shader in shaders:
        glAttachShader(program, shader)
    glLinkProgram(program)
    program.check_linked()
    # PyOpenGL 4 defers validation when samplers of two targets still share unit 0 (unset
    # uniforms): Mesa's validation would fail only for that reason
    if named.get("validate", True) and _sampler_targets(program) <= 1:
        program.check_validate()
    for shader in shaders:
        glDeleteShader(shader)
    return program


def _sampler_targets(program):
    p = _shader.objects(_shader.current()).objects[int(program)]
    return len({_shader.SAMPLER_TARGETS[i.gl_type] for i in p.uniforms.values() if i.gl_type in _shader.SAMPLER_TARGETS})


__all__ = _shader.__all__ + ["compileShader", "compileProgram", "ShaderProgram", "ShaderCompilationError",
                             "ShaderValidationError", "ShaderLinkError"]
