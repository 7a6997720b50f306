"""Textured scenes for tests/test_texture.py: one description, drawn by Mesa and by raster.

A scene is a plain dict (picklable, NumPy only, so it travels to the Mesa
worker without raster) with what GL state says about one textured draw:

- ``projection``, ``view``, ``model``: as in tests/lighting_scenes.py;
- ``mesh``: ``(positions (N, 3), normals (N, 3) or None, colors (N, 4) or
  None, texcoords (N, 2 or 4) or None, triangles (M, 3))``, all float32 but
  the uint32 triangles; drawn with glDrawElements(GL_TRIANGLES) from arrays;
  ``color`` is the current colour where there are no colours;
- ``texture``: a dict: ``levels`` (a list of (H, W, 4) uint8 images, rows
  bottom-up as glTexImage2D reads them, level 0 first) or ``glu`` (one
  top-down (H, W, 4) uint8 image: GL uploads it bottom-up through
  gluBuild2DMipmaps, raster builds ``Texture(image, mipmaps="glu")``); and any
  of ``min_filter``, ``mag_filter``, ``wrap_s``, ``wrap_t``, ``border_color``,
  ``min_lod``, ``max_lod``, ``base_level``, ``max_level`` (raster's
  spellings; absent: GL's defaults, except min_filter, which is always given);
- ``env``: ``(mode, env_color)``, mode in modulate, replace, decal, blend;
- ``tex_matrix``: texture-matrix operations like ``model``;
- ``texgen``: ``{coord: (mode, plane, frame)}`` for coord in "s", "t", mode
  one of object_linear, eye_linear, sphere_map; ``frame`` says which
  modelview is current when glTexGen sets an eye plane ("eye": identity,
  "world": after gluLookAt, "object": after the model transforms);
- ``lit``: True to light the draw with the lighting keys of
  tests/lighting_scenes.py (``lights``, ``front``, ``separate_specular``, ...).

``textured`` is the GL scene (``mesa.render(textured, w, h, args=(spec,))``);
``draw_state`` lowers the same dict to a ``DrawState`` by hand (eye planes
multiplied by the inverse of the modelview current when they were set, as GL
does), and ``raster_image`` draws it through ``raster.pipeline.draw``.
"""

from __future__ import annotations

import numpy as np

import lighting_scenes as L

_FILTERS = {"nearest": "GL_NEAREST", "linear": "GL_LINEAR", "nearest_mipmap_nearest": "GL_NEAREST_MIPMAP_NEAREST",
            "linear_mipmap_nearest": "GL_LINEAR_MIPMAP_NEAREST", "nearest_mipmap_linear": "GL_NEAREST_MIPMAP_LINEAR",
            "linear_mipmap_linear": "GL_LINEAR_MIPMAP_LINEAR"}
_WRAPS = {"repeat": "GL_REPEAT", "clamp": "GL_CLAMP", "clamp_to_edge": "GL_CLAMP_TO_EDGE",
          "mirrored_repeat": "GL_MIRRORED_REPEAT"}
_ENVS = {"modulate": "GL_MODULATE", "replace": "GL_REPLACE", "decal": "GL_DECAL", "blend": "GL_BLEND"}
_GEN = {"object_linear": "GL_OBJECT_LINEAR", "eye_linear": "GL_EYE_LINEAR", "sphere_map": "GL_SPHERE_MAP"}
_COORDS = {"s": ("GL_S", "GL_TEXTURE_GEN_S", 0), "t": ("GL_T", "GL_TEXTURE_GEN_T", 1)}


# ---------------------------------------------------------------------------
# Images and meshes (NumPy only)


def halve(level: np.ndarray) -> np.ndarray:
    """The next level of a power-of-two (H, W, 4) uint8 level: 2x2 means, rounded half up."""
    a = level.astype(np.int32)
    h, w = a.shape[:2]
    if h > 1:
        a = a[0::2] + a[1::2]
    else:
        a = a * 2
    if w > 1:
        a = a[:, 0::2] + a[:, 1::2]
    else:
        a = a * 2
    return ((a + 2) // 4).astype(np.uint8)


def pyramid(base: np.ndarray) -> list:
    levels = [np.ascontiguousarray(base, dtype=np.uint8)]
    while levels[-1].shape[:2] != (1, 1):
        levels.append(halve(levels[-1]))
    return levels


def constant_levels(size: int, colours) -> list:
    """A square power-of-two chain whose level i is the constant RGBA8 colour ``colours[i]``."""
    out = []
    n, i = size, 0
    while True:
        out.append(np.ascontiguousarray(np.broadcast_to(np.asarray(colours[i], np.uint8), (n, n, 4))))
        if n == 1:
            return out
        n //= 2
        i += 1


def pattern(w: int, h: int, seed: int = 0, alpha: bool = False) -> np.ndarray:
    """An (h, w, 4) uint8 image with no symmetry: colour varies with i and j differently, a few random texels."""
    j, i = np.indices((h, w), dtype=np.float64)
    rng = np.random.default_rng(seed)
    img = np.empty((h, w, 4))
    img[..., 0] = 40 + 200 * (i + 0.5) / w
    img[..., 1] = 40 + 200 * (j + 0.5) / h
    img[..., 2] = 128 + 100 * np.sin(0.9 * i + 0.4 * j + seed)
    img[..., 3] = 255 if not alpha else 30 + 200 * (i + j) / (w + h)
    spots = rng.random((h, w)) < 0.15
    img[spots, :3] = rng.integers(0, 256, (int(spots.sum()), 3))
    return np.clip(np.rint(img), 0, 255).astype(np.uint8)


def checker(n: int, cell: int, a=(230, 60, 40, 255), b=(30, 80, 220, 255)) -> np.ndarray:
    k = ((np.indices((n, n)) // cell).sum(0) % 2).astype(bool)
    img = np.empty((n, n, 4), np.uint8)
    img[:] = a
    img[k] = b
    return img


def f32(a):
    return None if a is None else np.ascontiguousarray(a, dtype=np.float32)


def mesh(positions, triangles, normals=None, colors=None, texcoords=None):
    return (f32(positions), f32(normals), f32(colors), f32(texcoords),
            np.ascontiguousarray(triangles, dtype=np.uint32))


def quad(x0, y0, x1, y1, st0=(0.0, 0.0), st1=(1.0, 1.0), z=0.0, colors=None):
    """A rectangle in z = ``z`` as two triangles, texture coordinates from st0 (lower left) to st1."""
    pos = np.array([(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)], np.float64)
    st = np.array([(st0[0], st0[1]), (st1[0], st0[1]), (st1[0], st1[1]), (st0[0], st1[1])])
    tris = np.array([(0, 1, 2), (0, 2, 3)])
    nrm = np.tile([0.0, 0.0, 1.0], (4, 1))
    return mesh(pos, tris, nrm, colors, st)


def ground(n: int = 8, half_width: float = 4.0, z_near: float = -1.0, z_far: float = -40.0, repeats: float = 24.0):
    """A plane y = -1 from z_near to z_far, n x n cells, s across and t along it."""
    xs = np.linspace(-half_width, half_width, n + 1)
    zs = np.linspace(z_near, z_far, n + 1)
    x, z = np.meshgrid(xs, zs, indexing="ij")
    pos = np.stack([x, -np.ones_like(x), z], -1).reshape(-1, 3)
    st = np.stack([(x + half_width) / (2 * half_width) * repeats * (2 * half_width) / (z_near - z_far),
                   (z_near - z) / (z_near - z_far) * repeats], -1).reshape(-1, 2)
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    # counter-clockwise seen from above (+y): x to the right, z towards the viewer
    tris = np.concatenate([np.stack([a, d, c], -1).reshape(-1, 3), np.stack([a, c, b], -1).reshape(-1, 3)])
    return mesh(pos, tris, np.tile([0.0, 1.0, 0.0], (len(pos), 1)), None, st)


def uv_sphere(nu: int = 48, nv: int = 24, radius: float = 1.0, texcoords: bool = False):
    """tests/lighting_scenes.sphere, normals outward; with ``texcoords`` (s, t) from the position."""
    pos, nrm, tris = L.sphere(nu, nv, radius)
    st = None
    if texcoords:
        st = np.stack([0.5 + 0.5 * pos[:, 0] / radius, 0.5 + 0.5 * pos[:, 1] / radius], -1)
    return mesh(pos, tris, nrm, None, st)


# ---------------------------------------------------------------------------
# The GL side


def _ops(GL, ops):
    for op, *a in ops:
        a = [float(v) for v in a]
        {"translate": GL.glTranslatef, "rotate": GL.glRotatef, "scale": GL.glScalef}[op](*a)


def _gl_texgen(GL, spec: dict, frame: str) -> None:
    for coord, (mode, plane, fr) in spec.get("texgen", {}).items():
        name, enable, _ = _COORDS[coord]
        c = getattr(GL, name)
        if fr != frame:
            continue
        GL.glTexGeni(c, GL.GL_TEXTURE_GEN_MODE, getattr(GL, _GEN[mode]))
        if mode == "object_linear":
            GL.glTexGenfv(c, GL.GL_OBJECT_PLANE, [float(v) for v in plane])
        elif mode == "eye_linear":
            GL.glTexGenfv(c, GL.GL_EYE_PLANE, [float(v) for v in plane])
        GL.glEnable(getattr(GL, enable))


def _gl_texture(GL, GLU, t: dict) -> None:
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    if "glu" in t:
        img = np.ascontiguousarray(t["glu"][::-1])
        GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGBA, img.shape[1], img.shape[0], GL.GL_RGBA,
                              GL.GL_UNSIGNED_BYTE, img)
    else:
        for i, lv in enumerate(t["levels"]):
            if lv is None:
                continue
            GL.glTexImage2D(GL.GL_TEXTURE_2D, i, GL.GL_RGBA, lv.shape[1], lv.shape[0], 0, GL.GL_RGBA,
                            GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(lv))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, _FILTERS[t["min_filter"]]))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER,
                       getattr(GL, _FILTERS[t.get("mag_filter", "linear")]))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, getattr(GL, _WRAPS[t.get("wrap_s", "repeat")]))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, getattr(GL, _WRAPS[t.get("wrap_t", "repeat")]))
    if "border_color" in t:
        GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, [float(v) for v in t["border_color"]])
    if "min_lod" in t:
        GL.glTexParameterf(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_LOD, float(t["min_lod"]))
    if "max_lod" in t:
        GL.glTexParameterf(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAX_LOD, float(t["max_lod"]))
    if "base_level" in t:
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BASE_LEVEL, int(t["base_level"]))
    if "max_level" in t:
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAX_LEVEL, int(t["max_level"]))
    GL.glEnable(GL.GL_TEXTURE_2D)


def textured(GL, GLU, w, h, spec):
    """The GL calls for one textured draw described by ``spec`` (see the module docstring)."""
    GL.glClearColor(*[float(v) for v in spec.get("clear", (0.0, 0.0, 0.0, 1.0))])
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    kind, *p = spec["projection"]
    p = [float(v) for v in p]
    {"frustum": GL.glFrustum, "perspective": GLU.gluPerspective, "ortho": GL.glOrtho}[kind](*p)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    _ops(GL, spec.get("tex_matrix", ()))
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    lit = spec.get("lit", False)
    if lit:
        L._gl_lights(GL, spec, "eye")
    _gl_texgen(GL, spec, "eye")
    if spec.get("view") is not None:
        eye, at, up = spec["view"]
        GLU.gluLookAt(*[float(v) for v in (*eye, *at, *up)])
    if lit:
        L._gl_lights(GL, spec, "world")
    _gl_texgen(GL, spec, "world")
    _ops(GL, spec.get("model", ()))
    if lit:
        L._gl_lights(GL, spec, "object")
    _gl_texgen(GL, spec, "object")
    if lit:
        if spec.get("separate_specular"):
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        if "model_ambient" in spec:
            GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [float(v) for v in spec["model_ambient"]])
        if "front" in spec:
            L._gl_material(GL, GL.GL_FRONT, spec["front"])
        GL.glEnable(GL.GL_LIGHTING)
    _gl_texture(GL, GLU, spec["texture"])
    mode, env_color = spec.get("env", ("modulate", (0.0, 0.0, 0.0, 0.0)))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, _ENVS[mode]))
    GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, [float(v) for v in env_color])
    if "color" in spec:
        GL.glColor4f(*[float(v) for v in spec["color"]])

    positions, normals, colors, texcoords, tris = spec["mesh"]
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, positions)
    if normals is not None:
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
    if colors is not None:
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        GL.glColorPointer(4, GL.GL_FLOAT, 0, colors)
    if texcoords is not None:
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTexCoordPointer(texcoords.shape[1], GL.GL_FLOAT, 0, texcoords)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)
    for a in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_COLOR_ARRAY, GL.GL_TEXTURE_COORD_ARRAY):
        GL.glDisableClientState(a)


# ---------------------------------------------------------------------------
# The raster side


def raster_texture(t: dict):
    from raster.texture import Texture

    if "glu" in t:
        tex = Texture(t["glu"], mipmaps="glu", min_filter=t["min_filter"])
    else:
        tex = Texture.empty()
        for i, lv in enumerate(t["levels"]):
            if lv is not None:
                tex.set_level(i, lv)
    tex.min_filter = t["min_filter"]
    tex.mag_filter = t.get("mag_filter", "linear")
    tex.wrap_s = t.get("wrap_s", "repeat")
    tex.wrap_t = t.get("wrap_t", "repeat")
    for k in ("border_color", "min_lod", "max_lod", "base_level", "max_level"):
        if k in t:
            setattr(tex, k, t[k])
    return tex


def _matrix(ops) -> np.ndarray:
    from raster import transform as T

    m = np.eye(4)
    for op, *a in ops:
        m = m @ {"translate": T.translate, "rotate": T.rotate, "scale": T.scale}[op](*a)
    return m


def draw_state(spec: dict, w: int, h: int, texture=None):
    """The DrawState GL ends up with for ``spec``; ``texture`` replaces the spec's own raster.Texture."""
    from raster.state import DrawState, TextureState

    proj, view, modelview = L.matrices(spec)
    gen = [None, None, None, None]
    frames = {"eye": np.eye(4), "world": view, "object": modelview}
    for coord, (mode, plane, frame) in spec.get("texgen", {}).items():
        k = _COORDS[coord][2]
        if mode == "sphere_map":
            gen[k] = (mode, None)
            continue
        p = np.asarray(plane, dtype=np.float64)
        if mode == "eye_linear":
            p = p @ np.linalg.inv(frames[frame])  # GL: p_eye = p M^-1, M the modelview current at glTexGen
        gen[k] = (mode, tuple(float(v) for v in p))
    mode, env_color = spec.get("env", ("modulate", (0.0, 0.0, 0.0, 0.0)))
    ts = TextureState(texture=raster_texture(spec["texture"]) if texture is None else texture, env_mode=mode,
                      env_color=tuple(float(v) for v in env_color), matrix=_matrix(spec.get("tex_matrix", ())),
                      gen=tuple(gen))
    if spec.get("lit"):
        st = L.draw_state(spec, w, h)
        st.texture = ts
        return st
    return DrawState(eye_from_object=modelview, clip_from_eye=proj, viewport=(0, 0, w, h), depth_test=True,
                     depth_func="less", color=tuple(spec.get("color", (1.0, 1.0, 1.0, 1.0))), texture=ts)


def raster_image(spec: dict, w: int, h: int, texture=None) -> np.ndarray:
    """(h, w, 4) uint8, top-down: the spec drawn through raster.pipeline.draw."""
    from raster import pipeline
    from raster.framebuffer import Framebuffer

    state = draw_state(spec, w, h, texture)
    fb = Framebuffer(w, h)
    fb.clear(color=spec.get("clear", (0.0, 0.0, 0.0, 1.0)), depth=1.0)
    positions, normals, colors, texcoords, tris = spec["mesh"]
    as64 = lambda a: None if a is None else np.asarray(a, dtype=np.float64)  # noqa: E731
    pipeline.draw(fb, state, as64(positions), np.asarray(tris, dtype=np.int64), colors=as64(colors),
                  normals=as64(normals), texcoords=as64(texcoords))
    return fb.read_color()
