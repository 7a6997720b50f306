"""Lighting calls: glLight*, glLightModel*, glMaterial*, glColorMaterial and their queries.

Values, errors and conversions are those of Mesa 22.3 behind PyOpenGL
(observed, and GL 2.1's section 2.14 where the two agree):

- ``glLightfv(GL_POSITION)`` takes the position through the modelview
  current at the call (whatever the matrix mode), in float64, and keeps it
  in eye space; ``GL_SPOT_DIRECTION`` goes through the modelview's upper
  3x3.  Later modelview changes do not move a light: a light set before
  ``gluLookAt`` is fixed to the eye, after it to the world, after an
  object's transforms to the object.
- GL_INVALID_ENUM for a light outside GL_LIGHT0..GL_LIGHT7, an unknown
  parameter, face or mode (``glGetMaterial`` takes GL_FRONT or GL_BACK
  only, and not GL_AMBIENT_AND_DIFFUSE); GL_INVALID_VALUE for a spot
  cutoff outside [0, 90] other than 180, a spot exponent or shininess
  outside [0, 128], a negative attenuation.  raster also rejects NaN there
  (GL_INVALID_VALUE; Mesa's comparisons let NaN through).
- The ``f`` calls round to float32 as the C calls do.  The ``i`` calls map
  colours as GL maps signed integers, ``(2c + 1) / (2^32 - 1)``, and take
  other values as they are.  Fewer values than a parameter has are padded
  with 0, as Mesa's scalar calls pad them (``glLightf(light, GL_AMBIENT,
  0.5)`` sets (0.5, 0, 0, 0)); extra values are ignored.
- ``glMaterial*`` is allowed between glBegin and glEnd and applies from the
  next vertex on (``raster.gl.geometry``); while GL_COLOR_MATERIAL is on,
  ``glMaterial`` of a tracked colour is ignored, as Mesa ignores it, and
  ``glGetMaterial`` reads the current colour there.
- ``glGet{Light,Material}iv`` convert as Mesa does: colours onto the int32
  range (truncated), shininess and colour indexes rounded, positions,
  directions, spot and attenuation values truncated.
"""

from __future__ import annotations

import array
import math
from dataclasses import replace

import numpy as np

from . import constants as c
from . import lightstate
from .entry import Invalid, gl_function, lookup

__all__ = [
    "glLightf", "glLighti", "glLightfv", "glLightiv", "glLight", "glGetLightfv", "glGetLightiv",
    "glLightModelf", "glLightModeli", "glLightModelfv", "glLightModeliv",
    "glMaterialf", "glMateriali", "glMaterialfv", "glMaterialiv", "glMaterial",
    "glGetMaterialfv", "glGetMaterialiv", "glColorMaterial",
]

_INT_SCALE = 4294967295.0  # 2^32 - 1
_SEQUENCES = (tuple, list)
_NUMBERS = (float, int)


def _values(params, count: int) -> list:
    """``count`` numbers from a scalar or sequence, padded with 0 (see the module docstring)."""
    a = np.ravel(np.asarray(params))
    out = [a[i].item() for i in range(min(count, a.size))]
    return out + [0] * (count - len(out))


def _floats(params, count: int) -> tuple:
    if type(params) in _SEQUENCES and len(params) >= count:
        # The common call, a tuple or list of Python numbers: rounded to float32 by the array's
        # C conversion, as NumPy rounds them (0.5 us against 8.6 us for the general path).
        head = params if len(params) == count else params[:count]
        if all(type(v) in _NUMBERS for v in head):
            return tuple(array.array("f", head))
    elif type(params) in _NUMBERS:  # glMaterialf's and glLightf's one number
        return tuple(array.array("f", (params,))) + (0.0,) * (count - 1)
    return lightstate.f32(np.asarray(_values(params, count), dtype=np.float64))


def _int_colors(params, count: int = 4) -> tuple:
    """Signed integers to colours as GL maps them: (2c + 1) / (2^32 - 1)."""
    return lightstate.f32([(2.0 * int(v) + 1.0) / _INT_SCALE for v in _values(params, count)])


def _int_values(params, count: int) -> tuple:
    return lightstate.f32([float(int(v)) for v in _values(params, count)])


def _in_range(v: float, lo: float, hi: float) -> bool:
    return not math.isnan(v) and lo <= v <= hi


# -- glLight -------------------------------------------------------------------------------

_LIGHT_COLORS = {c.GL_AMBIENT: "ambient", c.GL_DIFFUSE: "diffuse", c.GL_SPECULAR: "specular"}
_ATTENUATION = {c.GL_CONSTANT_ATTENUATION: 0, c.GL_LINEAR_ATTENUATION: 1, c.GL_QUADRATIC_ATTENUATION: 2}
_LIGHT_SIZES = {c.GL_AMBIENT: 4, c.GL_DIFFUSE: 4, c.GL_SPECULAR: 4, c.GL_POSITION: 4, c.GL_SPOT_DIRECTION: 3,
                c.GL_SPOT_EXPONENT: 1, c.GL_SPOT_CUTOFF: 1, c.GL_CONSTANT_ATTENUATION: 1,
                c.GL_LINEAR_ATTENUATION: 1, c.GL_QUADRATIC_ATTENUATION: 1}


def _light_index(light) -> int:
    return lookup(lightstate.LIGHTS, light) - c.GL_LIGHT0


def _set_light(ctx, light, pname, values: tuple) -> None:
    """``values`` (as many as ``pname`` has, floats) into light ``light``, validated first."""
    i = _light_index(light)
    pname = lookup(_LIGHT_SIZES, pname)
    src = ctx.lights[i]
    if pname in _LIGHT_COLORS:
        new = {_LIGHT_COLORS[pname]: values}
    elif pname == c.GL_POSITION:
        with np.errstate(all="ignore"):  # non-finite values give non-finite lights, as on Mesa
            eye = ctx.modelview @ np.asarray(values, dtype=np.float64)
        new = {"position": tuple(float(v) for v in eye)}
    elif pname == c.GL_SPOT_DIRECTION:
        with np.errstate(all="ignore"):
            eye = ctx.modelview[:3, :3] @ np.asarray(values, dtype=np.float64)
        new = {"spot_direction": tuple(float(v) for v in eye)}
    elif pname == c.GL_SPOT_EXPONENT:
        if not _in_range(values[0], 0.0, 128.0):
            raise Invalid(c.GL_INVALID_VALUE)
        new = {"spot_exponent": values[0]}
    elif pname == c.GL_SPOT_CUTOFF:
        v = values[0]
        if not (_in_range(v, 0.0, 90.0) or v == 180.0):
            raise Invalid(c.GL_INVALID_VALUE)
        new = {"spot_cutoff": v}
    else:
        if not _in_range(values[0], 0.0, math.inf):
            raise Invalid(c.GL_INVALID_VALUE)
        att = list(src.attenuation)
        att[_ATTENUATION[pname]] = values[0]
        new = {"attenuation": tuple(att)}
    ctx.lights[i] = replace(src, **new)
    ctx.lighting_changed()


def _light_values(light, pname, params, as_int: bool) -> tuple:
    _light_index(light)
    pname = lookup(_LIGHT_SIZES, pname)
    n = _LIGHT_SIZES[pname]
    if not as_int:
        return _floats(params, n)
    return _int_colors(params, n) if pname in _LIGHT_COLORS else _int_values(params, n)


@gl_function()
def glLightf(ctx, light, pname, param):
    _set_light(ctx, light, pname, _light_values(light, pname, param, False))


@gl_function()
def glLighti(ctx, light, pname, param):
    _set_light(ctx, light, pname, _light_values(light, pname, param, True))


@gl_function()
def glLightfv(ctx, light, pname, params):
    _set_light(ctx, light, pname, _light_values(light, pname, params, False))


@gl_function()
def glLightiv(ctx, light, pname, params):
    _set_light(ctx, light, pname, _light_values(light, pname, params, True))


glLight = glLightfv  # PyOpenGL's alias


def _get_light(ctx, light, pname):
    src = ctx.lights[_light_index(light)]
    pname = lookup(_LIGHT_SIZES, pname)
    if pname in _LIGHT_COLORS:
        return "color", getattr(src, _LIGHT_COLORS[pname])
    if pname == c.GL_POSITION:
        return "value", src.position
    if pname == c.GL_SPOT_DIRECTION:
        return "value", src.spot_direction
    if pname == c.GL_SPOT_EXPONENT:
        return "value", src.spot_exponent
    if pname == c.GL_SPOT_CUTOFF:
        return "value", src.spot_cutoff
    return "value", src.attenuation[_ATTENUATION[pname]]


def _as_float(values):
    out = np.asarray(values, dtype=np.float32)
    return out[()] if out.ndim == 0 else out


def _as_int(kind, values):
    v = np.asarray(values, dtype=np.float32).astype(np.float64)
    if kind == "color":  # onto the int32 range, truncated (Mesa's FLOAT_TO_INT)
        v = np.trunc(np.clip(v, -1.0, 1.0) * 2147483647.0)
    elif kind == "round":
        v = np.floor(v + 0.5)
    else:
        v = np.trunc(v)
    with np.errstate(invalid="ignore"):
        out = np.clip(np.nan_to_num(v), -2147483648.0, 2147483647.0).astype(np.int32)
    return out[()] if out.ndim == 0 else out


@gl_function()
def glGetLightfv(ctx, light, pname):
    return _as_float(_get_light(ctx, light, pname)[1])


@gl_function()
def glGetLightiv(ctx, light, pname):
    return _as_int(*_get_light(ctx, light, pname))


# -- glLightModel ----------------------------------------------------------------------------

_MODEL_PARAMS = (c.GL_LIGHT_MODEL_AMBIENT, c.GL_LIGHT_MODEL_LOCAL_VIEWER, c.GL_LIGHT_MODEL_TWO_SIDE,
                 c.GL_LIGHT_MODEL_COLOR_CONTROL)


def _set_model(ctx, pname, values: tuple) -> None:
    pname = lookup(_MODEL_PARAMS, pname)
    if pname == c.GL_LIGHT_MODEL_AMBIENT:
        ctx.light_model_ambient = values
    elif pname == c.GL_LIGHT_MODEL_LOCAL_VIEWER:
        ctx.local_viewer = values[0] != 0.0
    elif pname == c.GL_LIGHT_MODEL_TWO_SIDE:
        ctx.two_side = values[0] != 0.0
    else:
        if values[0] == float(c.GL_SINGLE_COLOR):
            ctx.color_control = c.GL_SINGLE_COLOR
        elif values[0] == float(c.GL_SEPARATE_SPECULAR_COLOR):
            ctx.color_control = c.GL_SEPARATE_SPECULAR_COLOR
        else:
            raise Invalid(c.GL_INVALID_ENUM)
    ctx.lighting_changed()


def _model_values(pname, params, as_int: bool) -> tuple:
    pname = lookup(_MODEL_PARAMS, pname)
    n = 4 if pname == c.GL_LIGHT_MODEL_AMBIENT else 1
    if not as_int:
        return _floats(params, n)
    if pname == c.GL_LIGHT_MODEL_AMBIENT:
        return _int_colors(params, n)
    return tuple(float(int(v)) for v in _values(params, n))


@gl_function()
def glLightModelf(ctx, pname, param):
    _set_model(ctx, pname, _model_values(pname, param, False))


@gl_function()
def glLightModeli(ctx, pname, param):
    _set_model(ctx, pname, _model_values(pname, param, True))


@gl_function()
def glLightModelfv(ctx, pname, params):
    _set_model(ctx, pname, _model_values(pname, params, False))


@gl_function()
def glLightModeliv(ctx, pname, params):
    _set_model(ctx, pname, _model_values(pname, params, True))


# -- glMaterial --------------------------------------------------------------------------------

_MATERIAL_COLORS = {c.GL_EMISSION: ("emission",), c.GL_AMBIENT: ("ambient",), c.GL_DIFFUSE: ("diffuse",),
                    c.GL_SPECULAR: ("specular",), c.GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse")}
_MATERIAL_PARAMS = (*_MATERIAL_COLORS, c.GL_SHININESS, c.GL_COLOR_INDEXES)


def _material_changes(face, pname, params, as_int: bool) -> list:
    """[(face, field, value)] for one glMaterial call, validated."""
    face = lookup(lightstate.FACES, face)
    pname = lookup(_MATERIAL_PARAMS, pname)
    if pname in _MATERIAL_COLORS:
        value = _int_colors(params) if as_int else _floats(params, 4)
        return [(face, field, value) for field in _MATERIAL_COLORS[pname]]
    if pname == c.GL_SHININESS:
        v = (_int_values(params, 1) if as_int else _floats(params, 1))[0]
        if not _in_range(v, 0.0, 128.0):
            raise Invalid(c.GL_INVALID_VALUE)
        return [(face, "shininess", v)]
    return [(face, "color_indexes", _int_values(params, 3) if as_int else _floats(params, 3))]


def _material(ctx, face, pname, params, as_int: bool) -> None:
    changes = _material_changes(face, pname, params, as_int)
    if ctx.in_begin:  # from the next vertex on (raster.gl.geometry.glEnd)
        at = len(ctx.begin_positions)
        ctx.begin_material_changes.extend((at, *ch) for ch in changes)
        return
    skip = lightstate.tracked(ctx)
    for f, field, value in changes:
        if field == "color_indexes":
            for side in lightstate.faces_of(f):
                ctx.color_indexes[side] = value
        else:
            lightstate.set_material(ctx.materials, f, field, value, skip)
    ctx.lighting_changed()


@gl_function(in_begin=True)
def glMaterialf(ctx, face, pname, param):
    _material(ctx, face, pname, param, False)


@gl_function(in_begin=True)
def glMateriali(ctx, face, pname, param):
    _material(ctx, face, pname, param, True)


@gl_function(in_begin=True)
def glMaterialfv(ctx, face, pname, params):
    _material(ctx, face, pname, params, False)


@gl_function(in_begin=True)
def glMaterialiv(ctx, face, pname, params):
    _material(ctx, face, pname, params, True)


def glMaterial(faces, constant, *args):
    """glMaterialfv(faces, constant, args[0]) for one argument, else glMaterialf, as PyOpenGL's."""
    if len(args) == 1:
        return glMaterialfv(faces, constant, args[0])
    return glMaterialf(faces, constant, *args)


_GET_MATERIAL = {c.GL_EMISSION: "emission", c.GL_AMBIENT: "ambient", c.GL_DIFFUSE: "diffuse",
                 c.GL_SPECULAR: "specular", c.GL_SHININESS: "shininess", c.GL_COLOR_INDEXES: "color_indexes"}


def _get_material(ctx, face, pname):
    face = lookup((c.GL_FRONT, c.GL_BACK), face)
    field = _GET_MATERIAL[lookup(_GET_MATERIAL, pname)]
    if field == "color_indexes":
        return "round", ctx.color_indexes[face]
    lightstate.sync_color_material(ctx)
    value = getattr(ctx.materials[face], field)
    return ("round" if field == "shininess" else "color"), value


@gl_function()
def glGetMaterialfv(ctx, face, pname):
    return _as_float(_get_material(ctx, face, pname)[1])


@gl_function()
def glGetMaterialiv(ctx, face, pname):
    return _as_int(*_get_material(ctx, face, pname))


# -- glColorMaterial -------------------------------------------------------------------------------


@gl_function()
def glColorMaterial(ctx, face, mode):
    """Which material colours follow the current colour while GL_COLOR_MATERIAL is on.

    As on Mesa, while it is on the newly tracked colours take the current
    colour at once, and the ones no longer tracked keep it.
    """
    face = lookup(lightstate.FACES, face)
    mode = lookup(lightstate.CM_MODES, mode)
    lightstate.sync_color_material(ctx)
    ctx.color_material_face, ctx.color_material_mode = face, mode
    lightstate.sync_color_material(ctx)
    ctx.lighting_changed()

