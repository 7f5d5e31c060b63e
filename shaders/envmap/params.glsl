// Environment-map parameterizations, the GLSL twin of glenv/envmap/params.py (read that file
// for the conventions; each function here is the same formula, line for line).
// uv: image coordinates, u right, v down, row 0 = first row uploaded.

const float PI = 3.14159265358979323846;

const int PARAM_CUBE = 0;
const int PARAM_SPHERE = 1;      // also the mirror ball: the same mapping
const int PARAM_ANGULAR = 2;
const int PARAM_LATLONG = 3;
const int PARAM_DUAL = 4;
const int PARAM_OCTA = 5;
const int PARAM_CYL = 6;

// The sign bit, so that -0.0 counts as negative (llvmpipe's cube face rule).
bool neg(float x) { return floatBitsToInt(x) < 0; }
float sign_not_zero(float x) { return neg(x) ? -1.0 : 1.0; }
vec3 safe_normalize(vec3 d) { float n = length(d); return n > 0.0 ? d / n : d; }
// What the *_direction functions return: a unit vector, or with DIRECTION_UNNORMALIZED (set by
// gpu.py where the locate it feeds only needs the ray: every one but the sphere map's) the
// vector as computed, which saves a length and a division per sample.
#if DIRECTION_UNNORMALIZED
vec3 direction_out(vec3 d) { return d; }
#else
vec3 direction_out(vec3 d) { return safe_normalize(d); }
#endif

// Image uv -> disc (x right, y up), clamped into the unit disc; `outside`: on or past the rim,
// decided before clamping (which rounds).
vec2 disc_xy(vec2 uv, out bool outside) {
    vec2 p = vec2(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
    float rho2 = p.x * p.x + p.y * p.y;
    outside = rho2 >= 1.0;
    return rho2 > 1.0 ? p * inversesqrt(rho2) : p;
}

void cube_locate(vec3 r, out int face, out vec2 uv) {
    vec3 a = abs(r);
    float sc, tc, ma;
    if (a.z >= a.y && a.z >= a.x) {
        face = neg(r.z) ? 5 : 4; ma = a.z;
        sc = neg(r.z) ? -r.x : r.x; tc = -r.y;
    } else if (a.y >= a.x) {
        face = neg(r.y) ? 3 : 2; ma = a.y;
        sc = r.x; tc = neg(r.y) ? -r.z : r.z;
    } else {
        face = neg(r.x) ? 1 : 0; ma = a.x;
        sc = neg(r.x) ? r.z : -r.z; tc = -r.y;
    }
    if (ma == 0.0) { face = 4; uv = vec2(0.5); return; }
    uv = (vec2(sc, tc) / ma + 1.0) * 0.5;
}

vec3 cube_direction(int face, vec2 uv) {
    vec2 c = 2.0 * uv - 1.0;
    vec3 d;
    if (face == 0) d = vec3(1.0, -c.y, -c.x);
    else if (face == 1) d = vec3(-1.0, -c.y, c.x);
    else if (face == 2) d = vec3(c.x, 1.0, c.y);
    else if (face == 3) d = vec3(c.x, -1.0, -c.y);
    else if (face == 4) d = vec3(c.x, -c.y, 1.0);
    else d = vec3(-c.x, -c.y, -1.0);
    return direction_out(d);
}

vec2 sphere_uv(vec3 r) {
    // 3-term form. Reading a stored map, r = (0,0,-1) is its rim (texgen would give the centre).
    if (r.x == 0.0 && r.y == 0.0 && r.z < 0.0) return vec2(1.0, 0.5);
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    if (m == 0.0) return vec2(0.5);
    return vec2(r.x / m + 0.5, 1.0 - (r.y / m + 0.5));
}

vec3 sphere_direction(vec2 uv) {
    bool outside;
    vec2 p = disc_xy(uv, outside);
    float z = outside ? 0.0 : sqrt(max(1.0 - p.x * p.x - p.y * p.y, 0.0));  // exact rim, as on the CPU
    return direction_out(vec3(2.0 * z * p.x, 2.0 * z * p.y, 2.0 * z * z - 1.0));
}

vec2 angular_uv(vec3 d) {
    float rxy = sqrt(d.x * d.x + d.y * d.y);
    float theta = atan(rxy, -d.z);
    float s = rxy > 0.0 ? theta / (PI * rxy) : 0.0;
    if (rxy == 0.0 && d.z > 0.0) return vec2(1.0, 0.5);  // +z is the whole rim
    return vec2(0.5 + 0.5 * d.x * s, 0.5 - 0.5 * d.y * s);
}

vec3 angular_direction(vec2 uv) {
    bool outside;
    vec2 p = disc_xy(uv, outside);
    float rho = outside ? 1.0 : length(p);
    float theta = PI * rho;
    float k = rho > 0.0 ? sin(theta) / rho : PI;
    return direction_out(vec3(p * k, -cos(theta)));
}

float longitude_u(vec3 d) {
    float rxz = sqrt(d.x * d.x + d.z * d.z);
    // atan(0, -0) is undefined in GLSL: the poles get u = 0.5, as on the CPU.
    return rxz == 0.0 ? 0.5 : 0.5 + atan(d.x, -d.z) * (0.5 / PI);
}

vec2 latlong_uv(vec3 d) {
    float rxz = sqrt(d.x * d.x + d.z * d.z);
    return vec2(longitude_u(d), 0.5 - atan(d.y, rxz) * (1.0 / PI));
}

vec3 latlong_direction(vec2 uv) {
    float lon = (uv.x - 0.5) * (2.0 * PI);
    float lat = (0.5 - uv.y) * PI;
    float c = cos(lat);
    return direction_out(vec3(c * sin(lon), sin(lat), -c * cos(lon)));
}

void dual_locate(vec3 d, out int face, out vec2 uv) {
    d = safe_normalize(d);
    bool back = neg(d.z);
    float denom = 1.0 + abs(d.z);
    vec2 p = vec2(back ? d.x : -d.x, d.y) / denom;
    face = back ? 1 : 0;
    uv = vec2(0.5 + 0.5 * p.x, 0.5 - 0.5 * p.y);
}

vec3 dual_direction(int face, vec2 uv) {
    bool outside;
    vec2 p = disc_xy(uv, outside);
    float zz = outside ? 0.0 : (1.0 - p.x * p.x - p.y * p.y) * 0.5;
    bool back = face == 1;
    return direction_out(vec3(back ? p.x : -p.x, p.y, back ? -zz : zz));
}

vec2 octa_uv(vec3 d) {
    float l1 = abs(d.x) + abs(d.y) + abs(d.z);
    if (l1 == 0.0) return vec2(0.5);
    vec2 p = d.xy / l1;
    if (neg(d.z)) p = vec2((1.0 - abs(p.y)) * sign_not_zero(p.x), (1.0 - abs(p.x)) * sign_not_zero(p.y));
    return vec2(0.5 + 0.5 * p.x, 0.5 - 0.5 * p.y);
}

vec3 octa_direction(vec2 uv) {
    vec2 p = clamp(vec2(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y), -1.0, 1.0);
    float z = 1.0 - abs(p.x) - abs(p.y);
    if (z < 0.0) p = vec2((1.0 - abs(p.y)) * sign_not_zero(p.x), (1.0 - abs(p.x)) * sign_not_zero(p.y));
    return direction_out(vec3(p, z));
}

vec2 cyl_uv(vec3 d, float height) {
    float rxz = sqrt(d.x * d.x + d.z * d.z);
    float v;
    if (rxz == 0.0) v = neg(d.y) ? 1.0 : 0.0;
    else v = clamp(0.5 - d.y / (rxz * height), 0.0, 1.0);
    return vec2(longitude_u(d), v);
}

vec3 cyl_direction(vec2 uv, float height) {
    float lon = (uv.x - 0.5) * (2.0 * PI);
    float h = (0.5 - clamp(uv.y, 0.0, 1.0)) * height;
    return direction_out(vec3(sin(lon), h, -cos(lon)));
}

// rot is world->local (the numpy `rotation`); identity for maps without one.
void param_locate(int P, mat3 rot, float height, vec3 d, out int face, out vec2 uv) {
    face = 0;
    if (P == PARAM_CUBE) { cube_locate(d, face, uv); return; }
    vec3 l = rot * d;
    if (P == PARAM_SPHERE) uv = sphere_uv(l);
    else if (P == PARAM_ANGULAR) uv = angular_uv(l);
    else if (P == PARAM_LATLONG) uv = latlong_uv(l);
    else if (P == PARAM_DUAL) dual_locate(l, face, uv);
    else if (P == PARAM_OCTA) uv = octa_uv(l);
    else uv = cyl_uv(l, height);
}

vec3 param_direction(int P, mat3 rot, float height, int face, vec2 uv) {
    if (P == PARAM_CUBE) return cube_direction(face, uv);
    vec3 l;
    if (P == PARAM_SPHERE) l = sphere_direction(uv);
    else if (P == PARAM_ANGULAR) l = angular_direction(uv);
    else if (P == PARAM_LATLONG) l = latlong_direction(uv);
    else if (P == PARAM_DUAL) l = dual_direction(face, uv);
    else if (P == PARAM_OCTA) l = octa_direction(uv);
    else l = cyl_direction(uv, height);
    return l * rot;  // transpose(rot) * l: local -> world
}
