"""The accumulation buffer of a context: full-screen passes through moderngl.

Mesa keeps the accumulation buffer as RGBA_SNORM16 and does glAccum on the CPU with 16-bit
integer arithmetic (main/accum.c): loads and sums truncate toward zero, sums wrap around as C
shorts do, GL_RETURN scales by value / 32767 and packs to the colour buffer. Here the same
integers live exactly in a float32 texture (two, ping-ponged: a pass reads one and writes the
other) and each operation is one pass whose fragment stage does that integer arithmetic; the
colour buffer is read through a copy. The region is the scissor box when GL_SCISSOR_TEST is on
(Mesa's _Xmin.._Ymax), elsewhere a pass keeps the old value.

The only Mesa with an accumulation buffer here is a GLX window (its EGL pbuffer configs have
none), whose colour buffer is sRGB-capable: accum.c unpacks it (GL_ACCUM, GL_LOAD) and packs it
(GL_RETURN) through the sRGB curve although GL_FRAMEBUFFER_SRGB is off, so a GL_LOAD then
GL_RETURN by 0.5 halves the linear value, not the byte (measured on Xvfb: 26 -> 16). glenv does
the same: the bytes decode through Mesa's exact table, GL_RETURN encodes with the curve.
"""
import moderngl
import numpy as np

from . import enums as E

_VERTEX = """
#version 330
in vec2 a_position;
void main() { gl_Position = vec4(a_position, 0.0, 1.0); }
"""

_FRAGMENT = """
#version 330
uniform sampler2D u_accum;
uniform sampler2D u_color;
uniform int u_op;        // 0 ACCUM, 1 LOAD, 2 MULT, 3 ADD, 4 RETURN, 5 CLEAR
uniform float u_value;   // ACCUM/LOAD: value * 32767; MULT: value; ADD: the increment; RETURN: value / 32767
uniform vec4 u_clear;    // CLEAR: FLOAT_TO_SHORT of the clear colour
uniform ivec4 u_box;     // x0, y0, x1, y1 of the region
uniform float u_srgb[256];  // sRGB byte -> linear, as Mesa's util_format_srgb_8unorm_to_linear_float
out vec4 f_out;

vec3 linear_to_srgb(vec3 x) {
    return mix(1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, x * 12.92, lessThanEqual(x, vec3(0.0031308)));
}

vec4 wrap16(vec4 x) { return x - 65536.0 * floor((x + 32768.0) / 65536.0); }  // C's (GLshort) of an int

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    bool inside = all(greaterThanEqual(p, u_box.xy)) && all(lessThan(p, u_box.zw));
    vec4 acc = texelFetch(u_accum, p, 0);
    if (u_op == 4) {
        if (!inside) discard;
        vec4 linear = clamp(acc * u_value, 0.0, 1.0);
        f_out = vec4(linear_to_srgb(linear.rgb), linear.a);
        return;
    }
    if (!inside) { f_out = acc; return; }
    // the colour buffer's bytes unpacked as Mesa's sRGB unpack does: a table for rgb, c * (1 / 255) for a
    ivec4 c = ivec4(round(texelFetch(u_color, p, 0) * 255.0));
    vec4 color = vec4(u_srgb[c.r], u_srgb[c.g], u_srgb[c.b], float(c.a) * (1.0 / 255.0));
    if (u_op == 0) f_out = wrap16(acc + wrap16(trunc(color * u_value)));
    else if (u_op == 1) f_out = wrap16(trunc(color * u_value));
    else if (u_op == 2) f_out = wrap16(trunc(acc * u_value));
    else if (u_op == 3) f_out = wrap16(acc + u_value);
    else f_out = u_clear;
}
"""

OPS = {E.GL_ACCUM: 0, E.GL_LOAD: 1, E.GL_MULT: 2, E.GL_ADD: 3, E.GL_RETURN: 4}
_CLEAR = 5
_UNIT = 14  # texture units of their own, above every fixed-function unit and the pixel-rectangle one


def float_to_short(x):
    """Mesa's FLOAT_TO_SHORT: ((GLint)(65535 * x) - 1) / 2, C's division truncating toward zero."""
    n = int(np.float32(65535.0) * np.float32(x)) - 1
    return int(n / 2)


class AccumBuffer:
    def __init__(self, context):
        self.context = context
        mgl = context.mgl
        self.program = mgl.program(vertex_shader=_VERTEX, fragment_shader=_FRAGMENT)
        self.quad = mgl.buffer(np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32).tobytes())
        self.vao = mgl.vertex_array(self.program, [(self.quad, "2f", "a_position")])
        c = np.arange(256) / 255.0
        self.program["u_srgb"].value = tuple(np.float32(np.where(c <= 0.04045, c / 12.92,
                                                                 ((c + 0.055) / 1.055) ** 2.4)).tolist())
        self.size = None
        self.textures, self.framebuffers, self.color = [], [], None
        self.current = 0

    def _allocate(self):
        size = (self.context.width, self.context.height)
        if size == self.size:
            return
        mgl = self.context.mgl
        self._release_targets()
        self.textures = [mgl.texture(size, 4, dtype="f4") for _ in range(2)]
        for texture in self.textures:
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.framebuffers = [mgl.framebuffer(color_attachments=[t]) for t in self.textures]
        self.color = mgl.texture(size, 4)
        for fbo in self.framebuffers:  # a resized buffer's contents are undefined: zeros here
            fbo.clear(0.0, 0.0, 0.0, 0.0)
        self.size = size

    def _box(self, state):
        if state.enables.get(E.GL_SCISSOR_TEST):
            x, y, w, h = state.scissor_box
            x0, y0 = max(x, 0), max(y, 0)
            return x0, y0, max(min(x + w, self.size[0]), x0), max(min(y + h, self.size[1]), y0)
        return 0, 0, self.size[0], self.size[1]

    def _pass(self, state, op, value=0.0, clear=(0, 0, 0, 0)):
        ctx = self.context
        raw = ctx.raw
        self._allocate()
        if op in (OPS[E.GL_ACCUM], OPS[E.GL_LOAD]):
            # the colour buffer, through a copy: a pass cannot sample a renderbuffer
            raw.glBindFramebuffer(E.GL_FRAMEBUFFER, ctx.framebuffer)
            raw.glActiveTexture(E.GL_TEXTURE0 + _UNIT + 1)
            raw.glBindTexture(E.GL_TEXTURE_2D, self.color.glo)
            raw.glCopyTexSubImage2D(E.GL_TEXTURE_2D, 0, 0, 0, 0, 0, *self.size)
        target = ctx.framebuffer if op == OPS[E.GL_RETURN] else self.framebuffers[1 - self.current].glo
        raw.glBindFramebuffer(E.GL_FRAMEBUFFER, target)
        raw.glViewport(0, 0, *self.size)
        for cap in (E.GL_SCISSOR_TEST, E.GL_DEPTH_TEST, E.GL_STENCIL_TEST, E.GL_BLEND, E.GL_CULL_FACE,
                    E.GL_COLOR_LOGIC_OP, *(E.GL_CLIP_DISTANCE0 + i for i in range(8))):
            raw.glDisable(cap)
        mask = state.color_mask if op == OPS[E.GL_RETURN] else (True,) * 4
        raw.glColorMask(*(1 if m else 0 for m in mask))
        program = self.program
        program["u_op"].value = op
        program["u_value"].value = value
        program["u_clear"].value = tuple(float(c) for c in clear)
        program["u_box"].value = self._box(state)
        self.textures[self.current].use(_UNIT)
        self.color.use(_UNIT + 1)
        program["u_accum"].value = _UNIT
        program["u_color"].value = _UNIT + 1
        self.vao.render(moderngl.TRIANGLE_STRIP, vertices=4)
        if op != OPS[E.GL_RETURN]:
            self.current = 1 - self.current
        raw.glBindFramebuffer(E.GL_FRAMEBUFFER, ctx.framebuffer)
        ctx.renderer.invalidate()  # every raster state this pass set is re-applied by the next draw

    def clear(self, state, color):
        self._pass(state, _CLEAR, clear=[float_to_short(c) for c in color])

    def accum(self, state, op, value):
        """glAccum(op, value) as Mesa's accum(): trivial ADD / MULT / ACCUM values do nothing."""
        f32 = np.float32
        if op == E.GL_ADD:
            if value != 0.0:
                increment = int(f32(value) * f32(32767.0))
                self._pass(state, OPS[op], float((increment + 32768) % 65536 - 32768))
        elif op == E.GL_MULT:
            if value != 1.0:
                self._pass(state, OPS[op], value)
        elif op in (E.GL_ACCUM, E.GL_LOAD):
            if value != 0.0 or op == E.GL_LOAD:
                self._pass(state, OPS[op], float(f32(value) * f32(32767.0)))
        else:
            self._pass(state, OPS[op], float(f32(value) / f32(32767.0)))

    def read(self):
        """The buffer's integer values, (height, width, 4), bottom row first (for tests)."""
        self._allocate()
        data = self.textures[self.current].read()
        return np.frombuffer(data, np.float32).reshape(self.size[1], self.size[0], 4).astype(np.int32)

    def _release_targets(self):
        for item in (*self.framebuffers, *self.textures):
            item.release()
        if self.color is not None:
            self.color.release()
        self.textures, self.framebuffers, self.color = [], [], None

    def release(self):
        self._release_targets()
        for item in (self.vao, self.quad, self.program):
            item.release()
