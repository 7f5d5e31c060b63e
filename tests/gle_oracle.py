"""Oracle run for tests/test_gle.py: real libgle (OpenGL.GLE) against glenv.gle's port, on Mesa.

Run as a script, in its own process (two GL libraries must not mix in one process):

    python tests/gle_oracle.py

Each case draws once with libgle and once with the port (glenv.gle.port._gl set to
PyOpenGL's OpenGL.GL), both on one Mesa EGL context, and the script prints one JSON object:
per case the GL feedback of both (window x/y/z, normals through GL_NORMAL_MAP texgen,
lit colours, texture coordinates) and the lit frames of both.
"""
import ctypes
import json
import os
import sys

os.environ["PYOPENGL_PLATFORM"] = "egl"
os.environ["EGL_PLATFORM"] = "surfaceless"

NO_ORACLE = 77  # no oracle on this machine (the test skips); anything else non-zero fails

import numpy as np  # noqa: E402

try:
    from OpenGL import GL
    from OpenGL.raw.GL.VERSION.GL_1_0 import glFeedbackBuffer as _raw_feedback_buffer
    from OpenGL.raw.GL.VERSION.GL_1_0 import glRenderMode as _raw_render_mode
except ImportError as exc:
    print(f"PyOpenGL unavailable: {exc}", file=sys.stderr)
    sys.exit(NO_ORACLE)
try:
    from OpenGL import GLE
    GLE.gleGetJoinStyle()
except Exception as exc:  # PyOpenGL raises NullFunctionError / ImportError without libgle
    print(f"libgle unavailable: {exc!r}", file=sys.stderr)
    sys.exit(NO_ORACLE)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from glenv import gle as PORT  # noqa: E402
from glenv.gle import port as _port  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import glu_shapes_oracle  # noqa: E402
from glu_shapes_oracle import egl_context, make_fbo, make_texture  # noqa: E402

W = H = 128
glu_shapes_oracle.W = glu_shapes_oracle.H = W  # its context and FBO helpers read these
FEEDBACK_SIZE = 1 << 22
_feedback_buf = np.zeros(FEEDBACK_SIZE, np.float32)


def reset_current_attributes():
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glTexCoord4f(0.0, 0.0, 0.0, 1.0)
    GL.glColor4f(0.8, 0.7, 0.3, 1.0)


def feedback(draw, normals):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-12, 12, -12, 12, -40, 40)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glRotatef(30.0, 1.0, 0.0, 0.0)
    GL.glRotatef(20.0, 0.0, 1.0, 0.0)
    GL.glViewport(0, 0, W, H)
    GL.glEnable(GL.GL_TEXTURE_2D)  # Mesa feeds back texcoords only for an enabled unit
    gens = (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R)
    for coord, gen in zip((GL.GL_S, GL.GL_T, GL.GL_R), gens):
        GL.glTexGeni(coord, GL.GL_TEXTURE_GEN_MODE, GL.GL_NORMAL_MAP)
        if normals:
            GL.glEnable(gen)
    _raw_feedback_buffer(FEEDBACK_SIZE, GL.GL_4D_COLOR_TEXTURE,
                         _feedback_buf.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
    _raw_render_mode(GL.GL_FEEDBACK)
    reset_current_attributes()
    draw()
    n = _raw_render_mode(GL.GL_RENDER)
    for gen in gens:
        GL.glDisable(gen)
    GL.glDisable(GL.GL_TEXTURE_2D)
    if n < 0:
        raise RuntimeError("feedback buffer overflow")
    return _feedback_buf[:n].copy()


def vertex_set(buf):
    """The distinct vertices (x, y, z, w, rgba, strq) of GL_POLYGON_TOKEN records in `buf`."""
    vertices, k = set(), 0
    while k < len(buf):
        if int(buf[k]) != GL.GL_POLYGON_TOKEN:
            raise RuntimeError(f"unexpected feedback token {buf[k]}")
        count = int(buf[k + 1])
        for v in range(count):
            start = k + 2 + 12 * v
            vertices.add(tuple(buf[start:start + 12].tolist()))
        k += 2 + 12 * count
    return vertices


def render_frame(draw, lit, textured):
    GL.glViewport(0, 0, W, H)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-9.0, 9.0, -9.0, 9.0, 50.0, 150.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -80.0)
    GL.glRotatef(40.0, 0.0, 1.0, 0.0)
    GL.glRotatef(30.0, 1.0, 0.0, 0.0)
    GL.glClearColor(0.1, 0.2, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    if lit:
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.4, 0.7, 1.0, 0.0))
        GL.glColorMaterial(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
    if textured:
        GL.glEnable(GL.GL_TEXTURE_2D)
    reset_current_attributes()
    draw()
    GL.glFinish()
    data = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    for cap in (GL.GL_LIGHTING, GL.GL_COLOR_MATERIAL, GL.GL_DEPTH_TEST, GL.GL_TEXTURE_2D):
        GL.glDisable(cap)
    return np.frombuffer(data, np.uint8).reshape(H, W, 4).copy()


def compare(case):
    name, style, call, args = case["name"], case["style"], case["call"], case["args"]
    lit, textured, tex_mode = case.get("lit", True), case.get("textured", False), case.get("texture")

    def draw_with(module):
        def draw():
            if lit:
                GL.glEnable(GL.GL_LIGHTING)  # GLE sends normals only while lighting is on
            module.gleSetJoinStyle(style)
            if "sides" in case:
                module.gleSetNumSides(case["sides"])
            module.gleTextureMode(tex_mode if tex_mode is not None else 0)
            getattr(module, call)(*args)
            module.gleTextureMode(0)
            module.gleSetNumSides(20)
            GL.glDisable(GL.GL_LIGHTING)
        return draw

    ref, port = draw_with(GLE), draw_with(PORT)
    result = {"name": name}
    a_ref = [feedback(ref, True), feedback(ref, False)]
    a_port = [feedback(port, True), feedback(port, False)]
    flat_ref, flat_port = np.concatenate(a_ref), np.concatenate(a_port)
    result["fb_len_ref"], result["fb_len_port"] = int(flat_ref.size), int(flat_port.size)
    same = flat_ref.shape == flat_port.shape
    result["fb_max_diff"] = float(np.max(np.abs(flat_ref - flat_port))) if same and flat_ref.size else None
    # tessellated polygons (end caps, cut-join caps) differ in their triangles, not their vertices
    result["vertex_sets_equal"] = all(vertex_set(r) == vertex_set(p) for r, p in zip(a_ref, a_port))
    result["vertices_ref"] = sum(len(vertex_set(r)) for r in a_ref)
    f_ref, f_port = render_frame(ref, lit, textured), render_frame(port, lit, textured)
    diff = np.abs(f_ref.astype(int) - f_port.astype(int)).max(axis=-1)
    background = np.all(f_ref == f_ref[0, 0], axis=-1)
    result.update(rms=float(np.sqrt(np.mean(diff.astype(float) ** 2))),
                  frame_off8=int(np.count_nonzero(diff > 8)), frame_pixels=W * H,
                  drawn=int(np.count_nonzero(~background)), gl_error=int(GL.glGetError()))
    return result


def cases():
    import re

    from gle_cases import CASES
    pattern = re.compile(os.environ.get("GLE_ORACLE_CASES", ""))  # a subset, by name
    return [case for case in CASES if pattern.search(case["name"])]


def main():
    try:
        egl_context()
        make_fbo()
    except Exception as exc:
        print(f"no EGL context: {exc}", file=sys.stderr)
        sys.exit(NO_ORACLE)
    make_texture()
    _port._gl = GL
    print(json.dumps({"cases": [compare(case) for case in cases()]}))


if __name__ == "__main__":
    main()
