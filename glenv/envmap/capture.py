"""Dynamic cube maps: render a scene six times from one point into GL-ordered cube faces."""
import numpy as np

from .files import EnvMapError

# Standard OpenGL cube capture (forward, up) per face, +X,-X,+Y,-Y,+Z,-Z. With a 90 degree
# frustum, window x follows the face's s axis and window y (bottom = row 0 of glReadPixels)
# its t axis, so a frame read back bottom row first is the face exactly as the table wants it.
CAPTURE_AXES = (
    ((1, 0, 0), (0, -1, 0)),
    ((-1, 0, 0), (0, -1, 0)),
    ((0, 1, 0), (0, 0, 1)),
    ((0, -1, 0), (0, 0, -1)),
    ((0, 0, 1), (0, -1, 0)),
    ((0, 0, -1), (0, -1, 0)),
)


def look_at(eye, forward, up):
    """4x4 view matrix (math convention, v_eye = M @ v_world; transpose for GL upload)."""
    f = np.asarray(forward, np.float64)
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ np.asarray(eye, np.float64)
    return m


def perspective_90(near=0.1, far=1000.0):
    """4x4 gluPerspective(90, 1, near, far) in math convention."""
    if not 0 < near < far:
        raise EnvMapError(f"need 0 < near < far, got near={near}, far={far}")
    m = np.zeros((4, 4))
    m[0, 0] = m[1, 1] = 1.0  # cot(45 degrees)
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def cube_view_matrices(position=(0.0, 0.0, 0.0)):
    """The six view matrices (math convention) of a cube capture at `position`, GL face order."""
    return [look_at(position, f, u) for f, u in CAPTURE_AXES]


def capture_cube(render_view, size, position=(0.0, 0.0, 0.0), near=0.1, far=1000.0, origin="lower"):
    """Render `render_view(face_index, view_4x4, projection_4x4) -> (size, size, C)` for the six
    faces and return a cube EnvMap.

    Matrices are numpy 4x4 in math convention (transpose them for glLoadMatrixf). The callback's
    frame is taken bottom row first (origin='lower', as glReadPixels gives it); pass
    origin='upper' if it returns top row first.
    """
    from .envmap import EnvMap

    if origin not in ("lower", "upper"):
        raise EnvMapError(f"origin must be 'lower' or 'upper', got {origin!r}")
    proj = perspective_90(near, far)
    faces = []
    for i, view in enumerate(cube_view_matrices(position)):
        frame = np.asarray(render_view(i, view, proj))
        frame = frame[..., None] if frame.ndim == 2 else frame
        if frame.shape[:2] != (size, size):
            raise EnvMapError(f"render_view returned {frame.shape[1]}x{frame.shape[0]} for face {i}, "
                              f"expected {size}x{size}")
        if frame.dtype == np.uint8:
            frame = frame.astype(np.float32) / 255
        faces.append(frame if origin == "lower" else frame[::-1])
    return EnvMap(np.stack(faces).astype(np.float32), "cube", {"layout": "list", "captured_at": tuple(position)})
