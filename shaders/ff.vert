// Fixed-function vertex stage: transform, normal, per-vertex lighting and texgen, fog coordinate.
#include "common.glsl"

in vec4 a_position;
in vec3 a_normal;
in vec4 a_color;
#if FLAT_LIT
in vec4 a_lit_position;  // GL_FLAT lights the provoking vertex: its position and normal ride along
in vec3 a_lit_normal;
#endif
#if NUM_UNITS > 0
in vec4 a_texcoord0;
#endif
#if NUM_UNITS > 1
in vec4 a_texcoord1;
#endif
#if NUM_UNITS > 2
in vec4 a_texcoord2;
#endif
#if NUM_UNITS > 3
in vec4 a_texcoord3;
#endif
#if NUM_UNITS > 4
in vec4 a_texcoord4;
#endif
#if NUM_UNITS > 5
in vec4 a_texcoord5;
#endif
#if NUM_UNITS > 6
in vec4 a_texcoord6;
#endif
#if NUM_UNITS > 7
in vec4 a_texcoord7;
#endif

uniform mat4 u_modelview;
uniform mat4 u_projection;
#if NEEDS_NORMAL
uniform mat3 u_normal_matrix;  // upper 3x3 of the inverse-transpose modelview
uniform float u_normal_rescale;
#endif

#if FOG_COORD
in vec4 a_texcoord8;  // the fog-coordinate slot (state.FOG_COORD_SLOT): glFogCoord in .x
#endif

#if LINE_SMOOTH
in vec4 a_clip_position;  // a corner of Mesa's aaline quad around the line (renderer._smooth_line_quads)
in vec4 a_aaline;         // its distances across (x of y) and along (z of w) the quad
out vec4 v_aaline;
#endif

#if CLIP_PLANES
uniform vec4 u_clip_planes[8];  // eye space
out float gl_ClipDistance[8];
#endif

#if POINT_ATTENUATED
uniform vec3 u_point_size;  // glPointSize, GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX
uniform vec3 u_point_attenuation;  // GL_POINT_DISTANCE_ATTENUATION
#if POINT_SMOOTH
flat out float v_point_radius;
#endif
#endif

#if POINT_SNAP
uniform vec4 u_viewport;  // x, y, width, height
uniform float u_point_snap;  // 0.5: odd point size, 0.0: even
#endif

out vec4 v_color;
#if TWO_SIDE
out vec4 v_back_color;
#endif
#if FRAGMENT_EVAL
out vec4 v_eye;
out vec3 v_normal;
out vec4 v_object;
out vec4 v_vertex_color;
#endif
#if FOG
out float v_fog_coord;
#endif
#if NUM_UNITS > 0
out vec4 v_texcoord0;
#endif
#if NUM_UNITS > 1
out vec4 v_texcoord1;
#endif
#if NUM_UNITS > 2
out vec4 v_texcoord2;
#endif
#if NUM_UNITS > 3
out vec4 v_texcoord3;
#endif
#if NUM_UNITS > 4
out vec4 v_texcoord4;
#endif
#if NUM_UNITS > 5
out vec4 v_texcoord5;
#endif
#if NUM_UNITS > 6
out vec4 v_texcoord6;
#endif
#if NUM_UNITS > 7
out vec4 v_texcoord7;
#endif

#if NEEDS_NORMAL
vec3 eye_normal(vec3 n_obj) {
    vec3 n = u_normal_matrix * n_obj;
#if NORMALIZE
    float len2 = dot(n, n);
    n = len2 > 0.0 ? n * inversesqrt(len2) : n;  // a zero normal stays zero, never NaN
#elif RESCALE_NORMAL
    n *= u_normal_rescale;
#endif
    return n;
}
#endif

// Texgen for the per-vertex coordinates, then the texture matrix unless the fragment stage
// still has coordinates to generate (it applies the matrix after them).
#define UNIT_TEXCOORD(unit, attribute, vertex_modes, matrix_here) \
    (matrix_here ? texture_matrix_times(unit, texgen(attribute, vertex_modes, unit, a_position, eye, n)) \
                 : texgen(attribute, vertex_modes, unit, a_position, eye, n))

void main() {
#if PIXELS
    // A pixel rectangle's window-aligned quad, already in clip coordinates; its fragments take
    // the attributes glRasterPos latched (colour, texcoords after the texture matrix, fog).
    gl_Position = a_position;
    v_color = a_color;
#if FOG
    v_fog_coord = 0.0;  // as Mesa's st_DrawPixels/st_Bitmap: their pass-through vertex shader has no fog coordinate
#endif
#if NUM_UNITS > 0
    v_texcoord0 = a_texcoord0;
#endif
#if NUM_UNITS > 1
    v_texcoord1 = a_texcoord1;
#endif
#if NUM_UNITS > 2
    v_texcoord2 = a_texcoord2;
#endif
#if NUM_UNITS > 3
    v_texcoord3 = a_texcoord3;
#endif
#if NUM_UNITS > 4
    v_texcoord4 = a_texcoord4;
#endif
#if NUM_UNITS > 5
    v_texcoord5 = a_texcoord5;
#endif
#if NUM_UNITS > 6
    v_texcoord6 = a_texcoord6;
#endif
#if NUM_UNITS > 7
    v_texcoord7 = a_texcoord7;
#endif
#else
    vec4 eye = u_modelview * a_position;
    gl_Position = u_projection * eye;
#if LINE_SMOOTH
    gl_Position = a_clip_position;  // the endpoint's attributes, at the quad's corner
    v_aaline = a_aaline;
#endif
#if CLIP_PLANES
    // user clip planes: only the enabled ones are written, and only those are enabled in GL
    for (int i = 0; i < 8; i++) {
        if ((CLIP_PLANES & (1 << i)) != 0) gl_ClipDistance[i] = dot(eye, u_clip_planes[i]);
    }
#endif
#if POINT_ATTENUATED
    // Mesa's ffvertex build_atten_pointsize: size / sqrt(a + b d + c d^2), d = |eye z|, clamped
    float eye_distance = abs(eye.z);
    float point_size = clamp(u_point_size.x * inversesqrt(dot(u_point_attenuation,
                             vec3(1.0, eye_distance, eye_distance * eye_distance))), u_point_size.y, u_point_size.z);
    gl_PointSize = point_size;
#if POINT_SMOOTH
    v_point_radius = 0.5 * point_size;  // the aapoint stage's radius for a per-vertex size
#endif
#endif
#if POINT_SNAP
    // Legacy GL points (compat profile, no sprites) are squares centred at floor(xw) + 1/2
    // for odd sizes and at floor(xw + 1/2) for even ones; core points centre at xw itself.
    if (gl_Position.w > 0.0) {
        vec2 half_size = 0.5 * u_viewport.zw;  // Mesa's viewport transform: ndc * half + (origin + half)
        vec2 window = gl_Position.xy * (1.0 / gl_Position.w) * half_size + (u_viewport.xy + half_size);
#if POINT_ATTENUATED
        bool odd = mod(max(1.0, floor(point_size + 0.5)), 2.0) == 1.0;
#else
        bool odd = u_point_snap > 0.25;
#endif
        window = odd ? floor(window) + 0.5 : floor(window + 0.5);
        gl_Position.xy = ((window - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0) * gl_Position.w;
    }
#endif
#if NEEDS_NORMAL
    vec3 n = eye_normal(a_normal);
#else
    vec3 n = vec3(0.0, 0.0, 1.0);
#endif
    vec4 vertex_color = clamp(a_color, 0.0, 1.0);
#if LIGHTING && !FRAGMENT_LIGHTING
#if FLAT_LIT
    vec3 lit_eye = (u_modelview * a_lit_position).xyz;
    vec3 lit_n = eye_normal(a_lit_normal);
#else
    vec3 lit_eye = eye.xyz;
    vec3 lit_n = n;
#endif
    v_color = light(lit_eye, lit_n, vertex_color, 0);
#if TWO_SIDE
    v_back_color = light(lit_eye, -lit_n, vertex_color, 1);
#endif
#else
    v_color = vertex_color;
#if TWO_SIDE
    v_back_color = vertex_color;
#endif
#endif
#if FRAGMENT_EVAL
    v_eye = eye;
    v_normal = n;
    v_object = a_position;
    v_vertex_color = vertex_color;
#endif
#if FOG && FOG_COORD
    v_fog_coord = a_texcoord8.x;  // GL_FOG_COORD: the vertex's own coordinate, as is
#elif FOG
    v_fog_coord = abs(eye.z);  // Mesa's default: eye-plane distance
#endif
#if NUM_UNITS > 0
    v_texcoord0 = UNIT_TEXCOORD(0, a_texcoord0, UNIT0_VERTEX_TEXGEN, !UNIT0_FRAGMENT);
#endif
#if NUM_UNITS > 1
    v_texcoord1 = UNIT_TEXCOORD(1, a_texcoord1, UNIT1_VERTEX_TEXGEN, !UNIT1_FRAGMENT);
#endif
#if NUM_UNITS > 2
    v_texcoord2 = UNIT_TEXCOORD(2, a_texcoord2, UNIT2_VERTEX_TEXGEN, !UNIT2_FRAGMENT);
#endif
#if NUM_UNITS > 3
    v_texcoord3 = UNIT_TEXCOORD(3, a_texcoord3, UNIT3_VERTEX_TEXGEN, !UNIT3_FRAGMENT);
#endif
#if NUM_UNITS > 4
    v_texcoord4 = UNIT_TEXCOORD(4, a_texcoord4, UNIT4_VERTEX_TEXGEN, !UNIT4_FRAGMENT);
#endif
#if NUM_UNITS > 5
    v_texcoord5 = UNIT_TEXCOORD(5, a_texcoord5, UNIT5_VERTEX_TEXGEN, !UNIT5_FRAGMENT);
#endif
#if NUM_UNITS > 6
    v_texcoord6 = UNIT_TEXCOORD(6, a_texcoord6, UNIT6_VERTEX_TEXGEN, !UNIT6_FRAGMENT);
#endif
#if NUM_UNITS > 7
    v_texcoord7 = UNIT_TEXCOORD(7, a_texcoord7, UNIT7_VERTEX_TEXGEN, !UNIT7_FRAGMENT);
#endif
#endif  // PIXELS
}
