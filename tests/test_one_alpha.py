"""A triangle's alpha is often one value: the raster kernel then takes vertex 0's.

``kernels.key.ONE_ALPHA`` is set for lit Gouraud keys unless colour material
makes the vertex colours the diffuse colour (GL's lit alpha is the diffuse
alpha), and for unlit Gouraud keys whose vertex colours share one alpha
(``kernels.vertex.clamp_colors`` counts them as it clamps).  Drawing with it
must give the bits of drawing without it (the alpha interpolated between
equal values), each face keeping its own material's alpha under two-sided
lighting.
"""

import numpy as np
import pytest

import raster.gl as gl
from kernels import key as K
from kernels import vertex
from raster import pipeline, transform
from raster.framebuffer import Framebuffer
from raster.state import DrawState, LightingState

SIZE = 96
FRONT_ALPHA, BACK_ALPHA = 0.37, 0.81


def _quads():
    """Two quads side by side in one mesh, each two triangles: the left one faces the eye, the right one away."""
    xs, ys = np.meshgrid(np.linspace(-1.0, 1.0, 5), np.linspace(-1.0, 1.0, 5))
    grid = np.stack([xs.ravel(), ys.ravel()], axis=1)
    tris = []
    for j in range(4):
        for i in range(4):
            a, b, c, d = j * 5 + i, j * 5 + i + 1, (j + 1) * 5 + i + 1, (j + 1) * 5 + i
            tris += [(a, b, c), (a, c, d)]
    tris = np.array(tris, dtype=np.uint32)
    left = np.concatenate([grid * 0.45 + (-0.5, 0.0), np.full((25, 1), -0.2)], axis=1)
    right = np.concatenate([grid * 0.45 + (0.5, 0.0), np.full((25, 1), 0.2)], axis=1)
    pos = np.concatenate([left, right]).astype(np.float32)
    # Normals that vary over each quad, so that the lit colours (and a wrong alpha's weights) vary too.
    rng = np.random.default_rng(3)
    normals = np.concatenate([np.zeros((50, 2)), np.ones((50, 1))], axis=1) + rng.uniform(-0.5, 0.5, (50, 3))
    back = tris[:, ::-1] + 25  # clockwise as seen: a back face
    return pos, np.concatenate([tris, back]).ravel(), normals.astype(np.float32)


def _draw(monkeypatch, one_alpha: bool) -> np.ndarray:
    if not one_alpha:
        real = pipeline.feature_key
        monkeypatch.setattr(pipeline, "feature_key", lambda *a, **k: real(*a, **k) & ~K.ONE_ALPHA)
    pos, indices, normals = _quads()
    ctx = gl.Context(SIZE, SIZE)
    with ctx:
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.5, 0.2, FRONT_ALPHA))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.6, 0.9, BACK_ALPHA))
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPerspective(50.0, 1.0, 0.5, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.gluLookAt(0.4, 0.3, 2.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
        gl.glDrawElements(gl.GL_TRIANGLES, indices.size, gl.GL_UNSIGNED_INT, indices)
        gl.glFinish()
        return ctx.read_color()


def test_one_alpha_draws_the_bits_of_the_interpolated_alpha(monkeypatch):
    keys = []
    real_run = pipeline.raster_kernel.rasterize
    monkeypatch.setattr(pipeline.raster_kernel, "rasterize", lambda key, *a: (keys.append(key), real_run(key, *a))[1])
    with_bit = _draw(monkeypatch, one_alpha=True)
    assert keys and all(k & K.ONE_ALPHA and k & K.INTERP_COLOR and k & K.PERSPECTIVE for k in keys)
    without = _draw(monkeypatch, one_alpha=False)
    assert not keys[-1] & K.ONE_ALPHA
    np.testing.assert_array_equal(with_bit, without)
    alpha = with_bit[..., 3].astype(int)
    front, back = round(FRONT_ALPHA * 255), round(BACK_ALPHA * 255)
    assert (alpha == front).sum() > 500 and (alpha == back).sum() > 500  # both faces drawn, each its own alpha
    assert np.isin(alpha, (0, front, back)).all()
    assert len(np.unique(with_bit[alpha == front][:, :3], axis=0)) > 20  # the lit colours vary


def _lit(color_material=None) -> DrawState:
    return DrawState(lighting=LightingState(color_material=color_material))


@pytest.mark.parametrize("color_material, one", [
    (None, True), (("front_and_back", "ambient"), True), (("front", "specular"), True), (("back", "emission"), True),
    (("front_and_back", "diffuse"), False), (("front", "ambient_and_diffuse"), False),
    (("back", "ambient_and_diffuse"), False)])
def test_one_alpha_unless_colour_material_sets_the_diffuse_colour(color_material, one):
    key = pipeline.feature_key(_lit(color_material), smooth=True, perspective=False)
    assert bool(key & K.ONE_ALPHA) is one
    assert not pipeline.feature_key(DrawState(), smooth=True, perspective=False) & K.ONE_ALPHA  # unlit colours vary
    assert not pipeline.feature_key(_lit(), smooth=False, perspective=False) & K.ONE_ALPHA  # flat: nothing interpolated


def test_clamp_colors_is_np_clip_and_counts_other_alphas():
    rng = np.random.default_rng(11)
    cols = rng.uniform(-0.5, 1.5, (1001, 4)).astype(np.float32)
    cols[:, 3] = 0.25
    cols[5] = (np.nan, -0.0, np.inf, 0.25)
    cols[6, :3] = (-np.inf, 1.0, 0.0)
    out = np.empty_like(cols)
    assert vertex.clamp_colors(cols, out) == 0
    np.testing.assert_array_equal(out.view(np.uint32), np.clip(cols, 0.0, 1.0).view(np.uint32))  # NaN and -0.0 kept
    cols[[0, 7, 1000], 3] = (0.5, 2.0, np.nan)  # the first one differs from all the others; NaN differs from all
    assert vertex.clamp_colors(cols, out) == 1000
    cols[:, 3] = 0.25
    cols[[7, 1000], 3] = (2.0, np.nan)
    assert vertex.clamp_colors(cols, out) == 2
    assert vertex.clamp_colors(cols[:0], out[:0]) == 0


def _unlit_image(monkeypatch, alphas, one_alpha: bool):
    """A smooth unlit mesh with per-vertex colours and the given alphas, drawn through the pipeline; (image, keys)."""
    keys = []
    real_run = pipeline.raster_kernel.rasterize
    monkeypatch.setattr(pipeline.raster_kernel, "rasterize", lambda key, *a: (keys.append(key), real_run(key, *a))[1])
    if not one_alpha:
        real = pipeline.feature_key
        monkeypatch.setattr(pipeline, "feature_key", lambda *a, **k: real(*a, **k) & ~K.ONE_ALPHA)
    pos, indices, _ = _quads()
    rng = np.random.default_rng(5)
    colors = np.concatenate([rng.uniform(0.0, 1.0, (len(pos), 3)), np.broadcast_to(alphas, (len(pos), 1))], axis=1)
    fb = Framebuffer(SIZE, SIZE)
    fb.clear(color=(0.0, 0.0, 0.0, 0.0), depth=1.0)
    state = DrawState(eye_from_object=transform.look_at((0.4, 0.3, 2.5), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
                      clip_from_eye=transform.perspective(50.0, 1.0, 0.5, 10.0), viewport=(0, 0, SIZE, SIZE),
                      depth_test=True)
    pipeline.draw(fb, state, pos, indices.reshape(-1, 3), colors.astype(np.float32))
    monkeypatch.undo()
    return fb.read_color(), keys


def test_unlit_colours_of_one_alpha_draw_the_interpolated_bits(monkeypatch):
    with_bit, keys = _unlit_image(monkeypatch, 0.6, one_alpha=True)
    assert keys and keys[-1] & K.ONE_ALPHA and keys[-1] & K.INTERP_COLOR
    without, keys = _unlit_image(monkeypatch, 0.6, one_alpha=False)
    assert not keys[-1] & K.ONE_ALPHA
    np.testing.assert_array_equal(with_bit, without)
    assert (with_bit[..., 3] == round(0.6 * 255)).sum() > 1000
    varying = np.linspace(0.0, 1.0, 50)[:, None]
    image, keys = _unlit_image(monkeypatch, varying, one_alpha=True)
    assert not keys[-1] & K.ONE_ALPHA  # the alphas differ: interpolated
    assert len(np.unique(image[..., 3])) > 20
