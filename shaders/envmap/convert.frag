#version 330
// Resample one output face: the GLSL twin of glenv/envmap/sampling.py (convert_cpu).
// Preamble defines (from gpu.py): SRC_PARAM, DST_PARAM (PARAM_* ids), SRC_WRAP (0 clamp,
// 1 latlong, 2 octahedral, 3 repeat-u), FILTER (0 nearest, 1 bilinear, 2 supersampled, 3 area),
// SAMPLES (k: k*k samples per output texel), JITTER (0 stratified, 1 hashed jitter),
// SRC_FACES (faces of a 2D source), SRC_ROTATED / DST_ROTATED (the map has a rotation).
//
// Seams without lines: a 2D source is uploaded with a one-texel ring around each face holding
// the texels the wrap rule says lie there (sampling.pad_faces: the other side of the lat-long
// pole, the folded octahedral edge...), faces stacked top to bottom in one 2D texture, so plain
// hardware bilinear on level 0 equals the CPU's wrapped taps. Mip levels (FILTER 3) have no
// ring: there the source is an array texture and the taps near a border are explicit
// texelFetch calls with the same wrap rule. Cube sources use seamless cube filtering.
#include "params.glsl"

#if SRC_PARAM == 0
uniform samplerCube src_cube;
#elif FILTER == 3
uniform sampler2DArray src_tex;
#else
uniform sampler2D src_tex;
#endif
// A map without a rotation gets a constant identity, which the compiler folds away (as the
// CPU twin skips the multiply).
#if SRC_ROTATED
uniform mat3 src_rot;
#else
const mat3 src_rot = mat3(1.0);
#endif
#if DST_ROTATED
uniform mat3 dst_rot;
#else
const mat3 dst_rot = mat3(1.0);
#endif
uniform float src_height;
uniform float dst_height;
uniform ivec2 src_size;     // (width, height) of one source face, level 0
uniform ivec2 dst_size;     // (width, height) of the output face
uniform int dst_face;
uniform uint seed;
uniform float max_lod;

out vec4 color;

uint hash32(uint x) {
    x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
    return x;
}

float angle_between(vec3 a, vec3 b) { return atan(length(cross(a, b)), dot(a, b)); }

// Angular size of one texel at uv (max over the axes, stepping towards the face centre).
float texel_angle(int P, mat3 rot, float height, int face, vec2 uv, vec2 size) {
    vec3 d0 = param_direction(P, rot, height, face, uv);
    vec2 step = vec2(uv.x < 0.5 ? 1.0 : -1.0, uv.y < 0.5 ? 1.0 : -1.0) / size;
    vec3 du = param_direction(P, rot, height, face, vec2(uv.x + step.x, uv.y));
    vec3 dv = param_direction(P, rot, height, face, vec2(uv.x, uv.y + step.y));
    return max(angle_between(d0, du), angle_between(d0, dv));
}

#if SRC_PARAM != 0 && FILTER == 3
// Texel indices one step outside the face -> the texel they stand for (sampling.wrap_texels).
ivec2 wrap_texel(ivec2 ij, ivec2 size) {  // ij = (row, col), size = (height, width)
    int i = ij.x, j = ij.y, h = size.x, w = size.y;
#if SRC_WRAP == 1
    bool over = i < 0, under = i >= h;
    i = over ? -1 - i : (under ? 2 * h - 1 - i : i);
    if (over || under) j += w / 2;
    j = ((j % w) + w) % w;
#elif SRC_WRAP == 3
    j = ((j % w) + w) % w;
#elif SRC_WRAP == 2
    for (int n = 0; n < 2; n++) {
        bool fold_i = i < 0 || i >= h;
        i = i < 0 ? -1 - i : (i >= h ? 2 * h - 1 - i : i);
        if (fold_i) j = w - 1 - j;
        bool fold_j = j < 0 || j >= w;
        j = j < 0 ? -1 - j : (j >= w ? 2 * w - 1 - j : j);
        if (fold_j) i = h - 1 - i;
    }
#endif
    return ivec2(clamp(i, 0, h - 1), clamp(j, 0, w - 1));
}

vec4 fetch(int face, ivec2 ij, ivec2 size, int level) {
    ivec2 w = wrap_texel(ij, size);
    return texelFetch(src_tex, ivec3(w.y, w.x, face), level);
}

// Level sizes from src_size, not textureSize(): llvmpipe returned the next level's size for a
// non-constant level here. The chain only halves even sizes (sampling.build_mips_shapes).
ivec2 level_size(int level) { return max(src_size >> level, ivec2(1)); }

vec4 bilinear_manual(int face, vec2 uv, int level) {
    ivec2 wh = level_size(level);
    ivec2 size = ivec2(wh.y, wh.x);
    vec2 xy = uv * vec2(wh) - 0.5;
    vec2 f0 = floor(xy);
    vec2 fr = xy - f0;
    ivec2 ij = ivec2(int(f0.y), int(f0.x));
    vec4 a = fetch(face, ij, size, level), b = fetch(face, ij + ivec2(0, 1), size, level);
    vec4 c = fetch(face, ij + ivec2(1, 0), size, level), d = fetch(face, ij + ivec2(1, 1), size, level);
    return (1.0 - fr.x) * (1.0 - fr.y) * a + fr.x * (1.0 - fr.y) * b + (1.0 - fr.x) * fr.y * c + fr.x * fr.y * d;
}

// Hardware filtering where its clamp/repeat equals the wrap rule; the explicit taps only in
// the half-texel band along a border that folds (lat-long poles, octahedral edges).
bool needs_manual(vec2 uv, int level) {
#if SRC_WRAP == 1 || SRC_WRAP == 2
    vec2 wh = vec2(level_size(level));
    vec2 xy = uv * wh;
#if SRC_WRAP == 1
    return xy.y < 0.5 || xy.y > wh.y - 0.5;
#else
    return any(lessThan(xy, vec2(0.5))) || any(greaterThan(xy, wh - 0.5));
#endif
#else
    return false;
#endif
}

vec4 bilinear(int face, vec2 uv, int level) {
    if (needs_manual(uv, level)) return bilinear_manual(face, uv, level);
    return textureLod(src_tex, vec3(uv, float(face)), float(level));
}
#endif

vec4 sample_source(vec3 d, vec2 out_uv) {
    int face; vec2 uv;
#if FILTER == 0
#if SRC_PARAM == 0
    return texture(src_cube, d);     // sampler set to NEAREST
#else
    param_locate(SRC_PARAM, src_rot, src_height, d, face, uv);
    // floor(uv * size) lies in [0, size]: the ring (offset 1) holds index `size` wrapped.
    ivec2 xy = ivec2(floor(uv * vec2(src_size))) + 1;
    return texelFetch(src_tex, ivec2(xy.x, xy.y + face * (src_size.y + 2)), 0);
#endif
#elif FILTER == 3
    float a_out = texel_angle(DST_PARAM, dst_rot, dst_height, dst_face, out_uv, vec2(dst_size));
    param_locate(SRC_PARAM, src_rot, src_height, d, face, uv);
    float a_src = texel_angle(SRC_PARAM, src_rot, src_height, face, uv, vec2(src_size));
    float lod = min(log2(max(a_out / max(a_src, 1e-30), 1.0)), max_lod);
#if SRC_PARAM == 0
    return textureLod(src_cube, d, lod);
#else
    int lo = int(floor(lod));
    vec4 x = bilinear(face, uv, lo);
    vec4 y = bilinear(face, uv, min(lo + 1, int(max_lod)));
    return x + (lod - float(lo)) * (y - x);
#endif
#else
#if SRC_PARAM == 0
    return texture(src_cube, d);     // seamless bilinear (moderngl enables it)
#else
    param_locate(SRC_PARAM, src_rot, src_height, d, face, uv);
    vec2 padded = vec2(src_size + 2);  // one face with its ring; SRC_FACES of them stacked
    vec2 xy = uv * vec2(src_size) + 1.0 + vec2(0.0, float(face) * padded.y);
    return texture(src_tex, xy / vec2(padded.x, padded.y * float(SRC_FACES)));
#endif
#endif
}

void main() {
    int i = int(gl_FragCoord.y), j = int(gl_FragCoord.x);
    vec4 acc = vec4(0.0);
    for (int b = 0; b < SAMPLES; b++) {
        for (int a = 0; a < SAMPLES; a++) {
#if JITTER
            uint h = hash32(seed ^ hash32(uint(j) + hash32(uint(i) + hash32(uint(dst_face) * uint(SAMPLES * SAMPLES) + uint(b * SAMPLES + a)))));
            vec2 o = vec2(float(h & 0xFFFFu), float(h >> 16)) / 65536.0;
#else
            vec2 o = vec2(0.5);
#endif
            vec2 uv = (vec2(j, i) + (vec2(a, b) + o) / float(SAMPLES)) / vec2(dst_size);
            vec3 d = param_direction(DST_PARAM, dst_rot, dst_height, dst_face, uv);
            acc += sample_source(d, uv);
        }
    }
    color = acc / float(SAMPLES * SAMPLES);
}
