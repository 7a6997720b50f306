"""The scene API: meshes, cameras and ``render``, lowered to ``pipeline.draw``.

Everything a user hands in is validated here, with errors that name the
argument and the first offending row, before any array reaches a kernel.
Images come back top-down (row 0 is the top), as image libraries expect.
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass, field

import numpy as np

from kernels.multisample import COUNTS, sample_offsets

from . import lighting as lowering
from . import outputs as _outputs
from . import transform
from .framebuffer import Framebuffer
from .pipeline import draw
from .state import (CULL_FACES, DEPTH_FUNCS, FRONT_FACES, TEXTURE_ENVS, DrawState, LightingState, LightSource,
                    MaterialState, TextureState)
from .texture import Texture


def _first_bad_row(bad: np.ndarray) -> int:
    return int(np.flatnonzero(bad.reshape(len(bad), -1).any(axis=1))[0])


def _asarray(name: str, value, dtype=None) -> np.ndarray:
    """np.asarray, with numpy's errors on ragged or non-numeric input reworded to name the argument."""
    try:
        return np.asarray(value, dtype=dtype)
    except (TypeError, ValueError) as e:
        ragged = "inhomogeneous" in str(e) or "sequence" in str(e)
        raise (ValueError if ragged else TypeError)(
            f"{name} must be {'a rectangular array' if ragged else 'numeric'}, got {value!r:.80}") from None


def _float_array(name: str, value, widths: tuple[int, ...]) -> np.ndarray:
    arr = _asarray(name, value)
    if arr.dtype == object or not (np.issubdtype(arr.dtype, np.number) or arr.dtype == bool):
        raise TypeError(f"{name} must be numeric, got dtype {arr.dtype}")
    if np.issubdtype(arr.dtype, np.complexfloating):
        raise TypeError(f"{name} must be real, got dtype {arr.dtype}")
    if arr.ndim != 2 or arr.shape[1] not in widths:
        want = " or ".join(f"(N, {w})" for w in widths)
        raise ValueError(f"{name} must have shape {want}, got {arr.shape}")
    arr = arr.astype(np.float64)
    finite = np.isfinite(arr)
    if not finite.all():
        row = _first_bad_row(~finite)
        raise ValueError(f"{name} row {row} is not finite: {arr[row].tolist()}")
    return arr


def _matrix(name: str, value) -> np.ndarray:
    m = _asarray(name, value, np.float64) if value is not None else np.eye(4)
    if m.shape != (4, 4):
        raise ValueError(f"{name} must be a (4, 4) matrix, got shape {m.shape}")
    if not np.all(np.isfinite(m)):
        raise ValueError(f"{name} has non-finite entries")
    return m


def _rgba(name: str, value) -> tuple:
    c = _asarray(name, value, np.float64).ravel()
    if c.shape not in ((3,), (4,)) or not np.all(np.isfinite(c)):
        raise ValueError(f"{name} must be 3 or 4 finite floats, got {value!r}")
    return tuple(float(v) for v in (np.append(c, 1.0) if c.shape == (3,) else c))


@dataclass
class Material:
    """A Phong material: GL's emission, ambient, diffuse, specular (RGBA) and shininess (0 to 128).

    The defaults are GL's.  Alpha is the diffuse colour's alpha.
    """

    diffuse: tuple = (0.8, 0.8, 0.8, 1.0)
    ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    emission: tuple = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0

    def __post_init__(self):
        for name in ("diffuse", "ambient", "specular", "emission"):
            setattr(self, name, _rgba(name, getattr(self, name)))
        if not (isinstance(self.shininess, (int, float, np.floating, np.integer)) and 0.0 <= self.shininess <= 128.0):
            raise ValueError(f"shininess must be a number in [0, 128], got {self.shininess!r}")
        self.shininess = float(self.shininess)

    def lowered(self) -> MaterialState:
        return MaterialState(self.emission, self.ambient, self.diffuse, self.specular, self.shininess)


@dataclass
class Light:
    """A light: positional (w != 0) or directional (w == 0), with GL's parameters.

    ``position`` and ``spot_direction`` are in world space (moved by the
    camera's view) or, with ``space="eye"``, fixed to the camera.  The
    defaults are GL's light 0: white diffuse and specular, from +z at infinity.
    ``attenuation`` is (constant, linear, quadratic); ``spot_cutoff`` is in
    degrees, 0 to 90, or 180 for no spot.
    """

    position: tuple = (0.0, 0.0, 1.0, 0.0)
    diffuse: tuple = (1.0, 1.0, 1.0, 1.0)
    specular: tuple = (1.0, 1.0, 1.0, 1.0)
    ambient: tuple = (0.0, 0.0, 0.0, 1.0)
    spot_direction: tuple = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    attenuation: tuple = (1.0, 0.0, 0.0)
    space: str = "world"

    def __post_init__(self):
        p = np.asarray(self.position, dtype=np.float64).ravel()
        if p.shape == (3,):
            p = np.append(p, 1.0)
        if p.shape != (4,) or not np.all(np.isfinite(p)):
            raise ValueError(f"position must be 3 or 4 finite floats, got {self.position!r}")
        self.position = tuple(float(v) for v in p)
        for name in ("diffuse", "specular", "ambient"):
            setattr(self, name, _rgba(name, getattr(self, name)))
        d = np.asarray(self.spot_direction, dtype=np.float64).ravel()
        if d.shape != (3,) or not np.all(np.isfinite(d)):
            raise ValueError(f"spot_direction must be 3 finite floats, got {self.spot_direction!r}")
        self.spot_direction = tuple(float(v) for v in d)
        for name in ("spot_cutoff", "spot_exponent"):
            if isinstance(getattr(self, name), bool) or not isinstance(getattr(self, name), numbers.Real):
                raise TypeError(f"{name} must be a real number, got {type(getattr(self, name)).__name__}")
        if not (0.0 <= self.spot_cutoff <= 90.0 or self.spot_cutoff == 180.0):
            raise ValueError(f"spot_cutoff must be in [0, 90] or 180, got {self.spot_cutoff!r}")
        if not 0.0 <= self.spot_exponent <= 128.0:
            raise ValueError(f"spot_exponent must be in [0, 128], got {self.spot_exponent!r}")
        a = np.asarray(self.attenuation, dtype=np.float64).ravel()
        if a.shape != (3,) or not np.all(np.isfinite(a)) or (a < 0).any() or not a.any():
            raise ValueError(f"attenuation must be 3 non-negative floats, not all zero, got {self.attenuation!r}")
        self.attenuation = tuple(float(v) for v in a)
        if self.space not in ("world", "eye"):
            raise ValueError(f"space must be 'world' or 'eye', got {self.space!r}")

    def lowered(self, eye_from_world: np.ndarray) -> LightSource:
        """The light in eye space, as GL keeps it."""
        m = np.eye(4) if self.space == "eye" else eye_from_world
        pos = m @ np.asarray(self.position)
        direction = m[:3, :3] @ np.asarray(self.spot_direction)
        return LightSource(tuple(pos), self.ambient, self.diffuse, self.specular, tuple(direction),
                           float(self.spot_exponent), float(self.spot_cutoff), self.attenuation)


class Mesh:
    """A triangle mesh: positions, triangle indices, optional colours, normals and material.

    ``positions`` (N, 3) (or (N, 4) homogeneous) in object space;
    ``indices`` (M, 3) integers in [0, N); ``colors`` (N, 3) or (N, 4), floats
    in [0, 1] or uint8; ``normals`` (N, 3) (computed, angle-weighted, when a
    lit scene needs them and none are given); ``material`` a ``Material`` and
    ``back_material`` the one for back faces under two-sided lighting (the
    front one if None); ``uvs`` (N, 2) texture coordinates (t = 0 at the
    bottom of the picture, as GL) and ``texture`` a ``raster.Texture``;
    ``transform`` the (4, 4) world_from_object matrix.
    Triangles are counter-clockwise when seen from their front.
    """

    def __init__(self, positions, indices, colors=None, transform=None, normals=None, material=None,
                 back_material=None, uvs=None, texture=None):
        self.positions = _float_array("positions", positions, (3, 4))
        n = len(self.positions)
        idx = np.asarray(indices)
        if idx.size == 0:
            idx = np.zeros((0, 3), dtype=np.int64)
        if not np.issubdtype(idx.dtype, np.integer):
            raise TypeError(f"indices must be integers, got dtype {idx.dtype}")
        if idx.ndim != 2 or idx.shape[1] != 3:
            raise ValueError(f"indices must have shape (M, 3), got {idx.shape}")
        out_of_range = (idx < 0) | (idx >= n)
        if out_of_range.any():
            row = _first_bad_row(out_of_range)
            raise ValueError(f"indices row {row} refers to a vertex outside [0, {n}): {idx[row].tolist()}")
        self.indices = np.ascontiguousarray(idx, dtype=np.int64)
        self.colors = None if colors is None else self._colors(colors, n)
        self.transform = _matrix("transform", transform)
        self.normals = None
        if normals is not None:
            self.normals = _float_array("normals", normals, (3,))
            if len(self.normals) != n:
                raise ValueError(f"normals must have one row per vertex ({n}), got {len(self.normals)}")
        for name, m in (("material", material), ("back_material", back_material)):
            if m is not None and not isinstance(m, Material):
                raise TypeError(f"{name} must be a raster.Material, got {type(m).__name__}")
        self.material = material if material is not None else Material()
        self.back_material = back_material
        self.uvs = None
        if uvs is not None:
            self.uvs = _float_array("uvs", uvs, (2, 3, 4))
            if len(self.uvs) != n:
                raise ValueError(f"uvs must have one row per vertex ({n}), got {len(self.uvs)}")
        if texture is not None and not isinstance(texture, Texture):
            raise TypeError(f"texture must be a raster.Texture, got {type(texture).__name__}")
        if texture is not None and self.uvs is None:
            raise ValueError("a textured mesh needs uvs (raster.texmap computes them for common mappings)")
        self.texture = texture

    def vertex_normals(self, weighting: str = "angle") -> np.ndarray:
        """The given normals, or the area- or angle-weighted average of the faces around each vertex."""
        if self.normals is None:
            self.normals = lowering.vertex_normals(self.positions, self.indices, weighting)
        return self.normals

    def faceted(self) -> "Mesh":
        """The same surface with its own three vertices per triangle and face normals: flat facets."""
        idx = self.indices.reshape(-1)
        normals = np.repeat(lowering.face_normals(self.positions, self.indices), 3, axis=0)
        colors = None if self.colors is None else self.colors[idx]
        uvs = None if self.uvs is None else self.uvs[idx]
        return Mesh(self.positions[idx], np.arange(len(idx)).reshape(-1, 3), colors, self.transform, normals,
                    self.material, self.back_material, uvs, self.texture)

    @staticmethod
    def _colors(colors, n: int) -> np.ndarray:
        raw = np.asarray(colors)
        scale = 255.0 if raw.dtype == np.uint8 else 1.0
        c = _float_array("colors", raw, (3, 4)) / scale
        if len(c) != n:
            raise ValueError(f"colors must have one row per vertex ({n}), got {len(c)}")
        if c.shape[1] == 3:
            c = np.concatenate([c, np.ones((n, 1))], axis=1)
        return c.astype(np.float32)

    @classmethod
    def from_trimesh(cls, mesh, transform=None) -> "Mesh":
        """A Mesh from a ``trimesh.Trimesh``: its colours, UVs, texture and material (``raster.models``)."""
        from .models import mesh_from_trimesh

        return mesh_from_trimesh(mesh, transform)

    def bounds(self) -> np.ndarray:
        """(2, 3) world-space axis-aligned box of the mesh."""
        p = self.positions
        if p.shape[1] == 3:
            p = np.concatenate([p, np.ones((len(p), 1))], axis=1)
        world = p @ self.transform.T
        world = world[:, :3] / world[:, 3:4]
        return np.stack([world.min(axis=0), world.max(axis=0)])

    def __repr__(self) -> str:
        return f"Mesh({len(self.positions)} vertices, {len(self.indices)} triangles)"


def load(source):
    """A ``raster.models.Model`` (a Scene, iterable over its meshes) from a path trimesh reads or a trimesh object.

    The scene graph's transforms, colours, materials, textures and the file's
    camera and lights come along; see ``raster.models.load_model``.
    """
    from .models import load_model

    return load_model(source)


@dataclass
class Camera:
    """A view (eye_from_world) and a projection (clip_from_eye), (4, 4) float64 each."""

    view: np.ndarray = field(default_factory=lambda: np.eye(4))
    projection: np.ndarray = field(default_factory=lambda: np.eye(4))

    def __post_init__(self):
        self.view = _matrix("view", self.view)
        self.projection = _matrix("projection", self.projection)

    @classmethod
    def look_at(cls, eye, at, up=(0.0, 1.0, 0.0), fovy=45.0, aspect=1.0, near=0.1, far=100.0) -> "Camera":
        """gluLookAt and gluPerspective in one call."""
        return cls(transform.look_at(eye, at, up), transform.perspective(fovy, aspect, near, far))

    @classmethod
    def framing(cls, bounds, aspect=1.0, fovy=40.0, direction=(1.0, 0.8, 1.4), up=None) -> "Camera":
        """A perspective camera that sees the whole box ``bounds`` (2, 3) from ``direction``.

        ``up`` is the world direction shown upward (+y, or -z when looking along y, if None).
        """
        lo, hi = np.asarray(bounds, dtype=np.float64)
        centre = (lo + hi) / 2.0
        radius = max(float(np.linalg.norm(hi - lo)) / 2.0, 1e-9)
        d = np.asarray(direction, dtype=np.float64)
        d = d / np.linalg.norm(d)
        half = np.radians(fovy) / 2.0
        # Far enough that the bounding sphere fits the narrower field of view.
        fit = min(half, np.arctan(np.tan(half) * aspect))
        distance = radius / np.sin(fit)
        eye = centre + d * distance
        if up is None:
            up = (0.0, 1.0, 0.0) if abs(d[1]) < 0.99 else (0.0, 0.0, -1.0)
        near = max(distance - radius * 1.01, distance * 1e-3)
        return cls(transform.look_at(eye, centre, up),
                   transform.perspective(fovy, aspect, near, distance + radius * 1.01))


class Scene:
    """What is drawn: meshes, the lights (up to 8 or more) and the global ambient light.

    A scene is lit when it has lights or ``lit=True`` (ambient and emission
    alone); otherwise meshes show their vertex colours (white without).
    """

    def __init__(self, meshes=(), lights=(), ambient=(0.2, 0.2, 0.2, 1.0), lit=None):
        if isinstance(meshes, Mesh):
            meshes = [meshes]
        self.meshes = list(meshes)
        for i, m in enumerate(self.meshes):
            if not isinstance(m, Mesh):
                raise TypeError(f"meshes[{i}] must be a raster.Mesh, got {type(m).__name__}")
        if isinstance(lights, Light):
            lights = [lights]
        self.lights = list(lights)
        for i, light in enumerate(self.lights):
            if not isinstance(light, Light):
                raise TypeError(f"lights[{i}] must be a raster.Light, got {type(light).__name__}")
        self.ambient = _rgba("ambient", ambient)
        self.lit = bool(self.lights) if lit is None else bool(lit)

    def bounds(self) -> np.ndarray:
        if not self.meshes:
            return np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]])
        b = np.stack([m.bounds() for m in self.meshes])
        return np.stack([b[:, 0].min(axis=0), b[:, 1].max(axis=0)])


@dataclass(repr=False)
class Frame:
    """A rendered image: ``color`` (H, W, 4) uint8 and ``depth`` (H, W) float32, top-down.

    ``linear_depth``, ``normal``, ``object_id`` and ``triangle_id`` are there
    when ``render(..., outputs=...)`` asked for them (``raster.outputs``);
    ``camera`` is the camera it was rendered with.
    """

    color: np.ndarray
    depth: np.ndarray
    linear_depth: np.ndarray | None = None
    normal: np.ndarray | None = None
    object_id: np.ndarray | None = None
    triangle_id: np.ndarray | None = None
    camera: "Camera | None" = None

    def __repr__(self) -> str:
        extra = [n for n in _outputs.OUTPUTS[1:] if getattr(self, n) is not None]
        return f"Frame({self.width}x{self.height}{', ' if extra else ''}{', '.join(extra)})"

    def _repr_png_(self) -> bytes:
        """The colour image as PNG bytes: a Frame shows itself in Jupyter."""
        return _outputs.png_bytes(self.color)

    def save_outputs(self, directory, linear_depth_range=None) -> dict:
        """Every array as NPY and 16-bit PNG in ``directory``, described in outputs.json (``raster.outputs``)."""
        return _outputs.save_outputs(self, directory, linear_depth_range)

    @property
    def width(self) -> int:
        return self.color.shape[1]

    @property
    def height(self) -> int:
        return self.color.shape[0]

    def save(self, path) -> None:
        """Write the colour image (PNG, or anything imageio writes)."""
        import imageio.v3 as iio

        iio.imwrite(str(path), self.color)


def _as_scene(scene) -> Scene:
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, Mesh):
        return Scene([scene])
    if isinstance(scene, (list, tuple)):
        return Scene(scene)
    from . import models

    if models.is_source(scene):
        return models.load_model(scene)
    raise TypeError(f"scene must be a raster.Scene, a Mesh, a list of them, a model path or a trimesh object, "
                    f"got {type(scene).__name__}")


def _choice(name: str, value, allowed):
    if value not in allowed:
        raise ValueError(f"{name} must be one of {allowed}, got {value!r}")
    return value


_REVERSED_FUNC = {"less": "greater", "greater": "less", "lequal": "gequal", "gequal": "lequal"}


def _reversed_func(func: str) -> str:
    """The depth function that keeps the same winner when window depth runs from 1 (near) to 0 (far)."""
    return _REVERSED_FUNC.get(func, func)


def _lighting(scene: Scene, camera: Camera, mesh: Mesh, shading: str, local_viewer: bool, two_side: bool,
              separate_specular: bool) -> LightingState | None:
    if not scene.lit:
        return None
    return LightingState(
        lights=[light.lowered(camera.view) for light in scene.lights],
        model_ambient=scene.ambient,
        local_viewer=bool(local_viewer),
        two_side=bool(two_side),
        separate_specular=bool(separate_specular),
        front=mesh.material.lowered(),
        back=(mesh.back_material or mesh.material).lowered(),
        # Vertex colours of a lit mesh colour its ambient and diffuse reflectance, as trimesh's do.
        color_material=("front_and_back", "ambient_and_diffuse") if mesh.colors is not None else None,
        # Meshes come in any scale: normals are renormalised after the modelview (GL_NORMALIZE).
        normals="normalize",
        per_pixel=shading == "phong",
    )


ANTIALIAS = ("msaa", "ssaa")


def _samples(samples) -> int:
    """The sample count, one of kernels.multisample.COUNTS (1, 4, 8, 16); ValueError naming it otherwise."""
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or int(samples) not in COUNTS:
        raise ValueError(f"samples must be one of {COUNTS}, got {samples!r}")
    return int(samples)


def render(scene, camera: Camera | None = None, width: int = 640, height: int = 480, *,
           background=(0.0, 0.0, 0.0, 1.0), depth_test: bool = True, depth_func: str = "less", cull: str | None = None,
           front_face: str = "ccw", shading: str = "smooth", local_viewer: bool = False,
           two_side: bool = False, separate_specular: bool = False, texture_env: str = "modulate",
           outputs=(), samples: int = 1, antialias: str = "msaa", reversed_z: bool = False) -> Frame:
    """Render ``scene`` seen by ``camera`` into a ``width`` x ``height`` Frame.

    ``cull`` is None, "back", "front" or "front_and_back"; ``shading`` is
    "smooth" (Gouraud: lit per vertex, interpolated), "flat" (each triangle
    the colour of its last vertex) or "phong" (lit per pixel with the
    interpolated normal).  ``local_viewer``, ``two_side`` and
    ``separate_specular`` are GL's light-model settings.  ``scene`` may also
    be a model path or a trimesh mesh or scene (``raster.models``); with
    ``camera`` None, a model's own camera is used, else the scene is framed.
    ``outputs`` names the arrays wanted beside colour and depth
    ("linear_depth", "normal", "object_id", "triangle_id"; see
    ``raster.outputs``): none by default.

    ``samples`` (1, 4, 8 or 16) samples per pixel at the standard positions
    (``kernels.multisample``), averaged: ``antialias="msaa"`` covers and
    depth-tests each sample and shades once per pixel, ``"ssaa"`` shades every
    sample.  ``samples=1`` is the ordinary one-sample image.  The depth
    returned is the nearest sample's; ``outputs`` stay one sample per pixel.

    ``reversed_z=True`` (an extension beyond GL 1.x, off by default) maps
    near to depth 1 and far to 0 in the float32 depth buffer, clears depth to
    0 and flips ``depth_func`` (less <-> greater, lequal <-> gequal), so the
    same surfaces win; ``Frame.depth`` then holds the reversed depth.  Float
    spacing is finest near 0, where the far distances now land, so two
    surfaces far away are told apart at far smaller separations
    (docs/accuracy.md has the figures).
    """
    wanted = _outputs.requested(outputs)
    scene = _as_scene(scene)
    samples = _samples(samples)
    _choice("antialias", antialias, ANTIALIAS)
    fb = Framebuffer(width, height)
    if camera is None:
        from .models import Model

        aspect = fb.width / fb.height
        camera = scene.camera(aspect) if isinstance(scene, Model) else Camera.framing(scene.bounds(), aspect=aspect)
    if not isinstance(camera, Camera):
        raise TypeError(f"camera must be a raster.Camera, got {type(camera).__name__}")
    bg = _asarray("background", background, np.float64)
    if bg.shape not in ((3,), (4,)) or not np.all(np.isfinite(bg)):
        raise ValueError(f"background must be 3 or 4 finite floats, got {background!r}")
    if bg.shape == (3,):
        bg = np.append(bg, 1.0)
    _choice("depth_func", depth_func, DEPTH_FUNCS)
    if not isinstance(reversed_z, (bool, np.bool_)):
        raise TypeError(f"reversed_z must be True or False, got {type(reversed_z).__name__}")
    base = DrawState(
        clip_from_eye=camera.projection,
        viewport=(0, 0, fb.width, fb.height),
        depth_test=bool(depth_test),
        depth_func=_reversed_func(depth_func) if reversed_z else depth_func,
        depth_range=(1.0, 0.0) if reversed_z else (0.0, 1.0),
        cull_face=_choice("cull", cull, CULL_FACES),
        front_face=_choice("front_face", front_face, FRONT_FACES),
        shade_model="flat" if _choice("shading", shading, ("smooth", "flat", "phong")) == "flat" else "smooth",
    )
    _choice("texture_env", texture_env, TEXTURE_ENVS)
    lighting = dict(shading=shading, local_viewer=local_viewer, two_side=two_side,
                    separate_specular=separate_specular, texture_env=texture_env)
    if samples > 1 and antialias == "ssaa":
        color, depth = _supersample(fb, scene, camera, base, bg, lighting, sample_offsets(samples))
    else:
        if samples > 1:
            fb = Framebuffer(fb.width, fb.height, samples=samples)
        fb.clear(color=bg, depth=base.depth_range[1])  # the far end: 1, or 0 reversed
        _draw_scene(fb, scene, camera, base, lighting)
        color, depth = fb.read_color(), fb.read_depth(near_is_one=base.depth_range[0] > base.depth_range[1])
    frame = Frame(color, depth, camera=camera)
    if wanted:
        _outputs.fill(frame, wanted, scene.meshes, base, camera.view, shading)
    return frame


def _draw_scene(fb: Framebuffer, scene: Scene, camera: Camera, base: DrawState, lighting: dict,
                sample_offset=None) -> None:
    """Every mesh of ``scene`` into ``fb``, the geometry moved by ``-sample_offset`` (1/256 pixel)."""
    for mesh in scene.meshes:
        base.eye_from_object = camera.view @ mesh.transform
        base.lighting = _lighting(scene, camera, mesh, lighting["shading"], lighting["local_viewer"],
                                  lighting["two_side"], lighting["separate_specular"])
        normals = mesh.vertex_normals() if base.lighting is not None else None
        base.texture = None if mesh.texture is None else TextureState(mesh.texture, env_mode=lighting["texture_env"])
        draw(fb, base, mesh.positions, mesh.indices, mesh.colors, normals, mesh.uvs, sample_offset=sample_offset)


def _supersample(fb: Framebuffer, scene: Scene, camera: Camera, base: DrawState, bg, lighting: dict,
                 offsets: np.ndarray):
    """Supersampling: the whole scene once per sample position, every sample shaded, then averaged.

    Each pass renders the ordinary one-sample image of the scene moved by
    minus the sample's offset, so each pixel centre sees the scene at that
    sample (the jitter-and-accumulate of GL 1.x's accumulation buffer).  The
    average rounds as the multisample resolve does (kernels.resolve), so
    both agree exactly where every sample has the same colour.  Returns
    (colour, depth) top-down, depth the nearest sample's.
    """
    total = np.zeros((fb.height, fb.width, 4), dtype=np.uint32)
    depth = None
    nearest = np.maximum if base.depth_range[0] > base.depth_range[1] else np.minimum  # reversed_z: near is 1
    for offset in offsets:
        fb.clear(color=bg, depth=base.depth_range[1])
        _draw_scene(fb, scene, camera, base, lighting, sample_offset=offset)
        total += fb.read_color()
        d = fb.read_depth()
        depth = d if depth is None else nearest(depth, d)
    n = len(offsets)
    return ((total + n // 2) // n).astype(np.uint8), depth
