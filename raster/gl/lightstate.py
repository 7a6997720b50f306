"""The lighting state of a context and how it is lowered to ``raster.state.LightingState``.

Kept apart from the GL entry points (``raster.gl.lighting``) so that the
context can import it.  Lights are stored as ``raster.state.LightSource``
and materials as ``raster.state.MaterialState``, never mutated (every change
makes a new one with ``dataclasses.replace``), so a batch's snapshot can
share them.  Positions and spot directions are in eye space: GL transforms
them by the modelview current when ``glLight`` sets them.

Colour material: while ``GL_COLOR_MATERIAL`` is enabled the tracked material
colours *are* the current colour (GL updates them on every ``glColor``, and
Mesa ignores ``glMaterial`` of a tracked colour).  The context keeps that
lazily: :func:`sync_color_material` writes the current colour into the
tracked colours whenever they are read (``glGetMaterial``) or stop being
tracked (``glDisable(GL_COLOR_MATERIAL)``, ``glColorMaterial``), instead of
at every ``glColor`` (the hot path).  A draw never reads them: the pipeline
takes the tracked colours from the vertex colours.
"""

from __future__ import annotations

import operator
from dataclasses import fields, replace

import numpy as np

from ..state import LightingState, LightSource, MaterialState
from . import constants as c

MAX_LIGHTS = 8
LIGHTS = tuple(c.GL_LIGHT0 + i for i in range(MAX_LIGHTS))

FACES = {c.GL_FRONT: "front", c.GL_BACK: "back", c.GL_FRONT_AND_BACK: "front_and_back"}
# glColorMaterial's modes and the MaterialState fields each one tracks.
CM_MODES = {c.GL_EMISSION: "emission", c.GL_AMBIENT: "ambient", c.GL_DIFFUSE: "diffuse",
            c.GL_SPECULAR: "specular", c.GL_AMBIENT_AND_DIFFUSE: "ambient_and_diffuse"}
CM_FIELDS = {c.GL_EMISSION: ("emission",), c.GL_AMBIENT: ("ambient",), c.GL_DIFFUSE: ("diffuse",),
             c.GL_SPECULAR: ("specular",), c.GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse")}


def f32(values) -> tuple:
    """Values rounded to float32, as the C ``f`` calls (and Mesa's storage) round them."""
    return tuple(float(v) for v in np.asarray(values, dtype=np.float32).reshape(-1))


def default_light(index: int) -> LightSource:
    """GL's initial light ``index``: light 0 has white diffuse and specular, the others black."""
    white, black = (1.0, 1.0, 1.0, 1.0), (0.0, 0.0, 0.0, 1.0)
    return LightSource(position=(0.0, 0.0, 1.0, 0.0), ambient=black,
                       diffuse=white if index == 0 else black, specular=white if index == 0 else black,
                       spot_direction=(0.0, 0.0, -1.0), spot_exponent=0.0, spot_cutoff=180.0,
                       attenuation=(1.0, 0.0, 0.0))


def default_material() -> MaterialState:
    return MaterialState(emission=(0.0, 0.0, 0.0, 1.0), ambient=f32((0.2, 0.2, 0.2, 1.0)),
                         diffuse=f32((0.8, 0.8, 0.8, 1.0)), specular=(0.0, 0.0, 0.0, 1.0), shininess=0.0)


def faces_of(face: int) -> tuple:
    """GL_FRONT -> (GL_FRONT,), GL_BACK -> (GL_BACK,), GL_FRONT_AND_BACK -> both."""
    return (c.GL_FRONT, c.GL_BACK) if face == c.GL_FRONT_AND_BACK else (face,)


def tracked(ctx) -> dict:
    """{GL_FRONT/GL_BACK: fields the current colour replaces} while GL_COLOR_MATERIAL is on, else {}."""
    if not ctx.enabled[c.GL_COLOR_MATERIAL]:
        return {}
    fields = CM_FIELDS[ctx.color_material_mode]
    return {face: fields for face in faces_of(ctx.color_material_face)}


def sync_color_material(ctx) -> None:
    """Write the current colour into the tracked material colours (see the module docstring)."""
    for face, fields in tracked(ctx).items():
        m = ctx.materials[face]
        changes = {f: tuple(ctx.color) for f in fields if getattr(m, f) != tuple(ctx.color)}
        if changes:
            ctx.materials[face] = replace(m, **changes)


def set_material(materials: dict, face: int, field: str, value, skip: dict) -> None:
    """``materials[f].field = value`` for the faces of ``face``, except colours in ``skip[f]``
    (the tracked ones: Mesa ignores glMaterial of a colour that GL_COLOR_MATERIAL tracks)."""
    for f in faces_of(face):
        if field in skip.get(f, ()):
            continue
        materials[f] = replace(materials[f], **{field: value})


def normal_mode(ctx) -> str:
    # GL_NORMALIZE makes any rescaling moot: it wins when both are on.
    if ctx.enabled[c.GL_NORMALIZE]:
        return "normalize"
    if ctx.enabled[c.GL_RESCALE_NORMAL]:
        return "rescale"
    return "as_given"


# A light's or material's fields as a tuple in one C call: they hold tuples and floats, never
# changed in place, so the shallow tuple is the key (dataclasses.astuple deep-copied them:
# about 0.3 ms a lit frame whose lights and materials are set again every frame).
_MATERIAL_FIELDS = tuple(f.name for f in fields(MaterialState))
_material_values = operator.attrgetter(*_MATERIAL_FIELDS)
_light_values = operator.attrgetter(*(f.name for f in fields(LightSource)))


def _material_key(m: MaterialState, masked: tuple) -> tuple:
    if not masked:
        return _material_values(m)
    return tuple(None if name in masked else value for name, value in zip(_MATERIAL_FIELDS, _material_values(m)))


def lighting_key(ctx) -> tuple:
    """Everything of the lighting state that changes a lit draw, hashable (GL_LIGHTING on).

    The tracked material colours are left out: the vertex colours stand for
    them, so a glColor between draws under GL_COLOR_MATERIAL splits nothing.
    """
    skip = tracked(ctx)
    lights = tuple((i, _light_values(ctx.lights[i])) for i in range(MAX_LIGHTS) if ctx.enabled[LIGHTS[i]])
    cm = (ctx.color_material_face, ctx.color_material_mode) if ctx.enabled[c.GL_COLOR_MATERIAL] else None
    return (lights, ctx.light_model_ambient, ctx.local_viewer, ctx.two_side, ctx.color_control, cm,
            _material_key(ctx.materials[c.GL_FRONT], skip.get(c.GL_FRONT, ())),
            _material_key(ctx.materials[c.GL_BACK], skip.get(c.GL_BACK, ())),
            normal_mode(ctx), ctx.shade_model == c.GL_PHONG_RASTER)


def lighting_state(ctx, front=None, back=None) -> LightingState:
    """The pipeline's snapshot of the context's lighting (``front``/``back`` override the materials)."""
    cm = None
    if ctx.enabled[c.GL_COLOR_MATERIAL]:
        cm = (FACES[ctx.color_material_face], CM_MODES[ctx.color_material_mode])
    return LightingState(
        lights=[ctx.lights[i] for i in range(MAX_LIGHTS) if ctx.enabled[LIGHTS[i]]],
        model_ambient=ctx.light_model_ambient,
        local_viewer=ctx.local_viewer,
        two_side=ctx.two_side,
        separate_specular=ctx.color_control == c.GL_SEPARATE_SPECULAR_COLOR,
        front=ctx.materials[c.GL_FRONT] if front is None else front,
        back=ctx.materials[c.GL_BACK] if back is None else back,
        color_material=cm,
        normals=normal_mode(ctx),
        per_pixel=ctx.shade_model == c.GL_PHONG_RASTER,
    )
