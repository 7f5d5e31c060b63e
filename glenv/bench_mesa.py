"""The benchmark scene in PyOpenGL spelling, and a worker that times it on Mesa's compat pipeline.

`setup_scene(GL, GLU, spec, mesh, levels)` builds one bench cell's state and a display list
with nothing but GL 1.x calls, so the very same function runs on glenv (GL = glenv.gl) and on
Mesa's own fixed-function pipeline (GL = OpenGL.GL, in the worker process started by
`run_mesa`). `frame(GL, list)` is what a timed frame does on both: clear, call the list,
glFinish.

The worker (`python -m glenv.bench_mesa`, driven by MesaWorker over pickled messages on its
stdin / stdout) creates its EGL context with glenv.oracle's `_EglPbuffer` (REFERENCE.md §7) and never imports
moderngl. This module imports numpy only, so glenv.bench can import it freely.
"""
from __future__ import annotations

import os
import pickle
import statistics
import subprocess
import sys
import time

import numpy as np

__all__ = ["mesh", "setup_scene", "frame", "time_frames", "run_mesa", "MesaWorker", "MAPPING_TARGETS"]

MAPPING_TARGETS = {"sphere": "GL_TEXTURE_2D", "cube": "GL_TEXTURE_CUBE_MAP"}
CUBE_FACES = ("GL_TEXTURE_CUBE_MAP_POSITIVE_X", "GL_TEXTURE_CUBE_MAP_NEGATIVE_X",
              "GL_TEXTURE_CUBE_MAP_POSITIVE_Y", "GL_TEXTURE_CUBE_MAP_NEGATIVE_Y",
              "GL_TEXTURE_CUBE_MAP_POSITIVE_Z", "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z")
TORUS_MAJOR, TORUS_MINOR = 0.7, 0.3  # the same numbers as glenv.reference (kept import-light)


def mesh(obj, segments):
    """Float32 positions (N, 3), unit normals (N, 3) and uint32 triangle indices (M, 3).

    sphere: radius 1, `segments` slices around z × `segments` stacks (gluSphere's layout);
    torus: tube radius 0.3 around a ring of radius 0.7 in the xy plane (glutSolidTorus' layout),
    `segments` sides × `segments` rings. Triangles wind counter-clockwise seen from outside.
    teapot: glenv.shapes' glutSolidTeapot(0.6) triangles, upright (glenv.reference.teapot_mesh;
    its tessellation is fixed, `segments` is ignored).
    """
    if obj == "teapot":
        from glenv.reference import TEAPOT_SIZE, teapot_mesh

        return teapot_mesh(TEAPOT_SIZE)
    n = int(segments)
    if obj == "sphere":
        theta = np.linspace(0.0, np.pi, n + 1)  # from +z down to -z
        phi = np.linspace(0.0, 2 * np.pi, n + 1)
        st, ct = np.sin(theta)[:, None], np.cos(theta)[:, None]
        p = np.stack(np.broadcast_arrays(st * np.cos(phi), st * np.sin(phi), ct), axis=-1)
        normals = p
    elif obj == "torus":
        psi = np.linspace(0.0, 2 * np.pi, n + 1)[:, None]  # around the ring
        phi = np.linspace(0.0, 2 * np.pi, n + 1)[None, :]  # around the tube
        rad = TORUS_MAJOR + TORUS_MINOR * np.cos(phi)
        p = np.stack(np.broadcast_arrays(np.cos(psi) * rad, np.sin(psi) * rad, TORUS_MINOR * np.sin(phi)), axis=-1)
        normals = np.stack(np.broadcast_arrays(np.cos(psi) * np.cos(phi), np.sin(psi) * np.cos(phi),
                                               np.sin(phi)), axis=-1)
    else:
        raise ValueError(f"bench objects are sphere, torus and teapot, got {obj!r}")
    grid = np.arange((n + 1) * (n + 1)).reshape(n + 1, n + 1)
    a, b = grid[:-1, :-1].ravel(), grid[1:, :-1].ravel()
    c, d = grid[1:, 1:].ravel(), grid[:-1, 1:].ravel()
    tris = np.concatenate([np.stack([a, b, c], -1), np.stack([a, c, d], -1)])
    if obj == "sphere":  # drop the degenerate triangles at the poles
        pts = p.reshape(-1, 3)
        area = np.linalg.norm(np.cross(pts[tris[:, 1]] - pts[tris[:, 0]], pts[tris[:, 2]] - pts[tris[:, 0]]), axis=-1)
        tris = tris[area > 1e-12]
    else:  # the torus grid above winds clockwise seen from outside: flip
        tris = tris[:, ::-1]
    return (np.ascontiguousarray(p.reshape(-1, 3), np.float32),
            np.ascontiguousarray(normals.reshape(-1, 3), np.float32),
            np.ascontiguousarray(tris, np.uint32))


def _const(GL, name):
    return getattr(GL, name)


def setup_scene(GL, GLU, spec, mesh_arrays, levels):
    """State and a display list for one cell (spec: width, height, mapping, filter, camera,
    fragment). levels: uint8 (F, H, W, 4) mip levels from glenv.reference.texture_levels.
    Returns the display list name. Lat-long is not a GL texgen mode: it has no setup here."""
    c = lambda name: _const(GL, name)  # noqa: E731
    w, h = spec["width"], spec["height"]
    cam = spec["camera"]
    GL.glViewport(0, 0, w, h)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glMatrixMode(c("GL_PROJECTION"))
    GL.glLoadIdentity()
    GLU.gluPerspective(cam["fovy"], w / h, cam["near"], cam["far"])
    GL.glMatrixMode(c("GL_MODELVIEW"))
    GL.glLoadIdentity()
    GLU.gluLookAt(*cam["eye"], *cam["target"], *cam["up"])
    GL.glEnable(c("GL_DEPTH_TEST"))
    GL.glEnable(c("GL_NORMALIZE"))  # the per-fragment normal is renormalized; a no-op per vertex
    GL.glDisable(c("GL_LIGHTING"))
    mapping, filt = spec["mapping"], spec["filter"]
    target = c(MAPPING_TARGETS[mapping])
    name = GL.glGenTextures(1)
    GL.glBindTexture(target, name)
    GL.glPixelStorei(c("GL_UNPACK_ALIGNMENT"), 1)
    faces = [target] if mapping == "sphere" else [c(f) for f in CUBE_FACES]
    use = levels if filt == "trilinear" else levels[:1]
    for lv, data in enumerate(use):
        for f, face_target in enumerate(faces):
            img = np.ascontiguousarray(data[f])
            GL.glTexImage2D(face_target, lv, c("GL_RGBA8"), img.shape[1], img.shape[0], 0, c("GL_RGBA"),
                            c("GL_UNSIGNED_BYTE"), img)
    minf = {"nearest": "GL_NEAREST", "linear": "GL_LINEAR", "trilinear": "GL_LINEAR_MIPMAP_LINEAR"}[filt]
    magf = "GL_NEAREST" if filt == "nearest" else "GL_LINEAR"
    GL.glTexParameteri(target, c("GL_TEXTURE_MIN_FILTER"), c(minf))
    GL.glTexParameteri(target, c("GL_TEXTURE_MAG_FILTER"), c(magf))
    GL.glTexParameteri(target, c("GL_TEXTURE_WRAP_S"), c("GL_CLAMP_TO_EDGE"))
    GL.glTexParameteri(target, c("GL_TEXTURE_WRAP_T"), c("GL_CLAMP_TO_EDGE"))
    if mapping == "cube":
        GL.glTexParameteri(target, c("GL_TEXTURE_WRAP_R"), c("GL_CLAMP_TO_EDGE"))
    if filt == "trilinear":
        GL.glTexParameteri(target, c("GL_TEXTURE_MAX_LEVEL"), len(levels) - 1)
    GL.glTexEnvi(c("GL_TEXTURE_ENV"), c("GL_TEXTURE_ENV_MODE"), c("GL_REPLACE"))
    coords = ("S", "T") if mapping == "sphere" else ("S", "T", "R")
    mode = c("GL_SPHERE_MAP") if mapping == "sphere" else c("GL_REFLECTION_MAP")
    for coord in coords:
        GL.glTexGeni(c("GL_" + coord), c("GL_TEXTURE_GEN_MODE"), mode)
        GL.glEnable(c("GL_TEXTURE_GEN_" + coord))
    GL.glEnable(target)
    positions, normals, tris = mesh_arrays
    display_list = GL.glGenLists(1)
    GL.glNewList(display_list, c("GL_COMPILE"))
    GL.glEnableClientState(c("GL_VERTEX_ARRAY"))
    GL.glEnableClientState(c("GL_NORMAL_ARRAY"))
    GL.glVertexPointer(3, c("GL_FLOAT"), 0, positions)
    GL.glNormalPointer(c("GL_FLOAT"), 0, normals)
    GL.glDrawElements(c("GL_TRIANGLES"), tris.size, c("GL_UNSIGNED_INT"), tris)
    GL.glDisableClientState(c("GL_VERTEX_ARRAY"))
    GL.glDisableClientState(c("GL_NORMAL_ARRAY"))
    GL.glEndList()
    return display_list


def frame(GL, display_list):
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glCallList(display_list)
    GL.glFinish()


def time_frames(fn, warmup, runs):
    """Median, min and all times (seconds) of `runs` calls of fn after `warmup` untimed ones."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return {"median": statistics.median(times), "min": min(times), "times": times}


def _serve(requests, replies):
    """The worker loop: ("setup", spec) -> ok; ("time", runs) -> [seconds]; ("image",) -> frame;
    ("drop",); ("quit",). One cell is set up at a time, each in a fresh compat context."""
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    from OpenGL import GL, GLU

    from glenv.oracle import _EglPbuffer, _read_frame
    from glenv.reference import texture_levels

    egl = _EglPbuffer()
    current = None  # (context, spec, display list)

    def drop():
        nonlocal current
        if current is not None:
            egl.drop_context(current[0])
            current = None

    while True:
        try:
            message = pickle.load(requests)
        except EOFError:
            break
        kind = message[0]
        try:
            if kind == "setup":
                drop()
                spec = message[1]
                context = egl.fresh_context(spec["width"], spec["height"])
                current = (context, spec, None)
                arrays = mesh(spec["object"], spec["segments"])
                levels = texture_levels(spec["mapping"], spec["env_size"], spec["filter"] == "trilinear")
                lst = setup_scene(GL, GLU, spec, arrays, levels)
                current = (context, spec, lst)
                reply = {"renderer": GL.glGetString(GL.GL_RENDERER).decode(),
                         "version": GL.glGetString(GL.GL_VERSION).decode()}
            elif kind == "time":
                lst = current[2]
                reply = []
                for _ in range(message[1]):
                    t0, c0 = time.perf_counter(), time.process_time()
                    frame(GL, lst)
                    reply.append((time.perf_counter() - t0, time.process_time() - c0))
            elif kind == "image":
                spec = current[1]
                reply = _read_frame(GL, spec["width"], spec["height"])
            elif kind == "drop":
                drop()
                reply = None
            elif kind == "quit":
                drop()
                pickle.dump(("ok", None), replies)
                replies.flush()
                break
            else:
                raise ValueError(f"unknown request {kind!r}")
            out = ("ok", reply)
        except Exception as exc:  # reported to the parent, which raises it
            out = ("error", f"{type(exc).__name__}: {exc}")
        pickle.dump(out, replies)
        replies.flush()


class MesaWorker:
    """Mesa's compat pipeline in a child process, driven step by step so that its frames can be
    timed in rounds interleaved with glenv's (machine load then hits both alike).

        with MesaWorker() as mesa:
            mesa.setup(spec); times = mesa.time(5); image = mesa.image()
    """

    def __init__(self, timeout=120):
        env = dict(os.environ, PYOPENGL_PLATFORM="egl", EGL_PLATFORM="surfaceless")
        self.proc = subprocess.Popen([sys.executable, "-m", "glenv.bench_mesa"], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
        self.renderer = None

    def _call(self, *message):
        try:
            pickle.dump(message, self.proc.stdin)
            self.proc.stdin.flush()
            status, reply = pickle.load(self.proc.stdout)
        except (EOFError, BrokenPipeError, pickle.UnpicklingError) as exc:
            err = self.proc.stderr.read().decode(errors="replace") if self.proc.poll() is not None else ""
            raise RuntimeError(f"Mesa bench worker died ({exc}): {err.strip()[-2000:]}") from None
        if status != "ok":
            raise RuntimeError(f"Mesa bench worker: {reply}")
        return reply

    def setup(self, spec):
        info = self._call("setup", spec)
        self.renderer = f"{info['renderer']} / {info['version']}"
        return info

    def time(self, runs):
        """(wall seconds, process CPU seconds) of each of `runs` frames."""
        return self._call("time", int(runs))

    def image(self):
        return self._call("image")

    def close(self):
        if self.proc.poll() is None:
            try:
                self._call("quit")
            except RuntimeError:
                pass
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        for stream in (self.proc.stdin, self.proc.stdout, self.proc.stderr):
            stream.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def run_mesa(cells, warmup=3, runs=7):
    """Time cells (spec dicts with an 'id') on Mesa, not interleaved: {"renderer", "cells": {id: ...}}."""
    out = {"renderer": None, "cells": {}}
    with MesaWorker() as mesa:
        for spec in cells:
            mesa.setup(spec)
            mesa.time(warmup)
            times = [wall for wall, _ in mesa.time(runs)]
            out["cells"][spec["id"]] = {"timing": {"median": statistics.median(times), "min": min(times),
                                                   "times": times}, "image": mesa.image()}
            out["renderer"] = mesa.renderer
    return out


def main():
    # replies go over the original stdout; anything the GL stack prints goes to stderr
    replies = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)
    _serve(sys.stdin.buffer, replies)
    return 0


if __name__ == "__main__":
    sys.exit(main())
