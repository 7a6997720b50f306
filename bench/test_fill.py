"""Fill: 32 full-screen depth-tested Gouraud layers at 1024x1024, and the machine's plain fill limit."""

import pytest

from bench import report, scenes
from bench.fill_limit import PlainFill

LAYERS = 32
SIZE = 1024


@pytest.mark.quick
def test_plain_fill_limit(benchmark):
    """A plain Numba depth-tested fill of a row-major 1080p buffer: the limit to compare with."""
    fill = PlainFill(layers=LAYERS)
    fill.reset()
    fill.frame()  # compile
    assert fill.check(), "the plain fill kernel did not write every pixel"
    benchmark.pedantic(fill.frame, setup=fill.reset, rounds=report.rounds(20), warmup_rounds=1, iterations=1)
    stats = benchmark.stats.stats
    report.record("fill", f"plain fill limit: Numba kernel, {fill.width}x{fill.height} row-major uint32 colour "
                  f"+ float32 depth, {LAYERS} depth-tested layers of one colour",
                  fill.pixels / stats.median, unit="pix/s", limit=True,
                  note=f"median {stats.median * 1e3:.1f} ms per {LAYERS} layers, best round "
                       f"{fill.pixels / stats.min / 1e9:.2f} Gpix/s; no llvmpipe counterpart")


@pytest.mark.quick
@pytest.mark.parametrize("order", ["back_to_front", "front_to_back"])
def test_fill_layers(compare, order):
    ours = scenes.RasterFill(SIZE, SIZE, LAYERS, order)
    compare(f"{LAYERS} full-screen Gouraud layers, {SIZE}x{SIZE}, {order.replace('_', ' ')}", ours.frame,
            dict(scene=scenes.fill_frame, setup=scenes.fill_setup, width=SIZE, height=SIZE, args=(LAYERS, order)),
            rounds=20, group="fill", pixels=LAYERS * SIZE * SIZE,
            check=(ours.image, dict(scene=scenes.fill_image, width=SIZE, height=SIZE, args=(LAYERS, order))))
