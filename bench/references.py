"""Exact answers for the accuracy report (``bench/accuracy.py``), in float64 NumPy.

Nothing here imports the renderer: each reference is computed from the
scene's definition alone, so a bug in raster cannot hide in its own yardstick.

- ``clip_convex`` / ``polygon_area``: Sutherland-Hodgman on many convex
  polygons at once, each against its own half-plane, and the shoelace area.
- ``triangle_coverage``: the exact area of each pixel square covered by a
  set of non-overlapping triangles in window coordinates (the ideal box
  filter of an edge).
- ``checker_box_affine``: the exact mean of a checkerboard over each pixel's
  preimage in texture space when the pixel-to-texel map is affine (an ortho
  view of a tilted plane): the preimage is a parallelogram, clipped exactly
  against the checker cells it overlaps.
- ``checker_box_sampled``: the same mean for any pixel-to-texel map,
  estimated by ``n x n`` stratified samples per pixel (used for perspective,
  where the preimage is a general quadrilateral with a non-constant Jacobian).
- ``sphere_lighting``: GL's lighting equation (one directional light, a
  non-local viewer) at each pixel centre, with the exact normal of the true
  sphere where the pixel centre's ray meets it.

Window coordinates are GL's: origin bottom-left, pixel (i, j) is the square
``[i, i+1] x [j, j+1]`` with its centre at half-integers.  Images returned
here are bottom-up (row 0 is the bottom) unless a function says otherwise.
"""

from __future__ import annotations

import numpy as np


def polygon_area(poly: np.ndarray) -> np.ndarray:
    """Shoelace area of (K, V, 2) polygons (counter-clockwise positive); repeated vertices are harmless."""
    x, y = poly[..., 0], poly[..., 1]
    return 0.5 * np.sum(x * np.roll(y, -1, axis=-1) - np.roll(x, -1, axis=-1) * y, axis=-1)


def clip_convex(poly: np.ndarray, lines: np.ndarray) -> np.ndarray:
    """Clip (K, V, 2) convex polygons to the half-planes ``a x + b y <= c`` given as (K, 3) rows.

    Sutherland-Hodgman, vectorised over K: every output has V + 1 vertices,
    padded by repeating the last kept one (a zero-length edge adds no area);
    a polygon wholly outside comes back as V + 1 copies of one point.
    """
    k, v, _ = poly.shape
    a, b, c = (lines[:, i, None] for i in range(3))
    nxt = np.roll(poly, -1, axis=1)
    d0 = a * poly[..., 0] + b * poly[..., 1] - c  # <= 0 inside
    d1 = np.roll(d0, -1, axis=1)
    in0, in1 = d0 <= 0.0, d1 <= 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(in0 != in1, d0 / (d0 - d1), 0.0)
    cross = poly + t[..., None] * (nxt - poly)
    # Slot 2i: the vertex if kept; slot 2i+1: the crossing of edge i, if it crosses.
    pts = np.stack([poly, cross], axis=2).reshape(k, 2 * v, 2)
    keep = np.stack([in0, in0 != in1], axis=2).reshape(k, 2 * v)
    order = np.argsort(~keep, axis=1, kind="stable")[:, : v + 1]
    out = np.take_along_axis(pts, order[..., None], axis=1)
    count = keep.sum(axis=1)
    last = np.take_along_axis(out, np.maximum(count - 1, 0)[:, None, None], axis=1)
    pad = np.arange(v + 1)[None, :] >= count[:, None]
    return np.where(pad[..., None], last, out)


def _box_lines(x0, y0, x1, y1) -> list[np.ndarray]:
    """The four half-planes of the boxes [x0, x1] x [y0, y1] (arrays of K), as (K, 3) rows."""
    one = np.ones_like(x0)
    return [np.stack([-one, 0 * one, -x0], 1), np.stack([one, 0 * one, x1], 1),
            np.stack([0 * one, -one, -y0], 1), np.stack([0 * one, one, y1], 1)]


def clip_to_boxes(poly: np.ndarray, x0, y0, x1, y1) -> np.ndarray:
    """Each of (K, V, 2) convex polygons clipped to its own axis-aligned box."""
    for lines in _box_lines(*(np.asarray(v, dtype=np.float64) for v in (x0, y0, x1, y1))):
        poly = clip_convex(poly, lines)
    return poly


def triangle_coverage(triangles, width: int, height: int) -> np.ndarray:
    """(height, width) bottom-up fraction of each pixel covered by (T, 3, 2) window-space triangles.

    Triangles must not overlap each other (the coverages are summed, then
    capped at 1 against rounding); either winding is accepted.
    """
    tris = np.asarray(triangles, dtype=np.float64).reshape(-1, 3, 2)
    cover = np.zeros((height, width))
    for tri in tris:
        if polygon_area(tri[None])[0] < 0:
            tri = tri[::-1]
        lo = np.clip(np.floor(tri.min(axis=0)).astype(int), 0, [width, height])
        hi = np.clip(np.ceil(tri.max(axis=0)).astype(int), 0, [width, height])
        if (hi <= lo).any():
            continue
        jj, ii = np.mgrid[lo[1]:hi[1], lo[0]:hi[0]]
        ii, jj = ii.ravel().astype(np.float64), jj.ravel().astype(np.float64)
        poly = clip_to_boxes(np.broadcast_to(tri, (len(ii), 3, 2)).copy(), ii, jj, ii + 1.0, jj + 1.0)
        cover[jj.astype(int), ii.astype(int)] += polygon_area(poly)
    return np.clip(cover, 0.0, 1.0)


def checker(s, t, cell: float):
    """The checkerboard in texel units: 1 where floor(s / cell) + floor(t / cell) is even, else 0."""
    return ((np.floor(s / cell) + np.floor(t / cell)) % 2 == 0).astype(np.float64)


def checker_box_affine(texel_from_window: np.ndarray, width: int, height: int, cell: float) -> np.ndarray:
    """(height, width) bottom-up exact mean of ``checker`` over each pixel's preimage.

    ``texel_from_window`` is a (2, 3) affine map (s, t) = M @ (x, y, 1) in
    texel units.  The preimage of pixel (i, j) is a parallelogram; its
    intersection with every checker cell its bounding box touches is clipped
    exactly and the white areas summed, divided by the parallelogram's area.
    """
    m = np.asarray(texel_from_window, dtype=np.float64)
    jj, ii = np.mgrid[0:height, 0:width]
    ii, jj = ii.ravel().astype(np.float64), jj.ravel().astype(np.float64)
    corners = np.stack([np.stack([ii + dx, jj + dy], -1) for dx, dy in ((0, 0), (1, 0), (1, 1), (0, 1))], 1)
    quad = corners @ m[:, :2].T + m[:, 2]  # (P, 4, 2) in texels
    if polygon_area(quad[:1])[0] < 0:
        quad = quad[:, ::-1]
    total = polygon_area(quad)
    lo = np.floor(quad.min(axis=1) / cell).astype(np.int64)
    hi = np.floor(quad.max(axis=1) / cell).astype(np.int64)
    span = (hi - lo).max(axis=0) + 1
    white = np.zeros(len(ii))
    for du in range(span[0]):
        for dv in range(span[1]):
            cu, cv = lo[:, 0] + du, lo[:, 1] + dv
            sel = np.flatnonzero((cu <= hi[:, 0]) & (cv <= hi[:, 1]) & ((cu + cv) % 2 == 0))
            if len(sel) == 0:
                continue
            part = clip_to_boxes(quad[sel], cu[sel] * cell, cv[sel] * cell, (cu[sel] + 1) * cell,
                                 (cv[sel] + 1) * cell)
            white[sel] += polygon_area(part)
    return (white / total).reshape(height, width)


def checker_box_sampled(texel_of_window, width: int, height: int, cell: float, n: int = 16,
                        chunk_rows: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """Mean of ``checker`` over each pixel from ``n x n`` stratified samples (cell centres of a grid).

    ``texel_of_window(x, y)`` maps window points to (s, t, hit): texel
    coordinates and whether the point sees the textured surface.  Returns
    the (height, width) bottom-up mean over the samples that hit and the
    fraction that hit.  The error against the exact integral is that of a
    midpoint rule: at most about one sample's share (1 / n^2) per checker
    edge crossing the pixel, and far less on average.
    """
    offs = (np.arange(n) + 0.5) / n
    ox, oy = np.meshgrid(offs, offs)
    ox, oy = ox.ravel(), oy.ravel()
    mean = np.zeros((height, width))
    frac = np.zeros((height, width))
    for r0 in range(0, height, chunk_rows):
        rows = np.arange(r0, min(r0 + chunk_rows, height))
        jj, ii = np.meshgrid(rows, np.arange(width), indexing="ij")
        x = ii[..., None] + ox
        y = jj[..., None] + oy
        s, t, hit = texel_of_window(x, y)
        value = np.where(hit, checker(s, t, cell), 0.0)
        h = hit.sum(axis=-1)
        frac[rows] = h / len(ox)
        mean[rows] = np.divide(value.sum(axis=-1), h, out=np.zeros(h.shape), where=h > 0)
    return mean, frac


def pixel_rays(projection: np.ndarray, width: int, height: int) -> np.ndarray:
    """(height, width, 3) bottom-up eye-space unit directions from the eye through the pixel centres.

    For a perspective ``projection`` the eye is the origin; the ray is the
    unprojection of the centre's NDC point on the near plane.
    """
    x = (np.arange(width) + 0.5) / width * 2.0 - 1.0
    y = (np.arange(height) + 0.5) / height * 2.0 - 1.0
    xx, yy = np.meshgrid(x, y)
    ndc = np.stack([xx, yy, -np.ones_like(xx), np.ones_like(xx)], -1)
    p = ndc @ np.linalg.inv(projection).T
    d = p[..., :3] / p[..., 3:]
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def sphere_lighting(projection, centre_eye, radius, light_dir_eye, material: dict, light: dict,
                    global_ambient, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """GL's lighting at each pixel centre of a sphere: ((height, width, 4) RGBA in [0, 1], hit mask).

    One directional light (``light_dir_eye`` points towards it), a non-local
    viewer (V = +z), no attenuation or spot, front faces: GL 1.x section
    2.13.1 written out,

        c = e + a_m a_g + a_m a_l + max(N.L, 0) d_m d_l + [N.L > 0] max(N.H, 0)^s s_m s_l,

    H = normalize(L + (0, 0, 1)), clamped to [0, 1]; alpha is the diffuse
    alpha.  N is the true sphere's normal where the ray through the pixel
    centre first meets it.  ``material`` has emission, ambient, diffuse,
    specular (RGBA) and shininess; ``light`` ambient, diffuse, specular.
    Bottom-up.
    """
    d = pixel_rays(np.asarray(projection, dtype=np.float64), width, height)
    c = np.asarray(centre_eye, dtype=np.float64)
    b = d @ c
    disc = b * b - (c @ c - radius * radius)
    hit = disc >= 0.0
    t = b - np.sqrt(np.where(hit, disc, 0.0))
    p = d * t[..., None]
    n = (p - c) / radius
    lv = np.asarray(light_dir_eye, dtype=np.float64)
    lv = lv / np.linalg.norm(lv)
    h = lv + np.array([0.0, 0.0, 1.0])
    hn = np.linalg.norm(h)
    h = h / hn if hn > 0 else h  # a light straight behind the viewer: H is 0, no highlight
    ndl = n @ lv
    ndh = np.maximum(n @ h, 0.0)
    col = lambda v: np.asarray(v, dtype=np.float64)[:3]  # noqa: E731
    m, li = material, light
    rgb = (col(m["emission"]) + col(m["ambient"]) * col(global_ambient) + col(m["ambient"]) * col(li["ambient"])
           + np.maximum(ndl, 0.0)[..., None] * col(m["diffuse"]) * col(li["diffuse"])
           + np.where(ndl > 0.0, ndh ** m["shininess"], 0.0)[..., None] * col(m["specular"]) * col(li["specular"]))
    out = np.empty((height, width, 4))
    out[..., :3] = np.clip(rgb, 0.0, 1.0)
    out[..., 3] = np.clip(m["diffuse"][3], 0.0, 1.0)
    out[~hit] = 0.0
    return out, hit
