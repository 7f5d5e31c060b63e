"""glenv.batch: many scenes and programs per command, on worker processes and a Dask cluster.

Frames from workers must equal those of one process bit for bit; a worker keeps one context
(no compile per job); a failing or crashing job is reported and the others complete; an
interrupted batch resumes with --skip-existing."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from glenv import batch, cli, render, runner
from glenv.envmap import EnvMap
from glenv.imagediff import load_png

ROOT = Path(__file__).resolve().parents[1]
PROGRAMS = Path(__file__).parent / "programs"
SIZE = 32

SCENE_LIST = """
[defaults]
size = [{size}, {size}]
supersampling = 1
frames = {frames}
[[scenes]]
name = "teapot-cube"
[[scenes]]
name = "sphere-latlong"
object = "sphere"
mapping = "latlong"
tessellation = 24
[[scenes]]
name = "torus-sphere"
object = "torus"
mapping = "sphere"
tessellation = 24
background = "#203040"
[[scenes]]
name = "cube-path"
object = "cube"
mapping = "cylinder"
camera_path = [[0, 1, 3], [1.5, 1, 2.5], {{ eye = [0, 2, 2], fov = 50 }}]
[[scenes]]
name = "gl-engine"
engine = "gl"
object = "sphere"
tessellation = 24
"""


def scene_list(folder, frames=2, size=SIZE, extra=""):
    path = Path(folder) / "scenes.toml"
    path.write_text(SCENE_LIST.format(frames=frames, size=size) + extra)
    return path


def frames_of(results):
    out = {}
    for r in results:
        assert r.ok, f"{r.name}: {r.error}"
        for frame, image in zip(r.frames, r.images):
            out[(r.name, frame)] = image
    return out


@pytest.fixture(scope="module")
def one_process(tmp_path_factory):
    """The scene list's frames rendered in this process (the reference)."""
    folder = tmp_path_factory.mktemp("scenes")
    path = scene_list(folder)
    return path, frames_of(batch.render_many([path]))


def test_scene_list_frames_and_names(one_process):
    path, frames = one_process
    assert sorted({name for name, _ in frames}) == ["cube-path", "gl-engine", "sphere-latlong", "teapot-cube",
                                                    "torus-sphere"]
    assert sorted(f for name, f in frames if name == "cube-path") == [0, 1, 2]  # one frame per camera
    assert sorted(f for name, f in frames if name == "teapot-cube") == [0, 1]
    for image in frames.values():
        assert image.shape == (SIZE, SIZE, 4) and image.dtype == np.float32 and np.isfinite(image).all()
    # an orbit's frames differ, and so do a camera path's
    assert not np.array_equal(frames[("teapot-cube", 0)], frames[("teapot-cube", 1)])
    assert not np.array_equal(frames[("cube-path", 0)], frames[("cube-path", 2)])


def test_workers_give_the_same_pixels_and_compile_once(one_process):
    path, reference = one_process
    scenes = batch.load_scenes([path])
    jobs, skipped, envs = batch.plan_render(scenes, workers=2, chunk=1)  # one frame per job
    assert not skipped and len(jobs) == sum(s.frames for s in scenes)
    with batch.Pool(2) as pool:
        got = frames_of(pool.map(jobs))
        stats = pool.stats()
    assert got.keys() == reference.keys()
    for key, image in reference.items():
        assert np.array_equal(got[key], image), key  # bit for bit
    variants = len({(s.scene.mapping, s.scene.evaluation, s.scene.background == "skybox") for s in scenes})
    for worker in stats:  # one context each (plus none per job), each program compiled once
        assert worker["contexts"] <= 2  # the glsl context and the gl engine's context of its size
        assert worker["render_compiled"] <= variants + 1
    assert sum(w["render_hits"] for w in stats) > 0


def test_one_worker_reuses_its_context_across_scenes():
    worker = batch.Worker()
    try:
        scenes = [render.Scene(size=(SIZE, SIZE), supersampling=1, object="sphere", tessellation=16,
                               color=(1.0, 1.0, c)) for c in (1.0, 0.8, 0.6, 0.4)]  # four scenes, one program
        for job in batch.plan_render(batch.load_scenes(scenes, frames=2), chunk=1)[0]:
            result = worker.execute(job)
            assert result.ok, result.error
        stats = worker.program_stats()
        assert stats["contexts"] == 1
        assert stats["render_compiled"] == 2  # the object and the sky program, once
        assert stats["render_hits"] == 3 * 2  # the three later scenes found both
    finally:
        worker.close()


def test_cli_jobs_2_writes_what_one_process_renders(one_process, tmp_path):
    path, reference = one_process
    out = tmp_path / "out"
    report = tmp_path / "report.json"
    assert cli.main(["render", str(path), "-o", f"{out}/{{scene}}/{{frame:04d}}.png", "--jobs", "2",
                     "--report", str(report)]) == 0
    for (name, frame), image in reference.items():
        png = load_png(out / name / f"{frame:04d}.png")
        assert np.array_equal(png, np.round(np.clip(image, 0, 1) * 255).astype(np.uint8)), (name, frame)
    data = json.loads(report.read_text())
    assert data["failed"] == 0 and data["frames"] == len(reference)
    assert len({r["worker"] for r in data["results"]}) == 2  # both workers had jobs
    # again with --skip-existing: nothing is rendered, everything is reported as skipped
    assert cli.main(["render", str(path), "-o", f"{out}/{{scene}}/{{frame:04d}}.png", "--skip-existing",
                     "--report", str(report)]) == 0
    data = json.loads(report.read_text())
    assert data["jobs"] == 0 and data["skipped_frames"] == len(reference)


def test_failing_scene_is_reported_and_the_others_complete(tmp_path, capsys):
    broken = tmp_path / "broken.hdr"
    broken.write_bytes(b"#?RADIANCE\nthis is not an image\n")
    path = scene_list(tmp_path, frames=1, extra=f'[[scenes]]\nname = "broken"\nenvironment = "{broken.name}"\n')
    out = tmp_path / "out"
    report = tmp_path / "r.json"
    code = cli.main(["render", str(path), "-o", f"{out}/{{scene}}/{{frame}}.png", "--jobs", "2",
                     "--report", str(report)])
    assert code == 1
    err = capsys.readouterr().err
    assert "broken failed: environment" in err and "1 job(s) failed" in err
    assert sorted(p.parent.name + "/" + p.name for p in out.glob("*/*.png")) == [
        "cube-path/0.png", "cube-path/1.png", "cube-path/2.png", "gl-engine/0.png", "sphere-latlong/0.png",
        "teapot-cube/0.png", "torus-sphere/0.png"]
    data = json.loads(report.read_text())
    failed = [r for r in data["results"] if r["error"]]
    assert [r["name"] for r in failed] == ["broken"] and data["failed"] == 1


def test_frame_pattern_needed_and_bad_fields_rejected(tmp_path, capsys):
    path = scene_list(tmp_path, frames=2)
    assert cli.main(["render", str(path), "-o", f"{tmp_path}/{{scene}}.png"]) == 2
    assert "needs {frame}" in capsys.readouterr().err
    assert cli.main(["render", str(path), "-o", f"{tmp_path}/{{name}}/{{frame}}.png"]) == 2
    assert "unknown field" in capsys.readouterr().err
    bad = tmp_path / "bad.toml"
    bad.write_text('[[scenes]]\nname = "x"\nmapping = "nope"\n')
    assert cli.main(["render", str(bad), "-o", f"{tmp_path}/{{scene}}.png"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "scene 1" in err[0] and "mapping" in err[0]
    assert not list(tmp_path.glob("*.png"))
    one, two = tmp_path / "one.toml", tmp_path / "two.toml"  # both write their scene's output
    for scene in (one, two):
        scene.write_text('output = "same.png"\nsize = [8, 8]\n')
    assert cli.main(["render", str(one), str(two), "--jobs", "1"]) == 2
    assert "would both write" in capsys.readouterr().err
    assert not (tmp_path / "same.png").exists()


def test_json_scene_list_and_in_memory_environment(tmp_path):
    env = EnvMap.from_function(render.studio_environment, "latlong", 64)
    scenes = [{"name": "a", "object": "sphere", "size": [24, 24], "supersampling": 1, "tessellation": 16},
              {"name": "b", "object": "sphere", "size": [24, 24], "supersampling": 1, "tessellation": 16}]
    listed = tmp_path / "list.json"
    listed.write_text(json.dumps({"defaults": {"mapping": "latlong"}, "scenes": scenes}))
    loaded = batch.load_scenes([listed])
    assert [s.name for s in loaded] == ["a", "b"] and all(s.scene.mapping == "latlong" for s in loaded)
    # an EnvMap object travels once to each worker, by reference
    custom = [batch.BatchScene(s.name, render.Scene(**{**s.scene.__dict__, "environment": env}).validated(), 1)
              for s in loaded]
    jobs, _, envs = batch.plan_render(custom)
    assert list(envs) == ["env0"] and all(isinstance(j.scene.environment, batch.EnvRef) for j in jobs)
    here = frames_of(batch.render_many(custom))
    there = frames_of(batch.render_many(custom, jobs=1))
    assert here.keys() == there.keys() and all(np.array_equal(here[k], there[k]) for k in here)
    # the custom environment (64 wide) is not the built-in one (2048 wide)
    builtin = frames_of(batch.render_many(loaded))
    assert not np.array_equal(builtin[("a", 0)], here[("a", 0)])


KILLER = """
import os, signal
from OpenGL.GLUT import *

def display():
    os.kill(os.getpid(), signal.SIGKILL)

glutInit()
glutCreateWindow(b"killer")
glutDisplayFunc(display)
glutMainLoop()
"""


def test_run_many_same_frames_and_a_crashed_worker_loses_one_job(tmp_path):
    (tmp_path / "a_killer.py").write_text(KILLER)
    # after the killer, one worker runs them all on its reused contexts: display modes (buffer
    # options, an accumulation buffer), two windows, a program drawing on its own thread, seeded
    # random numbers
    programs = [str(tmp_path / "a_killer.py")] + [str(PROGRAMS / f"{name}.py") for name in (
        "sphere_map_quadrics", "display_modes", "multitexture", "glfw_two_windows", "glfw_render_thread",
        "random_stars", "accum_blur", "display_lists_attrib")]
    reference = {batch.program_name(p): runner.run(p, frames=2, size=(40, 30)).frames[-1][1] for p in programs[1:]}
    out = tmp_path / "out"
    results = list(batch.run_many(programs, output=f"{out}/{{program}}/{{frame:02d}}.png", jobs=1,
                                  frames=2, size=(40, 30)))
    by_name = {r.name: r for r in results}
    assert "SIGKILL" in by_name["a_killer"].error
    for name, frame in reference.items():
        assert by_name[name].ok, by_name[name].error
        assert by_name[name].paths == [f"{out}/{name}/00.png", f"{out}/{name}/01.png"]
        assert np.array_equal(load_png(out / name / "01.png"), frame), name  # a reused context, same pixels
    assert not (out / "a_killer").exists()


def test_run_cli_many_programs(tmp_path, capsys):
    out = tmp_path / "frames"
    code = cli.main(["run", str(PROGRAMS / "solids_keys_timer.py"), str(PROGRAMS / "texture_matrix_camera.py"),
                     "--size", "40x30", "-o", f"{out}/{{program}}.png", "--report", str(tmp_path / "r.json")])
    assert code == 0
    assert sorted(p.name for p in out.iterdir()) == ["solids_keys_timer.png", "texture_matrix_camera.png"]
    single = tmp_path / "single.png"
    assert cli.main(["run", str(PROGRAMS / "solids_keys_timer.py"), "--size", "40x30", "-o", str(single)]) == 0
    assert np.array_equal(load_png(single), load_png(out / "solids_keys_timer.png"))
    assert cli.main(["run", str(PROGRAMS / "*.py"), "-o", f"{out}/all.png", "--jobs", "2"]) == 2
    assert "needs {program}" in capsys.readouterr().err


def test_resume_after_kill(tmp_path):
    """Kill a batch once some outputs exist; a rerun with --skip-existing completes it, and
    every file is whole and equal to an uninterrupted render."""
    path = scene_list(tmp_path, frames=24, size=48)  # long enough to be killed mid-way on a fast machine
    out, ref = tmp_path / "out", tmp_path / "ref"
    pattern = f"{out}/{{scene}}/{{frame:04d}}.png"
    env = {**os.environ, "PYTHONPATH": f"{ROOT}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    process = subprocess.Popen([sys.executable, "-m", "glenv.cli", "render", str(path), "-o", pattern, "--jobs", "1"],
                               env=env, stderr=subprocess.DEVNULL, start_new_session=True)
    total = 24 * 4 + 3
    deadline = time.monotonic() + 60
    existing = []
    while time.monotonic() < deadline and process.poll() is None:
        existing = list(out.glob("*/[!.]*.png"))
        if existing:
            break
        time.sleep(0.02)
    assert process.poll() is None, "the batch finished before it could be killed"
    os.killpg(process.pid, signal.SIGKILL)  # the command and its worker, mid-batch
    process.wait()
    existing = list(out.glob("*/[!.]*.png"))  # not the temporary files a kill mid-write leaves
    assert 0 < len(existing) < total, f"{len(existing)} of {total} outputs when killed"
    report = tmp_path / "r.json"
    assert cli.main(["render", str(path), "-o", pattern, "--skip-existing", "--report", str(report)]) == 0
    data = json.loads(report.read_text())
    assert data["skipped_frames"] == len(existing) and data["frames"] == total - len(existing)
    assert cli.main(["render", str(path), "-o", f"{ref}/{{scene}}/{{frame:04d}}.png"]) == 0
    assert cli.main(["diff", str(ref), str(out)]) == 0  # every frame present and identical


def test_dask_checks_in_a_process_of_their_own():
    """tests/dask_cluster_checks.py under its own pytest: a dask Client leaves threads behind
    ("IO loop", "Dask-Offload"), which must not reach the other tests' process."""
    import importlib.util

    if importlib.util.find_spec("distributed") is None:
        pytest.skip("dask's distributed is not installed (pip install 'glenv[dist]')")
    env = {**os.environ, "PYTHONPATH": f"{ROOT}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider",
                           str(Path(__file__).parent / "dask_cluster_checks.py")],
                          env=env, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-2000:]
    assert done.stdout.strip().splitlines()[-1].startswith("3 passed"), done.stdout[-2000:]  # none skipped
