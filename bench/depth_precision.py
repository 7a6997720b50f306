"""``python -m bench.depth_precision``: the smallest depth separation the depth test resolves.

    python -m bench.depth_precision          # writes bench/results/depth_precision.{md,csv}

Two planes facing the camera, the nearer one (green) drawn first and the
farther one (red) a separation ``delta`` behind it second, depth test LEQUAL
(GEQUAL under ``reversed_z``): the farther plane loses only where its stored
depth is strictly behind the nearer one's, so the pair is *resolved* when
the green plane shows at every pixel (a tie, z-fighting, shows red).  For each near/far pair and each distance ``d`` the
smallest resolved ``delta`` is found by bisection on a log scale through
``raster.render``; since float32 storage quantises depth, where ``d`` falls
inside a quantisation step decides how small a ``delta`` happens to work, so
the figure is the worst over ``PHASES`` probe positions spread across two
steps: the separation resolved wherever the surfaces sit.

Beside it, the bounds a depth buffer allows: the resolution of the buffer at
the window depth of ``d`` divided by how fast window depth changes with eye
distance there,

    delta_min(d) = resolution(z_w(d)) / |dz_w/dd|,
    z_w(d) = f (d - n) / ((f - n) d),   dz_w/dd = f n / ((f - n) d^2)

(glFrustum's or gluPerspective's depth with depth range [0, 1]); the
resolution is 1 / (2^24 - 1) for a 24-bit fixed-point buffer and the spacing
of float32 values at z_w for a float32 one.  Reversed depth stores
1 - z_w = n (f - d) / ((f - n) d), whose float32 spacing shrinks with the
value: near d ~ f it is far finer than at 1.  raster's buffer is float32,
so the 24-bit column is the derived bound only.

Under reversed depth a second limit appears: window depth is computed in
float64 as 0.5 - 0.5 z_ndc with z_ndc = z_clip / w close to 1, and rounding
that (about 2^-53, ``FLOAT64_FLOOR``) passes into window depth whatever the
float32 spacing; so the reversed resolution is max(spacing, FLOAT64_FLOOR) /
slope, the floor mattering only where the reversed depth is below about
1e-9 (the near/far ratio 1e-9 beyond half the far distance).  A projection
built for a [0, 1] clip range (z_ndc = n / d directly, the "infinite
reversed-Z" of later APIs) would avoid it but needs GL 4.5's clip control.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

import raster
from raster import transform

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"

#: (near, far) pairs: near/far ratios 1e-3, 1e-6 and 1e-9.
CONFIGS = ((0.1, 100.0), (1e-2, 1e4), (1e-3, 1e6))
PHASES = 8
SIZE = 8
FOVY = 30.0
FIXED24 = 1.0 / (2 ** 24 - 1)
FLOAT64_FLOOR = 2.0 ** -53  # rounding of 0.5 - 0.5 * z_ndc with z_ndc ~ 1 in float64
GREEN = (0.0, 1.0, 0.0, 1.0)
RED = (1.0, 0.0, 0.0, 1.0)


def window_depth(d, near, far, reversed_z=False):
    """Window depth (float64) of eye distance ``d``: GL's, or 1 minus it under reversed depth."""
    d = np.asarray(d, dtype=np.float64)
    if reversed_z:
        return near * (far - d) / ((far - near) * d)
    return far * (d - near) / ((far - near) * d)


def depth_slope(d, near, far):
    """|dz_w / dd| at eye distance ``d`` (the same for both mappings)."""
    d = np.asarray(d, dtype=np.float64)
    return far * near / ((far - near) * d * d)


def float32_spacing(v):
    """The gap between float32 ``v`` and the next float32 above it."""
    return np.spacing(np.float32(v)).astype(np.float64)


def bound_fixed24(d, near, far):
    return FIXED24 / depth_slope(d, near, far)


def bound_float32(d, near, far, reversed_z=False):
    """Float32 spacing at the window depth of ``d`` over the slope (with the float64 floor when reversed)."""
    step = float32_spacing(window_depth(d, near, far, reversed_z))
    if reversed_z:
        step = np.maximum(step, FLOAT64_FLOOR)
    return step / depth_slope(d, near, far)


def _plane(d: float, color) -> raster.Mesh:
    """A square at eye distance ``d`` facing the camera, wide enough to fill the view."""
    h = 2.0 * d * np.tan(np.radians(FOVY) / 2.0)
    pos = np.array([[-h, -h, -d], [h, -h, -d], [h, h, -d], [-h, h, -d]])
    return raster.Mesh(pos, np.array([[0, 1, 2], [0, 2, 3]]), colors=np.broadcast_to(color, (4, 4)))


def resolved(d: float, delta: float, near: float, far: float, reversed_z: bool = False) -> bool:
    """Whether the plane at ``d`` hides one at ``d + delta`` drawn after it with LEQUAL, at every pixel."""
    cam = raster.Camera(np.eye(4), transform.perspective(FOVY, 1.0, near, far))
    frame = raster.render([_plane(d, GREEN), _plane(d + delta, RED)], cam, SIZE, SIZE,
                          depth_func="lequal", reversed_z=reversed_z)
    return bool(np.all(frame.color[..., 1] == 255) and np.all(frame.color[..., 0] == 0))


def smallest_separation(d: float, near: float, far: float, reversed_z: bool = False, steps: int = 14) -> float:
    """The smallest ``delta`` resolved at ``d`` (to about 1 %), or inf if none short of the far plane.

    Resolution is monotone in ``delta`` at a fixed ``d`` (the nearer plane's
    stored depth is fixed, the farther one's grows with ``delta``), so a
    bisection on log(delta) finds the threshold.
    """
    hi = (far - d) * (1.0 - 1e-6)
    lo = d * 1e-12
    if not resolved(d, hi, near, far, reversed_z):
        return float("inf")
    if resolved(d, lo, near, far, reversed_z):
        return lo
    for _ in range(steps):
        mid = np.sqrt(lo * hi)
        if resolved(d, mid, near, far, reversed_z):
            hi = mid
        else:
            lo = mid
    return float(hi)


def worst_separation(d: float, near: float, far: float, reversed_z: bool = False, phases: int = PHASES) -> float:
    """The largest of ``smallest_separation`` over ``phases`` distances spread across two quantisation steps.

    The probe distances are ``d + k / phases * 2 * step``, the step being
    float32's at ``d`` (``bound_float32``), so they sample every position
    within a step; the figure is then the separation that is resolved
    wherever within its step the nearer surface sits.  Where a step is wider
    than the distance itself (the default mapping far from the eye) the
    probes stay within ``d .. 1.5 d``.
    """
    step = float(bound_float32(d, near, far, reversed_z))
    worst = 0.0
    for k in range(phases):
        dk = d + (k / phases) * min(2.0 * step, 0.5 * d)
        worst = max(worst, smallest_separation(dk, near, far, reversed_z))
    return worst


def distances(near: float, far: float) -> list[float]:
    """Eye distances from just past near to most of far: 2 near, each power of ten between, 0.5 and 0.9 far."""
    out = [2.0 * near]
    k = int(np.ceil(np.log10(2.0 * near) + 1e-9))
    while 10.0 ** k < 0.5 * far:
        out.append(10.0 ** k)
        k += 1
    out += [0.5 * far, 0.9 * far]
    return out


def measure(configs=CONFIGS, phases: int = PHASES, log=print) -> list[dict]:
    rows = []
    for near, far in configs:
        for d in distances(near, far):
            std = worst_separation(d, near, far, False, phases)
            rev = worst_separation(d, near, far, True, phases)
            row = dict(near=near, far=far, distance=d, bound_fixed24=float(bound_fixed24(d, near, far)),
                       bound_float32=float(bound_float32(d, near, far)), measured_float32=std,
                       bound_reversed=float(bound_float32(d, near, far, True)), measured_reversed=rev,
                       gain=std / rev if np.isfinite(std) else float("inf"))
            rows.append(row)
            log(f"  n={near:g} f={far:g} d={d:<8g} 24-bit {row['bound_fixed24']:.3g}  float32 bound "
                f"{row['bound_float32']:.3g} measured {std:.3g}  reversed bound {row['bound_reversed']:.3g} "
                f"measured {rev:.3g}")
    return rows


COLUMNS = ["near", "far", "distance", "bound_fixed24", "bound_float32", "measured_float32", "bound_reversed",
           "measured_reversed", "gain"]


def _fmt(v: float, inf: str = "none below far") -> str:
    return inf if v == float("inf") else f"{v:.3g}"


def write(rows: list[dict], out: Path, command: str) -> dict[str, Path]:
    out.mkdir(parents=True, exist_ok=True)
    paths = dict(md=out / "depth_precision.md", csv=out / "depth_precision.csv")
    with open(paths["csv"], "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: f"{r[k]:.6g}" for k in COLUMNS})
    lines = ["# Depth precision", "",
             f"Made by `{command}`.  Smallest separation (eye-space units) of two planes facing the camera "
             f"that the depth test resolves at every pixel, worst over {PHASES} positions within a "
             "quantisation step, beside the bound of each buffer (resolution / |dz_window/dz_eye|); "
             "*gain* is the default mapping's measured separation over the reversed one's.  "
             "raster's depth buffer is float32: the 24-bit column is the derived bound only.", "",
             "| near | far | distance | 24-bit fixed bound | float32 bound | float32 measured "
             "| reversed float32 bound | reversed measured | gain |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        coarse = r["bound_float32"] > 0.01 * r["distance"]
        cells = [_fmt(r[k]) for k in COLUMNS[:-1]]
        if coarse:
            cells[4] += " *"
        lines.append("| " + " | ".join(cells) + f" | {_fmt(r['gain'], 'inf')} |")
    lines += ["", "\\* The float32 step there is more than 1 % of the distance, where the linearised bound is only "
              "indicative (the step is not small against the distance).",
              "", "Reversed bounds include the float64 floor (2^-53 in window depth) where it exceeds float32's "
              "spacing: the 0.9 far rows of the 1e-9 ratio."]
    paths["md"].write_text("\n".join(lines) + "\n")
    return paths


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.depth_precision", description=__doc__.split("\n")[0])
    p.add_argument("--out", type=Path, default=RESULTS, help="output directory (default bench/results)")
    p.add_argument("--phases", type=int, default=PHASES, help=f"probe positions per distance (default {PHASES})")
    a = p.parse_args(argv)
    rows = measure(phases=a.phases)
    command = " ".join(["python -m bench.depth_precision", *(argv if argv is not None else sys.argv[1:])])
    paths = write(rows, a.out, command)
    print("wrote " + ", ".join(str(v) for v in paths.values()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
