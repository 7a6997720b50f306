"""The scene API: validation, orientation, depth, culling, shading, sizes."""

import numpy as np
import pytest

import raster
from raster import shapes


def _quad(z=0.0, color=(1, 0, 0, 1), size=1.0):
    p = np.array([[-size, -size, z], [size, -size, z], [size, size, z], [-size, size, z]])
    return raster.Mesh(p, [[0, 1, 2], [0, 2, 3]], colors=np.tile(color, (4, 1)))


def _ortho_camera():
    return raster.Camera(np.eye(4), raster.ortho(-1, 1, -1, 1, -1, 1))


def test_top_down_orientation():
    # A triangle in the upper half of the view appears in the upper rows of the image.
    m = raster.Mesh([[-1, 0.2, 0], [1, 0.2, 0], [0, 1, 0]], [[0, 1, 2]], colors=np.ones((3, 4)))
    f = raster.render(m, _ortho_camera(), 16, 16)
    assert f.color.shape == (16, 16, 4) and f.color.dtype == np.uint8
    assert f.depth.shape == (16, 16) and f.depth.dtype == np.float32
    assert f.color[:8, :, 0].sum() > 0 and f.color[8:, :, 0].sum() == 0


def test_depth_test_keeps_nearest_whatever_the_order():
    # The eye looks down -z: z = 0.5 is nearer than z = -0.5 (window depths 0.25 and 0.75).
    near = _quad(0.5, (0, 1, 0, 1))
    far = _quad(-0.5, (1, 0, 0, 1))
    for order in ([near, far], [far, near]):
        f = raster.render(order, _ortho_camera(), 8, 8)
        assert (f.color[..., 1] == 255).all() and (f.color[..., 0] == 0).all()
        np.testing.assert_allclose(f.depth, 0.25, atol=1e-6)


def test_depth_funcs():
    near, far = _quad(0.5, (0, 1, 0, 1)), _quad(-0.5, (1, 0, 0, 1))
    f = raster.render([near, far], _ortho_camera(), 4, 4, depth_func="greater", background=(0, 0, 0, 1))
    # With GREATER against a cleared depth of 1, nothing passes.
    assert f.color[..., :3].sum() == 0
    f = raster.render([near, far], _ortho_camera(), 4, 4, depth_func="always")
    assert (f.color[..., 0] == 255).all()  # the last drawn wins
    f = raster.render([near, far], _ortho_camera(), 4, 4, depth_test=False)
    assert (f.color[..., 0] == 255).all()


def test_culling_and_front_face():
    cw = raster.Mesh([[-1, -1, 0], [0, 1, 0], [1, -1, 0]], [[0, 1, 2]], colors=np.ones((3, 4)))
    cam = _ortho_camera()
    assert raster.render(cw, cam, 8, 8, cull="back").color[..., 0].sum() == 0
    assert raster.render(cw, cam, 8, 8, cull="front").color[..., 0].sum() > 0
    assert raster.render(cw, cam, 8, 8, cull="back", front_face="cw").color[..., 0].sum() > 0
    assert raster.render(cw, cam, 8, 8, cull="front_and_back").color[..., 0].sum() == 0


def test_flat_takes_last_vertex_and_smooth_interpolates():
    colors = [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]]
    m = raster.Mesh([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], [[0, 1, 2]], colors=colors)
    flat = raster.render(m, _ortho_camera(), 16, 16, shading="flat")
    inside = flat.color[..., 3] > 0
    drawn = flat.color[..., 2] > 0
    assert drawn.sum() > 50
    assert (flat.color[drawn][:, :3] == [0, 0, 255]).all()
    smooth = raster.render(m, _ortho_camera(), 16, 16, shading="smooth")
    assert len(np.unique(smooth.color[inside & drawn][:, 0])) > 5


def test_perspective_correct_interpolation():
    # A quad receding in depth, left half red and right half green by vertex colour: the colour
    # boundary must follow the projected midpoint, not the screen-space midpoint.
    p = np.array([[-1, -1, -1], [1, -1, -1], [1, -1, -5], [-1, -1, -5]], float)
    c = np.array([[1, 0, 0, 1], [1, 0, 0, 1], [0, 1, 0, 1], [0, 1, 0, 1]], float)
    m = raster.Mesh(p, [[0, 1, 2], [0, 2, 3]], colors=c)
    cam = raster.Camera(np.eye(4), raster.frustum(-0.5, 0.5, -0.5, 0.5, 0.5, 10))
    f = raster.render(m, cam, 64, 64, background=(0, 0, 0, 0))
    col = f.color[:, 32]
    rows = np.flatnonzero(col[:, 3])
    red = col[rows, 0].astype(float)
    # Red equals green at the world midpoint z = -3 (y = -1), which projects to
    # y_ndc = (near * y / -z) / top = (0.5 * -1 / 3) / 0.5 = -1/3; affine interpolation would put it lower.
    cross = rows[np.argmin(abs(red - col[rows, 1]))]
    y_ndc = -1 / 3
    expected_row = (1 - (y_ndc + 1) / 2) * 64
    assert abs(cross - expected_row) <= 1.5


@pytest.mark.parametrize("size", [(1, 1), (1, 7), (7, 1), (65, 129)])
def test_odd_sizes(size):
    w, h = size
    f = raster.render(_quad(size=2.0), _ortho_camera(), w, h)
    assert f.color.shape == (h, w, 4)
    assert (f.color[..., 0] == 255).all()


def test_large_size():
    f = raster.render(_quad(size=0.5), _ortho_camera(), 8192, 8192)
    assert f.color.shape == (8192, 8192, 4)
    assert (f.color[4096, 4096, :3] == [255, 0, 0]).all() and f.color[0, 0, 0] == 0
    # A quarter of the width on each side: 4096 x 4096 pixels exactly.
    assert int((f.color[..., 0] == 255).sum()) == 4096 * 4096


@pytest.mark.parametrize("kwargs, err, words", [
    (dict(positions=[[0, 0, np.nan]], indices=[[0, 0, 0]]), ValueError, "positions row 0"),
    (dict(positions=[[0, 0]], indices=[[0, 0, 0]]), ValueError, "positions must have shape"),
    (dict(positions=[[0, 0, 0]] * 3, indices=[[0, 1, 2], [0, 1, 3]]), ValueError, "indices row 1"),
    (dict(positions=[[0, 0, 0]] * 3, indices=[[0, 1, -1]]), ValueError, "indices row 0"),
    (dict(positions=[[0, 0, 0]] * 3, indices=[[0.0, 1.0, 2.0]]), TypeError, "indices must be integers"),
    (dict(positions=[["a", "b", "c"]], indices=[[0, 0, 0]]), TypeError, "positions must be numeric"),
    (dict(positions=[[0, 0, 0]] * 3, indices=[[0, 1, 2]], colors=[[1, 1, 1]] * 2), ValueError, "colors must have one row"),
    (dict(positions=[[0, 0, 0]] * 3, indices=[[0, 1, 2]], colors=[[1, 1, np.inf]] * 3), ValueError, "colors row 0"),
    (dict(positions=[[0, 0, 0]] * 3, indices=[[0, 1, 2]], transform=np.eye(3)), ValueError, "transform"),
])
def test_mesh_validation(kwargs, err, words):
    with pytest.raises(err, match=words):
        raster.Mesh(**kwargs)


@pytest.mark.parametrize("w, h, err", [(0, 4, ValueError), (4, -1, ValueError), (4.5, 4, TypeError),
                                        (20000, 4, ValueError)])
def test_render_size_validation(w, h, err):
    with pytest.raises(err, match="width|height"):
        raster.render(_quad(), _ortho_camera(), w, h)


def test_render_option_validation():
    with pytest.raises(ValueError, match="depth_func"):
        raster.render(_quad(), _ortho_camera(), 4, 4, depth_func="lesser")
    with pytest.raises(ValueError, match="cull"):
        raster.render(_quad(), _ortho_camera(), 4, 4, cull="sideways")
    with pytest.raises(TypeError, match="camera"):
        raster.render(_quad(), np.eye(4), 4, 4)
    with pytest.raises(TypeError, match="scene"):
        raster.render(42, _ortho_camera(), 4, 4)


def test_from_trimesh_and_load(tmp_path):
    import trimesh

    tm = trimesh.creation.box(extents=(1, 1, 1))
    tm.visual.vertex_colors = np.tile([0, 255, 0, 255], (len(tm.vertices), 1)).astype(np.uint8)
    mesh = raster.Mesh.from_trimesh(tm)
    assert len(mesh.indices) == 12 and mesh.colors is not None
    path = tmp_path / "box.ply"
    tm.export(path)
    meshes = raster.load(path)
    cam = raster.Camera.framing(raster.Scene(meshes).bounds())
    f = raster.render(raster.Scene(meshes), cam, 32, 32, cull="back")  # the meshes alone: unlit
    assert f.color[16, 16, 1] == 255 and f.color[16, 16, 0] == 0


def test_cli_demo(tmp_path):
    from raster.cli import main
    import imageio.v3 as iio

    out = tmp_path / "demo.png"
    assert main(["demo", "-o", str(out), "--size", "96x64"]) == 0
    img = iio.imread(out)
    assert img.shape == (64, 96, 4) and len(np.unique(img.reshape(-1, 4), axis=0)) > 50


def test_cli_render_model(tmp_path):
    import trimesh
    from raster.cli import main

    path = tmp_path / "torus.stl"
    p, t, _ = shapes.torus(1.0, 0.3, 24, 12)
    trimesh.Trimesh(p, t).export(path)
    out = tmp_path / "out.png"
    assert main(["render", str(path), "-o", str(out), "--size", "64x48"]) == 0
    assert main(["render", str(tmp_path / "missing.obj"), "-o", str(out)]) == 2


def _lit_sphere(shading, light, material, size=64, **kw):
    pos, tris, normals = shapes.sphere(1.0, 64, 32)
    mesh = raster.Mesh(pos, tris, normals=normals, material=material)
    cam = raster.Camera(raster.look_at((0, 0, 4), (0, 0, 0), (0, 1, 0)), raster.perspective(35, 1, 1, 10))
    return raster.render(raster.Scene(mesh, lights=[light], ambient=(0, 0, 0, 1)), cam, size, size,
                         shading=shading, **kw)


@pytest.mark.parametrize("shading", ["smooth", "phong"])
def test_lit_sphere_is_brightest_facing_the_light(shading):
    # A directional light from +x: the lit half is the right half of the image, brightest at the right rim
    # (diffuse only: the normal meets the light at the sphere's +x point, seen edge-on).
    light = raster.Light(position=(1, 0, 1, 0))
    f = _lit_sphere(shading, light, raster.Material(diffuse=(1, 1, 1), ambient=(0, 0, 0)))
    red = f.color[..., 0].astype(float)
    cy, cx = np.unravel_index(np.argmax(red), red.shape)
    # The normal (1, 0, 1)/sqrt(2) points at the light; it projects right of centre, on the middle row.
    assert abs(cy - 31.5) <= 2 and cx > 40
    assert red[:, :20].max() < red.max() / 2


def test_light_in_eye_space_follows_the_camera():
    light_eye = raster.Light(position=(0, 0, 1, 0), space="eye")
    mat = raster.Material(diffuse=(1, 1, 1), ambient=(0, 0, 0))
    f = _lit_sphere("smooth", light_eye, mat)
    red = f.color[..., 0].astype(float)
    cy, cx = np.unravel_index(np.argmax(red), red.shape)
    assert abs(cy - 31.5) <= 2 and abs(cx - 31.5) <= 2


def test_phong_catches_a_highlight_gouraud_misses():
    # A coarse sphere with a tight highlight between vertices: Phong shows it, Gouraud smears it.
    pos, tris, normals = shapes.sphere(1.0, 8, 4)
    mat = raster.Material(diffuse=(0, 0, 0), ambient=(0, 0, 0), specular=(1, 1, 1), shininess=100)
    mesh = raster.Mesh(pos, tris, normals=normals, material=mat, transform=raster.rotate(22.5, 0, 1, 0))
    cam = raster.Camera(raster.look_at((0, 0, 4), (0, 0, 0), (0, 1, 0)), raster.perspective(35, 1, 1, 10))
    scene = raster.Scene(mesh, lights=[raster.Light(position=(0, 0, 1, 0))], ambient=(0, 0, 0, 1))
    phong = raster.render(scene, cam, 64, 64, shading="phong").color[..., 0]
    gouraud = raster.render(scene, cam, 64, 64, shading="smooth").color[..., 0]
    assert phong.max() >= 240 and gouraud.max() < phong.max() - 40, (phong.max(), gouraud.max())


def test_lighting_validation():
    with pytest.raises(ValueError, match="shininess"):
        raster.Material(shininess=200)
    with pytest.raises(ValueError, match="spot_cutoff"):
        raster.Light(spot_cutoff=120)
    with pytest.raises(ValueError, match="attenuation"):
        raster.Light(attenuation=(0, 0, 0))
    with pytest.raises(ValueError, match="normals"):
        raster.Mesh([[0, 0, 0]] * 3, [[0, 1, 2]], normals=[[0, 0, 1]] * 2)
    with pytest.raises(TypeError, match="lights"):
        raster.Scene([], lights=["sun"])
    with pytest.raises(ValueError, match="shading"):
        raster.render([], raster.Camera(), 4, 4, shading="toon")


def test_faceted_mesh_has_face_normals():
    pos, tris, normals = shapes.cube(1.0)
    mesh = raster.Mesh(pos, tris).faceted()
    assert len(mesh.positions) == 36
    np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0)


def test_textured_quad_shows_the_texture_upright():
    # A 2x2 texture, top-down: red, green / blue, white. On a quad filling the view with uvs from (0, 0) at the
    # bottom-left, the picture appears as given (raster.Texture flips it to GL's rows, t = 0 at the bottom).
    img = np.array([[[255, 0, 0, 255], [0, 255, 0, 255]], [[0, 0, 255, 255], [255, 255, 255, 255]]], np.uint8)
    tex = raster.Texture(img, min_filter="nearest", mag_filter="nearest")
    p = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
    uv = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    mesh = raster.Mesh(p, [[0, 1, 2], [0, 2, 3]], uvs=uv, texture=tex)
    f = raster.render(mesh, _ortho_camera(), 8, 8, texture_env="replace")
    assert (f.color[1, 1, :3] == [255, 0, 0]).all() and (f.color[1, 6, :3] == [0, 255, 0]).all()
    assert (f.color[6, 1, :3] == [0, 0, 255]).all() and (f.color[6, 6, :3] == [255, 255, 255]).all()
    # Modulate with the default white: the same picture; with a red vertex colour, only red survives.
    f = raster.render(raster.Mesh(p, [[0, 1, 2], [0, 2, 3]], uvs=uv, texture=tex, colors=np.tile([1, 0, 0, 1], (4, 1))),
                      _ortho_camera(), 8, 8)
    assert (f.color[6, 6, :3] == [255, 0, 0]).all() and (f.color[1, 6, :3] == [0, 0, 0]).all()


def test_texture_validation():
    p = [[0, 0, 0]] * 3
    with pytest.raises(ValueError, match="needs uvs"):
        raster.Mesh(p, [[0, 1, 2]], texture=raster.Texture(np.zeros((2, 2, 3), np.uint8)))
    with pytest.raises(TypeError, match="texture"):
        raster.Mesh(p, [[0, 1, 2]], uvs=[[0, 0]] * 3, texture=np.zeros((2, 2, 3)))
    with pytest.raises(ValueError, match="uvs"):
        raster.Mesh(p, [[0, 1, 2]], uvs=[[0, 0]] * 2)
    with pytest.raises(ValueError, match="texture_env"):
        raster.render([], raster.Camera(), 4, 4, texture_env="add")
