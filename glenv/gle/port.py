"""port.h: GLE's drawing macros, as calls on the GL module the port draws through.

Ported from GLE 3.1 (the OpenGL Tubing and Extrusion library), Copyright (C) 1991-2003
Linas Vepstas <linas@linas.org>, under the IBM example source code licence the GLE
sources are offered under: free use, free distribution, free modification, and no
warranty of any kind ("disclaimer of warranty").

BGNTMESH is glBegin(GL_TRIANGLE_STRIP), V3F glVertex3dv, N3F glNormal3dv, C3F glColor3fv,
each preceded by the texture-generation hook of the GC when gleTextureMode enabled one
(the AUTO_TEXTURE build, as Debian's libgle3 is). Caps go through GLU's tessellator in C
(gluBeginPolygon); glenv has no tessellator, so `tess_polygon` triangulates the (possibly
concave, planar) cap loop by ear clipping instead: the same surface, other triangles.
"""
import numpy as np

from . import tube_gc

# The GL module the port draws through; None means glenv.gl, imported on first use.
# Setting glenv.gle.port._gl = OpenGL.GL runs the same code on a real GL (tests do).
_gl = None

GL_TRIANGLE_STRIP = 0x0005
GL_TRIANGLES = 0x0004
GL_LIGHTING = 0x0B50

# topography ids passed to the texture hooks
FRONT, BACK, FRONT_CAP, BACK_CAP, FILLET = 1, 2, 3, 4, 5


def GL():
    global _gl
    if _gl is None:
        from .. import gl as _glmod

        _gl = _glmod
    return _gl


def BGNTMESH(inext, length):
    gc = tube_gc.gc()
    if gc.bgn_gen_texture:
        gc.bgn_gen_texture(inext, length)
    GL().glBegin(GL_TRIANGLE_STRIP)


def ENDTMESH():
    gc = tube_gc.gc()
    if gc.end_gen_texture:
        gc.end_gen_texture()
    GL().glEnd()


def V3F(x, j, which):
    gc = tube_gc.gc()
    if gc.v3d_gen_texture:
        gc.v3d_gen_texture(x, j, which)
    GL().glVertex3d(float(x[0]), float(x[1]), float(x[2]))


def N3F(x):
    gc = tube_gc.gc()
    if gc.n3d_gen_texture:
        gc.n3d_gen_texture(x)
    GL().glNormal3d(float(x[0]), float(x[1]), float(x[2]))


def C3F(c):
    # gleColor is float[3]: glColor3fv
    c = np.asarray(c, dtype=np.float32)
    GL().glColor3f(float(c[0]), float(c[1]), float(c[2]))


def T2F(s, t):
    GL().glTexCoord2d(float(s), float(t))


def PUSHMATRIX():
    GL().glPushMatrix()


def POPMATRIX():
    GL().glPopMatrix()


def MULTMATRIX(m):
    # C's m[4][4] row-major memory read as GL's column-major matrix
    GL().glMultMatrixd(np.ascontiguousarray(m, dtype=np.float64).reshape(16))


def IS_LIGHTING_ON():
    return bool(GL().glIsEnabled(GL_LIGHTING))


# -- the cap tessellator (gluBeginPolygon / gluTessVertex / gluEndPolygon in C) -----------------

def _newell_normal(pts):
    nxt = np.roll(pts, -1, axis=0)
    return np.array([np.sum((pts[:, 1] - nxt[:, 1]) * (pts[:, 2] + nxt[:, 2])),
                     np.sum((pts[:, 2] - nxt[:, 2]) * (pts[:, 0] + nxt[:, 0])),
                     np.sum((pts[:, 0] - nxt[:, 0]) * (pts[:, 1] + nxt[:, 1]))])


def _drop_duplicates(pts):
    keep = []
    for i in range(len(pts)):
        if not keep or not np.array_equal(pts[i], pts[keep[-1]]):
            keep.append(i)
    while len(keep) > 1 and np.array_equal(pts[keep[0]], pts[keep[-1]]):
        keep.pop()
    return keep


def _ear_clip(xy):
    """Triangles (index triples, input winding) of a simple 2D polygon wound counter-clockwise."""
    idx = list(range(len(xy)))
    tris = []

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    guard = 0
    while len(idx) > 3 and guard < 4 * len(xy) * len(xy):
        guard += 1
        n = len(idx)
        for k in range(n):
            ia, ib, ic = idx[k - 1], idx[k], idx[(k + 1) % n]
            a, b, c = xy[ia], xy[ib], xy[ic]
            turn = cross(a, b, c)
            if turn <= 0.0:
                if turn == 0.0 and n > 3 and not np.array_equal(a, c):
                    # a collinear vertex adds nothing: drop it
                    idx.pop(k)
                    break
                continue
            inside = False
            for im in idx:
                if im in (ia, ib, ic):
                    continue
                p = xy[im]
                if cross(a, b, p) >= 0 and cross(b, c, p) >= 0 and cross(c, a, p) >= 0:
                    inside = True
                    break
            if inside:
                continue
            tris.append((ia, ib, ic))
            idx.pop(k)
            break
        else:
            break  # no ear: self-intersecting input; what is left is dropped, as GLU would err
    if len(idx) == 3:
        a, b, c = (xy[i] for i in idx)
        if cross(a, b, c) > 0.0:
            tris.append(tuple(idx))
    return tris


def delicate_loop(pts):
    """The DELICATE_TESSELATOR walk: drop each point collinear with the last kept one and the next.

    (Mesa's tessellator once choked on degenerate points; the angle and cut caps filter so.)
    """
    from .intersect import colinear

    n = len(pts)
    kept = []
    previous = pts[n - 1]
    first = None
    for j in range(n - 1):
        if not colinear(previous, pts[j], pts[j + 1]):
            kept.append(j)
            previous = pts[j]
            if first is None:
                first = previous
    if first is None:
        first = pts[0]
    if not colinear(previous, pts[n - 1], first):
        kept.append(n - 1)
    return pts[kept]


def tess_polygon(points, delicate=False):
    """Fill the planar loop `points` (n x 3) with GL_TRIANGLES of its own winding."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if delicate and len(pts):
        pts = delicate_loop(pts)
    keep = _drop_duplicates(pts)
    if len(keep) < 3:
        return
    pts = pts[keep]
    normal = _newell_normal(pts)
    length = np.linalg.norm(normal)
    if length == 0.0:
        return  # degenerate (zero area) loop: GLU emits nothing either
    normal /= length
    # an orthonormal frame of the loop's plane, oriented so the loop runs counter-clockwise
    axis = int(np.argmin(np.abs(normal)))
    u = np.cross(normal, np.eye(3)[axis])
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    xy = np.stack([pts @ u, pts @ v], axis=1)
    gl = GL()
    gl.glBegin(GL_TRIANGLES)
    for tri in _ear_clip(xy):
        for i in tri:
            gl.glVertex3d(float(pts[i, 0]), float(pts[i, 1]), float(pts[i, 2]))
    gl.glEnd()
