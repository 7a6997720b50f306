"""Textured scenes written against PyOpenGL's names, drawn by raster.gl and by Mesa.

Each ``scene(GL, GLU, w, h, *args)`` is importable by the Mesa worker (it is
pickled by reference), uses numpy only, and chooses what it exercises from
``args``; tests/test_gl_texture.py pairs each case with a control.
"""

from __future__ import annotations

import numpy as np


def _image(w, h, seed=1, alpha=False):
    """A blocky random RGB(A) image, bottom-up rows, uint8."""
    rng = np.random.default_rng(seed)
    c = 4 if alpha else 3
    img = rng.integers(0, 256, size=(h, w, c), dtype=np.uint8)
    return img


def _checker(n, cells=8, c0=(255, 255, 255), c1=(30, 60, 200)):
    y, x = np.mgrid[0:n, 0:n]
    on = ((x * cells // n) + (y * cells // n)) % 2 == 0
    img = np.empty((n, n, 3), np.uint8)
    img[on] = c0
    img[~on] = c1
    return img


def _halve(img):
    """A box-filtered half-size level (uint8), for levels uploaded one by one."""
    h, w = img.shape[:2]
    f = img.astype(np.float64)
    h2, w2 = max(h // 2, 1), max(w // 2, 1)
    if h > 1:
        f = (f[0:2 * h2:2] + f[1:2 * h2:2]) / 2
    if w > 1:
        f = (f[:, 0:2 * w2:2] + f[:, 1:2 * w2:2]) / 2
    return np.floor(f + 0.5).astype(np.uint8)


def _upload_levels(GL, img, fmt, only_base=False):
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    level = 0
    while True:
        h, w = img.shape[:2]
        GL.glTexImage2D(GL.GL_TEXTURE_2D, level, fmt, w, h, 0, fmt, GL.GL_UNSIGNED_BYTE, img)
        if (w == 1 and h == 1) or only_base:
            break
        img = _halve(img)
        level += 1


def _begin(GL, GLU, w, h, persp=False):
    GL.glClearColor(0.1, 0.15, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    if persp:
        GLU.gluPerspective(50.0, w / h, 0.5, 50.0)
    else:
        GL.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _quad(GL, s0, s1, t0, t1, x0=-0.9, x1=0.9, y0=-0.9, y1=0.9):
    GL.glBegin(GL.GL_QUADS)
    GL.glTexCoord2f(s0, t0); GL.glVertex2f(x0, y0)
    GL.glTexCoord2f(s1, t0); GL.glVertex2f(x1, y0)
    GL.glTexCoord2f(s1, t1); GL.glVertex2f(x1, y1)
    GL.glTexCoord2f(s0, t1); GL.glVertex2f(x0, y1)
    GL.glEnd()


def _bind_new(GL):
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    return tex


def _params(GL, min_f, mag_f, wrap_s=None, wrap_t=None):
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, min_f)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, mag_f)
    if wrap_s is not None:
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, wrap_s)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, wrap_t)


def wrap(GL, GLU, w, h, wrap_name, filter_name="GL_LINEAR"):
    """A quad with coordinates from -2 to 3 in s and t; an 8x8 texture with a border colour."""
    _begin(GL, GLU, w, h)
    _bind_new(GL)
    img = _image(8, 8, seed=3)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 8, 8, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
    f = getattr(GL, filter_name)
    mode = getattr(GL, wrap_name)
    _params(GL, f, f, mode, mode)
    GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, (1.0, 0.5, 0.0, 1.0))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glRotatef(7.0, 0, 0, 1)  # texel edges off the pixel rows and columns (no exact nearest ties)
    _quad(GL, -2.0, 3.0, -2.0, 3.0, -0.85, 0.85, -0.85, 0.85)


def magnify(GL, GLU, w, h, filter_name):
    """A 4x4 texture over most of the window, rotated a little."""
    _begin(GL, GLU, w, h)
    _bind_new(GL)
    img = _image(4, 4, seed=5, alpha=True)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    f = getattr(GL, filter_name)
    _params(GL, f, f)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glRotatef(12.0, 0, 0, 1)
    _quad(GL, 0.0, 1.0, 0.0, 1.0, -0.8, 0.8, -0.8, 0.8)


def ground(GL, GLU, w, h, min_name, arrays=False, only_base=False, mag_name="GL_LINEAR"):
    """A receding checkerboard plane with mipmaps uploaded level by level, through client arrays."""
    _begin(GL, GLU, w, h, persp=True)
    GLU.gluLookAt(0.0, 1.0, 3.0, 0.0, 0.6, -10.0, 0.0, 1.0, 0.0)
    _bind_new(GL)
    _upload_levels(GL, _checker(64, cells=8), GL.GL_RGB, only_base)
    _params(GL, getattr(GL, min_name), getattr(GL, mag_name), GL.GL_REPEAT, GL.GL_REPEAT)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glEnable(GL.GL_DEPTH_TEST)
    pos = np.array([[-6, 0, 2], [6, 0, 2], [6, 0, -40], [-6, 0, -40]], np.float32)
    tc = np.array([[0, 0], [3, 0], [3, 16], [0, 16]], np.float32)
    if arrays:
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tc)
        GL.glDrawArrays(GL.GL_QUADS, 0, 4)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    else:
        GL.glBegin(GL.GL_QUADS)
        for p, t in zip(pos, tc):
            GL.glTexCoord2f(float(t[0]), float(t[1]))
            GL.glVertex3f(float(p[0]), float(p[1]), float(p[2]))
        GL.glEnd()


def glu_mipmaps(GL, GLU, w, h, width, height, use_glu=True):
    """A non-power-of-two image through gluBuild2DMipmaps (trilinear), on a receding plane."""
    _begin(GL, GLU, w, h, persp=True)
    GLU.gluLookAt(0.0, 1.0, 3.0, 0.0, 0.5, -10.0, 0.0, 1.0, 0.0)
    _bind_new(GL)
    y, x = np.mgrid[0:height, 0:width]
    img = np.stack([(x * 255 // max(width - 1, 1)), (y * 255 // max(height - 1, 1)),
                    ((x // 5 + y // 3) % 2) * 255], axis=-1).astype(np.uint8)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    if use_glu:
        GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGB, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
        _params(GL, GL.GL_LINEAR_MIPMAP_LINEAR, GL.GL_LINEAR)
    else:
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, width, height, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
        _params(GL, GL.GL_LINEAR, GL.GL_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBegin(GL.GL_QUADS)
    for (s, t), (px, pz) in zip([(0, 0), (3, 0), (3, 12), (0, 12)], [(-4, 2), (4, 2), (4, -30), (-4, -30)]):
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(px, 0.0, pz)
    GL.glEnd()


def _sphere_arrays(n_lat=24, n_lon=32, radius=0.8):
    lat = np.linspace(0.0, np.pi, n_lat + 1)
    lon = np.linspace(0.0, 2.0 * np.pi, n_lon + 1)
    la, lo = np.meshgrid(lat, lon, indexing="ij")
    nrm = np.stack([np.sin(la) * np.cos(lo), np.cos(la), -np.sin(la) * np.sin(lo)], axis=-1)
    pos = nrm * radius
    tc = np.stack([lo / (2 * np.pi), 1.0 - la / np.pi], axis=-1)
    idx = []
    for i in range(n_lat):
        for j in range(n_lon):
            a = i * (n_lon + 1) + j
            b, cc, d = a + n_lon + 1, a + n_lon + 2, a + 1
            idx += [a, b, cc, a, cc, d]
    return (pos.reshape(-1, 3).astype(np.float32), nrm.reshape(-1, 3).astype(np.float32),
            tc.reshape(-1, 2).astype(np.float32), np.array(idx, np.uint32))


def _draw_sphere(GL, texcoords=True):
    pos, nrm, tc, idx = _sphere_arrays()
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, nrm)
    if texcoords:
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tc)
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, idx)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)


def _light(GL, specular=False):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 1.5, 2.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (0.9, 0.8, 0.7, 1.0))
    if specular:
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 30.0)


def env(GL, GLU, w, h, mode_name, lit=False, fmt_name="GL_RGBA"):
    """Each texture environment over vertex colours (unlit) or a lit sphere, RGBA or RGB texture."""
    _begin(GL, GLU, w, h)
    _bind_new(GL)
    fmt = getattr(GL, fmt_name)
    img = _image(16, 16, seed=7, alpha=True)
    img[..., 3] = (np.arange(16)[None, :] * 17).astype(np.uint8)  # alpha ramp in s
    if fmt == GL.GL_RGB:
        img = np.ascontiguousarray(img[..., :3])
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, 16, 16, 0, fmt, GL.GL_UNSIGNED_BYTE, img)
    _params(GL, GL.GL_LINEAR, GL.GL_LINEAR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, mode_name))
    GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, (0.2, 0.9, 0.3, 0.6))
    GL.glEnable(GL.GL_TEXTURE_2D)
    if lit:
        _light(GL)
        GL.glRotatef(20.0, 1, 0, 0)
        _draw_sphere(GL)
        return
    GL.glBegin(GL.GL_QUADS)
    for (s, t), (x, y), col in zip([(0, 0), (1, 0), (1, 1), (0, 1)], [(-0.9, -0.9), (0.9, -0.9), (0.9, 0.9), (-0.9, 0.9)],
                                   [(1, 0.2, 0.2, 1), (0.2, 1, 0.2, 0.5), (0.2, 0.2, 1, 1), (1, 1, 0.2, 0.2)]):
        GL.glColor4f(*col)
        GL.glTexCoord2f(s, t)
        GL.glVertex2f(x, y)
    GL.glEnd()


def separate_specular(GL, GLU, w, h, separate=True):
    """A lit, specular sphere under a dark red texture (MODULATE): separate specular keeps the highlight white."""
    _begin(GL, GLU, w, h)
    _bind_new(GL)
    img = _checker(32, cells=8, c0=(160, 20, 20), c1=(60, 10, 90))
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 32, 32, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
    _params(GL, GL.GL_LINEAR, GL.GL_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    _light(GL, specular=True)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL,
                     GL.GL_SEPARATE_SPECULAR_COLOR if separate else GL.GL_SINGLE_COLOR)
    _draw_sphere(GL)


def texgen(GL, GLU, w, h, mode_name, coord_set="st"):
    """Generated coordinates on a rotated sphere: object-linear, eye-linear planes or the sphere map."""
    _begin(GL, GLU, w, h)
    _bind_new(GL)
    _upload_levels(GL, _checker(32, cells=8, c0=(250, 250, 250), c1=(200, 40, 40)), GL.GL_RGB)
    _params(GL, GL.GL_LINEAR_MIPMAP_LINEAR, GL.GL_LINEAR, GL.GL_REPEAT, GL.GL_REPEAT)
    mode = getattr(GL, mode_name)
    GL.glTranslatef(0.05, -0.05, 0.0)
    # Eye planes are taken through the inverse of this modelview (a rotation): they stay put as the sphere turns.
    GL.glRotatef(25.0, 0, 1, 0)
    for coord, plane in ((GL.GL_S, (1.2, 0.3, 0.0, 0.5)), (GL.GL_T, (0.0, 1.0, 0.6, 0.25))):
        GL.glTexGeni(coord, GL.GL_TEXTURE_GEN_MODE, mode)
        if mode == GL.GL_OBJECT_LINEAR:
            GL.glTexGenfv(coord, GL.GL_OBJECT_PLANE, plane)
        elif mode == GL.GL_EYE_LINEAR:
            GL.glTexGenfv(coord, GL.GL_EYE_PLANE, plane)
    GL.glEnable(GL.GL_TEXTURE_GEN_S)
    GL.glEnable(GL.GL_TEXTURE_GEN_T)
    GL.glRotatef(30.0, 1, 0, 0)
    GL.glEnable(GL.GL_TEXTURE_2D)
    _draw_sphere(GL, texcoords=False)


def texmatrix(GL, GLU, w, h, angle=30.0, scale=2.0):
    """The texture matrix: rotate and scale (s, t) on a quad."""
    _begin(GL, GLU, w, h)
    _bind_new(GL)
    _upload_levels(GL, _checker(32, cells=4), GL.GL_RGB)
    _params(GL, GL.GL_LINEAR_MIPMAP_LINEAR, GL.GL_LINEAR, GL.GL_REPEAT, GL.GL_REPEAT)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    GL.glTranslatef(0.5, 0.5, 0.0)
    GL.glRotatef(angle, 0, 0, 1)
    GL.glScalef(scale, scale, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glEnable(GL.GL_TEXTURE_2D)
    _quad(GL, 0.0, 1.0, 0.0, 1.0)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)


def subimage(GL, GLU, w, h, patch=True):
    """glTexSubImage2D of a 5x3 patch (unpack alignment 4 with padded bytes rows) into a 16x16 texture."""
    _begin(GL, GLU, w, h)
    _bind_new(GL)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 16, 16, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, _checker(16, 4))
    if patch:
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
        rows = []
        for j in range(3):
            row = bytes([(40 * i) % 256 for i in range(15)]) if j != 1 else bytes([250, 200, 0] * 5)
            rows.append(row + b"\x00")  # 15 bytes padded to 16
        GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 3, 6, 5, 3, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, b"".join(rows))
    _params(GL, GL.GL_NEAREST, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    _quad(GL, 0.0, 1.0, 0.0, 1.0)


def formats(GL, GLU, w, h, fmt_name, type_name="GL_UNSIGNED_BYTE", internal_name=None, env_name="GL_MODULATE"):
    """One image in each pixel format (and GL_FLOAT), over coloured vertices."""
    _begin(GL, GLU, w, h)
    _bind_new(GL)
    fmt = getattr(GL, fmt_name)
    comps = {GL.GL_LUMINANCE: 1, GL.GL_LUMINANCE_ALPHA: 2, GL.GL_RGB: 3, GL.GL_RGBA: 4}[fmt]
    img = _image(8, 8, seed=11, alpha=True)[..., :comps]
    if type_name == "GL_FLOAT":
        img = (img.astype(np.float32) / 255.0)
    internal = getattr(GL, internal_name) if internal_name else fmt
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, internal, 8, 8, 0, fmt, getattr(GL, type_name), img)
    _params(GL, GL.GL_LINEAR, GL.GL_LINEAR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, getattr(GL, env_name))
    GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, (0.9, 0.3, 0.1, 0.5))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor4f(1.0, 0.9, 0.3, 0.7); GL.glTexCoord2f(0, 0); GL.glVertex2f(-0.9, -0.9)
    GL.glColor4f(0.3, 1.0, 0.9, 1.0); GL.glTexCoord2f(1, 0); GL.glVertex2f(0.9, -0.8)
    GL.glColor4f(0.8, 0.4, 1.0, 0.4); GL.glTexCoord2f(0.5, 1); GL.glVertex2f(0.0, 0.9)
    GL.glEnd()


def many_objects(GL, GLU, w, h, textured=True):
    """Several textured quads under different modelviews (batching)."""
    _begin(GL, GLU, w, h)
    _bind_new(GL)
    _upload_levels(GL, _checker(16, 4), GL.GL_RGB)
    _params(GL, GL.GL_LINEAR_MIPMAP_LINEAR, GL.GL_LINEAR)
    if textured:
        GL.glEnable(GL.GL_TEXTURE_2D)
    for i in range(6):
        GL.glPushMatrix()
        GL.glTranslatef(-0.6 + 0.25 * i, -0.4 + 0.15 * i, 0.0)
        GL.glRotatef(15.0 * i, 0, 0, 1)
        GL.glScalef(0.3, 0.3, 1.0)
        GL.glColor3f(1.0, 1.0 - 0.1 * i, 0.5 + 0.1 * i)
        _quad(GL, 0.0, 1.0 + i, 0.0, 1.0, -1, 1, -1, 1)
        GL.glPopMatrix()
