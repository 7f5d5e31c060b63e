// Lat-long lookup (REFERENCE.md §5, glenv.envmap.params.LatLong): lon = atan2(x, -z),
// lat = atan2(y, sqrt(x² + z²)), u = 0.5 + lon / 2π, v = 0.5 − lat / π; the poles take u = 0.5.
// Row 0 of the texture is the +y pole (image order), so t = v.
#if FRAGMENT_EVAL
in vec3 v_eye;
in vec3 v_normal;
#else
in vec3 v_reflect;
#endif
uniform sampler2D u_env;
out vec4 out_color;

const float PI = 3.14159265358979;

vec2 latlong(vec3 r) {
    float rxz = sqrt(r.x * r.x + r.z * r.z);
    float lon = rxz > 0.0 ? atan(r.x, -r.z) : 0.0;  // atan(0, 0) is undefined: guard the poles
    float lat = atan(r.y, rxz);
    return vec2(0.5 + lon * (0.5 / PI), 0.5 - lat * (1.0 / PI));
}

void main() {
#if FRAGMENT_EVAL
    // the lookup needs only the direction of r = u - 2(n.u)n for u = e/|e| and the unit n: r
    // times (n.n)|e| (no root), as ff.frag's fragment_texgen; a zero normal leaves r = u
    vec3 n = v_normal;
    float n2 = dot(n, n);
    vec3 r = (n2 > 0.0 ? n2 : 1.0) * v_eye - 2.0 * dot(n, v_eye) * n;
#else
    vec3 r = v_reflect;
#endif
    vec2 uv = latlong(r);
#if TRILINEAR
    // The seam (u jumps 1 -> 0) would make implicit derivatives pick the coarsest level: take
    // the derivatives of whichever of u and fract(u + 0.5) - 0.5 is continuous here.
    vec2 uv2 = vec2(fract(uv.x + 0.5) - 0.5, uv.y);
    vec2 dx = dFdx(uv), dy = dFdy(uv);
    vec2 dx2 = dFdx(uv2), dy2 = dFdy(uv2);
    bool use2 = abs(dx2.x) + abs(dy2.x) < abs(dx.x) + abs(dy.x);
    out_color = vec4(textureGrad(u_env, uv, use2 ? dx2 : dx, use2 ? dy2 : dy).rgb, 1.0);
#else
    out_color = vec4(texture(u_env, uv).rgb, 1.0);
#endif
}
