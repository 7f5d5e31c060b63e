"""The GL 2.0 shader entry points' error semantics (Mesa's codes, recorded on both sides),
the ARB object forms, OpenGL.GL.shaders, and the translated-program cache."""
import textwrap

import numpy as np
import pytest

import glenv
from glenv import cli
from glenv import oracle as O
from glenv.gl import shaders as S

W, H = 64, 48

ERRORS = '''
from OpenGL.GL import *

def attempt(name, call, *args):
    try:
        value = call(*args)
        record(name, -1 if value is None else value)
    except GLError as exc:
        record(name, exc.err)

def draw():
    vs = glCreateShader(GL_VERTEX_SHADER)
    glShaderSource(vs, "uniform float f; uniform int i; uniform vec3 v; uniform mat4 m; uniform float a[2];\\n"
                       "uniform sampler2D s; uniform bool b;\\n"
                       "void main() { gl_Position = ftransform() * f * float(i) * a[1] + m * vec4(v, 1.0)"
                       " + texture2DLod(s, vec2(0.5), 0.0) * float(b); }")
    glCompileShader(vs)
    p = glCreateProgram()
    attempt('use_unlinked', glUseProgram, p)
    attempt('location_unlinked', glGetUniformLocation, p, 'f')
    glAttachShader(p, vs)
    attempt('attach_twice', glAttachShader, p, vs)
    glLinkProgram(p)
    record('linked', glGetProgramiv(p, GL_LINK_STATUS))
    attempt('uniform_without_program', glUniform1f, glGetUniformLocation(p, 'f'), 1.0)
    glUseProgram(p)
    loc = lambda name: glGetUniformLocation(p, name)
    attempt('float_as_int', glUniform1i, loc('f'), 1)
    attempt('int_as_float', glUniform1f, loc('i'), 1.0)
    attempt('vec3_as_vec2', glUniform2f, loc('v'), 1.0, 2.0)
    attempt('count_on_scalar', glUniform1fv, loc('f'), 2, (1.0, 2.0))
    attempt('negative_count', glUniform1fv, loc('a'), -1, (1.0,))
    attempt('bad_location', glUniform1f, 9999, 1.0)
    attempt('minus_one', glUniform1f, -1, 1.0)
    attempt('matrix_on_vec', glUniformMatrix4fv, loc('v'), 1, GL_FALSE, [0.0] * 16)
    attempt('sampler_float', glUniform1f, loc('s'), 1.0)
    attempt('sampler_range', glUniform1i, loc('s'), 1000)
    attempt('bool_from_float', glUniform1f, loc('b'), 1.0)
    attempt('bool_from_int', glUniform1i, loc('b'), 2)
    attempt('bind_gl_name', glBindAttribLocation, p, 1, 'gl_Vertex')
    attempt('bind_index', glBindAttribLocation, p, 99, 'x')
    attempt('detach_unattached', glDetachShader, p, glCreateShader(GL_FRAGMENT_SHADER))
    attempt('shader_as_program', glLinkProgram, vs)
    attempt('unknown_program', glUseProgram, 4242)
    attempt('bad_pname', glGetShaderiv, vs, GL_LINK_STATUS)
    attempt('attrib_index', glVertexAttrib1f, 16, 1.0)
    record('type', glGetShaderiv(vs, GL_SHADER_TYPE))
    record('source_length', glGetShaderiv(vs, GL_SHADER_SOURCE_LENGTH))
    record('current', glGetIntegerv(GL_CURRENT_PROGRAM))
    glDeleteProgram(p)
    record('delete_pending', glGetProgramiv(p, GL_DELETE_STATUS))
    record('still_program', int(glIsProgram(p)))
    glUseProgram(0)
    record('gone', int(glIsProgram(p)))
    glClearColor(0.5, 0.25, 0.125, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
'''


@pytest.mark.usefixtures("needs_oracle")
def test_error_codes_match_mesa():
    comparison = O.compare_programs(ERRORS, W, H)
    comparison.assert_close(name="glsl-api-errors")
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert mesa["linked"] == 1 and mesa["float_as_int"] == 0x0502
    assert ours == mesa


@pytest.fixture
def ctx():
    context = glenv.Context(W, H)
    yield context
    context.close()


def test_shaders_module_raises_pyopengl_errors(ctx):
    with pytest.raises(S.ShaderCompilationError) as info:
        S.compileShader("void main() {\n  gl_FragColor = nothing;\n}", S.GL_FRAGMENT_SHADER)
    message, source, kind = info.value.args  # PyOpenGL's (message, sources, type)
    assert message.startswith("Shader compile failure (0): b") and "0:2(" in message and "`nothing' undeclared" in message
    assert kind == S.GL_FRAGMENT_SHADER and source == [b"void main() {\n  gl_FragColor = nothing;\n}"]
    vs = S.compileShader("varying float k; void main() { k = 1.0; gl_Position = ftransform(); }", S.GL_VERTEX_SHADER)
    fs = S.compileShader("varying vec2 k; void main() { gl_FragColor = vec4(k, 0.0, 1.0); }", S.GL_FRAGMENT_SHADER)
    with pytest.raises(S.ShaderLinkError, match="Link failure"):
        S.compileProgram(vs, fs)
    program = S.compileProgram(S.compileShader("void main() { gl_FragColor = gl_Color; }", S.GL_FRAGMENT_SHADER))
    assert isinstance(program, S.ShaderProgram) and program.validated
    with program:
        assert ctx.state.program == program
    assert ctx.state.program == 0


def test_arb_object_forms(ctx):
    from glenv import gl
    shader = gl.glCreateShaderObjectARB(gl.GL_FRAGMENT_SHADER_ARB)
    gl.glShaderSource(shader, [b"void main() ", "{ gl_FragColor = vec4(1.0); }"])
    gl.glCompileShader(shader)
    assert gl.glGetObjectParameterivARB(shader, gl.GL_OBJECT_COMPILE_STATUS_ARB) == 1
    assert gl.glGetObjectParameterivARB(shader, gl.GL_OBJECT_TYPE_ARB) == gl.GL_SHADER_OBJECT_ARB
    program = gl.glCreateProgramObjectARB()
    gl.glAttachObjectARB(program, shader)
    gl.glLinkProgram(program)
    assert gl.glGetObjectParameterivARB(program, gl.GL_OBJECT_LINK_STATUS_ARB) == 1
    assert gl.glGetInfoLogARB(program) == b""
    gl.glUseProgramObjectARB(program)
    assert gl.glGetHandleARB(gl.GL_PROGRAM_OBJECT_ARB) == program
    assert list(gl.glGetAttachedObjectsARB(program)) == [shader]
    gl.glUseProgramObjectARB(0)
    gl.glDeleteObjectARB(program)
    assert not gl.glIsProgram(program)


def test_translated_programs_are_cached_per_state_bits(ctx):
    from glenv import gl
    program = S.compileProgram(S.compileShader("void main() { gl_FragColor = gl_Color; }", S.GL_FRAGMENT_SHADER))
    gl.glUseProgram(program)
    obj = ctx.glsl_objects.objects[program]

    def triangle():
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-1, -1); gl.glVertex2f(1, -1); gl.glVertex2f(0, 1)
        gl.glEnd()

    triangle()
    triangle()
    before = len(obj.variants)
    gl.glEnable(gl.GL_ALPHA_TEST)  # GL 2.x still alpha-tests after the fragment shader: a key bit
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    triangle()
    assert len(obj.variants) == before + 1
    gl.glAlphaFunc(gl.GL_GREATER, 0.7)  # the reference is a uniform, not a key bit
    triangle()
    assert len(obj.variants) == before + 1


def test_info_shaders_lists_translated_programs(capsys):
    from pathlib import Path
    path = Path(__file__).parent / "programs" / "glsl_shaders.py"
    assert cli.main(["info", "--shaders", str(path)]) == 0
    out = capsys.readouterr().out
    assert "translated GLSL program(s)" in out
    assert "gl_LightSource" in out and "fixed-function vertex stage" in out


def test_uniform_values_survive_variants_and_queries(ctx):
    from glenv import gl
    vs = S.compileShader("uniform vec4 tint[2]; void main() { gl_FrontColor = tint[1]; gl_Position = ftransform(); }",
                         S.GL_VERTEX_SHADER)
    program = S.compileProgram(vs)
    gl.glUseProgram(program)
    location = gl.glGetUniformLocation(program, "tint[1]")
    assert location == gl.glGetUniformLocation(program, "tint") + 1
    gl.glUniform4f(location, 0.25, 0.5, 0.75, 1.0)
    np.testing.assert_allclose(gl.glGetUniformfv(program, location), (0.25, 0.5, 0.75, 1.0))
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    pixel = ctx.read_pixels()[H // 2, W // 2]
    np.testing.assert_allclose(pixel, (64, 128, 191, 255), atol=1)


ACTIVE = '''
from OpenGL.GL import *

def draw():
    s = glCreateShader(GL_VERTEX_SHADER)
    glShaderSource(s, "uniform float k; uniform vec3 arr[3];\\n"
                      "void main() { gl_FrontColor = gl_LightSource[0].diffuse + vec4(arr[2], 1.0)"
                      " + gl_TextureMatrix[1][0]; gl_Position = ftransform() * k; }")
    glCompileShader(s)
    p = glCreateProgram()
    glAttachShader(p, s)
    glLinkProgram(p)
    count = glGetProgramiv(p, GL_ACTIVE_UNIFORMS)
    record('count', count)
    active = [glGetActiveUniform(p, i) for i in range(count)]
    record('active', sorted('%s %d %#x' % (name.decode(), int(size), int(kind)) for name, size, kind in active))
    record('max_length', glGetProgramiv(p, GL_ACTIVE_UNIFORM_MAX_LENGTH))
    record('arr2', glGetUniformLocation(p, 'arr[2]') - glGetUniformLocation(p, 'arr'))
    glClearColor(0.2, 0.2, 0.2, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
'''


@pytest.mark.usefixtures("needs_oracle")
def test_active_uniforms_list_builtins_as_mesa_does():
    comparison = O.compare_programs(ACTIVE, W, H)
    comparison.assert_close(name="glsl-api-active")
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert "gl_ModelViewProjectionMatrix 1 0x8b5c" in mesa["active"] and mesa["arr2"] == 2
    assert ours == mesa


def test_equal_sources_share_one_compiled_program_with_their_own_values(ctx):
    from glenv import gl
    source = "uniform vec4 tint; void main() { gl_FragColor = tint; }"
    first = S.compileProgram(S.compileShader(source, S.GL_FRAGMENT_SHADER))
    compiled = dict(ctx.renderer.programs.glsl)
    second = S.compileProgram(S.compileShader(source, S.GL_FRAGMENT_SHADER))
    assert ctx.renderer.programs.glsl == compiled  # linking the same sources again compiles nothing
    for program, tint in ((first, (1.0, 0.0, 0.0, 1.0)), (second, (0.0, 0.0, 1.0, 1.0))):
        gl.glUseProgram(program)
        gl.glUniform4fv(gl.glGetUniformLocation(program, "tint"), 1, tint)
    for program, x in ((first, -1.0), (second, 0.0), (first, 0.5)):
        gl.glUseProgram(program)
        gl.glRectf(x, -1.0, x + 0.5, 1.0)
    assert len(ctx.renderer.programs.glsl) <= len(compiled) + 1  # the draws' one variant, shared by both
    row = ctx.read_pixels()[H // 2]
    np.testing.assert_array_equal(row[W // 8][:3], (255, 0, 0))
    np.testing.assert_array_equal(row[W // 2 + W // 8][:3], (0, 0, 255))
    np.testing.assert_array_equal(row[W - W // 8][:3], (255, 0, 0))


VERTEX_ATTRIB_QUERIES = '''
import numpy as np
from OpenGL.GL import *

def draw():
    glVertexAttrib3f(3, 0.5, 0.25, 2.0)
    data = np.zeros(12, np.uint8)
    glVertexAttribPointer(3, 3, GL_UNSIGNED_BYTE, GL_TRUE, 4, data)
    glEnableVertexAttribArray(3)
    for index, pname in ((3, GL_CURRENT_VERTEX_ATTRIB), (3, GL_VERTEX_ATTRIB_ARRAY_ENABLED),
                         (3, GL_VERTEX_ATTRIB_ARRAY_SIZE), (3, GL_VERTEX_ATTRIB_ARRAY_STRIDE),
                         (3, GL_VERTEX_ATTRIB_ARRAY_TYPE), (3, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED),
                         (4, GL_VERTEX_ATTRIB_ARRAY_SIZE), (4, GL_CURRENT_VERTEX_ATTRIB),
                         (0, GL_CURRENT_VERTEX_ATTRIB), (3, GL_TEXTURE_2D), (20, GL_VERTEX_ATTRIB_ARRAY_SIZE)):
        out = np.zeros(4, np.float32)
        try:
            value = glGetVertexAttribfv(index, pname, out)
            record(f'{index}-{pname:#x}', np.asarray(value, dtype=np.float64).ravel().tolist())
        except GLError as exc:
            record(f'{index}-{pname:#x}', exc.err)
    glClearColor(0.1, 0.2, 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
'''


@pytest.mark.usefixtures("needs_oracle")
def test_vertex_attribute_queries_match_mesa():
    comparison = O.compare_programs(VERTEX_ATTRIB_QUERIES, W, H)
    comparison.assert_close(name="glsl-api-attrib-queries")
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert mesa["0-0x8626"] == 0x0502 and mesa["3-0x8625"][0] == 0x1401
    assert ours == mesa


MESSAGES = r'''
from OpenGL.GL import *

import re

def compile_one(name, kind, source, columns=True):
    s = glCreateShader(kind)
    glShaderSource(s, source)
    glCompileShader(s)
    log = glGetShaderInfoLog(s)
    log = log.decode() if isinstance(log, bytes) else log
    first = log.splitlines()[0] if log else ''
    if not columns:  # glenv's renamed built-ins move columns; lines stay the user's
        first = re.sub(r"^0:(\d+)\(\d+\)", r"0:\1", first)
    record(name, (int(glGetShaderiv(s, GL_COMPILE_STATUS)), first))

def draw():
    compile_one('attribute', GL_FRAGMENT_SHADER, 'attribute vec3 x;\nvoid main() { gl_FragColor = vec4(x, 1.0); }')
    compile_one('both', GL_FRAGMENT_SHADER, 'void main() {\n gl_FragColor = vec4(1.0);\n gl_FragData[0] = vec4(0.0); }')
    compile_one('v130', GL_VERTEX_SHADER, '#version 130\nin vec3 t;\nvoid main() { gl_Position = ftransform() + vec4(t, 0.0); }')
    compile_one('ftransform', GL_FRAGMENT_SHADER, 'void main() { gl_FragColor = ftransform(); }')
    compile_one('texcoord', GL_FRAGMENT_SHADER, 'void main() { gl_FragColor = gl_TexCoord[9]; }')
    compile_one('comment', GL_VERTEX_SHADER, 'void main() { /* open')
    compile_one('glenv_name', GL_VERTEX_SHADER, 'float glenv_x;\nvoid main() { gl_Position = ftransform(); }')
    compile_one('undeclared', GL_VERTEX_SHADER, 'void main() {\n  gl_Position = ftransform() * scale;\n}', False)
    glClearColor(0.3, 0.2, 0.1, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
'''


@pytest.mark.usefixtures("needs_oracle")
def test_compile_messages_match_mesa():
    comparison = O.compare_programs(MESSAGES, W, H)
    comparison.assert_close(name="glsl-api-messages")
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert mesa["v130"][0] == 1 and mesa["comment"][0] == 0
    assert ours == mesa


def test_object_commands_between_begin_and_end_fail(ctx):
    from glenv import gl
    from glenv.errors import GLError
    shader = gl.glCreateShader(gl.GL_VERTEX_SHADER)
    program = gl.glCreateProgram()
    gl.glBegin(gl.GL_TRIANGLES)
    for call, args in ((gl.glCompileShader, (shader,)), (gl.glAttachShader, (program, shader)),
                       (gl.glLinkProgram, (program,)), (gl.glUseProgram, (0,)), (gl.glCreateProgram, ())):
        with pytest.raises(GLError) as info:
            call(*args)
        assert info.value.err == gl.GL_INVALID_OPERATION, call.__name__
    gl.glEnd()
    assert gl.glGetProgramiv(program, gl.GL_ATTACHED_SHADERS) == 0  # nothing happened
