"""GL 3.x calls of "modern" PyOpenGL programs against Mesa's compatibility profile:
glGenerateMipmap (2D and cube maps, its errors, not compiled into lists), `#version 330 core`
programs with samplers, attribute locations as the linker assigns them, uniform matrices."""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O

W, H = 96, 72

HEADER = '''
import ctypes
import numpy as np
from OpenGL.GL import *

def shader(kind, text):
    s = glCreateShader(kind); glShaderSource(s, text); glCompileShader(s)
    assert glGetShaderiv(s, GL_COMPILE_STATUS), glGetShaderInfoLog(s)
    return s

def program(vs, fs):
    p = glCreateProgram()
    glAttachShader(p, shader(GL_VERTEX_SHADER, vs)); glAttachShader(p, shader(GL_FRAGMENT_SHADER, fs))
    glLinkProgram(p)
    assert glGetProgramiv(p, GL_LINK_STATUS), glGetProgramInfoLog(p)
    return p

def checker(size, a, b, cell=2):
    i, j = np.indices((size, size))
    return np.where(((i // cell + j // cell) % 2)[..., None] == 0, a, b).astype(np.uint8)

def draw():
    def code(name, call):
        call()
        record(name, int(glGetError()))
'''


def source(body):
    return HEADER + textwrap.indent(textwrap.dedent(body), "    ")


MIPMAP_ERRORS = '''
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    code("no-base-image", lambda: glGenerateMipmap(GL_TEXTURE_2D))
    code("bad-target", lambda: glGenerateMipmap(GL_TEXTURE_ENV))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker(16, (255, 0, 0, 255), (0, 0, 255, 255))[:8])
    record("level1-before", int(glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH)))
    glNewList(1, GL_COMPILE)
    glGenerateMipmap(GL_TEXTURE_2D)  # executed now, not compiled
    glEndList()
    record("level1-after-compile", int(glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH)))
    record("level4", [int(glGetTexLevelParameteriv(GL_TEXTURE_2D, 4, p)) for p in (GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT)])
    record("level5", int(glGetTexLevelParameteriv(GL_TEXTURE_2D, 5, GL_TEXTURE_WIDTH)))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0)
    code("base-at-max", lambda: glGenerateMipmap(GL_TEXTURE_2D))
    cube = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
    code("incomplete-cube", lambda: glGenerateMipmap(GL_TEXTURE_CUBE_MAP))
    code("begin-end", lambda: (glBegin(GL_POINTS), glGenerateMipmap(GL_TEXTURE_2D), glEnd()))
    record("error-at-end", int(glGetError()))
'''


def test_generate_mipmap_errors_are_mesas(needs_oracle):
    text = source(MIPMAP_ERRORS)
    mesa = O.compare_programs(text, 8, 8, error_checking=False).assert_same_records()
    assert mesa["no-base-image"] == 0x502 and mesa["level4"] == [1, 1]


SCENES = {
    # a 330 core program sampling a generated mipmap (minified: the small levels show), next
    # to the same texture drawn by fixed function
    "core-sampler-generated-mipmap": '''
        vs = """#version 330 core
        layout(location = 0) in vec2 pos;
        layout(location = 1) in vec2 uv;
        out vec2 t;
        void main() { t = uv; gl_Position = vec4(pos, 0.0, 1.0); }"""
        fs = """#version 330 core
        in vec2 t;
        uniform sampler2D image;
        out vec4 color;
        void main() { color = texture(image, t * 1.5); }"""
        prog = program(vs, fs)
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     checker(64, (255, 40, 0, 255), (0, 90, 255, 255), 8))
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
        glGenerateMipmap(GL_TEXTURE_2D)
        data = np.array([(-0.9, -0.9, 0, 0), (0.0, -0.9, 1, 0), (0.0, 0.9, 1, 1), (-0.9, 0.9, 0, 1)], np.float32)
        vao = glGenVertexArrays(1); glBindVertexArray(vao)
        vbo = glGenBuffers(1); glBindBuffer(GL_ARRAY_BUFFER, vbo)
        glBufferData(GL_ARRAY_BUFFER, data.nbytes, data, GL_STATIC_DRAW)
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 16, None); glEnableVertexAttribArray(0)
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 16, ctypes.c_void_p(8)); glEnableVertexAttribArray(1)
        glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
        glUseProgram(prog)
        glUniform1i(glGetUniformLocation(prog, "image"), 0)
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
        glUseProgram(0); glBindVertexArray(0)
        glEnable(GL_TEXTURE_2D)
        glBegin(GL_QUADS)
        for s, t, x, y in ((0, 0, 0.1, -0.9), (3, 0, 0.9, -0.9), (3, 3, 0.9, 0.9), (0, 3, 0.1, 0.9)):
            glTexCoord2f(s, t); glVertex2f(x, y)
        glEnd()
    ''',
    # a cube map's generated levels, looked up by a 330 core program
    "core-cube-generated-mipmap": '''
        vs = """#version 330 core
        in vec2 pos;
        out vec3 dir;
        void main() { dir = vec3(pos.x * 1.5, pos.y, 0.6); gl_Position = vec4(pos, 0.0, 1.0); }"""
        fs = """#version 330 core
        in vec3 dir;
        uniform samplerCube sky;
        out vec4 color;
        void main() { color = texture(sky, dir, gl_FragCoord.y / 24.0); }"""
        prog = program(vs, fs)
        record("pos", glGetAttribLocation(prog, "pos"))
        cube = glGenTextures(1)
        glBindTexture(GL_TEXTURE_CUBE_MAP, cube)
        colors = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 0, 255), (0, 255, 255, 255),
                  (255, 0, 255, 255)]
        for face, color in enumerate(colors):
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         checker(64, color, (255, 255, 255, 255), 4))
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
        glGenerateMipmap(GL_TEXTURE_CUBE_MAP)
        data = np.array([(-1, -1), (1, -1), (1, 1), (-1, 1)], np.float32)
        glEnableVertexAttribArray(0)
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, data)
        glUseProgram(prog)
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    ''',
    # attribute locations the linker chose (no layout, no glBindAttribLocation), one bound
    # with glBindAttribLocation, and matrices given transposed and as nested lists
    "core-linker-locations-and-matrices": '''
        vs = """#version 330 core
        in vec3 color;
        in vec2 corner;
        in float shade;
        uniform mat3 warp;
        uniform mat2 spin;
        out vec3 c;
        void main() { c = color * shade; gl_Position = vec4(spin * (warp * vec3(corner, 1.0)).xy, 0.0, 1.0); }"""
        fs = """#version 330 core
        in vec3 c;
        out vec4 result;
        void main() { result = vec4(c, 1.0); }"""
        p = glCreateProgram()
        glAttachShader(p, shader(GL_VERTEX_SHADER, vs)); glAttachShader(p, shader(GL_FRAGMENT_SHADER, fs))
        glBindAttribLocation(p, 5, "shade")
        glLinkProgram(p)
        names = ("color", "corner", "shade")
        locations = {n: glGetAttribLocation(p, n) for n in names}
        record("shade", locations["shade"])
        record("distinct", len(set(locations.values())) == 3)
        corners = np.array([(-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)], np.float32)
        colors = np.array([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)], np.float32)
        glEnableVertexAttribArray(locations["corner"])
        glVertexAttribPointer(locations["corner"], 2, GL_FLOAT, GL_FALSE, 0, corners)
        glEnableVertexAttribArray(locations["color"])
        glVertexAttribPointer(locations["color"], 3, GL_FLOAT, GL_FALSE, 0, colors)
        glVertexAttrib1f(locations["shade"], 0.8)
        glUseProgram(p)
        glUniformMatrix3fv(glGetUniformLocation(p, "warp"), 1, GL_TRUE,
                           [[0.9, 0.2, 0.05], [0.0, 0.7, -0.1], [0, 0, 1]])
        spin = np.array([[0.8, 0.6], [-0.6, 0.8]], np.float32)  # through a C pointer, as PyGLM's value_ptr gives
        glUniformMatrix2fv(glGetUniformLocation(p, "spin"), 1, GL_FALSE,
                           ctypes.cast(spin.ctypes.data, ctypes.POINTER(ctypes.c_float)))
        glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    ''',
    # a vertex shader that reads no arrays (the full-screen triangle from gl_VertexID) and one
    # fed from attribute 1 only, indexed: under a vertex shader no position array is needed
    "core-vertex-id-and-no-position-array": '''
        vs = """#version 330 core
        out vec2 t;
        void main() {
            vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
            t = p;
            gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
        }"""
        fs = """#version 330 core
        in vec2 t;
        out vec4 color;
        void main() { color = vec4(t * 0.5, 0.3, 1.0); }"""
        vs_indexed = """#version 150
        in vec2 where;
        flat out int id;
        void main() { id = gl_VertexID; gl_Position = vec4(where, 0.0, 1.0); }"""
        fs_indexed = """#version 150
        flat in int id;
        out vec4 color;
        void main() { color = vec4(float(id) / 5.0, 1.0 - float(id) / 5.0, 0.5, 1.0); }"""
        glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
        glUseProgram(program(vs, fs))
        vao = glGenVertexArrays(1); glBindVertexArray(vao)
        glDrawArrays(GL_TRIANGLES, 0, 3)
        indexed = glCreateProgram()
        glAttachShader(indexed, shader(GL_VERTEX_SHADER, vs_indexed))
        glAttachShader(indexed, shader(GL_FRAGMENT_SHADER, fs_indexed))
        glBindAttribLocation(indexed, 1, "where")
        glLinkProgram(indexed)
        glUseProgram(indexed)
        where = np.array([(0, 0), (0, 0), (-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)], np.float32)
        glEnableVertexAttribArray(1)
        glBindBuffer(GL_ARRAY_BUFFER, glGenBuffers(1))
        glBufferData(GL_ARRAY_BUFFER, where.nbytes, where, GL_STATIC_DRAW)
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, None)
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, np.array([2, 3, 4, 2, 4, 5], np.uint8))
    ''',
    # GL 2.1's non-square matrices (given column-major and transposed) and GL 3.2's
    # glDrawElementsBaseVertex (the second quad's indices count from vertex 4)
    "core-non-square-matrices-base-vertex": '''
        vs = """#version 330 core
        layout(location = 0) in vec3 p;
        layout(location = 1) in vec3 col;
        uniform mat2x3 lift;
        uniform mat3x2 squash;
        out vec3 c;
        void main() { c = col; gl_Position = vec4(squash * (lift * p.xy + vec3(0.0, 0.0, p.z)), 0.0, 1.0); }"""
        fs = """#version 330 core
        in vec3 c;
        out vec4 color;
        void main() { color = vec4(c, 1.0); }"""
        prog = program(vs, fs)
        data = np.array([(-0.9, -0.9, 0, 1, 0, 0), (-0.1, -0.9, 0, 0, 1, 0), (-0.1, -0.1, 0, 0, 0, 1), (-0.9, -0.1, 0, 1, 1, 0),
                         (0.1, 0.1, 0.1, 1, 0, 1), (0.9, 0.1, 0.1, 0, 1, 1), (0.9, 0.9, 0.1, 1, 1, 1), (0.1, 0.9, 0.1, 0.5, 0.5, 0)],
                        np.float32)
        vao = glGenVertexArrays(1); glBindVertexArray(vao)
        glBindBuffer(GL_ARRAY_BUFFER, glGenBuffers(1))
        glBufferData(GL_ARRAY_BUFFER, data.nbytes, data, GL_STATIC_DRAW)
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, None); glEnableVertexAttribArray(0)
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, ctypes.c_void_p(12)); glEnableVertexAttribArray(1)
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, glGenBuffers(1))
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, np.array([0, 1, 2, 0, 2, 3], np.uint16), GL_STATIC_DRAW)
        glUseProgram(prog)
        glUniformMatrix2x3fv(glGetUniformLocation(prog, "lift"), 1, GL_FALSE, [1.0, 0.1, 0.0, 0.2, 0.9, 0.0])
        glUniformMatrix3x2fv(glGetUniformLocation(prog, "squash"), 1, GL_TRUE,
                             np.array([[0.9, 0.0, 0.3], [0.1, 1.0, 0.0]], np.float32))
        lift = np.zeros(6, np.float32)
        glGetUniformfv(prog, glGetUniformLocation(prog, "lift"), lift)
        record("lift", [round(float(v), 3) for v in lift])
        glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, None)
        glDrawElementsBaseVertex(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, None, 4)
    ''',
}


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_modern_scene_matches_mesa(scene, needs_oracle, tmp_path):
    comparison = O.compare_programs(source(SCENES[scene]), W, H)
    assert comparison.oracle.error is None, comparison.oracle.error
    assert comparison.glenv.error is None, comparison.glenv.error
    assert comparison.glenv.records == comparison.oracle.records
    frame = comparison.glenv.frame
    assert len(np.unique(frame[..., :3].reshape(-1, 3), axis=0)) > 20  # shaded, not a blank frame
    comparison.assert_close(name=f"modern-{scene}", output_dir=tmp_path)


INSTANCED = '''
    vs = """#version 330 core
    layout(location = 0) in vec2 corner;
    layout(location = 1) in vec3 color;
    layout(location = 2) in vec2 offset;
    out vec3 c;
    void main() {
        c = color * (0.5 + 0.25 * float(gl_InstanceID % 3));
        gl_Position = vec4(corner * 0.2 + offset + vec2(0.0, 0.1 * float(gl_InstanceID / 3)), 0.0, 1.0);
    }"""
    fs = """#version 330 core
    in vec3 c;
    out vec4 color;
    void main() { color = vec4(c, 1.0); }"""
    prog = program(vs, fs)
    quad = np.array([(-1, -1), (1, -1), (1, 1), (-1, 1)], np.float32)
    colors = np.array([(1, 0.2, 0.2), (0.2, 1, 0.2), (0.2, 0.2, 1), (1, 1, 0.2)], np.float32)
    offsets = np.array([(-0.7, -0.6), (-0.2, -0.5), (0.3, -0.4), (0.7, -0.3), (-0.5, 0.4), (0.5, 0.5)], np.float32)
    vao = glGenVertexArrays(1); glBindVertexArray(vao)
    for index, data, size in ((0, quad, 2), (1, colors, 3), (2, offsets, 2)):
        vbo = glGenBuffers(1); glBindBuffer(GL_ARRAY_BUFFER, vbo)
        glBufferData(GL_ARRAY_BUFFER, data.nbytes, data, GL_STATIC_DRAW)
        glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, 0, None); glEnableVertexAttribArray(index)
    glVertexAttribDivisor(1, 2)  # a colour per two instances
    glVertexAttribDivisor(2, 1)  # an offset per instance
    record("divisor", int(np.ravel(glGetVertexAttribiv(1, GL_VERTEX_ATTRIB_ARRAY_DIVISOR))[0]))
    ebo = glGenBuffers(1); glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo)
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, np.array([0, 1, 2, 0, 2, 3], np.uint16), GL_STATIC_DRAW)
    glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
    glUseProgram(prog)
    glDrawElementsInstanced(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, None, 4)
    glVertexAttribDivisor(2, 0)  # offsets per vertex again: the first four
    glDrawArraysInstanced(GL_TRIANGLE_FAN, 0, 4, 2)
    glVertexAttribDivisor(2, 1)
    glDrawArraysInstanced(GL_TRIANGLE_FAN, 0, 4, 0)  # no instances: nothing
    glDrawArraysInstanced(GL_LINE_LOOP, 0, 4, 6)
'''

INSTANCED_ERRORS = '''
    glEnableVertexAttribArray(0)
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, np.zeros((4, 2), np.float32))
    code("arrays-negative-instances", lambda: glDrawArraysInstanced(GL_TRIANGLES, 0, 3, -1))
    code("arrays-negative-first", lambda: glDrawArraysInstanced(GL_TRIANGLES, -1, 3, 1))
    code("arrays-negative-count", lambda: glDrawArraysInstanced(GL_TRIANGLES, 0, -3, 1))
    code("arrays-bad-mode", lambda: glDrawArraysInstanced(GL_TEXTURE_2D, 0, 3, 1))
    code("arrays-bad-mode-negative-count", lambda: glDrawArraysInstanced(GL_TEXTURE_2D, 0, -3, 1))
    index = np.array([0, 1, 2], np.uint8)
    code("elements-negative-instances", lambda: glDrawElementsInstanced(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, index, -1))
    code("elements-bad-type", lambda: glDrawElementsInstanced(GL_TRIANGLES, 3, GL_FLOAT, index, 1))
    code("elements-bad-mode", lambda: glDrawElementsInstanced(GL_TEXTURE_2D, 3, GL_UNSIGNED_BYTE, index, 1))
    code("divisor-bad-index", lambda: glVertexAttribDivisor(16, 1))
    record("divisor-unchanged", int(np.ravel(glGetVertexAttribiv(3, GL_VERTEX_ATTRIB_ARRAY_DIVISOR))[0]))
    code("begin-end", lambda: (glBegin(GL_POINTS), glVertexAttribDivisor(1, 1), glEnd()))
    # while a list compiles, instanced draws fail at once (Mesa's save_ functions); a base-vertex
    # draw is compiled
    for mode in (GL_COMPILE, GL_COMPILE_AND_EXECUTE):
        glNewList(1, mode)
        code(f"list-{mode:#x}-arrays", lambda: glDrawArraysInstanced(GL_TRIANGLES, 0, 3, 2))
        code(f"list-{mode:#x}-elements", lambda: glDrawElementsInstanced(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, index, 2))
        code(f"list-{mode:#x}-base-vertex", lambda: glDrawElementsBaseVertex(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, index, 0))
        glEndList()
        code(f"list-{mode:#x}-end", lambda: None)
    code("list-call", lambda: glCallList(1))
'''


def test_instanced_draws_match_mesa(needs_oracle, tmp_path):
    comparison = O.compare_programs(source(INSTANCED), W, H)
    assert comparison.oracle.error is None, comparison.oracle.error
    assert comparison.glenv.error is None, comparison.glenv.error
    assert comparison.glenv.records == comparison.oracle.records == {"divisor": 2}
    frame = comparison.glenv.frame
    assert len(np.unique(frame[..., :3].reshape(-1, 3), axis=0)) > 5  # the instances' colours
    comparison.assert_close(name="modern-instanced", output_dir=tmp_path)


def test_instanced_errors_are_mesas(needs_oracle):
    text = source(INSTANCED_ERRORS)
    mesa = O.compare_programs(text, 8, 8, error_checking=False).assert_same_records()
    assert mesa["arrays-negative-instances"] == 0x501 and mesa["list-0x1300-arrays"] == 0x502


FRAG_DATA = '''
    vs = """#version 330 core
    in vec2 corner;
    void main() { gl_Position = vec4(corner, 0.0, 1.0); }"""
    fs = """#version 330 core
    out vec4 outColor;
    void main() { outColor = vec4(0.2, 0.7, 0.4, 1.0); }"""
    fs_two = """#version 330 core
    layout(location = 1) out vec4 second;
    out vec4 first;
    void main() { first = vec4(1.0); second = vec4(0.5); }"""
    p = glCreateProgram()
    glAttachShader(p, shader(GL_VERTEX_SHADER, vs)); glAttachShader(p, shader(GL_FRAGMENT_SHADER, fs))
    code("bind-bad-color", lambda: glBindFragDataLocation(p, 8, "outColor"))
    code("bind-gl-name", lambda: glBindFragDataLocation(p, 0, "gl_FragColor"))
    code("get-unlinked", lambda: glGetFragDataLocation(p, "outColor"))
    glBindFragDataLocation(p, 0, "outColor")  # open.gl's tutorial call
    glLinkProgram(p)
    record("linked", int(glGetProgramiv(p, GL_LINK_STATUS)))
    record("outColor", glGetFragDataLocation(p, "outColor"))
    record("unknown", glGetFragDataLocation(p, "nothing"))
    two = glCreateProgram()
    glAttachShader(two, shader(GL_VERTEX_SHADER, vs)); glAttachShader(two, shader(GL_FRAGMENT_SHADER, fs_two))
    glLinkProgram(two)
    record("two", [glGetFragDataLocation(two, n) for n in ("first", "second")])
    record("error-at-end", int(glGetError()))
'''


def test_frag_data_locations_are_mesas(needs_oracle):
    text = source(FRAG_DATA)
    mesa = O.compare_programs(text, 8, 8, error_checking=False).assert_same_records()
    assert mesa["outColor"] == 0 and mesa["bind-bad-color"] == 0x501


UNIFORM_BLOCKS = '''
    vs = """#version 330 core
    layout(location = 0) in vec2 p;
    layout(std140) uniform Camera { mat4 mvp; vec4 tint; };
    layout(std140) uniform Light { vec3 direction; float strength; } light;
    out vec3 c;
    void main() {
        c = tint.rgb * (0.4 + light.strength * max(dot(normalize(vec3(p, 0.6)), light.direction), 0.0));
        gl_Position = mvp * vec4(p, 0.0, 1.0);
    }"""
    fs = """#version 330 core
    in vec3 c;
    out vec4 color;
    void main() { color = vec4(c, 1.0); }"""
    prog = program(vs, fs)
    camera, light = glGetUniformBlockIndex(prog, "Camera"), glGetUniformBlockIndex(prog, "Light")
    record("indices", sorted([int(camera), int(light)]))
    record("missing", int(glGetUniformBlockIndex(prog, "Nothing")))
    def block_parameter(index, pname):
        out = np.zeros(1, np.int32)
        glGetActiveUniformBlockiv(prog, index, pname, out)
        return int(out[0])
    record("size", block_parameter(camera, GL_UNIFORM_BLOCK_DATA_SIZE))
    record("mvp-location", glGetUniformLocation(prog, "mvp"))
    glUniformBlockBinding(prog, camera, 2)
    glUniformBlockBinding(prog, light, 5)
    record("binding", block_parameter(light, GL_UNIFORM_BLOCK_BINDING))
    code("binding-too-big", lambda: glUniformBlockBinding(prog, camera, 90))
    code("bad-block", lambda: glUniformBlockBinding(prog, 7, 0))
    code("base-bad-target", lambda: glBindBufferBase(GL_ARRAY_BUFFER + 99, 0, 0))
    code("base-bad-index", lambda: glBindBufferBase(GL_UNIFORM_BUFFER, 90, 0))
    ubo = glGenBuffers(1)
    code("range-unaligned", lambda: glBindBufferRange(GL_UNIFORM_BUFFER, 2, ubo, 4, 80))
    code("range-zero-size", lambda: glBindBufferRange(GL_UNIFORM_BUFFER, 2, ubo, 0, 0))
    scale = np.diag([0.8, 0.6, 1.0, 1.0]).astype(np.float32)
    scale[3, 0] = 0.1  # column-major: a shift right
    block = np.concatenate([scale.ravel(), np.array([1.0, 0.6, 0.3, 1.0], np.float32)])
    lights = np.array([0.0, 0.0, 1.0, 0.8], np.float32)  # the Light block, at offset 256 of the same buffer
    glBindBuffer(GL_UNIFORM_BUFFER, ubo)
    glBufferData(GL_UNIFORM_BUFFER, 512, None, GL_DYNAMIC_DRAW)
    glBufferSubData(GL_UNIFORM_BUFFER, 0, block.nbytes, block)
    glBufferSubData(GL_UNIFORM_BUFFER, 256, 16, lights)
    glBindBufferRange(GL_UNIFORM_BUFFER, 2, ubo, 0, block.nbytes)
    glBindBufferRange(GL_UNIFORM_BUFFER, 5, ubo, 256, 16)
    record("generic-binding", int(glGetIntegerv(GL_UNIFORM_BUFFER_BINDING)))
    quad = np.array([(-0.9, -0.9), (0.9, -0.9), (0.9, 0.9), (-0.9, 0.9)], np.float32)
    glEnableVertexAttribArray(0)
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, quad)
    glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
    glUseProgram(prog)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    # new bytes in the buffer reach the next draw
    glBufferSubData(GL_UNIFORM_BUFFER, 64, 16, np.array([0.2, 0.5, 1.0, 1.0], np.float32))
    small = np.array([(-0.3, -0.3), (0.3, -0.3), (0.3, 0.3), (-0.3, 0.3)], np.float32)
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, small)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    record("error-at-end", int(glGetError()))
'''


def test_uniform_blocks_match_mesa(needs_oracle, tmp_path):
    comparison = O.compare_programs(source(UNIFORM_BLOCKS), W, H, error_checking=False)
    assert comparison.oracle.error is None, comparison.oracle.error
    assert comparison.glenv.error is None, comparison.glenv.error
    assert comparison.glenv.records == comparison.oracle.records
    assert comparison.oracle.records["size"] == 80 and comparison.oracle.records["binding-too-big"] == 0x501
    frame = comparison.glenv.frame
    # the background and the two tints (the second from the rewritten buffer), none black
    colors = {tuple(c) for c in np.unique(frame[..., :3].reshape(-1, 3), axis=0)}
    assert len(colors) == 3 and (0, 0, 0) not in colors
    comparison.assert_close(name="modern-uniform-blocks", output_dir=tmp_path)


BUFFER_RANGES = '''
    a, b = glGenBuffers(2)
    glBindBuffer(GL_ARRAY_BUFFER, a)
    glBufferData(GL_ARRAY_BUFFER, np.arange(16, dtype=np.float32), GL_DYNAMIC_DRAW)
    code("map-negative", lambda: glMapBufferRange(GL_ARRAY_BUFFER, -4, 8, GL_MAP_WRITE_BIT))
    code("map-bad-bits", lambda: glMapBufferRange(GL_ARRAY_BUFFER, 0, 8, 0x400 | GL_MAP_WRITE_BIT))
    code("map-no-access", lambda: glMapBufferRange(GL_ARRAY_BUFFER, 0, 8, GL_MAP_INVALIDATE_RANGE_BIT))
    code("map-read-invalidate", lambda: glMapBufferRange(GL_ARRAY_BUFFER, 0, 8, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_RANGE_BIT))
    code("map-flush-read", lambda: glMapBufferRange(GL_ARRAY_BUFFER, 0, 8, GL_MAP_READ_BIT | GL_MAP_FLUSH_EXPLICIT_BIT))
    code("map-past-end", lambda: glMapBufferRange(GL_ARRAY_BUFFER, 60, 8, GL_MAP_WRITE_BIT))
    code("flush-unmapped", lambda: glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4))
    pointer = glMapBufferRange(GL_ARRAY_BUFFER, 8, 16, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT)
    address = pointer if isinstance(pointer, int) else ctypes.cast(pointer, ctypes.c_void_p).value
    ctypes.memmove(address, np.array([-1, -2, -3, -4], np.float32).tobytes(), 16)
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 16)
    record("mapped", int(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED)))
    code("map-twice", lambda: glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT))
    glUnmapBuffer(GL_ARRAY_BUFFER)
    glBindBuffer(GL_COPY_WRITE_BUFFER, b)
    glBufferData(GL_COPY_WRITE_BUFFER, 32, None, GL_STATIC_DRAW)
    code("copy-past-end", lambda: glCopyBufferSubData(GL_ARRAY_BUFFER, GL_COPY_WRITE_BUFFER, 48, 0, 32))
    code("copy-overlap", lambda: glCopyBufferSubData(GL_ARRAY_BUFFER, GL_ARRAY_BUFFER, 0, 8, 16))
    glCopyBufferSubData(GL_ARRAY_BUFFER, GL_COPY_WRITE_BUFFER, 4, 0, 32)
    record("copied", [float(v) for v in np.frombuffer(bytes(glGetBufferSubData(GL_COPY_WRITE_BUFFER, 0, 32)), np.float32)])
    record("error-at-end", int(glGetError()))
'''


def test_buffer_ranges_are_mesas(needs_oracle):
    text = source(BUFFER_RANGES)
    mesa = O.compare_programs(text, 8, 8, error_checking=False).assert_same_records()
    assert mesa["copied"][:4] == [1.0, -1.0, -2.0, -3.0]


INTEGER_ATTRIBUTES = '''
    vs = """#version 330 core
    layout(location = 0) in vec2 p;
    layout(location = 1) in ivec2 cell;
    layout(location = 2) in uint shade;
    flat out vec3 c;
    void main() {
        c = vec3(float(cell.x) / 4.0, float(cell.y) / 3.0, float(shade & 7u) / 7.0);
        gl_Position = vec4(p, 0.0, 1.0);
    }"""
    fs = """#version 330 core
    flat in vec3 c;
    out vec4 color;
    void main() { color = vec4(c, 1.0); }"""
    prog = program(vs, fs)
    corners, cells, shades = [], [], []
    for j in range(3):
        for i in range(4):
            x, y = -0.9 + 0.45 * i, -0.9 + 0.6 * j
            for dx, dy in ((0, 0), (0.4, 0), (0.4, 0.5), (0, 0), (0.4, 0.5), (0, 0.5)):
                corners.append((x + dx, y + dy)); cells.append((i, j)); shades.append(i * 3 + j + 8)
    # client arrays kept alive here: PyOpenGL keeps no reference for glVertexAttribIPointer
    corners, cells, shades = np.array(corners, np.float32), np.array(cells, np.int16), np.array(shades, np.uint32)
    glEnableVertexAttribArray(0)
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, corners)
    glEnableVertexAttribArray(1)
    glVertexAttribIPointer(1, 2, GL_SHORT, 0, cells)
    glEnableVertexAttribArray(2)
    glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, 0, shades)
    code("float-type", lambda: glVertexAttribIPointer(1, 2, GL_FLOAT, 0, np.zeros(4, np.float32)))
    record("size", int(np.ravel(glGetVertexAttribiv(1, GL_VERTEX_ATTRIB_ARRAY_SIZE))[0]))
    glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
    glUseProgram(prog)
    glDrawArrays(GL_TRIANGLES, 0, len(corners))
'''


def test_integer_attributes_match_mesa(needs_oracle, tmp_path):
    comparison = O.compare_programs(source(INTEGER_ATTRIBUTES), W, H, error_checking=False)
    assert comparison.oracle.error is None, comparison.oracle.error
    assert comparison.glenv.error is None, comparison.glenv.error
    assert comparison.glenv.records == comparison.oracle.records == {"float-type": 0x500, "size": 2}
    frame = comparison.glenv.frame
    assert len(np.unique(frame[..., :3].reshape(-1, 3), axis=0)) == 13  # twelve cells and the background
    comparison.assert_close(name="modern-integer-attributes", output_dir=tmp_path)


TEX_STORAGE = '''
    code("default-object", lambda: glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 8))
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    code("bad-target", lambda: glTexStorage2D(GL_TEXTURE_3D, 1, GL_RGBA8, 8, 8))
    code("unsized", lambda: glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA, 8, 8))
    code("zero-levels", lambda: glTexStorage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8))
    code("too-many-levels", lambda: glTexStorage2D(GL_TEXTURE_2D, 5, GL_RGBA8, 8, 8))
    code("zero-width", lambda: glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 0, 8))
    record("immutable-before", int(glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_IMMUTABLE_FORMAT)))
    glTexStorage2D(GL_TEXTURE_2D, 3, GL_RGBA8, 32, 16)
    record("immutable", [int(glGetTexParameteriv(GL_TEXTURE_2D, p)) for p in (GL_TEXTURE_IMMUTABLE_FORMAT, GL_TEXTURE_IMMUTABLE_LEVELS)])
    record("level2", [int(glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, p)) for p in (GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT)])
    record("level3", int(glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH)))
    code("again", lambda: glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 8))
    code("teximage", lambda: glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, None))
    # levels filled by glTexSubImage2D, three levels only: complete under the default mipmap filter
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 32, 16, GL_RGBA, GL_UNSIGNED_BYTE, checker(32, (250, 60, 0, 255), (0, 60, 250, 255), 4)[:16])
    glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 16, 8, GL_RGBA, GL_UNSIGNED_BYTE, np.full((8, 16, 4), (40, 200, 40, 255), np.uint8))
    glTexSubImage2D(GL_TEXTURE_2D, 2, 0, 0, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, np.full((4, 8, 4), (200, 200, 40, 255), np.uint8))
    glClearColor(0.1, 0.1, 0.1, 1); glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    for x0, x1, scale in ((-0.95, 0.35, 1.0), (0.4, 0.95, 2.0), (-0.95, -0.6, 8.0)):
        glBegin(GL_QUADS)
        for s, t, x, y in ((0, 0, x0, -0.9), (scale, 0, x1, -0.9), (scale, scale, x1, 0.9), (0, scale, x0, 0.9)):
            glTexCoord2f(s, t); glVertex2f(x, y)
        glEnd()
    record("error-at-end", int(glGetError()))
'''


def test_tex_storage_matches_mesa(needs_oracle, tmp_path):
    comparison = O.compare_programs(source(TEX_STORAGE), W, H, error_checking=False)
    assert comparison.oracle.error is None, comparison.oracle.error
    assert comparison.glenv.error is None, comparison.glenv.error
    assert comparison.glenv.records == comparison.oracle.records
    assert comparison.oracle.records["immutable"] == [1, 3] and comparison.oracle.records["unsized"] == 0x500
    frame = comparison.glenv.frame
    assert len(np.unique(frame[..., :3].reshape(-1, 3), axis=0)) > 20  # textured through its levels
    comparison.assert_close(name="modern-tex-storage", output_dir=tmp_path)
