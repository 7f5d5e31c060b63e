"""glEnable / glDisable and the client-array enables (Mesa's enable.c)."""
from .. import enums as E
from ..context import current
from ..state import CLIENT_CAPS as _CLIENT_CAPS, FOG_COORD_SLOT, GLOBAL_CAPS, UNIT_CAPS
from ._entry import _entry, _fail, _outside_begin, _recorded
from .lighting import _track_color_material


def _cap_key(ctx, cap, function):
    cap = int(cap)
    if cap in UNIT_CAPS:
        return (cap, ctx.state.active_texture)
    if cap in GLOBAL_CAPS:
        return cap
    if cap in _CLIENT_CAPS:
        return None
    _fail(E.GL_INVALID_ENUM, function, f"{cap:#x} is not a capability")


@_recorded
def glEnable(ctx, cap):
    key = _cap_key(ctx, cap, "glEnable")
    if key is None:  # a client array: the compatibility profile's glEnable enables it too (Mesa)
        ctx.client_enables.add(_client_cap(ctx, cap, "glEnable"))
    else:
        ctx.state.enables[key] = True
        if key == E.GL_COLOR_MATERIAL:
            _track_color_material(ctx)


@_recorded
def glDisable(ctx, cap):
    key = _cap_key(ctx, cap, "glDisable")
    if key is None:
        ctx.client_enables.discard(_client_cap(ctx, cap, "glDisable"))
    else:
        if key == E.GL_COLOR_MATERIAL and ctx.state.enabled(E.GL_COLOR_MATERIAL):
            _track_color_material(ctx)  # the tracked properties keep the last colour
        ctx.state.enables[key] = False


def _client_cap(ctx, cap, function):
    cap = int(cap)
    if cap not in _CLIENT_CAPS:
        _fail(E.GL_INVALID_ENUM, function, f"{cap:#x} is not a client array")
    return array_key(ctx, _CLIENT_CAPS[cap])


def array_key(ctx, kind):
    """The client_arrays key of an array kind: texcoord arrays per client-active unit, the fog
    coordinate's in its own texcoord slot (state.FOG_COORD_SLOT)."""
    if kind == "texcoord":
        return ("texcoord", ctx.state.client_active_texture)
    if kind == "fogcoord":
        return ("texcoord", FOG_COORD_SLOT)
    return kind


@_entry
def glEnableClientState(cap):
    ctx = current()
    _outside_begin(ctx, "glEnableClientState")
    ctx.client_enables.add(_client_cap(ctx, cap, "glEnableClientState"))


@_entry
def glDisableClientState(cap):
    ctx = current()
    _outside_begin(ctx, "glDisableClientState")
    ctx.client_enables.discard(_client_cap(ctx, cap, "glDisableClientState"))
