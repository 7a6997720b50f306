"""Camera paths and animations (raster.animate): turntable geometry, the keyframe spline, GIF/MP4 files read back."""

import importlib.util

import imageio.v3 as iio
import numpy as np
import pytest

import raster
from raster import animate as _animate_function, shapes
from raster.animate import keyframes, turntable
from raster.cli import main
from raster.transform import invert

assert _animate_function is raster.animate  # the package exports the function under the module's name

W, H = 96, 72


def _eye(camera) -> np.ndarray:
    return invert(camera.view)[:3, 3]


def _scene():
    """A grey Phong-lit torus, off the origin: few enough grey levels for a GIF to hold them exactly."""
    pos, tris, normals = shapes.torus(1.0, 0.35, 32, 16)
    placed = raster.translate(0.5, 0.2, -0.3) @ raster.rotate(30, 1, 0, 0)
    torus = raster.Mesh(pos, tris, normals=normals, transform=placed)
    return raster.Scene([torus], lights=[raster.Light(position=(0.3, 1.0, 0.6, 0.0))])


def _corners(bounds) -> np.ndarray:
    lo, hi = bounds
    return np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])


# --- turntable -----------------------------------------------------------------


@pytest.mark.parametrize("up", [(0, 1, 0), (0, 0, 1), (1, 1, 0)])
def test_turntable_circles_the_centre_at_one_height_and_frames_the_scene(up):
    scene = _scene()
    bounds = scene.bounds()
    centre = bounds.mean(axis=0)
    u = np.asarray(up, float) / np.linalg.norm(up)
    cams = turntable(scene, 24, aspect=4 / 3, up=up, elevation=25.0)
    assert len(cams) == 24
    offsets = np.array([_eye(c) - centre for c in cams])
    radius = np.linalg.norm(offsets, axis=1)
    np.testing.assert_allclose(radius, radius[0], rtol=1e-12)
    # Elevation: the angle above the plane perpendicular to up through the centre.
    np.testing.assert_allclose(np.degrees(np.arcsin(offsets @ u / radius)), 25.0, atol=1e-9)
    # Equal steps of 360/24 degrees about up, counter-clockwise seen from above.
    flat = offsets - np.outer(offsets @ u, u)
    step = np.degrees(np.arctan2(np.cross(flat[:-1], flat[1:]) @ u, np.sum(flat[:-1] * flat[1:], axis=1)))
    np.testing.assert_allclose(step, 15.0, atol=1e-9)
    for c in cams:
        # Each camera looks at the centre with up shown upward, and every corner of the bounds is in view.
        centre_eye = c.view @ np.append(centre, 1.0)
        np.testing.assert_allclose(centre_eye[:2], 0.0, atol=1e-9)
        assert (np.linalg.inv(c.view)[:3, 1] @ u) > 0
        clip = _corners(bounds) @ (c.projection @ c.view).T
        ndc = clip[:, :3] / clip[:, 3:]
        assert (clip[:, 3] > 0).all() and (np.abs(ndc) <= 1.0).all()


def test_turntable_starts_in_front_and_a_full_turn_does_not_repeat_its_first_frame():
    scene = _scene()
    centre = scene.bounds().mean(axis=0)
    y_up = turntable(scene, 4, elevation=0.0)
    d = _eye(y_up[0]) - centre
    np.testing.assert_allclose(d / np.linalg.norm(d), (0, 0, 1), atol=1e-12)
    z_up = turntable(scene, 4, up=(0, 0, 1), elevation=0.0)
    d = _eye(z_up[0]) - centre
    np.testing.assert_allclose(d / np.linalg.norm(d), (0, -1, 0), atol=1e-12)
    # 4 frames of a full turn: 0, 90, 180, 270 degrees; a half turn ends on 180.
    np.testing.assert_allclose(_eye(y_up[2]) - centre, -(_eye(y_up[0]) - centre), atol=1e-9)
    half = turntable(scene, 3, degrees=180.0, elevation=0.0)
    np.testing.assert_allclose(_eye(half[-1]) - centre, -(_eye(half[0]) - centre), atol=1e-9)


@pytest.mark.parametrize("kwargs, match", [
    (dict(frames=0), "frames"), (dict(frames=2.5), "frames"), (dict(elevation=90.0), "elevation"),
    (dict(up=(0, 0, 0)), "up"), (dict(up=(0, 1)), "up"),
])
def test_turntable_rejects_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        turntable(_scene(), **kwargs)


# --- keyframes -------------------------------------------------------------------

KEYS = [((0, 1, 4), (0, 0, 0)), ((4, 1, 0), (0, 0.5, 0), (0, 1, 0)), ((0, 3, -4), (0, 0, 0), (0.2, 1, 0)),
        dict(eye=(-4, 2, 0), at=(0, 0, 0))]


def test_keyframes_pass_through_every_key():
    cams = keyframes(KEYS, 3 * 10 + 1)  # times 0..3, a frame every 0.1: frames 0, 10, 20, 30 are the keys
    assert len(cams) == 31
    for key_index, frame in enumerate((0, 10, 20, 30)):
        key = KEYS[key_index]
        eye, at, up = (key["eye"], key["at"], (0, 1, 0)) if isinstance(key, dict) else (*key, (0, 1, 0))[:3]
        np.testing.assert_allclose(cams[frame].view, raster.look_at(eye, at, up), atol=1e-12)


def test_keyframes_are_smooth_across_a_key():
    """C1: the eye's velocity just before a key equals the velocity just after (a linear path would jump)."""
    cams = keyframes(KEYS, 3 * 1000 + 1)
    eyes = np.array([_eye(c) for c in cams])
    before = eyes[1000] - eyes[999]
    after = eyes[1001] - eyes[1000]
    np.testing.assert_allclose(after, before, atol=2e-5)  # second-order difference over one step
    # The Catmull-Rom tangent at key 1 is (key 2 - key 0) / 2 per unit time.
    np.testing.assert_allclose((eyes[1001] - eyes[999]) / 2e-3, (np.array(KEYS[2][0]) - KEYS[0][0]) / 2, atol=5e-3)


def test_keyframes_closed_path_loops_smoothly_and_times_are_honoured():
    keys = [((4, 1, 0), (0, 0, 0)), ((0, 1, 4), (0, 0, 0)), ((-4, 1, 0), (0, 0, 0)), ((0, 1, -4), (0, 0, 0))]
    cams = keyframes(keys, 400, closed=True)
    eyes = np.array([_eye(c) for c in cams])
    # The speed changes gradually everywhere, the step from the last frame back to the first included.
    steps = np.linalg.norm(np.diff(np.vstack([eyes, eyes[:1]]), axis=0), axis=1)
    change = steps / np.roll(steps, 1)
    assert np.abs(change - 1).max() < 0.03
    assert abs(steps[-1] / steps[0] - 1) < 0.03
    np.testing.assert_allclose(eyes[100], keys[1][0], atol=1e-12)
    # Uneven times: the second key is reached at a quarter of the way instead of a third.
    timed = keyframes(keys[:3], 9, times=[0.0, 1.0, 4.0])
    np.testing.assert_allclose(_eye(timed[2]), keys[1][0], atol=1e-12)


@pytest.mark.parametrize("keys, kwargs, match", [
    ([((0, 0, 4), (0, 0, 0))], {}, "at least two"),
    ([((0, 0, 4), (0, 0, 0)), ((0, 0, 2),)], {}, r"keys\[1\]"),
    ([((0, 0, 4), (0, 0, 0)), dict(eye=(1, 0, 0))], {}, r"keys\[1\]"),
    ([((0, 0, 4), (0, 0, 0)), ((0, 0, 2), (0, 0, np.nan))], {}, r"keys\[1\]"),
    ([((0, 0, 4), (0, 0, 0)), ((0, 2, 0), (0, 0, 0))], dict(times=[0.0]), "times"),
    ([((0, 0, 4), (0, 0, 0)), ((0, 2, 0), (0, 0, 0))], dict(times=[1.0, 1.0]), "increasing"),
    # Looking straight down with up = +y: the interpolated up is parallel to the view at the last frame.
    ([((0, 0, 4), (0, 0, 0)), ((0, 4, 0), (0, 0, 0))], {}, "frame 4"),
])
def test_keyframes_reject_bad_input(keys, kwargs, match):
    with pytest.raises(ValueError, match=match):
        keyframes(keys, 5, **kwargs)


# --- rendering to files ------------------------------------------------------------


def test_gif_reads_back_frame_for_frame_as_render_gives_them(tmp_path):
    scene = _scene()
    cams = turntable(scene, 5, aspect=W / H)
    out = raster.animate(scene, cams, W, H, tmp_path / "spin.gif", fps=10, shading="phong")
    assert out == tmp_path / "spin.gif"
    frames = iio.imread(out, index=None)
    assert frames.shape == (5, H, W, 3)
    for cam, got in zip(cams, frames):
        want = raster.render(scene, cam, W, H, shading="phong").color[..., :3]
        # A GIF frame holds 256 colours: this scene needs fewer, so the frame must come back exactly.
        assert len(np.unique(want.reshape(-1, 3), axis=0)) <= 256
        np.testing.assert_array_equal(got, want)
    for a, b in zip(frames[:-1], frames[1:]):
        assert (a != b).any(axis=-1).mean() > 0.05  # the view moves from frame to frame
    assert iio.immeta(out, index=0)["duration"] == 100  # 10 fps


@pytest.mark.skipif(importlib.util.find_spec("imageio_ffmpeg") is None, reason="needs imageio-ffmpeg (raster[video])")
def test_mp4_reads_back_with_the_frames_of_render(tmp_path):
    scene = _scene()
    cams = turntable(scene, 6, aspect=W / H)
    out = raster.animate(scene, cams, W, H, tmp_path / "spin.mp4", fps=24, background=(0.2, 0.3, 0.4))
    frames = iio.imread(out)
    assert frames.shape == (6, H, W, 3)
    for cam, got in zip(cams, frames):
        want = raster.render(scene, cam, W, H, background=(0.2, 0.3, 0.4)).color[..., :3]
        # H.264 is lossy: close on average, not exact; a wrong frame differs by tens of levels.
        assert np.abs(got.astype(int) - want).mean() < 3.0
    other = raster.render(scene, cams[3], W, H, background=(0.2, 0.3, 0.4)).color[..., :3]
    assert np.abs(frames[0].astype(int) - other).mean() > 3.0


def test_mp4_without_imageio_ffmpeg_says_what_to_install_before_rendering(tmp_path, monkeypatch):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "imageio_ffmpeg" else real(name, *a))
    rendered = []
    monkeypatch.setattr("raster.batch.render", lambda *a, **k: rendered.append(1))
    with pytest.raises(ModuleNotFoundError, match=r"raster\[video\]"):
        raster.animate(_scene(), turntable(_scene(), 3), W, H, tmp_path / "spin.mp4")
    assert not rendered and not (tmp_path / "spin.mp4").exists()


@pytest.mark.parametrize("name, kwargs, error, match", [
    ("spin.png", {}, ValueError, "output"),
    ("spin.mp4", dict(width=95), ValueError, "even"),
    ("spin.gif", dict(fps=0), ValueError, "fps"),
    ("spin.gif", dict(path=[]), ValueError, "path"),
    ("spin.gif", dict(path=["camera"]), TypeError, r"path\[0\]"),
])
def test_animate_rejects_bad_arguments(tmp_path, name, kwargs, error, match):
    args = dict(path=turntable(_scene(), 2), width=W, height=H) | kwargs
    with pytest.raises(error, match=match):
        raster.animate(_scene(), args.pop("path"), args.pop("width"), args.pop("height"), tmp_path / name, **args)
    assert not (tmp_path / name).exists()


def test_a_failing_frame_leaves_no_half_written_file(tmp_path, monkeypatch):
    calls = []

    def render_then_fail(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise RuntimeError("frame 2 failed")
        return raster.render(*args, **kwargs)

    monkeypatch.setattr("raster.batch.render", render_then_fail)
    with pytest.raises(RuntimeError, match="frame 2"):
        raster.animate(_scene(), turntable(_scene(), 3), W, H, tmp_path / "spin.gif")
    assert not (tmp_path / "spin.gif").exists()


def test_progress_bar_only_when_asked_or_on_a_terminal(tmp_path, capsys):
    scene, cams = _scene(), turntable(_scene(), 3)
    raster.animate(scene, cams, W, H, tmp_path / "a.gif")  # stderr is captured: not a terminal
    assert capsys.readouterr().err == ""
    raster.animate(scene, cams, W, H, tmp_path / "b.gif", progress=True)
    assert "/3 [" in capsys.readouterr().err
    raster.animate(scene, cams, W, H, tmp_path / "c.gif", progress=False)
    assert capsys.readouterr().err == ""


# --- the command line -----------------------------------------------------------------


@pytest.fixture(scope="module")
def ply(tmp_path_factory):
    trimesh = pytest.importorskip("trimesh")
    path = tmp_path_factory.mktemp("model") / "box.ply"
    trimesh.creation.box((1.0, 2.0, 0.5)).export(path)
    return path


def test_cli_turntable_writes_a_gif(ply, tmp_path, capsys):
    out = tmp_path / "spin.gif"
    assert main(["render", str(ply), "--turntable", "4", "-o", str(out), "--size", "64x48", "--up", "z",
                 "--quiet"]) == 0
    assert "4 frames" in capsys.readouterr().out
    frames = iio.imread(out, index=None)
    assert frames.shape == (4, 48, 64, 3)
    assert (frames[0] != frames[1]).any()  # a box seen from 0 and 90 degrees about z


@pytest.mark.parametrize("args, match", [(["--turntable", "0"], "positive"), (["-o", "x.png"], "output must end"),
                                         (["--size", "63x48", "-o", "x.mp4"], "even")])
def test_cli_turntable_bad_arguments_exit_2_with_a_message(ply, tmp_path, capsys, args, match):
    argv = ["render", str(ply), "--turntable", "3", "--size", "64x48", "--quiet"] + args
    argv = [a if a not in ("x.png", "x.mp4") else str(tmp_path / a) for a in argv]
    assert main(argv) == 2
    assert match in capsys.readouterr().err
