"""Matrix stacks, the viewport and the depth range (Mesa's matrix.c, viewport.c)."""

from .. import enums as E
from .. import matrix as M
from .._lazy import lazy_numpy
from ._entry import _enum, _fail, _recorded

np = lazy_numpy(__name__)


def _stack(ctx):
    state = ctx.state
    mode = state.matrix_mode
    if mode == E.GL_MODELVIEW:
        return state.modelview
    if mode == E.GL_PROJECTION:
        return state.projection
    return state.texture_matrices[state.active_texture]


@_recorded
def glMatrixMode(ctx, mode):
    ctx.state.matrix_mode = _enum(mode, (E.GL_MODELVIEW, E.GL_PROJECTION, E.GL_TEXTURE), "glMatrixMode")


@_recorded
def glLoadIdentity(ctx):
    _stack(ctx).top = np.eye(4)


@_recorded
def _load_matrix(ctx, m):
    _stack(ctx).top = m


@_recorded
def _mult_matrix(ctx, m):
    stack = _stack(ctx)
    stack.top = stack.top @ m


def glLoadMatrixf(m):
    _load_matrix(M.from_gl(np.asarray(m, dtype=np.float32)))


def glLoadMatrixd(m):
    _load_matrix(M.from_gl(m))


def glMultMatrixf(m):
    _mult_matrix(M.from_gl(np.asarray(m, dtype=np.float32)))


def glMultMatrixd(m):
    _mult_matrix(M.from_gl(m))


glLoadMatrix, glMultMatrix = glLoadMatrixd, glMultMatrixd


# ARB_transpose_matrix (GL 1.3): the same matrices given row-major
def glLoadTransposeMatrixf(m):
    _load_matrix(M.from_gl(np.asarray(m, dtype=np.float32).reshape(4, 4).T))


def glLoadTransposeMatrixd(m):
    _load_matrix(M.from_gl(np.asarray(m, dtype=np.float64).reshape(4, 4).T))


def glMultTransposeMatrixf(m):
    _mult_matrix(M.from_gl(np.asarray(m, dtype=np.float32).reshape(4, 4).T))


def glMultTransposeMatrixd(m):
    _mult_matrix(M.from_gl(np.asarray(m, dtype=np.float64).reshape(4, 4).T))


@_recorded
def glPushMatrix(ctx):
    stack = _stack(ctx)
    if stack.depth >= stack.max_depth:
        _fail(E.GL_STACK_OVERFLOW, "glPushMatrix", f"the matrix stack is full ({stack.max_depth})")
    stack.push()


@_recorded
def glPopMatrix(ctx):
    stack = _stack(ctx)
    if stack.depth <= 1:
        _fail(E.GL_STACK_UNDERFLOW, "glPopMatrix", "the matrix stack holds only the current matrix")
    stack.pop()


def glTranslatef(x, y, z):
    _mult_matrix(M.translate(float(np.float32(x)), float(np.float32(y)), float(np.float32(z))))


def glTranslated(x, y, z):
    _mult_matrix(M.translate(float(x), float(y), float(z)))


def glScalef(x, y, z):
    _mult_matrix(M.scale(float(np.float32(x)), float(np.float32(y)), float(np.float32(z))))


def glScaled(x, y, z):
    _mult_matrix(M.scale(float(x), float(y), float(z)))


def glRotatef(angle, x, y, z):
    _mult_matrix(M.rotate(float(angle), float(x), float(y), float(z)))


def glRotated(angle, x, y, z):
    _mult_matrix(M.rotate(float(angle), float(x), float(y), float(z)))


glTranslate, glScale, glRotate = glTranslated, glScaled, glRotated


@_recorded
def glFrustum(ctx, left, right, bottom, top, near, far):
    # compiled into a list as is and validated when executed, as Mesa's save_Frustum does
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        _fail(E.GL_INVALID_VALUE, "glFrustum", "needs near, far > 0 and a non-empty box")
    _mult_matrix.apply(ctx, M.frustum(*map(float, (left, right, bottom, top, near, far))))


@_recorded
def glOrtho(ctx, left, right, bottom, top, near, far):
    if left == right or bottom == top or near == far:
        _fail(E.GL_INVALID_VALUE, "glOrtho", "needs a non-empty box")
    _mult_matrix.apply(ctx, M.ortho(*map(float, (left, right, bottom, top, near, far))))


@_recorded
def glViewport(ctx, x, y, width, height):
    if width < 0 or height < 0:
        _fail(E.GL_INVALID_VALUE, "glViewport", "negative width or height")
    limit = 16384
    # Mesa clamps the origin to its viewport bounds range [-32768, 32767] (llvmpipe)
    x, y = (min(max(int(v), -32768), 32767) for v in (x, y))
    ctx.state.viewport = (x, y, min(int(width), limit), min(int(height), limit))


@_recorded
def glDepthRange(ctx, near, far):
    ctx.state.depth_range = (min(max(float(near), 0.0), 1.0), min(max(float(far), 0.0), 1.0))


glDepthRanged = glDepthRange
