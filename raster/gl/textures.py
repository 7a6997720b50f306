"""Texturing through PyOpenGL's names: texture objects, images, parameters, the
environment, coordinate generation, and the current texture coordinate.

Texture objects hold a ``raster.texture.Texture`` (levels in GL's bottom-up
row order, GL's parameters); ``raster.gl.texstate`` keeps the context's part
and builds the ``TextureState`` a draw is rendered with.  Every call that
changes texture state first sends a pending textured batch through the
pipeline (the batch reads the texture object when it is drawn), so a bind,
an image, a parameter or an environment change splits batches while an
untextured batch is left alone.
"""

from __future__ import annotations

import numbers

import numpy as np

from ..texture import MAX_LEVELS, MAX_SIZE, glu_build_mipmaps
from . import constants as c
from . import context as _context
from .context import ClientArray
from .entry import Invalid, enum, gl_function, lookup, non_negative, raise_pending
from .errors import NoContext
from .texstate import BASE_FORMATS, COORDS, ENV_MODES, GEN_MODES, TextureObject

__all__ = [
    "glGenTextures", "glBindTexture", "glDeleteTextures", "glIsTexture",
    "glTexImage2D", "glTexSubImage2D", "gluBuild2DMipmaps", "glGetTexImage",
    "glTexParameteri", "glTexParameterf", "glTexParameteriv", "glTexParameterfv", "glTexParameter",
    "glGetTexParameteriv", "glGetTexParameterfv", "glGetTexLevelParameteriv", "glGetTexLevelParameterfv",
    "glTexEnvi", "glTexEnvf", "glTexEnviv", "glTexEnvfv", "glGetTexEnviv", "glGetTexEnvfv",
    "glTexGeni", "glTexGenf", "glTexGend", "glTexGeniv", "glTexGenfv", "glTexGendv",
    "glGetTexGeniv", "glGetTexGenfv", "glGetTexGendv",
    "glTexCoord1f", "glTexCoord1d", "glTexCoord2f", "glTexCoord2d", "glTexCoord3f", "glTexCoord3d",
    "glTexCoord4f", "glTexCoord4d", "glTexCoord1fv", "glTexCoord1dv", "glTexCoord2fv", "glTexCoord2dv",
    "glTexCoord3fv", "glTexCoord3dv", "glTexCoord4fv", "glTexCoord4dv",
    "glTexCoordPointer", "glTexCoordPointerf", "glTexCoordPointerd",
]


def _changing(ctx) -> None:
    """About to change texture state: draw a pending textured batch first."""
    key = ctx._batch_key
    if key is not None and key[-1] is not None:
        ctx.flush()
    ctx.tex.serial += 1


def _target(target) -> None:
    if enum(target) != c.GL_TEXTURE_2D:
        if enum(target) == c.GL_TEXTURE_1D:
            raise NotImplementedError("raster.gl has 2-D textures only (GL_TEXTURE_1D is outside its subset)")
        raise Invalid(c.GL_INVALID_ENUM)


# -- texture objects -------------------------------------------------------------------


@gl_function()
def glGenTextures(ctx, n):
    """``n`` unused names: one as an int (np.uint32), several as an array, as PyOpenGL returns them."""
    n = enum(n)
    if n < 0:
        raise Invalid(c.GL_INVALID_VALUE)
    t = ctx.tex
    names = []
    while len(names) < n:
        name = t.next_name
        t.next_name += 1
        if name not in t.names and name not in t.objects:
            names.append(name)
    t.names.update(names)
    out = np.array(names, dtype=np.uint32)
    return out[0] if n == 1 else out


@gl_function()
def glBindTexture(ctx, target, texture):
    _target(target)
    name = enum(texture)
    if name < 0:
        raise Invalid(c.GL_INVALID_VALUE)
    t = ctx.tex
    if name == t.bound:
        return
    _changing(ctx)
    if name not in t.objects:
        t.objects[name] = TextureObject()  # a name need not come from glGenTextures in GL 1.x
        t.names.add(name)
    t.bound = name


def _names(textures, n=None):
    a = np.ravel(np.asarray(textures if not isinstance(textures, numbers.Integral) else [textures]))
    if n is not None:
        a = a[:n]
    return [int(v) for v in a]


@gl_function()
def glDeleteTextures(ctx, *args):
    """glDeleteTextures(textures) as PyOpenGL, or glDeleteTextures(n, textures) as C."""
    if len(args) == 1:
        names = _names(args[0])
    elif len(args) == 2:
        n = enum(args[0])
        if n < 0:
            raise Invalid(c.GL_INVALID_VALUE)
        names = _names(args[1], n)
    else:
        raise TypeError("glDeleteTextures takes (textures) or (n, textures)")
    t = ctx.tex
    for name in names:
        if name == 0:
            continue
        if name in t.objects or name in t.names:
            _changing(ctx)
            t.objects.pop(name, None)
            t.names.discard(name)
            if t.bound == name:
                t.bound = 0  # deleting the bound texture binds the default one


@gl_function()
def glIsTexture(ctx, texture):
    """True once a name has been bound (not merely generated), as GL says."""
    name = enum(texture)
    return bool(name != 0 and name in ctx.tex.objects)


# -- images ------------------------------------------------------------------------------

_FORMATS = {c.GL_LUMINANCE: 1, c.GL_LUMINANCE_ALPHA: 2, c.GL_RGB: 3, c.GL_RGBA: 4}
_OTHER_FORMATS = (c.GL_RED, c.GL_GREEN, c.GL_BLUE, c.GL_ALPHA, c.GL_DEPTH_COMPONENT)
_TYPES = {c.GL_UNSIGNED_BYTE: np.uint8, c.GL_FLOAT: np.float32}
_OTHER_TYPES = (c.GL_BYTE, c.GL_SHORT, c.GL_UNSIGNED_SHORT, c.GL_INT, c.GL_UNSIGNED_INT)


def _format_type(format, type):
    format, type = enum(format), enum(type)
    if format not in _FORMATS:
        if format in _OTHER_FORMATS:
            raise NotImplementedError("raster.gl takes texture images as GL_RGB, GL_RGBA, GL_LUMINANCE or "
                                      "GL_LUMINANCE_ALPHA only")
        raise Invalid(c.GL_INVALID_ENUM)
    if type not in _TYPES:
        if type in _OTHER_TYPES:
            raise NotImplementedError("raster.gl takes texture images as GL_UNSIGNED_BYTE or GL_FLOAT only")
        raise Invalid(c.GL_INVALID_ENUM)
    return _FORMATS[format], _TYPES[type]


def _unpack(ctx, pixels, width, height, comps, dtype) -> np.ndarray:
    """The (height, width, comps) image GL reads from ``pixels`` with GL_UNPACK_ALIGNMENT, rows as given."""
    if isinstance(pixels, (bytes, bytearray, memoryview)):
        flat = np.frombuffer(bytes(pixels), dtype=np.uint8)
    else:
        flat = np.ascontiguousarray(np.asarray(pixels, dtype=dtype)).reshape(-1).view(np.uint8)
    item = np.dtype(dtype).itemsize
    row = width * comps * item
    a = ctx.unpack_alignment
    stride = -(-row // a) * a
    need = (height - 1) * stride + row if height and width else 0
    if flat.size < need:
        # GL would read past the caller's memory (undefined; a crash in C): raster refuses.
        raise Invalid(c.GL_INVALID_OPERATION)
    rows = np.ndarray((height, row), dtype=np.uint8, buffer=flat, strides=(stride, 1)) if need else \
        np.zeros((height, row), np.uint8)
    img = np.ascontiguousarray(rows).view(dtype).reshape(height, width, comps)
    if dtype == np.float32 and not np.isfinite(img).all():
        img = np.nan_to_num(img, nan=0.0, posinf=1.0, neginf=0.0)
    return img


def _to_internal(img: np.ndarray, comps: int, base: str) -> np.ndarray:
    """Pixels of ``comps`` components as the internal format ``base`` keeps them (GL 3.6.5 / 3.8.1)."""
    one = np.float32(1.0) if img.dtype == np.float32 else np.uint8(255)
    h, w = img.shape[:2]
    rgba = np.empty((h, w, 4), img.dtype)
    if comps <= 2:
        rgba[..., :3] = img[..., :1]
        rgba[..., 3] = img[..., 1] if comps == 2 else one
    else:
        rgba[..., :3] = img[..., :3]
        rgba[..., 3] = img[..., 3] if comps == 4 else one
    if base == "L":
        return rgba[..., :1]
    if base == "LA":
        return rgba[..., [0, 3]]
    if base == "RGB":
        return rgba[..., :3]
    return rgba


def _internal_format(internalformat) -> int:
    fmt = enum(internalformat)
    if fmt not in BASE_FORMATS:
        raise Invalid(c.GL_INVALID_VALUE)
    return fmt


_MAX_LEVEL = MAX_LEVELS - 1


@gl_function()
def glTexImage2D(ctx, target, level, internalformat, width, height, border, format, type, pixels):
    _target(target)
    level, width, height, border = enum(level), enum(width), enum(height), enum(border)
    comps, dtype = _format_type(format, type)
    fmt = _internal_format(internalformat)
    if level < 0 or level > _MAX_LEVEL:
        raise Invalid(c.GL_INVALID_VALUE)
    if border not in (0, 1):
        raise Invalid(c.GL_INVALID_VALUE)
    if width < 0 or height < 0 or width > (MAX_SIZE >> level) or height > (MAX_SIZE >> level):
        raise Invalid(c.GL_INVALID_VALUE)
    if border == 1:
        raise NotImplementedError("raster.gl has no texture borders (border=1); use GL_TEXTURE_BORDER_COLOR")
    if pixels is None:
        img = np.zeros((height, width, comps), dtype)
    else:
        img = _unpack(ctx, pixels, width, height, comps, dtype)
    ctx.pack_alignment = 1  # PyOpenGL's image converter sets GL_PACK_ALIGNMENT to 1 (rankPacking)
    _changing(ctx)
    obj = ctx.tex.current
    if width == 0 or height == 0:
        obj.texture.set_level(level, None)
        obj.internal.pop(level, None)
        return
    obj.texture.set_level(level, _to_internal(img, comps, BASE_FORMATS[fmt]))
    obj.internal[level] = fmt


@gl_function()
def glTexSubImage2D(ctx, target, level, xoffset, yoffset, width, height, format, type, pixels):
    _target(target)
    level, x, y, width, height = enum(level), enum(xoffset), enum(yoffset), enum(width), enum(height)
    comps, dtype = _format_type(format, type)
    if level < 0 or level > _MAX_LEVEL:
        raise Invalid(c.GL_INVALID_VALUE)
    obj = ctx.tex.current
    lv = obj.texture._levels.get(level)
    if lv is None:
        raise Invalid(c.GL_INVALID_OPERATION)  # no image to update
    if width < 0 or height < 0 or x < 0 or y < 0 or x + width > lv.shape[1] or y + height > lv.shape[0]:
        raise Invalid(c.GL_INVALID_VALUE)
    img = _unpack(ctx, pixels, width, height, comps, dtype)
    ctx.pack_alignment = 1
    if width == 0 or height == 0:
        return
    _changing(ctx)
    obj.texture.set_sub_image(level, x, y, _to_internal(img, comps, BASE_FORMATS[obj.internal[level]]))


GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100900, 100901


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """GLU's mipmap builder: rescale to powers of two as libGLU does, then every level (0 on success)."""
    ctx = _context._current
    if ctx is None:
        raise NoContext("gluBuild2DMipmaps: no raster.gl context is current")
    width, height = enum(width), enum(height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    try:
        comps, dtype = _format_type(format, type)
        img = _unpack(ctx, data, width, height, comps, dtype)
    except Invalid:
        return GLU_INVALID_ENUM
    levels = glu_build_mipmaps(img)
    for i, lv in enumerate(levels):
        lv = lv.reshape(lv.shape[0], lv.shape[1], comps)
        h, w = lv.shape[:2]
        dt = c.GL_UNSIGNED_BYTE if lv.dtype == np.uint8 else c.GL_FLOAT
        saved = ctx.unpack_alignment
        ctx.unpack_alignment = 1  # GLU uploads its levels tightly packed
        try:
            glTexImage2D(target, i, internalFormat, w, h, 0, format, dt, np.ascontiguousarray(lv))
        finally:
            ctx.unpack_alignment = saved
    return 0


_OUT_FORMATS = {c.GL_RGBA: (0, 1, 2, 3), c.GL_RGB: (0, 1, 2), c.GL_LUMINANCE: (0,),
                c.GL_LUMINANCE_ALPHA: (0, 3), c.GL_RED: (0,), c.GL_GREEN: (1,), c.GL_BLUE: (2,),
                c.GL_ALPHA: (3,)}


@gl_function()
def glGetTexImage(ctx, target, level, format, type, outputType=bytes):
    """A level's texels, bottom-up rows: bytes (GL_UNSIGNED_BYTE) or a float32 array, as glReadPixels."""
    _target(target)
    level, format, type = enum(level), enum(format), enum(type)
    chans = _OUT_FORMATS[lookup(_OUT_FORMATS, format)]
    lookup(_TYPES, type)
    if level < 0 or level > _MAX_LEVEL:
        raise Invalid(c.GL_INVALID_VALUE)
    obj = ctx.tex.current
    lv = obj.texture.level(level)
    if lv is None:
        return b"" if type == c.GL_UNSIGNED_BYTE else np.zeros((0,), np.float32)
    base = BASE_FORMATS[obj.internal[level]]
    f = lv.astype(np.float32) / np.float32(255.0) if lv.dtype == np.uint8 else lv.astype(np.float32)
    if base in ("L", "LA"):  # luminance reads back in red, as GL's conversion does (L -> R)
        f[..., 1:3] = 0.0
    if base in ("L", "RGB"):
        f[..., 3] = 1.0
    if format == c.GL_LUMINANCE or format == c.GL_LUMINANCE_ALPHA:
        f = f.copy()
        f[..., 0] = np.clip(f[..., 0] + f[..., 1] + f[..., 2], 0.0, 1.0)
    out = f[..., list(chans)]
    if type == c.GL_UNSIGNED_BYTE:
        return np.rint(out * 255.0).astype(np.uint8).tobytes()
    h, w = out.shape[:2]
    return np.ascontiguousarray(out, dtype=np.float32).reshape(w, h, -1).squeeze() if len(chans) == 1 else \
        np.ascontiguousarray(out, dtype=np.float32).reshape(w, h, len(chans))


# -- parameters --------------------------------------------------------------------------

_FILTERS = {c.GL_NEAREST: "nearest", c.GL_LINEAR: "linear",
            c.GL_NEAREST_MIPMAP_NEAREST: "nearest_mipmap_nearest", c.GL_LINEAR_MIPMAP_NEAREST: "linear_mipmap_nearest",
            c.GL_NEAREST_MIPMAP_LINEAR: "nearest_mipmap_linear", c.GL_LINEAR_MIPMAP_LINEAR: "linear_mipmap_linear"}
_MAG = {c.GL_NEAREST: "nearest", c.GL_LINEAR: "linear"}
_WRAPS = {c.GL_REPEAT: "repeat", c.GL_CLAMP: "clamp", c.GL_CLAMP_TO_EDGE: "clamp_to_edge",
          c.GL_MIRRORED_REPEAT: "mirrored_repeat"}
_ENUM_NAMES = {v: k for k, v in {**_FILTERS, **_WRAPS}.items()}
_TEX_PARAMS = (c.GL_TEXTURE_MIN_FILTER, c.GL_TEXTURE_MAG_FILTER, c.GL_TEXTURE_WRAP_S, c.GL_TEXTURE_WRAP_T,
               c.GL_TEXTURE_BORDER_COLOR, c.GL_TEXTURE_MIN_LOD, c.GL_TEXTURE_MAX_LOD, c.GL_TEXTURE_BASE_LEVEL,
               c.GL_TEXTURE_MAX_LEVEL, c.GL_TEXTURE_PRIORITY)


def _int_color(v) -> float:
    return (2.0 * float(v) + 1.0) / 4294967295.0  # GL's signed-integer colour mapping


def _values(params, integer: bool):
    if isinstance(params, numbers.Number):
        vals = [params]
    else:
        vals = list(np.ravel(np.asarray(params)))
    return [int(v) if integer else float(np.float32(v)) for v in vals]


def _tex_parameter(ctx, target, pname, vals, integer: bool):
    _target(target)
    pname = lookup(_TEX_PARAMS, pname)
    tex = ctx.tex.current.texture
    obj = ctx.tex.current
    if pname == c.GL_TEXTURE_BORDER_COLOR:
        if len(vals) < 4:
            raise Invalid(c.GL_INVALID_ENUM)  # a scalar call cannot set a vector parameter
        col = [_int_color(v) if integer else v for v in vals[:4]]
        _changing(ctx)
        tex.border_color = tuple(min(max(x, 0.0), 1.0) if x == x else 0.0 for x in col)
        return
    v = vals[0]
    if pname in (c.GL_TEXTURE_MIN_FILTER, c.GL_TEXTURE_MAG_FILTER, c.GL_TEXTURE_WRAP_S, c.GL_TEXTURE_WRAP_T):
        e = int(v)
        if e != v:
            raise Invalid(c.GL_INVALID_ENUM)
        table = {c.GL_TEXTURE_MIN_FILTER: _FILTERS, c.GL_TEXTURE_MAG_FILTER: _MAG}.get(pname, _WRAPS)
        if e not in table:
            raise Invalid(c.GL_INVALID_ENUM)
        if getattr(tex, _ATTR[pname]) == table[e]:
            return
        _changing(ctx)
        setattr(tex, _ATTR[pname], table[e])
    elif pname in (c.GL_TEXTURE_MIN_LOD, c.GL_TEXTURE_MAX_LOD):
        v = float(v)
        if v != v:
            raise Invalid(c.GL_INVALID_VALUE)
        _changing(ctx)
        setattr(tex, _ATTR[pname], min(max(v, -3.4e38), 3.4e38))
    elif pname in (c.GL_TEXTURE_BASE_LEVEL, c.GL_TEXTURE_MAX_LEVEL):
        iv = int(round(v)) if not integer else int(v)
        if iv < 0:
            raise Invalid(c.GL_INVALID_VALUE)
        _changing(ctx)
        setattr(tex, _ATTR[pname], iv)
    else:  # GL_TEXTURE_PRIORITY: kept, clamped to [0, 1]
        obj.priority = min(max(float(v), 0.0), 1.0)


_ATTR = {c.GL_TEXTURE_MIN_FILTER: "min_filter", c.GL_TEXTURE_MAG_FILTER: "mag_filter",
         c.GL_TEXTURE_WRAP_S: "wrap_s", c.GL_TEXTURE_WRAP_T: "wrap_t", c.GL_TEXTURE_MIN_LOD: "min_lod",
         c.GL_TEXTURE_MAX_LOD: "max_lod", c.GL_TEXTURE_BASE_LEVEL: "base_level",
         c.GL_TEXTURE_MAX_LEVEL: "max_level"}


@gl_function()
def glTexParameteri(ctx, target, pname, param):
    _tex_parameter(ctx, target, pname, [int(enum(param))], True)


@gl_function()
def glTexParameterf(ctx, target, pname, param):
    _tex_parameter(ctx, target, pname, [float(np.float32(param))], False)


@gl_function()
def glTexParameteriv(ctx, target, pname, params):
    _tex_parameter(ctx, target, pname, _values(params, True), True)


@gl_function()
def glTexParameterfv(ctx, target, pname, params):
    _tex_parameter(ctx, target, pname, _values(params, False), False)


def glTexParameter(target, pname, parameter):
    """PyOpenGL's dispatcher: a sequence goes to glTexParameterfv, an int to ...i, a float to ...f."""
    if isinstance(parameter, numbers.Integral):
        return glTexParameteri(target, pname, parameter)
    if isinstance(parameter, numbers.Real):
        return glTexParameterf(target, pname, parameter)
    return glTexParameterfv(target, pname, parameter)


def _tex_parameter_value(ctx, target, pname):
    _target(target)
    pname = lookup(_TEX_PARAMS, pname)
    obj = ctx.tex.current
    tex = obj.texture
    if pname == c.GL_TEXTURE_BORDER_COLOR:
        return "color", tex.border_color
    if pname in (c.GL_TEXTURE_MIN_FILTER, c.GL_TEXTURE_MAG_FILTER, c.GL_TEXTURE_WRAP_S, c.GL_TEXTURE_WRAP_T):
        return "enum", _ENUM_NAMES[getattr(tex, _ATTR[pname])]
    if pname == c.GL_TEXTURE_PRIORITY:
        return "float", obj.priority
    kind = "int" if pname in (c.GL_TEXTURE_BASE_LEVEL, c.GL_TEXTURE_MAX_LEVEL) else "float"
    return kind, getattr(tex, _ATTR[pname])


def _as_int(kind, value):
    if kind == "color":
        return np.array([np.trunc(np.clip(v, -1.0, 1.0) * 2147483647.0) for v in value], dtype=np.int32)
    if kind == "float":
        v = float(value)
        return np.int32(max(min(np.trunc(v + np.copysign(0.5, v)), 2147483647), -2147483648))
    return np.int32(value)


@gl_function()
def glGetTexParameteriv(ctx, target, pname):
    return _as_int(*_tex_parameter_value(ctx, target, pname))


@gl_function()
def glGetTexParameterfv(ctx, target, pname):
    kind, value = _tex_parameter_value(ctx, target, pname)
    if kind == "color":
        return np.array(value, dtype=np.float32)
    return np.float32(value)


_LEVEL_PARAMS = (c.GL_TEXTURE_WIDTH, c.GL_TEXTURE_HEIGHT, c.GL_TEXTURE_INTERNAL_FORMAT, c.GL_TEXTURE_BORDER)


def _level_parameter(ctx, target, level, pname):
    _target(target)
    level = enum(level)
    pname = lookup(_LEVEL_PARAMS, pname)
    if level < 0 or level > _MAX_LEVEL:
        raise Invalid(c.GL_INVALID_VALUE)
    obj = ctx.tex.current
    lv = obj.texture._levels.get(level)
    if pname == c.GL_TEXTURE_WIDTH:
        return 0 if lv is None else lv.shape[1]
    if pname == c.GL_TEXTURE_HEIGHT:
        return 0 if lv is None else lv.shape[0]
    if pname == c.GL_TEXTURE_INTERNAL_FORMAT:
        return obj.internal.get(level, 1)  # GL's initial value is 1
    return 0


@gl_function()
def glGetTexLevelParameteriv(ctx, target, level, pname):
    return np.int32(_level_parameter(ctx, target, level, pname))


@gl_function()
def glGetTexLevelParameterfv(ctx, target, level, pname):
    return np.float32(_level_parameter(ctx, target, level, pname))


# -- environment -------------------------------------------------------------------------


def _tex_env(ctx, target, pname, vals, integer: bool):
    if enum(target) != c.GL_TEXTURE_ENV:
        raise Invalid(c.GL_INVALID_ENUM)
    pname = lookup((c.GL_TEXTURE_ENV_MODE, c.GL_TEXTURE_ENV_COLOR), pname)
    t = ctx.tex
    if pname == c.GL_TEXTURE_ENV_MODE:
        mode = int(vals[0])
        if mode != vals[0] or mode not in ENV_MODES:
            raise Invalid(c.GL_INVALID_ENUM)
        if mode != t.env_mode:
            _changing(ctx)
            t.env_mode = mode
        return
    if len(vals) < 4:
        raise Invalid(c.GL_INVALID_ENUM)
    col = [_int_color(v) if integer else float(v) for v in vals[:4]]
    col = tuple(min(max(x, 0.0), 1.0) if x == x else 0.0 for x in col)
    if col != t.env_color:
        _changing(ctx)
        t.env_color = col


@gl_function()
def glTexEnvi(ctx, target, pname, param):
    _tex_env(ctx, target, pname, [int(enum(param))], True)


@gl_function()
def glTexEnvf(ctx, target, pname, param):
    _tex_env(ctx, target, pname, [float(np.float32(param))], False)


@gl_function()
def glTexEnviv(ctx, target, pname, params):
    _tex_env(ctx, target, pname, _values(params, True), True)


@gl_function()
def glTexEnvfv(ctx, target, pname, params):
    _tex_env(ctx, target, pname, _values(params, False), False)



def _env_value(ctx, target, pname):
    if enum(target) != c.GL_TEXTURE_ENV:
        raise Invalid(c.GL_INVALID_ENUM)
    pname = lookup((c.GL_TEXTURE_ENV_MODE, c.GL_TEXTURE_ENV_COLOR), pname)
    return ctx.tex.env_mode if pname == c.GL_TEXTURE_ENV_MODE else ctx.tex.env_color


@gl_function()
def glGetTexEnviv(ctx, target, pname):
    v = _env_value(ctx, target, pname)
    if isinstance(v, tuple):
        return np.array([np.trunc(x * 2147483647.0) for x in v], dtype=np.int32)
    return np.int32(v)


@gl_function()
def glGetTexEnvfv(ctx, target, pname):
    v = _env_value(ctx, target, pname)
    return np.array(v, dtype=np.float32) if isinstance(v, tuple) else np.float32(v)


# -- coordinate generation ------------------------------------------------------------------


def _tex_gen(ctx, coord, pname, vals, rounding):
    coord = enum(coord)
    if coord not in COORDS:
        raise Invalid(c.GL_INVALID_ENUM)
    k = COORDS.index(coord)
    pname = lookup((c.GL_TEXTURE_GEN_MODE, c.GL_OBJECT_PLANE, c.GL_EYE_PLANE), pname)
    t = ctx.tex
    if pname == c.GL_TEXTURE_GEN_MODE:
        mode = int(vals[0])
        if mode != vals[0] or mode not in GEN_MODES:
            raise Invalid(c.GL_INVALID_ENUM)
        if mode == c.GL_SPHERE_MAP and k >= 2:
            raise Invalid(c.GL_INVALID_ENUM)  # sphere mapping generates s and t only
        if mode != t.gen_mode[k]:
            _changing(ctx)
            t.gen_mode[k] = mode
        return
    if len(vals) < 4:
        raise Invalid(c.GL_INVALID_ENUM)
    plane = np.array([rounding(v) for v in vals[:4]], dtype=np.float64)
    if pname == c.GL_OBJECT_PLANE:
        _changing(ctx)
        t.object_plane[k] = tuple(float(x) for x in plane)
        return
    # GL: the plane times the inverse of the modelview current now, kept in eye space.
    try:
        inv = np.linalg.inv(ctx.modelview)
    except np.linalg.LinAlgError:
        inv = np.linalg.pinv(ctx.modelview)
    _changing(ctx)
    t.eye_plane[k] = tuple(float(x) for x in plane @ inv)


def _f32(v):
    return float(np.float32(v))


@gl_function()
def glTexGeni(ctx, coord, pname, param):
    _tex_gen(ctx, coord, pname, [int(enum(param))], float)


@gl_function()
def glTexGenf(ctx, coord, pname, param):
    _tex_gen(ctx, coord, pname, [_f32(param)], _f32)


@gl_function()
def glTexGend(ctx, coord, pname, param):
    _tex_gen(ctx, coord, pname, [float(param)], float)


@gl_function()
def glTexGeniv(ctx, coord, pname, params):
    _tex_gen(ctx, coord, pname, _values(params, True), float)


@gl_function()
def glTexGenfv(ctx, coord, pname, params):
    _tex_gen(ctx, coord, pname, _values(params, False), _f32)


@gl_function()
def glTexGendv(ctx, coord, pname, params):
    vals = [float(v) for v in np.ravel(np.asarray(params, dtype=np.float64))] \
        if not isinstance(params, numbers.Number) else [float(params)]
    _tex_gen(ctx, coord, pname, vals, float)



def _gen_value(ctx, coord, pname):
    coord = enum(coord)
    if coord not in COORDS:
        raise Invalid(c.GL_INVALID_ENUM)
    k = COORDS.index(coord)
    pname = lookup((c.GL_TEXTURE_GEN_MODE, c.GL_OBJECT_PLANE, c.GL_EYE_PLANE), pname)
    t = ctx.tex
    if pname == c.GL_TEXTURE_GEN_MODE:
        return t.gen_mode[k]
    return t.object_plane[k] if pname == c.GL_OBJECT_PLANE else t.eye_plane[k]


@gl_function()
def glGetTexGeniv(ctx, coord, pname):
    v = _gen_value(ctx, coord, pname)
    if isinstance(v, tuple):
        return np.array([np.trunc(x + np.copysign(0.5, x)) for x in v], dtype=np.int32)
    return np.int32(v)


@gl_function()
def glGetTexGenfv(ctx, coord, pname):
    v = _gen_value(ctx, coord, pname)
    return np.array(v, dtype=np.float32) if isinstance(v, tuple) else np.float32(v)


@gl_function()
def glGetTexGendv(ctx, coord, pname):
    v = _gen_value(ctx, coord, pname)
    return np.array(v, dtype=np.float64) if isinstance(v, tuple) else np.float64(v)


# -- the current texture coordinate ------------------------------------------------------------


def _no_context():
    raise NoContext("no raster.gl context is current")


def _texcoord(tc, operation, args):
    ctx = _context._current or _no_context()
    ctx.texcoord = tc
    if ctx.in_begin:
        ctx.begin_texcoord_changes.append((len(ctx.begin_positions), tc))
    elif ctx.error:
        raise_pending(ctx, operation, args)


def glTexCoord1f(s):
    _texcoord((float(s), 0.0, 0.0, 1.0), glTexCoord1f, (s,))


def glTexCoord2f(s, t):
    ctx = _context._current or _no_context()
    tc = (float(s), float(t), 0.0, 1.0)
    ctx.texcoord = tc
    if ctx.in_begin:
        ctx.begin_texcoord_changes.append((len(ctx.begin_positions), tc))
    elif ctx.error:
        raise_pending(ctx, glTexCoord2f, (s, t))


def glTexCoord3f(s, t, r):
    _texcoord((float(s), float(t), float(r), 1.0), glTexCoord3f, (s, t, r))


def glTexCoord4f(s, t, r, q):
    _texcoord((float(s), float(t), float(r), float(q)), glTexCoord4f, (s, t, r, q))


def glTexCoord1fv(v):
    (s,) = v
    _texcoord((float(s), 0.0, 0.0, 1.0), glTexCoord1fv, (v,))


def glTexCoord2fv(v):
    s, t = v
    _texcoord((float(s), float(t), 0.0, 1.0), glTexCoord2fv, (v,))


def glTexCoord3fv(v):
    s, t, r = v
    _texcoord((float(s), float(t), float(r), 1.0), glTexCoord3fv, (v,))


def glTexCoord4fv(v):
    s, t, r, q = v
    _texcoord((float(s), float(t), float(r), float(q)), glTexCoord4fv, (v,))


glTexCoord1d, glTexCoord2d, glTexCoord3d, glTexCoord4d = glTexCoord1f, glTexCoord2f, glTexCoord3f, glTexCoord4f
glTexCoord1dv, glTexCoord2dv, glTexCoord3dv, glTexCoord4dv = glTexCoord1fv, glTexCoord2fv, glTexCoord3fv, glTexCoord4fv


# -- glTexCoordPointer ------------------------------------------------------------------------

TEXCOORD_TYPES = {c.GL_SHORT: np.int16, c.GL_INT: np.int32, c.GL_FLOAT: np.float32, c.GL_DOUBLE: np.float64}


@gl_function()
def glTexCoordPointer(ctx, size, type, stride, pointer):
    size, gl_type, stride = enum(size), enum(type), enum(stride)
    if size not in (1, 2, 3, 4):
        raise Invalid(c.GL_INVALID_VALUE)
    non_negative(stride)
    dtype = TEXCOORD_TYPES[lookup(TEXCOORD_TYPES, gl_type)]
    if pointer is None or isinstance(pointer, int):
        raise TypeError("raster.gl has no buffer objects: pass the array itself as the pointer")
    _context.keep_pointer(ctx, c.GL_TEXTURE_COORD_ARRAY,
                          ClientArray(size, gl_type, stride, np.ravel(np.asarray(pointer, dtype=dtype))))


def _typed(name, gl_type, dtype):
    def pointer_call(array):
        a = np.asarray(array, dtype=dtype)
        size = a.shape[-1] if a.ndim > 1 else 2
        return glTexCoordPointer(size, gl_type, 0, a)

    pointer_call.__name__ = pointer_call.__qualname__ = name
    pointer_call.__doc__ = f"{name}(array): glTexCoordPointer with size from array.shape[-1], as PyOpenGL's."
    return pointer_call


glTexCoordPointerf = _typed("glTexCoordPointerf", c.GL_FLOAT, np.float32)
glTexCoordPointerd = _typed("glTexCoordPointerd", c.GL_DOUBLE, np.float64)
