"""The Dask half of tests/test_batch.py, run by its test_dask_checks_in_a_process_of_their_own
in a pytest process of its own (a dask Client leaves threads behind in the process that used
it). A LocalCluster of 2 worker processes, 1 thread each, on the loopback interface."""
import numpy as np
import pytest

from glenv import batch, cli, render
from glenv.envmap import EnvMap
from glenv.imagediff import load_png
from test_batch import frames_of, scene_list

distributed = pytest.importorskip("distributed", reason="dask's distributed is not installed "
                                                         "(pip install 'glenv[dist]')")


@pytest.fixture(scope="module")
def one_process(tmp_path_factory):
    path = scene_list(tmp_path_factory.mktemp("scenes"))
    return path, frames_of(batch.render_many([path]))


@pytest.fixture(scope="module")
def dask_client():
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                                       dashboard_address=None)
    client = distributed.Client(cluster)
    yield client
    client.close()
    cluster.close()


def test_dask_cluster_gives_the_same_pixels(one_process, dask_client, tmp_path):
    path, reference = one_process
    got = frames_of(batch.render_many([path], client=dask_client, chunk=1))
    assert got.keys() == reference.keys()
    for key, image in reference.items():
        assert np.array_equal(got[key], image), key
    stats = batch.dask_stats(dask_client)
    assert len(stats) == 2 and all(len(per) == 1 and per[0]["contexts"] <= 2 for per in stats.values())
    # results written by the workers to a shared folder
    out = tmp_path / "shared"
    results = list(batch.render_many([path], output=f"{out}/{{scene}}/{{frame}}.png", client=dask_client))
    assert all(r.ok and not r.images for r in results)
    assert np.array_equal(load_png(out / "teapot-cube" / "1.png"),
                          np.round(np.clip(reference[("teapot-cube", 1)], 0, 1) * 255).astype(np.uint8))


def test_dask_scatters_environments_once(dask_client, monkeypatch):
    from distributed import Future

    env = EnvMap.from_function(render.studio_environment, "latlong", 32)
    scenes = [render.Scene(size=(16, 16), supersampling=1, object="sphere", tessellation=12, environment=env,
                           mapping="latlong", color=(1.0, c, 1.0)) for c in (1.0, 0.5, 0.2)]
    scattered, submitted = [], []
    real_scatter, real_submit = dask_client.scatter, dask_client.submit

    def scatter(data, **kwargs):
        scattered.append((data, kwargs))
        return real_scatter(data, **kwargs)

    def submit(func, job, ref, **kwargs):
        submitted.append((job, ref))
        return real_submit(func, job, ref, **kwargs)

    monkeypatch.setattr(dask_client, "scatter", scatter)
    monkeypatch.setattr(dask_client, "submit", submit)
    here = frames_of(batch.render_many(scenes))
    there = frames_of(batch.render_many(scenes, client=dask_client, chunk=1))
    assert here.keys() == there.keys() and all(np.array_equal(here[k], there[k]) for k in here)
    # the map went out once, to every worker; each task carries a reference, not the pixels
    assert len(scattered) == 1 and scattered[0][0] is env and scattered[0][1]["broadcast"] is True
    assert len(submitted) == 3
    for job, ref in submitted:
        assert isinstance(job.scene.environment, batch.EnvRef) and isinstance(ref, Future)


def test_scheduler_address_that_does_not_answer(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(batch, "CONNECT_TIMEOUT_S", 1)
    path = scene_list(tmp_path, frames=1)
    code = cli.main(["render", str(path), "-o", f"{tmp_path}/{{scene}}.png", "--scheduler", "tcp://127.0.0.1:9"])
    assert code != 0
    err = capsys.readouterr().err.strip().splitlines()
    assert err and "cannot connect" in err[-1]
