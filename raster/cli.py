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


def _animation_arguments(parser: argparse.ArgumentParser) -> None:
    group = parser.add_argument_group("animation", "with --turntable N, -o names a .gif or .mp4 (.mov, .mkv)")
    group.add_argument("--turntable", type=int, metavar="N", default=None,
                       help="render N frames circling the scene about its up axis instead of one picture")
    group.add_argument("--fps", type=float, default=30.0)
    group.add_argument("--elevation", type=float, default=20.0, help="degrees above the horizon (default 20)")
    group.add_argument("--up", choices=["x", "y", "z"], default="y", help="the scene's up axis (default y)")
    group.add_argument("--quiet", action="store_true", help="no progress bar")
    group.add_argument("--scheduler", metavar="ADDRESS", default=None,
                       help="render the frames on the Dask cluster whose scheduler is at ADDRESS (raster[dask])")


def _client(address: str):
    try:
        from distributed import Client
    except ModuleNotFoundError:
        raise ModuleNotFoundError("--scheduler needs Dask: pip install 'raster[dask]'") from None
    return Client(address, timeout=10)


def _turntable(args, scene, w: int, h: int, options: dict, t0: float) -> int:
    from raster.animate import animate, turntable

    if args.turntable < 1:
        print(f"raster: --turntable must be a positive number of frames, got {args.turntable}", file=sys.stderr)
        return 2
    up = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}[args.up]
    client = None
    try:
        client = _client(args.scheduler) if args.scheduler else None
        path = turntable(scene, args.turntable, aspect=w / h, up=up, elevation=args.elevation)
        animate(scene, path, w, h, args.output, fps=args.fps, progress=False if args.quiet else None, client=client,
                **options)
    except (ValueError, ModuleNotFoundError, OSError) as exc:
        print(f"raster: {exc}", file=sys.stderr)
        return 2
    finally:
        if client is not None:
            client.close()
    print(f"wrote {args.output} ({args.turntable} frames, {w}x{h}) in {time.perf_counter() - t0:.2f} s")
    return 0


def _output_options(parser) -> None:
    parser.add_argument("--outputs", metavar="DIR", default=None,
                        help="also write window and linear depth, normals and mesh and triangle ids to DIR "
                             "(NPY, 16-bit PNG and outputs.json; docs/outputs.md)")
    parser.add_argument("--outputs-preview", metavar="PNG", default=None,
                        help="also write a picture of the colour, normals, triangle ids and linear depth side by side")


def _save_outputs(frame, directory, preview) -> None:
    import raster

    if directory:
        frame.save_outputs(directory)
        print(f"wrote the outputs to {directory}")
    if preview:
        names = ("color", "normal", "triangle_id", "linear_depth")
        raster.frames_grid([raster.preview(frame, n) for n in names], columns=2).save(preview)
        print(f"wrote {preview}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="raster", description="A software rasterizer for the OpenGL fixed-function pipeline.")
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="render the built-in demo scene")
    demo.add_argument("-o", "--output", default="demo.png")
    demo.add_argument("--size", type=_size, default=(960, 640))
    demo.add_argument("--shading", choices=["smooth", "flat", "phong"], default="phong")
    rend = sub.add_parser("render", help="render a model file (OBJ with MTL, PLY, STL, glTF/GLB: anything trimesh "
                                         "loads) with its own camera, or one that frames it")
    rend.add_argument("model")
    rend.add_argument("-o", "--output", default="render.png")
    rend.add_argument("--size", type=_size, default=(1024, 768))
    rend.add_argument("--cull", choices=["back", "front"], default=None)
    rend.add_argument("--shading", choices=["smooth", "flat", "phong"], default="smooth")
    for command in (demo, rend):
        _animation_arguments(command)
        _output_options(command)
    args = parser.parse_args(argv)

    import raster

    w, h = args.size
    t0 = time.perf_counter()
    if args.command == "demo":
        from raster.demo import demo_camera, demo_scene

        scene, camera = demo_scene(), demo_camera(w / h)
    else:
        try:
            scene = raster.load(args.model)  # its camera and lights, or a framing camera and default lights
        except (ValueError, TypeError) as exc:
            print(f"raster: cannot load {args.model}: {exc}", file=sys.stderr)
            return 2
        camera = scene.camera(w / h)
    options = dict(cull=getattr(args, "cull", None), shading=args.shading, background=(0.12, 0.12, 0.14, 1.0))
    if args.turntable is not None:
        return _turntable(args, scene, w, h, options, t0)
    frame = raster.render(scene, camera, w, h, **options,
                          outputs=raster.outputs.OUTPUTS if args.outputs or args.outputs_preview else ())
    frame.save(args.output)
    _save_outputs(frame, args.outputs, args.outputs_preview)
    print(f"wrote {args.output} ({w}x{h}) in {time.perf_counter() - t0:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
