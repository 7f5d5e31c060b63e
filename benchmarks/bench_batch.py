"""Batch throughput: frames/s and peak memory per worker for 1..N worker processes and a local
Dask cluster, against one long-lived context in one process; and the per-job overhead.

The workload is 20 scenes x 10 frames (4 objects x 5 mappings/evaluations, 512x512, no
supersampling), written as PNG. "one context" renders scene after scene on one glenv
Context in a plain loop (a SceneRenderer per scene, render + save_png per frame): the floor
every batch mode is measured against. Batch modes use one job per frame (chunk=1), the
finest split, so the overhead per job is measured at its worst.

    python benchmarks/bench_batch.py [--workers 3] [--frames 10] [--size 512] [--no-dask] [--json F]
"""
import argparse
import json
import os
import platform
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from glenv import batch, render  # noqa: E402

OBJECTS = ("teapot", "sphere", "torus", "cube")
LOOKS = (("cube", "fragment"), ("cube", "vertex"), ("latlong", "fragment"), ("sphere", "fragment"),
         ("cylinder", "fragment"))


def scenes(size, frames):
    out = []
    for obj in OBJECTS:
        for mapping, evaluation in LOOKS:
            scene = render.Scene(object=obj, mapping=mapping, evaluation=evaluation, size=(size, size),
                                 supersampling=1).validated()
            out.append(batch.BatchScene(f"{obj}-{mapping}-{evaluation}", scene, frames))
    return out


def one_context(workload, folder):
    """The floor: one process, one Context, a renderer per scene, frames in a loop."""
    from glenv.context import Context
    from glenv.imagediff import save_png
    import numpy as np

    start, cpu = time.perf_counter(), time.process_time()
    ctx = Context(16, 16)
    setup = frame_time = 0.0
    for bs in workload:
        t = time.perf_counter()
        renderer = render.make_renderer(bs.scene, ctx)
        setup += time.perf_counter() - t
        t = time.perf_counter()
        for f in range(bs.frames):
            image = renderer.render(360.0 * f / bs.frames)
            path = os.path.join(folder, bs.name, f"{f:04d}.png")
            os.makedirs(os.path.dirname(path), exist_ok=True)
            save_png(path, np.clip(image, 0, 1))
        frame_time += time.perf_counter() - t
        renderer.release()
    ctx.close()
    return {"seconds": time.perf_counter() - start, "cpu_s": time.process_time() - cpu, "setup_s": setup,
            "frame_s": frame_time, "peak_rss_mb": [batch.peak_rss_mb()]}


def batch_run(workload, folder, jobs=0, client=None):
    start, cpu = time.perf_counter(), time.process_time()
    first = None
    rss, cpu_first, cpu_last, in_jobs = {}, {}, {}, 0.0
    in_jobs_all = 0.0
    count = 0
    busy = 0.0  # seconds inside the workers' execute(), after the first result
    for result in batch.render_many(workload, output=os.path.join(folder, "{scene}", "{frame:04d}.png"),
                                    jobs=jobs, client=client, chunk=1):
        if not result.ok:
            raise SystemExit(f"{result.name}: {result.error}")
        if first is None:
            first = time.perf_counter() - start
        else:
            busy += result.seconds
        if result.worker in cpu_first:
            in_jobs += result.cpu_s
        cpu_first.setdefault(result.worker, result.worker_cpu_s)
        cpu_last[result.worker] = result.worker_cpu_s
        in_jobs_all += result.cpu_s
        rss[result.worker] = max(rss.get(result.worker, 0.0), result.peak_rss_mb)
        count += 1
    parent_cpu = time.process_time() - cpu
    here = jobs == 0 and client is None
    # CPU of the workers between their first and last results, outside execute(): receiving
    # jobs, sending results
    outside = sum(cpu_last[w] - cpu_first[w] for w in cpu_last) - in_jobs
    return {"seconds": time.perf_counter() - start, "first_result_s": first, "jobs": count, "busy_s": busy,
            "cpu_s": parent_cpu + (0.0 if here else sum(cpu_last.values())), "parent_cpu_s": parent_cpu,
            "worker_outside_cpu_s": 0.0 if here else outside, "in_jobs_cpu_s": in_jobs_all,
            "peak_rss_mb": sorted(rss.values())}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=3, help="worker processes up to this many (default 3)")
    ap.add_argument("--frames", type=int, default=10, help="frames per scene (default 10: 200 in all)")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--no-dask", action="store_true", help="leave out the local Dask cluster")
    ap.add_argument("--json", default=None)
    args = ap.parse_args(argv)
    workload = scenes(args.size, args.frames)
    frames = sum(bs.frames for bs in workload)
    root = tempfile.mkdtemp(prefix="glenv-bench-batch-")
    rows = []
    try:
        one_context(scenes(args.size, 1), os.path.join(root, "warm-up"))  # file reads, caches: not timed
        shutil.rmtree(os.path.join(root, "warm-up"))
        floor = one_context(workload, os.path.join(root, "floor"))
        rows.append(("one context, plain loop", floor))
        rows.append(("batch, this process (jobs=0)", batch_run(workload, os.path.join(root, "j0"))))
        for n in range(1, args.workers + 1):
            rows.append((f"batch, {n} worker process(es)", batch_run(workload, os.path.join(root, f"j{n}"), n)))
        if not args.no_dask:
            try:
                from distributed import Client, LocalCluster
            except ImportError:
                print("(no dask: pip install 'glenv[dist]' for the cluster row)", file=sys.stderr)
            else:
                t = time.perf_counter()
                with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                                  dashboard_address=None) as cluster, Client(cluster) as client:
                    started = time.perf_counter() - t
                    row = batch_run(workload, os.path.join(root, "dask"), client=client)
                    row["cluster_start_s"] = started
                    rows.append(("Dask LocalCluster, 2 workers", row))
        reference = os.path.join(root, "floor")
        from glenv.diffcmd import compare_folders, exit_status

        for name in os.listdir(root):  # every mode wrote the same pixels
            if name != "floor":
                assert exit_status(compare_folders(reference, os.path.join(root, name))) == 0, name
    finally:
        shutil.rmtree(root, ignore_errors=True)
    per_frame = floor["frame_s"] / frames
    print(f"{len(workload)} scenes x {args.frames} frames = {frames} frames of {args.size}x{args.size}, "
          f"PNG out; {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"{platform.python_version()}")
    print(f"one context: {floor['setup_s']:.2f} s of scene setup, {per_frame * 1000:.1f} ms per frame "
          "(render + PNG)\n")
    print(f"load average at the end: {', '.join(f'{v:.1f}' for v in os.getloadavg())}\n")
    print("| mode | wall s | frames/s | speed-up | CPU s (all processes) | peak RSS per worker (MiB) |")
    print("|---|---:|---:|---:|---:|---|")
    for name, row in rows:
        rss = ", ".join(f"{v:.0f}" for v in row["peak_rss_mb"])
        print(f"| {name} | {row['seconds']:.2f} | {frames / row['seconds']:.1f} | "
              f"{floor['seconds'] / row['seconds']:.2f}x | {row['cpu_s']:.1f} | {rss} |")
    # CPU time, not wall time: the machine is shared, CPU seconds are what a job costs
    floor_cpu_frame = floor["cpu_s"] / frames
    in_process = rows[1][1]
    machinery = (in_process["cpu_s"] - floor["cpu_s"]) / frames
    one_worker = rows[2][1]
    dispatch = (one_worker["parent_cpu_s"] + one_worker["worker_outside_cpu_s"]) / frames
    print(f"\nper-job overhead (one job per frame), in CPU time against {floor_cpu_frame * 1000:.1f} ms of CPU "
          f"per frame (scene setup included; {per_frame * 1000:.0f} ms wall per frame in the loop): "
          f"{machinery * 1000:.2f} ms for the batch machinery in this process ({machinery / floor_cpu_frame:.1%}), "
          f"{dispatch * 1000:.2f} ms to dispatch a job to a worker process and take its result back "
          f"({dispatch / floor_cpu_frame:.1%}); a worker's start-up (spawn, import, context) is "
          f"{one_worker['first_result_s']:.2f} s wall to its first result, once")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"frames": frames, "size": args.size, "per_frame_s": per_frame, "rows": dict(rows),
                       "machinery_cpu_s": machinery, "dispatch_cpu_s": dispatch}, f, indent=1)


if __name__ == "__main__":
    main()
