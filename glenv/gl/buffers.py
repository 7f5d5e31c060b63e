"""Buffer objects (GL 1.5, ARB_vertex_buffer_object) for fixed-function drawing (Mesa's bufferobj.c).

A buffer's store is client memory here (a ctypes buffer, so glMapBuffer can hand out its
address): glenv gathers vertex data on the CPU for every draw anyway. While a buffer is bound
to GL_ARRAY_BUFFER, a glXxxPointer's pointer is a byte offset into it (an int, a
ctypes.c_void_p, None, or a PyOpenGL VBO / VBO offset); while one is bound to
GL_ELEMENT_ARRAY_BUFFER, glDrawElements' indices are. Errors and their order are Mesa's.
"""
import ctypes

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ._entry import _entry, _entry_zero, _fail, _gen_names, _into, _names, _output, _outside_begin

np = lazy_numpy(__name__)

TARGETS = {E.GL_ARRAY_BUFFER: "array", E.GL_ELEMENT_ARRAY_BUFFER: "element", E.GL_UNIFORM_BUFFER: "uniform",
           E.GL_COPY_READ_BUFFER: "copy_read", E.GL_COPY_WRITE_BUFFER: "copy_write"}
MAX_UNIFORM_BUFFER_BINDINGS, UNIFORM_BUFFER_OFFSET_ALIGNMENT = 90, 16  # llvmpipe's
USAGES = (E.GL_STREAM_DRAW, E.GL_STREAM_READ, E.GL_STREAM_COPY, E.GL_STATIC_DRAW, E.GL_STATIC_READ,
          E.GL_STATIC_COPY, E.GL_DYNAMIC_DRAW, E.GL_DYNAMIC_READ, E.GL_DYNAMIC_COPY)
ACCESS = (E.GL_READ_ONLY, E.GL_WRITE_ONLY, E.GL_READ_WRITE)


class BufferObject:
    """One buffer object: its store, usage hint and mapping."""

    def __init__(self, name):
        self.name = name
        self.store = ctypes.create_string_buffer(0)
        self.usage = E.GL_STATIC_DRAW
        self.access = E.GL_READ_WRITE
        self.mapped = False

    @property
    def size(self):
        return len(self.store)

    def view(self):
        """The store as bytes (a copy: later writes do not change it)."""
        return self.store.raw


class Buffers:
    """A context's buffer objects and its two binding points."""

    def __init__(self):
        self.objects = {}  # name -> BufferObject, made when first bound (Mesa's compatibility rule)
        self.generated = set()  # names from glGenBuffers not bound yet
        self.next_name = 1
        self.bound = {"array": 0, "element": 0, "uniform": 0, "copy_read": 0, "copy_write": 0}
        self.uniform_bindings = {}  # GL 3.1 indexed GL_UNIFORM_BUFFER points: index -> (name, offset, size or None)

    def bound_object(self, target):
        return self.objects.get(self.bound[TARGETS[target]])


class BufferOffset:
    """A glXxxPointer / glDrawElements pointer into a buffer object: read when drawn."""

    __slots__ = ("buffer", "offset")

    def __init__(self, buffer, offset):
        self.buffer, self.offset = buffer, offset

    def tobytes(self):
        return self.buffer.view()[self.offset:]


def buffers(ctx):
    if ctx.buffers is None:
        ctx.buffers = Buffers()
    return ctx.buffers


def offset_of(pointer):
    """A pointer argument as a byte offset into the bound buffer (PyOpenGL's spellings: an int,
    ctypes.c_void_p, None, a VBO (offset 0) or a VBO offset)."""
    if pointer is None:
        return 0
    if isinstance(pointer, ctypes.c_void_p):
        return pointer.value or 0
    if hasattr(pointer, "offset") and hasattr(pointer, "vbo"):  # OpenGL.arrays.vbo.VBOOffset
        return int(pointer.offset)
    if hasattr(pointer, "buffers") and hasattr(pointer, "bind"):  # OpenGL.arrays.vbo.VBO
        return 0
    if isinstance(pointer, (int, np.integer)):
        return int(pointer)
    return None  # client data: the caller reads it as before


def bound_pointer(ctx, target, pointer):
    """What a pointer argument points at: a BufferOffset when a buffer is bound to `target`
    and the pointer is an offset, else the client data itself."""
    if ctx.buffers is None:
        return pointer
    obj = ctx.buffers.bound_object(target)
    offset = offset_of(pointer) if obj is not None else None
    return pointer if offset is None else BufferOffset(obj, offset)


def _target(function, target):
    name = TARGETS.get(int(target))
    if name is None:
        _fail(E.GL_INVALID_ENUM, function, f"{int(target):#x} is not a buffer target")
    return int(target)


def _bound(ctx, function, target):
    """The buffer bound to `target`: Mesa's get_buffer (target, then a buffer bound)."""
    obj = buffers(ctx).bound_object(_target(function, target))
    if obj is None:
        _fail(E.GL_INVALID_OPERATION, function, "no buffer is bound to the target")
    return obj


@_entry
def glGenBuffers(n, buffers_out=None):
    """glGenBuffers(1) → int; glGenBuffers(n) → uint32 array; glGenBuffers(n, array) fills it."""
    ctx = current()
    _outside_begin(ctx, "glGenBuffers")
    if int(n) < 0:
        _fail(E.GL_INVALID_VALUE, "glGenBuffers", "negative count")
    registry = buffers(ctx)
    names = []
    while len(names) < int(n):
        name = registry.next_name
        registry.next_name += 1
        if name not in registry.objects and name not in registry.generated:
            names.append(name)
    registry.generated.update(names)
    return _gen_names(names, buffers_out)


@_entry
def glBindBuffer(target, buffer):
    ctx = current()
    _outside_begin(ctx, "glBindBuffer")
    target = _target("glBindBuffer", target)
    registry = buffers(ctx)
    name = int(buffer)
    _bind_name(registry, name)
    registry.bound[TARGETS[target]] = name


def _bind_name(registry, name):
    if name and name not in registry.objects:  # the compatibility profile binds any name
        registry.objects[name] = BufferObject(name)
        registry.generated.discard(name)
        registry.next_name = max(registry.next_name, name + 1)


def _bind_indexed(function, target, index, buffer, offset=0, size=None):
    """glBindBufferBase / Range: an indexed GL_UNIFORM_BUFFER point (and the generic binding
    too, as GL says); Mesa's checks in its order: target, index, then the range."""
    ctx = current()
    _outside_begin(ctx, function)
    if int(target) != E.GL_UNIFORM_BUFFER:  # glenv has no transform-feedback or storage buffers
        _fail(E.GL_INVALID_ENUM, function, f"{int(target):#x} is not GL_UNIFORM_BUFFER")
    if not 0 <= int(index) < MAX_UNIFORM_BUFFER_BINDINGS:
        _fail(E.GL_INVALID_VALUE, function, f"index {int(index)} >= GL_MAX_UNIFORM_BUFFER_BINDINGS")
    name = int(buffer)
    if size is not None and name:
        if int(size) <= 0:
            _fail(E.GL_INVALID_VALUE, function, "size must be positive")
        if int(offset) < 0 or int(offset) % UNIFORM_BUFFER_OFFSET_ALIGNMENT:
            _fail(E.GL_INVALID_VALUE, function, f"offset {int(offset)} is not a multiple of "
                                                f"{UNIFORM_BUFFER_OFFSET_ALIGNMENT}")
    registry = buffers(ctx)
    _bind_name(registry, name)
    registry.bound["uniform"] = name
    registry.uniform_bindings[int(index)] = (name, int(offset), None if size is None else int(size))


@_entry
def glBindBufferBase(target, index, buffer):
    _bind_indexed("glBindBufferBase", target, index, buffer)


@_entry
def glBindBufferRange(target, index, buffer, offset, size):
    _bind_indexed("glBindBufferRange", target, index, buffer, offset, size)


def _data_arguments(args):
    """glBufferData(target, size, data, usage) or PyOpenGL's glBufferData(target, data, usage)."""
    if len(args) == 4:
        return args
    if len(args) == 3:
        target, data, usage = args
        if isinstance(data, (int, np.integer)):
            return target, int(data), None, usage
        return target, None, data, usage
    raise TypeError("glBufferData(target, size, data, usage) or glBufferData(target, data, usage)")


def _client_bytes(data, size=None):
    """Client data as bytes (the whole of it, or its first `size` bytes)."""
    if data is None:
        return bytes(size or 0)
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = bytes(data)
    elif isinstance(data, (ctypes.Array, ctypes._SimpleCData)):
        raw = ctypes.string_at(ctypes.addressof(data), ctypes.sizeof(data))
    elif isinstance(data, str):
        raw = data.encode("latin-1")
    else:
        raw = np.ascontiguousarray(data).tobytes()
    if size is not None:
        raw = raw[:size] + bytes(max(0, size - len(raw)))  # GL would read past the client's data
    return raw


@_entry
def glBufferData(*args):
    """PyOpenGL's two forms: (target, size, data, usage) and (target, data, usage); data None
    makes an uninitialized (here zeroed) store of `size` bytes."""
    target, size, data, usage = _data_arguments(args)
    ctx = current()
    _outside_begin(ctx, "glBufferData")
    obj = _bound(ctx, "glBufferData", target)
    if size is None:
        size = len(_client_bytes(data))
    if int(size) < 0:
        _fail(E.GL_INVALID_VALUE, "glBufferData", "negative size")
    if int(usage) not in USAGES:
        _fail(E.GL_INVALID_ENUM, "glBufferData", f"{int(usage):#x} is not a buffer usage")
    obj.store = ctypes.create_string_buffer(_client_bytes(data, int(size)), int(size))
    obj.usage, obj.mapped = int(usage), False  # new data unmaps the buffer, as Mesa's


def _range(ctx, function, target, offset, size):
    obj = _bound(ctx, function, target)
    offset, size = int(offset), int(size)
    if size < 0:  # Mesa's buffer_object_subdata_range_good, in its order
        _fail(E.GL_INVALID_VALUE, function, "negative size")
    if offset < 0:
        _fail(E.GL_INVALID_VALUE, function, "negative offset")
    if offset + size > obj.size:
        _fail(E.GL_INVALID_VALUE, function, f"the range ends past the buffer's {obj.size} bytes")
    if obj.mapped:
        _fail(E.GL_INVALID_OPERATION, function, "the buffer is mapped")
    return obj, offset, size


@_entry
def glBufferSubData(target, offset, size=None, data=None):
    """(target, offset, size, data), or PyOpenGL's (target, offset, data): size from the data."""
    if data is None and size is not None and not isinstance(size, (int, np.integer)):
        size, data = None, size
    raw = _client_bytes(data) if size is None else _client_bytes(data, int(size))
    ctx = current()
    _outside_begin(ctx, "glBufferSubData")
    obj, offset, size = _range(ctx, "glBufferSubData", target, offset, len(raw) if size is None else size)
    ctypes.memmove(ctypes.addressof(obj.store) + offset, raw, size)


@_entry
def glGetBufferSubData(target, offset, size, data=None):
    """As PyOpenGL: a uint8 array of the bytes (written into `data` when given)."""
    ctx = current()
    _outside_begin(ctx, "glGetBufferSubData")
    obj, offset, size = _range(ctx, "glGetBufferSubData", target, offset, size)
    values = np.frombuffer(obj.view()[offset:offset + size], np.uint8).copy()
    if data is None:
        return values
    if isinstance(data, (ctypes.Array, np.ndarray)):  # raw bytes into the client's memory
        ctypes.memmove(ctypes.addressof(data) if isinstance(data, ctypes.Array) else data.ctypes.data,
                       values.tobytes(), min(size, ctypes.sizeof(data) if isinstance(data, ctypes.Array)
                                             else data.nbytes))
        return data
    return _into(data, values)


@_entry
def glMapBuffer(target, access):
    """The store's address (an int, as PyOpenGL's c_void_p value): write through it with ctypes."""
    ctx = current()
    _outside_begin(ctx, "glMapBuffer")
    if int(access) not in ACCESS:  # Mesa's _mesa_MapBuffer checks the access first
        _fail(E.GL_INVALID_ENUM, "glMapBuffer", f"{int(access):#x} is not a buffer access")
    obj = _bound(ctx, "glMapBuffer", target)
    if obj.mapped:
        _fail(E.GL_INVALID_OPERATION, "glMapBuffer", "the buffer is mapped already")
    obj.mapped, obj.access = True, int(access)
    return ctypes.addressof(obj.store) if obj.size else None


_MAP_BITS = (E.GL_MAP_READ_BIT | E.GL_MAP_WRITE_BIT | E.GL_MAP_INVALIDATE_RANGE_BIT | E.GL_MAP_INVALIDATE_BUFFER_BIT
             | E.GL_MAP_FLUSH_EXPLICIT_BIT | E.GL_MAP_UNSYNCHRONIZED_BIT)


@_entry
def glMapBufferRange(target, offset, length, access):
    """GL 3.0: the address of bytes [offset, offset + length) of the store (written through
    directly: glenv's store is client memory, so flushes and invalidation need no work)."""
    ctx = current()
    _outside_begin(ctx, "glMapBufferRange")
    obj = _bound(ctx, "glMapBufferRange", target)
    offset, length, access = int(offset), int(length), int(access)
    # Mesa's map_buffer_range checks, in its order
    if offset < 0 or length < 0:
        _fail(E.GL_INVALID_VALUE, "glMapBufferRange", "negative offset or length")
    if access & ~_MAP_BITS:
        _fail(E.GL_INVALID_VALUE, "glMapBufferRange", f"access {access:#x} has unknown bits")
    if not access & (E.GL_MAP_READ_BIT | E.GL_MAP_WRITE_BIT):
        _fail(E.GL_INVALID_OPERATION, "glMapBufferRange", "access has neither GL_MAP_READ_BIT nor GL_MAP_WRITE_BIT")
    if access & E.GL_MAP_READ_BIT and access & (E.GL_MAP_INVALIDATE_RANGE_BIT | E.GL_MAP_INVALIDATE_BUFFER_BIT
                                                 | E.GL_MAP_UNSYNCHRONIZED_BIT):
        _fail(E.GL_INVALID_OPERATION, "glMapBufferRange", "a read mapping cannot invalidate or be unsynchronized")
    if access & E.GL_MAP_FLUSH_EXPLICIT_BIT and not access & E.GL_MAP_WRITE_BIT:
        _fail(E.GL_INVALID_OPERATION, "glMapBufferRange", "GL_MAP_FLUSH_EXPLICIT_BIT needs GL_MAP_WRITE_BIT")
    if obj.mapped:
        _fail(E.GL_INVALID_OPERATION, "glMapBufferRange", "the buffer is mapped already")
    if offset + length > obj.size:
        _fail(E.GL_INVALID_VALUE, "glMapBufferRange", f"the range ends past the buffer's {obj.size} bytes")
    obj.mapped = True
    obj.access = {E.GL_MAP_READ_BIT: E.GL_READ_ONLY, E.GL_MAP_WRITE_BIT: E.GL_WRITE_ONLY}.get(
        access & (E.GL_MAP_READ_BIT | E.GL_MAP_WRITE_BIT), E.GL_READ_WRITE)
    return ctypes.addressof(obj.store) + offset if obj.size else None


@_entry
def glFlushMappedBufferRange(target, offset, length):
    """GL 3.0: nothing to flush (the mapping is the store itself); Mesa's checks kept."""
    ctx = current()
    _outside_begin(ctx, "glFlushMappedBufferRange")
    obj = _bound(ctx, "glFlushMappedBufferRange", target)
    if int(offset) < 0 or int(length) < 0:
        _fail(E.GL_INVALID_VALUE, "glFlushMappedBufferRange", "negative offset or length")
    if not obj.mapped:
        _fail(E.GL_INVALID_OPERATION, "glFlushMappedBufferRange", "the buffer is not mapped")


@_entry
def glCopyBufferSubData(readTarget, writeTarget, readOffset, writeOffset, size):
    """GL 3.1: bytes from one bound buffer to another (GL_COPY_READ/WRITE_BUFFER are targets too)."""
    ctx = current()
    _outside_begin(ctx, "glCopyBufferSubData")
    source = _bound(ctx, "glCopyBufferSubData", readTarget)
    dest = _bound(ctx, "glCopyBufferSubData", writeTarget)
    read, write, size = int(readOffset), int(writeOffset), int(size)
    if source.mapped or dest.mapped:
        _fail(E.GL_INVALID_OPERATION, "glCopyBufferSubData", "a buffer is mapped")
    if read < 0 or write < 0 or size < 0:
        _fail(E.GL_INVALID_VALUE, "glCopyBufferSubData", "negative offset or size")
    if read + size > source.size or write + size > dest.size:
        _fail(E.GL_INVALID_VALUE, "glCopyBufferSubData", "the range ends past a buffer")
    if source is dest and read < write + size and write < read + size:
        _fail(E.GL_INVALID_VALUE, "glCopyBufferSubData", "overlapping ranges in one buffer")
    ctypes.memmove(ctypes.addressof(dest.store) + write, source.view()[read:read + size], size)


@_entry_zero
def glUnmapBuffer(target):
    ctx = current()
    _outside_begin(ctx, "glUnmapBuffer")
    obj = _bound(ctx, "glUnmapBuffer", target)
    if not obj.mapped:
        _fail(E.GL_INVALID_OPERATION, "glUnmapBuffer", "the buffer is not mapped")
    obj.mapped = False
    return E.GL_TRUE


@_entry
def glDeleteBuffers(*args):
    """glDeleteBuffers(n, buffers) or glDeleteBuffers(buffers); bound ones bind 0 in their place."""
    ctx = current()
    _outside_begin(ctx, "glDeleteBuffers")
    registry = buffers(ctx)
    for name in _names(args, "glDeleteBuffers"):
        registry.generated.discard(name)
        obj = registry.objects.pop(name, None)
        if obj is None:
            continue
        obj.mapped = False
        for point, bound in registry.bound.items():
            if bound == name:
                registry.bound[point] = 0
        for index, (bound, _, _) in list(registry.uniform_bindings.items()):
            if bound == name:
                registry.uniform_bindings[index] = (0, 0, None)
        # arrays sourcing from it report binding 0, as after Mesa's unbind (their data stay
        # readable here, where GL would take the offset for a client address)
        for array in ctx.client_arrays.values():
            if isinstance(array.data, BufferOffset) and array.data.buffer is obj:
                array.buffer_name = 0


@_entry_zero
def glIsBuffer(buffer):
    ctx = current()
    _outside_begin(ctx, "glIsBuffer")
    # as Mesa: a name from glGenBuffers is a buffer only once bound
    return E.GL_TRUE if int(buffer) in buffers(ctx).objects else E.GL_FALSE


@_output
@_entry
def glGetBufferParameteriv(target, pname):
    ctx = current()
    _outside_begin(ctx, "glGetBufferParameteriv")
    obj = _bound(ctx, "glGetBufferParameteriv", target)
    values = {E.GL_BUFFER_SIZE: obj.size, E.GL_BUFFER_USAGE: obj.usage, E.GL_BUFFER_ACCESS: obj.access,
              E.GL_BUFFER_MAPPED: int(obj.mapped)}
    if int(pname) not in values:
        _fail(E.GL_INVALID_ENUM, "glGetBufferParameteriv", f"{int(pname):#x} is not a buffer parameter")
    return np.int32(values[int(pname)])


@_entry
def glGetBufferPointerv(target, pname):
    ctx = current()
    _outside_begin(ctx, "glGetBufferPointerv")
    if int(pname) != E.GL_BUFFER_MAP_POINTER:
        _fail(E.GL_INVALID_ENUM, "glGetBufferPointerv", f"{int(pname):#x} is not GL_BUFFER_MAP_POINTER")
    obj = _bound(ctx, "glGetBufferPointerv", target)
    return ctypes.addressof(obj.store) if obj.mapped and obj.size else None


def binding_query(ctx, pname):
    """The glGet buffer bindings, as a tuple, or None for other pnames (query.py consults it)."""
    registry = ctx.buffers
    if pname == E.GL_ARRAY_BUFFER_BINDING:
        return (registry.bound["array"] if registry else 0,)
    if pname == E.GL_ELEMENT_ARRAY_BUFFER_BINDING:
        return (registry.bound["element"] if registry else 0,)
    if pname == E.GL_UNIFORM_BUFFER_BINDING:
        return (registry.bound["uniform"] if registry else 0,)
    if pname == E.GL_MAX_UNIFORM_BUFFER_BINDINGS:
        return (MAX_UNIFORM_BUFFER_BINDINGS,)
    if pname == E.GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT:
        return (UNIFORM_BUFFER_OFFSET_ALIGNMENT,)
    if pname == E.GL_VERTEX_ARRAY_BINDING:  # glenv.gl.vao's
        return (getattr(ctx.vertex_arrays, "bound", 0) if getattr(ctx, "vertex_arrays", None) else 0,)
    kind = _ARRAY_BINDINGS.get(pname)
    if kind is None:
        return None
    key = kind if kind != "texcoord" else ("texcoord", ctx.state.client_active_texture)
    array = ctx.client_arrays.get(key)
    return (getattr(array, "buffer_name", 0) if array is not None else 0,)


_ARRAY_BINDINGS = {E.GL_VERTEX_ARRAY_BUFFER_BINDING: "vertex", E.GL_NORMAL_ARRAY_BUFFER_BINDING: "normal",
                   E.GL_COLOR_ARRAY_BUFFER_BINDING: "color", E.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: "texcoord"}

__all__ = sorted(name for name in list(globals()) if name.startswith("gl"))
