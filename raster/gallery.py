"""The README's gallery: every picture in it, made by this module.

    python -m raster.gallery                  # all of them, into docs/images/
    python -m raster.gallery --out DIR shading models
    python -m raster.gallery --list

Each entry is a function returning one picture (an RGBA8 array, several
frames side by side through ``raster.frames_grid``); ``main`` saves it as
``gallery-NAME.png``.  The scenes are built here from ``raster.shapes``,
``raster.texmap`` and trimesh, so nothing is downloaded.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from . import shapes, texmap, transform
from .animate import turntable
from .display import frames_grid, preview
from .scene import Camera, Light, Material, Mesh, Scene, render
from .texture import Texture

CELL = (256, 192)
LIGHTS = [Light(position=(3.0, 5.0, 4.0, 1.0)), Light(position=(-4.0, 1.0, -2.0, 0.0), diffuse=(0.3, 0.3, 0.4),
                                                    specular=(0.0, 0.0, 0.0))]
BACKGROUND = (0.12, 0.12, 0.14, 1.0)


def _camera(eye, at=(0.0, 0.0, 0.0), fovy=40.0) -> Camera:
    w, h = CELL
    return Camera(transform.look_at(eye, at, (0.0, 1.0, 0.0)), transform.perspective(fovy, w / h, 0.3, 30.0))


def _torus(material: Material) -> Mesh:
    pos, tris, normals = shapes.torus(1.0, 0.4, 24, 12)
    return Mesh(pos, tris, normals=normals, material=material, transform=transform.rotate(35.0, 1.0, 0.0, 0.0))


def shading() -> np.ndarray:
    """A coarse torus flat, Gouraud and Phong shaded: the one lighting model per face, vertex and pixel."""
    gold = Material(diffuse=(0.85, 0.6, 0.2), ambient=(0.3, 0.2, 0.07), specular=(1.0, 1.0, 1.0), shininess=50)
    scene = Scene([_torus(gold)], lights=LIGHTS)
    cam = _camera((0.0, 1.6, 3.4))
    return frames_grid([render(scene, cam, *CELL, shading=s, background=BACKGROUND)
                        for s in ("flat", "smooth", "phong")]).image


def textures() -> np.ndarray:
    """The die on a cube (an atlas), a checkered sphere and a checkered floor to the horizon, trilinear."""
    w, h = CELL
    pos, tris, normals, uvs = texmap.die_cube()
    atlas = Texture(texmap.die_texture(64), min_filter="linear_mipmap_linear", mag_filter="linear")
    die = Mesh(pos, tris, normals=normals, uvs=uvs, texture=atlas,
               transform=transform.rotate(-30.0, 0.0, 1.0, 0.0) @ transform.translate(-0.5, -0.5, -0.5))
    checker = np.kron((np.indices((8, 8)).sum(axis=0) % 2), np.ones((16, 16)))
    rgb = np.where(checker[..., None] > 0, [230, 80, 50, 255], [245, 235, 215, 255]).astype(np.uint8)
    tex = Texture(rgb, min_filter="linear_mipmap_linear", mag_filter="linear")
    pos, tris, normals, uvs = texmap.textured_sphere(1.0, 48, 24)
    sphere = Mesh(pos, tris, normals=normals, uvs=uvs, texture=tex, material=Material(specular=(0.4, 0.4, 0.4),
                                                                                      shininess=30))
    pos, tris, normals, uvs = texmap.textured_plane(40.0, 1)
    floor = Mesh(pos, tris, normals=normals, uvs=uvs * 20.0, texture=tex, transform=transform.rotate(-90.0, 1, 0, 0))
    frames = [render(Scene([die], lights=LIGHTS), _camera((1.3, 1.2, 1.8), fovy=45.0), w, h, background=BACKGROUND),
              render(Scene([sphere], lights=LIGHTS), _camera((0.0, 0.8, 3.0)), w, h, shading="phong",
                     background=BACKGROUND),
              render(Scene([floor], lights=[Light(position=(0, 1, 0.3, 0))]),
                     Camera(transform.look_at((0, 1, 0), (0, 0.6, -4), (0, 1, 0)),
                            transform.perspective(60.0, w / h, 0.1, 100.0)), w, h, background=(0.6, 0.7, 0.85))]
    return frames_grid(frames).image


def _robot_glb(path: Path) -> None:
    """A small GLB through trimesh: a scene graph of boxes, a cylinder and spheres with PBR base colours."""
    import trimesh

    def part(mesh, rgba, matrix):
        mesh.visual = trimesh.visual.TextureVisuals(material=trimesh.visual.material.PBRMaterial(
            baseColorFactor=rgba, metallicFactor=0.1, roughnessFactor=0.5))
        return mesh, matrix

    t = trimesh.transformations.translation_matrix
    parts = [part(trimesh.creation.box((1.0, 1.2, 0.6)), (60, 120, 200, 255), t((0, 0.6, 0))),
             part(trimesh.creation.icosphere(3, 0.38), (230, 230, 235, 255), t((0, 1.6, 0))),
             part(trimesh.creation.cylinder(0.12, 1.0), (200, 60, 50, 255),
                  t((0.7, 0.5, 0)) @ trimesh.transformations.rotation_matrix(0.3, (0, 0, 1))),
             part(trimesh.creation.cylinder(0.12, 1.0), (200, 60, 50, 255),
                  t((-0.7, 0.5, 0)) @ trimesh.transformations.rotation_matrix(-0.3, (0, 0, 1))),
             part(trimesh.creation.box((0.3, 0.9, 0.3)), (50, 50, 60, 255), t((0.28, -0.45, 0))),
             part(trimesh.creation.box((0.3, 0.9, 0.3)), (50, 50, 60, 255), t((-0.28, -0.45, 0)))]
    scene = trimesh.Scene()
    for i, (mesh, matrix) in enumerate(parts):
        scene.add_geometry(mesh, node_name=f"part{i}", geom_name=f"part{i}", transform=matrix)
    scene.export(path)


def models() -> np.ndarray:
    """A GLB written by trimesh and rendered from its path (scene graph, PBR colours), and a PLY with vertex colours."""
    import trimesh

    w, h = CELL
    with tempfile.TemporaryDirectory() as tmp:
        glb = Path(tmp) / "robot.glb"
        _robot_glb(glb)
        bunny = trimesh.creation.icosphere(4, 1.0)
        bunny.vertices *= (1.0, 0.8, 1.0) + 0.08 * np.sin(5.0 * bunny.vertices)
        hue = (bunny.vertices[:, 1] - bunny.vertices[:, 1].min()) / np.ptp(bunny.vertices[:, 1])
        bunny.visual.vertex_colors = np.stack([255 * hue, 90 + 100 * (1 - hue), 255 * (1 - hue),
                                               np.full_like(hue, 255)], -1).astype(np.uint8)
        ply = Path(tmp) / "blob.ply"
        bunny.export(ply)
        frames = [render(str(glb), None, w, h, shading="phong", background=BACKGROUND),
                  render(str(ply), None, w, h, shading="phong", background=BACKGROUND)]
    return frames_grid(frames).image


def outputs() -> np.ndarray:
    """One render's colour, linear depth, eye-space normals and object ids (``render(outputs=...)``)."""
    from .demo import demo_camera, demo_scene

    w, h = CELL
    frame = render(demo_scene(), demo_camera(w / h), w, h, shading="phong",
                   outputs=("linear_depth", "normal", "object_id"))
    return frames_grid([preview(frame, name) for name in ("color", "linear_depth", "normal", "object_id")],
                       columns=2).image


def spin() -> np.ndarray:
    """Six frames of ``raster.turntable`` around the demo scene's torus and cube, as ``raster.animate`` renders them."""
    from .demo import demo_scene

    scene = demo_scene()
    scene.meshes = scene.meshes[1:]  # the torus and the cube, without the floor
    w, h = 160, 120
    cams = turntable(scene, 6, aspect=w / h, elevation=25.0)
    return frames_grid([render(scene, cam, w, h, shading="phong", background=BACKGROUND) for cam in cams],
                       columns=6).image


def lights() -> np.ndarray:
    """GL's lighting model: red, green and blue spot lights, then an attenuated point light, lit per pixel."""
    w, h = CELL
    pos, tris, normals = shapes.plane(16.0, 64)
    floor = Mesh(pos, tris, normals=normals, transform=transform.translate(0, -1, 0) @ transform.rotate(-90.0, 1, 0, 0),
                 material=Material(diffuse=(0.9, 0.9, 0.9), specular=(0.3, 0.3, 0.3), shininess=20))
    pos, tris, normals = shapes.sphere(0.8, 48, 24)
    ball = Mesh(pos, tris, normals=normals, transform=transform.translate(0, -0.2, 0),
                material=Material(diffuse=(0.9, 0.9, 0.9), specular=(1, 1, 1), shininess=80))
    spots = []
    for a, c in zip(np.radians([90.0, 210.0, 330.0]), [(0.9, 0.15, 0.15), (0.15, 0.9, 0.15), (0.25, 0.25, 1.0)]):
        eye = np.array([3.0 * np.cos(a), 4.0, 3.0 * np.sin(a)])
        target = np.array([0.9 * np.cos(a), -1.0, 0.9 * np.sin(a)])
        spots.append(Light(position=(*eye, 1.0), diffuse=c, specular=c, spot_direction=tuple(target - eye),
                           spot_cutoff=14.0, spot_exponent=20.0))
    point = Light(position=(0.0, 0.5, 1.4, 1.0), diffuse=(1.0, 0.85, 0.6), attenuation=(0.3, 0.0, 0.35))
    cam = _camera((0.0, 3.2, 5.6), at=(0, -0.6, 0))
    return frames_grid([render(Scene([floor, ball], lights=spots, ambient=(0.05, 0.05, 0.05)), cam, w, h,
                               shading="phong"),
                        render(Scene([floor, ball], lights=[point], ambient=(0.05, 0.05, 0.05)), cam, w, h,
                               shading="phong")]).image


def antialias() -> np.ndarray:
    """One sample per pixel against 16 (``render(..., samples=16)``, multisampled), enlarged 2x so the edges show."""
    from .demo import demo_camera, demo_scene

    w, h = CELL[0] // 2, CELL[1] // 2
    scene, cam = demo_scene(), demo_camera(w / h)
    frames = [render(scene, cam, w, h, samples=samples) for samples in (1, 16)]
    return frames_grid([np.repeat(np.repeat(f.color, 2, axis=0), 2, axis=1) for f in frames]).image


def _gl_scene(GL, GLU, w, h):
    """A fixed-function GL program: one function that runs on raster.gl and on PyOpenGL alike."""
    GL.glClearColor(0.12, 0.12, 0.14, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, w / h, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.0, 1.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    GL.glPushMatrix()
    GL.glTranslatef(-1.3, 0.0, 0.0)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.0, 0.0); GL.glVertex3f(-1.0, -1.0, 0.0)
    GL.glColor3f(0.0, 1.0, 0.0); GL.glVertex3f(1.0, -1.0, 0.0)
    GL.glColor3f(0.0, 0.0, 1.0); GL.glVertex3f(0.0, 1.0, 0.0)
    GL.glEnd()
    GL.glPopMatrix()
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.35, 0.35, 0.35, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, (0.3, 0.6, 0.9, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 40.0)
    GL.glTranslatef(1.3, 0.0, 0.0)
    GL.glRotatef(30.0, 1.0, 0.0, 0.0)
    GL.glRotatef(40.0, 0.0, 1.0, 0.0)
    faces = [((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
             ((0, 0, -1), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
             ((1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
             ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
             ((0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
             ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]
    GL.glBegin(GL.GL_QUADS)
    for normal, corners in faces:
        GL.glNormal3f(*normal)
        for x, y, z in corners:
            GL.glVertex3f(0.7 * x, 0.7 * y, 0.7 * z)
    GL.glEnd()


def gl() -> np.ndarray:
    """``raster.gl``: a glBegin/glEnd program (Gouraud colours, a lit cube of GL_QUADS) with PyOpenGL's names."""
    from . import gl as GL

    w, h = 2 * CELL[0], CELL[1]
    with GL.Context(w, h) as ctx:
        _gl_scene(GL, GL, w, h)
        return ctx.read_color()


GALLERY = {"shading": shading, "lights": lights, "textures": textures, "models": models, "outputs": outputs,
           "antialias": antialias, "gl": gl, "spin": spin}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m raster.gallery", description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help=f"pictures to make (default all: {', '.join(GALLERY)})")
    parser.add_argument("--out", default="docs/images", help="folder for gallery-NAME.png (default docs/images)")
    parser.add_argument("--list", action="store_true", help="print the names and what each shows")
    args = parser.parse_args(argv)
    if args.list:
        for name, make in GALLERY.items():
            print(f"{name}: {make.__doc__.splitlines()[0]}")
        return 0
    unknown = [n for n in args.names if n not in GALLERY]
    if unknown:
        parser.error(f"no gallery picture named {', '.join(unknown)} (there are {', '.join(GALLERY)})")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    import imageio.v3 as iio

    for name in args.names or GALLERY:
        t0 = time.perf_counter()
        path = out / f"gallery-{name}.png"
        iio.imwrite(path, GALLERY[name](), optimize=True)
        print(f"wrote {path} in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
