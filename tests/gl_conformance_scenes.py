"""Scenes for the raster.gl conformance suite (tests/test_gl_conformance.py).

Each is ``def name(GL, GLU, w, h, *args)`` at module level (so it pickles to
the Mesa worker) and uses only names raster.gl supports, so the same
function draws on Mesa through PyOpenGL and on raster through raster.gl.
They add to tests/gl_scenes.py what the issue asks the GL front end to
show: every primitive (immediate and from arrays), flat and smooth colour,
each projection call, the matrix stack, the depth functions and mask,
culling with both windings, scissor, viewport and depth range, near and far
plane crossings, clears, and the course's camera exercises.
"""

from __future__ import annotations

import numpy as np

MODE_NAMES = ("GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
DEPTH_FUNC_NAMES = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
                    "GL_GEQUAL", "GL_ALWAYS")

# A colour per vertex, distinct enough that interpolation and the provoking
# vertex both show.
_PALETTE = np.array([
    [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0],
    [1.0, 0.0, 1.0], [1.0, 0.5, 0.0], [0.5, 0.0, 1.0], [0.2, 0.8, 0.4], [0.9, 0.9, 0.9],
])


def _clear(GL, r=0.05, g=0.05, b=0.1, depth=1.0):
    GL.glClearColor(r, g, b, 1.0)
    GL.glClearDepth(depth)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


def _ortho_unit(GL):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def primitive_vertices(mode_name: str) -> np.ndarray:
    """(N, 3) vertices, in [-0.9, 0.9]^2, of a shape drawn as ``mode_name``, z varying a little."""
    if mode_name == "GL_TRIANGLES":
        v = [(-0.9, -0.9), (0.0, -0.8), (-0.6, 0.1), (0.1, -0.1), (0.9, 0.2), (0.2, 0.9),
             (-0.9, 0.3), (-0.2, 0.5), (-0.7, 0.9)]
    elif mode_name in ("GL_TRIANGLE_STRIP", "GL_QUAD_STRIP"):
        v = []
        for i in range(5):
            x = -0.85 + 0.42 * i
            v += [(x, -0.6 + 0.15 * np.sin(i)), (x + 0.05, 0.6 + 0.2 * np.cos(i))]
    elif mode_name in ("GL_TRIANGLE_FAN", "GL_POLYGON"):
        a = np.linspace(0.0, 2 * np.pi, 8, endpoint=False) + 0.3
        v = list(zip(0.85 * np.cos(a), 0.8 * np.sin(a)))
        if mode_name == "GL_TRIANGLE_FAN":
            v = [(0.1, -0.05)] + v + [v[0]]
    elif mode_name == "GL_QUADS":
        v = [(-0.9, -0.9), (-0.1, -0.85), (-0.15, -0.1), (-0.85, -0.2),
             (0.1, -0.8), (0.9, -0.6), (0.8, 0.3), (0.05, 0.1),
             (-0.5, 0.2), (0.3, 0.4), (0.1, 0.9), (-0.8, 0.8)]
    else:
        raise ValueError(mode_name)
    v = np.array(v, dtype=np.float64)
    z = 0.3 * np.sin(np.arange(len(v)) * 1.7)
    return np.column_stack([v, z])


def primitive_immediate(GL, GLU, w, h, mode_name, shade_name="GL_SMOOTH"):
    """One primitive of ``mode_name`` with a colour per vertex, drawn with glBegin/glEnd."""
    _clear(GL)
    _ortho_unit(GL)
    GL.glShadeModel(getattr(GL, shade_name))
    verts = primitive_vertices(mode_name)
    GL.glBegin(getattr(GL, mode_name))
    for i, p in enumerate(verts.tolist()):
        GL.glColor3f(*_PALETTE[i % len(_PALETTE)].tolist())
        GL.glVertex3f(*p)
    GL.glEnd()


def primitive_arrays(GL, GLU, w, h, mode_name, shade_name="GL_SMOOTH", elements=False):
    """The same primitive from client arrays, with glDrawArrays or (reversed indices) glDrawElements."""
    _clear(GL)
    _ortho_unit(GL)
    GL.glShadeModel(getattr(GL, shade_name))
    verts = primitive_vertices(mode_name)
    n = len(verts)
    # Stored reversed so that the index array puts them back in order.
    pos = np.ascontiguousarray(verts[::-1], dtype=np.float32)
    col = np.ascontiguousarray((_PALETTE[np.arange(n) % len(_PALETTE)] * 255)[::-1], dtype=np.uint8)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(3, GL.GL_UNSIGNED_BYTE, 0, col)
    mode = getattr(GL, mode_name)
    if elements:
        idx = np.arange(n - 1, -1, -1, dtype=np.uint16)
        GL.glDrawElements(mode, n, GL.GL_UNSIGNED_SHORT, idx)
    else:
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, np.ascontiguousarray(verts, dtype=np.float32))
        GL.glColorPointer(3, GL.GL_UNSIGNED_BYTE, 0, np.ascontiguousarray(col[::-1]))
        GL.glDrawArrays(mode, 0, n)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)


# -- the colour cube, for projections, cameras, the matrix stack ----------------------

_CUBE_FACES = (  # quads counter-clockwise seen from outside, on the unit cube [0, 1]^3
    ((0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)),  # +z
    ((1, 0, 0), (0, 0, 0), (0, 1, 0), (1, 1, 0)),  # -z
    ((1, 0, 1), (1, 0, 0), (1, 1, 0), (1, 1, 1)),  # +x
    ((0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)),  # -x
    ((0, 1, 1), (1, 1, 1), (1, 1, 0), (0, 1, 0)),  # +y
    ((0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)),  # -y
)


def _cube(GL, centred=False, corner_colours=True):
    """The unit cube in the first octant (or centred on the origin), coloured by corner or face."""
    off = 0.5 if centred else 0.0
    GL.glBegin(GL.GL_QUADS)
    for f, face in enumerate(_CUBE_FACES):
        for p in face:
            if corner_colours:
                GL.glColor3f(0.15 + 0.85 * p[0], 0.15 + 0.85 * p[1], 0.15 + 0.85 * p[2])
            else:
                GL.glColor3f(*_PALETTE[f].tolist())
            GL.glVertex3f(p[0] - off, p[1] - off, p[2] - off)
    GL.glEnd()


def projection(GL, GLU, w, h, kind):
    """A centred, turned colour cube with depth test, seen through glFrustum, glOrtho,
    gluPerspective or gluOrtho2D (the last one flat: z = 0 plane of squares)."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    aspect = w / h
    if kind == "frustum":
        GL.glFrustum(-0.5 * aspect, 0.4 * aspect, -0.45, 0.5, 1.0, 10.0)
    elif kind == "ortho":
        GL.glOrtho(-1.2 * aspect, 1.0 * aspect, -1.1, 1.2, 0.5, 9.0)
    elif kind == "perspective":
        GLU.gluPerspective(40.0, aspect, 2.0, 7.0)
    elif kind == "ortho2d":
        GLU.gluOrtho2D(0.0, w, 0.0, h)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    if kind == "ortho2d":
        GL.glTranslatef(w / 2, h / 2, 0.0)
        GL.glScalef(w / 3, h / 3, 0.5)  # depth range of ortho2D is -1..1: keep the cube inside
        GL.glRotatef(30.0, 1.0, 1.0, 0.0)
    else:
        GL.glTranslatef(0.0, 0.0, -4.0)
        GL.glRotatef(35.0, 1.0, 0.0, 0.0)
        GL.glRotatef(-50.0, 0.0, 1.0, 0.0)
        GL.glScalef(1.6, 1.6, 1.6)
    _cube(GL, centred=True)


def matrix_stack(GL, GLU, w, h):
    """A small hierarchy of cubes: nested glPushMatrix/glPopMatrix on both stacks."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, w / h, 1.0, 30.0)
    GL.glPushMatrix()  # a projection pushed and popped must leave no trace
    GL.glLoadIdentity()
    GL.glOrtho(-1, 1, -1, 1, -1, 1)
    GL.glPopMatrix()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(3.0, 4.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    for i in range(6):
        GL.glPushMatrix()
        GL.glRotatef(60.0 * i, 0.0, 1.0, 0.0)
        GL.glTranslatef(3.0, 0.0, 0.0)
        GL.glPushMatrix()
        GL.glScalef(0.8, 0.8 + 0.3 * i, 0.8)
        _cube(GL, centred=True)
        GL.glPopMatrix()
        GL.glTranslatef(0.0, 1.2 + 0.15 * i, 0.0)
        GL.glRotatef(20.0 * i, 1.0, 0.0, 0.0)
        GL.glScalef(0.4, 0.4, 0.4)
        _cube(GL, centred=True, corner_colours=False)
        GL.glPopMatrix()
    _cube(GL, centred=True, corner_colours=False)


def _slab(GL, z, colour, x0=-0.8, x1=0.8, y0=-0.8, y1=0.8):
    GL.glColor3f(*colour)
    GL.glBegin(GL.GL_QUADS)
    GL.glVertex3f(x0, y0, z)
    GL.glVertex3f(x1, y0, z)
    GL.glVertex3f(x1, y1, z)
    GL.glVertex3f(x0, y1, z)
    GL.glEnd()


def depth_function(GL, GLU, w, h, func_name, mask=True):
    """Under ``func_name``: a tilted plane drawn into a buffer holding a flat one and a
    cleared background; then three strips at equal, nearer and farther depth.
    With ``mask=False`` the second pass does not write depth (a third pass shows it)."""
    _clear(GL, depth=0.75)
    _ortho_unit(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    _slab(GL, 0.0, (0.2, 0.3, 0.8), -0.9, 0.3, -0.9, 0.9)  # window depth 0.5
    GL.glDepthFunc(getattr(GL, func_name))
    GL.glDepthMask(GL.GL_TRUE if mask else GL.GL_FALSE)
    GL.glBegin(GL.GL_TRIANGLES)  # tilted: depth crosses 0.5 and 0.75
    GL.glColor3f(1.0, 0.2, 0.2)
    GL.glVertex3f(-0.95, -0.95, -0.9)
    GL.glColor3f(1.0, 1.0, 0.2)
    GL.glVertex3f(0.95, -0.5, 0.9)
    GL.glColor3f(0.2, 1.0, 0.2)
    GL.glVertex3f(0.0, 0.95, 0.4)
    GL.glEnd()
    _slab(GL, 0.0, (0.9, 0.5, 0.1), -0.95, 0.95, -0.15, -0.05)  # exactly the flat plane's depth
    _slab(GL, -0.5, (0.6, 0.1, 0.9), -0.95, 0.95, 0.25, 0.35)
    _slab(GL, 0.5, (0.1, 0.9, 0.9), -0.95, 0.95, 0.55, 0.65)
    GL.glDepthMask(GL.GL_TRUE)
    GL.glDepthFunc(GL.GL_LESS)
    _slab(GL, 0.45, (0.9, 0.9, 0.9), -0.2, 0.2, -0.95, 0.95)  # shows what the depth buffer kept


def culling(GL, GLU, w, h, cull_name, front_name):
    """Triangles of both windings in a grid; ``cull_name`` None leaves culling off."""
    _clear(GL)
    _ortho_unit(GL)
    if cull_name is not None:
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glCullFace(getattr(GL, cull_name))
    GL.glFrontFace(getattr(GL, front_name))
    GL.glBegin(GL.GL_TRIANGLES)
    for i in range(4):
        for j in range(4):
            x, y = -0.9 + 0.45 * i, -0.9 + 0.45 * j
            tri = [(x, y), (x + 0.4, y), (x + 0.2, y + 0.4)]
            if (i + j) % 2:
                tri = tri[::-1]
            GL.glColor3f(0.3 + 0.2 * i, 0.3 + 0.2 * j, 0.8 if (i + j) % 2 else 0.2)
            for p in tri:
                GL.glVertex2f(*p)
    GL.glEnd()
    # A strip and a fan: culling must see the winding GL gives each of their triangles.
    GL.glBegin(GL.GL_TRIANGLE_STRIP)
    GL.glColor3f(1.0, 1.0, 1.0)
    for k in range(8):
        GL.glVertex2f(-0.95 + 0.25 * k, 0.92 - 0.1 * (k % 2))
    GL.glEnd()


def scissor_viewport_depth_range(GL, GLU, w, h):
    """Several viewports (one partly off the window), depth ranges (one reversed) and a
    scissored clear and draw."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45.0, 1.0, 2.0, 6.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -4.0)
    GL.glRotatef(30.0, 1.0, 1.0, 0.0)
    GL.glScalef(1.5, 1.5, 1.5)
    hw, hh = w // 2, h // 2
    GL.glViewport(0, 0, hw, hh)
    GL.glDepthRange(0.0, 1.0)
    _cube(GL, centred=True)
    GL.glViewport(hw, 0, hw, hh)
    GL.glDepthRange(0.2, 0.6)
    _cube(GL, centred=True)
    GL.glViewport(0, hh, hw, hh)
    GL.glDepthRange(1.0, 0.0)  # reversed: the far faces win under GL_LESS
    _cube(GL, centred=True)
    GL.glViewport(hw + hw // 2, hh + hh // 2, hw, hh)  # hangs off the top right
    GL.glDepthRange(0.0, 1.0)
    _cube(GL, centred=True)
    GL.glViewport(0, 0, w, h)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(w // 8, h // 8, w // 4, h // 5)
    GL.glClearColor(0.8, 0.8, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)  # the clear honours the scissor box
    GL.glScissor(w // 3, h // 3, w // 3, h // 3)
    GL.glDepthFunc(GL.GL_ALWAYS)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -3.0)
    _slab(GL, 0.0, (0.9, 0.1, 0.4), -1.5, 1.5, -0.2, 0.2)
    GL.glDisable(GL.GL_SCISSOR_TEST)


def near_far_planes(GL, GLU, w, h, kind):
    """Long triangles that pierce the near and the far plane, smooth-coloured, with a
    perspective (``kind='perspective'``) or parallel projection, and one triangle with
    vertices behind the eye."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    if kind == "perspective":
        GL.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 8.0)
    else:
        GL.glOrtho(-2.0, 2.0, -2.0, 2.0, 1.0, 8.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_TRIANGLES)
    # from in front of the near plane (and behind the eye) to beyond the far plane
    GL.glColor3f(1.0, 0.0, 0.0)
    GL.glVertex3f(-1.5, -1.0, 2.0)
    GL.glColor3f(0.0, 1.0, 0.0)
    GL.glVertex3f(1.5, -1.2, -0.5)
    GL.glColor3f(0.0, 0.0, 1.0)
    GL.glVertex3f(0.3, 1.5, -12.0)
    # crossing the far plane only
    GL.glColor3f(1.0, 1.0, 0.0)
    GL.glVertex3f(-1.8, 0.2, -3.0)
    GL.glColor3f(0.0, 1.0, 1.0)
    GL.glVertex3f(-0.2, 1.6, -15.0)
    GL.glColor3f(1.0, 0.0, 1.0)
    GL.glVertex3f(-1.9, 1.9, -5.0)
    # wholly behind the eye: drawn nowhere
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glVertex3f(-1.0, -1.0, 1.0)
    GL.glVertex3f(1.0, -1.0, 1.5)
    GL.glVertex3f(0.0, 1.0, 2.0)
    GL.glEnd()
    # homogeneous vertices with w < 0 on all corners: outside the clip volume, not drawn
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(0.5, 0.5, 0.5)
    GL.glVertex4f(0.5, 0.5, 3.0, -1.0)
    GL.glVertex4f(-0.5, 0.5, 3.0, -1.0)
    GL.glVertex4f(0.0, -0.5, 3.0, -1.0)
    GL.glEnd()


# The course's camera exercises: the unit cube in the first octant seen from a view
# reference point VRP with view-plane normal VPN (pointing at the viewer) and up VUP.
CAMERA_EXERCISES = (
    ((1.0, 1.0, 1.0), (1.0, 1.0, 1.0), (0.0, 1.0, 0.0)),
    ((-2.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0)),
    ((0.0, 10.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
)


def camera_exercise(GL, GLU, w, h, index, kind):
    """Exercise ``index`` as gluLookAt(VRP, VRP - VPN, VUP), with a parallel view volume
    around the VRP (``kind='ortho'``; its near bound may be behind the eye) or a perspective
    one from a centre of projection 3 units behind the VRP along VPN, its field of view
    framing the cube."""
    vrp, vpn, vup = (np.array(v) for v in CAMERA_EXERCISES[index])
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    n = vpn / np.linalg.norm(vpn)
    if kind == "ortho":
        eye = vrp
        GL.glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -3.0, 15.0)
    else:
        eye = vrp + 3.0 * n
        # a field of view that frames the cube from however far the exercise puts it
        fovy = float(np.degrees(2.0 * np.arctan2(1.2, np.linalg.norm(eye - 0.5))))
        GLU.gluPerspective(fovy, w / h, 0.5, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    at = eye - n
    GLU.gluLookAt(*eye.tolist(), *at.tolist(), *vup.tolist())
    _cube(GL, corner_colours=False)
    # The axes as thin quads, to show the orientation: x red, y green, z blue.
    for axis in range(3):
        colour = [0.0, 0.0, 0.0]
        colour[axis] = 1.0
        GL.glColor3f(*colour)
        GL.glBegin(GL.GL_QUADS)
        for a, b in ((0.0, 0.0), (1.6, 0.0), (1.6, 0.04), (0.0, 0.04)):
            p = [0.0, 0.0, 0.0]
            p[axis] = a
            p[(axis + 1) % 3] = b
            GL.glVertex3f(*p)
        GL.glEnd()


def clears_and_rects(GL, GLU, w, h):
    """glClear of colour only and depth only, glRect, a depth mask on the clear."""
    _clear(GL, 0.3, 0.1, 0.1, depth=0.5)
    GL.glEnable(GL.GL_DEPTH_TEST)
    _ortho_unit(GL)
    GL.glColor3f(0.2, 0.9, 0.3)
    GL.glRectf(-0.8, -0.8, 0.5, 0.5)  # z = 0 -> depth 0.5: fails GL_LESS against the clear
    GL.glDepthMask(GL.GL_FALSE)
    GL.glClearDepth(1.0)
    GL.glClear(GL.GL_DEPTH_BUFFER_BIT)  # masked: nothing cleared
    GL.glDepthMask(GL.GL_TRUE)
    GL.glColor3f(0.9, 0.9, 0.1)
    GL.glRectf(-0.5, -0.5, 0.8, 0.8)  # still fails
    GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
    GL.glColor3f(0.1, 0.4, 0.9)
    GL.glRectd(-0.3, -0.9, 0.9, 0.1)  # now passes
    GL.glColor3ub(200, 100, 50)
    GL.glRecti(0, 0, 1, 1)


def non_finite_vertices(GL, GLU, w, h):
    """A strip with a NaN vertex and triangles with infinite coordinates or w: Mesa drops
    the primitives that touch them and draws the rest."""
    _clear(GL)
    _ortho_unit(GL)
    nan, inf = float("nan"), float("inf")
    GL.glBegin(GL.GL_TRIANGLE_STRIP)
    for k in range(8):
        x = -0.9 + 0.25 * k
        GL.glColor3f(0.2 + 0.1 * k, 0.5, 0.9 - 0.1 * k)
        GL.glVertex3f(nan if k == 4 else x, -0.2 if k % 2 else 0.3, 0.0)
    GL.glEnd()
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.3, 0.3)
    GL.glVertex3f(-0.9, -0.9, 0.0)
    GL.glVertex3f(inf, -0.9, 0.0)
    GL.glVertex3f(-0.5, -0.4, 0.0)
    GL.glVertex3f(0.2, -0.9, 0.0)
    GL.glVertex3f(0.9, -0.9, 0.0)
    GL.glVertex4f(0.5, -0.4, 0.0, inf)
    GL.glColor3f(0.3, 1.0, 0.3)
    GL.glVertex3f(-0.9, 0.5, 0.0)
    GL.glVertex3f(0.9, 0.5, 0.0)
    GL.glVertex3f(0.0, 0.9, 0.0)
    GL.glEnd()
