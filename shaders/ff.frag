// Fixed-function fragment stage: texture units (texenv), fog, alpha test.
#include "common.glsl"
#include "texenv.glsl"

in vec4 v_color;
#if TWO_SIDE
in vec4 v_back_color;
#endif
#if VERTEX_SECONDARY
in vec4 v_secondary;
#if TWO_SIDE && SEPARATE_SPECULAR
in vec4 v_back_secondary;
#endif
#endif
#if FRAGMENT_EVAL
in vec4 v_eye;
in vec3 v_normal;
in vec4 v_object;
in vec4 v_vertex_color;
#endif
#if FOG
in float v_fog_coord;
uniform vec4 u_fog_color;
uniform vec3 u_fog_params;  // density, end, 1/(end - start) (1 when end == start, as Mesa)
#endif
#if ALPHA_FUNC
uniform float u_alpha_ref;
#endif
#if NUM_UNITS > 0
uniform vec4 u_env_color[NUM_UNITS];
#endif
#if UNIT0_TARGET
in vec4 v_texcoord0;
uniform UNIT0_SAMPLER u_sampler0;
#if SPRITE_UNITS & 1
#define TEXCOORD0 vec4(gl_PointCoord, 0.0, 1.0)  // GL_COORD_REPLACE
#elif UNIT0_AFFINE
#define TEXCOORD0 vec4(v_texcoord0.xyz, 1.0)  // q is 1 at every vertex: no division
#else
#define TEXCOORD0 v_texcoord0
#endif
#endif
#if UNIT1_TARGET
in vec4 v_texcoord1;
uniform UNIT1_SAMPLER u_sampler1;
#if SPRITE_UNITS & 2
#define TEXCOORD1 vec4(gl_PointCoord, 0.0, 1.0)  // GL_COORD_REPLACE
#elif UNIT1_AFFINE
#define TEXCOORD1 vec4(v_texcoord1.xyz, 1.0)  // q is 1 at every vertex: no division
#else
#define TEXCOORD1 v_texcoord1
#endif
#endif
#if UNIT2_TARGET
in vec4 v_texcoord2;
uniform UNIT2_SAMPLER u_sampler2;
#if SPRITE_UNITS & 4
#define TEXCOORD2 vec4(gl_PointCoord, 0.0, 1.0)  // GL_COORD_REPLACE
#elif UNIT2_AFFINE
#define TEXCOORD2 vec4(v_texcoord2.xyz, 1.0)  // q is 1 at every vertex: no division
#else
#define TEXCOORD2 v_texcoord2
#endif
#endif
#if UNIT3_TARGET
in vec4 v_texcoord3;
uniform UNIT3_SAMPLER u_sampler3;
#if SPRITE_UNITS & 8
#define TEXCOORD3 vec4(gl_PointCoord, 0.0, 1.0)  // GL_COORD_REPLACE
#elif UNIT3_AFFINE
#define TEXCOORD3 vec4(v_texcoord3.xyz, 1.0)  // q is 1 at every vertex: no division
#else
#define TEXCOORD3 v_texcoord3
#endif
#endif
#if UNIT4_TARGET
in vec4 v_texcoord4;
uniform UNIT4_SAMPLER u_sampler4;
#if SPRITE_UNITS & 16
#define TEXCOORD4 vec4(gl_PointCoord, 0.0, 1.0)  // GL_COORD_REPLACE
#elif UNIT4_AFFINE
#define TEXCOORD4 vec4(v_texcoord4.xyz, 1.0)  // q is 1 at every vertex: no division
#else
#define TEXCOORD4 v_texcoord4
#endif
#endif
#if UNIT5_TARGET
in vec4 v_texcoord5;
uniform UNIT5_SAMPLER u_sampler5;
#if SPRITE_UNITS & 32
#define TEXCOORD5 vec4(gl_PointCoord, 0.0, 1.0)  // GL_COORD_REPLACE
#elif UNIT5_AFFINE
#define TEXCOORD5 vec4(v_texcoord5.xyz, 1.0)  // q is 1 at every vertex: no division
#else
#define TEXCOORD5 v_texcoord5
#endif
#endif
#if UNIT6_TARGET
in vec4 v_texcoord6;
uniform UNIT6_SAMPLER u_sampler6;
#if SPRITE_UNITS & 64
#define TEXCOORD6 vec4(gl_PointCoord, 0.0, 1.0)  // GL_COORD_REPLACE
#elif UNIT6_AFFINE
#define TEXCOORD6 vec4(v_texcoord6.xyz, 1.0)  // q is 1 at every vertex: no division
#else
#define TEXCOORD6 v_texcoord6
#endif
#endif
#if UNIT7_TARGET
in vec4 v_texcoord7;
uniform UNIT7_SAMPLER u_sampler7;
#if SPRITE_UNITS & 128
#define TEXCOORD7 vec4(gl_PointCoord, 0.0, 1.0)  // GL_COORD_REPLACE
#elif UNIT7_AFFINE
#define TEXCOORD7 vec4(v_texcoord7.xyz, 1.0)  // q is 1 at every vertex: no division
#else
#define TEXCOORD7 v_texcoord7
#endif
#endif

#if PIXELS
uniform sampler2D u_pixels;  // the rectangle's RGBA image, its bitmap mask or depth in .r
uniform vec4 u_pixel_rect;   // window x, y of the image's corner; zoom x, y
#endif

#if LINE_SMOOTH
in vec4 v_aaline;
#endif
#if POINT_SMOOTH && POINT_ATTENUATED
flat in float v_point_radius;
#define POINT_RADIUS v_point_radius
#elif POINT_SMOOTH
uniform float u_point_radius;
#define POINT_RADIUS u_point_radius
#endif
#if POLYGON_STIPPLE
uniform uint u_polygon_stipple[32];  // bottom row first; bit 31 is x = 0 (mod 32)
#endif

out vec4 out_color;

// Per-fragment texgen (GLENV_TEXGEN_HINT = NICEST) for the coordinates the vertex stage left,
// then the texture matrix; a per-vertex unit arrives complete.
#if FRAGMENT_EVAL
// GL's reflection r = u - 2(n.u)n (u = e/|e|, n the normal as the fragment's formulas take it)
// times L = k|e|: k e - 2(n.e)n with the interpolated normal, where k = n.n when it is
// renormalized (a zero normal stays zero: k = 1) and 1 otherwise. Square roots and divisions are
// what per-fragment texgen pays for on llvmpipe: a cube map whose (s, t, r) is this reflection
// (UNIT_REFLECTION_DIRECTION) needs only its direction, the sphere map one root instead of three.
#if NORMALIZE || RESCALE_NORMAL
#define REFLECTION_K(n2) (n2 > 0.0 ? n2 : 1.0)
#else
#define REFLECTION_K(n2) 1.0
#endif
#if NUM_UNITS > 0
const bool UNIT_REFLECTION_DIRECTION[NUM_UNITS] = UNIT_REFLECTION_DIRECTION_INIT;
vec4 fragment_texgen(vec4 tc, ivec4 modes, int unit, vec3 unit_normal) {
    vec3 e = v_eye.xyz, n = v_normal;
    float k = REFLECTION_K(dot(n, n));
    vec3 scaled_r = k * e - 2.0 * dot(n, e) * n;
    float len = k * sqrt(dot(e, e));
    vec3 r = UNIT_REFLECTION_DIRECTION[unit] ? scaled_r : (len > 0.0 ? scaled_r / len : vec3(0.0));
    return texgen_from(tc, modes, unit, v_object, v_eye, unit_normal, r, sphere_map(scaled_r, len));
}
#endif
#define FRAGMENT_TEXCOORD(unit, tc, fragment_modes, fragment_here) \
    (fragment_here ? texture_matrix_times(unit, fragment_texgen(tc, fragment_modes, unit, fragment_normal)) : tc)
#else
#define FRAGMENT_TEXCOORD(unit, tc, fragment_modes, fragment_here) tc
#endif
#define APPLY_COMBINE(unit, sampler, tc, fragment_modes, fragment_here, clamp_mask, args) \
    color = texenv_combine(color, primary_color, lookup(sampler, FRAGMENT_TEXCOORD(unit, tc, fragment_modes, \
                           fragment_here), clamp_mask), u_env_color[unit], crossbar, args)
#define CROSSBAR_SAMPLE(unit, sampler, tc, fragment_modes, fragment_here, clamp_mask) \
    crossbar[unit] = lookup(sampler, FRAGMENT_TEXCOORD(unit, tc, fragment_modes, fragment_here), clamp_mask)
#define APPLY_UNIT(unit, sampler, tc, fragment_modes, fragment_here, mode, format, clamp_mask) \
    color = texenv(color, lookup(sampler, FRAGMENT_TEXCOORD(unit, tc, fragment_modes, fragment_here), \
                                 clamp_mask), u_env_color[unit], mode, format)

void main() {
#if POLYGON_STIPPLE
    // window-aligned: the pattern repeats every 32 pixels from the window's lower-left corner
    ivec2 cell = ivec2(gl_FragCoord.xy) & 31;
    if (((u_polygon_stipple[cell.y] >> uint(31 - cell.x)) & 1u) == 0u) discard;
#endif
#if FRAGMENT_EVAL
    vec3 fragment_normal = v_normal;
#if NORMALIZE || RESCALE_NORMAL
    float len2 = dot(fragment_normal, fragment_normal);
    fragment_normal = len2 > 0.0 ? fragment_normal * inversesqrt(len2) : fragment_normal;
#endif
#endif
#if PIXELS
    // the image texel whose zoomed rectangle holds this fragment's centre (GL 1.x §3.6.4)
    // (clamped: a centre on the far edge takes the last texel, as Mesa's nearest, clamped lookup)
    ivec2 index = ivec2(floor((gl_FragCoord.xy - u_pixel_rect.xy) / u_pixel_rect.zw));
    vec4 texel = texelFetch(u_pixels, clamp(index, ivec2(0), textureSize(u_pixels, 0) - 1), 0);
#if PIXELS == 2
    if (texel.r < 0.5) discard;  // a bitmap's 0 bits make no fragment
    vec4 color = v_color;
#elif PIXELS == 3
    gl_FragDepth = texel.r;
    vec4 color = v_color;
#else
    vec4 color = texel;
#endif
#elif FRAGMENT_LIGHTING
#if TWO_SIDE
    vec4 color = gl_FrontFacing ? light(v_eye.xyz, fragment_normal, v_vertex_color, 0)
                                : light(v_eye.xyz, -fragment_normal, v_vertex_color, 1);
#else
    vec4 color = light(v_eye.xyz, fragment_normal, v_vertex_color, 0);
#endif
#elif TWO_SIDE
    vec4 color = gl_FrontFacing ? v_color : v_back_color;
#else
    vec4 color = v_color;
#endif
    vec4 primary_color = color;  // GL_PRIMARY_COLOR for GL_COMBINE
#if COLOR_SUM && !VERTEX_SECONDARY
    vec3 secondary = clamp(g_specular, 0.0, 1.0);  // per-fragment lighting's, of the face just lit
#elif COLOR_SUM && TWO_SIDE && SEPARATE_SPECULAR
    vec3 secondary = gl_FrontFacing ? v_secondary.rgb : v_back_secondary.rgb;
#elif COLOR_SUM
    vec3 secondary = v_secondary.rgb;
#endif
    vec4 crossbar[8] = vec4[8](vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0));  // each unit's texture sample, for GL_TEXTUREn combine sources
#if CROSSBAR && UNIT0_TARGET
    CROSSBAR_SAMPLE(0, u_sampler0, TEXCOORD0, UNIT0_FRAGMENT_TEXGEN, UNIT0_FRAGMENT, UNIT0_CLAMP);
#endif
#if CROSSBAR && UNIT1_TARGET
    CROSSBAR_SAMPLE(1, u_sampler1, TEXCOORD1, UNIT1_FRAGMENT_TEXGEN, UNIT1_FRAGMENT, UNIT1_CLAMP);
#endif
#if CROSSBAR && UNIT2_TARGET
    CROSSBAR_SAMPLE(2, u_sampler2, TEXCOORD2, UNIT2_FRAGMENT_TEXGEN, UNIT2_FRAGMENT, UNIT2_CLAMP);
#endif
#if CROSSBAR && UNIT3_TARGET
    CROSSBAR_SAMPLE(3, u_sampler3, TEXCOORD3, UNIT3_FRAGMENT_TEXGEN, UNIT3_FRAGMENT, UNIT3_CLAMP);
#endif
#if CROSSBAR && UNIT4_TARGET
    CROSSBAR_SAMPLE(4, u_sampler4, TEXCOORD4, UNIT4_FRAGMENT_TEXGEN, UNIT4_FRAGMENT, UNIT4_CLAMP);
#endif
#if CROSSBAR && UNIT5_TARGET
    CROSSBAR_SAMPLE(5, u_sampler5, TEXCOORD5, UNIT5_FRAGMENT_TEXGEN, UNIT5_FRAGMENT, UNIT5_CLAMP);
#endif
#if CROSSBAR && UNIT6_TARGET
    CROSSBAR_SAMPLE(6, u_sampler6, TEXCOORD6, UNIT6_FRAGMENT_TEXGEN, UNIT6_FRAGMENT, UNIT6_CLAMP);
#endif
#if CROSSBAR && UNIT7_TARGET
    CROSSBAR_SAMPLE(7, u_sampler7, TEXCOORD7, UNIT7_FRAGMENT_TEXGEN, UNIT7_FRAGMENT, UNIT7_CLAMP);
#endif
#if UNIT0_TARGET && UNIT0_COMBINE
    APPLY_COMBINE(0, u_sampler0, TEXCOORD0, UNIT0_FRAGMENT_TEXGEN, UNIT0_FRAGMENT, UNIT0_CLAMP,
                  UNIT0_COMBINE_ARGS);
#elif UNIT0_TARGET
    APPLY_UNIT(0, u_sampler0, TEXCOORD0, UNIT0_FRAGMENT_TEXGEN, UNIT0_FRAGMENT, UNIT0_ENV, UNIT0_FORMAT,
               UNIT0_CLAMP);
#endif
#if UNIT1_TARGET && UNIT1_COMBINE
    APPLY_COMBINE(1, u_sampler1, TEXCOORD1, UNIT1_FRAGMENT_TEXGEN, UNIT1_FRAGMENT, UNIT1_CLAMP,
                  UNIT1_COMBINE_ARGS);
#elif UNIT1_TARGET
    APPLY_UNIT(1, u_sampler1, TEXCOORD1, UNIT1_FRAGMENT_TEXGEN, UNIT1_FRAGMENT, UNIT1_ENV, UNIT1_FORMAT,
               UNIT1_CLAMP);
#endif
#if UNIT2_TARGET && UNIT2_COMBINE
    APPLY_COMBINE(2, u_sampler2, TEXCOORD2, UNIT2_FRAGMENT_TEXGEN, UNIT2_FRAGMENT, UNIT2_CLAMP,
                  UNIT2_COMBINE_ARGS);
#elif UNIT2_TARGET
    APPLY_UNIT(2, u_sampler2, TEXCOORD2, UNIT2_FRAGMENT_TEXGEN, UNIT2_FRAGMENT, UNIT2_ENV, UNIT2_FORMAT,
               UNIT2_CLAMP);
#endif
#if UNIT3_TARGET && UNIT3_COMBINE
    APPLY_COMBINE(3, u_sampler3, TEXCOORD3, UNIT3_FRAGMENT_TEXGEN, UNIT3_FRAGMENT, UNIT3_CLAMP,
                  UNIT3_COMBINE_ARGS);
#elif UNIT3_TARGET
    APPLY_UNIT(3, u_sampler3, TEXCOORD3, UNIT3_FRAGMENT_TEXGEN, UNIT3_FRAGMENT, UNIT3_ENV, UNIT3_FORMAT,
               UNIT3_CLAMP);
#endif
#if UNIT4_TARGET && UNIT4_COMBINE
    APPLY_COMBINE(4, u_sampler4, TEXCOORD4, UNIT4_FRAGMENT_TEXGEN, UNIT4_FRAGMENT, UNIT4_CLAMP,
                  UNIT4_COMBINE_ARGS);
#elif UNIT4_TARGET
    APPLY_UNIT(4, u_sampler4, TEXCOORD4, UNIT4_FRAGMENT_TEXGEN, UNIT4_FRAGMENT, UNIT4_ENV, UNIT4_FORMAT,
               UNIT4_CLAMP);
#endif
#if UNIT5_TARGET && UNIT5_COMBINE
    APPLY_COMBINE(5, u_sampler5, TEXCOORD5, UNIT5_FRAGMENT_TEXGEN, UNIT5_FRAGMENT, UNIT5_CLAMP,
                  UNIT5_COMBINE_ARGS);
#elif UNIT5_TARGET
    APPLY_UNIT(5, u_sampler5, TEXCOORD5, UNIT5_FRAGMENT_TEXGEN, UNIT5_FRAGMENT, UNIT5_ENV, UNIT5_FORMAT,
               UNIT5_CLAMP);
#endif
#if UNIT6_TARGET && UNIT6_COMBINE
    APPLY_COMBINE(6, u_sampler6, TEXCOORD6, UNIT6_FRAGMENT_TEXGEN, UNIT6_FRAGMENT, UNIT6_CLAMP,
                  UNIT6_COMBINE_ARGS);
#elif UNIT6_TARGET
    APPLY_UNIT(6, u_sampler6, TEXCOORD6, UNIT6_FRAGMENT_TEXGEN, UNIT6_FRAGMENT, UNIT6_ENV, UNIT6_FORMAT,
               UNIT6_CLAMP);
#endif
#if UNIT7_TARGET && UNIT7_COMBINE
    APPLY_COMBINE(7, u_sampler7, TEXCOORD7, UNIT7_FRAGMENT_TEXGEN, UNIT7_FRAGMENT, UNIT7_CLAMP,
                  UNIT7_COMBINE_ARGS);
#elif UNIT7_TARGET
    APPLY_UNIT(7, u_sampler7, TEXCOORD7, UNIT7_FRAGMENT_TEXGEN, UNIT7_FRAGMENT, UNIT7_ENV, UNIT7_FORMAT,
               UNIT7_CLAMP);
#endif
#if COLOR_SUM
    color.rgb = min(color.rgb + secondary, 1.0);  // the colour sum, after texturing and before fog
#endif
#if FOG
    float fog_factor;
#if FOG == 0x2601
    fog_factor = (u_fog_params.y - v_fog_coord) * u_fog_params.z;
#elif FOG == 0x0800
    fog_factor = exp(-u_fog_params.x * v_fog_coord);
#else
    fog_factor = exp(-(u_fog_params.x * v_fog_coord) * (u_fog_params.x * v_fog_coord));
#endif
    color.rgb = mix(u_fog_color.rgb, color.rgb, clamp(fog_factor, 0.0, 1.0));
#endif
#if LINE_SMOOTH
    // Mesa's aaline stage (nir_lower_aaline_fs): coverage from the distances to the quad's
    // long sides and to its ends (the line's own length, 2 * half length - 1, caps the latter)
    vec2 edge = clamp(v_aaline.yw - abs(v_aaline.xz), 0.0, 1.0);
    color.a *= edge.x * min(edge.y, v_aaline.w * 2.0 - 1.0);
#endif
#if POINT_SMOOTH
    // Mesa's aapoint stage (nir_lower_aapoint_fs): a disc of the point's radius; its "coverage"
    // (1 - d) / (1 - k) is selected where k >= d, i.e. it scales alpha up (then clamped) inside
    // and leaves it alone near the rim, so smooth points look like hard-edged discs
    vec2 disc = gl_PointCoord * 2.0 - 1.0;
    float dist = dot(disc, disc);
    if (dist > 1.0) discard;
    float k = (1.0 - 1.0 / POINT_RADIUS) * (1.0 - 1.0 / POINT_RADIUS);
    color.a *= k >= dist ? (1.0 - dist) / (1.0 - k) : 1.0;
#endif
#if ALPHA_FUNC
    // llvmpipe (lp_build_alpha_test) compares alpha and reference in the colour buffer's
    // precision, 8 bits for RGBA8: an alpha within half a level of the reference is equal.
    float a = floor(clamp(color.a, 0.0, 1.0) * 255.0 + 0.5);
    float alpha_ref = floor(clamp(u_alpha_ref, 0.0, 1.0) * 255.0 + 0.5);
#if ALPHA_FUNC == 0x0200
    discard;
#elif ALPHA_FUNC == 0x0201
    if (!(a < alpha_ref)) discard;
#elif ALPHA_FUNC == 0x0202
    if (!(a == alpha_ref)) discard;
#elif ALPHA_FUNC == 0x0203
    if (!(a <= alpha_ref)) discard;
#elif ALPHA_FUNC == 0x0204
    if (!(a > alpha_ref)) discard;
#elif ALPHA_FUNC == 0x0205
    if (!(a != alpha_ref)) discard;
#elif ALPHA_FUNC == 0x0206
    if (!(a >= alpha_ref)) discard;
#endif
#endif
    out_color = color;
}
