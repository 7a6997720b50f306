"""What one small draw costs in raster.gl: the 1,000-cube scene's calls, one by one.

    python -m bench.draw_calls                 # 512x512, process time, medians
    python -m bench.draw_calls --size 1920x1080

The cube scene (``bench.scenes.cubes_frame``) makes, per cube, glPushMatrix,
glTranslatef, glRotatef, glDrawElements and glPopMatrix, then one flush sends
the batch through ``raster.pipeline.draw``.  This prints the process time of
each call (repeated on one context; queued draws are dropped now and then so
that no flush happens), of the whole loop per cube, of the flush without the
pipeline (``pipeline.draw`` replaced by a no-op) and of the pipeline draw of
the batch.  Process time, not wall time, so that other work on a shared
machine counts less; run it with ``NUMBA_NUM_THREADS=1`` to compare kernels.
"""

from __future__ import annotations

import argparse
import copy
import statistics
import time


def _per_call(fn, number: int, repeat: int = 5) -> float:
    """Median process seconds of one ``fn()`` over ``repeat`` runs of ``number`` calls."""
    runs = []
    for _ in range(repeat):
        t = time.process_time()
        for _ in range(number):
            fn()
        runs.append((time.process_time() - t) / number)
    return statistics.median(runs)


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m bench.draw_calls", description=__doc__.split("\n\n")[0])
    p.add_argument("--size", default="512x512", help="WIDTHxHEIGHT (default 512x512)")
    p.add_argument("--count", type=int, default=1000, help="cubes per frame (default 1000)")
    a = p.parse_args(argv)
    width, height = (int(v) for v in a.size.lower().split("x"))

    import raster.gl as gl
    from raster import pipeline
    from bench import scenes

    ctx = gl.Context(width, height)
    with ctx:
        prepared = scenes.cubes_setup(gl, gl, width, height, a.count)
        scenes.cubes_frame(gl, gl, width, height, a.count, prepared)  # state, and compile or load the kernels
        ctx.flush()
        pos, idx, colors, placements = prepared
        n = idx.size

        queued = [0]

        def drop_queue():
            # A frame's worth of draws dropped as a flush would, without drawing them (repeated
            # draws of one mesh join one run: count the draws, not the segments).
            queued[0] += 1
            if queued[0] >= a.count:
                ctx._segments.clear()
                ctx._run = None
                queued[0] = 0

        def push_pop():
            gl.glPushMatrix()
            gl.glPopMatrix()

        def draw():
            gl.glDrawElements(gl.GL_TRIANGLES, n, gl.GL_UNSIGNED_INT, idx)
            drop_queue()

        def cubes():
            for x, y, z, angle in placements:
                gl.glPushMatrix()
                gl.glTranslatef(x, y, z)
                gl.glRotatef(angle, 1.0, 1.0, 0.0)
                gl.glDrawElements(gl.GL_TRIANGLES, n, gl.GL_UNSIGNED_INT, idx)
                gl.glPopMatrix()

        rows = [("glPushMatrix + glPopMatrix", _per_call(push_pop, 20_000))]
        gl.glPushMatrix()
        rows.append(("glTranslatef", _per_call(lambda: gl.glTranslatef(0.0, 0.0, 0.0), 20_000)))
        rows.append(("glRotatef", _per_call(lambda: gl.glRotatef(0.0, 1.0, 1.0, 0.0), 20_000)))
        gl.glPopMatrix()
        rows.append(("glDrawElements (queued)", _per_call(draw, 20_000)))
        ctx._segments.clear()
        ctx._batch_key = ctx._batch_state = None

        def loop():
            cubes()
            ctx._segments.clear()
            ctx._run = None

        rows.append(("one cube: the five calls", _per_call(loop, 3) / len(placements)))

        # The batch as a frame leaves it, flushed with and without the pipeline.
        cubes()
        segments, key, state = list(ctx._segments), ctx._batch_key, ctx._batch_state
        ctx._segments.clear()
        ctx._batch_key = ctx._batch_state = None

        def flush():
            ctx._segments, ctx._batch_key, ctx._batch_state = list(segments), key, copy.copy(state)
            ctx.flush()

        real_draw = pipeline.draw
        pipeline.draw = lambda *args, **kwargs: None
        try:
            rows.append(("flush without the pipeline", _per_call(flush, 20)))
        finally:
            pipeline.draw = real_draw
        rows.append(("flush with pipeline.draw", _per_call(flush, 10)))

    print(f"{a.count:,} cubes at {width}x{height}, process time, median of 5 runs:")
    for name, seconds in rows:
        value = f"{seconds * 1e6:8.2f} us" if seconds < 1e-3 else f"{seconds * 1e3:8.2f} ms"
        print(f"  {name:32s} {value}")


if __name__ == "__main__":
    main()
