"""Benchmark scenes, each drawn the same way by raster and by Mesa.

The Mesa side is a pair of module-level GL functions (``*_setup`` builds the
arrays once, ``*_frame`` draws one frame) run in Mesa's worker by
``raster.gl.mesa.time_frames``; the raster side draws the same arrays with the
same matrices into a persistent framebuffer, so both time clear + draw and
neither times a read-back.
"""

from __future__ import annotations

import numpy as np

from raster import pipeline, shapes, transform
from raster.framebuffer import Framebuffer
from raster.state import DrawState

EYE = (0.0, 1.6, 3.2)


def torus_arrays(triangles: int):
    pos, tris, normals = shapes.torus_with_triangles(triangles, 1.0, 0.4)
    return pos.astype(np.float32), tris.astype(np.uint32), shapes.normal_colors(normals)


def matrices(width: int, height: int):
    eye_from_world = transform.look_at(EYE, (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)) @ transform.rotate(20.0, 0.0, 0.0, 1.0)
    clip_from_eye = transform.perspective(45.0, width / height, 0.5, 20.0)
    return eye_from_world, clip_from_eye


# -- Mesa side ---------------------------------------------------------------


def mesh_setup(GL, GLU, width, height, triangles):
    pos, tris, colors = torus_arrays(triangles)
    return pos, tris, colors


def mesh_frame(GL, GLU, width, height, triangles, prepared):
    pos, tris, colors = prepared
    eye_from_world, clip_from_eye = matrices(width, height)
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadMatrixd(clip_from_eye.T)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadMatrixd(eye_from_world.T)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(4, GL.GL_FLOAT, 0, colors)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)


def mesh_image(GL, GLU, width, height, triangles):
    mesh_frame(GL, GLU, width, height, triangles, mesh_setup(GL, GLU, width, height, triangles))


# -- raster side -------------------------------------------------------------


class RasterMesh:
    """The same torus drawn through ``pipeline.draw`` into a kept framebuffer."""

    def __init__(self, width: int, height: int, triangles: int):
        pos, tris, colors = torus_arrays(triangles)
        self.pos = np.concatenate([pos.astype(np.float64), np.ones((len(pos), 1))], axis=1)
        self.tris = tris.astype(np.int64)
        self.colors = colors
        self.fb = Framebuffer(width, height)
        eye_from_world, clip_from_eye = matrices(width, height)
        self.state = DrawState(eye_from_object=eye_from_world, clip_from_eye=clip_from_eye,
                               viewport=(0, 0, width, height), depth_test=True)

    def frame(self):
        self.fb.clear(color=(0.1, 0.1, 0.1, 1.0), depth=1.0)
        pipeline.draw(self.fb, self.state, self.pos, self.tris, self.colors)

    def image(self) -> np.ndarray:
        self.frame()
        return self.fb.read_color()
