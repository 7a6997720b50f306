"""Benchmark scenes, each drawn the same way by raster and by Mesa.

Two kinds of scene:

- **Pipeline scenes** (the torus meshes, the fill layers): the Mesa side is a
  pair of module-level GL functions (``*_setup`` builds the arrays once,
  ``*_frame`` draws one frame) run in Mesa's worker by
  ``raster.gl.mesa.time_frames``; the raster side (``RasterMesh``,
  ``RasterFill``) draws the same arrays with the same matrices through
  ``raster.pipeline.draw`` into a kept framebuffer.  This measures the
  renderer without a front end.
- **GL scenes** (the 1,000 cubes; later the lit and textured scenes): one
  pair of functions written against PyOpenGL's names, run unchanged on Mesa
  and on ``raster.gl`` (``RasterGL``).  This measures the front end too.

Both sides time clear + draw (+ ``glFinish``); neither times a read-back.
Every ``*_frame`` sets all the state it needs, since Mesa's worker keeps one
context for the whole timing.

A GL scene that needs features raster does not have yet is still written in
full here: ``missing_gl`` names what is absent, and the benchmark records
llvmpipe's figure and skips raster's side with that reason.
"""

from __future__ import annotations

import numpy as np

from raster import pipeline, shapes, transform
from raster.framebuffer import Framebuffer
from raster.state import DrawState

EYE = (0.0, 1.6, 3.2)
CLEAR = (0.1, 0.1, 0.1, 1.0)


def count_label(n: int) -> str:
    """1000 -> '1k', 100000 -> '100k', 1000000 -> '1M'."""
    if n >= 1_000_000 and n % 1_000_000 == 0:
        return f"{n // 1_000_000}M"
    if n >= 1000 and n % 1000 == 0:
        return f"{n // 1000}k"
    return str(n)


def torus_arrays(triangles: int):
    pos, tris, normals = shapes.torus_with_triangles(triangles, 1.0, 0.4)
    return pos.astype(np.float32), tris.astype(np.uint32), shapes.normal_colors(normals)


def matrices(width: int, height: int):
    eye_from_world = transform.look_at(EYE, (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)) @ transform.rotate(20.0, 0.0, 0.0, 1.0)
    clip_from_eye = transform.perspective(45.0, width / height, 0.5, 20.0)
    return eye_from_world, clip_from_eye


# == Gouraud torus meshes ======================================================

# -- Mesa side


def mesh_setup(GL, GLU, width, height, triangles):
    pos, tris, colors = torus_arrays(triangles)
    return pos, tris, colors


def mesh_frame(GL, GLU, width, height, triangles, prepared):
    pos, tris, colors = prepared
    eye_from_world, clip_from_eye = matrices(width, height)
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(*CLEAR)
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


# -- raster side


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
        self.fb.clear(color=CLEAR, depth=1.0)
        pipeline.draw(self.fb, self.state, self.pos, self.tris, self.colors)

    def image(self) -> np.ndarray:
        self.frame()
        return self.fb.read_color()


# == Fill: full-screen depth-tested Gouraud layers ==============================
#
# ``layers`` full-screen quads, each at its own depth with its own four corner
# colours, in one draw (identity matrices: the quads are given in NDC).  Back
# to front every layer passes the depth test, so every pixel is shaded
# ``layers`` times; front to back only the first does, and the rest measure
# early depth rejection.


def fill_arrays(layers: int, order: str):
    if order not in ("back_to_front", "front_to_back"):
        raise ValueError(f"order must be back_to_front or front_to_back, got {order!r}")
    k = np.arange(layers)
    z = 0.9 - 1.8 * k / max(layers - 1, 1)  # NDC depth, far (0.9) to near (-0.9)
    if order == "front_to_back":
        z = z[::-1]
    corners = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    pos = np.empty((layers, 4, 3), np.float32)
    pos[:, :, :2] = corners
    pos[:, :, 2] = z[:, None]
    t = (k / max(layers - 1, 1))[:, None]
    hue = np.array([[1.0, 0.2, 0.2], [0.2, 1.0, 0.2], [0.2, 0.2, 1.0], [1.0, 1.0, 0.2]])
    colors = np.ones((layers, 4, 4), np.float32)
    colors[:, :, :3] = (0.3 + 0.7 * (t[:, :, None] * hue + (1 - t[:, :, None]) * hue[::-1])) / 1.3
    base = (4 * k)[:, None]
    tris = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]], axis=1).reshape(-1, 3)
    return pos.reshape(-1, 3), tris.astype(np.uint32), colors.reshape(-1, 4)


def fill_setup(GL, GLU, width, height, layers, order):
    return fill_arrays(layers, order)


def fill_frame(GL, GLU, width, height, layers, order, prepared):
    pos, tris, colors = prepared
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(*CLEAR)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(4, GL.GL_FLOAT, 0, colors)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)


def fill_image(GL, GLU, width, height, layers, order):
    fill_frame(GL, GLU, width, height, layers, order, fill_setup(GL, GLU, width, height, layers, order))


class RasterFill(RasterMesh):
    """The fill layers through ``pipeline.draw``, identity matrices."""

    def __init__(self, width: int, height: int, layers: int, order: str):
        pos, tris, colors = fill_arrays(layers, order)
        self.pos = np.concatenate([pos.astype(np.float64), np.ones((len(pos), 1))], axis=1)
        self.tris = tris.astype(np.int64)
        self.colors = colors
        self.fb = Framebuffer(width, height)
        self.state = DrawState(viewport=(0, 0, width, height), depth_test=True, depth_func="less")


# == GL scenes: the same function on Mesa and on raster.gl ========================


def missing_gl(names=(), scene_api=()) -> list[str]:
    """What of ``names`` (raster.gl entry points) and ``scene_api`` (raster.X) does not exist yet."""
    import raster

    missing = [f"raster.{n}" for n in scene_api if not hasattr(raster, n)]
    try:
        import raster.gl as gl
    except ImportError as e:
        return missing + [f"raster.gl ({e})"]
    return missing + [f"raster.gl.{n}" for n in names if not hasattr(gl, n)]


class RasterGL:
    """A GL scene (``setup``/``frame`` pair) run on a ``raster.gl.Context``."""

    def __init__(self, frame, setup, width: int, height: int, args: tuple = ()):
        import raster.gl as gl

        self.gl = gl
        self.frame_fn, self.width, self.height, self.args = frame, width, height, tuple(args)
        self.ctx = gl.Context(width, height)
        with self.ctx:
            self.prepared = setup(gl, gl, width, height, *self.args)

    def frame(self):
        gl = self.gl
        with self.ctx:
            self.frame_fn(gl, gl, self.width, self.height, *self.args, prepared=self.prepared)
            gl.glFinish()

    def image(self) -> np.ndarray:
        self.frame()
        return self.ctx.read_color()


def gl_image(GL, GLU, width, height, frame, setup, *args):
    """A GL scene's single frame, for ``mesa.render`` (``frame``/``setup`` are pickled by name)."""
    frame(GL, GLU, width, height, *args, prepared=setup(GL, GLU, width, height, *args))


# -- 1,000 small draws of a 12-triangle cube -------------------------------------------

CUBES_GL = ("Context", "glDrawElements", "glVertexPointer", "glColorPointer", "glEnableClientState",
            "glPushMatrix", "glPopMatrix", "glTranslatef", "glRotatef", "gluPerspective", "gluLookAt",
            "glCullFace", "glFinish")


def cubes_setup(GL, GLU, width, height, count):
    pos, tris, normals = shapes.cube(0.6)
    colors = shapes.normal_colors(normals)
    side = int(np.ceil(count ** (1.0 / 3.0)))
    rng = np.random.default_rng(6)
    cells = [(i, j, k) for i in range(side) for j in range(side) for k in range(side)][:count]
    # Python floats: the per-draw calls should not pay for numpy scalars on either side.
    placements = [(float(i - (side - 1) / 2), float(j - (side - 1) / 2), float(k - (side - 1) / 2),
                   float(a)) for (i, j, k), a in zip(cells, rng.uniform(0.0, 360.0, count))]
    return (np.ascontiguousarray(pos, np.float32), np.ascontiguousarray(tris.ravel(), np.uint32),
            np.ascontiguousarray(colors, np.float32), placements)


def cubes_frame(GL, GLU, width, height, count, prepared):
    pos, indices, colors, placements = prepared
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(*CLEAR)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glCullFace(GL.GL_BACK)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, width / height, 1.0, 100.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(9.0, 7.0, 15.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(4, GL.GL_FLOAT, 0, colors)
    n = indices.size
    for x, y, z, angle in placements:
        GL.glPushMatrix()
        GL.glTranslatef(x, y, z)
        GL.glRotatef(angle, 1.0, 1.0, 0.0)
        GL.glDrawElements(GL.GL_TRIANGLES, n, GL.GL_UNSIGNED_INT, indices)
        GL.glPopMatrix()


# -- lit Gouraud torus (needs lighting in raster) ------------------------------------

LIT_GL = ("Context", "glLightfv", "glMaterialfv", "glMaterialf", "glNormalPointer", "glDrawElements")
LIT_API = ("Light", "Material")


def lit_mesh_setup(GL, GLU, width, height, triangles):
    pos, tris, normals = shapes.torus_with_triangles(triangles, 1.0, 0.4)
    return (np.ascontiguousarray(pos, np.float32), np.ascontiguousarray(tris, np.uint32),
            np.ascontiguousarray(normals, np.float32))


def _light(GL, diffuse=(0.8, 0.6, 0.3, 1.0)):
    """One white directional light fixed in eye space, a warm material, some specular."""
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.4, 0.8, 1.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, (0.2, 0.15, 0.1, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, diffuse)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 32.0)


def lit_mesh_frame(GL, GLU, width, height, triangles, prepared):
    pos, tris, normals = prepared
    eye_from_world, clip_from_eye = matrices(width, height)
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(*CLEAR)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(GL.GL_SMOOTH)
    _light(GL)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadMatrixd(clip_from_eye.T)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadMatrixd(eye_from_world.T)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)


# -- textured, lit, trilinear plane with overdraw (needs lighting and textures) ---------

TEXTURED_GL = LIT_GL + ("glGenTextures", "glBindTexture", "glTexParameteri", "glTexEnvi",
                        "gluBuild2DMipmaps", "glTexCoordPointer")
TEXTURED_API = LIT_API + ("Texture",)
TEXTURE_SIZE = 256
TEXELS_PER_PIXEL = 2.0  # minified by 2 at every size: LOD about 1, so trilinear blends levels 1 and 2


def checker_texture(size: int = TEXTURE_SIZE) -> np.ndarray:
    """An RGBA8 checkerboard with a colour gradient, so every mip level differs."""
    y, x = np.mgrid[0:size, 0:size]
    check = ((x // 16 + y // 16) % 2).astype(np.float64)
    img = np.empty((size, size, 4), np.uint8)
    img[..., 0] = (255 * (0.25 + 0.75 * check) * x / size).astype(np.uint8)
    img[..., 1] = (255 * (0.25 + 0.75 * check) * y / size).astype(np.uint8)
    img[..., 2] = (255 * (0.25 + 0.75 * (1 - check))).astype(np.uint8)
    img[..., 3] = 255
    return img


def textured_setup(GL, GLU, width, height, layers):
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_REPEAT)
    GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGBA, TEXTURE_SIZE, TEXTURE_SIZE, GL.GL_RGBA,
                          GL.GL_UNSIGNED_BYTE, checker_texture())
    pos, tris, _ = fill_arrays(layers, "back_to_front")
    k = np.repeat(np.arange(layers), 4)
    repeats = np.array([TEXELS_PER_PIXEL * width / TEXTURE_SIZE, TEXELS_PER_PIXEL * height / TEXTURE_SIZE])
    uv = (np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]] * layers) * repeats).astype(np.float32)
    uv += (0.37 * k)[:, None].astype(np.float32)  # each layer shifted, so layers differ
    normals = np.tile(np.array([0.0, 0.0, 1.0], np.float32), (len(pos), 1))
    return tex, pos, tris, np.ascontiguousarray(uv), normals


def textured_frame(GL, GLU, width, height, layers, prepared):
    tex, pos, tris, uv, normals = prepared
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(*CLEAR)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    _light(GL, diffuse=(1.0, 1.0, 1.0, 1.0))
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
    GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, uv)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)


# -- issue 4: lit torus with 1 or 8 lights, Gouraud or per-pixel Phong -------------------
#
# ``shading`` is "gouraud" (GL_SMOOTH) or "phong" (raster's GL_PHONG_RASTER).
# Mesa has no per-pixel fixed-function lighting, so a "phong" frame on Mesa
# falls back to GL_SMOOTH: llvmpipe's figure is its Gouraud frame, which is the
# fair comparison (the cheapest thing Mesa's fixed-function pipeline draws for
# the same scene), and the two images differ by design.

LIGHT_COLORS = ((1.0, 1.0, 1.0), (1.0, 0.4, 0.4), (0.4, 1.0, 0.4), (0.4, 0.4, 1.0),
                (1.0, 1.0, 0.4), (0.4, 1.0, 1.0), (1.0, 0.4, 1.0), (0.8, 0.8, 0.8))


def _lights(GL, count, diffuse=(0.8, 0.6, 0.3, 1.0)):
    """``count`` directional lights fixed in eye space, each with diffuse and specular, scaled to sum to about one."""
    GL.glEnable(GL.GL_LIGHTING)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    scale = 1.0 / max(1.0, count / 2.0)
    for i in range(count):
        light = GL.GL_LIGHT0 + i
        a = 2.0 * np.pi * i / max(count, 1)
        GL.glEnable(light)
        GL.glLightfv(light, GL.GL_POSITION, (float(0.4 + 0.6 * np.cos(a)), float(0.8 * np.sin(a) + 0.3), 1.0, 0.0))
        r, g, b = (scale * v for v in LIGHT_COLORS[i])
        GL.glLightfv(light, GL.GL_DIFFUSE, (r, g, b, 1.0))
        GL.glLightfv(light, GL.GL_SPECULAR, (r, g, b, 1.0))
    for i in range(count, 8):
        GL.glDisable(GL.GL_LIGHT0 + i)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, (0.2, 0.15, 0.1, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, diffuse)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 32.0)


def shade_model(GL, shading):
    """GL_SMOOTH, or GL_PHONG_RASTER where the GL has it (raster.gl); Mesa draws GL_SMOOTH for "phong"."""
    if shading == "phong":
        return getattr(GL, "GL_PHONG_RASTER", GL.GL_SMOOTH)
    if shading == "gouraud":
        return GL.GL_SMOOTH
    raise ValueError(f"shading must be gouraud or phong, got {shading!r}")


def lights_mesh_setup(GL, GLU, width, height, triangles, lights, shading):
    return lit_mesh_setup(GL, GLU, width, height, triangles)


def lights_mesh_frame(GL, GLU, width, height, triangles, lights, shading, prepared):
    pos, tris, normals = prepared
    eye_from_world, clip_from_eye = matrices(width, height)
    GL.glViewport(0, 0, width, height)
    GL.glClearColor(*CLEAR)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(shade_model(GL, shading))
    _lights(GL, lights)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadMatrixd(clip_from_eye.T)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadMatrixd(eye_from_world.T)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)


# -- issue 5: the textured overdraw plane for each minification filter ---------------------
#
# ``min_filter`` is a GL constant's name ("GL_NEAREST" ... "GL_LINEAR_MIPMAP_LINEAR"),
# looked up on each side's GL module, so the arguments pickle.

MIN_FILTERS = ("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
               "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR")


def filtered_setup(GL, GLU, width, height, layers, min_filter):
    prepared = textured_setup(GL, GLU, width, height, layers)
    GL.glBindTexture(GL.GL_TEXTURE_2D, prepared[0])
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, min_filter))
    return prepared


def filtered_frame(GL, GLU, width, height, layers, min_filter, prepared):
    textured_frame(GL, GLU, width, height, layers, prepared)
