"""raster: the OpenGL fixed-function pipeline on the CPU, in NumPy and Numba.

The scene API: ``Mesh``, ``Camera``, ``Scene``, ``render`` -> ``Frame``; the
transforms of ``raster.transform`` under their own names; the GL front end in
``raster.gl``.
"""

from .framebuffer import Framebuffer
from .scene import Camera, Frame, Light, Material, Mesh, Scene, load, render
from .state import DrawState
from .texture import Texture
from . import models, texmap
from .transform import (frustum, look_at, normal_matrix, oblique, ortho, perspective, rotate, scale,
                        translate, view_from_vrp, viewport)

__all__ = [
    "Camera", "DrawState", "Frame", "Framebuffer", "Light", "Material", "Mesh", "Texture", "models", "texmap", "Scene", "frustum", "load", "look_at",
    "normal_matrix", "oblique", "ortho", "perspective", "render", "rotate", "scale", "translate",
    "view_from_vrp", "viewport",
]
