"""Draws batches under the fixed-function state: raster state, uniforms, buffers, readback.

All raster state goes through rawgl (never through moderngl's cached setters), applied
only when it changed since the last draw.
"""
import ctypes
import functools
import math
import weakref
from dataclasses import replace

import moderngl
import numpy as np

from . import enums as E
from .geometry import LINES, POINTS, TRIANGLES
from .matrix import safe_inverse
from .shadergen import ProgramCache, key_of

_MODES = {TRIANGLES: moderngl.TRIANGLES, LINES: moderngl.LINES, POINTS: moderngl.POINTS}
_F32 = np.float32


class GpuBatch:
    """A batch's buffers for one shading variant, and a vertex array per program."""

    def __init__(self, mgl, batch, flat):
        # Attribute arrays are made and uploaded on first use by a program, so a draw pays
        # only for what its shader reads (no texcoord buffers for untextured programs).
        k = batch.indices.shape[1]
        n = len(batch.positions)
        if flat:
            order = batch.indices.ravel()
            provoking = np.repeat(batch.provoking, k)
            self.sources = {
                "a_position": lambda: batch.positions[order], "a_normal": lambda: batch.normals[order],
                "a_color": lambda: batch.colors[provoking], "a_lit_position": lambda: batch.positions[provoking],
                "a_lit_normal": lambda: batch.normals[provoking],
            }
            texcoord = lambda unit: batch.texcoords[unit, order]  # noqa: E731
            self.index = None
        else:
            self.sources = {"a_position": lambda: batch.positions, "a_normal": lambda: batch.normals,
                            "a_color": lambda: batch.colors}
            texcoord = lambda unit: batch.texcoords[unit]  # noqa: E731
            indices = batch.indices.ravel()
            identity = len(indices) == n and bool((indices == np.arange(n, dtype=indices.dtype)).all())
            # TRIANGLES / LINES / POINTS in order need no index buffer
            self.index = None if identity else mgl.buffer(indices.astype(np.int32).tobytes())
        for unit in range(batch.texcoords.shape[0]):
            self.sources[f"a_texcoord{unit}"] = functools.partial(texcoord, unit)
        self.buffers = {}
        self.count = batch.indices.size
        self.vaos = {}
        self.mgl = mgl

    def _buffer(self, name):
        entry = self.buffers.get(name)
        if entry is None:
            array = np.ascontiguousarray(self.sources[name](), _F32)
            entry = self.buffers[name] = (self.mgl.buffer(array.tobytes()), array.shape[1])
        return entry

    def vao(self, program):
        vao = self.vaos.get(program.glo)
        if vao is None:
            used = program.extra["uniforms"]
            content = [(*self._buffer(name), name) for name in self.sources if name in used]
            content = [(buffer, f"{size}f", name) for buffer, size, name in content]
            vao = self.mgl.vertex_array(program, content, index_buffer=self.index, index_element_size=4)
            self.vaos[program.glo] = vao
        return vao

    def release(self):
        for vao in self.vaos.values():
            vao.release()
        for buffer, _ in self.buffers.values():
            buffer.release()
        if self.index is not None:
            self.index.release()


class _Uniforms:
    """Writes uniforms a program actually has; arrays are trimmed to the compiled length."""

    def __init__(self, program):
        self.program = program
        self.present = program.extra["uniforms"]

    def set(self, name, values):
        if name not in self.present:
            return
        uniform = self.program[name]
        data = np.asarray(values, dtype=_F32 if uniform.fmt[-1] == "f" else np.int32).ravel()
        self.program[name].write(data[:uniform.array_length * uniform.dimension].tobytes())

    def matrix(self, name, m):
        if name in self.present:
            self.program[name].write(np.ascontiguousarray(np.asarray(m, _F32).T).tobytes())


def _material_values(m):
    return (m.ambient, m.diffuse, m.specular, m.emission, m.shininess)


def _lighting_fingerprint(state):
    """Everything _set_lighting uploads, as a comparable tuple."""
    enables = state.enables
    lights = tuple((l.ambient, l.diffuse, l.specular, l.position, l.spot_direction, l.spot_exponent,
                    l.spot_cutoff, l.attenuation)
                   for i, l in enumerate(state.lights) if enables.get(E.GL_LIGHT0 + i))
    return (lights, state.light_model_ambient, _material_values(state.front_material),
            _material_values(state.back_material))


def _bool(value):
    return 1 if value else 0


class Renderer:
    def __init__(self, context):
        self.context = context
        self.mgl = context.mgl
        self.raw = context.raw
        self.programs = ProgramCache(self.mgl)
        self.applied = {}
        self.draw_calls = 0
        self._point_keys = {}  # ShaderKey -> the same key with point_snap
        self._affine_keys = {}  # (ShaderKey, the batch's q-is-1 per unit) -> the key with `affine` set
        self._q_ones = weakref.WeakKeyDictionary()  # Batch -> per unit: is q 1 at every vertex
        # moderngl turns these on at start; GL starts with them off
        self.raw.glDisable(E.GL_PROGRAM_POINT_SIZE)
        self.raw.glDisable(E.GL_TEXTURE_CUBE_MAP_SEAMLESS)
        self.raw.glPixelStorei(E.GL_PACK_ALIGNMENT, 1)

    def invalidate(self):
        self.applied.clear()

    # -- raster state -------------------------------------------------------------------
    def _apply(self, group, value, setter):
        if self.applied.get(group) != value:
            setter(value)
            self.applied[group] = value

    def _enable(self, cap, on):
        (self.raw.glEnable if on else self.raw.glDisable)(cap)

    def apply_framebuffer_state(self, state):
        """State that both clears and draws obey: scissor and write masks."""
        raw, enabled = self.raw, state.enables.get
        self._apply("scissor", (_bool(enabled(E.GL_SCISSOR_TEST)), state.scissor_box),
                    lambda v: (self._enable(E.GL_SCISSOR_TEST, v[0]), raw.glScissor(*v[1])))
        self._apply("color_mask", state.color_mask, lambda v: raw.glColorMask(*map(_bool, v)))
        self._apply("depth_mask", state.depth_mask, lambda v: raw.glDepthMask(_bool(v)))
        self._apply("stencil_mask", state.stencil_writemask, raw.glStencilMask)

    def apply_draw_state(self, state):
        raw, enabled = self.raw, state.enables.get
        self.apply_framebuffer_state(state)
        self._apply("viewport", state.viewport, lambda v: raw.glViewport(*v))
        self._apply("depth_range", state.depth_range, lambda v: raw.glDepthRange(*v))
        self._apply("depth", (_bool(enabled(E.GL_DEPTH_TEST)), state.depth_func),
                    lambda v: (self._enable(E.GL_DEPTH_TEST, v[0]), raw.glDepthFunc(v[1])))
        self._apply("blend", (_bool(enabled(E.GL_BLEND)), state.blend_func),
                    lambda v: (self._enable(E.GL_BLEND, v[0]), raw.glBlendFunc(*v[1])))
        self._apply("cull", (_bool(enabled(E.GL_CULL_FACE)), state.cull_face_mode, state.front_face),
                    lambda v: (self._enable(E.GL_CULL_FACE, v[0]), raw.glCullFace(v[1]), raw.glFrontFace(v[2])))
        self._apply("stencil", (_bool(enabled(E.GL_STENCIL_TEST)), state.stencil_func, state.stencil_op),
                    lambda v: (self._enable(E.GL_STENCIL_TEST, v[0]), raw.glStencilFunc(*v[1]),
                               raw.glStencilOp(*v[2])))
        # glPolygonMode is done by draw() (per face, edge flags): GL itself always fills
        offset_caps = (E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT)
        self._apply("polygon_offset", (tuple(_bool(enabled(c)) for c in offset_caps), state.polygon_offset),
                    lambda v: ([self._enable(c, on) for c, on in zip(offset_caps, v[0])],
                               raw.glPolygonOffset(*v[1])))
        self._apply("line_width", state.line_width, raw.glLineWidth)
        self._apply("point_size", state.point_size, raw.glPointSize)
        self._apply("seamless", _bool(enabled(E.GL_TEXTURE_CUBE_MAP_SEAMLESS)),
                    lambda v: self._enable(E.GL_TEXTURE_CUBE_MAP_SEAMLESS, v))

    # -- drawing ------------------------------------------------------------------------
    def draw(self, state, batch):
        if batch.empty:
            return
        if batch.kind == TRIANGLES and state.polygon_mode != (E.GL_FILL, E.GL_FILL):
            # core GL has one polygon mode for both faces and no edge flags: decompose here
            for part in batch.unfilled(self._polygon_modes(state, batch)):
                self._draw(state, part)
                part.release()
            return
        self._draw(state, batch)

    def _polygon_modes(self, state, batch):
        """Per triangle: its face's polygon mode, or 0 where GL_CULL_FACE discards it."""
        clip = batch.positions.astype(np.float64) @ (state.projection.top @ state.modelview.top).T
        w = clip[:, 3:4]
        window = clip[:, :2] / np.where(w == 0.0, 1e-30, w) * np.array(state.viewport[2:], dtype=np.float64)
        a, b, c = (window[batch.indices[:, i]] for i in range(3))
        area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
        front = (area > 0) == (state.front_face == E.GL_CCW)
        modes = np.where(front, state.polygon_mode[0], state.polygon_mode[1])
        if state.enables.get(E.GL_CULL_FACE):
            culled = {E.GL_FRONT: front, E.GL_BACK: ~front}.get(state.cull_face_mode, np.ones_like(front))
            modes = np.where(culled, 0, modes)
        return modes

    def _draw(self, state, batch):
        self.context.check_usable()
        textures = self.context.textures
        key = key_of(state, textures, self.context.texgen)
        if batch.kind == POINTS:
            key = self._point_keys.get(key) or self._point_keys.setdefault(key, replace(key, point_snap=True))
        if key.units:
            key = self._affine_key(key, batch)
        program = self.programs.get(key)
        self.apply_draw_state(state)
        self._set_uniforms(state, key, program)
        for index, unit in enumerate(key.units):
            if unit.target:
                textures.resolve(unit.target, state.units[index].bindings[unit.target]).bind(index)
        # GL_POINTS are their own provoking vertices; points from glPolygonMode(GL_POINT) take
        # their polygon's (Mesa's unfilled stage runs after flat shading)
        flat = state.shade_model == E.GL_FLAT
        gpu = batch.gpu.get(flat)
        if gpu is None:
            gpu = batch.gpu[flat] = GpuBatch(self.mgl, batch, flat)
        gpu.vao(program).render(_MODES[batch.kind], vertices=gpu.count)
        self.draw_calls += 1

    def _affine_key(self, key, batch):
        """`key` with `affine` set on the units whose q is exactly 1 at every vertex of `batch`
        (q not generated, an identity texture matrix, every vertex's q 1): their lookups skip
        the division by the interpolated q, which is then 1 up to rounding anyway."""
        ones = self._q_ones.get(batch)
        if ones is None:
            ones = self._q_ones[batch] = tuple(bool((q == 1.0).all()) for q in batch.texcoords[:, :, 3])
        cached = self._affine_keys.get((key, ones))
        if cached is None:
            units = tuple(replace(unit, affine=True) if (unit.target and not unit.texgen[3] and not unit.texture_matrix
                                                         and index < len(ones) and ones[index]) else unit
                          for index, unit in enumerate(key.units))
            cached = self._affine_keys[(key, ones)] = replace(key, units=units)
        return cached

    def _set_uniforms(self, state, key, program):
        u = _Uniforms(program)
        # A program keeps its uniforms between draws: skip what is unchanged since this
        # program's last draw. Matrices are never modified in place (matrix.py / gl/matrix.py replace
        # the stack's top), so the same object means the same values; lighting is compared by value.
        last = program.extra.setdefault("last_uniforms", {})
        modelview = state.modelview.top
        if last.get("modelview") is not modelview:
            u.matrix("u_modelview", modelview)
            if key.needs_normal:
                inverse = safe_inverse(modelview)
                u.set("u_normal_matrix", np.ascontiguousarray(inverse[:3, :3]))  # (M^-1)^T, column-major = M^-1 rows
                row = inverse[2, :3]
                length2 = float(row @ row)
                u.set("u_normal_rescale", 1.0 / math.sqrt(length2) if length2 >= 1e-12 else 1.0)
            last["modelview"] = modelview
        if last.get("projection") is not state.projection.top:
            u.matrix("u_projection", state.projection.top)
            last["projection"] = state.projection.top
        if key.lights is not None:
            fingerprint = _lighting_fingerprint(state)
            if last.get("lighting") != fingerprint:
                self._set_lighting(state, u)
                last["lighting"] = fingerprint
        if key.units:
            count = len(key.units)
            matrices = [state.texture_matrices[i].top for i in range(count)]
            previous = last.get("texture_matrices")
            if previous is None or any(a is not b for a, b in zip(previous, matrices)):
                u.set("u_texture_matrix", np.stack([np.asarray(m, _F32).T for m in matrices]))
                last["texture_matrices"] = matrices
            units = state.units[:count]
            texgen = tuple((g.object_plane, g.eye_plane) for unit in units for g in unit.texgen)
            env_colors = tuple(unit.env_color for unit in units)
            if last.get("texgen") != (texgen, env_colors):
                u.set("u_object_plane", [planes[0] for planes in texgen])
                u.set("u_eye_plane", [planes[1] for planes in texgen])
                u.set("u_env_color", env_colors)
                last["texgen"] = (texgen, env_colors)
            if "samplers" not in last:  # sampler i reads unit i, for the program's whole life
                for index, unit in enumerate(key.units):
                    if unit.target:
                        u.set(f"u_sampler{index}", index)
                last["samplers"] = True
        if key.fog:
            scale = 1.0 if state.fog_end == state.fog_start else 1.0 / (state.fog_end - state.fog_start)
            u.set("u_fog_color", state.fog_color)
            u.set("u_fog_params", (state.fog_density, state.fog_end, scale))
        if key.alpha_func:
            u.set("u_alpha_ref", state.alpha_func[1])
        if key.point_snap:
            u.set("u_viewport", state.viewport)
            u.set("u_point_snap", 0.5 if max(1, round(state.point_size)) % 2 else 0.0)

    def _set_lighting(self, state, u):
        lights = [light for i, light in enumerate(state.lights) if state.enables.get(E.GL_LIGHT0 + i)]
        u.set("u_scene_ambient", state.light_model_ambient)
        if lights:
            u.set("u_light_ambient", [l.ambient for l in lights])
            u.set("u_light_diffuse", [l.diffuse for l in lights])
            u.set("u_light_specular", [l.specular for l in lights])
            positions = []
            for light in lights:
                p = np.asarray(light.position, dtype=np.float64)
                if p[3] == 0.0:
                    length = np.linalg.norm(p[:3])
                    p = np.append(p[:3] / length if length > 0 else p[:3], 0.0)
                else:
                    p = p / p[3]
                positions.append(p)
            u.set("u_light_position", positions)
            directions = []
            for light in lights:
                d = np.asarray(light.spot_direction, dtype=np.float64)
                length = np.linalg.norm(d)
                directions.append(d / length if length > 0 else d)
            u.set("u_light_spot_direction", directions)
            u.set("u_light_attenuation", [l.attenuation for l in lights])
            u.set("u_light_spot_exponent", [l.spot_exponent for l in lights])
            u.set("u_light_spot_cos_cutoff", [math.cos(math.radians(l.spot_cutoff)) for l in lights])
        materials = (state.front_material, state.back_material)
        u.set("u_material_ambient", [m.ambient for m in materials])
        u.set("u_material_diffuse", [m.diffuse for m in materials])
        u.set("u_material_specular", [m.specular for m in materials])
        u.set("u_material_emission", [m.emission for m in materials])
        u.set("u_material_shininess", [m.shininess for m in materials])

    # -- framebuffer --------------------------------------------------------------------
    def clear(self, state, mask):
        raw = self.raw
        self.apply_framebuffer_state(state)
        raw.glClearColor(*state.clear_color)
        raw.glClearDepth(state.clear_depth)
        raw.glClearStencil(state.clear_stencil)
        raw.glClear(mask & (E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT))

    def read_pixels(self, x, y, width, height, fmt=E.GL_RGBA, dtype=np.uint8):
        """Framebuffer pixels, bottom row first, as (height, width, channels)."""
        channels = {E.GL_RGBA: 4, E.GL_RGB: 3, E.GL_RED: 1, E.GL_GREEN: 1, E.GL_BLUE: 1, E.GL_ALPHA: 1,
                    E.GL_LUMINANCE: 1, E.GL_DEPTH_COMPONENT: 1, E.GL_STENCIL_INDEX: 1}[fmt]
        gl_type = {np.uint8: E.GL_UNSIGNED_BYTE, np.float32: E.GL_FLOAT, np.uint32: E.GL_UNSIGNED_INT}[dtype]
        read_format = E.GL_RED if fmt == E.GL_LUMINANCE else fmt
        out = np.empty((height, width, channels), dtype=dtype)
        self.raw.glReadPixels(x, y, width, height, read_format, gl_type, out.ctypes.data_as(ctypes.c_void_p))
        return out

    def release(self):
        self.programs.release()
