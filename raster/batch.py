"""Many frames at once: ``render_many`` and ``iter_frames``.

A batch is a sequence of jobs, each a scene seen by a camera at a size with
``render`` options.  Frames come back in the order of the jobs, wherever they
were rendered:

- **in this process** (the default).  The kernels already run in parallel
  over the frame's tiles on every core, so a frame of a few tiles or more
  keeps the cores busy by itself.
- **in a pool of local processes** (``processes=N``), each given
  ``cores // N`` Numba threads.  It pays only for many small frames (one
  64x64 tile gives the tile loop nothing to share), where the per-frame
  Python work dominates.  Workers are started with ``spawn`` (the OpenMP
  threading layer does not survive ``fork``), each import costs about a
  second, and the first job is rendered here first so that its kernel
  variant is compiled once and loaded from the disk cache by the workers
  rather than compiled in each.  The figures that chose the default are in
  ``docs/batch.md``.
- **on a Dask distributed cluster**, when given a ``distributed.Client``.
  Scenes are scattered once to every worker (so a view of a shared scene
  does not ship the meshes again, and the scene survives the loss of a
  worker) and each frame is a task with ``retries``: a frame whose task
  raises is computed again, and one whose worker dies is rescheduled by the
  scheduler on another.  Workers compile or load the kernels themselves.

A job's scene may also be a zero-argument callable returning the scene, which
is then built where the frame is rendered (for the process pool it must be
picklable: a module-level function; Dask pickles closures too).
"""

from __future__ import annotations

import inspect
import os
import uuid
from collections import deque
from dataclasses import dataclass, field

from .framebuffer import _check_size
from .scene import Camera, Frame, Mesh, Scene, render


@dataclass
class Job:
    """One frame of a batch: ``scene`` seen by ``camera`` at ``width`` x ``height``.

    ``scene`` is anything ``render`` takes (a ``Scene``, a ``Mesh``, a list
    of meshes, a model path, loaded where the frame is rendered, or a trimesh
    object) or a zero-argument callable that builds one there.  ``camera``
    None is ``render``'s: a model's own camera, else ``Camera.framing`` of
    the scene's bounds.  ``width``/``height``
    None take the batch's; ``options`` are ``render`` keywords that override
    the batch's for this job.
    """

    scene: object
    camera: Camera | None = None
    width: int | None = None
    height: int | None = None
    options: dict = field(default_factory=dict)


def render_job(scene, camera, width: int, height: int, options: dict) -> Frame:
    """Render one job; the function every worker runs (so it is importable by name)."""
    if _is_builder(scene):
        scene = scene()
    return render(scene, camera, width, height, **options)


def _is_builder(scene) -> bool:
    return callable(scene) and not isinstance(scene, (Scene, Mesh))


def _check_scene(i: int, scene) -> None:
    """The scene's type, without loading a model path here (it is loaded where the frame renders)."""
    from . import models

    if not (isinstance(scene, (Scene, Mesh, list, tuple)) or models.is_source(scene) or _is_builder(scene)):
        raise TypeError(f"jobs[{i}].scene must be a raster.Scene, a Mesh, a list of them, a model path, a trimesh "
                        f"object or a callable that builds one, got {type(scene).__name__}")


_RENDER_KEYWORDS = inspect.signature(render)


def _tasks(jobs, width, height, options) -> list[tuple]:
    """Each job as the arguments of ``render_job``, checked here so errors name the job."""
    if isinstance(jobs, (Job, Scene, Mesh)):
        raise TypeError("jobs must be a sequence of jobs; wrap a single job in a list")
    tasks = []
    for i, job in enumerate(jobs):
        if isinstance(job, tuple) and len(job) == 2:
            job = Job(*job)
        elif not isinstance(job, Job):
            job = Job(job)
        if job.camera is not None and not isinstance(job.camera, Camera):
            raise TypeError(f"jobs[{i}].camera must be a raster.Camera or None, got {type(job.camera).__name__}")
        w = _check_size(f"jobs[{i}].width", job.width if job.width is not None else width)
        h = _check_size(f"jobs[{i}].height", job.height if job.height is not None else height)
        if not isinstance(job.options, dict):
            raise TypeError(f"jobs[{i}].options must be a dict, got {type(job.options).__name__}")
        merged = {**options, **job.options}
        try:
            _RENDER_KEYWORDS.bind_partial(**merged)
        except TypeError as exc:
            raise TypeError(f"jobs[{i}].options: {exc}") from None
        _check_scene(i, job.scene)
        tasks.append((job.scene, job.camera, w, h, merged))
    return tasks


def _name_job(exc: BaseException, i: int) -> BaseException:
    if hasattr(exc, "add_note"):
        exc.add_note(f"raised while rendering jobs[{i}]")
    return exc


def _windowed(submit, tasks, window: int, first: int = 0):
    """Submit ``tasks`` through ``submit``, at most ``window`` in flight, and yield results in order.

    The window bounds how many finished frames wait in memory for an earlier
    one, while keeping every worker busy.  ``first`` is the job number of
    ``tasks[0]`` (for ``submit`` and error notes).
    """
    pending = deque()
    todo = iter(enumerate(tasks, start=first))
    try:
        for i, task in todo:
            pending.append((i, submit(i, task)))
            if len(pending) >= window:
                break
        while pending:
            i, fut = pending.popleft()
            try:
                frame = fut.result()
            except Exception as exc:
                raise _name_job(exc, i)
            for j, task in todo:
                pending.append((j, submit(j, task)))
                break
            yield frame
    finally:
        for _, fut in pending:
            fut.cancel()


def _here(tasks):
    for i, task in enumerate(tasks):
        try:
            frame = render_job(*task)
        except Exception as exc:
            raise _name_job(exc, i)
        yield frame


# --- a pool of local processes ---------------------------------------------

_WORKER_SCENES: list = []


def _pool_init(threads: int, scenes: list) -> None:
    """Each pool worker: its share of the cores for Numba, and the batch's scenes, sent once."""
    import numba

    numba.set_num_threads(threads)
    _WORKER_SCENES[:] = scenes


def _pool_render(scene_index: int, camera, width: int, height: int, options: dict) -> Frame:
    return render_job(_WORKER_SCENES[scene_index], camera, width, height, options)


def _unique(tasks) -> tuple[list, list[int]]:
    """The distinct scene objects of the tasks and each task's index into them (by identity)."""
    scenes, index, where = [], {}, []
    for scene, *_ in tasks:
        if id(scene) not in index:
            index[id(scene)] = len(scenes)
            scenes.append(scene)
        where.append(index[id(scene)])
    return scenes, where


def _in_pool(tasks, processes: int):
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    if not tasks:
        return
    # The first frame here: its kernel variant is compiled once, the workers load it from disk.
    yield from _here(tasks[:1])
    if len(tasks) == 1:
        return
    scenes, where = _unique(tasks)
    threads = max(1, (os.cpu_count() or 1) // processes)
    with ProcessPoolExecutor(processes, mp_context=multiprocessing.get_context("spawn"),
                             initializer=_pool_init, initargs=(threads, scenes)) as pool:
        def submit(i, task):
            return pool.submit(_pool_render, where[i], *task[1:])

        yield from _windowed(submit, tasks[1:], 4 * processes, first=1)


# --- a Dask distributed cluster ----------------------------------------------

def _on_cluster(tasks, client, retries: int):
    scenes, where = _unique(tasks)
    # Built objects are scattered to every worker; callables travel with their task (they are small).
    shared = [scene if _is_builder(scene) else client.scatter(scene, broadcast=True, hash=False) for scene in scenes]
    batch = uuid.uuid4().hex[:8]
    window = max(8, 2 * sum(client.nthreads().values()))

    def submit(i, task):
        return client.submit(render_job, shared[where[i]], *task[1:], key=f"raster-frame-{i}-{batch}",
                             retries=retries, pure=False)

    yield from _windowed(submit, tasks, window)


def _progress(frames, total: int, progress):
    from tqdm.auto import tqdm

    # disable=None is tqdm's own rule: no bar when stderr is not a terminal.  Left to itself, the bar is
    # only for work that lasts: nothing is drawn in the first second.
    disable, delay = (None, 1.0) if progress is None else (not progress, 0.0)
    with tqdm(frames, total=total, unit="frame", disable=disable, delay=delay, leave=False) as bar:
        yield from bar


def iter_frames(jobs, width: int = 640, height: int = 480, *, client=None, processes: int | None = None,
                retries: int = 2, progress: bool | None = None, **options):
    """Yield the Frame of each job, in order, as soon as it and those before it are done.

    ``jobs``: ``Job``s, ``(scene, camera)`` pairs or bare scenes (framed
    automatically).  ``width``/``height`` and the ``render`` keywords in
    ``options`` apply to every job that does not set its own.  ``client``: a
    ``distributed.Client`` to render on its cluster, each frame with
    ``retries`` further attempts if its task fails.  ``processes``: None or
    1 renders here; N >= 2 in N local worker processes (docs/batch.md says
    when that pays: on 2 cores, never).  ``progress``: a tqdm bar on stderr;
    None shows it only on a terminal and only after a second, False never.
    """
    tasks = _tasks(jobs, width, height, options)
    if isinstance(retries, bool) or not isinstance(retries, int) or retries < 0:
        raise ValueError(f"retries must be a non-negative integer, got {retries!r}")
    if client is not None:
        if not hasattr(client, "scatter") or not hasattr(client, "submit"):
            raise TypeError(f"client must be a distributed.Client, got {type(client).__name__}")
        if processes is not None:
            raise ValueError("processes applies to local rendering; with a client the cluster decides")
        frames = _on_cluster(tasks, client, retries)
    elif processes is None or processes == 1:
        frames = _here(tasks)
    elif isinstance(processes, bool) or not isinstance(processes, int) or processes < 1:
        raise ValueError(f"processes must be a positive integer or None, got {processes!r}")
    else:
        frames = _in_pool(tasks, processes)
    return _progress(frames, len(tasks), progress)


def render_many(jobs, width: int = 640, height: int = 480, *, client=None, processes: int | None = None,
                retries: int = 2, progress: bool | None = None, **options) -> list[Frame]:
    """Render every job and return their Frames in the order of ``jobs``.

    The arguments are those of ``iter_frames``: for example
    ``render_many([(scene, cam) for cam in cameras], 320, 240, shading="phong")``
    or, on a cluster, ``render_many(jobs, client=distributed.Client(...))``.
    """
    return list(iter_frames(jobs, width, height, client=client, processes=processes, retries=retries,
                            progress=progress, **options))
