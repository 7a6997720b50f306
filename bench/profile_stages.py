"""Where a frame's time goes: per-stage timings of ``raster.pipeline.draw``.

    python -m bench.profile_stages                       # 1M torus, 512x512, 10 frames
    python -m bench.profile_stages --triangles 100000 --size 1920x1080 --frames 20
    python -m bench.profile_stages --scene fill-back-to-front
    python -m bench.profile_stages --scene cubes --triangles 1000   # 1,000 cube draws through raster.gl
    python -m bench.profile_stages --scene lit --triangles 1000     # the lit torus through raster.gl

Nothing in ``raster/`` or ``kernels/`` is edited: while a ``StageTimer`` is
active, every function defined in ``raster.pipeline`` is replaced (as a
module global, which ``draw`` looks up at call time) by a timing wrapper,
and the kernel modules ``raster.pipeline`` imports (``vertex``, ``binning``,
``setup_kernel``, ``raster_kernel``...) are replaced *in pipeline's
namespace only* by proxies whose callables are timed.  The kernels' own
globals are untouched, so jitted code never sees a wrapper.  The
framebuffer's ``clear`` is timed too.

Each entry gets its inclusive time and its self time (inclusive minus the
timed calls made inside it), summed per frame; the table shows the median
over frames.  Stages appear indented under the stage that called them.

The first frame (compilation, or loading from Numba's cache) is shown apart
from the steady frames; ``bench.probe`` uses the same timer to split the
first frame of a fresh process by stage.
"""

from __future__ import annotations

import argparse
import functools
import os
import statistics
import time
import types
from collections import defaultdict

os.environ.setdefault("NUMBA_NUM_THREADS", "2")


class _Proxy(types.ModuleType):
    """A stand-in for a kernel module in pipeline's namespace: callables timed, the rest passed through."""

    def __init__(self, module, timer, prefix):
        super().__init__(module.__name__)
        object.__setattr__(self, "_module", module)
        object.__setattr__(self, "_timer", timer)
        object.__setattr__(self, "_prefix", prefix)
        object.__setattr__(self, "_wrapped", {})

    def __getattr__(self, name):
        value = getattr(self._module, name)
        if not callable(value) or isinstance(value, type):
            return value
        wrapped = self._wrapped.get(name)
        if wrapped is None:
            wrapped = self._wrapped[name] = self._timer.wrap(value, f"{self._prefix}.{name}")
        return wrapped


class StageTimer:
    """Times the stages of ``raster.pipeline.draw`` while active (a context manager).

    Use ``with timer.frame():`` around each frame; ``timer.frames`` is then a
    list of ``{name: (inclusive, self, depth)}`` dicts, one per frame.
    """

    def __init__(self):
        self.frames: list[dict] = []
        self._stack: list[list] = []  # [name, start, child_time]
        self._current: dict | None = None
        self._order: dict[str, int] = {}
        self._saved: list = []

    # -- wrapping
    def wrap(self, fn, name):
        timer = self

        @functools.wraps(fn)
        def timed(*args, **kwargs):
            if timer._current is None:
                return fn(*args, **kwargs)
            timer._order.setdefault(name, len(timer._order))
            entry = [name, time.perf_counter(), 0.0]
            timer._stack.append(entry)
            try:
                return fn(*args, **kwargs)
            finally:
                elapsed = time.perf_counter() - entry[1]
                timer._stack.pop()
                depth = len(timer._stack)
                if timer._stack:
                    timer._stack[-1][2] += elapsed
                inc, own, _ = timer._current.get(name, (0.0, 0.0, depth))
                timer._current[name] = (inc + elapsed, own + elapsed - entry[2], depth)

        return timed

    def __enter__(self):
        from raster import framebuffer, pipeline

        for name, value in list(vars(pipeline).items()):
            if isinstance(value, types.FunctionType) and value.__module__ == pipeline.__name__:
                self._patch(pipeline, name, self.wrap(value, name if name == "draw" else f"pipeline.{name}"))
            elif isinstance(value, types.ModuleType) and value.__name__.startswith("kernels."):
                self._patch(pipeline, name, _Proxy(value, self, value.__name__))
        self._patch(framebuffer.Framebuffer, "clear", self.wrap(framebuffer.Framebuffer.clear, "Framebuffer.clear"))
        return self

    def _patch(self, owner, name, value):
        self._saved.append((owner, name, getattr(owner, name)))
        setattr(owner, name, value)

    def __exit__(self, *exc):
        for owner, name, value in reversed(self._saved):
            setattr(owner, name, value)
        self._saved.clear()

    # -- frames
    class _Frame:
        def __init__(self, timer):
            self.timer = timer

        def __enter__(self):
            self.timer._current = {}
            self.t0 = time.perf_counter()

        def __exit__(self, *exc):
            total = time.perf_counter() - self.t0
            self.timer._current["frame"] = (total, total - sum(
                inc for inc, _, depth in self.timer._current.values() if depth == 0), -1)
            self.timer.frames.append(self.timer._current)
            self.timer._current = None

    def frame(self):
        return StageTimer._Frame(self)

    # -- results
    def medians(self, frames=None) -> list[tuple[str, float, float, int]]:
        """(name, median inclusive, median self, depth) in first-call order; 'frame' first."""
        frames = self.frames if frames is None else frames
        names = ["frame"] + sorted(self._order, key=self._order.get)
        out = []
        for name in names:
            inc = [f.get(name, (0.0, 0.0, 0))[0] for f in frames]
            own = [f.get(name, (0.0, 0.0, 0))[1] for f in frames]
            depth = next((f[name][2] for f in frames if name in f), 0)
            if any(inc):
                out.append((name, statistics.median(inc), statistics.median(own), depth))
        return out

    def table(self, frames=None, title="") -> str:
        rows = self.medians(frames)
        total = rows[0][1] if rows else 0.0
        lines = [f"{title}", f"{'stage':<44} {'inclusive':>11} {'self':>11} {'share':>7}"]
        for name, inc, own, depth in rows:
            label = "frame (untimed glue: %.2f ms)" % (own * 1e3) if name == "frame" else "  " * depth + name
            lines.append(f"{label:<44} {inc * 1e3:9.2f} ms {own * 1e3:8.2f} ms {inc / total:7.1%}")
        return "\n".join(lines)

    def first_call(self) -> dict[str, float]:
        """Inclusive seconds per stage in the first frame (compile or cache load + one run)."""
        return {name: v[0] for name, v in self.frames[0].items()} if self.frames else {}


def make_scene(scene: str, width: int, height: int, triangles: int):
    from bench import scenes

    if scene == "torus":
        return scenes.RasterMesh(width, height, triangles)
    if scene in ("fill-back-to-front", "fill-front-to-back"):
        return scenes.RasterFill(width, height, 32, scene[5:].replace("-", "_"))
    if scene == "cubes":  # the 1,000 small draws through raster.gl (``--triangles`` is the cube count)
        return scenes.RasterGL(scenes.cubes_frame, scenes.cubes_setup, width, height, (triangles,))
    if scene == "lit":  # the lit Gouraud torus through raster.gl
        return scenes.RasterGL(scenes.lit_mesh_frame, scenes.lit_mesh_setup, width, height, (triangles,))
    raise SystemExit(f"unknown scene {scene!r}: torus, fill-back-to-front, fill-front-to-back, cubes, lit")


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m bench.profile_stages", description=__doc__.split("\n\n")[0])
    p.add_argument("--scene", default="torus", help="torus (default), fill-back-to-front, fill-front-to-back, "
                   "cubes (--triangles cubes drawn through raster.gl), lit (the lit torus through raster.gl)")
    p.add_argument("--triangles", type=int, default=1_000_000)
    p.add_argument("--size", default="512x512", help="WIDTHxHEIGHT (default 512x512)")
    p.add_argument("--frames", type=int, default=10)
    a = p.parse_args(argv)
    width, height = (int(v) for v in a.size.lower().split("x"))
    t0 = time.perf_counter()
    scene = make_scene(a.scene, width, height, a.triangles)
    print(f"scene {a.scene}, {a.triangles:,} triangles requested, {width}x{height}: "
          f"built in {time.perf_counter() - t0:.2f} s")
    with StageTimer() as timer:
        for _ in range(a.frames + 1):
            with timer.frame():
                scene.frame()
    print(timer.table(timer.frames[:1], "first frame (compile or cache load):"))
    print()
    print(timer.table(timer.frames[1:], f"median of {a.frames} frames:"))
    try:
        import numba

        print(f"\nNUMBA_NUM_THREADS={numba.config.NUMBA_NUM_THREADS}, threading layer {numba.threading_layer()}, "
              f"load average {os.getloadavg()[0]:.2f}")
    except (ImportError, ValueError):
        pass


if __name__ == "__main__":
    main()
