"""Vertex array objects (GL 3.0, ARB_vertex_array_object; Mesa's arrayobj.c).

A VAO is the vertex-array half of the client state: every array pointer with its enable
(fixed-function and generic), the generic arrays' normalized flags and divisors, and the
GL_ELEMENT_ARRAY_BUFFER binding. The context's current arrays (FIELDS below, and the element
binding) are the bound VAO's; binding another one parks them in the old object and loads the
new one's, so every drawing and query path keeps reading the context as before. Object 0 is
the compatibility profile's default VAO. GL_ARRAY_BUFFER and the client-active texture unit
are not VAO state. None of these calls is compiled into a display list (Mesa's dlist.c has
no save_ for them: they execute at once).
"""
from .. import enums as E
from ..context import current
from ._entry import _entry, _entry_zero, _fail, _gen_names, _names, _outside_begin
from .buffers import buffers


# the context attributes that are the bound VAO's (a fresh VAO's: empty)
FIELDS = {"client_arrays": dict, "client_enables": set, "generic_normalized": dict, "generic_divisors": dict}


class VertexArray:
    """One VAO's parked state (while another is bound)."""

    __slots__ = ("fields", "element", "ever_bound")

    def __init__(self):
        self.fields = {name: make() for name, make in FIELDS.items()}
        self.element = 0
        self.ever_bound = False  # glIsVertexArray: a generated name is a VAO once bound (Mesa's EverBound)


class VertexArrays:
    """A context's VAO names (0 is the default object) and the bound one."""

    def __init__(self):
        self.objects = {0: VertexArray()}
        self.next_name = 1
        self.bound = 0


def registry(ctx):
    if getattr(ctx, "vertex_arrays", None) is None:
        ctx.vertex_arrays = VertexArrays()
    return ctx.vertex_arrays


def bind(ctx, name):
    """Make `name` (an existing VAO) the current arrays: the one bound so far keeps its own."""
    vaos = registry(ctx)
    if name == vaos.bound:
        vaos.objects[name].ever_bound = True
        return
    old = vaos.objects.get(vaos.bound)
    element = buffers(ctx).bound
    if old is not None:  # None: the bound one was deleted just now
        old.fields = {field: getattr(ctx, field) for field in FIELDS}
        old.element = element["element"]
    new = vaos.objects[name]
    new.ever_bound = True
    for field, value in new.fields.items():
        setattr(ctx, field, value)
    element["element"] = new.element
    vaos.bound = name


@_entry
def glGenVertexArrays(n, arrays=None):
    """glGenVertexArrays(1) → int; (n) → uint32 array; (n, array) fills it, as glGenBuffers."""
    ctx = current()
    _outside_begin(ctx, "glGenVertexArrays")
    if int(n) < 0:
        _fail(E.GL_INVALID_VALUE, "glGenVertexArrays", "negative count")
    vaos = registry(ctx)
    names = []
    while len(names) < int(n):
        name = vaos.next_name
        vaos.next_name += 1
        if name not in vaos.objects:
            vaos.objects[name] = VertexArray()  # made now, as Mesa's gen_vertex_arrays does
            names.append(name)
    return _gen_names(names, arrays)


@_entry
def glBindVertexArray(array):
    ctx = current()
    _outside_begin(ctx, "glBindVertexArray")
    name = int(array)
    if name not in registry(ctx).objects:  # only generated names bind, in every profile
        _fail(E.GL_INVALID_OPERATION, "glBindVertexArray", f"{name} is not a name from glGenVertexArrays")
    bind(ctx, name)


@_entry
def glDeleteVertexArrays(*args):
    """glDeleteVertexArrays(n, arrays) or (arrays); deleting the bound one binds 0 first."""
    ctx = current()
    _outside_begin(ctx, "glDeleteVertexArrays")
    vaos = registry(ctx)
    for name in _names(args, "glDeleteVertexArrays"):
        if name == 0 or name not in vaos.objects:  # 0 and unknown names are ignored silently
            continue
        if name == vaos.bound:
            bind(ctx, 0)
        del vaos.objects[name]


@_entry_zero
def glIsVertexArray(array):
    ctx = current()
    _outside_begin(ctx, "glIsVertexArray")
    obj = registry(ctx).objects.get(int(array))
    return E.GL_TRUE if int(array) != 0 and obj is not None and obj.ever_bound else E.GL_FALSE


__all__ = sorted(name for name in list(globals()) if name.startswith("gl"))
