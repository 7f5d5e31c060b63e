"""GLSL 1.10 / 1.20 programs on glenv against Mesa's compatibility profile: the same PyOpenGL
calls (glCreateShader … glUseProgram, glUniform*) on both, frames within RMS <= 2 and <= 0.5%
of pixels off by more than 8 levels at 192x160, and what the programs record (statuses,
locations, uniform values) equal."""
import textwrap

import numpy as np
import pytest

from glenv import oracle as O

W, H = 192, 160

pytestmark = pytest.mark.usefixtures("needs_oracle")

PRELUDE = '''
import math
import numpy as np
from OpenGL.GL import *

def perspective(fovy=40.0, near=1.0, far=20.0):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    top = near * math.tan(math.radians(fovy) / 2)
    aspect = WIDTH / HEIGHT
    glFrustum(-top * aspect, top * aspect, -top, top, near, far)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)

def sphere(radius=1.0, slices=32, stacks=20, x=0.0):
    for j in range(stacks):
        t0, t1 = math.pi * j / stacks - math.pi / 2, math.pi * (j + 1) / stacks - math.pi / 2
        glBegin(GL_QUAD_STRIP)
        for i in range(slices + 1):
            p = 2 * math.pi * i / slices
            for t in (t1, t0):
                nx, ny, nz = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                glTexCoord2f(i / slices, (t + math.pi / 2) / math.pi)
                glNormal3f(nx, ny, nz)
                glVertex3f(x + radius * nx, radius * ny, radius * nz)
        glEnd()

def shader(kind, source):
    s = glCreateShader(kind)
    glShaderSource(s, source)
    glCompileShader(s)
    return s

def program(vertex=None, fragment=None, check=True):
    p = glCreateProgram()
    for kind, source in ((GL_VERTEX_SHADER, vertex), (GL_FRAGMENT_SHADER, fragment)):
        if source is not None:
            s = shader(kind, source)
            if check:
                assert glGetShaderiv(s, GL_COMPILE_STATUS), glGetShaderInfoLog(s)
            glAttachShader(p, s)
    glLinkProgram(p)
    if check:
        assert glGetProgramiv(p, GL_LINK_STATUS), glGetProgramInfoLog(p)
    return p

def light(position=(2.0, 3.0, 4.0, 1.0)):
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.1, 0.1, 0.15, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.9, 0.8, 0.7, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.5, 0.9, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)

def uniform(p, name, n=1, integer=False):
    """glGetUniform{i,f}v into an array of n (PyOpenGL takes the output array)."""
    out = np.zeros(n, dtype=np.int32 if integer else np.float32)
    (glGetUniformiv if integer else glGetUniformfv)(p, glGetUniformLocation(p, name), out)
    return out

def checker(size=16):
    rows = [[(255, 255, 255, 255) if (i // 4 + j // 4) % 2 else (200, 40, 30, 255) for i in range(size)]
            for j in range(size)]
    return np.array(rows, dtype=np.uint8)
'''


def run(body, name, **tolerances):
    source = PRELUDE + "\n\ndef draw():\n" + textwrap.indent(textwrap.dedent(body), "    ")
    comparison = O.compare_programs(source, W, H, **tolerances)
    stats = comparison.assert_close(name=f"glsl-{name}")
    assert comparison.oracle.frame[..., :3].any(), f"{name}: Mesa drew nothing"
    mesa, ours = comparison.oracle.records, comparison.glenv.records
    assert list(ours) == list(mesa)
    for key, expected in mesa.items():
        if isinstance(expected, (str, bytes)):
            assert ours[key] == expected, key
        else:
            np.testing.assert_allclose(np.asarray(ours[key], dtype=np.float64),
                                       np.asarray(expected, dtype=np.float64), rtol=1e-6, atol=1e-6, err_msg=key)
    return comparison, stats


PHONG_VS = '''
varying vec3 normal, eye;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    eye = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_Position = ftransform();
}
'''
PHONG_FS = '''
varying vec3 normal, eye;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - eye);
    vec3 e = normalize(-eye);
    vec3 h = normalize(l + e);
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) : 0.0;
    gl_FragColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
        + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;
}
'''


def test_per_pixel_phong_from_light_source_and_material():
    run(f"""
        perspective()
        glEnable(GL_DEPTH_TEST)
        light()
        p = program({PHONG_VS!r}, {PHONG_FS!r})
        glUseProgram(p)
        glRotatef(30, 1, 0, 0)
        sphere(1.3)
        record('current', glGetIntegerv(GL_CURRENT_PROGRAM))
    """, "phong")


def test_cube_map_reflection_with_a_second_texture():
    run("""
        perspective()
        glEnable(GL_DEPTH_TEST)
        glActiveTexture(GL_TEXTURE1)
        cube = glGenTextures(1)
        glBindTexture(GL_TEXTURE_CUBE_MAP, cube)
        # each texel the colour of its direction: continuous across the faces' edges, where a
        # last-bit difference in the reflection vector may pick the neighbouring face
        c = (np.arange(16) + 0.5) / 8 - 1
        sc, tc = np.meshgrid(c, c)
        one = np.ones_like(sc)
        directions = [(one, -tc, -sc), (-one, -tc, sc), (sc, one, tc), (sc, -one, -tc), (sc, -tc, one), (-sc, -tc, -one)]
        for face, d in enumerate(directions):
            d = np.stack(d, -1)
            d = d / np.linalg.norm(d, axis=-1, keepdims=True)
            image = ((0.5 + 0.5 * d) * 255).astype(np.uint8)
            image[..., 0] = image[..., 0] // 2 + np.uint8(100) * ((np.arange(16) // 4) % 2)[None, :]
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE,
                         np.ascontiguousarray(image))
        for pname, value in ((GL_TEXTURE_MIN_FILTER, GL_LINEAR), (GL_TEXTURE_MAG_FILTER, GL_LINEAR),
                             (GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE), (GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)):
            glTexParameteri(GL_TEXTURE_CUBE_MAP, pname, value)
        glActiveTexture(GL_TEXTURE0)
        decal = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, decal)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker())
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        p = program('''
            varying vec3 n, e;
            void main() {
                n = gl_NormalMatrix * gl_Normal;
                e = vec3(gl_ModelViewMatrix * gl_Vertex);
                gl_TexCoord[0] = gl_MultiTexCoord0 * vec4(4.0, 2.0, 1.0, 1.0);
                gl_Position = ftransform();
            }''', '''
            uniform samplerCube env;
            uniform sampler2D decal;
            varying vec3 n, e;
            void main() {
                vec3 r = reflect(normalize(e), normalize(n));
                vec4 base = texture2D(decal, gl_TexCoord[0].st);
                gl_FragColor = mix(textureCube(env, r), base, 0.35);
            }''')
        glUseProgram(p)
        glUniform1i(glGetUniformLocation(p, 'env'), 1)
        glUniform1i(glGetUniformLocation(p, 'decal'), 0)
        record('env', uniform(p, 'env', integer=True))
        sphere(1.4)
    """, "cube-reflection")


def test_fragment_only_program_over_fixed_function_lighting():
    run("""
        perspective()
        glEnable(GL_DEPTH_TEST)
        light()
        glEnable(GL_TEXTURE_2D)
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker())
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glMatrixMode(GL_TEXTURE)
        glScalef(3.0, 2.0, 1.0)
        glMatrixMode(GL_MODELVIEW)
        p = program(None, '''
            uniform sampler2D tex;
            void main() {
                vec4 t = texture2D(tex, gl_TexCoord[0].st);
                gl_FragColor = vec4(gl_Color.rgb * t.rgb + vec3(0.05, 0.0, 0.1), 1.0);
            }''')
        glUseProgram(p)
        sphere(1.4)
        record('attached', glGetProgramiv(p, GL_ATTACHED_SHADERS))
    """, "fragment-only")


def test_vertex_only_program_over_fixed_function_texturing():
    run("""
        perspective()
        glEnable(GL_TEXTURE_2D)
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker())
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        p = program('''
            uniform float wave;
            void main() {
                vec4 v = gl_Vertex;
                v.y += wave * sin(3.0 * v.x);
                gl_FrontColor = vec4(0.5 + 0.5 * gl_Normal, 1.0);
                gl_TexCoord[0] = gl_MultiTexCoord0 * 2.0;
                gl_Position = gl_ModelViewProjectionMatrix * v;
            }''')
        glUseProgram(p)
        glUniform1f(glGetUniformLocation(p, 'wave'), 0.3)
        sphere(1.3)
    """, "vertex-only")


def test_program_and_fixed_function_in_one_frame_and_display_lists():
    run(f"""
        perspective()
        glEnable(GL_DEPTH_TEST)
        light()
        p = program({PHONG_VS!r}, {PHONG_FS!r})
        toon = program('''
            void main() {{ gl_FrontColor = gl_Color; gl_Position = ftransform(); }}''', '''
            uniform vec3 tint;
            void main() {{ gl_FragColor = vec4(floor(gl_Color.rgb * 3.0) / 3.0 + tint, 1.0); }}''')
        scene = glGenLists(1)
        glNewList(scene, GL_COMPILE)
        glUseProgram(p)
        sphere(0.8, x=-1.3)
        glUseProgram(0)
        sphere(0.8, x=1.3)
        glUseProgram(toon)
        glUniform3f(glGetUniformLocation(toon, 'tint'), 0.1, 0.0, 0.2)
        glDisable(GL_LIGHTING)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0, 0); glVertex3f(-0.6, -1.5, 0.5)
        glColor3f(0, 1, 0); glVertex3f(0.6, -1.5, 0.5)
        glColor3f(0, 0, 1); glVertex3f(0.0, 0.2, 0.5)
        glEnd()
        glUseProgram(0)
        glEndList()
        record('before', glGetIntegerv(GL_CURRENT_PROGRAM))
        glUseProgram(toon)
        glUniform3f(glGetUniformLocation(toon, 'tint'), 0.5, 0.5, 0.5)
        glUseProgram(0)
        glCallList(scene)
        record('after', glGetIntegerv(GL_CURRENT_PROGRAM))
        record('tint', uniform(toon, 'tint', 3))
    """, "mixed-lists")


def test_uniforms_of_every_type():
    comparison, _ = run("""
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        p = program('''
            void main() { gl_TexCoord[0] = gl_MultiTexCoord0; gl_Position = ftransform(); }''', '''
            uniform float f; uniform vec2 f2; uniform vec3 f3; uniform vec4 f4;
            uniform int i; uniform ivec2 i2; uniform ivec3 i3; uniform ivec4 i4;
            uniform bool b; uniform bvec2 b2;
            uniform mat2 m2; uniform mat3 m3; uniform mat4 m4;
            uniform float weights[3];
            uniform vec4 colors[2];
            struct Light { vec3 color; float power; };
            uniform Light lights[2];
            void main() {
                vec2 t = gl_TexCoord[0].st;
                int band = int(t.x * 8.0);
                vec3 c;
                if (band == 0) c = vec3(f, f2);
                else if (band == 1) c = f3 * f4.w + f4.xyz * 0.1;
                else if (band == 2) c = vec3(float(i) / 8.0, vec2(i2) / 8.0);
                else if (band == 3) c = vec3(i3 + i4.xyz) / 16.0;
                else if (band == 4) c = vec3(b ? 1.0 : 0.0, b2.x ? 0.5 : 0.0, b2.y ? 0.5 : 0.0);
                else if (band == 5) c = vec3(m2 * vec2(t.y, 1.0 - t.y), 0.3) * 0.5 + (m3 * vec3(t, 1.0)) * 0.2;
                else if (band == 6) c = (m4 * vec4(t, 0.5, 1.0)).xyz * 0.4 + vec3(weights[0], weights[1], weights[2]);
                else c = colors[1].rgb * 0.5 + colors[0].rgb * 0.2 + lights[1].color * lights[1].power;
                gl_FragColor = vec4(c, 1.0);
            }''')
        glUseProgram(p)
        loc = lambda name: glGetUniformLocation(p, name)
        glUniform1f(loc('f'), 0.25); glUniform2f(loc('f2'), 0.5, 0.75); glUniform3fv(loc('f3'), 1, (0.1, 0.2, 0.3))
        glUniform4f(loc('f4'), 0.9, 0.8, 0.7, 2.0)
        glUniform1i(loc('i'), 3); glUniform2i(loc('i2'), 5, 7); glUniform3iv(loc('i3'), 1, (1, 2, 3))
        glUniform4i(loc('i4'), 4, 8, 12, 1)
        glUniform1i(loc('b'), 1); glUniform2f(loc('b2'), 0.0, 1.0)
        glUniformMatrix2fv(loc('m2'), 1, GL_FALSE, (0.9, 0.1, 0.2, 0.8))
        glUniformMatrix3fv(loc('m3'), 1, GL_TRUE, (0.5, 0.0, 0.1, 0.0, 0.7, 0.2, 0.3, 0.1, 0.9))
        glUniformMatrix4fv(loc('m4'), 1, GL_FALSE, (1, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0.1, 0.2, 0.3, 1))
        glUniform1fv(loc('weights'), 3, (0.1, 0.2, 0.3))
        glUniform1f(loc('weights[2]'), 0.6)
        glUniform4fv(loc('colors'), 2, (1, 0, 0, 1, 0.2, 0.9, 0.4, 1))
        glUniform3f(loc('lights[1].color'), 0.3, 0.2, 0.1)
        glUniform1f(loc('lights[1].power'), 1.5)
        sizes = {'f': 1, 'f2': 2, 'f3': 3, 'f4': 4, 'm2': 4, 'm3': 9, 'm4': 16, 'weights[1]': 1, 'weights[2]': 1,
                 'colors[1]': 4, 'lights[1].color': 3}
        for name, n in sizes.items():
            record(name, uniform(p, name, n))
        for name, n in (('i', 1), ('i2', 2), ('i3', 3), ('i4', 4), ('b', 1), ('b2', 2)):
            record(name, uniform(p, name, n, integer=True))
        record('missing', loc('nothing'))
        record('gl_name', loc('gl_ModelViewMatrix'))
        record('active', glGetProgramiv(p, GL_ACTIVE_UNIFORMS))
        glBegin(GL_QUADS)
        glTexCoord2f(0, 0); glVertex2f(-1, -1)
        glTexCoord2f(1, 0); glVertex2f(1, -1)
        glTexCoord2f(1, 1); glVertex2f(1, 1)
        glTexCoord2f(0, 1); glVertex2f(-1, 1)
        glEnd()
    """, "uniforms")
    assert comparison.glenv.records["missing"] == -1


def test_generic_attributes_through_pointers_and_immediate_mode():
    run("""
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        glBindAttribLocation_done = None
        vs = '''
            attribute vec2 position;
            attribute vec3 tint;
            attribute float weight;
            varying vec3 color;
            void main() {
                color = tint * weight;
                gl_Position = vec4(position, 0.0, 1.0);
            }'''
        fs = '''
            varying vec3 color;
            void main() { gl_FragColor = vec4(color, 1.0); }'''
        p = glCreateProgram()
        for kind, source in ((GL_VERTEX_SHADER, vs), (GL_FRAGMENT_SHADER, fs)):
            glAttachShader(p, shader(kind, source))
        glBindAttribLocation(p, 0, 'position')
        glBindAttribLocation(p, 5, 'tint')
        glLinkProgram(p)
        record('link', glGetProgramiv(p, GL_LINK_STATUS))
        record('tint', glGetAttribLocation(p, 'tint'))
        record('position', glGetAttribLocation(p, 'position'))
        weight = glGetAttribLocation(p, 'weight')
        glUseProgram(p)
        positions = np.array([-0.9, -0.9, 0.0, -0.9, -0.45, 0.8], dtype=np.float32)
        tints = np.array([255, 0, 0, 0, 255, 0, 0, 0, 255], dtype=np.uint8)
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, positions)
        glVertexAttribPointer(5, 3, GL_UNSIGNED_BYTE, GL_TRUE, 0, tints)
        glEnableVertexAttribArray(0)
        glEnableVertexAttribArray(5)
        glVertexAttrib1f(weight, 0.8)
        glDrawArrays(GL_TRIANGLES, 0, 3)
        glDisableVertexAttribArray(0)
        glDisableVertexAttribArray(5)
        glBegin(GL_TRIANGLES)
        glVertexAttrib3f(5, 1.0, 1.0, 0.0); glVertexAttrib1f(weight, 1.0); glVertexAttrib2f(0, 0.1, -0.9)
        glVertexAttrib3f(5, 0.0, 1.0, 1.0); glVertexAttrib2f(0, 0.9, -0.9)
        glVertexAttrib3f(5, 1.0, 0.0, 1.0); glVertexAttrib1f(weight, 0.5); glVertexAttrib2f(0, 0.5, 0.8)
        glEnd()
    """, "generic-attributes")


def test_compile_and_link_errors_as_mesa_reports_them():
    comparison, _ = run("""
        glClearColor(0.2, 0.3, 0.4, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        bad = glCreateShader(GL_FRAGMENT_SHADER)
        glShaderSource(bad, ['void main() {\\n', '    vec4 c = vec4(1.0)\\n', '    gl_FragColor = c;\\n}\\n'])
        glCompileShader(bad)
        record('compiled', glGetShaderiv(bad, GL_COMPILE_STATUS))
        log = glGetShaderInfoLog(bad).decode()
        record('log_lines', sorted(set(int(n) for n in __import__('re').findall(r'0:(\\d+)\\(', log))))
        record('has_log', int(glGetShaderiv(bad, GL_INFO_LOG_LENGTH) > 1))
        undeclared = glCreateShader(GL_VERTEX_SHADER)
        glShaderSource(undeclared, 'void main() {\\n  gl_Position = ftransform();\\n  gl_FrontColor = colour;\\n}')
        glCompileShader(undeclared)
        record('undeclared', glGetShaderiv(undeclared, GL_COMPILE_STATUS))
        record('undeclared_lines', sorted(set(int(n) for n in
               __import__('re').findall(r'0:(\\d+)\\(', glGetShaderInfoLog(undeclared).decode()))))
        p = glCreateProgram()
        glAttachShader(p, bad)
        glLinkProgram(p)
        record('linked', glGetProgramiv(p, GL_LINK_STATUS))
        record('link_log', int(len(glGetProgramInfoLog(p)) > 0))
        vs = shader(GL_VERTEX_SHADER, 'varying float k;\\nvoid main() { k = 1.0; gl_Position = ftransform(); }')
        fs = shader(GL_FRAGMENT_SHADER, 'varying vec3 k;\\nvoid main() { gl_FragColor = vec4(k, 1.0); }')
        mismatch = glCreateProgram()
        glAttachShader(mismatch, vs)
        glAttachShader(mismatch, fs)
        glLinkProgram(mismatch)
        record('mismatch', glGetProgramiv(mismatch, GL_LINK_STATUS))
        record('mismatch_log', int(len(glGetProgramInfoLog(mismatch)) > 0))
        try:
            glUseProgram(mismatch)
        except GLError as exc:
            record('use_error', exc.err)
        nomain = shader(GL_VERTEX_SHADER, 'float helper() { return 1.0; }')
        record('nomain_compiled', glGetShaderiv(nomain, GL_COMPILE_STATUS))
        lonely = glCreateProgram()
        glAttachShader(lonely, nomain)
        glLinkProgram(lonely)
        record('nomain_linked', glGetProgramiv(lonely, GL_LINK_STATUS))
        record('nomain_log', glGetProgramInfoLog(lonely))
        for call, args in ((glCompileShader, (p,)), (glAttachShader, (p, p)), (glGetShaderiv, (12345, GL_COMPILE_STATUS)),
                           (glCreateShader, (GL_TEXTURE_2D,))):
            try:
                call(*args)
            except GLError as exc:
                record(f'error_{call.__name__}', exc.err)
        record('is', (int(glIsShader(bad)), int(glIsProgram(p)), int(glIsShader(p)), int(glIsProgram(bad))))
    """, "errors")
    mesa = comparison.oracle.records
    assert mesa["compiled"] == 0 and mesa["linked"] == 0 and mesa["mismatch"] == 0
    assert mesa["log_lines"] and mesa["undeclared_lines"] == [3]


def test_lists_with_attributes_two_side_point_size_and_alpha_test():
    run("""
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        p = program('''
            attribute float heat;
            void main() {
                gl_FrontColor = vec4(heat, 0.2, 1.0 - heat, heat);
                gl_BackColor = vec4(0.1, heat, 0.1, 1.0);
                gl_PointSize = 4.0 + 6.0 * heat;
                gl_Position = ftransform();
            }''', '''
            void main() { gl_FragColor = gl_Color; }''')
        heat = glGetAttribLocation(p, 'heat')
        record('heat', int(heat > 0))
        strip = glGenLists(1)
        glNewList(strip, GL_COMPILE)
        glUseProgram(p)
        glBegin(GL_QUAD_STRIP)
        for i in range(9):
            glVertexAttrib1f(heat, i / 8.0)
            glVertex2f(-0.9 + 0.2 * i, 0.3)
            glVertex2f(-0.9 + 0.2 * i, 0.9)
        glEnd()
        glUseProgram(0)
        glEndList()
        glCallList(strip)
        glUseProgram(p)
        glEnable(GL_VERTEX_PROGRAM_TWO_SIDE)
        glBegin(GL_TRIANGLES)  # clockwise: a back face, coloured by gl_BackColor
        glVertexAttrib1f(heat, 0.9)
        glVertex2f(-0.9, -0.2); glVertex2f(-0.3, 0.2); glVertex2f(-0.3, -0.2)
        glEnd()
        glDisable(GL_VERTEX_PROGRAM_TWO_SIDE)
        glEnable(GL_VERTEX_PROGRAM_POINT_SIZE)
        glBegin(GL_POINTS)
        for i in range(6):
            glVertexAttrib1f(heat, i / 5.0)
            glVertex2f(0.0 + 0.15 * i, 0.0)
        glEnd()
        glDisable(GL_VERTEX_PROGRAM_POINT_SIZE)
        glEnable(GL_ALPHA_TEST)
        glAlphaFunc(GL_GREATER, 0.5)  # applies after the fragment shader in GL 2.x
        glBegin(GL_QUADS)
        glVertexAttrib1f(heat, 0.0); glVertex2f(-0.9, -0.9); glVertex2f(0.9, -0.9)
        glVertexAttrib1f(heat, 1.0); glVertex2f(0.9, -0.4); glVertex2f(-0.9, -0.4)
        glEnd()
        glDisable(GL_ALPHA_TEST)
        glUseProgram(0)
    """, "attributes-lists-two-side")


def test_user_clip_planes_under_programs():
    # Mesa clips a user vertex shader's output against gl_ClipVertex, or gl_Position when the
    # shader does not write it; a fragment-only program keeps fixed function's clipping
    run("""
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-2, 2, -2, 2, -2, 2)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0.5, 0, 0); glScalef(0.5, 1, 1)
        glClipPlane(GL_CLIP_PLANE0, (1.0, 0.0, 0.0, 0.0))
        glClipPlane(GL_CLIP_PLANE2, (0.2, 1.0, 0.0, 0.3))
        glEnable(GL_CLIP_PLANE0)
        glEnable(GL_CLIP_PLANE2)
        plain = program('void main() { gl_FrontColor = vec4(1.0, 0.5, 0.0, 1.0); gl_Position = ftransform(); }')
        clip_vertex = program('''void main() {
            gl_FrontColor = vec4(0.0, 0.5, 1.0, 1.0);
            gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;
            gl_Position = ftransform();
        }''')
        fragment = program(None, 'void main() { gl_FragColor = vec4(0.3, 1.0, 0.3, 1.0); }')
        for y, p in ((-1.9, plain), (-0.9, clip_vertex), (0.1, fragment), (1.1, 0)):
            glUseProgram(p)
            glBegin(GL_QUADS)
            glVertex2f(-3, y); glVertex2f(3, y); glVertex2f(3, y + 0.8); glVertex2f(-3, y + 0.8)
            glEnd()
        glUseProgram(0)
    """, "clip-planes")


def test_raster_position_through_the_vertex_shader():
    run("""
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        p = program('''
            uniform vec2 shift;
            void main() {
                gl_FrontColor = vec4(0.2, 0.9, 0.4, 1.0) * gl_Color;
                gl_TexCoord[0] = gl_MultiTexCoord0 * 2.0;
                gl_Position = ftransform() + vec4(shift, 0.0, 0.0);
            }''')
        glUseProgram(p)
        glUniform2f(glGetUniformLocation(p, 'shift'), 0.25, -0.125)
        glColor3f(1.0, 0.5, 1.0)
        glTexCoord2f(0.25, 0.5)
        glRasterPos2f(-0.5, 0.25)
        record('position', glGetFloatv(GL_CURRENT_RASTER_POSITION))
        record('color', glGetFloatv(GL_CURRENT_RASTER_COLOR))
        record('texcoords', glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS))
        record('valid', glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID))
        glUseProgram(0)
        pattern = np.full((16, 4), 0xA5, dtype=np.uint8)
        glBitmap(32, 16, 0, 0, 0, 0, pattern)
    """, "raster-position")


BUILTIN_EXPRESSIONS = [
    "gl_ModelViewMatrix[3] * 0.5 + 0.5", "gl_ProjectionMatrix[0] * 0.4 + 0.3",
    "gl_ModelViewProjectionMatrix[1] * 0.3 + 0.5", "gl_ModelViewMatrixInverse[3] * 0.2 + 0.5",
    "gl_ModelViewMatrixTranspose[0] * 0.5 + 0.5", "gl_ModelViewMatrixInverseTranspose[1] * 0.5 + 0.5",
    "vec4(gl_NormalMatrix[0] * 0.5 + 0.5, gl_NormalScale * 0.5)", "gl_TextureMatrix[1][3] * 0.5 + 0.5",
    "gl_TextureMatrixInverse[1][0] * 0.5 + 0.5", "gl_LightSource[1].position * 0.1 + 0.5",
    "gl_LightSource[1].halfVector * 0.5 + 0.5", "vec4(gl_LightSource[1].spotDirection * 0.5 + 0.5, 1.0)",
    "vec4(gl_LightSource[1].spotExponent / 64.0, gl_LightSource[1].spotCutoff / 180.0,"
    " gl_LightSource[1].spotCosCutoff, 1.0)",
    "vec4(gl_LightSource[1].constantAttenuation, gl_LightSource[1].linearAttenuation,"
    " gl_LightSource[1].quadraticAttenuation, 1.0) * 0.5",
    "gl_LightSource[0].diffuse * 0.5 + gl_LightSource[1].ambient", "gl_LightModel.ambient",
    "gl_FrontLightModelProduct.sceneColor", "gl_BackLightModelProduct.sceneColor",
    "gl_FrontLightProduct[1].diffuse + gl_FrontLightProduct[1].specular * 0.5",
    "gl_BackLightProduct[0].ambient * 2.0", "gl_FrontMaterial.emission + vec4(gl_FrontMaterial.shininess / 128.0)",
    "gl_BackMaterial.diffuse", "vec4(gl_Fog.density, gl_Fog.start / 10.0, gl_Fog.end / 10.0, gl_Fog.scale)",
    "gl_Fog.color", "gl_EyePlaneS[0] * 0.5 + 0.5", "gl_ObjectPlaneT[1] * 0.5 + 0.5", "gl_TextureEnvColor[1]",
    "gl_ClipPlane[1] * 0.5 + 0.5", "vec4(gl_Point.size / 16.0, gl_DepthRange.near, gl_DepthRange.far, 1.0)",
]


def test_builtin_uniform_values_match_mesa():
    exprs = repr(BUILTIN_EXPRESSIONS)
    run(f"""
        glMatrixMode(GL_TEXTURE); glActiveTexture(GL_TEXTURE1); glTranslatef(0.2, -0.3, 0.1); glRotatef(30, 0, 0, 1)
        glActiveTexture(GL_TEXTURE0)
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.8, 0.6, -0.5, 0.7, 1.0, 10.0)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0.1, -0.2, -3.0); glRotatef(20, 1, 1, 0); glScalef(1.0, 1.5, 0.8)
        glLightfv(GL_LIGHT1, GL_POSITION, (1.0, 2.0, 3.0, 1.0))
        glLightfv(GL_LIGHT1, GL_AMBIENT, (0.1, 0.2, 0.3, 1.0))
        glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.5, 0.6, 0.7, 1.0))
        glLightfv(GL_LIGHT1, GL_SPECULAR, (0.3, 0.2, 0.1, 1.0))
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, (0.0, -1.0, -1.0))
        glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 12.0)
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40.0)
        glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.5)
        glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.25)
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.3, 0.2, 0.1, 1.0))
        glMaterialfv(GL_FRONT, GL_EMISSION, (0.1, 0.0, 0.2, 1.0))
        glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.7, 0.3, 0.5))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.5, 0.4, 1.0))
        glMaterialf(GL_FRONT, GL_SHININESS, 42.0)
        glFogf(GL_FOG_DENSITY, 0.7); glFogf(GL_FOG_START, 2.0); glFogf(GL_FOG_END, 7.0)
        glFogfv(GL_FOG_COLOR, (0.4, 0.5, 0.6, 1.0))
        glTexGenfv(GL_S, GL_EYE_PLANE, (0.5, -0.25, 0.1, 0.3))
        glActiveTexture(GL_TEXTURE1)
        glTexGenfv(GL_T, GL_OBJECT_PLANE, (-0.2, 0.4, 0.6, -0.1))
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.9, 0.1, 0.5, 0.7))
        glActiveTexture(GL_TEXTURE0)
        glClipPlane(GL_CLIP_PLANE1, (0.3, -0.6, 0.2, 0.4))
        glPointSize(5.0)
        glDepthRange(0.1, 0.8)
        glColorMaterial(GL_BACK, GL_AMBIENT)  # before the enable: Mesa applies an enable lazily, at the next draw
        glEnable(GL_COLOR_MATERIAL)
        glColor4f(0.6, 0.3, 0.9, 1.0)
        expressions = {exprs}
        glMatrixMode(GL_MODELVIEW); glPushMatrix()
        programs = [program(
            'varying vec4 c; void main() {{ c = clamp(' + e + ', 0.0, 1.0); gl_Position = gl_Vertex; }}',
            'varying vec4 c; void main() {{ gl_FragColor = vec4(c.rgb, 1.0) * 0.5 + vec4(0.0, 0.0, c.a * 0.5, 0.5); }}')
            for e in expressions]
        for i, p in enumerate(programs):
            glUseProgram(p)
            x, y = -1.0 + 2.0 * (i % 6) / 6.0, -1.0 + 2.0 * (i // 6) / 5.0
            glBegin(GL_QUADS)
            glVertex2f(x, y); glVertex2f(x + 0.3, y); glVertex2f(x + 0.3, y + 0.35); glVertex2f(x, y + 0.35)
            glEnd()
        glUseProgram(0)
        glPopMatrix()
    """, "builtin-values")


def test_failed_relink_keeps_the_executable_in_use():
    run("""
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        vs = shader(GL_VERTEX_SHADER, 'varying float k; void main() { k = 0.8; gl_Position = ftransform(); }')
        fs = shader(GL_FRAGMENT_SHADER, 'varying float k; void main() { gl_FragColor = vec4(k, 0.3, 1.0 - k, 1.0); }')
        p = glCreateProgram()
        glAttachShader(p, vs)
        glAttachShader(p, fs)
        glLinkProgram(p)
        glUseProgram(p)
        glRectf(-0.9, -0.9, 0.0, 0.9)
        glDetachShader(p, fs)
        glAttachShader(p, shader(GL_FRAGMENT_SHADER, 'varying vec2 k; void main() { gl_FragColor = vec4(k, 0.0, 1.0); }'))
        glLinkProgram(p)
        record('relinked', glGetProgramiv(p, GL_LINK_STATUS))
        glRectf(0.1, -0.9, 0.9, 0.9)  # still the first executable
        glUseProgram(0)
    """, "failed-relink")


def test_stipple_under_programs():
    run("""
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        pattern = np.array([(0xF0F0F0F0 if (row // 4) % 2 else 0x0FF00FF0) for row in range(32)], '>u4')
        glPolygonStipple(pattern.tobytes())
        glEnable(GL_POLYGON_STIPPLE)
        fragment = program(None, 'void main() { gl_FragColor = vec4(gl_Color.rgb, 1.0) * 0.8 + 0.2; }')
        vertex = program('void main() { gl_FrontColor = vec4(0.2, 0.4, 1.0, 1.0); gl_Position = ftransform(); }')
        glUseProgram(fragment)
        glColor3f(1.0, 0.3, 0.1)
        glRectf(-0.9, -0.9, -0.05, 0.4)
        glUseProgram(vertex)
        glBegin(GL_QUADS)
        glVertex2f(0.05, -0.9); glVertex2f(0.9, -0.8); glVertex2f(0.85, 0.4); glVertex2f(0.1, 0.3)
        glEnd()
        glDisable(GL_POLYGON_STIPPLE)
        glLineStipple(2, 0x33FF)
        glEnable(GL_LINE_STIPPLE)
        glUseProgram(fragment)
        glBegin(GL_LINES)
        glColor3f(0.1, 1.0, 0.2); glVertex2f(-0.9, 0.6); glVertex2f(0.9, 0.8)
        glEnd()
        glDisable(GL_LINE_STIPPLE)
        glUseProgram(0)
    """, "stipple")


def test_generic_attributes_from_buffer_objects():
    run("""
        import ctypes
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        p = glCreateProgram()
        glAttachShader(p, shader(GL_VERTEX_SHADER, '''
            attribute vec3 position;
            attribute vec4 tint;
            varying vec4 color;
            void main() { color = tint; gl_Position = gl_ModelViewProjectionMatrix * vec4(position, 1.0); }'''))
        glAttachShader(p, shader(GL_FRAGMENT_SHADER, 'varying vec4 color; void main() { gl_FragColor = color; }'))
        glBindAttribLocation(p, 1, 'position')
        glBindAttribLocation(p, 2, 'tint')
        glLinkProgram(p)
        glUseProgram(p)
        # interleaved: x, y, z as floats, then r, g, b, a as normalized bytes (16 bytes a vertex)
        vertices = [(-0.9, -0.9, 0.0, (255, 0, 0, 255)), (0.9, -0.8, 0.0, (0, 255, 0, 255)),
                    (0.8, 0.9, 0.0, (0, 0, 255, 255)), (-0.8, 0.7, 0.0, (255, 255, 0, 255))]
        data = bytearray()
        for x, y, z, rgba in vertices:
            data += np.array([x, y, z], np.float32).tobytes() + bytes(rgba)
        vbo = glGenBuffers(1)
        glBindBuffer(GL_ARRAY_BUFFER, vbo)
        glBufferData(GL_ARRAY_BUFFER, len(data), bytes(data), GL_STATIC_DRAW)
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 16, ctypes.c_void_p(0))
        glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 16, ctypes.c_void_p(12))
        glBindBuffer(GL_ARRAY_BUFFER, 0)
        glEnableVertexAttribArray(1)
        glEnableVertexAttribArray(2)
        glVertexPointer(3, GL_FLOAT, 16, np.frombuffer(bytes(data), np.uint8))  # GL 2.x: a vertex array must be on
        glEnableClientState(GL_VERTEX_ARRAY)
        indices = glGenBuffers(1)
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices)
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, 6, np.array([0, 1, 2, 0, 2, 3], np.uint8), GL_STATIC_DRAW)
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, None)
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)
        out = np.zeros(4, np.int32)
        glGetVertexAttribiv(2, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, out)
        record('binding', out[0] == vbo)
        glDisableClientState(GL_VERTEX_ARRAY)
        glDisableVertexAttribArray(1)
        glDisableVertexAttribArray(2)
        glUseProgram(0)
    """, "generic-vbo")


def test_point_sprites_under_a_fragment_shader():
    run("""
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        p = program('''
            void main() { gl_FrontColor = gl_Color; gl_Position = ftransform(); }''', '''#version 120
            void main() {
                vec2 d = gl_PointCoord - vec2(0.5);
                if (dot(d, d) > 0.25) discard;
                gl_FragColor = vec4(gl_Color.rgb, 1.0) * (1.0 - gl_PointCoord.y * 0.5);
            }''')
        glUseProgram(p)
        glEnable(GL_POINT_SPRITE)
        glPointSize(14.0)
        glBegin(GL_POINTS)
        for i in range(5):
            glColor3f(0.2 * i, 1.0 - 0.2 * i, 0.5)
            glVertex2f(-0.8 + 0.4 * i, 0.1 * i - 0.2)
        glEnd()
        glDisable(GL_POINT_SPRITE)  # (gl_PointCoord of a non-sprite point is undefined in GL)
        glUseProgram(0)
    """, "point-sprites")


def test_fog_coordinate_attribute_and_fixed_function_fog_under_a_vertex_shader():
    run("""
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        p = program('''
            void main() {
                gl_FrontColor = vec4(gl_FogCoord, 0.5, 1.0 - gl_FogCoord, 1.0);
                gl_FogFragCoord = gl_FogCoord * 4.0;
                gl_Position = ftransform();
            }''')
        glUseProgram(p)
        glBegin(GL_QUADS)
        glFogCoordf(0.0); glVertex2f(-0.9, -0.9)
        glFogCoordf(1.0); glVertex2f(0.9, -0.9)
        glFogCoordf(0.5); glVertex2f(0.9, -0.1)
        glFogCoordf(0.25); glVertex2f(-0.9, -0.1)
        glEnd()
        glEnable(GL_FOG)  # fixed function's fog stage reads the shader's gl_FogFragCoord
        glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0); glFogf(GL_FOG_END, 4.0)
        glFogfv(GL_FOG_COLOR, (0.9, 0.9, 0.2, 1.0))
        glBegin(GL_QUADS)
        glFogCoordf(0.0); glVertex2f(-0.9, 0.1)
        glFogCoordf(1.0); glVertex2f(0.9, 0.1)
        glFogCoordf(0.7); glVertex2f(0.9, 0.9)
        glFogCoordf(0.2); glVertex2f(-0.9, 0.9)
        glEnd()
        glDisable(GL_FOG)
        glUseProgram(0)
    """, "fog-coordinate")
