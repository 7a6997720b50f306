"""Per-pixel (Phong) lighting is done once per pixel, for the fragment left visible.

The raster kernel records, per tile pixel, the last Phong fragment to pass
the depth test and lights the recorded ones at the end of the tile
(``kernels.raster._shade_visible``).  With no blending, that is the picture
of lighting each fragment as it is drawn.  Drawing one triangle per call
gives the oracle: a call with a single triangle has nothing to hide, so
each of its fragments is lit at once, in submission order.  A mesh drawn in
one call must give those bits exactly, whichever path (pixel walk or 8x8
blocks) drew each triangle, whichever side it shows, in either order of
depth.
"""

import numpy as np
import pytest

import raster.gl as gl

SIZE = 160  # more than one 64-pixel tile each way


def _layers(rng, back_to_front: bool):
    """Overlapping tilted quads at several depths: large ones (the blocks' path) cut into small
    triangles in places (the pixel walk's), some wound clockwise so that their back faces show."""
    pos, tris, normals = [], [], []
    for layer in range(5):
        z = -0.8 + 0.4 * layer
        cx, cy = rng.uniform(-0.3, 0.3, 2)
        half = rng.uniform(0.3, 0.55)
        cells = 1 if layer % 2 == 0 else 12  # whole quads, or a grid of tiny triangles
        xs = np.linspace(cx - half, cx + half, cells + 1)
        ys = np.linspace(cy - half, cy + half, cells + 1)
        base = sum(len(p) for p in pos)
        grid = np.array([(x, y, z + 0.2 * (x - cx)) for y in ys for x in xs])
        pos.append(grid)
        # The layers with back faces have normals away from the eye: their back faces, lit with the
        # normal reversed, face the lights.
        normals.append(np.c_[rng.uniform(-0.6, 0.6, (len(grid), 2)), np.full(len(grid), -1.0 if layer >= 3 else 1.0)])
        for j in range(cells):
            for i in range(cells):
                a = base + j * (cells + 1) + i
                b, c, d = a + 1, a + cells + 2, a + cells + 1
                quad = [(a, b, c), (a, c, d)]
                if layer >= 3 and (i + j) % 3 == 0:
                    quad = [t[::-1] for t in quad]  # clockwise: a back face, lit with the back material
                tris.append(quad)
    order = range(len(tris)) if back_to_front else range(len(tris) - 1, -1, -1)
    tris = np.array([t for k in order for t in tris[k]], dtype=np.uint32).ravel()
    return (np.concatenate(pos).astype(np.float32), tris, np.concatenate(normals).astype(np.float32))


def _draw(pos, tris, normals, one_call: bool, lights: int, shading=gl.GL_PHONG_RASTER) -> np.ndarray:
    ctx = gl.Context(SIZE, SIZE)
    with ctx:
        gl.glClearColor(0.1, 0.1, 0.1, 0.0)  # alpha 0 where nothing is drawn, 1 where lit
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glShadeModel(shading)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        for k in range(lights):
            gl.glEnable(gl.GL_LIGHT0 + k)
            gl.glLightfv(gl.GL_LIGHT0 + k, gl.GL_POSITION, (0.5 - 0.3 * k, 0.4, 1.0, 0.0 if k % 2 else 1.0))
            gl.glLightfv(gl.GL_LIGHT0 + k, gl.GL_DIFFUSE, (0.5 / lights, (0.4 + 0.1 * k) / lights, 0.3 / lights, 1.0))
            gl.glLightfv(gl.GL_LIGHT0 + k, gl.GL_SPECULAR, (0.5 / lights, 0.5 / lights, 0.5 / lights, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.5, 0.9, 1.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 24.0)
        gl.glTranslatef(0.0, 0.0, -2.0)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
        if one_call:
            gl.glDrawElements(gl.GL_TRIANGLES, len(tris), gl.GL_UNSIGNED_INT, tris)
        else:
            for k in range(0, len(tris), 3):
                gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, tris[k:k + 3])
        gl.glFinish()
        return ctx.read_color()


@pytest.mark.parametrize("back_to_front", [True, False], ids=["back-to-front", "front-to-back"])
@pytest.mark.parametrize("lights", [1, 3])
def test_one_call_lights_the_visible_fragments_as_drawing_each_triangle_alone_would(back_to_front, lights):
    pos, tris, normals = _layers(np.random.default_rng(5), back_to_front)
    together = _draw(pos, tris, normals, True, lights)
    alone = _draw(pos, tris, normals, False, lights)
    np.testing.assert_array_equal(together, alone)
    # Every covered pixel is lit, and only those: the pixels Gouraud shading covers.
    covered = _draw(pos, tris, normals, True, lights, gl.GL_SMOOTH)[..., 3] > 0
    assert 0.3 < covered.mean() < 0.9
    np.testing.assert_array_equal(together[..., 3] > 0, covered)
    # Both faces show (the back material is bluish, the front one orange).
    lit = together[covered].astype(int)
    assert (lit[:, 2] > lit[:, 0] + 20).mean() > 0.05 and (lit[:, 0] > lit[:, 2] + 20).mean() > 0.01
