"""Geometry: glBegin/glEnd with glVertex, glColor and glNormal, client arrays
with glDrawArrays and glDrawElements, and glRect.

Immediate-mode calls append to two Python lists (positions, colours) of the
context; ``glEnd`` turns them into arrays, ``raster.gl.assembly`` turns the
primitive into triangles, and the context queues the result for the next
pipeline trip.  glNormal (and glMaterial, raster.gl.lighting) inside
glBegin/glEnd record the vertex index they take effect at, so glVertex
stays as cheap as it is without lighting; ``glEnd`` expands them.  Client arrays are read when the draw call is made, as GL
reads them: a numpy array of the declared type is used in place (changing it
before the next draw changes what is drawn), anything else is converted once,
as PyOpenGL converts it, when the pointer is set.

Only triangle-based primitives are drawn; GL_POINTS and the line primitives
are valid GL but outside raster's subset and raise ``NotImplementedError``.
"""

from __future__ import annotations

import ctypes
import ctypes.util
from dataclasses import astuple

import numpy as np

from .. import pipeline
from ..state import DrawState
from . import assembly
from . import constants as c
from . import context as _context
from . import lightstate
from .context import ClientArray
from .entry import Invalid, enum, gl_function, lookup, non_negative, raise_pending
from .errors import NoContext

__all__ = [
    "glBegin", "glEnd",
    "glVertex", "glVertex2f", "glVertex2d", "glVertex3f", "glVertex3d", "glVertex4f", "glVertex4d",
    "glVertex2fv", "glVertex2dv", "glVertex3fv", "glVertex3dv", "glVertex4fv", "glVertex4dv",
    "glColor", "glColor3f", "glColor3d", "glColor4f", "glColor4d", "glColor3ub", "glColor4ub",
    "glColor3fv", "glColor3dv", "glColor4fv", "glColor4dv", "glColor3ubv", "glColor4ubv",
    "glNormal", "glNormal3f", "glNormal3d", "glNormal3b", "glNormal3s", "glNormal3i",
    "glNormal3fv", "glNormal3dv", "glNormal3bv", "glNormal3sv", "glNormal3iv",
    "glVertexPointer", "glColorPointer", "glVertexPointerf", "glVertexPointerd",
    "glColorPointerf", "glColorPointerd", "glColorPointerub",
    "glNormalPointer", "glNormalPointerb", "glNormalPointers", "glNormalPointeri",
    "glNormalPointerf", "glNormalPointerd",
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


@gl_function(keeps_draw_state=True)
def glBegin(ctx, mode):
    mode = enum(mode)
    if mode in _UNSUPPORTED_MODES:
        _mode(mode)  # NotImplementedError, before anything changes
    ctx.checking = False  # PyOpenGL stops checking errors here, even if glBegin fails
    ctx.begin_mode = _mode(mode)
    ctx.in_begin = True
    ctx.begin_positions = []
    ctx.begin_colors = []
    ctx.begin_normal = ctx.normal
    if ctx.begin_normal_changes:  # left by a primitive drawn unlit
        ctx.begin_normal_changes = []
    ctx.begin_texcoord = ctx.texcoord
    if ctx.begin_texcoord_changes:
        ctx.begin_texcoord_changes = []


@gl_function(in_begin=True, keeps_draw_state=True)  # glMaterial's changes: lighting_changed()
def glEnd(ctx):
    ctx.checking = True
    if not ctx.in_begin:
        raise Invalid(c.GL_INVALID_OPERATION)
    ctx.in_begin = False
    pos, col = ctx.begin_positions, ctx.begin_colors
    ctx.begin_positions, ctx.begin_colors = [], []
    material_changes = ctx.begin_material_changes
    if material_changes:
        ctx.begin_material_changes = []
    tris = assembly.triangles(ctx.begin_mode, len(pos), _quad_diagonal(ctx, indexed=False))
    tc_changes = ctx.begin_texcoord_changes
    if tc_changes:
        ctx.begin_texcoord_changes = []
    texcoords = None
    if ctx.enabled[c.GL_TEXTURE_2D] and len(tris):
        # The coordinate of each vertex: the current one at glBegin, then each glTexCoord from its vertex on.
        texcoords = _begin_normals(ctx.begin_texcoord, tc_changes, len(pos))
    if len(tris) == 0 or not ctx.enabled[c.GL_LIGHTING]:
        if material_changes:
            _apply_material_changes(ctx, material_changes)  # they change nothing unlit
        if len(tris):
            # One colour for the whole primitive (the usual case) needs no colour array.
            colors = col[0] if col.count(col[0]) == len(col) else np.array(col, dtype=np.float32)
            normals = None
            if texcoords is not None and ctx.enabled[c.GL_TEXTURE_GEN_S] | ctx.enabled[c.GL_TEXTURE_GEN_T]:
                normal_changes, ctx.begin_normal_changes = ctx.begin_normal_changes, []
                normals = _begin_normals(ctx.begin_normal, normal_changes, len(pos))  # for sphere mapping
            ctx.submit(np.array(pos, dtype=np.float64), tris, colors, normals, texcoords=texcoords)
        return
    normal_changes, ctx.begin_normal_changes = ctx.begin_normal_changes, []
    positions = np.array(pos, dtype=np.float64)
    normals = _begin_normals(ctx.begin_normal, normal_changes, len(pos))
    if material_changes:
        _draw_with_material_changes(ctx, positions, tris, _begin_colors(col), normals, material_changes,
                                    texcoords)
    else:
        ctx.submit(positions, tris, _begin_colors(col), normals, texcoords=texcoords)


def _begin_colors(col: list):
    # One colour for the whole primitive (the usual case) needs no colour array.
    return col[0] if col.count(col[0]) == len(col) else np.array(col, dtype=np.float32)


def _begin_normals(first: tuple, changes: list, n: int):
    """The normal of each of ``n`` vertices: ``first``, then each glNormal from its vertex on."""
    if not changes:
        return first
    if len(changes) == n and all(i == k for k, (i, _) in enumerate(changes)):  # one before each vertex
        out = np.array([nv for _, nv in changes], dtype=np.float64)
        return tuple(out[0].tolist()) if (out == out[0]).all() else out
    if all(nv == first for _, nv in changes):
        return first
    if all(i == 0 for i, _ in changes):
        return changes[-1][1]
    out = np.empty((n, 3), dtype=np.float64)
    start, current = 0, first
    for i, nv in changes:
        if i > start:
            out[start:i] = current
            start = i
        current = nv
    out[start:] = current
    return out


def _apply_material_changes(ctx, changes: list) -> None:
    if not changes:
        return
    skip = lightstate.tracked(ctx)
    for _, face, field, value in changes:
        if field == "color_indexes":
            for f in lightstate.faces_of(face):
                ctx.color_indexes[f] = value
        else:
            lightstate.set_material(ctx.materials, face, field, value, skip)
    ctx.lighting_changed()


def _draw_with_material_changes(ctx, positions, tris, colors, normals, changes, texcoords=None) -> None:
    """A primitive with glMaterial between its vertices: each vertex is lit with the material
    in force when it was given, as GL lights it.

    Triangles whose three vertices share a material are drawn, in order, as
    ordinary lit draws with that material.  A triangle whose vertices have
    different materials is lit per vertex here (``pipeline.vertex_shading``,
    the pipeline's own vertex lighting, once per material) and drawn with the
    lit colours and lighting off, which is the same arithmetic for one-sided
    lighting with a single colour and Gouraud or flat shading; with two-sided
    lighting, separate specular or Phong it is refused (NotImplementedError).
    """
    n = len(positions)
    skip = lightstate.tracked(ctx)
    mats = dict(ctx.materials)
    states = [(mats[c.GL_FRONT], mats[c.GL_BACK])]
    at = []
    for i, face, field, value in changes:
        if field == "color_indexes":
            continue
        lightstate.set_material(mats, face, field, value, skip)
        states.append((mats[c.GL_FRONT], mats[c.GL_BACK]))
        at.append(i)
    # Vertex v has the materials after every change made at or before it; equal states share an id.
    ids, distinct = {}, []
    for s in states:
        key = (astuple(s[0]), astuple(s[1]))
        if key not in ids:
            ids[key] = len(distinct)
            distinct.append(s)
    state_id = np.array([ids[(astuple(s[0]), astuple(s[1]))] for s in states], dtype=np.int64)
    vertex_state = state_id[np.searchsorted(np.asarray(at, dtype=np.int64), np.arange(n), side="right")]
    tri_state = vertex_state[tris]
    pure = (tri_state[:, 0] == tri_state[:, 1]) & (tri_state[:, 1] == tri_state[:, 2])
    kind = np.where(pure, tri_state[:, 0], -1)
    lit_colors = None
    if not pure.all():
        lit = lightstate.lighting_state(ctx)
        if lit.two_side or lit.separate_specular or lit.per_pixel:
            _apply_material_changes(ctx, changes)
            raise NotImplementedError(
                "raster.gl cannot light a triangle whose vertices have different materials (glMaterial "
                "between its vertices) with two-sided lighting, separate specular colour or "
                "GL_PHONG_RASTER; put the glMaterial calls between whole triangles (see docs/gl.md)")
        lit_colors = _lit_per_vertex(ctx, positions, colors, normals, vertex_state, distinct)
    # Runs of consecutive triangles of one kind, drawn in submission order.
    cuts = np.flatnonzero(np.diff(kind)) + 1
    for run in np.split(np.arange(len(tris)), cuts):
        k = int(kind[run[0]])
        sub = tris[run]
        used = np.unique(sub)
        local = np.searchsorted(used, sub)
        pos = positions[used]
        tc = texcoords if texcoords is None or isinstance(texcoords, tuple) else texcoords[used]
        if k < 0:
            ctx.submit(pos, local, lit_colors[used], unlit=True, texcoords=tc)
            continue
        ctx.materials = {c.GL_FRONT: distinct[k][0], c.GL_BACK: distinct[k][1]}
        ctx.lighting_changed()
        col = colors if isinstance(colors, tuple) else colors[used]
        nrm = normals if isinstance(normals, tuple) else normals[used]
        ctx.submit(pos, local, col, nrm, texcoords=tc)
    ctx.materials = {c.GL_FRONT: states[-1][0], c.GL_BACK: states[-1][1]}
    for _, face, field, value in changes:
        if field == "color_indexes":
            for f in lightstate.faces_of(face):
                ctx.color_indexes[f] = value
    ctx.lighting_changed()


def _lit_per_vertex(ctx, positions, colors, normals, vertex_state, distinct) -> np.ndarray:
    """(N, 4) float32 lit colours, each vertex lit with its own materials by the pipeline's vertex stage."""
    n = len(positions)
    # As a lit batch hands colours to the vertex stage: float32, unclamped (colour material takes
    # them so), NaN as 1 (raster.gl.context).
    cols = np.broadcast_to(np.asarray(colors, dtype=np.float32), (n, 4)) if isinstance(colors, tuple) else colors
    cols = np.where(np.isnan(cols), np.float32(1.0), cols).astype(np.float32)
    nrm = np.broadcast_to(np.asarray(normals, dtype=np.float64), (n, 3)) if isinstance(normals, tuple) else normals
    out = np.empty((n, 4), dtype=np.float32)
    for k in np.unique(vertex_state):
        verts = np.flatnonzero(vertex_state == k)
        front, back = distinct[k]
        state = DrawState(eye_from_object=ctx.modelview.copy(), lighting=lightstate.lighting_state(ctx, front, back))
        shading = pipeline.vertex_shading(state, np.ascontiguousarray(positions[verts]),
                                          np.ascontiguousarray(cols[verts]), np.ascontiguousarray(nrm[verts]))
        out[verts] = shading.attrs[:, :4]
    return out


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


# -- glNormal ---------------------------------------------------------------------------------
# Integer normals are mapped as GL 2.1 maps them for glNormal: (2c + 1) / (2^b - 1),
# so 0 is not quite 0 (Mesa does the same; its normal *arrays* take c / (2^(b-1) - 1)).


def glNormal3f(nx, ny, nz):
    ctx = _context._current or _no_context()
    n = (float(nx), float(ny), float(nz))
    ctx.normal = n
    if ctx.in_begin:
        ctx.begin_normal_changes.append((len(ctx.begin_positions), n))
    elif ctx.error:
        raise_pending(ctx, glNormal3f, (nx, ny, nz))


def _normal(n, operation, args):
    ctx = _context._current or _no_context()
    ctx.normal = n
    if ctx.in_begin:
        ctx.begin_normal_changes.append((len(ctx.begin_positions), n))
    elif ctx.error:
        raise_pending(ctx, operation, args)


def _wrap(v, bits: int) -> int:
    """An integer as the C call's signed ``bits``-bit argument holds it (wrapping)."""
    half = 1 << (bits - 1)
    return ((int(v) + half) & ((1 << bits) - 1)) - half


def _int_normal(values, bits: int) -> tuple:
    scale = float((1 << bits) - 1)
    return tuple((2.0 * _wrap(v, bits) + 1.0) / scale for v in values)


def glNormal3fv(v):
    x, y, z = v
    _normal((float(x), float(y), float(z)), glNormal3fv, (v,))


def glNormal3b(nx, ny, nz):
    _normal(_int_normal((nx, ny, nz), 8), glNormal3b, (nx, ny, nz))


def glNormal3s(nx, ny, nz):
    _normal(_int_normal((nx, ny, nz), 16), glNormal3s, (nx, ny, nz))


def glNormal3i(nx, ny, nz):
    _normal(_int_normal((nx, ny, nz), 32), glNormal3i, (nx, ny, nz))


def glNormal3bv(v):
    _normal(_int_normal(tuple(v), 8), glNormal3bv, (v,))


def glNormal3sv(v):
    _normal(_int_normal(tuple(v), 16), glNormal3sv, (v,))


def glNormal3iv(v):
    _normal(_int_normal(tuple(v), 32), glNormal3iv, (v,))


glNormal3d, glNormal3dv = glNormal3f, glNormal3fv
glNormal = glNormal3d  # PyOpenGL's alias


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
    _context.keep_pointer(ctx, which, ClientArray(size, gl_type, stride, _pointer_data(pointer, dtype)))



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

# Normal types and the divisor of GL's (and Mesa's) mapping of array integers to [-1, 1]:
# max(c / (2^(b-1) - 1), -1).
_NORMAL_TYPES = {c.GL_BYTE: (np.int8, 127.0), c.GL_SHORT: (np.int16, 32767.0),
                 c.GL_INT: (np.int32, 2147483647.0), c.GL_FLOAT: (np.float32, None),
                 c.GL_DOUBLE: (np.float64, None)}


@gl_function()
def glNormalPointer(ctx, type, stride, pointer):
    gl_type, stride = enum(type), enum(stride)
    dtype = _NORMAL_TYPES[lookup(_NORMAL_TYPES, gl_type)][0]
    non_negative(stride)
    spec = ClientArray(3, gl_type, stride, _pointer_data(pointer, dtype))
    _context.keep_pointer(ctx, c.GL_NORMAL_ARRAY, spec)


def _typed_normal_pointer(name, gl_type, dtype):
    def pointer_call(array):
        return glNormalPointer(gl_type, 0, np.asarray(array, dtype=dtype))

    pointer_call.__name__ = pointer_call.__qualname__ = name
    pointer_call.__doc__ = f"{name}(array): glNormalPointer of the array's values, tightly packed, as PyOpenGL's."
    return pointer_call


glNormalPointerb = _typed_normal_pointer("glNormalPointerb", c.GL_BYTE, np.int8)
glNormalPointers = _typed_normal_pointer("glNormalPointers", c.GL_SHORT, np.int16)
glNormalPointeri = _typed_normal_pointer("glNormalPointeri", c.GL_INT, np.int32)
glNormalPointerf = _typed_normal_pointer("glNormalPointerf", c.GL_FLOAT, np.float32)
glNormalPointerd = _typed_normal_pointer("glNormalPointerd", c.GL_DOUBLE, np.float64)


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


# Client arrays up to this size are kept converted while their bytes stay the same: a scene
# that draws one small mesh many times (a cube per object) converts it once, and a draw costs
# a comparison of the caller's bytes instead of a conversion.  A big mesh redrawn each frame
# gains too: a memcmp of its bytes costs a fifth of the conversion to float64 and the
# finiteness check of the positions (the lit 1M torus: 0.4 ms per array against 2.4 ms).
# Larger arrays are converted at each draw (a copy either way), so at most about four times
# this much is kept per client array.
SNAPSHOT_BYTES = 1 << 24
# Below this many bytes a copy and ``==`` cost less than a call of memcmp through ctypes (~2 us).
MEMCMP_BYTES = 1 << 16


def _libc_memcmp():
    """libc's ``memcmp`` through ctypes, or None where it cannot be loaded (then NumPy compares)."""
    try:
        fn = ctypes.CDLL(ctypes.util.find_library("c")).memcmp
    except (OSError, TypeError, AttributeError):
        return None
    fn.restype = ctypes.c_int
    fn.argtypes = (ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t)
    return fn


_memcmp = _libc_memcmp()


def same_bytes(data: np.ndarray, raw) -> bool:
    """Whether ``data`` holds exactly the bytes ``raw`` (bytes, or a C-contiguous array); a large contiguous array is compared in
    place (a ``tobytes`` copy of 6 MB cost 1.5 ms and page faults, memcmp 0.4 ms)."""
    n = data.nbytes
    kept_array = isinstance(raw, np.ndarray)  # a contiguous copy raster.gl keeps (an index list)
    if n != (raw.nbytes if kept_array else len(raw)):
        return False
    if n < MEMCMP_BYTES or not data.flags.c_contiguous:
        return data.tobytes() == (raw.tobytes() if kept_array else raw)
    if _memcmp is None:
        kept = raw.reshape(-1).view(np.uint8) if kept_array else np.frombuffer(raw, dtype=np.uint8)
        return bool(np.array_equal(data.reshape(-1).view(np.uint8), kept))
    return _memcmp(data.ctypes.data, raw.ctypes.data if kept_array else raw, n) == 0


def read_only(a: np.ndarray) -> np.ndarray:
    """A read-only view of ``a``, an array raster.gl owns and never writes again.

    Queued draws share the view; the flush hands the pipeline its writeable base
    (``raster.gl.context._writeable``), which reads it and never writes it.
    """
    view = a.view()
    view.flags.writeable = False
    return view


def _snapshot(spec: ClientArray, count: int, convert) -> np.ndarray:
    """``convert(rows 0..count-1)`` as a read-only array, reused while the array's bytes are unchanged.

    GL reads client arrays when the draw is made; the draw is deferred, so it keeps a copy
    (the result of ``convert`` must not share the caller's memory).
    """
    kept = spec.snapshot
    if kept is not None and kept[0] == count:
        raw = kept[1]
        if spec.data.tobytes() == raw if len(raw) < MEMCMP_BYTES else same_bytes(spec.data, raw):
            return kept[2]
    data = spec.data
    if data.nbytes > SNAPSHOT_BYTES:
        spec.snapshot = None
        return convert(_rows(spec, count))
    raw = data.tobytes()
    out = read_only(convert(_rows(spec, count)))
    spec.snapshot = (count, raw, out)
    return out


def _positions(rows: np.ndarray) -> np.ndarray:
    """(count, 4) float64 homogeneous positions of 2-, 3- or 4-component rows (GL's z = 0, w = 1)."""
    count, size = rows.shape
    if size == 4:
        return rows.astype(np.float64)
    positions = np.empty((count, 4), dtype=np.float64)
    positions[:, :size] = rows
    positions[:, size:] = (0.0, 1.0)[size - 2:]
    return positions


def _color_converter(scale: float):
    def convert(rows: np.ndarray) -> np.ndarray:
        """(count, 4) float32 colours normalised to [0, 1] (alpha 1 for 3 components)."""
        if rows.shape[1] == 4 and scale == 1.0:
            return rows.astype(np.float32)
        colors = np.empty((len(rows), 4), dtype=np.float32)
        colors[:, 3] = 1.0
        np.multiply(rows, np.float32(1.0 / scale), out=colors[:, : rows.shape[1]], casting="unsafe")
        return colors

    return convert


def _normal_converter(scale):
    def convert(rows: np.ndarray) -> np.ndarray:
        normals = rows.astype(np.float64)
        return normals if scale is None else np.maximum(normals / scale, -1.0)

    return convert


_COLOR_CONVERTERS = {t: _color_converter(scale) for t, (_, scale) in _COLOR_TYPES.items()}
_NORMAL_CONVERTERS = {t: _normal_converter(scale) for t, (_, scale) in _NORMAL_TYPES.items()}


def _texcoords(rows: np.ndarray) -> np.ndarray:
    texcoords = np.zeros((len(rows), 4), dtype=np.float64)
    texcoords[:, 3] = 1.0
    texcoords[:, : rows.shape[1]] = rows
    return texcoords


_VERTEX_ARRAY, _COLOR_ARRAY, _NORMAL_ARRAY, _TEXCOORD_ARRAY = (
    c.GL_VERTEX_ARRAY, c.GL_COLOR_ARRAY, c.GL_NORMAL_ARRAY, c.GL_TEXTURE_COORD_ARRAY)
_TEXTURE_2D, _LIGHTING = c.GL_TEXTURE_2D, c.GL_LIGHTING


def _arrays_draw(ctx, count, triangles):
    """Fetch the enabled arrays for vertices 0..count-1 and queue ``triangles`` into them."""
    arrays, enabled = ctx.arrays, ctx.client_enabled
    spec = arrays.get(_VERTEX_ARRAY)
    if spec is None or not enabled[_VERTEX_ARRAY] or len(triangles) == 0:
        return  # nothing to draw (Mesa draws nothing without a vertex array, and no error)
    positions = _snapshot(spec, count, _positions)
    colors = ctx.color
    cspec = arrays.get(_COLOR_ARRAY)
    if cspec is not None and enabled[_COLOR_ARRAY]:
        colors = _snapshot(cspec, count, _COLOR_CONVERTERS[cspec.gl_type])
    normals = texcoords = None
    textured = ctx.enabled[_TEXTURE_2D]
    if textured or ctx.enabled[_LIGHTING]:
        nspec = arrays.get(_NORMAL_ARRAY)
        if nspec is not None and enabled[_NORMAL_ARRAY]:
            normals = _snapshot(nspec, count, _NORMAL_CONVERTERS[nspec.gl_type])
        tspec = arrays.get(_TEXCOORD_ARRAY)
        if textured and tspec is not None and enabled[_TEXCOORD_ARRAY]:
            texcoords = _snapshot(tspec, count, _texcoords)
    ctx.submit(positions, triangles, colors, normals, False, texcoords)


@gl_function(keeps_draw_state=True)
def glDrawArrays(ctx, mode, first, count):
    mode, first, count = _mode(mode), enum(first), enum(count)
    non_negative(first, count)
    if count == 0:
        return
    tris = assembly.triangles(mode, count, _quad_diagonal(ctx, indexed=False)) + first
    _arrays_draw(ctx, first + count, tris)


_INDEX_TYPES = {c.GL_UNSIGNED_BYTE: np.uint8, c.GL_UNSIGNED_SHORT: np.uint16, c.GL_UNSIGNED_INT: np.uint32}


# Index lists of up to this many indices are lowered to triangles once per distinct contents.
ELEMENTS_CACHED = 4096
_elements: dict = {}


def _element_triangles(mode: int, count: int, idx: np.ndarray):
    """(triangles (M, 3) into the vertex arrays, vertices read) for the first ``count`` indices.

    GL_TRIANGLES' indices are the triangles themselves: copied (the draw is
    deferred, GL reads the indices now) in their own type if the pipeline
    takes it, uint32 otherwise; a 100k-triangle mesh's list had cost a
    conversion to int64 and a gather through an index table, about 5 ms a
    draw.  Other modes gather through ``assembly.triangles`` in int64.
    """
    if mode == c.GL_TRIANGLES:
        rows = idx[:count - count % 3].reshape(-1, 3)
        tris = rows.astype(np.uint32 if rows.dtype.itemsize < 4 else rows.dtype)  # always a copy
        return tris, (int(tris.max()) + 1 if len(tris) else 0)
    idx = idx[:count].astype(np.int64)
    # Indexed quads take the same diagonal whatever the shade model (assembly.quad_split).
    tris = idx[assembly.triangles(mode, count, assembly.quad_split(indexed=True, flat=False))]
    return tris, (int(idx.max()) + 1 if len(tris) else 0)


# Long index lists kept per context (at most this many at a time, each up to SNAPSHOT_BYTES).
LONG_ELEMENT_LISTS = 8


def _long_elements(ctx, mode: int, count: int, idx: np.ndarray):
    """``_element_triangles`` of a list longer than ELEMENTS_CACHED, kept while its bytes are the same.

    A big mesh redrawn each frame: a memcmp of its indices instead of a copy (and, for other
    modes than GL_TRIANGLES, a conversion) and a max over them (the lit 1M torus: 0.9 ms
    against 3.5 ms).  A GL_TRIANGLES list of 32-bit indices is compared with the kept
    triangles themselves (the same bytes).
    """
    head = idx if idx.size == count else idx[:count]
    if head.nbytes > SNAPSHOT_BYTES:
        return _element_triangles(mode, count, idx)
    key = (mode, count, idx.dtype.char)
    kept = ctx.element_lists.get(key)
    if kept is not None and same_bytes(head, kept[0]):
        return kept[1], kept[2]
    tris, n = _element_triangles(mode, count, idx)
    tris = read_only(tris)
    same = mode == c.GL_TRIANGLES and count % 3 == 0 and tris.dtype == head.dtype
    if len(ctx.element_lists) >= LONG_ELEMENT_LISTS:
        ctx.element_lists.clear()
    ctx.element_lists[key] = (tris if same else head.tobytes(), tris, n)
    return tris, n


# (mode, index type) -> index dtype for every valid pair: one lookup validates both.
_ELEMENT_CALLS = {(m, t): np.dtype(d) for m in assembly.TRIANGLE_MODES for t, d in _INDEX_TYPES.items()}


def _draw_elements(ctx, mode, count, gl_type, indices):
    # The same short index list as the last draw (a mesh drawn per object): its triangles
    # again, after a comparison of the bytes (GL reads the indices at each draw).
    # The same int objects (a constant, a count computed once) or equal ints (not 3.0 for 3).
    last = ctx.last_elements  # (mode, count, gl_type, index dtype, bytes, triangles, vertex count)
    if (last is not None and type(indices) is np.ndarray and mode is last[0] and gl_type is last[2]
            and (count is last[1] or (count == last[1] and type(count) is int))
            and indices.dtype is last[3] and indices.size == count and indices.tobytes() == last[4]):
        _arrays_draw(ctx, last[6], last[5])
        return
    found = _element_lookup(ctx, mode, count, gl_type, indices)
    if found is not None:
        _arrays_draw(ctx, found[1], found[0])


def _element_lookup(ctx, mode, count, gl_type, indices):
    """(triangles, vertex count) of a glDrawElements call, validated; None when it draws nothing."""
    dtype = _ELEMENT_CALLS.get((mode, gl_type)) if type(mode) is int and type(gl_type) is int else None
    if dtype is None:  # not the plain case: validate one by one, for GL's error or the right exception
        mode = _mode(mode)
        dtype = np.dtype(_INDEX_TYPES[lookup(_INDEX_TYPES, gl_type)])
    count = enum(count)
    if count <= 0:
        non_negative(count)
        return None
    if indices is None or isinstance(indices, int):
        raise TypeError("raster.gl has no element buffers: pass the indices themselves")
    if type(indices) is np.ndarray and indices.dtype == dtype:
        idx = indices if indices.ndim == 1 else indices.ravel()
    else:
        idx = np.ravel(np.asarray(indices, dtype=dtype))
    if idx.size < count:
        raise Invalid(c.GL_INVALID_OPERATION)  # would read past the index array
    if count <= ELEMENTS_CACHED:
        raw = (idx if idx.size == count else idx[:count]).tobytes()
        key = (mode, count, idx.dtype.char, raw)
        found = _elements.get(key)
        if found is None:
            if len(_elements) >= 256:
                _elements.clear()
            tris, n = _element_triangles(mode, count, idx)
            found = _elements[key] = (read_only(tris), n)
        if len(found[0]) == 0:
            return None
        if type(indices) is np.ndarray and indices.size == count and type(count) is int:
            ctx.last_elements = (mode, count, gl_type, indices.dtype, raw, *found)
        return found
    found = _long_elements(ctx, mode, count, idx)
    return found if len(found[0]) else None


@gl_function(keeps_draw_state=True)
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
    ctx.submit(positions, assembly.triangles(c.GL_POLYGON, 4), ctx.color, ctx.normal)


@gl_function()
def glRectf(ctx, x1, y1, x2, y2):
    """The polygon (x1, y1), (x2, y1), (x2, y2), (x1, y2) at z = 0."""
    _rect(ctx, x1, y1, x2, y2)


glRectd = glRectf
glRecti = glRectf
