"""User clip planes: glClipPlane and glGetClipPlane (Mesa's clip.c).

A plane is stored in eye space, transformed by the inverse of the modelview current at the
call (as GL_EYE_LINEAR texgen planes are); a draw's vertex stage writes gl_ClipDistance for
the enabled planes only (ShaderKey.clip_planes), so a scene without them compiles none of it.
"""

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..matrix import safe_inverse
from ..state import MAX_CLIP_PLANES
from ._entry import _entry, _fail, _floats, _output, _outside_begin, _recorded

np = lazy_numpy(__name__)


def _plane_index(plane, function):
    index = int(plane) - E.GL_CLIP_PLANE0
    if not 0 <= index < MAX_CLIP_PLANES:
        _fail(E.GL_INVALID_ENUM, function, f"{int(plane):#x} is not GL_CLIP_PLANE0..{MAX_CLIP_PLANES - 1}")
    return index


@_recorded
def _clip_plane(ctx, plane, equation):
    index = _plane_index(plane, "glClipPlane")
    state = ctx.state
    eye = np.asarray(equation, np.float64) @ safe_inverse(state.modelview.top)
    planes = list(state.clip_planes)
    planes[index] = tuple(float(c) for c in eye)
    state.clip_planes = tuple(planes)


def glClipPlane(plane, equation):
    _clip_plane(plane, _floats(equation, 4, "glClipPlane"))


@_output
@_entry
def glGetClipPlane(plane):
    """The eye-space plane as four doubles (PyOpenGL returns an array)."""
    ctx = current()
    _outside_begin(ctx, "glGetClipPlane")
    return np.array(ctx.state.clip_planes[_plane_index(plane, "glGetClipPlane")], np.float64)


glGetClipPlanef = glGetClipPlane


def clipped_by_planes(state, eye):
    """Whether eye-space point `eye` is outside an enabled user clip plane."""
    return any(state.enables.get(E.GL_CLIP_PLANE0 + i) and float(np.dot(state.clip_planes[i], eye)) < 0.0
               for i in range(MAX_CLIP_PLANES))


__all__ = ["glClipPlane", "glGetClipPlane", "glGetClipPlanef"]
