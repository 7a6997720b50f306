"""Lit scenes written against the GL names, for tests/test_gl_lighting.py.

Each is ``def name(GL, GLU, w, h, *args)`` at module level (so it pickles to
the Mesa worker), uses only names raster.gl supports and builds its geometry
with NumPy alone, so the same function draws on Mesa through PyOpenGL and on
raster through raster.gl.  Where tests/lighting_scenes.py describes one lit
draw as data and lowers it to the pipeline by hand, these are GL programs as
a person writes them: immediate mode with glNormal per vertex, client arrays
with glNormalPointer and glDrawElements, lights set under whatever modelview
is current, several objects under several modelviews in one frame, glMaterial
between glBegin and glEnd.

Light and material values are plain tuples; the scenes pass them as Python
lists, as a PyOpenGL program would.
"""

from __future__ import annotations

import numpy as np

# -- geometry (NumPy only) -------------------------------------------------------------


def sphere_arrays(nu: int = 32, nv: int = 16, radius: float = 1.0):
    """(positions (N, 3) float32, normals (N, 3) float32, triangles (M, 3) uint32), ccw from outside."""
    u = np.linspace(0.0, 2.0 * np.pi, nu + 1)
    v = np.linspace(0.0, np.pi, nv + 1)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    n = np.stack([np.sin(vv) * np.cos(uu), np.cos(vv), -np.sin(vv) * np.sin(uu)], -1).reshape(-1, 3)
    idx = np.arange((nu + 1) * (nv + 1)).reshape(nu + 1, nv + 1)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    tris = np.concatenate([np.stack([a, d, c], -1).reshape(-1, 3), np.stack([a, c, b], -1).reshape(-1, 3)])
    p = n[tris]
    area = np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    tris = tris[area > 1e-9]
    p = n[tris]
    inward = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p.sum(1)) < 0
    tris[inward] = tris[inward][:, ::-1]
    return (np.ascontiguousarray(radius * n, dtype=np.float32), np.ascontiguousarray(n, dtype=np.float32),
            np.ascontiguousarray(tris, dtype=np.uint32))


def draw_sphere_immediate(GL, nu: int = 32, nv: int = 16, radius: float = 1.0, colors: bool = False):
    """A UV sphere as quad strips, glNormal (and glColor) before every glVertex."""
    for j in range(nv):
        v0, v1 = np.pi * j / nv, np.pi * (j + 1) / nv
        GL.glBegin(GL.GL_QUAD_STRIP)
        for i in range(nu + 1):
            u = 2.0 * np.pi * i / nu
            for v in (v0, v1):  # ccw seen from outside
                n = (float(np.sin(v) * np.cos(u)), float(np.cos(v)), float(-np.sin(v) * np.sin(u)))
                if colors:
                    GL.glColor4f(0.5 + 0.45 * n[0], 0.5 + 0.45 * n[1], 0.5 + 0.45 * n[2], 0.6 + 0.4 * n[1])
                GL.glNormal3f(*n)
                GL.glVertex3f(radius * n[0], radius * n[1], radius * n[2])
        GL.glEnd()


def draw_arrays(GL, positions, normals, triangles, colors=None, normal_type="GL_FLOAT"):
    """glDrawElements of a mesh with vertex, normal (of ``normal_type``) and colour arrays."""
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, positions)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    if normal_type == "GL_FLOAT":
        GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
    elif normal_type == "GL_DOUBLE":
        GL.glNormalPointer(GL.GL_DOUBLE, 0, np.ascontiguousarray(normals, dtype=np.float64))
    else:
        dtype, scale = {"GL_BYTE": (np.int8, 127), "GL_SHORT": (np.int16, 32767), "GL_INT": (np.int32, 2**31 - 1)}[normal_type]
        GL.glNormalPointer(getattr(GL, normal_type), 0, np.round(np.asarray(normals, np.float64) * scale).astype(dtype))
    if colors is not None:
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        GL.glColorPointer(4, GL.GL_FLOAT, 0, colors)
    GL.glDrawElements(GL.GL_TRIANGLES, triangles.size, GL.GL_UNSIGNED_INT, triangles)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)


def draw_sphere_arrays(GL, nu=32, nv=16, radius=1.0, normal_type="GL_FLOAT", colors=False):
    p, n, t = sphere_arrays(nu, nv, radius)
    col = None
    if colors:
        col = np.ascontiguousarray(np.column_stack([0.5 + 0.45 * n, 0.6 + 0.4 * n[:, 1:2]]), dtype=np.float32)
    draw_arrays(GL, p, n, t, col, normal_type)


def draw_grid(GL, cells: int = 24, size: float = 4.0, per_vertex_normals: bool = False):
    """A square in z = 0 facing +z, as quad strips; the normal is the current one unless per vertex."""
    h = size / 2.0
    t = np.linspace(-h, h, cells + 1)
    if not per_vertex_normals:
        GL.glNormal3f(0.0, 0.0, 1.0)
    for j in range(cells):
        GL.glBegin(GL.GL_QUAD_STRIP)
        for i in range(cells + 1):
            for y in (t[j + 1], t[j]):
                if per_vertex_normals:
                    GL.glNormal3f(0.0, 0.0, 1.0)
                GL.glVertex3f(float(t[i]), float(y), 0.0)
        GL.glEnd()


def draw_open_cylinder(GL, nu: int = 40, nv: int = 4, radius: float = 1.0, half: float = 1.0, colors=False):
    """A tube about y without caps, normals outward; its inside shows back faces."""
    ys = np.linspace(-half, half, nv + 1)
    for j in range(nv):
        GL.glBegin(GL.GL_QUAD_STRIP)
        for i in range(nu + 1):
            u = 2.0 * np.pi * i / nu
            n = (float(np.cos(u)), 0.0, float(-np.sin(u)))
            for y in (ys[j + 1], ys[j]):  # ccw seen from outside
                if colors:
                    GL.glColor4f(0.5 + 0.4 * n[0], 0.5 + 0.4 * float(y), 0.5 + 0.4 * n[2], 1.0)
                GL.glNormal3f(*n)
                GL.glVertex3f(radius * n[0], float(y), radius * n[2])
        GL.glEnd()


# -- shared set-up ------------------------------------------------------------------------------


def _fv(GL, values):
    return [float(v) for v in values]


def setup(GL, GLU, w, h, eye=(0.0, 0.0, 5.0), at=(0.0, 0.0, 0.0), fovy=40.0, clear=(0.05, 0.05, 0.1, 1.0)):
    GL.glClearColor(*clear)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(fovy, w / h, 1.0, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    if eye is not None:
        GLU.gluLookAt(*eye, *at, 0.0, 1.0, 0.0)


def light(GL, index, **params):
    """glLightfv/glLightf for ``params`` (position, ambient, diffuse, specular, spot_direction,
    spot_exponent, spot_cutoff, attenuation) and glEnable of GL_LIGHT0 + index."""
    L = GL.GL_LIGHT0 + index
    names = {"position": GL.GL_POSITION, "ambient": GL.GL_AMBIENT, "diffuse": GL.GL_DIFFUSE,
             "specular": GL.GL_SPECULAR, "spot_direction": GL.GL_SPOT_DIRECTION}
    for k, v in params.items():
        if k in names:
            GL.glLightfv(L, names[k], _fv(GL, v))
        elif k == "spot_exponent":
            GL.glLightf(L, GL.GL_SPOT_EXPONENT, float(v))
        elif k == "spot_cutoff":
            GL.glLightf(L, GL.GL_SPOT_CUTOFF, float(v))
        elif k == "attenuation":
            for pname, x in zip((GL.GL_CONSTANT_ATTENUATION, GL.GL_LINEAR_ATTENUATION,
                                 GL.GL_QUADRATIC_ATTENUATION), v):
                GL.glLightf(L, pname, float(x))
        else:
            raise ValueError(k)
    GL.glEnable(L)


def material(GL, face, emission=None, ambient=None, diffuse=None, specular=None, shininess=None):
    for pname, v in ((GL.GL_EMISSION, emission), (GL.GL_AMBIENT, ambient), (GL.GL_DIFFUSE, diffuse),
                     (GL.GL_SPECULAR, specular)):
        if v is not None:
            GL.glMaterialfv(face, pname, _fv(GL, v))
    if shininess is not None:
        GL.glMaterialf(face, GL.GL_SHININESS, float(shininess))


SHINY = dict(diffuse=(0.7, 0.45, 0.3, 1.0), specular=(0.7, 0.7, 0.7, 1.0), shininess=40.0)


# -- the scenes -----------------------------------------------------------------------------------


def one_light(GL, GLU, w, h, kind="positional", shade="GL_SMOOTH"):
    """A shiny sphere and a plane behind it under one light: ``kind`` "positional",
    "directional", or "default" (only glEnable(GL_LIGHT0): GL's white light along +z)."""
    setup(GL, GLU, w, h)
    GL.glEnable(GL.GL_LIGHTING)
    if kind == "positional":
        light(GL, 0, position=(2.0, 2.0, 2.5, 1.0))
    elif kind == "directional":
        light(GL, 0, position=(1.0, 1.5, 1.0, 0.0))
    else:
        GL.glEnable(GL.GL_LIGHT0)
    GL.glShadeModel(getattr(GL, shade))
    material(GL, GL.GL_FRONT, **SHINY)
    draw_sphere_arrays(GL, 32, 16)
    GL.glPushMatrix()
    GL.glTranslatef(0.0, 0.0, -1.5)
    material(GL, GL.GL_FRONT, diffuse=(0.3, 0.6, 0.4, 1.0), specular=(0.2, 0.2, 0.2, 1.0), shininess=5.0)
    draw_grid(GL, 12, 5.0)
    GL.glPopMatrix()


EIGHT = [
    dict(position=(3.0, 0.0, 2.0, 1.0), diffuse=(0.5, 0.1, 0.1, 1.0), specular=(0.6, 0.2, 0.2, 1.0)),
    dict(position=(-3.0, 0.0, 2.0, 1.0), diffuse=(0.1, 0.5, 0.1, 1.0), specular=(0.2, 0.6, 0.2, 1.0)),
    dict(position=(0.0, 3.0, 2.0, 1.0), diffuse=(0.1, 0.1, 0.5, 1.0), specular=(0.2, 0.2, 0.6, 1.0)),
    dict(position=(0.0, -3.0, 2.0, 1.0), diffuse=(0.4, 0.4, 0.1, 1.0), attenuation=(0.5, 0.2, 0.05)),
    dict(position=(1.0, 1.0, 1.0, 0.0), diffuse=(0.15, 0.15, 0.15, 1.0), specular=(0.5, 0.5, 0.5, 1.0)),
    dict(position=(-1.0, -1.0, 0.5, 0.0), diffuse=(0.2, 0.0, 0.2, 1.0), ambient=(0.05, 0.05, 0.0, 1.0)),
    dict(position=(0.0, 0.0, 4.0, 1.0), diffuse=(0.3, 0.3, 0.3, 1.0), spot_direction=(0.0, 0.0, -1.0),
         spot_cutoff=20.0, spot_exponent=10.0),
    dict(position=(2.0, 2.0, 0.5, 1.0), diffuse=(0.0, 0.3, 0.3, 1.0), specular=(0.0, 0.5, 0.5, 1.0),
         attenuation=(1.0, 0.3, 0.0)),
]


def eight_lights(GL, GLU, w, h, count=8):
    """The first ``count`` of eight coloured lights (positional, directional, attenuated, a spot) on spheres."""
    setup(GL, GLU, w, h, eye=(0.0, 0.0, 6.0))
    GL.glEnable(GL.GL_LIGHTING)
    for i in range(count):
        light(GL, i, **EIGHT[i])
    material(GL, GL.GL_FRONT, ambient=(0.2, 0.2, 0.2, 1.0), diffuse=(0.9, 0.9, 0.9, 1.0),
             specular=(0.8, 0.8, 0.8, 1.0), shininess=30.0)
    for x in (-1.3, 1.3):
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.0, 0.0)
        draw_sphere_arrays(GL, 32, 16, 1.1)
        GL.glPopMatrix()


def attenuation(GL, GLU, w, h, factors=(1.0, 0.0, 0.0)):
    """A plane seen from the front and below, a positional light close to it with the given attenuation."""
    setup(GL, GLU, w, h, eye=(0.0, -3.0, 4.0), fovy=50.0)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    light(GL, 0, position=(0.3, 0.2, 0.6, 1.0), attenuation=factors)
    material(GL, GL.GL_FRONT, diffuse=(0.9, 0.9, 0.9, 1.0), specular=(0.4, 0.4, 0.4, 1.0), shininess=10.0)
    draw_grid(GL, 24, 4.0)


def spot(GL, GLU, w, h, cutoff=30.0, exponent=0.0, direction=(0.2, 0.1, -1.0)):
    """A spot light above a plane: the cone's edge (cutoff) and its fall-off (exponent)."""
    setup(GL, GLU, w, h, eye=(0.0, -3.0, 4.0), fovy=50.0)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [0.05, 0.05, 0.05, 1.0])
    light(GL, 0, position=(0.0, 0.0, 2.0, 1.0), spot_direction=direction, spot_cutoff=cutoff,
          spot_exponent=exponent)
    material(GL, GL.GL_FRONT, diffuse=(0.9, 0.8, 0.6, 1.0))
    draw_grid(GL, 32, 4.0, per_vertex_normals=True)


def viewer(GL, GLU, w, h, local=False):
    """Shiny spheres across a wide field of view: the highlights move with GL_LIGHT_MODEL_LOCAL_VIEWER."""
    setup(GL, GLU, w, h, eye=(0.0, 0.0, 3.5), fovy=80.0)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_TRUE if local else GL.GL_FALSE)
    light(GL, 0, position=(0.0, 1.0, 1.0, 0.0))
    material(GL, GL.GL_FRONT, diffuse=(0.3, 0.3, 0.5, 1.0), specular=(1.0, 1.0, 1.0, 1.0), shininess=60.0)
    for x in (-2.2, 0.0, 2.2):
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.0, 0.0)
        draw_sphere_immediate(GL, 28, 14, 0.9)
        GL.glPopMatrix()


FRONT = dict(ambient=(0.3, 0.1, 0.1, 1.0), diffuse=(0.8, 0.3, 0.2, 1.0), specular=(0.5, 0.5, 0.5, 1.0),
             shininess=20.0)
BACK = dict(emission=(0.05, 0.1, 0.0, 1.0), ambient=(0.1, 0.2, 0.3, 1.0), diffuse=(0.2, 0.4, 0.9, 1.0),
            specular=(0.7, 0.7, 0.3, 1.0), shininess=8.0)


def two_sided(GL, GLU, w, h, two_side=True, front_face="GL_CCW"):
    """An open tube seen from above (its inside is back faces) with different front and back materials."""
    setup(GL, GLU, w, h, eye=(0.0, 2.6, 3.6), fovy=45.0)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE if two_side else GL.GL_FALSE)
    GL.glFrontFace(getattr(GL, front_face))
    light(GL, 0, position=(1.0, 3.0, 2.0, 1.0), diffuse=(0.9, 0.9, 0.9, 1.0), specular=(1.0, 1.0, 1.0, 1.0),
          ambient=(0.1, 0.1, 0.1, 1.0))
    light(GL, 1, position=(1.5, 0.8, 3.0, 1.0), diffuse=(0.2, 0.2, 0.2, 1.0), specular=(0.8, 0.8, 0.8, 1.0))
    material(GL, GL.GL_FRONT, **FRONT)
    material(GL, GL.GL_BACK, **BACK)
    draw_open_cylinder(GL)


CM_MODES = ("GL_EMISSION", "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_AMBIENT_AND_DIFFUSE")
CM_FACES = ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")


def color_material(GL, GLU, w, h, face="GL_FRONT", mode="GL_AMBIENT_AND_DIFFUSE", two_side=False,
                   enabled=True):
    """glColorMaterial(face, mode) with a colour per vertex: a sphere (immediate mode) and an open
    tube (with two-sided lighting its inside shows the back material)."""
    setup(GL, GLU, w, h, eye=(0.0, 2.0, 5.0))
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE if two_side else GL.GL_FALSE)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [0.3, 0.3, 0.3, 1.0])
    light(GL, 0, position=(2.0, 3.0, 3.0, 1.0), specular=(0.9, 0.9, 0.9, 1.0))
    material(GL, GL.GL_FRONT_AND_BACK, ambient=(0.2, 0.2, 0.2, 1.0), diffuse=(0.5, 0.5, 0.5, 1.0),
             specular=(0.3, 0.3, 0.3, 1.0), shininess=25.0)
    GL.glColorMaterial(getattr(GL, face), getattr(GL, mode))
    if enabled:
        GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glPushMatrix()
    GL.glTranslatef(-1.2, 0.0, 0.0)
    draw_sphere_immediate(GL, 28, 14, 1.0, colors=True)
    GL.glPopMatrix()
    GL.glPushMatrix()
    GL.glTranslatef(1.3, 0.0, 0.0)
    GL.glScalef(0.9, 0.9, 0.9)
    draw_open_cylinder(GL, 32, 3, colors=True)
    GL.glPopMatrix()


def color_material_per_object(GL, GLU, w, h, enabled=True):
    """The usual per-object pattern: GL_COLOR_MATERIAL on, one glColor per object, many objects."""
    setup(GL, GLU, w, h, eye=(0.0, 0.0, 9.0))
    GL.glEnable(GL.GL_LIGHTING)
    light(GL, 0, position=(3.0, 4.0, 5.0, 1.0))
    material(GL, GL.GL_FRONT, specular=(0.6, 0.6, 0.6, 1.0), shininess=30.0)
    GL.glColorMaterial(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE)
    if enabled:
        GL.glEnable(GL.GL_COLOR_MATERIAL)
    rng = np.random.default_rng(5)
    for k in range(20):
        x, y = -3.6 + 1.8 * (k % 5), -2.2 + 1.5 * (k // 5)
        GL.glColor3f(*rng.uniform(0.1, 1.0, 3).tolist())
        GL.glPushMatrix()
        GL.glTranslatef(x, y, 0.0)
        GL.glRotatef(25.0 * k, 1.0, 1.0, 0.0)
        draw_sphere_arrays(GL, 16, 8, 0.7)
        GL.glPopMatrix()


def separate_specular(GL, GLU, w, h, separate=True):
    """Bright coloured spheres with strong white highlights: the sum clamps per pixel, not per vertex."""
    setup(GL, GLU, w, h, eye=(0.0, 0.0, 4.0))
    GL.glEnable(GL.GL_LIGHTING)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL,
                     GL.GL_SEPARATE_SPECULAR_COLOR if separate else GL.GL_SINGLE_COLOR)
    light(GL, 0, position=(1.0, 1.0, 3.0, 1.0), diffuse=(1.0, 1.0, 1.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(GL, GL.GL_FRONT, ambient=(0.4, 0.1, 0.1, 1.0), diffuse=(0.95, 0.3, 0.2, 1.0),
             specular=(1.0, 1.0, 1.0, 1.0), shininess=6.0)
    for x in (-1.1, 1.1):
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.0, 0.0)
        draw_sphere_arrays(GL, 12, 6, 1.0)  # coarse: the per-vertex clamp shows
        GL.glPopMatrix()


def normal_scaling(GL, GLU, w, h, mode=None):
    """Spheres of unit normals under scaled modelviews, all in one frame: GL_NORMALIZE
    ("normalize"), GL_RESCALE_NORMAL ("rescale") or neither (None: the scale shows in the light)."""
    setup(GL, GLU, w, h, eye=(0.0, 0.0, 8.0))
    GL.glEnable(GL.GL_LIGHTING)
    if mode == "normalize":
        GL.glEnable(GL.GL_NORMALIZE)
    elif mode == "rescale":
        GL.glEnable(GL.GL_RESCALE_NORMAL)
    light(GL, 0, position=(1.0, 1.0, 2.0, 0.0))
    material(GL, GL.GL_FRONT, diffuse=(0.6, 0.6, 0.6, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=20.0)
    for x, y, s in ((-2.6, 1.2, (0.5, 0.5, 0.5)), (0.0, 1.2, (1.4, 1.4, 1.4)), (2.6, 1.2, (0.8, 0.8, 0.8)),
                    (-2.0, -1.4, (1.2, 0.6, 1.0)), (1.4, -1.4, (0.4, 1.2, 0.7))):
        GL.glPushMatrix()
        GL.glTranslatef(x, y, 0.0)
        GL.glRotatef(30.0, 1.0, 1.0, 0.0)
        GL.glScalef(*s)
        draw_sphere_immediate(GL, 24, 12, 1.0)
        GL.glPopMatrix()


def light_frames(GL, GLU, w, h, frame="world", spin=35.0):
    """Lights fixed to the eye (set before gluLookAt), the world (after it) or an object (after its
    transforms), seen from a camera turned by ``spin``: the three frames light differently."""
    GL.glClearColor(0.05, 0.05, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45.0, w / h, 1.0, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_LIGHTING)
    spot_light = dict(position=(0.0, 2.0, 2.0, 1.0), spot_direction=(0.0, -1.0, -1.0), spot_cutoff=35.0,
                      spot_exponent=4.0, diffuse=(0.9, 0.8, 0.6, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    if frame == "eye":
        light(GL, 0, **spot_light)
    GLU.gluLookAt(5.0 * np.sin(np.radians(spin)), 1.5, 5.0 * np.cos(np.radians(spin)), 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    if frame == "world":
        light(GL, 0, **spot_light)
    light(GL, 1, position=(-1.0, 0.5, 0.2, 0.0), diffuse=(0.1, 0.15, 0.3, 1.0))  # a dim fill light
    material(GL, GL.GL_FRONT, **SHINY)
    for k, x in enumerate((-1.6, 0.0, 1.6)):
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.0, 0.0)
        GL.glRotatef(40.0 * (k + 1), 0.0, 1.0, 0.3)
        if frame == "object" and k == 1:
            light(GL, 0, **spot_light)
        draw_sphere_arrays(GL, 24, 12, 0.7)
        GL.glPopMatrix()
    GL.glPushMatrix()
    GL.glTranslatef(0.0, -0.8, 0.0)
    GL.glRotatef(-90.0, 1.0, 0.0, 0.0)
    material(GL, GL.GL_FRONT, diffuse=(0.5, 0.5, 0.5, 1.0), specular=(0.0, 0.0, 0.0, 1.0))
    draw_grid(GL, 16, 6.0)
    GL.glPopMatrix()


def normal_types(GL, GLU, w, h, kind="GL_FLOAT"):
    """The same sphere from normal arrays of type ``kind`` (left) and with glNormal3{b,s,i,f,d}
    of that type in immediate mode (right)."""
    setup(GL, GLU, w, h, eye=(0.0, 0.0, 5.0))
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_NORMALIZE)  # byte normals are not unit
    light(GL, 0, position=(1.0, 2.0, 2.0, 0.0))
    material(GL, GL.GL_FRONT, **SHINY)
    GL.glPushMatrix()
    GL.glTranslatef(-1.2, 0.0, 0.0)
    draw_sphere_arrays(GL, 24, 12, 1.0, normal_type=kind)
    GL.glPopMatrix()
    GL.glPushMatrix()
    GL.glTranslatef(1.2, 0.0, 0.0)
    p, n, t = sphere_arrays(24, 12, 1.0)
    scale = {"GL_BYTE": 127, "GL_SHORT": 32767, "GL_INT": 2**31 - 1}.get(kind)
    call = {"GL_BYTE": GL.glNormal3b, "GL_SHORT": GL.glNormal3s, "GL_INT": GL.glNormal3i,
            "GL_FLOAT": GL.glNormal3f, "GL_DOUBLE": GL.glNormal3d}[kind]
    GL.glBegin(GL.GL_TRIANGLES)
    for i in t.reshape(-1).tolist():
        nv = n[i].tolist() if scale is None else [int(v) for v in np.round(n[i] * scale)]
        call(*nv)
        GL.glVertex3f(*p[i].tolist())
    GL.glEnd()
    GL.glPopMatrix()


CUBE = (  # (normal, four corners ccw from outside) of the cube [-1, 1]^3
    ((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
    ((0, 0, -1), ((1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1))),
    ((1, 0, 0), ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1))),
    ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))),
    ((0, 1, 0), ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1))),
    ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
)
FACE_DIFFUSE = ((0.9, 0.2, 0.2, 1.0), (0.2, 0.9, 0.2, 1.0), (0.2, 0.2, 0.9, 1.0), (0.9, 0.9, 0.2, 1.0),
                (0.2, 0.9, 0.9, 1.0), (0.9, 0.2, 0.9, 1.0))


def material_in_begin(GL, GLU, w, h, where="faces", shade="GL_SMOOTH"):
    """glMaterial between glBegin and glEnd.  "faces": one GL_QUADS cube, a new diffuse before
    each face's first vertex (at primitive boundaries); "vertices": a triangle strip and a fan with
    a new diffuse (and shininess) before every vertex; "outside": the same strip with the
    material set once outside, a control."""
    setup(GL, GLU, w, h, eye=(3.0, 3.5, 6.0))
    GL.glEnable(GL.GL_LIGHTING)
    GL.glShadeModel(getattr(GL, shade))
    # A directional light and an infinite viewer light each flat cube face evenly, so the
    # diagonal a quad is split along (which llvmpipe and softpipe choose differently) cannot show.
    light(GL, 0, position=(2.0, 4.0, 3.0, 0.0))
    material(GL, GL.GL_FRONT, specular=(0.5, 0.5, 0.5, 1.0), shininess=20.0)
    GL.glPushMatrix()
    GL.glTranslatef(-1.2, 0.0, 0.0)
    GL.glBegin(GL.GL_QUADS)
    for f, (normal, corners) in enumerate(CUBE):
        if where == "faces":
            GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, list(FACE_DIFFUSE[f]))
        GL.glNormal3f(*[float(v) for v in normal])
        for p in corners:
            GL.glVertex3f(*[0.8 * float(v) for v in p])
    GL.glEnd()
    GL.glPopMatrix()
    # A wavy strip with a material per vertex.
    GL.glPushMatrix()
    GL.glTranslatef(1.0, 0.0, 0.0)
    if where == "outside":
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.6, 0.6, 0.6, 1.0])
    GL.glBegin(GL.GL_TRIANGLE_STRIP)
    for i in range(14):
        x, y = -1.0 + 2.0 * (i // 2) / 6.0, (i % 2) * 1.6 - 0.8
        z = 0.3 * np.sin(2.0 * x)
        nx = -0.6 * np.cos(2.0 * x)
        if where != "outside":
            t = i / 13.0
            GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.9 * (1.0 - t) + 0.1, 0.2 + 0.6 * t, 0.9 * t, 1.0])
            GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 5.0 + 60.0 * t)
        GL.glNormal3f(float(nx), 0.0, 1.0)
        GL.glVertex3f(float(x), float(y), float(z))
    GL.glEnd()
    GL.glPopMatrix()
    # A fan whose centre keeps its material while the rim's changes.
    GL.glPushMatrix()
    GL.glTranslatef(0.0, 1.8, 0.0)
    GL.glBegin(GL.GL_TRIANGLE_FAN)
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glVertex3f(0.0, 0.0, 0.3)
    for i in range(9):
        a = 2.0 * np.pi * i / 8.0
        if where != "outside":
            GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, [0.5 + 0.5 * np.cos(a), 0.5, 0.5 - 0.5 * np.cos(a), 1.0])
        GL.glNormal3f(float(np.cos(a)), float(np.sin(a)), 1.0)
        GL.glVertex3f(float(0.8 * np.cos(a)), float(0.8 * np.sin(a)), 0.0)
    GL.glEnd()
    GL.glPopMatrix()


def lit_rects(GL, GLU, w, h, normal=(0.0, 0.0, 1.0)):
    """glRect under lighting takes the current normal; an ortho view, a positional light near the plane."""
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-2.0, 2.0, -1.6, 1.6, -5.0, 5.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_LIGHTING)
    light(GL, 0, position=(0.0, 0.0, 1.0, 1.0), attenuation=(0.2, 0.0, 0.6))
    GL.glNormal3f(*normal)
    material(GL, GL.GL_FRONT, diffuse=(0.8, 0.7, 0.2, 1.0))
    GL.glRectf(-1.8, -1.4, -0.1, 1.4)
    material(GL, GL.GL_FRONT, diffuse=(0.2, 0.7, 0.8, 1.0))
    GL.glRectf(0.1, -1.4, 1.8, 1.4)


def phong(GL, GLU, w, h, nu=192, shade="GL_PHONG_RASTER"):
    """raster only (GL_PHONG_RASTER is raster's): a shiny sphere of ``nu`` x ``nu / 2`` cells,
    shaded ``shade`` (the name of GL_PHONG_RASTER, GL_SMOOTH or GL_FLAT)."""
    setup(GL, GLU, w, h, eye=(0.0, 0.0, 4.0))
    GL.glEnable(GL.GL_LIGHTING)
    light(GL, 0, position=(1.0, 1.5, 3.0, 1.0))
    material(GL, GL.GL_FRONT, diffuse=(0.6, 0.4, 0.3, 1.0), specular=(0.9, 0.9, 0.9, 1.0), shininess=50.0)
    GL.glShadeModel(getattr(GL, shade))
    draw_sphere_arrays(GL, nu, nu // 2, 1.3)
