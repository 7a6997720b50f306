"""State calls: viewport, depth, enables, culling, shading, scissor, clear values,
and the queries (glGet*, glIsEnabled, glGetError, glGetString).

glGet* return what PyOpenGL returns on Mesa: a numpy scalar (``np.int32``,
``np.float32``, ``np.float64``, ``np.uint8``) for a single value, an array
otherwise, and matrices as (4, 4) arrays in GL's memory (column-major) order,
i.e. the transpose of the matrix acting on column vectors.  Integer queries of
colours, depths and matrices map [-1, 1] onto the int32 range as GL specifies
(and Mesa does, truncating); of other floats they round to nearest.
"""

from __future__ import annotations

import numpy as np

from . import constants as c
from . import lightstate
from .context import (
    CAPABILITIES,
    CLIENT_ARRAYS,
    CULL_FACES,
    DEPTH_FUNCS,
    FRONT_FACES,
    MAX_STACK_DEPTH,
    MAX_VIEWPORT,
    SHADE_MODELS,
)
from .entry import Invalid, current, enum, gl_function, lookup, non_negative

__all__ = [
    "glViewport", "glDepthRange", "glClearColor", "glClearDepth", "glEnable", "glDisable",
    "glIsEnabled", "glEnableClientState", "glDisableClientState", "glDepthFunc", "glDepthMask",
    "glCullFace", "glFrontFace", "glShadeModel", "glScissor", "glHint", "glPixelStorei",
    "glGetError", "glGetString", "glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetBooleanv",
    "glGetInteger", "glGetFloat", "glGetDouble", "glGetBoolean",
]

def _clamp01(v) -> float:
    v = float(v)
    return min(max(v, 0.0), 1.0) if v == v else 0.0

@gl_function()
def glViewport(ctx, x, y, width, height):
    """Set the viewport; sizes are clamped to GL_MAX_VIEWPORT_DIMS, negative ones are invalid."""
    x, y, width, height = enum(x), enum(y), enum(width), enum(height)
    non_negative(width, height)
    ctx.viewport = (x, y, min(width, MAX_VIEWPORT), min(height, MAX_VIEWPORT))

@gl_function()
def glDepthRange(ctx, near, far):
    """Map NDC depth -1..1 to window depth near..far, each clamped to [0, 1]."""
    ctx.depth_range = (_clamp01(near), _clamp01(far))

@gl_function()
def glClearColor(ctx, red, green, blue, alpha):
    ctx.clear_color = tuple(_clamp01(v) for v in (red, green, blue, alpha))

@gl_function()
def glClearDepth(ctx, depth):
    ctx.clear_depth = _clamp01(depth)

def _capability(ctx, cap):
    cap = enum(cap)
    if cap in CAPABILITIES or cap in CLIENT_ARRAYS:
        return cap
    raise Invalid(c.GL_INVALID_ENUM)

def _set_capability(ctx, cap, value):
    cap = _capability(ctx, cap)
    if cap in CLIENT_ARRAYS:  # the compatibility profile takes these in glEnable too
        ctx.client_enabled[cap] = value
        return
    if cap == c.GL_COLOR_MATERIAL:
        # Tracked colours keep the current colour when tracking stops, and take it when it starts.
        lightstate.sync_color_material(ctx)
        ctx.enabled[cap] = value
        lightstate.sync_color_material(ctx)
    else:
        ctx.enabled[cap] = value
    ctx.lighting_changed()

@gl_function()
def glEnable(ctx, cap):
    _set_capability(ctx, cap, True)

@gl_function()
def glDisable(ctx, cap):
    _set_capability(ctx, cap, False)

@gl_function()
def glIsEnabled(ctx, cap):
    """1 if ``cap`` is enabled, else 0 (an int, as PyOpenGL returns)."""
    try:
        cap = _capability(ctx, cap)
    except Invalid:
        raise Invalid(c.GL_INVALID_ENUM, result=0) from None
    on = ctx.client_enabled[cap] if cap in CLIENT_ARRAYS else ctx.enabled[cap]
    return int(on)

@gl_function()
def glEnableClientState(ctx, array):
    ctx.client_enabled[lookup(CLIENT_ARRAYS, array)] = True

@gl_function()
def glDisableClientState(ctx, array):
    ctx.client_enabled[lookup(CLIENT_ARRAYS, array)] = False

@gl_function()
def glDepthFunc(ctx, func):
    ctx.depth_func = lookup(DEPTH_FUNCS, func)

@gl_function()
def glDepthMask(ctx, flag):
    ctx.depth_write = bool(flag)

@gl_function()
def glCullFace(ctx, mode):
    ctx.cull_face_mode = lookup(CULL_FACES, mode)

@gl_function()
def glFrontFace(ctx, mode):
    ctx.front_face = lookup(FRONT_FACES, mode)

@gl_function()
def glShadeModel(ctx, mode):
    """GL_FLAT, GL_SMOOTH, or raster's extension GL_PHONG_RASTER (per-pixel lighting, docs/gl.md)."""
    ctx.shade_model = lookup(SHADE_MODELS, mode)
    ctx.lighting_changed()

@gl_function()
def glScissor(ctx, x, y, width, height):
    x, y, width, height = enum(x), enum(y), enum(width), enum(height)
    non_negative(width, height)
    ctx.scissor_box = (x, y, width, height)

_HINTS = (c.GL_PERSPECTIVE_CORRECTION_HINT, c.GL_POINT_SMOOTH_HINT, c.GL_LINE_SMOOTH_HINT,
          c.GL_POLYGON_SMOOTH_HINT, c.GL_FOG_HINT)

@gl_function()
def glHint(ctx, target, mode):
    """Accepted and remembered; raster always interpolates perspective-correct."""
    target = lookup(_HINTS, target)
    ctx.hints[target] = lookup((c.GL_DONT_CARE, c.GL_FASTEST, c.GL_NICEST), mode)

@gl_function()
def glPixelStorei(ctx, pname, param):
    pname = lookup((c.GL_PACK_ALIGNMENT, c.GL_UNPACK_ALIGNMENT), pname)
    param = lookup((1, 2, 4, 8), param, c.GL_INVALID_VALUE)
    if pname == c.GL_PACK_ALIGNMENT:
        ctx.pack_alignment = param
    else:
        ctx.unpack_alignment = param

def glGetError():
    """Return and clear the recorded error (0 if none); never raises.

    Between glBegin and glEnd GL forbids it: it records GL_INVALID_OPERATION
    (which glEnd then reports) and returns 0, as on Mesa.
    """
    ctx = current()
    if ctx.in_begin:
        ctx.record(c.GL_INVALID_OPERATION)
        return 0
    return ctx.take_error()

_STRINGS = {
    c.GL_VENDOR: b"raster",
    c.GL_RENDERER: b"raster (numba software rasterizer)",
    c.GL_VERSION: b"1.1 raster",
    c.GL_EXTENSIONS: b"",
}

@gl_function()
def glGetString(ctx, name):
    return _STRINGS[lookup(_STRINGS, name)]

# -- glGet* ----------------------------------------------------------------------
# Each query gives (kind, values): kind says how integer queries convert.

_INT, _BOOL, _FLOAT, _NORM = "int", "bool", "float", "norm"

def _matrix(mode):
    return lambda ctx: ("matrix", ctx.stacks[mode][-1].T)

_QUERIES = {
    c.GL_MODELVIEW_MATRIX: _matrix(c.GL_MODELVIEW),
    c.GL_PROJECTION_MATRIX: _matrix(c.GL_PROJECTION),
    c.GL_TEXTURE_MATRIX: _matrix(c.GL_TEXTURE),
    c.GL_MATRIX_MODE: lambda ctx: (_INT, ctx.matrix_mode),
    c.GL_MODELVIEW_STACK_DEPTH: lambda ctx: (_INT, len(ctx.stacks[c.GL_MODELVIEW])),
    c.GL_PROJECTION_STACK_DEPTH: lambda ctx: (_INT, len(ctx.stacks[c.GL_PROJECTION])),
    c.GL_TEXTURE_STACK_DEPTH: lambda ctx: (_INT, len(ctx.stacks[c.GL_TEXTURE])),
    c.GL_MAX_MODELVIEW_STACK_DEPTH: lambda ctx: (_INT, MAX_STACK_DEPTH[c.GL_MODELVIEW]),
    c.GL_MAX_PROJECTION_STACK_DEPTH: lambda ctx: (_INT, MAX_STACK_DEPTH[c.GL_PROJECTION]),
    c.GL_MAX_TEXTURE_STACK_DEPTH: lambda ctx: (_INT, MAX_STACK_DEPTH[c.GL_TEXTURE]),
    c.GL_VIEWPORT: lambda ctx: (_INT, ctx.viewport),
    c.GL_MAX_VIEWPORT_DIMS: lambda ctx: (_INT, (MAX_VIEWPORT, MAX_VIEWPORT)),
    c.GL_DEPTH_RANGE: lambda ctx: (_NORM, ctx.depth_range),
    c.GL_COLOR_CLEAR_VALUE: lambda ctx: (_NORM, ctx.clear_color),
    c.GL_DEPTH_CLEAR_VALUE: lambda ctx: (_NORM, ctx.clear_depth),
    c.GL_CURRENT_COLOR: lambda ctx: (_NORM, ctx.color),
    c.GL_DEPTH_FUNC: lambda ctx: (_INT, ctx.depth_func),
    c.GL_DEPTH_WRITEMASK: lambda ctx: (_BOOL, ctx.depth_write),
    c.GL_CULL_FACE_MODE: lambda ctx: (_INT, ctx.cull_face_mode),
    c.GL_FRONT_FACE: lambda ctx: (_INT, ctx.front_face),
    c.GL_SHADE_MODEL: lambda ctx: (_INT, ctx.shade_model),
    c.GL_SCISSOR_BOX: lambda ctx: (_INT, ctx.scissor_box),
    c.GL_PACK_ALIGNMENT: lambda ctx: (_INT, ctx.pack_alignment),
    c.GL_UNPACK_ALIGNMENT: lambda ctx: (_INT, ctx.unpack_alignment),
    c.GL_SUBPIXEL_BITS: lambda ctx: (_INT, 8),
    c.GL_RED_BITS: lambda ctx: (_INT, 8),
    c.GL_GREEN_BITS: lambda ctx: (_INT, 8),
    c.GL_BLUE_BITS: lambda ctx: (_INT, 8),
    c.GL_ALPHA_BITS: lambda ctx: (_INT, 8),
    c.GL_DEPTH_BITS: lambda ctx: (_INT, 24),  # float32 depth: a 24-bit significand
    c.GL_STENCIL_BITS: lambda ctx: (_INT, 0),
    c.GL_SAMPLE_BUFFERS: lambda ctx: (_INT, 1 if ctx.samples > 1 else 0),
    c.GL_SAMPLES: lambda ctx: (_INT, ctx.samples if ctx.samples > 1 else 0),
    c.GL_VERTEX_ARRAY_SIZE: lambda ctx: (_INT, _array_field(ctx, c.GL_VERTEX_ARRAY, "size", 4)),
    c.GL_VERTEX_ARRAY_TYPE: lambda ctx: (_INT, _array_field(ctx, c.GL_VERTEX_ARRAY, "gl_type", c.GL_FLOAT)),
    c.GL_VERTEX_ARRAY_STRIDE: lambda ctx: (_INT, _array_field(ctx, c.GL_VERTEX_ARRAY, "stride", 0)),
    c.GL_COLOR_ARRAY_SIZE: lambda ctx: (_INT, _array_field(ctx, c.GL_COLOR_ARRAY, "size", 4)),
    c.GL_COLOR_ARRAY_TYPE: lambda ctx: (_INT, _array_field(ctx, c.GL_COLOR_ARRAY, "gl_type", c.GL_FLOAT)),
    c.GL_COLOR_ARRAY_STRIDE: lambda ctx: (_INT, _array_field(ctx, c.GL_COLOR_ARRAY, "stride", 0)),
    c.GL_NORMAL_ARRAY_TYPE: lambda ctx: (_INT, _array_field(ctx, c.GL_NORMAL_ARRAY, "gl_type", c.GL_FLOAT)),
    c.GL_NORMAL_ARRAY_STRIDE: lambda ctx: (_INT, _array_field(ctx, c.GL_NORMAL_ARRAY, "stride", 0)),
    c.GL_CURRENT_NORMAL: lambda ctx: (_NORM, ctx.normal),
    c.GL_MAX_LIGHTS: lambda ctx: (_INT, lightstate.MAX_LIGHTS),
    c.GL_LIGHT_MODEL_AMBIENT: lambda ctx: (_NORM, ctx.light_model_ambient),
    c.GL_LIGHT_MODEL_LOCAL_VIEWER: lambda ctx: (_BOOL, ctx.local_viewer),
    c.GL_LIGHT_MODEL_TWO_SIDE: lambda ctx: (_BOOL, ctx.two_side),
    c.GL_LIGHT_MODEL_COLOR_CONTROL: lambda ctx: (_INT, ctx.color_control),
    c.GL_COLOR_MATERIAL_FACE: lambda ctx: (_INT, ctx.color_material_face),
    c.GL_COLOR_MATERIAL_PARAMETER: lambda ctx: (_INT, ctx.color_material_mode),
    c.GL_TEXTURE_BINDING_2D: lambda ctx: (_INT, ctx.tex.bound),
    c.GL_CURRENT_TEXTURE_COORDS: lambda ctx: (_FLOAT, ctx.texcoord),
    c.GL_MAX_TEXTURE_SIZE: lambda ctx: (_INT, 16384),
    c.GL_TEXTURE_COORD_ARRAY_SIZE: lambda ctx: (_INT, _array_field(ctx, c.GL_TEXTURE_COORD_ARRAY, "size", 4)),
    c.GL_TEXTURE_COORD_ARRAY_TYPE: lambda ctx: (_INT, _array_field(ctx, c.GL_TEXTURE_COORD_ARRAY, "gl_type",
                                                                   c.GL_FLOAT)),
    c.GL_TEXTURE_COORD_ARRAY_STRIDE: lambda ctx: (_INT, _array_field(ctx, c.GL_TEXTURE_COORD_ARRAY, "stride", 0)),
}
for _cap in CAPABILITIES:
    _QUERIES[_cap] = (lambda cap: lambda ctx: (_BOOL, ctx.enabled[cap]))(_cap)
for _cap in CLIENT_ARRAYS:
    _QUERIES[_cap] = (lambda cap: lambda ctx: (_BOOL, ctx.client_enabled[cap]))(_cap)
for _hint in _HINTS:
    _QUERIES[_hint] = (lambda h: lambda ctx: (_INT, ctx.hints.get(h, c.GL_DONT_CARE)))(_hint)

def _array_field(ctx, which, field, default):
    spec = ctx.arrays.get(which)
    return default if spec is None else getattr(spec, field)

def _query(ctx, pname):
    kind, value = _QUERIES[lookup(_QUERIES, pname)](ctx)
    return kind, np.asarray(value, dtype=np.float64)

def _shape(values: np.ndarray, dtype):
    out = values.astype(dtype)
    return out[()] if out.ndim == 0 else out

def _to_int(kind, values: np.ndarray) -> np.ndarray:
    if kind in (_NORM, "matrix"):
        # GL's rule for colours, depths and normals: [-1, 1] onto the int32 range.
        return np.trunc(np.clip(values, -1.0, 1.0) * 2147483647.0)
    if kind == _FLOAT:
        return np.trunc(values + np.copysign(0.5, values))
    return values

@gl_function()
def glGetIntegerv(ctx, pname):
    kind, values = _query(ctx, pname)
    return _shape(_to_int(kind, values), np.int32)

@gl_function()
def glGetFloatv(ctx, pname):
    return _shape(_query(ctx, pname)[1], np.float32)

@gl_function()
def glGetDoublev(ctx, pname):
    return _shape(_query(ctx, pname)[1], np.float64)

@gl_function()
def glGetBooleanv(ctx, pname):
    return _shape(_query(ctx, pname)[1] != 0, np.uint8)

glGetInteger = glGetIntegerv
glGetFloat = glGetFloatv
glGetDouble = glGetDoublev
glGetBoolean = glGetBooleanv

