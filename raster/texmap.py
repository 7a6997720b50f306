"""Procedural texture mappings: per-vertex texture coordinates for a mesh, seams split.

What it takes and gives.  Meshes are ``positions`` (N, 3) float64 and
``indices`` (M, 3) int64, counter-clockwise seen from outside, as in
``raster.shapes``; texture coordinates are ``uvs`` (N, 2) float64, (s, t) in
GL's sense: t = 0 is the bottom row of a picture (``raster.Texture`` flips its
top-down image so that its last row is at t = 0).

- ``parametric(nu, nv)``: the triangles and (s, t) of a (nu + 1) x (nv + 1)
  vertex grid; ``textured_plane``, ``textured_sphere`` and ``textured_torus``
  evaluate ``raster.shapes``' surfaces on it.  s = 0 and s = 1 are separate
  vertices at the same position (and t = 0, t = 1 on the torus), so no
  triangle wraps from s ~ 1 back to s ~ 0.  Each surface is parameterised so
  that dP/ds x dP/dt points outward: the grid's triangles are then
  counter-clockwise seen from outside and the picture reads unmirrored there.
- ``cylindrical`` and ``spherical``: the course's mappings of any mesh,
  ``u = 1/2 + atan2(z, x) / 2 pi`` around the axis through ``centre``, and v
  from the height range or ``1/2 + asin(y / r) / pi``.  Seen from outside this
  u runs clockwise around +y, so the picture reads mirrored from outside (as
  from inside); ``1 - u`` or a texture matrix ``scale(-1, 1, 1)`` turns it.
- ``split_seams``: what both mappings do to the mesh, exposed for other
  per-vertex coordinates.  The result needs the repeat wrap on s: seam
  triangles get u up to 1.5.
- ``die_cube`` and ``die_texture``: the course's die on a cube, with the atlas
  layout in ``DIE_FACES``.
"""

from __future__ import annotations

import numbers

import numpy as np

__all__ = [
    "DIE_FACES", "cylindrical", "cylindrical_uv", "die_cube", "die_texture", "parametric", "spherical",
    "spherical_uv", "split_seams", "textured_plane", "textured_sphere", "textured_torus",
]

_AXES = {"x": 0, "y": 1, "z": 2}

# A vertex this close to the mapping's axis (relative to the mesh's largest
# distance from it) has no defined angle: atan2(0, 0).  Relative, because a
# grid pole is sin(pi) = 1.2e-16 off the axis, not 0.
_AXIS_EPS = 1e-9


# ---------------------------------------------------------------------------
# Checking input


def _positions(positions) -> np.ndarray:
    p = np.asarray(positions)
    if not (np.issubdtype(p.dtype, np.floating) or np.issubdtype(p.dtype, np.integer)):
        raise TypeError(f"positions must be numbers, got dtype {p.dtype}")
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"positions must have shape (N, 3), got {p.shape}")
    p = np.ascontiguousarray(p, dtype=np.float64)
    if not np.isfinite(p).all():
        row = int(np.flatnonzero(~np.isfinite(p).all(axis=1))[0])
        raise ValueError(f"positions must be finite: row {row} is {p[row].tolist()}")
    return p


def _indices(indices, n: int) -> np.ndarray:
    idx = np.asarray(indices)
    if idx.size == 0:
        return np.zeros((0, 3), dtype=np.int64)
    if not np.issubdtype(idx.dtype, np.integer):
        raise TypeError(f"indices must be integers, got dtype {idx.dtype}")
    if idx.ndim != 2 or idx.shape[1] != 3:
        raise ValueError(f"indices must have shape (M, 3), got {idx.shape}")
    bad = ((idx < 0) | (idx >= n)).any(axis=1)
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise ValueError(f"indices must lie in [0, {n}): row {row} is {idx[row].tolist()}")
    return np.ascontiguousarray(idx, dtype=np.int64)


def _attributes(attributes, n: int) -> dict[str, np.ndarray]:
    if attributes is None:
        return {}
    if not isinstance(attributes, dict):
        raise TypeError(f"attributes must be a dict of per-vertex arrays, got {type(attributes).__name__}")
    out = {}
    for name, a in attributes.items():
        a = np.asarray(a)
        if a.ndim == 0 or len(a) != n:
            raise ValueError(f"attributes[{name!r}] must have one row per vertex ({n}), got shape {a.shape}")
        out[name] = a
    return out


def _axis(axis) -> int:
    if axis not in _AXES:
        raise ValueError(f"axis must be 'x', 'y' or 'z', got {axis!r}")
    return _AXES[axis]


def _centre(centre, p: np.ndarray) -> np.ndarray:
    if centre is None:  # the bounding box's centre: independent of how densely a part is meshed
        return (p.min(0) + p.max(0)) / 2.0 if len(p) else np.zeros(3)
    c = np.asarray(centre, dtype=np.float64)
    if c.shape != (3,) or not np.isfinite(c).all():
        raise ValueError(f"centre must be three finite numbers, got {centre!r}")
    return c


def _count(value, name: str, least: int) -> int:
    if not isinstance(value, numbers.Integral) or isinstance(value, bool):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    if value < least:
        raise ValueError(f"{name} must be at least {least}, got {value}")
    return int(value)


def _positive(value, name: str) -> float:
    if not isinstance(value, numbers.Real) or isinstance(value, bool) or not np.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return float(value)


# ---------------------------------------------------------------------------
# Parametric: the (s, t) grid and the shapes built on it


def parametric(nu: int, nv: int):
    """Triangles and texture coordinates of a (nu + 1) x (nv + 1) vertex grid.

    Returns ``indices`` (2 nu nv, 3) int64 and ``uvs`` ((nu + 1)(nv + 1), 2)
    float64: vertex (i, j), row ``i * (nv + 1) + j``, has (s, t) = (i / nu,
    j / nv), both from 0 to 1 inclusive.  A surface evaluated at these
    parameters has its seam columns as separate vertices (unlike
    ``raster.shapes._grid``'s wrapped grids), so no triangle spans s ~ 1 to
    s ~ 0.  Cell (i, j) is the triangles (a, b, c), (a, c, d) with a = (i, j),
    b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1): counter-clockwise in
    the (s, t) plane, i.e. seen from the side dP/ds x dP/dt points to.
    """
    nu = _count(nu, "nu", 1)
    nv = _count(nv, "nv", 1)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * (nv + 1) + j
    b = a + (nv + 1)
    c = b + 1
    d = a + 1
    tris = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    s, t = np.meshgrid(np.arange(nu + 1) / nu, np.arange(nv + 1) / nv, indexing="ij")
    return tris.astype(np.int64), np.stack([s, t], -1).reshape(-1, 2)


def _compact(keep: np.ndarray, indices: np.ndarray, *arrays):
    """Drop the vertices not in ``keep`` (none of them used by ``indices``)."""
    remap = np.cumsum(keep) - 1
    return (remap[indices],) + tuple(a[keep] for a in arrays)


def textured_plane(size: float = 2.0, n: int = 1):
    """``raster.shapes.plane`` with texture coordinates: the same vertices and triangles.

    A square in z = 0 facing +z, n x n cells; s runs along +x and t along +y,
    so the picture stands upright seen from +z.  Returns ``positions, indices,
    normals, uvs``.
    """
    size = _positive(size, "size")
    n = _count(n, "n", 1)
    tris, uvs = parametric(n, n)
    xy = (uvs - 0.5) * size
    pos = np.concatenate([xy, np.zeros((len(uvs), 1))], axis=1)
    return pos, tris, np.broadcast_to([0.0, 0.0, 1.0], pos.shape).copy(), uvs


def textured_sphere(radius: float = 1.0, nu: int = 32, nv: int = 16):
    """``raster.shapes.sphere`` with texture coordinates: poles on y, nu columns, nv rows of cells.

    s goes once around (s = 0 and s = 1 at x > 0, z = 0: the seam column is
    duplicated), eastward seen from outside (from +x towards -z); t from the
    south pole (t = 0) to the north pole (t = 1).  A pole is not one vertex but
    one per column, the vertex of that column's one cap triangle, with s at the
    column's middle ((i + 1/2) / nu), so the cap triangles do not shear the
    texture; the degenerate half of each cap cell is left out.  Returns
    ``positions, indices, normals, uvs`` with (nu + 1)(nv - 1) + 2 nu vertices
    and 2 nu (nv - 1) triangles.
    """
    radius = _positive(radius, "radius")
    nu = _count(nu, "nu", 3)
    nv = _count(nv, "nv", 2)
    tris, uvs = parametric(nu, nv)
    s, t = uvs[:, 0], uvs[:, 1]
    lon = 2.0 * np.pi * s  # shapes.sphere's u: x = cos, z = -sin, so dP/ds x dP/dt is outward
    colat = np.pi * (1.0 - t)
    normal = np.stack([np.sin(colat) * np.cos(lon), np.cos(colat), -np.sin(colat) * np.sin(lon)], -1)
    grid = normal.reshape(nu + 1, nv + 1, 3)
    grid[nu] = grid[0]  # the seam column at exactly the same points: shared edges stay watertight
    grid[:, 0] = (0.0, -1.0, 0.0)  # exact poles, not sin(pi) = 1.2e-16 off the axis
    grid[:, nv] = (0.0, 1.0, 0.0)
    st = uvs.reshape(nu + 1, nv + 1, 2)
    st[:nu, [0, nv], 0] = ((np.arange(nu) + 0.5) / nu)[:, None]

    # Cap cells: keep the triangle that is not degenerate, the one through
    # column i's pole vertex: (a, c, d) at the south, (a, b, d) at the north.
    cells = tris.reshape(2, nu, nv, 3)
    first, second = cells[0], cells[1]  # (a, b, c), (a, c, d) per cell (i, j)
    north = first[:, nv - 1].copy()
    north[:, 2] = second[:, nv - 1, 2]  # (a, b, c) -> (a, b, d): c and d are both the pole
    tris = np.concatenate([second[:, 0], first[:, 1:nv - 1].reshape(-1, 3), second[:, 1:nv - 1].reshape(-1, 3),
                           north])
    keep = np.ones((nu + 1, nv + 1), dtype=bool)
    keep[nu, [0, nv]] = False  # the seam column's pole vertices: no cap triangle uses them
    tris, normal, uvs = _compact(keep.reshape(-1), tris, normal, uvs)
    return radius * normal, tris, normal, uvs


def textured_torus(major: float = 1.0, minor: float = 0.4, nu: int = 32, nv: int = 16):
    """``raster.shapes.torus`` with texture coordinates: around the y axis, seams split both ways.

    s goes once around the y axis, counter-clockwise seen from +y (from +x
    towards -z); t once around the tube, from the outer equator over the top
    (+y) and through the hole.  Both seams (s = 0/1 at x > 0, t = 0/1 on the
    outer equator) are duplicated: (nu + 1)(nv + 1) vertices, 2 nu nv
    triangles.  Returns ``positions, indices, normals, uvs``.
    """
    major = _positive(major, "major")
    minor = _positive(minor, "minor")
    nu = _count(nu, "nu", 3)
    nv = _count(nv, "nv", 3)
    tris, uvs = parametric(nu, nv)
    # shapes.torus's u runs the other way (its grid is clockwise from outside);
    # u = -2 pi s makes dP/ds x dP/dt point out of the tube.
    u = -2.0 * np.pi * uvs[:, 0]
    v = 2.0 * np.pi * uvs[:, 1]
    normal = np.stack([np.cos(u) * np.cos(v), np.sin(v), np.sin(u) * np.cos(v)], -1)
    centre = np.stack([major * np.cos(u), np.zeros_like(u), major * np.sin(u)], -1)
    grid_n = normal.reshape(nu + 1, nv + 1, 3)
    grid_c = centre.reshape(nu + 1, nv + 1, 3)
    for g in (grid_n, grid_c):  # seam rows and columns at exactly the same points
        g[nu] = g[0]
        g[:, nv] = g[:, 0]
    return centre + minor * normal, tris, normal, uvs


# ---------------------------------------------------------------------------
# Cylindrical and spherical: per-vertex coordinates, then the seams


def _around(p: np.ndarray, k: int, centre: np.ndarray):
    """Angle coordinate u in [0, 1], distance from the axis, height along it.

    For the y axis u = 1/2 + atan2(z, x) / 2 pi; the other axes take the
    cyclic permutation of (x, y, z) that carries y to them: atan2(y, z) around
    x, atan2(x, y) around z.
    """
    q = p - centre
    a, b = q[:, (k + 2) % 3], q[:, (k + 1) % 3]  # y axis: (x, z)
    u = 0.5 + np.arctan2(b, a) / (2.0 * np.pi)
    r = np.hypot(a, b)
    return u, r, q[:, k]


def _on_axis(r: np.ndarray) -> np.ndarray:
    scale = r.max() if len(r) else 0.0
    return r <= _AXIS_EPS * scale


def _cylindrical(p, axis, height_range, centre):
    k = _axis(axis)
    c = _centre(centre, p)
    u, r, _ = _around(p, k, c)
    h = p[:, k]  # heights in the mesh's own coordinates, not relative to the centre
    if height_range is None:
        lo, hi = (h.min(), h.max()) if len(h) else (0.0, 1.0)
    else:
        try:
            lo, hi = (float(x) for x in height_range)
        except (TypeError, ValueError):
            raise ValueError(f"height_range must be two numbers (low, high), got {height_range!r}") from None
        if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
            raise ValueError(f"height_range must be finite with low < high, got {height_range!r}")
    v = (h - lo) / (hi - lo) if hi > lo else np.full_like(h, 0.5)  # a flat mesh: mid-height
    return np.stack([u, v], -1), _on_axis(r)


def _spherical(p, axis, centre):
    k = _axis(axis)
    c = _centre(centre, p)
    u, r_axis, h = _around(p, k, c)
    r = np.sqrt(r_axis * r_axis + h * h)
    with np.errstate(invalid="ignore", divide="ignore"):
        sin_beta = np.where(r > 0.0, h / np.where(r > 0.0, r, 1.0), 0.0)
    v = 0.5 + np.arcsin(np.clip(sin_beta, -1.0, 1.0)) / np.pi
    return np.stack([u, v], -1), _on_axis(r_axis)


def cylindrical_uv(positions, axis: str = "y", height_range=None, centre=None) -> np.ndarray:
    """Per-vertex cylindrical coordinates (N, 2), before seam handling; see ``cylindrical``."""
    return _cylindrical(_positions(positions), axis, height_range, centre)[0]


def spherical_uv(positions, centre=None, axis: str = "y") -> np.ndarray:
    """Per-vertex spherical coordinates (N, 2), before seam handling; see ``spherical``."""
    return _spherical(_positions(positions), axis, centre)[0]


def split_seams(indices, u, singular=None):
    """Duplicate vertices so that no triangle's u crosses the seam at u = 0 ~ 1.

    ``indices`` (M, 3), ``u`` (N,) in [0, 1] (an angle over 2 pi), ``singular``
    (N,) bool: vertices where u is undefined (on the axis, atan2(0, 0)).

    Per triangle, among its corners with a defined u: if their spread max - min
    is more than 1/2 the triangle crosses the seam, and the corners below its
    widest circular gap get u + 1, which leaves the smallest spread that any
    such shift can (at most 1/2 unless the triangle winds around the axis).
    A singular corner gets the mean u of the triangle's other (shifted)
    corners, in a vertex of its own per triangle: a pole shared by a fan of
    triangles takes each one's middle instead of shearing them all.

    Returns ``indices`` (M, 3) (triangles in the same order, corners in the
    same order), ``source`` (N', ) int64 (the input vertex each output vertex
    copies: carry any per-vertex array along as ``a[source]``) and ``u``
    (N',).  The first N output vertices are the input's, in order: each keeps
    the u of its first use (its own, or shifted, or a singular corner's) and
    later different uses are appended.
    """
    u = np.asarray(u, dtype=np.float64)
    if u.ndim != 1:
        raise ValueError(f"u must have shape (N,), got {u.shape}")
    n = len(u)
    idx = _indices(indices, n)
    sing = np.zeros(n, dtype=bool) if singular is None else np.asarray(singular, dtype=bool)
    if sing.shape != (n,):
        raise ValueError(f"singular must have shape ({n},), got {sing.shape}")
    m = len(idx)

    tu = u[idx]  # (M, 3)
    defined = ~sing[idx]
    # Candidate shifts: none, or +1 on every defined corner up to and including corner k.
    cand = np.zeros((m, 4, 3), dtype=np.int64)
    cand[:, 1:, :] = defined[:, None, :] & (tu[:, None, :] <= tu[:, :, None])
    shifted = tu[:, None, :] + cand
    hi = np.where(defined[:, None, :], shifted, -np.inf).max(-1)
    lo = np.where(defined[:, None, :], shifted, np.inf).min(-1)
    spread = np.where(defined.any(-1)[:, None], hi - lo, 0.0)  # (M, 4)
    best = np.argmin(spread, axis=1)  # ties to the first: no shift wins over an equal one
    best[spread[:, 0] <= 0.5] = 0
    shift = cand[np.arange(m), best]  # (M, 3)
    corner_u = tu + shift

    count = defined.sum(-1)
    mean = np.where(defined, corner_u, 0.0).sum(-1) / np.maximum(count, 1)
    mean[count == 0] = 0.5  # all three on the axis: nothing to take a middle of
    corner_u = np.where(defined, corner_u, mean[:, None])

    # One output vertex per distinct (vertex, shift), and per singular corner.
    flat_src = idx.reshape(-1)
    key = np.where(defined.reshape(-1), flat_src * 2 + shift.reshape(-1), 2 * n + np.arange(3 * m))
    keys, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    by_use = np.argsort(first, kind="stable")  # distinct keys in order of first use
    key_src = flat_src[first]
    _, primary_at = np.unique(key_src[by_use], return_index=True)
    primary = np.zeros(len(keys), dtype=bool)
    primary[by_use[primary_at]] = True
    slot = np.empty(len(keys), dtype=np.int64)
    slot[primary] = key_src[primary]
    extra = by_use[~primary[by_use]]
    slot[extra] = n + np.arange(len(extra))

    new_idx = slot[inverse].reshape(m, 3)
    source = np.concatenate([np.arange(n, dtype=np.int64), key_src[extra]])
    new_u = u[source].copy()
    new_u[new_idx.reshape(-1)] = corner_u.reshape(-1)
    return new_idx, source, new_u


def _mapped(p, idx, uv, singular, attrs):
    new_idx, source, u = split_seams(idx, uv[:, 0], singular)
    uvs = np.stack([u, uv[source, 1]], -1)
    out = (p[source], new_idx, uvs)
    if attrs is None:
        return out
    return out + ({name: a[source] for name, a in attrs.items()},)


def cylindrical(positions, indices, axis: str = "y", height_range=None, centre=None, attributes=None):
    """The cylindrical mapping of a mesh, seams split.

    u = 1/2 + atan2(z, x) / 2 pi with x, z relative to ``centre`` (default the
    centre of the bounding box) and the axis along y (``axis`` "x" or "z":
    the cyclic permutation of (x, y, z) that carries y to them: atan2(y, z)
    around x, atan2(x, y) around z); v = (h - low) / (high - low) with
    h the coordinate along the axis and (low, high) = ``height_range``, by
    default the mesh's extent (a mesh with none gets v = 1/2).  The seam is at
    -x (u = 0 ~ 1); triangles across it are split as ``split_seams`` says, and
    vertices on the axis (a cap's centre) take the middle of each triangle's
    other two.

    Returns ``positions, indices, uvs`` (new arrays, more vertices, the same
    triangles in the same order) and, when ``attributes`` (a dict of per-vertex
    arrays: normals, colours, ...) is given, a fourth item: that dict with
    every array duplicated the same way.
    """
    p = _positions(positions)
    idx = _indices(indices, len(p))
    attrs = None if attributes is None else _attributes(attributes, len(p))
    uv, singular = _cylindrical(p, axis, height_range, centre)
    return _mapped(p, idx, uv, singular, attrs)


def spherical(positions, indices, centre=None, axis: str = "y", attributes=None):
    """The spherical mapping of a mesh, seams and poles split.

    u as ``cylindrical``; v = 1/2 + beta / pi with beta = asin(y / r) the
    elevation seen from ``centre`` (default the centre of the bounding box):
    v = 1 at the north pole (+y), 0 at the south.  A pole vertex (on the axis,
    where atan2 is undefined) is duplicated per triangle with the mean u of
    that triangle's other two vertices.  Returns as ``cylindrical``.
    """
    p = _positions(positions)
    idx = _indices(indices, len(p))
    attrs = None if attributes is None else _attributes(attributes, len(p))
    uv, singular = _spherical(p, axis, centre)
    return _mapped(p, idx, uv, singular, attrs)


# ---------------------------------------------------------------------------
# The die on a cube

# The atlas is a 4 x 3 grid of square cells (a 4:3 picture), the unfolded cube
# as a cross: the middle row goes once around the cube, the top and bottom sit
# above and below the front.  Rows count from the TOP of the picture (row 0 is
# the top, as imageio gives it); the texture coordinates below take GL's t = 0
# at the bottom.  1, 2 and 3 run counter-clockwise around their common corner
# (-x, +y, +z), as on Western dice.
#
#              col 0     col 1     col 2     col 3
#   row 0                2 (+y)
#   row 1     3 (-x)    1 (+z)    4 (+x)    6 (-z)
#   row 2                5 (-y)
#
# Each cell is that face as seen from outside, folded the way the cross folds:
# the front upright, the top's lower edge on the front's upper edge, the
# bottom's upper edge on the front's lower edge, the left, right and back
# going around with their vertical edges shared.
DIE_FACES = (  # (pips, outward normal, (row, column) of the atlas cell, counted from the top left)
    (1, (0, 0, 1), (1, 1)),
    (2, (0, 1, 0), (0, 1)),
    (3, (-1, 0, 0), (1, 0)),
    (4, (1, 0, 0), (1, 2)),
    (5, (0, -1, 0), (2, 1)),
    (6, (0, 0, -1), (1, 3)),
)

# For each face: the corner at cell-local (s, t) = (0, 0), and the directions
# in which the cell's s and t run on the cube (s x t = the outward normal).
_DIE_FRAMES = {
    1: ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
    2: ((0, 1, 1), (1, 0, 0), (0, 0, -1)),
    3: ((0, 0, 0), (0, 0, 1), (0, 1, 0)),
    4: ((1, 0, 1), (0, 0, -1), (0, 1, 0)),
    5: ((0, 0, 0), (1, 0, 0), (0, 0, 1)),
    6: ((1, 0, 0), (-1, 0, 0), (0, 1, 0)),
}

# Pip centres in a cell, as (x, y) fractions from the cell's top-left corner.
_PIPS = {
    1: ((0.5, 0.5),),
    2: ((0.25, 0.25), (0.75, 0.75)),
    3: ((0.25, 0.25), (0.5, 0.5), (0.75, 0.75)),
    4: ((0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)),
    5: ((0.25, 0.25), (0.75, 0.25), (0.5, 0.5), (0.25, 0.75), (0.75, 0.75)),
    6: ((0.25, 0.25), (0.75, 0.25), (0.25, 0.5), (0.75, 0.5), (0.25, 0.75), (0.75, 0.75)),
}
PIP_RADIUS = 0.09  # of a cell's side
_PIP_RGB = (32, 32, 32)


def die_cube():
    """The unit cube [0, 1]^3 (centred at (1/2, 1/2, 1/2)) with a die's faces from ``die_texture``.

    24 vertices, four per face in the order of ``DIE_FACES`` (vertices
    4 (k - 1) .. 4 k - 1 show k pips), each face's corners at cell-local
    (s, t) = (0, 0), (1, 0), (1, 1), (0, 1), counter-clockwise seen from
    outside; 12 triangles (two per face, (0, 1, 2) and (0, 2, 3) of its four).
    Each face's uvs span exactly its atlas cell: s in [col / 4, (col + 1) / 4],
    t in [(2 - row) / 3, (3 - row) / 3] (row 0 at the top of the picture is
    at the top of t).  Returns ``positions, indices, normals, uvs``.
    """
    local = np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])
    pos, normals, uvs = [], [], []
    for pips, normal, (row, col) in DIE_FACES:
        origin, e_s, e_t = (np.array(v, dtype=np.float64) for v in _DIE_FRAMES[pips])
        pos.append(origin + local[:, :1] * e_s + local[:, 1:] * e_t)
        normals.append(np.broadcast_to(np.array(normal, dtype=np.float64), (4, 3)))
        uvs.append(np.stack([(col + local[:, 0]) / 4.0, (2 - row + local[:, 1]) / 3.0], -1))
    base = np.arange(6)[:, None] * 4
    tris = np.stack([base + [0, 1, 2], base + [0, 2, 3]], 1).reshape(-1, 3)
    return np.concatenate(pos), tris.astype(np.int64), np.concatenate(normals), np.concatenate(uvs)


def die_texture(size: int = 64) -> np.ndarray:
    """The die atlas of ``DIE_FACES``: an (3 size, 4 size, 4) uint8 RGBA picture, top-down.

    ``size`` is a cell's side in pixels (at least 16, so pips stay apart).
    Face cells are opaque white with dark grey pips (discs of radius
    ``PIP_RADIUS * size``, edges antialiased by their pixel coverage); the six
    unused cells are transparent white (alpha 0), so bilinear filtering and
    mipmaps at the cube's edges blend in only white.  Pass it to
    ``raster.Texture`` as it is (that flips it to GL's bottom-up rows).
    """
    size = _count(size, "size", 16)
    img = np.full((3 * size, 4 * size, 4), 255, dtype=np.uint8)
    img[..., 3] = 0
    centres = (np.arange(size) + 0.5) / size  # pixel centres, in cell fractions
    y, x = np.meshgrid(centres, centres, indexing="ij")
    for pips, _, (row, col) in DIE_FACES:
        dark = np.zeros((size, size))
        for px, py in _PIPS[pips]:
            d = np.hypot(x - px, y - py) * size  # pixels
            dark = np.maximum(dark, np.clip(PIP_RADIUS * size - d + 0.5, 0.0, 1.0))
        cell = np.empty((size, size, 4))
        for ch in range(3):
            cell[..., ch] = 255.0 + (_PIP_RGB[ch] - 255.0) * dark
        cell[..., 3] = 255.0
        img[row * size:(row + 1) * size, col * size:(col + 1) * size] = np.rint(cell).astype(np.uint8)
    return img
