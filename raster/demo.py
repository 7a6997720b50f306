"""The built-in demo scene: a golden torus through a red cube over a checkered floor."""

from __future__ import annotations

import numpy as np

from . import shapes, transform
from .scene import Camera, Light, Material, Mesh, Scene


def _checker_floor(size: float, cells: int) -> Mesh:
    pos, tris, normals = shapes.plane(size, cells)
    mesh = Mesh(pos, tris, normals=normals,
                transform=transform.translate(0.0, -1.0, 0.0) @ transform.rotate(-90.0, 1.0, 0.0, 0.0))
    flat = mesh.faceted()
    # Two triangles per cell: triangle k belongs to cell k mod cells**2 (see shapes._grid).
    cell = np.arange(len(tris)) % (cells * cells)
    light = (cell // cells + cell % cells) % 2 == 0
    grey = np.where(light, 0.85, 0.35)
    colors = np.repeat(np.stack([grey, grey, grey * 1.05, np.ones_like(grey)], 1), 3, axis=0)
    return Mesh(flat.positions, flat.indices, colors=np.clip(colors, 0, 1), normals=flat.normals,
                transform=flat.transform, material=Material(specular=(0.2, 0.2, 0.2), shininess=20))


def demo_scene() -> Scene:
    pos, tris, normals = shapes.torus(1.0, 0.35, 96, 48)
    torus = Mesh(pos, tris, normals=normals, transform=transform.rotate(60.0, 1.0, 0.0, 0.0),
                 material=Material(diffuse=(0.85, 0.62, 0.2), ambient=(0.3, 0.22, 0.08),
                                   specular=(0.9, 0.85, 0.7), shininess=60))
    pos, tris, normals = shapes.cube(1.1)
    cube = Mesh(pos, tris, normals=normals, transform=transform.rotate(30.0, 0.0, 1.0, 0.0),
                material=Material(diffuse=(0.75, 0.12, 0.1), ambient=(0.3, 0.05, 0.05),
                                  specular=(0.5, 0.5, 0.5), shininess=30))
    lights = [Light(position=(4.0, 6.0, 5.0, 1.0), diffuse=(1.0, 0.97, 0.9), specular=(1.0, 1.0, 1.0)),
              Light(position=(-5.0, 2.0, -1.0, 0.0), diffuse=(0.25, 0.3, 0.45), specular=(0.0, 0.0, 0.0))]
    return Scene([_checker_floor(8.0, 8), cube, torus], lights=lights, ambient=(0.25, 0.25, 0.3))


def demo_camera(aspect: float) -> Camera:
    return Camera(transform.look_at((2.8, 2.0, 3.6), (0.0, -0.15, 0.0), (0.0, 1.0, 0.0)),
                  transform.perspective(40.0, aspect, 0.5, 30.0))
