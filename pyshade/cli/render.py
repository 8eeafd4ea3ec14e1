"""``pyshade render``: a TOML scene or a mesh file to an image (or its --outputs, or the
--explain report of its shader variants)."""

from __future__ import annotations

import argparse
import time
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import PyshadeError, RenderError
from .options import BACKEND_HELP, ENCODING_HELP, backend, size, with_encoding

if TYPE_CHECKING:
    from ..render.renderer import Renderer
    from ..scene import Scene
    from .options import Commands


def add_parser(commands: Commands) -> None:
    render = commands.add_parser("render", help="render a TOML scene or a mesh file to a PNG")
    render.set_defaults(run=run)
    render.add_argument("scene", type=Path, help="the scene file (TOML), a mesh file "
                        "(.obj .gltf .glb .ply .stl .off .dae) or a URDF robot, framed and "
                        "lit unless it brings its own camera and lights, written sRGB-encoded "
                        "unless --encoding says otherwise")
    _model_arguments(render)
    render.add_argument("-o", "--output", type=Path, default=None,
                        help="the image to write: .png, or .jpg/.jpeg (JPEG through Pillow, "
                        "no alpha); optional with --explain alone")
    render.add_argument("--size", type=size, help="image size WIDTHxHEIGHT (default: the "
                        "scene camera's size)")
    render.add_argument("--backend", type=backend, default=None, help=BACKEND_HELP)
    render.add_argument("--outputs", default="color",
                        help="comma-separated: color, depth, window_depth, normal, position, "
                        "mask, alpha, uv, albedo; files are named after -o (out.png, "
                        "out.depth.png, out.depth.npy, out.mask.png, out.npz, ...)")
    render.add_argument("--dtype", choices=("uint8", "float16", "float32"), default="uint8",
                        help="render target (default uint8)")
    render.add_argument("--color-bits", type=int, choices=(8, 16), default=8,
                        help="colour PNG bit depth (16 needs --dtype float16/float32)")
    render.add_argument("--samples", type=int, default=0, help="MSAA samples (0, 2, 4, 8)")
    render.add_argument("--encoding", choices=("linear", "srgb"), default=None,
                        help=ENCODING_HELP)
    render.add_argument("--explain", action="store_true",
                        help="print each object's shader variant: features, defines, source "
                        "size, and whether it came from the program cache")
    _quality_arguments(render)
    render.add_argument("--reference", action="store_true",
                        help="render with the NumPy twin (reference rasteriser, float64) "
                        "instead of the GPU")


def _model_arguments(render: argparse.ArgumentParser) -> None:
    """Options of `pyshade render MODEL` (pyshade.cli.model_file)."""
    render.add_argument("--azimuth", type=float, help="mesh files: camera angle about +y, "
                        "degrees from +z toward +x (0: in front, 90: from +x; default 30, "
                        "or the file's camera)")
    render.add_argument("--elevation", type=float, help="mesh files: camera angle above "
                        "the xz plane, degrees (90: from straight above; default 20)")
    render.add_argument("--shading", choices=("flat", "gouraud", "phong", "wireframe"),
                        help="shading model: of the mesh file's objects (default phong), or "
                        "of every object of a TOML scene (default: each object's own)")
    render.add_argument("--crease-angle", type=float, help="mesh files without normals: "
                        "edges sharper than this stay sharp (degrees, default 30; a TOML "
                        "scene sets crease_angle in its [[objects]] tables)")
    render.add_argument("--joint", action="append", default=[], metavar="NAME=VALUE",
                        help="URDF robots: a joint's position (radians, or metres for "
                        "prismatic joints); repeat for more; the others stay at zero")
    render.add_argument("--package-path", action="append", default=[], type=Path,
                        metavar="DIR", help="URDF robots: a folder holding the packages "
                        "package:// names refer to; repeat for more")


def _quality_arguments(render: argparse.ArgumentParser) -> None:
    """Options of `pyshade render --max-error` (pyshade.trade)."""
    render.add_argument("--max-error", type=float, metavar="E",
                        help="measure the default grid of settings on this scene and render "
                        "with the fastest Pareto-front setting whose error (--metric, against "
                        "the exact surface) is at most E; where timing intervals overlap the "
                        "more accurate wins")
    render.add_argument("--metric", choices=("mean", "max", "interior_max", "ssim", "flip",
                                             "share"), default="mean",
                        help="error measure for --max-error (default: mean absolute error; "
                        "ssim's error is 1 - SSIM)")


def _scene(args: argparse.Namespace) -> Any:
    """The scene of ``args.scene``: a TOML scene file, or a mesh file framed and lit unless
    it has a camera and lights; with --encoding applied."""
    from ..scene import load_scene
    from ..scene.files import is_model_file

    if is_model_file(args.scene):
        from .model_file import model_scene
        scene = model_scene(args)
    else:
        _refuse_model_options(args)
        scene = load_scene(args.scene)
        if args.shading is not None:
            scene = replace(scene, objects=tuple(replace(obj, shading=args.shading)
                                                 for obj in scene.objects))
    return with_encoding(scene, args.encoding)


# The mesh-file options a TOML scene has no use for, and where the scene says the same.
_MODEL_ONLY = {"azimuth": ("--azimuth", "its [camera] eye"),
               "elevation": ("--elevation", "its [camera] eye"),
               "crease_angle": ("--crease-angle", "crease_angle in its [[objects]] tables")}


def _refuse_model_options(args: argparse.Namespace) -> None:
    """A TOML scene given a mesh file's option is an error naming it, not ignored."""
    for name, (flag, instead) in _MODEL_ONLY.items():
        if getattr(args, name) is not None:
            raise PyshadeError(f"{flag} applies to mesh files only; {args.scene} is a TOML "
                               f"scene, which sets {instead}")


def _explain(renderer: Renderer, scene: Scene, args: argparse.Namespace,
             outputs: tuple[str, ...]) -> None:
    """Print each draw's variant, then the frame plan this command draws: its target and
    programs, and its passes in the order they run, readback included."""
    for report in renderer.explain(scene):
        print("\n".join(report.lines()))
    size, prepared = renderer.check(scene, args.size, args.dtype, args.samples, False)
    plan = renderer.frame_plan(prepared, size=size, dtype=args.dtype, samples=args.samples,
                               outputs=outputs)
    print(plan.target_line())
    print("frame plan:")
    for line in plan.describe():
        print(f"  {line}")


def run(args: argparse.Namespace) -> int:
    from ..render.renderer import get_renderer, image_format, save_png

    started = time.perf_counter()
    if args.output is None and not args.explain:
        raise RenderError("render needs -o/--output (the image to write), unless it is "
                           "asked only to --explain the shader variants")
    if args.output is not None:
        image_format(args.output)  # an unknown suffix stops before anything is rendered
    scene = _scene(args)
    image: Any
    if args.reference:
        from ..reference.image import render_reference

        image = render_reference(scene.with_size(args.size) if args.size else scene).color
        how = "NumPy reference"
    else:
        renderer = get_renderer(args.backend)
        outputs = tuple(name.strip() for name in args.outputs.split(",") if name.strip())
        _check_samples(outputs, args.samples)
        if args.explain:
            _explain(renderer, scene, args, outputs)
            if args.output is None:
                return 0
        if args.size:
            scene = scene.with_size(args.size)
        if args.max_error is not None:
            image = _within_error(args, renderer, scene)
        elif outputs != ("color",) or args.color_bits != 8 or len(scene.views()) > 1:
            return _render_outputs(args, renderer, scene, outputs, started)
        else:
            image = renderer.render(scene, dtype=args.dtype, samples=args.samples).color
        how = renderer.backend
    path = save_png(image, args.output, encoding=scene.output_encoding)
    height, width = image.shape[:2]
    elapsed = time.perf_counter() - started
    print(f"wrote {path} ({width}x{height}, {how}, {elapsed:.2f} s)")
    return 0


# What --samples N combines with: colour, and alpha (coverage, fractional at edges).
_RESOLVED = ("color", "alpha")


def _check_samples(outputs: tuple[str, ...], samples: int) -> None:
    """With --samples N, only colour and alpha: the data planes and the depth buffer hold
    one value per sample, which no resolve averages into a true depth, normal or id."""
    per_sample = [name for name in outputs if name not in _RESOLVED]
    if samples and per_sample:
        raise PyshadeError(
            f"--outputs {','.join(per_sample)} cannot be drawn with --samples {samples}: MSAA "
            "keeps them per sample and a resolve would average ids, depths and normals; "
            f"give them --samples 0, and --samples {samples} only to --outputs color,alpha")


def _within_error(args: argparse.Namespace, renderer: Any, scene: Any) -> Any:
    """The image of the fastest setting within --max-error (its choice printed), measured
    with a progress bar."""
    from ..trade import Progress, grid, render_within_error, require_measurable

    require_measurable(scene, "--max-error")  # before the progress bar starts
    bar = Progress(len(grid(scene, renderer.max_samples)) * 4, title="measuring: ")
    image, choice = render_within_error(renderer, scene, args.max_error,
                                        metric=args.metric, on_step=bar.step)
    print(choice.summary())
    return image


def _render_outputs(args: argparse.Namespace, renderer: Any, scene: Any,
                    outputs: tuple[str, ...], started: float) -> int:
    from ..render.views import save_views

    cameras = scene.views()
    names = [camera.name for camera in cameras]
    if len(set(names)) < len(names):
        raise PyshadeError(f"two cameras share a name ({', '.join(names)}); give each its own "
                          "name, as the files are named after them")
    stem: Path = args.output.with_suffix("")

    def view_stem(frame: Any, index: int) -> Path:
        return stem if len(cameras) == 1 else stem.with_name(f"{stem.name}.{frame.camera}")

    # Each view's files are written on background threads while the next views render.
    for path in save_views(renderer, scene, view_stem, cameras, outputs=outputs,
                           dtype=args.dtype, samples=args.samples, color_bits=args.color_bits):
        print(f"wrote {path}")
    elapsed = time.perf_counter() - started
    print(f"{len(cameras)} view(s), outputs {', '.join(outputs)}, {renderer.backend}, "
          f"{elapsed:.2f} s")
    return 0
