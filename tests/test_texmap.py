"""Procedural texture mappings (raster.texmap): formulas at known points, seams, the die on a cube.

Everything here is NumPy on small meshes: no rendering.  The seam tests run
each mapping over meshes with the awkward cases built in (a UV sphere whose
poles are a vertex per column, one whose poles are single vertices, an
icosphere with vertices on the seam, a capped cylinder, a torus) and check
the result is the same surface with no triangle spread across the picture.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st

from raster import shapes
from raster import texmap as T
from raster.texture import Texture

# ---------------------------------------------------------------------------
# Helpers


def tri_area(p, idx):
    a, b, c = p[idx[:, 0]], p[idx[:, 1]], p[idx[:, 2]]
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def tri_normal(p, idx):
    a, b, c = p[idx[:, 0]], p[idx[:, 1]], p[idx[:, 2]]
    return np.cross(b - a, c - a)


def u_spread(uvs, idx):
    u = uvs[idx, 0]
    return u.max(1) - u.min(1)


def texture_frame(p, uv, idx):
    """dP/ds x dP/dt per triangle (from the affine map of its corners): the side the picture faces."""
    a, b, c = idx[:, 0], idx[:, 1], idx[:, 2]
    e1, e2 = p[b] - p[a], p[c] - p[a]
    d1, d2 = uv[b] - uv[a], uv[c] - uv[a]
    det = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    dp_ds = (e1 * d2[:, 1:] - e2 * d1[:, 1:]) / det[:, None]
    dp_dt = (e2 * d1[:, :1] - e1 * d2[:, :1]) / det[:, None]
    return np.cross(dp_ds, dp_dt)


def blobs(mask):
    """Number of 4-connected components of a boolean image (a plain flood fill)."""
    seen = np.zeros_like(mask, dtype=bool)
    h, w = mask.shape
    count = 0
    for y0, x0 in zip(*np.nonzero(mask)):
        if seen[y0, x0]:
            continue
        count += 1
        stack = [(y0, x0)]
        seen[y0, x0] = True
        while stack:
            y, x = stack.pop()
            for yy, xx in ((y - 1, x), (y + 1, x), (y, x - 1), (y, x + 1)):
                if 0 <= yy < h and 0 <= xx < w and mask[yy, xx] and not seen[yy, xx]:
                    seen[yy, xx] = True
                    stack.append((yy, xx))
    return count


def dark(rgba):
    return (rgba[..., :3].astype(np.int64).sum(-1) < 3 * 128) & (rgba[..., 3] > 0)


def capped_cylinder(n=12, radius=1.0, y0=-1.0, y1=3.0):
    """A cylinder along y with fan caps around a centre vertex on the axis, outward winding."""
    a = 2.0 * np.pi * np.arange(n) / n
    ring = np.stack([radius * np.cos(a), np.zeros(n), radius * np.sin(a)], -1)
    bottom, top = ring + [0, y0, 0], ring + [0, y1, 0]
    pos = np.concatenate([bottom, top, [[0, y0, 0], [0, y1, 0]]])
    k = np.arange(n)
    k1 = (k + 1) % n
    side = np.concatenate([np.stack([k, n + k1, k1], -1), np.stack([k, n + k, n + k1], -1)])
    caps = np.concatenate([np.stack([np.full(n, 2 * n), k, k1], -1),
                           np.stack([np.full(n, 2 * n + 1), n + k1, n + k], -1)])
    idx = np.concatenate([side, caps])
    mesh = trimesh.Trimesh(pos, idx, process=False)
    assert mesh.is_winding_consistent and mesh.volume > 0  # outward
    return pos, idx


MESHES = {
    "shapes.sphere": lambda: shapes.sphere(1.0, 16, 8)[:2],
    "uv_sphere_z": lambda: (trimesh.creation.uv_sphere(1.0, count=[12, 12]).vertices,
                            trimesh.creation.uv_sphere(1.0, count=[12, 12]).faces),
    "icosphere": lambda: (trimesh.creation.icosphere(2).vertices, trimesh.creation.icosphere(2).faces),
    "torus": lambda: shapes.torus(1.0, 0.4, 24, 12)[:2],
    "cylinder": capped_cylinder,
}


def mapped(name, mapping):
    p, idx = (np.asarray(a) for a in MESHES[name]())
    axis = "z" if name == "uv_sphere_z" else "y"
    normals = trimesh.Trimesh(p, idx, process=False).vertex_normals.copy()
    colours = np.random.default_rng(0).random((len(p), 4)).astype(np.float32)
    attrs = {"normals": normals, "colours": colours, "positions": p}
    if mapping == "spherical":
        out = T.spherical(p, idx, centre=(0, 0, 0), axis=axis, attributes=attrs)
    else:
        out = T.cylindrical(p, idx, axis=axis, attributes=attrs)
    return p, idx, attrs, out


# ---------------------------------------------------------------------------
# Parametric grids and the textured shapes


def test_parametric_grid():
    tris, uv = T.parametric(4, 3)
    assert tris.shape == (24, 3) and tris.dtype == np.int64
    assert uv.shape == (20, 2)
    assert uv.min() == 0.0 and uv.max() == 1.0
    np.testing.assert_array_equal(uv[2 * 4 + 1], [2 / 4, 1 / 3])  # vertex (i, j) at i * (nv + 1) + j
    # counter-clockwise in the (s, t) plane, every cell covered once
    d1, d2 = uv[tris[:, 1]] - uv[tris[:, 0]], uv[tris[:, 2]] - uv[tris[:, 0]]
    signed = 0.5 * (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    assert np.all(signed > 0) and np.isclose(signed.sum(), 1.0)
    assert np.all(u_spread(uv, tris) <= 1 / 4 + 1e-15)


def test_textured_plane_is_shapes_plane():
    p, idx, n, uv = T.textured_plane(3.0, 4)
    p0, idx0, n0 = shapes.plane(3.0, 4)
    np.testing.assert_allclose(p, p0, atol=1e-15)
    np.testing.assert_array_equal(idx, idx0)
    np.testing.assert_array_equal(n, n0)
    np.testing.assert_allclose(uv, (p[:, :2] + 1.5) / 3.0, atol=1e-15)  # s along x, t along y
    assert np.all(texture_frame(p, uv, idx)[:, 2] > 0)  # upright seen from +z


@pytest.mark.parametrize("nu,nv", [(3, 2), (8, 4), (32, 16)])
def test_textured_sphere(nu, nv):
    p, idx, n, uv = T.textured_sphere(2.0, nu, nv)
    assert len(p) == (nu + 1) * (nv - 1) + 2 * nu and len(idx) == 2 * nu * (nv - 1)
    np.testing.assert_allclose(np.linalg.norm(p, axis=1), 2.0, rtol=1e-14)
    np.testing.assert_allclose(n, p / 2.0, atol=1e-15)
    assert uv.min() == 0.0 and uv.max() == 1.0
    assert np.all(u_spread(uv, idx) <= 1.0 / nu + 1e-12)  # no triangle wraps around
    assert np.all(np.bincount(idx.ravel(), minlength=len(p)) > 0)  # no vertex left over
    assert np.all(tri_area(p, idx) > 0)  # the degenerate cap halves are gone
    centroid = p[idx].mean(1)
    assert np.all(np.einsum("ij,ij->i", tri_normal(p, idx), centroid) > 0)  # counter-clockwise from outside
    assert np.all(np.einsum("ij,ij->i", texture_frame(p, uv, idx), centroid) > 0)  # not mirrored
    # the seam: s = 0 and s = 1 are separate vertices at bitwise the same points
    s0, s1 = uv[:, 0] == 0.0, uv[:, 0] == 1.0
    assert s0.sum() == s1.sum() == nv - 1
    np.testing.assert_array_equal(p[s0][np.argsort(uv[s0, 1])], p[s1][np.argsort(uv[s1, 1])])
    # poles: exact, t = 0 south and 1 north, one vertex per cap triangle with s at its middle
    for t, y in ((0.0, -2.0), (1.0, 2.0)):
        pole = np.nonzero(uv[:, 1] == t)[0]
        assert len(pole) == nu
        np.testing.assert_array_equal(p[pole], np.broadcast_to([0.0, y, 0.0], (nu, 3)))
        for k in pole:
            rows = np.nonzero((idx == k).any(1))[0]
            assert len(rows) == 1
            others = [v for v in idx[rows[0]] if v != k]
            assert np.isclose(uv[k, 0], uv[others, 0].mean())
    # the same surface as shapes.sphere
    p0, idx0, _ = shapes.sphere(2.0, nu, nv)
    assert np.isclose(tri_area(p, idx).sum(), tri_area(p0, idx0).sum(), rtol=1e-12)


def test_textured_sphere_converges():
    p, idx, _, _ = T.textured_sphere(1.0, 256, 128)
    assert abs(tri_area(p, idx).sum() / (4 * np.pi) - 1) < 2e-4  # inscribed: the error shrinks as h^2


@pytest.mark.parametrize("nu,nv", [(3, 3), (24, 12)])
def test_textured_torus(nu, nv):
    major, minor = 1.0, 0.4
    p, idx, n, uv = T.textured_torus(major, minor, nu, nv)
    assert len(p) == (nu + 1) * (nv + 1) and len(idx) == 2 * nu * nv
    ring = p - minor * n  # the tube's centre line
    np.testing.assert_allclose(np.hypot(ring[:, 0], ring[:, 2]), major, rtol=1e-14)
    np.testing.assert_allclose(ring[:, 1], 0.0, atol=1e-15)
    assert uv.min() == 0.0 and uv.max() == 1.0
    assert np.all(u_spread(uv, idx) <= 1.0 / nu + 1e-12)
    v = uv[idx, 1]
    assert np.all(v.max(1) - v.min(1) <= 1.0 / nv + 1e-12)
    tn = n[idx].mean(1)
    assert np.all(np.einsum("ij,ij->i", tri_normal(p, idx), tn) > 0)  # counter-clockwise from outside
    assert np.all(np.einsum("ij,ij->i", texture_frame(p, uv, idx), tn) > 0)  # not mirrored
    g = p.reshape(nu + 1, nv + 1, 3)
    np.testing.assert_array_equal(g[nu], g[0])  # both seams at bitwise the same points
    np.testing.assert_array_equal(g[:, nv], g[:, 0])
    p0, idx0, _ = shapes.torus(major, minor, nu, nv)
    assert np.isclose(tri_area(p, idx).sum(), tri_area(p0, idx0).sum(), rtol=1e-12)


def test_textured_shape_arguments():
    with pytest.raises(ValueError, match="nu"):
        T.textured_sphere(1.0, 2, 4)
    with pytest.raises(ValueError, match="nv"):
        T.textured_sphere(1.0, 8, 1)
    with pytest.raises(TypeError, match="nu"):
        T.textured_torus(1.0, 0.4, 8.5, 4)
    with pytest.raises(ValueError, match="radius"):
        T.textured_sphere(-1.0)
    with pytest.raises(ValueError, match="size"):
        T.textured_plane(np.nan)


# ---------------------------------------------------------------------------
# The formulas at known points


def test_cylindrical_at_known_points():
    pts = np.array([[1, 0, 0], [0, 0, 1], [0, 0, -1], [-1, 0, 0], [1, 1, 1], [0, 2, 1], [0, -2, 1]], float)
    uv = T.cylindrical_uv(pts, centre=(0, 0, 0))
    np.testing.assert_allclose(uv[:3, 0], [0.5, 0.75, 0.25])
    assert uv[3, 0] in (0.0, 1.0)  # on the seam
    np.testing.assert_allclose(uv[4, 0], 0.5 + 0.125)  # atan2(1, 1) = pi / 4
    np.testing.assert_allclose(uv[:, 1], (pts[:, 1] + 2) / 4)  # the mesh's extent by default
    uv = T.cylindrical_uv(pts, centre=(0, 0, 0), height_range=(0, 1))
    np.testing.assert_allclose(uv[:, 1], pts[:, 1])  # outside the range: beyond [0, 1], for repeat or clamp
    # centre moves the axis, not the heights
    uv = T.cylindrical_uv(pts + [5, 7, -3], centre=(5, 0, -3))
    np.testing.assert_allclose(uv[:3, 0], [0.5, 0.75, 0.25])
    np.testing.assert_allclose(uv[:, 1], (pts[:, 1] + 2) / 4)
    # default centre: the bounding box's
    np.testing.assert_allclose(T.cylindrical_uv(pts[:4] + [5, 0, 0])[:3, 0], [0.5, 0.75, 0.25])


def test_cylindrical_other_axes_are_the_cyclic_permutation():
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(50, 3))
    uv_y = T.cylindrical_uv(pts, axis="y", centre=(0, 0, 0))
    # (x, y, z) -> (y, z, x) carries the y axis to z; (x, y, z) -> (z, x, y) carries it to x
    np.testing.assert_allclose(T.cylindrical_uv(pts[:, [2, 0, 1]], axis="z", centre=(0, 0, 0)), uv_y)
    np.testing.assert_allclose(T.cylindrical_uv(pts[:, [1, 2, 0]], axis="x", centre=(0, 0, 0)), uv_y)
    np.testing.assert_allclose(T.cylindrical_uv([[0, 1, 0], [1, 0, 0]], axis="z", centre=(0, 0, 0))[:, 0],
                               [0.5, 0.75])


def test_spherical_at_known_points():
    s = np.sqrt(0.5)
    pts = np.array([[1, 0, 0], [0, 0, 1], [0, 0, -1], [0, 1, 0], [0, -1, 0], [s, s, 0], [0, -3, 0], [2, 0, 0]])
    uv = T.spherical_uv(pts, centre=(0, 0, 0))
    np.testing.assert_allclose(uv[:3], [[0.5, 0.5], [0.75, 0.5], [0.25, 0.5]])
    np.testing.assert_allclose(uv[3:, 1], [1.0, 0.0, 0.75, 0.0, 0.5])  # north pole 1, 45 degrees up 3/4
    uv = T.spherical_uv(pts + [1, 2, 3], centre=(1, 2, 3))
    np.testing.assert_allclose(uv[:6, 1], [0.5, 0.5, 0.5, 1.0, 0.0, 0.75])
    np.testing.assert_allclose(T.spherical_uv([[0, 0, 0]], centre=(0, 0, 0))[0, 1], 0.5)  # at the centre
    np.testing.assert_allclose(T.spherical_uv([[0, 0, 1], [1, 0, 0]], axis="z", centre=(0, 0, 0))[:, 1],
                               [1.0, 0.5])


@pytest.mark.parametrize("name", list(MESHES))
@pytest.mark.parametrize("mapping", ["cylindrical", "spherical"])
def test_ranges(name, mapping):
    p, idx, attrs, (q, j, uv, _) = mapped(name, mapping)
    assert uv.shape == (len(q), 2) and uv.dtype == np.float64
    assert uv[:, 0].min() >= 0.0 and uv[:, 0].max() <= 1.5  # seam triangles go past 1: repeat wrap
    assert uv[:, 1].min() >= -1e-12 and uv[:, 1].max() <= 1 + 1e-12
    if mapping == "cylindrical":  # the default height range: the mesh's extent, exactly [0, 1]
        assert uv[:, 1].min() == 0.0 and uv[:, 1].max() == 1.0


# ---------------------------------------------------------------------------
# Seams and poles


@pytest.mark.parametrize("name", list(MESHES))
@pytest.mark.parametrize("mapping", ["cylindrical", "spherical"])
def test_seams_split_and_the_surface_kept(name, mapping):
    p, idx, attrs, (q, j, uv, out_attrs) = mapped(name, mapping)
    assert len(j) == len(idx) and len(q) > len(p)  # every one of these meshes crosses the seam
    assert np.all(u_spread(uv, j) <= 0.5)
    # the same triangles, corner for corner: the same surface and area
    np.testing.assert_array_equal(q[j], p[idx])
    assert tri_area(q, j).sum() == tri_area(p, idx).sum()
    # the first N vertices are the input's
    np.testing.assert_array_equal(q[:len(p)], p)
    # attributes follow the vertices they belong to
    assert set(out_attrs) == set(attrs)
    np.testing.assert_array_equal(out_attrs["positions"], q)
    for key in ("normals", "colours"):
        assert out_attrs[key].dtype == attrs[key].dtype and len(out_attrs[key]) == len(q)
        np.testing.assert_array_equal(out_attrs[key][j], attrs[key][idx])
    # a split vertex keeps its v, and its u moves by whole turns only (off the axis)
    k = np.asarray(MESHES[name]()[0])
    raw = (T.spherical_uv(k, centre=(0, 0, 0), axis="z" if name == "uv_sphere_z" else "y")
           if mapping == "spherical" else T.cylindrical_uv(k, axis="z" if name == "uv_sphere_z" else "y"))
    src = j.ravel()
    orig = idx.ravel()
    np.testing.assert_array_equal(uv[src, 1], raw[orig, 1])
    shift = uv[src, 0] - raw[orig, 0]
    axis = 2 if name == "uv_sphere_z" else 1
    off_axis = np.hypot(*np.delete(k[orig], axis, axis=1).T) > 1e-9
    assert set(np.round(shift[off_axis], 12)) <= {0.0, 1.0}


@pytest.mark.parametrize("name", ["shapes.sphere", "uv_sphere_z", "torus", "cylinder"])
def test_seam_triangles_are_as_narrow_as_their_neighbours(name):
    """A triangle across the seam is no wider in u than one beside it (grids of 12 to 24 columns)."""
    mapping = "cylindrical" if name in ("torus", "cylinder") else "spherical"
    p, idx, _, (q, j, uv, _) = mapped(name, mapping)
    assert np.all(u_spread(uv, j) <= 1.0 / 12 + 1e-9)


@pytest.mark.parametrize("name", ["uv_sphere_z", "shapes.sphere", "icosphere"])
def test_poles_take_the_middle_of_each_triangle(name):
    p, idx, attrs, (q, j, uv, _) = mapped(name, "spherical")
    axis = 2 if name == "uv_sphere_z" else 1
    r = np.hypot(*np.delete(q, axis, axis=1).T)
    pole = r < 1e-9
    touching = np.nonzero(pole[j].any(1))[0]
    assert len(touching) > 0
    for row in touching:
        corners = j[row]
        on = pole[corners]
        if on.all():
            continue
        for c in corners[on]:
            assert np.isclose(uv[c, 0], uv[corners[~on], 0].mean())
    # one pole vertex per triangle that uses it (beyond the first, which keeps the input's slot)
    pole_corners = j[touching][pole[j[touching]]]
    assert len(np.unique(pole_corners)) == len(pole_corners)
    np.testing.assert_allclose(np.abs(uv[np.unique(pole_corners), 1] - 0.5), 0.5)


def test_cylinder_cap_centres_take_the_middle():
    p, idx = capped_cylinder(8)
    q, j, uv = T.cylindrical(p, idx)
    centre_corners = j[len(idx) - 16:, 0]  # the fans' first corners are the cap centres
    assert len(np.unique(centre_corners)) == 16
    others = uv[j[len(idx) - 16:, 1:], 0].mean(1)
    np.testing.assert_allclose(uv[centre_corners, 0], others)
    assert np.all(u_spread(uv, j) <= 1 / 8 + 1e-12)


def test_nothing_to_split_leaves_the_mesh_alone():
    p, idx, _ = shapes.sphere(1.0, 16, 8)
    front = p[:, 2] > 0.1  # a patch well away from the seam (at -x) and the poles
    keep = front[idx].all(1)
    q, j, uv = T.spherical(p, idx[keep], centre=(0, 0, 0))
    np.testing.assert_array_equal(q, p)
    np.testing.assert_array_equal(j, idx[keep])
    np.testing.assert_array_equal(uv, T.spherical_uv(p, centre=(0, 0, 0)))


def test_split_vertices_are_shared_on_the_wrapped_side():
    """Two triangles across the seam that share a vertex share its shifted copy too."""
    p, idx, _ = shapes.sphere(1.0, 16, 8)
    q, j, uv = T.cylindrical(p, idx, centre=(0, 0, 0))
    pos_u = {}
    off_axis = np.hypot(q[:, 0], q[:, 2]) > 1e-9  # pole copies are per triangle, on purpose
    for v in np.unique(j[off_axis[j]]):
        key = (tuple(q[v]), round(uv[v, 0], 12), round(uv[v, 1], 12))
        assert key not in pos_u, "two output vertices with the same position and texture coordinates"
        pos_u[key] = v


def circular_spread(u):
    s = np.sort(u)
    gaps = np.concatenate([np.diff(s), [s[0] + 1 - s[-1]]])
    return 1 - gaps.max()


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 40), st.integers(1, 60), st.integers(0, 2**32 - 1))
def test_split_seams_random(n, m, seed):
    rng = np.random.default_rng(seed)
    u = rng.random(n)
    u[rng.random(n) < 0.1] = 0.0  # vertices exactly on the seam
    singular = rng.random(n) < 0.15
    idx = rng.integers(0, n, size=(m, 3))
    j, source, u2 = T.split_seams(idx, u, singular)
    assert j.shape == idx.shape and source.shape == u2.shape
    np.testing.assert_array_equal(source[j], idx)  # corners are copies of the same vertices
    np.testing.assert_array_equal(source[:n], np.arange(n))
    for row in range(m):
        defined = ~singular[idx[row]]
        got = u2[j[row]]
        if defined.sum() >= 2:
            want = circular_spread(u[idx[row][defined]])
            spread = np.ptp(got[defined])
            assert spread <= max(want, 0.0) + 1e-12  # the narrowest unwrapping
            np.testing.assert_allclose(got[~defined], got[defined].mean())
        shift = got[defined] - u[idx[row][defined]]
        assert np.all(np.isclose(shift, 0, atol=1e-15) | np.isclose(shift, 1, atol=1e-15))
    assert np.all(np.bincount(j.ravel(), minlength=len(source))[n:] > 0)  # no copy left unused


def test_mapping_arguments():
    p, idx, _ = shapes.sphere(1.0, 8, 4)
    with pytest.raises(ValueError, match="positions"):
        T.spherical(p[:, :2], idx)
    with pytest.raises(ValueError, match="positions"):
        T.spherical(np.full((3, 3), np.nan), [[0, 1, 2]])
    with pytest.raises(ValueError, match="indices"):
        T.cylindrical(p, idx + len(p))
    with pytest.raises(TypeError, match="indices"):
        T.cylindrical(p, idx.astype(float))
    with pytest.raises(ValueError, match="axis"):
        T.cylindrical(p, idx, axis="w")
    with pytest.raises(ValueError, match="height_range"):
        T.cylindrical(p, idx, height_range=(1, 1))
    with pytest.raises(ValueError, match="height_range"):
        T.cylindrical(p, idx, height_range=3)
    with pytest.raises(ValueError, match="centre"):
        T.spherical(p, idx, centre=(0, 0))
    with pytest.raises(ValueError, match="attributes"):
        T.spherical(p, idx, attributes={"normals": p[:-1]})
    with pytest.raises(TypeError, match="attributes"):
        T.spherical(p, idx, attributes=[p])
    # no attributes: three results; an empty mesh maps to nothing
    assert len(T.spherical(p, idx)) == 3
    q, j, uv = T.spherical(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64))
    assert q.shape == (0, 3) and j.shape == (0, 3) and uv.shape == (0, 2)


# ---------------------------------------------------------------------------
# The die on a cube


def face_cells(uv):
    """(row, column) of the atlas cell (row 0 at the top of the picture) that each face's uvs span."""
    cells = []
    for f in range(6):
        s, t = uv[4 * f:4 * f + 4, 0], uv[4 * f:4 * f + 4, 1]
        col, row = s.min() * 4, 2 - t.min() * 3
        assert np.isclose(col, round(col)) and np.isclose(row, round(row))
        col, row = int(round(col)), int(round(row))
        # exactly the one cell: its four corners
        want = {(col / 4 + a / 4, (2 - row) / 3 + b / 3) for a in (0, 1) for b in (0, 1)}
        got = {(float(x), float(y)) for x, y in uv[4 * f:4 * f + 4]}
        assert len(got) == 4 and all(any(np.allclose(g, w) for w in want) for g in got)
        cells.append((row, col))
    return cells


def test_die_cube_geometry():
    p, idx, n, uv = T.die_cube()
    assert p.shape == (24, 3) and idx.shape == (12, 3) and n.shape == (24, 3) and uv.shape == (24, 2)
    assert idx.dtype == np.int64
    assert set(np.unique(p)) == {0.0, 1.0}  # the unit cube [0, 1]^3 ...
    np.testing.assert_array_equal(p.mean(0), [0.5, 0.5, 0.5])  # ... centred at (1/2, 1/2, 1/2)
    mesh = trimesh.Trimesh(p, idx)  # welded: a closed cube
    assert mesh.is_watertight and mesh.is_winding_consistent and np.isclose(mesh.volume, 1.0)
    tn = tri_normal(p, idx)
    np.testing.assert_allclose(tn / np.linalg.norm(tn, axis=1)[:, None], n[idx[:, 0]])  # CCW from outside
    for f in range(6):
        face = p[4 * f:4 * f + 4]
        assert np.all(np.isclose((face - 0.5) @ n[4 * f], 0.5))  # the face's own plane, normal outward
        assert np.all(idx[2 * f:2 * f + 2] // 4 == f)  # two triangles per face, in face order
    assert np.all(np.einsum("ij,ij->i", texture_frame(p, uv, idx), n[idx[:, 0]]) > 0)  # not mirrored


def test_die_cube_layout():
    p, idx, n, uv = T.die_cube()
    cells = face_cells(uv)
    assert len(set(cells)) == 6
    layout = {cell: pips for pips, _, cell in T.DIE_FACES}
    value = {tuple(n[4 * f]): layout[cells[f]] for f in range(6)}
    for axis in np.eye(3):
        assert value[tuple(axis)] + value[tuple(-axis)] == 7  # opposite faces sum to 7
    assert [layout[c] for c in cells] == [1, 2, 3, 4, 5, 6]  # faces in pip order
    # the cross: the middle row goes around the cube, the top and bottom in one column
    assert sorted(c for c in cells if c[0] == 1) == [(1, 0), (1, 1), (1, 2), (1, 3)]
    top, bottom = [c for c in cells if c[0] == 0], [c for c in cells if c[0] == 2]
    assert len(top) == len(bottom) == 1 and top[0][1] == bottom[0][1]
    # 1, 2, 3 counter-clockwise around their common corner (seen from outside)
    by_pips = {value[k]: np.array(k) for k in value}
    assert np.linalg.det(np.stack([by_pips[1], by_pips[2], by_pips[3]])) > 0


def test_die_cube_folds_like_the_cross():
    """Cells side by side in the atlas (and the middle row's two ends) meet at the same cube edge."""
    p, idx, n, uv = T.die_cube()
    cells = face_cells(uv)
    pairs = []
    for f, g in itertools.permutations(range(6), 2):
        (r1, c1), (r2, c2) = cells[f], cells[g]
        if r1 == r2 and (c2 - c1) % 4 == 1 and r1 == 1 or c1 == c2 and r2 - r1 == 1:
            pairs.append((f, g))
    assert len(pairs) == 6
    for f, g in pairs:
        (r1, c1), (r2, c2) = cells[f], cells[g]
        if r1 == r2:  # f's right edge on g's left edge, the same heights
            ef = [k for k in range(4 * f, 4 * f + 4) if np.isclose(uv[k, 0], (c1 + 1) / 4)]
            eg = [k for k in range(4 * g, 4 * g + 4) if np.isclose(uv[k, 0], c2 / 4)]
            key = 1
        else:  # f's bottom edge on g's top edge, the same s
            ef = [k for k in range(4 * f, 4 * f + 4) if np.isclose(uv[k, 1], (2 - r1) / 3)]
            eg = [k for k in range(4 * g, 4 * g + 4) if np.isclose(uv[k, 1], (3 - r2) / 3)]
            key = 0
        ef = sorted(ef, key=lambda k: uv[k, key])
        eg = sorted(eg, key=lambda k: uv[k, key])
        np.testing.assert_array_equal(p[ef], p[eg])


@pytest.mark.parametrize("size", [16, 40, 64])
def test_die_texture(size):
    img = T.die_texture(size)
    assert img.shape == (3 * size, 4 * size, 4) and img.dtype == np.uint8
    counts = {}
    for row, col in itertools.product(range(3), range(4)):
        cell = img[row * size:(row + 1) * size, col * size:(col + 1) * size]
        if (cell[..., 3] == 0).all():
            assert (cell[..., :3] == 255).all()  # unused: transparent white, so filtering blends in white
            continue
        assert (cell[..., 3] == 255).all()
        k = blobs(dark(cell))
        counts[(row, col)] = k
        # the dark area is k pips' worth
        area = (255 - cell[..., 0].astype(float)).sum() / (255 - 32)
        assert abs(area - k * np.pi * (T.PIP_RADIUS * size) ** 2) < 0.1 * k * np.pi * (T.PIP_RADIUS * size) ** 2
        # the cell's border is white: no pip runs into a neighbour
        border = np.concatenate([cell[0], cell[-1], cell[:, 0], cell[:, -1]])
        assert (border[:, :3] == 255).all()
    assert sorted(counts.values()) == [1, 2, 3, 4, 5, 6]
    assert counts == {cell: pips for pips, _, cell in T.DIE_FACES}


def test_die_texture_through_raster_texture():
    """Each face's uvs, read GL's way (t = 0 at the bottom) from raster.Texture, show its pips."""
    size = 32
    tex = Texture(T.die_texture(size), mipmaps=False, min_filter="nearest", mag_filter="nearest")
    level = tex.level(0)  # GL's rows: row 0 at t = 0
    h, w = level.shape[:2]
    p, idx, n, uv = T.die_cube()
    for f in range(6):
        lo, hi = uv[4 * f:4 * f + 4].min(0), uv[4 * f:4 * f + 4].max(0)
        region = level[int(round(lo[1] * h)):int(round(hi[1] * h)), int(round(lo[0] * w)):int(round(hi[0] * w))]
        assert region.shape[:2] == (size, size)
        assert blobs(dark(region)) == f + 1


def test_die_texture_size():
    with pytest.raises(ValueError, match="size"):
        T.die_texture(8)
    with pytest.raises(TypeError, match="size"):
        T.die_texture(32.0)
