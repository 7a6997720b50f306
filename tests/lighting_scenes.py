"""Lit scenes for tests/test_lighting.py: one description, drawn by Mesa and by raster.

A scene is a plain dict (picklable, so it travels to the Mesa worker) that
says everything GL state says about one lit draw:

- ``projection``: ``("frustum", l, r, b, t, n, f)``, ``("perspective", fovy,
  aspect, n, f)`` or ``("ortho", l, r, b, t, n, f)``;
- ``view``: ``(eye, at, up)`` for gluLookAt, or absent (identity);
- ``model``: a list of ``("translate", x, y, z)``, ``("rotate", angle, x, y,
  z)``, ``("scale", x, y, z)``, applied after the view, in order (GL's
  post-multiplication);
- ``lights``: a list of dicts, one per enabled light: ``index`` (GL_LIGHTi;
  the list position if absent), ``frame`` ("eye", "world" or "object": the
  modelview current when glLight is called: identity, after gluLookAt, or
  after the model transforms), and any of ``position``, ``ambient``,
  ``diffuse``, ``specular``, ``spot_direction``, ``spot_exponent``,
  ``spot_cutoff``, ``attenuation`` (constant, linear, quadratic); what is
  absent keeps GL's default (light 0 white, the others black);
- ``model_ambient``, ``local_viewer``, ``two_side``, ``separate_specular``:
  the light model (absent: GL's defaults);
- ``front``, ``back``, ``both``: material dicts (``emission``, ``ambient``,
  ``diffuse``, ``specular``, ``shininess``) set with glMaterial on GL_FRONT,
  GL_BACK and GL_FRONT_AND_BACK, in that order;
- ``color_material``: ``(face, mode)`` with raster's spellings ("front",
  "back", "front_and_back"; "emission", "ambient", "diffuse", "specular",
  "ambient_and_diffuse"), or absent;
- ``normals``: "as_given", "normalize" (GL_NORMALIZE) or "rescale"
  (GL_RESCALE_NORMAL);
- ``shade``: "smooth" or "flat"; ``cull``: None or "back"; ``front_face``:
  "ccw" or "cw"; ``clear``: the clear colour;
- ``mesh``: ``(positions (N, 3) float32, normals (N, 3) float32 or None,
  colors (N, 4) float32 or None, triangles (M, 3) uint32)``; ``color`` and
  ``normal``: GL's current colour and normal, used where the mesh has none;
  ``color_first`` (default True): glColor before glEnable(GL_COLOR_MATERIAL)
  or, False, after it (Mesa honours only the latter; see test_lighting.py).

``lit_mesh`` is the GL scene (``mesa.render(lit_mesh, w, h, args=(spec,))``);
``raster_image`` builds the matching ``DrawState`` (lights transformed to
eye space here, as GL does when glLight is called) and draws it through
``raster.pipeline.draw``.  Meshes are generated here with NumPy only, so the
Mesa worker never imports raster.
"""

from __future__ import annotations

import numpy as np

_GL_FACE = {"front": "GL_FRONT", "back": "GL_BACK", "front_and_back": "GL_FRONT_AND_BACK"}
_GL_CM_MODE = {"emission": "GL_EMISSION", "ambient": "GL_AMBIENT", "diffuse": "GL_DIFFUSE",
               "specular": "GL_SPECULAR", "ambient_and_diffuse": "GL_AMBIENT_AND_DIFFUSE"}
_LIGHT_PARAMS = {"position": "GL_POSITION", "ambient": "GL_AMBIENT", "diffuse": "GL_DIFFUSE",
                 "specular": "GL_SPECULAR", "spot_direction": "GL_SPOT_DIRECTION"}
_MATERIAL_PARAMS = {"emission": "GL_EMISSION", "ambient": "GL_AMBIENT", "diffuse": "GL_DIFFUSE",
                    "specular": "GL_SPECULAR"}


# ---------------------------------------------------------------------------
# Meshes (NumPy only)


def sphere(nu: int = 48, nv: int = 24, radius: float = 1.0):
    """A UV sphere about the origin, poles on y, counter-clockwise seen from outside.

    Returns (positions, normals, triangles): float64, float64, int64.
    """
    u = np.linspace(0.0, 2.0 * np.pi, nu, endpoint=False)
    v = np.linspace(0.0, np.pi, nv + 1)
    uu, vv = np.meshgrid(u, v, indexing="ij")  # (nu, nv + 1)
    n = np.stack([np.sin(vv) * np.cos(uu), np.cos(vv), -np.sin(vv) * np.sin(uu)], -1).reshape(-1, 3)
    idx = np.arange(nu * (nv + 1)).reshape(nu, nv + 1)
    a = idx[:, :-1]
    b = np.roll(idx, -1, axis=0)[:, :-1]
    c = np.roll(idx, -1, axis=0)[:, 1:]
    d = idx[:, 1:]
    # u runs toward -z from +x (clockwise seen from +y), v from the north pole down.
    tris = np.concatenate([np.stack([a, d, c], -1).reshape(-1, 3), np.stack([a, c, b], -1).reshape(-1, 3)])
    p0, p1, p2 = n[tris[:, 0]], n[tris[:, 1]], n[tris[:, 2]]
    area = np.linalg.norm(np.cross(p1 - p0, p2 - p0), axis=1)
    tris = tris[area > 1e-12]  # the pole triangles that collapse to a segment
    # Make every triangle counter-clockwise seen from outside.
    p0, p1, p2 = n[tris[:, 0]], n[tris[:, 1]], n[tris[:, 2]]
    inward = np.einsum("ij,ij->i", np.cross(p1 - p0, p2 - p0), p0 + p1 + p2) < 0
    tris[inward] = tris[inward][:, ::-1]
    return radius * n, n.copy(), tris.astype(np.int64)


def open_cylinder(nu: int = 48, nv: int = 8, radius: float = 1.0, half_height: float = 1.0):
    """A tube about the y axis without caps, normals pointing outward; its inside shows its back faces."""
    u = np.linspace(0.0, 2.0 * np.pi, nu, endpoint=False)
    y = np.linspace(-half_height, half_height, nv + 1)
    uu, yy = np.meshgrid(u, y, indexing="ij")
    n = np.stack([np.cos(uu), np.zeros_like(uu), -np.sin(uu)], -1).reshape(-1, 3)
    pos = n * radius
    pos[:, 1] = yy.reshape(-1)
    idx = np.arange(nu * (nv + 1)).reshape(nu, nv + 1)
    a = idx[:, :-1]
    b = np.roll(idx, -1, axis=0)[:, :-1]
    c = np.roll(idx, -1, axis=0)[:, 1:]
    d = idx[:, 1:]
    tris = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    p0, p1, p2 = pos[tris[:, 0]], pos[tris[:, 1]], pos[tris[:, 2]]
    centre = (p0 + p1 + p2) / 3.0
    centre[:, 1] = 0.0
    inward = np.einsum("ij,ij->i", np.cross(p1 - p0, p2 - p0), centre) < 0
    tris[inward] = tris[inward][:, ::-1]
    return pos, n, tris.astype(np.int64)


def grid_quad(n: int = 8, size: float = 2.0):
    """A square in z = 0 facing +z, n x n cells (two triangles each)."""
    t = np.linspace(-size / 2.0, size / 2.0, n + 1)
    x, y = np.meshgrid(t, t, indexing="ij")
    pos = np.stack([x, y, np.zeros_like(x)], -1).reshape(-1, 3)
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    tris = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return pos, np.tile([0.0, 0.0, 1.0], (len(pos), 1)), tris.astype(np.int64)


def shared_cube():
    """The cube [-1, 1]^3 with its 8 corners shared by all faces: 12 triangles, ccw from outside."""
    pos = np.array([[x, y, z] for x in (-1.0, 1.0) for y in (-1.0, 1.0) for z in (-1.0, 1.0)])
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for a, b, c, d in quads:
        tris += [(a, b, c), (a, c, d)]
    tris = np.array(tris, dtype=np.int64)
    p0, p1, p2 = pos[tris[:, 0]], pos[tris[:, 1]], pos[tris[:, 2]]
    inward = np.einsum("ij,ij->i", np.cross(p1 - p0, p2 - p0), p0 + p1 + p2) < 0
    tris[inward] = tris[inward][:, ::-1]
    return pos, tris


def vertex_colors(positions, seed: int = 0) -> np.ndarray:
    """Smooth per-vertex colours (affine-ish in position, so interpolation is well-behaved), alpha 1."""
    p = np.asarray(positions, dtype=np.float64)
    c = np.empty((len(p), 4))
    c[:, 0] = 0.55 + 0.4 * np.sin(1.3 * p[:, 0] + 0.4 + seed)
    c[:, 1] = 0.55 + 0.4 * np.sin(1.1 * p[:, 1] + 1.7 + seed)
    c[:, 2] = 0.55 + 0.4 * np.sin(0.9 * p[:, 2] + 2.9 + seed)
    c[:, 3] = 1.0
    return c


def mesh(positions, normals, triangles, colors=None):
    """The ``mesh`` entry of a spec: float32 arrays, uint32 indices, as both sides draw them."""
    f32 = lambda a: None if a is None else np.ascontiguousarray(a, dtype=np.float32)  # noqa: E731
    return (f32(positions), f32(normals), f32(colors), np.ascontiguousarray(triangles, dtype=np.uint32))


# ---------------------------------------------------------------------------
# GL defaults, shared by both sides


def light_defaults(index: int) -> dict:
    white = (1.0, 1.0, 1.0, 1.0)
    black = (0.0, 0.0, 0.0, 1.0)
    return {
        "position": (0.0, 0.0, 1.0, 0.0),
        "ambient": (0.0, 0.0, 0.0, 1.0),
        "diffuse": white if index == 0 else black,
        "specular": white if index == 0 else black,
        "spot_direction": (0.0, 0.0, -1.0),
        "spot_exponent": 0.0,
        "spot_cutoff": 180.0,
        "attenuation": (1.0, 0.0, 0.0),
    }


def light_index(spec: dict, i: int) -> int:
    return spec["lights"][i].get("index", i)


# ---------------------------------------------------------------------------
# The GL side


def _gl_lights(GL, spec: dict, frame: str) -> None:
    for i, light in enumerate(spec.get("lights", ())):
        if light.get("frame", "eye") != frame:
            continue
        gl_light = GL.GL_LIGHT0 + light_index(spec, i)
        for key, name in _LIGHT_PARAMS.items():
            if key in light:
                GL.glLightfv(gl_light, getattr(GL, name), [float(v) for v in light[key]])
        if "spot_exponent" in light:
            GL.glLightf(gl_light, GL.GL_SPOT_EXPONENT, float(light["spot_exponent"]))
        if "spot_cutoff" in light:
            GL.glLightf(gl_light, GL.GL_SPOT_CUTOFF, float(light["spot_cutoff"]))
        if "attenuation" in light:
            c, lin, q = (float(v) for v in light["attenuation"])
            GL.glLightf(gl_light, GL.GL_CONSTANT_ATTENUATION, c)
            GL.glLightf(gl_light, GL.GL_LINEAR_ATTENUATION, lin)
            GL.glLightf(gl_light, GL.GL_QUADRATIC_ATTENUATION, q)
        GL.glEnable(gl_light)


def _gl_material(GL, face, m: dict) -> None:
    for key, name in _MATERIAL_PARAMS.items():
        if key in m:
            GL.glMaterialfv(face, getattr(GL, name), [float(v) for v in m[key]])
    if "shininess" in m:
        GL.glMaterialf(face, GL.GL_SHININESS, float(m["shininess"]))


def lit_mesh(GL, GLU, w, h, spec):
    """The GL calls for one lit draw described by ``spec`` (see the module docstring)."""
    GL.glClearColor(*[float(v) for v in spec.get("clear", (0.0, 0.0, 0.0, 1.0))])
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    kind, *p = spec["projection"]
    p = [float(v) for v in p]
    if kind == "frustum":
        GL.glFrustum(*p)
    elif kind == "perspective":
        GLU.gluPerspective(*p)
    elif kind == "ortho":
        GL.glOrtho(*p)
    else:
        raise ValueError(kind)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    _gl_lights(GL, spec, "eye")
    if spec.get("view") is not None:
        eye, at, up = spec["view"]
        GLU.gluLookAt(*[float(v) for v in (*eye, *at, *up)])
    _gl_lights(GL, spec, "world")
    for op, *a in spec.get("model", ()):
        a = [float(v) for v in a]
        {"translate": GL.glTranslatef, "rotate": GL.glRotatef, "scale": GL.glScalef}[op](*a)
    _gl_lights(GL, spec, "object")

    if "model_ambient" in spec:
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [float(v) for v in spec["model_ambient"]])
    if "local_viewer" in spec:
        GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_TRUE if spec["local_viewer"] else GL.GL_FALSE)
    if "two_side" in spec:
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE if spec["two_side"] else GL.GL_FALSE)
    if spec.get("separate_specular"):
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    for key, face in (("front", GL.GL_FRONT), ("back", GL.GL_BACK), ("both", GL.GL_FRONT_AND_BACK)):
        if key in spec:
            _gl_material(GL, face, spec[key])
    # GL_COLOR_MATERIAL tracks the current colour from when it is enabled; ``color_first``
    # says whether glColor comes before glEnable(GL_COLOR_MATERIAL) or after it.
    color_first = spec.get("color_first", True)
    if "color" in spec and color_first:
        GL.glColor4f(*[float(v) for v in spec["color"]])
    if "normal" in spec:
        GL.glNormal3f(*[float(v) for v in spec["normal"]])
    if spec.get("color_material") is not None:
        face, mode = spec["color_material"]
        GL.glColorMaterial(getattr(GL, _GL_FACE[face]), getattr(GL, _GL_CM_MODE[mode]))
        GL.glEnable(GL.GL_COLOR_MATERIAL)
    if "color" in spec and not color_first:
        GL.glColor4f(*[float(v) for v in spec["color"]])
    normals_mode = spec.get("normals", "as_given")
    if normals_mode == "normalize":
        GL.glEnable(GL.GL_NORMALIZE)
    elif normals_mode == "rescale":
        GL.glEnable(GL.GL_RESCALE_NORMAL)
    GL.glShadeModel(GL.GL_FLAT if spec.get("shade", "smooth") == "flat" else GL.GL_SMOOTH)
    if spec.get("cull"):
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glCullFace({"back": GL.GL_BACK, "front": GL.GL_FRONT}[spec["cull"]])
    if spec.get("front_face", "ccw") == "cw":
        GL.glFrontFace(GL.GL_CW)
    GL.glEnable(GL.GL_LIGHTING)

    positions, normals, colors, tris = spec["mesh"]
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(positions.shape[1], GL.GL_FLOAT, 0, positions)
    if normals is not None:
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
    if colors is not None:
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        GL.glColorPointer(4, GL.GL_FLOAT, 0, colors)
    GL.glDrawElements(GL.GL_TRIANGLES, tris.size, GL.GL_UNSIGNED_INT, tris)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)


# ---------------------------------------------------------------------------
# The raster side: the same description lowered to a DrawState by hand


def matrices(spec: dict):
    """(clip_from_eye, eye_from_world, eye_from_object) as GL builds them, in float64."""
    from raster import transform as T

    kind, *p = spec["projection"]
    proj = {"frustum": T.frustum, "perspective": T.perspective, "ortho": T.ortho}[kind](*p)
    view = np.eye(4) if spec.get("view") is None else T.look_at(*spec["view"])
    model = np.eye(4)
    for op, *a in spec.get("model", ()):
        model = model @ {"translate": T.translate, "rotate": T.rotate, "scale": T.scale}[op](*a)
    return proj, view, view @ model


def eye_lights(spec: dict):
    """The spec's lights as raster LightSources in eye space, in GL_LIGHTi order."""
    from raster.state import LightSource

    _, view, modelview = matrices(spec)
    frames = {"eye": np.eye(4), "world": view, "object": modelview}
    out = []
    order = sorted(range(len(spec.get("lights", ()))), key=lambda i: light_index(spec, i))
    for i in order:
        light = spec["lights"][i]
        params = light_defaults(light_index(spec, i))
        params.update({k: v for k, v in light.items() if k in params})
        m = frames[light.get("frame", "eye")]
        params["position"] = tuple(m @ np.asarray(params["position"], dtype=np.float64))
        params["spot_direction"] = tuple(m[:3, :3] @ np.asarray(params["spot_direction"], dtype=np.float64))
        out.append(LightSource(**{k: (tuple(float(x) for x in v) if isinstance(v, (tuple, list)) else v)
                                  for k, v in params.items()}))
    return out


def _material(base, m: dict):
    from dataclasses import replace

    return replace(base, **{k: (tuple(float(x) for x in v) if k != "shininess" else float(v)) for k, v in m.items()})


def draw_state(spec: dict, w: int, h: int, per_pixel: bool = False):
    from raster.state import DrawState, LightingState, MaterialState

    proj, _, modelview = matrices(spec)
    front, back = MaterialState(), MaterialState()
    if "front" in spec:
        front = _material(front, spec["front"])
    if "back" in spec:
        back = _material(back, spec["back"])
    if "both" in spec:
        front, back = _material(front, spec["both"]), _material(back, spec["both"])
    lighting = LightingState(
        lights=eye_lights(spec),
        model_ambient=tuple(spec.get("model_ambient", (0.2, 0.2, 0.2, 1.0))),
        local_viewer=bool(spec.get("local_viewer", False)),
        two_side=bool(spec.get("two_side", False)),
        separate_specular=bool(spec.get("separate_specular", False)),
        front=front,
        back=back,
        color_material=spec.get("color_material"),
        normals=spec.get("normals", "as_given"),
        per_pixel=per_pixel,
    )
    return DrawState(
        eye_from_object=modelview,
        clip_from_eye=proj,
        viewport=(0, 0, w, h),
        depth_test=True,
        depth_func="less",
        cull_face=spec.get("cull"),
        front_face=spec.get("front_face", "ccw"),
        shade_model=spec.get("shade", "smooth"),
        color=tuple(spec.get("color", (1.0, 1.0, 1.0, 1.0))),
        normal=tuple(spec.get("normal", (0.0, 0.0, 1.0))),
        lighting=lighting,
    )


def raster_image(spec: dict, w: int, h: int, per_pixel: bool = False) -> np.ndarray:
    """(h, w, 4) uint8, top-down: the spec drawn through raster.pipeline.draw."""
    from raster import pipeline
    from raster.framebuffer import Framebuffer

    state = draw_state(spec, w, h, per_pixel)
    fb = Framebuffer(w, h)
    fb.clear(color=spec.get("clear", (0.0, 0.0, 0.0, 1.0)), depth=1.0)
    positions, normals, colors, tris = spec["mesh"]
    pipeline.draw(fb, state, np.asarray(positions, dtype=np.float64), np.asarray(tris, dtype=np.int64),
                  colors=None if colors is None else np.asarray(colors, dtype=np.float64),
                  normals=None if normals is None else np.asarray(normals, dtype=np.float64))
    return fb.read_color()
