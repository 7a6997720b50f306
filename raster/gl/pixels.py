"""Pixels: glClear, glReadPixels, glFlush, glFinish.

Each of them first sends the pending batch through the pipeline, so what it
sees or overwrites includes every earlier draw.  glClear honours the scissor
test and the depth mask (not the viewport), as GL does.

glReadPixels returns what PyOpenGL returns on Mesa: for GL_UNSIGNED_BYTE,
``bytes`` of the rows bottom-up, tightly packed (PyOpenGL sets
GL_PACK_ALIGNMENT to 1 for the read, and so does this); for GL_FLOAT a
``float32`` array of shape ``(width, height, components)`` (``(width,
height)`` for one component) holding the same bottom-up rows in memory
order -- PyOpenGL's shape, which is not ``(height, width)``: use
``a.reshape(height, width, -1)``.  Pixels outside the window read as 0.
"""

from __future__ import annotations

import numpy as np

from . import constants as c
from .entry import Invalid, enum, gl_function, lookup, non_negative

__all__ = ["glClear", "glReadPixels", "glFlush", "glFinish"]

_CLEAR_BITS = c.GL_COLOR_BUFFER_BIT | c.GL_DEPTH_BUFFER_BIT | c.GL_STENCIL_BUFFER_BIT | c.GL_ACCUM_BUFFER_BIT


@gl_function()
def glClear(ctx, mask):
    mask = enum(mask)
    if mask & ~_CLEAR_BITS:
        raise Invalid(c.GL_INVALID_VALUE)
    ctx.flush()
    color = ctx.clear_color if mask & c.GL_COLOR_BUFFER_BIT else None
    depth = ctx.clear_depth if (mask & c.GL_DEPTH_BUFFER_BIT and ctx.depth_write) else None
    rect = ctx.scissor_box if ctx.enabled[c.GL_SCISSOR_TEST] else None
    if color is not None or depth is not None:
        ctx.framebuffer.clear(color=color, depth=depth, rect=rect)
    # There is no stencil or accumulation buffer (as in an OSMesa context made
    # with 0 stencil and accum bits): clearing them does nothing.


# Colour formats: the channels of RGBA they take.
_COLOR_FORMATS = {c.GL_RGBA: [0, 1, 2, 3], c.GL_RGB: [0, 1, 2], c.GL_RED: [0], c.GL_GREEN: [1],
                  c.GL_BLUE: [2], c.GL_ALPHA: [3]}
_FORMATS = (*_COLOR_FORMATS, c.GL_DEPTH_COMPONENT)
_TYPES = (c.GL_UNSIGNED_BYTE, c.GL_FLOAT)


def _window(image: np.ndarray, x: int, y: int, width: int, height: int) -> np.ndarray:
    """Rows y..y+height-1, columns x..x+width-1 of a bottom-up image; 0 outside it."""
    out = np.zeros((height, width) + image.shape[2:], dtype=image.dtype)
    h, w = image.shape[:2]
    x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + width, w), min(y + height, h)
    if x1 > x0 and y1 > y0:
        out[y0 - y : y1 - y, x0 - x : x1 - x] = image[y0:y1, x0:x1]
    return out


@gl_function()
def glReadPixels(ctx, x, y, width, height, format, type, array=None, outputType=bytes):
    """Read a block of the window, bottom-up (see the module docstring for the shapes)."""
    x, y, width, height = enum(x), enum(y), enum(width), enum(height)
    fmt, typ = lookup(_FORMATS, format), lookup(_TYPES, type)
    non_negative(width, height)
    ctx.pack_alignment = 1
    ctx.flush()
    fb = ctx.framebuffer
    if fmt == c.GL_DEPTH_COMPONENT:
        depth = _window(fb.read_depth(bottom_up=True), x, y, width, height)
        data = depth if typ == c.GL_FLOAT else np.floor(depth * 255.0 + 0.5).astype(np.uint8)
    else:
        rgba = _window(fb.read_color(bottom_up=True), x, y, width, height)[..., _COLOR_FORMATS[fmt]]
        data = rgba if typ == c.GL_UNSIGNED_BYTE else (rgba / np.float32(255.0)).astype(np.float32)
        if data.shape[-1] == 1:
            data = data[..., 0]
    data = np.ascontiguousarray(data)
    if array is not None:
        out = np.asarray(array)
        out.reshape(-1)[...] = data.reshape(-1).astype(out.dtype, copy=False)
        return out
    if typ == c.GL_UNSIGNED_BYTE and outputType is bytes:
        return data.tobytes()
    return data.reshape((width, height) + data.shape[2:])  # PyOpenGL's (width, height) shape


@gl_function()
def glFlush(ctx):
    ctx.flush()


@gl_function()
def glFinish(ctx):
    ctx.flush()
