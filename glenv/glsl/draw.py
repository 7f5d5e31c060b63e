"""One draw with the user's GLSL program: the variant for the state, its uniforms (built-ins
from State, the user's from the program object, fixed function's for a missing stage), the
textures its samplers read, and the vertex attributes it declares.

Called by the renderer (which owns raster state and the batches' buffers); this module never
imports the renderer.
"""
from dataclasses import replace

import moderngl
import numpy as np

from .. import enums as E
from ..geometry import POINTS, TRIANGLES
from ..shadergen import key_of
from ..state import MAX_TEXTURE_UNITS, TEXCOORD_SLOTS
from .builtins import elements as builtin_elements, values as builtin_values
from .program import FRAGMENT, SAMPLER_TARGETS, VERTEX, variant_for_draw
from .translate import INSTANCE_UNIFORM, VERTEX_ID_ATTRIBUTE, VERTEX_ID_SLOT, StageKey
from .translate import translated, user_name

_F32 = np.float32
# built-in attributes with no array in a batch: their current values (GL's defaults)
_DEFAULTS = {f"a_texcoord{i}": (0.0, 0.0, 0.0, 1.0) for i in range(TEXCOORD_SLOTS)}  # gl_SecondaryColor's slot too


def draw(renderer, state, batch, program):
    ctx = renderer.context
    stages = program.sources
    ff_key = None
    stipple = batch.kind == TRIANGLES and bool(state.enables.get(E.GL_POLYGON_STIPPLE))
    if stipple:
        batch = batch.split_for_pipeline()  # stipple is a draw-pipeline stage on Mesa
    if VERTEX not in stages or FRAGMENT not in stages:
        ff_key = key_of(state, ctx.textures, ctx.texgen)
        if batch.kind == POINTS:
            ff_key = renderer._point_key(state, ff_key)  # snapped, smooth or sprite points as fixed function
        if stipple and FRAGMENT not in stages:
            ff_key = replace(ff_key, polygon_stipple=True)
    variant = variant_for_draw(renderer.mgl, renderer.programs, program, state, ff_key, batch.kind == POINTS,
                               stipple)
    mp = variant.program
    renderer.apply_draw_state(state)
    fixed = variant.key.fixed
    # user clip planes: written by the user's vertex stage (StageKey) or by ff.vert (its key)
    renderer._apply_clip_planes(variant.key.stage_key.clip_planes if VERTEX in stages else fixed.clip_planes)
    if fixed is not None:
        renderer._set_uniforms(state, fixed, mp)
        if variant.key.fixed_stage == "fragment":
            renderer._bind_units(state, fixed)
    present = mp.extra["uniforms"]
    if variant.elements is None:
        variant.elements = builtin_elements(present)
    written = mp.extra["written"]  # a program keeps its uniforms: write only what changed
    for name, value in builtin_values(state, variant.builtins, variant.elements).items():
        if name in present:
            data = _bytes(mp[name], value)
            if written.get(name) != data:
                mp[name].write(data)
                written[name] = data
    _bind_uniform_blocks(renderer, program, mp)
    if INSTANCE_UNIFORM in present:  # gl_InstanceID of an instanced draw (glenv.gl.arrays._instances)
        mp[INSTANCE_UNIFORM].value = getattr(ctx, "instance_id", 0)
    if variant.key.stage_key.alpha_func and "u_alpha_ref" in present:
        mp["u_alpha_ref"].value = float(state.alpha_func[1])
    if variant.key.stage_key.polygon_stipple:
        mp["u_polygon_stipple"].write(np.asarray(state.polygon_stipple, np.uint32).tobytes())
    if variant.key.stage_key.point_snap:
        mp["u_viewport"].value = tuple(float(v) for v in state.viewport)
        if "u_point_size" in present:
            mp["u_point_size"].value = float(state.point_size)
    # equal sources share one compiled program: it holds the values of the GL program last drawn
    if mp.extra["owner"] is not program or mp.extra["owner_version"] != program.values_version:
        for glsl, uniform in variant.user_uniforms.items():
            data = program.values.get(glsl)
            if data is not None:
                count = uniform.array_length
                dtype = np.int32 if uniform.fmt[-1] == "i" else _F32
                uniform.write(np.ascontiguousarray(data[:count], dtype).tobytes())
        mp.extra["owner"], mp.extra["owner_version"] = program, program.values_version
    for glsl, uniform in variant.user_uniforms.items():
        target = SAMPLER_TARGETS.get(uniform.gl_type)
        if target is None:
            continue
        units = program.values[glsl][:, 0]
        for unit in units[:uniform.array_length]:
            unit = int(unit)
            if 0 <= unit < len(state.units):
                texture = ctx.textures.resolve(target, state.units[unit].bindings[target])
                if texture is not None:
                    texture.bind(unit)
    # ff.vert lights GL_FLAT's provoking vertex from its de-indexed arrays; a user vertex
    # shader's colours are flat by their interpolation qualifier instead
    flat = state.shade_model == E.GL_FLAT and VERTEX not in stages
    gpu = renderer._gpu(batch, flat)
    feeds = _feeds(variant, program, gpu)
    vao = gpu.vao(mp, feeds)
    for name, attribute in variant.attributes.items():
        if name in feeds:
            continue
        value = _current_attribute(state, program, name)
        renderer.raw.glVertexAttrib4f(attribute.location, *value)
    if VERTEX in stages:
        # GL_VERTEX_PROGRAM_POINT_SIZE: the user's gl_PointSize (the renderer's own state group)
        renderer._apply("program_point_size", bool(state.enables.get(E.GL_VERTEX_PROGRAM_POINT_SIZE)),
                        lambda on: renderer._enable(E.GL_PROGRAM_POINT_SIZE, on))
    vao.render(renderer.mode_of(batch), vertices=gpu.count)
    renderer.draw_calls += 1


def _bind_uniform_blocks(renderer, program, mp):
    """GL 3.1 uniform blocks: each reads its binding point's buffer range, uploaded to one
    driver buffer per binding point (rewritten only when the bytes changed)."""
    if not program.blocks:
        return
    ctx = renderer.context
    uploads = renderer.__dict__.setdefault("_uniform_blocks", {})  # binding -> (driver buffer, bytes)
    for index, (_, glsl, size) in enumerate(program.blocks):
        binding = program.block_bindings.get(index, 0)
        data = uniform_block_bytes(ctx, binding)
        if data is None:
            continue  # nothing bound: the driver's zeros (GL leaves it undefined)
        data = data[:size] + bytes(max(0, size - len(data)))
        buffer, written = uploads.get(binding, (None, None))
        if buffer is None or buffer.size < size:
            if buffer is not None:
                buffer.release()
            buffer, written = renderer.mgl.buffer(reserve=max(size, 16)), None
        if written != data:
            buffer.write(data)
        uploads[binding] = (buffer, data)
        buffer.bind_to_uniform_block(binding)
        mp[glsl].binding = binding


def uniform_block_bytes(ctx, binding):
    """The bytes of the buffer range at indexed GL_UNIFORM_BUFFER point `binding` (glenv.gl.buffers
    keeps them on ctx.buffers), or None when no buffer is there."""
    registry = ctx.buffers
    name, offset, size = registry.uniform_bindings.get(binding, (0, 0, None)) if registry else (0, 0, None)
    obj = registry.objects.get(name) if name else None
    if obj is None:
        return None
    data = obj.view()[offset:]
    return data if size is None else data[:size]


def _feeds(variant, program, gpu):
    """attribute name in the program -> the batch source that feeds it."""
    feeds = {}
    for name in variant.attributes:
        if name in gpu.sources:
            feeds[name] = name
            continue
        if name == VERTEX_ID_ATTRIBUTE and f"g{VERTEX_ID_SLOT}" in gpu.sources:  # gl_VertexID (translate.py)
            feeds[name] = f"g{VERTEX_ID_SLOT}"
            continue
        index = program.attributes.get(user_name(name), (None,))[0]
        if index == 0:
            feeds[name] = "a_position"  # generic attribute 0 is the vertex position (GL 2.x aliasing)
        elif index is not None and f"g{index}" in gpu.sources:
            feeds[name] = f"g{index}"
    return feeds


def _current_attribute(state, program, name):
    if name in _DEFAULTS:
        if name.startswith("a_texcoord"):
            unit = int(name[len("a_texcoord"):])
            if unit < len(state.texcoords):
                return tuple(state.texcoords[unit])
        return _DEFAULTS[name]
    index = program.attributes.get(user_name(name), (None,))[0]
    return tuple(getattr(state, "vertex_attribs", {}).get(index, (0.0, 0.0, 0.0, 1.0)))


_MATRIX_TYPES = (0x8B5A, 0x8B5B, 0x8B5C)  # GL_FLOAT_MAT2, 3, 4


def _bytes(uniform, value):
    array = np.asarray(value, dtype=np.float64)
    if uniform.gl_type in _MATRIX_TYPES:  # math layout: GL reads columns
        array = np.swapaxes(array, -1, -2)
    data = array.astype(np.int32 if uniform.fmt[-1] == "i" else _F32).ravel()
    return data[:uniform.array_length * uniform.dimension].tobytes()


def raster_position(renderer, state, position, program):
    """glRasterPos through the user's vertex shader (GL 2.x: the raster position is a vertex
    the program transforms): (clip coordinates, front colour, texcoords per unit) by transform
    feedback of the translation, whose unwritten outputs keep GL's current values."""
    translation = translated(program.sources[VERTEX], VERTEX, StageKey())
    units = MAX_TEXTURE_UNITS
    wanted = ["gl_Position"] + [name for name in ["v_color"] + [f"v_texcoord{i}" for i in range(units)]
                                if name in translation.outputs]
    cache = renderer.programs.feedback
    key = ("glsl", translation.source, tuple(wanted))
    mp = cache.get(key)
    if mp is None:
        mp = cache[key] = renderer.mgl.program(vertex_shader=translation.source, varyings=wanted)
    names = {name for name in mp}
    for name, value in builtin_values(state, translation.uniforms).items():
        if name in names:
            mp[name].write(_bytes(mp[name], value))
    for glsl, data in program.values.items():
        if glsl in names:
            uniform = mp[glsl]
            dtype = np.int32 if uniform.fmt[-1] == "i" else _F32
            uniform.write(np.ascontiguousarray(data[:uniform.array_length], dtype).tobytes())
    inputs = {"a_position": position, "a_normal": state.normal, "a_color": state.color,
              **{f"a_texcoord{i}": state.texcoords[i] for i in range(len(state.texcoords))}}
    buffers = [(renderer.mgl.buffer(np.asarray(value, _F32).tobytes()), f"{len(value)}f", name)
               for name, value in inputs.items() if name in names]
    vao = renderer.mgl.vertex_array(mp, buffers)
    for name in names:
        member = mp[name]
        if isinstance(member, moderngl.Attribute) and not any(name == b[2] for b in buffers):
            renderer.raw.glVertexAttrib4f(member.location, *_current_attribute(state, program, name))
    out = renderer.mgl.buffer(reserve=4 * 4 * len(wanted))
    try:
        vao.transform(out, moderngl.POINTS, vertices=1)
        data = np.frombuffer(out.read(), _F32).astype(np.float64)
    finally:
        for item in (vao, out, *(buffer for buffer, _, _ in buffers)):
            item.release()
    values = {name: data[4 * i:4 * i + 4] for i, name in enumerate(wanted)}
    clip = values["gl_Position"]
    color = tuple(float(c) for c in np.clip(values.get("v_color", state.color), 0.0, 1.0))
    texcoords = tuple(tuple(float(c) for c in values.get(f"v_texcoord{i}", state.texcoords[i]))
                      for i in range(units))
    return clip, color, texcoords
