"""The built-in demo scene: a torus through a cube, coloured by their normals."""

from __future__ import annotations

import numpy as np

from . import shapes, transform
from .scene import Camera, Mesh, Scene


def demo_scene() -> Scene:
    pos, tris, normals = shapes.torus(1.0, 0.35, 96, 48)
    torus = Mesh(pos, tris, colors=shapes.normal_colors(normals),
                 transform=transform.rotate(60.0, 1.0, 0.0, 0.0))
    pos, tris, normals = shapes.cube(1.1)
    cube_colors = np.array([[0.9, 0.3, 0.2, 1.0], [0.2, 0.7, 0.3, 1.0], [0.2, 0.4, 0.9, 1.0]], np.float32)
    colors = np.repeat(np.concatenate([cube_colors, cube_colors * [0.6, 0.6, 0.6, 1.0]])[[0, 3, 1, 4, 2, 5]], 4, axis=0)
    cube = Mesh(pos, tris, colors=colors, transform=transform.rotate(30.0, 0.0, 1.0, 0.0))
    pos, tris, _ = shapes.plane(6.0, 8)
    ground_colors = np.where(((pos[:, 0] + pos[:, 1]) * 4 / 6).round() % 2 == 0, 0.35, 0.55)
    ground = Mesh(pos, tris, colors=np.stack([ground_colors] * 3 + [np.ones(len(pos))], 1),
                  transform=transform.translate(0.0, -1.0, 0.0) @ transform.rotate(-90.0, 1.0, 0.0, 0.0))
    return Scene([ground, cube, torus])


def demo_camera(aspect: float) -> Camera:
    return Camera(transform.look_at((2.6, 1.9, 3.4), (0.0, -0.1, 0.0), (0.0, 1.0, 0.0)),
                  transform.perspective(40.0, aspect, 0.5, 20.0))
