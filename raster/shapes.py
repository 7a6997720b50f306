"""Procedural meshes used by the demo, the tests and the benchmarks.

Each returns ``(positions (N, 3) float64, indices (M, 3) int64, normals
(N, 3) float64)``, counter-clockwise seen from outside.
"""

from __future__ import annotations

import numpy as np


def _grid(nu: int, nv: int, wrap_u: bool, wrap_v: bool) -> np.ndarray:
    """Two triangles per cell of a (nu x nv) vertex grid, optionally wrapped."""
    cu = nu if wrap_u else nu - 1
    cv = nv if wrap_v else nv - 1
    i, j = np.meshgrid(np.arange(cu), np.arange(cv), indexing="ij")
    i1 = (i + 1) % nu
    j1 = (j + 1) % nv
    a = i * nv + j
    b = i1 * nv + j
    c = i1 * nv + j1
    d = i * nv + j1
    return np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])


def torus(major: float = 1.0, minor: float = 0.4, nu: int = 32, nv: int = 16):
    """A torus around the y axis with 2 * nu * nv triangles."""
    if nu < 3 or nv < 3:
        raise ValueError(f"nu and nv must be at least 3, got {nu}, {nv}")
    u = np.linspace(0.0, 2.0 * np.pi, nu, endpoint=False)[:, None]
    v = np.linspace(0.0, 2.0 * np.pi, nv, endpoint=False)[None, :]
    normal = np.stack([np.cos(u) * np.cos(v), np.broadcast_to(np.sin(v), (nu, nv)), np.sin(u) * np.cos(v)], -1)
    centre = np.stack([major * np.cos(u), np.zeros_like(u), major * np.sin(u)], -1)
    pos = centre + minor * normal
    tris = _grid(nu, nv, True, True)
    # The (u, v) grid runs clockwise seen from outside with this parameterisation.
    return pos.reshape(-1, 3), tris[:, ::-1].copy(), normal.reshape(-1, 3)


def torus_with_triangles(count: int, major: float = 1.0, minor: float = 0.4):
    """A torus with about ``count`` triangles (nu = 2 nv)."""
    nv = max(3, int(round(np.sqrt(count / 4.0))))
    return torus(major, minor, 2 * nv, nv)


def sphere(radius: float = 1.0, nu: int = 32, nv: int = 16):
    """A UV sphere around the origin (poles on the y axis)."""
    if nu < 3 or nv < 2:
        raise ValueError(f"nu must be at least 3 and nv at least 2, got {nu}, {nv}")
    u = np.linspace(0.0, 2.0 * np.pi, nu, endpoint=False)[:, None]
    v = np.linspace(0.0, np.pi, nv + 1)[None, :]
    normal = np.stack([np.sin(v) * np.cos(u), np.broadcast_to(np.cos(v), (nu, nv + 1)), -np.sin(v) * np.sin(u)], -1)
    tris = _grid(nu, nv + 1, True, False)[:, ::-1].copy()
    return radius * normal.reshape(-1, 3), tris, normal.reshape(-1, 3)


def cube(size: float = 1.0, centre=(0.0, 0.0, 0.0)):
    """An axis-aligned cube with separate vertices per face (flat normals)."""
    h = size / 2.0
    faces = []
    normals = []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = np.zeros(3)
            n[axis] = sign
            a, b = [k for k in range(3) if k != axis]
            corners = []
            for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = np.zeros(3)
                p[axis] = sign * h
                p[a] = su * h
                p[b] = sv * h
                corners.append(p)
            corners = np.array(corners)
            # Keep counter-clockwise seen from outside: flip when (a x b) points inward.
            if np.dot(np.cross(np.eye(3)[a], np.eye(3)[b]), n) < 0:
                corners = corners[::-1]
            faces.append(corners)
            normals.append(np.broadcast_to(n, (4, 3)))
    pos = np.concatenate(faces) + np.asarray(centre, dtype=np.float64)
    base = np.arange(6)[:, None] * 4
    tris = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]])
    return pos, tris.astype(np.int64), np.concatenate(normals)


def plane(size: float = 2.0, n: int = 1):
    """A square in the z = 0 plane facing +z, split into n x n cells."""
    t = np.linspace(-size / 2.0, size / 2.0, n + 1)
    x, y = np.meshgrid(t, t, indexing="ij")
    pos = np.stack([x, y, np.zeros_like(x)], -1).reshape(-1, 3)
    tris = _grid(n + 1, n + 1, False, False)
    return pos, tris, np.broadcast_to([0.0, 0.0, 1.0], pos.shape).copy()


def normal_colors(normals) -> np.ndarray:
    """RGBA colours that show a normal's direction: 0.5 + 0.5 n."""
    n = np.asarray(normals, dtype=np.float64)
    return np.concatenate([0.5 + 0.5 * n, np.ones((len(n), 1))], axis=1).astype(np.float32)
