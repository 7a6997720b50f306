"""Texture coordinates of a draw: given or generated (glTexGen), through the texture matrix.

Takes the vertex arrays and a ``TextureState``; gives (N, 3) float32 (s, t, q)
per vertex, which the raster kernel interpolates perspective-correct and
divides per pixel (s / q, t / q).  NumPy: it runs once per vertex, and only for
textured draws.
"""

from __future__ import annotations

import numpy as np

from .state import DrawState, TextureState


def _sphere_map(pos_eye: np.ndarray, normals_eye: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """GL's sphere map (2.11.4): the reflection of the eye ray about the normal, mapped to [0, 1]^2."""
    u = pos_eye[:, :3] / np.where(pos_eye[:, 3:4] != 0.0, pos_eye[:, 3:4], 1.0)
    u = u / np.maximum(np.linalg.norm(u, axis=1, keepdims=True), 1e-300)
    n = normals_eye
    r = u - 2.0 * n * np.einsum("ij,ij->i", n, u)[:, None]
    m = 2.0 * np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1.0) ** 2)
    m = np.where(m > 0.0, m, 1.0)
    return r[:, 0] / m + 0.5, r[:, 1] / m + 0.5


def texture_coordinates(state: DrawState, tex: TextureState, pos_object: np.ndarray, texcoords,
                        normals_eye_fn) -> np.ndarray:
    """(N, 3) float32 (s, t, q) after generation and the texture matrix.

    ``normals_eye_fn()`` gives (N, 3) eye-space normals, computed only when
    sphere mapping asks for them.
    """
    n = len(pos_object)
    if texcoords is None:
        coords = np.broadcast_to(np.asarray(state.texcoord, dtype=np.float64), (n, 4)).copy()
    else:
        tc = np.asarray(texcoords, dtype=np.float64)
        if tc.ndim != 2 or tc.shape[0] != n or tc.shape[1] not in (1, 2, 3, 4):
            raise ValueError(f"texcoords must have shape ({n}, 1..4), got {tc.shape}")
        coords = np.zeros((n, 4))
        coords[:, 3] = 1.0
        coords[:, :tc.shape[1]] = tc
    if any(g is not None for g in tex.gen):
        pos_eye = None
        sphere = None
        for k, g in enumerate(tex.gen):
            if g is None:
                continue
            mode = g[0]
            if mode == "object_linear":
                coords[:, k] = pos_object @ np.asarray(g[1], dtype=np.float64)
            elif mode == "eye_linear":
                if pos_eye is None:
                    pos_eye = pos_object @ np.asarray(state.eye_from_object, dtype=np.float64).T
                coords[:, k] = pos_eye @ np.asarray(g[1], dtype=np.float64)
            elif k < 2:  # sphere map, for s and t only (GL: GL_INVALID_ENUM for r and q)
                if sphere is None:
                    if pos_eye is None:
                        pos_eye = pos_object @ np.asarray(state.eye_from_object, dtype=np.float64).T
                    sphere = _sphere_map(pos_eye, normals_eye_fn())
                coords[:, k] = sphere[k]
    m = np.asarray(tex.matrix, dtype=np.float64)
    if not np.array_equal(m, np.eye(4)):
        coords = coords @ m.T
    out = np.empty((n, 3), dtype=np.float32)
    out[:, 0] = coords[:, 0]
    out[:, 1] = coords[:, 1]
    out[:, 2] = coords[:, 3]
    return out
