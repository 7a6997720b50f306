"""The scenes tests/test_determinism.py renders in-process and in subprocesses with other thread counts.

``render_all()`` gives ``{name: (color, depth)}`` for a fixed set of scenes through the scene API:
Gouraud, lit Phong, textured trilinear (with Phong lighting too), a dense mesh, geometry clipped by
the near plane and the guard band.  Run as a script, ``python determinism_scenes.py OUT.npz`` writes
them to OUT.npz (only the scenes named after it, if any), so that a process started with another
``NUMBA_NUM_THREADS`` or ``NUMBA_CPU_NAME`` (Numba reads both when it is imported) can be compared
bit for bit.
"""

from __future__ import annotations

import sys
from pathlib import Path

if __name__ == "__main__":  # run as a script: make raster importable from the checkout
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import numpy as np  # noqa: E402

import raster  # noqa: E402
from raster import shapes, texmap  # noqa: E402

W, H = 160, 120


def _checker(n=64, cells=8):
    y, x = np.mgrid[0:n, 0:n]
    on = ((x * cells // n) + (y * cells // n)) % 2 == 0
    img = np.where(on[..., None], [240, 230, 200], [40, 70, 160]).astype(np.uint8)
    img[n // 3, :] = [255, 0, 0]  # an asymmetric line, so a flipped or shifted texture shows
    return img


def _camera(eye, at=(0.0, 0.0, 0.0), near=0.5, far=30.0):
    return raster.Camera(raster.look_at(eye, at, (0.0, 1.0, 0.0)), raster.perspective(45.0, W / H, near, far))


def scenes():
    """name -> (scene, camera, render options)."""
    light = raster.Light(position=(2.0, 3.0, 4.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    shiny = raster.Material(diffuse=(0.7, 0.5, 0.3, 1.0), specular=(0.8, 0.8, 0.8, 1.0), shininess=40.0)
    pos, tris, n = shapes.sphere(1.0, 24, 12)
    sphere = raster.Mesh(pos, tris, normals=n, colors=shapes.normal_colors(n))
    lit_sphere = raster.Scene(raster.Mesh(pos, tris, normals=n, material=shiny), lights=[light])
    # A ground plane of 8 x 8 cells with the checker repeated, from low over it: every mip level.
    gp, gt = shapes.plane(20.0, 8)[:2]
    gp = gp[:, [0, 2, 1]] * [1.0, 1.0, -1.0]  # z = 0 facing +z turned to y = 0 facing +y
    ground = raster.Mesh(gp, gt, uvs=gp[:, [0, 2]] / 4.0, normals=np.tile([0.0, 1.0, 0.0], (len(gp), 1)),
                         texture=raster.Texture(_checker(), min_filter="linear_mipmap_linear"), material=shiny)
    tp, tt, tn = shapes.torus_with_triangles(40000)
    dense = raster.Mesh(tp, tt, normals=tn, material=shiny)
    # Triangles through the near plane and far past the guard band.
    cp = np.array([[-30.0, -1.0, 5.0], [30.0, -1.0, 5.0], [0.0, 2.0, -20.0], [-1e5, -2.0, -3.0], [1e5, -2.0, -3.0],
                   [0.0, 1e5, -3.0]])
    clipped = raster.Mesh(cp, [[0, 1, 2], [3, 4, 5]], colors=[[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1],
                                                               [1, 0, 1]])
    dp, di, _, duv = texmap.die_cube()
    die = raster.Mesh(dp - 0.5, di, uvs=duv, texture=raster.Texture(texmap.die_texture(64), min_filter="nearest",
                                                                    mag_filter="nearest"))
    return {
        "gouraud": (sphere, _camera((0.5, 1.0, 3.5)), {}),
        "lit_gouraud": (lit_sphere, _camera((0.5, 1.0, 3.5)), dict(shading="smooth")),
        "lit_phong": (lit_sphere, _camera((0.5, 1.0, 3.5)), dict(shading="phong")),
        "textured_trilinear": (raster.Scene(ground, lights=[light]), _camera((0.0, 1.2, 9.0), (0.0, 0.0, -5.0)),
                               dict(shading="phong")),
        "textured_die": (die, _camera((1.8, 1.4, 2.4)), dict(texture_env="replace")),
        "dense_mesh": (raster.Scene(dense, lights=[light]), _camera((0.0, 1.5, 2.6)), {}),
        "clipped": (clipped, _camera((0.0, 0.0, 4.0), near=1.0), dict(cull=None)),
    }


def render_all(names=None):
    """{name: (color, depth)} of every scene, or of those in ``names``."""
    out = {}
    for name, (scene, camera, options) in scenes().items():
        if names is None or name in names:
            f = raster.render(scene, camera, W, H, **options)
            out[name] = (f.color, f.depth)
    return out


if __name__ == "__main__":  # OUT.npz [scene names...]
    frames = render_all(sys.argv[2:] or None)
    np.savez(sys.argv[1], **{f"{k}_color": c for k, (c, _) in frames.items()},
             **{f"{k}_depth": d for k, (_, d) in frames.items()})
