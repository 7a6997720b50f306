"""The outputs beside colour (raster.outputs) against known geometry, their files, and the notebook helpers.

Every scene here looks down -z from the origin (view = identity), so eye
space is world space and a pixel's ray is analytic: through NDC (x, y) it
runs along d = (x / P[0, 0], y / P[1, 1], -1), and a point at t d has linear
depth t.
"""

import json

import imageio.v3 as iio
import numpy as np
import png
import pytest

import raster
from raster import outputs, shapes
from raster.state import DrawState

W, H = 48, 40
NEAR, FAR = 0.5, 10.0
ALL = ("depth", "linear_depth", "normal", "object_id", "triangle_id")


def camera():
    return raster.Camera(np.eye(4), raster.perspective(60.0, W / H, NEAR, FAR))


def rays(cam):
    """(H, W, 3) direction of each pixel centre's ray, with z = -1."""
    x, y = outputs.pixel_ndc(W, H)
    p = cam.projection
    return np.stack([x / p[0, 0], y / p[1, 1], -np.ones_like(x)], axis=-1)


def hit(cam, point, normal):
    """(H, W) ray parameter (= linear depth) where each pixel's ray meets a plane."""
    d = rays(cam)
    return (np.dot(point, normal)) / (d @ normal)


def quad(size=1.0, transform=None, normals=None):
    s = size
    return raster.Mesh([[-s, -s, 0], [s, -s, 0], [s, s, 0], [-s, s, 0]], [[0, 1, 2], [0, 2, 3]],
                       transform=transform, normals=normals)


TILT = raster.translate(0.2, -0.1, -3.0) @ raster.rotate(35.0, 0.3, 1.0, 0.0)


def tilted_normal():
    n = TILT[:3, :3] @ np.array([0.0, 0.0, 1.0])
    return n / np.linalg.norm(n)


@pytest.fixture(scope="module")
def tilted():
    return raster.render(quad(0.9, TILT), camera(), W, H, outputs=ALL)


def test_tilted_plane_linear_depth_is_analytic(tilted):
    covered = tilted.object_id == 0
    assert 200 < covered.sum() < W * H  # the quad is in view, with background around it
    expect = hit(camera(), TILT[:3, 3], tilted_normal())
    np.testing.assert_allclose(tilted.linear_depth[covered], expect[covered], rtol=2e-7)
    assert tilted.linear_depth.dtype == np.float32


def test_tilted_plane_normals_are_analytic(tilted):
    covered = tilted.object_id == 0
    np.testing.assert_allclose(tilted.normal[covered], np.broadcast_to(tilted_normal(), (covered.sum(), 3)),
                               atol=1e-6)
    assert tilted.normal.dtype == np.float32 and tilted.normal.shape == (H, W, 3)


def test_background_values(tilted):
    bg = tilted.object_id < 0
    assert bg.any()
    assert np.all(tilted.triangle_id[bg] == -1)
    assert np.all(np.isinf(tilted.linear_depth[bg])) and np.all(tilted.linear_depth[~bg] > 0)
    assert np.all(tilted.normal[bg] == 0)
    assert np.all(tilted.depth[bg] == 1.0) and np.all(tilted.depth[~bg] < 1.0)
    assert tilted.object_id.dtype == np.int32 and tilted.triangle_id.dtype == np.int32


def test_window_depth_inversion_agrees_within_float32_depth():
    frame = raster.render(quad(0.9, TILT), camera(), W, H, outputs=("linear_depth",))
    covered = np.isfinite(frame.linear_depth)
    inverted = outputs.linear_depth_from_window(frame.depth, camera().projection)
    err = np.abs(inverted[covered] - frame.linear_depth[covered]) / frame.linear_depth[covered]
    # One float32 step of window depth near 1 (2**-24) is d**2 (f - n) / (f n) 2**-24 in linear depth.
    d = frame.linear_depth[covered]
    bound = d * (FAR - NEAR) / (FAR * NEAR) * 2.0 ** -24 * 4
    assert np.all(err <= bound)
    assert err.max() > 1e-8  # and it is worse than the geometric one, which is exact to float32


def barycentric_3d(x, a, b, c):
    """Barycentrics of points x (K, 3) in triangle a, b, c by sub-areas (an independent formula)."""
    n = np.cross(b - a, c - a)
    nn = n @ n
    return np.stack([np.cross(c - b, x - b) @ n, np.cross(a - c, x - c) @ n, np.cross(b - a, x - a) @ n],
                    axis=-1) / nn


def test_smooth_normals_are_interpolated_perspective_correct_and_flat_gives_the_face():
    # One triangle, tilted, with three different vertex normals.
    corners = np.array([[-1.5, -1.2, -2.0], [1.6, -1.0, -4.5], [0.0, 1.4, -3.0]])
    vn = np.array([[0.3, 0.0, 1.0], [-0.4, 0.2, 1.0], [0.0, -0.5, 0.8]])
    mesh = raster.Mesh(corners, [[0, 1, 2]], normals=vn)
    smooth = raster.render(mesh, camera(), W, H, outputs=("normal", "linear_depth", "triangle_id"))
    covered = smooth.triangle_id == 0
    assert covered.sum() > 300
    face = np.cross(corners[1] - corners[0], corners[2] - corners[0])
    face /= np.linalg.norm(face)
    t = hit(camera(), corners[0], face)
    points = (rays(camera()) * t[..., None])[covered]
    b = barycentric_3d(points, *corners)
    unit = vn / np.linalg.norm(vn, axis=1, keepdims=True)
    expect = b @ unit
    expect /= np.linalg.norm(expect, axis=1, keepdims=True)
    np.testing.assert_allclose(smooth.normal[covered], expect, atol=2e-6)
    np.testing.assert_allclose(smooth.linear_depth[covered], t[covered], rtol=2e-7)
    # Interpolating in screen space (not perspective-correct) would be visibly off on this slanted triangle.
    ndc = corners / -corners[:, 2:3] * [camera().projection[0, 0], camera().projection[1, 1], 1]
    x, y = outputs.pixel_ndc(W, H)
    s2 = np.stack([x[covered], y[covered], np.zeros(covered.sum())], axis=1)
    affine = barycentric_3d(s2, *(ndc * [1, 1, 0])) @ unit
    affine /= np.linalg.norm(affine, axis=1, keepdims=True)
    assert np.abs(affine - expect).max() > 1e-2
    flat = raster.render(mesh, camera(), W, H, shading="flat", outputs=("normal",))
    np.testing.assert_allclose(flat.normal[covered], np.broadcast_to(face, (covered.sum(), 3)), atol=1e-6)


def test_object_ids_of_two_meshes_follow_visibility():
    back = quad(1.0, raster.translate(-0.6, 0.0, -4.0))
    front = quad(0.5, raster.translate(0.4, 0.0, -3.0))
    frame = raster.render([back, front], camera(), W, H, outputs=("object_id", "linear_depth"))
    ids = frame.object_id
    assert set(np.unique(ids)) == {-1, 0, 1}
    np.testing.assert_allclose(frame.linear_depth[ids == 0], 4.0, rtol=1e-6)
    np.testing.assert_allclose(frame.linear_depth[ids == 1], 3.0, rtol=1e-6)
    # Where both cover a pixel the nearer wins: the front quad's whole projection is mesh 1.
    d = rays(camera()) * 3.0
    inside_front = (np.abs(d[..., 0] - 0.4) < 0.5 - 0.05) & (np.abs(d[..., 1]) < 0.5 - 0.05)
    assert inside_front.sum() > 20 and np.all(ids[inside_front] == 1)
    # And drawn in the other order, with the depth test, the same.
    swapped = raster.render([front, back], camera(), W, H, outputs=("object_id",))
    np.testing.assert_array_equal(swapped.object_id[ids >= 0], 1 - ids[ids >= 0])


def test_triangle_ids_of_a_quads_two_halves():
    frame = raster.render(quad(2.0, raster.translate(0, 0, -2.0)), camera(), W, H, outputs=("triangle_id",))
    d = rays(camera()) * 2.0  # the plane z = -2 under each pixel
    x, y = d[..., 0], d[..., 1]
    # Triangle 0 is (-s,-s), (s,-s), (s,s): below the diagonal y = x; triangle 1 above it.
    off_diagonal = np.abs(x - y) > 0.01  # a sixth of a pixel: snapping to 1/256 pixel cannot move it so far
    ids = frame.triangle_id
    assert np.all(ids[(y < x) & off_diagonal] == 0)
    assert np.all(ids[(y > x) & off_diagonal] == 1)
    assert (ids == 0).sum() > 100 and (ids == 1).sum() > 100


def test_a_clipped_triangle_keeps_its_id_and_its_depth():
    # A floor y = -1 whose triangle 2 reaches behind the eye (z = +1): the near plane clips it into pieces.
    floor = np.array([[-4, -1, -6.5], [4, -1, -6.5], [0, -1, -8.5],  # triangle 0, beyond triangle 2's tip
                      [-8, -1, -9], [8, -1, -9], [0, -1, -11],  # triangle 1, crossing the far plane
                      [-3, -1, 1], [3, -1, 1], [0, -1, -6]], float)  # triangle 2, from behind the eye
    mesh = raster.Mesh(floor, [[0, 1, 2], [3, 4, 5], [8, 6, 7]])
    frame = raster.render(mesh, camera(), W, H, outputs=("triangle_id", "linear_depth", "normal"))
    ids = frame.triangle_id
    assert (ids == 2).sum() > 50 and (ids == 0).sum() > 5 and (ids == 1).sum() > 5
    expect = hit(camera(), np.array([0.0, -1.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    drawn = ids >= 0
    np.testing.assert_allclose(frame.linear_depth[drawn], expect[drawn], rtol=1e-6)
    assert set(np.unique(ids)) <= {-1, 0, 1, 2}
    # Triangle 2's pixels are those where the floor point lies inside triangle 2 (off its edges).
    p = rays(camera()) * expect[..., None]
    b = barycentric_3d(p.reshape(-1, 3), floor[8], floor[6], floor[7]).reshape(H, W, 3)
    inside = (b.min(axis=-1) > 0.02) & (expect > NEAR) & (expect < FAR)
    assert inside.sum() > 50 and np.all(ids[inside] == 2)
    np.testing.assert_allclose(frame.normal[drawn], np.broadcast_to([0, 1, 0], (drawn.sum(), 3)), atol=1e-6)


def test_culled_and_hidden_triangles_have_no_pixels():
    hidden = quad(0.3, raster.translate(0, 0, -5.0))  # behind the wall
    wall = quad(1.0, raster.translate(0, 0, -3.0))
    back_facing = quad(0.3, raster.translate(0, 0, -2.0) @ raster.rotate(180, 0, 1, 0))
    frame = raster.render([hidden, wall, back_facing], camera(), W, H, cull="back", outputs=("object_id",))
    assert set(np.unique(frame.object_id)) == {-1, 1}
    unculled = raster.render([hidden, wall, back_facing], camera(), W, H, outputs=("object_id",))
    assert set(np.unique(unculled.object_id)) == {-1, 1, 2}


def test_id_pass_has_the_colour_pass_visibility_bit_for_bit():
    torus_pos, torus_tris, torus_n = shapes.torus(0.8, 0.3, 24, 12)
    torus = raster.Mesh(torus_pos, torus_tris, normals=torus_n,
                        transform=raster.translate(0, 0, -3) @ raster.rotate(60, 1, 0, 0))
    scene = raster.Scene([torus, quad(1.5, raster.translate(0, 0, -3.2))], lights=[raster.Light()])
    frame = raster.render(scene, camera(), W, H, outputs=("depth",))
    base = DrawState(clip_from_eye=camera().projection, viewport=(0, 0, W, H), depth_test=True)
    offsets = outputs.triangle_offsets(scene.meshes)
    gid, depth = outputs.id_pass(W, H, base, np.eye(4), scene.meshes, offsets)
    np.testing.assert_array_equal(depth, frame.depth)
    assert set(np.unique(gid)) > {0}


def test_every_byte_of_the_id_encoding_survives_the_pipeline():
    # 300 one-pixel triangles side by side (window coordinates via ortho), ids near both ends of 32 bits.
    n = 300
    xs = np.arange(n, dtype=float)
    zero, low, high = np.zeros(n), np.full(n, 0.1), np.full(n, 0.9)
    pos = np.concatenate([np.stack([xs + 0.1, low, zero], 1), np.stack([xs + 0.9, low, zero], 1),
                          np.stack([xs + 0.5, high, zero], 1)])  # each around its pixel's centre only
    tris = np.stack([np.arange(n), n + np.arange(n), 2 * n + np.arange(n)], 1)
    mesh = raster.Mesh(pos, tris)
    base = DrawState(clip_from_eye=raster.ortho(0, n, 0, 1, -1, 1), viewport=(0, 0, n, 1))
    for start in (0, (1 << 32) - 2 - n, 0x01FEFF00):
        gid, _ = outputs.id_pass(n, 1, base, np.eye(4), [mesh], np.array([start, start + n]))
        np.testing.assert_array_equal(gid[0], start + 1 + np.arange(n, dtype=np.int64))


def test_a_plain_render_computes_no_outputs(monkeypatch):
    plain = raster.render(quad(), camera(), 8, 8)
    assert plain.linear_depth is None and plain.normal is None and plain.object_id is None
    assert plain.triangle_id is None and plain.depth.shape == (8, 8)

    def no_id_pass(*args, **kwargs):
        raise AssertionError("the id pass ran")

    monkeypatch.setattr(outputs, "id_pass", no_id_pass)
    depth_only = raster.render(quad(), camera(), 8, 8, outputs=("depth",))
    assert depth_only.normal is None
    with pytest.raises(AssertionError):
        raster.render(quad(), camera(), 8, 8, outputs="normal")


@pytest.mark.parametrize("bad, error", [(("colour",), ValueError), (("depth", "ids"), ValueError),
                                        ("linear depth", ValueError), ((1,), TypeError), (5, TypeError)])
def test_bad_outputs_raise(bad, error):
    with pytest.raises(error, match="outputs"):
        raster.render(quad(), camera(), 8, 8, outputs=bad)


def read_png16(path):
    reader = png.Reader(filename=str(path))
    width, height, rows, info = reader.read()
    planes = info["planes"]
    assert info["bitdepth"] == 16
    arr = np.vstack([np.asarray(r, dtype=np.uint16) for r in rows])
    return arr.reshape(height, width, planes) if planes > 1 else arr.reshape(height, width)


def test_saved_outputs_read_back(tilted, tmp_path):
    info = tilted.save_outputs(tmp_path)
    assert json.loads((tmp_path / "outputs.json").read_text()) == json.loads(json.dumps(info))
    for name in ALL:
        arr = np.load(tmp_path / f"{name}.npy")
        np.testing.assert_array_equal(arr, getattr(tilted, name))
        assert arr.dtype == getattr(tilted, name).dtype
    np.testing.assert_array_equal(iio.imread(tmp_path / "color.png"), tilted.color)
    covered = tilted.object_id >= 0

    depth = read_png16(tmp_path / "depth.png")
    assert depth.dtype == np.uint16
    np.testing.assert_array_equal(iio.imread(tmp_path / "depth.png"), depth)  # a second decoder agrees
    assert np.abs(depth / 65535.0 - tilted.depth).max() <= 0.5 / 65535 + 1e-9

    ld = read_png16(tmp_path / "linear_depth.png").astype(np.float64)
    e = info["linear_depth"]
    assert np.all(ld[~covered] == 0) and np.all(ld[covered] > 0)
    decoded = e["offset"] + (ld[covered] - 1) * e["scale"]
    assert np.abs(decoded - tilted.linear_depth[covered]).max() <= 0.5 * e["scale"] * 1.0001
    lo, hi = outputs.eye_depth_bounds(camera().projection)
    np.testing.assert_allclose([lo, hi], [NEAR, FAR], rtol=1e-12)  # perspective: the planes

    normal = read_png16(tmp_path / "normal.png")
    assert normal.shape == (H, W, 3)
    assert np.all(normal[~covered] == 0)
    assert np.abs(normal[covered] / 32767.5 - 1 - tilted.normal[covered]).max() <= 0.5 / 32767.5 + 1e-7

    for name in ("object_id", "triangle_id"):
        ids = read_png16(tmp_path / f"{name}.png").astype(np.int64) - 1
        np.testing.assert_array_equal(ids, getattr(tilted, name))


def test_ids_too_large_for_16_bits_are_saved_as_npy_only(tmp_path):
    ids = np.array([[-1, 70000], [3, 65534]], dtype=np.int32)
    frame = raster.Frame(np.zeros((2, 2, 4), np.uint8), np.ones((2, 2), np.float32), triangle_id=ids,
                         object_id=np.array([[-1, 0], [0, 65533]], dtype=np.int32))
    info = frame.save_outputs(tmp_path)
    assert not (tmp_path / "triangle_id.png").exists() and "png" not in info["triangle_id"]
    np.testing.assert_array_equal(np.load(tmp_path / "triangle_id.npy"), ids)
    np.testing.assert_array_equal(read_png16(tmp_path / "object_id.png"), [[0, 1], [1, 65534]])


def test_saving_linear_depth_checks_its_range(tilted, tmp_path):
    with pytest.raises(ValueError, match="linear_depth_range"):
        tilted.save_outputs(tmp_path, linear_depth_range=(2.9, 3.0))
    with pytest.raises(ValueError, match="linear_depth_range"):
        tilted.save_outputs(tmp_path, linear_depth_range=(5.0, 1.0))
    with pytest.raises(ValueError, match="linear_depth_range"):
        tilted.save_outputs(tmp_path, linear_depth_range="far")
    info = tilted.save_outputs(tmp_path, linear_depth_range=(0.0, 65.534))
    assert info["linear_depth"]["scale"] == pytest.approx(0.001)


def test_repr_png_decodes_to_the_colour_image(tilted):
    data = tilted._repr_png_()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    np.testing.assert_array_equal(iio.imread(data), tilted.color)
    assert repr(tilted) == "Frame(48x40, linear_depth, normal, object_id, triangle_id)"


def test_frames_grid_lays_frames_out_in_rows():
    a = np.full((4, 6, 4), 10, np.uint8)
    b = np.full((2, 2, 3), 20, np.uint8)
    c = raster.Frame(np.full((4, 6, 4), 30, np.uint8), np.ones((4, 6), np.float32))
    grid = raster.frames_grid([a, b, c], columns=2, gap=1, background=(0, 0, 0, 0))
    img = grid.image
    assert img.shape == (4 + 1 + 4, 6 + 1 + 6, 4)
    assert np.all(img[0:4, 0:6] == 10)
    assert np.all(img[1:3, 9:11, :3] == 20) and np.all(img[1:3, 9:11, 3] == 255)  # centred, made opaque
    assert np.all(img[0, 7:13] == 0) and np.all(img[:, 6] == 0)  # around b, and the gap
    assert np.all(img[5:9, 0:6] == 30) and np.all(img[5:9, 7:] == 0)  # c on the second row, its neighbour empty
    np.testing.assert_array_equal(iio.imread(grid._repr_png_()), img)
    one_row = raster.frames_grid([a, c])
    assert one_row.image.shape == (4, 6 + 4 + 6, 4)
    nested = raster.frames_grid([one_row, a], columns=1, gap=0)  # a grid goes into a grid as its image
    np.testing.assert_array_equal(nested.image[:4], one_row.image)


@pytest.mark.parametrize("kwargs", [dict(columns=0), dict(columns=1.5), dict(gap=-1), dict(background=(1, 2))])
def test_frames_grid_rejects_bad_arguments(kwargs):
    with pytest.raises(ValueError, match=next(iter(kwargs))):
        raster.frames_grid([np.zeros((2, 2, 4), np.uint8)], **kwargs)


def test_frames_grid_rejects_bad_frames():
    with pytest.raises(ValueError, match="frames"):
        raster.frames_grid([])
    with pytest.raises(TypeError, match=r"frames\[1\]"):
        raster.frames_grid([np.zeros((2, 2, 4), np.uint8), np.zeros((2, 2, 4), np.float32)])


def test_preview_of_each_output(tilted):
    covered = tilted.object_id >= 0
    for name in ("color",) + ALL:
        img = raster.preview(tilted, name)
        assert img.shape == (H, W, 4) and img.dtype == np.uint8
    normal = raster.preview(tilted, "normal")
    assert np.all(normal[~covered, :3] == 0) and np.all(normal[covered, :3].max(axis=-1) > 0)
    near_far = raster.preview(tilted, "linear_depth")[..., 0]
    assert near_far[covered].max() == 255 and near_far[covered].min() == 55
    with pytest.raises(ValueError, match="name"):
        raster.preview(tilted, "albedo")
    with pytest.raises(ValueError, match="outputs"):
        raster.preview(raster.render(quad(), camera(), 8, 8), "normal")


def test_cli_writes_the_outputs_of_a_model(tmp_path):
    import trimesh

    from raster import cli

    box = trimesh.creation.box(extents=(1.0, 0.6, 0.8))
    box.export(tmp_path / "box.ply")
    assert cli.main(["render", str(tmp_path / "box.ply"), "-o", str(tmp_path / "box.png"), "--size", "40x30",
                     "--shading", "flat", "--outputs", str(tmp_path / "out"),
                     "--outputs-preview", str(tmp_path / "preview.png")]) == 0
    ids = np.load(tmp_path / "out" / "triangle_id.npy")
    assert ids.shape == (30, 40) and (ids >= 0).any() and (ids < 0).any() and ids.max() < len(box.faces)
    assert np.all(np.load(tmp_path / "out" / "object_id.npy")[ids >= 0] == 0)
    normal = np.load(tmp_path / "out" / "normal.npy")[ids >= 0]
    np.testing.assert_allclose(np.linalg.norm(normal, axis=-1), 1.0, atol=1e-6)
    # Flat shading on a box: each drawn normal is a face's in eye space (the framing camera sees three faces).
    assert len(np.unique(np.round(normal, 2), axis=0)) == 3
    assert (tmp_path / "out" / "outputs.json").exists()
    preview = iio.imread(tmp_path / "preview.png")  # colour, normals, triangle ids, linear depth in a 2x2 grid
    assert preview.shape == (2 * 30 + 4, 2 * 40 + 4, 4)
    np.testing.assert_array_equal(preview[:30, :40], iio.imread(tmp_path / "box.png"))


def test_orthographic_plane_depth_and_normals_are_analytic():
    cam = raster.Camera(np.eye(4), raster.ortho(-2.0, 2.0, -1.5, 1.5, 1.0, 10.0))
    frame = raster.render(quad(1.2, TILT), cam, W, H, outputs=("linear_depth", "normal"))
    covered = np.isfinite(frame.linear_depth)
    assert 200 < covered.sum() < W * H
    x, y = outputs.pixel_ndc(W, H)
    ex, ey = x * 2.0, y * 1.5  # the rays run along -z from (ex, ey, 0)
    n, p0 = tilted_normal(), TILT[:3, 3]
    z = p0[2] - (n[0] * (ex - p0[0]) + n[1] * (ey - p0[1])) / n[2]
    np.testing.assert_allclose(frame.linear_depth[covered], -z[covered], rtol=2e-7)
    np.testing.assert_allclose(frame.normal[covered], np.broadcast_to(n, (covered.sum(), 3)), atol=1e-6)
    assert outputs.eye_depth_bounds(cam.projection) == pytest.approx((1.0, 10.0))


def test_attribute_kernel_as_plain_python_agrees(tilted):
    # The kernel run as Python (as NUMBA_DISABLE_JIT=1 would) on the tilted quad's ids.
    from kernels.outputs import pixel_attributes

    mesh = quad(0.9, TILT)
    gid = (tilted.triangle_id + 1).astype(np.uint32)
    arrays = outputs._vertex_arrays([mesh], np.eye(4), camera().projection, True, False)
    depth = np.full((H, W), np.inf, np.float32)
    normal = np.zeros((H, W, 3), np.float32)
    pixel_attributes.py_func(gid, *arrays, False, False, True, True, depth, normal)
    np.testing.assert_array_equal(depth, tilted.linear_depth)
    np.testing.assert_allclose(normal, tilted.normal, atol=1e-7)


def test_outputs_are_the_same_under_reversed_depth():
    scene = [quad(1.0, raster.translate(-0.6, 0.0, -4.0)), quad(0.5, raster.translate(0.4, 0.0, -3.0)),
             quad(0.9, TILT)]
    plain = raster.render(scene, camera(), W, H, outputs=ALL)
    reversed_ = raster.render(scene, camera(), W, H, outputs=ALL, reversed_z=True)
    assert set(np.unique(plain.object_id)) == {-1, 0, 1, 2}
    for name in ("object_id", "triangle_id", "linear_depth", "normal"):
        np.testing.assert_array_equal(getattr(reversed_, name), getattr(plain, name))


def test_a_dataset_loop_over_many_views(tmp_path):
    import pickle

    scene = raster.Scene([quad(0.9, TILT), quad(0.5, raster.translate(0.4, 0.0, -3.0))])
    views = [raster.Camera(raster.rotate(a, 0, 1, 0), camera().projection) for a in (-5.0, 0.0, 5.0)]
    frames = raster.render_many([(scene, v) for v in views], W, H, outputs=("object_id", "linear_depth"))
    for i, frame in enumerate(frames):
        alone = raster.render(scene, views[i], W, H, outputs=("object_id", "linear_depth"))
        np.testing.assert_array_equal(frame.object_id, alone.object_id)
        frame.save_outputs(tmp_path / f"{i:04d}")
        # Frames cross process boundaries (pools, Dask) with their outputs.
        back = pickle.loads(pickle.dumps(frame))
        np.testing.assert_array_equal(back.linear_depth, frame.linear_depth)
    assert not np.array_equal(frames[0].object_id, frames[2].object_id)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["0000", "0001", "0002"]


def test_jupyter_displays_frames_and_grids_as_png(tilted):
    from IPython.core.formatters import DisplayFormatter

    for item, image in ((tilted, tilted.color), (raster.frames_grid([tilted, tilted]), None)):
        data, _ = DisplayFormatter().format(item)
        assert "image/png" in data
        decoded = iio.imread(data["image/png"])
        expected = image if image is not None else raster.frames_grid([tilted, tilted]).image
        np.testing.assert_array_equal(decoded, expected)
        assert data["text/plain"].startswith(("Frame(", "Grid("))


def test_outputs_of_an_antialiased_render_are_one_sample_per_pixel():
    scene = [quad(1.0, raster.translate(-0.6, 0.0, -4.0)), quad(0.9, TILT)]
    plain = raster.render(scene, camera(), W, H, outputs=ALL)
    smooth = raster.render(scene, camera(), W, H, outputs=ALL, samples=4, antialias="ssaa")
    assert not np.array_equal(smooth.color, plain.color)  # the edges are blended
    for name in ("object_id", "triangle_id", "linear_depth", "normal"):
        np.testing.assert_array_equal(getattr(smooth, name), getattr(plain, name))
