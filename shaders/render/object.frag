// Defines: TEXENV (1 replace, 2 modulate, 3 decal, 4 add, 5 blend) combines the base colour Cp
// (material x base texture) with the environment Cs as GL's texture environment (RGB rows).
in vec3 v_pe;
in vec3 v_ne;
in vec3 v_po;
in vec3 v_no;
in vec2 v_base_st;
#if !EVAL_FRAGMENT
in vec3 v_coord;
#endif

#if MAPPING == 2
uniform samplerCube u_env;
#else
uniform sampler2D u_env;
#endif
#if HAS_BASE
uniform sampler2D u_base;
#endif
uniform vec4 u_material;      // base colour (rgb) and reflectivity (a, used by DECAL)
uniform vec4 u_env_color;     // GL_TEXTURE_ENV_COLOR (BLEND)

out vec4 f_color;

vec3 env_sample(vec3 coord) {
#if MAPPING == 2
    return texture(u_env, coord).rgb;
#elif MAPPING == 3 && EVAL_FRAGMENT
    // The seam: u jumps 1 -> 0, so derivatives of u explode there; take each derivative
    // from u or from fract(u + 1/2), whichever is continuous (smaller).
    vec2 st = coord.xy;
    float u2 = fract(st.x + 0.5);
    vec2 dx = vec2(dFdx(st.x), dFdx(st.y)), dy = vec2(dFdy(st.x), dFdy(st.y));
    float dx2 = dFdx(u2), dy2 = dFdy(u2);
    if (abs(dx2) < abs(dx.x)) dx.x = dx2;
    if (abs(dy2) < abs(dy.x)) dy.x = dy2;
    return textureGrad(u_env, st, dx, dy).rgb;
#else
    return texture(u_env, coord.xy).rgb;
#endif
}

void main() {
#if EVAL_FRAGMENT
    vec3 coord = mapping_coord(v_pe, normalize(v_ne), v_po, normalize(v_no));
#else
    vec3 coord = v_coord;
#endif
    vec3 cs = env_sample(coord);
    vec3 cp = u_material.rgb;
#if HAS_BASE
    cp *= texture(u_base, v_base_st).rgb;
#endif
#if TEXENV == 1
    vec3 c = cs;
#elif TEXENV == 2
    vec3 c = cp * cs;
#elif TEXENV == 3
    vec3 c = mix(cp, cs, u_material.a);
#elif TEXENV == 4
    vec3 c = cp + cs;
#else
    vec3 c = cp * (1.0 - cs) + u_env_color.rgb * cs;
#endif
    f_color = vec4(c, 1.0);
}
