"""One draw, stage by stage: vertex, clip, window, setup, binning, raster.

``draw(fb, state, positions, triangles, colors=None)`` renders a batch of
triangles into a ``Framebuffer`` with a ``DrawState``:

- ``positions``: (N, 4) float64 object-space homogeneous positions
  ((N, 2) and (N, 3) arrays get GL's z = 0 and w = 1);
- ``triangles``: (M, 3) integer vertex indices, in submission order; the
  third vertex of each is the provoking vertex (GL's last vertex) for flat
  shading;
- ``colors``: (N, 4) float RGBA per vertex, or None for ``state.color``;
- ``normals``: (N, 3) object-space normals, or None for ``state.normal``
  (read only when ``state.lighting`` is set or a texture is sphere-mapped);
- ``texcoords``: (N, 1..4) texture coordinates, or None for
  ``state.texcoord`` (read only when ``state.texture`` is set).

Each stage is a function from arrays to arrays; the kernels live in
``kernels/`` and see only those arrays.  Callers (the scene API and
``raster.gl``) validate user input; ``draw`` checks shapes, dtypes and index
ranges again because nothing may reach a kernel unchecked.
"""

from __future__ import annotations

import math
import threading
from contextlib import contextmanager
from typing import NamedTuple

import numba
import numpy as np

from kernels import binning, key as K, multisample, raster as raster_kernel, setup as setup_kernel, vertex
from kernels.layout import TILE

from . import lighting as lowering
from .framebuffer import Framebuffer
from .state import DrawState
from .texgen import texture_coordinates

# Triangles set up, binned and rasterized at a time (raster.pipeline.draw): about 230 MB of
# setup rows and bins at most, whatever the batch.
CHUNK_TRIANGLES = 1 << 21

# Window coordinates stay within +-2**16 pixels after clipping to the guard
# band, which is what keeps setup's fixed-point arithmetic exact (kernels.setup).
GUARD_PIXELS = float(1 << 16)

_CULL = {None: setup_kernel.CULL_NONE, "back": setup_kernel.CULL_BACK,
         "front": setup_kernel.CULL_FRONT, "front_and_back": setup_kernel.CULL_BOTH}


class Setup(NamedTuple):
    """Setup's output: a row per triangle that may cover a pixel, contiguous arrays (about 110 bytes a row).

    Attributes stay with the vertices; the raster kernel reads them through
    ``verts``, so a row holds only what the triangle itself adds.  Rows are
    dense per chunk of triangles (``kernels.setup.setup``): chunk c's rows
    start at its first triangle's number, ``chunk_rows[c]`` of them, and
    binning lists row numbers.  ``flat_color`` is written only for keys
    that read it (neither Gouraud colours nor Phong: ``flat_color_needed``).
    """

    chunk_rows: np.ndarray  # (C,) int64 rows written per chunk
    tile_counts: np.ndarray  # (C, tiles) int64 rows of chunk c touching tile k
    front: np.ndarray  # (T,) uint8 bits: front-facing, box cut by the draw rect (kernels.setup.FRONT_FACING, BOX_CUT)
    bbox: np.ndarray  # (T, 4) int32 pixel box x0, y0, x1, y1 (inclusive), clipped to the draw rect
    edge_ab: np.ndarray  # (T, 6) int32 A, B of the three edge functions, fixed-point units
    edge_c: np.ndarray  # (T, 3) int64 their values at the centre of pixel (0, 0)
    zplane: np.ndarray  # (T, 3) float64 window depth plane over pixel coordinates
    inv_area: np.ndarray  # (T,) float64 1 / (twice the area) in fixed-point units
    verts: np.ndarray  # (T, 3) int32 vertex indices, counter-clockwise
    flat_color: np.ndarray  # (T,) uint32 packed colour of the provoking vertex


class _Workspace:
    """The vertex stage's and setup's arrays kept from draw to draw and grown as needed.

    A fresh 100 MB per frame for a 1M-triangle mesh costs its page faults
    again every frame; reusing the memory does not.  Vertex positions, lit
    colours and converted indices live here too (a 500k-vertex transform
    took 16 ms into fresh arrays and 7 ms into reused ones).  Arrays from
    here are valid until the next draw on the same thread: nothing may keep
    them.  Each thread has its own arrays: two threads rendering at once (a
    Dask worker's threads) must not grow or overwrite each other's while a
    kernel reads them.
    """

    def __init__(self):
        self._local = threading.local()

    @property
    def arrays(self) -> dict:
        if not hasattr(self._local, "arrays"):
            self._local.arrays = {}
        return self._local.arrays

    def get(self, name, shape, dtype):
        arr = self.arrays.get(name)
        n = math.prod(shape)  # not np.prod: a dozen calls a draw, and np.prod costs microseconds each
        if arr is None or arr.size < n or arr.dtype != dtype:
            arr = np.empty(max(n, 1024), dtype=dtype)
            self.arrays[name] = arr
        return arr[:n].reshape(shape)

    def release(self):
        self.arrays.clear()


workspace = _Workspace()


def window_transform(viewport, depth_range) -> np.ndarray:
    """(x0, sx, y0, sy, z0, sz) with x_w = x0 + sx * x_ndc and likewise for y and z."""
    x, y, w, h = viewport
    n, f = (min(max(float(v), 0.0), 1.0) for v in depth_range)
    return np.array([x + w / 2.0, w / 2.0, y + h / 2.0, h / 2.0, (n + f) / 2.0, (f - n) / 2.0])


def guard_band(viewport) -> np.ndarray:
    """Guard-band half-extents in NDC that keep window x, y within +-GUARD_PIXELS."""
    x, y, w, h = viewport
    cx, cy = abs(x + w / 2.0), abs(y + h / 2.0)
    return np.array([max(1.0, (GUARD_PIXELS - cx) / (w / 2.0)), max(1.0, (GUARD_PIXELS - cy) / (h / 2.0))])


def draw_rect(fb: Framebuffer, state: DrawState):
    """Pixels a draw may touch: framebuffer, viewport and scissor intersected."""
    vx, vy, vw, vh = state.viewport
    x0, y0, x1, y1 = max(vx, 0), max(vy, 0), min(vx + vw, fb.width), min(vy + vh, fb.height)
    if state.scissor is not None:
        sx, sy, sw, sh = state.scissor
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    return np.array([x0, y0, x1, y1], dtype=np.int64)


def _diffuse_follows_colors(lit) -> bool:
    """Whether colour material makes the vertex colours the diffuse colour of some face.

    GL's lit alpha is the diffuse alpha; unless it follows the vertex colours
    it is one value per face, so a triangle's three vertices share it.
    """
    return lit.color_material is not None and lit.color_material[1] in ("diffuse", "ambient_and_diffuse")


def feature_key(state: DrawState, smooth: bool, perspective: bool, packed=None, colors_one_alpha=False) -> int:
    key = 0
    if state.depth_test:
        key |= K.DEPTH_TEST | (K.DEPTH_FUNCS.index(state.depth_func) << K.DEPTH_FUNC_SHIFT)
        if state.depth_write:
            key |= K.DEPTH_WRITE
    lit = state.lighting
    if lit is not None and lit.per_pixel:
        key |= K.PHONG
        if lit.color_material is not None:
            key |= K.PHONG_COLOR
        if lit.separate_specular:
            key |= K.PHONG_SEPARATE
    elif smooth:
        key |= K.INTERP_COLOR
        if lit is not None and lit.separate_specular:
            key |= K.SECONDARY
        if (not _diffuse_follows_colors(lit)) if lit is not None else colors_one_alpha:
            key |= K.ONE_ALPHA
    if perspective:
        key |= K.PERSPECTIVE
    if packed is not None:
        key |= (K.TEXTURE | (int(packed.min_filter) << K.TEX_MIN_SHIFT) | (int(packed.wrap_s) << K.TEX_WRAP_S_SHIFT)
                | (int(packed.wrap_t) << K.TEX_WRAP_T_SHIFT)
                | (K.TEX_ENVS.index(state.texture.env_mode) << K.TEX_ENV_SHIFT))
        if packed.mag_filter == 1:
            key |= K.TEX_MAG_LINEAR
        if key & K.SECONDARY:
            # Textured: the specular colour is added after texturing, not inside the colour interpolation.
            key = (key & ~K.SECONDARY) | K.TEX_SEPARATE
    return key


_NO_TEXTURE = (np.zeros(1, dtype=np.uint32), np.zeros((1, 3), dtype=np.int32), np.zeros(12, dtype=np.float32))


def texture_stage(state: DrawState, pos, normals, shading: "Shading", texcoords):
    """The bound texture packed for the kernel and (s, t, q) appended to the attributes, or None."""
    tex = state.texture
    if tex is None:
        return None, shading, 0
    packed = tex.texture.packed()
    if not packed.complete:
        return None, shading, 0  # GL: an incomplete texture turns texturing off, silently

    def normals_eye():
        nm, _, _ = lowering.normal_transform(np.ascontiguousarray(state.eye_from_object, dtype=np.float64),
                                             "as_given")
        n = _normals(normals, len(pos), state) @ nm.T
        length = np.linalg.norm(n, axis=1, keepdims=True)
        return np.divide(n, length, out=np.zeros_like(n), where=length > 0)

    stq = texture_coordinates(state, tex, pos, texcoords, normals_eye)
    col = shading.attrs.shape[1]
    attrs = np.ascontiguousarray(np.concatenate([shading.attrs, stq], axis=1))
    return packed, shading._replace(attrs=attrs), col


class Shading(NamedTuple):
    """What the vertex stage hands on for colour: attributes and how to read them."""

    attrs: np.ndarray  # (N, Ka) float32
    width: int  # attributes per side that setup keeps per triangle
    two_side: bool  # attrs hold a back side after the front one (setup picks by facing)
    secondary: bool  # colour attributes carry specular rgb after rgba
    lights: np.ndarray
    material: np.ndarray
    model: np.ndarray
    cm: np.ndarray
    one_alpha: bool = False  # unlit: every vertex has the same alpha (kernels.key.ONE_ALPHA)


_NO_LIGHTS = (np.zeros((0, 21)), np.zeros((2, 17)), np.zeros(5), np.zeros(2, dtype=np.int64))


def _normals(normals, n: int, state: DrawState, one_row: bool = False) -> np.ndarray:
    """(N, 3) float64 normals; with ``one_row``, ``state.normal`` stays one (1, 3) row (the kernels take it so)."""
    if normals is None:
        one = np.asarray(state.normal, dtype=np.float64).reshape(1, 3)
        return one if one_row else np.ascontiguousarray(np.broadcast_to(one, (n, 3)))
    nrm = np.asarray(normals, dtype=np.float64)
    if nrm.shape != (n, 3):
        raise ValueError(f"normals must have shape ({n}, 3), got {nrm.shape}")
    return np.ascontiguousarray(nrm)


def vertex_shading(state: DrawState, pos, cols, normals) -> Shading:
    """Colours lit per vertex (Gouraud, flat), or the inputs of per-pixel lighting (Phong).

    ``cols`` (N, 4) float32 per vertex or one (1, 4) row for all (``_colors``);
    a constant colour or normal goes to the kernels as one row, not as an
    array of N copies.
    """
    lit = state.lighting
    n = len(pos)
    if cols.shape != (n, 4) and cols.shape != (1, 4):
        raise ValueError(f"colors must have shape ({n}, 4) or (1, 4), got {cols.shape}")
    if lit is None:
        # GL clamps colours to [0, 1] after lighting, here with none, before rasterization; into
        # the workspace, since a fresh array of a big mesh pays its page faults every frame.
        attrs = workspace.get("attrs", (n, 4), np.float32)
        if cols.shape[0] == 1:  # one colour for every vertex
            np.clip(np.broadcast_to(cols, (n, 4)), 0.0, 1.0, out=attrs)
            return Shading(attrs, 4, False, False, *_NO_LIGHTS, one_alpha=True)
        differ = vertex.clamp_colors(np.ascontiguousarray(cols, dtype=np.float32), attrs)  # also checks the alphas
        return Shading(attrs, 4, False, False, *_NO_LIGHTS, one_alpha=differ == 0)
    nrm = _normals(normals, n, state, one_row=True)
    cols = np.ascontiguousarray(cols, dtype=np.float32)
    mv = np.ascontiguousarray(state.eye_from_object, dtype=np.float64)
    nm, mode, rescale = lowering.normal_transform(mv, lit.normals)
    lights, material = lowering.pack_lights(lit), lowering.pack_material(lit)
    model, cm = lowering.pack_model(lit), lowering.color_material_masks(lit)
    if lit.per_pixel:
        width = 11 if lit.color_material is not None else 7
        attrs = workspace.get("attrs", (n, width), np.float32)
        vertex.phong_attributes(pos, nrm, cols, mv, nm, mode, rescale, lit.color_material is not None, attrs)
        return Shading(attrs, width, False, False, lights, material, model, cm)
    width = 7 if lit.separate_specular else 4
    attrs = workspace.get("attrs", (n, width * (2 if lit.two_side else 1)), np.float32)
    vertex.light(pos, nrm, cols, mv, nm, mode, rescale, lights, material, model, cm,
                 lit.two_side, lit.separate_specular, attrs)
    return Shading(attrs, width, lit.two_side, lit.separate_specular, lights, material, model, cm)


def _positions(positions) -> np.ndarray:
    pos = np.asarray(positions, dtype=np.float64)
    if pos.ndim != 2 or pos.shape[1] not in (2, 3, 4):
        raise ValueError(f"positions must have shape (N, 2), (N, 3) or (N, 4), got {pos.shape}")
    if pos.shape[1] < 4:
        # GL's defaults for missing coordinates: z = 0, w = 1.
        pad = np.zeros((len(pos), 4 - pos.shape[1]))
        pad[:, -1] = 1.0
        pos = np.concatenate([pos, pad], axis=1)
    return np.ascontiguousarray(pos)


# Index types the kernels take as they are; others are converted to int64 (kernels.vertex.classify).
_NATIVE_INDEX = (np.dtype(np.int32), np.dtype(np.uint32), np.dtype(np.int64))


def _triangles(triangles) -> np.ndarray:
    """(M, 3) C-contiguous indices of an integer type the kernels take; the range is checked by ``clip_stage``.

    int32, uint32 and int64 pass unconverted (converting a million
    triangles' uint32 indices to int64 every frame cost about 4 ms);
    others go to int64 in the workspace.
    """
    tris = np.asarray(triangles)
    if tris.size == 0:
        return np.zeros((0, 3), dtype=np.int64)
    if tris.ndim != 2 or tris.shape[1] != 3:
        raise ValueError(f"triangles must have shape (M, 3), got {tris.shape}")
    if not np.issubdtype(tris.dtype, np.integer):
        raise TypeError(f"triangles must be integers, got {tris.dtype}")
    if tris.dtype not in _NATIVE_INDEX or not tris.flags.c_contiguous or not tris.dtype.isnative:
        # Integer to int64 (uint64 beyond int64 wraps negative, which the range check refuses).
        out = workspace.get("triangles", tris.shape, np.int64)
        np.copyto(out, tris, casting="unsafe")
        tris = out
    return tris


def _bad_index(tris, n: int) -> None:
    """Raise ValueError naming the first row of ``tris`` with an index outside [0, n)."""
    bad = int(np.flatnonzero(((tris < 0) | (tris >= n)).any(axis=1))[0])
    raise ValueError(f"triangles row {bad} has an index outside [0, {n}): {tris[bad].tolist()}")


def _check_indices(tris, n: int) -> None:
    """The range check for draws that return before ``clip_stage`` (which checks as it classifies)."""
    if len(tris) and (tris.min() < 0 or tris.max() >= n):
        _bad_index(tris, n)


def _colors(colors, n: int, state: DrawState):
    """Vertex colours as given (unclamped: colour material takes them so; see vertex_shading).

    (N, 4) float32, or for ``state.color`` one (1, 4) row: the vertex stage
    takes a constant colour as it is instead of N copies of it.
    """
    if colors is None:
        return np.asarray(state.color, dtype=np.float32).reshape(1, 4), False
    c = np.asarray(colors, dtype=np.float32)
    if c.shape != (n, 4):
        raise ValueError(f"colors must have shape ({n}, 4), got {c.shape}")
    return np.ascontiguousarray(c), True


def _is_affine(state: DrawState, pos: np.ndarray) -> bool:
    """Whether every vertex ends with w == 1 so 1/w needs no interpolation."""
    last = np.array([0.0, 0.0, 0.0, 1.0])
    return (np.array_equal(state.clip_from_eye[3], last) and np.array_equal(state.eye_from_object[3], last)
            and bool(np.all(pos[:, 3] == 1.0)))


class Vertices(NamedTuple):
    """The vertex stage's output (in the workspace): what setup and the clipper read per vertex."""

    pos_window: np.ndarray  # (N, 4) float64 window x, y, z and 1/w
    xy_fixed: np.ndarray  # (N, 2) int32 window x, y in setup's fixed point
    codes: np.ndarray  # (N,) uint16 outcodes (kernels.vertex)
    window: np.ndarray  # (6,) the viewport and depth-range transform (window_transform)
    guard: np.ndarray  # (2,) guard-band half-extents in NDC (guard_band)


def _matrices(state: DrawState):
    return (np.ascontiguousarray(state.eye_from_object, dtype=np.float64),
            np.ascontiguousarray(state.clip_from_eye, dtype=np.float64))


def transform_vertices(pos, state: DrawState) -> Vertices:
    n = len(pos)
    # Kept from draw to draw like setup's rows: fresh arrays cost their page faults every frame
    # (24k vertices: 0.3 against 0.7 ms of process time).
    out = Vertices(workspace.get("pos_window", (n, 4), np.float64), workspace.get("xy_fixed", (n, 2), np.int32),
                   workspace.get("codes", (n,), np.uint16), window_transform(state.viewport, state.depth_range),
                   guard_band(state.viewport))
    vertex.transform(pos, *_matrices(state), out.window, out.guard, out.pos_window, out.xy_fixed, out.codes)
    return out


def clip_stage(tris, pos, state: DrawState, vertices: Vertices, colors):
    """Replace straddling triangles by their clipped fans, in submission order.

    ``colors`` stands for any per-vertex attributes, interpolated linearly in
    clip space.  Returns (triangles, provoking, skip, vertices, colors) for
    setup, ``vertices`` with the fans' vertices appended.  Raises ValueError
    for an index outside the vertex arrays: the classification checks every
    index before it reads one.  A vertex whose clip position is not finite
    (NaN or infinite input, or finite input that overflowed in the
    transforms) drops the triangles it belongs to, as Mesa drops them (its
    outcode's ``NONFINITE`` bit).  Clip positions are made here, only when
    some triangle is clipped.
    """
    cls = workspace.get("classes", (len(tris),), np.uint8)
    clips, bad = vertex.classify(tris, vertices.codes, cls)
    if bad:
        _bad_index(tris, len(pos))
    if clips == 0:
        # cls is INSIDE (0) or REJECT: setup skips the nonzero ones.
        return tris, tris[:, 2], cls, vertices, colors
    straddlers = np.flatnonzero(cls == vertex.CLIP)
    skip = cls == vertex.REJECT
    from .clip import clip_triangles

    pos_clip = np.empty((len(pos), 4))
    vertex.clip_positions(pos, *_matrices(state), pos_clip)
    clipped = clip_triangles(pos_clip, colors, tris[straddlers], guard=tuple(vertices.guard))
    n = len(pos)
    new_window = np.empty((len(clipped.positions), 4))
    new_fixed = np.empty((len(clipped.positions), 2), dtype=np.int32)
    vertex.window_from_clip(np.ascontiguousarray(clipped.positions), vertices.window, new_window, new_fixed)
    vertices = vertices._replace(pos_window=np.concatenate([vertices.pos_window, new_window]),
                                 xy_fixed=np.concatenate([vertices.xy_fixed, new_fixed]))
    colors = np.concatenate([colors, np.asarray(clipped.attrs, dtype=np.float32)])
    keep = np.flatnonzero(cls != vertex.CLIP)
    source = straddlers[clipped.source]
    # Fans go where their source triangle stood: np.insert keeps both orders (int64: the fans'
    # vertices are numbered after the given ones).
    at = np.searchsorted(keep, source)
    out_tris = np.insert(tris[keep].astype(np.int64), at, clipped.triangles + n, axis=0)
    provoking = np.insert(tris[keep, 2].astype(np.int64), at, tris[source, 2].astype(np.int64))
    out_skip = np.insert(skip[keep], at, False)
    return (np.ascontiguousarray(out_tris), np.ascontiguousarray(provoking),
            out_skip.view(np.uint8), vertices, colors)


def multisample_key(fb: Framebuffer, state: DrawState) -> int:
    """The key's sample bits: none for a one-sample buffer; all samples at the centre with GL_MULTISAMPLE off."""
    if fb.samples == 1:
        return 0
    key = multisample.code_of(fb.samples) << K.SAMPLES_SHIFT
    return key if state.multisample else key | K.SAMPLES_AT_CENTRE


def sample_reach(key: int) -> int:
    """How far (1/256 pixel, per axis) the key's samples lie from a pixel centre at most: setup's box reach."""
    if key & K.SAMPLES_AT_CENTRE:
        return 0
    return multisample.REACH[(key & K.SAMPLES_MASK) >> K.SAMPLES_SHIFT]


# Setup works in chunks of at least this many triangles, at most SETUP_CHUNKS of them (kernels.setup).
SETUP_CHUNK_TRIANGLES = 4096
SETUP_CHUNKS = 32


def flat_color_needed(key: int) -> bool:
    """Whether the raster kernel reads setup's flat colour for this key (neither Gouraud nor Phong colours)."""
    return not (key & (K.INTERP_COLOR | K.PHONG))


def offset_vertices(vertices: Vertices, sample_offset) -> None:
    """Move the window positions by minus ``sample_offset`` (1/256 pixel) and snap them again, in place."""
    vertices.pos_window[:, :2] -= np.asarray(sample_offset, dtype=np.float64) / setup_kernel.ONE
    setup_kernel.snap(vertices.pos_window, vertices.xy_fixed)


def setup_triangles(tris, provoking, skip, vertices: Vertices, shading: Shading, rect, state, tiles_x, tiles,
                    reach=0, flat=True) -> Setup:
    t = len(tris)
    ws = workspace
    chunks = max(1, min(SETUP_CHUNKS, t // SETUP_CHUNK_TRIANGLES))
    out = Setup(
        chunk_rows=ws.get("chunk_rows", (chunks,), np.int64),
        tile_counts=ws.get("tile_counts", (chunks, tiles), np.int64),
        front=ws.get("front", (t,), np.uint8),
        bbox=ws.get("bbox", (t, 4), np.int32),
        edge_ab=ws.get("edge_ab", (t, 6), np.int32),
        edge_c=ws.get("edge_c", (t, 3), np.int64),
        zplane=ws.get("zplane", (t, 3), np.float64),
        inv_area=ws.get("inv_area", (t,), np.float64),
        verts=ws.get("verts", (t, 3), np.int32),
        flat_color=ws.get("flat_color", (t,), np.uint32),
    )
    setup_kernel.setup(tris, provoking, skip, vertices.xy_fixed, vertices.pos_window, shading.attrs,
                       shading.two_side, shading.secondary, rect, reach, _CULL[state.cull_face],
                       state.front_face == "ccw", flat, tiles_x, *out)
    return out


def bin_rows(s: Setup, tiles_x: int):
    """(tile_start, tile_tris) for setup's rows, the lists in reused memory (kernels.binning)."""
    tile_tris = workspace.get("tile_tris", (int(s.tile_counts.sum()),), np.int32)
    return binning.bin_triangles(s.chunk_rows, s.tile_counts, s.bbox, tiles_x, tile_tris)


# Batches smaller than this run the vertex stage, setup and binning on the calling thread: each
# parallel kernel wakes the other threads, which on an idle machine costs more than a few
# thousand triangles' work (1k torus, 512x512: the four front-end kernels took about 0.9 ms on
# two threads and 0.2 ms on one).  The raster kernel always runs on all threads.
SERIAL_TRIANGLES = 8192


@contextmanager
def _front_end_threads(serial: bool):
    """Numba's thread count for the front-end kernels: 1 when ``serial`` (thread-local, restored)."""
    if not serial:
        yield
        return
    n = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        yield
    finally:
        numba.set_num_threads(n)


def draw(fb: Framebuffer, state: DrawState, positions, triangles, colors=None, normals=None, texcoords=None, *,
         specialised: bool = True, sample_offset=None) -> None:
    """Render one batch of triangles into ``fb`` (see the module docstring).

    ``sample_offset`` (dx, dy) in 1/256 pixel moves the geometry by minus
    that after clipping, so each pixel centre samples the scene at that
    offset (supersampling's passes); multiples of 1/256 keep the snapped
    vertices, and so coverage, exactly those of a sample there.
    ``specialised=False`` runs the raster kernel compiled with every feature
    in and the key tested at run time, for measuring what specialisation buys.
    """
    state.validate()
    pos = _positions(positions)
    tris = _triangles(triangles)
    if len(tris) == 0:
        return
    cols, per_vertex = _colors(colors, len(pos), state)
    rect = draw_rect(fb, state)
    if state.viewport[2] == 0 or state.viewport[3] == 0 or rect[0] >= rect[2] or rect[1] >= rect[3]:
        _check_indices(tris, len(pos))
        return  # GL allows an empty viewport; it draws nothing
    serial = len(tris) < SERIAL_TRIANGLES and len(pos) < SERIAL_TRIANGLES
    with _front_end_threads(serial):
        vertices = transform_vertices(pos, state)
        shading = vertex_shading(state, pos, cols, normals)
        packed, shading, tex_col = texture_stage(state, pos, normals, shading, texcoords)
        tris, provoking, skip, vertices, attrs = clip_stage(tris, pos, state, vertices, shading.attrs)
    shading = shading._replace(attrs=attrs)
    if sample_offset is not None:
        offset_vertices(vertices, sample_offset)
    perspective = not _is_affine(state, pos)
    # Lit colours vary over a triangle even where the vertex colours are all one.
    varying = per_vertex or state.lighting is not None
    smooth = varying and state.shade_model == "smooth"
    samples_key = multisample_key(fb, state)
    key = feature_key(state, smooth, perspective, packed, shading.one_alpha) | samples_key
    texels, levels, tparams = _NO_TEXTURE if packed is None else (packed.texels, packed.levels, packed.params)
    env_color = np.asarray(state.texture.env_color if packed is not None else (0, 0, 0, 0), dtype=np.float32)
    tex_alpha = bool(getattr(state.texture.texture, "has_alpha", True)) if packed is not None else True
    two_side = state.lighting is not None and state.lighting.two_side
    run = raster_kernel.rasterize if specialised else raster_kernel.rasterize_generic
    flat = flat_color_needed(key) or not specialised
    # Large batches go through setup, binning and raster a chunk at a time, in submission
    # order: setup's rows (about 110 bytes a triangle) and the bins stay bounded.
    for lo in range(0, len(tris), CHUNK_TRIANGLES):
        hi = min(lo + CHUNK_TRIANGLES, len(tris))
        with _front_end_threads(serial):
            s = setup_triangles(tris[lo:hi], provoking[lo:hi], skip[lo:hi], vertices, shading, rect, state,
                                fb.tiles_x, fb.tiles_x * fb.tiles_y, sample_reach(samples_key), flat)
            tile_start, tile_tris = bin_rows(s, fb.tiles_x)
        tiles = np.flatnonzero(np.diff(tile_start)).astype(np.int64)
        if len(tiles) == 0:
            continue
        clear_bits, clear_color, clear_depth, color, depth = fb.take_clear()
        if clear_bits:
            tiles = np.arange(fb.tiles_x * fb.tiles_y, dtype=np.int64)  # every tile takes the clear
        run(key, tiles, tile_start, tile_tris, fb.tiles_x, s.bbox, s.edge_ab, s.edge_c, s.zplane, s.inv_area,
            s.verts, s.flat_color, s.front, vertices.pos_window, shading.attrs, shading.width, two_side,
            shading.lights, shading.material, shading.model, shading.cm, tex_col, texels, levels, tparams, env_color,
            tex_alpha, np.int64(clear_bits), clear_color, clear_depth, color, depth)
