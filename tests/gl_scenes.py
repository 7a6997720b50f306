"""Fixed-function GL scenes that run unchanged on Mesa and on raster.gl.

Each scene is ``def name(GL, GLU, w, h, *args)``, defined at module level so
it pickles to the Mesa worker (``raster.gl.mesa.render``).  It is written
only against GL names from this small subset, so ``raster.gl`` can draw the
same function:

    glViewport glClearColor glClearDepth glClear glEnable/glDisable
    (GL_DEPTH_TEST, GL_CULL_FACE) glDepthFunc glDepthMask glCullFace
    glFrontFace glShadeModel glMatrixMode glLoadIdentity glLoadMatrixd/f
    glMultMatrixd glPushMatrix/glPopMatrix glTranslated/f glRotated/f
    glScaled/f glFrustum glOrtho gluLookAt gluPerspective glBegin/glEnd
    (triangles, strips, fans, quads) glVertex2f/3f/4f glColor3f/4f/3ub
    glVertexPointer glColorPointer glEnableClientState glDrawArrays
    glDrawElements (numpy arrays)

No lighting, no textures.  Every scene is deterministic: random geometry
comes from a fixed seed.  ``TOLERANCE_SCENES`` lists the scenes on which the
llvmpipe/softpipe difference is measured (tests/test_mesa_reference.py), and
``STEEP_GRADIENT_SCENES`` those measured apart.
"""

from __future__ import annotations

import numpy as np

# -- geometry (plain numpy, no GL) ------------------------------------------


def torus(n_major: int, n_minor: int, major: float = 1.0, minor: float = 0.4):
    """Positions (N, 3) float32, RGBA colours (N, 4) float32, triangles (M, 3) uint32.

    Counter-clockwise seen from outside, so back-face culling keeps the near half.
    """
    u = np.linspace(0.0, 2 * np.pi, n_major, endpoint=False)
    v = np.linspace(0.0, 2 * np.pi, n_minor, endpoint=False)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    ring = major + minor * np.cos(vv)
    pos = np.stack([ring * np.cos(uu), ring * np.sin(uu), minor * np.sin(vv)], -1).reshape(-1, 3)
    col = np.stack(
        [0.5 + 0.5 * np.cos(uu), 0.5 + 0.5 * np.sin(vv), 0.5 + 0.5 * np.sin(uu + vv), np.ones_like(uu)],
        -1,
    ).reshape(-1, 4)
    i, j = np.meshgrid(np.arange(n_major), np.arange(n_minor), indexing="ij")
    a = i * n_minor + j
    b = ((i + 1) % n_major) * n_minor + j
    c = ((i + 1) % n_major) * n_minor + (j + 1) % n_minor
    d = i * n_minor + (j + 1) % n_minor
    tris = np.concatenate([np.stack([a, b, c], -1), np.stack([a, c, d], -1)]).reshape(-1, 3)
    return pos.astype(np.float32), col.astype(np.float32), tris.astype(np.uint32)


def sphere_grid(n_lat: int, n_lon: int):
    """Unit-sphere grid points (n_lat + 1, n_lon + 1, 3) and colours (same shape), float64."""
    th = np.linspace(0.0, np.pi, n_lat + 1)[:, None]
    ph = np.linspace(0.0, 2 * np.pi, n_lon + 1)[None, :]
    p = np.stack(
        np.broadcast_arrays(np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)), -1
    )
    c = 0.5 + 0.5 * p
    return p, c


def random_triangles(seed: int, n: int, centre_spread: float, size: float):
    """``n`` triangles (n, 3, 3) float32 around random centres, colours (n, 3, 3) float32."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform(-centre_spread, centre_spread, (n, 1, 3))
    tri = (centres + rng.uniform(-size, size, (n, 3, 3))).astype(np.float32)
    col = rng.uniform(0.0, 1.0, (n, 3, 3)).astype(np.float32)
    return tri, col


# A column-major (GL memory order) rotation about (1, 1, 0) by 30 degrees and a shift.
def _model_matrix_colmajor():
    axis = np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)
    a = np.radians(30.0)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    r = np.eye(3) + np.sin(a) * k + (1 - np.cos(a)) * (k @ k)
    m = np.eye(4)
    m[:3, :3] = r
    m[:3, 3] = [0.1, -0.2, 0.0]
    return m.T.ravel()  # column-major, as glLoadMatrixd / glMultMatrixd read it


def _clear(GL, r=0.0, g=0.0, b=0.0, a=1.0, depth=1.0):
    GL.glClearColor(r, g, b, a)
    GL.glClearDepth(depth)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


def _perspective(GL, GLU, w, h, fovy=45.0, near=1.0, far=20.0, eye=(0.0, 0.0, 5.0)):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(fovy, w / h, near, far)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(eye[0], eye[1], eye[2], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def _draw_triangles_immediate(GL, tri, col):
    GL.glBegin(GL.GL_TRIANGLES)
    for t, c in zip(tri.tolist(), col.tolist()):
        for p, q in zip(t, c):
            GL.glColor3f(*q)
            GL.glVertex3f(*p)
    GL.glEnd()


# -- harness scenes ---------------------------------------------------------


def red_triangle_upper(GL, GLU, w, h):
    """Black clear; a red triangle in the upper half of NDC at window depth 0.25..0.75."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.0, 0.0)
    GL.glVertex3f(-0.8, 0.1, -0.5)  # window depth 0.25
    GL.glVertex3f(0.8, 0.1, -0.5)
    GL.glVertex3f(0.0, 0.9, 0.5)  # window depth 0.75
    GL.glEnd()


def fill_rule_triangle(GL, GLU, w, h, verts):
    """White triangle ``verts`` (3 window-space (x, y), y up) on black, no depth test."""
    _clear(GL)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 1.0, 1.0)
    for x, y in verts:
        GL.glVertex2f(x, y)
    GL.glEnd()


def fill_rule_quad_split(GL, GLU, w, h, x0, y0, x1, y1):
    """Two triangles sharing the diagonal of [x0, x1] x [y0, y1], 1st red, 2nd green."""
    _clear(GL)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.0, 0.0)
    GL.glVertex2f(x0, y0)
    GL.glVertex2f(x1, y0)
    GL.glVertex2f(x1, y1)
    GL.glColor3f(0.0, 1.0, 0.0)
    GL.glVertex2f(x0, y0)
    GL.glVertex2f(x1, y1)
    GL.glVertex2f(x0, y1)
    GL.glEnd()


# -- tolerance scenes (512 x 512) -------------------------------------------


def interpenetrating_perspective(GL, GLU, w, h):
    """Twelve large smooth-coloured triangles crossing each other in depth, perspective."""
    _clear(GL, 0.1, 0.1, 0.15)
    GL.glEnable(GL.GL_DEPTH_TEST)
    _perspective(GL, GLU, w, h, fovy=50.0, near=1.0, far=20.0, eye=(0.5, 1.0, 6.0))
    GL.glRotated(20.0, 0.0, 1.0, 0.0)
    tri, col = random_triangles(seed=1, n=12, centre_spread=0.8, size=1.6)
    _draw_triangles_immediate(GL, tri, col)


def interpenetrating_ortho(GL, GLU, w, h):
    """The same kind of triangles in an orthographic view, depth func LEQUAL."""
    _clear(GL, 0.2, 0.0, 0.1)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LEQUAL)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-2.0, 2.0, -2.0, 2.0, -3.0, 3.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glRotatef(35.0, 1.0, 0.0, 0.0)
    GL.glRotatef(-25.0, 0.0, 1.0, 0.0)
    tri, col = random_triangles(seed=2, n=16, centre_spread=0.9, size=1.4)
    _draw_triangles_immediate(GL, tri, col)


def spheres_immediate(GL, GLU, w, h):
    """Two interpenetrating tessellated spheres, per-vertex colour, glBegin/glEnd, smooth."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(GL.GL_SMOOTH)
    _perspective(GL, GLU, w, h, fovy=40.0, near=2.0, far=12.0, eye=(0.0, 0.0, 6.0))
    p, c = sphere_grid(24, 48)
    for dx, scale, spin in ((-0.5, 1.0, 0.0), (0.6, 0.8, 70.0)):
        GL.glPushMatrix()
        GL.glTranslated(dx, 0.1 * dx, 0.0)
        GL.glRotated(spin, 0.3, 1.0, 0.2)
        GL.glScaled(scale, scale, scale)
        for i in range(p.shape[0] - 1):
            GL.glBegin(GL.GL_TRIANGLE_STRIP)
            for j in range(p.shape[1]):
                for k in (i, i + 1):
                    GL.glColor3f(*c[k, j].tolist())
                    GL.glVertex3f(*p[k, j].tolist())
            GL.glEnd()
        GL.glPopMatrix()


def torus_elements_flat(GL, GLU, w, h):
    """A 48x24 torus through glDrawElements, flat shading, back faces culled."""
    _clear(GL, 0.05, 0.05, 0.05)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glCullFace(GL.GL_BACK)
    GL.glFrontFace(GL.GL_CCW)
    GL.glShadeModel(GL.GL_FLAT)
    _perspective(GL, GLU, w, h, fovy=45.0, near=1.0, far=10.0, eye=(0.0, -2.5, 3.0))
    GL.glRotated(30.0, 1.0, 0.5, 0.0)
    pos, col, tris = torus(48, 24)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(4, GL.GL_FLOAT, 0, col)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)


def torus_elements_smooth_dense(GL, GLU, w, h):
    """A 200x100 torus (40k small triangles), smooth colour, no culling, depth test."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    _perspective(GL, GLU, w, h, fovy=40.0, near=1.5, far=8.0, eye=(0.0, 0.0, 4.0))
    GL.glRotated(60.0, 1.0, 0.0, 0.0)
    GL.glRotated(15.0, 0.0, 1.0, 0.0)
    pos, col, tris = torus(200, 100, 1.0, 0.45)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(4, GL.GL_FLOAT, 0, col)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)


def _small_triangles_arrays(GL, GLU, w, h, pos, rgba):
    _clear(GL, 0.3, 0.3, 0.3)
    GL.glEnable(GL.GL_DEPTH_TEST)
    _perspective(GL, GLU, w, h, fovy=60.0, near=0.5, far=10.0, eye=(0.0, 0.0, 3.0))
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(4, GL.GL_UNSIGNED_BYTE, 0, rgba)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, pos.shape[0])


def _rgba8(col):
    rgba = np.empty(col.shape[:-1] + (4,), np.uint8)
    rgba[..., :3] = np.round(np.clip(col, 0.0, 1.0) * 255)
    rgba[..., 3] = 255
    return np.ascontiguousarray(rgba.reshape(-1, 4))


def small_triangles_arrays(GL, GLU, w, h):
    """20k small random triangles (about 10 px across, crossing each other in depth),
    one random colour each with a small per-vertex variation; unsigned-byte
    colours through glDrawArrays, perspective."""
    tri, _ = random_triangles(seed=3, n=20000, centre_spread=1.5, size=0.06)
    rng = np.random.default_rng(30)
    col = rng.uniform(0.1, 0.9, (tri.shape[0], 1, 3)) + rng.uniform(-0.015, 0.015, tri.shape)
    _small_triangles_arrays(GL, GLU, w, h, np.ascontiguousarray(tri.reshape(-1, 3)), _rgba8(col))


def triangle_soup_random_colours(GL, GLU, w, h):
    """The same 20k triangles with an independent random colour per vertex: colour
    gradients of tens of LSB per pixel, where a one-pixel shift of an edge changes
    the colour by far more than 1 LSB (a stress scene, outside the default tolerance)."""
    tri, col = random_triangles(seed=3, n=20000, centre_spread=1.5, size=0.06)
    _small_triangles_arrays(GL, GLU, w, h, np.ascontiguousarray(tri.reshape(-1, 3)), _rgba8(col))


def near_far_crossing(GL, GLU, w, h):
    """Triangles that pass behind the eye, through the near plane and beyond the far plane."""
    _clear(GL, 0.0, 0.1, 0.2)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_TRIANGLES)
    # A floor from behind the eye (z = +2) to past the far plane (z = -12).
    GL.glColor3f(1.0, 0.2, 0.2)
    GL.glVertex3f(-3.0, -1.0, 2.0)
    GL.glColor3f(0.2, 1.0, 0.2)
    GL.glVertex3f(3.0, -1.0, 2.0)
    GL.glColor3f(0.2, 0.2, 1.0)
    GL.glVertex3f(0.0, -1.0, -12.0)
    # A wall tilted through the near plane, one corner behind the eye.
    GL.glColor3f(1.0, 1.0, 0.0)
    GL.glVertex3f(-2.0, -2.0, -4.0)
    GL.glColor3f(0.0, 1.0, 1.0)
    GL.glVertex3f(2.5, 0.5, 0.5)
    GL.glColor3f(1.0, 0.0, 1.0)
    GL.glVertex3f(-0.5, 2.0, -8.0)
    # A sliver crossing both planes.
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glVertex3f(0.3, 0.4, 1.5)
    GL.glColor3f(0.5, 0.5, 0.5)
    GL.glVertex3f(0.5, 0.1, -10.0)
    GL.glColor3f(0.0, 0.0, 0.0)
    GL.glVertex3f(-0.4, -0.3, -9.0)
    GL.glEnd()


def culling_front_cw(GL, GLU, w, h):
    """A grid of triangles of both windings, GL_CW front faces, front faces culled."""
    _clear(GL, 0.0, 0.0, 0.0)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glFrontFace(GL.GL_CW)
    GL.glCullFace(GL.GL_FRONT)
    _perspective(GL, GLU, w, h, fovy=45.0, near=1.0, far=10.0, eye=(0.0, 0.0, 4.0))
    GL.glRotated(25.0, 0.0, 1.0, 0.0)
    rng = np.random.default_rng(4)
    GL.glBegin(GL.GL_TRIANGLES)
    for iy in range(8):
        for ix in range(8):
            x, y = -1.6 + 0.4 * ix, -1.6 + 0.4 * iy
            verts = [(x, y, 0.0), (x + 0.38, y, 0.1), (x + 0.1, y + 0.38, -0.1)]
            if rng.random() < 0.5:
                verts.reverse()
            GL.glColor3ub(int(rng.integers(40, 256)), int(rng.integers(40, 256)), 200)
            for p in verts:
                GL.glVertex3f(*p)
    GL.glEnd()


def homogeneous_and_matrices(GL, GLU, w, h):
    """glVertex4f with w != 1, glVertex2f, glLoadMatrixd/glMultMatrixd, GL_GREATER depth."""
    _clear(GL, 0.1, 0.1, 0.1, 1.0, depth=0.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_GREATER)  # larger window z wins: the far surface shows
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadMatrixd([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -4.0, 1])
    GL.glMultMatrixd(_model_matrix_colmajor())
    GL.glBegin(GL.GL_TRIANGLES)
    # Homogeneous vertices: (x, y, z, w) is the point (x/w, y/w, z/w).
    GL.glColor4f(1.0, 0.5, 0.0, 0.5)
    GL.glVertex4f(-3.0, -3.0, 0.0, 2.0)
    GL.glColor4f(0.0, 1.0, 0.5, 1.0)
    GL.glVertex4f(0.75, -0.75, 0.5, 0.5)
    GL.glColor4f(0.5, 0.0, 1.0, 0.25)
    GL.glVertex4f(0.0, 4.0, -2.0, 3.0)
    GL.glColor3f(0.9, 0.9, 0.2)
    GL.glVertex2f(-1.5, 1.0)
    GL.glVertex2f(1.2, -1.4)
    GL.glColor3f(0.2, 0.9, 0.9)
    GL.glVertex2f(1.4, 1.3)
    GL.glEnd()
    # A third layer that is depth-tested but does not write depth.
    GL.glDepthMask(GL.GL_FALSE)
    GL.glPushMatrix()
    GL.glTranslatef(0.0, 0.0, -0.3)
    GL.glScalef(0.7, 0.7, 1.0)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.0, 0.0)
    GL.glVertex3f(-1.0, -1.0, 0.4)
    GL.glColor3f(0.0, 0.0, 1.0)
    GL.glVertex3f(1.0, -1.0, -0.4)
    GL.glVertex3f(0.0, 1.2, 0.0)
    GL.glEnd()
    GL.glPopMatrix()
    GL.glDepthMask(GL.GL_TRUE)


def quads_strips_fans(GL, GLU, w, h):
    """GL_QUADS grid, GL_TRIANGLE_FAN discs and a GL_TRIANGLE_STRIP ribbon, ortho, flat+smooth."""
    _clear(GL, 1.0, 1.0, 1.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, w, 0.0, h, -10.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    # A checker of quads, smooth-shaded, at depth 0.  Each quad's colours are
    # affine in (x, y), so the result does not depend on which diagonal splits
    # it: llvmpipe and softpipe split GL_QUADS along different ones (see
    # tests/data/mesa_tolerance.md), which GL leaves to the implementation.
    n, size = 8, w / 8.0
    GL.glBegin(GL.GL_QUADS)
    for iy in range(n):
        for ix in range(n):
            x, y = ix * size, iy * size
            for dx, dy in ((0, 0), (1, 0), (1, 1), (0, 1)):
                GL.glColor3f((ix + dx) / n, (iy + dy) / n, 0.2 + 0.6 * ((ix + iy) % 2) * (dx + dy) / 2)
                GL.glVertex3f(x + dx * size, y + dy * size, 0.0)
    GL.glEnd()
    # Flat-shaded fans, tilted in depth so they cut through the quads.  Their
    # centres are off the pixel-centre lattice: spokes through pixel centres
    # would measure the fill rule (where the two drivers differ, see
    # tests/data/mesa_tolerance.md), not the tolerance.
    GL.glShadeModel(GL.GL_FLAT)
    for k, (cx, cy, r) in enumerate(((150.3, 170.6, 110.0), (360.2, 330.7, 130.0))):
        GL.glBegin(GL.GL_TRIANGLE_FAN)
        GL.glColor3f(0.0, 0.0, 0.0)
        GL.glVertex3f(cx, cy, 1.0)
        for i in range(33):
            a = 2 * np.pi * i / 32
            GL.glColor3f(0.5 + 0.5 * np.cos(a), 0.5 + 0.5 * np.sin(a), 0.3 * k)
            GL.glVertex3f(cx + r * np.cos(a), cy + r * np.sin(a), 1.0 - 2.0 * (i % 2))
        GL.glEnd()
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_TRIANGLE_STRIP)
    for i in range(40):
        x = 20.0 + i * 12.0
        y = 256.0 + 80.0 * np.sin(i / 5.0) + (15.0 if i % 2 else -15.0)
        GL.glColor3ub(255, (i * 6) % 256, 0)
        GL.glVertex3f(x, y, -2.0 if i % 2 else 2.0)
    GL.glEnd()


#: Scenes measured at 512 x 512 for the llvmpipe/softpipe tolerance.
TOLERANCE_SCENES = (
    interpenetrating_perspective,
    interpenetrating_ortho,
    spheres_immediate,
    torus_elements_flat,
    torus_elements_smooth_dense,
    small_triangles_arrays,
    near_far_crossing,
    culling_front_cw,
    homogeneous_and_matrices,
    quads_strips_fans,
)

#: Scenes measured the same way whose differences the default tolerance does
#: not cover, each with its own tolerance in tests/imagecmp.py.
STEEP_GRADIENT_SCENES = (triangle_soup_random_colours,)


def quad_colours(GL, GLU, w, h, c0, c1, c2, c3, flat=False):
    """One GL_QUADS quad over the whole window, vertex colours c0..c3 (counter-clockwise
    from the bottom-left): smooth, it shows along which diagonal the quad is split;
    flat, which vertex gives the colour."""
    _clear(GL)
    GL.glShadeModel(GL.GL_FLAT if flat else GL.GL_SMOOTH)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_QUADS)
    for (x, y), c in zip(((0.0, 0.0), (w, 0.0), (w, h), (0.0, h)), (c0, c1, c2, c3)):
        GL.glColor3f(*c)
        GL.glVertex2f(x, y)
    GL.glEnd()
