"""glPushClientAttrib / glPopClientAttrib (Mesa's attrib.c): the client state groups, the pixel
store (GL_CLIENT_PIXEL_STORE_BIT) and the vertex arrays with their enables and the
client-active unit (GL_CLIENT_VERTEX_ARRAY_BIT), which includes the bound vertex array object
and a copy of its arrays (Mesa's save_array_attrib / restore_array_attrib). Client state is not
compiled into lists."""
from .. import enums as E
from ..context import current
from ..state import MAX_CLIENT_ATTRIB_DEPTH
from ._entry import _entry, _fail, _outside_begin
from .vao import bind, registry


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
        bound = ctx.buffers.bound if ctx.buffers is not None else {"array": 0, "element": 0}
        saved["arrays"] = (dict(ctx.client_arrays), set(ctx.client_enables), ctx.state.client_active_texture,
                           bound["array"], registry(ctx).bound, dict(ctx.generic_normalized),
                           bound["element"], dict(ctx.generic_divisors), ctx.array_lock)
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
        arrays, enables, unit, buffer, vao, normalized, element, divisors, lock = saved["arrays"]
        ctx.state.client_active_texture = unit
        ctx.array_lock = lock  # Mesa's copy_array_attrib restores the lock before the VAO
        # as Mesa: popping a VAO deleted since cannot recreate it (nothing of the arrays comes
        # back); otherwise it is bound again with its arrays, and the buffer bindings come back
        # where those buffers still exist
        if vao not in registry(ctx).objects:
            return
        bind(ctx, vao)
        ctx.client_arrays.clear()
        ctx.client_arrays.update(arrays)
        ctx.client_enables.clear()
        ctx.client_enables.update(enables)
        ctx.generic_normalized, ctx.generic_divisors = normalized, divisors
        if ctx.buffers is not None:
            for point, name in (("array", buffer), ("element", element)):
                if name == 0 or name in ctx.buffers.objects:
                    ctx.buffers.bound[point] = name


__all__ = ["glPopClientAttrib", "glPushClientAttrib"]
