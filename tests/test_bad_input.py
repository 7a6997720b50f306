"""Bad input: NaN or infinite coordinates, indices out of range, wrong shapes and dtypes, negative or
zero sizes.

- The scene API (``raster.Mesh``, ``render``, ``Camera``, ``Light``, ``Material``, ``Texture``,
  ``raster.transform``, ``raster.texmap``) raises ValueError or TypeError naming the argument, and
  the offending row where there is one, before anything reaches a kernel (``SCENE_API``).
- ``raster.pipeline.draw``, which both front ends lower to, drops the triangles of a vertex whose
  clip position is not finite (NaN or infinite input, or finite input overflowing in the
  transforms), as Mesa does, and draws the rest.
- ``raster.gl`` records the GL error Mesa records for the same call (compared through the image:
  ``gl_bad_input_scenes.error_of_call`` clears to a colour encoding the code), and drops primitives
  with non-finite vertices as Mesa does (compared with Mesa's picture).
- Nothing is written outside the framebuffer: the padding of its last tiles stays untouched.
"""

from __future__ import annotations

import numpy as np
import pytest

import gl_bad_input_scenes as B
import imagecmp
import raster
from kernels import resolve
from raster import pipeline, texmap, transform
from raster.framebuffer import Framebuffer
from raster.state import DrawState
from test_gl_conformance import render_raster

NAN, INF = float("nan"), float("inf")
P = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
I = [[0, 1, 2]]
IMG = np.zeros((2, 2, 3), np.uint8)


def _mesh(**kw):
    return raster.Mesh(kw.pop("positions", P), kw.pop("indices", I), **kw)


def _render(**kw):
    args = dict(scene=_mesh(), camera=raster.Camera(), width=8, height=8)
    args.update(kw)
    return raster.render(args.pop("scene"), args.pop("camera"), args.pop("width"), args.pop("height"), **args)


# (what, call, exception, words the message must contain: the argument and the offending row)
SCENE_API = [
    ("positions NaN", lambda: _mesh(positions=[[0, 0, 0], [1, NAN, 0], [0, 1, 0]]), ValueError, "positions row 1"),
    ("positions inf", lambda: _mesh(positions=[[0, 0, 0], [1, 0, 0], [0, 1, -INF]]), ValueError, "positions row 2"),
    ("positions 1-D", lambda: _mesh(positions=[0, 0, 0]), ValueError, r"positions must have shape"),
    ("positions (N, 2)", lambda: _mesh(positions=np.zeros((3, 2))), ValueError, r"positions must have shape"),
    ("positions (N, 5)", lambda: _mesh(positions=np.zeros((3, 5))), ValueError, r"positions must have shape"),
    ("positions strings", lambda: _mesh(positions=[["a", "b", "c"]] * 3), TypeError, "positions must be numeric"),
    ("positions objects", lambda: _mesh(positions=np.array([[None] * 3] * 3)), TypeError, "positions must be numeric"),
    ("positions complex", lambda: _mesh(positions=np.zeros((3, 3), complex)), TypeError, "positions must be real"),
    ("positions ragged", lambda: _mesh(positions=[[0, 0, 0], [1, 0], [0, 1, 0]]), ValueError,
     "positions must be a rectangular array"),
    ("positions None", lambda: _mesh(positions=None), TypeError, "positions"),
    ("index past the end", lambda: _mesh(indices=[[0, 1, 2], [0, 1, 3]]), ValueError, r"indices row 1 .*\[0, 1, 3\]"),
    ("index negative", lambda: _mesh(indices=[[0, 1, 2], [2, 1, 0], [0, -1, 2]]), ValueError, "indices row 2"),
    ("index 2**63", lambda: _mesh(indices=np.array([[0, 1, 2**63]], np.uint64)), ValueError, "indices row 0"),
    ("indices float", lambda: _mesh(indices=[[0.0, 1.0, 2.0]]), TypeError, "indices must be integers"),
    ("indices bool", lambda: _mesh(indices=[[True, False, True]]), TypeError, "indices must be integers"),
    ("indices (M, 4)", lambda: _mesh(indices=[[0, 1, 2, 0]]), ValueError, r"indices must have shape \(M, 3\)"),
    ("indices 1-D", lambda: _mesh(indices=[0, 1, 2]), ValueError, r"indices must have shape \(M, 3\)"),
    ("indices None", lambda: _mesh(indices=None), TypeError, "indices"),
    ("colours NaN", lambda: _mesh(colors=[[1, 0, 0], [NAN, 0, 0], [1, 0, 0]]), ValueError, "colors row 1"),
    ("colours too few", lambda: _mesh(colors=[[1, 0, 0]] * 2), ValueError, r"colors must have one row per vertex \(3\)"),
    ("colours (N, 2)", lambda: _mesh(colors=[[1, 0]] * 3), ValueError, "colors must have shape"),
    ("colours a name", lambda: _mesh(colors="red"), TypeError, "colors must be numeric"),
    ("normals NaN", lambda: _mesh(normals=[[0, 0, 1], [0, 0, 1], [0, NAN, 1]]), ValueError, "normals row 2"),
    ("normals too many", lambda: _mesh(normals=[[0, 0, 1]] * 4), ValueError, "normals must have one row per vertex"),
    ("normals (N, 4)", lambda: _mesh(normals=[[0, 0, 1, 0]] * 3), ValueError, "normals must have shape"),
    ("uvs inf", lambda: _mesh(uvs=[[0, 0], [1, INF], [0, 1]]), ValueError, "uvs row 1"),
    ("uvs too few", lambda: _mesh(uvs=[[0, 0]] * 2), ValueError, "uvs must have one row per vertex"),
    ("uvs without texture's partner", lambda: _mesh(texture=raster.Texture(IMG)), ValueError, "needs uvs"),
    ("transform NaN", lambda: _mesh(transform=np.full((4, 4), NAN)), ValueError, "transform has non-finite"),
    ("transform 3x3", lambda: _mesh(transform=np.eye(3)), ValueError, r"transform must be a \(4, 4\)"),
    ("transform a word", lambda: _mesh(transform="eye"), TypeError, "transform must be numeric"),
    ("material a dict", lambda: _mesh(material={}), TypeError, "material must be a raster.Material"),
    ("texture an array", lambda: _mesh(uvs=[[0, 0]] * 3, texture=IMG), TypeError, "texture must be a raster.Texture"),
    ("width 0", lambda: _render(width=0), ValueError, "width"),
    ("height -1", lambda: _render(height=-1), ValueError, "height"),
    ("width 8.5", lambda: _render(width=8.5), TypeError, "width must be an integer"),
    ("width True", lambda: _render(width=True), TypeError, "width must be an integer"),
    ("width '8'", lambda: _render(width="8"), TypeError, "width must be an integer"),
    ("width 1e9", lambda: _render(width=10**9, height=10**9), ValueError, "width"),
    ("background NaN", lambda: _render(background=(NAN, 0, 0)), ValueError, "background"),
    ("background of 2", lambda: _render(background=(0, 0)), ValueError, "background"),
    ("depth_func unknown", lambda: _render(depth_func="lesser"), ValueError, "depth_func"),
    ("cull unknown", lambda: _render(cull="both"), ValueError, "cull"),
    ("front_face unknown", lambda: _render(front_face="left"), ValueError, "front_face"),
    ("shading unknown", lambda: _render(shading="gouraud"), ValueError, "shading"),
    ("texture_env unknown", lambda: _render(texture_env="add"), ValueError, "texture_env"),
    ("scene an int", lambda: _render(scene=3), TypeError, "scene"),
    ("a mesh list with junk", lambda: _render(scene=[_mesh(), 3]), TypeError, r"meshes\[1\]"),
    ("view NaN", lambda: raster.Camera(np.full((4, 4), NAN)), ValueError, "view has non-finite"),
    ("projection 3x4", lambda: raster.Camera(np.eye(4), np.zeros((3, 4))), ValueError, "projection must be"),
    ("view a word", lambda: raster.Camera("x"), TypeError, "view must be numeric"),
    ("lights with junk", lambda: raster.Scene([], lights=[raster.Light(), 1]), TypeError, r"lights\[1\]"),
    ("ambient NaN", lambda: raster.Scene([], ambient=(NAN, 0, 0, 1)), ValueError, "ambient"),
    ("light position NaN", lambda: raster.Light(position=(NAN, 0, 0, 1)), ValueError, "position"),
    ("light position of 2", lambda: raster.Light(position=(0, 0)), ValueError, "position"),
    ("spot_cutoff 95", lambda: raster.Light(spot_cutoff=95), ValueError, "spot_cutoff"),
    ("spot_cutoff NaN", lambda: raster.Light(spot_cutoff=NAN), ValueError, "spot_cutoff"),
    ("spot_cutoff a word", lambda: raster.Light(spot_cutoff="x"), TypeError, "spot_cutoff"),
    ("spot_exponent NaN", lambda: raster.Light(spot_exponent=NAN), ValueError, "spot_exponent"),
    ("attenuation negative", lambda: raster.Light(attenuation=(1, -1, 0)), ValueError, "attenuation"),
    ("attenuation all zero", lambda: raster.Light(attenuation=(0, 0, 0)), ValueError, "attenuation"),
    ("light space unknown", lambda: raster.Light(space="object"), ValueError, "space"),
    ("shininess 129", lambda: raster.Material(shininess=129), ValueError, "shininess"),
    ("shininess NaN", lambda: raster.Material(shininess=NAN), ValueError, "shininess"),
    ("diffuse NaN", lambda: raster.Material(diffuse=(NAN, 0, 0, 1)), ValueError, "diffuse"),
    ("diffuse of 5", lambda: raster.Material(diffuse=(1, 0, 0, 1, 1)), ValueError, "diffuse"),
    ("diffuse a word", lambda: raster.Material(diffuse="red"), TypeError, "diffuse must be numeric"),
    ("texture empty", lambda: raster.Texture(np.zeros((0, 4, 3), np.uint8)), ValueError, "image must not be empty"),
    ("texture 1-D", lambda: raster.Texture(np.zeros(4, np.uint8)), ValueError, "image must be"),
    ("texture 5 channels", lambda: raster.Texture(np.zeros((2, 2, 5), np.uint8)), ValueError, "image must be"),
    ("texture NaN", lambda: raster.Texture(np.full((2, 2, 3), NAN)), ValueError, "image has NaN"),
    ("texture int64", lambda: raster.Texture(np.zeros((2, 2, 3), np.int64)), TypeError, "image must be uint8"),
    ("texture 16385 wide", lambda: raster.Texture(np.zeros((1, 16385), np.uint8)), ValueError, "largest texture side"),
    ("texture a word", lambda: raster.Texture("x"), TypeError, "image must be an array"),
    ("min_filter unknown", lambda: raster.Texture(IMG, min_filter="cubic"), ValueError, "min_filter"),
    ("min_filter an int", lambda: raster.Texture(IMG, min_filter=3), TypeError, "min_filter"),
    ("wrap_s unknown", lambda: raster.Texture(IMG, wrap_s="border"), ValueError, "wrap_s"),
    ("border_color NaN", lambda: raster.Texture(IMG, border_color=(NAN, 0, 0, 0)), ValueError, "border_color"),
    ("min_lod NaN", lambda: raster.Texture(IMG, min_lod=NAN), ValueError, "min_lod"),
    ("lod_bias inf", lambda: raster.Texture(IMG, lod_bias=INF), ValueError, "lod_bias"),
    ("base_level -1", lambda: raster.Texture(IMG, base_level=-1), ValueError, "base_level"),
    ("max_level 2.5", lambda: raster.Texture(IMG, max_level=2.5), TypeError, "max_level"),
    ("mipmaps unknown", lambda: raster.Texture(IMG, mipmaps="yes"), ValueError, "mipmaps"),
    ("float_texels 1", lambda: raster.Texture(IMG, float_texels=1), TypeError, "float_texels"),
    ("look_at eye NaN", lambda: transform.look_at((NAN, 0, 0), (0, 0, 0), (0, 1, 0)), ValueError, "eye"),
    ("look_at eye at at", lambda: transform.look_at((0, 0, 0), (0, 0, 0), (0, 1, 0)), ValueError, "eye and at"),
    ("look_at up along the view", lambda: transform.look_at((0, 0, 1), (0, 0, 0), (0, 0, 1)), ValueError, "up"),
    ("look_at eye of 2", lambda: transform.look_at((0, 0), (0, 0, 0), (0, 1, 0)), ValueError, "eye"),
    ("perspective fovy 0", lambda: transform.perspective(0, 1, 1, 10), ValueError, "fovy"),
    ("perspective fovy 180", lambda: transform.perspective(180, 1, 1, 10), ValueError, "fovy"),
    ("perspective near 0", lambda: transform.perspective(60, 1, 0, 10), ValueError, "near"),
    ("perspective near -1", lambda: transform.perspective(60, 1, -1, 10), ValueError, "near"),
    ("perspective near = far", lambda: transform.perspective(60, 1, 1, 1), ValueError, "near and far"),
    ("perspective aspect 0", lambda: transform.perspective(60, 0, 1, 10), ValueError, "aspect"),
    ("perspective aspect NaN", lambda: transform.perspective(60, NAN, 1, 10), ValueError, "aspect"),
    ("perspective fovy a word", lambda: transform.perspective("60", 1, 1, 10), TypeError, "fovy"),
    ("frustum left = right", lambda: transform.frustum(1, 1, -1, 1, 1, 10), ValueError, "left and right"),
    ("ortho -inf", lambda: transform.ortho(-INF, 1, -1, 1, 1, 2), ValueError, "left"),
    ("translate NaN", lambda: transform.translate(NAN, 0, 0), ValueError, "translate x"),
    ("rotate about 0", lambda: transform.rotate(30, 0, 0, 0), ValueError, "axis"),
    ("viewport width 0", lambda: transform.viewport(0, 0, 0, 10), ValueError, "width"),
    ("normal_matrix singular", lambda: transform.normal_matrix(np.zeros((4, 4))), ValueError, "singular"),
    ("invert singular", lambda: transform.invert(np.zeros((4, 4))), ValueError, "singular"),
    ("parametric nu 0", lambda: texmap.parametric(0, 4), ValueError, "nu"),
    ("parametric nu 2.5", lambda: texmap.parametric(2.5, 4), TypeError, "nu"),
    ("textured_plane size 0", lambda: texmap.textured_plane(0.0), ValueError, "size"),
    ("textured_sphere radius -1", lambda: texmap.textured_sphere(-1.0), ValueError, "radius"),
    ("textured_torus minor NaN", lambda: texmap.textured_torus(1.0, NAN), ValueError, "minor"),
    ("cylindrical_uv NaN", lambda: texmap.cylindrical_uv([[0, 0, 0], [0, NAN, 0]]), ValueError, "positions .*row 1"),
    ("cylindrical_uv axis w", lambda: texmap.cylindrical_uv(P, axis="w"), ValueError, "axis"),
    ("cylindrical_uv empty height", lambda: texmap.cylindrical_uv(P, height_range=(1, 1)), ValueError, "height_range"),
    ("spherical_uv centre NaN", lambda: texmap.spherical_uv(P, centre=(NAN, 0, 0)), ValueError, "centre"),
    ("spherical index past the end", lambda: texmap.spherical(P, [[0, 1, 2], [0, 1, 5]]), ValueError,
     r"indices .*row 1 is \[0, 1, 5\]"),
    ("spherical indices float", lambda: texmap.spherical(P, [[0.0, 1.0, 2.0]]), TypeError, "indices"),
    ("cylindrical attributes too few", lambda: texmap.cylindrical(P, I, attributes=dict(normals=np.zeros((2, 3)))),
     ValueError, r"attributes\['normals'\]"),
    ("die_texture 0", lambda: texmap.die_texture(0), ValueError, "size"),
]


@pytest.mark.parametrize("call, error, words", [pytest.param(c, e, w, id=i) for i, c, e, w in SCENE_API])
def test_scene_api_names_the_argument(call, error, words):
    with pytest.raises(error, match=words):
        call()


# ---------------------------------------------------------------------------
# pipeline.draw: non-finite clip positions drop their triangles


def _draw(positions, triangles, projection):
    fb = Framebuffer(24, 16)
    fb.clear(color=(0.0, 0.0, 0.0, 0.0), depth=1.0)
    state = DrawState(clip_from_eye=projection, viewport=(0, 0, 24, 16), depth_test=True)
    n = len(positions)
    colors = np.tile([0.3, 0.6, 0.9, 1.0], (n, 1)) - 0.04 * np.arange(n)[:, None]  # vertex k's own colour
    pipeline.draw(fb, state, np.asarray(positions, float), np.asarray(triangles), colors)
    return fb.read_color(), fb.read_depth()


GOOD = [[-1.0, -1.0, -2.0, 1.0], [1.0, -1.0, -2.0, 1.0], [0.0, 1.0, -2.0, 1.0]]
PROJECTIONS = {"perspective": transform.perspective(60, 1.5, 0.1, 10), "ortho": transform.ortho(-2, 2, -2, 2, -5, 5)}


@pytest.mark.parametrize("projection", list(PROJECTIONS))
@pytest.mark.parametrize("coordinate", [0, 1, 2, 3])
@pytest.mark.parametrize("value", [NAN, INF, -INF])
def test_non_finite_vertices_drop_their_triangles(projection, coordinate, value):
    """A triangle in front of GOOD with one non-finite coordinate draws nothing; GOOD is drawn whole."""
    proj = PROJECTIONS[projection]
    bad = [[-1.5, -0.5, -1.5, 1.0], [1.5, -0.5, -1.5, 1.0], [0.0, 1.5, -1.5, 1.0]]
    bad[1][coordinate] = value
    color, depth = _draw(GOOD + bad, [[0, 1, 2], [3, 4, 5]], proj)
    want_color, want_depth = _draw(GOOD, [[0, 1, 2]], proj)
    assert np.isfinite(depth).all()
    np.testing.assert_array_equal(color, want_color)
    np.testing.assert_array_equal(depth, want_depth)
    assert (color[..., 3] > 0).sum() > 30


def test_finite_input_that_overflows_in_the_transforms_is_dropped():
    """Positions of 1e300 under a scale of 1e10 are finite but overflow in eye space: the scene API
    takes them (they are finite), the pipeline drops their triangles, the rest is drawn."""
    big = raster.Mesh([[1e300, 0, 0], [0, 1e300, 0], [1e300, 1e300, 0]], I, transform=transform.scale(1e10, 1e10, 1))
    near = raster.Mesh([[-1.5, -1.5, 0], [1.5, -1.5, 0], [0, 1.5, 0]], I)
    cam = raster.Camera(transform.translate(0, 0, -3), transform.perspective(60, 1, 0.1, 10))
    f = raster.render([near, big], cam, 16, 16, background=(0, 0, 0, 0))
    g = raster.render([near], cam, 16, 16, background=(0, 0, 0, 0))
    assert np.isfinite(f.depth).all()
    np.testing.assert_array_equal(f.color, g.color)
    assert (g.color[..., 0] > 0).sum() > 10


def test_pipeline_checks_what_its_callers_should_have():
    state = DrawState(viewport=(0, 0, 8, 8))
    fb = Framebuffer(8, 8)
    with pytest.raises(ValueError, match=r"triangles row 1 .*\[0, 1, 9\]"):
        pipeline.draw(fb, state, P, [[0, 1, 2], [0, 1, 9]])
    with pytest.raises(TypeError, match="triangles must be integers"):
        pipeline.draw(fb, state, P, np.array([[0.0, 1.0, 2.0]]))
    with pytest.raises(ValueError, match="positions must have shape"):
        pipeline.draw(fb, state, np.zeros((3, 5)), I)
    with pytest.raises(ValueError, match="colors must have shape"):
        pipeline.draw(fb, state, P, I, np.zeros((2, 4)))
    with pytest.raises(ValueError, match="viewport"):
        pipeline.draw(fb, DrawState(viewport=(0, 0, -1, 8)), P, I)
    for size in ((0, 5), (5, -3)):
        with pytest.raises(ValueError, match="width|height"):
            Framebuffer(*size)


# ---------------------------------------------------------------------------
# Nothing outside the framebuffer


SENTINEL_COLOR = np.uint32(0xDEADBEEF)
SENTINEL_DEPTH = np.float32(-7.0)


def test_nothing_is_written_outside_the_framebuffer():
    """A 70 x 45 framebuffer is stored in 128 x 64 of tiles: after huge triangles drawn through a viewport
    reaching far past its edges, with and without a scissor, the padding still holds its sentinels."""
    fb = Framebuffer(70, 45)
    tw, th = fb.tiles_x * 64, fb.tiles_y * 64
    fb.clear(color=(0.0, 0.0, 0.0, 1.0), depth=1.0)
    inside = np.zeros((th, tw), bool)
    inside[:45, :70] = True
    # Where each pixel of the padded picture is stored in the tiles.
    where = resolve.untile_u32(np.arange(fb.color.size, dtype=np.uint32).reshape(fb.color.shape), tw, th)
    fb.color.reshape(-1)[where[~inside]] = SENTINEL_COLOR
    fb.depth.reshape(-1)[where[~inside]] = SENTINEL_DEPTH
    p = np.array([[-1e4, -1e4, 0.0], [1e4, -1e4, 0.5], [0.0, 1e4, -0.5], [-2, -2, 0.9], [2, -2, 0.9], [0, 2, 0.9]])
    for viewport, scissor in (((-500, -300, 1200, 900), None), ((-10, -10, 100, 80), (60, 40, 1000, 1000)),
                              ((65, 40, 50, 50), None)):
        state = DrawState(viewport=viewport, scissor=scissor, depth_test=True, depth_func="always")
        pipeline.draw(fb, state, p, [[0, 1, 2], [3, 4, 5]], np.ones((6, 4)))
    color = resolve.untile_u32(fb.color, tw, th)
    depth = resolve.untile_f32(fb.depth, tw, th)
    assert (color[~inside] == SENTINEL_COLOR).all()
    assert (depth[~inside] == SENTINEL_DEPTH).all()
    assert (color[inside] == 0xFFFFFFFF).all()  # and everything inside was drawn


# ---------------------------------------------------------------------------
# raster.gl: the GL errors Mesa records, non-finite vertices as Mesa draws them

TEX = [("glBindTexture", ("GL_TEXTURE_2D", 1)), ("glPixelStorei", ("GL_UNPACK_ALIGNMENT", 1))]
TEX4 = TEX + [("glTexImage2D", ("GL_TEXTURE_2D", 0, "GL_RGB", 4, 4, 0, "GL_RGB", "GL_UNSIGNED_BYTE",
                                np.zeros((4, 4, 3), np.uint8)))]
RGB4 = np.zeros((4, 4, 3), np.uint8)
GL_CALLS = {
    "teximage-width--1": (TEX, ("glTexImage2D", ("GL_TEXTURE_2D", 0, "GL_RGB", -1, 4, 0, "GL_RGB", "GL_UNSIGNED_BYTE", RGB4))),
    "teximage-level--1": (TEX, ("glTexImage2D", ("GL_TEXTURE_2D", -1, "GL_RGB", 4, 4, 0, "GL_RGB", "GL_UNSIGNED_BYTE", RGB4))),
    "teximage-border-2": (TEX, ("glTexImage2D", ("GL_TEXTURE_2D", 0, "GL_RGB", 4, 4, 2, "GL_RGB", "GL_UNSIGNED_BYTE", RGB4))),
    "teximage-32768-wide": (TEX, ("glTexImage2D", ("GL_TEXTURE_2D", 0, "GL_RGB", 32768, 1, 0, "GL_RGB",
                                                   "GL_UNSIGNED_BYTE", None))),
    "teximage-bad-format": (TEX, ("glTexImage2D", ("GL_TEXTURE_2D", 0, "GL_RGB", 4, 4, 0, 0x1234, "GL_UNSIGNED_BYTE", RGB4))),
    "teximage-0x0": (TEX, ("glTexImage2D", ("GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None))),
    "texsubimage-past-the-edge": (TEX4, ("glTexSubImage2D", ("GL_TEXTURE_2D", 0, 2, 2, 4, 4, "GL_RGB", "GL_UNSIGNED_BYTE",
                                                             RGB4))),
    "texsubimage-negative": (TEX4, ("glTexSubImage2D", ("GL_TEXTURE_2D", 0, -1, 0, 4, 4, "GL_RGB", "GL_UNSIGNED_BYTE",
                                                        RGB4))),
    "texparameter-bad-value": (TEX, ("glTexParameteri", ("GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_REPEAT"))),
    "texparameter-bad-name": (TEX, ("glTexParameteri", ("GL_TEXTURE_2D", 0x1234, "GL_LINEAR"))),
    "texenv-bad-mode": ([], ("glTexEnvi", ("GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_LINEAR"))),
    "shininess-129": ([], ("glMaterialf", ("GL_FRONT", "GL_SHININESS", 129.0))),
    "shininess--1": ([], ("glMaterialf", ("GL_FRONT", "GL_SHININESS", -1.0))),
    "material-bad-face": ([], ("glMaterialf", (0x1234, "GL_SHININESS", 10.0))),
    "spot-cutoff-95": ([], ("glLightf", ("GL_LIGHT0", "GL_SPOT_CUTOFF", 95.0))),
    "spot-exponent--1": ([], ("glLightf", ("GL_LIGHT0", "GL_SPOT_EXPONENT", -1.0))),
    "spot-exponent-129": ([], ("glLightf", ("GL_LIGHT0", "GL_SPOT_EXPONENT", 129.0))),
    "attenuation--1": ([], ("glLightf", ("GL_LIGHT0", "GL_CONSTANT_ATTENUATION", -1.0))),
    "light-8": ([], ("glLightfv", (("GL+", "GL_LIGHT0", 8), "GL_DIFFUSE", (1.0, 1.0, 1.0, 1.0)))),
    "matrixmode-bad": ([], ("glMatrixMode", (0x1234,))),
    "shademodel-bad": ([], ("glShadeModel", (0x1234,))),
    "depthfunc-bad": ([], ("glDepthFunc", (0x1234,))),
    "cullface-bad": ([], ("glCullFace", (0x1234,))),
    "frontface-bad": ([], ("glFrontFace", (0x1234,))),
    "colormaterial-bad": ([], ("glColorMaterial", ("GL_FRONT", 0x1234))),
    "lightmodel-bad": ([], ("glLightModeli", (0x1234, 1))),
    "enable-bad": ([], ("glEnable", (0x1234,))),
    "viewport--1": ([], ("glViewport", (0, 0, -1, 5))),
    "scissor--1": ([], ("glScissor", (0, 0, -1, 1))),
    "depthrange-nan": ([], ("glDepthRange", (NAN, 1.0))),
    "clearcolor-nan": ([], ("glClearColor", (NAN, 0.0, 0.0, 1.0))),
    "begin-bad": ([], ("glBegin", (0x1234,))),
    "texcoordpointer-size-5": ([], ("glTexCoordPointer", (5, "GL_FLOAT", 0, np.zeros(10, np.float32)))),
    "normalpointer-bad-type": ([], ("glNormalPointer", ("GL_UNSIGNED_BYTE", 0, np.zeros(9, np.uint8)))),
    "drawelements-bad-mode": ([], ("glDrawElements", (0x1234, 3, "GL_UNSIGNED_INT", np.array([0, 1, 2], np.uint32)))),
}


def _error_code(color):
    r, g = (int(v) for v in color[0, 0, :2])
    return r | (g << 8)


@pytest.mark.mesa
@pytest.mark.parametrize("name", list(GL_CALLS))
def test_gl_records_the_error_mesa_records(name):
    """The same code (GL_NO_ERROR included).  PyOpenGL raises some codes at once and leaves others to
    glGetError; raster.gl always raises, as PyOpenGL's checked calls do, so only the code is compared."""
    imagecmp.mesa_or_skip()
    from raster.gl import mesa

    setup, call = GL_CALLS[name]
    got = _error_code(render_raster(B.error_of_call, 4, 4, (setup, call))[0])
    want = _error_code(mesa.render(B.error_of_call, 4, 4, args=(setup, call)).color)
    assert got == want, f"raster.gl recorded {got:#x}, Mesa {want:#x}"


@pytest.mark.parametrize("call", [("glLightf", ("GL_LIGHT0", "GL_SPOT_CUTOFF", NAN)),
                                  ("glMaterialf", ("GL_FRONT", "GL_SHININESS", NAN))])
def test_gl_refuses_nan_where_mesa_takes_it(call):
    """GL says a value outside the range is GL_INVALID_VALUE; Mesa's range tests let NaN through (it
    records no error, measured) and lights with NaN.  raster.gl refuses it, keeping NaN out of the
    kernels: a departure from Mesa, on the side of the specification."""
    color = render_raster(B.error_of_call, 4, 4, ([], call))[0]
    assert _error_code(color) == 0x0501  # GL_INVALID_VALUE


@pytest.mark.mesa
def test_gl_non_finite_array_vertices_match_mesa():
    imagecmp.mesa_or_skip()
    from raster.gl import mesa

    color, depth, _ = render_raster(B.nan_in_arrays, 64, 48)
    assert np.isfinite(depth).all()
    ref = mesa.render(B.nan_in_arrays, 64, 48)
    imagecmp.compare(color, ref.color, tol=imagecmp.Tolerance(lsb=1, max_bad_pixels=6, shift=True, max_unexplained=1),
                     name="bad_input_nan_in_arrays")
    # Something was dropped and something drawn: of the 10 triangles, those using vertex 5 or 8 (5 of them).
    drawn = (color[..., :3].astype(int) != [26, 26, 51]).any(-1).sum()
    assert 300 < drawn < 0.8 * 64 * 48


@pytest.mark.parametrize("background, error", [("red", TypeError), ([1, "x", 0], TypeError),
                                               ((1, 0), ValueError), ((1, 0, float("nan")), ValueError)])
def test_render_background_is_named(background, error):
    mesh = raster.Mesh(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]), [[0, 1, 2]])
    camera = raster.Camera.look_at((0.0, 0.0, 3.0), (0.0, 0.0, 0.0))
    with pytest.raises(error, match="background"):
        raster.render(mesh, camera, 8, 8, background=background)
