"""raster: the OpenGL fixed-function pipeline on the CPU, in NumPy and Numba.

The scene API: ``Mesh``, ``Camera``, ``Scene``, ``render`` -> ``Frame``; the
transforms of ``raster.transform`` under their own names; the GL front end in
``raster.gl``.
"""

from .display import frames_grid, preview
from .framebuffer import Framebuffer
from .scene import Camera, Frame, Light, Material, Mesh, Scene, load, render
from .state import DrawState
from .texture import Texture
from . import models, outputs, texmap
from .transform import (frustum, look_at, normal_matrix, oblique, ortho, perspective, rotate, scale,
                        translate, view_from_vrp, viewport)

__all__ = [
    "Camera", "DrawState", "Frame", "Framebuffer", "Light", "Material", "Mesh", "Texture", "models", "texmap", "Scene",
    "frames_grid", "frustum", "load", "look_at", "normal_matrix", "oblique", "ortho", "outputs", "perspective",
    "preview", "render", "rotate", "scale", "translate",
    "view_from_vrp", "viewport",
]
