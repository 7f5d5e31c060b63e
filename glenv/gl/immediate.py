"""glBegin/glEnd, the current vertex attributes (colour, normal, texture coordinates) and
glRect: immediate mode, as Mesa's vbo_exec."""
import copy
import math

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import _local, current
from ..geometry import TRIANGLES, Batch, Immediate
from ..lists import INHERIT_COLOR, INHERIT_NORMAL, INHERIT_TEXCOORD, DrawOp
from ..state import EDGE_FLAG_SLOT, FOG_COORD_SLOT, MAX_TEXTURE_UNITS, TEXCOORD_SLOTS
from ._entry import _compile_fail, _deferred_error, _entry, _fail, _recorded

np = lazy_numpy(__name__)


_PRIMITIVES = (E.GL_POINTS, E.GL_LINES, E.GL_LINE_LOOP, E.GL_LINE_STRIP, E.GL_TRIANGLES, E.GL_TRIANGLE_STRIP,
               E.GL_TRIANGLE_FAN, E.GL_QUADS, E.GL_QUAD_STRIP, E.GL_POLYGON)


@_entry
def glBegin(mode):
    ctx = current()
    if ctx.immediate is not None:
        _compile_fail(ctx, E.GL_INVALID_OPERATION, "glBegin", "glBegin inside glBegin/glEnd")
    if int(mode) not in _PRIMITIVES:
        _compile_fail(ctx, E.GL_INVALID_ENUM, "glBegin", f"{int(mode):#x} is not a valid primitive mode")
    ctx.immediate = Immediate(int(mode))


@_entry
def glEnd():
    ctx = current()
    immediate = ctx.immediate
    if immediate is None:
        if ctx.compiler is not None:  # Mesa compiles the glEnd; it fails where the list runs
            ctx.compiler.list.add((_deferred_error, (E.GL_INVALID_OPERATION, "glEnd", "glEnd without glBegin")))
            if not ctx.compiler.executes:
                return
        _fail(E.GL_INVALID_OPERATION, "glEnd", "glEnd without glBegin")
    ctx.immediate = None
    normal = ctx.state.normal
    ctx.state.normal = (float(normal[0]), float(normal[1]), float(normal[2]))  # glNormal3f stored it raw
    if immediate.vertices and immediate.material_runs:
        _draw_by_material(ctx, _with_edge_flags(immediate.to_batch(TEXCOORD_SLOTS)), immediate.material_runs)
    elif immediate.vertices:
        _submit(ctx, immediate.to_batch(TEXCOORD_SLOTS), immediate.mode)
        if ctx.compiler is not None:
            state = ctx.state
            _record_current(ctx, state.color, state.normal, state.texcoords)


def note_material(ctx, before):
    """glMaterial between glBegin and glEnd (not compiling): the new material holds from the
    next vertex on; `before` is the (front, back) material the earlier vertices had."""
    immediate = ctx.immediate
    state = ctx.state
    if immediate.material_runs is None:
        immediate.material_runs = [(0, before)]
    immediate.material_runs.append((len(immediate.normals) // 3,
                                    (copy.copy(state.front_material), copy.copy(state.back_material))))


def _draw_by_material(ctx, batch, runs):
    """A primitive whose material changed between its vertices: GL lights each vertex with the
    material current at its glVertex; glenv draws each decomposed primitive with its provoking
    vertex's material, in order (exact when the changes fall between primitives, as programs
    that colour faces or patches make them)."""
    state = ctx.state
    final = (state.front_material, state.back_material)
    starts = np.array([first for first, _ in runs])
    which = np.searchsorted(starts, batch.provoking, side="right") - 1
    edges, split = batch.edges, batch.pipeline_split
    try:
        for chunk in np.split(np.arange(len(which)), np.flatnonzero(np.diff(which)) + 1):
            state.front_material, state.back_material = runs[which[chunk[0]]][1]
            part = Batch(batch.kind, batch.positions, batch.normals, batch.colors, batch.texcoords,
                         batch.indices[chunk], batch.provoking[chunk], None if edges is None else edges[chunk],
                         None if split is None else (split[0][chunk], split[1][chunk]), attribs=batch.attribs)
            ctx.renderer.draw(state, part)
            part.release()
    finally:
        state.front_material, state.back_material = final
    batch.release()


def _record_current(ctx, color, normal, texcoords):
    """After a list's glEnd, the attributes it set stay current (GL semantics)."""
    ctx.compiler.list.add((_set_current.apply, (color, normal, tuple(texcoords))))


@_recorded
def _set_current(ctx, color, normal, texcoords):
    state = ctx.state
    if not math.isnan(color[0]):
        state.color = color
    if not math.isnan(normal[0]):
        state.normal = normal
    state.texcoords = [old if math.isnan(new[0]) else new for old, new in zip(state.texcoords, texcoords)]


_set_current.apply.sets_current = True  # lists.DisplayList merges these ops


def _submit(ctx, batch, mode=None):
    """Draw a batch now, or compile it into the list being built (and draw it if executing).

    `mode`: the GL primitive when it came from glBegin or glDrawArrays. Mesa's display lists
    replay GL_QUADS as indexed triangles, split (v0,v1,v3),(v1,v2,v3) like glDrawElements,
    while GL_COMPILE_AND_EXECUTE draws them now as immediate mode does, (v0,v1,v2),(v0,v2,v3).
    """
    if batch.empty:
        return
    batch = _with_edge_flags(batch)
    compiler = ctx.compiler
    if compiler is None:
        ctx.renderer.draw(ctx.state, batch)
        batch.release()
        return
    recorded = batch
    if mode == E.GL_QUADS:
        recorded = _with_edge_flags(Batch.from_primitive(mode, batch.positions, batch.normals, batch.colors,
                                                         batch.texcoords, indexed=True))
        recorded.attribs = batch.attribs
    op = DrawOp(recorded)
    if compiler.executes:
        now = op if recorded is batch else DrawOp(batch)
        compiler.swap_current(ctx.state)
        try:
            ctx.renderer.draw(ctx.state, now.batch_for(ctx.state))
        finally:
            compiler.swap_current(ctx.state)
            if now is not op:
                now.release()
    compiler.list.add(op)


def _with_edge_flags(batch):
    """`batch` with its vertices' edge flags (state.EDGE_FLAG_SLOT) folded into its triangles' edges:
    as Mesa's unfilled stage, edge j (v_j -> v_j+1) of a triangle is drawn where the primitive
    has that edge and v_j's flag is set. (A list's vertices that inherit the flag keep theirs set.)"""
    if batch.kind != TRIANGLES or batch.texcoords.shape[0] <= EDGE_FLAG_SLOT:
        return batch
    off = batch.texcoords[EDGE_FLAG_SLOT, :, 0] == 0.0
    if not off.any():
        return batch
    batch.edges = batch.edge_mask() & ~off[batch.indices]
    if batch.pipeline_split is not None:
        indices, edges = batch.pipeline_split
        batch.pipeline_split = (indices, edges & ~off[indices])
    return batch


def _attribute_recorder(ctx, name, value):
    """Outside glBegin/glEnd while compiling, an attribute change is a list command too."""
    if ctx.immediate is not None:
        return  # inside glBegin/glEnd the batch itself captures it
    args = (value if name == "color" else INHERIT_COLOR, value if name == "normal" else INHERIT_NORMAL,
            tuple(ctx.state.texcoords) if name == "texcoord" else (INHERIT_TEXCOORD,) * TEXCOORD_SLOTS)
    compiler = ctx.compiler
    compiler.list.add((_set_current.apply, args))
    if compiler.executes:
        compiler.swap_current(ctx.state)
        _set_current.apply(ctx, *args)
        compiler.swap_current(ctx.state)


# The per-vertex entry points are the immediate-mode hot path: the current context comes
# straight from the thread-local (current() only when there is none, to raise ContextError),
# and Immediate.add is inlined. Numbers are checked when glEnd converts them.
def glVertex4f(x, y, z, w):
    try:
        ctx = _local.context
        immediate = ctx.immediate
    except AttributeError:
        immediate = current().immediate
    if immediate is not None:
        immediate.add(ctx.state, x, y, z, w)


def glVertex3f(x, y, z):
    try:
        ctx = _local.context
        immediate = ctx.immediate
    except AttributeError:
        immediate = current().immediate
    if immediate is not None:
        s = ctx.state
        immediate.vertices.extend((x, y, z, 1.0))
        normals = immediate.normals
        normals.extend(s.normal)
        if s.color is not immediate.color:
            immediate.color = s.color
            immediate.color_runs.append((len(normals) // 3 - 1, s.color))
        if s.texcoords is not immediate.texcoords:
            immediate.texcoords = s.texcoords
            immediate.texcoord_runs.append((len(normals) // 3 - 1, tuple(s.texcoords)))


def glVertex2f(x, y):
    glVertex4f(x, y, 0.0, 1.0)


def glVertex2fv(v):
    glVertex4f(v[0], v[1], 0.0, 1.0)


def glVertex3fv(v):
    glVertex3f(v[0], v[1], v[2])


def glVertex4fv(v):
    glVertex4f(v[0], v[1], v[2], v[3])


def glVertex(*args):
    v = args[0] if len(args) == 1 else args
    n = len(v)
    glVertex4f(v[0], v[1], v[2] if n > 2 else 0.0, v[3] if n > 3 else 1.0)


glVertex2d = glVertex2i = glVertex2s = glVertex2f
glVertex3d = glVertex3i = glVertex3s = glVertex3f
glVertex4d = glVertex4i = glVertex4s = glVertex4f
glVertex2dv = glVertex2iv = glVertex2sv = glVertex2fv
glVertex3dv = glVertex3iv = glVertex3sv = glVertex3fv
glVertex4dv = glVertex4iv = glVertex4sv = glVertex4fv


def glRectf(x1, y1, x2, y2):
    """A rectangle in z = 0, drawn as Mesa's vbo_exec_Rectf does: one GL_QUADS quad."""
    glBegin(E.GL_QUADS)
    glVertex4f(x1, y1, 0.0, 1.0)
    glVertex4f(x2, y1, 0.0, 1.0)
    glVertex4f(x2, y2, 0.0, 1.0)
    glVertex4f(x1, y2, 0.0, 1.0)
    glEnd()


def glRectfv(v1, v2):
    glRectf(v1[0], v1[1], v2[0], v2[1])


glRectd = glRecti = glRects = glRect = glRectf
glRectdv = glRectiv = glRectsv = glRectfv


def glNormal3f(x, y, z):
    try:
        ctx = _local.context
        if ctx.immediate is not None:
            # inside glBegin/glEnd (the hot path) glEnd's conversion checks the numbers
            ctx.state.normal = (x, y, z)
            return
        ctx.state.normal = (x + 0.0, y + 0.0, z + 0.0)  # floats (TypeError for non-numbers), cheaper than float()
    except AttributeError:
        current().state  # raises ContextError
    if ctx.compiler is not None:
        _attribute_recorder(ctx, "normal", ctx.state.normal)


def glNormal3fv(v):
    glNormal3f(v[0], v[1], v[2])


def glNormal(*args):
    v = args[0] if len(args) == 1 else args
    glNormal3f(v[0], v[1], v[2])


glNormal3d = glNormal3f
glNormal3dv = glNormal3fv


# Integer attributes are normalized as Mesa's vbo does it: signed (2c + 1) / (2^n - 1)
# (BYTE_TO_FLOAT, SHORT_TO_FLOAT, INT_TO_FLOAT), unsigned c / (2^n - 1).
def _signed(bits):
    scale = 1.0 / (2.0 ** bits - 1.0)
    return lambda c: (2.0 * c + 1.0) * scale


def _unsigned(bits):
    scale = 1.0 / (2.0 ** bits - 1.0)
    return lambda c: c * scale


_BYTE, _SHORT, _INT = _signed(8), _signed(16), _signed(32)
_UBYTE, _USHORT, _UINT = _unsigned(8), _unsigned(16), _unsigned(32)


def _integer_normal(convert):
    def normal(x, y, z):
        glNormal3f(convert(x), convert(y), convert(z))

    def normal_v(v):
        glNormal3f(convert(v[0]), convert(v[1]), convert(v[2]))
    return normal, normal_v


glNormal3b, glNormal3bv = _integer_normal(_BYTE)
glNormal3s, glNormal3sv = _integer_normal(_SHORT)
glNormal3i, glNormal3iv = _integer_normal(_INT)


def glColor4f(r, g, b, a):
    ctx = current()
    ctx.state.color = (float(r), float(g), float(b), float(a))
    if ctx.compiler is not None:
        _attribute_recorder(ctx, "color", ctx.state.color)


def glColor3f(r, g, b):
    glColor4f(r, g, b, 1.0)


def glColor3fv(v):
    glColor4f(v[0], v[1], v[2], 1.0)


def glColor4fv(v):
    glColor4f(v[0], v[1], v[2], v[3])


def glColor3ub(r, g, b):
    glColor4f(r / 255.0, g / 255.0, b / 255.0, 1.0)


def glColor4ub(r, g, b, a):
    glColor4f(r / 255.0, g / 255.0, b / 255.0, a / 255.0)


def glColor3ubv(v):
    glColor3ub(v[0], v[1], v[2])


def glColor4ubv(v):
    glColor4ub(v[0], v[1], v[2], v[3])


def glColor(*args):
    v = args[0] if len(args) == 1 else args
    glColor4f(v[0], v[1], v[2], v[3] if len(v) > 3 else 1.0)


glColor3d = glColor3f
glColor4d = glColor4f
glColor3dv = glColor3fv
glColor4dv = glColor4fv


def _integer_color(convert):
    def color3(r, g, b):
        glColor4f(convert(r), convert(g), convert(b), 1.0)

    def color4(r, g, b, a):
        glColor4f(convert(r), convert(g), convert(b), convert(a))

    def color3v(v):
        glColor4f(convert(v[0]), convert(v[1]), convert(v[2]), 1.0)

    def color4v(v):
        glColor4f(convert(v[0]), convert(v[1]), convert(v[2]), convert(v[3]))
    return color3, color4, color3v, color4v


glColor3b, glColor4b, glColor3bv, glColor4bv = _integer_color(_BYTE)
glColor3s, glColor4s, glColor3sv, glColor4sv = _integer_color(_SHORT)
glColor3i, glColor4i, glColor3iv, glColor4iv = _integer_color(_INT)
glColor3us, glColor4us, glColor3usv, glColor4usv = _integer_color(_USHORT)
glColor3ui, glColor4ui, glColor3uiv, glColor4uiv = _integer_color(_UINT)


def _texcoord(unit, s, t, r, q):
    ctx = current()
    texcoords = list(ctx.state.texcoords)
    texcoords[unit] = (float(s), float(t), float(r), float(q))
    ctx.state.texcoords = texcoords
    if ctx.compiler is not None:
        _attribute_recorder(ctx, "texcoord", None)


def glTexCoord1f(s):
    _texcoord(0, s, 0.0, 0.0, 1.0)


def glTexCoord2f(s, t):
    _texcoord(0, s, t, 0.0, 1.0)


def glTexCoord3f(s, t, r):
    _texcoord(0, s, t, r, 1.0)


def glTexCoord4f(s, t, r, q):
    _texcoord(0, s, t, r, q)


def glTexCoord(*args):
    v = args[0] if len(args) == 1 and not isinstance(args[0], (int, float)) else args
    v = list(v) + [0.0] * (3 - len(v))
    _texcoord(0, v[0], v[1], v[2], v[3] if len(v) > 3 else 1.0)


def glTexCoord1fv(v):
    glTexCoord1f(v[0])


def glTexCoord2fv(v):
    glTexCoord2f(v[0], v[1])


def glTexCoord3fv(v):
    glTexCoord3f(v[0], v[1], v[2])


def glTexCoord4fv(v):
    glTexCoord4f(v[0], v[1], v[2], v[3])


glTexCoord1d = glTexCoord1i = glTexCoord1s = glTexCoord1f
glTexCoord2d = glTexCoord2i = glTexCoord2s = glTexCoord2f
glTexCoord3d = glTexCoord3i = glTexCoord3s = glTexCoord3f
glTexCoord4d = glTexCoord4i = glTexCoord4s = glTexCoord4f
glTexCoord1dv = glTexCoord1iv = glTexCoord1sv = glTexCoord1fv
glTexCoord2dv = glTexCoord2iv = glTexCoord2sv = glTexCoord2fv
glTexCoord3dv = glTexCoord3iv = glTexCoord3sv = glTexCoord3fv
glTexCoord4dv = glTexCoord4iv = glTexCoord4sv = glTexCoord4fv


@_entry
def glMultiTexCoord4f(target, s, t, r, q):
    # Mesa does not validate the target (no error, as in vbo_exec_MultiTexCoord*): the unit is
    # its low 3 bits; units glenv does not have are ignored
    unit = int(target) & 0x7
    if unit < MAX_TEXTURE_UNITS:
        _texcoord(unit, s, t, r, q)


def glMultiTexCoord1f(target, s):
    glMultiTexCoord4f(target, s, 0.0, 0.0, 1.0)


def glMultiTexCoord2f(target, s, t):
    glMultiTexCoord4f(target, s, t, 0.0, 1.0)


def glMultiTexCoord3f(target, s, t, r):
    glMultiTexCoord4f(target, s, t, r, 1.0)


def glMultiTexCoord2fv(target, v):
    glMultiTexCoord4f(target, v[0], v[1], 0.0, 1.0)


def glMultiTexCoord3fv(target, v):
    glMultiTexCoord4f(target, v[0], v[1], v[2], 1.0)


def glMultiTexCoord4fv(target, v):
    glMultiTexCoord4f(target, v[0], v[1], v[2], v[3])


def glFogCoordf(coord):
    """The current fog coordinate (GL 1.4; used where GL_FOG_COORD_SRC is GL_FOG_COORD)."""
    _texcoord(FOG_COORD_SLOT, coord, 0.0, 0.0, 1.0)


def glFogCoordfv(coord):
    glFogCoordf(coord[0])


def glEdgeFlag(flag):
    """The current edge flag: which polygon edges glPolygonMode(GL_LINE / GL_POINT) draws."""
    _texcoord(EDGE_FLAG_SLOT, 1.0 if flag else 0.0, 0.0, 0.0, 1.0)


def glEdgeFlagv(flag):
    glEdgeFlag(np.asarray(flag).ravel()[0])


glFogCoordd = glFogCoordf
glFogCoorddv = glFogCoordfv
glMultiTexCoord1d = glMultiTexCoord1f
glMultiTexCoord2d = glMultiTexCoord2f
glMultiTexCoord3d = glMultiTexCoord3f
glMultiTexCoord4d = glMultiTexCoord4f
glMultiTexCoord2dv = glMultiTexCoord2fv
glMultiTexCoord3dv = glMultiTexCoord3fv
glMultiTexCoord4dv = glMultiTexCoord4fv


def glMultiTexCoord1fv(target, v):
    glMultiTexCoord4f(target, v[0], 0.0, 0.0, 1.0)


glMultiTexCoord1dv = glMultiTexCoord1fv
# integer texture coordinates are plain numbers (not normalized), as glTexCoord*i
glMultiTexCoord1i = glMultiTexCoord1s = glMultiTexCoord1f
glMultiTexCoord2i = glMultiTexCoord2s = glMultiTexCoord2f
glMultiTexCoord3i = glMultiTexCoord3s = glMultiTexCoord3f
glMultiTexCoord4i = glMultiTexCoord4s = glMultiTexCoord4f
glMultiTexCoord1iv = glMultiTexCoord1sv = glMultiTexCoord1fv
glMultiTexCoord2iv = glMultiTexCoord2sv = glMultiTexCoord2fv
glMultiTexCoord3iv = glMultiTexCoord3sv = glMultiTexCoord3fv
glMultiTexCoord4iv = glMultiTexCoord4sv = glMultiTexCoord4fv
