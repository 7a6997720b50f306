"""Stiff and extreme scenes for tests/test_stiff.py, drawn by raster.gl and by Mesa.

Each ``scene(GL, GLU, w, h, *args)`` is at module level (pickled by
reference to the Mesa worker) and uses only names raster.gl has, so one
function draws the same picture on both.  Every scene clears to a colour no
shape uses, turns the depth test on and draws smooth-shaded shapes whose
colours tell which vertex is which, so a wrong clip, a lost triangle or a
garbage attribute shows in the image.
"""

from __future__ import annotations

import numpy as np

CLEAR = (0.1, 0.1, 0.2)


def _begin(GL, depth_test=True):
    GL.glClearColor(*CLEAR, 1.0)
    GL.glClearDepth(1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glShadeModel(GL.GL_SMOOTH)
    if depth_test:
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_LESS)


def _projection(GL, GLU, kind, *args):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    if kind == "perspective":
        GLU.gluPerspective(*args)
    elif kind == "frustum":
        GL.glFrustum(*args)
    elif kind == "ortho":
        GL.glOrtho(*args)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _triangle(GL, corners, colors, w=None):
    GL.glBegin(GL.GL_TRIANGLES)
    for k, (c, p) in enumerate(zip(colors, corners)):
        GL.glColor3f(*c)
        if w is not None and w[k] != 1.0:
            GL.glVertex4f(*p, w[k])
        else:
            GL.glVertex3f(*p)
    GL.glEnd()


RGBY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0))


def _quad_triangles(corners, colors):
    a, b, c, d = corners
    ca, cb, cc, cd = colors
    return [((a, b, c), (ca, cb, cc)), ((a, c, d), (ca, cc, cd))]


def perspective_geometry(name, *args):
    """(fovy, near, far, triangles) of the perspective scene ``name``: triangles as ((3 eye-space corners),
    (3 rgb colours)) in drawing order, so that tests/test_stiff.py can compute the exact picture too.

    ``near_far_ratio(near, far, near_first)``: two squares 1 and 1.5 units away, drawn in either order,
    and a floor from the near plane's neighbourhood to half the far distance.
    ``field_of_view(fovy)``: a square filling the middle half of the view 2 units away and a smaller,
    nearer triangle.
    ``behind(kind)``: a triangle with one vertex behind the eye (``behind``), one in the eye plane z = 0
    where clip w = 0 (``eye_plane``), or two behind and one in front (``two_behind``).
    ``near_and_far()``: triangles from in front of the near plane to beyond the far one.
    """
    if name == "near_far_ratio":
        near, far, near_first = args
        a = _quad_triangles([(-0.5, -0.3, -1.0), (0.3, -0.3, -1.0), (0.3, 0.5, -1.0), (-0.5, 0.5, -1.0)],
                            [(0.9, 0.2, 0.2)] * 4)
        b = _quad_triangles([(-0.3, -0.6, -1.5), (0.8, -0.6, -1.5), (0.8, 0.4, -1.5), (-0.3, 0.4, -1.5)],
                            [(0.2, 0.9, 0.2)] * 4)
        d = 0.5 * far
        floor = _quad_triangles([(-2.0, -1.0, -1.0), (2.0, -1.0, -1.0), (2.0 * d, -1.0, -d), (-2.0 * d, -1.0, -d)],
                                RGBY)
        return 60.0, near, far, (a + b if near_first else b + a) + floor
    if name == "field_of_view":
        (fovy,) = args
        half = np.tan(np.radians(fovy) / 2.0)  # half the view's half-height at distance 2
        t = np.tan(np.radians(fovy) / 2.0)
        square = _quad_triangles([(-half, -half, -2.0), (half, -half, -2.0), (half, half, -2.0), (-half, half, -2.0)],
                                 RGBY)
        tri = (((-0.8 * t, -0.7 * t, -1.0), (0.1 * t, -0.9 * t, -1.0), (-0.2 * t, 0.6 * t, -1.0)),
               ((1.0, 1.0, 1.0), (0.0, 1.0, 1.0), (1.0, 0.0, 1.0)))
        return fovy, 0.5, 10.0, square + [tri]
    if name == "behind":
        (kind,) = args
        colors = ((1.0, 0.2, 0.2), (0.2, 1.0, 0.2), (0.2, 0.2, 1.0))
        corners = {"behind": ((-1.0, -1.0, -1.0), (1.0, -0.8, -1.2), (0.2, 1.0, 1.0)),
                   "eye_plane": ((-1.0, -1.0, -1.0), (1.0, -0.8, -1.2), (0.2, 1.0, 0.0)),
                   "two_behind": ((-1.0, -1.0, 2.0), (1.0, -0.6, 1.5), (0.1, 0.3, -1.0))}[kind]
        return 90.0, 0.1, 100.0, [(corners, colors)]
    if name == "near_and_far":
        tris = [(((-0.3, -0.4, -0.5), (0.3, -0.4, -0.5), (0.05, 0.6, -10.0)), RGBY[:3]),
                (((-0.9, 0.8, -12.0), (-0.5, -0.1, -0.2), (-0.2, 0.9, -12.0)), RGBY[1:])]
        strip = [((0.2 + 0.12 * k) * (1.0 if k % 2 else 8.0), -0.8 if k % 2 else 3.0, -0.3 if k % 2 else -9.0)
                 for k in range(6)]
        shades = [(0.2 + 0.15 * k, 1.0 - 0.15 * k, 0.5) for k in range(6)]
        for k in range(4):  # strip order: even triangles (k, k+1, k+2), odd ones (k+1, k, k+2)
            i = (k, k + 1, k + 2) if k % 2 == 0 else (k + 1, k, k + 2)
            tris.append((tuple(strip[j] for j in i), tuple(shades[j] for j in i)))
        return 60.0, 1.0, 3.0, tris
    raise ValueError(name)


def perspective_triangles(GL, GLU, w, h, name, *args):
    """The scene ``perspective_geometry(name, *args)`` describes, under gluPerspective, depth test LESS."""
    fovy, near, far, tris = perspective_geometry(name, *args)
    _begin(GL)
    _projection(GL, GLU, "perspective", fovy, w / h, near, far)
    GL.glBegin(GL.GL_TRIANGLES)
    for corners, colors in tris:
        for p, c in zip(corners, colors):
            GL.glColor3f(*c)
            GL.glVertex3f(*p)
    GL.glEnd()


def homogeneous_vertex(GL, GLU, w, h):
    """An orthographic view of a triangle with a vertex given as (x, y, z, 0): a point at infinity, clip w = 0."""
    _begin(GL)
    _projection(GL, GLU, "ortho", -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    _triangle(GL, [(-0.8, -0.8, 0.0), (0.2, -0.6, 0.0), (0.3, 0.2, 0.0)],
              ((1.0, 0.2, 0.2), (0.2, 1.0, 0.2), (0.2, 0.2, 1.0)), w=(1.0, 1.0, 0.0))


def huge_triangle(GL, GLU, w, h, span):
    """One triangle about ``span`` pixels across whose colours vary over it, seen through a small window."""
    _begin(GL)
    _projection(GL, GLU, "ortho", -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    s = span / w  # NDC units per ``span`` pixels (a 2-unit view is w pixels wide)
    _triangle(GL, [(-s, -s, 0.3), (s, -0.3 * s, -0.2), (-0.2 * s, s, 0.1)], RGBY[:3])
    # ... and a small one in front, so the depth of the big one matters.
    _triangle(GL, [(-0.3, -0.3, -0.5), (0.4, -0.2, -0.5), (0.0, 0.5, -0.5)], ((1.0, 1.0, 1.0),) * 3)


def small_and_thin(GL, GLU, w, h):
    """Triangles a hundredth and a thousandth of a pixel across, round pixel centres and between them; slivers 1e-6
    pixels wide along rows of centres, across them, and diagonal; in window coordinates."""
    _begin(GL, depth_test=False)
    _projection(GL, GLU, "ortho", 0.0, w, 0.0, h, -1.0, 1.0)
    GL.glBegin(GL.GL_TRIANGLES)
    for i in range(4):
        for j in range(4):
            x, y = 2.0 + 3 * i + 0.5, 2.0 + 3 * j + 0.5
            if (i + j) % 2:
                x, y = x + 0.3, y + 0.2  # between centres: draws nothing
            e = 1e-2 if j < 2 else 1e-3  # 2.5 sub-pixel steps, or less than half of one (snaps to a point)
            GL.glColor3f(1.0, 0.5, 0.2)
            GL.glVertex2f(x - e, y - e)
            GL.glVertex2f(x + e, y - e)
            GL.glVertex2f(x, y + e)
    d = 1e-6
    for k, (x0, y0, x1, y1) in enumerate([(1.0, 20.5, 30.0, 20.5), (20.5, 1.0, 20.5, 30.0),
                                          (1.3, 1.7, 29.3, 29.7), (2.0, 25.3, 31.0, 25.3)]):
        nx, ny = -(y1 - y0), x1 - x0
        n = d / np.hypot(nx, ny)
        GL.glColor3f(0.2, 0.4 + 0.15 * k, 1.0)
        GL.glVertex2f(x0, y0)
        GL.glVertex2f(x1, y1)
        GL.glVertex2f((x0 + x1) / 2 + nx * n, (y0 + y1) / 2 + ny * n)
    GL.glEnd()


def degenerate(GL, GLU, w, h):
    """Zero-area triangles (collinear, a point, repeated vertices) beside one real triangle."""
    _begin(GL)
    _projection(GL, GLU, "ortho", -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    GL.glBegin(GL.GL_TRIANGLES)
    for tri in ([(-0.9, -0.9), (0.0, 0.0), (0.9, 0.9)],  # collinear
                [(0.3, -0.5), (0.3, -0.5), (0.3, -0.5)],  # a point
                [(-0.5, 0.5), (-0.5, 0.5), (0.5, 0.7)],  # two vertices the same
                [(-0.7, 0.1), (0.8, 0.1), (-0.7, 0.1)],  # first and last the same
                [(-0.6, -0.6), (0.6, -0.5), (0.0, 0.6)]):  # a real one
        for k, (x, y) in enumerate(tri):
            GL.glColor3f(*RGBY[k])
            GL.glVertex3f(x, y, 0.0)
    GL.glEnd()


def far_from_origin(GL, GLU, w, h, offset):
    """A coloured cube of side 1 at ``offset`` on every axis, seen from 3 units away."""
    _begin(GL)
    _projection(GL, GLU, "perspective", 45.0, w / h, 0.5, 10.0)
    o = float(offset)
    GLU.gluLookAt(o + 1.6, o + 1.2, o + 2.2, o, o, o, 0.0, 1.0, 0.0)
    c = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    GL.glBegin(GL.GL_QUADS)
    for f in faces:
        for v in f:
            GL.glColor3f(*(c[v] + 0.5))
            GL.glVertex3d(*(c[v] + o))
    GL.glEnd()


def colors_out_of_range(GL, GLU, w, h):
    """Vertex colours far outside [0, 1], unlit: GL clamps each vertex's colour, then interpolates."""
    _begin(GL)
    _projection(GL, GLU, "ortho", -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    GL.glBegin(GL.GL_TRIANGLES)
    for c, p in zip(((3.0, -2.0, 0.5), (-1.0, 1.5, 20.0), (0.5, 0.5, -7.0)),
                    ((-0.9, -0.9), (0.9, -0.7), (0.0, 0.9))):
        GL.glColor3f(*c)
        GL.glVertex2f(*p)
    GL.glEnd()


def _gradient(tw, th, seed=3):
    """A ``tw`` x ``th`` RGB image whose texels all differ visibly (bottom-up rows)."""
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, size=(th, tw, 3), dtype=np.uint8)


def texture_size(GL, GLU, w, h, tw, th, min_filter, mag_filter, wrap):
    """A ``tw`` x ``th`` texture with all its mip levels (gluBuild2DMipmaps) on a quad that repeats it
    twice, tilted away so one quad spans magnification and minification."""
    _begin(GL)
    _projection(GL, GLU, "perspective", 50.0, w / h, 0.5, 50.0)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGB, tw, th, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, _gradient(tw, th))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, min_filter))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, getattr(GL, mag_filter))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, getattr(GL, wrap))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, getattr(GL, wrap))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBegin(GL.GL_QUADS)
    for s, t, p in ((-0.5, -0.5, (-1.0, -1.0, -1.5)), (1.5, -0.5, (1.0, -1.0, -1.5)),
                    (1.5, 1.5, (1.0, 1.0, -8.0)), (-0.5, 1.5, (-1.0, 1.0, -8.0))):
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(*p)
    GL.glEnd()


def lod_extremes(GL, GLU, w, h, kind, min_filter):
    """Texture coordinates whose screen derivatives are zero (one (s, t) on every vertex) or overflow
    float32 (s, t of +-1e38 on neighbouring vertices), on a 16x16 mipmapped texture."""
    _begin(GL)
    _projection(GL, GLU, "ortho", -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGB, 16, 16, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, _gradient(16, 16))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, getattr(GL, min_filter))
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    if kind == "zero":
        st = [(0.3, 0.7)] * 4
    else:
        st = [(-1e38, -1e38), (1e38, -1e38), (1e38, 1e38), (-1e38, 1e38)]
    GL.glBegin(GL.GL_QUADS)
    for (s, t), p in zip(st, ((-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8))):
        GL.glTexCoord2f(s, t)
        GL.glVertex2f(*p)
    GL.glEnd()
