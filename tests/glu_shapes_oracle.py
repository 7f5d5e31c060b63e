"""Oracle runs for tests/test_glu_shapes.py: real libGLU / freeglut against glenv's ports.

Run as a script, in its own process (two GL libraries must not mix in one process):

    python tests/glu_shapes_oracle.py glu    # EGL pbuffer (Mesa compat profile), libGLU
    python tests/glu_shapes_oracle.py glut   # needs $DISPLAY (Xvfb): freeglut window

Both draw each case once with the real library and once with the port (``_gl`` set to
PyOpenGL's OpenGL.GL), and print one JSON object: per case the GL feedback comparison
(exact: window x/y, z through a permuted modelview, normals through GL_NORMAL_MAP texgen,
texture coordinates) and the frame comparison (lit, textured render, read back).
"""
import ctypes
import json
import os
import sys

MODE = sys.argv[1] if len(sys.argv) > 1 else "glu"
if MODE == "glu":
    os.environ["PYOPENGL_PLATFORM"] = "egl"
    os.environ["EGL_PLATFORM"] = "surfaceless"
else:
    os.environ["PYOPENGL_PLATFORM"] = "glx"

# Exit status 77: no oracle on this machine (the test skips); anything else non-zero fails.
NO_ORACLE = 77

import numpy as np  # noqa: E402

try:
    from OpenGL import GL
    from OpenGL.raw.GL.VERSION.GL_1_0 import glFeedbackBuffer as _raw_feedback_buffer
    from OpenGL.raw.GL.VERSION.GL_1_0 import glRenderMode as _raw_render_mode
except ImportError as exc:
    print(f"PyOpenGL unavailable: {exc}", file=sys.stderr)
    sys.exit(NO_ORACLE)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

W = H = 96
FEEDBACK_SIZE = 1 << 21


def egl_context():
    import ctypes.util

    if ctypes.util.find_library("GLU") is None:
        raise RuntimeError("libGLU not found")
    from OpenGL import EGL

    dpy = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor)):
        raise RuntimeError("eglInitialize failed")
    attribs = (EGL.EGLint * 15)(
        EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
        EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8,
        EGL.EGL_DEPTH_SIZE, 24, EGL.EGL_STENCIL_SIZE, 8, EGL.EGL_NONE)
    config, count = EGL.EGLConfig(), EGL.EGLint()
    chosen = EGL.eglChooseConfig(dpy, attribs, ctypes.pointer(config), 1, ctypes.pointer(count))
    if not chosen or count.value < 1:
        raise RuntimeError("no EGL config with depth 24 / stencil 8")
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    surf_attribs = (EGL.EGLint * 5)(EGL.EGL_WIDTH, W, EGL.EGL_HEIGHT, H, EGL.EGL_NONE)
    surface = EGL.eglCreatePbufferSurface(dpy, config, surf_attribs)
    ctx = EGL.eglCreateContext(dpy, config, EGL.EGL_NO_CONTEXT, None)
    if not EGL.eglMakeCurrent(dpy, surface, surface, ctx):
        raise RuntimeError("eglMakeCurrent failed")
    return dpy, surface, ctx


def glut_window():
    from OpenGL import GLUT

    GLUT.glutInit([b"oracle"])
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH | GLUT.GLUT_SINGLE)
    GLUT.glutInitWindowSize(W, H)
    GLUT.glutCreateWindow(b"glenv-oracle")
    return GLUT


def make_fbo():
    # An FBO of our own: no dependence on window mapping or pbuffer formats.
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    color, depth = GL.glGenRenderbuffers(2)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, color)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, W, H)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, color)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH24_STENCIL8, W, H)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT, GL.GL_RENDERBUFFER, depth)
    status = GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER)
    if status != GL.GL_FRAMEBUFFER_COMPLETE:
        raise RuntimeError(f"FBO incomplete: {status:#x}")


def make_texture():
    # A texture whose colour varies with (s, t) everywhere, so wrong texcoords show.
    s = np.linspace(0, 1, 32)
    img = np.zeros((32, 32, 3), np.uint8)
    img[..., 0] = (255 * s[None, :]).astype(np.uint8)
    img[..., 1] = (255 * s[:, None]).astype(np.uint8)
    img[..., 2] = np.where((np.arange(32)[:, None] // 4 + np.arange(32)[None, :] // 4) % 2, 255, 60)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB8, 32, 32, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_REPEAT)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)


def reset_current_attributes():
    # Both runs of a case start from the same current normal / texcoord / colour.
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glTexCoord4f(0.0, 0.0, 0.0, 1.0)
    GL.glColor4f(1.0, 1.0, 1.0, 1.0)


_feedback_buf = np.zeros(FEEDBACK_SIZE, np.float32)


def feedback(draw, modelview):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadMatrixf(np.asarray(modelview, np.float32).T.copy())
    # Viewport scale 1, offset 0: window x/y are clip x/y exactly.
    GL.glViewport(-1, -1, 2, 2)
    _raw_feedback_buffer(FEEDBACK_SIZE, GL.GL_4D_COLOR_TEXTURE,
                         _feedback_buf.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
    _raw_render_mode(GL.GL_FEEDBACK)
    reset_current_attributes()
    draw()
    n = _raw_render_mode(GL.GL_RENDER)
    if n < 0:
        raise RuntimeError("feedback buffer overflow")
    return _feedback_buf[:n].copy()


# 1/4 keeps every shape inside the clip volume; powers of two keep the values exact.
_MV_XY = np.diag([0.25, 0.25, 0.25, 1.0])
_MV_Z = np.array([[0, 0, 0.25, 0], [0.25, 0, 0, 0], [0, 0.25, 0, 0], [0, 0, 0, 1]], dtype=np.float64)


def capture_geometry(draw):
    """Feedback of two passes: (x, y, normal as texgen'd s,t,r), then (z as x, texcoords)."""
    GL.glDisable(GL.GL_LIGHTING)
    # Mesa only generates (and feeds back) texcoords for a unit with a texture enabled
    GL.glEnable(GL.GL_TEXTURE_2D)
    for coord, gen in ((GL.GL_S, GL.GL_TEXTURE_GEN_S), (GL.GL_T, GL.GL_TEXTURE_GEN_T),
                       (GL.GL_R, GL.GL_TEXTURE_GEN_R)):
        GL.glTexGeni(coord, GL.GL_TEXTURE_GEN_MODE, GL.GL_NORMAL_MAP)
        GL.glEnable(gen)
    a = feedback(draw, _MV_XY)
    for gen in (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R):
        GL.glDisable(gen)
    b = feedback(draw, _MV_Z)
    GL.glDisable(GL.GL_TEXTURE_2D)
    return a, b


def render_frame(draw, textured):
    GL.glViewport(0, 0, W, H)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1.6, 1.6, -1.6, 1.6, -10, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glRotatef(-35.0, 1.0, 0.0, 0.0)
    GL.glRotatef(25.0, 0.0, 1.0, 0.0)
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)  # inside faces lit by their normals
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.4, 0.7, 1.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 20.0)
    GL.glPointSize(2.0)
    if textured:
        GL.glEnable(GL.GL_TEXTURE_2D)
    else:
        GL.glDisable(GL.GL_TEXTURE_2D)
    reset_current_attributes()
    draw()
    GL.glFinish()
    data = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glDisable(GL.GL_TEXTURE_2D)
    return np.frombuffer(data, np.uint8).reshape(H, W, 4).copy()


def compare(name, draw_ref, draw_port, textured):
    ref_a, ref_b = capture_geometry(draw_ref)
    port_a, port_b = capture_geometry(draw_port)
    ref = np.concatenate([ref_a, ref_b])
    port = np.concatenate([port_a, port_b])
    same_len = ref.shape == port.shape
    fb_equal = same_len and bool(np.array_equal(ref, port, equal_nan=True))
    fb_max = float(np.nanmax(np.abs(ref - port))) if same_len and ref.size else None
    fr_ref = render_frame(draw_ref, textured)
    fr_port = render_frame(draw_port, textured)
    diff = np.abs(fr_ref.astype(int) - fr_port.astype(int))
    background = np.all(fr_ref == fr_ref[0, 0], axis=-1)
    return {
        "name": name,
        "fb_len_ref": int(ref.size), "fb_len_port": int(port.size),
        "fb_equal": fb_equal, "fb_max_diff": fb_max,
        "frame_max_diff": int(diff.max()),
        "frame_diff_pixels": int(np.count_nonzero(diff.max(axis=-1) > 1)),
        "frame_pixels": W * H,
        "frame_drawn_pixels": int(np.count_nonzero(~background)),
        "gl_error": int(GL.glGetError()),
    }


def _ulp_up(x):
    return float(np.nextafter(np.float32(x), np.float32(np.inf)))


class Nudged:
    """OpenGL.GL with one entry point one float32 ulp off (the last argument, or the
    first element above 0.1 of a client array): the comparison must notice."""

    def __init__(self, what):
        self.what = what

    def __getattr__(self, name):
        real = getattr(GL, name)
        if name != self.what:
            return real
        if name.endswith("Pointer"):
            def pointer(*args):
                arr = np.array(args[-1], np.float32, copy=True)
                flat = arr.reshape(-1)
                k = int(np.flatnonzero(np.abs(flat) > 0.1)[0])  # a normal-range value
                flat[k] = _ulp_up(flat[k])
                self.keep = arr  # the GL reads it at draw time
                return real(*args[:-1], arr)
            return pointer

        def call(*args):
            return real(*args[:-1], _ulp_up(args[-1]))
        return call


# ---------------------------------------------------------------------------------------
# GLU


def glu_cases():
    from OpenGL import GLU

    styles = {"fill": GLU.GLU_FILL, "line": GLU.GLU_LINE, "sil": GLU.GLU_SILHOUETTE, "point": GLU.GLU_POINT}
    normals = {"smooth": GLU.GLU_SMOOTH, "flat": GLU.GLU_FLAT, "none": GLU.GLU_NONE}
    orients = {"out": GLU.GLU_OUTSIDE, "in": GLU.GLU_INSIDE}
    shapes = [
        ("sphere", "gluSphere", (1.2, 9, 6)),
        ("sphere_many_stacks", "gluSphere", (1.1, 5, 9)),
        ("cylinder", "gluCylinder", (0.8, 0.8, 1.4, 7, 3)),
        ("cone", "gluCylinder", (1.0, 0.3, 1.3, 8, 4)),
        ("cone_apex", "gluCylinder", (0.9, 0.0, 1.2, 6, 2)),
        ("disk", "gluDisk", (0.0, 1.3, 9, 3)),
        ("annulus", "gluDisk", (0.4, 1.3, 10, 2)),
        ("partial", "gluPartialDisk", (0.3, 1.2, 7, 3, 30.0, 250.0)),
        ("partial_neg", "gluPartialDisk", (0.0, 1.1, 6, 2, 200.0, -120.0)),
        ("circle", "gluPartialDisk", (1.0, 1.0, 12, 2, 10.0, 300.0)),
    ]
    cases = []
    for shape, func, args in shapes:
        for sname, style in styles.items():
            for nname, nrm in normals.items():
                # libGLU reads caches it never filled here (stack garbage): not comparable
                if func in ("gluSphere", "gluCylinder") and nrm == GLU.GLU_FLAT and style in (
                        GLU.GLU_POINT, GLU.GLU_SILHOUETTE):
                    continue
                # libGLU reads sinCache2a[stacks] past the filled slices: garbage normal
                if shape == "sphere_many_stacks" and nrm == GLU.GLU_SMOOTH and style == GLU.GLU_FILL:
                    continue
                for oname, orient in orients.items():
                    for tex in (False, True):
                        cases.append((f"{shape}-{sname}-{nname}-{oname}-{'tex' if tex else 'notex'}",
                                      func, args, style, nrm, orient, tex))
    # libGLU's argument clamps: slices/stacks above 239, a sweep below -360 (becomes +360)
    # (stacks > slices with smooth normals reads libGLU's unfilled cache: no normals there)
    extra = [
        ("clamped_sphere", "gluSphere", (1.0, 300, 5), GLU.GLU_SMOOTH),
        ("clamped_stacks", "gluSphere", (1.0, 3, 260), GLU.GLU_NONE),
        ("clamped_cylinder", "gluCylinder", (1.0, 0.5, 1.2, 260, 2), GLU.GLU_SMOOTH),
        ("clamped_disk", "gluDisk", (0.2, 1.2, 255, 1), GLU.GLU_SMOOTH),
        ("sweep_below_minus_360", "gluPartialDisk", (0.2, 1.2, 9, 2, 40.0, -400.0), GLU.GLU_SMOOTH),
    ]
    for shape, func, args, nrm in extra:
        for tex in (False, True):
            cases.append((f"{shape}-fill-n-out-{'tex' if tex else 'notex'}", func, args,
                          GLU.GLU_FILL, nrm, GLU.GLU_OUTSIDE, tex))
    return cases


READY = "ORACLE_CONTEXT_READY"


def _context_or_exit(make):
    try:
        made = make()
    except Exception as exc:  # any failure to get a context means "no oracle here"
        print(f"no GL context for the oracle: {type(exc).__name__}: {exc}", file=sys.stderr)
        sys.exit(NO_ORACLE)
    # freeglut exit()s on its own when it cannot make a window; the test tells the two
    # apart by this line: a failure after it is a real one.
    print(READY, file=sys.stderr, flush=True)
    return made


def run_glu():
    _context_or_exit(egl_context)
    make_fbo()
    make_texture()
    from OpenGL import GLU

    import glenv.glu as port

    port._gl = GL
    results = []
    for name, func, args, style, nrm, orient, tex in glu_cases():
        def setup(mod, q):
            mod.gluQuadricDrawStyle(q, style)
            mod.gluQuadricNormals(q, nrm)
            mod.gluQuadricOrientation(q, orient)
            mod.gluQuadricTexture(q, GL.GL_TRUE if tex else GL.GL_FALSE)
            return q

        q_ref = setup(GLU, GLU.gluNewQuadric())
        q_port = setup(port, port.gluNewQuadric())
        results.append(compare(name, lambda: getattr(GLU, func)(q_ref, *args),
                               lambda: getattr(port, func)(q_port, *args), tex))
        GLU.gluDeleteQuadric(q_ref)

    # Sensitivity: a port one float32 ulp off in a texcoord, a normal or a z must not pass.
    nudged = {}
    for what in ("glTexCoord2f", "glNormal3f", "glVertex3f"):
        q_ref = GLU.gluNewQuadric()
        GLU.gluQuadricTexture(q_ref, GL.GL_TRUE)
        q_port = port.gluNewQuadric()
        port.gluQuadricTexture(q_port, GL.GL_TRUE)
        port._gl = Nudged(what)
        nudged[what] = compare(f"nudged_{what}", lambda: GLU.gluSphere(q_ref, 1.0, 8, 5),
                               lambda: port.gluSphere(q_port, 1.0, 8, 5), True)
        port._gl = GL
        GLU.gluDeleteQuadric(q_ref)

    return {"cases": results, "nudged": nudged, "matrices": glu_matrices(GLU, port),
            "project": glu_project(GLU, port), "errors": glu_errors(port),
            "renderer": GL.glGetString(GL.GL_RENDERER).decode()}


def glu_matrices(GLU, port):
    calls = [
        ("perspective", "gluPerspective", (47.0, 1.37, 0.13, 93.0)),
        ("perspective_wide", "gluPerspective", (120.0, 0.5, 1e-3, 1e4)),
        ("ortho2d", "gluOrtho2D", (-3.0, 5.5, -1.25, 7.0)),
        ("lookat", "gluLookAt", (1.3, 2.1, 5.7, 0.2, -0.3, 0.1, 0.1, 1.0, 0.05)),
        ("lookat_down", "gluLookAt", (0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0)),
        ("pick", "gluPickMatrix", (37.5, 12.25, 5.0, 7.0, (0, 0, 96, 96))),
    ]
    out = {}
    GL.glMatrixMode(GL.GL_MODELVIEW)
    for name, func, args in calls:
        mats = []
        for mod in (GLU, port):
            GL.glLoadIdentity()
            GL.glRotatef(13.0, 0.3, 0.5, 0.8)  # a non-trivial starting matrix
            start = np.asarray(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), np.float32).reshape(16)
            getattr(mod, func)(*args)
            mats.append(np.asarray(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), np.float32).reshape(16))
        out[name] = {"equal": bool(np.array_equal(mats[0], mats[1])),
                     "max_diff": float(np.abs(mats[0] - mats[1]).max()),
                     "changed": bool(not np.array_equal(mats[0], start))}
    return out


def glu_project(GLU, port):
    model = np.array([[0.9, 0.1, -0.2, 0], [0.05, 1.1, 0.3, 0], [0.2, -0.3, 0.8, 0], [0.3, -0.4, -5.0, 1]])
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, 1.3, 0.5, 50.0)
    proj = np.asarray(GL.glGetDoublev(GL.GL_PROJECTION_MATRIX))
    view = (3, 5, 640, 480)
    ref = GLU.gluProject(0.3, -0.2, 0.7, model, proj, view)
    got = port.gluProject(0.3, -0.2, 0.7, model, proj, view)
    uref = GLU.gluUnProject(200.0, 150.0, 0.4, model, proj, view)
    ugot = port.gluUnProject(200.0, 150.0, 0.4, model, proj, view)
    u4ref = _libglu_unproject4((200.0, 150.0, 0.4, 0.7), model, proj, view, 0.1, 0.9)
    u4got = port.gluUnProject4(200.0, 150.0, 0.4, 0.7, model, proj, view, 0.1, 0.9)
    strings = [[GLU.gluGetString(name).decode(), port.gluGetString(name).decode()]
               for name in (GLU.GLU_VERSION, GLU.GLU_EXTENSIONS)]
    checks = [[int(GLU.gluCheckExtension(name, b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess ")),
               int(port.gluCheckExtension(name, b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "))]
              for name in (b"GLU_EXT_object_space_tess", b"GLU_EXT_nurbs", b"")]
    return {"project": [list(ref), list(got)], "unproject": [list(uref), list(ugot)],
            "unproject4": [list(u4ref), list(u4got)], "strings": strings, "checks": checks}


def _libglu_unproject4(window, model, proj, view, near, far):
    """libGLU's gluUnProject4 itself (PyOpenGL 3.1.10's wrapper of it passes too few arguments)."""
    lib = ctypes.CDLL("libGLU.so.1")
    d, d16 = ctypes.c_double, ctypes.c_double * 16
    out = [d() for _ in range(4)]
    ok = lib.gluUnProject4(*(d(v) for v in window), d16(*np.asarray(model, float).ravel()),
                           d16(*np.asarray(proj, float).ravel()), (ctypes.c_int * 4)(*view), d(near), d(far),
                           *(ctypes.byref(v) for v in out))
    assert ok, "libGLU's gluUnProject4 failed"
    return tuple(v.value for v in out)


def glu_errors(port):
    lib = ctypes.CDLL("libGLU.so.1")
    lib.gluErrorString.restype = ctypes.c_char_p
    codes = [0, 1, 0x500, 0x501, 0x502, 0x503, 0x504, 0x505, 0x506, 0x507, 0x8031,
             *range(100149, 100160), *range(100249, 100290), *range(100899, 100906)]
    mismatches = []
    for code in codes:
        ref, got = lib.gluErrorString(code), port.gluErrorString(code)
        if ref != got:
            mismatches.append([code, repr(ref), repr(got)])
    return {"checked": len(codes), "mismatches": mismatches}


# ---------------------------------------------------------------------------------------
# GLUT


def glut_cases():
    # (name, function, args); the teapot runs twice with different sizes to cover the cache
    return [
        ("solid_sphere", "glutSolidSphere", (1.1, 11, 7)),
        ("wire_sphere", "glutWireSphere", (1.1, 11, 7)),
        ("solid_sphere_2stacks", "glutSolidSphere", (0.9, 5, 2)),
        ("solid_cube", "glutSolidCube", (1.3,)),
        ("wire_cube", "glutWireCube", (1.3,)),
        ("solid_cube_unit", "glutSolidCube", (1.0,)),
        ("solid_torus", "glutSolidTorus", (0.3, 0.9, 9, 13)),
        ("wire_torus", "glutWireTorus", (0.3, 0.9, 9, 13)),
        ("solid_cone", "glutSolidCone", (0.9, 1.4, 10, 4)),
        ("wire_cone", "glutWireCone", (0.9, 1.4, 10, 4)),
        ("solid_cylinder", "glutSolidCylinder", (0.7, 1.3, 9, 3)),
        ("wire_cylinder", "glutWireCylinder", (0.7, 1.3, 9, 3)),
        ("solid_teapot", "glutSolidTeapot", (0.8,)),
        ("solid_teapot_rescaled", "glutSolidTeapot", (0.55,)),
        ("wire_teapot", "glutWireTeapot", (0.8,)),
        ("wire_teapot_rescaled", "glutWireTeapot", (0.6,)),
        ("solid_dodecahedron", "glutSolidDodecahedron", ()),
        ("wire_dodecahedron", "glutWireDodecahedron", ()),
        ("solid_octahedron", "glutSolidOctahedron", ()),
        ("wire_octahedron", "glutWireOctahedron", ()),
        ("solid_tetrahedron", "glutSolidTetrahedron", ()),
        ("wire_tetrahedron", "glutWireTetrahedron", ()),
        ("solid_icosahedron", "glutSolidIcosahedron", ()),
        ("wire_icosahedron", "glutWireIcosahedron", ()),
        ("solid_rhombic", "glutSolidRhombicDodecahedron", ()),
        ("wire_rhombic", "glutWireRhombicDodecahedron", ()),
        ("solid_sponge", "glutSolidSierpinskiSponge", (3, (0.1, -0.2, 0.05), 1.3)),
        ("wire_sponge", "glutWireSierpinskiSponge", (2, (0.0, 0.1, 0.0), 1.2)),
    ]


def run_glut():
    GLUT = _context_or_exit(glut_window)
    make_fbo()
    make_texture()
    import glenv.shapes as port

    port._gl = GL
    results = []
    for use_arrays in (True, False):
        port.USE_CLIENT_ARRAYS = use_arrays
        for name, func, args in glut_cases():
            res = compare(name, lambda: getattr(GLUT, func)(*args), lambda: getattr(port, func)(*args),
                          textured="teapot" in name)
            res["name"] = f"{name}-{'arrays' if use_arrays else 'immediate'}"
            results.append(res)
    nudged = {}
    for use_arrays, what in ((True, "glNormalPointer"), (True, "glVertexPointer"),
                             (True, "glTexCoordPointer"), (False, "glNormal3f")):
        port.USE_CLIENT_ARRAYS = use_arrays
        port._gl = Nudged(what)
        nudged[what] = compare(f"nudged_{what}", lambda: GLUT.glutSolidTeapot(0.8),
                               lambda: port.glutSolidTeapot(0.8), True)
        port._gl = GL
    # freeglut leaves its client arrays disabled; so must the port
    port.USE_CLIENT_ARRAYS = True
    port.glutSolidTeapot(0.8)
    state = [bool(GL.glIsEnabled(cap)) for cap in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY,
                                                    GL.GL_TEXTURE_COORD_ARRAY)]
    return {"cases": results, "client_state_after": state, "nudged": nudged,
            "renderer": GL.glGetString(GL.GL_RENDERER).decode()}


if __name__ == "__main__":
    out = run_glu() if MODE == "glu" else run_glut()
    print(json.dumps(out))
