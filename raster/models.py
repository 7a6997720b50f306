"""Real models: trimesh meshes, scenes and files lowered to the scene API.

``load_model(source)`` takes a ``trimesh.Trimesh``, a ``trimesh.Scene`` or a
path trimesh reads (OBJ with its MTL, PLY, STL, glTF/GLB, ...) and gives a
``Model``: a ``raster.Scene`` whose meshes carry the scene graph's
world_from_object transforms, vertex or face colours, UVs, textures and
materials, plus the file's camera and lights when it has them.

How trimesh's visuals become fixed-function state (``docs/models.md`` says
it for users):

- ``ColorVisuals``: vertex colours as they are; face colours by giving each
  triangle its own three vertices (the normals stay smooth).  Lit, they
  colour the ambient and diffuse reflectance (GL's colour material).
- ``SimpleMaterial`` (OBJ/MTL): Kd, Ka, Ks as diffuse, ambient, specular;
  Ns as shininess, clamped to GL's 128; ``image`` as the texture.
- ``PBRMaterial`` (glTF metallic-roughness): see ``pbr_material``.  A
  glTF COLOR_0 times the base colour becomes a vertex colour (colour material).
- Textures are modulated (GL_MODULATE) by the lit colour.  trimesh's UVs
  have v = 0 at the bottom of the image, which is GL's t, and images are
  top-down as ``raster.Texture`` takes them: neither is flipped.

Colours are used as stored (trimesh treats glTF's linear base colour factors
as display values too); alpha is carried but nothing is blended.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import lighting, transform
from .scene import Camera, Light, Material, Mesh, Scene
from .texture import Texture

__all__ = ["Model", "FileCamera", "load_model", "mesh_from_trimesh", "pbr_material", "simple_material",
           "default_lights", "is_source"]


def default_lights() -> list[Light]:
    """The lights a model without its own gets: a key light over the viewer's shoulder and a dim fill.

    Both are directional and fixed to the camera (``space="eye"``), so any
    view of any model is lit from the front.
    """
    return [Light(position=(0.6, 0.8, 1.0, 0.0), space="eye"),
            Light(position=(-1.0, 0.2, 0.3, 0.0), diffuse=(0.3, 0.3, 0.35), specular=(0, 0, 0), space="eye")]


@dataclass
class FileCamera:
    """A perspective camera a model file carries: its pose and glTF's yfov (degrees) and znear.

    The aspect ratio is the render's (glTF lets a client use the viewport's);
    trimesh does not keep glTF's zfar, so the far plane is put just behind
    the scene (``Model.camera``).
    """

    world_from_camera: np.ndarray
    yfov: float
    znear: float


class Model(Scene):
    """A ``raster.Scene`` made from a model: meshes, lights (the file's or ``default_lights()``), camera.

    ``file_camera`` is the file's camera (a ``FileCamera``) or None;
    ``file_lights`` says whether ``lights`` came from the file.  A model is
    always lit.  It iterates over its meshes, as the list ``raster.load``
    used to return.
    """

    def __init__(self, meshes, lights=(), file_camera: FileCamera | None = None, name: str = "model"):
        self.file_lights = bool(lights)
        super().__init__(meshes, list(lights) if lights else default_lights(), lit=True)
        self.file_camera = file_camera
        self.name = name

    def camera(self, aspect: float = 1.0) -> Camera:
        """The file's camera at this aspect ratio (width / height), or ``Camera.framing`` of the whole model."""
        if isinstance(aspect, bool) or not isinstance(aspect, (int, float, np.number)) or not 0 < aspect < np.inf:
            raise ValueError(f"aspect must be a positive finite number, got {aspect!r}")
        if self.file_camera is None:
            return Camera.framing(self.bounds(), aspect=aspect)
        cam = self.file_camera
        eye_from_world = np.linalg.inv(cam.world_from_camera)
        # The far plane just behind the farthest corner of the scene's box, as seen from the eye.
        lo, hi = self.bounds()
        corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        depth = -(corners @ eye_from_world.T)[:, 2]
        far = max(float(depth.max()) * 1.01, cam.znear * 2.0)
        return Camera(eye_from_world, transform.perspective(cam.yfov, aspect, cam.znear, far))

    def __iter__(self):
        return iter(self.meshes)

    def __len__(self) -> int:
        return len(self.meshes)

    def __getitem__(self, i):
        return self.meshes[i]

    def __repr__(self) -> str:
        cam = "its camera" if self.file_camera is not None else "no camera"
        lights = f"{len(self.lights)} file lights" if self.file_lights else "default lights"
        return f"Model({self.name!r}: {len(self.meshes)} meshes, {lights}, {cam})"


# ---------------------------------------------------------------------------
# Sources


def _trimesh():
    import trimesh

    return trimesh


def is_source(value) -> bool:
    """Whether ``value`` is something ``load_model`` takes: a path or a trimesh mesh or scene."""
    if isinstance(value, (str, os.PathLike)):
        return True
    mod = type(value).__module__ or ""
    return mod.split(".")[0] == "trimesh"


def _read(path) -> object:
    """trimesh's object for a file, with missing files and unknown formats as ValueError."""
    trimesh = _trimesh()
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"model path {str(p)!r} is not a file" + ("" if p.exists() else " (it does not exist)"))
    ext = "".join(p.suffixes[-1:]).lower().lstrip(".")
    formats = sorted(trimesh.available_formats())
    if ext not in formats:
        raise ValueError(f"model path {str(p)!r}: format {ext or '(no extension)'!r} is not one trimesh reads "
                         f"({', '.join(formats)})")
    try:
        return trimesh.load(str(p))
    except Exception as exc:  # noqa: BLE001 - any parser failure on a user's file is a bad input
        raise ValueError(f"model path {str(p)!r} could not be read as {ext}: {exc}") from exc


def load_model(source) -> Model:
    """A ``Model`` from a path, a ``trimesh.Trimesh`` or a ``trimesh.Scene``.

    Raises ValueError for a missing or unreadable file, an unknown format or
    a model without triangles, TypeError for anything else.
    """
    trimesh = _trimesh()
    name = "model"
    if isinstance(source, (str, os.PathLike)):
        name = Path(source).name
        loaded = _read(source)
    else:
        loaded = source
    if isinstance(loaded, trimesh.Trimesh):
        meshes, lights, cam = [mesh_from_trimesh(part) for part in _by_material(loaded)], [], None
    elif isinstance(loaded, trimesh.Scene):
        meshes = _scene_meshes(loaded)
        lights = _gltf_lights(loaded)
        cam = _file_camera(loaded)
    elif is_source(loaded):
        raise ValueError(f"model {name!r} holds no triangle mesh (trimesh gave a {type(loaded).__name__})")
    else:
        raise TypeError(f"model must be a path, a trimesh.Trimesh or a trimesh.Scene, got {type(source).__name__}")
    meshes = [m for m in meshes if len(m.indices)]
    if not meshes:
        raise ValueError(f"model {name!r} has no triangles to draw")
    return Model(meshes, lights, cam, name)


def _scene_meshes(scene) -> list[Mesh]:
    """Every triangle mesh instanced in the scene graph, with its node's world transform."""
    trimesh = _trimesh()
    meshes, textures = [], {}
    for node in scene.graph.nodes_geometry:
        world_from_node, geom_name = scene.graph[node]
        geom = scene.geometry.get(geom_name)
        if isinstance(geom, trimesh.Trimesh) and len(geom.faces):
            try:
                meshes.extend(mesh_from_trimesh(part, world_from_node, textures) for part in _by_material(geom))
            except ValueError as exc:
                raise ValueError(f"model node {node!r} (geometry {geom_name!r}): {exc}") from exc
    return meshes


def _by_material(mesh) -> list:
    """The mesh, or one piece per material when trimesh gave it a ``MultiMaterial`` with ``face_materials``.

    (trimesh's glTF loader does so when it merges primitives.)  Fixed-function
    GL has one material per draw, so each piece becomes its own Mesh.
    """
    from trimesh.visual.material import MultiMaterial

    visual = mesh.visual
    material = getattr(visual, "material", None)
    per_face = getattr(visual, "face_materials", None)
    if not isinstance(material, MultiMaterial) or per_face is None:
        return [mesh]
    per_face = np.asarray(per_face, dtype=np.int64)
    if per_face.shape != (len(mesh.faces),) or (per_face < 0).any() or (per_face >= len(material.materials)).any():
        raise ValueError(f"face_materials must hold one index in [0, {len(material.materials)}) per face "
                         f"({len(mesh.faces)}), got shape {per_face.shape}")
    trimesh = _trimesh()
    normals = _given_normals(mesh)
    uv = None if getattr(visual, "uv", None) is None else np.asarray(visual.uv)
    parts = []
    for k in np.unique(per_face):
        faces = np.asarray(mesh.faces)[per_face == k]
        used, local = np.unique(faces, return_inverse=True)
        part_visual = trimesh.visual.TextureVisuals(uv=None if uv is None else uv[used],
                                                    material=material.materials[k])
        parts.append(trimesh.Trimesh(np.asarray(mesh.vertices)[used], local.reshape(-1, 3),
                                     vertex_normals=None if normals is None else normals[used], visual=part_visual,
                                     process=False))
    return parts


# ---------------------------------------------------------------------------
# One mesh


def mesh_from_trimesh(mesh, transform=None, textures: dict | None = None) -> Mesh:
    """A ``raster.Mesh`` from a ``trimesh.Trimesh``: geometry, normals, colours, UVs, texture, material.

    ``transform`` is world_from_object (the node's, in a scene);
    ``textures`` memoises the ``Texture`` of each image by identity, so
    meshes sharing an image share one pyramid.
    """
    positions = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    normals = _given_normals(mesh)
    visual = getattr(mesh, "visual", None)
    kind = getattr(visual, "kind", None)
    colors = uvs = texture = None
    material = Material()
    if kind == "vertex":
        colors = np.asarray(visual.vertex_colors, dtype=np.uint8)
    elif kind == "face":
        # One colour per triangle: each triangle gets its own corners (smooth normals kept).
        if normals is None:
            normals = lighting.vertex_normals(positions, faces, "angle")
        corner = faces.reshape(-1)
        positions, normals = positions[corner], normals[corner]
        colors = np.repeat(np.asarray(visual.face_colors, dtype=np.uint8), 3, axis=0)
        faces = np.arange(len(corner), dtype=np.int64).reshape(-1, 3)
    elif kind == "texture" or getattr(visual, "material", None) is not None:
        material, image, base = _material(visual.material)
        uv = getattr(visual, "uv", None)
        if image is not None and uv is not None and len(uv) == len(positions):
            uvs = np.asarray(uv, dtype=np.float64)
            texture = _texture(image, textures if textures is not None else {})
        colors = _color_attribute(visual, len(positions), base)
    return Mesh(positions, faces, colors=colors, transform=transform, normals=normals, material=material,
                uvs=uvs, texture=texture)


def _given_normals(mesh) -> np.ndarray | None:
    """The mesh's own vertex normals (the file's, or set on it) if trimesh holds them, else None.

    None lets ``raster.Mesh`` compute the angle-weighted average in NumPy
    when a lit render needs it; asking trimesh would compute the same, but
    without scipy trimesh falls back to a Python loop (seconds for 20k faces).
    """
    try:
        held = "vertex_normals" in mesh._cache  # trimesh's cache: filled from the file or the setter only
    except Exception:  # noqa: BLE001 - another trimesh layout: ask for the normals
        held = True
    return np.asarray(mesh.vertex_normals, dtype=np.float64) if held else None


def _texture(image, cache: dict) -> Texture:
    """A mipmapped, repeating ``Texture`` of a PIL image (top-down, as ``Texture`` takes it)."""
    key = id(image)
    if key not in cache:
        if image.mode.startswith("I;16"):
            pixels = np.asarray(image).astype(np.uint16)  # 16-bit grey: Texture scales uint16 itself
        else:
            pixels = np.asarray(image if image.mode in ("L", "LA", "RGB", "RGBA") else image.convert("RGBA"))
        cache[key] = Texture(pixels)
    return cache[key]


def _color_attribute(visual, n: int, base) -> np.ndarray | None:
    """glTF's COLOR_0 on a material'd mesh (trimesh's ``vertex_attributes["color"]``) times the base colour.

    glTF multiplies the base colour by COLOR_0; under GL's colour material
    that product becomes the ambient and diffuse reflectance.
    """
    attrs = getattr(visual, "vertex_attributes", None)
    c = None if attrs is None else attrs.get("color")
    if c is None:
        return None
    c = np.asarray(c)
    if c.ndim != 2 or len(c) != n or c.shape[1] not in (3, 4):
        raise ValueError(f"the vertex colour attribute must have shape ({n}, 3) or ({n}, 4), got {c.shape}")
    c = c / 255.0 if c.dtype.kind in "ui" else c.astype(np.float64)
    if c.shape[1] == 3:
        c = np.concatenate([c, np.ones((n, 1))], axis=1)
    return np.clip(c * np.asarray(base), 0.0, 1.0)


def _material(mat) -> tuple[Material, object, tuple]:
    """(``Material``, PIL image or None, base colour RGBA) of any trimesh material."""
    from trimesh.visual.material import MultiMaterial, PBRMaterial, SimpleMaterial

    if isinstance(mat, MultiMaterial):
        if len(mat.materials) != 1:
            raise ValueError(f"a mesh with {len(mat.materials)} materials must be split first: pass it to "
                             "raster.load, which makes one Mesh per material")
        mat = mat.materials[0]
    if isinstance(mat, PBRMaterial):
        base = _unit(mat.baseColorFactor) if mat.baseColorFactor is not None else (1.0, 1.0, 1.0, 1.0)
        return pbr_material(mat), mat.baseColorTexture, base
    if isinstance(mat, SimpleMaterial):
        return simple_material(mat), mat.image, _unit(mat.diffuse)
    return Material(), None, (1.0, 1.0, 1.0, 1.0)


def _unit(rgba) -> tuple:
    """trimesh's colours (uint8 RGBA, or floats) as floats in [0, 1]."""
    c = np.asarray(rgba)
    c = c / 255.0 if c.dtype.kind in "ui" else c.astype(np.float64)
    return tuple(float(v) for v in np.clip(c, 0.0, 1.0))


def simple_material(mat) -> Material:
    """An OBJ/MTL-style ``SimpleMaterial``: Kd, Ka, Ks as they are, Ns clamped to GL's [0, 128]."""
    return Material(diffuse=_unit(mat.diffuse), ambient=_unit(mat.ambient), specular=_unit(mat.specular),
                    shininess=float(np.clip(mat.glossiness, 0.0, 128.0)))


def shininess_from_roughness(roughness: float) -> float:
    """The Blinn-Phong exponent of a GGX/Beckmann roughness: 2 / alpha^2 - 2 with alpha = roughness^2.

    The same exponent trimesh's ``SimpleMaterial.to_pbr`` inverts, clamped
    to GL's 128 (roughness below about 0.35 looks alike).
    """
    r = max(float(roughness), 1e-3)
    return float(np.clip(2.0 / r**4 - 2.0, 0.0, 128.0))


def pbr_material(mat) -> Material:
    """A glTF metallic-roughness ``PBRMaterial`` as a Phong ``Material``.

    With base colour b (``baseColorFactor``, default white), metallic m and
    roughness r (factors, default 1 as glTF's; times the mean of the
    metallic-roughness texture's blue and green channels when there is one):
    diffuse = b (1 - m); specular = 0.04 (1 - m) + b m (the Fresnel
    reflectance at normal incidence); ambient = diffuse + specular (what a
    uniform surrounding light reflects); shininess from r
    (``shininess_from_roughness``); emission = ``emissiveFactor``.  The base
    colour texture modulates the lit colour; normal, occlusion and emissive
    textures are not used.
    """
    base = np.array(_unit(mat.baseColorFactor) if mat.baseColorFactor is not None else (1.0, 1.0, 1.0, 1.0))
    metallic = 1.0 if mat.metallicFactor is None else float(mat.metallicFactor)
    roughness = 1.0 if mat.roughnessFactor is None else float(mat.roughnessFactor)
    mr = mat.metallicRoughnessTexture
    if mr is not None:
        # glTF: green is roughness, blue is metalness. Fixed function has one value per mesh: the mean.
        rgb = np.asarray(mr.convert("RGB"), dtype=np.float64) / 255.0
        roughness *= float(rgb[..., 1].mean())
        metallic *= float(rgb[..., 2].mean())
    metallic = float(np.clip(metallic, 0.0, 1.0))
    diffuse = base[:3] * (1.0 - metallic)
    specular = 0.04 * (1.0 - metallic) + base[:3] * metallic
    ambient = np.clip(diffuse + specular, 0.0, 1.0)
    emissive = np.zeros(3) if mat.emissiveFactor is None else np.clip(np.asarray(mat.emissiveFactor, float), 0, 1)
    alpha = float(base[3])
    return Material(diffuse=(*diffuse, alpha), ambient=(*ambient, alpha), specular=(*specular, 1.0),
                    emission=(*emissive, 1.0), shininess=shininess_from_roughness(roughness))


# ---------------------------------------------------------------------------
# Camera and lights


def _file_camera(scene) -> FileCamera | None:
    """The scene's camera if it has one (``scene.camera`` would invent one otherwise)."""
    if not scene.has_camera:
        return None
    cam = scene.camera
    world_from_camera = np.asarray(scene.camera_transform, dtype=np.float64)
    return FileCamera(world_from_camera, float(cam.fov[1]), float(cam.z_near))


def _gltf_lights(scene) -> list[Light]:
    """KHR_lights_punctual lights, placed by their nodes.

    trimesh does not turn them into ``scene.lights``, but keeps the file's
    light list in ``scene.metadata["gltf_extensions"]`` and each node's
    extension on its graph edge, which is enough to place them.
    """
    extensions = scene.metadata.get("gltf_extensions")
    punctual = extensions.get("KHR_lights_punctual") if isinstance(extensions, dict) else None
    table = punctual.get("lights") if isinstance(punctual, dict) else None
    if not table:
        return []
    if not isinstance(table, list) or not all(isinstance(spec, dict) for spec in table):
        raise ValueError("glTF KHR_lights_punctual lights must be a list of objects")
    lights = []
    for (_parent, node), data in scene.graph.transforms.edge_data.items():
        ext = ((data.get("metadata") or {}).get("gltf_extensions") or {}).get("KHR_lights_punctual")
        if not isinstance(ext, dict) or not isinstance(ext.get("light"), int):
            continue
        index = ext["light"]
        if not 0 <= index < len(table):
            raise ValueError(f"glTF node {node!r} refers to light {index}, but the file has {len(table)}")
        world_from_node = scene.graph[node][0]
        lights.append(gltf_light(table[index], world_from_node))
    return lights


def gltf_light(spec: dict, world_from_node: np.ndarray) -> Light:
    """One KHR_lights_punctual light as a GL light.

    One unit of glTF intensity (lux for directional, candela for point and
    spot) is one unit of GL light colour: diffuse = specular = colour x
    intensity.  Point and spot lights fall off with the inverse square of
    distance, as glTF's do (GL attenuation (0, 0, 1)); glTF's ``range`` is
    ignored.  A spot's cut-off is the outer cone angle with a hard edge (GL
    has no inner cone).  The light points down its node's -z.
    """
    kind = spec.get("type")
    try:
        colour = np.asarray(spec.get("color", (1.0, 1.0, 1.0)), dtype=np.float64).reshape(3)
        intensity = float(spec.get("intensity", 1.0))
    except (TypeError, ValueError):
        raise ValueError(f"glTF light color must be 3 numbers and intensity a number, got {spec!r}") from None
    if not (np.isfinite(colour).all() and (colour >= 0).all() and np.isfinite(intensity) and intensity >= 0):
        raise ValueError(f"glTF light color and intensity must be finite and non-negative, got {spec!r}")
    colour = colour * intensity
    down_z = world_from_node[:3, :3] @ np.array([0.0, 0.0, -1.0])
    down_z = down_z / np.linalg.norm(down_z)
    if kind == "directional":
        return Light(position=(*(-down_z), 0.0), diffuse=colour, specular=colour)
    if kind not in ("point", "spot"):
        raise ValueError(f"glTF light type must be directional, point or spot, got {kind!r}")
    cutoff = 180.0
    if kind == "spot":
        outer = float((spec.get("spot") or {}).get("outerConeAngle", np.pi / 4))
        cutoff = float(np.clip(np.degrees(outer), 0.0, 90.0))
    return Light(position=(*world_from_node[:3, 3], 1.0), diffuse=colour, specular=colour,
                 spot_direction=down_z, spot_cutoff=cutoff, attenuation=(0.0, 0.0, 1.0))
