"""Many frames at once (raster.batch): order, equality with single renders, a local pool, a Dask cluster losing a task."""

import sys

import numpy as np
import pytest

import raster
from raster import shapes

W, H = 64, 48


def _torus(shift=0.0, colour=(0.8, 0.6, 0.2)):
    pos, tris, normals = shapes.torus(1.0, 0.35, 32, 16)
    mesh = raster.Mesh(pos, tris, normals=normals, transform=raster.translate(shift, 0, 0),
                       material=raster.Material(diffuse=colour))
    return raster.Scene([mesh], lights=[raster.Light(position=(0.3, 1.0, 0.6, 0.0))])


SCENE = _torus()
CAMERAS = raster.turntable(SCENE, 6, aspect=W / H)


def _same(a: raster.Frame, b: raster.Frame) -> None:
    np.testing.assert_array_equal(a.color, b.color)
    np.testing.assert_array_equal(a.depth, b.depth)


def _views_differ(frames) -> None:
    for a, b in zip(frames[:-1], frames[1:]):
        assert (a.color != b.color).any()


def test_frames_come_back_in_order_and_equal_single_renders():
    jobs = [(SCENE, cam) for cam in CAMERAS]
    frames = raster.render_many(jobs, W, H, shading="phong")
    assert len(frames) == len(CAMERAS)
    for cam, frame in zip(CAMERAS, frames):
        _same(frame, raster.render(SCENE, cam, W, H, shading="phong"))
    _views_differ(frames)


def test_jobs_set_their_own_size_options_and_scene_or_are_framed_automatically():
    other = _torus(shift=2.0, colour=(0.1, 0.4, 0.9))
    jobs = [raster.Job(SCENE, CAMERAS[0], width=40, height=30),
            raster.Job(other, CAMERAS[1], options=dict(background=(0.5, 0.0, 0.0))),
            other,                                    # a bare scene: framed by Camera.framing
            raster.Job(lambda: other, CAMERAS[2])]    # built where it renders
    frames = raster.render_many(jobs, W, H, background=(0.1, 0.1, 0.1))
    bg = dict(background=(0.1, 0.1, 0.1))
    _same(frames[0], raster.render(SCENE, CAMERAS[0], 40, 30, **bg))
    _same(frames[1], raster.render(other, CAMERAS[1], W, H, background=(0.5, 0.0, 0.0)))
    _same(frames[2], raster.render(other, raster.Camera.framing(other.bounds(), W / H), W, H, **bg))
    _same(frames[3], raster.render(other, CAMERAS[2], W, H, **bg))


@pytest.fixture(scope="module")
def model_paths(tmp_path_factory):
    """Two small model files (a PLY box with vertex colours, an STL sphere) made by trimesh."""
    trimesh = pytest.importorskip("trimesh")
    folder = tmp_path_factory.mktemp("models")
    box = trimesh.creation.box((1.0, 2.0, 0.5))
    box.visual.vertex_colors = np.tile([200, 80, 40, 255], (len(box.vertices), 1)).astype(np.uint8)
    box.export(folder / "box.ply")
    trimesh.creation.icosphere(2, 1.0).export(folder / "ball.stl")
    return [str(folder / "box.ply"), str(folder / "ball.stl")]


def test_many_models_by_path_each_loaded_where_it_renders(model_paths):
    frames = raster.render_many(model_paths, W, H, shading="phong")
    for path, frame in zip(model_paths, frames):
        _same(frame, raster.render(path, None, W, H, shading="phong"))
    assert (frames[0].color != frames[1].color).any()


def test_iter_frames_yields_lazily():
    frames = raster.iter_frames([(SCENE, cam) for cam in CAMERAS], W, H)
    _same(next(frames), raster.render(SCENE, CAMERAS[0], W, H))
    frames.close()


@pytest.mark.parametrize("jobs, kwargs, error, match", [
    ([(SCENE, "camera")], {}, TypeError, r"jobs\[0\]\.camera"),
    ([(SCENE, CAMERAS[0]), raster.Job(SCENE, width=0)], {}, ValueError, r"jobs\[1\]\.width"),
    ([raster.Job(SCENE, CAMERAS[0], height=2.5)], {}, TypeError, r"jobs\[0\]\.height"),
    ([raster.Job(SCENE, options=dict(shadng="phong"))], {}, TypeError, r"jobs\[0\]\.options"),
    ([(SCENE, CAMERAS[0]), (42, CAMERAS[0])], {}, TypeError, "scene"),
    (raster.Job(SCENE), {}, TypeError, "sequence"),
    ([(SCENE, CAMERAS[0])], dict(processes=0), ValueError, "processes"),
    ([(SCENE, CAMERAS[0])], dict(retries=-1), ValueError, "retries"),
    ([(SCENE, CAMERAS[0])], dict(client=object()), TypeError, "client"),
])
def test_bad_jobs_are_refused_before_anything_renders(jobs, kwargs, error, match):
    with pytest.raises(error, match=match):
        raster.render_many(jobs, W, H, **kwargs)


def test_an_error_in_a_job_names_the_job():
    def broken():
        raise RuntimeError("no such model")

    with pytest.raises(RuntimeError, match="no such model") as info:
        raster.render_many([(SCENE, CAMERAS[0]), raster.Job(broken, CAMERAS[1])], W, H)
    if sys.version_info >= (3, 11):  # exception notes
        assert "raised while rendering jobs[1]" in info.value.__notes__


def test_renders_in_several_threads_at_once_equal_single_renders():
    """A Dask worker runs tasks in threads: renders at once must not share setup's workspace (it crashed)."""
    from concurrent.futures import ThreadPoolExecutor

    scenes = [SCENE, _torus(shift=0.4, colour=(0.2, 0.5, 0.9))]
    jobs = [(scenes[i % 2], CAMERAS[i % len(CAMERAS)]) for i in range(24)]
    with ThreadPoolExecutor(4) as pool:
        frames = list(pool.map(lambda job: raster.render(job[0], job[1], W, H), jobs))
    for (scene, cam), frame in zip(jobs, frames):
        _same(frame, raster.render(scene, cam, W, H))


@pytest.mark.slow
def test_a_local_process_pool_gives_the_same_frames_in_order():
    jobs = [(SCENE, cam) for cam in CAMERAS] + [(_torus(shift=1.0), CAMERAS[0])]
    frames = raster.render_many(jobs, W, H, processes=2)
    for (scene, cam), frame in zip(jobs, frames):
        _same(frame, raster.render(scene, cam, W, H))
    # A job that fails in a worker is named by its place in the batch.
    with pytest.raises(ValueError, match="depth_func") as info:
        raster.render_many(jobs[:2] + [raster.Job(SCENE, CAMERAS[0], options=dict(depth_func="nosuch"))], W, H,
                           processes=2)
    if sys.version_info >= (3, 11):
        assert "raised while rendering jobs[2]" in info.value.__notes__


# --- a Dask distributed cluster ----------------------------------------------------


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("distributed")
    # The kernel variant compiles here once; the workers load it from Numba's disk cache.
    raster.render(SCENE, CAMERAS[0], W, H)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=50) as cluster, distributed.Client(cluster) as c:
        yield c


def _fails_once(marker, how):
    """A scene builder whose first attempt fails (raises, or kills its worker process), leaving ``marker``."""
    scene = SCENE

    def build():
        import os

        with open(marker, "a") as attempts:
            attempts.write("attempt\n")
        if sum(1 for _ in open(marker)) == 1:
            if how == "raise":
                raise RuntimeError("first attempt fails")
            os._exit(3)  # the worker dies mid-task
        return scene

    return build


@pytest.mark.slow
def test_cluster_returns_frames_in_order_and_retries_a_task_that_raised(client, tmp_path):
    marker = tmp_path / "raised"
    jobs = [(SCENE, cam) for cam in CAMERAS]
    jobs[2] = raster.Job(_fails_once(str(marker), "raise"), CAMERAS[2])
    with pytest.raises(RuntimeError, match="first attempt fails"):
        raster.render_many(jobs, W, H, client=client, retries=0)  # without retries the frame is lost
    marker.unlink()
    frames = raster.render_many(jobs, W, H, client=client, retries=2)
    assert marker.read_text().count("attempt") == 2
    for cam, frame in zip(CAMERAS, frames):
        _same(frame, raster.render(SCENE, cam, W, H))
    _views_differ(frames)


@pytest.mark.slow
def test_cluster_survives_a_worker_that_dies(client, tmp_path):
    marker = tmp_path / "killed"
    jobs = [(SCENE, cam) for cam in CAMERAS]
    jobs[4] = raster.Job(_fails_once(str(marker), "kill"), CAMERAS[4])
    frames = raster.render_many(jobs, W, H, client=client)
    assert marker.read_text().count("attempt") == 2
    for cam, frame in zip(CAMERAS, frames):
        _same(frame, raster.render(SCENE, cam, W, H))


@pytest.mark.slow
def test_an_animation_and_the_cli_render_on_the_cluster(client, tmp_path):
    import imageio.v3 as iio

    from raster.cli import main

    out = raster.animate(SCENE, CAMERAS[:3], W, H, tmp_path / "spin.gif", client=client)
    frames = iio.imread(out, index=None)
    for cam, got in zip(CAMERAS, frames):
        np.testing.assert_array_equal(got, raster.render(SCENE, cam, W, H).color[..., :3])
    trimesh = pytest.importorskip("trimesh")
    ply = tmp_path / "box.ply"
    trimesh.creation.box((1.0, 2.0, 0.5)).export(ply)
    gif = tmp_path / "box.gif"
    assert main(["render", str(ply), "--turntable", "3", "--size", "64x48", "-o", str(gif), "--quiet",
                 "--scheduler", client.scheduler.address]) == 0
    assert iio.imread(gif, index=None).shape == (3, 48, 64, 3)
    assert client.status == "running"  # the CLI closed its own client, not this one


@pytest.mark.slow
def test_cluster_renders_models_by_path(client, model_paths):
    frames = raster.render_many(model_paths, W, H, client=client)
    for path, frame in zip(model_paths, frames):
        _same(frame, raster.render(path, None, W, H))
