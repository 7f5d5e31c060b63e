// glenv render: the environment / texture mappings, shared by object.vert and object.frag.
// Defines from render.py: MAPPING (1 sphere, 2 cube, 3 latlong, 4 cylinder two-part),
// INTERMEDIATE (1 cylinder, 2 cube, 3 sphere) and OMAP (1 reflected ray, 2 normal, 3 centroid)
// for MAPPING 4. World space is y up; eye space looks along -z (GL).
#define PI 3.14159265358979323846

uniform mat3 u_eye_to_world;   // rotation part of the inverse view matrix
uniform vec3 u_centroid;       // object space: the intermediate surface's centre
uniform vec3 u_extent;         // object space: its half size (x = z = radius, y = half height)
uniform vec3 u_eye_object;     // the eye in object space

// GL_SPHERE_MAP (REFERENCE §2): the 3-term form; r = (0,0,-1) gives the TNL value (1/2, 1/2).
vec2 sphere_map_st(vec3 r) {
    float m2 = r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0);
    if (m2 <= 0.0) return vec2(0.5);
    float inv_m = 0.5 * inversesqrt(m2);
    return vec2(r.x * inv_m + 0.5, r.y * inv_m + 0.5);
}

// Blinn & Newell lat-long (glenv.envmap.LatLong): u = 1/2 + atan2(x, -z)/2pi, v = 1/2 - lat/pi
// (v down, row 0 the +y pole). Returned as GL (s, t) of the uploaded image: t = 1 - v.
vec2 latlong_st(vec3 d) {
    float rxz = sqrt(d.x * d.x + d.z * d.z);
    float lon = rxz > 0.0 ? atan(d.x, -d.z) : 0.0;   // the poles: u = 1/2, never atan(0, 0)
    float lat = atan(d.y, rxz);
    return vec2(0.5 + lon / (2.0 * PI), 0.5 + lat / PI);
}

// Two-part (S then O) mapping: a ray from the object point onto the intermediate surface
// (the O-mapping), then that surface's own (u, v) (the S-mapping). Object space.
vec3 omap_ray_origin(vec3 p) {
#if OMAP == 3
    return u_centroid;
#else
    return p;
#endif
}

vec3 omap_ray_direction(vec3 p, vec3 n) {
#if OMAP == 1
    return reflect(normalize(p - u_eye_object), n);
#elif OMAP == 2
    return n;
#else
    return p - u_centroid;
#endif
}

vec2 two_part_st(vec3 p, vec3 n) {
    vec3 o = omap_ray_origin(p) - u_centroid;
    vec3 d = omap_ray_direction(p, n);
    if (dot(d, d) == 0.0) d = vec3(0.0, 0.0, 1.0);
    d = normalize(d);
#if INTERMEDIATE == 1
    // cylinder around y, radius u_extent.x: |(o + t d).xz| = R, the exit root
    float a = dot(d.xz, d.xz), b = dot(o.xz, d.xz), c = dot(o.xz, o.xz) - u_extent.x * u_extent.x;
    float t = a > 1e-12 ? (-b + sqrt(max(b * b - a * c, 0.0))) / a : 0.0;
    vec3 q = o + t * d;
    float u = 0.5 + atan(q.x, -q.z) / (2.0 * PI);     // (u, v) = (theta / 2pi, z)
    float v = clamp(0.5 + 0.5 * q.y / u_extent.y, 0.0, 1.0);
    return vec2(u, v);
#elif INTERMEDIATE == 2
    // cube of half size u_extent.x: the exit face, each face showing the whole texture
    vec3 inv = 1.0 / (d + vec3(equal(d, vec3(0.0))) * 1e-20);
    vec3 tt = max((vec3(u_extent.x) - o) * inv, (vec3(-u_extent.x) - o) * inv);
    float t = min(tt.x, min(tt.y, tt.z));
    vec3 q = (o + t * d) / u_extent.x;
    vec3 aq = abs(q);
    vec2 st;
    if (aq.x >= aq.y && aq.x >= aq.z) st = vec2(q.x > 0.0 ? -q.z : q.z, q.y);
    else if (aq.y >= aq.z) st = vec2(q.x, q.y > 0.0 ? -q.z : q.z);
    else st = vec2(q.z > 0.0 ? q.x : -q.x, q.y);
    return 0.5 * st + 0.5;
#else
    // sphere of radius u_extent.x: lat-long of the exit point
    float b = dot(o, d), c = dot(o, o) - u_extent.x * u_extent.x;
    float t = -b + sqrt(max(b * b - c, 0.0));
    return latlong_st(o + t * d);
#endif
}

// The texture coordinate one mapping needs, from eye-space position/normal and object-space
// position/normal. Vertex evaluation interpolates this result; fragment evaluation calls it
// per fragment with the interpolated inputs.
vec3 mapping_coord(vec3 pe, vec3 ne, vec3 po, vec3 no) {
    vec3 u = normalize(pe);
    vec3 r = u - 2.0 * dot(ne, u) * ne;
#if MAPPING == 1
    return vec3(sphere_map_st(r), 0.0);
#elif MAPPING == 2
    return u_eye_to_world * r;
#elif MAPPING == 3
    return vec3(latlong_st(u_eye_to_world * r), 0.0);
#else
    return vec3(two_part_st(po, no), 0.0);
#endif
}
