"""Animations: camera paths rendered to GIF or MP4.

A path is a list of ``Camera``s, one per frame.  ``turntable`` circles the
scene about its up axis, framing it; ``keyframes`` interpolates eye, at and
up through given keys with a Catmull-Rom spline (a cubic Hermite curve through
every key, the tangent at a key the difference of its neighbours over their
time span; C1, no overshoot control beyond that).  ``animate`` renders a path
(through ``raster.batch``, so a Dask client or a process pool can do the
frames) and writes it with imageio: GIF through Pillow, MP4 (and MOV, MKV)
through imageio-ffmpeg, the optional extra ``raster[video]``.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

from . import transform
from .batch import Job, iter_frames
from .scene import Camera, _as_scene

GIF_SUFFIXES = (".gif",)
VIDEO_SUFFIXES = (".mp4", ".mov", ".mkv")


def _positive_int(name: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise ValueError(f"{name} must be a positive integer, got {value!r}")
    return int(value)


def _unit3(name: str, value) -> np.ndarray:
    v = np.asarray(value, dtype=np.float64).ravel()
    if v.shape != (3,) or not np.all(np.isfinite(v)) or not np.linalg.norm(v) > 0:
        raise ValueError(f"{name} must be a non-zero finite 3-vector, got {value!r}")
    return v / np.linalg.norm(v)


def _bounds(scene) -> np.ndarray:
    b = np.asarray(scene, dtype=np.float64) if isinstance(scene, np.ndarray) else _as_scene(scene).bounds()
    if b.shape != (2, 3) or not np.all(np.isfinite(b)):
        raise ValueError(f"bounds must be a finite (2, 3) array, got shape {b.shape}")
    return b


def turntable(scene, frames: int = 120, *, aspect: float = 1.0, up=(0.0, 1.0, 0.0), elevation: float = 20.0,
              start: float = 0.0, degrees: float = 360.0, fovy: float = 40.0) -> list[Camera]:
    """``frames`` cameras on a circle about the scene's ``up`` axis, each framing the whole scene.

    ``scene`` is anything ``render`` takes, or a (2, 3) bounds array.  The
    eye stays ``elevation`` degrees above the horizontal plane through the
    centre of the scene's bounds, far enough for its bounding sphere to fit
    the view (``Camera.framing``), and turns counter-clockwise seen from
    above, starting at ``start`` degrees (0: on the side of +z for a +y up,
    of -y for a +z up).  A full turn leaves out its last frame, which would
    repeat the first, so the animation loops without a stutter.
    """
    frames = _positive_int("frames", frames)
    if not -90.0 < float(elevation) < 90.0:
        raise ValueError(f"elevation must be strictly between -90 and 90 degrees, got {elevation!r}")
    u = _unit3("up", up)
    bounds = _bounds(scene)
    # Where the turn starts: the first of +z, -y, +x not close to up, made horizontal.
    ref = next(a for a in np.array([[0.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]]) if abs(a.dot(u)) < 0.9)
    ref = ref - ref.dot(u) * u
    ref = ref / np.linalg.norm(ref)
    side = np.cross(u, ref)
    full_turn = np.isclose(abs(degrees) % 360.0, 0.0) and degrees != 0
    steps = frames if full_turn else max(frames - 1, 1)
    theta = np.radians(start + degrees * np.arange(frames) / steps)
    phi = np.radians(elevation)
    cameras = []
    for t in theta:
        direction = np.cos(phi) * (np.cos(t) * ref + np.sin(t) * side) + np.sin(phi) * u
        cameras.append(Camera.framing(bounds, aspect=aspect, fovy=fovy, direction=direction, up=u))
    return cameras


def _hermite_tangents(points: np.ndarray, times: np.ndarray, closed: bool) -> np.ndarray:
    """Catmull-Rom tangents: (p[i+1] - p[i-1]) / (t[i+1] - t[i-1]); one-sided at the ends of an open path."""
    if closed:
        period = times[-1] - times[0]
        p = points[:-1]
        t = times[:-1]
        nxt, prv = np.roll(p, -1, axis=0), np.roll(p, 1, axis=0)
        t_next = np.append(t[1:], t[0] + period)
        t_prev = np.insert(t[:-1], 0, t[-1] - period)
        m = (nxt - prv) / (t_next - t_prev)[:, None]
        return np.concatenate([m, m[:1]])
    m = np.empty_like(points)
    m[1:-1] = (points[2:] - points[:-2]) / (times[2:] - times[:-2])[:, None]
    m[0] = (points[1] - points[0]) / (times[1] - times[0])
    m[-1] = (points[-1] - points[-2]) / (times[-1] - times[-2])
    return m


def _hermite(points: np.ndarray, tangents: np.ndarray, times: np.ndarray, at: np.ndarray) -> np.ndarray:
    """The cubic Hermite curve through ``points`` with ``tangents`` at ``times``, sampled at ``at``."""
    seg = np.clip(np.searchsorted(times, at, side="right") - 1, 0, len(times) - 2)
    dt = times[seg + 1] - times[seg]
    s = ((at - times[seg]) / dt)[:, None]
    h00 = 2 * s**3 - 3 * s**2 + 1
    h10 = s**3 - 2 * s**2 + s
    h01 = -2 * s**3 + 3 * s**2
    h11 = s**3 - s**2
    return (h00 * points[seg] + h10 * dt[:, None] * tangents[seg]
            + h01 * points[seg + 1] + h11 * dt[:, None] * tangents[seg + 1])


def _keys(keys) -> np.ndarray:
    """(K, 3, 3): eye, at, up per key, from (eye, at) or (eye, at, up) tuples or dicts."""
    out = []
    for i, key in enumerate(keys):
        if isinstance(key, dict):
            unknown = set(key) - {"eye", "at", "up"}
            if unknown or not {"eye", "at"} <= set(key):
                raise ValueError(f"keys[{i}] must have 'eye', 'at' and optionally 'up', got {sorted(key)}")
            key = (key["eye"], key["at"], key.get("up", (0.0, 1.0, 0.0)))
        if not isinstance(key, (tuple, list)) or len(key) not in (2, 3):
            raise ValueError(f"keys[{i}] must be (eye, at) or (eye, at, up), got {key!r}")
        if len(key) == 2:
            key = (*key, (0.0, 1.0, 0.0))
        try:
            k = np.asarray(key, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"keys[{i}] must hold three-element vectors, got {key!r}") from None
        if k.shape != (3, 3) or not np.all(np.isfinite(k)):
            raise ValueError(f"keys[{i}] must hold finite three-element vectors, got {key!r}")
        out.append(k)
    if len(out) < 2:
        raise ValueError(f"keys must hold at least two keyframes, got {len(out)}")
    return np.stack(out)


def keyframes(keys, frames: int, *, times=None, closed: bool = False, projection=None, fovy: float = 40.0,
              aspect: float = 1.0, near: float = 0.1, far: float = 100.0) -> list[Camera]:
    """``frames`` cameras interpolated through ``keys``, each ``(eye, at)``, ``(eye, at, up)`` or a dict of those.

    Eye, at and up each follow a Catmull-Rom spline (a cubic Hermite curve
    through every key, its tangent at a key the difference of the two
    neighbours over their time span: C1); up is then made perpendicular to
    the view by ``look_at`` (docs/animation.md).
    ``times`` are the keys' times, increasing (default evenly spaced); for a
    ``closed`` path, which returns to the first key and loops, one more time
    gives when it is back at the first key.  An open path's first and last
    frames are its first and last keys; a closed path leaves out the frame
    that would repeat the first.  ``projection`` is a (4, 4) matrix, or
    ``perspective(fovy, aspect, near, far)`` if None.
    """
    frames = _positive_int("frames", frames)
    k = _keys(keys)
    if closed:
        k = np.concatenate([k, k[:1]])
    count = len(k)
    if times is None:
        t = np.arange(count, dtype=np.float64)
    else:
        t = np.asarray(times, dtype=np.float64).ravel()
        if t.shape != (count,):
            want = f"{count - 1} keys + 1 for the return to the first" if closed else f"one per key ({count})"
            raise ValueError(f"times must have {want}, got {t.shape[0]}")
        if not np.all(np.isfinite(t)) or not np.all(np.diff(t) > 0):
            raise ValueError(f"times must be finite and strictly increasing, got {t.tolist()}")
    if closed:
        at = t[0] + (t[-1] - t[0]) * np.arange(frames) / frames
    else:
        at = np.linspace(t[0], t[-1], frames) if frames > 1 else t[:1]
    curves = [_hermite(k[:, j], _hermite_tangents(k[:, j], t, closed), t, at) for j in range(3)]
    clip_from_eye = (transform.perspective(fovy, aspect, near, far) if projection is None
                     else np.asarray(projection, dtype=np.float64))
    cameras = []
    for f, (eye, target, up) in enumerate(zip(*curves)):
        try:
            view = transform.look_at(eye, target, up)
        except ValueError as exc:
            raise ValueError(f"keyframes: frame {f} (time {at[f]:.6g}): {exc}") from None
        cameras.append(Camera(view, clip_from_eye))
    return cameras


def _writer(path: Path, fps: float, width: int, height: int):
    """``(append(rgb), close())`` for ``path``, chosen by its suffix; checked before any frame is rendered."""
    suffix = path.suffix.lower()
    if suffix in GIF_SUFFIXES:
        import imageio.v3 as iio

        # Pillow writes on close; it merges a frame identical to the one before into a longer one.
        handle = iio.imopen(path, "w", plugin="pillow")
        return (lambda rgb: handle.write(rgb, is_batch=False, duration=1000.0 / fps, loop=0)), handle.close
    if suffix in VIDEO_SUFFIXES:
        if importlib.util.find_spec("imageio_ffmpeg") is None:
            raise ModuleNotFoundError(
                f"writing {suffix} needs imageio-ffmpeg: pip install 'raster[video]' (or pip install imageio-ffmpeg)")
        if width % 2 or height % 2:
            raise ValueError(f"{suffix} (H.264, yuv420p) needs an even width and height, got {width}x{height}")
        import imageio.v2 as iio2

        handle = iio2.get_writer(path, format="FFMPEG", mode="I", fps=fps, codec="libx264",
                                 pixelformat="yuv420p", macro_block_size=1, quality=8)
        return handle.append_data, handle.close
    raise ValueError(f"output must end in one of {GIF_SUFFIXES + VIDEO_SUFFIXES}, got {path.name!r}")


def animate(scene, path, width: int, height: int, output, *, fps: float = 30.0, client=None,
            processes: int | None = None, progress: bool | None = None, **options) -> Path:
    """Render ``scene`` along ``path`` (a list of Cameras) to ``output`` (.gif, .mp4, .mov, .mkv).

    ``options`` are ``render``'s keywords; ``client``, ``processes`` and
    ``progress`` are ``raster.batch.iter_frames``'s (a tqdm bar on a
    terminal by default).  Frames are written as they come, in order; the
    alpha channel is dropped.  Returns the output path.
    """
    cameras = list(path)
    for i, camera in enumerate(cameras):
        if not isinstance(camera, Camera):
            raise TypeError(f"path[{i}] must be a raster.Camera, got {type(camera).__name__}")
    if not cameras:
        raise ValueError("path must hold at least one camera")
    if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not 0 < fps <= 1000:
        raise ValueError(f"fps must be a number in (0, 1000], got {fps!r}")
    output = Path(output)
    if not callable(scene):
        scene = _as_scene(scene)  # a model path is loaded once, not for every frame
    frames = iter_frames([Job(scene, camera) for camera in cameras], width, height, client=client,
                         processes=processes, progress=progress, **options)
    append, close = _writer(output, float(fps), width, height)
    try:
        for frame in frames:
            append(np.ascontiguousarray(frame.color[..., :3]))
    except BaseException:
        close()
        output.unlink(missing_ok=True)  # no half-written animation left behind
        raise
    close()
    return output
