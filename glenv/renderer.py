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
from .geometry import LINES, POINTS, TRIANGLES, Batch
from .glsl.draw import draw as glsl_draw, raster_position as glsl_raster_position
from .matrix import safe_inverse
from .shadergen import ProgramCache, key_of
from .state import MAX_TEXTURE_UNITS, SECONDARY_COLOR_SLOT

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
            # GL_FLAT colours the secondary colour by the provoking vertex too
            texcoord = lambda unit: batch.texcoords[unit, provoking if unit == SECONDARY_COLOR_SLOT else order]  # noqa: E731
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
        for index, values in batch.attribs.items():  # GLSL generic attributes, fed by glenv.glsl.draw
            self.sources[f"g{index}"] = (lambda v: (lambda: v[order]))(values) if flat else (lambda v: lambda: v)(values)
        self.buffers = {}
        self.count = batch.indices.size
        self.vaos = {}
        self.mgl = mgl

    def _buffer(self, name, kind="f"):
        entry = self.buffers.get((name, kind))
        if entry is None:
            dtype = {"f": _F32, "i": np.int32, "u": np.uint32}[kind]
            array = np.ascontiguousarray(self.sources[name](), dtype)
            entry = self.buffers[(name, kind)] = (self.mgl.buffer(array.tobytes()), array.shape[1])
        return entry

    def vao(self, program, feeds=None):
        """`feeds`: attribute name -> source name where they differ (a GLSL program's generic attributes)."""
        key = program.glo if feeds is None else (program.glo, tuple(feeds.items()))
        vao = self.vaos.get(key)
        if vao is None:
            used = program.extra["uniforms"]
            if feeds is None:
                feeds = {name: name for name in self.sources if name in used}
            content = []
            for name, source in feeds.items():
                # an int / uint GLSL input reads integers (glVertexAttribIPointer's arrays)
                kind = {"i": "i", "I": "u"}.get(getattr(program[name], "shape", "f"), "f")
                buffer, size = self._buffer(source, kind)
                content.append((buffer, f"{size}{kind}", name))
            vao = self.mgl.vertex_array(program, content, index_buffer=self.index, index_element_size=4)
            self.vaos[key] = vao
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
        dtype = {"f": _F32, "I": np.uint32}.get(uniform.fmt[-1], np.int32)
        data = np.asarray(values, dtype=dtype).ravel()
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


def _stippled_lines(state, batch):
    """The "on" runs of a stippled LINES batch as lines of their own, split as Mesa's stipple
    stage (draw_pipe_stipple.c) splits them: the counter steps once per pixel along the major
    axis, or along the line itself for GL_LINE_SMOOTH (ceil(length) per segment), continues
    along a strip or loop (a segment that starts where the previous one ended) and restarts at
    every other segment; pixel k is on when bit
    (counter / factor) mod 16 of the pattern is set. Runs are cut in window space; attributes
    are interpolated at the matching point of the object-space segment."""
    factor, pattern = state.line_stipple
    smooth = bool(state.enables.get(E.GL_LINE_SMOOTH))
    segments = batch.indices
    # Window coordinates in float32 the way Mesa gets them (float32 matrices multiplied in
    # float32, the vertex transform as a chain of multiply-adds, then the viewport): a length
    # a hair over an integer steps the counter once more, shifting every later segment's phase.
    f32 = _F32
    mvp = state.projection.top.astype(f32) @ state.modelview.top.astype(f32)
    p = batch.positions.astype(f32)
    clip = p[:, 0:1] * mvp[:, 0] + p[:, 1:2] * mvp[:, 1] + p[:, 2:3] * mvp[:, 2] + p[:, 3:4] * mvp[:, 3]
    w = clip[:, 3].astype(np.float64)
    x, y, width, height = state.viewport
    half = np.array([width, height], f32) * f32(0.5)
    inverse_w = f32(1.0) / np.where(clip[:, 3] > 0.0, clip[:, 3], f32(1.0))
    window = (clip[:, :2] * inverse_w[:, None] * half + (np.array([x, y], f32) + half)).astype(np.float64)
    starts, ends, sources = [], [], []
    counter = 0
    for k, (a, b) in enumerate(segments):
        if k == 0 or a != segments[k - 1, 1]:
            counter = 0
        if not (w[a] > 0.0 and w[b] > 0.0):
            length = 0.0
        elif smooth:  # the stage measures smooth lines' length as Euclidean, others' by the major axis
            length = float(np.hypot(*(window[b] - window[a])))
        else:
            length = float(np.abs(window[b] - window[a]).max())
        steps = int(math.ceil(length)) if math.isfinite(length) else 0
        on = (pattern >> (((counter + np.arange(steps)) // factor) & 15)) & 1
        counter += steps
        if not on.any():
            continue
        edges = np.flatnonzero(np.diff(np.concatenate([[0], on, [0]])))
        for run_start, run_end in edges.reshape(-1, 2):
            t0, t1 = run_start / length, min(run_end / length, 1.0)
            for t, out in ((t0, starts), (t1, ends)):
                # the object-space parameter whose projection is window-space parameter t
                out.append(t * w[a] / ((1.0 - t) * w[b] + t * w[a]))
            sources.append(k)
    if not sources:
        return Batch(LINES, batch.positions[:0], batch.normals[:0], batch.colors[:0], batch.texcoords[:, :0],
                     np.zeros((0, 2), np.int32), np.zeros(0, np.int32))
    sources = np.asarray(sources)
    a, b = segments[sources, 0], segments[sources, 1]
    s0, s1 = np.asarray(starts)[:, None], np.asarray(ends)[:, None]
    provoking = batch.provoking[sources]

    def runs(values):  # per run: its start, its end, and the provoking vertex's value (GL_FLAT)
        values = np.asarray(values, np.float64)
        first = values[a] + s0 * (values[b] - values[a])
        last = values[a] + s1 * (values[b] - values[a])
        return np.stack([first, last, values[provoking]], axis=1).reshape(-1, values.shape[-1])

    texcoords = np.stack([runs(unit) for unit in batch.texcoords]) if batch.texcoords.shape[0] else \
        np.zeros((0, 3 * len(sources), 4))
    triples = np.arange(3 * len(sources), dtype=np.int32).reshape(-1, 3)
    return Batch(LINES, runs(batch.positions), runs(batch.normals), runs(batch.colors), texcoords,
                 triples[:, :2], triples[:, 2], attribs={i: runs(v) for i, v in batch.attribs.items()})


def _smooth_line_quads(state, batch):
    """Per line of a LINES batch, Mesa's aaline quad (draw_pipe_aaline.c) as two triangles,
    de-indexed: the endpoints' attributes (the provoking vertex's under GL_FLAT, as its
    flatshade stage copies them), the corners in clip coordinates, and the coverage attribute.
    The quad reaches 0.5 pixel past each end and half_width to each side (1 for lines up to 1
    wide, else width / 2 + 0.5)."""
    segments = batch.indices
    clip = batch.positions.astype(np.float64) @ (state.projection.top @ state.modelview.top).T
    a, b = segments[:, 0], segments[:, 1]
    keep = (clip[a, 3] > 0.0) & (clip[b, 3] > 0.0)  # (a line through the eye plane is dropped)
    a, b, provoking = a[keep], b[keep], batch.provoking[keep]
    if not len(a):
        return None
    x, y, width, height = state.viewport
    scale, offset = 0.5 * np.array([width, height], np.float64), np.array([x, y], np.float64)
    window = clip[:, :2] / clip[:, 3:4] * scale + offset + scale
    delta = window[b] - window[a]
    length = np.hypot(delta[:, 0], delta[:, 1])
    safe = np.where(length > 0.0, length, 1.0)
    c, s = delta[:, 0] / safe, delta[:, 1] / safe
    half_width = 1.0 if state.line_width <= 1.0 else 0.5 * state.line_width + 0.5
    half_length = 0.5 * length + 0.5
    ends = (a, a, b, b)
    along = (-0.5, -0.5, 0.5, 0.5)
    across = (half_width, -half_width, half_width, -half_width)
    corners, coverage = [], []
    for end, t_l, t_w in zip(ends, along, across):
        corner = window[end] + np.stack([t_l * c - t_w * s, t_l * s + t_w * c], axis=1)
        ndc = (corner - offset - scale) / scale
        w = clip[end, 3:4]
        corners.append(np.column_stack([ndc * w, clip[end, 2], w[:, 0]]))
        coverage.append(np.column_stack([np.full(len(a), -t_w), np.full(len(a), half_width),
                                         np.sign(t_l) * half_length, half_length]))
    order = (2, 1, 0, 3, 1, 2)  # the stage's triangles (v2, v1, v0), (v3, v1, v2)
    flat = state.shade_model == E.GL_FLAT
    source = [provoking if flat else ends[k] for k in order]

    def per_corner(values):
        return np.stack([values[index] for index in source], axis=1).reshape(-1, values.shape[-1])

    inputs = {
        "a_position": np.stack([batch.positions[ends[k]] for k in order], axis=1).reshape(-1, 4),
        "a_normal": per_corner(batch.normals), "a_color": per_corner(batch.colors),
        "a_lit_position": per_corner(batch.positions), "a_lit_normal": per_corner(batch.normals),
        "a_clip_position": np.stack([corners[k] for k in order], axis=1).reshape(-1, 4),
        "a_aaline": np.stack([coverage[k] for k in order], axis=1).reshape(-1, 4),
    }
    for unit in range(batch.texcoords.shape[0]):
        inputs[f"a_texcoord{unit}"] = per_corner(batch.texcoords[unit])
    return inputs


def _needs_draw_pipeline(state):
    """Whether Mesa sends this state's triangles through its draw module's pipeline stages,
    which split quads, quad strips and polygons along other diagonals
    (geometry.pipeline_decomposition): polygon stipple and unfilled modes do; two-sided
    lighting and polygon offset, which draw_need_pipeline also names, do not on llvmpipe
    (seen: a lit two-sided or offset quad inside the view keeps the filled split)."""
    return bool(state.enables.get(E.GL_POLYGON_STIPPLE) or state.polygon_mode != (E.GL_FILL, E.GL_FILL))


def _clips(state, batch):  # Renderer._clips caches it per batch and transform
    """Whether a vertex of `batch` lies outside the view volume or an enabled user clip plane:
    Mesa's draw module then runs the whole primitive through its clipping pipeline, which
    splits quads and polygons as the pipeline stages do (seen on llvmpipe: one vertex past
    x = w is enough; there is no guard band). A vertex on a boundary within float32 rounding
    (a full-window quad) counts as inside, as it does there in the scenes tested."""
    positions = batch.positions.astype(np.float64)
    eye = positions @ np.asarray(state.modelview.top, np.float64).T
    clip = eye @ np.asarray(state.projection.top, np.float64).T
    if (np.abs(clip[:, :3]) > clip[:, 3:4] * (1.0 + 1e-6)).any():
        return True
    return any(state.enables.get(E.GL_CLIP_PLANE0 + i) and bool((eye @ np.asarray(plane) < 0.0).any())
               for i, plane in enumerate(state.clip_planes))


def _raster_point_size(state):
    """The size points rasterize at without attenuation: glPointSize clamped to GL_POINT_SIZE_MIN
    and _MAX; a smooth point is Mesa's aapoint quad of radius 1, or half the size above 2."""
    size = min(max(state.point_size, state.point_size_min), state.point_size_max)
    if state.enables.get(E.GL_POINT_SMOOTH) and not state.enables.get(E.GL_POINT_SPRITE):
        size = max(size, 2.0)
    return size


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
        self._point_keys = {}  # (ShaderKey, sprite, smooth, attenuated, sprite units) -> the point key
        self._affine_keys = {}  # (ShaderKey, the batch's q-is-1 per unit) -> the key with `affine` set
        self._q_ones = weakref.WeakKeyDictionary()  # Batch -> per unit: is q 1 at every vertex
        self._clip_tests = weakref.WeakKeyDictionary()  # Batch -> (modelview, projection, planes, clips)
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
        color_mask = state.color_mask if state.draw_buffer != E.GL_NONE else (False,) * 4  # glDrawBuffer(GL_NONE)
        self._apply("color_mask", color_mask, lambda v: raw.glColorMask(*map(_bool, v)))
        self._apply("depth_mask", state.depth_mask, lambda v: raw.glDepthMask(_bool(v)))
        self._apply("stencil_mask", (state.stencil_writemask, state.stencil_back_writemask),
                    lambda v: (raw.glStencilMaskSeparate(E.GL_FRONT, v[0]), raw.glStencilMaskSeparate(E.GL_BACK, v[1])))

    def apply_draw_state(self, state):
        raw, enabled = self.raw, state.enables.get
        self.apply_framebuffer_state(state)
        self._apply("viewport", state.viewport, lambda v: raw.glViewport(*v))
        self._apply("depth_range", state.depth_range, lambda v: raw.glDepthRange(*v))
        self._apply("depth", (_bool(enabled(E.GL_DEPTH_TEST)), state.depth_func),
                    lambda v: (self._enable(E.GL_DEPTH_TEST, v[0]), raw.glDepthFunc(v[1])))
        self._apply("blend", (_bool(enabled(E.GL_BLEND)), state.blend_func, state.blend_equation, state.blend_color),
                    lambda v: (self._enable(E.GL_BLEND, v[0]), raw.glBlendFuncSeparate(*v[1]),
                               raw.glBlendEquationSeparate(*v[2]), raw.glBlendColor(*v[3])))
        self._apply("logic_op", (_bool(enabled(E.GL_COLOR_LOGIC_OP)), state.logic_op),
                    lambda v: (self._enable(E.GL_COLOR_LOGIC_OP, v[0]), raw.glLogicOp(v[1])))
        self._apply("cull", (_bool(enabled(E.GL_CULL_FACE)), state.cull_face_mode, state.front_face),
                    lambda v: (self._enable(E.GL_CULL_FACE, v[0]), raw.glCullFace(v[1]), raw.glFrontFace(v[2])))
        self._apply("stencil", (_bool(enabled(E.GL_STENCIL_TEST)), state.stencil_func, state.stencil_op,
                                state.stencil_back_func, state.stencil_back_op),
                    lambda v: (self._enable(E.GL_STENCIL_TEST, v[0]),
                               raw.glStencilFuncSeparate(E.GL_FRONT, *v[1]), raw.glStencilOpSeparate(E.GL_FRONT, *v[2]),
                               raw.glStencilFuncSeparate(E.GL_BACK, *v[3]), raw.glStencilOpSeparate(E.GL_BACK, *v[4])))
        # glPolygonMode is done by draw() (per face, edge flags): GL itself always fills
        offset_caps = (E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT)
        self._apply("polygon_offset", (tuple(_bool(enabled(c)) for c in offset_caps), state.polygon_offset),
                    lambda v: ([self._enable(c, on) for c, on in zip(offset_caps, v[0])],
                               raw.glPolygonOffset(*v[1])))
        self._apply("line_width", state.line_width, raw.glLineWidth)
        self._apply("point_size", _raster_point_size(state), raw.glPointSize)
        self._apply("sprite_origin", state.point_sprite_origin,
                    lambda origin: raw.glPointParameteri(E.GL_POINT_SPRITE_COORD_ORIGIN, origin))
        self._apply("seamless", _bool(enabled(E.GL_TEXTURE_CUBE_MAP_SEAMLESS)),
                    lambda v: self._enable(E.GL_TEXTURE_CUBE_MAP_SEAMLESS, v))

    # -- drawing ------------------------------------------------------------------------
    def draw(self, state, batch):
        if batch.empty:
            return
        sink = self.context.render_sink
        if sink is not None:  # GL_SELECT / GL_FEEDBACK (glRenderMode): primitives become hits or tokens
            sink.draw(state, batch)
            return
        if batch.pipeline_split is not None and (_needs_draw_pipeline(state) or self._clips(state, batch)):
            batch = batch.split_for_pipeline()
        if batch.kind == TRIANGLES and state.polygon_mode != (E.GL_FILL, E.GL_FILL):
            # core GL has one polygon mode for both faces and no edge flags: decompose here
            for part in batch.unfilled(self._polygon_modes(state, batch)):
                if not part.empty:  # (edge flags may leave no edge to draw)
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
        if batch.kind == LINES and state.enables.get(E.GL_LINE_STIPPLE):
            batch = _stippled_lines(state, batch)
        if state.program:
            program = self.context.glsl_objects.objects.get(state.program)
            if program is not None and program.sources:  # an empty linked program is fixed function
                glsl_draw(self, state, batch, program)
                self._release_stippled(state, batch)
                return
        textures = self.context.textures
        key = key_of(state, textures, self.context.texgen)
        if batch.kind == POINTS:
            key = self._point_key(state, key)
        elif batch.kind == LINES and state.enables.get(E.GL_LINE_SMOOTH):
            self._draw_smooth_lines(state, replace(key, line_smooth=True), batch)
            self._release_stippled(state, batch)
            return
        elif batch.kind == TRIANGLES and state.enables.get(E.GL_POLYGON_STIPPLE):
            key = replace(key, polygon_stipple=True)
        if key.units:
            key = self._affine_key(key, batch)
        program = self.programs.get(key)
        self.apply_draw_state(state)
        self._apply_clip_planes(key.clip_planes)
        self._set_uniforms(state, key, program)
        self._bind_units(state, key)
        # GL_POINTS are their own provoking vertices; points from glPolygonMode(GL_POINT) take
        # their polygon's (Mesa's unfilled stage runs after flat shading)
        gpu = self._gpu(batch, state.shade_model == E.GL_FLAT)
        gpu.vao(program).render(_MODES[batch.kind], vertices=gpu.count)
        self.draw_calls += 1
        self._release_stippled(state, batch)

    @staticmethod
    def _release_stippled(state, batch):
        if state.enables.get(E.GL_LINE_STIPPLE) and batch.kind == LINES:  # runs cut for this transform only
            batch.release()

    def _bind_units(self, state, key):
        textures = self.context.textures
        for index, unit in enumerate(key.units):
            if unit.target:
                textures.resolve(unit.target, state.units[index].bindings[unit.target]).bind(index)

    @staticmethod
    def mode_of(batch):
        return _MODES[batch.kind]

    def _gpu(self, batch, flat):
        gpu = batch.gpu.get(flat)
        if gpu is None:
            gpu = batch.gpu[flat] = GpuBatch(self.mgl, batch, flat)
        return gpu

    def _clips(self, state, batch):
        """_clips, remembered per batch for the matrices (replaced, never changed in place) and
        clip planes it was computed under: a display list replayed unchanged pays once."""
        planes = tuple(plane for i, plane in enumerate(state.clip_planes) if state.enables.get(E.GL_CLIP_PLANE0 + i))
        seen = self._clip_tests.get(batch)
        if seen is not None and seen[0] is state.modelview.top and seen[1] is state.projection.top and seen[2] == planes:
            return seen[3]
        result = _clips(state, batch)
        self._clip_tests[batch] = (state.modelview.top, state.projection.top, planes, result)
        return result

    def _point_key(self, state, key):
        """`key` for a point draw: legacy snapped squares, Mesa's smooth discs or sprites, and
        a size per vertex under distance attenuation."""
        enabled = state.enables.get
        sprite = bool(enabled(E.GL_POINT_SPRITE))
        smooth = bool(enabled(E.GL_POINT_SMOOTH)) and not sprite
        attenuated = tuple(state.point_attenuation) != (1.0, 0.0, 0.0)
        sprite_units = sum(1 << i for i, unit in enumerate(state.units[:len(key.units)])
                           if sprite and unit.coord_replace and key.units[i].target)
        wanted = (key, sprite, smooth, attenuated, sprite_units)
        cached = self._point_keys.get(wanted)
        if cached is None:
            cached = self._point_keys[wanted] = replace(
                key, point_snap=not (sprite or smooth), point_smooth=smooth, point_attenuated=attenuated,
                sprite_units=sprite_units)
        self._apply("program_point_size", attenuated, lambda on: self._enable(E.GL_PROGRAM_POINT_SIZE, on))
        return cached

    def _apply_clip_planes(self, mask):
        """GL_CLIP_DISTANCEi on for the planes the program writes (and off for the others)."""
        self._apply("clip_planes", mask,
                    lambda m: [self._enable(E.GL_CLIP_DISTANCE0 + i, m >> i & 1) for i in range(8)])

    def _draw_smooth_lines(self, state, key, batch):
        """GL_LINE_SMOOTH as Mesa's aaline stage draws it: each line a quad of triangles with a
        coverage attribute, culling off (draw_get_rasterizer_no_cull)."""
        program = self.programs.get(key)
        self.apply_draw_state(state)
        self._apply_clip_planes(key.clip_planes)
        self._enable(E.GL_CULL_FACE, False)
        self.applied.pop("cull", None)
        self._set_uniforms(state, key, program)
        textures = self.context.textures
        for index, unit in enumerate(key.units):
            if unit.target:
                textures.resolve(unit.target, state.units[index].bindings[unit.target]).bind(index)
        inputs = _smooth_line_quads(state, batch)
        if inputs is None:
            return
        vao, buffers = self._vertex_array(program, inputs)
        try:
            vao.render(moderngl.TRIANGLES, vertices=len(inputs["a_position"]))
            self.draw_calls += 1
        finally:
            for item in (vao, *buffers):
                item.release()

    def _vertex_array(self, program, inputs):
        """A one-off vertex array of `inputs` (attribute name -> (n, k) array) for the attributes
        `program` reads, and its buffers, to release after the draw."""
        used = program.extra["uniforms"]
        content = [(self.mgl.buffer(np.ascontiguousarray(value, _F32).tobytes()), f"{np.shape(value)[1]}f", name)
                   for name, value in inputs.items() if name in used]
        return self.mgl.vertex_array(program, content), [buffer for buffer, _, _ in content]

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
        if key.clip_planes:
            u.set("u_clip_planes", state.clip_planes)
        if key.polygon_stipple:
            u.set("u_polygon_stipple", state.polygon_stipple)
        if key.point_snap:
            u.set("u_viewport", state.viewport)
            u.set("u_point_snap", 0.5 if max(1, round(_raster_point_size(state))) % 2 else 0.0)
        if key.point_attenuated:
            u.set("u_point_size", (state.point_size, state.point_size_min, state.point_size_max))
            u.set("u_point_attenuation", state.point_attenuation)
        elif key.point_smooth:
            u.set("u_point_radius", 0.5 * _raster_point_size(state))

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

    # -- pixel rectangles ---------------------------------------------------------------
    def vertex_outputs(self, state, positions, normals, colors, texcoords, untextured_matrix=True):
        """Vertices through this state's own vertex stage by transform feedback of ff.vert, as
        Mesa's st_RasterPos and its select/feedback draw module run the vertex program: per vertex
        (n rows) the clip coordinates, the lit front colour, the back colour (two-sided lighting,
        else None) and per unit the texcoords after texgen and the texture matrix. A unit without
        a texture has no texgen; `untextured_matrix` says whether its texture matrix still applies
        (glRasterPos: yes, rastpos.c; the vertex program of select/feedback: no, texcoords as given)."""
        self.context.check_usable()
        key = key_of(state, self.context.textures, "vertex")
        key = replace(key, flat_lit=False, fragment_lighting=False, point_snap=False,
                      units=tuple(replace(unit, fragment=False, affine=False) for unit in key.units))
        varyings = ["gl_Position", "v_color"] + (["v_back_color"] if key.two_side else []) + \
            [f"v_texcoord{i}" for i in range(len(key.units))]
        program = self.programs.vertex_feedback(key, varyings)
        self._set_uniforms(state, key, program)
        n = len(positions)
        inputs = {"a_position": positions, "a_normal": normals, "a_color": colors,
                  **{f"a_texcoord{i}": texcoords[i] for i in range(len(key.units))}}
        inputs = {name: np.broadcast_to(np.asarray(value, _F32), (n, np.shape(value)[-1])) for name, value in inputs.items()}
        vao, buffers = self._vertex_array(program, inputs)
        width = 4 * (len(varyings))
        out = self.mgl.buffer(reserve=4 * width * n)
        try:
            vao.transform(out, moderngl.POINTS, vertices=n)
            data = np.frombuffer(out.read(), _F32).astype(np.float64).reshape(n, width)
        finally:
            for item in (vao, out, *buffers):
                item.release()
        clip, color = data[:, 0:4], data[:, 4:8]
        back = data[:, 8:12] if key.two_side else None
        first = 12 if key.two_side else 8
        units = []
        for unit in range(MAX_TEXTURE_UNITS):
            if unit < len(key.units) and key.units[unit].target:
                units.append(data[:, first + 4 * unit:first + 4 * unit + 4])
            else:  # no texture here, so no texgen code
                matrix = np.asarray(state.texture_matrices[unit].top, np.float64) if untextured_matrix else np.eye(4)
                given = texcoords[unit] if unit < len(texcoords) else (0.0, 0.0, 0.0, 1.0)
                units.append(np.broadcast_to(np.asarray(given, np.float64), (n, 4)) @ matrix.T)
        return clip, color, back, units

    def raster_position(self, state, position):
        """glRasterPos's point through the vertex stage (vertex_outputs): (clip coordinates, lit
        front colour, per unit the texcoords after texgen and the texture matrix, the raster
        distance)."""
        self.context.check_usable()
        program = self.context.glsl_objects.objects.get(state.program) if state.program else None
        if program is not None and "vertex" in program.sources:
            clip, color, texcoords = glsl_raster_position(self, state, position, program)
            eye = np.asarray(state.modelview.top, np.float64) @ np.asarray(position, np.float64)
            return clip, color, texcoords, float(np.linalg.norm(eye[:3]))
        clip, color, _, units = self.vertex_outputs(state, [position], [state.normal], [state.color],
                                                    [[t] for t in state.texcoords])
        texcoords = tuple(tuple(float(c) for c in unit[0]) for unit in units)
        # Mesa's rastpos.c: the raster distance is the eye position's length (not fog's |z|)
        eye = np.asarray(state.modelview.top, np.float64) @ np.asarray(position, np.float64)
        distance = float(np.linalg.norm(eye[:3]))
        return clip[0], tuple(float(c) for c in color[0]), texcoords, distance

    def draw_pixel_rect(self, state, kind, image, corner, zoom=(1.0, 1.0)):
        """The fragments of a pixel rectangle through texturing, fog and the per-fragment
        operations: `image` (h, w, 4) float32 (the mask or depth in channel 0 for bitmaps and
        depth images), its lower-left corner at window `corner`, each texel zoomed."""
        self.context.check_usable()
        textures = self.context.textures
        key = key_of(state, textures, self.context.texgen)
        key = replace(key, lights=None, local_viewer=False, two_side=False, color_material=0,
                      color_material_sides=0, normal_mode=0, flat_lit=False, fragment_lighting=False,
                      point_snap=False, shininess_zero=False, pixels=kind, clip_planes=0, fog_coord=False,
                      units=tuple(replace(unit, texgen=(0, 0, 0, 0), fragment=False, texture_matrix=False,
                                          affine=False) for unit in key.units))
        program = self.programs.get(key)
        self.apply_draw_state(state)
        self._apply_clip_planes(0)
        # Pixel rectangles are neither culled nor offset, and not clipped to the viewport: the
        # quad is placed in a viewport of the whole framebuffer (as Mesa's st_DrawPixels does).
        raw, width, height = self.raw, self.context.width, self.context.height
        raw.glViewport(0, 0, width, height)
        raw.glDepthRange(0.0, 1.0)
        self._enable(E.GL_CULL_FACE, False)
        for cap in (E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT):
            self._enable(cap, False)
        for group in ("viewport", "depth_range", "cull", "polygon_offset"):
            self.applied.pop(group, None)
        self._set_uniforms(state, key, program)
        u = _Uniforms(program)
        u.set("u_pixel_rect", (corner[0], corner[1], zoom[0], zoom[1]))
        u.set("u_pixels", MAX_TEXTURE_UNITS)
        for index, unit in enumerate(key.units):
            if unit.target:
                textures.resolve(unit.target, state.units[index].bindings[unit.target]).bind(index)
        rows, columns = image.shape[:2]
        x0, y0 = corner
        x1, y1 = x0 + columns * zoom[0], y0 + rows * zoom[1]
        z = 2.0 * state.raster.window[2] - 1.0
        quad = np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y0), (x1, y1), (x0, y1)], np.float64)
        ndc = quad / (width, height) * 2.0 - 1.0
        inputs = {"a_position": np.column_stack([ndc, np.full(6, z), np.ones(6)]),
                  "a_color": np.tile(state.raster.color, (6, 1)),
                  **{f"a_texcoord{i}": np.tile(state.raster.texcoords[i], (6, 1)) for i in range(len(key.units))}}
        texture = self.mgl.texture((columns, rows), 4, np.ascontiguousarray(image, _F32).tobytes(), dtype="f4")
        texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        vao, buffers = self._vertex_array(program, inputs)
        try:
            texture.use(MAX_TEXTURE_UNITS)
            vao.render(moderngl.TRIANGLES, vertices=6)
            self.draw_calls += 1
        finally:
            for item in (vao, texture, *buffers):
                item.release()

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
        gl_type = {np.uint8: E.GL_UNSIGNED_BYTE, np.float32: E.GL_FLOAT, np.uint32: E.GL_UNSIGNED_INT,
                   np.int8: E.GL_BYTE, np.int16: E.GL_SHORT, np.int32: E.GL_INT,
                   np.uint16: E.GL_UNSIGNED_SHORT}[np.dtype(dtype).type]
        read_format = E.GL_RED if fmt == E.GL_LUMINANCE else fmt
        out = np.empty((height, width, channels), dtype=dtype)
        self.raw.glReadPixels(x, y, width, height, read_format, gl_type, out.ctypes.data_as(ctypes.c_void_p))
        return out

    def release(self):
        self.programs.release()
