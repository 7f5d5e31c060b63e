// glTexEnv for one unit: REFERENCE.md §4's table, selected by compile-time mode and base format.
#define FORMAT_ALPHA 0x1906
#define FORMAT_RGB 0x1907
#define FORMAT_RGBA 0x1908
#define FORMAT_LUMINANCE 0x1909
#define FORMAT_LUMINANCE_ALPHA 0x190A
#define FORMAT_INTENSITY 0x8049
#define ENV_ADD 0x0104
#define ENV_BLEND 0x0BE2
#define ENV_MODULATE 0x2100
#define ENV_DECAL 0x2101
#define ENV_REPLACE 0x1E01

// Textures are stored with swizzles, so cs already reads (L,L,L,1), (0,0,0,A), (I,I,I,I)...
vec4 texenv(vec4 cp, vec4 cs, vec4 cc, int mode, int format) {
    bool has_color = format != FORMAT_ALPHA;
    bool has_alpha = format == FORMAT_ALPHA || format == FORMAT_LUMINANCE_ALPHA
                  || format == FORMAT_RGBA || format == FORMAT_INTENSITY;
    vec3 rgb = cp.rgb;
    float a = cp.a;
    if (mode == ENV_REPLACE) {
        if (has_color) rgb = cs.rgb;
        if (has_alpha) a = cs.a;
    } else if (mode == ENV_MODULATE) {
        if (has_color) rgb = cp.rgb * cs.rgb;
        if (has_alpha) a = cp.a * cs.a;
    } else if (mode == ENV_DECAL) {
        // undefined for ALPHA, LUMINANCE*, INTENSITY: Mesa passes Cp; Ap through
        if (format == FORMAT_RGB) rgb = cs.rgb;
        if (format == FORMAT_RGBA) rgb = mix(cp.rgb, cs.rgb, cs.a);
    } else if (mode == ENV_BLEND) {
        if (has_color) rgb = mix(cp.rgb, cc.rgb, cs.rgb);
        if (format == FORMAT_INTENSITY) a = mix(cp.a, cc.a, cs.a);
        else if (has_alpha) a = cp.a * cs.a;
    } else if (mode == ENV_ADD) {
        if (has_color) rgb = cp.rgb + cs.rgb;
        if (format == FORMAT_INTENSITY) a = cp.a + cs.a;
        else if (has_alpha) a = cp.a * cs.a;
    }
    return clamp(vec4(rgb, a), 0.0, 1.0);
}

// Mesa divides every lookup by q, cube maps included (q < 0 flips the face). q = 0 is
// undefined in GL; glenv then uses the coordinates undivided, so no Inf reaches a sampler.
// `clamp_mask` (bits s=1, t=2, r=4) is GL_CLAMP under linear filtering: the coordinate is
// clamped to [0,1] here and the sampler uses CLAMP_TO_BORDER, so the border blends in at the edge.
vec4 projected(vec4 tc) { return tc.q != 0.0 ? tc / tc.q : tc; }
vec4 clamped(vec4 tc, int clamp_mask) {
    if ((clamp_mask & 1) != 0) tc.s = clamp(tc.s, 0.0, 1.0);
    if ((clamp_mask & 2) != 0) tc.t = clamp(tc.t, 0.0, 1.0);
    if ((clamp_mask & 4) != 0) tc.p = clamp(tc.p, 0.0, 1.0);
    return tc;
}
vec4 lookup(sampler1D s, vec4 tc, int clamp_mask) { return texture(s, clamped(projected(tc), clamp_mask).s); }
vec4 lookup(sampler2D s, vec4 tc, int clamp_mask) { return texture(s, clamped(projected(tc), clamp_mask).st); }
vec4 lookup(sampler3D s, vec4 tc, int clamp_mask) { return texture(s, clamped(projected(tc), clamp_mask).stp); }
vec4 lookup(samplerCube s, vec4 tc, int clamp_mask) { return texture(s, projected(tc).stp); }
