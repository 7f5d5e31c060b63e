"""The current raster position: glRasterPos and glWindowPos (Mesa's rastpos.c).

glRasterPos runs its point through the draw's own vertex stage (the renderer's transform
feedback of ff.vert under the current ShaderKey), so the raster colour is lit, and the texture
coordinates are generated and transformed, exactly as a vertex's would be. The position is valid
when the point lies inside the clip volume; an invalid one makes glBitmap, glDrawPixels and
glCopyPixels draw nothing. glWindowPos sets window coordinates directly, with the current
colour and texture coordinates, unlit.
"""

from .._lazy import lazy_numpy
from ..state import RasterPos
from ._entry import _floats, _recorded
from .clip import clipped_by_planes

np = lazy_numpy(__name__)


@_recorded
def _raster_pos(ctx, x, y, z, w):
    state = ctx.state
    clip, color, texcoords, distance = ctx.renderer.raster_position(state, (x, y, z, w))
    cw = clip[3]
    eye = np.asarray(state.modelview.top, np.float64) @ np.array((x, y, z, w))
    # inside the view volume -w <= x, y, z <= w (w > 0) and every enabled user clip plane
    if not (cw > 0.0 and np.all(np.abs(clip[:3]) <= cw)) or clipped_by_planes(state, eye):
        state.raster = RasterPos(state.raster.window, state.raster.clip_w, False, state.raster.color,
                                 state.raster.texcoords, state.raster.distance)
        return
    vx, vy, vw, vh = state.viewport
    near, far = state.depth_range
    ndc = clip[:3] / cw
    window = (vx + (ndc[0] + 1.0) * 0.5 * vw, vy + (ndc[1] + 1.0) * 0.5 * vh,
              near + (far - near) * (ndc[2] + 1.0) * 0.5)
    state.raster = RasterPos(tuple(float(c) for c in window), float(cw), True, color, texcoords, distance)
    if ctx.render_sink is not None:
        ctx.render_sink.raster_position(state)  # GL_SELECT: a hit at the raster position's depth


@_recorded
def _window_pos(ctx, x, y, z):
    state = ctx.state
    near, far = state.depth_range
    depth = near + (far - near) * min(max(z, 0.0), 1.0)
    state.raster = RasterPos((x, y, depth), 1.0, True, tuple(min(max(c, 0.0), 1.0) for c in state.color),
                             tuple(tuple(t) for t in state.texcoords), 0.0)
    if ctx.render_sink is not None:
        ctx.render_sink.raster_position(state)


def glRasterPos4f(x, y, z, w):
    _raster_pos(float(x), float(y), float(z), float(w))


def glRasterPos3f(x, y, z):
    _raster_pos(float(x), float(y), float(z), 1.0)


def glRasterPos2f(x, y):
    _raster_pos(float(x), float(y), 0.0, 1.0)


def glRasterPos(*args):
    """glRasterPos(x, y[, z[, w]]) or glRasterPos(sequence): PyOpenGL's generic form."""
    values = _floats(args[0], len(args[0]), "glRasterPos") if len(args) == 1 else tuple(float(a) for a in args)
    if not 2 <= len(values) <= 4:
        raise TypeError(f"glRasterPos takes 2 to 4 coordinates, got {len(values)}")
    _raster_pos(*(values + (0.0, 1.0)[len(values) - 2:]))


def glWindowPos3f(x, y, z):
    _window_pos(float(x), float(y), float(z))


def glWindowPos2f(x, y):
    _window_pos(float(x), float(y), 0.0)


def glWindowPos(*args):
    values = _floats(args[0], len(args[0]), "glWindowPos") if len(args) == 1 else tuple(float(a) for a in args)
    if not 2 <= len(values) <= 3:
        raise TypeError(f"glWindowPos takes 2 or 3 coordinates, got {len(values)}")
    _window_pos(*(values + (0.0,))[:3])


def _vector_form(function, count):
    def vector(v):
        return function(*_floats(v, count, function.__name__ + "v"))
    vector.__name__ = function.__name__ + "v"
    vector.__doc__ = f"{function.__name__} with its {count} coordinates in one sequence."
    return vector


# the typed spellings PyOpenGL exports: one implementation, GL converts every type to float
_FORMS = {2: glRasterPos2f, 3: glRasterPos3f, 4: glRasterPos4f}
for _count, _function in _FORMS.items():
    for _suffix in "dis":
        globals()[f"glRasterPos{_count}{_suffix}"] = _function
    for _suffix in "fdis":
        globals()[f"glRasterPos{_count}{_suffix}v"] = _vector_form(_function, _count)
for _count, _function in {2: glWindowPos2f, 3: glWindowPos3f}.items():
    for _suffix in "dis":
        globals()[f"glWindowPos{_count}{_suffix}"] = _function
    for _suffix in "fdis":
        globals()[f"glWindowPos{_count}{_suffix}v"] = _vector_form(_function, _count)
del _count, _function, _suffix

__all__ = sorted(name for name in globals() if name.startswith("gl"))
