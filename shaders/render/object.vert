in vec3 in_position;
in vec3 in_normal;
in vec2 in_texcoord;

uniform mat4 u_modelview;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;

out vec3 v_pe;      // eye-space position
out vec3 v_ne;      // eye-space normal (unnormalized after interpolation)
out vec3 v_po;      // object-space position
out vec3 v_no;      // object-space normal
out vec2 v_base_st;
#if !EVAL_FRAGMENT
out vec3 v_coord;   // the mapping's coordinate, evaluated here (GL's per-vertex texgen)
#endif

void main() {
    vec4 pe = u_modelview * vec4(in_position, 1.0);
    v_pe = pe.xyz;
    v_ne = normalize(u_normal_matrix * in_normal);
    v_po = in_position;
    v_no = normalize(in_normal);
    v_base_st = in_texcoord;
#if !EVAL_FRAGMENT
    v_coord = mapping_coord(v_pe, v_ne, v_po, v_no);
#endif
    gl_Position = u_projection * pe;
}
