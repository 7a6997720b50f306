"""Geometry: glBegin/glEnd with glVertex and glColor, client arrays with
glDrawArrays and glDrawElements, and glRect.

Immediate-mode calls append to two Python lists (positions, colours) of the
context; ``glEnd`` turns them into arrays, ``raster.gl.assembly`` turns the
primitive into triangles, and the context queues the result for the next
pipeline trip.  Client arrays are read when the draw call is made, as GL
reads them: a numpy array of the declared type is used in place (changing it
before the next draw changes what is drawn), anything else is converted once,
as PyOpenGL converts it, when the pointer is set.

Only triangle-based primitives are drawn; GL_POINTS and the line primitives
are valid GL but outside raster's subset and raise ``NotImplementedError``.
"""

from __future__ import annotations

import numpy as np

from . import assembly
from . import constants as c
from . import context as _context
from .context import ClientArray
from .entry import Invalid, enum, gl_function, lookup, non_negative, raise_pending
from .errors import NoContext

__all__ = [
    "glBegin", "glEnd",
    "glVertex", "glVertex2f", "glVertex2d", "glVertex3f", "glVertex3d", "glVertex4f", "glVertex4d",
    "glVertex2fv", "glVertex2dv", "glVertex3fv", "glVertex3dv", "glVertex4fv", "glVertex4dv",
    "glColor", "glColor3f", "glColor3d", "glColor4f", "glColor4d", "glColor3ub", "glColor4ub",
    "glColor3fv", "glColor3dv", "glColor4fv", "glColor4dv", "glColor3ubv", "glColor4ubv",
    "glVertexPointer", "glColorPointer", "glVertexPointerf", "glVertexPointerd",
    "glColorPointerf", "glColorPointerd", "glColorPointerub",
    "glDrawArrays", "glDrawElements", "glDrawElementsub", "glDrawElementsus", "glDrawElementsui",
    "glRectf", "glRectd", "glRecti",
]

_UNSUPPORTED_MODES = {c.GL_POINTS: "GL_POINTS", c.GL_LINES: "GL_LINES",
                      c.GL_LINE_LOOP: "GL_LINE_LOOP", c.GL_LINE_STRIP: "GL_LINE_STRIP"}


def _mode(mode) -> int:
    mode = enum(mode)
    if mode in assembly.TRIANGLE_MODES:
        return mode
    if mode in _UNSUPPORTED_MODES:
        raise NotImplementedError(f"raster.gl draws triangles only; {_UNSUPPORTED_MODES[mode]} is outside its subset")
    raise Invalid(c.GL_INVALID_ENUM)


def _quad_diagonal(ctx, indexed: bool) -> bool:
    return assembly.quad_split(indexed, ctx.shade_model == c.GL_FLAT)


# -- glBegin / glEnd ----------------------------------------------------------


@gl_function()
def glBegin(ctx, mode):
    mode = enum(mode)
    if mode in _UNSUPPORTED_MODES:
        _mode(mode)  # NotImplementedError, before anything changes
    ctx.checking = False  # PyOpenGL stops checking errors here, even if glBegin fails
    ctx.begin_mode = _mode(mode)
    ctx.in_begin = True
    ctx.begin_positions = []
    ctx.begin_colors = []


@gl_function(in_begin=True)
def glEnd(ctx):
    ctx.checking = True
    if not ctx.in_begin:
        raise Invalid(c.GL_INVALID_OPERATION)
    ctx.in_begin = False
    pos, col = ctx.begin_positions, ctx.begin_colors
    ctx.begin_positions, ctx.begin_colors = [], []
    tris = assembly.triangles(ctx.begin_mode, len(pos), _quad_diagonal(ctx, indexed=False))
    if len(tris) == 0:
        return
    positions = np.array(pos, dtype=np.float64)
    # One colour for the whole primitive (the usual case) needs no colour array.
    colors = col[0] if col.count(col[0]) == len(col) else np.array(col, dtype=np.float32)
    ctx.submit(positions, tris, colors)


# -- glVertex: the hot path, so no decorator and one call deep -----------------------


def _no_context():
    raise NoContext("no raster.gl context is current")


# Outside glBegin/glEnd a vertex does nothing (GL leaves it undefined; Mesa ignores it).

def glVertex2f(x, y):
    ctx = _context._current or _no_context()
    if ctx.in_begin:
        ctx.begin_positions.append((float(x), float(y), 0.0, 1.0))
        ctx.begin_colors.append(ctx.color)


def glVertex3f(x, y, z):
    ctx = _context._current or _no_context()
    if ctx.in_begin:
        ctx.begin_positions.append((float(x), float(y), float(z), 1.0))
        ctx.begin_colors.append(ctx.color)


def glVertex4f(x, y, z, w):
    ctx = _context._current or _no_context()
    if ctx.in_begin:
        ctx.begin_positions.append((float(x), float(y), float(z), float(w)))
        ctx.begin_colors.append(ctx.color)


def glVertex2fv(v):
    x, y = v
    glVertex2f(x, y)


def glVertex3fv(v):
    x, y, z = v
    glVertex3f(x, y, z)


def glVertex4fv(v):
    x, y, z, w = v
    glVertex4f(x, y, z, w)


glVertex2d, glVertex3d, glVertex4d = glVertex2f, glVertex3f, glVertex4f
glVertex2dv, glVertex3dv, glVertex4dv = glVertex2fv, glVertex3fv, glVertex4fv


def glVertex(*args):
    """glVertex(x, y[, z[, w]]) or glVertex(sequence of 2, 3 or 4), as PyOpenGL's."""
    if len(args) == 1:
        args = tuple(args[0])
    if len(args) == 2:
        glVertex2f(*args)
    elif len(args) == 3:
        glVertex3f(*args)
    elif len(args) == 4:
        glVertex4f(*args)
    else:
        raise TypeError(f"glVertex takes 2, 3 or 4 coordinates, got {len(args)}")


# -- glColor ---------------------------------------------------------------------------


def _color(r, g, b, a, operation, args):
    ctx = _context._current or _no_context()
    ctx.color = (float(r), float(g), float(b), float(a))
    if ctx.error:
        raise_pending(ctx, operation, args)


def glColor3f(red, green, blue):
    ctx = _context._current or _no_context()
    ctx.color = (float(red), float(green), float(blue), 1.0)
    if ctx.error:  # PyOpenGL checks glColor outside glBegin/glEnd
        raise_pending(ctx, glColor3f, (red, green, blue))


def glColor4f(red, green, blue, alpha):
    ctx = _context._current or _no_context()
    ctx.color = (float(red), float(green), float(blue), float(alpha))
    if ctx.error:
        raise_pending(ctx, glColor4f, (red, green, blue, alpha))


def glColor3fv(v):
    r, g, b = v
    _color(r, g, b, 1.0, glColor3fv, (v,))


def glColor4fv(v):
    r, g, b, a = v
    _color(r, g, b, a, glColor4fv, (v,))


def _ub(v) -> float:
    return (int(v) & 0xFF) / 255.0  # GLubyte: wraps as the C call would


def glColor3ub(red, green, blue):
    _color(_ub(red), _ub(green), _ub(blue), 1.0, glColor3ub, (red, green, blue))


def glColor4ub(red, green, blue, alpha):
    _color(_ub(red), _ub(green), _ub(blue), _ub(alpha), glColor4ub, (red, green, blue, alpha))


def glColor3ubv(v):
    r, g, b = v
    _color(_ub(r), _ub(g), _ub(b), 1.0, glColor3ubv, (v,))


def glColor4ubv(v):
    r, g, b, a = v
    _color(_ub(r), _ub(g), _ub(b), _ub(a), glColor4ubv, (v,))


glColor3d, glColor4d, glColor3dv, glColor4dv = glColor3f, glColor4f, glColor3fv, glColor4fv


def glColor(*args):
    """glColor(r, g, b[, a]) or glColor(sequence of 3 or 4), floats, as PyOpenGL's."""
    if len(args) == 1:
        args = tuple(args[0])
    if len(args) == 3:
        _color(*args, 1.0, glColor, args)
    elif len(args) == 4:
        _color(*args, glColor, args)
    else:
        raise TypeError(f"glColor takes 3 or 4 components, got {len(args)}")


# -- client arrays -------------------------------------------------------------------------

_VERTEX_TYPES = {c.GL_SHORT: np.int16, c.GL_INT: np.int32, c.GL_FLOAT: np.float32, c.GL_DOUBLE: np.float64}
# Colour types and the divisor that normalises them to [0, 1].
_COLOR_TYPES = {c.GL_UNSIGNED_BYTE: (np.uint8, 255.0), c.GL_UNSIGNED_SHORT: (np.uint16, 65535.0),
                c.GL_UNSIGNED_INT: (np.uint32, 4294967295.0), c.GL_FLOAT: (np.float32, 1.0),
                c.GL_DOUBLE: (np.float64, 1.0)}


def _pointer_data(pointer, dtype) -> np.ndarray:
    if pointer is None or isinstance(pointer, int):
        raise TypeError("raster.gl has no buffer objects: pass the array itself as the pointer")
    return np.ravel(np.asarray(pointer, dtype=dtype))


def _set_pointer(ctx, which, size, gl_type, stride, pointer, sizes, types):
    size, gl_type, stride = enum(size), enum(gl_type), enum(stride)
    if size not in sizes:
        raise Invalid(c.GL_INVALID_VALUE)
    non_negative(stride)
    dtype = lookup(types, gl_type)
    dtype = types[dtype]
    dtype = dtype[0] if isinstance(dtype, tuple) else dtype
    ctx.arrays[which] = ClientArray(size, gl_type, stride, _pointer_data(pointer, dtype))


@gl_function()
def glVertexPointer(ctx, size, type, stride, pointer):
    _set_pointer(ctx, c.GL_VERTEX_ARRAY, size, type, stride, pointer, (2, 3, 4), _VERTEX_TYPES)


@gl_function()
def glColorPointer(ctx, size, type, stride, pointer):
    _set_pointer(ctx, c.GL_COLOR_ARRAY, size, type, stride, pointer, (3, 4), _COLOR_TYPES)


def _typed_pointer(name, setter, gl_type, dtype):
    def pointer_call(array):
        a = np.asarray(array, dtype=dtype)
        size = a.shape[-1] if a.ndim > 1 else 3
        return setter(size, gl_type, 0, a)

    pointer_call.__name__ = pointer_call.__qualname__ = name
    pointer_call.__doc__ = f"{name}(array): the pointer of {setter.__name__} with size from array.shape[-1], as PyOpenGL's."
    return pointer_call


glVertexPointerf = _typed_pointer("glVertexPointerf", glVertexPointer, c.GL_FLOAT, np.float32)
glVertexPointerd = _typed_pointer("glVertexPointerd", glVertexPointer, c.GL_DOUBLE, np.float64)
glColorPointerf = _typed_pointer("glColorPointerf", glColorPointer, c.GL_FLOAT, np.float32)
glColorPointerd = _typed_pointer("glColorPointerd", glColorPointer, c.GL_DOUBLE, np.float64)
glColorPointerub = _typed_pointer("glColorPointerub", glColorPointer, c.GL_UNSIGNED_BYTE, np.uint8)


def _rows(spec: ClientArray, count: int) -> np.ndarray:
    """Rows 0..count-1 of a client array as a (count, size) view of the caller's memory."""
    data = spec.data
    item = data.itemsize
    stride = spec.stride or spec.size * item
    need = (count - 1) * stride + spec.size * item if count else 0
    if need > data.nbytes:
        # Reading past the array would be undefined in GL (a crash in C); refuse instead.
        raise Invalid(c.GL_INVALID_OPERATION)
    return np.ndarray((count, spec.size), dtype=data.dtype, buffer=data, strides=(stride, item))


def _arrays_draw(ctx, mode, count, triangles):
    """Fetch the enabled arrays for vertices 0..count-1 and queue ``triangles`` into them."""
    spec = ctx.arrays.get(c.GL_VERTEX_ARRAY)
    if not ctx.client_enabled[c.GL_VERTEX_ARRAY] or spec is None or len(triangles) == 0:
        return  # nothing to draw (Mesa draws nothing without a vertex array, and no error)
    # Copies: the draw is deferred, and GL reads the arrays at the call.
    rows = _rows(spec, count)
    if spec.size == 4:
        positions = rows.astype(np.float64)
    else:
        positions = np.empty((count, 4), dtype=np.float64)
        positions[:, : spec.size] = rows
        positions[:, spec.size:] = (0.0, 1.0)[spec.size - 2:]
    colors = ctx.color
    cspec = ctx.arrays.get(c.GL_COLOR_ARRAY)
    if ctx.client_enabled[c.GL_COLOR_ARRAY] and cspec is not None:
        crows = _rows(cspec, count)
        scale = _COLOR_TYPES[cspec.gl_type][1]
        if cspec.size == 4 and scale == 1.0:
            colors = crows.astype(np.float32)
        else:
            colors = np.empty((count, 4), dtype=np.float32)
            colors[:, 3] = 1.0
            np.multiply(crows, np.float32(1.0 / scale), out=colors[:, : cspec.size], casting="unsafe")
    ctx.submit(positions, triangles, colors)


@gl_function()
def glDrawArrays(ctx, mode, first, count):
    mode, first, count = _mode(mode), enum(first), enum(count)
    non_negative(first, count)
    if count == 0:
        return
    tris = assembly.triangles(mode, count, _quad_diagonal(ctx, indexed=False)) + first
    _arrays_draw(ctx, mode, first + count, tris)


_INDEX_TYPES = {c.GL_UNSIGNED_BYTE: np.uint8, c.GL_UNSIGNED_SHORT: np.uint16, c.GL_UNSIGNED_INT: np.uint32}


def _draw_elements(ctx, mode, count, gl_type, indices):
    mode, count = _mode(mode), enum(count)
    dtype = _INDEX_TYPES[lookup(_INDEX_TYPES, gl_type)]
    non_negative(count)
    if count == 0:
        return
    if indices is None or isinstance(indices, int):
        raise TypeError("raster.gl has no element buffers: pass the indices themselves")
    idx = np.ravel(np.asarray(indices, dtype=dtype))
    if idx.size < count:
        raise Invalid(c.GL_INVALID_OPERATION)  # would read past the index array
    idx = idx[:count].astype(np.int64)
    tris = idx[assembly.triangles(mode, count, _quad_diagonal(ctx, indexed=True))]
    if len(tris) == 0:
        return
    _arrays_draw(ctx, mode, int(idx.max()) + 1, tris)


@gl_function()
def glDrawElements(ctx, mode, count, type, indices):
    _draw_elements(ctx, mode, count, type, indices)


def _typed_elements(name, gl_type, dtype):
    @gl_function(name=name)
    def draw_elements(ctx, mode, indices):
        a = np.asarray(indices, dtype=dtype)
        _draw_elements(ctx, mode, a.size, gl_type, a)

    draw_elements.__doc__ = f"{name}(mode, indices): glDrawElements with count = indices.size, as PyOpenGL's."
    return draw_elements


glDrawElementsub = _typed_elements("glDrawElementsub", c.GL_UNSIGNED_BYTE, np.uint8)
glDrawElementsus = _typed_elements("glDrawElementsus", c.GL_UNSIGNED_SHORT, np.uint16)
glDrawElementsui = _typed_elements("glDrawElementsui", c.GL_UNSIGNED_INT, np.uint32)


# -- glRect ------------------------------------------------------------------------------------

_RECT = np.array([[0, 1], [2, 1], [2, 3], [0, 3]])  # (x1, y1) (x2, y1) (x2, y2) (x1, y2)


def _rect(ctx, x1, y1, x2, y2):
    v = np.array([x1, y1, x2, y2], dtype=np.float64)
    positions = np.zeros((4, 4))
    positions[:, :2] = v[_RECT]
    positions[:, 3] = 1.0
    ctx.submit(positions, assembly.triangles(c.GL_POLYGON, 4), ctx.color)


@gl_function()
def glRectf(ctx, x1, y1, x2, y2):
    """The polygon (x1, y1), (x2, y1), (x2, y2), (x1, y2) at z = 0."""
    _rect(ctx, x1, y1, x2, y2)


glRectd = glRectf
glRecti = glRectf
