"""`glenv bench`: what each setting costs and what it buys, measured on this machine.

A fixed grid — object × mapping (sphere, cube, latlong) × evaluation (vertex, fragment) ×
tessellation × environment-map size × filter × supersampling — and per cell the median frame
time (clear + draw + glFinish, after a warm-up), the error against glenv.reference on covered
pixels (RMS, max, PSNR in 8-bit levels), the programs compiled, triangles/s and pixels/s.
Baselines in the same run: Mesa's own compatibility pipeline on the same per-vertex GL scene
(PyOpenGL in a worker process, glenv.bench_mesa) and the float64 reference's own time.

    glenv bench --quick                      # under a minute: 512² sphere, six cells
    glenv bench --json out.json --plot out.png
    glenv bench --budget-rms 1.0             # the cheapest cell within 1 level RMS

Sphere and cube cells go through glenv.gl exactly as a PyOpenGL program would (the scene is
glenv.bench_mesa.setup_scene); lat-long is not a GL texgen mode, so it runs a small program
of its own (shaders/bench/latlong.*) on the glenv context, with the same mesh and camera.
"""
from __future__ import annotations

import argparse
import dataclasses
import datetime
import itertools
import json
import math
import os
import platform
import statistics
import sys
import time

import numpy as np

from . import bench_mesa as BM
from . import imagediff
from . import reference as R

__all__ = ["GRID", "QUICK_GRID", "Cell", "cells_of", "run_grid", "add_parser", "run", "main",
           "cheapest", "cost", "pareto", "plot", "format_table"]

TEAPOT_SEGMENTS = 8  # glenv.shapes' solid teapot: 8×8 per Bezier patch, whatever the grid says

GRID = {
    "object": ("sphere", "torus", "teapot"),
    "mapping": ("sphere", "cube", "latlong"),
    "eval": ("vertex", "fragment"),
    "segments": (16, 64),
    "env_size": (64, 512),
    "filter": ("nearest", "linear", "trilinear"),
    "ss": (1, 2),
}
QUICK_GRID = {
    "object": ("sphere",),
    "mapping": ("sphere", "cube", "latlong"),
    "eval": ("vertex", "fragment"),
    "segments": (64,),
    "env_size": (256,),
    "filter": ("linear",),
    "ss": (1,),
}
AXES = tuple(GRID)


@dataclasses.dataclass(frozen=True)
class Cell:
    object: str
    mapping: str
    eval: str
    segments: int
    env_size: int
    filter: str
    ss: int

    @property
    def id(self):
        return (f"{self.object}/{self.mapping}/{self.eval}/seg{self.segments}/env{self.env_size}/"
                f"{self.filter}/ss{self.ss}")

    @property
    def gl_cell(self):
        """Sphere and cube maps are GL texgen modes: the cells Mesa can run too."""
        return self.mapping in BM.MAPPING_TARGETS

    def scene(self, width, height):
        return R.Scene(self.object, self.mapping, width, height, self.env_size)

    def ref_key(self):  # the reference frame does not depend on evaluation or tessellation
        return (self.object, self.mapping, self.env_size, self.filter, self.ss)


def cells_of(grid):
    """The cells of a grid, in order; the teapot has one tessellation of its own (TEAPOT_SEGMENTS)."""
    cells, seen = [], set()
    for values in itertools.product(*(grid[a] for a in AXES)):
        cell = Cell(*values)
        if cell.object == "teapot":
            cell = dataclasses.replace(cell, segments=TEAPOT_SEGMENTS)
        if cell not in seen:
            seen.add(cell)
            cells.append(cell)
    return cells


def _spec(cell, width, height):
    return {"id": cell.id, "object": cell.object, "mapping": cell.mapping, "segments": cell.segments,
            "env_size": cell.env_size, "filter": cell.filter, "width": width * cell.ss,
            "height": height * cell.ss, "fragment": cell.eval == "fragment",
            "camera": dataclasses.asdict(R.Camera())}


def _downsample(image, ss):
    img = np.asarray(image, np.float64)
    if ss == 1:
        return img
    h, w = img.shape[0] // ss, img.shape[1] // ss
    return img.reshape(h, ss, w, ss, img.shape[2]).mean(axis=(1, 3))


def error_stats(frame, ref):
    """RMS / max / PSNR in levels over the RGB of pixels covered in both (frame: uint8 at ss×)."""
    ss = frame.shape[0] // ref.image.shape[0]
    img = _downsample(frame, ss)  # levels 0..255
    mask = ref.mask & (img[..., 3] >= 254.5)
    if not mask.any():
        return {"rms": math.nan, "max": math.nan, "psnr": math.nan, "covered": 0}
    a = img[mask][None, :, :3] / 255.0
    e = ref.image[mask][None, :, :3]
    stats = imagediff.compare(a, e)
    return {"rms": stats.rms, "max": stats.max_abs, "psnr": stats.psnr, "covered": int(mask.sum())}


# -- glenv side ----------------------------------------------------------------------------

def _require_texture_api(gl):
    missing = [name for name in ("glGenTextures", "glBindTexture", "glTexImage2D", "glTexParameteri",
                                 "glTexEnvi", "glTexGeni") if not hasattr(gl, name)]
    if missing:
        raise RuntimeError("glenv.gl lacks " + ", ".join(missing) + " (the texture API): GL cells cannot run")


_LATLONG_SOURCES = {}


def _latlong_source(name):
    if name not in _LATLONG_SOURCES:
        from .shadergen import shader_dir

        _LATLONG_SOURCES[name] = (shader_dir() / "bench" / name).read_text()
    return _LATLONG_SOURCES[name]


class GlenvCell:
    """One cell prepared on its own glenv context: `frame()` draws a timed frame."""

    def __init__(self, cell, width, height):
        import glenv

        self.cell = cell
        self.spec = _spec(cell, width, height)
        self.ctx = glenv.Context(self.spec["width"], self.spec["height"])
        try:
            if cell.gl_cell:
                self._setup_gl()
            else:
                self._setup_latlong()
        except Exception:
            self.close()
            raise

    def _setup_gl(self):
        import glenv.gl as gl
        import glenv.glu as glu
        from glenv.shadergen import GLENV_TEXGEN_HINT

        _require_texture_api(gl)
        cell = self.cell
        arrays = BM.mesh(cell.object, cell.segments)
        levels = R.texture_levels(cell.mapping, cell.env_size, cell.filter == "trilinear")
        lst = BM.setup_scene(gl, glu, self.spec, arrays, levels)
        gl.glHint(GLENV_TEXGEN_HINT, gl.GL_NICEST if cell.eval == "fragment" else gl.GL_FASTEST)
        self.triangles = len(arrays[2])
        self.frame = lambda: BM.frame(gl, lst)
        self.frame()  # compiles the program: counted in stats, not in the timing
        self.stats = dict(self.ctx.renderer.programs.stats)
        self._release = ()

    def _setup_latlong(self):
        import moderngl

        import glenv.gl as gl
        from . import enums as E

        cell, ctx = self.cell, self.ctx
        w, h = self.spec["width"], self.spec["height"]
        mgl = ctx.mgl
        head = "#version 330 core\n#define FRAGMENT_EVAL %d\n#define TRILINEAR %d\n" % (
            cell.eval == "fragment", cell.filter == "trilinear")
        prog = mgl.program(vertex_shader=head + _latlong_source("latlong.vert"),
                           fragment_shader=head + _latlong_source("latlong.frag"))
        cam = R.Camera()
        view = cam.view()
        prog["u_modelview"].write(np.ascontiguousarray(view.T, np.float32).tobytes())
        prog["u_projection"].write(np.ascontiguousarray(cam.projection(w / h).T, np.float32).tobytes())
        normal_matrix = np.linalg.inv(view[:3, :3]).T
        prog["u_normal_matrix"].write(np.ascontiguousarray(normal_matrix.T, np.float32).tobytes())
        levels = R.texture_levels("latlong", cell.env_size, cell.filter == "trilinear")
        base = levels[0][0]
        tex = mgl.texture((base.shape[1], base.shape[0]), 4, np.ascontiguousarray(base).tobytes())
        if cell.filter == "trilinear":
            tex.build_mipmaps(0, len(levels) - 1)  # allocates the chain; our levels overwrite it
            for k, lv in enumerate(levels[1:], start=1):
                tex.write(np.ascontiguousarray(lv[0]).tobytes(), level=k)
            tex.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
        else:
            f = moderngl.NEAREST if cell.filter == "nearest" else moderngl.LINEAR
            tex.filter = (f, f)
        tex.repeat_x, tex.repeat_y = True, False
        positions, normals, tris = BM.mesh(cell.object, cell.segments)
        vbo = mgl.buffer(np.concatenate([positions, normals], axis=1).astype(np.float32).tobytes())
        ibo = mgl.buffer(tris.astype(np.int32).tobytes())
        vao = mgl.vertex_array(prog, [(vbo, "3f 3f", "a_position", "a_normal")], index_buffer=ibo,
                               index_element_size=4)
        raw = ctx.raw
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)

        def frame():
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            # raw state behind the renderer's back: it re-applies everything on its next draw
            raw.glViewport(0, 0, w, h)
            raw.glEnable(E.GL_DEPTH_TEST)
            raw.glDepthFunc(E.GL_LESS)
            tex.use(0)
            vao.render(moderngl.TRIANGLES)
            ctx.renderer.invalidate()
            gl.glFinish()

        self.frame = frame
        self.triangles = len(tris)
        self.stats = {"programs": 1, "compiled": 1, "hits": 0}
        self._release = (vao, vbo, ibo, tex, prog)

    def activate(self):
        self.ctx.make_current()

    def image(self):
        self.activate()
        return self.ctx.read_pixels()

    def close(self):
        for obj in getattr(self, "_release", ()):
            obj.release()
        self._release = ()
        if not self.ctx.closed:
            self.ctx.close()


class MesaCell:
    """The same GL cell on Mesa's compat pipeline (a shared MesaWorker)."""

    def __init__(self, worker, cell, width, height):
        self.worker, self.cell = worker, cell
        self.spec = _spec(cell, width, height)
        self.worker.setup(self.spec)

    def activate(self):
        pass

    def time(self, runs):
        return self.worker.time(runs)

    def image(self):
        return self.worker.image()

    def close(self):
        pass


def _time_glenv(member, runs):
    times = []
    for _ in range(runs):
        t0, c0 = time.perf_counter(), time.process_time()
        member.frame()
        times.append((time.perf_counter() - t0, time.process_time() - c0))
    return times


def time_interleaved(members, warmup, runs, per_round=2):
    """Frame times per member, in rounds that cycle through the members, so a change in the
    machine's load falls on all of them alike. Each round starts with one untimed frame
    (the switch of context); `runs` timed frames per member in all. Wall time and the process's
    CPU time (llvmpipe rasterizes on threads of the same process, so CPU time counts all the
    work and is far less sensitive to other processes on a shared machine)."""
    times = [[] for _ in members]

    def timer(m):
        return m.time if isinstance(m, MesaCell) else (lambda n: _time_glenv(m, n))

    for m in members:
        m.activate()
        timer(m)(warmup)
    while min(len(t) for t in times) < runs:
        for m, t in zip(members, times):
            if len(t) < runs:
                m.activate()
                timer(m)(1)
                t.extend(timer(m)(min(per_round, runs - len(t))))
    out = []
    for t in times:
        wall, cpu = [w for w, _ in t], [c for _, c in t]
        out.append({"median": statistics.median(wall), "min": min(wall), "times": wall,
                    "cpu_median": statistics.median(cpu), "cpu_min": min(cpu)})
    return out


def render_cell(cell, width, height, warmup=2, runs=7):
    """(timing, frame uint8 (H·ss, W·ss, 4), program stats, triangles) of one cell on glenv."""
    member = GlenvCell(cell, width, height)
    try:
        timing = time_interleaved([member], warmup, runs)[0]
        return timing, member.image(), member.stats, member.triangles
    finally:
        member.close()


# -- the grid ------------------------------------------------------------------------------

class Progress:
    """A one-line progress bar on stderr (nothing when quiet)."""

    def __init__(self, total, quiet=False, stream=sys.stderr):
        self.total, self.done, self.quiet, self.stream = total, 0, quiet, stream
        self.start = time.perf_counter()

    def step(self, label):
        self.done += 1
        if self.quiet:
            return
        width = 30
        filled = int(width * self.done / max(self.total, 1))
        elapsed = time.perf_counter() - self.start
        self.stream.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} "
                          f"{elapsed:5.1f}s {label[:48]:<48}")
        self.stream.flush()

    def close(self):
        if not self.quiet:
            self.stream.write("\n")
            self.stream.flush()


def machine_description(renderer=None):
    cpus = os.cpu_count()
    return {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "platform": platform.platform(), "python": platform.python_version(), "cpus": cpus,
            "processor": platform.processor() or platform.machine(), "renderer": renderer}


def _gl_strings():
    import glenv

    ctx = glenv.Context(8, 8)
    try:
        info = ctx.mgl.info
        return f"{info.get('GL_RENDERER')} / {info.get('GL_VERSION')}"
    finally:
        ctx.close()


def _group_key(cell):
    return dataclasses.replace(cell, eval="-")


def run_grid(cells, width=512, height=512, warmup=2, runs=7, mesa=True, quiet=False):
    """Measure every cell; returns {"meta": ..., "cells": [row dicts], "errors": [...]}.

    Cells that differ only in evaluation are timed together, interleaved with each other and
    (for per-vertex GL cells) with Mesa's compat pipeline running the same scene.
    """
    refs, rows, errors = {}, [], []
    groups = {}
    for cell in cells:
        groups.setdefault(_group_key(cell), []).append(cell)
    progress = Progress(len(cells) + len(set(c.ref_key() for c in cells)), quiet)
    worker = None
    mesa_renderer = None
    if mesa and any(c.gl_cell and c.eval == "vertex" for c in cells):
        try:
            worker = BM.MesaWorker()
        except Exception as exc:
            errors.append(f"Mesa baseline: {exc}")
    try:
        for group in groups.values():
            key = group[0].ref_key()
            if key not in refs:
                refs[key] = R.render(group[0].scene(width, height), group[0].filter, group[0].ss)
                progress.step("reference " + "/".join(map(str, key)))
            ref = refs[key]
            members, ok = [], []
            for cell in group:
                try:
                    members.append(GlenvCell(cell, width, height))
                    ok.append(cell)
                except Exception as exc:
                    errors.append(f"{cell.id}: {type(exc).__name__}: {exc}")
                    progress.step(cell.id + " FAILED")
            vertex = next((c for c in ok if c.eval == "vertex" and c.gl_cell), None)
            mesa_member = None
            if worker is not None and vertex is not None:
                try:
                    mesa_member = MesaCell(worker, vertex, width, height)
                    mesa_renderer = worker.renderer
                except Exception as exc:
                    errors.append(f"Mesa {vertex.id}: {exc}")
            try:
                timed = members + ([mesa_member] if mesa_member else [])
                timings = time_interleaved(timed, warmup, runs) if timed else []
                mesa_timing = timings[-1] if mesa_member else None
                mesa_image = mesa_member.image() if mesa_member else None
                group_rows = {}
                for cell, member, timing in zip(ok, members, timings):
                    frame = member.image()
                    row = _row(cell, member, timing, frame, ref, width, height)
                    if mesa_member is not None and cell is vertex:
                        row["mesa_ms"] = mesa_timing["median"] * 1e3
                        row["x_mesa"] = timing["median"] / mesa_timing["median"]
                        row["x_mesa_min"] = timing["min"] / mesa_timing["min"]
                        row["mesa_cpu_ms"] = mesa_timing["cpu_median"] * 1e3
                        row["x_mesa_cpu"] = timing["cpu_median"] / mesa_timing["cpu_median"]
                        row["mesa_rms"] = error_stats(mesa_image, ref)["rms"]
                        diff = imagediff.compare(frame[..., :3], mesa_image[..., :3])
                        row["vs_mesa_rms"], row["vs_mesa_max"] = diff.rms, diff.max_abs
                    group_rows[cell.eval] = row
                    rows.append(row)
                    progress.step(cell.id)
                if "vertex" in group_rows and "fragment" in group_rows:
                    f, v = group_rows["fragment"], group_rows["vertex"]
                    f["x_vertex"] = f["ms"] / v["ms"]
                    f["x_vertex_min"] = f["ms_min"] / v["ms_min"]
                    f["x_vertex_cpu"] = f["cpu_ms"] / v["cpu_ms"]
            finally:
                for m in members:
                    m.close()
    finally:
        if worker is not None:
            worker.close()
        progress.close()
    meta = machine_description(_safe(_gl_strings))
    meta.update(mesa_renderer=mesa_renderer, width=width, height=height, warmup=warmup, runs=runs)
    return {"meta": meta, "cells": rows, "errors": errors}


def _row(cell, member, timing, frame, ref, width, height):
    row = dataclasses.asdict(cell)
    row["id"] = cell.id
    row["width"], row["height"] = width, height
    t = timing["median"]
    row.update(ms=t * 1e3, ms_min=timing["min"] * 1e3, cpu_ms=timing["cpu_median"] * 1e3, triangles=member.triangles,
               programs=member.stats["compiled"], mtri_s=member.triangles / t / 1e6,
               mpix_s=width * height * cell.ss ** 2 / t / 1e6, ref_seconds=ref.seconds, ref_x=ref.seconds / t)
    row.update(error_stats(frame, ref))
    return row


def _safe(fn):
    try:
        return fn()
    except Exception as exc:
        return f"unknown ({exc})"


# -- reporting -----------------------------------------------------------------------------

def _fmt(v, spec):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float) and math.isinf(v):
        return "inf"
    return format(v, spec)


COLUMNS = (
    ("object", "object", "s"), ("mapping", "map", "s"), ("eval", "eval", "s"), ("segments", "seg", "d"),
    ("env_size", "env", "d"), ("filter", "filter", "s"), ("ss", "ss", "d"), ("ms", "ms", ".2f"),
    ("cpu_ms", "cpu ms", ".2f"), ("x_mesa", "×Mesa", ".2f"), ("x_mesa_cpu", "×Mesa cpu", ".2f"),
    ("x_vertex", "×vert", ".2f"), ("x_vertex_cpu", "×vert cpu", ".2f"), ("rms", "RMS", ".3f"),
    ("max", "max", ".1f"), ("psnr", "PSNR", ".1f"), ("mesa_rms", "MesaRMS", ".3f"), ("programs", "progs", "d"),
    ("mtri_s", "Mtri/s", ".2f"), ("mpix_s", "Mpix/s", ".1f"), ("ref_x", "ref×", ".0f"),
)


def format_table(rows, markdown=False):
    head = [c[1] for c in COLUMNS]
    body = [[_fmt(r.get(k), f) for k, _, f in COLUMNS] for r in rows]
    if markdown:
        lines = ["| " + " | ".join(head) + " |", "|" + "|".join("---" for _ in head) + "|"]
        lines += ["| " + " | ".join(b) + " |" for b in body]
        return "\n".join(lines)
    widths = [max(len(h), *(len(b[i]) for b in body)) if body else len(h) for i, h in enumerate(head)]
    lines = ["  ".join(h.rjust(w) for h, w in zip(head, widths))]
    lines += ["  ".join(v.rjust(w) for v, w in zip(b, widths)) for b in body]
    return "\n".join(lines)


def cost(row):
    """The time a cell costs, in ms: its median process CPU time per frame where measured (steady
    on a shared machine; it counts llvmpipe's threads on every core), else the median wall time."""
    return row.get("cpu_ms", row["ms"])


def cheapest(rows, budget_rms, **match):
    """The cheapest row (see `cost`) with RMS ≤ budget (and the given axis values), or None."""
    ok = [r for r in rows if not math.isnan(r.get("rms", math.nan)) and r["rms"] <= budget_rms
          and all(r.get(k) == v for k, v in match.items())]
    return min(ok, key=cost) if ok else None


def pareto(rows):
    """Rows not beaten on both cost and RMS by another row, cheapest first."""
    pts = sorted((r for r in rows if not math.isnan(r.get("rms", math.nan))), key=lambda r: (cost(r), r["rms"]))
    front, best = [], math.inf
    for r in pts:
        if r["rms"] < best:
            front.append(r)
            best = r["rms"]
    return front


SERIES_COLORS = {("sphere", "vertex"): (31, 119, 180), ("sphere", "fragment"): (174, 199, 232),
                 ("cube", "vertex"): (214, 39, 40), ("cube", "fragment"): (255, 152, 150),
                 ("latlong", "vertex"): (44, 160, 44), ("latlong", "fragment"): (152, 223, 138)}


def _log_ticks(lo, hi):
    ticks = []
    for dec in range(math.floor(lo) - 1, math.ceil(hi) + 1):
        for m in (1, 2, 5):
            v = math.log10(m) + dec
            if lo <= v <= hi:
                ticks.append((v, f"{m * 10 ** dec:g}"))
    return ticks


def plot(rows, path, title="glenv bench: time per frame vs error against glenv.reference"):
    """The Pareto chart (log cost × log RMS; cost: median CPU ms per frame, see `cost`), one panel
    per object, one series per mapping × evaluation, each with its Pareto front; drawn with
    Pillow (no matplotlib)."""
    from PIL import Image, ImageDraw, ImageFont

    pts = [r for r in rows if r.get("rms") is not None and not math.isnan(r["rms"]) and cost(r) > 0]
    objects = [o for o in GRID["object"] if any(r["object"] == o for r in pts)] or ["-"]
    pw, ph, left, gap, legend, top, bottom = 520, 520, 70, 40, 200, 60, 60
    W = left + len(objects) * pw + (len(objects) - 1) * gap + legend
    H = top + ph + bottom
    img = Image.new("RGB", (W, H), "white")
    d = ImageDraw.Draw(img)
    font = ImageFont.load_default()
    d.text((left, 12), title, fill="black", font=font)
    if not pts:
        d.text((left, top), "no cells with an error figure", fill="black", font=font)
        img.save(path)
        return path
    ylog = [math.log10(max(r["rms"], 1e-2)) for r in pts]
    xlog = [math.log10(cost(r)) for r in pts]
    x0, x1 = math.floor(min(xlog) * 4) / 4, math.ceil(max(xlog) * 4) / 4 + 1e-9
    y0, y1 = math.floor(min(ylog) * 4) / 4, math.ceil(max(ylog) * 4) / 4 + 1e-9
    x1, y1 = max(x1, x0 + 0.25), max(y1, y0 + 0.5)
    for k, obj in enumerate(objects):
        ox = left + k * (pw + gap)

        def px(x, y, ox=ox):
            return ox + (x - x0) / (x1 - x0) * pw, top + ph - (y - y0) / (y1 - y0) * ph

        for v, label in _log_ticks(x0, x1):
            X, _ = px(v, y0)
            d.line([X, top, X, top + ph], fill=(228, 228, 228))
            d.text((X - 6, top + ph + 6), label, fill="black", font=font)
        for v, label in _log_ticks(y0, y1):
            _, Y = px(x0, v)
            d.line([ox, Y, ox + pw, Y], fill=(228, 228, 228))
            if k == 0:
                d.text((ox - 32, Y - 6), label, fill="black", font=font)
        if y0 <= 0 <= y1:  # the 1-level budget line
            _, Y = px(x0, 0)
            d.line([ox, Y, ox + pw, Y], fill=(110, 110, 110))
            d.text((ox + pw - 75, Y - 14), "RMS 1 level", fill=(90, 90, 90), font=font)
        d.rectangle([ox, top, ox + pw, top + ph], outline="black")
        d.text((ox + pw // 2 - 20, top - 16), f"{obj}", fill="black", font=font)
        d.text((ox + pw // 2 - 80, top + ph + 24), "CPU time per frame (ms, log)", fill="black", font=font)
        for (mapping, ev), color in SERIES_COLORS.items():
            series = [r for r in pts if r["object"] == obj and r["mapping"] == mapping and r["eval"] == ev]
            for r in series:
                X, Y = px(math.log10(cost(r)), math.log10(max(r["rms"], 1e-2)))
                if ev == "vertex":
                    d.ellipse([X - 3, Y - 3, X + 3, Y + 3], fill=color, outline=color)
                else:
                    d.rectangle([X - 3, Y - 3, X + 3, Y + 3], outline=color, width=2)
            front = [px(math.log10(cost(r)), math.log10(max(r["rms"], 1e-2))) for r in pareto(series)]
            stairs = []
            for a, b in zip(front, front[1:]):  # a staircase: the best error so far holds until the next cell
                stairs += [a, (b[0], a[1])]
            stairs += front[-1:]
            if len(stairs) > 1:
                d.line(stairs, fill=color, width=2)
    d.text((4, top - 16), "RMS error vs reference (levels, log)", fill="black", font=font)
    lx, ly = W - legend + 15, top
    for (mapping, ev), color in SERIES_COLORS.items():
        d.rectangle([lx, ly + 3, lx + 12, ly + 13], fill=color)
        d.text((lx + 18, ly + 2), f"{mapping} map, per {ev}", fill="black", font=font)
        ly += 20
    for line in ("lines: Pareto fronts", "dots: per vertex", "squares: per fragment"):
        ly += 16
        d.text((lx, ly), line, fill=(90, 90, 90), font=font)
    from .atomic import atomic_output

    with atomic_output(path) as tmp:
        img.save(tmp, format="PNG")
    return path


def summary(result):
    """The key claims as lines of text (per-fragment accuracy; timing parity with Mesa)."""
    rows = result["cells"]
    lines = []
    for mapping in ("sphere", "cube", "latlong"):
        sel = [r for r in rows if r["mapping"] == mapping and r["object"] == "sphere" and r["segments"] == 64
               and r["ss"] == 1 and r["filter"] == "linear"]
        for r in sel:
            if r["eval"] == "fragment":
                v = next((x for x in sel if x["eval"] == "vertex" and x["env_size"] == r["env_size"]), None)
                lines.append(f"{mapping} map, 64x64 sphere, env {r['env_size']}, linear: per-fragment RMS "
                             f"{r['rms']:.3f} (max {r['max']:.1f}), per-vertex RMS "
                             f"{_fmt(v and v['rms'], '.3f')} (max {_fmt(v and v['max'], '.1f')})")
    for key, what in (("x_mesa", "glenv per-vertex / Mesa compat"), ("x_vertex", "per-fragment / per-vertex")):
        med = [r[key] for r in rows if key in r]
        mins = [r[key + "_min"] for r in rows if key + "_min" in r]
        cpus = [r[key + "_cpu"] for r in rows if key + "_cpu" in r]
        if med:
            lines.append(f"{what} over {len(med)} cells: wall time (ratio of medians) median {np.median(med):.2f}x, "
                         f"worst {max(med):.2f}x; best frames {np.median(mins):.2f}x; CPU time "
                         f"{np.median(cpus):.2f}x (worst {max(cpus):.2f}x)")
    return lines


# -- command line ---------------------------------------------------------------------------

def _configure(p):
    p.add_argument("--quick", action="store_true", help="six cells at 512² (under a minute)")
    p.add_argument("--json", metavar="PATH", help="write every figure as JSON ('-' for stdout)")
    p.add_argument("--plot", metavar="PNG", help="write the Pareto chart (time vs RMS)")
    p.add_argument("--markdown", metavar="PATH", help="write the table as Markdown")
    p.add_argument("--budget-rms", type=float, metavar="LEVELS",
                   help="print the cheapest cell whose RMS error is within LEVELS")
    p.add_argument("--size", type=int, default=512, help="frame width and height (default 512)")
    p.add_argument("--runs", type=int, default=None, help="timed frames per cell (default 9, quick 15)")
    p.add_argument("--warmup", type=int, default=2, help="untimed frames first (default 2)")
    p.add_argument("--no-mesa", action="store_true", help="skip Mesa's compat-pipeline baseline")
    for axis in AXES:
        p.add_argument("--" + axis.replace("_", "-"), dest="only_" + axis, metavar="LIST",
                       help=f"comma-separated subset of {axis} (grid: {','.join(map(str, GRID[axis]))})")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


def add_parser(subparsers):
    p = subparsers.add_parser("bench", help="speed vs accuracy grid (glenv.bench)", description=__doc__,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    _configure(p)
    p.set_defaults(handler=run)
    return p


def grid_of(args):
    grid = dict(QUICK_GRID if args.quick else GRID)
    for axis in AXES:
        value = getattr(args, "only_" + axis, None)
        if value:
            kind = type(GRID[axis][0])
            grid[axis] = tuple(kind(v) for v in value.split(","))
    return grid


def run(args):
    grid = grid_of(args)
    cells = cells_of(grid)
    runs = args.runs or (15 if args.quick else 9)
    start = time.perf_counter()
    result = run_grid(cells, args.size, args.size, args.warmup, runs, mesa=not args.no_mesa, quiet=args.quiet)
    result["meta"]["seconds"] = time.perf_counter() - start
    result["meta"]["grid"] = {k: list(v) for k, v in grid.items()}
    rows = result["cells"]
    out = sys.stdout
    if args.json != "-":
        meta = result["meta"]
        print(f"glenv bench, {meta['date']}, {meta['cpus']} CPUs, {meta['renderer']}; "
              f"{meta['width']}x{meta['height']}, median of {runs} frames after {args.warmup}", file=out)
        print(format_table(rows), file=out)
        for line in summary(result):
            print(line, file=out)
        for e in result["errors"]:
            print("error: " + e, file=out)
    if args.budget_rms is not None:
        pick = cheapest(rows, args.budget_rms)
        text = (f"cheapest cell within RMS {args.budget_rms:g}: {pick['id']} "
                f"({cost(pick):.2f} ms CPU a frame, {pick['ms']:.2f} ms wall, RMS {pick['rms']:.3f})"
                if pick else f"no cell meets RMS {args.budget_rms:g}")
        print(text, file=sys.stderr if args.json == "-" else out)
        result["budget"] = {"rms": args.budget_rms, "pick": pick and pick["id"]}
    if args.json:
        text = json.dumps(result, indent=1, default=float)
        if args.json == "-":
            out.write(text + "\n")
        else:
            with open(args.json, "w") as f:
                f.write(text + "\n")
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(format_table(rows, markdown=True) + "\n")
    if args.plot:
        plot(rows, args.plot)
    return 1 if result["errors"] and not rows else 0


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--"]:  # `glenv bench -- --quick` (an argparse REMAINDER passes the "--" on)
        argv = argv[1:]
    parser = _configure(argparse.ArgumentParser(prog="glenv bench", description=__doc__,
                                                formatter_class=argparse.RawDescriptionHelpFormatter))
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
