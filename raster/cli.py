"""The command line: ``raster demo`` and ``raster render MODEL``."""

from __future__ import annotations

import argparse
import sys
import time


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 1920x1080, got {text!r}") from None
    if w < 1 or h < 1:
        raise argparse.ArgumentTypeError(f"size must be positive, got {text!r}")
    return w, h


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="raster", description="A software rasterizer for the OpenGL fixed-function pipeline.")
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="render the built-in demo scene")
    demo.add_argument("-o", "--output", default="demo.png")
    demo.add_argument("--size", type=_size, default=(960, 640))
    demo.add_argument("--shading", choices=["smooth", "flat", "phong"], default="phong")
    rend = sub.add_parser("render", help="render a mesh file (anything trimesh loads) with an automatic camera")
    rend.add_argument("model")
    rend.add_argument("-o", "--output", default="render.png")
    rend.add_argument("--size", type=_size, default=(1024, 768))
    rend.add_argument("--cull", choices=["back", "front"], default=None)
    rend.add_argument("--shading", choices=["smooth", "flat", "phong"], default="smooth")
    args = parser.parse_args(argv)

    import raster

    w, h = args.size
    t0 = time.perf_counter()
    if args.command == "demo":
        from raster.demo import demo_camera, demo_scene

        scene, camera = demo_scene(), demo_camera(w / h)
    else:
        try:
            scene = raster.Scene(raster.load(args.model))
        except (OSError, ValueError) as exc:
            print(f"raster: cannot load {args.model}: {exc}", file=sys.stderr)
            return 2
        camera = raster.Camera.framing(scene.bounds(), aspect=w / h)
        # A model file brings no lights: a key light over the viewer's shoulder, fixed to the camera.
        scene.lights = [raster.Light(position=(0.6, 0.8, 1.0, 0.0), space="eye"),
                        raster.Light(position=(-1.0, 0.2, 0.3, 0.0), diffuse=(0.3, 0.3, 0.35), specular=(0, 0, 0),
                                     space="eye")]
        scene.lit = True
    frame = raster.render(scene, camera, w, h, cull=getattr(args, "cull", None), shading=args.shading,
                          background=(0.12, 0.12, 0.14, 1.0))
    frame.save(args.output)
    print(f"wrote {args.output} ({w}x{h}) in {time.perf_counter() - t0:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
