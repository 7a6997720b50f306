"""The outputs dataset makers need, beside colour: per-pixel depth, normals and ids.

``render(..., outputs=(...))`` fills these ``Frame`` arrays (top-down, like
``color``); a plain render computes none of them:

- ``depth``: (H, W) float32 window depth in [0, 1] (always there: the z-buffer);
- ``linear_depth``: (H, W) float32 eye-space depth, ``-z_eye`` (distance
  along the view direction, positive in front of the eye); ``inf`` where
  nothing is drawn;
- ``normal``: (H, W, 3) float32 unit eye-space normals, the vertex normals
  interpolated as Phong shading does (``shading="flat"``: the face normal,
  on the front side); (0, 0, 0) where nothing is drawn;
- ``object_id``: (H, W) int32 index of the mesh in ``scene.meshes``;
- ``triangle_id``: (H, W) int32 index of the triangle in its mesh's
  ``indices``; both -1 where nothing is drawn.

How: an **id pass** renders the meshes once more through the unchanged
pipeline with lighting and texturing off and flat shading, each triangle's
provoking vertex coloured with its global index ``offset(mesh) + t + 1``
packed into RGBA8.  Setup packs a flat colour as ``floor(c * 255 + 0.5)``
(``kernels/setup.py``) and the raster kernel stores it unchanged, so a
channel given as ``float32(b / 255)`` comes back as ``b`` exactly: the error
of ``b / 255`` in float32 is at most ``255 * 2**-24`` after the multiply,
far below the 0.5 of the rounding.  Visibility is the colour pass's: the
same positions, transforms, clipping, culling and depth test give the same
coverage and the same depth values bit for bit (tests/test_outputs.py checks
it).  A clipped triangle's pieces keep its provoking vertex
(``pipeline.clip_stage``), so they keep its id.

The attributes are then recovered from the triangle under each pixel
(``kernels/outputs.py``, one parallel pass over the pixels): the pixel
centre's ray meets the triangle's plane where its homogeneous barycentrics
are ``b ~ [V0 V1 V2]^-1 s`` (V_i the vertices' clip-space (x, y, w), s the
pixel's (x_ndc, y_ndc, 1); Olano and Greer's 2D homogeneous rasterization),
the perspective-correct barycentrics the raster kernel interpolates with,
valid for any projection matrix and for vertices behind the eye.  Eye
position and normals are interpolated with them in float64.  That linear depth is exact to float32 storage; inverting
the float32 window depth (``linear_depth_from_window``) loses precision far
from the near plane (figures in docs/outputs.md).
"""

from __future__ import annotations

import dataclasses
import json
import struct
import zlib
from pathlib import Path

import numpy as np

from kernels.outputs import pixel_attributes

from .framebuffer import Framebuffer
from .pipeline import draw
from .state import DrawState

OUTPUTS = ("depth", "linear_depth", "normal", "object_id", "triangle_id")
# Those that need the id pass (window depth is the colour pass's z-buffer).
_FROM_IDS = ("linear_depth", "normal", "object_id", "triangle_id")
_MAX_IDS = (1 << 32) - 1  # id 0 is the background; RGBA8 holds 32 bits


def requested(outputs) -> tuple[str, ...]:
    """The names in ``outputs`` (a name or an iterable of names), checked, in ``OUTPUTS`` order."""
    if outputs is None:
        return ()
    names = (outputs,) if isinstance(outputs, str) else outputs
    try:
        names = tuple(names)
    except TypeError:
        raise TypeError(f"outputs must be a name or a sequence of names, got {type(outputs).__name__}") from None
    for i, name in enumerate(names):
        if not isinstance(name, str):
            raise TypeError(f"outputs[{i}] must be a str, got {type(name).__name__}")
        if name not in OUTPUTS:
            raise ValueError(f"outputs[{i}] must be one of {OUTPUTS}, got {name!r}")
    return tuple(n for n in OUTPUTS if n in names)


# --- the id pass --------------------------------------------------------------------------------

def encode_ids(ids: np.ndarray) -> np.ndarray:
    """(M,) ids in [0, 2**32) as (M, 4) float32 colours that RGBA8 packing turns back into their bytes."""
    rgba = np.ascontiguousarray(ids, dtype="<u4").view(np.uint8).reshape(-1, 4)  # byte 0 the lowest
    return rgba.astype(np.float32) / np.float32(255.0)


def decode_ids(color: np.ndarray) -> np.ndarray:
    """(H, W, 4) uint8 RGBA as (H, W) uint32 ids, byte 0 the lowest."""
    return np.ascontiguousarray(color).view("<u4")[..., 0].astype(np.uint32)


def triangle_offsets(meshes) -> np.ndarray:
    """(len(meshes) + 1,) int64: mesh m's triangles have global indices offsets[m] .. offsets[m + 1] - 1."""
    counts = [len(m.indices) for m in meshes]
    offsets = np.concatenate([[0], np.cumsum(counts, dtype=np.int64)]).astype(np.int64)
    if offsets[-1] > _MAX_IDS - 1:
        raise ValueError(f"outputs with ids need at most {_MAX_IDS - 1} triangles in the scene, got {offsets[-1]}")
    return offsets


def id_pass(width: int, height: int, base: DrawState, view: np.ndarray, meshes, offsets: np.ndarray):
    """Draw ``meshes`` with their global triangle index + 1 as colour: ((H, W) uint32 ids, (H, W) depth).

    ``base`` is the colour pass's state (projection, viewport, depth test,
    culling, front face); lighting and texture are dropped, shading is flat.
    Only the provoking vertex (the third) of each triangle gets a vertex of
    its own, coloured with the id; the other two keep the mesh's vertices.
    """
    fb = Framebuffer(width, height)
    # Depth cleared to the far end of the depth range: 1, or 0 under render(reversed_z=True).
    fb.clear(color=(0.0, 0.0, 0.0, 0.0), depth=float(base.depth_range[1]))
    state = dataclasses.replace(base, lighting=None, texture=None, shade_model="flat", viewport=(0, 0, width, height),
                                scissor=None)
    for mesh, offset in zip(meshes, offsets[:-1]):
        n, m = len(mesh.positions), len(mesh.indices)
        if m == 0:
            continue
        state.eye_from_object = view @ mesh.transform
        positions = np.concatenate([mesh.positions, mesh.positions[mesh.indices[:, 2]]])
        tris = mesh.indices.copy()
        tris[:, 2] = n + np.arange(m)
        colors = np.zeros((n + m, 4), dtype=np.float32)
        colors[n:] = encode_ids(offset + 1 + np.arange(m, dtype=np.int64))
        draw(fb, state, positions, tris, colors)
    return decode_ids(fb.read_color()), fb.read_depth()


# --- attributes from the triangle under each pixel ----------------------------------------------

def pixel_ndc(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """(H, W) NDC x and y of the pixel centres of a top-down image over the viewport (0, 0, W, H)."""
    x = (np.arange(width) + 0.5) * (2.0 / width) - 1.0
    y = 1.0 - (np.arange(height) + 0.5) * (2.0 / height)  # row 0 is the top
    return np.broadcast_to(x[None, :], (height, width)), np.broadcast_to(y[:, None], (height, width))


def _homogeneous(positions: np.ndarray) -> np.ndarray:
    if positions.shape[1] == 4:
        return positions
    return np.concatenate([positions, np.ones((len(positions), 1))], axis=1)


def _apply(matrix: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """``matrix @ row`` for each row.  (``rows @ matrix.T`` measured 30x slower: the transposed view.)"""
    return rows @ np.ascontiguousarray(matrix.T)


def _unit(v: np.ndarray) -> np.ndarray:
    length = np.sqrt(np.einsum("...i,...i->...", v, v))[..., None]
    return np.divide(v, length, out=np.zeros_like(v), where=length > 0)


def _vertex_arrays(meshes, view: np.ndarray, projection: np.ndarray, normals: bool, flat: bool):
    """All meshes' vertices, stacked, as ``kernels.outputs.pixel_attributes`` reads them, and their triangles."""
    tris, clip_xyw, eye_zw, eye_xyz, eye_normals = [], [], [], [], []
    first = 0
    for mesh in meshes:
        eye_from_object = view @ mesh.transform
        eye = _apply(eye_from_object, _homogeneous(mesh.positions))
        clip_xyw.append(_apply(projection, eye)[:, [0, 1, 3]])
        eye_zw.append(eye[:, 2:4])
        if normals and flat:
            with np.errstate(divide="ignore", invalid="ignore"):
                eye_xyz.append(eye[:, :3] / eye[:, 3:4])
        elif normals:
            normal_from_object = np.linalg.inv(eye_from_object[:3, :3]).T
            eye_normals.append(_unit(_apply(normal_from_object, mesh.vertex_normals())))  # GL_NORMALIZE per vertex
        tris.append(mesh.indices + first)
        first += len(mesh.positions)

    def stack(parts, width):
        return np.ascontiguousarray(np.concatenate(parts)) if parts else np.zeros((0, width))

    return (stack(tris, 3).astype(np.int64), stack(clip_xyw, 3), stack(eye_zw, 2), stack(eye_xyz, 3),
            stack(eye_normals, 3))


def attributes(gid: np.ndarray, meshes, offsets: np.ndarray, view: np.ndarray, projection: np.ndarray,
               names, flat: bool, front_ccw: bool) -> dict:
    """The requested per-pixel arrays from the id image ``gid`` (H, W) uint32 (0 = background)."""
    height, width = gid.shape
    out = {}
    if "object_id" in names or "triangle_id" in names:
        covered = np.flatnonzero(gid.ravel())
        g = gid.ravel()[covered].astype(np.int64) - 1
        mesh_of = np.searchsorted(offsets, g, side="right") - 1
        for name, value in (("object_id", mesh_of), ("triangle_id", g - offsets[mesh_of])):
            if name in names:
                ids = np.full(height * width, -1, dtype=np.int32)
                ids[covered] = value
                out[name] = ids.reshape(height, width)
    want_depth, want_normal = "linear_depth" in names, "normal" in names
    if not (want_depth or want_normal):
        return out
    tris, clip_xyw, eye_zw, eye_xyz, eye_normals = _vertex_arrays(meshes, view, projection, want_normal, flat)
    if gid.size and int(gid.max()) > len(tris):
        raise ValueError(f"gid holds triangle {int(gid.max()) - 1}, the meshes have {len(tris)}")
    depth = np.full((height, width) if want_depth else (1, 1), np.inf, dtype=np.float32)
    normal = np.zeros((height, width, 3) if want_normal else (1, 1, 3), dtype=np.float32)
    pixel_attributes(np.ascontiguousarray(gid, dtype=np.uint32), tris, clip_xyw, eye_zw, eye_xyz, eye_normals,
                     flat, not front_ccw, want_depth, want_normal, depth, normal)
    if want_depth:
        out["linear_depth"] = depth
    if want_normal:
        out["normal"] = normal
    return out


def linear_depth_from_window(depth: np.ndarray, projection: np.ndarray, depth_range=(0.0, 1.0)) -> np.ndarray:
    """Eye-space depth ``-z_eye`` from window depth (H, W), by inverting the projection per pixel.

    The alternative to ``render(outputs=("linear_depth",))`` that needs no id
    pass; its precision is that of float32 window depth, which is poor far
    from the near plane of a perspective projection (docs/outputs.md).
    Background pixels come out at the far plane, not ``inf``.  Under
    ``render(reversed_z=True)`` pass ``depth_range=(1.0, 0.0)``.
    """
    height, width = depth.shape
    n, f = depth_range
    xs, ys = pixel_ndc(width, height)
    z_ndc = (depth.astype(np.float64) - (n + f) / 2.0) / ((f - n) / 2.0)
    ndc = np.stack([xs, ys, z_ndc, np.ones_like(z_ndc)], axis=-1)
    eye = _apply(np.linalg.inv(projection), ndc.reshape(-1, 4)).reshape(ndc.shape)
    return (-eye[..., 2] / eye[..., 3]).astype(np.float32)


def eye_depth_bounds(projection: np.ndarray) -> tuple[float, float]:
    """The least and greatest ``-z_eye`` over the view volume (its eight corners): where linear depth can be."""
    corners = np.array([[x, y, z, 1.0] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
    eye = _apply(np.linalg.inv(projection), corners)
    d = -eye[:, 2] / eye[:, 3]
    return float(d.min()), float(d.max())


def fill(frame, names, meshes, base: DrawState, view: np.ndarray, shading: str) -> None:
    """Set the requested arrays of ``frame`` (a ``raster.Frame`` of the colour pass)."""
    if not any(n in _FROM_IDS for n in names):
        return
    offsets = triangle_offsets(meshes)
    gid, _ = id_pass(frame.width, frame.height, base, view, meshes, offsets)
    arrays = attributes(gid, meshes, offsets, view, base.clip_from_eye, names, shading == "flat",
                        base.front_face == "ccw")
    for name, value in arrays.items():
        setattr(frame, name, value)


# --- files --------------------------------------------------------------------------------------

def png16(image: np.ndarray) -> bytes:
    """A 16-bit greyscale (H, W) or RGB (H, W, 3) PNG of a uint16 image.

    Written here because imageio's Pillow plugin cannot write 16-bit colour:
    PNG stores samples big-endian, each row after a filter byte (0: none).
    """
    image = np.asarray(image)
    if image.dtype != np.uint16 or image.ndim not in (2, 3) or (image.ndim == 3 and image.shape[2] != 3):
        raise ValueError(f"png16 takes a (H, W) or (H, W, 3) uint16 image, got {image.shape} {image.dtype}")
    height, width = image.shape[:2]
    rows = np.ascontiguousarray(image.astype(">u2")).reshape(height, -1).view(np.uint8)
    raw = np.concatenate([np.zeros((height, 1), dtype=np.uint8), rows], axis=1).tobytes()

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    color_type = 0 if image.ndim == 2 else 2
    header = struct.pack(">IIBBBBB", width, height, 16, color_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 6))
            + chunk(b"IEND", b""))


def png_bytes(image: np.ndarray) -> bytes:
    """An 8-bit PNG of an (H, W), (H, W, 3) or (H, W, 4) uint8 image, through imageio."""
    import imageio.v3 as iio

    return iio.imwrite("<bytes>", np.asarray(image), extension=".png")


def _ids_png(ids: np.ndarray):
    """ids + 1 as uint16 (0 = background), or None when the largest does not fit."""
    if ids.size and int(ids.max()) + 1 > 65535:
        return None
    return (ids.astype(np.int64) + 1).astype(np.uint16)


def save_outputs(frame, directory, linear_depth_range=None) -> dict:
    """Write every array of ``frame`` to ``directory`` as NPY and 16-bit PNG, and ``outputs.json``.

    Files: ``color.png`` (RGBA8); ``depth.npy`` and ``depth.png``
    (``round(depth * 65535)``); ``linear_depth.npy`` and ``linear_depth.png``
    (0 = background, else ``1 + round((d - lo) / (hi - lo) * 65534)`` with
    ``(lo, hi) = linear_depth_range``, by default the camera's view volume,
    so every frame of one camera shares the scale); ``normal.npy`` and
    ``normal.png`` (RGB, ``round((n + 1) / 2 * 65535)``, background 0, which
    no unit normal maps to); ``object_id`` and ``triangle_id`` ``.npy``
    (int32, -1 = background) and ``.png`` (uint16 ``id + 1``, 0 =
    background) when the largest id fits 16 bits, else NPY only.
    ``outputs.json`` says how each PNG decodes.  Returns that description.
    """
    if frame.linear_depth is not None:  # checked before any file is written
        lo, hi = _depth_range(frame, linear_depth_range)
        d = frame.linear_depth
        finite = np.isfinite(d)
        if finite.any() and (d[finite].min() < lo or d[finite].max() > hi):
            raise ValueError(f"linear_depth_range ({lo}, {hi}) does not hold the frame's linear depth "
                             f"[{d[finite].min()}, {d[finite].max()}]")
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "color.png").write_bytes(png_bytes(frame.color))
    info = {"color": {"png": "color.png", "dtype": "uint8"}}
    if frame.camera is not None:
        info["camera"] = {"view": frame.camera.view.tolist(), "projection": frame.camera.projection.tolist(),
                          "note": "eye_from_world and clip_from_eye, 4x4, column vectors"}

    def write(name, array, png=None, **decode):
        np.save(directory / f"{name}.npy", array)
        entry = {"npy": f"{name}.npy", "dtype": str(array.dtype)}
        if png is not None:
            (directory / f"{name}.png").write_bytes(png16(png))
            entry.update(png=f"{name}.png", **decode)
        info[name] = entry

    depth = frame.depth
    write("depth", depth, np.round(np.clip(depth, 0.0, 1.0) * 65535.0).astype(np.uint16),
          decode="depth = png / 65535")
    if frame.linear_depth is not None:
        png = np.zeros(d.shape, dtype=np.uint16)
        png[finite] = 1 + np.round((d[finite] - lo) / (hi - lo) * 65534.0).astype(np.uint16)
        write("linear_depth", d, png, offset=lo, scale=(hi - lo) / 65534.0,
              decode="linear_depth = offset + (png - 1) * scale; png 0 = background")
    if frame.normal is not None:
        n = frame.normal
        png = np.round((np.clip(n, -1.0, 1.0) + 1.0) * 32767.5).astype(np.uint16)
        png[~n.any(axis=-1)] = 0
        write("normal", n, png, decode="normal = png / 32767.5 - 1; png (0, 0, 0) = background")
    for name in ("object_id", "triangle_id"):
        ids = getattr(frame, name)
        if ids is not None:
            write(name, ids, _ids_png(ids), decode="id = png - 1; png 0 = background")
    (directory / "outputs.json").write_text(json.dumps(info, indent=2) + "\n")
    return info


def _depth_range(frame, given):
    if given is None:
        if frame.camera is None:
            raise ValueError("linear_depth_range is needed for a Frame that has no camera")
        lo, hi = eye_depth_bounds(frame.camera.projection)
    else:
        try:
            r = np.asarray(given, dtype=np.float64).ravel()
        except (TypeError, ValueError):
            r = np.zeros(0)
        if r.shape != (2,) or not np.all(np.isfinite(r)):
            raise ValueError(f"linear_depth_range must be two finite floats, got {given!r}")
        lo, hi = float(r[0]), float(r[1])
    if not hi > lo:
        raise ValueError(f"linear_depth_range must have lo < hi, got ({lo}, {hi})")
    return lo, hi
