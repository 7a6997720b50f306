"""``python -m bench.accuracy``: error against run time for raster's quality settings.

    python -m bench.accuracy                 # every study; writes bench/results/accuracy.{md,csv,png}
    python -m bench.accuracy --repeats 3     # fewer timed renders per setting
    python -m bench.accuracy --only edges    # one study (a partial run writes to --out, default bench/results/)

Each *study* is a fixed scene, a reference image and a list of settings.
For every setting the scene is rendered through ``raster.render`` once to
compile (never timed), then ``--repeats`` times; the row holds the error of
the last image against the reference (RMSE and max abs, in 8-bit units, over
the study's pixels) and the median CPU time of one render in milliseconds
(front end, draw and read-back: what a caller pays; the process's CPU time,
steadier than wall time on a shared machine, which the CSV also holds).

References (``bench/references.py``), exact where the answer is known:

- ``edges``: white triangles on black; the exact area of each pixel covered
  (polygon-pixel-square intersection), times 255.
- ``checker_tilted``: an ortho view of a checkered plane tilted away from
  the viewer and turned in its plane: the pixel-to-texel map is affine, the
  preimage of a pixel a parallelogram, and the reference the exact mean of
  the checkerboard over it.
- ``checker_ground``: a checkered ground plane in perspective: the mean of
  the checkerboard over each pixel, from 16 x 16 stratified samples per
  pixel through the exact pixel-to-plane map (not exact: a midpoint rule).
- ``sphere``: a lit sphere, GL's lighting equation in float64 at each pixel
  centre with the true sphere's normal; compared where the pixel centre is on
  both the true sphere and the tessellated one (the silhouette is the edge
  study's business).

A perfect renderer still has about 0.29 RMSE and 0.5 max here: the image is
rounded to 8 bits and the reference is not.  Anti-aliasing rows appear when
``raster.render`` takes ``samples=`` and ``antialias=``.
"""

from __future__ import annotations

import argparse
import csv
import datetime as _dt
import inspect
import os
import platform
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

import raster
from raster import shapes, transform

from . import references as ref

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
MIN_FILTERS = ("nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest",
               "nearest_mipmap_linear", "linear_mipmap_linear")
FILTER_LABELS = dict(zip(MIN_FILTERS, ("nearest", "linear", "nearest mip nearest", "linear mip nearest",
                                        "nearest mip linear", "trilinear")))
AA_SAMPLES = (4, 8, 16)
AA_MODES = ("msaa", "ssaa")


@dataclass
class Setting:
    """One quality setting of a study: a label and how to render the scene with it."""

    label: str
    render: Callable[[], np.ndarray]  # () -> (H, W, 4) uint8, top-down


@dataclass
class Study:
    """A scene with its reference: ``reference`` (H, W, C) in 8-bit units, top-down, float64.

    ``channels`` are the colour channels compared; ``mask(image)`` gives the
    (H, W) pixels compared for one rendered image (all of them if None).
    """

    name: str
    description: str
    reference: np.ndarray
    channels: tuple[int, ...]
    settings: list[Setting]
    mask: Callable[[np.ndarray], np.ndarray] | None = None
    notes: list[str] = field(default_factory=list)


def antialias_available() -> bool:
    """Whether ``raster.render`` has the anti-aliasing options (``samples``, ``antialias``)."""
    params = inspect.signature(raster.render).parameters
    return "samples" in params and "antialias" in params


def antialias_settings(make: Callable[..., np.ndarray], base_label: str = "") -> list[Setting]:
    """Settings for 4, 8 and 16 samples, multisampled and supersampled, or none if render lacks them."""
    if not antialias_available():
        return []
    out = []
    for mode in AA_MODES:
        for n in AA_SAMPLES:
            label = f"{base_label}{mode} {n}x"
            out.append(Setting(label, lambda mode=mode, n=n: make(samples=n, antialias=mode)))
    return out


# --- the studies ------------------------------------------------------------------------------------


def _pixel_camera(width: int, height: int) -> raster.Camera:
    """An ortho camera whose world x, y are window coordinates (pixel units, origin bottom-left)."""
    return raster.Camera(np.eye(4), transform.ortho(0, width, 0, height, -1, 1))


def edge_triangles(width: int, height: int) -> np.ndarray:
    """(T, 3, 2) non-overlapping triangles in window coordinates: a star, a thin bar, small slivers.

    Scaled to the image, with vertices off the pixel and sub-pixel grids.
    """
    s = min(width, height) / 128.0
    tris = []
    # A seven-pointed star as a fan of 14 triangles around its centre.
    c = np.array([0.37 * width, 0.55 * height])
    k = 7
    ang = np.pi / 2 + np.arange(2 * k) * np.pi / k + 0.05
    rad = np.where(np.arange(2 * k) % 2 == 0, 36.3, 14.1) * s
    rim = c + np.stack([np.cos(ang), np.sin(ang)], -1) * rad[:, None]
    for i in range(2 * k):
        tris.append([c, rim[i], rim[(i + 1) % (2 * k)]])
    # A bar 0.7 px wide at a shallow angle (two triangles).
    p, q = np.array([0.06 * width, 0.12 * height]), np.array([0.94 * width, 0.21 * height])
    d = (q - p) / np.linalg.norm(q - p)
    nrm = np.array([-d[1], d[0]]) * 0.35
    tris += [[p - nrm, q - nrm, q + nrm], [p - nrm, q + nrm, p + nrm]]
    # Slivers and small triangles, on the right.
    for i in range(6):
        x0 = 0.72 * width + i * 5.3 * s
        tris.append([[x0, 0.35 * height], [x0 + 0.4 * s + 0.2 * i, 0.36 * height], [x0 + 1.7 * s, 0.88 * height]])
    return np.asarray(tris, dtype=np.float64)


def edges_study(width: int = 128, height: int = 128) -> Study:
    tris = edge_triangles(width, height)
    pos = np.concatenate([tris.reshape(-1, 2), np.zeros((tris.size // 2, 1))], axis=1)
    idx = np.arange(len(pos)).reshape(-1, 3)
    area = ref.polygon_area(tris)
    idx[area < 0] = idx[area < 0][:, ::-1]  # counter-clockwise: drawn with culling off anyway
    mesh = raster.Mesh(pos, idx)
    cam = _pixel_camera(width, height)

    def make(**kw):
        return raster.render(mesh, cam, width, height, **kw).color

    reference = ref.triangle_coverage(tris, width, height)[::-1, :, None] * 255.0
    settings = [Setting("1 sample", make)] + antialias_settings(make)
    notes = [] if antialias_available() else ["anti-aliasing rows skipped: raster.render has no samples= yet"]
    return Study("edges", "white triangles on black (a star, a 0.7 px bar, slivers); exact pixel coverage",
                 reference, (0,), settings, notes=notes)


def checker_texture(size: int = 64, cell: int = 8, **params) -> raster.Texture:
    """A black-and-white checkerboard of ``cell``-texel squares, ``ref.checker`` at texel centres."""
    t = np.arange(size) + 0.5
    s_tex, t_tex = np.meshgrid(t, t)  # rows are t, bottom-up as GL keeps them
    img = (ref.checker(s_tex, t_tex, cell) * 255).astype(np.uint8)
    rgb = np.repeat(img[:, :, None], 3, axis=2)
    return raster.Texture(rgb[::-1], **params)  # Texture takes top-down images


TEX_SIZE, TEX_CELL = 64, 8


def tilted_map(angle_deg: float = 25.0, across: float = 2.0, along: float = 12.0) -> np.ndarray:
    """(2, 3) texel_from_window of an ortho view of a tilted, turned plane.

    ``across`` texels per pixel in one direction and ``along`` in the other
    (a plane tilted by acos(across / along) from the view plane), the axes
    turned by ``angle_deg``.
    """
    a = np.radians(angle_deg)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    m = rot @ np.diag([across, along])
    return np.concatenate([m, [[3.3], [5.1]]], axis=1)


def checker_tilted_study(width: int = 256, height: int = 256) -> Study:
    m = tilted_map()
    corners = np.array([[0.0, 0.0], [width, 0.0], [width, height], [0.0, height]])
    texel = corners @ m[:, :2].T + m[:, 2]
    pos = np.concatenate([corners, np.zeros((4, 1))], axis=1)
    idx = np.array([[0, 1, 2], [0, 2, 3]])
    cam = _pixel_camera(width, height)

    def make(min_filter, **kw):
        tex = checker_texture(TEX_SIZE, TEX_CELL, min_filter=min_filter, mag_filter="linear")
        mesh = raster.Mesh(pos, idx, uvs=texel / TEX_SIZE, texture=tex)
        return raster.render(mesh, cam, width, height, **kw).color

    reference = ref.checker_box_affine(m, width, height, TEX_CELL)[::-1, :, None] * 255.0
    settings = [Setting(FILTER_LABELS[f], lambda f=f: make(f)) for f in MIN_FILTERS]
    return Study("checker_tilted", "ortho view of a tilted checkered plane (2 x 12 texels a pixel, 8-texel cells); "
                 "exact area integral over each pixel's parallelogram", reference, (0,), settings)


def ground_camera(width: int, height: int) -> raster.Camera:
    return raster.Camera(transform.look_at((0.0, 1.0, 0.0), (0.0, 0.0, -2.0), (0.0, 1.0, 0.0)),
                         transform.perspective(40.0, width / height, 0.1, 100.0))


GROUND_EXTENT = 60.0  # the plane is [-60, 60]^2 in world units; the view never reaches its edge
GROUND_TILE = 1.0  # world units per texture repeat (64 texels, 8 checker cells)


def ground_texel_of_window(camera: raster.Camera, width: int, height: int):
    """The exact window-to-texel map of the ground study: ray through (x, y), hit on y = 0."""
    inv_proj = np.linalg.inv(camera.projection)
    world_from_eye = np.linalg.inv(camera.view)
    eye = world_from_eye[:3, 3]

    def texel_of_window(x, y):
        ndc = np.stack([2 * x / width - 1, 2 * y / height - 1, -np.ones_like(x), np.ones_like(x)], -1)
        p = ndc @ inv_proj.T
        d_eye = p[..., :3] / p[..., 3:]
        d = d_eye @ world_from_eye[:3, :3].T
        with np.errstate(divide="ignore", invalid="ignore"):
            t = -eye[1] / d[..., 1]
        hit = (d[..., 1] < 0) & np.isfinite(t)
        wx, wz = eye[0] + t * d[..., 0], eye[2] + t * d[..., 2]
        hit &= (np.abs(wx) < GROUND_EXTENT) & (np.abs(wz) < GROUND_EXTENT)
        # uvs are (x, -z) / GROUND_TILE (below), so texels are that times the texture size.
        return wx / GROUND_TILE * TEX_SIZE, -wz / GROUND_TILE * TEX_SIZE, hit

    return texel_of_window


def checker_ground_study(width: int = 256, height: int = 192, samples: int = 16) -> Study:
    cam = ground_camera(width, height)
    e = GROUND_EXTENT
    xz = np.array([[-e, e], [e, e], [e, -e], [-e, -e]])
    pos = np.stack([xz[:, 0], np.zeros(4), xz[:, 1]], -1)
    uvs = np.stack([xz[:, 0], -xz[:, 1]], -1) / GROUND_TILE
    idx = np.array([[0, 1, 2], [0, 2, 3]])

    def make(min_filter, **kw):
        tex = checker_texture(TEX_SIZE, TEX_CELL, min_filter=min_filter, mag_filter="linear")
        mesh = raster.Mesh(pos, idx, uvs=uvs, texture=tex)
        return raster.render(mesh, cam, width, height, **kw).color

    mean, frac = ref.checker_box_sampled(ground_texel_of_window(cam, width, height), width, height, TEX_CELL,
                                         n=samples)
    reference = (mean * frac)[::-1, :, None] * 255.0
    settings = [Setting(FILTER_LABELS[f], lambda f=f: make(f)) for f in MIN_FILTERS]
    for f in ("nearest", "linear_mipmap_linear"):
        settings += antialias_settings(lambda f=f, **kw: make(f, **kw), FILTER_LABELS[f] + " + ")
    return Study("checker_ground", f"perspective checkered ground plane; mean over each pixel from "
                 f"{samples}x{samples} stratified exact samples", reference, (0,), settings)


SPHERE_MATERIAL = dict(emission=(0.0, 0.0, 0.0, 1.0), ambient=(0.2, 0.2, 0.2, 1.0), diffuse=(0.75, 0.35, 0.2, 1.0),
                       specular=(0.8, 0.8, 0.8, 1.0), shininess=40.0)
SPHERE_LIGHT = dict(ambient=(0.0, 0.0, 0.0, 1.0), diffuse=(1.0, 1.0, 1.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
SPHERE_LIGHT_DIR = (1.0, 1.5, 2.0)
GLOBAL_AMBIENT = (0.2, 0.2, 0.2, 1.0)
SPHERE_TESSELLATIONS = ((12, 6), (24, 12), (48, 24), (96, 48), (192, 96))


def sphere_study(width: int = 128, height: int = 128) -> Study:
    view = transform.look_at((0.0, 0.0, 3.5), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    proj = transform.perspective(40.0, width / height, 0.5, 10.0)
    cam = raster.Camera(view, proj)
    light = raster.Light(position=(*SPHERE_LIGHT_DIR, 0.0), **SPHERE_LIGHT)
    material = raster.Material(**SPHERE_MATERIAL)
    meshes = {}
    for nu, nv in SPHERE_TESSELLATIONS:
        p, t, n = shapes.sphere(1.0, nu, nv)
        meshes[nu, nv] = raster.Mesh(p, t, normals=n, material=material)

    def make(tess, shading, **kw):
        scene = raster.Scene([meshes[tess]], lights=[light], ambient=GLOBAL_AMBIENT)
        return raster.render(scene, cam, width, height, shading=shading, background=(0, 0, 0, 0), **kw).color

    centre = (view @ [0.0, 0.0, 0.0, 1.0])[:3]
    light_eye = view[:3, :3] @ np.asarray(SPHERE_LIGHT_DIR)
    rgba, hit = ref.sphere_lighting(proj, centre, 1.0, light_eye, SPHERE_MATERIAL, SPHERE_LIGHT, GLOBAL_AMBIENT,
                                    width, height)
    hit_top = hit[::-1]
    settings = []
    for shading, name in (("flat", "flat"), ("smooth", "Gouraud"), ("phong", "Phong")):
        for tess in SPHERE_TESSELLATIONS:
            settings.append(Setting(f"{name} {tess[0]}x{tess[1]}", lambda tess=tess, s=shading: make(tess, s)))
    return Study("sphere", "lit sphere (one directional light, shininess 40), tessellations 12x6 to 192x96; "
                 "GL's lighting at each pixel centre on the true sphere", rgba[::-1] * 255.0, (0, 1, 2), settings,
                 mask=lambda img: hit_top & (img[..., 3] == 255))


STUDIES = {"edges": edges_study, "checker_tilted": checker_tilted_study, "checker_ground": checker_ground_study,
           "sphere": sphere_study}


# --- measuring ----------------------------------------------------------------------------------------


def image_error(image: np.ndarray, reference: np.ndarray, channels, mask=None) -> tuple[float, float, int]:
    """(RMSE, max abs, pixels) of ``image``'s ``channels`` against ``reference``, in 8-bit units."""
    diff = image[..., list(channels)].astype(np.float64) - reference[..., : len(channels)]
    if mask is not None:
        diff = diff[mask]
    else:
        diff = diff.reshape(-1, len(channels))
    if diff.size == 0:
        return float("nan"), float("nan"), 0
    return float(np.sqrt(np.mean(diff * diff))), float(np.abs(diff).max()), int(diff.shape[0])


def time_render(render: Callable[[], np.ndarray], repeats: int) -> tuple[float, float, np.ndarray]:
    """(median CPU ms, median wall ms, the last image) over ``repeats`` calls, after one untimed call that compiles.

    CPU time is the process's, all threads together: on a machine shared
    with other work it is far steadier than wall time (which a descheduled
    thread stretches 2 to 10 times), and it is what the setting costs.
    """
    image = render()
    cpu, wall = [], []
    for _ in range(repeats):
        c0, w0 = time.process_time(), time.perf_counter()
        image = render()
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    return float(np.median(cpu)) * 1e3, float(np.median(wall)) * 1e3, image


def measure(study: Study, repeats: int, log=print) -> list[dict]:
    """One row per setting of ``study``; a setting that raises NotImplementedError becomes a note instead."""
    rows = []
    for s in study.settings:
        try:
            ms, wall, img = time_render(s.render, repeats)
        except NotImplementedError as exc:
            study.notes.append(f"{s.label}: skipped, {exc}")
            log(f"  {study.name:15s} {s.label:28s} skipped: {exc}")
            continue
        mask = study.mask(img) if study.mask is not None else None
        rmse, max_abs, pixels = image_error(img, study.reference, study.channels, mask)
        rows.append(dict(study=study.name, setting=s.label, rmse=rmse, max_abs=max_abs, median_ms=ms,
                         wall_ms=wall, pixels=pixels, repeats=repeats))
        log(f"  {study.name:15s} {s.label:28s} rmse {rmse:7.3f}  max {max_abs:6.1f}  {ms:8.2f} ms cpu "
            f"({wall:.2f} wall)")
    mark_pareto(rows)
    return rows


def mark_pareto(rows: list[dict]) -> None:
    """Set ``row["front"]``: no other row of the same study is at least as fast and as accurate, and better in one."""
    for r in rows:
        r["front"] = not any(o is not r and o["study"] == r["study"] and o["median_ms"] <= r["median_ms"]
                             and o["rmse"] <= r["rmse"] and (o["median_ms"] < r["median_ms"] or o["rmse"] < r["rmse"])
                             for o in rows)


# --- writing ------------------------------------------------------------------------------------------


def _machine() -> dict:
    def git(*args):
        try:
            return subprocess.run(["git", *args], cwd=HERE, capture_output=True, text=True, timeout=10).stdout.strip()
        except (OSError, subprocess.SubprocessError):
            return ""

    return dict(date=_dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"), commit=git("rev-parse", "--short", "HEAD"),
                cpu=platform.processor() or platform.machine(), cores=os.cpu_count(),
                load=" ".join(f"{v:.2f}" for v in os.getloadavg()),
                threads=os.environ.get("NUMBA_NUM_THREADS", "default"), python=platform.python_version())


def write_csv(rows: list[dict], path: Path) -> None:
    cols = ["study", "setting", "rmse", "max_abs", "median_ms", "wall_ms", "pixels", "repeats", "front"]
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({**r, "rmse": f"{r['rmse']:.4f}", "max_abs": f"{r['max_abs']:.2f}",
                        "median_ms": f"{r['median_ms']:.3f}", "wall_ms": f"{r['wall_ms']:.3f}",
                        "front": int(r["front"])})


def front_summary(rows: list[dict]) -> dict[str, list[str]]:
    """Per study, the settings on the Pareto front, fastest first."""
    out: dict[str, list[str]] = {}
    for r in sorted(rows, key=lambda r: r["median_ms"]):
        if r["front"]:
            out.setdefault(r["study"], []).append(r["setting"])
    return out


def write_markdown(rows: list[dict], studies: list[Study], path: Path, meta: dict, command: str,
                   plot_name: str | None) -> None:
    lines = ["# Error against run time", "",
             f"Made by `{command}` on {meta['date']} (commit {meta['commit']}; {meta['cores']} cores, "
             f"load average {meta['load']} at the end, NUMBA_NUM_THREADS={meta['threads']}, "
             f"Python {meta['python']}).  Error in 8-bit units against the reference over the pixels compared "
             "(a perfect 8-bit image has RMSE about 0.29 and max 0.5); time is the median CPU time (all "
             "threads) of one `raster.render` call, compile excluded, over "
             f"{rows[0]['repeats'] if rows else 0} calls (the CSV has wall time too).  **front**: on the Pareto front of its study "
             "(no setting is both faster and more accurate).  Timings are noisy on this shared machine.", ""]
    if plot_name:
        lines += [f"![error against run time]({plot_name})", ""]
    for st in studies:
        lines += [f"## {st.name}", "", st.description + ".", ""]
        lines += [f"- *{n}*" for n in st.notes] + ([""] if st.notes else [])
        lines += ["| setting | RMSE | max abs | CPU ms | pixels | front |", "|---|---:|---:|---:|---:|:---:|"]
        for r in rows:
            if r["study"] == st.name:
                lines.append(f"| {r['setting']} | {r['rmse']:.2f} | {r['max_abs']:.1f} | {r['median_ms']:.2f} "
                             f"| {r['pixels']} | {'**yes**' if r['front'] else ''} |")
        lines.append("")
    lines += ["## On the front", ""]
    for name, labels in front_summary(rows).items():
        lines.append(f"- **{name}**: " + ", ".join(labels))
    path.write_text("\n".join(lines) + "\n")


def write_plot(rows: list[dict], path: Path) -> None:
    """Error (RMSE) against median time, log axes, one panel per study, the Pareto front joined and filled."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    plain = FuncFormatter(lambda v, _: f"{v:g}")
    names = list(dict.fromkeys(r["study"] for r in rows))
    cols = min(2, len(names))
    nrows = -(-len(names) // cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(6.4 * cols, 4.8 * nrows), squeeze=False)
    for ax, name in zip(axes.ravel(), names):
        rs = [r for r in rows if r["study"] == name]
        t = np.array([r["median_ms"] for r in rs])
        e = np.maximum(np.array([r["rmse"] for r in rs]), 1e-2)
        front = np.array([r["front"] for r in rs])
        ax.scatter(t[~front], e[~front], facecolors="none", edgecolors="tab:gray", label="dominated")
        order = np.argsort(t[front])
        ax.plot(t[front][order], e[front][order], "-o", color="tab:red", label="Pareto front", drawstyle="steps-post")
        for r, ti, ei in zip(rs, t, e):
            ax.annotate(r["setting"], (ti, ei), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):  # plain numbers at 1, 2 and 5 of each decade, not 2 x 10^0
            axis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
            axis.set_major_formatter(plain)
            axis.set_minor_formatter(NullFormatter())
        ax.set_title(name)
        ax.set_xlabel("median CPU time per render (ms)")
        ax.set_ylabel("RMSE (8-bit units)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    for ax in axes.ravel()[len(names):]:
        ax.set_visible(False)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(rows: list[dict], studies: list[Study], out: Path, command: str, stem: str = "accuracy",
                 plot: bool = True) -> dict[str, Path]:
    """Write ``<stem>.md``, ``<stem>.csv`` and (with ``plot``) ``<stem>.png`` into ``out``; returns the paths."""
    out.mkdir(parents=True, exist_ok=True)
    paths = dict(md=out / f"{stem}.md", csv=out / f"{stem}.csv")
    write_csv(rows, paths["csv"])
    if plot:
        paths["png"] = out / f"{stem}.png"
        write_plot(rows, paths["png"])
    write_markdown(rows, studies, paths["md"], _machine(), command, paths["png"].name if plot else None)
    return paths


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.accuracy", description=__doc__.split("\n")[0])
    p.add_argument("--repeats", type=int, default=15, help="timed renders per setting (median taken), default 15")
    p.add_argument("--only", action="append", choices=list(STUDIES), help="run only these studies")
    p.add_argument("--out", type=Path, default=RESULTS, help="output directory (default bench/results)")
    a = p.parse_args(argv)
    if a.repeats < 1:
        p.error("--repeats must be at least 1")
    command = " ".join(["python -m bench.accuracy", *(argv if argv is not None else sys.argv[1:])])
    if not antialias_available():
        print("note: raster.render has no samples=/antialias= yet; the anti-aliasing rows are skipped")
    studies, rows = [], []
    for name in a.only or list(STUDIES):
        print(f"{name}: building the reference")
        st = STUDIES[name]()
        studies.append(st)
        rows += measure(st, a.repeats)
    paths = write_report(rows, studies, a.out, command)
    for name, labels in front_summary(rows).items():
        print(f"front of {name}: {', '.join(labels)}")
    print("wrote " + ", ".join(str(p) for p in paths.values()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
