"""Many scenes, many programs: render_many / run_many on worker processes or a Dask cluster.

    for result in render_many(["a.toml", "scenes.toml"], output="out/{scene}/{frame:04d}.png", jobs=2):
        print(result.name, result.paths, result.error)

A batch is a list of jobs (one scene's frames, or one program), each run by a worker that
keeps one glenv Context for all its jobs: the compiled programs (ctx.renderer.programs and
glenv.render.render_programs(ctx)), the GPU envmap converter and the loaded environments stay
with the worker, and a scene's renderer (textures, geometry) is kept while its frames follow.

Where the jobs run:
  jobs=0           this process, one job after another;
  jobs=N           N worker processes (multiprocessing "spawn"; a GL context must never cross a
                   fork). A worker that dies (a segfault, a kill) fails only the job it held:
                   the job is reported, a new worker takes its place;
  client=/scheduler=  a dask.distributed cluster (`pip install 'glenv[dist]'`): a worker plugin
                   keeps one glenv context per worker process, environment maps are scattered
                   to every worker once and tasks carry references to them; frames come back
                   as arrays, or are written by the workers to `output` (a shared folder).

Results come back as jobs finish (`Result`: paths or images, seconds, error); a failed job
never stops the others. Outputs are written atomically (glenv.atomic), so `skip_existing`
resumes an interrupted batch from the files already there.
"""
from __future__ import annotations

import collections
import dataclasses
import functools
import glob
import json
import math
import multiprocessing
import os
import re
import sys
import threading
import time
from dataclasses import dataclass, field
from multiprocessing.connection import wait

from .runner import RunError

SCENE_LIST_KEYS = ("name", "frames", "camera_path")


class BatchError(RunError):
    """Bad batch input (scene list, output pattern): one line, exit status 2."""

    def __init__(self, message, code=2):
        super().__init__(message, code)


# -- what is rendered ----------------------------------------------------------------------

@dataclass
class BatchScene:
    """One scene of a batch: its name (the {scene} of output patterns), the validated Scene,
    and its frames: an orbit of `frames` steps about the target, or one frame per camera of
    `cameras` (a camera path)."""
    name: str
    scene: object
    frames: int = 1
    cameras: list | None = None


def _scene_name(scene, index):
    for candidate in (scene.source, scene.output if scene.output != "glenv-render.png" else None):
        if candidate:
            return os.path.splitext(os.path.basename(str(candidate)))[0]
    return f"scene{index:03d}"


def _camera_path(path, scene, where):
    """[[x, y, z], ...] (eyes) or [{eye=…, target=…, up=…, fov=…}, ...] -> validated Cameras."""
    if not isinstance(path, list) or not path:
        raise BatchError(f"{where}camera_path must be a non-empty list of eyes [x, y, z] or camera tables")
    cameras = []
    for entry in path:
        if isinstance(entry, dict):
            unknown = set(entry) - {"eye", "target", "up", "fov"}
            if unknown:
                raise BatchError(f"{where}camera_path entries take eye, target, up and fov, not {', '.join(sorted(unknown))}")
            camera = dataclasses.replace(scene.camera, **entry)
        else:
            camera = dataclasses.replace(scene.camera, eye=entry)
        cameras.append(dataclasses.replace(scene, camera=camera).validated().camera)
    return cameras


def _from_dict(data, base_dir, source, index, defaults):
    from .render import RenderError, scene_from_dict

    if not isinstance(data, dict):
        raise BatchError(f"{source}: scene {index + 1} must be a table of scene keys, not {type(data).__name__}")
    merged = {**defaults, **data}
    if isinstance(defaults.get("camera"), dict) and isinstance(data.get("camera"), dict):
        merged["camera"] = {**defaults["camera"], **data["camera"]}
    extra = {key: merged.pop(key) for key in SCENE_LIST_KEYS if key in merged}
    where = f"{source} scene {index + 1}: " if source else f"scene {index + 1}: "
    try:
        scene = scene_from_dict(merged, base_dir, source=None).validated()
    except RenderError as exc:
        raise BatchError(f"{where}{exc}") from None
    name = str(extra.get("name") or _scene_name(scene, index))
    frames = extra.get("frames", 1)
    if not isinstance(frames, int) or isinstance(frames, bool) or frames < 1:
        raise BatchError(f"{where}frames must be a positive integer, got {frames!r}")
    cameras = None
    if "camera_path" in extra:
        cameras = _camera_path(extra["camera_path"], scene, where)
        frames = len(cameras)
    return BatchScene(name, scene, frames, cameras)


def load_scene_list(path, frames=1):
    """The scenes of a scene list: TOML with [[scenes]] tables (and an optional [defaults]
    table), or JSON: a list of scene objects or {"defaults": {...}, "scenes": [...]}. Each scene
    takes the keys of a TOML scene plus name, frames and camera_path; relative paths are
    relative to the list's folder."""
    data = _read_structured(path)
    return _scene_list(data, path, frames)


def _read_structured(path):
    path = os.fspath(path)
    try:
        if path.lower().endswith(".json"):
            with open(path, encoding="utf-8") as f:
                return json.load(f)
        import tomllib

        with open(path, "rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise BatchError(f"{path}: no such scene file") from None
    except OSError as exc:
        raise BatchError(f"{path}: {exc.strerror or exc}") from None
    except ValueError as exc:  # json.JSONDecodeError and tomllib.TOMLDecodeError are ValueErrors
        raise BatchError(f"{path}: not valid {'JSON' if path.lower().endswith('.json') else 'TOML'} ({exc})") from None


def _is_scene_list(data):
    return isinstance(data, list) or (isinstance(data, dict) and "scenes" in data)


def _scene_list(data, path, frames=1):
    base_dir = os.path.dirname(os.path.abspath(path))
    if isinstance(data, list):
        defaults, scenes = {}, data
    else:
        unknown = set(data) - {"defaults", "scenes"}
        if unknown:
            raise BatchError(f"{path}: a scene list has [defaults] and [[scenes]] only, not {', '.join(sorted(unknown))}")
        defaults, scenes = data.get("defaults", {}), data["scenes"]
    if not isinstance(defaults, dict) or not isinstance(scenes, list):
        raise BatchError(f"{path}: defaults must be a table and scenes a list of tables")
    defaults = {"frames": frames, **defaults}
    return [_from_dict(entry, base_dir, path, i, defaults) for i, entry in enumerate(scenes)]


def load_scenes(specs, frames=1):
    """BatchScenes from a mix of Scene objects, dicts (scene keys + name, frames, camera_path),
    BatchScenes, scene files (.toml), scene lists (.toml / .json) and glob patterns of them.
    `frames` is the orbit length of scenes that do not set their own."""
    from .render import Scene, load_scene

    out = []
    for spec in ([specs] if isinstance(specs, (str, os.PathLike, dict, Scene, BatchScene)) else list(specs)):
        if isinstance(spec, BatchScene):
            out.append(spec)
        elif isinstance(spec, Scene):
            scene = spec.validated()
            out.append(BatchScene(_scene_name(scene, len(out)), scene, frames))
        elif isinstance(spec, dict):
            out.append(_from_dict(spec, ".", None, len(out), {"frames": frames}))
        else:
            text = os.fspath(spec)
            paths = sorted(glob.glob(text)) if glob.has_magic(text) else [text]
            if not paths:
                raise BatchError(f"{text}: no scene file matches this pattern")
            for path in paths:
                if not os.path.isfile(path):
                    raise BatchError(f"{path}: no such scene file")
                data = _read_structured(path)
                if _is_scene_list(data):
                    out.extend(_scene_list(data, path, frames))
                else:
                    scene = load_scene(path).validated()
                    out.append(BatchScene(_scene_name(scene, len(out)), scene, frames))
    names = collections.Counter(s.name for s in out)
    seen = collections.Counter()
    for s in out:  # two scenes of one name would write the same files
        if names[s.name] > 1:
            seen[s.name] += 1
            s.name = f"{s.name}-{seen[s.name]}"
    return out


# -- output patterns -----------------------------------------------------------------------

_FIELD = re.compile(r"\{(\w*)(?::[^{}]*)?\}")


def check_pattern(pattern, fields=("scene", "frame")):
    """RunError unless `pattern` formats with the named fields ({frame:04d}, or printf %04d)."""
    pattern = str(pattern)
    names = {m.group(1) for m in _FIELD.finditer(pattern)}
    unknown = names - set(fields) - {"index"}
    if unknown or "" in names:
        raise BatchError(f"-o {pattern}: unknown field(s) {', '.join(sorted('{' + n + '}' for n in unknown))}; "
                         f"use {', '.join('{' + f + '}' for f in fields)} (e.g. out/{{{fields[0]}}}/{{frame:04d}}.png)")
    try:
        format_output(pattern, **{f: "x" if f != "frame" else 0 for f in fields}, index=0)
    except (ValueError, TypeError, KeyError, IndexError) as exc:
        raise BatchError(f"-o {pattern}: not a valid output pattern ({exc})") from None
    return pattern


def format_output(pattern, frame=0, **names):
    """out/{scene}/{frame:04d}.png with the names; a printf field (%04d) is the frame too."""
    text = str(pattern).format(frame=frame, **names)
    if "%" in text:
        text = text % frame
    return text


def has_frame_field(pattern):
    pattern = str(pattern)
    return "%" in pattern or any(m.group(1) == "frame" for m in _FIELD.finditer(pattern))


# -- jobs and results ----------------------------------------------------------------------

@dataclass
class RenderJob:
    id: int
    name: str
    scene: object                  # a validated Scene; environment None, a path, or an EnvRef
    frames: list                   # frame numbers of the scene
    total: int                     # the orbit's length (angle = 360 * frame / total)
    cameras: list | None = None    # per frame, or None for the orbit
    outputs: list | None = None    # per frame, or None: images come back


@dataclass
class RunJob:
    id: int
    name: str
    program: str
    options: dict                  # glenv.runner.run's keyword arguments
    outputs: list | None = None    # the expected files, or None: the last frame comes back
    pattern: str | None = None     # runner's printf pattern (every frame) or one path
    frames: list = field(default_factory=list)  # the frames it should save


@dataclass
class Result:
    """One finished job: `paths` written or `images` ((H, W, 4) float32 for scenes, uint8 for
    programs), `seconds` in the worker, `error` (one line) when it failed."""
    job: int
    name: str
    frames: list = field(default_factory=list)
    paths: list = field(default_factory=list)
    images: list = field(default_factory=list)
    seconds: float = 0.0
    error: str | None = None
    skipped: bool = False
    worker: int | None = None      # the worker's process id
    peak_rss_mb: float = 0.0       # the worker's peak resident memory after this job
    cpu_s: float = 0.0             # CPU seconds of the worker process in this job (its GL threads too)
    worker_cpu_s: float = 0.0      # the worker process's CPU seconds so far

    @property
    def ok(self):
        return self.error is None

    def summary(self):
        """The JSON report's entry (no pixels)."""
        return {"job": self.job, "name": self.name, "frames": self.frames, "paths": self.paths,
                "seconds": round(self.seconds, 4), "error": self.error, "skipped": self.skipped,
                "worker": self.worker, "peak_rss_mb": round(self.peak_rss_mb, 1)}


@dataclass(frozen=True)
class EnvRef:
    """An environment map kept by the workers, by key (sent once, not with every job)."""
    key: str


def _split(frames, parts):
    size = max(1, math.ceil(len(frames) / parts))
    return [frames[i:i + size] for i in range(0, len(frames), size)]


def plan_render(scenes, output=None, skip_existing=False, workers=1, chunk=None):
    """(jobs, skipped results, environments) for BatchScenes. output: a pattern with {scene}
    and {frame} (or a callable(batch_scene, frame) -> path), or None (images come back).
    Environment maps given as EnvMap objects become EnvRefs; `environments` maps their keys."""
    from .envmap import EnvMap

    environments, by_id = {}, {}
    jobs, skipped, claimed = [], [], {}
    if chunk is None:  # enough jobs for every worker, a scene's frames together, few lost to a kill
        chunk = max(1, min(8, math.ceil(sum(s.frames for s in scenes) / max(1, 2 * workers))))
    for bs in scenes:
        scene = bs.scene
        if isinstance(scene.environment, EnvMap):
            key = by_id.setdefault(id(scene.environment), f"env{len(by_id)}")
            environments[key] = scene.environment
            scene = dataclasses.replace(scene, environment=EnvRef(key))
        frames = list(range(bs.frames))
        outputs = None
        if output is not None:
            # absolute: a Dask worker's folder is not ours
            if callable(output):
                outputs = {f: os.path.abspath(os.fspath(output(bs, f))) for f in frames}
            else:
                outputs = {f: os.path.abspath(format_output(output, frame=f, scene=bs.name)) for f in frames}
            if len(set(outputs.values())) < len(outputs):
                raise BatchError(f"-o {output}: scene {bs.name} has {bs.frames} frames; the pattern needs {{frame}}")
            for path in outputs.values():
                other = claimed.setdefault(path, bs.name)
                if other != bs.name:
                    raise BatchError(f"scenes {other} and {bs.name} would both write {path}")
            if skip_existing:
                done = [f for f in frames if os.path.isfile(outputs[f])]
                if done:
                    skipped.append(Result(-1, bs.name, done, [outputs[f] for f in done], skipped=True))
                frames = [f for f in frames if f not in set(done)]
        for part in _split(frames, math.ceil(len(frames) / chunk)) if frames else []:
            cameras = [bs.cameras[f] for f in part] if bs.cameras else None
            jobs.append(RenderJob(len(jobs), bs.name, scene, part, bs.frames, cameras,
                                  [outputs[f] for f in part] if outputs else None))
    return jobs, skipped, environments


# -- the worker ----------------------------------------------------------------------------

def _one_line(exc):
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0]}" if text and not isinstance(exc, RunError) else (text[0] if text else type(exc).__name__)


def peak_rss_mb():
    """This process's peak resident set size in MiB (Linux: ru_maxrss is in KiB)."""
    import resource

    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024 * 1024) if sys.platform == "darwin" else peak / 1024


class Worker:
    """What one worker keeps: one glenv Context (more only where the fixed-function engine or a
    program needs another size), loaded environments, the last scenes' renderers.

    Thread-bound, as a glenv Context is: use it on the thread that made it."""

    RENDERERS_KEPT = 2

    def __init__(self, environments=None, backend=None):
        self.environments = dict(environments or {})
        self.backend = backend
        self.contexts = {}  # (width, height) -> glenv Context, for scenes
        self.glut_contexts = {}  # buffer options -> [glenv Context], for programs' windows
        self.loaded = {}    # (path, layout, mtime) -> EnvMap
        self.renderers = collections.OrderedDict()  # scene key -> SceneRenderer
        self.jobs = 0
        self.own_process = False  # a Pool's worker: a program that cannot be stopped ends it

    def context(self, size=None):
        """A context of `size` (None: any; glsl scenes render to their own framebuffer)."""
        from .context import Context

        if size is None and self.contexts:
            ctx = next(iter(self.contexts.values()))
        else:
            size = size or (16, 16)
            ctx = self.contexts.get(size)
            if ctx is None:
                ctx = self.contexts[size] = Context(*size, backend=self.backend)
        ctx.make_current()
        return ctx

    def program_stats(self):
        """Programs compiled and cache hits over all this worker's contexts."""
        from .render import render_programs

        contexts = list(self.contexts.values()) + [c for kept in self.glut_contexts.values() for c in kept]
        total = {"contexts": len(contexts), "compiled": 0, "hits": 0, "render_compiled": 0, "render_hits": 0}
        for ctx in contexts:
            stats = ctx.renderer.programs.stats
            total["compiled"] += stats.get("compiled", 0)
            total["hits"] += stats.get("hits", 0)
            total["render_compiled"] += render_programs(ctx).stats["compiled"]
            total["render_hits"] += render_programs(ctx).stats["hits"]
        return total

    def _environment(self, scene):
        from .envmap import load
        from .render import RenderError

        env = scene.environment
        if isinstance(env, EnvRef):
            if env.key not in self.environments:
                raise RenderError(f"environment {env.key} was not sent to this worker")
            return self.environments[env.key]
        if isinstance(env, str):
            key = (os.path.abspath(env), scene.environment_layout, os.path.getmtime(env) if os.path.exists(env) else 0)
            if key not in self.loaded:
                try:
                    self.loaded[key] = load(env, layout=scene.environment_layout)
                except Exception as exc:  # noqa: BLE001 - the job fails with the loader's one line
                    raise RenderError(f"environment {env}: {_one_line(exc)}") from None
            return self.loaded[key]
        return env

    def _renderer(self, job):
        from .render import DEFAULT_OUTPUT, Camera, make_renderer

        scene = job.scene
        key = repr(dataclasses.replace(scene, camera=Camera(), output=DEFAULT_OUTPUT, source=None))
        renderer = self.renderers.get(key)
        if renderer is not None:
            self.renderers.move_to_end(key)
            renderer.ctx.make_current()
            return renderer
        scene = dataclasses.replace(scene, environment=self._environment(scene))
        if scene.engine == "gl":
            w, h = scene.size
            ctx = self.context((w * scene.supersampling, h * scene.supersampling))
        else:
            ctx = self.context()
        renderer = make_renderer(scene, ctx)
        self.renderers[key] = renderer
        while len(self.renderers) > self.RENDERERS_KEPT:
            _, old = self.renderers.popitem(last=False)
            old.ctx.make_current()
            old.release()
        renderer.ctx.make_current()
        return renderer

    def execute(self, job):
        start, cpu = time.perf_counter(), time.process_time()
        result = Result(job.id, job.name, list(getattr(job, "frames", [])), worker=os.getpid())
        try:
            if isinstance(job, RunJob):
                self._run(job, result)
            else:
                self._render(job, result)
        except Exception as exc:  # noqa: BLE001 - a job's failure is its result, never the batch's
            result.error = _one_line(exc)
            result.images = []
        result.seconds = time.perf_counter() - start
        result.worker_cpu_s = time.process_time()
        result.cpu_s = result.worker_cpu_s - cpu
        result.peak_rss_mb = peak_rss_mb()
        self.jobs += 1
        return result

    def _render(self, job, result):
        import numpy as np

        from .atomic import atomic_outputs
        from .imagediff import save_png
        from .render import save_image

        renderer = self._renderer(job)
        base_camera = renderer.scene.camera
        images = []
        try:
            for i, frame in enumerate(job.frames):
                if job.cameras is not None:
                    renderer.scene.camera = job.cameras[i]
                    images.append(renderer.render(0.0))
                else:
                    images.append(renderer.render(360.0 * frame / job.total))
        finally:
            renderer.scene.camera = base_camera
        if job.outputs is None:
            result.images = images
            return
        for path in job.outputs:
            os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with atomic_outputs(job.outputs) as tmps:  # a job's frames land together or not at all
            for tmp, path, image in zip(tmps, job.outputs, images):
                if path.lower().endswith(".exr"):
                    save_image(tmp, image)
                else:
                    save_png(tmp, np.clip(image, 0.0, 1.0), atomic=False)
        result.paths = list(job.outputs)

    def _glut_context(self, texgen):
        """glenv.runner's create_context for one program: a context of the worker's with those
        buffer options, resized and reset to a new context's state; one per window."""
        taken = set()
        home = threading.get_ident()

        def create(width, height, options=None):
            import inspect

            from .context import Context

            # the window's buffers: whatever of the options glenv.Context takes (depth_bits, accum_bits...)
            takes = set(inspect.signature(Context).parameters) - {"width", "height", "backend", "texgen"}
            buffers = tuple(sorted((key, value) for key, value in (options or {}).items() if key in takes))
            if threading.get_ident() != home:  # a program drawing on its own thread: a context of
                # that thread (it cannot be reused, or closed, from ours; it goes with the process)
                return Context(int(width), int(height), backend=self.backend, texgen=texgen or "vertex",
                               **dict(buffers))
            kept = self.glut_contexts.setdefault(buffers, [])
            ctx = next((c for c in kept if id(c) not in taken), None)
            if ctx is None:
                ctx = Context(int(width), int(height), backend=self.backend, texgen=texgen or "vertex",
                              **dict(buffers))
                kept.append(ctx)
            else:
                ctx.make_current()
                ctx.resize(int(width), int(height))
                ctx.reset(texgen=texgen or "vertex")
            taken.add(id(ctx))
            return ctx
        return create

    def _run(self, job, result):
        from .runner import run

        options = dict(job.options)
        if job.pattern is not None and "%" not in job.pattern:  # runner makes a frame pattern's folder itself
            os.makedirs(os.path.dirname(os.path.abspath(job.pattern)), exist_ok=True)
        on_stuck = None
        if self.own_process:  # the pool reports the job failed and starts a new worker
            def on_stuck():
                print(f"glenv run: {job.name} did not finish within {options.get('timeout')} s and ignores "
                      "being stopped: its worker ends", file=sys.stderr, flush=True)
                os._exit(124)
        run_result = run(job.program, output=job.pattern, create_context=self._glut_context(options.get("texgen")),
                         on_stuck=on_stuck, **options)
        result.frames = [index for index, _ in run_result.frames]
        if job.pattern is None:
            result.images = [rgba for _, rgba in run_result.frames]
        else:
            result.paths = list(run_result.written)

    def close(self):
        for renderer in self.renderers.values():
            renderer.ctx.make_current()
            renderer.release()
        self.renderers.clear()
        for ctx in list(self.contexts.values()) + [c for kept in self.glut_contexts.values() for c in kept]:
            ctx.close()
        self.contexts.clear()
        self.glut_contexts.clear()


def _worker_main(conn, environments, backend):
    """A worker process: jobs in, results out, until the pipe closes or a None arrives."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    worker = Worker(environments, backend)
    worker.own_process = True
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            break
        if job is None:
            break
        if job == "stats":
            conn.send(worker.program_stats())
            continue
        result = worker.execute(job)
        try:
            conn.send(result)
        except (BrokenPipeError, OSError):
            break


# -- where jobs run ------------------------------------------------------------------------

def _in_process(jobs, environments, backend):
    worker = Worker(environments, backend)
    try:
        for job in jobs:
            yield worker.execute(job)
    finally:
        worker.close()


def _exit_text(process):
    code = process.exitcode
    if code is None:
        return "the worker stopped answering"
    if code < 0:
        import signal

        try:
            return f"the worker was killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"the worker was killed by signal {-code}"
    if code == 124:  # Worker._run's on_stuck
        return "the program ran past its --timeout and ignored being stopped, so its worker ended"
    return f"the worker exited with status {code}"


class _Slot:
    def __init__(self, mp, environments, backend):
        self.conn, child = mp.Pipe()
        self.process = mp.Process(target=_worker_main, args=(child, environments, backend), daemon=True,
                                  name="glenv-batch-worker")
        self.process.start()
        child.close()
        self.job = None
        self.group = None  # the scene whose renderer it holds


class Pool:
    """N worker processes (spawn), one job each at a time. A worker that dies fails the job it
    held and is replaced; the other jobs go on. Use as a context manager, or close()."""

    def __init__(self, workers, environments=None, backend=None):
        self.mp = multiprocessing.get_context("spawn")
        self.environments, self.backend = dict(environments or {}), backend
        self.slots = [_Slot(self.mp, self.environments, backend) for _ in range(max(1, int(workers)))]
        self.replaced = 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    @staticmethod
    def _next(slot, pending, slots):
        """The job for an idle worker: the next frames of the scene it has set up, else a scene
        no worker is on, else a share of the scene with most frames left (its setup is repeated)."""
        group = slot.group if pending.get(slot.group) else None
        if group is None:
            busy = {s.group for s in slots if s.job is not None}
            free = [g for g in pending if g not in busy]
            group = free[0] if free else max(pending, key=lambda g: len(pending[g]))
        job = pending[group].popleft()
        if not pending[group]:
            del pending[group]
        slot.group = group
        return job

    def map(self, jobs):
        """Results as jobs finish."""
        pending = collections.OrderedDict()  # scene (or program) -> its jobs, in order
        for job in jobs:
            pending.setdefault(job.name, collections.deque()).append(job)
        while pending or any(s.job is not None for s in self.slots):
            for slot in self.slots:
                if slot.job is None and pending:
                    slot.job = self._next(slot, pending, self.slots)
                    try:
                        slot.conn.send(slot.job)
                    except (BrokenPipeError, OSError):
                        pass  # dead before it got the job: the sentinel below reports it
            busy = [s for s in self.slots if s.job is not None]
            ready = set(wait([s.conn for s in busy] + [s.process.sentinel for s in busy]))
            for index, slot in enumerate(self.slots):
                if slot.job is None or not (slot.conn in ready or slot.process.sentinel in ready):
                    continue
                result = None
                try:
                    if slot.conn.poll():
                        result = slot.conn.recv()
                except (EOFError, OSError):
                    result = None
                if result is not None:
                    slot.job = None
                    yield result
                    continue
                if slot.process.is_alive() and slot.process.sentinel not in ready:
                    continue
                slot.process.join(5)
                job = slot.job
                failed = Result(job.id, job.name, list(getattr(job, "frames", [])),
                                error=f"{_exit_text(slot.process)} while on this job", worker=slot.process.pid)
                slot.conn.close()
                self.slots[index] = _Slot(self.mp, self.environments, self.backend)
                self.replaced += 1
                yield failed

    def stats(self):
        """Each live worker's program_stats()."""
        out = []
        for slot in self.slots:
            slot.conn.send("stats")
            out.append(slot.conn.recv())
        return out

    def close(self):
        for slot in self.slots:
            try:
                slot.conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        for slot in self.slots:
            slot.process.join(10)
            if slot.process.is_alive():
                slot.process.terminate()
                slot.process.join(5)
            slot.conn.close()


# -- Dask ----------------------------------------------------------------------------------

def _dask_plugin_class():
    from distributed.diagnostics.plugin import WorkerPlugin

    class GlenvWorkerPlugin(WorkerPlugin):
        """Keeps one glenv Worker (one context) per thread of a dask worker process: a task runs
        on the worker's executor thread, which is where its context must live."""

        name = "glenv"

        def __init__(self, backend=None):
            self.backend = backend

        def setup(self, worker):
            self.workers = {}
            self.lock = threading.Lock()

        def worker(self):
            ident = threading.get_ident()
            with self.lock:
                if ident not in self.workers:
                    self.workers[ident] = Worker(backend=self.backend)
                return self.workers[ident]

        def teardown(self, worker):
            self.workers = {}  # contexts close with the process: they belong to other threads

    return GlenvWorkerPlugin


def _dask_task(job, environment=None):
    from distributed import get_worker

    plugin = get_worker().plugins["glenv"]
    worker = plugin.worker()
    if environment is not None:
        worker.environments[job.scene.environment.key] = environment
    return worker.execute(job)


def _dask_stats(dask_worker):
    plugin = dask_worker.plugins["glenv"]
    return [w.program_stats() for w in plugin.workers.values()]


CONNECT_TIMEOUT_S = 10


def connect(scheduler):
    """A dask Client for tcp://HOST:PORT (BatchError when dask is missing or it cannot connect)."""
    try:
        from distributed import Client
    except ImportError:
        raise BatchError("--scheduler needs dask's distributed package: pip install 'glenv[dist]'") from None
    try:
        return Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
    except Exception as exc:  # noqa: BLE001 - OSError, TimeoutError...: one line either way
        raise BatchError(f"--scheduler {scheduler}: cannot connect ({_one_line(exc)})", 1) from None


def register_plugin(client, backend=None):
    plugin = _dask_plugin_class()(backend)
    if hasattr(client, "register_plugin"):
        client.register_plugin(plugin, name="glenv")
    else:  # distributed before 2023.9
        client.register_worker_plugin(plugin, name="glenv")


def _on_dask(jobs, environments, client, backend):
    from distributed import as_completed

    register_plugin(client, backend)
    scattered = {}
    for job in jobs:  # every environment once, to every worker; tasks carry the reference
        scene = getattr(job, "scene", None)
        env = getattr(scene, "environment", None)
        if isinstance(env, str) and not isinstance(env, EnvRef):
            key = f"file:{os.path.abspath(env)}:{scene.environment_layout}"
            if key not in environments:
                from .envmap import load

                try:
                    environments[key] = load(env, layout=scene.environment_layout)
                except Exception:  # noqa: BLE001 - the worker reports it with its job
                    continue
            job.scene = dataclasses.replace(scene, environment=EnvRef(key))
    for key, env in environments.items():
        scattered[key] = client.scatter(env, broadcast=True, hash=False)
    futures = {}
    for job in jobs:
        env = getattr(getattr(job, "scene", None), "environment", None)
        ref = scattered.get(env.key) if isinstance(env, EnvRef) else None
        futures[client.submit(_dask_task, job, ref, pure=False)] = job
    try:
        for future in as_completed(futures):
            job = futures[future]
            try:
                yield future.result()
            except Exception as exc:  # noqa: BLE001 - KilledWorker, a lost worker...: this job's result
                yield Result(job.id, job.name, list(getattr(job, "frames", [])), error=_one_line(exc))
    finally:
        for future in futures:
            future.cancel()


def dask_stats(client):
    """Each dask worker's program_stats() lists, by worker address."""
    return client.run(_dask_stats)


def execute(jobs, environments=None, jobs_count=0, client=None, backend=None):
    """Results of `jobs` as they finish: on `client` (dask), on `jobs_count` worker processes,
    or here (0)."""
    environments = dict(environments or {})
    if not jobs:
        return
    if client is not None:
        yield from _on_dask(jobs, environments, client, backend)
    elif jobs_count and jobs_count > 0:
        with Pool(min(jobs_count, max(1, len(jobs))), environments, backend) as pool:
            yield from pool.map(jobs)
    else:
        yield from _in_process(jobs, environments, backend)


def _client(client, scheduler):
    if client is None and scheduler:
        return connect(scheduler), True
    return client, False


def render_many(scenes, output=None, jobs=0, client=None, scheduler=None, skip_existing=False, frames=1,
                backend=None, chunk=None):
    """Render many scenes; yields a Result per job (a scene's frames, or a part of them) as it
    finishes, skipped outputs first (Result.skipped). scenes: see load_scenes. output: a
    pattern such as "out/{scene}/{frame:04d}.png", or None to get the frames back as arrays."""
    batch = load_scenes(scenes, frames)
    if output is not None and not callable(output):
        check_pattern(output)
    client, own = _client(client, scheduler)
    workers = len(client.scheduler_info().get("workers", {})) if client is not None else max(1, jobs)
    planned, skipped, environments = plan_render(batch, output, skip_existing, workers, chunk)
    try:
        yield from skipped
        yield from execute(planned, environments, jobs, client, backend)
    finally:
        if own:
            client.close()


def program_name(path):
    return os.path.splitext(os.path.basename(os.fspath(path)))[0]


def run_output(pattern, name):
    """glenv.runner's output for one program: a printf pattern for every frame, or one path."""
    if not has_frame_field(pattern):
        return format_output(pattern, program=name)
    text = str(pattern).replace("%", "%%")
    text = _FIELD.sub(lambda m: m.group(0) if m.group(1) != "frame" else "\0" + (m.group(0)[7:-1] or "d") + "\0",
                      text)
    text = text.format(program=name)
    return re.sub("\0([^\0]*)\0", lambda m: "%" + m.group(1).lstrip(":"), text)


def plan_run(programs, output=None, skip_existing=False, **options):
    """(jobs, skipped results) for program paths (globs expanded)."""
    from .runner import _check_output

    paths = []
    for spec in [programs] if isinstance(programs, (str, os.PathLike)) else programs:
        text = os.fspath(spec)
        matched = sorted(glob.glob(text)) if glob.has_magic(text) else [text]
        if not matched:
            raise BatchError(f"{text}: no program matches this pattern")
        paths.extend(matched)
    names = collections.Counter(program_name(p) for p in paths)
    if output is not None:
        check_pattern(output, fields=("program", "frame"))
        if any(n > 1 for n in names.values()):
            twice = sorted(n for n, c in names.items() if c > 1)
            raise BatchError(f"two programs are named {twice[0]}: their outputs would collide")
        if len(paths) > 1 and "{program}" not in str(output):
            raise BatchError(f"-o {output}: with several programs the pattern needs {{program}}")
    jobs, skipped = [], []
    frames = int(options.get("frames", 1))
    for path in paths:
        name = program_name(path)
        pattern = outputs = None
        if output is not None:
            pattern = os.path.abspath(run_output(output, name))
            _check_output(pattern)
            outputs = [pattern % i for i in range(frames)] if "%" in pattern else [pattern]
            if skip_existing and all(os.path.isfile(p) for p in outputs):
                skipped.append(Result(-1, name, list(range(frames)) if len(outputs) > 1 else [frames - 1],
                                      outputs, skipped=True))
                continue
        saved = list(range(frames)) if pattern is not None and "%" in pattern else [frames - 1]
        jobs.append(RunJob(len(jobs), name, os.path.abspath(path), dict(options), outputs, pattern, saved))
    return jobs, skipped


def run_many(programs, output=None, jobs=0, client=None, scheduler=None, skip_existing=False, backend=None,
             **options):
    """Run many GLUT programs (glenv.runner.run's options: frames, size, keys, special, fps,
    argv, texgen); yields a Result per program as it finishes. output: a pattern with
    {program} and optionally {frame} (every frame; else the last), or None (the last frame
    comes back as an array)."""
    planned, skipped = plan_run(programs, output, skip_existing, **options)
    client, own = _client(client, scheduler)
    try:
        yield from skipped
        yield from execute(planned, {}, jobs, client, backend)
    finally:
        if own:
            client.close()


# -- the command line ----------------------------------------------------------------------

class Progress:
    """One progress bar over all of a batch's frames, on stderr (glenv.render's)."""

    def __init__(self, total, command="render"):
        from .render import _Progress

        self.bar = _Progress(total, command=command)

    def advance(self, count, label):
        for _ in range(min(count, self.bar.total - self.bar.done)):
            self.bar.step(label)

    def finish(self):
        """End the bar's line where jobs made fewer frames than planned (a program that exited)."""
        if 1 < self.bar.total and self.bar.done < self.bar.total:
            self.bar.stream.write("\n")


def write_report(path, results, seconds, extra=None):
    from .atomic import atomic_output

    failed = [r for r in results if not r.ok]
    report = {"jobs": len([r for r in results if not r.skipped]), "failed": len(failed),
              "skipped_frames": sum(len(r.frames) for r in results if r.skipped),
              "frames": sum(len(r.frames) for r in results if r.ok and not r.skipped),
              "seconds": round(seconds, 3), **(extra or {}), "results": [r.summary() for r in results]}
    with atomic_output(path) as tmp:
        with open(tmp, "w", encoding="utf-8") as f:
            json.dump(report, f, indent=1)
    return report


def drive(results, total_frames, command, report=None, stream=None):
    """Consume `results` for the command line: the progress bar, one line per failure, the
    summary and the JSON report. Returns the exit status (0, or 1 when a job failed)."""
    stream = stream or sys.stderr
    start = time.perf_counter()
    progress = Progress(total_frames, command)
    done = []
    for result in results:
        done.append(result)
        if not result.ok:
            stream.write(f"\nglenv {command}: {result.name} failed: {result.error}\n" if total_frames > 1
                         else f"glenv {command}: {result.name} failed: {result.error}\n")
        progress.advance(max(1, len(result.frames)) if not result.skipped else len(result.frames),
                         result.name)
    progress.finish()
    seconds = time.perf_counter() - start
    failed = [r for r in done if not r.ok]
    written = sum(len(r.paths) for r in done if r.ok and not r.skipped)
    skipped = sum(len(r.frames) for r in done if r.skipped)
    line = f"glenv {command}: {written} file(s) written"
    if skipped:
        line += f", {skipped} existing skipped"
    line += f", {len(failed)} job(s) failed" if failed else ""
    stream.write(line + f" in {seconds:.1f}s\n")
    for r in failed:
        stream.write(f"glenv {command}:   failed: {r.name} (frames {_ranges(r.frames)}): {r.error}\n")
    if report:
        write_report(report, done, seconds)
        stream.write(f"glenv {command}: report {report}\n")
    return 1 if failed else 0


def _ranges(frames):
    if not frames:
        return "-"
    frames = sorted(frames)
    parts, start, prev = [], frames[0], frames[0]
    for f in frames[1:] + [None]:
        if f is not None and f == prev + 1:
            prev = f
            continue
        parts.append(str(start) if start == prev else f"{start}-{prev}")
        if f is not None:
            start = prev = f
    return ",".join(parts)


def add_batch_arguments(parser, what="scenes"):
    """--jobs, --skip-existing, --report, --scheduler for a command that takes many jobs."""
    parser.add_argument("--jobs", "-j", type=int, default=None,
                        help=f"render the {what} on N worker processes, each with one reused GL context "
                             "(default: in this process)")
    parser.add_argument("--skip-existing", action="store_true",
                        help="leave outputs that exist alone (resume an interrupted batch)")
    parser.add_argument("--report", metavar="F.json", default=None,
                        help="write a JSON report of every job (paths, seconds, errors)")
    parser.add_argument("--scheduler", metavar="tcp://HOST:PORT", default=None,
                        help="run the jobs on a Dask cluster (pip install 'glenv[dist]')")


def wants_batch(args):
    return bool(args.jobs is not None or args.skip_existing or args.report or args.scheduler)


def check_batch_arguments(args):
    if args.jobs is not None and args.jobs < 0:
        raise BatchError(f"--jobs must be 0 or more, got {args.jobs}")
    if args.report and not os.path.isdir(os.path.dirname(os.path.abspath(args.report))):
        raise BatchError(f"--report {args.report}: folder {os.path.dirname(os.path.abspath(args.report))} does not exist")


def _is_batch_render(args):
    if wants_batch(args) or (args.output and ("{" in args.output or len(args.scenes) > 1)):
        return True
    for spec in args.scenes:
        if glob.has_magic(spec) or spec.lower().endswith(".json"):
            return True
        if os.path.isfile(spec):
            try:
                if _is_scene_list(_read_structured(spec)):
                    return True
            except BatchError:
                return False  # glenv.render says what is wrong with the file
    return False


def _default_render_output(bs, frame, alone=False):
    from .render import DEFAULT_OUTPUT, _frame_path

    if bs.scene.output != DEFAULT_OUTPUT or alone:  # one scene keeps glenv render's default name
        return _frame_path(bs.scene.output, frame, bs.frames)
    return f"{bs.name}.png" if bs.frames == 1 else f"{bs.name}_{frame:04d}.png"


def render_command(args):
    """`glenv render` with many scenes (scene lists, globs, an output pattern, --jobs...);
    a plain render goes to glenv.render.main as before."""
    from . import render

    if not _is_batch_render(args):
        return render.main(args)
    check_batch_arguments(args)
    if args.frames < 1:
        raise BatchError(f"--frames must be at least 1, got {args.frames}")
    scenes = load_scenes(args.scenes or [render.Scene()], frames=args.frames)
    for bs in scenes:
        try:
            bs.scene = render.apply_overrides(bs.scene, args).validated()
        except RunError as exc:
            raise BatchError(f"{bs.name}: {exc}") from None
    output = args.output
    if output is not None:
        check_pattern(output)
    if output is None:
        output = functools.partial(_default_render_output, alone=len(scenes) == 1)
    results = render_many(scenes, output=output, jobs=args.jobs or 0,
                          scheduler=args.scheduler, skip_existing=args.skip_existing)
    return drive(results, sum(bs.frames for bs in scenes), "render", args.report)


def add_render_arguments(parser):
    """The batch options on `glenv render`'s parser; its handler becomes render_command."""
    add_batch_arguments(parser, "scenes")
    parser.set_defaults(handler=render_command)


def _is_batch_run(args):
    return wants_batch(args) or bool(args.output and "{program}" in args.output)


def run_command(args, single):
    """`glenv run` with many programs (an -o pattern with {program}, or --jobs...): every
    positional argument is a program (globs too); otherwise `single` (glenv.runner.main)."""
    from .runner import options_from_args

    if not _is_batch_run(args):
        return single(args)
    check_batch_arguments(args)
    if args.frames < 1:
        raise BatchError(f"--frames must be at least 1, got {args.frames}")
    options = options_from_args(args)  # glenv run's own options, the same for every program
    programs = [args.script, *args.args]
    output = args.output or ("{program}/{frame:04d}.png" if args.frames > 1 else "{program}.png")
    jobs, skipped = plan_run(programs, output, args.skip_existing, **options)  # bad input: before any work
    total = sum(len(j.outputs) for j in jobs) + sum(len(r.paths) for r in skipped)
    client, own = _client(None, args.scheduler)

    def results():
        try:
            yield from skipped
            yield from execute(jobs, {}, args.jobs or 0, client)
        finally:
            if own:
                client.close()
    return drive(results(), total, "run", args.report)


def add_run_arguments(parser):
    """The batch options on `glenv run`'s parser (its own options stay glenv.runner's)."""
    add_batch_arguments(parser, "programs")
    single = parser.get_default("handler")
    parser.set_defaults(handler=lambda args: run_command(args, single))
