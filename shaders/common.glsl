// Shared by ff.vert and ff.frag: texgen, lighting and the constants of the #define preamble.
// The preamble (shadergen.py) defines only what the ShaderKey enables; every block below is
// guarded, so a feature that is off compiles to nothing.

#define TEXGEN_OFF 0
#define TEXGEN_OBJECT_LINEAR 1
#define TEXGEN_EYE_LINEAR 2
#define TEXGEN_SPHERE_MAP 3
#define TEXGEN_REFLECTION_MAP 4
#define TEXGEN_NORMAL_MAP 5

#if NUM_UNITS > 0
uniform mat4 u_texture_matrix[NUM_UNITS];
// An identity texture matrix (the usual case) costs no multiply: the key says which are not.
const bool UNIT_TEXTURE_MATRIX[NUM_UNITS] = UNIT_TEXTURE_MATRIX_INIT;
vec4 texture_matrix_times(int unit, vec4 tc) {
    return UNIT_TEXTURE_MATRIX[unit] ? u_texture_matrix[unit] * tc : tc;
}
#endif
#if ANY_OBJECT_LINEAR
uniform vec4 u_object_plane[4 * NUM_UNITS];
#endif
#if ANY_EYE_LINEAR
uniform vec4 u_eye_plane[4 * NUM_UNITS];
#endif

// Reflection of the eye direction about n: Mesa normalizes pe.xyz without dividing by w,
// and a zero vector stays zero (as the TNL path does) instead of becoming NaN.
vec3 reflect_eye(vec4 eye, vec3 n) {
    float len2 = dot(eye.xyz, eye.xyz);
    vec3 u = len2 > 0.0 ? eye.xyz * inversesqrt(len2) : vec3(0.0);
    return u - 2.0 * dot(n, u) * n;
}

// GL_SPHERE_MAP of r / len with the 3-term m (exact for unnormalized r): m = 2|r/len + (0,0,1)|,
// so (s, t) = r.xy / (2|r + (0,0,len)|) + 0.5; r = (0,0,-len) gives (0.5, 0.5). |r.x|, |r.y| <=
// m/2 exactly, so (s,t) lies in [0,1]; inversesqrt may be 2 ulp low, and the clamp keeps
// s = 1 + 2^-22 from wrapping to 0 under GL_REPEAT near the pole.
vec2 sphere_map(vec3 r, float len) {
    float m2 = r.x * r.x + r.y * r.y + (r.z + len) * (r.z + len);
    if (m2 <= 0.0) return vec2(0.5);
    float inv_m = 0.5 * inversesqrt(m2);
    return clamp(r.xy * inv_m + 0.5, 0.0, 1.0);
}

// Generated coordinates for the modes in `modes` (compile-time constants, so each loop
// iteration folds to a single assignment and what no mode reads is never computed); other
// coordinates keep `tc`. r is the reflection vector, sphere its sphere-map (s, t).
vec4 texgen_from(vec4 tc, ivec4 modes, int unit, vec4 obj, vec4 eye, vec3 n, vec3 r, vec2 sphere) {
    for (int c = 0; c < 4; c++) {
#if ANY_OBJECT_LINEAR
        if (modes[c] == TEXGEN_OBJECT_LINEAR) tc[c] = dot(u_object_plane[unit * 4 + c], obj);
#endif
#if ANY_EYE_LINEAR
        if (modes[c] == TEXGEN_EYE_LINEAR) tc[c] = dot(u_eye_plane[unit * 4 + c], eye);
#endif
        if (modes[c] == TEXGEN_SPHERE_MAP) tc[c] = sphere[c];
        if (modes[c] == TEXGEN_REFLECTION_MAP) tc[c] = r[c];
        if (modes[c] == TEXGEN_NORMAL_MAP) tc[c] = n[c];
    }
    return tc;
}

// Per vertex, as Mesa's vertex program computes it.
vec4 texgen(vec4 tc, ivec4 modes, int unit, vec4 obj, vec4 eye, vec3 n) {
    vec3 r = reflect_eye(eye, n);
    return texgen_from(tc, modes, unit, obj, eye, n, r, sphere_map(r, 1.0));
}

#if LIGHTING
uniform vec4 u_scene_ambient;
#if NUM_LIGHTS > 0
uniform vec4 u_light_ambient[NUM_LIGHTS];
uniform vec4 u_light_diffuse[NUM_LIGHTS];
uniform vec4 u_light_specular[NUM_LIGHTS];
uniform vec4 u_light_position[NUM_LIGHTS];  // eye space; directional ones pre-normalized
uniform vec3 u_light_spot_direction[NUM_LIGHTS];  // normalized
uniform vec3 u_light_attenuation[NUM_LIGHTS];
uniform float u_light_spot_exponent[NUM_LIGHTS];
uniform float u_light_spot_cos_cutoff[NUM_LIGHTS];

const bool LIGHT_POSITIONAL[NUM_LIGHTS] = LIGHT_POSITIONAL_INIT;
const bool LIGHT_SPOT[NUM_LIGHTS] = LIGHT_SPOT_INIT;
const bool LIGHT_ATTENUATED[NUM_LIGHTS] = LIGHT_ATTENUATED_INIT;
#endif
uniform vec4 u_material_ambient[2];  // [front, back]
uniform vec4 u_material_diffuse[2];
uniform vec4 u_material_specular[2];
uniform vec4 u_material_emission[2];
uniform float u_material_shininess[2];

#if SEPARATE_SPECULAR
vec3 g_specular;  // GL_SEPARATE_SPECULAR_COLOR: light()'s specular sum, kept out of its colour
#endif

// The GL 1.x lighting equation for one face (side 0 front, 1 back), colour clamped to [0,1].
vec4 light(vec3 eye, vec3 n, vec4 vertex_color, int side) {
#if SEPARATE_SPECULAR
    g_specular = vec3(0.0);
#endif
    vec4 ambient = u_material_ambient[side];
    vec4 diffuse = u_material_diffuse[side];
    vec4 specular = u_material_specular[side];
    vec4 emission = u_material_emission[side];
#if COLOR_MATERIAL
    if ((COLOR_MATERIAL_SIDES & (1 << side)) != 0) {
#if COLOR_MATERIAL == 0x1200 || COLOR_MATERIAL == 0x1602
        ambient = vertex_color;
#endif
#if COLOR_MATERIAL == 0x1201 || COLOR_MATERIAL == 0x1602
        diffuse = vertex_color;
#endif
#if COLOR_MATERIAL == 0x1202
        specular = vertex_color;
#endif
#if COLOR_MATERIAL == 0x1600
        emission = vertex_color;
#endif
    }
#endif
    float shininess = u_material_shininess[side];
    vec3 color = emission.rgb + u_scene_ambient.rgb * ambient.rgb;
#if NUM_LIGHTS > 0
    for (int i = 0; i < NUM_LIGHTS; i++) {
        vec3 to_light = u_light_position[i].xyz;
        float attenuation = 1.0;
        if (LIGHT_POSITIONAL[i]) {
            to_light -= eye;
            float dist = length(to_light);
            to_light = dist > 0.0 ? to_light / dist : vec3(0.0, 0.0, 1.0);
            if (LIGHT_ATTENUATED[i])
                attenuation = 1.0 / max(dot(u_light_attenuation[i], vec3(1.0, dist, dist * dist)), 1e-30);
        }
        if (LIGHT_SPOT[i]) {
            float cos_angle = dot(-to_light, u_light_spot_direction[i]);
            attenuation *= cos_angle >= u_light_spot_cos_cutoff[i]
                ? pow(max(cos_angle, 0.0), u_light_spot_exponent[i]) : 0.0;
        }
        float n_dot_l = dot(n, to_light);
#if LOCAL_VIEWER
        float eye_len2 = dot(eye, eye);
        vec3 half_vector = to_light + (eye_len2 > 0.0 ? -eye * inversesqrt(eye_len2) : vec3(0.0, 0.0, 1.0));
#else
        vec3 half_vector = to_light + vec3(0.0, 0.0, 1.0);
#endif
        float half_len2 = dot(half_vector, half_vector);
        float n_dot_h = half_len2 > 0.0 ? max(dot(n, half_vector * inversesqrt(half_len2)), 0.0) : 0.0;
        vec3 term = u_light_ambient[i].rgb * ambient.rgb
                  + max(n_dot_l, 0.0) * u_light_diffuse[i].rgb * diffuse.rgb;
        if (n_dot_l > 0.0) {
            // Mesa's LIT (ffvertex_prog.c build_lighting): when the front shininess is 0 (and,
            // with two-sided lighting, the back one too) it skips the half vector; then the
            // factor is 1, except for spot / distance-attenuated lights, where Mesa's dots
            // vector holds n.L in every lane, so the factor is n.L^n.L. Otherwise it is
            // pow(max(n.H, 0), clamp(shininess)), pow(0, 0) included, as llvmpipe computes it.
#if SHININESS_ZERO
            float highlight = (LIGHT_SPOT[i] || LIGHT_ATTENUATED[i]) ? pow(n_dot_l, clamp(n_dot_l, -128.0, 128.0)) : 1.0;
#else
            float highlight = pow(max(n_dot_h, 0.0), clamp(shininess, -128.0, 128.0));
#endif
#if SEPARATE_SPECULAR
            g_specular += attenuation * highlight * u_light_specular[i].rgb * specular.rgb;
#else
            term += highlight * u_light_specular[i].rgb * specular.rgb;
#endif
        }
        color += attenuation * term;
    }
#endif
    return clamp(vec4(color, diffuse.a), 0.0, 1.0);
}
#endif
