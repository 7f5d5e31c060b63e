// The environment as a skybox: the world direction of each pixel looks the map up.
// Defines: SKY (2 cube, 3 latlong) - the parameterization of u_sky.
in vec2 v_ndc;
uniform mat4 u_inverse_projection;
#if SKY == 2
uniform samplerCube u_sky;
#else
uniform sampler2D u_sky;
#endif
out vec4 f_color;

void main() {
    vec4 pe = u_inverse_projection * vec4(v_ndc, 1.0, 1.0);
    vec3 d = u_eye_to_world * (pe.xyz / pe.w);
#if SKY == 2
    f_color = vec4(texture(u_sky, d).rgb, 1.0);
#else
    vec2 st = latlong_st(d);
    // lat-long seam: derivatives from the continuous one of u and fract(u + 1/2)
    float u2 = fract(st.x + 0.5);
    vec2 dx = vec2(dFdx(st.x), dFdx(st.y)), dy = vec2(dFdy(st.x), dFdy(st.y));
    if (abs(dFdx(u2)) < abs(dx.x)) dx.x = dFdx(u2);
    if (abs(dFdy(u2)) < abs(dy.x)) dy.x = dFdy(u2);
    f_color = vec4(textureGrad(u_sky, st, dx, dy).rgb, 1.0);
#endif
}
