"""Client vertex arrays: glXxxPointer, glDrawArrays/glDrawElements, glArrayElement,
glInterleavedArrays (Mesa's varray.c, draw.c)."""
import ctypes

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..geometry import Batch
from ..state import SECONDARY_COLOR_SLOT, TEXCOORD_SLOTS
from ._entry import _compile_fail, _entry, _fail, _outside_begin, _typed, _unit_of
from .buffers import BufferOffset, bound_pointer
from .enable import array_key
from ..glsl.program import MAX_VERTEX_ATTRIBS, VERTEX
from ..glsl.translate import VERTEX_ID_SLOT, uses_vertex_id
from .immediate import _PRIMITIVES, _submit, _texcoord, glColor4f, glNormal3f, glVertex4f

np = lazy_numpy(__name__)


# GL type -> numpy dtype name (names: numpy is imported on first use, glenv/_lazy.py)
_TYPES = {E.GL_BYTE: "int8", E.GL_UNSIGNED_BYTE: "uint8", E.GL_SHORT: "int16", E.GL_UNSIGNED_SHORT: "uint16",
          E.GL_INT: "int32", E.GL_UNSIGNED_INT: "uint32", E.GL_FLOAT: "float32", E.GL_DOUBLE: "float64"}


class ClientArray:
    """A glXxxPointer: data converted to an (n, size) float array when drawn."""

    __slots__ = ("size", "dtype", "stride", "data", "buffer_name")

    def __init__(self, size, dtype, stride, data, buffer_name=0):
        self.size, self.dtype, self.stride, self.data = size, dtype, stride, data
        self.buffer_name = buffer_name  # the GL_ARRAY_BUFFER it reads from (glGet*_ARRAY_BUFFER_BINDING)

    def rows(self, normalized=False):
        itemsize = np.dtype(self.dtype).itemsize
        raw = _as_bytes(self.data, self.dtype)
        stride = self.stride or self.size * itemsize
        count = (len(raw) - self.size * itemsize) // stride + 1 if len(raw) >= self.size * itemsize else 0
        view = np.lib.stride_tricks.as_strided(np.frombuffer(raw, dtype=np.uint8), (count, self.size * itemsize),
                                               (stride, 1))
        values = np.ascontiguousarray(view).view(self.dtype).reshape(count, self.size).astype(np.float64)
        if normalized and np.issubdtype(self.dtype, np.integer):
            values /= np.iinfo(self.dtype).max
        return values


def _as_bytes(data, dtype):
    if isinstance(data, BufferOffset):  # a buffer object's bytes as they are now
        return data.tobytes()
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    if isinstance(data, ctypes.Array):
        return bytes(memoryview(data).cast("B"))
    array = np.asarray(data)
    if array.dtype != dtype and not (array.dtype.kind == "V"):
        array = array.astype(dtype)
    return np.ascontiguousarray(array).tobytes()


def _pointer(kind, size, type_, stride, data, function, sizes, types):
    ctx = current()
    _outside_begin(ctx, function)
    # Mesa's order (validate_array, then validate_array_format): stride, type, size
    if int(stride) < 0:
        _fail(E.GL_INVALID_VALUE, function, "negative stride")
    dtype = _TYPES.get(int(type_))
    if dtype is None or int(type_) not in types:
        _fail(E.GL_INVALID_ENUM, function, f"{int(type_):#x} is not a valid type")
    if int(size) not in sizes:
        _fail(E.GL_INVALID_VALUE, function, f"size {size} is not one of {sizes}")
    key = array_key(ctx, kind)
    data = bound_pointer(ctx, E.GL_ARRAY_BUFFER, data)  # an offset while a buffer is bound
    name = data.buffer.name if isinstance(data, BufferOffset) else 0
    ctx.client_arrays[key] = ClientArray(int(size), dtype, int(stride), data, name)


_FLOATISH = (E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE)


@_entry
def glVertexPointer(size, type, stride, pointer):
    _pointer("vertex", size, type, stride, pointer, "glVertexPointer", (2, 3, 4), _FLOATISH)


@_entry
def glNormalPointer(type, stride, pointer):
    _pointer("normal", 3, type, stride, pointer, "glNormalPointer", (3,), (E.GL_BYTE,) + _FLOATISH)


@_entry
def glColorPointer(size, type, stride, pointer):
    _pointer("color", size, type, stride, pointer, "glColorPointer", (3, 4), tuple(_TYPES))


@_entry
def glFogCoordPointer(type, stride, pointer):
    _pointer("fogcoord", 1, type, stride, pointer, "glFogCoordPointer", (1,), (E.GL_FLOAT, E.GL_DOUBLE))


@_entry
def glEdgeFlagPointer(stride, pointer):
    """Edge flags, one GLboolean per vertex (PyOpenGL passes them as bytes / uint8 / bool arrays)."""
    pointer = np.asarray(pointer, np.uint8) if isinstance(pointer, (list, tuple, np.ndarray)) else pointer
    _pointer("edge", 1, E.GL_UNSIGNED_BYTE, stride, pointer, "glEdgeFlagPointer", (1,), (E.GL_UNSIGNED_BYTE,))


glEdgeFlagPointerb = glEdgeFlagPointer


@_entry
def glTexCoordPointer(size, type, stride, pointer):
    _pointer("texcoord", size, type, stride, pointer, "glTexCoordPointer", (1, 2, 3, 4), _FLOATISH)


# PyOpenGL's typed variants (glVertexPointerf(array), glColorPointerub(array)…): the type from
# the suffix, the size from the array's last axis, stride 0
_SUFFIXES = {"b": E.GL_BYTE, "ub": E.GL_UNSIGNED_BYTE, "s": E.GL_SHORT, "us": E.GL_UNSIGNED_SHORT, "i": E.GL_INT,
             "ui": E.GL_UNSIGNED_INT, "f": E.GL_FLOAT, "d": E.GL_DOUBLE}


def _typed_pointer(function, gl_type, sized):
    def pointer_variant(pointer):
        vbo = getattr(pointer, "vbo", pointer)  # a PyOpenGL VBO (or offset into one): read from the buffer
        if hasattr(vbo, "bind") and hasattr(vbo, "buffers"):
            shape = np.shape(vbo.data)
            if sized:
                function(shape[-1] if shape else 1, gl_type, 0, pointer)
            else:
                function(gl_type, 0, pointer)
            return
        data = _typed(pointer, _TYPES[gl_type])
        if sized:
            function(data.shape[-1] if data.ndim else 1, gl_type, 0, data)
        else:
            function(gl_type, 0, data)
    pointer_variant.__name__ = pointer_variant.__qualname__ = function.__name__ + next(
        suffix for suffix, value in _SUFFIXES.items() if value == gl_type)
    return pointer_variant


glVertexPointerd, glVertexPointerf, glVertexPointeri, glVertexPointers = (
    _typed_pointer(glVertexPointer, t, True) for t in (E.GL_DOUBLE, E.GL_FLOAT, E.GL_INT, E.GL_SHORT))
glTexCoordPointerd, glTexCoordPointerf, glTexCoordPointeri, glTexCoordPointers = (
    _typed_pointer(glTexCoordPointer, t, True) for t in (E.GL_DOUBLE, E.GL_FLOAT, E.GL_INT, E.GL_SHORT))
glNormalPointerb, glNormalPointerd, glNormalPointerf, glNormalPointeri, glNormalPointers = (
    _typed_pointer(glNormalPointer, t, False) for t in (E.GL_BYTE, E.GL_DOUBLE, E.GL_FLOAT, E.GL_INT, E.GL_SHORT))
(glColorPointerb, glColorPointerd, glColorPointerf, glColorPointeri, glColorPointers, glColorPointerub,
 glColorPointerui, glColorPointerus) = (
    _typed_pointer(glColorPointer, t, True) for t in (E.GL_BYTE, E.GL_DOUBLE, E.GL_FLOAT, E.GL_INT, E.GL_SHORT,
                                                      E.GL_UNSIGNED_BYTE, E.GL_UNSIGNED_INT, E.GL_UNSIGNED_SHORT))


@_entry
def glClientActiveTexture(texture):
    ctx = current()
    _outside_begin(ctx, "glClientActiveTexture")
    ctx.state.client_active_texture = _unit_of(texture, "glClientActiveTexture")


def _gather(ctx, order):
    """Vertex data for the array elements `order` (a numpy index array), as a Batch's arrays."""
    state, arrays, enabled = ctx.state, ctx.client_arrays, ctx.client_enables
    n = len(order)
    positions = np.zeros((n, 4))
    positions[:, 3] = 1.0
    if _position_array(ctx) in arrays:  # else a vertex shader draws from other attributes (or none)
        rows = arrays[_position_array(ctx)].rows()[order]
        positions[:, :rows.shape[1]] = rows

    def attribute(kind, current_value, width, normalized):
        if kind in enabled and kind in arrays:
            values = arrays[kind].rows(normalized)[order]
            out = np.tile(np.asarray(current_value if kind != "color" else (0, 0, 0, 1.0), dtype=np.float64), (n, 1))
            if kind == "normal" or kind == "color":
                out[:, :values.shape[1]] = values
            else:
                out[:] = (0.0, 0.0, 0.0, 1.0)
                out[:, :values.shape[1]] = values
            return out
        return np.tile(np.asarray(current_value, dtype=np.float64), (n, 1))

    normals = attribute("normal", state.normal, 3, True)
    colors = attribute("color", state.color, 4, True)
    # the last slot is the current fog coordinate (state.FOG_COORD_SLOT; no fog-coordinate array)
    # and then the secondary colour (state.SECONDARY_COLOR_SLOT), normalized as colours are
    texcoords = np.stack([attribute(("texcoord", u), state.texcoords[u], 4, u == SECONDARY_COLOR_SLOT)
                          for u in range(TEXCOORD_SLOTS)])
    return positions, normals, colors, texcoords


def _position_array(ctx):
    """GL 2.x: an enabled generic array 0 is the vertex position (it aliases glVertexPointer)."""
    generic = ("generic", 0)
    return generic if generic in ctx.client_enables and generic in ctx.client_arrays else "vertex"


def _has_positions(ctx):
    """Whether a draw draws: with a position array, or under a vertex shader, which may read any
    attributes or none (Mesa's compatibility check wants a position only for fixed function)."""
    return ("vertex" in ctx.client_enables or ("generic", 0) in ctx.client_enables
            or _vertex_program(ctx) is not None)


def _vertex_program(ctx):
    """The linked vertex shader source in use, or None."""
    registry = getattr(ctx, "glsl_objects", None)
    program = registry.objects.get(ctx.state.program) if registry is not None and ctx.state.program else None
    return None if program is None else program.sources.get(VERTEX)


def _with_generic(ctx, batch, order, instance=0):
    """The batch with the enabled generic attribute arrays (glVertexAttribPointer, index >= 1);
    an array with a divisor d (glVertexAttribDivisor) gives every vertex its row instance // d."""
    normalized, divisors = ctx.generic_normalized, ctx.generic_divisors
    attribs = {}
    for key in ctx.client_enables:
        if isinstance(key, tuple) and key[0] == "generic" and key[1] > 0 and key in ctx.client_arrays:
            rows = ctx.client_arrays[key].rows(normalized.get(key[1], False))
            divisor = divisors.get(key[1], 0)
            values = rows[order] if not divisor else np.repeat(rows[instance // divisor][None], len(order), 0)
            out = np.zeros((len(order), 4), dtype=np.float32)
            out[:, 3] = 1.0
            out[:, :values.shape[1]] = values
            attribs[key[1]] = out
    source = _vertex_program(ctx) if ctx.state.program else None
    if source is not None and uses_vertex_id(source):  # gl_VertexID: each vertex's array index
        attribs[VERTEX_ID_SLOT] = np.zeros((len(order), 4), np.float32)
        attribs[VERTEX_ID_SLOT][:, 0] = order
    if attribs:
        batch.attribs = attribs
    return batch


def _check_draw(ctx, mode, count, function):
    _outside_begin(ctx, function)
    # count before mode, as Mesa's validate_DrawArrays/Elements; while compiling these are
    # compile errors (Mesa's save_DrawArrays, which checks the mode first): stored in the list,
    # raised now unless GL_COMPILE
    checks = [(int(count) < 0, E.GL_INVALID_VALUE, "negative count"),
              (int(mode) not in _PRIMITIVES, E.GL_INVALID_ENUM, f"{int(mode):#x} is not a valid primitive mode")]
    for failed, code, message in (checks[::-1] if ctx.compiler is not None else checks):
        if failed:
            _compile_fail(ctx, code, function, message)
    return int(mode)


@_entry
def glDrawArrays(mode, first, count):
    ctx = current()
    mode = _check_draw(ctx, mode, count, "glDrawArrays")
    # A negative first is no error in Mesa's compatibility profile (it reads before the array:
    # undefined); glenv accepts it too and draws nothing, having nothing there to read.
    if not _has_positions(ctx) or int(count) == 0 or int(first) < 0:
        return
    order = np.arange(int(first), int(first) + int(count))
    _submit(ctx, _with_generic(ctx, Batch.from_primitive(mode, *_gather(ctx, order)), order), mode)


@_entry
def glDrawElements(mode, count, type, indices):
    _draw_elements(current(), mode, count, type, indices, 1, "glDrawElements")


def _not_compiled(ctx, function):
    """Mesa's save_DrawArraysInstanced / save_DrawElementsInstanced: an instanced draw while a list
    is being compiled (either mode) is GL_INVALID_OPERATION at once, drawn and recorded nowhere."""
    if ctx.compiler is not None:
        _fail(E.GL_INVALID_OPERATION, function, "not allowed while a display list is being compiled")


def _draw_elements(ctx, mode, count, type, indices, instances, function, base_vertex=0):
    if function == "glDrawElementsInstanced":
        _not_compiled(ctx, function)
    mode = _check_draw(ctx, mode, count, function)
    dtype = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_UNSIGNED_SHORT: np.uint16, E.GL_UNSIGNED_INT: np.uint32}.get(int(type))
    if dtype is None:
        _fail(E.GL_INVALID_ENUM, function, f"{int(type):#x} is not an index type")
    if int(instances) < 0:
        _fail(E.GL_INVALID_VALUE, function, "negative instance count")
    if not _has_positions(ctx) or int(count) == 0:
        return
    indices = bound_pointer(ctx, E.GL_ELEMENT_ARRAY_BUFFER, indices)  # an offset while a buffer is bound
    order = np.frombuffer(_as_bytes(indices, dtype), dtype=dtype)[:int(count)].astype(np.int64) + int(base_vertex)
    _instances(ctx, int(instances), lambda instance: _submit(ctx, _with_generic(
        ctx, Batch.from_primitive(mode, *_gather(ctx, order), indexed=True), order, instance)))


def _instances(ctx, count, draw):
    """An instanced draw as `count` draws, one per instance: generic arrays with a divisor
    advance per instance, and a 1.40+ vertex shader's gl_InstanceID (a uniform there,
    glenv.glsl.translate) reads ctx.instance_id."""
    try:
        for instance in range(count):
            ctx.instance_id = instance
            draw(instance)
    finally:
        ctx.instance_id = 0


@_entry
def glDrawElementsInstanced(mode, count, type, indices, instancecount):
    """GL 3.1 (ARB_draw_instanced)."""
    _draw_elements(current(), mode, count, type, indices, instancecount, "glDrawElementsInstanced")


@_entry
def glDrawElementsBaseVertex(mode, count, type, indices, basevertex):
    """GL 3.2 (ARB_draw_elements_base_vertex): every index plus `basevertex`."""
    _draw_elements(current(), mode, count, type, indices, 1, "glDrawElementsBaseVertex", basevertex)


@_entry
def glDrawArraysInstanced(mode, first, count, instancecount):
    """GL 3.1 (ARB_draw_instanced): glDrawArrays once per instance, validated as Mesa's
    validate_draw_arrays (counts, then the mode; a negative first is GL_INVALID_VALUE here)."""
    ctx = current()
    _not_compiled(ctx, "glDrawArraysInstanced")
    _outside_begin(ctx, "glDrawArraysInstanced")
    if int(first) < 0:
        _fail(E.GL_INVALID_VALUE, "glDrawArraysInstanced", "negative first")
    if int(instancecount) < 0:
        _fail(E.GL_INVALID_VALUE, "glDrawArraysInstanced", "negative instance count")
    mode = _check_draw(ctx, mode, count, "glDrawArraysInstanced")
    if not _has_positions(ctx) or int(count) == 0:
        return
    order = np.arange(int(first), int(first) + int(count))
    _instances(ctx, int(instancecount), lambda instance: _submit(ctx, _with_generic(
        ctx, Batch.from_primitive(mode, *_gather(ctx, order)), order, instance), mode))


@_entry
def glVertexAttribDivisor(index, divisor):
    """GL 3.3 (ARB_instanced_arrays): generic array `index` advances once per `divisor` instances."""
    ctx = current()
    _outside_begin(ctx, "glVertexAttribDivisor")
    if not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        _fail(E.GL_INVALID_VALUE, "glVertexAttribDivisor", f"index {int(index)} is not below {MAX_VERTEX_ATTRIBS}")
    ctx.generic_divisors = {**ctx.generic_divisors, int(index): int(divisor)}


@_entry
def glDrawRangeElements(mode, start, end, count, type, indices):
    """glDrawElements with the index range promised (GL 1.2, EXT_draw_range_elements)."""
    _outside_begin(current(), "glDrawRangeElements")
    if int(end) < int(start):  # checked first, as Mesa's _mesa_validate_DrawRangeElements
        _fail(E.GL_INVALID_VALUE, "glDrawRangeElements", "end < start")
    glDrawElements(mode, count, type, indices)


_INDEX_TYPES = (E.GL_UNSIGNED_BYTE, E.GL_UNSIGNED_SHORT, E.GL_UNSIGNED_INT)


def _multi(values, drawcount):
    return [int(v) for v in np.atleast_1d(np.asarray(values, dtype=np.int64)).ravel()[:drawcount]]


@_entry
def glMultiDrawArrays(mode, first, count, drawcount):
    """glDrawArrays once per (first[i], count[i]) (GL 1.4), all validated first as Mesa does."""
    ctx = current()
    _outside_begin(ctx, "glMultiDrawArrays")
    if int(drawcount) < 0:
        _fail(E.GL_INVALID_VALUE, "glMultiDrawArrays", "negative drawcount")
    firsts, counts = _multi(first, int(drawcount)), _multi(count, int(drawcount))
    for n in counts or [0]:
        _check_draw(ctx, mode, n, "glMultiDrawArrays")
    for start, n in zip(firsts, counts):
        glDrawArrays(mode, start, n)


@_entry
def glMultiDrawElements(mode, count, type, indices, drawcount):
    """glDrawElements once per (count[i], indices[i]) (GL 1.4), all validated first as Mesa does."""
    ctx = current()
    _outside_begin(ctx, "glMultiDrawElements")
    if int(drawcount) < 0:
        _fail(E.GL_INVALID_VALUE, "glMultiDrawElements", "negative drawcount")
    if int(mode) not in _PRIMITIVES:
        _fail(E.GL_INVALID_ENUM, "glMultiDrawElements", f"{int(mode):#x} is not a valid primitive mode")
    if int(type) not in _INDEX_TYPES:
        _fail(E.GL_INVALID_ENUM, "glMultiDrawElements", f"{int(type):#x} is not an index type")
    counts = _multi(count, int(drawcount))
    if any(n < 0 for n in counts):
        _fail(E.GL_INVALID_VALUE, "glMultiDrawElements", "negative count")
    itemsize = {E.GL_UNSIGNED_BYTE: 1, E.GL_UNSIGNED_SHORT: 2, E.GL_UNSIGNED_INT: 4}[int(type)]
    for n, pointer in zip(counts, list(indices)[:len(counts)]):
        if isinstance(pointer, int) and not isinstance(bound_pointer(ctx, E.GL_ELEMENT_ARRAY_BUFFER, pointer),
                                                       BufferOffset):
            pointer = ctypes.string_at(pointer, n * itemsize)  # a C array of pointers: client addresses
        glDrawElements(mode, n, type, pointer)


@_entry
def glIndexPointer(type, stride, pointer):
    """Colour indices: kept (an RGBA context draws nothing with them, as on Mesa)."""
    _pointer("index", 1, type, stride, pointer, "glIndexPointer", (1,),
             (E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE))


glMultiDrawArraysEXT, glMultiDrawElementsEXT = glMultiDrawArrays, glMultiDrawElements


def _draw_elements_typed(gl_type, dtype):
    def draw(mode, indices):
        array = np.asarray(indices, dtype=dtype).ravel()
        glDrawElements(mode, len(array), gl_type, array)
    return draw


glDrawElementsui = _draw_elements_typed(E.GL_UNSIGNED_INT, "uint32")
glDrawElementsus = _draw_elements_typed(E.GL_UNSIGNED_SHORT, "uint16")
glDrawElementsub = _draw_elements_typed(E.GL_UNSIGNED_BYTE, "uint8")


@_entry
def glArrayElement(i):
    # As Mesa's _mesa_ArrayElement: each enabled array's attribute call, then the vertex; outside
    # glBegin/glEnd the attributes still become current (only the vertex does nothing).
    ctx = current()
    if "vertex" not in ctx.client_arrays:
        return
    enabled = ctx.client_enables
    positions, normals, colors, texcoords = _gather(ctx, np.array([int(i)]))
    if "normal" in enabled:
        glNormal3f(*normals[0])
    if "color" in enabled:
        glColor4f(*colors[0])
    for unit in range(TEXCOORD_SLOTS):  # the fog coordinate's slot too
        if ("texcoord", unit) in enabled:
            _texcoord(unit, *texcoords[unit][0])
    if ctx.immediate is not None and "vertex" in enabled:
        glVertex4f(*positions[0])


# format: (texcoord size, color size, color is ubyte, normal, vertex size)
_INTERLEAVED = {
    E.GL_V2F: (0, 0, False, False, 2), E.GL_V3F: (0, 0, False, False, 3),
    E.GL_C4UB_V2F: (0, 4, True, False, 2), E.GL_C4UB_V3F: (0, 4, True, False, 3),
    E.GL_C3F_V3F: (0, 3, False, False, 3), E.GL_N3F_V3F: (0, 0, False, True, 3),
    E.GL_C4F_N3F_V3F: (0, 4, False, True, 3), E.GL_T2F_V3F: (2, 0, False, False, 3),
    E.GL_T4F_V4F: (4, 0, False, False, 4), E.GL_T2F_C4UB_V3F: (2, 4, True, False, 3),
    E.GL_T2F_C3F_V3F: (2, 3, False, False, 3), E.GL_T2F_N3F_V3F: (2, 0, False, True, 3),
    E.GL_T2F_C4F_N3F_V3F: (2, 4, False, True, 3), E.GL_T4F_C4F_N3F_V4F: (4, 4, False, True, 4),
}


@_entry
def glInterleavedArrays(format, stride, pointer):
    ctx = current()
    _outside_begin(ctx, "glInterleavedArrays")
    if int(stride) < 0:  # before the format, as Mesa's _mesa_InterleavedArrays
        _fail(E.GL_INVALID_VALUE, "glInterleavedArrays", "negative stride")
    layout = _INTERLEAVED.get(int(format))
    if layout is None:
        _fail(E.GL_INVALID_ENUM, "glInterleavedArrays", f"{int(format):#x} is not an interleaved format")
    tex, col, col_ubyte, normal, vert = layout
    col_bytes = 4 if col_ubyte else col * 4
    size = tex * 4 + col_bytes + (12 if normal else 0) + vert * 4
    stride = int(stride) or size
    source = bound_pointer(ctx, E.GL_ARRAY_BUFFER, pointer)
    raw = None if isinstance(source, BufferOffset) else _as_bytes(pointer, np.float32)
    unit = ctx.state.client_active_texture
    offset = 0

    def place(kind, count, dtype, width):
        nonlocal offset
        if raw is None:  # into the bound buffer, read when drawn
            data = BufferOffset(source.buffer, source.offset + offset)
            ctx.client_arrays[kind] = ClientArray(count, dtype, stride, data, source.buffer.name)
        else:
            ctx.client_arrays[kind] = ClientArray(count, dtype, stride, raw[offset:])
        ctx.client_enables.add(kind)
        offset += width

    for kind in ("vertex", "normal", "color", ("texcoord", unit)):
        ctx.client_enables.discard(kind)
    if tex:
        place(("texcoord", unit), tex, np.float32, tex * 4)
    if col:
        place("color", col, np.uint8 if col_ubyte else np.float32, col_bytes)
    if normal:
        place("normal", 3, np.float32, 12)
    place("vertex", vert, np.float32, vert * 4)


# -- EXT_compiled_vertex_array (Mesa's varray.c) --------------------------------------------------
# Locking promises the arrays in [first, first + count) stay as they are until unlocked; glenv
# reads the arrays at each draw anyway, so what remains is Mesa's checks and the queryable range.
# Client state: executed at once, never compiled into a list.
@_entry
def glLockArraysEXT(first, count):
    ctx = current()
    _outside_begin(ctx, "glLockArraysEXT")
    if first < 0:
        _fail(E.GL_INVALID_VALUE, "glLockArraysEXT", f"first {first} < 0")
    if count <= 0:
        _fail(E.GL_INVALID_VALUE, "glLockArraysEXT", f"count {count} <= 0")
    if ctx.array_lock[1]:
        _fail(E.GL_INVALID_OPERATION, "glLockArraysEXT", "the arrays are locked already")
    ctx.array_lock = (int(first), int(count))


@_entry
def glUnlockArraysEXT():
    ctx = current()
    _outside_begin(ctx, "glUnlockArraysEXT")
    if not ctx.array_lock[1]:
        _fail(E.GL_INVALID_OPERATION, "glUnlockArraysEXT", "the arrays are not locked")
    ctx.array_lock = (0, 0)
