"""raster.gl's texturing through the GL names: state, errors, batching, and Mesa's pictures.

(1) State and errors, no pixels: texture objects, glTexImage2D's validation and
    unpacking, parameters, environment and generation state and their queries.
(2) Conformance: each scene of tests/gl_texture_scenes.py drawn by raster.gl and
    by Mesa's llvmpipe, compared within imagecmp.DEFAULT; every case has a
    control (the feature changed) that must look different from Mesa's picture.
(3) Batching: textured objects under different modelviews share a pipeline
    trip; a texture change splits batches.

``python tests/test_gl_texture.py`` prints raster against llvmpipe and softpipe for every case.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
if __name__ == "__main__":
    sys.path[:0] = [str(HERE.parent), str(HERE)]

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import gl_texture_scenes as S  # noqa: E402
import imagecmp  # noqa: E402
import raster.gl as gl  # noqa: E402

W, H = 160, 120
CONTROL_MIN_BAD = 20


def render_raster(scene, args=(), w=W, h=H):
    with gl.Context(w, h) as ctx:
        scene(gl, gl, w, h, *args)
        return ctx.read_color(), ctx.pipeline_draws


def mesa_image(scene, args=(), w=W, h=H, driver="llvmpipe"):
    from raster.gl import mesa

    return mesa.render(scene, w, h, driver=driver, args=args).color


# ---------------------------------------------------------------------------
# (1) State and errors


# The ``ctx`` and ``drawn`` fixtures are in tests/conftest.py.


def _error(call):
    with pytest.raises(gl.GLError) as e:
        call()
    return e.value.err


def test_texture_objects(ctx):
    a, b = gl.glGenTextures(2)
    assert a != b and a > 0
    assert not gl.glIsTexture(a)  # a name becomes a texture when first bound
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    assert gl.glIsTexture(a)
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == a
    gl.glDeleteTextures([a])
    assert not gl.glIsTexture(a)
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 0
    assert not gl.glIsTexture(0)
    assert _error(lambda: gl.glBindTexture(gl.GL_TEXTURE_3D if hasattr(gl, "GL_TEXTURE_3D") else 0x806F, 1)) \
        == gl.GL_INVALID_ENUM
    assert _error(lambda: gl.glGenTextures(-1)) == gl.GL_INVALID_VALUE


def test_defaults(ctx):
    t = gl.GL_TEXTURE_2D
    assert gl.glGetTexParameteriv(t, gl.GL_TEXTURE_MIN_FILTER) == gl.GL_NEAREST_MIPMAP_LINEAR
    assert gl.glGetTexParameteriv(t, gl.GL_TEXTURE_MAG_FILTER) == gl.GL_LINEAR
    assert gl.glGetTexParameteriv(t, gl.GL_TEXTURE_WRAP_S) == gl.GL_REPEAT
    assert gl.glGetTexParameteriv(t, gl.GL_TEXTURE_MAX_LEVEL) == 1000
    assert gl.glGetTexParameterfv(t, gl.GL_TEXTURE_MIN_LOD) == -1000.0
    assert list(gl.glGetTexParameterfv(t, gl.GL_TEXTURE_BORDER_COLOR)) == [0, 0, 0, 0]
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_MODULATE
    assert gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE) == gl.GL_EYE_LINEAR
    assert list(gl.glGetTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE)) == [1, 0, 0, 0]
    assert list(gl.glGetTexGenfv(gl.GL_T, gl.GL_EYE_PLANE)) == [0, 1, 0, 0]
    assert list(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)) == [0, 0, 0, 1]


def test_parameters_round_trip(ctx):
    t = gl.GL_TEXTURE_2D
    for pname, value in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_NEAREST), (gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST),
                         (gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP), (gl.GL_TEXTURE_WRAP_T, gl.GL_MIRRORED_REPEAT),
                         (gl.GL_TEXTURE_BASE_LEVEL, 1), (gl.GL_TEXTURE_MAX_LEVEL, 3)):
        gl.glTexParameteri(t, pname, value)
        assert gl.glGetTexParameteriv(t, pname) == value
    gl.glTexParameterf(t, gl.GL_TEXTURE_MAX_LOD, 2.5)
    assert gl.glGetTexParameterfv(t, gl.GL_TEXTURE_MAX_LOD) == 2.5
    gl.glTexParameterfv(t, gl.GL_TEXTURE_BORDER_COLOR, (0.25, 2.0, -1.0, 0.5))
    assert list(gl.glGetTexParameterfv(t, gl.GL_TEXTURE_BORDER_COLOR)) == [0.25, 1.0, 0.0, 0.5]
    assert _error(lambda: gl.glTexParameteri(t, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)) \
        == gl.GL_INVALID_ENUM
    assert _error(lambda: gl.glTexParameteri(t, gl.GL_TEXTURE_WRAP_S, gl.GL_LINEAR)) == gl.GL_INVALID_ENUM
    assert _error(lambda: gl.glTexParameteri(t, gl.GL_TEXTURE_BASE_LEVEL, -1)) == gl.GL_INVALID_VALUE
    assert gl.glGetTexParameteriv(t, gl.GL_TEXTURE_BASE_LEVEL) == 1  # a rejected call changes nothing


def test_env_and_gen(ctx):
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_DECAL
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.5, 1.5, -0.5, 1.0))
    assert list(gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR)) == [0.5, 1.0, 0.0, 1.0]
    assert _error(lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_LINEAR)) == gl.GL_INVALID_ENUM
    # Sphere mapping generates s and t only.
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    assert _error(lambda: gl.glTexGeni(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)) == gl.GL_INVALID_ENUM
    assert _error(lambda: gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)) == gl.GL_INVALID_ENUM
    # Eye planes go through the inverse of the modelview current at the call.
    gl.glTranslatef(0.0, 2.0, 0.0)
    gl.glTexGenfv(gl.GL_T, gl.GL_EYE_PLANE, (0.0, 1.0, 0.0, 0.0))
    assert list(gl.glGetTexGenfv(gl.GL_T, gl.GL_EYE_PLANE)) == [0.0, 1.0, 0.0, -2.0]
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.0, 1.0, 0.0, 0.0))
    assert list(gl.glGetTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE)) == [0.0, 1.0, 0.0, 0.0]


def test_teximage_validation(ctx):
    t = gl.GL_TEXTURE_2D
    img = np.zeros((4, 4, 4), np.uint8)
    args = dict(level=0, internalformat=gl.GL_RGBA, width=4, height=4, border=0, format=gl.GL_RGBA,
                type=gl.GL_UNSIGNED_BYTE, pixels=img)

    def call(**kw):
        a = {**args, **kw}
        return lambda: gl.glTexImage2D(t, a["level"], a["internalformat"], a["width"], a["height"], a["border"],
                                       a["format"], a["type"], a["pixels"])

    assert _error(call(width=-1)) == gl.GL_INVALID_VALUE
    assert _error(call(level=-1)) == gl.GL_INVALID_VALUE
    assert _error(call(border=2)) == gl.GL_INVALID_VALUE
    assert _error(call(internalformat=0x1234)) == gl.GL_INVALID_VALUE
    assert _error(call(format=0x1234)) == gl.GL_INVALID_ENUM
    assert _error(call(type=0x1234)) == gl.GL_INVALID_ENUM
    assert _error(lambda: gl.glTexImage2D(0x1234, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)) \
        == gl.GL_INVALID_ENUM
    call()()
    assert gl.glGetTexLevelParameteriv(t, 0, gl.GL_TEXTURE_WIDTH) == 4
    assert gl.glGetTexLevelParameteriv(t, 0, gl.GL_TEXTURE_INTERNAL_FORMAT) == gl.GL_RGBA
    # Sub-images must fit the level.
    assert _error(lambda: gl.glTexSubImage2D(t, 0, 2, 2, 3, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                             np.zeros((3, 3, 4), np.uint8))) == gl.GL_INVALID_VALUE
    assert _error(lambda: gl.glTexSubImage2D(t, 1, 0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                             np.zeros((1, 1, 4), np.uint8))) == gl.GL_INVALID_OPERATION


def test_unpack_alignment(ctx):
    """Rows of bytes input start at multiples of GL_UNPACK_ALIGNMENT (default 4)."""
    t = gl.GL_TEXTURE_2D
    rows = [bytes([10 * j + i for i in range(3)]) + b"\xff" for j in range(2)]  # 1x2 RGB, rows padded to 4
    gl.glTexImage2D(t, 0, gl.GL_RGB, 1, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, b"".join(rows))
    back = gl.glGetTexImage(t, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    assert back == bytes([0, 1, 2, 10, 11, 12])
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(t, 0, gl.GL_RGB, 1, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(range(6)))
    assert gl.glGetTexImage(t, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE) == bytes(range(6))
    # Too short for the rows GL would read: refused rather than read past the end.
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
    assert _error(lambda: gl.glTexImage2D(t, 0, gl.GL_RGB, 3, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                                          bytes(18))) == gl.GL_INVALID_OPERATION


def test_formats_stored(ctx):
    t = gl.GL_TEXTURE_2D
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(t, 0, gl.GL_LUMINANCE, 2, 1, 0, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, bytes([7, 200]))
    assert gl.glGetTexImage(t, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == bytes([7, 0, 0, 255, 200, 0, 0, 255])
    gl.glTexImage2D(t, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGB, gl.GL_FLOAT, np.array([0.5, 1.0, 0.0], np.float32))
    assert gl.glGetTexImage(t, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE) == bytes([128, 255, 0, 255])


def test_incomplete_texture_draws_untextured():
    """GL's default min filter wants mipmaps: with level 0 only, texturing is off, silently."""
    with gl.Context(16, 16) as c:
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes([255, 0, 0] * 4))
        gl.glColor3f(0.0, 1.0, 0.0)
        gl.glRectf(-1, -1, 1, 1)
        assert tuple(c.read_color()[8, 8]) == (0, 255, 0, 255)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glRectf(-1, -1, 1, 1)
        assert tuple(c.read_color()[8, 8]) == (0, 0, 0, 255)  # green modulated by red


def test_texcoord_inside_begin(ctx):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glTexCoord2f(0.25, 0.5)
    gl.glEnd()
    assert list(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)) == [0.25, 0.5, 0.0, 1.0]
    gl.glTexCoord4f(1, 2, 3, 4)
    assert list(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)) == [1, 2, 3, 4]
    assert _error(lambda: (gl.glBegin(gl.GL_TRIANGLES), gl.glBindTexture(gl.GL_TEXTURE_2D, 1), gl.glEnd())) \
        == gl.GL_INVALID_OPERATION


# ---------------------------------------------------------------------------
# (2) Conformance with Mesa

FILTERS = ["GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
           "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"]
WRAPS = ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_MIRRORED_REPEAT"]
ENVS = ["GL_MODULATE", "GL_REPLACE", "GL_DECAL", "GL_BLEND"]


def _cases():
    """(id, scene, args, control args)."""
    for i, wm in enumerate(WRAPS):
        other = WRAPS[(i + 1) % 4]
        yield f"wrap-{wm[3:].lower()}", S.wrap, (wm,), (other,)
        # With GL_NEAREST, GL_CLAMP never reaches the border: it draws as GL_CLAMP_TO_EDGE.
        near_other = "GL_REPEAT" if wm == "GL_CLAMP" else other
        yield f"wrap-{wm[3:].lower()}-nearest", S.wrap, (wm, "GL_NEAREST"), (near_other, "GL_NEAREST")
    yield "magnify-nearest", S.magnify, ("GL_NEAREST",), ("GL_LINEAR",)
    yield "magnify-linear", S.magnify, ("GL_LINEAR",), ("GL_NEAREST",)
    for i, f in enumerate(FILTERS):
        control = ("GL_LINEAR_MIPMAP_LINEAR",) if f != "GL_LINEAR_MIPMAP_LINEAR" else ("GL_NEAREST",)
        yield f"ground-{f[3:].lower()}", S.ground, (f,), control
    yield "ground-arrays", S.ground, ("GL_LINEAR_MIPMAP_LINEAR", True), ("GL_NEAREST", True)
    yield "glu-mipmaps-100x60", S.glu_mipmaps, (100, 60), (100, 60, False)
    yield "glu-mipmaps-37x23", S.glu_mipmaps, (37, 23), (37, 23, False)
    for i, e in enumerate(ENVS):
        other = ENVS[(i + 1) % 4]
        yield f"env-{e[3:].lower()}", S.env, (e,), (other,)
        # On an RGB texture GL_REPLACE and GL_DECAL are the same function: the control is GL_MODULATE.
        rgb_other = "GL_REPLACE" if e == "GL_MODULATE" else "GL_MODULATE"
        yield f"env-{e[3:].lower()}-rgb", S.env, (e, False, "GL_RGB"), (rgb_other, False, "GL_RGB")
        yield f"env-{e[3:].lower()}-lit", S.env, (e, True), (other, True)
    yield "separate-specular", S.separate_specular, (True,), (False,)
    yield "single-color-specular", S.separate_specular, (False,), (True,)
    yield "texgen-object-linear", S.texgen, ("GL_OBJECT_LINEAR",), ("GL_EYE_LINEAR",)
    yield "texgen-eye-linear", S.texgen, ("GL_EYE_LINEAR",), ("GL_OBJECT_LINEAR",)
    yield "texgen-sphere-map", S.texgen, ("GL_SPHERE_MAP",), ("GL_EYE_LINEAR",)
    yield "texture-matrix", S.texmatrix, (30.0, 2.0), (0.0, 1.0)
    yield "tex-sub-image", S.subimage, (True,), (False,)
    yield "format-luminance", S.formats, ("GL_LUMINANCE",), ("GL_RGB",)
    yield "format-luminance-alpha-replace", S.formats, ("GL_LUMINANCE_ALPHA", "GL_UNSIGNED_BYTE", None, "GL_REPLACE"), \
        ("GL_LUMINANCE", "GL_UNSIGNED_BYTE", None, "GL_REPLACE")
    yield "format-rgb", S.formats, ("GL_RGB",), ("GL_LUMINANCE",)
    yield "format-rgba-float", S.formats, ("GL_RGBA", "GL_FLOAT"), ("GL_RGB", "GL_FLOAT")
    yield "format-rgb-as-luminance", S.formats, ("GL_RGB", "GL_UNSIGNED_BYTE", "GL_LUMINANCE"), ("GL_RGB",)
    yield "format-luminance-blend", S.formats, ("GL_LUMINANCE", "GL_UNSIGNED_BYTE", None, "GL_BLEND"), \
        ("GL_LUMINANCE",)
    yield "many-objects", S.many_objects, (True,), (False,)


CASES = {name: (scene, args, control) for name, scene, args, control in _cases()}

# Measured mismatches (see docs/gl.md): bilinear minification without mipmaps of a
# high-frequency texture far away differs from llvmpipe (which softpipe matches exactly)
# by up to 6 LSB on ~500 pixels.  The raster kernel interpolates texture coordinates over
# the snapped triangle (barycentrics from the fixed-point edge functions), llvmpipe over
# the unsnapped one (tests/test_texture.py's SNAP_BUG): many texels per pixel amplify it.
# Cases that would need a looser tolerance than the measured one: none since attributes follow the
# unsnapped vertices (the ground plane with GL_LINEAR minification was up to 6 LSB off before).
KNOWN: dict = {}


@pytest.mark.mesa
@pytest.mark.parametrize("name", list(CASES))
def test_matches_mesa(name):
    imagecmp.mesa_or_skip()
    scene, args, control = CASES[name]
    expected = mesa_image(scene, args)
    actual, _ = render_raster(scene, args)
    imagecmp.compare(actual, expected, tol=KNOWN.get(name, imagecmp.DEFAULT), name=f"gl_texture_{name}")
    assert (actual[..., :3] != actual[0, 0, :3]).any(-1).sum() > 500, "the scene draws almost nothing"
    if control is not None:
        other, _ = render_raster(scene, control)
        bad = imagecmp.diff_images(other, expected).n_bad
        assert bad >= CONTROL_MIN_BAD, f"the control {control} looks like the case ({bad} pixels differ)"


@pytest.mark.mesa
def test_ground_linear_within_default():
    # Bilinear minification without mipmaps over many texels per pixel: the case that showed attributes
    # interpolated over snapped vertices (up to 6 LSB from llvmpipe); now within the default tolerance.
    imagecmp.mesa_or_skip()
    expected = mesa_image(S.ground, ("GL_LINEAR",))
    actual, _ = render_raster(S.ground, ("GL_LINEAR",))
    imagecmp.compare(actual, expected, tol=imagecmp.DEFAULT, name="gl_texture_ground_linear_default")


# ---------------------------------------------------------------------------
# (3) Batching


def test_textured_objects_batch():
    image, draws = render_raster(S.many_objects, (True,))
    assert draws == 1  # six quads, six modelviews, one texture: one pipeline trip


def test_texture_change_splits_batch():
    def two_textures(GL, GLU, w, h):
        for k in range(2):
            GL.glBindTexture(GL.GL_TEXTURE_2D, k + 1)
            GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
            GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 1, 1, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                            bytes([255 * (1 - k), 255 * k, 0, 0]))
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 1)
        GL.glRectf(-1, -1, 0, 1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 2)
        GL.glRectf(0, -1, 1, 1)

    image, draws = render_raster(two_textures, (), 16, 8)
    assert draws == 2
    assert tuple(image[4, 2]) == (255, 0, 0, 255) and tuple(image[4, 13]) == (0, 255, 0, 255)


def test_texgen_under_many_modelviews_matches_one_by_one():
    """Eye-linear generation with per-object modelviews: batching must not change the picture."""
    def scene(GL, GLU, w, h, flush_each):
        S.texgen(GL, GLU, w, h, "GL_OBJECT_LINEAR")
        for i in range(3):
            GL.glPushMatrix()
            GL.glTranslatef(-0.5 + 0.5 * i, 0.0, 0.0)
            GL.glScalef(0.3, 0.3, 0.3)
            GL.glBegin(GL.GL_QUADS)
            for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                GL.glVertex2f(x, y)
            GL.glEnd()
            if flush_each:
                GL.glFlush()
            GL.glPopMatrix()

    a, _ = render_raster(scene, (False,))
    b, _ = render_raster(scene, (True,))
    assert np.array_equal(a, b)


if __name__ == "__main__":
    from raster.gl import mesa  # noqa: F401

    for name, (scene, args, control) in CASES.items():
        llvm = mesa_image(scene, args)
        soft = mesa_image(scene, args, driver="softpipe")
        ours, draws = render_raster(scene, args)
        r1 = imagecmp.diff_images(ours, llvm)
        r2 = imagecmp.diff_images(soft, llvm)
        print(f"{name:40s} raster-llvmpipe bad {r1.n_bad:5d} max {r1.max_diff:3d} unexplained {r1.n_unexplained:4d}"
              f" | softpipe-llvmpipe bad {r2.n_bad:5d} max {r2.max_diff:3d}")
