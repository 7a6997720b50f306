"""Primitive assembly: GL's primitive types lowered to triangles in submission order.

``triangles(mode, count)`` gives the ``(M, 3)`` ``int64`` indices (into the
primitive's own ``count`` vertices) of the triangles GL draws for ``count``
vertices of ``mode``.  Two rules of GL 1.x (spec section 2.14.7, "Flatshading",
and 2.6.1, "Begin and End") decide each triple's order, because the pipeline
takes the *last* index of a triangle as its provoking vertex and its winding
from the order:

- the third index is GL's provoking vertex: ``i+2`` for strips and fans, the
  4th vertex of an independent quad, ``2i+4`` (1-based) of a quad strip, and
  the *first* vertex of a polygon;
- each triangle keeps the winding of the primitive, so odd triangles of a
  strip are written ``(i+1, i, i+2)``.

Quads from glDrawElements are split along the diagonal from their 2nd to
their 4th vertex (``v0 v1 v3``, ``v1 v2 v3``), as Mesa's draw module does
with last-vertex provoking; smooth-shaded quads drawn without indices take
the other diagonal, as Mesa does (:func:`quad_split`).  Quad strip ``i`` is
the quad ``2i+2, 2i, 2i+1, 2i+3`` split like an indexed quad, and a polygon
is a fan about its first vertex, each triangle rotated to end on it.  The
diagonal is visible in smooth shading, which is why it follows Mesa rather
than any other choice.
Leftover vertices (a 4th of a triangle list, a lone vertex of a quad strip)
are ignored, as GL ignores them.
"""

from __future__ import annotations

import functools

import numpy as np

from .constants import (
    GL_POLYGON,
    GL_QUAD_STRIP,
    GL_QUADS,
    GL_TRIANGLE_FAN,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLES,
)

TRIANGLE_MODES = (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON)

_EMPTY = np.zeros((0, 3), dtype=np.int64)


@functools.lru_cache(maxsize=512)
def _cached(mode: int, count: int, first_diagonal: bool) -> np.ndarray:
    tris = _triangles(mode, count, first_diagonal)
    tris.flags.writeable = False
    return tris


def triangles(mode: int, count: int, smooth_quads_first_diagonal: bool = False) -> np.ndarray:
    """Local vertex indices ``(M, 3)`` int64 of the triangles of ``count`` vertices of ``mode``
    (read-only; small counts, the common immediate-mode case, are computed once)."""
    if count <= 4096:
        return _cached(mode, count, bool(smooth_quads_first_diagonal))
    return _triangles(mode, count, smooth_quads_first_diagonal)


def _triangles(mode: int, count: int, smooth_quads_first_diagonal: bool = False) -> np.ndarray:
    """Local vertex indices ``(M, 3)`` int64 of the triangles of ``count`` vertices of ``mode``.

    ``smooth_quads_first_diagonal`` splits GL_QUADS along the diagonal from
    the 1st to the 3rd vertex instead (``v0 v1 v2``, ``v0 v2 v3``); see
    :func:`quad_split`.
    """
    if mode == GL_TRIANGLES:
        k = count // 3
        return np.arange(3 * k, dtype=np.int64).reshape(k, 3)
    if mode == GL_TRIANGLE_STRIP:
        if count < 3:
            return _EMPTY
        i = np.arange(count - 2, dtype=np.int64)
        odd = i & 1
        return np.stack([i + odd, i + 1 - odd, i + 2], axis=1)
    if mode == GL_TRIANGLE_FAN:
        if count < 3:
            return _EMPTY
        i = np.arange(count - 2, dtype=np.int64)
        return np.stack([np.zeros_like(i), i + 1, i + 2], axis=1)
    if mode == GL_QUADS:
        b = 4 * np.arange(count // 4, dtype=np.int64)
        if smooth_quads_first_diagonal:
            first = np.stack([b, b + 1, b + 2], axis=1)
            second = np.stack([b, b + 2, b + 3], axis=1)
            return np.stack([first, second], axis=1).reshape(-1, 3)
        return _split_quads(b, b + 1, b + 2, b + 3)
    if mode == GL_QUAD_STRIP:
        if count < 4:
            return _EMPTY
        b = 2 * np.arange((count - 2) // 2, dtype=np.int64)
        return _split_quads(b + 2, b, b + 1, b + 3)
    if mode == GL_POLYGON:
        if count < 3:
            return _EMPTY
        i = np.arange(count - 2, dtype=np.int64)
        return np.stack([i + 1, i + 2, np.zeros_like(i)], axis=1)
    raise ValueError(f"mode {mode:#x} is not a triangle primitive")


def quad_split(indexed: bool, flat: bool) -> bool:
    """Whether GL_QUADS take the ``v0``-``v2`` diagonal, as Mesa does for them.

    Observed on Mesa 22.3 (llvmpipe) with smooth colours: quads drawn without
    indices (glBegin/glEnd, glDrawArrays) are split ``v0 v1 v2``, ``v0 v2 v3``,
    quads from glDrawElements ``v0 v1 v3``, ``v1 v2 v3``.  Under flat shading
    both triangles take ``v3``'s colour whatever the diagonal, and only the
    second split keeps ``v3`` last in both triangles, so flat quads always
    take it.
    """
    return not indexed and not flat


def _split_quads(v0, v1, v2, v3) -> np.ndarray:
    """Quads ``v0 v1 v2 v3`` (provoking vertex ``v3``) as ``v0 v1 v3``, ``v1 v2 v3``, quad by quad."""
    first = np.stack([v0, v1, v3], axis=1)
    second = np.stack([v1, v2, v3], axis=1)
    return np.stack([first, second], axis=1).reshape(-1, 3)
