"""raster: the OpenGL fixed-function pipeline on the CPU, in NumPy and Numba.

The scene API: ``Mesh``, ``Camera``, ``Scene``, ``render`` -> ``Frame``; the
transforms of ``raster.transform`` under their own names; the GL front end in
``raster.gl``.
"""

from .display import frames_grid, preview
from .framebuffer import Framebuffer
from .animate import animate, keyframes, turntable
from .batch import Job, iter_frames, render_many
from .scene import Camera, Frame, Light, Material, Mesh, Scene, load, render
from .state import DrawState
from .texture import Texture
from . import models, outputs, texmap
from .transform import (frustum, look_at, normal_matrix, oblique, ortho, perspective, rotate, scale,
                        translate, view_from_vrp, viewport)

__all__ = [
    "Camera", "DrawState", "Frame", "Framebuffer", "Job", "Light", "Material", "Mesh", "Texture", "models", "texmap",
    "Scene", "animate", "frames_grid", "frustum", "iter_frames", "keyframes", "load", "look_at", "normal_matrix",
    "oblique", "ortho", "outputs", "perspective", "preview", "render", "render_many", "rotate", "scale", "translate",
    "turntable",
    "view_from_vrp", "viewport",
]
