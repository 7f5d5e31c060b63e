"""GLU in PyOpenGL's spelling: projection helpers, quadrics, the tessellator (glenv.glu.tess), NURBS
(glenv.glu.nurbs).

`from glenv.glu import *` works like `from OpenGL.GLU import *`.

The quadrics are a line-by-line port of SGI/Mesa GLU's ``src/libutil/quad.c`` and the
projection helpers of ``src/libutil/project.c`` (libGLU 9.0): the same primitives, the
same vertex order, normals and texture coordinates, and the same float32/float64
arithmetic (C's ``GLfloat`` variables are rounded to float32 exactly where the C code
stores them, ``sin``/``cos`` are glibc's double versions), so the calls reaching GL are
bit-identical to libGLU's.  tests/test_glu_shapes.py checks that on Mesa with GL feedback.

Where libGLU reads a cache it never filled (FLAT normals with GLU_POINT, or with
GLU_SILHOUETTE, and gluSphere's ``sinCache2a[stacks]`` when stacks > slices) the C result
is stack garbage; this port uses the smooth normals (and 0 for that one entry) instead.

Every GL call goes through the module attribute ``_gl`` looked up at call time; it defaults
to ``glenv.gl`` (imported on first use).  Setting ``glenv.glu._gl = OpenGL.GL`` runs the
same code on a real GL.
"""
import math as _math

import numpy as _np

from .. import enums as _enums
from ..enums import (GLU_ERROR, GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_INVALID_ENUM, GLU_INVALID_VALUE,
                    GLU_LINE, GLU_NONE, GLU_OUTSIDE, GLU_POINT, GLU_SILHOUETTE, GLU_SMOOTH)

# All the GLU_ constants, as OpenGL.GLU exports them (and no GL_ ones, as there).
globals().update({_name: getattr(_enums, _name) for _name in dir(_enums) if _name.startswith("GLU_")})

# The GL module the port draws through; None means glenv.gl, imported on first use.
_gl = None


def _GL():
    global _gl
    if _gl is None:
        from .. import gl as _glmod

        _gl = _glmod
    return _gl


_f32 = _np.float32
_sin = _math.sin  # glibc's double sin/cos, like libGLU (numpy's SIMD ones may differ by an ulp)
_cos = _math.cos
_PI = 3.14159265358979323846
_CACHE_SIZE = 240

_GL_QUAD_STRIP = _enums.GL_QUAD_STRIP
_GL_TRIANGLE_FAN = _enums.GL_TRIANGLE_FAN
_GL_POINTS = _enums.GL_POINTS
_GL_LINE_STRIP = _enums.GL_LINE_STRIP


def _f(x):
    """Round to float32 (a C GLfloat store) and hand back a Python float."""
    return float(_f32(x))


# ---------------------------------------------------------------------------------------
# Projection (project.c)


def gluOrtho2D(left, right, bottom, top):
    _GL().glOrtho(left, right, bottom, top, -1.0, 1.0)


def gluPerspective(fovy, aspect, zNear, zFar):
    radians = fovy / 2 * _PI / 180
    deltaZ = zFar - zNear
    sine = _math.sin(radians)
    if deltaZ == 0 or sine == 0 or aspect == 0:
        return  # libGLU silently does nothing
    cotangent = _math.cos(radians) / sine
    m = _np.zeros(16, dtype=_np.float64)  # GLdouble m[4][4], m[i][j] at 4*i + j
    m[0] = cotangent / aspect
    m[5] = cotangent
    m[10] = -(zFar + zNear) / deltaZ
    m[11] = -1.0
    m[14] = -2 * zNear * zFar / deltaZ
    _GL().glMultMatrixd(m)


def _normalize3(v):
    # project.c's normalize(): float sums, double sqrt stored in a float
    r = _f32(_math.sqrt(float(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])))
    if r == 0.0:
        return v
    return [v[0] / r, v[1] / r, v[2] / r]


def _cross3(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def gluLookAt(eyex, eyey, eyez, centerx, centery, centerz, upx, upy, upz):
    # libGLU builds the rotation in floats, applies it with glMultMatrixf, then glTranslated.
    forward = [_f32(centerx - eyex), _f32(centery - eyey), _f32(centerz - eyez)]
    up = [_f32(upx), _f32(upy), _f32(upz)]
    forward = _normalize3(forward)
    side = _normalize3(_cross3(forward, up))
    up = _cross3(side, forward)
    m = _np.array(
        [side[0], up[0], -forward[0], 0.0,
         side[1], up[1], -forward[1], 0.0,
         side[2], up[2], -forward[2], 0.0,
         0.0, 0.0, 0.0, 1.0], dtype=_np.float32)
    gl = _GL()
    gl.glMultMatrixf(m)
    gl.glTranslated(-eyex, -eyey, -eyez)


def gluPickMatrix(x, y, deltax, deltay, viewport):
    if deltax <= 0 or deltay <= 0:
        return
    vp = [int(v) for v in _np.asarray(viewport).reshape(-1)[:4]]
    gl = _GL()
    gl.glTranslatef((vp[2] - 2 * (x - vp[0])) / deltax, (vp[3] - 2 * (y - vp[1])) / deltay, 0)
    gl.glScalef(vp[2] / deltax, vp[3] / deltay, 1.0)


def _matrices(model, proj, view):
    gl = _GL()
    if model is None:
        model = gl.glGetDoublev(_enums.GL_MODELVIEW_MATRIX)
    if proj is None:
        proj = gl.glGetDoublev(_enums.GL_PROJECTION_MATRIX)
    if view is None:
        view = gl.glGetIntegerv(_enums.GL_VIEWPORT)
    # GL memory order (column-major) flattened; row i of the C-order 4x4 is column i.
    model = _np.asarray(model, dtype=_np.float64).reshape(16)
    proj = _np.asarray(proj, dtype=_np.float64).reshape(16)
    view = [int(v) for v in _np.asarray(view).reshape(-1)[:4]]
    return model, proj, view


def _mult_matrix_vec(m, v):
    return [v[0] * m[0 * 4 + i] + v[1] * m[1 * 4 + i] + v[2] * m[2 * 4 + i] + v[3] * m[3 * 4 + i]
            for i in range(4)]


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """Return (winX, winY, winZ); like PyOpenGL, raise ValueError when w is 0."""
    model, proj, view = _matrices(model, proj, view)
    out = _mult_matrix_vec(model, [objX, objY, objZ, 1.0])
    v = _mult_matrix_vec(proj, out)
    if v[3] == 0.0:
        raise ValueError("Projection failed!")
    x, y, z = (v[0] / v[3]) * 0.5 + 0.5, (v[1] / v[3]) * 0.5 + 0.5, (v[2] / v[3]) * 0.5 + 0.5
    return x * view[2] + view[0], y * view[3] + view[1], z


def _invert(m):
    inv = _np.linalg.inv(m.reshape(4, 4)) if abs(_np.linalg.det(m.reshape(4, 4))) > 0 else None
    return None if inv is None else inv.reshape(16)


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """Return (objX, objY, objZ); like PyOpenGL, raise ValueError on a singular matrix."""
    model, proj, view = _matrices(model, proj, view)
    # finalMatrix = model * proj in libGLU's row-major naming = proj·model in GL terms
    final = (model.reshape(4, 4) @ proj.reshape(4, 4)).reshape(16)
    inv = _invert(final)
    if inv is None:
        raise ValueError("Projection failed!")
    v = [(winX - view[0]) / view[2] * 2 - 1, (winY - view[1]) / view[3] * 2 - 1, winZ * 2 - 1, 1.0]
    out = _mult_matrix_vec(inv, v)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out[0] / out[3], out[1] / out[3], out[2] / out[3]


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0, far=1.0):
    """Return (objX, objY, objZ, objW), undivided, as libGLU's gluUnProject4 (window z mapped
    from [near, far]); like PyOpenGL, raise ValueError on a singular matrix."""
    model, proj, view = _matrices(model, proj, view)
    inv = _invert((model.reshape(4, 4) @ proj.reshape(4, 4)).reshape(16))
    if inv is None:
        raise ValueError("Projection failed!")
    v = [(winX - view[0]) / view[2] * 2 - 1, (winY - view[1]) / view[3] * 2 - 1,
         (winZ - near) / (far - near) * 2 - 1, clipW]
    out = _mult_matrix_vec(inv, v)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return tuple(out)


# ---------------------------------------------------------------------------------------
# Strings (glu.c's gluGetString, gluCheckExtension): libGLU 9.0's

_GLU_STRINGS = {_enums.GLU_VERSION: b"1.3",
                _enums.GLU_EXTENSIONS: b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "}


def gluGetString(name):
    """GLU_VERSION or GLU_EXTENSIONS as libGLU reports them; None for another name (libGLU's NULL)."""
    return _GLU_STRINGS.get(int(name))


def gluCheckExtension(extName, extString):
    """Whether `extName` is one of the space-separated names in `extString` (bytes or str)."""
    as_bytes = [v.encode() if isinstance(v, str) else bytes(v) for v in (extName, extString)]
    return int(as_bytes[0] in as_bytes[1].split())


# ---------------------------------------------------------------------------------------
# Errors (error.c); the NURBS and tessellator strings are libGLU 9.0's.

_ERROR_STRINGS = {
    _enums.GL_NO_ERROR: b"no error",
    _enums.GL_INVALID_ENUM: b"invalid enumerant",
    _enums.GL_INVALID_VALUE: b"invalid value",
    _enums.GL_INVALID_OPERATION: b"invalid operation",
    _enums.GL_STACK_OVERFLOW: b"stack overflow",
    _enums.GL_STACK_UNDERFLOW: b"stack underflow",
    _enums.GL_OUT_OF_MEMORY: b"out of memory",
    0x0506: b"invalid framebuffer operation",
    0x8031: b"table too large",
    _enums.GLU_INVALID_ENUM: b"invalid enumerant",
    _enums.GLU_INVALID_VALUE: b"invalid value",
    _enums.GLU_OUT_OF_MEMORY: b"out of memory",
    _enums.GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
    _enums.GLU_INVALID_OPERATION: b"invalid operation",
}
_TESS_ERRORS = [
    b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    b"gluTessBeginContour() must precede a gluTessEndContour()",
    b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    b"gluTessEndContour() must follow a gluTessBeginContour()",
    b"a coordinate is too large",
    b"need combine callback",
]
_NURBS_ERRORS = [
    b"spline order un-supported", b"too few knots", b"valid knot range is empty",
    b"decreasing knot sequence knot", b"knot multiplicity greater than order of spline",
    b"gluEndCurve() must follow gluBeginCurve()", b"gluBeginCurve() must precede gluEndCurve()",
    b"missing or extra geometric data", b"can't draw piecewise linear trimming curves",
    b"missing or extra domain data", b"missing or extra domain data",
    b"gluEndTrim() must precede gluEndSurface()", b"gluBeginSurface() must precede gluEndSurface()",
    b"curve of improper type passed as trim curve", b"gluBeginSurface() must precede gluBeginTrim()",
    b"gluEndTrim() must follow gluBeginTrim()", b"gluBeginTrim() must precede gluEndTrim()",
    b"invalid or missing trim curve", b"gluBeginTrim() must precede gluPwlCurve()",
    b"piecewise linear trimming curve referenced twice",
    b"piecewise linear trimming curve and nurbs curve mixed", b"improper usage of trim data type",
    b"nurbs curve referenced twice", b"nurbs curve and piecewise linear trimming curve mixed",
    b"nurbs surface referenced twice", b"invalid property",
    b"gluEndSurface() must follow gluBeginSurface()", b"intersecting or misoriented trim curves",
    b"intersecting trim curves", b"UNUSED", b"unconnected trim curves", b"unknown knot error",
    b"negative vertex count encountered", b"negative byte-stride encounteed",
    b"unknown type descriptor", b"null control point reference",
    b"duplicate point on piecewise linear trimming curve",
]
for _i, _s in enumerate(_TESS_ERRORS):
    _ERROR_STRINGS[_enums.GLU_TESS_ERROR1 + _i] = _s
for _i, _s in enumerate(_NURBS_ERRORS):
    _ERROR_STRINGS[_enums.GLU_NURBS_ERROR1 + _i] = _s
del _i, _s


def gluErrorString(errCode):
    """bytes, as PyOpenGL returns; None for a code libGLU does not know."""
    return _ERROR_STRINGS.get(int(errCode))


# ---------------------------------------------------------------------------------------
# Quadric objects


class GLUquadric:
    """State of one quadric (quad.c's struct GLUquadric)."""

    __slots__ = ("normals", "textureCoords", "orientation", "drawStyle", "errorCallback")

    def __init__(self):
        self.normals = GLU_SMOOTH
        self.textureCoords = False
        self.orientation = GLU_OUTSIDE
        self.drawStyle = GLU_FILL
        self.errorCallback = None


GLUQuadric = GLUquadricObj = GLUquadric


def gluNewQuadric():
    return GLUquadric()


def gluDeleteQuadric(quad):
    pass  # nothing to free; kept for the API


def _quadric_error(quad, which):
    if quad.errorCallback is not None:
        quad.errorCallback(which)


def gluQuadricCallback(quad, which, callback):
    if which == GLU_ERROR:
        quad.errorCallback = callback
    else:
        _quadric_error(quad, GLU_INVALID_ENUM)


def gluQuadricNormals(quad, normals):
    if normals not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        _quadric_error(quad, GLU_INVALID_ENUM)
        return
    quad.normals = normals


def gluQuadricTexture(quad, textureCoords):
    quad.textureCoords = bool(textureCoords)


def gluQuadricOrientation(quad, orientation):
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        _quadric_error(quad, GLU_INVALID_ENUM)
        return
    quad.orientation = orientation


def gluQuadricDrawStyle(quad, drawStyle):
    if drawStyle not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        _quadric_error(quad, GLU_INVALID_ENUM)
        return
    quad.drawStyle = drawStyle


def _sincos_f32(angles):
    """Float32 angles (C: GLfloat angle), sin/cos in double, stored as float32."""
    s = [_f(_sin(float(a))) for a in angles]
    c = [_f(_cos(float(a))) for a in angles]
    return s, c


def gluCylinder(quad, base, top, height, slices, stacks):
    base, top, height = float(base), float(top), float(height)
    slices, stacks = int(slices), int(stacks)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        _quadric_error(quad, GLU_INVALID_VALUE)
        return
    deltaRadius = _f32(base - top)
    length = _f32(_math.sqrt(float(deltaRadius * deltaRadius) + height * height))
    if length == 0.0:
        _quadric_error(quad, GLU_INVALID_VALUE)
        return
    normals, orientation, style, tex = quad.normals, quad.orientation, quad.drawStyle, quad.textureCoords
    zNormal = float(deltaRadius / length)
    xyNormalRatio = _f32(height / float(length))
    xyr = float(xyNormalRatio) if orientation == GLU_OUTSIDE else -float(xyNormalRatio)

    angles = [_f32(2 * _PI * i / slices) for i in range(slices)]
    sinCache, cosCache = _sincos_f32(angles)
    sinCache2 = [_f(xyr * _sin(float(a))) for a in angles]
    cosCache2 = [_f(xyr * _cos(float(a))) for a in angles]
    angles3 = [_f32(2 * _PI * (i - 0.5) / slices) for i in range(slices)]
    sinCache3 = [_f(xyr * _sin(float(a))) for a in angles3]
    cosCache3 = [_f(xyr * _cos(float(a))) for a in angles3]
    for cache in (sinCache, cosCache, sinCache2, cosCache2, sinCache3, cosCache3):
        cache.append(cache[0])

    fslices, fstacks = _f32(slices), _f32(stacks)
    # texture s = 1 - i/slices, t = j/stacks, in float
    s_tex = [float(_f32(1) - _f32(i) / fslices) for i in range(slices + 1)]
    t_tex = [float(_f32(j) / fstacks) for j in range(stacks + 1)]
    # radius and z at ring j
    radius = [_f32(base - float(deltaRadius * (_f32(j) / fstacks))) for j in range(stacks + 1)]
    zs = [_f(j * height / stacks) for j in range(stacks + 1)]
    # float32 on both sides: numpy 1.x would promote a Python float operand to float64
    sinF = [_f32(v) for v in sinCache]
    cosF = [_f32(v) for v in cosCache]
    xs = [[float(r * s) for s in sinF] for r in radius]
    ys = [[float(r * c) for c in cosF] for r in radius]

    gl = _GL()
    glBegin, glEnd, glNormal3f = gl.glBegin, gl.glEnd, gl.glNormal3f
    glVertex3f, glTexCoord2f = gl.glVertex3f, gl.glTexCoord2f
    if normals == GLU_FLAT:
        nx, ny = sinCache3, cosCache3
    else:
        nx, ny = sinCache2, cosCache2
    use_normals = normals != GLU_NONE

    if style == GLU_FILL:
        outside = orientation == GLU_OUTSIDE
        for j in range(stacks):
            lo_x, lo_y, hi_x, hi_y = xs[j], ys[j], xs[j + 1], ys[j + 1]
            zLow, zHigh, tLow, tHigh = zs[j], zs[j + 1], t_tex[j], t_tex[j + 1]
            glBegin(_GL_QUAD_STRIP)
            for i in range(slices + 1):
                if use_normals:
                    glNormal3f(nx[i], ny[i], zNormal)
                if outside:
                    if tex:
                        glTexCoord2f(s_tex[i], tLow)
                    glVertex3f(lo_x[i], lo_y[i], zLow)
                    if tex:
                        glTexCoord2f(s_tex[i], tHigh)
                    glVertex3f(hi_x[i], hi_y[i], zHigh)
                else:
                    if tex:
                        glTexCoord2f(s_tex[i], tHigh)
                    glVertex3f(hi_x[i], hi_y[i], zHigh)
                    if tex:
                        glTexCoord2f(s_tex[i], tLow)
                    glVertex3f(lo_x[i], lo_y[i], zLow)
            glEnd()
    elif style == GLU_POINT:
        glBegin(_GL_POINTS)
        for i in range(slices):
            if use_normals:
                glNormal3f(sinCache2[i], cosCache2[i], zNormal)
            for j in range(stacks + 1):
                if tex:
                    glTexCoord2f(s_tex[i], t_tex[j])
                glVertex3f(xs[j][i], ys[j][i], zs[j])
        glEnd()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        # GLU_LINE draws the inner rings, then falls through to the silhouette code
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        rings += [0, stacks]
        for j in rings:
            glBegin(_GL_LINE_STRIP)
            for i in range(slices + 1):
                if use_normals:
                    glNormal3f(nx[i], ny[i], zNormal)
                if tex:
                    glTexCoord2f(s_tex[i], t_tex[j])
                glVertex3f(xs[j][i], ys[j][i], zs[j])
            glEnd()
        for i in range(slices):
            if use_normals:
                glNormal3f(sinCache2[i], cosCache2[i], 0.0)
            glBegin(_GL_LINE_STRIP)
            for j in range(stacks + 1):
                if tex:
                    glTexCoord2f(s_tex[i], t_tex[j])
                glVertex3f(xs[j][i], ys[j][i], zs[j])
            glEnd()


def gluDisk(quad, inner, outer, slices, loops):
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    inner, outer, start, sweep = float(inner), float(outer), float(start), float(sweep)
    slices, loops = int(slices), int(loops)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        _quadric_error(quad, GLU_INVALID_VALUE)
        return
    if sweep < -360.0:
        sweep = 360.0  # sic: libGLU maps a sweep below -360 to +360
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    slices2 = slices if sweep == 360.0 else slices + 1
    deltaRadius = _f32(outer - inner)
    angleOffset = float(_f32(start / 180.0 * _PI))
    angles = [_f32(angleOffset + ((_PI * sweep) / 180.0) * i / slices) for i in range(slices + 1)]
    sinCache, cosCache = _sincos_f32(angles)
    if sweep == 360.0:
        sinCache[slices] = sinCache[0]
        cosCache[slices] = cosCache[0]
    sinF = [_f32(v) for v in sinCache]
    cosF = [_f32(v) for v in cosCache]

    normals, orientation, style, tex = quad.normals, quad.orientation, quad.drawStyle, quad.textureCoords
    floops = _f32(loops)
    radius = [_f32(outer - float(deltaRadius * (_f32(j) / floops))) for j in range(loops + 1)]
    texr = [_f32(float(r) / outer / 2) for r in radius]
    xs = [[float(r * s) for s in sinF] for r in radius]
    ys = [[float(r * c) for c in cosF] for r in radius]
    # texture coordinates texLow * sin + 0.5 (float product, then one rounding of the sum)
    ts = [[float(t * s + _f32(0.5)) for s in sinF] for t in texr]
    tt = [[float(t * c + _f32(0.5)) for c in cosF] for t in texr]

    gl = _GL()
    glBegin, glEnd, glVertex3f, glTexCoord2f = gl.glBegin, gl.glEnd, gl.glVertex3f, gl.glTexCoord2f
    if normals in (GLU_FLAT, GLU_SMOOTH):
        gl.glNormal3f(0.0, 0.0, 1.0 if orientation == GLU_OUTSIDE else -1.0)

    if style == GLU_FILL:
        if inner == 0.0:
            finish = loops - 1
            glBegin(_GL_TRIANGLE_FAN)
            if tex:
                glTexCoord2f(0.5, 0.5)
            glVertex3f(0.0, 0.0, 0.0)
            j = loops - 1
            order = range(slices, -1, -1) if orientation == GLU_OUTSIDE else range(slices + 1)
            for i in order:
                if tex:
                    glTexCoord2f(ts[j][i], tt[j][i])
                glVertex3f(xs[j][i], ys[j][i], 0.0)
            glEnd()
        else:
            finish = loops
        outside = orientation == GLU_OUTSIDE
        for j in range(finish):
            lo, hi = j, j + 1
            glBegin(_GL_QUAD_STRIP)
            for i in range(slices + 1):
                first, second = (lo, hi) if outside else (hi, lo)
                if tex:
                    glTexCoord2f(ts[first][i], tt[first][i])
                glVertex3f(xs[first][i], ys[first][i], 0.0)
                if tex:
                    glTexCoord2f(ts[second][i], tt[second][i])
                glVertex3f(xs[second][i], ys[second][i], 0.0)
            glEnd()
    elif style == GLU_POINT:
        glBegin(_GL_POINTS)
        for i in range(slices2):
            for j in range(loops + 1):
                if tex:
                    glTexCoord2f(ts[j][i], tt[j][i])
                glVertex3f(xs[j][i], ys[j][i], 0.0)
        glEnd()
    elif style == GLU_LINE:
        if inner == outer:
            glBegin(_GL_LINE_STRIP)
            for i in range(slices + 1):
                if tex:
                    glTexCoord2f(float(sinF[i] / _f32(2) + _f32(0.5)), float(cosF[i] / _f32(2) + _f32(0.5)))
                # innerRadius is a double here: double product, rounded once by glVertex3f
                glVertex3f(_f(inner * float(sinF[i])), _f(inner * float(cosF[i])), 0.0)
            glEnd()
            return
        for j in range(loops + 1):
            glBegin(_GL_LINE_STRIP)
            for i in range(slices + 1):
                if tex:
                    glTexCoord2f(ts[j][i], tt[j][i])
                glVertex3f(xs[j][i], ys[j][i], 0.0)
            glEnd()
        for i in range(slices2):
            glBegin(_GL_LINE_STRIP)
            for j in range(loops + 1):
                if tex:
                    glTexCoord2f(ts[j][i], tt[j][i])
                glVertex3f(xs[j][i], ys[j][i], 0.0)
            glEnd()
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for i in (0, slices):
                glBegin(_GL_LINE_STRIP)
                for j in range(loops + 1):
                    if tex:
                        glTexCoord2f(ts[j][i], tt[j][i])
                    glVertex3f(xs[j][i], ys[j][i], 0.0)
                glEnd()
        for j in (0, loops):
            glBegin(_GL_LINE_STRIP)
            for i in range(slices + 1):
                if tex:
                    glTexCoord2f(ts[j][i], tt[j][i])
                glVertex3f(xs[j][i], ys[j][i], 0.0)
            glEnd()
            if inner == outer:
                break


def gluSphere(quad, radius, slices, stacks):
    radius = float(radius)
    slices, stacks = int(slices), int(stacks)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if stacks >= _CACHE_SIZE:
        stacks = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        _quadric_error(quad, GLU_INVALID_VALUE)
        return
    normals, orientation, style, tex = quad.normals, quad.orientation, quad.drawStyle, quad.textureCoords
    outside = orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0

    angles_a = [_f32(2 * _PI * i / slices) for i in range(slices)]
    sin1a, cos1a = _sincos_f32(angles_a)
    angles_b = [_f32(_PI * j / stacks) for j in range(stacks + 1)]
    sin2b = [_f(sign * _sin(float(a))) for a in angles_b]
    cos2b = [_f(sign * _cos(float(a))) for a in angles_b]
    sin1b = [_f(radius * _sin(float(a))) for a in angles_b]
    cos1b = [_f(radius * _cos(float(a))) for a in angles_b]
    sin1b[0] = 0.0  # "Make sure it comes to a point"
    sin1b[stacks] = 0.0
    angles_3a = [_f32(2 * _PI * (i - 0.5) / slices) for i in range(slices)]
    sin3a, cos3a = _sincos_f32(angles_3a)
    angles_3b = [_f32(_PI * (j - 0.5) / stacks) for j in range(stacks + 1)]
    sin3b = [_f(sign * _sin(float(a))) for a in angles_3b]
    cos3b = [_f(sign * _cos(float(a))) for a in angles_3b]
    for cache in (sin1a, cos1a, sin3a, cos3a):
        cache.append(cache[0])
    sin2a, cos2a = sin1a, cos1a

    F = _f32
    sin1aF, cos1aF = [F(v) for v in sin1a], [F(v) for v in cos1a]
    sin2aF, cos2aF = sin1aF, cos1aF
    sin3aF, cos3aF = [F(v) for v in sin3a], [F(v) for v in cos3a]
    fslices, fstacks = F(slices), F(stacks)
    s_tex = [float(F(1) - F(i) / fslices) for i in range(slices + 1)]
    t_tex = [float(F(1) - F(j) / fstacks) for j in range(stacks + 1)]

    def ring(j):
        # vertices of ring j: (sin1b[j]*sin1a[i], sin1b[j]*cos1a[i], cos1b[j]) in float
        s = F(sin1b[j])
        return [float(s * a) for a in sin1aF], [float(s * c) for c in cos1aF]

    def smooth_normals(st):
        s = F(st)
        return [float(a * s) for a in sin2aF], [float(c * s) for c in cos2aF]

    gl = _GL()
    glBegin, glEnd, glNormal3f = gl.glBegin, gl.glEnd, gl.glNormal3f
    glVertex3f, glTexCoord2f = gl.glVertex3f, gl.glTexCoord2f
    R = range(slices + 1)

    if style == GLU_FILL:
        if not tex:
            start, finish = 1, stacks - 1
            # Low end first (j == 0 iteration)
            vx, vy = ring(1)
            zHigh = cos1b[1]
            if normals == GLU_FLAT:
                st3, ct3 = sin3b[1], cos3b[1]
            elif normals == GLU_SMOOTH:
                st3, ct3 = sin2b[1], cos2b[1]
                glNormal3f(float(F(sin2a[0]) * F(sin2b[0])), float(F(cos2a[0]) * F(sin2b[0])), cos2b[0])
            if normals == GLU_SMOOTH:
                nx, ny = smooth_normals(st3)
            elif normals == GLU_FLAT:
                nx = [float(a * F(st3)) for a in sin3aF]
                ny = [float(c * F(st3)) for c in cos3aF]
            glBegin(_GL_TRIANGLE_FAN)
            glVertex3f(0.0, 0.0, radius)
            if outside:
                for i in range(slices, -1, -1):
                    if normals == GLU_SMOOTH:
                        glNormal3f(nx[i], ny[i], ct3)
                    elif normals == GLU_FLAT and i != slices:
                        glNormal3f(nx[i + 1], ny[i + 1], ct3)
                    glVertex3f(vx[i], vy[i], zHigh)
            else:
                for i in R:
                    if normals != GLU_NONE:
                        glNormal3f(nx[i], ny[i], ct3)
                    glVertex3f(vx[i], vy[i], zHigh)
            glEnd()

            # High end next (j == stacks-1 iteration)
            vx, vy = ring(stacks - 1)
            zHigh = cos1b[stacks - 1]
            if normals == GLU_FLAT:
                st3, ct3 = sin3b[stacks], cos3b[stacks]
            elif normals == GLU_SMOOTH:
                st3, ct3 = sin2b[stacks - 1], cos2b[stacks - 1]
                # libGLU indexes the slice cache with `stacks` here (uninitialised past slices)
                a_s = F(sin2a[stacks]) if stacks <= slices else F(0)
                a_c = F(cos2a[stacks]) if stacks <= slices else F(0)
                glNormal3f(float(a_s * F(sin2b[stacks])), float(a_c * F(sin2b[stacks])), cos2b[stacks])
            if normals == GLU_SMOOTH:
                nx, ny = smooth_normals(st3)
            elif normals == GLU_FLAT:
                nx = [float(a * F(st3)) for a in sin3aF]
                ny = [float(c * F(st3)) for c in cos3aF]
            glBegin(_GL_TRIANGLE_FAN)
            glVertex3f(0.0, 0.0, -radius)
            if outside:
                for i in R:
                    if normals != GLU_NONE:
                        glNormal3f(nx[i], ny[i], ct3)
                    glVertex3f(vx[i], vy[i], zHigh)
            else:
                for i in range(slices, -1, -1):
                    if normals == GLU_SMOOTH:
                        glNormal3f(nx[i], ny[i], ct3)
                    elif normals == GLU_FLAT and i != slices:
                        glNormal3f(nx[i + 1], ny[i + 1], ct3)
                    glVertex3f(vx[i], vy[i], zHigh)
            glEnd()
        else:
            start, finish = 0, stacks
        for j in range(start, finish):
            zLow, zHigh = cos1b[j], cos1b[j + 1]
            lx, ly = ring(j)
            hx, hy = ring(j + 1)
            tLow, tHigh = t_tex[j], t_tex[j + 1]
            if normals == GLU_FLAT:
                st4, ct4 = sin3b[j + 1], cos3b[j + 1]
                n4x = [float(a * F(st4)) for a in sin3aF]
                n4y = [float(c * F(st4)) for c in cos3aF]
            elif normals == GLU_SMOOTH:
                if outside:
                    st3, ct3, st4, ct4 = sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]
                else:
                    st3, ct3, st4, ct4 = sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]
                n3x, n3y = smooth_normals(st3)
                n4x, n4y = smooth_normals(st4)
            glBegin(_GL_QUAD_STRIP)
            for i in R:
                if normals == GLU_SMOOTH:
                    glNormal3f(n3x[i], n3y[i], ct3)
                if outside:
                    if tex:
                        glTexCoord2f(s_tex[i], tHigh)
                    glVertex3f(hx[i], hy[i], zHigh)
                else:
                    if tex:
                        glTexCoord2f(s_tex[i], tLow)
                    glVertex3f(lx[i], ly[i], zLow)
                if normals != GLU_NONE:
                    glNormal3f(n4x[i], n4y[i], ct4)
                if outside:
                    if tex:
                        glTexCoord2f(s_tex[i], tLow)
                    glVertex3f(lx[i], ly[i], zLow)
                else:
                    if tex:
                        glTexCoord2f(s_tex[i], tHigh)
                    glVertex3f(hx[i], hy[i], zHigh)
            glEnd()
    elif style == GLU_POINT:
        glBegin(_GL_POINTS)
        for j in range(stacks + 1):
            vx, vy = ring(j)
            z = cos1b[j]
            if normals != GLU_NONE:
                nx, ny = smooth_normals(sin2b[j])
            for i in range(slices):
                if normals != GLU_NONE:
                    glNormal3f(nx[i], ny[i], cos2b[j])
                if tex:
                    glTexCoord2f(s_tex[i], t_tex[j])
                glVertex3f(vx[i], vy[i], z)
        glEnd()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        for j in range(1, stacks):
            vx, vy = ring(j)
            z = cos1b[j]
            st2 = F(sin2b[j])
            if normals == GLU_FLAT:
                nx = [float(a * st2) for a in sin3aF]
                ny = [float(c * st2) for c in cos3aF]
            elif normals == GLU_SMOOTH:
                nx, ny = smooth_normals(st2)
            glBegin(_GL_LINE_STRIP)
            for i in R:
                if normals != GLU_NONE:
                    glNormal3f(nx[i], ny[i], cos2b[j])
                if tex:
                    glTexCoord2f(s_tex[i], t_tex[j])
                glVertex3f(vx[i], vy[i], z)
            glEnd()
        nb_s, nb_c = (sin3b, cos3b) if normals == GLU_FLAT else (sin2b, cos2b)
        for i in range(slices):
            s1, c1 = sin1aF[i], cos1aF[i]
            glBegin(_GL_LINE_STRIP)
            for j in range(stacks + 1):
                if normals != GLU_NONE:
                    glNormal3f(float(sin2aF[i] * F(nb_s[j])), float(cos2aF[i] * F(nb_s[j])), nb_c[j])
                if tex:
                    glTexCoord2f(s_tex[i], t_tex[j])
                glVertex3f(float(s1 * F(sin1b[j])), float(c1 * F(sin1b[j])), cos1b[j])
            glEnd()


# ---------------------------------------------------------------------------------------
# Mipmaps and image scaling: ported from libGLU's mipmap.c in glenv.mipmaps, which loads on
# the first call (a program that never builds mipmaps does not wait for it at start-up).
def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    from .. import mipmaps
    return mipmaps.gluBuild1DMipmaps(target, internalFormat, width, format, type, data)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    from .. import mipmaps
    return mipmaps.gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data)


def gluScaleImage(format, widthin, heightin, typein, datain, widthout, heightout, typeout, dataout=None):
    from .. import mipmaps
    return mipmaps.gluScaleImage(format, widthin, heightin, typein, datain, widthout, heightout, typeout, dataout)


for _name in ("gluBuild1DMipmaps", "gluBuild2DMipmaps", "gluScaleImage"):
    globals()[_name].__doc__ = f"libGLU's {_name} (glenv.mipmaps.{_name})."
del _name

# ---------------------------------------------------------------------------------------
# The polygon tessellator: ported from libGLU's libtess in glenv.glu.tess
from .tess import *  # noqa: E402,F401,F403

# ---------------------------------------------------------------------------------------
# PyOpenGL's GLU namespace also carries its error classes and libGLU's coordinate bound
from ..errors import GLUError as GLUerror, GLUTError, GLUTError as GLUTerror  # noqa: E402,F401
GLU_TESS_MAX_COORD = 1.0e150  # libGLU's glu.h

# NURBS (glenv.glu.nurbs), drawn through the same GL module as the quadrics
from . import nurbs as _nurbs  # noqa: E402
from .nurbs import *  # noqa: E402,F401,F403

_nurbs._gl_getter = _GL
