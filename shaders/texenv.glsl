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

// GL_COMBINE (ARB_texture_env_combine): sources, operands and the combiner functions, all
// compile-time constants from the preamble (UNITn_COMBINE_ARGS), so only the chosen path remains.
#define SRC_TEXTURE 0x1702
#define SRC_CONSTANT 0x8576
#define SRC_PRIMARY_COLOR 0x8577
#define SRC_PREVIOUS 0x8578
#define OP_SRC_COLOR 0x0300
#define OP_ONE_MINUS_SRC_COLOR 0x0301
#define OP_SRC_ALPHA 0x0302
#define OP_ONE_MINUS_SRC_ALPHA 0x0303
#define COMBINE_ADD_SIGNED 0x8574
#define COMBINE_INTERPOLATE 0x8575
#define COMBINE_SUBTRACT 0x84E7
#define COMBINE_DOT3_RGB 0x86AE
#define COMBINE_DOT3_RGBA 0x86AF

#define SRC_TEXTURE0 0x84C0
// `crossbar` holds every unit's texture sample (ARB_texture_env_crossbar: GL_TEXTUREn sources)
vec4 combine_source(int source, vec4 previous, vec4 primary, vec4 cs, vec4 cc, vec4 crossbar[8]) {
    if (source == SRC_TEXTURE) return cs;
    if (source == SRC_CONSTANT) return cc;
    if (source == SRC_PRIMARY_COLOR) return primary;
    if (source >= SRC_TEXTURE0 && source < SRC_TEXTURE0 + 8) return crossbar[source - SRC_TEXTURE0];
    return previous;
}

vec3 combine_rgb_operand(vec4 v, int op) {
    if (op == OP_SRC_COLOR) return v.rgb;
    if (op == OP_ONE_MINUS_SRC_COLOR) return 1.0 - v.rgb;
    if (op == OP_SRC_ALPHA) return vec3(v.a);
    return vec3(1.0 - v.a);
}

float combine_alpha_operand(vec4 v, int op) { return op == OP_SRC_ALPHA ? v.a : 1.0 - v.a; }

vec4 texenv_combine(vec4 previous, vec4 primary, vec4 cs, vec4 cc, vec4 crossbar[8], int mode_rgb, int mode_alpha,
                    ivec3 src_rgb, ivec3 src_alpha, ivec3 op_rgb, ivec3 op_alpha, float scale_rgb, float scale_alpha) {
    vec3 a0 = combine_rgb_operand(combine_source(src_rgb.x, previous, primary, cs, cc, crossbar), op_rgb.x);
    vec3 a1 = combine_rgb_operand(combine_source(src_rgb.y, previous, primary, cs, cc, crossbar), op_rgb.y);
    vec3 a2 = combine_rgb_operand(combine_source(src_rgb.z, previous, primary, cs, cc, crossbar), op_rgb.z);
    float b0 = combine_alpha_operand(combine_source(src_alpha.x, previous, primary, cs, cc, crossbar), op_alpha.x);
    float b1 = combine_alpha_operand(combine_source(src_alpha.y, previous, primary, cs, cc, crossbar), op_alpha.y);
    float b2 = combine_alpha_operand(combine_source(src_alpha.z, previous, primary, cs, cc, crossbar), op_alpha.z);
    vec3 rgb;
    if (mode_rgb == ENV_REPLACE) rgb = a0;
    else if (mode_rgb == ENV_MODULATE) rgb = a0 * a1;
    else if (mode_rgb == ENV_ADD) rgb = a0 + a1;
    else if (mode_rgb == COMBINE_ADD_SIGNED) rgb = a0 + a1 - 0.5;
    else if (mode_rgb == COMBINE_INTERPOLATE) rgb = a0 * a2 + a1 * (1.0 - a2);
    else if (mode_rgb == COMBINE_SUBTRACT) rgb = a0 - a1;
    else rgb = vec3(4.0 * dot(a0 - 0.5, a1 - 0.5));  // DOT3_RGB / DOT3_RGBA
    float alpha;
    if (mode_alpha == ENV_REPLACE) alpha = b0;
    else if (mode_alpha == ENV_MODULATE) alpha = b0 * b1;
    else if (mode_alpha == ENV_ADD) alpha = b0 + b1;
    else if (mode_alpha == COMBINE_ADD_SIGNED) alpha = b0 + b1 - 0.5;
    else if (mode_alpha == COMBINE_INTERPOLATE) alpha = b0 * b2 + b1 * (1.0 - b2);
    else alpha = b0 - b1;
    if (mode_rgb == COMBINE_DOT3_RGBA) alpha = rgb.r;  // DOT3_RGBA writes the dot product to alpha too
    return clamp(vec4(rgb * scale_rgb, alpha * scale_alpha), 0.0, 1.0);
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
