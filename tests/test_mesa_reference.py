"""The Mesa side of the comparisons: the harness, the measured tolerance, the fill rule.

(a) ``raster.gl.mesa`` itself: colour, depth and orientation of a known triangle,
    errors coming back, timing, thread counts.
(b) llvmpipe against softpipe on tests/gl_scenes.TOLERANCE_SCENES at 512x512:
    they must agree within ``imagecmp.DEFAULT`` and the depth defaults (which
    were set from exactly this measurement), so the tolerance stays honest if
    Mesa changes.  STEEP_GRADIENT_SCENES are held to ``imagecmp.STEEP``.
(c) Which pixels llvmpipe (and softpipe) cover when edges pass exactly through
    pixel centres, how vertices snap, and how GL_QUADS are split: recorded facts.

Regenerate tests/data/mesa_tolerance.md (numbers and masks) with

    cd /work/main && python tests/test_mesa_reference.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
if __name__ == "__main__":  # run as a script: make raster and the test helpers importable
    sys.path[:0] = [str(HERE.parent), str(HERE)]

import gl_scenes  # noqa: E402
import imagecmp  # noqa: E402

SIZE = 512
DRIVERS = ("llvmpipe", "softpipe")
REPORT = HERE / "data" / "mesa_tolerance.md"
DEPTH_STEP = 1.0 / (2**24 - 1)  # one step of a 24-bit depth buffer


# ---------------------------------------------------------------------------
# Measuring (shared by the tests and the report)


def _smooth(im: np.ndarray, step: int = 2) -> np.ndarray:
    """(H, W) bool: no 3x3 neighbour differs from the pixel by more than ``step`` per channel."""
    h, w = im.shape[:2]
    p = np.pad(im.astype(np.int16), ((1, 1), (1, 1), (0, 0)), mode="edge")
    c = im.astype(np.int16)
    ok = np.ones((h, w), bool)
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            ok &= np.abs(p[dy : dy + h, dx : dx + w] - c).max(-1) <= step
    return ok


def measure(scene, size: int = SIZE) -> dict:
    """llvmpipe against softpipe on one scene: what differs, and how."""
    from raster.gl import mesa

    a = mesa.render(scene, size, size, driver="llvmpipe")
    b = mesa.render(scene, size, size, driver="softpipe")
    r = imagecmp.diff_images(a.color, b.color, lsb=1)
    dmax = r.diff.max(-1)
    interior = _smooth(a.color) & _smooth(b.color)
    # Depth where both drew the same surface: colours agree and depth was written.
    same = ~r.bad & (a.depth < 1) & (b.depth < 1) & (a.depth > 0) & (b.depth > 0)
    ddepth = np.abs(a.depth.astype(np.float64) - b.depth.astype(np.float64))
    return {
        "scene": scene.__name__,
        "a": a,
        "b": b,
        "n_edge": int((~interior).sum()),
        "max_diff_interior": int(dmax[interior].max()) if interior.any() else 0,
        "max_diff": r.max_diff,
        "n_bad": r.n_bad,
        "n_explained": r.n_explained,
        "n_unexplained": r.n_unexplained,
        "depth_steps_same_surface": round(float(ddepth[same].max() / DEPTH_STEP)) if same.any() else 0,
        "depth_p999_same_surface": round(float(np.percentile(ddepth[same], 99.9) / DEPTH_STEP)) if same.any() else 0,
        "depth_bad": int((ddepth > imagecmp.DEPTH_ATOL).sum()),
    }


# Fill-rule probes: an 8x8 window, glOrtho(0, 8, 0, 8, -1, 1), so window
# coordinates equal object coordinates; every edge passes through pixel centres
# (half-integers).  Each is listed counter-clockwise; the tests also draw it
# clockwise.
FILL_CASES = {
    # right angle at the bottom-left: bottom edge, left edge, hypotenuse facing up-right
    "lower_left": [(0.5, 0.5), (4.5, 0.5), (0.5, 4.5)],
    # mirrored in x: bottom edge, right edge, hypotenuse facing up-left
    "lower_right": [(7.5, 0.5), (7.5, 4.5), (3.5, 0.5)],
    # mirrored in y: top edge, left edge, hypotenuse facing down-right
    "upper_left": [(0.5, 7.5), (0.5, 3.5), (4.5, 7.5)],
    # mirrored in both: top edge, right edge, hypotenuse facing down-left
    "upper_right": [(7.5, 7.5), (3.5, 7.5), (7.5, 3.5)],
    # slope-2 edges through centres: apex up, then apex down
    "apex_up": [(1.5, 1.5), (5.5, 1.5), (3.5, 5.5)],
    "apex_down": [(1.5, 6.5), (3.5, 2.5), (5.5, 6.5)],
}


def coverage(driver: str, verts, size: int = 8) -> np.ndarray:
    """(size, size) bool coverage of a white triangle, indexed [y, x], y = 0 at the bottom (GL)."""
    from raster.gl import mesa

    im = mesa.render(gl_scenes.fill_rule_triangle, size, size, driver=driver, args=(list(verts),))
    return im.color[::-1, :, 0] > 127  # top-down -> GL's bottom-up window rows


def mask_text(mask: np.ndarray) -> list[str]:
    """Rows of '0'/'1', first line y = 7 down to the last line y = 0 (as on screen)."""
    return ["".join("1" if v else "0" for v in mask[y]) for y in range(mask.shape[0] - 1, -1, -1)]


def split_square(driver: str) -> list[str]:
    """Two triangles sharing the diagonal (1.5, 1.5)-(5.5, 5.5): 'R' first, 'G' second, '.' none."""
    from raster.gl import mesa

    im = mesa.render(gl_scenes.fill_rule_quad_split, 8, 8, driver=driver, args=(1.5, 1.5, 5.5, 5.5))
    c = im.color[::-1]
    return [
        "".join("R" if c[y, x, 0] > 127 else "G" if c[y, x, 1] > 127 else "." for x in range(8))
        for y in range(7, -1, -1)
    ]


# Snapping probes: a vertical edge at x = 16.5 + k/1024 through the centres of
# column 16 of a 32x32 window, as a left edge (interior to its right) and as a
# right edge (interior to its left).
SNAP_OFFSETS = (-3, -2, -1, 1, 2, 3)  # in 1/1024 pixel; 2/1024 is half of 1/256


def snap_probe(driver: str, k: int) -> tuple[int, int]:
    """(left edge covers centre (16.5, 16.5), right edge covers it) for x = 16.5 + k/1024."""
    x = 16.5 + k / 1024
    left = [(x, 2.3), (x + 10.0, 16.0), (x, 30.3)]
    right = [(x, 2.3), (x, 30.3), (x - 10.0, 16.0)]
    return int(coverage(driver, left, 32)[16, 16]), int(coverage(driver, right, 32)[16, 16])


def quad_probe(driver: str) -> tuple[int, tuple[int, ...]]:
    """(red at pixel (3, 3) of a smooth quad coloured red, black, red, black;
    RGB of a flat quad coloured red, green, blue, white)."""
    from raster.gl import mesa

    rkrk = ((1, 0, 0), (0, 0, 0), (1, 0, 0), (0, 0, 0))
    smooth = mesa.render(gl_scenes.quad_colours, 8, 8, driver=driver, args=rkrk)
    rgbw = ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1))
    flat = mesa.render(gl_scenes.quad_colours, 8, 8, driver=driver, args=rgbw + (True,))
    colours = {tuple(int(v) for v in px) for px in flat.color[..., :3].reshape(-1, 3)}
    assert len(colours) == 1, colours
    return int(smooth.color[::-1][3, 3, 0]), colours.pop()


# ---------------------------------------------------------------------------
# The recorded facts (tests/data/mesa_tolerance.md shows the same, generated)

# First line y = 7 ... last line y = 0 (GL window rows, y up); x = 0 on the left.
FILL_MASKS = {
    "llvmpipe": {
        "lower_left": ["00000000"] * 4 + ["10000000", "11000000", "11100000", "11110000"],
        "lower_right": ["00000000"] * 4 + ["00000010", "00000110", "00001110", "00011110"],
        "upper_left": ["00000000", "11100000", "11000000", "10000000"] + ["00000000"] * 4,
        "upper_right": ["00000000", "00001110", "00000110", "00000010"] + ["00000000"] * 4,
        "apex_up": ["00000000"] * 3 + ["00010000", "00110000", "00111000", "01111000", "00000000"],
        "apex_down": ["00000000", "00000000", "00111000", "00110000", "00010000"] + ["00000000"] * 3,
    },
    "softpipe": {
        "lower_left": ["00000000"] * 4 + ["01000000", "01100000", "01110000", "00000000"],
        "lower_right": ["00000000"] * 4 + ["00000001", "00000011", "00000111", "00000000"],
        "upper_left": ["01111000", "01110000", "01100000", "01000000"] + ["00000000"] * 4,
        "upper_right": ["00001111", "00000111", "00000011", "00000001"] + ["00000000"] * 4,
        "apex_up": ["00000000"] * 3 + ["00010000", "00011000", "00111000", "00000000", "00000000"],
        "apex_down": ["00000000", "00111100", "00111000", "00011000", "00010000"] + ["00000000"] * 3,
    },
}

SPLIT_SQUARE = {
    "llvmpipe": ["........"] * 3 + [".GGGR...", ".GGRR...", ".GRRR...", ".RRRR...", "........"],
    "softpipe": ["........"] * 2 + ["..GGGG..", "..GGGR..", "..GGRR..", "..GRRR..", "........", "........"],
}

# k (1/1024 px) -> (left edge covers the centre, right edge covers it)
SNAP = {
    # nearest 1/256: -3..+2 land on or left of the centre (+2, the tie, goes down), +3 past it
    "llvmpipe": {-3: (1, 0), -2: (1, 0), -1: (1, 0), 1: (1, 0), 2: (1, 0), 3: (0, 1)},
    # no snap at this scale: the side of the centre decides
    "softpipe": {-3: (1, 0), -2: (1, 0), -1: (1, 0), 1: (0, 1), 2: (0, 1), 3: (0, 1)},
}

# (smooth probe red, flat colour): llvmpipe splits v0-v2, softpipe v1-v3; flat = v3 on both.
QUADS = {"llvmpipe": (255, (255, 255, 255)), "softpipe": (32, (255, 255, 255))}


# ---------------------------------------------------------------------------
# Tests


@pytest.fixture(scope="module", autouse=True)
def _need_mesa():
    for d in DRIVERS:
        imagecmp.mesa_or_skip(d)


def test_red_triangle_colour_depth_orientation():
    from raster.gl import mesa

    w = h = 64
    im = mesa.render(gl_scenes.red_triangle_upper, w, h)
    assert im.color.shape == (h, w, 4) and im.color.dtype == np.uint8
    assert im.depth.shape == (h, w) and im.depth.dtype == np.float32
    red = (im.color == [255, 0, 0, 255]).all(-1)
    black = (im.color == [0, 0, 0, 255]).all(-1)
    assert (red | black).all() and red.sum() > 300
    # The triangle spans NDC y 0.1..0.9: GL window y 35.2..60.8 from the bottom,
    # i.e. top-down rows 3..28.  Nothing in the lower half of the image.
    rows = np.nonzero(red.any(1))[0]
    assert rows.min() >= 3 and rows.max() <= 28, rows
    assert not red[h // 2 :].any()
    # Its base (NDC y 0.1) is wide and its apex narrow: the apex is at the top.
    assert red[27].sum() > 40 and red[4].sum() < 6
    # Depth: 1 where nothing was drawn; inside, affine from 0.25 at the base to
    # 0.75 at the apex (window z = (NDC z + 1) / 2), stored in 24 bits.
    assert (im.depth[~red] == 1.0).all()
    for row in (5, 15, 27):
        y_ndc = 2 * (h - row - 0.5) / h - 1  # pixel centre
        z_ndc = -0.5 + (y_ndc - 0.1) / 0.8
        expect = (z_ndc + 1) / 2
        got = im.depth[row, w // 2]
        assert abs(got - expect) <= 2 * DEPTH_STEP, (row, got, expect)


def test_viewport_default_and_scene_args():
    from raster.gl import mesa

    # A scene sees a full-window viewport unless it sets one: the fill-rule
    # triangle drawn at window coordinates lands exactly where it says.
    m = coverage("llvmpipe", [(0.5, 0.5), (40.5, 0.5), (0.5, 20.5)], size=48)
    assert m[0, :40].all() and not m[0, 40:].any() and m[:20, 0].all() and not m[20:, 0].any()
    assert mesa.render(gl_scenes.red_triangle_upper, 40, 24).color.shape == (24, 40, 4)


def test_scene_error_comes_back_with_traceback():
    from raster.gl import mesa

    with pytest.raises(mesa.MesaError) as e:
        mesa.render(gl_scenes.fill_rule_triangle, 8, 8, args=([(0.0, 0.0, 0.0)],))  # unpacking fails
    assert "Traceback" in str(e.value) and "fill_rule_triangle" in str(e.value)
    # the worker survives a scene error
    assert mesa.render(gl_scenes.red_triangle_upper, 8, 8).color.shape == (8, 8, 4)


def test_llvmpipe_threads_are_bit_identical():
    from raster.gl import mesa

    two = mesa.render(gl_scenes.spheres_immediate, 128, 128, threads=2)
    one = mesa.render(gl_scenes.spheres_immediate, 128, 128, threads=1)
    imagecmp.compare(one.color, two.color, imagecmp.EXACT, name="llvmpipe_threads")
    assert np.array_equal(one.depth, two.depth)


def _prepare_torus(GL, GLU, w, h):
    return gl_scenes.torus(24, 12)


def _draw_prepared_torus(GL, GLU, w, h, prepared):
    pos, col, tris = prepared
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(4, GL.GL_FLOAT, 0, col)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)


def test_time_frames_with_setup():
    from raster.gl import mesa

    t = mesa.time_frames(_draw_prepared_torus, 64, 64, frames=4, warmup=1, setup=_prepare_torus)
    assert isinstance(t, list) and len(t) == 4 and all(0 < s < 5 for s in t)
    assert "llvmpipe" in t.renderer
    assert t.peak_rss >= t.rss_before > 0
    plain = mesa.time_frames(gl_scenes.red_triangle_upper, 32, 32, frames=2, warmup=0, driver="softpipe")
    assert len(plain) == 2 and plain.renderer == "softpipe"


@pytest.mark.parametrize("scene", gl_scenes.TOLERANCE_SCENES, ids=lambda s: s.__name__)
def test_llvmpipe_and_softpipe_agree_within_default_tolerance(scene):
    m = measure(scene)
    assert m["max_diff_interior"] <= imagecmp.DEFAULT.lsb, m["max_diff_interior"]
    imagecmp.compare(m["b"].color, m["a"].color, imagecmp.DEFAULT, name=f"mesa_{scene.__name__}")
    imagecmp.compare_depth(m["b"].depth, m["a"].depth, name=f"mesa_{scene.__name__}_depth")


@pytest.mark.parametrize("scene", gl_scenes.STEEP_GRADIENT_SCENES, ids=lambda s: s.__name__)
def test_llvmpipe_and_softpipe_agree_within_steep_tolerance(scene):
    m = measure(scene)
    imagecmp.compare(m["b"].color, m["a"].color, imagecmp.STEEP, name=f"mesa_{scene.__name__}")
    imagecmp.compare_depth(m["b"].depth, m["a"].depth, name=f"mesa_{scene.__name__}_depth")


@pytest.mark.parametrize("winding", ["ccw", "cw"])
@pytest.mark.parametrize("case", list(FILL_CASES))
@pytest.mark.parametrize("driver", DRIVERS)
def test_fill_rule_masks(driver, case, winding):
    verts = FILL_CASES[case] if winding == "ccw" else FILL_CASES[case][::-1]
    assert mask_text(coverage(driver, verts)) == FILL_MASKS[driver][case]


@pytest.mark.parametrize("driver", DRIVERS)
def test_shared_diagonal_is_watertight(driver):
    got = split_square(driver)
    assert got == SPLIT_SQUARE[driver]
    # every centre strictly inside the square, or on its diagonal, is drawn by one of the two
    assert all(got[7 - y][x] != "." for y in range(2, 5) for x in range(2, 5))


@pytest.mark.parametrize("driver", DRIVERS)
def test_vertex_snapping(driver):
    assert {k: snap_probe(driver, k) for k in SNAP_OFFSETS} == SNAP[driver]


@pytest.mark.parametrize("driver", DRIVERS)
def test_quads_diagonal_and_flat_colour(driver):
    assert quad_probe(driver) == QUADS[driver]


# ---------------------------------------------------------------------------
# The report

FILL_FINDINGS = """\
**llvmpipe's rule, in GL window coordinates (origin bottom-left, y up).** Write
each edge as E(x, y) = A x + B y + C with (A, B) pointing into the triangle, so
E > 0 inside. A pixel centre with E = 0 on an edge is covered exactly when
A > 0, or A = 0 and B > 0: that is, centres on **left edges** (interior to the
right) and on **bottom edges** (horizontal, interior above) are drawn; centres on
right edges (interior to the left) and top edges (horizontal, interior below)
are not. Winding (CCW or CW) does not change it. A vertex on a centre is drawn
only if both its edges include it (in `lower_left` the bottom-left corner; in
`lower_right` the bottom-left corner (3.5, 0.5) of the hypotenuse). It is the
usual top-left rule of D3D/llvmpipe stated in y-down coordinates (image rows
top-down), which in GL's y-up window coordinates reads as a *bottom-left* rule.
It is a half-plane rule, so a shared edge is watertight (each centre on it goes
to exactly one of the two triangles: the `shared diagonal` masks).

**Snapping.** llvmpipe snaps window positions to 1/256 pixel (8 sub-pixel bits)
by rounding to nearest before applying the rule: an edge 1/1024 or 2/1024 (the
tie) right of a centre still counts as through it, 3/1024 does not. softpipe
evaluates the edges without that snap at this scale.

**softpipe** uses the exact complement: it draws centres on right edges and top
edges (y up) and not on left or bottom edges. On edges through pixel centres the
two drivers therefore differ along the whole edge; this is why the tolerance
scenes keep their edges off the pixel-centre lattice (see quads_strips_fans)."""

QUAD_FINDINGS = """\
GL leaves the split of a quad to the implementation. llvmpipe splits
v0 v1 v2 v3 into (v0, v1, v2) + (v0, v2, v3) (diagonal v0-v2; the pixel on that
red diagonal is pure red); softpipe into (v0, v1, v3) + (v1, v2, v3) (diagonal
v1-v3, next to which the pixel is nearly black). With smooth shading and colours
that are not affine over the quad, whole quads then differ (a 512x512 checker of
such quads differed at 180k pixels); the tolerance scenes give their quads affine
colours. Flat-shaded quads take the colour of the last vertex, v3, on both."""


def _table(rows, label_max=True) -> list[str]:
    out = [
        "| scene | edge pixels | max diff interior | max diff | pixels > 1 LSB | explained by shift "
        "| unexplained after shift | max depth diff, same surface (steps) | 99.9 % (steps) "
        "| depth pixels > 8 steps |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    keys = ("n_edge", "max_diff_interior", "max_diff", "n_bad", "n_explained", "n_unexplained",
            "depth_steps_same_surface", "depth_p999_same_surface", "depth_bad")
    for m in rows:
        out.append(f"| {m['scene']} | " + " | ".join(str(m[k]) for k in keys) + " |")
    if label_max:
        out.append("| **maximum** | " + " | ".join(f"**{max(m[k] for m in rows)}**" for k in keys) + " |")
    return out


def _report_text() -> str:
    from raster.gl import mesa

    rows = [measure(s) for s in gl_scenes.TOLERANCE_SCENES]
    steep = [measure(s) for s in gl_scenes.STEEP_GRADIENT_SCENES]
    out: list[str] = []
    w = out.append
    w("# Mesa against itself: how far two correct implementations differ")
    w("")
    w("Generated by `cd /work/main && python tests/test_mesa_reference.py`")
    w(f"(llvmpipe: {mesa.renderer('llvmpipe')}; softpipe: {mesa.renderer('softpipe')}).")
    w("Do not edit by hand: change the scenes or the script and regenerate. The")
    w("recorded facts (masks, snapping, quads) are also asserted by")
    w("tests/test_mesa_reference.py.")
    w("")
    w("## llvmpipe against softpipe, tests/gl_scenes.py at 512x512")
    w("")
    w("A pixel is *bad* when some channel differs by more than 1 LSB; it is *explained*")
    w("when a one-pixel shift accounts for it (each image's pixel matches, within 1 LSB,")
    w("a pixel of the other in its 3x3 neighbourhood). *Interior*: pixels whose 3x3")
    w("neighbourhood is smooth (no neighbour more than 2 LSB away) in both images;")
    w("*edge pixels* are all the others. Depth: largest difference where both drew the")
    w("same surface (colours agree, depth written), in steps of the 24-bit buffer")
    w("(1/(2^24-1)), its 99.9th percentile, and the number of pixels whose depths differ")
    w("by more than 8 steps (edges where one driver drew a surface and the other the one")
    w("behind it, or steep depth slopes).")
    w("")
    out += _table(rows)
    w("")
    w("`tests/imagecmp.py` takes its defaults from the maximum row:")
    w(f"`DEFAULT = {imagecmp.DEFAULT}`;")
    w(f"`compare_depth` defaults: `atol` = {imagecmp.DEPTH_ATOL / DEPTH_STEP:.0f} steps "
      f"({imagecmp.DEPTH_ATOL:.3g}), `max_bad_pixels` = {imagecmp.DEPTH_MAX_BAD}.")
    w("")
    w(TOLERANCE_NOTES)
    w("")
    w("### Steep colour gradients (held to `imagecmp.STEEP`, not to the default)")
    w("")
    out += _table(steep, label_max=False)
    w("")
    w(f"`STEEP = {imagecmp.STEEP}`.")
    w("")
    w(STEEP_NOTES)
    w("")
    w("## Fill rule: edges exactly through pixel centres")
    w("")
    w("8x8 window, `glOrtho(0, 8, 0, 8, -1, 1)`, one white triangle, vertices at pixel")
    w("centres (half-integers). Masks are GL window rows: the first line is y = 7, the")
    w("last line y = 0 (row 0 = bottom); column x = 0 on the left. Drawing the same")
    w("vertices clockwise gives the same masks (the test checks both windings).")
    w("")
    for name, verts in FILL_CASES.items():
        w(f"### {name}: {', '.join(f'({x:g}, {y:g})' for x, y in verts)}")
        w("")
        w("```")
        w("      llvmpipe   softpipe")
        ma = mask_text(coverage("llvmpipe", verts))
        mb = mask_text(coverage("softpipe", verts))
        for i, (ra, rb) in enumerate(zip(ma, mb)):
            w(f"y={7 - i}   {ra}   {rb}")
        w("```")
        w("")
    w("### shared diagonal: (1.5, 1.5) (5.5, 1.5) (5.5, 5.5) red, then (1.5, 1.5) (5.5, 5.5) (1.5, 5.5) green")
    w("")
    w("```")
    w("      llvmpipe   softpipe")
    for i, (ra, rb) in enumerate(zip(split_square("llvmpipe"), split_square("softpipe"))):
        w(f"y={7 - i}   {ra}   {rb}")
    w("```")
    w("")
    w("### snapping: a vertical edge at x = 16.5 + k/1024 through the centre (16.5, 16.5)")
    w("")
    w("| k | llvmpipe left edge covers | llvmpipe right edge covers | softpipe left edge covers | softpipe right edge covers |")
    w("|---|---|---|---|---|")
    for k in SNAP_OFFSETS:
        la, ra = snap_probe("llvmpipe", k)
        lb, rb = snap_probe("softpipe", k)
        w(f"| {k:+d} | {la} | {ra} | {lb} | {rb} |")
    w("")
    w(FILL_FINDINGS)
    w("")
    w("## GL_QUADS: which diagonal")
    w("")
    qa, qb = quad_probe("llvmpipe"), quad_probe("softpipe")
    w("Red at pixel (3, 3) of an 8x8 quad coloured red, black, red, black (v0..v3")
    w(f"counter-clockwise from the bottom-left): llvmpipe {qa[0]}, softpipe {qb[0]}.")
    w(f"Flat quad coloured red, green, blue, white: llvmpipe {qa[1][:3]}, softpipe {qb[1][:3]}.")
    w("")
    w(QUAD_FINDINGS)
    return "\n".join(out) + "\n"


TOLERANCE_NOTES = """\
Why these bounds: they are the largest differences seen between two correct
implementations of the same pipeline, so any stricter default would fail one of
them. Interiors agree within 1 LSB everywhere. The bad pixels are all on edges:
llvmpipe snaps vertices to 1/256 pixel and softpipe does not (see *snapping*
below), so centres very close to an edge can fall on either side. The counts
therefore grow with the amount of edge in a scene (the edge-pixel column; the
20k-triangle scene sets them), not with its area: scenes of a few large
triangles or one closed mesh differed at no more than 22 pixels and at most 2
unexplained, so a test of such a scene may pass a stricter `Tolerance`. The
unexplained pixels are, in almost every case, a pixel that only one driver drew
and whose colour none of its neighbours shares: corners and one-pixel slivers
of small triangles. Same-surface depths agree within 8 steps at 99.9 % of
pixels; the maximum grows with the depth slope (nearly edge-on triangles of the
spheres and tori, where a fraction of a pixel is hundreds of steps)."""

STEEP_NOTES = """\
Here every vertex has an independent random colour, so colours change by tens
of LSB per pixel, and an edge that moved by a pixel is not within 1 LSB of any
neighbour: the shift test explains none of it, and the bound is on bad pixels
alone."""


def main() -> None:
    text = _report_text()
    REPORT.parent.mkdir(parents=True, exist_ok=True)
    REPORT.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
