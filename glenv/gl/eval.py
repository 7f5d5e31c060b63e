"""Evaluators: glMap1/glMap2, glMapGrid, glEvalCoord, glEvalPoint, glEvalMesh, glGetMap
(Mesa's main/eval.c and vbo_exec_eval.c), evaluated in float64 on the CPU (glenv.bezier).

An evaluated point feeds immediate mode as Mesa's vbo does: the enabled maps set the colour,
normal and texture coordinate of that one vertex (the current values are restored after it),
the vertex map emits glVertex; without an enabled vertex map nothing is emitted.  glEvalMesh
issues the glBegin/glEvalCoord/glEnd sequence Mesa's vbo_exec_EvalMesh does (GL_FILL as
triangle strips, the parameters stepped in float32 as there).

In display lists glMap, glMapGrid and glEvalMesh are compiled and run when the list runs.
glEvalCoord and glEvalPoint become the list's vertices when it is compiled (glenv records
vertices, not the glBegin/glEnd command stream), evaluated with the maps, grids and enables
the list itself has set up to that point (a shadow of what they will be when it runs), so a
list that defines its maps and evaluates them, as libGLU's NURBS do, draws what Mesa draws.
"""

from .. import bezier
from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..errors import GLError
from ..state import EVAL_CAPS, MAP1_TARGETS, MAP2_TARGETS, MAP_COMPONENTS, MAX_EVAL_ORDER, EvalMap
from ._entry import _entry, _enum, _fail, _outside_begin, _recorded, _Silenced
from .enable import glDisable, glEnable
from .immediate import glBegin, glEnd, glVertex3f, glVertex4f
from .raster import glPopAttrib, glPushAttrib

np = lazy_numpy(__name__)

__all__ = ["glMap1f", "glMap1d", "glMap2f", "glMap2d", "glMapGrid1f", "glMapGrid1d", "glMapGrid2f",
           "glMapGrid2d", "glEvalCoord1f", "glEvalCoord1d", "glEvalCoord2f", "glEvalCoord2d",
           "glEvalCoord1fv", "glEvalCoord1dv", "glEvalCoord2fv", "glEvalCoord2dv", "glEvalPoint1",
           "glEvalPoint2", "glEvalMesh1", "glEvalMesh2", "glGetMapfv", "glGetMapdv", "glGetMapiv"]


# Which enabled map feeds each attribute: Mesa's vbo_exec_eval_update (the first enabled wins;
# colour index maps are ignored in RGBA mode).
_MAP1_CHOICES = {"color": (E.GL_MAP1_COLOR_4,),
                 "texcoord": (E.GL_MAP1_TEXTURE_COORD_4, E.GL_MAP1_TEXTURE_COORD_3,
                              E.GL_MAP1_TEXTURE_COORD_2, E.GL_MAP1_TEXTURE_COORD_1),
                 "normal": (E.GL_MAP1_NORMAL,),
                 "vertex": (E.GL_MAP1_VERTEX_4, E.GL_MAP1_VERTEX_3)}
_TO_MAP2 = E.GL_MAP2_COLOR_4 - E.GL_MAP1_COLOR_4
_MAP2_CHOICES = {kind: tuple(t + _TO_MAP2 for t in targets) for kind, targets in _MAP1_CHOICES.items()}


def _active(state, choices):
    out = {}
    for kind, targets in choices.items():
        for target in targets:
            if state.enabled(target):
                out[kind] = target
                break
    return out


def _normalized(x, a, b):
    # Mesa: uu = (u - map->u1) * map->du with du = 1 / (u2 - u1), in GLfloat
    return (np.asarray(x, dtype=np.float64) - a) * float(np.float32(1.0) / (np.float32(b) - np.float32(a)))


class _Shadow:
    """The evaluator state a list compiled under GL_COMPILE will see when it runs: the real
    state's, changed by the list's own glMap, glMapGrid, glEnable/glDisable and
    glPushAttrib/glPopAttrib so far (those are not executed while compiling)."""

    def __init__(self, state):
        self.maps = dict(state.maps)
        self.map_grid1, self.map_grid2 = state.map_grid1, state.map_grid2
        self.enables = {cap: state.enabled(cap) for cap in EVAL_CAPS}
        self.active_texture = state.active_texture
        self.stack = []
        self.state = self  # the raw glMap functions take a context and use .state

    def enabled(self, cap):
        return self.enables.get(cap, False)

    def apply(self, op):
        if not isinstance(op, tuple):
            return
        fn, args = op
        if fn in _SHADOWED:
            try:
                fn(self, *args)
            except (GLError, _Silenced):
                pass  # the error happens when the list runs
        elif fn in (glEnable.apply, glDisable.apply) and int(args[0]) in self.enables:
            self.enables[int(args[0])] = fn is glEnable.apply
        elif fn is glPushAttrib.apply:
            self.stack.append((int(args[0]), dict(self.enables), self.map_grid1, self.map_grid2))
        elif fn is glPopAttrib.apply and self.stack:
            mask, enables, grid1, grid2 = self.stack.pop()
            if mask & (E.GL_EVAL_BIT | E.GL_ENABLE_BIT):
                self.enables = enables
            if mask & E.GL_EVAL_BIT:
                self.map_grid1, self.map_grid2 = grid1, grid2


_shadows = {}  # id(context) -> [compiler, _Shadow, ops already applied]


def _eval_state(ctx):
    compiler = ctx.compiler
    if compiler is None or compiler.executes:
        _shadows.pop(id(ctx), None)
        return ctx.state
    cached = _shadows.get(id(ctx))
    if cached is None or cached[0] is not compiler:
        cached = _shadows[id(ctx)] = [compiler, _Shadow(ctx.state), 0]
    ops = compiler.list.ops
    for op in ops[cached[2]:]:
        cached[1].apply(op)
    cached[2] = len(ops)
    return cached[1]


def _evaluate(ctx, us, vs=None):
    """Per point: {"color", "normal", "texcoord", "vertex"} arrays for the enabled maps."""
    state = _eval_state(ctx)
    two = vs is not None
    active = _active(state, _MAP2_CHOICES if two else _MAP1_CHOICES)
    if "vertex" not in active:
        return None
    out = {}
    for kind, target in active.items():
        m = state.maps[target]
        points = np.asarray(m.points, dtype=np.float64)
        if not two:
            out[kind] = bezier.curve(points, _normalized(us, *m.domain))
            continue
        uu, vv = _normalized(us, *m.domain[:2]), _normalized(vs, *m.domain[2:])
        if kind == "vertex" and state.enabled(E.GL_AUTO_NORMAL):
            p, pu, pv = bezier.surface_partials(points, uu, vv)
            out[kind] = p
            out["normal"] = bezier.auto_normal(p, pu, pv)
        else:
            out[kind] = bezier.surface(points, uu, vv)
    return out


def _emit(ctx, values, i):
    """One evaluated vertex through immediate mode; the current attributes come back after."""
    state = ctx.state
    saved = (state.color, state.normal, state.texcoords)
    try:
        if "color" in values:
            state.color = tuple(float(c) for c in values["color"][i])
        if "normal" in values:
            state.normal = tuple(float(c) for c in values["normal"][i])
        if "texcoord" in values:
            tc = [float(c) for c in values["texcoord"][i]]
            tc += (0.0, 0.0, 0.0, 1.0)[len(tc):]
            state.texcoords = [tuple(tc)] + list(state.texcoords[1:])
        v = values["vertex"][i]
        if len(v) == 4:
            glVertex4f(float(v[0]), float(v[1]), float(v[2]), float(v[3]))
        else:
            glVertex3f(float(v[0]), float(v[1]), float(v[2]))
    finally:
        state.color, state.normal, state.texcoords = saved


def eval_coords(us, vs=None):
    """glEvalCoord1f/2f for many parameters at once (one vectorized evaluation), between
    glBegin and glEnd; glenv's NURBS use it. Not part of PyOpenGL's namespace."""
    ctx = current()
    f32 = lambda x: np.asarray(x, dtype=np.float32).astype(np.float64)  # noqa: E731
    _eval_points(ctx, f32(us), None if vs is None else f32(vs))


def _eval_points(ctx, us, vs=None):
    values = _evaluate(ctx, us, vs)
    if values is None:
        return
    for i in range(len(values["vertex"])):
        _emit(ctx, values, i)


# -- glMap ---------------------------------------------------------------------------------


def _map_points(points, dtype, function):
    try:
        return np.array(points, dtype=dtype)
    except (TypeError, ValueError):
        raise TypeError(f"{function}: control points must be numbers, got {points!r}") from None


def _copy_points(flat, k, strides, orders):
    """Mesa's _mesa_copy_map_points: k components of each point, `strides` apart."""
    flat = np.asarray(flat).ravel()
    if len(orders) == 1:
        idx = (np.arange(orders[0])[:, None] * strides[0] + np.arange(k)[None, :])
    else:
        idx = (np.arange(orders[0])[:, None, None] * strides[0]
               + np.arange(orders[1])[None, :, None] * strides[1] + np.arange(k)[None, None, :])
    if idx.size and idx.max() >= flat.size:
        raise ValueError(f"glMap: {flat.size} values are too few for order {orders} and stride {strides}")
    return flat[idx].astype(np.float32)


@_recorded
def _map1(ctx, target, u1, u2, stride, order, flat, function):
    if u1 == u2:
        _fail(E.GL_INVALID_VALUE, function, "u1 == u2")
    if order < 1 or order > MAX_EVAL_ORDER:
        _fail(E.GL_INVALID_VALUE, function, f"order {order} is outside [1, {MAX_EVAL_ORDER}]")
    if target not in MAP1_TARGETS:
        _fail(E.GL_INVALID_ENUM, function, f"{target:#x} is not a GL_MAP1 target")
    k = MAP_COMPONENTS[target]
    if stride < k:
        _fail(E.GL_INVALID_VALUE, function, f"stride {stride} < {k} components")
    if ctx.state.active_texture != 0:  # OpenGL 1.2.1 spec F.2.13, as Mesa checks
        _fail(E.GL_INVALID_OPERATION, function, "the active texture unit is not unit 0")
    points = _copy_points(flat, k, (stride,), (order,))
    ctx.state.maps[target] = EvalMap(points=points, domain=(float(np.float32(u1)), float(np.float32(u2))))


@_recorded
def _map2(ctx, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, flat, function):
    if u1 == u2:
        _fail(E.GL_INVALID_VALUE, function, "u1 == u2")
    if v1 == v2:
        _fail(E.GL_INVALID_VALUE, function, "v1 == v2")
    if uorder < 1 or uorder > MAX_EVAL_ORDER:
        _fail(E.GL_INVALID_VALUE, function, f"uorder {uorder} is outside [1, {MAX_EVAL_ORDER}]")
    if vorder < 1 or vorder > MAX_EVAL_ORDER:
        _fail(E.GL_INVALID_VALUE, function, f"vorder {vorder} is outside [1, {MAX_EVAL_ORDER}]")
    if target not in MAP2_TARGETS:
        _fail(E.GL_INVALID_ENUM, function, f"{target:#x} is not a GL_MAP2 target")
    k = MAP_COMPONENTS[target]
    if ustride < k:
        _fail(E.GL_INVALID_VALUE, function, f"ustride {ustride} < {k} components")
    if vstride < k:
        _fail(E.GL_INVALID_VALUE, function, f"vstride {vstride} < {k} components")
    if ctx.state.active_texture != 0:
        _fail(E.GL_INVALID_OPERATION, function, "the active texture unit is not unit 0")
    points = _copy_points(flat, k, (ustride, vstride), (uorder, vorder))
    domain = tuple(float(np.float32(x)) for x in (u1, u2, v1, v2))
    ctx.state.maps[target] = EvalMap(points=points, domain=domain)


def _map1_entry(dtype, name):
    def glMap1(target, u1, u2, *args):
        """glMap1(target, u1, u2, points[order][k]) as PyOpenGL's (order and stride from the
        array's shape), or the C form glMap1(target, u1, u2, stride, order, points)."""
        if len(args) == 1:
            points = _map_points(args[0], dtype, name)
            if points.ndim != 2:
                raise ValueError(f"{name}: points must be shaped (order, components), got {points.shape}")
            order, stride = points.shape
        elif len(args) == 3:
            stride, order = int(args[0]), int(args[1])
            points = _map_points(args[2], dtype, name)
        else:
            raise TypeError(f"{name}(target, u1, u2, points) or (target, u1, u2, stride, order, points)")
        return _map1(int(target), float(u1), float(u2), int(stride), int(order), points.ravel(), name)
    glMap1.__name__ = name
    return _entry(glMap1)


def _map2_entry(dtype, name):
    def glMap2(target, u1, u2, *args):
        """glMap2(target, u1, u2, v1, v2, points[uorder][vorder][k]) as PyOpenGL's, or the C
        form glMap2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)."""
        if len(args) == 3:
            v1, v2 = args[0], args[1]
            points = _map_points(args[2], dtype, name)
            if points.ndim != 3:
                raise ValueError(f"{name}: points must be shaped (uorder, vorder, components), got {points.shape}")
            uorder, vorder, vstride = points.shape
            ustride = vstride * vorder
        elif len(args) == 7:
            ustride, uorder, v1, v2, vstride, vorder = (int(args[0]), int(args[1]), args[2], args[3],
                                                        int(args[4]), int(args[5]))
            points = _map_points(args[6], dtype, name)
        else:
            raise TypeError(f"{name}(target, u1, u2, v1, v2, points) or the C form with strides and orders")
        return _map2(int(target), float(u1), float(u2), int(ustride), int(uorder), float(v1), float(v2),
                     int(vstride), int(vorder), points.ravel(), name)
    glMap2.__name__ = name
    return _entry(glMap2)


glMap1f = _map1_entry("float32", "glMap1f")
glMap1d = _map1_entry("float64", "glMap1d")
glMap2f = _map2_entry("float32", "glMap2f")
glMap2d = _map2_entry("float64", "glMap2d")


# -- glMapGrid -----------------------------------------------------------------------------


@_recorded
def _map_grid1(ctx, un, u1, u2, function):
    if un < 1:
        _fail(E.GL_INVALID_VALUE, function, "un < 1")
    ctx.state.map_grid1 = (un, float(np.float32(u1)), float(np.float32(u2)))


@_recorded
def _map_grid2(ctx, un, u1, u2, vn, v1, v2, function):
    if un < 1:
        _fail(E.GL_INVALID_VALUE, function, "un < 1")
    if vn < 1:
        _fail(E.GL_INVALID_VALUE, function, "vn < 1")
    f32 = np.float32
    ctx.state.map_grid2 = (un, float(f32(u1)), float(f32(u2)), vn, float(f32(v1)), float(f32(v2)))


@_entry
def glMapGrid1f(un, u1, u2):
    _map_grid1(int(un), float(u1), float(u2), "glMapGrid1f")


@_entry
def glMapGrid1d(un, u1, u2):
    _map_grid1(int(un), float(u1), float(u2), "glMapGrid1d")


@_entry
def glMapGrid2f(un, u1, u2, vn, v1, v2):
    _map_grid2(int(un), float(u1), float(u2), int(vn), float(v1), float(v2), "glMapGrid2f")


@_entry
def glMapGrid2d(un, u1, u2, vn, v1, v2):
    _map_grid2(int(un), float(u1), float(u2), int(vn), float(v1), float(v2), "glMapGrid2d")


def _grid_step(n, a, b):
    return np.float32(np.float32(b) - np.float32(a)) / np.float32(n)


# -- glEvalCoord / glEvalPoint -------------------------------------------------------------


def glEvalCoord1f(u):
    ctx = current()
    _eval_points(ctx, [float(np.float32(u))])


def glEvalCoord2f(u, v):
    ctx = current()
    _eval_points(ctx, [float(np.float32(u))], [float(np.float32(v))])


def glEvalCoord1fv(u):
    glEvalCoord1f(np.asarray(u).ravel()[0])


def glEvalCoord2fv(uv):
    uv = np.asarray(uv).ravel()
    glEvalCoord2f(uv[0], uv[1])


glEvalCoord1d, glEvalCoord2d, glEvalCoord1dv, glEvalCoord2dv = glEvalCoord1f, glEvalCoord2f, glEvalCoord1fv, glEvalCoord2fv


def glEvalPoint1(i):
    ctx = current()
    n, u1, u2 = _eval_state(ctx).map_grid1
    u = np.float32(int(i)) * _grid_step(n, u1, u2) + np.float32(u1)
    _eval_points(ctx, [float(u)])


def glEvalPoint2(i, j):
    ctx = current()
    un, u1, u2, vn, v1, v2 = _eval_state(ctx).map_grid2
    u = np.float32(int(i)) * _grid_step(un, u1, u2) + np.float32(u1)
    v = np.float32(int(j)) * _grid_step(vn, v1, v2) + np.float32(v1)
    _eval_points(ctx, [float(u)], [float(v)])


# -- glEvalMesh ----------------------------------------------------------------------------


def _steps(start, step, count):
    """Mesa's `for (u = u1 + i1*du; ...; u += du)`: float32 accumulation."""
    out = np.empty(max(count, 0), dtype=np.float32)
    u = start
    for k in range(count):
        out[k] = u
        u = np.float32(u + step)
    return out


def _unlisted(ctx, draw):
    """Run a mesh's glBegin/glEnd now, outside the list being compiled (the list holds the
    glEvalMesh command itself)."""
    compiler, ctx.compiler = ctx.compiler, None
    try:
        draw()
    finally:
        ctx.compiler = compiler


@_recorded
def _eval_mesh1(ctx, mode, i1, i2):
    mode = _enum(mode, (E.GL_POINT, E.GL_LINE), "glEvalMesh1", "mode")
    if not (ctx.state.enabled(E.GL_MAP1_VERTEX_4) or ctx.state.enabled(E.GL_MAP1_VERTEX_3)):
        return  # no effect without a vertex map
    n, u1, u2 = ctx.state.map_grid1
    du = _grid_step(n, u1, u2)
    us = _steps(np.float32(u1) + np.float32(i1) * du, du, i2 - i1 + 1)
    values = _evaluate(ctx, us.astype(np.float64))

    def draw():
        glBegin(E.GL_POINTS if mode == E.GL_POINT else E.GL_LINE_STRIP)
        for k in range(len(us)):
            _emit(ctx, values, k)
        glEnd()
    _unlisted(ctx, draw)


@_recorded
def _eval_mesh2(ctx, mode, i1, i2, j1, j2):
    mode = _enum(mode, (E.GL_POINT, E.GL_LINE, E.GL_FILL), "glEvalMesh2", "mode")
    if not (ctx.state.enabled(E.GL_MAP2_VERTEX_4) or ctx.state.enabled(E.GL_MAP2_VERTEX_3)):
        return
    un, u1, u2, vn, v1, v2 = ctx.state.map_grid2
    du, dv = _grid_step(un, u1, u2), _grid_step(vn, v1, v2)
    us = _steps(np.float32(u1) + np.float32(i1) * du, du, i2 - i1 + 1).astype(np.float64)
    vs = _steps(np.float32(v1) + np.float32(j1) * dv, dv, j2 - j1 + 1)
    if mode == E.GL_FILL:
        # each strip pairs (u, v) with (u, v + dv), v + dv rounded to float32 as in C
        rows = [(float(v), float(np.float32(v + dv))) for v in vs[:-1]]
    else:
        rows = [float(v) for v in vs]
    nu = len(us)

    def draw():
        if mode == E.GL_FILL:
            for va, vb in rows:
                values = _evaluate(ctx, np.repeat(us, 2), np.tile([va, vb], nu))
                glBegin(E.GL_TRIANGLE_STRIP)
                for k in range(2 * nu):
                    _emit(ctx, values, k)
                glEnd()
            return
        values = _evaluate(ctx, np.tile(us, len(rows)), np.repeat(rows, nu))
        if mode == E.GL_POINT:
            glBegin(E.GL_POINTS)
            for k in range(nu * len(rows)):
                _emit(ctx, values, k)
            glEnd()
            return
        for j in range(len(rows)):  # lines of constant v, then of constant u
            glBegin(E.GL_LINE_STRIP)
            for i in range(nu):
                _emit(ctx, values, j * nu + i)
            glEnd()
        for i in range(nu):
            glBegin(E.GL_LINE_STRIP)
            for j in range(len(rows)):
                _emit(ctx, values, j * nu + i)
            glEnd()
    _unlisted(ctx, draw)


_SHADOWED = (_map1.apply, _map2.apply, _map_grid1.apply, _map_grid2.apply)


@_entry
def glEvalMesh1(mode, i1, i2):
    _eval_mesh1(int(mode), int(i1), int(i2))


@_entry
def glEvalMesh2(mode, i1, i2, j1, j2):
    _eval_mesh2(int(mode), int(i1), int(i2), int(j1), int(j2))


# -- glGetMap ------------------------------------------------------------------------------


def _get_map(target, query, v, dtype, function):
    ctx = current()
    _outside_begin(ctx, function)
    target = int(target)
    if target not in MAP_COMPONENTS:
        _fail(E.GL_INVALID_ENUM, function, f"{target:#x} is not an evaluator map")
    m = ctx.state.maps[target]
    points = np.asarray(m.points, dtype=np.float64)
    query = int(query)
    if query == E.GL_COEFF:
        values = points.ravel()
    elif query == E.GL_ORDER:
        values = np.array(points.shape[:-1], dtype=np.float64)
    elif query == E.GL_DOMAIN:
        values = np.array(m.domain, dtype=np.float64)
    else:
        _fail(E.GL_INVALID_ENUM, function, f"{query:#x} is not GL_COEFF, GL_ORDER or GL_DOMAIN")
    if dtype == np.int32:  # Mesa's IROUND: halves away from zero
        values = np.where(values >= 0, np.floor(values + 0.5), np.ceil(values - 0.5))
    out = values.astype(dtype)
    if v is not None:  # PyOpenGL's form: the caller's array is filled
        target_array = np.asarray(v)
        target_array.reshape(-1)[:out.size] = out
        return v
    return out


@_entry
def glGetMapfv(target, query, v=None):
    return _get_map(target, query, v, np.float32, "glGetMapfv")


@_entry
def glGetMapdv(target, query, v=None):
    return _get_map(target, query, v, np.float64, "glGetMapdv")


@_entry
def glGetMapiv(target, query, v=None):
    return _get_map(target, query, v, np.int32, "glGetMapiv")
