"""The snapshot of fixed-function state that one draw is rendered with.

Both front ends (the scene API and ``raster.gl``) lower a draw to a
``DrawState`` plus vertex arrays; the pipeline reads nothing else.  Enums are
lower-case strings here; GL spellings live in ``raster.gl`` only.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

DEPTH_FUNCS = ("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")
CULL_FACES = (None, "back", "front", "front_and_back")
FRONT_FACES = ("ccw", "cw")
SHADE_MODELS = ("smooth", "flat")


def _identity() -> np.ndarray:
    return np.eye(4)


@dataclass
class DrawState:
    """Everything that decides how one batch of triangles is drawn.

    Matrices are (4, 4) float64 acting on column vectors.  ``viewport`` and
    ``scissor`` are ``(x, y, width, height)`` in window pixels with GL's
    bottom-left origin.
    """

    eye_from_object: np.ndarray = field(default_factory=_identity)
    clip_from_eye: np.ndarray = field(default_factory=_identity)
    viewport: tuple[int, int, int, int] = (0, 0, 1, 1)
    depth_range: tuple[float, float] = (0.0, 1.0)
    depth_test: bool = False
    depth_func: str = "less"
    depth_write: bool = True
    cull_face: str | None = None
    front_face: str = "ccw"
    shade_model: str = "smooth"
    scissor: tuple[int, int, int, int] | None = None
    # The colour used when a draw has no per-vertex colours (GL's current colour).
    color: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)

    def validate(self) -> None:
        """Raise ValueError naming the field that is out of its domain."""
        for name in ("eye_from_object", "clip_from_eye"):
            m = np.asarray(getattr(self, name))
            if m.shape != (4, 4):
                raise ValueError(f"{name} must be a (4, 4) matrix, got shape {m.shape}")
            if not np.all(np.isfinite(m)):
                raise ValueError(f"{name} has non-finite entries")
        if self.depth_func not in DEPTH_FUNCS:
            raise ValueError(f"depth_func must be one of {DEPTH_FUNCS}, got {self.depth_func!r}")
        if self.cull_face not in CULL_FACES:
            raise ValueError(f"cull_face must be one of {CULL_FACES}, got {self.cull_face!r}")
        if self.front_face not in FRONT_FACES:
            raise ValueError(f"front_face must be one of {FRONT_FACES}, got {self.front_face!r}")
        if self.shade_model not in SHADE_MODELS:
            raise ValueError(f"shade_model must be one of {SHADE_MODELS}, got {self.shade_model!r}")
        x, y, w, h = self.viewport
        if w <= 0 or h <= 0:
            raise ValueError(f"viewport width and height must be positive, got {self.viewport}")
        if self.scissor is not None and (self.scissor[2] < 0 or self.scissor[3] < 0):
            raise ValueError(f"scissor width and height must not be negative, got {self.scissor}")
        n, f = self.depth_range
        if not (np.isfinite(n) and np.isfinite(f)):
            raise ValueError(f"depth_range must be finite, got {self.depth_range}")
