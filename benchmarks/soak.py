"""Soak: many frames with textures, display lists and contexts created and deleted.

    python3 benchmarks/soak.py                    # 10,000 frames
    python3 benchmarks/soak.py --frames 2000 --json soak.json

Every frame draws the same picture (a lit, textured quad from a display list plus an
immediate-mode triangle fan), so the last frame must equal the first. Along the way it
creates and deletes, on a schedule: a texture every --texture-every frames (uploaded, drawn
with, deleted), a display list every --list-every frames (compiled, called, deleted), and a
whole second context every --context-every frames (drawn in, read back, closed).

After --warmup frames it records the baseline; at the end it checks
  * resident memory growth after warm-up < --max-growth-mb (10 MB): /proc/self/statm after
    malloc_trim, read every 250 frames, the least-squares trend times the frames (one reading
    swings by up to ~20 MiB, so two readings alone say little),
  * nothing glenv holds grew: display lists, texture objects, compiled programs,
  * no GL object leaked: the driver holds as many textures, buffers, vertex arrays,
    framebuffers, renderbuffers and programs as it did (glIs* over every name handed out),
    and as many moderngl Python objects are alive,
  * the last frame equals the first, bit for bit.
Exit status 0 when all hold, 1 otherwise; --json writes the figures.
"""
import argparse
import ctypes
import gc
import json
import os
import sys
import time

import numpy as np

import glenv
import glenv.gl as gl
from glenv import enums as E

HAVE_TEXTURES = hasattr(gl, "glTexImage2D")  # glenv.gl.texture; without it the soak runs without them

PAGE = os.sysconf("SC_PAGE_SIZE")


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE


def trimmed_resident_bytes():
    """Resident memory after glibc hands its free pages back (malloc_trim): without the
    allocator's retained free memory, which swings by ~10 MB between two reads here."""
    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass  # not glibc: the plain figure is all there is
    return resident_bytes()


def checker(size=8):
    y, x = np.mgrid[0:size, 0:size]
    on = ((x + y) % 2).astype(bool)
    image = np.zeros((size, size, 4), dtype=np.uint8)
    image[on] = (255, 200, 40, 255)
    image[~on] = (30, 60, 200, 255)
    return image


TEXELS = checker()


def make_texture():
    name = gl.glGenTextures(1)
    gl.glBindTexture(E.GL_TEXTURE_2D, name)
    gl.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    gl.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST)
    gl.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA, TEXELS.shape[1], TEXELS.shape[0], 0, E.GL_RGBA,
                    E.GL_UNSIGNED_BYTE, TEXELS)
    return name


def compile_quad_list():
    name = gl.glGenLists(1)
    gl.glNewList(name, E.GL_COMPILE)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glBegin(E.GL_QUADS)
    for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((-0.8, -0.8), (0.2, -0.8), (0.2, 0.2), (-0.8, 0.2))):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glEndList()
    return name


def setup_state():
    gl.glViewport(0, 0, *SIZE)
    gl.glMatrixMode(E.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(E.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(E.GL_DEPTH_TEST)
    gl.glLightfv(E.GL_LIGHT0, E.GL_POSITION, (0.3, 0.4, 1.0, 0.0))
    gl.glLightfv(E.GL_LIGHT0, E.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    gl.glLightModelfv(E.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.3, 1.0))


def draw_frame(quad_list, texture):
    """The one picture every frame shows (whichever texture object holds the checker)."""
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)
    gl.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(E.GL_LIGHTING)
    gl.glEnable(E.GL_LIGHT0)
    if texture is not None:
        gl.glBindTexture(E.GL_TEXTURE_2D, texture)
        gl.glEnable(E.GL_TEXTURE_2D)
    gl.glCallList(quad_list)
    if texture is not None:
        gl.glDisable(E.GL_TEXTURE_2D)
    gl.glDisable(E.GL_LIGHTING)
    gl.glPushMatrix()
    gl.glTranslatef(0.4, 0.4, 0.1)
    gl.glBegin(E.GL_TRIANGLE_FAN)
    gl.glColor3f(1.0, 0.3, 0.2)
    gl.glVertex2f(0.0, 0.0)
    for k in range(13):
        angle = 2 * np.pi * k / 12
        gl.glColor3f(0.2, 0.5 + 0.5 * np.cos(angle), 0.8)
        gl.glVertex2f(0.5 * np.cos(angle), 0.5 * np.sin(angle))
    gl.glEnd()
    gl.glPopMatrix()
    error = gl.glGetError()
    assert error == E.GL_NO_ERROR, f"GL error {error:#x} during the soak"


def side_context():
    """A second context: created, drawn in, read back, closed; the main one is current after."""
    main = glenv.current_context()
    with glenv.Context(32, 32) as other:
        gl.glClearColor(0.0, 1.0, 0.0, 1.0)
        gl.glClear(E.GL_COLOR_BUFFER_BIT)
        list_name = compile_quad_list()
        gl.glCallList(list_name)
        frame = other.read_pixels()
        assert (frame[0, 0] == (0, 255, 0, 255)).all()
    main.make_current()


class LiveObjects:
    """How many GL objects of each kind the driver holds for this context (not via glenv).

    Mesa hands out names above the highest one ever used, so names keep rising even without a
    leak; what must not rise is how many of them are still objects: glIsTexture, glIsBuffer...
    over every name handed out so far (a probe glGen* gives the upper end)."""

    KINDS = ("Textures", "Buffers", "VertexArrays", "Framebuffers", "Renderbuffers")

    def __init__(self, ctx):
        gen_type = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.POINTER(ctypes.c_uint))
        is_type = ctypes.CFUNCTYPE(ctypes.c_ubyte, ctypes.c_uint)
        load = ctx.raw._load
        self.functions = {
            kind: (gen_type(load(f"glGen{kind}")), gen_type(load(f"glDelete{kind}")), is_type(load(f"glIs{kind[:-1]}")))
            for kind in self.KINDS}
        self.create_program = ctypes.CFUNCTYPE(ctypes.c_uint)(load("glCreateProgram"))
        self.delete_program = ctypes.CFUNCTYPE(None, ctypes.c_uint)(load("glDeleteProgram"))
        self.is_program = is_type(load("glIsProgram"))

    def counts(self):
        counts = {}
        for kind, (gen, delete, is_object) in self.functions.items():
            probe = ctypes.c_uint()
            gen(1, ctypes.byref(probe))
            delete(1, ctypes.byref(probe))
            counts[kind] = sum(1 for name in range(1, probe.value) if is_object(name))
        probe = self.create_program()
        self.delete_program(probe)
        counts["Programs"] = sum(1 for name in range(1, probe) if self.is_program(name))
        return counts


def moderngl_objects():
    import moderngl

    kinds = (moderngl.Buffer, moderngl.VertexArray, moderngl.Program, moderngl.Texture, moderngl.Framebuffer,
             moderngl.Renderbuffer, moderngl.Context)
    counts = dict.fromkeys((k.__name__ for k in kinds), 0)
    for obj in gc.get_objects():
        for kind in kinds:
            if type(obj) is kind:
                counts[kind.__name__] += 1
    return counts


def holdings(ctx):
    return {"display lists": len(ctx.lists), "texture objects": len(ctx.textures.objects),
            "programs": ctx.renderer.programs.stats["programs"]}


def soak(frames, warmup, texture_every, list_every, context_every, progress=False):
    ctx = glenv.Context(*SIZE)
    setup_state()
    persistent_list = compile_quad_list()
    persistent_texture = make_texture() if HAVE_TEXTURES else None
    live = LiveObjects(ctx)
    first = last = None
    created = {"textures": 0, "display lists": 0, "contexts": 0}
    baseline = None
    samples = []  # (frame, resident bytes after malloc_trim) every SAMPLE_EVERY frames after warm-up
    start = time.perf_counter()
    warm_start = None
    for frame in range(frames):
        texture, quad_list, temporary = persistent_texture, persistent_list, []
        if HAVE_TEXTURES and frame % texture_every == texture_every - 1:
            texture = make_texture()
            temporary.append(("texture", texture))
            created["textures"] += 1
        if frame % list_every == list_every - 1:
            quad_list = compile_quad_list()
            temporary.append(("list", quad_list))
            created["display lists"] += 1
        draw_frame(quad_list, texture)
        for kind, name in temporary:
            if kind == "texture":
                gl.glDeleteTextures([name])
            else:
                gl.glDeleteLists(name, 1)
        if frame == 0:
            first = ctx.read_pixels()
        if frame % context_every == context_every - 1:
            side_context()
            created["contexts"] += 1
        if frame == warmup - 1:
            gc.collect()
            baseline = dict(rss=resident_bytes(), trimmed=trimmed_resident_bytes(), holdings=holdings(ctx),
                            gl_objects=live.counts(),
                            objects=moderngl_objects())
            warm_start = time.perf_counter()
        if frame >= warmup - 1 and (frame - warmup + 1) % SAMPLE_EVERY == 0:
            samples.append((frame + 1, trimmed_resident_bytes()))
        if progress and frame % 1000 == 999:
            print(f"  frame {frame + 1}: rss {resident_bytes() / 2**20:.1f} MiB", file=sys.stderr)
    last = ctx.read_pixels()
    elapsed = time.perf_counter() - start
    gc.collect()
    end = dict(rss=resident_bytes(), trimmed=trimmed_resident_bytes(), holdings=holdings(ctx), gl_objects=live.counts(),
               objects=moderngl_objects())
    ctx.close()
    steady_frames = frames - warmup
    samples.append((frames, end["trimmed"]))
    # One reading swings by up to ~20 MiB here (llvmpipe's and the allocator's transient memory),
    # so two readings say little: the growth judged is the least-squares trend through all the
    # readings after warm-up, times the frames after warm-up. The floors of the first and last
    # few readings are reported too.
    window = max(1, min(4, len(samples) // 3))
    floor_first = min(b for _, b in samples[:window])
    floor_last = min(b for _, b in samples[-window:])
    xs = np.array([f for f, _ in samples], dtype=float)
    ys = np.array([b for _, b in samples], dtype=float) / 2**20
    slope = float(np.polyfit(xs, ys, 1)[0]) * 10000 if len(samples) > 2 else 0.0
    return {
        "frames": frames, "warmup_frames": warmup, "size": list(SIZE), "textures": HAVE_TEXTURES,
        "created_and_deleted": created, "seconds": round(elapsed, 2),
        "frames_per_second": round(frames / elapsed, 1),
        "steady_frames_per_second": round(steady_frames / (time.perf_counter() - warm_start), 1) if warm_start else None,
        "rss_after_warmup_mib": round(baseline["rss"] / 2**20, 2), "rss_end_mib": round(end["rss"] / 2**20, 2),
        "rss_growth_mib": round((end["rss"] - baseline["rss"]) / 2**20, 3),
        "rss_growth_after_malloc_trim_mib": round((end["trimmed"] - baseline["trimmed"]) / 2**20, 3),
        "rss_growth_fit_mib": round(slope * steady_frames / 10000, 3),
        "rss_trend_mib_per_10k_frames": round(slope, 3),
        "rss_floor_growth_mib": round((floor_last - floor_first) / 2**20, 3),
        "rss_samples": len(samples),
        "rss_samples_min_max_mib": [round(float(ys.min()), 2), round(float(ys.max()), 2)],
        "holdings_after_warmup": baseline["holdings"], "holdings_end": end["holdings"],
        "gl_objects_after_warmup": baseline["gl_objects"], "gl_objects_end": end["gl_objects"],
        "moderngl_objects_after_warmup": baseline["objects"], "moderngl_objects_end": end["objects"],
        "last_frame_equals_first": bool(np.array_equal(first, last)),
        "frame_pixels_differing": int((first != last).any(axis=2).sum()),
    }


def verdict(result, max_growth_mb):
    problems = []
    if result["rss_growth_fit_mib"] >= max_growth_mb:
        problems.append(f"resident memory grew {result['rss_growth_fit_mib']} MiB after warm-up "
                        f"({result['rss_trend_mib_per_10k_frames']} MiB per 10k frames; limit {max_growth_mb})")
    for what in ("holdings", "gl_objects", "moderngl_objects"):
        before, after = result[f"{what}_after_warmup"], result[f"{what}_end"]
        grown = {k: (before[k], after[k]) for k in before if after[k] > before[k]}
        if grown:
            problems.append(f"{what.replace('_', ' ')} grew: {grown}")
    if not result["last_frame_equals_first"]:
        problems.append(f"the last frame differs from the first in {result['frame_pixels_differing']} pixels")
    return problems


SIZE = (64, 64)
SAMPLE_EVERY = 250


def main(argv=None):
    global SIZE
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=10000)
    parser.add_argument("--warmup", type=int, default=None, help="frames before the baseline (default frames/10)")
    parser.add_argument("--size", type=int, default=64)
    parser.add_argument("--texture-every", type=int, default=5)
    parser.add_argument("--list-every", type=int, default=3)
    parser.add_argument("--context-every", type=int, default=100)
    parser.add_argument("--max-growth-mb", type=float, default=10.0)
    parser.add_argument("--json", default=None, help="write the figures here")
    parser.add_argument("--progress", action="store_true")
    args = parser.parse_args(argv)
    if args.frames < 2:
        parser.error("--frames must be at least 2")
    SIZE = (args.size, args.size)
    warmup = args.warmup if args.warmup is not None else max(args.frames // 10, min(1000, args.frames // 2))
    result = soak(args.frames, warmup, args.texture_every, args.list_every, args.context_every, args.progress)
    problems = verdict(result, args.max_growth_mb)
    result["problems"] = problems
    text = json.dumps(result, indent=2)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")
    for problem in problems:
        print(f"soak: {problem}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
