"""Pictures for notebooks: frames side by side, and the outputs made visible.

``frames_grid(items, columns=None)`` lays Frames (their colour), Grids or
uint8 images out in rows, each in a cell the size of the largest, centred, and
gives a ``Grid`` that shows itself in Jupyter (``_repr_png_``) and saves as
PNG.  ``preview(frame, name)`` turns one of a Frame's arrays (``raster.outputs``)
into an RGBA8 picture to put in such a grid.
"""

from __future__ import annotations

import numpy as np

from .outputs import OUTPUTS, png_bytes


class Grid:
    """Several pictures as one RGBA8 ``image`` (H, W, 4) uint8, shown in Jupyter."""

    def __init__(self, image: np.ndarray):
        self.image = image

    def _repr_png_(self) -> bytes:
        return png_bytes(self.image)

    def save(self, path) -> None:
        """Write the grid (PNG, or anything imageio writes)."""
        import imageio.v3 as iio

        iio.imwrite(str(path), self.image)

    def __repr__(self) -> str:
        return f"Grid({self.image.shape[1]}x{self.image.shape[0]})"


def _rgba(item, i: int) -> np.ndarray:
    image = np.asarray(item.color if hasattr(item, "color") else item.image if isinstance(item, Grid) else item)
    if image.dtype != np.uint8:
        raise TypeError(f"frames[{i}] must be a Frame or a uint8 image, got dtype {image.dtype}")
    if image.ndim == 2:
        image = image[..., None]
    if image.ndim != 3 or image.shape[2] not in (1, 3, 4) or 0 in image.shape[:2]:
        raise ValueError(f"frames[{i}] must be an (H, W), (H, W, 3) or (H, W, 4) image, got shape {image.shape}")
    if image.shape[2] == 1:
        image = np.repeat(image, 3, axis=2)
    if image.shape[2] == 3:
        image = np.concatenate([image, np.full(image.shape[:2] + (1,), 255, np.uint8)], axis=2)
    return image


def frames_grid(frames, columns: int | None = None, gap: int = 4, background=(255, 255, 255, 255)) -> Grid:
    """``frames`` (Frames, Grids or uint8 images) in rows of ``columns`` (all in one row by default).

    Each picture sits centred in a cell as large as the largest; cells are
    ``gap`` pixels apart, on ``background`` (RGBA8).
    """
    items = [frames] if hasattr(frames, "color") or isinstance(frames, np.ndarray) else list(frames)
    if not items:
        raise ValueError("frames must hold at least one Frame or image")
    images = [_rgba(item, i) for i, item in enumerate(items)]
    if columns is None:
        columns = len(images)
    if isinstance(columns, bool) or not isinstance(columns, (int, np.integer)) or columns < 1:
        raise ValueError(f"columns must be a positive integer, got {columns!r}")
    if isinstance(gap, bool) or not isinstance(gap, (int, np.integer)) or gap < 0:
        raise ValueError(f"gap must be a non-negative integer, got {gap!r}")
    bg = np.asarray(background)
    if bg.shape != (4,) or not np.all((bg >= 0) & (bg <= 255)):
        raise ValueError(f"background must be 4 integers in [0, 255], got {background!r}")
    columns = min(int(columns), len(images))
    rows = -(-len(images) // columns)
    cell_h = max(im.shape[0] for im in images)
    cell_w = max(im.shape[1] for im in images)
    out = np.empty((rows * cell_h + (rows - 1) * gap, columns * cell_w + (columns - 1) * gap, 4), np.uint8)
    out[:] = bg.astype(np.uint8)
    for k, im in enumerate(images):
        r, c = divmod(k, columns)
        y = r * (cell_h + gap) + (cell_h - im.shape[0]) // 2
        x = c * (cell_w + gap) + (cell_w - im.shape[1]) // 2
        out[y:y + im.shape[0], x:x + im.shape[1]] = im
    return Grid(out)


def _ids_rgba(ids: np.ndarray) -> np.ndarray:
    """Each id its own colour (a hash of it), background black."""
    h = (ids.astype(np.int64) + 1) * np.int64(2654435761) & np.int64(0xFFFFFF)
    rgb = np.stack([(h >> 16) & 255, (h >> 8) & 255, h & 255], axis=-1).astype(np.uint8) | np.uint8(64)
    rgb[ids < 0] = 0
    return rgb


def preview(frame, name: str) -> np.ndarray:
    """A Frame's output ``name`` as an (H, W, 4) uint8 picture.

    "color" as is; "depth" and "linear_depth" grey, near white, far dark,
    stretched over the drawn pixels, background black; "normal" as
    ``(n + 1) / 2`` in RGB, background black; ids in hashed colours.
    """
    if name == "color":
        return frame.color
    if name not in OUTPUTS:
        raise ValueError(f"name must be 'color' or one of {OUTPUTS}, got {name!r}")
    value = getattr(frame, name)
    if value is None:
        raise ValueError(f"the frame has no {name}: render it with outputs=({name!r},)")
    if name in ("object_id", "triangle_id"):
        rgb = _ids_rgba(value)
    elif name == "normal":
        rgb = np.round((np.clip(value, -1, 1) + 1) * 127.5).astype(np.uint8)
        rgb[~value.any(axis=-1)] = 0
    else:
        # Window depth: the clear value is 1, or 0 under reversed_z; linear depth: inf.
        drawn = (value > 0.0) & (value < 1.0) if name == "depth" else np.isfinite(value)
        grey = np.zeros(value.shape, dtype=np.uint8)
        if drawn.any():
            lo, hi = float(value[drawn].min()), float(value[drawn].max())
            t = (value[drawn] - lo) / (hi - lo) if hi > lo else np.zeros(int(drawn.sum()))
            grey[drawn] = np.round(255 - 200 * t).astype(np.uint8)
        rgb = np.repeat(grey[..., None], 3, axis=-1)
    return np.concatenate([rgb, np.full(rgb.shape[:2] + (1,), 255, np.uint8)], axis=-1)
