"""The legacy GLSL translator: classic GLSL 1.10 / 1.20 shaders come out as core GLSL that
Mesa's core profile compiles and links, with the built-ins as declared inputs, uniforms and
outputs, and errors on the user's own lines."""
import re

import moderngl
import pytest

from glenv.glsl import StageKey, TranslationError, translate
from glenv.glsl.translate import FRAGMENT, VERTEX, glsl_name, user_name


@pytest.fixture(scope="module")
def mgl():
    ctx = moderngl.create_standalone_context(backend="egl", require=330)
    yield ctx
    ctx.release()


def link(mgl, vertex, fragment, key=StageKey()):
    v, f = translate(vertex, VERTEX, key), translate(fragment, FRAGMENT, key)
    program = mgl.program(vertex_shader=v.source, fragment_shader=f.source)
    names = set(program)
    program.release()
    return v, f, names


PASS_VS = """
void main() {
    gl_FrontColor = gl_Color;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
"""

PHONG_VS = """#version 110
varying vec3 normal;
varying vec3 eye;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    eye = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
"""
PHONG_FS = """#version 110
varying vec3 normal;
varying vec3 eye;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - eye);
    vec3 e = normalize(-eye);
    vec3 r = normalize(-reflect(l, n));
    vec4 ambient = gl_FrontLightProduct[0].ambient;
    vec4 diffuse = clamp(gl_FrontLightProduct[0].diffuse * max(dot(n, l), 0.0), 0.0, 1.0);
    vec4 specular = clamp(gl_FrontLightProduct[0].specular
                          * pow(max(dot(r, e), 0.0), 0.3 * gl_FrontMaterial.shininess), 0.0, 1.0);
    gl_FragColor = gl_FrontLightModelProduct.sceneColor + ambient + diffuse + specular;
}
"""

TOON_FS = """
varying vec3 normal;
void main() {
    float intensity;
    vec4 color;
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position).xyz;
    intensity = (floor(dot(l, n) * 4.0) + 1.0)/4.0;
    color = vec4(intensity*1.0, intensity*0.5, intensity*0.5, intensity*1.0);
    gl_FragColor = color;
}
"""
TOON_VS = """
varying vec3 normal;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
"""

CUBE_VS = """#version 120
varying vec3 reflected;
void main() {
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    reflected = vec3(gl_TextureMatrix[1] * vec4(reflect(normalize(eye.xyz), n), 0.0));
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
"""
CUBE_FS = """#version 120
uniform samplerCube env;
uniform sampler2D decal;
varying vec3 reflected;
void main() {
    vec4 base = texture2D(decal, gl_TexCoord[0].st);
    gl_FragColor = mix(textureCube(env, reflected), base, 0.5 * base.a);
}
"""

FRAGMENT_ONLY = """
uniform sampler2D tex;
uniform mat4 RGBTransformationMatrix;
void main() {
    vec4 color = texture2D(tex, gl_TexCoord[0].st) * gl_Color;
    gl_FragColor = RGBTransformationMatrix * color;
}
"""


def test_phong_links_and_declares_only_the_builtins_it_uses(mgl):
    v, f, names = link(mgl, PHONG_VS, PHONG_FS)
    assert v.attributes == {"gl_Vertex", "gl_Normal"}
    assert v.uniforms == {"gl_NormalMatrix", "gl_ModelViewMatrix", "gl_ModelViewProjectionMatrix"}
    assert f.uniforms == {"gl_LightSource", "gl_FrontLightProduct", "gl_FrontMaterial", "gl_FrontLightModelProduct"}
    assert {"a_position", "a_normal", "glenv_ModelViewProjectionMatrix", "glenv_LightSource[0].position",
            "glenv_FrontMaterial.shininess"} <= names
    assert "uniform glenv_LightModelParameters" not in f.source and "gl_" not in f.source.replace("gl_FrontFacing", "")


def test_toon_shader_of_the_corpus(mgl):
    _, f, names = link(mgl, TOON_VS, TOON_FS)
    assert "glenv_LightSource[0].position" in names
    assert "out vec4 glenv_FragColor" in f.source


def test_cube_map_reflection_with_a_second_texture(mgl):
    v, f, names = link(mgl, CUBE_VS, CUBE_FS)
    assert "glenv_textureCube(env, reflected)" in f.source
    assert {"env", "decal", "a_texcoord0", "glenv_TextureMatrix"} <= names
    assert v.texcoords == {0} and f.texcoords == {0}
    assert "v_texcoord0" in v.outputs and "v_texcoord0" in f.outputs


def test_fragment_only_program_reads_the_fixed_function_interface(mgl):
    f = translate(FRAGMENT_ONLY, FRAGMENT)
    assert f.outputs == {"v_color", "v_texcoord0"}
    _, _, names = link(mgl, PASS_VS, FRAGMENT_ONLY)
    assert {"tex", "RGBTransformationMatrix", "a_color", "a_texcoord0"} <= names


def test_reserved_words_of_330_are_renamed_and_map_back(mgl):
    fs = """
    uniform sampler2D texture;
    uniform float sample;
    float round(float x) { return floor(x + 0.5); }
    void main() { gl_FragColor = texture2D(texture, gl_TexCoord[0].st) * round(sample); }
    """
    _, _, names = link(mgl, PASS_VS, fs)
    assert {"glenv_id_texture", "glenv_id_sample"} <= names
    assert user_name("glenv_id_texture") == "texture" and glsl_name("sample") == "glenv_id_sample"
    assert glsl_name("lights[2].v_x") == "lights[2].glenv_id_v_x"


def test_texture_lookup_family(mgl):
    vs = """
    uniform sampler2D height;
    void main() {
        vec4 h = texture2DLod(height, gl_MultiTexCoord0.st, 0.0) + texture2DProjLod(height, gl_MultiTexCoord0, 1.0);
        gl_Position = ftransform() + vec4(0.0, h.r, 0.0, 0.0);
    }
    """
    fs = """
    uniform sampler1D a; uniform sampler3D b; uniform samplerCube c; uniform sampler2DShadow d;
    uniform sampler1DShadow e;
    void main() {
        vec4 s = texture1D(a, 0.5) + texture1DProj(a, vec2(0.5, 1.0)) + texture1DProj(a, vec4(0.5), 2.0)
            + texture3D(b, vec3(0.5)) + texture3DProj(b, vec4(1.0)) + textureCube(c, vec3(1.0), 1.0)
            + shadow2D(d, vec3(0.5)) + shadow2DProj(d, vec4(0.5)) + shadow1D(e, vec3(0.5))
            + texture2DProj(d2, vec3(1.0));
        gl_FragColor = s;
    }
    """.replace("+ texture2DProj(d2, vec3(1.0))", "")
    link(mgl, vs, fs)


def test_varyings_and_fragdata(mgl):
    vs = """
    void main() {
        gl_FrontColor = gl_Color; gl_BackColor = vec4(1.0) - gl_Color;
        gl_FrontSecondaryColor = gl_SecondaryColor;
        gl_FogFragCoord = gl_FogCoord;
        for (int i = 0; i < 2; i++) gl_TexCoord[i] = gl_MultiTexCoord0 * float(i);
        gl_Position = ftransform();
    }
    """
    fs = """
    void main() { gl_FragData[0] = gl_Color + gl_SecondaryColor + gl_TexCoord[1] * gl_FogFragCoord; }
    """
    v, f, _ = link(mgl, vs, fs, StageKey(two_side=True, flat=True))
    assert {"v_color", "v_back_color", "v_secondary_color", "v_fog_coord", "v_texcoord7"} <= v.outputs
    assert "flat in vec4 v_color" in f.source and "gl_FrontFacing ? v_color : v_back_color" in f.source


def test_redeclared_texcoord_array_and_defines(mgl):
    vs = """#version 110
    #define POS gl_Vertex
    varying vec4 gl_TexCoord[2];
    void main() { gl_TexCoord[1] = gl_MultiTexCoord1; gl_Position = gl_ModelViewProjectionMatrix * POS; }
    """
    fs = """
    varying vec4 gl_TexCoord[2];
    #if __VERSION__ == 110
    void main() { gl_FragColor = gl_TexCoord[1]; }
    #endif
    """
    v, f, _ = link(mgl, vs, fs)
    assert v.texcoords == {1} and "#define POS a_position" in v.source


def test_errors_name_the_users_lines(mgl):
    fs = "#version 120\nvoid main() {\n    vec4 c = 1.0 +;\n    gl_FragColor = c;\n}\n"
    f = translate(fs, FRAGMENT)
    with pytest.raises(moderngl.Error, match=r"0:3\(\d+\): error"):
        mgl.program(vertex_shader=translate(PASS_VS, VERTEX).source, fragment_shader=f.source)


@pytest.mark.parametrize("source, stage, match", [
    ("attribute vec3 x;\nvoid main() { gl_FragColor = vec4(x, 1.0); }", FRAGMENT,
     r"0:1\(1\): error: `attribute' variables may not be declared in the fragment shader"),
    ("void main() {\n gl_FragColor = vec4(1.0);\n gl_FragData[0] = vec4(0.0); }", FRAGMENT,
     r"0:0\(0\): error: fragment shader writes to both `gl_FragColor' and `gl_FragData'"),
    ("#version 150 es\nvoid main() {}", VERTEX, "GLSL 150 es is not supported"),
    ("void main() { /* open", VERTEX, r"0:1\(17\): preprocessor error: Unterminated comment"),
    ("void main() { gl_FragColor = gl_TexCoord[9]; }", FRAGMENT,
     r"`gl_TexCoord' array size cannot be larger than gl_MaxTextureCoords \(8\)"),
    ("void main() { gl_FragColor = ftransform(); }", FRAGMENT, "no function with name 'ftransform'"),
])
def test_refusals_name_the_case(source, stage, match):
    with pytest.raises(TranslationError) as info:
        translate(source, stage)
    assert re.search(match, info.value.log)
    assert info.value.log.startswith(f"0:{info.value.line}({info.value.column}): ")


def test_core_shaders_pass_through():
    source = "#version 330 core\nin vec4 p; void main() { gl_Position = p; }\n"
    assert translate(source, VERTEX).source == source


def test_alpha_test_and_clip_vertex_keys(mgl):
    vs = "void main() { gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex; gl_Position = ftransform(); }"
    fs = "void main() { gl_FragColor = vec4(0.5); }"
    v, f, names = link(mgl, vs, fs, StageKey(alpha_func=0x0201, clip_planes=0b101))
    assert "gl_ClipDistance[2]" in v.source and "gl_ClipDistance[1]" not in v.source
    assert "u_alpha_ref" in names and "a < r" in f.source


def test_builtin_struct_types_constants_and_matrix_variants(mgl):
    vs = """#version 120
    uniform vec4 extra[gl_MaxLights];
    void main() {
        gl_LightSourceParameters light = gl_LightSource[1];
        gl_MaterialParameters m = gl_BackMaterial;
        vec4 eye = gl_ModelViewMatrixInverseTranspose * gl_Vertex + gl_ProjectionMatrixInverse[0]
                 + gl_TextureMatrixTranspose[2] * gl_MultiTexCoord2 + gl_MultiTexCoord6;
        float fog = (gl_Fog.end - abs(eye.z)) * gl_Fog.scale + gl_FogCoord;
        gl_FrontColor = light.diffuse * m.diffuse + gl_LightModel.ambient + gl_BackLightProduct[1].ambient
                      + gl_EyePlaneS[0] + gl_ObjectPlaneQ[1] + gl_TextureEnvColor[0] + extra[gl_MaxLights - 1]
                      + gl_ClipPlane[0] * gl_NormalScale + vec4(gl_Point.size, gl_DepthRange.near, fog, 1.0)
                      + gl_SecondaryColor;
        gl_Position = ftransform();
    }
    """
    v, _, names = link(mgl, vs, "void main() { gl_FragColor = gl_Color; }")
    assert {"gl_LightSourceParameters", "gl_MaxLights", "gl_FogCoord", "gl_MultiTexCoord6"} <= v.builtins
    assert "struct glenv_LightSourceParameters" in v.source and "const int glenv_MaxLights = 8;" in v.source
    assert {"a_texcoord2", "a_texcoord6", "a_texcoord8", "a_secondary_color", "glenv_Fog.scale",
            "glenv_BackLightProduct[1].ambient"} <= names


def test_line_directives_and_extensions(mgl):
    fs = "#version 110\n#extension GL_ARB_texture_rectangle : enable\n#line 41\nvoid main() {\n  gl_FragColor = 1;\n}\n"
    f = translate(fs, FRAGMENT)
    assert f.source.index("#extension GL_ARB_texture_rectangle") < f.source.index("#line 1\n")
    with pytest.raises(moderngl.Error, match=r"0:43\(\d+\): error"):  # GLSL 1.10's #line names the next line 41 + 1
        mgl.program(vertex_shader=translate(PASS_VS, VERTEX).source, fragment_shader=f.source)


def test_user_names_shaped_like_glenv_interface_names_are_renamed(mgl):
    vs = "uniform mat4 u_modelview; attribute vec4 a_position; varying vec4 v_color;\n" \
         "void main() { v_color = a_position; gl_Position = u_modelview * a_position; }"
    fs = "varying vec4 v_color; void main() { gl_FragColor = v_color; }"
    v, f, names = link(mgl, vs, fs)
    assert {"glenv_id_u_modelview", "glenv_id_a_position"} <= names and "a_position" not in names
    assert user_name("glenv_id_u_modelview") == "u_modelview"


def test_glsl_130_and_glenv_shaped_names(mgl):
    vs = """#version 130
    in vec3 tangent;
    out vec3 t;
    float glenv_x = 1.0;
    void main() { t = tangent * glenv_x; gl_Position = ftransform(); }
    """
    fs = """#version 130
    uniform sampler2D image;
    in vec3 t;
    out vec4 colour;
    void main() { colour = texture(image, t.xy) + gl_Color; }
    """
    v, f, names = link(mgl, vs, fs)
    assert "glenv_id_glenv_x" in v.source and user_name("glenv_id_glenv_x") == "glenv_x"
    assert "texture(image, t.xy)" in f.source and "glenv_FragColor" not in f.source
    assert {"tangent", "image"} <= names
