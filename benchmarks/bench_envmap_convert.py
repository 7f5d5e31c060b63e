"""Lat-long 4096x2048 <-> cube 6x1024^2, float32, bilinear: glenv (GPU path) against py360convert.

Both get the same float32 input (a smooth analytic environment) and use bilinear filtering.
Each direction (lat-long -> cube like py360convert's e2c, cube -> lat-long like its c2e) is
timed alone, glenv and py360convert alternating, --repeat rounds; the medians are reported in
wall and CPU seconds (this process, llvmpipe's rasterizer threads included; CPU time does not
depend on what else the machine runs). Errors: RMS against the input after the round trip
(convention-free) and, for glenv, of the cube against the exact analytic values.

--stages splits one warm glenv conversion into upload, sampling (the draws) and readback, each
against a floor: a plain copy of the same bytes into an llvmpipe texture and out of an
llvmpipe framebuffer; for sampling, the same draws with a shader that only writes a constant,
and with one that only makes one bilinear texture() lookup per texel at screen-aligned
coordinates (no direction math: the cheapest lookup pattern there is). The sum of the three
floors bounds the speed-up any shader could reach on this llvmpipe.

    pip install 'glenv[bench]'   # py360convert, the comparison
    python benchmarks/bench_envmap_convert.py [--width 4096] [--face 1024] [--repeat 5] [--stages]
"""
import argparse
import os
import platform
import statistics
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from glenv.envmap import EnvMap, evaluate, gpu  # noqa: E402
from glenv.envmap import params as P  # noqa: E402
from glenv.envmap.accuracy import analytic_env  # noqa: E402


def rms(a, b):
    return float(np.sqrt(np.mean((np.asarray(a, np.float64) - np.asarray(b, np.float64)) ** 2)))


def timed(fn):
    t, c = time.perf_counter(), time.process_time()
    result = fn()
    return (time.perf_counter() - t, time.process_time() - c), result


def best(fn, mgl, repeat=5):
    """Best (wall, CPU) of `repeat` calls of fn, each finished on the GPU."""
    return min(timed(lambda: (fn(), mgl.finish()))[0] for _ in range(repeat))


def stages(mgl, data, src, dst, size):
    """(upload, sampling, readback) and the floors (upload, readback), each (wall, CPU)."""
    conv = gpu.Converter.for_context(mgl)
    src, dst = P.get(src), P.get(dst)
    dh, dw = dst.face_shape(size)
    c = data.shape[3]
    prog = conv.program(src, dst, "bilinear", 1, False)
    upload = best(lambda: conv.upload_source(data, src, "bilinear"), mgl)
    tex = conv.upload_source(data, src, "bilinear")
    fbo = conv.framebuffer(dw, dh)
    vao = mgl.vertex_array(prog, [])
    prog["src_cube" if src.faces == 6 else "src_tex"].value = gpu.SOURCE_UNIT
    for key, value in {"src_size": (data.shape[2], data.shape[1]), "dst_size": (dw, dh)}.items():
        if key in prog:
            prog[key].value = value
    out = np.empty((dst.faces, dh, dw, c), np.float32)
    fbo.use()
    fbo.viewport = (0, 0, dw, dh)
    tex.use(gpu.SOURCE_UNIT)

    def draw(prog=prog, vao=vao):
        for face in range(dst.faces):
            if "dst_face" in prog:
                prog["dst_face"].value = face
            vao.render(mode=mgl.TRIANGLES, vertices=3)
            mgl.finish()  # as run()'s readback after each face: llvmpipe drops overdrawn draws

    def read():
        for face in range(dst.faces):
            fbo.read_into(out[face], components=c, dtype="f4")

    sampling, readback = best(draw, mgl), best(read, mgl)
    vao.release()
    floors_sampling = []
    for shader in (FLOOR_WRITE, FLOOR_FETCH_CUBE if src.faces == 6 else FLOOR_FETCH_2D):
        floor_prog = mgl.program(vertex_shader=gpu.load_source("convert.vert"), fragment_shader=shader)
        if "src" in floor_prog:
            floor_prog["src"].value = gpu.SOURCE_UNIT
        floor_vao = mgl.vertex_array(floor_prog, [])
        floors_sampling.append(best(lambda: draw(floor_prog, floor_vao), mgl))  # compiled before, not timed
        floor_vao.release()
        floor_prog.release()
    # The floor: the same bytes into a plain float texture of as many texels, and out of a
    # float framebuffer of the output face size, as many times as there are faces.
    f, h, w, _ = data.shape
    plain = mgl.texture((w, h * f), c, dtype="f4")
    flat = np.ascontiguousarray(data.reshape(h * f, w, c))
    plain.write(flat)  # allocation, not timed
    floor_upload = best(lambda: plain.write(flat), mgl)
    floor_read = best(lambda: [fbo.read_into(out[face], components=c, dtype="f4") for face in range(dst.faces)], mgl)
    plain.release()
    return upload, sampling, readback, floor_upload, floor_read, floors_sampling


# Sampling floors: the converter's draws with nothing but a constant written, or one bilinear
# lookup per texel along the screen (texel-coherent, no direction math), on the same source
# (unit SOURCE_UNIT) and framebuffer.
FLOOR_WRITE = "#version 330\nout vec4 color;\nvoid main() { color = vec4(0.25); }\n"
FLOOR_FETCH_2D = ("#version 330\nuniform sampler2D src; out vec4 color;\n"
                  "void main() { color = texture(src, gl_FragCoord.xy / vec2(textureSize(src, 0))); }\n")
FLOOR_FETCH_CUBE = ("#version 330\nuniform samplerCube src; out vec4 color;\n"
                    "void main() { color = texture(src, vec3(gl_FragCoord.xy / vec2(textureSize(src, 0)) - 1.0, 1.0)); }\n")


def print_stages(mgl, label, data, src, dst, size, theirs_cpu=None):
    upload, sampling, readback, floor_upload, floor_read, (floor_write, floor_fetch) = stages(
        mgl, data, src, dst, size)
    dh, dw = P.get(dst).face_shape(size)
    in_mb = data.nbytes / 1e6
    out_mb = P.get(dst).faces * dh * dw * data.shape[3] * 4 / 1e6
    total = sum(s[1] for s in (upload, sampling, readback))
    print(f"{label} stages (best of 5, CPU ms; MB/s on the CPU-time clock):")
    for name, stage, floor, mb in (("upload", upload, floor_upload, in_mb), ("sampling", sampling, None, None),
                                   ("readback", readback, floor_read, out_mb)):
        line = f"  {name:9s} {stage[1] * 1e3:6.1f} ms CPU {stage[0] * 1e3:6.1f} ms wall  {100 * stage[1] / total:3.0f}%"
        if floor is not None:
            line += (f"  {mb / stage[1]:6.0f} MB/s, floor (plain copy) {floor[1] * 1e3:5.1f} ms = "
                     f"{mb / floor[1]:6.0f} MB/s: {floor[1] / stage[1]:4.0%} of it")
        print(line)
    print(f"  sampling floors: a constant written {floor_write[1] * 1e3:5.1f} ms CPU, one screen-aligned "
          f"bilinear texture() per texel {floor_fetch[1] * 1e3:5.1f} ms CPU")
    bound = floor_upload[1] + floor_fetch[1] + floor_read[1]
    line = f"  floors together (upload + one lookup per texel + readback): {bound * 1e3:5.1f} ms CPU"
    if theirs_cpu:
        line += f", so at most {theirs_cpu / bound:4.1f}x py360convert's CPU time here"
    print(line)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--width", type=int, default=4096)
    ap.add_argument("--face", type=int, default=1024)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--stages", action="store_true", help="also split glenv's time into upload / sampling / readback")
    args = ap.parse_args(argv)
    h, w, n = args.width // 2, args.width, args.face

    latlong = evaluate(analytic_env, "latlong", h).astype(np.float32)  # (1, h, w, 3)
    exact_cube = evaluate(analytic_env, "cube", n)
    env = EnvMap(latlong, "latlong")

    (setup, _), _ = timed(lambda: env.convert("cube", size=8))  # context + program compilation
    try:
        import py360convert
    except ImportError:
        py360convert = None
        print("py360convert not installed (pip install 'glenv[bench]'): glenv timings only")
    image = latlong[0]
    cube = env.convert("cube", size=n, filter="bilinear")
    cube.convert("latlong", size=h, filter="bilinear")  # warm: programs and kept textures
    faces = py360convert.e2c(image, face_w=n, mode="bilinear", cube_format="list") if py360convert else None

    sides = {
        "e2c": (lambda: env.convert("cube", size=n, filter="bilinear"),
                lambda: py360convert.e2c(image, face_w=n, mode="bilinear", cube_format="list")),
        "c2e": (lambda: cube.convert("latlong", size=h, filter="bilinear"),
                lambda: py360convert.c2e(faces, h, w, mode="bilinear", cube_format="list")),
    }
    times = {(name, who): [] for name in sides for who in ("glenv", "py360")}
    results = {}
    # Alternating rounds: other load on the machine slows both alike.
    for _ in range(args.repeat):
        for name, (ours, theirs) in sides.items():
            t, results[name, "glenv"] = timed(ours)
            times[name, "glenv"].append(t)
            if py360convert:
                t, results[name, "py360"] = timed(theirs)
                times[name, "py360"].append(t)

    def median(name, who, which):
        return statistics.median(t[which] for t in times[name, who])

    print(f"machine: {platform.node()} {platform.machine()} {platform.processor() or ''}, {os.cpu_count()} cores, "
          f"load {os.getloadavg()[0]:.1f}, {time.strftime('%Y-%m-%d %H:%M')}")
    print(f"input: lat-long {w}x{h} float32 RGB; cube faces {n}^2; bilinear both ways; "
          f"median of {args.repeat} alternating rounds (first-call setup {setup:.2f} s not included)")
    back = results["c2e", "glenv"]
    print(f"glenv    RMS cube vs exact {rms(results['e2c', 'glenv'].data, exact_cube):.2e}, "
          f"cube -> lat-long of it vs input {rms(back.data, latlong):.2e}")
    if py360convert:
        p_back = py360convert.c2e(results["e2c", "py360"], h, w, mode="bilinear", cube_format="list")
        print(f"py360    round trip vs input {rms(p_back, image):.2e}")
    for name in sides:
        line = (f"{name}  glenv {median(name, 'glenv', 0) * 1e3:6.0f} ms wall {median(name, 'glenv', 1) * 1e3:6.0f} ms CPU")
        if py360convert:
            line += (f" | py360convert {median(name, 'py360', 0) * 1e3:6.0f} ms wall {median(name, 'py360', 1) * 1e3:6.0f} ms CPU"
                     f" | {median(name, 'py360', 0) / median(name, 'glenv', 0):5.1f}x wall, "
                     f"{median(name, 'py360', 1) / median(name, 'glenv', 1):5.1f}x CPU")
        print(line)
    if args.stages:
        mgl = gpu.get_context()
        mgl.__enter__()  # as convert_gpu does: the standalone context current
        theirs = {name: median(name, "py360", 1) if py360convert else None for name in sides}
        print_stages(mgl, "e2c", latlong, "latlong", "cube", n, theirs["e2c"])
        print_stages(mgl, "c2e", cube.data, "cube", "latlong", h, theirs["c2e"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
