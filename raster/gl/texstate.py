"""The texturing state of a context: texture objects, environment, generation, current coordinates.

Kept apart from ``raster.gl.textures`` (the entry points) so that the context
can build its defaults and its draw key without importing the GL calls.
"""

from __future__ import annotations

import numpy as np

from ..state import TextureState
from ..texture import Texture
from . import constants as c

# Internal formats glTexImage2D takes, by their base format (GL 1.x also takes 1..4).
BASE_FORMATS = {
    1: "L", c.GL_LUMINANCE: "L", c.GL_LUMINANCE8: "L",
    2: "LA", c.GL_LUMINANCE_ALPHA: "LA", c.GL_LUMINANCE8_ALPHA8: "LA",
    3: "RGB", c.GL_RGB: "RGB", c.GL_RGB8: "RGB",
    4: "RGBA", c.GL_RGBA: "RGBA", c.GL_RGBA8: "RGBA",
}
# What glGetTexLevelParameter(GL_TEXTURE_INTERNAL_FORMAT) reports for each (Mesa: the format as given).
ENV_MODES = {c.GL_MODULATE: "modulate", c.GL_REPLACE: "replace", c.GL_DECAL: "decal", c.GL_BLEND: "blend"}
GEN_MODES = {c.GL_OBJECT_LINEAR: "object_linear", c.GL_EYE_LINEAR: "eye_linear", c.GL_SPHERE_MAP: "sphere_map"}
COORDS = (c.GL_S, c.GL_T, c.GL_R, c.GL_Q)
GEN_ENABLES = (c.GL_TEXTURE_GEN_S, c.GL_TEXTURE_GEN_T, c.GL_TEXTURE_GEN_R, c.GL_TEXTURE_GEN_Q)


class TextureObject:
    """A GL texture object: raster's ``Texture`` plus what GL remembers beside it."""

    def __init__(self):
        self.texture = Texture.empty()
        self.internal = {}  # level -> internal format as given
        self.priority = 1.0

    def base_format(self) -> str | None:
        fmt = self.internal.get(self.texture.base_level)
        return None if fmt is None else BASE_FORMATS[fmt]


def default_planes():
    # GL's defaults: s = x, t = y for both plane kinds, r and q planes zero.
    return [(1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)]


class TexState:
    """GL's texturing state, with GL's initial values."""

    def __init__(self):
        self.objects: dict[int, TextureObject] = {0: TextureObject()}
        self.names: set[int] = set()  # names from glGenTextures not yet deleted
        self.next_name = 1
        self.bound = 0
        self.env_mode = c.GL_MODULATE
        self.env_color = (0.0, 0.0, 0.0, 0.0)
        self.gen_mode = [c.GL_EYE_LINEAR] * 4
        self.object_plane = default_planes()
        self.eye_plane = default_planes()  # in eye space, as GL keeps them
        self.serial = 0  # bumped by every change of texture state (part of the draw key)

    @property
    def current(self) -> TextureObject:
        return self.objects[self.bound]


def active(ctx) -> bool:
    """Texturing applies to the next draw: GL_TEXTURE_2D on and the bound texture complete."""
    if not ctx.enabled[c.GL_TEXTURE_2D]:
        return False
    return ctx.tex.current.texture.complete


def gen_on(ctx) -> tuple:
    return tuple(ctx.enabled[e] for e in GEN_ENABLES)


def texture_key(ctx):
    """The texturing part of the draw key, None when not texturing."""
    if not active(ctx):
        return None
    gen = gen_on(ctx)
    mv = ctx.modelview.tobytes() if any(gen) else None  # generated coordinates need the draw's modelview
    return (ctx.tex.serial, ctx.stacks[c.GL_TEXTURE][-1].tobytes(), gen, mv)


def texture_state(ctx) -> TextureState:
    t = ctx.tex
    obj = t.current
    tex = obj.texture
    fmt = obj.base_format()
    tex.has_alpha = fmt in ("RGBA", "LA")  # read by the pipeline: GL_RGB and GL_LUMINANCE have no alpha
    gen = []
    for k, on in enumerate(gen_on(ctx)):
        if not on:
            gen.append(None)
            continue
        mode = t.gen_mode[k]
        if mode == c.GL_OBJECT_LINEAR:
            gen.append(("object_linear", t.object_plane[k]))
        elif mode == c.GL_EYE_LINEAR:
            gen.append(("eye_linear", t.eye_plane[k]))
        else:
            gen.append(("sphere_map", (0.0, 0.0, 0.0, 0.0)))
    return TextureState(texture=tex, env_mode=ENV_MODES[t.env_mode], env_color=t.env_color,
                        matrix=ctx.stacks[c.GL_TEXTURE][-1].copy(), gen=tuple(gen))


def sphere_mapped(ctx) -> bool:
    t = ctx.tex
    return any(on and t.gen_mode[k] == c.GL_SPHERE_MAP for k, on in enumerate(gen_on(ctx)))
