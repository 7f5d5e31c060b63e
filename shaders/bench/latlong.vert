// glenv bench: lat-long environment mapping (not a GL texgen mode), per vertex or per fragment.
// Same conventions as ff.vert: eye space, normal through the inverse-transpose, GL_NORMALIZE on.
in vec3 a_position;
in vec3 a_normal;

uniform mat4 u_modelview;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;

#if FRAGMENT_EVAL
out vec3 v_eye;
out vec3 v_normal;
#else
out vec3 v_reflect;
#endif

vec3 unit_or_zero(vec3 v) {
    float len2 = dot(v, v);
    return len2 > 0.0 ? v * inversesqrt(len2) : vec3(0.0);
}

void main() {
    vec4 eye = u_modelview * vec4(a_position, 1.0);
    gl_Position = u_projection * eye;
    vec3 n = unit_or_zero(u_normal_matrix * a_normal);
#if FRAGMENT_EVAL
    v_eye = eye.xyz;
    v_normal = n;
#else
    vec3 u = unit_or_zero(eye.xyz);
    v_reflect = u - 2.0 * dot(n, u) * n;  // interpolated as a vector, looked up per fragment
#endif
}
