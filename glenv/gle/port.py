"""port.h: GLE's drawing macros, as calls on the GL module the port draws through.

Ported from GLE 3.1 (the OpenGL Tubing and Extrusion library), Copyright (C) 1991-2003
Linas Vepstas <linas@linas.org>, under the IBM example source code licence the GLE
sources are offered under: free use, free distribution, free modification, and no
warranty of any kind ("disclaimer of warranty").

BGNTMESH is glBegin(GL_TRIANGLE_STRIP), V3F glVertex3dv, N3F glNormal3dv, C3F glColor3fv,
each preceded by the texture-generation hook of the GC when gleTextureMode enabled one
(the AUTO_TEXTURE build, as Debian's libgle3 is). Caps go through GLU's tessellator in C
(gluBeginPolygon), here glenv.glu.tess, the port of libGLU's tessellator.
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


# -- the cap tessellator (gluBeginPolygon / gluTessVertex / gluEndPolygon, as in C) --------

GLU_BEGIN, GLU_VERTEX, GLU_END = 0x18704, 0x18705, 0x18706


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
    """Tessellate the loop `points` (n x 3) with GLU's tessellator, emitting through the port's GL.

    glBegin / glVertex3dv / glEnd are the callbacks, as GLE registers them: glenv.glu.tess is
    libGLU's sweep, so the triangles, fans and strips are libGLU's.
    """
    from ..glu import tess as _tess

    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if delicate and len(pts):
        pts = delicate_loop(pts)
    gl = GL()
    tobj = _tess.gluNewTess()
    _tess.gluTessCallback(tobj, GLU_BEGIN, gl.glBegin)
    _tess.gluTessCallback(tobj, GLU_VERTEX, lambda v: gl.glVertex3d(float(v[0]), float(v[1]), float(v[2])))
    _tess.gluTessCallback(tobj, GLU_END, gl.glEnd)
    _tess.gluBeginPolygon(tobj)
    for p in pts:
        _tess.gluTessVertex(tobj, p, p)
    _tess.gluEndPolygon(tobj)
    _tess.gluDeleteTess(tobj)
