"""4×4 matrices and GL's matrix stacks.

Convention: numpy float64 arrays in mathematical layout, `M @ p` transforms a column vector
(translation in the last column). GL's column-major 16-float arrays are the transpose in
memory, so `from_gl(m16) = reshape(4, 4).T` and `to_gl(M) = M.T` (which is also what
PyOpenGL's glGetFloatv(GL_MODELVIEW_MATRIX) returns as a 4×4 array). pyrr's Matrix44 stores
the same transpose as GL; we do not use it internally.
"""
import math

from ._lazy import lazy_numpy

np = lazy_numpy(__name__)


def from_gl(values):
    """A GL column-major 16-float sequence (or a 4×4 as PyOpenGL prints it) → math layout."""
    m = np.asarray(values, dtype=np.float64)
    if m.size != 16:
        raise ValueError(f"a 4x4 matrix needs 16 values, got {m.size}")
    return m.reshape(4, 4).T.copy()


def to_gl(m):
    """Math layout → the 4×4 array glGetFloatv returns (row i = GL column i)."""
    return np.ascontiguousarray(m.T)


def translate(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scale(x, y, z):
    return np.diag([x, y, z, 1.0])


def rotate(angle_degrees, x, y, z):
    """glRotate: right-handed rotation about (x, y, z); a zero axis gives identity, as Mesa does."""
    length = math.sqrt(x * x + y * y + z * z)
    if length == 0.0:
        return np.eye(4)
    x, y, z = x / length, y / length, z / length
    a = math.radians(angle_degrees)
    c, s = math.cos(a), math.sin(a)
    t = 1.0 - c
    m = np.eye(4)
    m[:3, :3] = [
        [x * x * t + c, x * y * t - z * s, x * z * t + y * s],
        [y * x * t + z * s, y * y * t + c, y * z * t - x * s],
        [x * z * t - y * s, y * z * t + x * s, z * z * t + c],
    ]
    return m


def frustum(left, right, bottom, top, near, far):
    m = np.zeros((4, 4))
    m[0, 0] = 2 * near / (right - left)
    m[0, 2] = (right + left) / (right - left)
    m[1, 1] = 2 * near / (top - bottom)
    m[1, 2] = (top + bottom) / (top - bottom)
    m[2, 2] = -(far + near) / (far - near)
    m[2, 3] = -2 * far * near / (far - near)
    m[3, 2] = -1.0
    return m


def ortho(left, right, bottom, top, near, far):
    m = np.eye(4)
    m[0, 0] = 2 / (right - left)
    m[1, 1] = 2 / (top - bottom)
    m[2, 2] = -2 / (far - near)
    m[:3, 3] = (-(right + left) / (right - left), -(top + bottom) / (top - bottom), -(far + near) / (far - near))
    return m


def perspective(fovy_degrees, aspect, near, far):
    """gluPerspective, built as libGLU builds it."""
    f = 1.0 / math.tan(math.radians(fovy_degrees) / 2)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def look_at(eye, target, up):
    """gluLookAt's rotation and translation."""
    eye, target, up = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
    forward = target - eye
    forward /= np.linalg.norm(forward) or 1.0
    side = np.cross(forward, up)
    side /= np.linalg.norm(side) or 1.0
    up2 = np.cross(side, forward)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = side, up2, -forward
    return m @ translate(*(-eye))


def safe_inverse(m):
    """Inverse, or identity for a singular matrix (Mesa's behaviour for the normal matrix)."""
    try:
        inverse = np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return np.eye(4)
    return inverse if np.all(np.isfinite(inverse)) else np.eye(4)


class MatrixStack:
    """One GL matrix stack: `top` is the current matrix; depth limits come from GL."""

    def __init__(self, max_depth):
        self.max_depth = max_depth
        self.stack = [np.eye(4)]

    @property
    def top(self):
        return self.stack[-1]

    @top.setter
    def top(self, m):
        self.stack[-1] = m

    @property
    def is_identity(self):
        """Whether the current matrix is the identity (cached per matrix object: matrices are
        replaced, never changed in place)."""
        top = self.stack[-1]
        checked = getattr(self, "_identity_checked", None)
        if checked is None or checked[0] is not top:
            checked = self._identity_checked = (top, bool(np.array_equal(top, np.eye(4))))
        return checked[1]

    @property
    def depth(self):
        return len(self.stack)

    def push(self):
        self.stack.append(self.stack[-1].copy())

    def pop(self):
        self.stack.pop()

    def copy(self):
        clone = MatrixStack(self.max_depth)
        clone.stack = [m.copy() for m in self.stack]
        return clone
