"""GL 2.0 shader and program objects (Mesa's shaderapi.c, uniforms.c, varray.c's generic
attributes), and ARB_shader_objects' spellings of them.

Sources are GLSL 1.10 / 1.20 with the compatibility built-ins; glenv.glsl translates them to
core GLSL, and the renderer draws with the program in use (a missing stage is fixed
function). Errors follow Mesa's: a name of the wrong kind is GL_INVALID_OPERATION, an
unknown one GL_INVALID_VALUE; glUseProgram and glUniform* are compiled into display lists
(Mesa's save_UseProgram, save_Uniform*), the object commands are not.
"""
import ctypes

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..glsl.program import (GL_FRAGMENT_SHADER, GL_VERTEX_SHADER, MAX_VERTEX_ATTRIBS, SAMPLER_TARGETS, Program,
                            Shader, compile_shader, link_program)
from ._entry import _entry, _entry_zero, _fail, _into, _outside_begin, _recorded
from .buffers import MAX_UNIFORM_BUFFER_BINDINGS
from .drawbuffer import MAX_DRAW_BUFFERS

np = lazy_numpy(__name__)

GL_SHADER_OBJECT_ARB, GL_PROGRAM_OBJECT_ARB = 0x8B48, 0x8B40
GL_OBJECT_TYPE_ARB, GL_OBJECT_SUBTYPE_ARB = 0x8B4E, 0x8B4F
GL_OBJECT_DELETE_STATUS_ARB, GL_OBJECT_COMPILE_STATUS_ARB, GL_OBJECT_LINK_STATUS_ARB = 0x8B80, 0x8B81, 0x8B82
GL_OBJECT_VALIDATE_STATUS_ARB, GL_OBJECT_INFO_LOG_LENGTH_ARB = 0x8B83, 0x8B84
GL_OBJECT_ATTACHED_OBJECTS_ARB, GL_OBJECT_ACTIVE_UNIFORMS_ARB = 0x8B85, 0x8B86
GL_OBJECT_ACTIVE_UNIFORM_MAX_LENGTH_ARB, GL_OBJECT_SHADER_SOURCE_LENGTH_ARB = 0x8B87, 0x8B88
GL_VERTEX_SHADER_ARB, GL_FRAGMENT_SHADER_ARB = GL_VERTEX_SHADER, GL_FRAGMENT_SHADER
MAX_TEXTURE_IMAGE_UNITS = 16  # what a sampler uniform may name (Mesa's MaxCombinedTextureImageUnits check)

__all__ = [name for name in dir() if name.startswith("GL_")] + ["MAX_TEXTURE_IMAGE_UNITS"]


class Objects:
    """One context's shader and program objects: one name space, as Mesa's (names from 1)."""

    def __init__(self):
        self.objects = {}
        self.next_name = 1

    def add(self, make):
        name = self.next_name
        self.next_name += 1
        obj = self.objects[name] = make(name)
        return obj


def objects(ctx):
    registry = getattr(ctx, "glsl_objects", None)
    if registry is None:
        registry = ctx.glsl_objects = Objects()
    return registry


def _shader(ctx, name, function):
    _outside_begin(ctx, function)  # Mesa's begin/end dispatch has none of the object commands
    obj = objects(ctx).objects.get(int(name))
    if isinstance(obj, Shader):
        return obj
    if isinstance(obj, Program):
        _fail(E.GL_INVALID_OPERATION, function, f"{int(name)} is a program, not a shader")
    _fail(E.GL_INVALID_VALUE, function, f"{int(name)} is not a shader")


def _program(ctx, name, function):
    _outside_begin(ctx, function)
    obj = objects(ctx).objects.get(int(name))
    if isinstance(obj, Program):
        return obj
    if isinstance(obj, Shader):
        _fail(E.GL_INVALID_OPERATION, function, f"{int(name)} is a shader, not a program")
    _fail(E.GL_INVALID_VALUE, function, f"{int(name)} is not a program")


def _text(value):
    if isinstance(value, (bytes, bytearray)):
        return bytes(value).decode("utf-8", "replace")
    return str(value)


def _export(fn):
    __all__.append(fn.__name__)
    return fn


# -- shader objects -------------------------------------------------------------------------
@_export
@_entry_zero
def glCreateShader(shaderType):
    ctx = current()
    _outside_begin(ctx, "glCreateShader")
    if int(shaderType) not in (GL_VERTEX_SHADER, GL_FRAGMENT_SHADER):
        _fail(E.GL_INVALID_ENUM, "glCreateShader", f"{int(shaderType):#x} is not a shader type")
    return objects(ctx).add(lambda name: Shader(name, int(shaderType))).name


@_export
@_entry
def glShaderSource(shader, string, *rest):
    """glShaderSource(shader, source) as PyOpenGL has it (str, bytes or a list of them), or
    C's glShaderSource(shader, count, strings, lengths)."""
    ctx = current()
    obj = _shader(ctx, shader, "glShaderSource")
    if rest:  # (count, strings, lengths)
        count, strings = int(string), rest[0]
        if count < 0:
            _fail(E.GL_INVALID_VALUE, "glShaderSource", "negative count")
        lengths = rest[1] if len(rest) > 1 else None
        pieces = [strings] if isinstance(strings, (str, bytes)) else list(strings)[:count]
        if lengths is not None:
            pieces = [_text(p)[:int(n)] if int(n) >= 0 else _text(p) for p, n in zip(pieces, lengths)]
    else:
        pieces = [string] if isinstance(string, (str, bytes, bytearray)) else list(string)
    obj.source = "".join(_text(piece) for piece in pieces)


@_export
@_entry
def glCompileShader(shader):
    ctx = current()
    obj = _shader(ctx, shader, "glCompileShader")
    compile_shader(ctx.raw, obj)


@_export
@_entry
def glDeleteShader(shader):
    ctx = current()
    if int(shader) == 0:
        return
    obj = _shader(ctx, shader, "glDeleteShader")
    obj.delete_pending = True
    _collect(ctx, obj)


def _collect(ctx, obj):
    """Free an object marked for deletion once nothing holds it (attached, or in use)."""
    registry = objects(ctx)
    if isinstance(obj, Shader):
        if obj.delete_pending and not obj.attached_to:
            registry.objects.pop(obj.name, None)
    elif obj.delete_pending and ctx.state.program != obj.name:
        registry.objects.pop(obj.name, None)
        for shader in obj.shaders:
            shader.attached_to.discard(obj.name)
            _collect(ctx, shader)
        obj.release()


@_export
@_entry_zero
def glIsShader(shader):
    return isinstance(objects(current()).objects.get(int(shader)), Shader)


_SHADER_QUERIES = {
    E.GL_SHADER_TYPE: lambda s: s.type,
    E.GL_DELETE_STATUS: lambda s: int(s.delete_pending),
    E.GL_COMPILE_STATUS: lambda s: int(s.compiled),
    E.GL_INFO_LOG_LENGTH: lambda s: len(s.log) + 1 if s.log else 0,
    E.GL_SHADER_SOURCE_LENGTH: lambda s: len(s.source) + 1 if s.source else 0,
}


@_export
@_entry_zero
def glGetShaderiv(shader, pname, params=None):
    obj = _shader(current(), shader, "glGetShaderiv")
    query = _SHADER_QUERIES.get(int(pname))
    if query is None:
        _fail(E.GL_INVALID_ENUM, "glGetShaderiv", f"{int(pname):#x} is not a shader parameter")
    return _out(query(obj), params)


def _out(value, params):
    """A query's value, also written into `params` when the caller passes an output array
    (entry._into, PyOpenGL's convention); the value is what these queries return."""
    if params is not None:
        _into(params, value)
    return value


@_export
@_entry
def glGetShaderInfoLog(shader, *unused):
    return _shader(current(), shader, "glGetShaderInfoLog").log.encode()


@_export
@_entry
def glGetShaderSource(shader, *unused):
    return _shader(current(), shader, "glGetShaderSource").source.encode()


# -- program objects ------------------------------------------------------------------------
@_export
@_entry_zero
def glCreateProgram():
    ctx = current()
    _outside_begin(ctx, "glCreateProgram")
    return objects(ctx).add(Program).name


@_export
@_entry
def glAttachShader(program, shader):
    ctx = current()
    p = _program(ctx, program, "glAttachShader")
    s = _shader(ctx, shader, "glAttachShader")
    if s in p.shaders:
        _fail(E.GL_INVALID_OPERATION, "glAttachShader", f"shader {s.name} is already attached")
    p.shaders.append(s)
    s.attached_to.add(p.name)


@_export
@_entry
def glDetachShader(program, shader):
    ctx = current()
    p = _program(ctx, program, "glDetachShader")
    s = _shader(ctx, shader, "glDetachShader")
    if s not in p.shaders:
        _fail(E.GL_INVALID_OPERATION, "glDetachShader", f"shader {s.name} is not attached to program {p.name}")
    p.shaders.remove(s)
    s.attached_to.discard(p.name)
    _collect(ctx, s)


@_export
@_entry
def glDeleteProgram(program):
    ctx = current()
    if int(program) == 0:
        return
    p = _program(ctx, program, "glDeleteProgram")
    p.delete_pending = True
    _collect(ctx, p)


@_export
@_entry_zero
def glIsProgram(program):
    return isinstance(objects(current()).objects.get(int(program)), Program)


@_export
@_entry
def glBindAttribLocation(program, index, name):
    ctx = current()
    p = _program(ctx, program, "glBindAttribLocation")
    if not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        _fail(E.GL_INVALID_VALUE, "glBindAttribLocation", f"index {int(index)} >= GL_MAX_VERTEX_ATTRIBS")
    name = _text(name)
    if name.startswith("gl_"):
        _fail(E.GL_INVALID_OPERATION, "glBindAttribLocation", "names starting with gl_ are reserved")
    p.bound_attributes[name] = int(index)


@_export
@_entry
def glBindFragDataLocation(program, color, name):
    """GL 3.0: the colour number of a fragment output, applied at the next link."""
    ctx = current()
    p = _program(ctx, program, "glBindFragDataLocation")
    name = _text(name)
    if not 0 <= int(color) < MAX_DRAW_BUFFERS:  # Mesa's order: the number, then the gl_ prefix
        _fail(E.GL_INVALID_VALUE, "glBindFragDataLocation", f"colour {int(color)} >= GL_MAX_DRAW_BUFFERS")
    if name.startswith("gl_"):
        _fail(E.GL_INVALID_OPERATION, "glBindFragDataLocation", "names starting with gl_ are reserved")
    p.bound_frag_data[name] = int(color)


@_export
@_entry
def glGetFragDataLocation(program, name):
    p = _program(current(), program, "glGetFragDataLocation")
    if not p.linked:
        _fail(E.GL_INVALID_OPERATION, "glGetFragDataLocation", f"program {p.name} is not linked")
    return p.frag_data.get(_text(name), -1)


@_export
@_entry
def glGetUniformBlockIndex(program, uniformBlockName):
    """GL 3.1: a uniform block's index, GL_INVALID_INDEX if the linked program has none so named."""
    p = _program(current(), program, "glGetUniformBlockIndex")
    name = _text(uniformBlockName)
    return next((i for i, block in enumerate(p.blocks) if block[0] == name), E.GL_INVALID_INDEX)


def _block(ctx, program, index, function):
    p = _program(ctx, program, function)
    if not 0 <= int(index) < len(p.blocks):
        _fail(E.GL_INVALID_VALUE, function, f"{int(index)} is not a uniform block of program {p.name}")
    return p, int(index)


@_export
@_entry
def glUniformBlockBinding(program, uniformBlockIndex, uniformBlockBinding):
    ctx = current()
    p, index = _block(ctx, program, uniformBlockIndex, "glUniformBlockBinding")
    if not 0 <= int(uniformBlockBinding) < MAX_UNIFORM_BUFFER_BINDINGS:
        _fail(E.GL_INVALID_VALUE, "glUniformBlockBinding", "binding >= GL_MAX_UNIFORM_BUFFER_BINDINGS")
    p.block_bindings[index] = int(uniformBlockBinding)


@_export
@_entry
def glGetActiveUniformBlockiv(program, uniformBlockIndex, pname, params=None):
    """GL_UNIFORM_BLOCK_DATA_SIZE and GL_UNIFORM_BLOCK_BINDING (the sizes are the driver's std140 / shared ones)."""
    ctx = current()
    p, index = _block(ctx, program, uniformBlockIndex, "glGetActiveUniformBlockiv")
    values = {E.GL_UNIFORM_BLOCK_DATA_SIZE: p.blocks[index][2], E.GL_UNIFORM_BLOCK_BINDING: p.block_bindings[index]}
    if int(pname) not in values:
        _fail(E.GL_INVALID_ENUM, "glGetActiveUniformBlockiv", f"{int(pname):#x} is not a block parameter glenv has")
    if params is not None:
        _out(np.int32(values[int(pname)]), params)
        return params
    return np.int32(values[int(pname)])


@_export
@_entry
def glLinkProgram(program):
    ctx = current()
    _outside_begin(ctx, "glLinkProgram")
    p = _program(ctx, program, "glLinkProgram")
    link_program(ctx.mgl, ctx.renderer.programs, p)


@_export
@_entry
def glValidateProgram(program):
    ctx = current()
    p = _program(ctx, program, "glValidateProgram")
    p.validated, log = _validate(p)
    if log:
        p.log = log


def _validate(p):
    """Mesa's _mesa_validate_shader_program: linked, and no texture unit read by samplers of two targets."""
    if not p.linked:
        return False, "error: program not linked\n"
    targets = {}
    for info in p.uniforms.values():
        target = SAMPLER_TARGETS.get(info.gl_type)
        if target is None:
            continue
        for unit in p.values[info.glsl][:, 0]:
            if targets.setdefault(int(unit), target) != target:
                return False, f"Texture unit {int(unit)} is accessed both as sampler of two types\n"
    return True, ""


def _program_queries():
    return {
        E.GL_DELETE_STATUS: lambda p: int(p.delete_pending),
        E.GL_LINK_STATUS: lambda p: int(p.linked),
        E.GL_VALIDATE_STATUS: lambda p: int(p.validated),
        E.GL_INFO_LOG_LENGTH: lambda p: len(p.log) + 1 if p.log else 0,
        E.GL_ATTACHED_SHADERS: lambda p: len(p.shaders),
        E.GL_ACTIVE_UNIFORMS: lambda p: len(p.uniforms) + len(p.builtin_uniforms),
        E.GL_ACTIVE_UNIFORM_MAX_LENGTH: lambda p: max((len(entry[0]) + 1 for entry in _active_uniforms(p)),
                                                      default=0),
        E.GL_ACTIVE_ATTRIBUTES: lambda p: len(p.attributes),
        E.GL_ACTIVE_ATTRIBUTE_MAX_LENGTH: lambda p: max((len(n) + 1 for n in p.attributes), default=0),
    }


_PROGRAM_QUERIES = _program_queries()


def _active_name(info):
    return info.name + "[0]" if info.size > 1 else info.name


@_export
@_entry_zero
def glGetProgramiv(program, pname, params=None):
    p = _program(current(), program, "glGetProgramiv")
    query = _PROGRAM_QUERIES.get(int(pname))
    if query is None:
        _fail(E.GL_INVALID_ENUM, "glGetProgramiv", f"{int(pname):#x} is not a program parameter")
    return _out(query(p), params)


@_export
@_entry
def glGetProgramInfoLog(program, *unused):
    return _program(current(), program, "glGetProgramInfoLog").log.encode()


@_export
@_entry
def glGetAttachedShaders(program, *unused):
    p = _program(current(), program, "glGetAttachedShaders")
    return np.array([s.name for s in p.shaders], dtype=np.uint32)


def _use(ctx, program):
    state = ctx.state
    name = int(program)
    if name:
        p = _program(ctx, name, "glUseProgram")
        if not p.linked:
            _fail(E.GL_INVALID_OPERATION, "glUseProgram", f"program {name} is not linked")
    previous = objects(ctx).objects.get(state.program)
    state.program = name
    if isinstance(previous, Program) and previous.name != name:
        _collect(ctx, previous)


@_export
@_recorded
def glUseProgram(ctx, program):
    _use(ctx, program)


# -- uniforms -------------------------------------------------------------------------------
@_export
@_entry
def glGetUniformLocation(program, name):
    p = _program(current(), program, "glGetUniformLocation")
    if not p.linked:
        _fail(E.GL_INVALID_OPERATION, "glGetUniformLocation", f"program {p.name} is not linked")
    name = _text(name)
    if name.startswith("gl_"):
        return -1
    return p.uniform_location(name)


def _active_uniforms(p):
    """(name, size, GL type) of the active uniforms: the user's, then the built-ins read
    (GL lists those too, with location -1)."""
    out = [(_active_name(i), i.size, i.gl_type) for i in sorted(p.uniforms.values(), key=lambda i: i.location)]
    return out + list(p.builtin_uniforms)


@_export
@_entry
def glGetActiveUniform(program, index, *unused):
    p = _program(current(), program, "glGetActiveUniform")
    active = _active_uniforms(p)
    if not 0 <= int(index) < len(active):
        _fail(E.GL_INVALID_VALUE, "glGetActiveUniform", f"index {int(index)} is not an active uniform")
    name, size, gl_type = active[int(index)]
    return name.encode(), size, gl_type


@_export
@_entry
def glGetAttribLocation(program, name):
    p = _program(current(), program, "glGetAttribLocation")
    if not p.linked:
        _fail(E.GL_INVALID_OPERATION, "glGetAttribLocation", f"program {p.name} is not linked")
    name = _text(name)
    return -1 if name.startswith("gl_") else p.attributes.get(name, (-1,))[0]


@_export
@_entry
def glGetActiveAttrib(program, index, *unused):
    p = _program(current(), program, "glGetActiveAttrib")
    names = sorted(p.attributes, key=lambda n: p.attributes[n][0])
    if not 0 <= int(index) < len(names):
        _fail(E.GL_INVALID_VALUE, "glGetActiveAttrib", f"index {int(index)} is not an active attribute")
    return names[int(index)].encode(), 1, p.attributes[names[int(index)]][1]


_FLOAT_TYPES = {E.GL_FLOAT: 1, E.GL_FLOAT_VEC2: 2, E.GL_FLOAT_VEC3: 3, E.GL_FLOAT_VEC4: 4}
_INT_TYPES = {E.GL_INT: 1, E.GL_INT_VEC2: 2, E.GL_INT_VEC3: 3, E.GL_INT_VEC4: 4}
_BOOL_TYPES = {E.GL_BOOL: 1, E.GL_BOOL_VEC2: 2, E.GL_BOOL_VEC3: 3, E.GL_BOOL_VEC4: 4}
# matrix uniform type -> (columns, rows), GL 2.0's square ones and GL 2.1's others
_MATRIX_TYPES = {E.GL_FLOAT_MAT2: (2, 2), E.GL_FLOAT_MAT3: (3, 3), E.GL_FLOAT_MAT4: (4, 4),
                 E.GL_FLOAT_MAT2x3: (2, 3), E.GL_FLOAT_MAT2x4: (2, 4), E.GL_FLOAT_MAT3x2: (3, 2),
                 E.GL_FLOAT_MAT3x4: (3, 4), E.GL_FLOAT_MAT4x2: (4, 2), E.GL_FLOAT_MAT4x3: (4, 3)}


def _set_uniform(ctx, function, location, count, values, components, integer, matrix=None, transpose=False):
    """Mesa's _mesa_uniform / _mesa_uniform_matrix checks, in its order, then the store."""
    p = objects(ctx).objects.get(ctx.state.program)
    if not isinstance(p, Program):
        _fail(E.GL_INVALID_OPERATION, function, "no program is in use")
    if count < 0:
        _fail(E.GL_INVALID_VALUE, function, "negative count")
    location = int(location)
    if location == -1:
        return  # silently ignored, as GL says
    entry = p.locations.get(location)
    if entry is None:
        _fail(E.GL_INVALID_OPERATION, function, f"location {location} is not a uniform of program {p.name}")
    info, element = entry
    if matrix:
        if _MATRIX_TYPES.get(info.gl_type) != matrix:
            _fail(E.GL_INVALID_OPERATION, function, f"`{info.name}' is not a mat{matrix[0]}x{matrix[1]}")
    elif info.gl_type in SAMPLER_TARGETS:
        if not integer or components != 1:
            _fail(E.GL_INVALID_OPERATION, function, f"sampler `{info.name}' takes glUniform1i only")
    elif info.gl_type in _BOOL_TYPES:
        if _BOOL_TYPES[info.gl_type] != components:
            _fail(E.GL_INVALID_OPERATION, function, f"`{info.name}' has {_BOOL_TYPES[info.gl_type]} components")
    else:
        table = _INT_TYPES if integer else _FLOAT_TYPES
        if table.get(info.gl_type) != components:
            _fail(E.GL_INVALID_OPERATION, function, f"`{info.name}' is not of the type {function} sets")
    if count > 1 and info.size == 1:
        _fail(E.GL_INVALID_OPERATION, function, f"`{info.name}' is not an array (count {count})")
    per = matrix[0] * matrix[1] if matrix else components
    if isinstance(values, ctypes._Pointer):  # a C pointer (PyGLM's value_ptr): GL reads count * per values
        values = np.ctypeslib.as_array(values, (count * per,))
    data = np.asarray(values, dtype=np.float64).ravel()
    if data.size < count * per:
        raise TypeError(f"{function}: expected {count * per} values, got {data.size}")
    data = data[:count * per]
    if matrix:
        # GL reads column-major (or row-major with transpose); store as GLSL's column-major
        columns, rows = matrix
        data = np.swapaxes(data.reshape(count, rows, columns), 1, 2) if transpose else data
        data = data.reshape(-1)
    if info.gl_type in SAMPLER_TARGETS and ((data < 0) | (data >= MAX_TEXTURE_IMAGE_UNITS)).any():
        _fail(E.GL_INVALID_VALUE, function, "sampler value out of range")
    if info.gl_type in _BOOL_TYPES:
        data = (data != 0).astype(np.float64)
    p.set_uniform(location, data)


def _make_uniform(components, integer, vector):
    suffix = ("i" if integer else "f") + ("v" if vector else "")
    name = f"glUniform{components}{suffix}"
    if vector:
        def apply(ctx, location, count, value):
            _set_uniform(ctx, name, location, int(count), value, components, integer)
    else:
        def apply(ctx, location, *value):
            if len(value) != components:
                raise TypeError(f"{name} takes a location and {components} values")
            _set_uniform(ctx, name, location, 1, value, components, integer)
    apply.__name__ = apply.__qualname__ = name
    return _recorded(apply)


def _make_matrix(columns, rows):
    name = f"glUniformMatrix{columns}fv" if columns == rows else f"glUniformMatrix{columns}x{rows}fv"

    def apply(ctx, location, count, transpose, value):
        _set_uniform(ctx, name, location, int(count), value, columns * rows, False, (columns, rows),
                     bool(transpose))
    apply.__name__ = apply.__qualname__ = name
    return _recorded(apply)


for _components in (1, 2, 3, 4):
    for _integer in (False, True):
        for _vector in (False, True):
            _fn = _make_uniform(_components, _integer, _vector)
            globals()[_fn.__name__] = _fn
            __all__.append(_fn.__name__)
for _columns, _rows in _MATRIX_TYPES.values():
    _fn = _make_matrix(_columns, _rows)
    globals()[_fn.__name__] = _fn
    __all__.append(_fn.__name__)


def _get_uniform(program, location, params, dtype, function):
    p = _program(current(), program, function)
    if not p.linked:
        _fail(E.GL_INVALID_OPERATION, function, f"program {p.name} is not linked")
    if int(location) not in p.locations:
        _fail(E.GL_INVALID_OPERATION, function, f"location {int(location)} is not a uniform")
    value = np.asarray(p.uniform_value(int(location)), dtype=dtype)
    if params is not None:
        _out(value, params)
    return value if value.size > 1 else value.reshape(-1)[0].item()


@_export
@_entry
def glGetUniformfv(program, location, params=None):
    return _get_uniform(program, location, params, np.float32, "glGetUniformfv")


@_export
@_entry
def glGetUniformiv(program, location, params=None):
    return _get_uniform(program, location, params, np.int32, "glGetUniformiv")


# -- generic vertex attributes --------------------------------------------------------------
def _attrib_index(index, function):
    if not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        _fail(E.GL_INVALID_VALUE, function, f"index {int(index)} >= GL_MAX_VERTEX_ATTRIBS")
    return int(index)


def _vertex_attrib(ctx, function, index, values, normalize=None):
    index = _attrib_index(index, function)
    value = [0.0, 0.0, 0.0, 1.0]
    data = np.asarray(values, dtype=np.float64).ravel()
    if normalize is not None:
        data = data / normalize
    value[:len(data)] = data.tolist()
    if index == 0:
        # generic attribute 0 is the vertex position (GL 2.x): inside glBegin it emits a vertex
        from .immediate import glVertex4f
        glVertex4f(*value)
        return
    previous = ctx.state.vertex_attribs.get(index, (0.0, 0.0, 0.0, 1.0))
    ctx.state.vertex_attribs = {**ctx.state.vertex_attribs, index: tuple(value)}
    if ctx.immediate is not None:
        ctx.immediate.set_attrib(index, previous, tuple(value))


def _make_vertex_attrib(components, kind, vector, normalize=None):
    name = f"glVertexAttrib{components}{'N' if normalize else ''}{kind}{'v' if vector else ''}"

    def apply(ctx, index, *values):
        if vector:
            values = values[0]
        elif len(values) != components:
            raise TypeError(f"{name} takes an index and {components} values")
        _vertex_attrib(ctx, name, index, np.asarray(values, dtype=np.float64).ravel()[:components], normalize)
    apply.__name__ = apply.__qualname__ = name
    recorded = _recorded(apply, inside_begin=True)

    inside = _entry(apply)  # inside glBegin/glEnd the batch captures it, as glColor's

    def entry(index, *values):
        ctx = current()
        if ctx.immediate is None:
            return recorded(index, *values)  # a list command outside glBegin/glEnd
        return inside(ctx, index, *values)
    entry.__name__ = entry.__qualname__ = name
    entry.apply = apply
    return entry


_ATTRIB_FORMS = [(c, k, v, None) for c in (1, 2, 3, 4) for k in "fds" for v in (False, True)]
_ATTRIB_FORMS += [(4, k, True, None) for k in ("b", "i", "ub", "ui", "us")]
_ATTRIB_FORMS += [(4, k, True, scale) for k, scale in (("b", 127.0), ("i", 2147483647.0), ("s", 32767.0),
                                                      ("ub", 255.0), ("ui", 4294967295.0), ("us", 65535.0))]
_ATTRIB_FORMS += [(4, "ub", False, 255.0)]
for _form in _ATTRIB_FORMS:
    _fn = _make_vertex_attrib(*_form)
    globals()[_fn.__name__] = _fn
    __all__.append(_fn.__name__)


@_export
@_entry
def glVertexAttribPointer(index, size, type, normalized, stride, pointer):
    ctx = current()
    index = _attrib_index(index, "glVertexAttribPointer")
    if int(size) not in (1, 2, 3, 4):
        _fail(E.GL_INVALID_VALUE, "glVertexAttribPointer", f"size {int(size)} is not 1-4")
    from .arrays import _pointer
    ctx.generic_normalized = {**getattr(ctx, "generic_normalized", {}), index: bool(normalized)}
    _pointer(("generic", index), size, type, stride, pointer, "glVertexAttribPointer", (1, 2, 3, 4),
             (E.GL_BYTE, E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT, E.GL_INT, E.GL_UNSIGNED_INT,
              E.GL_FLOAT, E.GL_DOUBLE))


@_export
@_entry
def glVertexAttribIPointer(index, size, type, stride, pointer):
    """GL 3.0: integer data for an int / uint input (read as integers, never normalized)."""
    ctx = current()
    index = _attrib_index(index, "glVertexAttribIPointer")
    if int(size) not in (1, 2, 3, 4):
        _fail(E.GL_INVALID_VALUE, "glVertexAttribIPointer", f"size {int(size)} is not 1-4")
    from .arrays import _pointer
    _pointer(("generic", index), size, type, stride, pointer, "glVertexAttribIPointer", (1, 2, 3, 4),
             (E.GL_BYTE, E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT, E.GL_INT, E.GL_UNSIGNED_INT))
    ctx.generic_normalized = {**ctx.generic_normalized, index: False}


@_export
@_entry
def glEnableVertexAttribArray(index):
    ctx = current()
    ctx.client_enables.add(("generic", _attrib_index(index, "glEnableVertexAttribArray")))


@_export
@_entry
def glDisableVertexAttribArray(index):
    ctx = current()
    ctx.client_enables.discard(("generic", _attrib_index(index, "glDisableVertexAttribArray")))


# -- ARB_shader_objects: one handle type for shaders and programs ---------------------------
@_export
def glCreateShaderObjectARB(shaderType):
    return glCreateShader(shaderType)


@_export
def glCreateProgramObjectARB():
    return glCreateProgram()


@_export
def glAttachObjectARB(containerObj, obj):
    glAttachShader(containerObj, obj)


@_export
def glDetachObjectARB(containerObj, attachedObj):
    glDetachShader(containerObj, attachedObj)


@_export
def glUseProgramObjectARB(programObj):
    glUseProgram(programObj)


@_export
@_entry
def glDeleteObjectARB(obj):
    ctx = current()
    found = objects(ctx).objects.get(int(obj))
    if int(obj) == 0:
        return
    if isinstance(found, Program):
        glDeleteProgram(obj)
    elif isinstance(found, Shader):
        glDeleteShader(obj)
    else:
        _fail(E.GL_INVALID_VALUE, "glDeleteObjectARB", f"{int(obj)} is not a shader or program object")


@_export
@_entry_zero
def glGetHandleARB(pname):
    if int(pname) != GL_PROGRAM_OBJECT_ARB:
        _fail(E.GL_INVALID_ENUM, "glGetHandleARB", f"{int(pname):#x} is not GL_PROGRAM_OBJECT_ARB")
    return current().state.program


@_export
@_entry_zero
def glGetObjectParameterivARB(obj, pname, params=None):
    ctx = current()
    found = objects(ctx).objects.get(int(obj))
    pname = int(pname)
    if isinstance(found, Shader):
        if pname == GL_OBJECT_TYPE_ARB:
            return _out(GL_SHADER_OBJECT_ARB, params)
        if pname == GL_OBJECT_SUBTYPE_ARB:
            return _out(found.type, params)
        return glGetShaderiv(obj, pname, params)
    if isinstance(found, Program):
        if pname == GL_OBJECT_TYPE_ARB:
            return _out(GL_PROGRAM_OBJECT_ARB, params)
        return glGetProgramiv(obj, pname, params)
    _fail(E.GL_INVALID_VALUE, "glGetObjectParameterivARB", f"{int(obj)} is not a shader or program object")


@_export
def glGetObjectParameterfvARB(obj, pname, params=None):
    return float(glGetObjectParameterivARB(obj, pname, params))


@_export
@_entry
def glGetInfoLogARB(obj, *unused):
    found = objects(current()).objects.get(int(obj))
    if isinstance(found, (Shader, Program)):
        return found.log.encode()
    _fail(E.GL_INVALID_VALUE, "glGetInfoLogARB", f"{int(obj)} is not a shader or program object")


@_export
def glGetAttachedObjectsARB(containerObj, *unused):
    return glGetAttachedShaders(containerObj)


def _attrib_queries():
    def array_field(field, default):
        def query(ctx, index):
            array = ctx.client_arrays.get(("generic", index))
            if array is None:
                return default
            if field == "type":
                from .arrays import _TYPES
                return next(t for t, d in _TYPES.items() if np.dtype(d) == np.dtype(array.dtype))
            return getattr(array, field)
        return query
    return {
        E.GL_CURRENT_VERTEX_ATTRIB: lambda ctx, index: ctx.state.vertex_attribs.get(index, (0.0, 0.0, 0.0, 1.0)),
        E.GL_VERTEX_ATTRIB_ARRAY_ENABLED: lambda ctx, index: int(("generic", index) in ctx.client_enables),
        E.GL_VERTEX_ATTRIB_ARRAY_SIZE: array_field("size", 4),
        E.GL_VERTEX_ATTRIB_ARRAY_STRIDE: array_field("stride", 0),
        E.GL_VERTEX_ATTRIB_ARRAY_TYPE: array_field("type", E.GL_FLOAT),
        E.GL_VERTEX_ATTRIB_ARRAY_NORMALIZED: lambda ctx, index: int(getattr(ctx, "generic_normalized", {})
                                                                    .get(index, False)),
        E.GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING: array_field("buffer_name", 0),
        E.GL_VERTEX_ATTRIB_ARRAY_DIVISOR: lambda ctx, index: ctx.generic_divisors.get(index, 0),  # GL 3.3
    }


_ATTRIB_QUERIES = _attrib_queries()


def _get_vertex_attrib(index, pname, params, dtype, function):
    ctx = current()
    index = _attrib_index(index, function)
    query = _ATTRIB_QUERIES.get(int(pname))
    if query is None:
        _fail(E.GL_INVALID_ENUM, function, f"{int(pname):#x} is not a vertex attribute parameter")
    if index == 0 and int(pname) == E.GL_CURRENT_VERTEX_ATTRIB:
        _fail(E.GL_INVALID_OPERATION, function, "generic attribute 0 has no current value (it is the vertex)")
    value = np.asarray(query(ctx, index), dtype=dtype)
    if params is not None:  # PyOpenGL fills the caller's array and returns it
        _out(value, params)
        return params
    return value if value.size > 1 else value.reshape(-1)[0].item()


@_export
@_entry
def glGetVertexAttribfv(index, pname, params=None):
    return _get_vertex_attrib(index, pname, params, np.float32, "glGetVertexAttribfv")


@_export
@_entry
def glGetVertexAttribiv(index, pname, params=None):
    return _get_vertex_attrib(index, pname, params, np.int32, "glGetVertexAttribiv")


@_export
@_entry
def glGetVertexAttribdv(index, pname, params=None):
    return _get_vertex_attrib(index, pname, params, np.float64, "glGetVertexAttribdv")


@_export
@_entry
def glGetVertexAttribPointerv(index, pname, *unused):
    """The pointer a glVertexAttribPointer gave (a buffer offset while a buffer was bound), or None."""
    ctx = current()
    index = _attrib_index(index, "glGetVertexAttribPointerv")
    if int(pname) != E.GL_VERTEX_ATTRIB_ARRAY_POINTER:
        _fail(E.GL_INVALID_ENUM, "glGetVertexAttribPointerv", f"{int(pname):#x} is not GL_VERTEX_ATTRIB_ARRAY_POINTER")
    array = ctx.client_arrays.get(("generic", index))
    return None if array is None else array.data
