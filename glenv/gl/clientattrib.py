"""glPushClientAttrib / glPopClientAttrib (Mesa's attrib.c): the client state groups, the pixel
store (GL_CLIENT_PIXEL_STORE_BIT) and the vertex arrays with their enables and the
client-active unit (GL_CLIENT_VERTEX_ARRAY_BIT). Client state is not compiled into lists."""
from .. import enums as E
from ..context import current
from ..state import MAX_CLIENT_ATTRIB_DEPTH
from ._entry import _entry, _fail, _outside_begin


@_entry
def glPushClientAttrib(mask):
    ctx = current()
    _outside_begin(ctx, "glPushClientAttrib")
    stack = ctx.client_attrib_stack
    if len(stack) >= MAX_CLIENT_ATTRIB_DEPTH:
        _fail(E.GL_STACK_OVERFLOW, "glPushClientAttrib", f"more than {MAX_CLIENT_ATTRIB_DEPTH} pushes")
    mask = int(mask)
    saved = {}
    if mask & E.GL_CLIENT_PIXEL_STORE_BIT:
        saved["pixel_store"] = (dict(ctx.textures.unpack), dict(ctx.textures.pack))
    if mask & E.GL_CLIENT_VERTEX_ARRAY_BIT:
        buffer = ctx.buffers.bound["array"] if ctx.buffers is not None else 0  # GL_ARRAY_BUFFER_BINDING
        saved["arrays"] = (dict(ctx.client_arrays), set(ctx.client_enables), ctx.state.client_active_texture, buffer)
    stack.append(saved)


@_entry
def glPopClientAttrib():
    ctx = current()
    _outside_begin(ctx, "glPopClientAttrib")
    if not ctx.client_attrib_stack:
        _fail(E.GL_STACK_UNDERFLOW, "glPopClientAttrib", "no glPushClientAttrib to pop")
    saved = ctx.client_attrib_stack.pop()
    if "pixel_store" in saved:
        unpack, pack = saved["pixel_store"]
        ctx.textures.unpack.clear()
        ctx.textures.unpack.update(unpack)
        ctx.textures.pack.clear()
        ctx.textures.pack.update(pack)
    if "arrays" in saved:
        arrays, enables, unit, buffer = saved["arrays"]
        ctx.client_arrays = arrays
        ctx.client_enables = enables
        ctx.state.client_active_texture = unit
        if ctx.buffers is not None:
            ctx.buffers.bound["array"] = buffer


__all__ = ["glPopClientAttrib", "glPushClientAttrib"]
