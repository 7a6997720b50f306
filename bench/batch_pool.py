"""In this process or in a pool of processes: what ``raster.render_many`` costs each way.

    python -m bench.batch_pool                                  # 600 frames of 64x64, in-process and 2 processes
    python -m bench.batch_pool --frames 40 --size 512x512 --processes 2 4
    python -m bench.batch_pool --processes --dask 2              # in-process against a local Dask cluster

A lit 9k-triangle torus seen from ``--frames`` cameras around it.  The
kernel variant is compiled (or loaded) before anything is timed; the pool's
figures include starting its workers, which is what a caller pays.  Prints
wall time and CPU time (this process, and the pool's children after they
exit), so a loaded machine, where the wall time says little, still shows
what each way costs.  ``docs/batch.md`` has the figures that chose the
default.
"""

from __future__ import annotations

import argparse
import os
import resource
import time

import numpy as np


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=600)
    parser.add_argument("--size", default="64x64")
    parser.add_argument("--processes", type=int, nargs="*", default=[2])
    parser.add_argument("--dask", type=int, metavar="WORKERS", default=0,
                        help="also on a local Dask cluster of WORKERS processes (its start-up timed apart)")
    args = parser.parse_args(argv)
    w, h = (int(v) for v in args.size.split("x"))

    import raster
    from raster import shapes

    pos, tris, normals = shapes.torus(1.0, 0.35, 96, 48)
    scene = raster.Scene([raster.Mesh(pos, tris, normals=normals,
                                      material=raster.Material(specular=(1, 1, 1), shininess=40))],
                         lights=[raster.Light()])
    cameras = raster.turntable(scene, args.frames, aspect=w / h)
    raster.render(scene, cameras[0], w, h)
    print(f"{args.frames} frames of {w}x{h}, {len(tris)} triangles, {os.cpu_count()} cores, "
          f"load {os.getloadavg()[0]:.1f}")
    for processes in [None] + args.processes:
        wall, cpu, children = time.perf_counter(), time.process_time(), _children_cpu()
        raster.render_many([(scene, cam) for cam in cameras], w, h, processes=processes, progress=False)
        wall, cpu, children = time.perf_counter() - wall, time.process_time() - cpu, _children_cpu() - children
        label = "in this process" if processes is None else f"{processes} processes"
        print(f"  {label:>16}: {wall:6.2f} s wall, {1000 * wall / args.frames:6.2f} ms/frame; "
              f"CPU {cpu:6.2f} s here + {children:6.2f} s in workers")
    if args.dask:
        _on_dask(args.dask, scene, cameras, w, h)
    print(f"load {os.getloadavg()[0]:.1f} at the end")


def _on_dask(workers: int, scene, cameras, w: int, h: int) -> None:
    import raster
    from distributed import Client, LocalCluster

    start = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=50) as cluster, Client(cluster) as client:
        started = time.perf_counter() - start
        jobs = [(scene, cam) for cam in cameras]
        for run in ("first", "second"):  # the first includes each worker's import and kernel loading
            wall = time.perf_counter()
            raster.render_many(jobs, w, h, client=client, progress=False)
            wall = time.perf_counter() - wall
            print(f"  {f'dask, {workers} workers':>16}: {wall:6.2f} s wall, {1000 * wall / len(jobs):6.2f} ms/frame "
                  f"({run} batch; the cluster took {started:.1f} s to start)")


if __name__ == "__main__":
    main()
