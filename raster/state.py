"""The snapshot of fixed-function state that one draw is rendered with.

Both front ends (the scene API and ``raster.gl``) lower a draw to a
``DrawState`` plus vertex arrays; the pipeline reads nothing else.  Enums are
lower-case strings here; GL spellings live in ``raster.gl`` only.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import math

import numpy as np

DEPTH_FUNCS = ("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")
CULL_FACES = (None, "back", "front", "front_and_back")
FRONT_FACES = ("ccw", "cw")
SHADE_MODELS = ("smooth", "flat")


def _identity() -> np.ndarray:
    return np.eye(4)


COLOR_MATERIAL_FACES = ("front", "back", "front_and_back")
COLOR_MATERIAL_MODES = ("emission", "ambient", "diffuse", "specular", "ambient_and_diffuse")
NORMAL_MODES = ("as_given", "normalize", "rescale")


@dataclass
class LightSource:
    """One enabled light, in eye space (GL transforms position and spot direction when they are set).

    GL's defaults are those of lights 1 to 7; light 0's diffuse and specular are white.
    """

    position: tuple = (0.0, 0.0, 1.0, 0.0)
    ambient: tuple = (0.0, 0.0, 0.0, 1.0)
    diffuse: tuple = (0.0, 0.0, 0.0, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    spot_direction: tuple = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    attenuation: tuple = (1.0, 0.0, 0.0)  # constant, linear, quadratic


@dataclass
class MaterialState:
    """One side's material, with GL's defaults."""

    emission: tuple = (0.0, 0.0, 0.0, 1.0)
    ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    diffuse: tuple = (0.8, 0.8, 0.8, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0


@dataclass
class LightingState:
    """GL_LIGHTING on: the enabled lights, the light model, both materials."""

    lights: list = field(default_factory=list)
    model_ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False
    front: MaterialState = field(default_factory=MaterialState)
    back: MaterialState = field(default_factory=MaterialState)
    # (face, mode) while GL_COLOR_MATERIAL is on: the current colour replaces those material colours.
    color_material: tuple | None = None
    normals: str = "as_given"  # or "normalize" (GL_NORMALIZE), "rescale" (GL_RESCALE_NORMAL)
    per_pixel: bool = False  # Phong: light each pixel with the interpolated normal (an extension)

    def validate(self) -> None:
        if self.normals not in NORMAL_MODES:
            raise ValueError(f"normals must be one of {NORMAL_MODES}, got {self.normals!r}")
        if self.color_material is not None:
            face, mode = self.color_material
            if face not in COLOR_MATERIAL_FACES or mode not in COLOR_MATERIAL_MODES:
                raise ValueError(f"color_material must be (face, mode) from {COLOR_MATERIAL_FACES} and "
                                 f"{COLOR_MATERIAL_MODES}, got {self.color_material!r}")
        for side in (self.front, self.back):
            if not 0.0 <= side.shininess <= 128.0:
                raise ValueError(f"shininess must be in [0, 128], got {side.shininess}")
        for i, light in enumerate(self.lights):
            if not (0.0 <= light.spot_cutoff <= 90.0 or light.spot_cutoff == 180.0):
                raise ValueError(f"lights[{i}].spot_cutoff must be in [0, 90] or 180, got {light.spot_cutoff}")
            if not 0.0 <= light.spot_exponent <= 128.0:
                raise ValueError(f"lights[{i}].spot_exponent must be in [0, 128], got {light.spot_exponent}")
            if min(light.attenuation) < 0.0:
                raise ValueError(f"lights[{i}].attenuation must not be negative, got {light.attenuation}")


TEXTURE_ENVS = ("modulate", "replace", "decal", "blend")
TEXGEN_MODES = ("object_linear", "eye_linear", "sphere_map")


@dataclass
class TextureState:
    """GL_TEXTURE_2D on with a complete texture bound.

    ``texture`` is a ``raster.texture.Texture``.  ``matrix`` is the texture
    matrix applied to (s, t, r, q).  ``gen`` holds, for s, t, r, q, None (the
    vertex's coordinate) or (mode, plane): mode one of TEXGEN_MODES, plane
    the four coefficients, an eye-linear plane already taken to eye space by
    the inverse of the modelview current when it was set (as GL does).
    """

    texture: object
    env_mode: str = "modulate"
    env_color: tuple = (0.0, 0.0, 0.0, 0.0)
    matrix: np.ndarray = field(default_factory=_identity)
    gen: tuple = (None, None, None, None)

    def validate(self) -> None:
        if self.env_mode not in TEXTURE_ENVS:
            raise ValueError(f"env_mode must be one of {TEXTURE_ENVS}, got {self.env_mode!r}")
        m = np.asarray(self.matrix)
        if m.shape != (4, 4) or not np.all(np.isfinite(m)):
            raise ValueError("texture matrix must be a finite (4, 4) matrix")
        for g in self.gen:
            if g is not None and g[0] not in TEXGEN_MODES:
                raise ValueError(f"texture coordinate generation must be one of {TEXGEN_MODES}, got {g[0]!r}")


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
    # The normal used when a lit draw has no per-vertex normals (GL's current normal).
    normal: tuple[float, float, float] = (0.0, 0.0, 1.0)
    lighting: LightingState | None = None
    texture: TextureState | None = None
    # The texture coordinate used when a textured draw has none per vertex (GL's current one).
    texcoord: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    # GL_MULTISAMPLE: in a multisample framebuffer, cover and depth-test at each sample (else at the centre).
    multisample: bool = True

    def validate(self) -> None:
        """Raise ValueError naming the field that is out of its domain."""
        for name in ("eye_from_object", "clip_from_eye"):
            m = np.asarray(getattr(self, name))
            if m.shape != (4, 4):
                raise ValueError(f"{name} must be a (4, 4) matrix, got shape {m.shape}")
            if not np.isfinite(m).all():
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
        if w < 0 or h < 0:
            raise ValueError(f"viewport width and height must not be negative, got {self.viewport}")
        if self.scissor is not None and (self.scissor[2] < 0 or self.scissor[3] < 0):
            raise ValueError(f"scissor width and height must not be negative, got {self.scissor}")
        n, f = self.depth_range
        if not (math.isfinite(n) and math.isfinite(f)):
            raise ValueError(f"depth_range must be finite, got {self.depth_range}")
        if self.lighting is not None:
            self.lighting.validate()
        if self.texture is not None:
            self.texture.validate()
