"""Real models: files trimesh writes (OBJ+MTL, GLB, glTF, PLY, STL), rendered through raster.models
and compared with the same scene built by hand through the scene API.

Every file is made here with trimesh's exporters into tmp_path.  The hand
scene writes out what the file should mean (transforms composed by hand,
materials from the documented mapping, the default lights), so a wrong
transform, colour, texture orientation or material mapping changes the image.
Every comparison is exact (measured: 0 pixels differ in each); each test
also has a control that differs, so the comparison can fail.
"""

import json

import numpy as np
import pytest

import raster
from raster import models

trimesh = pytest.importorskip("trimesh")
PIL_Image = pytest.importorskip("PIL.Image")

from trimesh.visual import TextureVisuals  # noqa: E402
from trimesh.visual.material import PBRMaterial, SimpleMaterial  # noqa: E402

W, H = 64, 48
ASPECT = W / H


def _default_lights():
    """models.default_lights(), written out: the lights a model without its own gets."""
    return [raster.Light(position=(0.6, 0.8, 1.0, 0.0), space="eye"),
            raster.Light(position=(-1.0, 0.2, 0.3, 0.0), diffuse=(0.3, 0.3, 0.35), specular=(0, 0, 0),
                         space="eye")]


def _camera(eye=(0.4, 0.5, 3.2), at=(0.0, 0.0, 0.0)):
    return raster.Camera.look_at(eye, at, fovy=45.0, aspect=ASPECT, near=0.5, far=20.0)


def _quadrant_image():
    """8x8 top-down: red top-left, green top-right, blue bottom-left, white bottom-right."""
    img = np.zeros((8, 8, 3), np.uint8)
    img[:4, :4] = (255, 0, 0)
    img[:4, 4:] = (0, 255, 0)
    img[4:, :4] = (0, 0, 255)
    img[4:, 4:] = (255, 255, 255)
    return img


QUAD_POS = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
QUAD_TRIS = np.array([[0, 1, 2], [0, 2, 3]])
QUAD_UV = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)  # v up: the top of the image at y = +1


def _assert_same(got, want, what=""):
    """The same image: identical coverage (alpha) and colours."""
    assert (got.color[..., 3] == want.color[..., 3]).all(), f"{what}: coverage differs"
    diff = np.abs(got.color.astype(int) - want.color.astype(int))
    assert diff.max() == 0, f"{what}: max difference {diff.max()} LSB at {np.argwhere(diff == diff.max())[0]}"


def _differs(a, b, min_pixels=20):
    return int((np.abs(a.color.astype(int) - b.color.astype(int)).max(axis=2) > 8).sum()) >= min_pixels


# ---------------------------------------------------------------------------
# OBJ + MTL with a texture


@pytest.fixture
def textured_obj(tmp_path):
    mat = SimpleMaterial(image=PIL_Image.fromarray(_quadrant_image()), diffuse=(230, 230, 230, 255),
                         ambient=(77, 77, 77, 255), specular=(128, 128, 128, 255), glossiness=20.0)
    tm = trimesh.Trimesh(QUAD_POS, QUAD_TRIS, visual=TextureVisuals(uv=QUAD_UV, material=mat), process=False)
    path = tmp_path / "quad.obj"
    tm.export(path)
    assert (tmp_path / "material.mtl").exists() and (tmp_path / "material_0.png").exists()
    return path


def _hand_textured_quad(image):
    material = raster.Material(diffuse=(230 / 255,) * 3, ambient=(77 / 255,) * 3, specular=(128 / 255,) * 3,
                               shininess=20.0)
    mesh = raster.Mesh(QUAD_POS, QUAD_TRIS, normals=np.tile([0.0, 0.0, 1.0], (4, 1)), material=material,
                       uvs=QUAD_UV, texture=raster.Texture(image))
    return raster.Scene([mesh], lights=_default_lights())


def test_obj_mtl_texture_matches_the_hand_scene(textured_obj):
    cam = _camera(eye=(0.0, 0.0, 3.0))
    got = raster.render(textured_obj, cam, W, H)
    _assert_same(got, raster.render(_hand_textured_quad(_quadrant_image()), cam, W, H), what="obj")
    # Controls: the texture flipped in v (or in u) gives another picture.
    assert _differs(got, raster.render(_hand_textured_quad(_quadrant_image()[::-1]), cam, W, H))
    assert _differs(got, raster.render(_hand_textured_quad(_quadrant_image()[:, ::-1]), cam, W, H))


def test_obj_texture_is_upright(textured_obj):
    # Looking straight at the quad, the image's top-left quadrant is at the picture's top left.
    f = raster.render(textured_obj, _camera(eye=(0.0, 0.0, 3.0)), W, H)
    c = f.color[..., :3].astype(int)
    top, bottom, left, right = H // 2 - 8, H // 2 + 8, W // 2 - 8, W // 2 + 8
    r, g, b = c[top, left], c[top, right], c[bottom, left]
    assert r[0] > 100 and r[1] < 30 and r[2] < 30, r
    assert g[1] > 100 and g[0] < 30 and g[2] < 30, g
    assert b[2] > 100 and b[0] < 30 and b[1] < 30, b
    assert (c[bottom, right] > 100).all()


def test_a_model_pickles(textured_obj):
    import pickle

    model = raster.load(textured_obj)
    again = pickle.loads(pickle.dumps(model))
    cam = _camera(eye=(0.0, 0.0, 3.0))
    _assert_same(raster.render(again, cam, W, H), raster.render(model, cam, W, H), what="pickled")
    assert again.file_camera is None and not again.file_lights and len(again) == 1


def test_obj_material_is_mapped():
    model = raster.load(trimesh.Trimesh(QUAD_POS, QUAD_TRIS, visual=TextureVisuals(
        uv=QUAD_UV, material=SimpleMaterial(diffuse=(255, 0, 0, 255), ambient=(0, 51, 0, 255),
                                            specular=(0, 0, 255, 255), glossiness=500.0)), process=False))
    m = model.meshes[0].material
    assert m.diffuse == (1.0, 0.0, 0.0, 1.0) and m.ambient == (0.0, 0.2, 0.0, 1.0)
    assert m.specular == (0.0, 0.0, 1.0, 1.0) and m.shininess == 128.0  # Ns 500 clamped to GL's range
    assert model.meshes[0].texture is None  # no image: no texture


@pytest.mark.parametrize("mode", ["P", "I;16", "LA"])
def test_texture_image_modes(mode):
    rgb = _quadrant_image()
    if mode == "P":
        image, want = PIL_Image.fromarray(rgb).convert("P"), np.concatenate([rgb, np.full((8, 8, 1), 255, np.uint8)], axis=2)
    elif mode == "I;16":
        grey = (np.arange(64).reshape(8, 8) * 1000).astype(np.uint16)
        image, want = PIL_Image.fromarray(grey), grey
    else:
        la = np.stack([rgb[..., 0], rgb[..., 2]], axis=2)
        image, want = PIL_Image.fromarray(la, mode="LA"), la
    assert image.mode == mode
    tm = trimesh.Trimesh(QUAD_POS, QUAD_TRIS, visual=TextureVisuals(uv=QUAD_UV, material=SimpleMaterial(image=image)),
                         process=False)
    texture = raster.Mesh.from_trimesh(tm).texture
    assert (texture.level(0) == raster.Texture(want).level(0)).all()


# ---------------------------------------------------------------------------
# GLB with a scene graph


def _rot(deg, axis):
    return trimesh.transformations.rotation_matrix(np.radians(deg), axis)


def _tr(v):
    return trimesh.transformations.translation_matrix(v)


PARENT = _tr([0.6, -0.2, 0.0]) @ _rot(30, [0, 1, 0])
CHILD = _rot(-40, [0, 0, 1]) @ _tr([0.0, 0.9, 0.1]) @ np.diag([0.5, 0.5, 0.5, 1.0])
GRANDCHILD = _tr([-1.6, 0.0, 0.3]) @ _rot(25, [1, 0, 0])

BOX_COLORS = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255],
                       [0, 255, 255, 255], [255, 0, 255, 255], [255, 255, 255, 255], [40, 40, 40, 255]], np.uint8)
BASE, METAL, ROUGH = (51, 153, 204, 255), 0.25, 0.6


def _graph_parts():
    box = trimesh.creation.box(extents=(0.8, 0.6, 0.7))
    box.visual.vertex_colors = BOX_COLORS
    ball = trimesh.creation.icosphere(2, 0.6)
    ball.visual = TextureVisuals(material=PBRMaterial(baseColorFactor=BASE, metallicFactor=METAL,
                                                      roughnessFactor=ROUGH))
    quad = trimesh.Trimesh(QUAD_POS * 0.5, QUAD_TRIS, process=False, visual=TextureVisuals(
        uv=QUAD_UV, material=PBRMaterial(baseColorTexture=PIL_Image.fromarray(_quadrant_image()),
                                         metallicFactor=0.0, roughnessFactor=1.0)))
    return box, ball, quad


@pytest.fixture
def graph_glb(tmp_path):
    box, ball, quad = _graph_parts()
    scene = trimesh.Scene()
    scene.add_geometry(box, node_name="parent", geom_name="box", transform=PARENT)
    scene.add_geometry(ball, node_name="child", geom_name="ball", parent_node_name="parent", transform=CHILD)
    scene.add_geometry(quad, node_name="grandchild", geom_name="quad", parent_node_name="child",
                       transform=GRANDCHILD)
    path = tmp_path / "graph.glb"
    scene.export(path)
    return path


def _f32(a):
    return np.asarray(a, np.float32).astype(np.float64)  # glTF stores float32 attributes


def _hand_graph(child_world=None):
    """The GLB's scene by hand: world transforms composed parent first, PBR mapped as documented."""
    box, ball, quad = _graph_parts()
    child_world = PARENT @ CHILD if child_world is None else child_world
    b = np.array(BASE[:3]) / 255.0
    diffuse = b * (1 - METAL)
    specular = 0.04 * (1 - METAL) + b * METAL
    ball_material = raster.Material(diffuse=diffuse, ambient=np.clip(diffuse + specular, 0, 1), specular=specular,
                                    shininess=2 / ROUGH**4 - 2)
    # Metallic 0, roughness 1, white base: diffuse 1, specular 0.04, shininess 0.
    quad_material = raster.Material(diffuse=(1, 1, 1), ambient=(1, 1, 1), specular=(0.04, 0.04, 0.04), shininess=0)
    meshes = [
        raster.Mesh(_f32(box.vertices), box.faces, colors=BOX_COLORS, normals=_f32(box.vertex_normals),
                    transform=PARENT),
        raster.Mesh(_f32(ball.vertices), ball.faces, normals=_f32(ball.vertex_normals), material=ball_material,
                    transform=child_world),
        raster.Mesh(_f32(quad.vertices), quad.faces, normals=_f32(quad.vertex_normals), material=quad_material,
                    uvs=QUAD_UV, texture=raster.Texture(_quadrant_image()), transform=child_world @ GRANDCHILD),
    ]
    return raster.Scene(meshes, lights=_default_lights())


def test_glb_scene_graph_matches_the_hand_scene(graph_glb):
    model = raster.load(graph_glb)
    assert len(model) == 3 and not model.file_lights and model.file_camera is None
    cam = _camera(eye=(0.5, 1.0, 4.5), at=(0.0, 0.3, 0.0))
    got = raster.render(model, cam, W, H)
    assert (got.color[..., 3] > 0).sum() > 0.15 * W * H
    _assert_same(got, raster.render(_hand_graph(), cam, W, H), what="glb")
    # Control: the nested transforms composed in the wrong order put the children elsewhere.
    assert _differs(got, raster.render(_hand_graph(child_world=CHILD @ PARENT), cam, W, H))


def test_glb_without_camera_is_framed(graph_glb):
    model = raster.load(graph_glb)
    want = raster.render(_hand_graph(), raster.Camera.framing(_hand_graph().bounds(), aspect=ASPECT), W, H)
    _assert_same(raster.render(graph_glb, width=W, height=H), want, what="framed")


CAMERA_POSE = _tr([2.0, 1.0, 2.0]) @ _rot(20, [0, 1, 0])  # world_from_camera, looking down its -z


@pytest.fixture
def camera_glb(tmp_path):
    """A GLB with a camera node and two balls: one 5 units down the camera's -z, one out of its view."""
    ball = trimesh.creation.icosphere(2, 0.3)
    scene = trimesh.Scene()
    scene.add_geometry(ball, node_name="ball", transform=_tr((CAMERA_POSE @ [0.0, 0.0, -5.0, 1.0])[:3]))
    scene.add_geometry(ball.copy(), node_name="ball2", transform=_tr([-4.0, 0.0, 0.0]))
    scene.camera = trimesh.scene.Camera(fov=(50.0 * ASPECT, 50.0), z_near=0.25)
    scene.camera_transform = CAMERA_POSE
    path = tmp_path / "camera.glb"
    scene.export(path)
    return path


def test_glb_camera_is_used(camera_glb):
    path, world_from_camera = camera_glb, CAMERA_POSE
    model = raster.load(path)
    assert model.file_camera is not None
    cam = model.camera(ASPECT)
    np.testing.assert_allclose(cam.view, np.linalg.inv(world_from_camera), atol=1e-12)
    p = cam.projection
    assert p[1, 1] == pytest.approx(1 / np.tan(np.radians(25.0)), rel=1e-6)
    assert p[0, 0] == pytest.approx(p[1, 1] / ASPECT, rel=1e-9)
    assert p[2, 3] / (p[2, 2] - 1) == pytest.approx(0.25, rel=1e-9)  # GL's near from the matrix
    f = raster.render(path, width=W, height=H)
    drawn = np.argwhere(f.color[..., 3] > 0)
    assert len(drawn) > 50
    np.testing.assert_allclose(drawn.mean(axis=0), [(H - 1) / 2, (W - 1) / 2], atol=1.0)  # centred
    # The same view with a far plane far behind: nothing the automatic far plane cut off.
    far = raster.Camera(cam.view, raster.perspective(50.0, ASPECT, 0.25, 1000.0))
    ref = raster.render(model, far, W, H)
    assert ((f.color[..., 3] > 0) == (ref.color[..., 3] > 0)).all()


def test_glb_vertex_colours_multiply_the_base_colour(tmp_path):
    ball = trimesh.creation.icosphere(2, 0.8)
    base = (255, 128, 64, 255)
    ball.visual = TextureVisuals(material=PBRMaterial(baseColorFactor=base, metallicFactor=0.0, roughnessFactor=1.0))
    color_0 = np.concatenate([np.round((ball.vertices / 0.8 + 1) * 127.5), np.full((len(ball.vertices), 1), 255)],
                             axis=1).astype(np.uint8)
    ball.visual.vertex_attributes["color"] = color_0
    path = tmp_path / "colours.glb"
    trimesh.Scene(ball).export(path)
    cam = _camera()
    got = raster.render(path, cam, W, H)
    product = color_0 / 255.0 * np.array(base) / 255.0
    material = raster.Material(specular=(0.04,) * 3, shininess=0)  # ambient and diffuse: the colours
    hand = raster.Mesh(_f32(ball.vertices), ball.faces, colors=product, normals=_f32(ball.vertex_normals),
                       material=material)
    _assert_same(got, raster.render(raster.Scene([hand], lights=_default_lights()), cam, W, H), what="COLOR_0")
    alone = raster.Mesh(_f32(ball.vertices), ball.faces, colors=color_0, normals=_f32(ball.vertex_normals),
                        material=material)
    assert _differs(got, raster.render(raster.Scene([alone], lights=_default_lights()), cam, W, H))


def test_merged_primitives_keep_their_materials(tmp_path):
    # Two primitives of one glTF mesh, red and blue; trimesh's merge_primitives gives one mesh with a
    # MultiMaterial and face_materials, which becomes one Mesh per material.
    left = trimesh.Trimesh(QUAD_POS * [0.5, 1, 1] - [0.5, 0, 0], QUAD_TRIS, process=False)
    right = trimesh.Trimesh(QUAD_POS * [0.5, 1, 1] + [0.5, 0, 0], QUAD_TRIS, process=False)
    red, blue = (PBRMaterial(baseColorFactor=c, metallicFactor=0.0) for c in ((255, 0, 0, 255), (0, 0, 255, 255)))
    left.visual, right.visual = TextureVisuals(material=red), TextureVisuals(material=blue)
    for name, data in trimesh.exchange.gltf.export_gltf(trimesh.Scene([left, right])).items():
        (tmp_path / name).write_bytes(data)
    tree = json.loads((tmp_path / "model.gltf").read_text())
    tree["meshes"] = [{"primitives": [m["primitives"][0] for m in tree["meshes"]]}]
    tree["nodes"] = [{"mesh": 0}]
    tree["scenes"] = [{"nodes": [0]}]
    (tmp_path / "model.gltf").write_text(json.dumps(tree))
    merged = trimesh.load(tmp_path / "model.gltf", merge_primitives=True)
    (geom,) = merged.geometry.values()
    assert len(geom.visual.material.materials) == 2  # what the split is for
    model = raster.load(merged)
    assert sorted(m.material.diffuse[:3] for m in model) == [(0.0, 0.0, 1.0), (1.0, 0.0, 0.0)]
    f = raster.render(model, _camera(eye=(0.0, 0.0, 3.0)), W, H)
    assert f.color[H // 2, W // 4, 0] > 100 and f.color[H // 2, W // 4, 2] < 30
    assert f.color[H // 2, 3 * W // 4, 2] > 100 and f.color[H // 2, 3 * W // 4, 0] < 30
    with pytest.raises(ValueError, match="2 materials"):
        raster.Mesh.from_trimesh(geom)


# ---------------------------------------------------------------------------
# glTF punctual lights


def _gltf_with_lights(tmp_path, lights, nodes):
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    scene = trimesh.Scene()
    scene.add_geometry(box, node_name="box", geom_name="box")
    files = trimesh.exchange.gltf.export_gltf(scene)
    tree = json.loads(files["model.gltf"])
    tree["extensionsUsed"] = ["KHR_lights_punctual"]
    tree["extensions"] = {"KHR_lights_punctual": {"lights": lights}}
    first = len(tree["nodes"])
    for node in nodes:
        node = dict(node)
        if "children" in node:
            node["children"] = [first + c for c in node["children"]]
        tree["nodes"].append(node)
    tree["scenes"][0]["nodes"] += [first + i for i, n in enumerate(nodes) if n.get("root", True)]
    for node in tree["nodes"]:
        node.pop("root", None)
    files["model.gltf"] = json.dumps(tree).encode()
    for name, data in files.items():
        (tmp_path / name).write_bytes(data)
    return tmp_path / "model.gltf", box


def test_gltf_punctual_lights(tmp_path):
    half = np.sin(np.radians(-30.0) / 2), np.cos(np.radians(-30.0) / 2)  # -30 degrees about x
    path, box = _gltf_with_lights(tmp_path, [
        {"type": "directional", "color": [1.0, 0.9, 0.8], "intensity": 0.7},
        {"type": "point", "color": [0.2, 0.4, 1.0], "intensity": 6.0},
    ], [
        {"name": "pivot", "rotation": [half[0], 0, 0, half[1]], "children": [1]},
        {"name": "sun", "extensions": {"KHR_lights_punctual": {"light": 0}}, "root": False},
        {"name": "lamp", "translation": [1.5, 0.5, 2.0], "extensions": {"KHR_lights_punctual": {"light": 1}}},
    ])
    model = raster.load(path)
    assert model.file_lights and len(model.lights) == 2
    # The sun shines down its node's -z, turned -30 degrees about x: towards (0, -sin 30, -cos 30).
    sun = raster.Light(position=(0.0, np.sin(np.radians(30)), np.cos(np.radians(30)), 0.0),
                       diffuse=(0.7, 0.63, 0.56), specular=(0.7, 0.63, 0.56))
    lamp = raster.Light(position=(1.5, 0.5, 2.0, 1.0), diffuse=(1.2, 2.4, 6.0), specular=(1.2, 2.4, 6.0),
                        attenuation=(0.0, 0.0, 1.0))
    cam = _camera(eye=(1.5, 1.8, 3.0))
    got = raster.render(model, cam, W, H)
    hand = raster.Mesh(box.vertices, box.faces, normals=box.vertex_normals)
    in_file_order = [sun if light.position[3] == 0 else lamp for light in model.lights]
    _assert_same(got, raster.render(raster.Scene([hand], lights=in_file_order), cam, W, H), what="lights")
    # Controls: the sun not turned by its parent node, and the default lights instead of the file's.
    unturned = raster.Light(position=(0.0, 0.0, 1.0, 0.0), diffuse=sun.diffuse, specular=sun.specular)
    assert _differs(got, raster.render(raster.Scene([hand], lights=[unturned, lamp]), cam, W, H))
    assert _differs(got, raster.render(raster.Scene([hand], lights=_default_lights()), cam, W, H))


def test_gltf_spot_light_and_bad_index(tmp_path):
    path, _ = _gltf_with_lights(tmp_path, [{"type": "spot", "spot": {"outerConeAngle": 0.5}}],
                                [{"name": "spot", "translation": [0, 0, 3],
                                  "extensions": {"KHR_lights_punctual": {"light": 0}}}])
    (light,) = raster.load(path).lights
    assert light.spot_cutoff == pytest.approx(np.degrees(0.5)) and light.spot_direction == (0.0, 0.0, -1.0)
    assert light.position == (0.0, 0.0, 3.0, 1.0) and light.attenuation == (0.0, 0.0, 1.0)
    bad, _ = _gltf_with_lights(tmp_path, [{"type": "point"}],
                               [{"name": "lamp", "extensions": {"KHR_lights_punctual": {"light": 3}}}])
    with pytest.raises(ValueError, match="light 3"):
        raster.load(bad)
    malformed, _ = _gltf_with_lights(tmp_path, ["not a light"], [])
    with pytest.raises(ValueError, match="list of objects"):
        raster.load(malformed)
    unknown, _ = _gltf_with_lights(tmp_path, [{"type": "area"}],
                                   [{"name": "lamp", "extensions": {"KHR_lights_punctual": {"light": 0}}}])
    with pytest.raises(ValueError, match="'area'"):
        raster.load(unknown)
    for spec in ({"type": "point", "color": "red"}, {"type": "point", "intensity": -1}):
        odd, _ = _gltf_with_lights(tmp_path, [spec],
                                   [{"name": "lamp", "extensions": {"KHR_lights_punctual": {"light": 0}}}])
        with pytest.raises(ValueError, match="glTF light color"):
            raster.load(odd)


# ---------------------------------------------------------------------------
# PLY with vertex and face colours, STL


def test_ply_vertex_colours_match_the_hand_scene(tmp_path):
    ball = trimesh.creation.icosphere(2, 1.0)
    colors = np.concatenate([np.round((ball.vertices + 1) * 127.5), np.full((len(ball.vertices), 1), 255)],
                            axis=1).astype(np.uint8)
    ball.visual.vertex_colors = colors
    path = tmp_path / "ball.ply"
    ball.export(path)
    cam = _camera()
    got = raster.render(path, cam, W, H)
    hand = raster.Mesh(ball.vertices, ball.faces, colors=colors, normals=ball.vertex_normals)
    _assert_same(got, raster.render(raster.Scene([hand], lights=_default_lights()), cam, W, H), what="ply")
    swapped = raster.Mesh(ball.vertices, ball.faces, colors=colors[:, [2, 1, 0, 3]], normals=ball.vertex_normals)
    assert _differs(got, raster.render(raster.Scene([swapped], lights=_default_lights()), cam, W, H))


def test_ply_face_colours_stay_per_face(tmp_path):
    box = trimesh.creation.box(extents=(1.2, 1.0, 0.8))
    face_colors = np.repeat(np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255],
                                      [255, 255, 0, 255], [0, 255, 255, 255], [255, 0, 255, 255]], np.uint8),
                            2, axis=0)
    box.visual.face_colors = face_colors
    path = tmp_path / "box.ply"
    box.export(path)
    cam = _camera(eye=(1.8, 1.5, 2.5))
    got = raster.render(path, cam, W, H, shading="flat")
    corner = box.faces.reshape(-1)
    hand = raster.Mesh(box.vertices[corner], np.arange(len(corner)).reshape(-1, 3),
                       colors=np.repeat(face_colors, 3, axis=0), normals=box.vertex_normals[corner])
    _assert_same(got, raster.render(raster.Scene([hand], lights=_default_lights()), cam, W, H, shading="flat"),
                 what="face colours")
    # Averaged to the vertices (as trimesh's vertex_colors of a face-coloured mesh are) they would blend.
    total, count = np.zeros((len(box.vertices), 4)), np.zeros(len(box.vertices))
    np.add.at(total, box.faces.reshape(-1), np.repeat(face_colors / 255.0, 3, axis=0))
    np.add.at(count, box.faces.reshape(-1), 1)
    blended = raster.Mesh(box.vertices, box.faces, colors=total / count[:, None], normals=box.vertex_normals)
    assert _differs(got, raster.render(raster.Scene([blended], lights=_default_lights()), cam, W, H, shading="flat"))


def test_stl_matches_the_hand_scene(tmp_path):
    # STL keeps float32 triangle corners only; trimesh merges them again and recomputes normals.
    ring = trimesh.creation.torus(1.0, 0.35, 24, 12)
    path = tmp_path / "torus.stl"
    ring.export(path)
    cam = _camera(eye=(0.3, 2.2, 2.8))
    got = raster.render(path, cam, W, H)
    hand = raster.Mesh(_f32(ring.vertices), ring.faces, normals=ring.vertex_normals)  # the default Material
    _assert_same(got, raster.render(raster.Scene([hand], lights=_default_lights()), cam, W, H), what="stl")
    red = raster.Mesh(_f32(ring.vertices), ring.faces, normals=ring.vertex_normals,
                      material=raster.Material(diffuse=(0.8, 0.2, 0.2)))
    assert _differs(got, raster.render(raster.Scene([red], lights=_default_lights()), cam, W, H))


# ---------------------------------------------------------------------------
# trimesh objects, the CLI, bad inputs


def test_trimesh_objects_render_directly():
    ball = trimesh.creation.icosphere(1, 0.5)
    ball.visual.vertex_colors = [0, 200, 0, 255]
    scene = trimesh.Scene(ball)
    cam = _camera()
    a = raster.render(ball, cam, W, H)
    _assert_same(a, raster.render(scene, cam, W, H), what="scene")
    mesh = raster.Mesh.from_trimesh(ball)
    assert mesh.colors is not None and (mesh.colors[:, 1] == np.float32(200 / 255)).all()
    _assert_same(a, raster.render(raster.Scene([mesh], lights=_default_lights()), cam, W, H), what="from_trimesh")
    assert isinstance(raster.load(ball), raster.Scene) and list(raster.load(ball))[0].indices.shape == (80, 3)


def test_cli_renders_a_glb_with_its_camera(tmp_path, camera_glb):
    import imageio.v3 as iio
    from raster.cli import main

    out = tmp_path / "out.png"
    assert main(["render", str(camera_glb), "-o", str(out), "--size", f"{W}x{H}"]) == 0
    model = raster.load(camera_glb)
    want = raster.render(model, model.camera(ASPECT), W, H, background=(0.12, 0.12, 0.14, 1.0))
    assert (iio.imread(out) == want.color).all()
    framed = raster.render(model, raster.Camera.framing(model.bounds(), ASPECT), W, H, background=(0.12, 0.12, 0.14))
    assert _differs(want, framed)
    assert main(["render", str(tmp_path / "missing.glb"), "-o", str(out)]) == 2


def test_bad_inputs(tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        raster.load(tmp_path / "missing.obj")
    with pytest.raises(ValueError, match="not a file"):
        raster.render(tmp_path, width=8, height=8)
    unknown = tmp_path / "model.xyzq"
    unknown.write_text("1 2 3\n")
    with pytest.raises(ValueError, match="format 'xyzq'"):
        raster.load(unknown)
    corrupt = tmp_path / "corrupt.glb"
    corrupt.write_bytes(b"glTF not really")
    with pytest.raises(ValueError, match="could not be read"):
        raster.load(corrupt)
    empty = tmp_path / "empty.obj"
    empty.write_text("# nothing here\n")
    with pytest.raises(ValueError, match="no triangles"):
        raster.load(empty)
    points = tmp_path / "points.ply"
    trimesh.PointCloud(np.random.default_rng(0).random((5, 3))).export(points)
    with pytest.raises(ValueError, match="no triangle mesh"):
        raster.load(points)
    with pytest.raises(ValueError, match="no triangles"):
        raster.render(trimesh.Scene(), width=8, height=8)
    broken = trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [np.nan, 1, 0]], [[0, 1, 2]], process=False)
    with pytest.raises(ValueError, match="node 'lid'.*positions row 2 is not finite"):
        raster.load(trimesh.Scene({"lid": broken}))
    for aspect in (0, -1.0, float("nan"), "wide"):
        with pytest.raises(ValueError, match="aspect"):
            raster.load(trimesh.creation.box()).camera(aspect)
    with pytest.raises(TypeError, match="model must be"):
        models.load_model(42)
    with pytest.raises(TypeError, match="scene must be"):
        raster.render({"mesh": 1}, width=8, height=8)
