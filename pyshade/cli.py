"""The ``pyshade`` command line: render, compare, bench, batch, turntable, figure,
devices, view."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from .errors import PyshadeError, RenderError


def _size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT, e.g. 256x256") from None
    if width <= 0 or height <= 0:
        raise argparse.ArgumentTypeError(f"{text!r}: width and height must be positive")
    return width, height


def _backend(text: str) -> str:
    from .context import parse_backend

    try:
        parse_backend(text, "--backend")
    except PyshadeError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return text


def _devices(text: str) -> tuple[int, ...]:
    parts = [part.strip() for part in text.split(",")]
    if not parts or not all(part.isdigit() for part in parts):
        raise argparse.ArgumentTypeError(f"{text!r} is not a list of EGL device indices, "
                                         "e.g. 0,1 (list them with `pyshade devices`)")
    return tuple(int(part) for part in parts)


_BACKEND_HELP = ("headless GL backend: egl, egl:N (EGL device N, see `pyshade devices`), "
                 "osmesa or auto (default: PYSHADE_BACKEND, else auto: EGL then OSMesa)")
_ENCODING_HELP = ("8/16-bit colour encoding: linear (round(clamp(I) * 255)) or srgb "
                  "(IEC 61966-2-1); default: the scene's render.output_encoding, else linear")


def _with_encoding(scene: Any, encoding: str | None) -> Any:
    from dataclasses import replace

    return scene if encoding is None else replace(scene, output_encoding=encoding)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="pyshade", description=__doc__)
    from . import __version__

    parser.add_argument("--version", action="version", version=f"pyshade {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    render = commands.add_parser("render", help="render a TOML scene or a mesh file to a PNG")
    render.add_argument("scene", type=Path, help="the scene file (TOML), or a mesh file "
                        "(.obj .gltf .glb .ply .stl .off), framed and lit unless it brings "
                        "its own camera and lights")
    _model_arguments(render)
    render.add_argument("-o", "--output", type=Path, default=None,
                        help="the image to write: .png, or .jpg/.jpeg (JPEG through Pillow, "
                        "no alpha); optional with --explain alone")
    render.add_argument("--size", type=_size, help="image size WIDTHxHEIGHT (default: the "
                        "scene camera's size)")
    render.add_argument("--backend", type=_backend, default=None, help=_BACKEND_HELP)
    render.add_argument("--outputs", default="color",
                        help="comma-separated: color, depth, window_depth, normal, position, "
                        "mask, alpha; files are named after -o (out.png, out.depth.png, "
                        "out.depth.npy, out.mask.png, out.npz, ...)")
    render.add_argument("--dtype", choices=("uint8", "float16", "float32"), default="uint8",
                        help="render target (default uint8)")
    render.add_argument("--color-bits", type=int, choices=(8, 16), default=8,
                        help="colour PNG bit depth (16 needs --dtype float16/float32)")
    render.add_argument("--samples", type=int, default=0, help="MSAA samples (0, 2, 4, 8)")
    render.add_argument("--encoding", choices=("linear", "srgb"), default=None,
                        help=_ENCODING_HELP)
    render.add_argument("--explain", action="store_true",
                        help="print each object's shader variant: features, defines, source "
                        "size, and whether it came from the program cache")
    render.add_argument("--max-error", type=float, metavar="E",
                        help="measure the default grid of settings on this scene and render "
                        "with the fastest Pareto-front setting whose error (--metric, against "
                        "the exact surface) is at most E; where timing intervals overlap the "
                        "more accurate wins")
    render.add_argument("--metric", choices=("mean", "max", "interior_max", "ssim", "flip",
                                             "share"), default="mean",
                        help="error measure for --max-error (default: mean absolute error; "
                        "ssim's error is 1 - SSIM)")
    render.add_argument("--reference", action="store_true",
                        help="render with the NumPy twin (reference rasteriser, float64) "
                        "instead of the GPU")

    compare = commands.add_parser(
        "compare", help="compare two PNGs; exit 1 and write a diff heat-map if they differ")
    compare.add_argument("actual", type=Path)
    compare.add_argument("expected", type=Path)
    compare.add_argument("--threshold", type=float, default=1.0,
                         help="largest allowed per-channel difference in 8-bit levels "
                         "(default 1)")
    compare.add_argument("--position-tolerance", type=int, default=0, metavar="PIXELS",
                         help="forgive a differing pixel if the other image has a match this "
                         "many pixels away (edges, lines; default 0)")
    compare.add_argument("--heatmap", type=Path, help="where to write the diff heat-map "
                         "(default: ACTUAL-diff.png when they differ)")

    bench = commands.add_parser(
        "bench", help="measure the combined grid of quality knobs: time, error, Pareto front")
    bench.add_argument("scenes", type=Path, nargs="*",
                       help="scene files (default: every scene in ./scenes)")
    bench.add_argument("--size", type=_size, default=(256, 256))
    bench.add_argument("--rounds", type=int, default=8,
                       help="round-robin rounds over all settings (default 8)")
    bench.add_argument("--frames", type=int, default=3,
                       help="timed frames per setting per round (default 3)")
    bench.add_argument("--grid", choices=("default", "full"), default="default",
                       help="the knob levels: default, or full (every tessellation, MSAA "
                       "level, render target, shadow-map size and kernel)")
    bench.add_argument("--metrics", default="mean,max,interior_max,ssim,flip",
                       help="comma-separated error measures beyond mean/max/PSNR/share "
                       "(ssim and flip cost time: FLIP ~1-2 s an image at 256x256)")
    bench.add_argument("--front-metric", choices=("mean", "max", "interior_max", "ssim",
                                                  "flip", "share"), default="mean",
                       help="the error the Pareto front and the plot use (default mean)")
    bench.add_argument("--csv", type=Path, help="write the measurements as CSV")
    bench.add_argument("--markdown", type=Path, help="write the report as Markdown")
    bench.add_argument("--plot", type=Path, help="write the fronts' plot (matplotlib)")
    bench.add_argument("--from-csv", type=Path, metavar="CSV",
                       help="report (table, CSV, plot) from a CSV written by --csv, "
                       "measuring nothing; the front is marked afresh for --front-metric")
    bench.add_argument("--note", default="", help="a line for the report's header (the "
                       "machine's load, ...)")
    bench.add_argument("--backend", type=_backend, default=None, help=_BACKEND_HELP)

    batch = commands.add_parser("batch", help="render a job manifest (TOML or JSONL)")
    batch.add_argument("manifest", type=Path)
    batch.add_argument("--workers", type=int, default=None,
                       help="worker processes, each with its own GL context (default 1, or "
                       "one per device of --devices)")
    batch.add_argument("--dask", action="store_true",
                       help="run on a local Dask cluster of --workers processes")
    batch.add_argument("--scheduler", metavar="ADDRESS",
                       help="run on the Dask cluster at ADDRESS (tcp://host:8786)")
    batch.add_argument("--retries", type=int, default=2,
                       help="times a failing job is retried before it is reported (default "
                       "2); bad input (a missing or malformed scene) fails at once")
    batch.add_argument("--backend", type=_backend, default=None,
                       help="every worker's backend: " + _BACKEND_HELP.split(": ", 1)[1])
    batch.add_argument("--devices", type=_devices, metavar="N,M,...",
                       help="spread the workers over these EGL devices, round robin: worker "
                       "k renders on the (k mod count)-th (e.g. 0,1)")

    commands.add_parser("devices", help="list the EGL devices and OSMesa, with each one's "
                        "GL vendor and renderer")

    spin = commands.add_parser("turntable", help="render a camera orbit to numbered PNGs")
    spin.add_argument("scene", type=Path)
    spin.add_argument("-o", "--output", type=Path, required=True, help="folder for the PNGs")
    spin.add_argument("--frames", type=int, default=120)
    spin.add_argument("--turns", type=float, default=1.0)
    spin.add_argument("--size", type=_size, default=None)
    spin.add_argument("--backend", type=_backend, default=None, help=_BACKEND_HELP)
    spin.add_argument("--encoding", choices=("linear", "srgb"), default=None,
                      help=_ENCODING_HELP)

    _add_view_parser(commands)

    info = commands.add_parser("info", help="print what pyshade reads from a mesh file")
    info.add_argument("model", type=Path)
    info.add_argument("--crease-angle", type=float, default=30.0)

    figure = commands.add_parser("figure", help="render the README's figures")
    figure.add_argument("name", choices=("shading-comparison", "twin-heatmaps"))
    figure.add_argument("-o", "--output", type=Path, required=True)
    figure.add_argument("--scene", type=Path, default=None,
                        help="scene to draw (default: scenes/seed_comparison.toml)")
    figure.add_argument("--size", type=_size, default=(200, 160), help="size of one tile")
    figure.add_argument("--backend", type=_backend, default=None, help=_BACKEND_HELP)
    return parser


def _add_view_parser(commands: Any) -> None:
    view = commands.add_parser("view", help="open a scene or mesh file in a window (glfw)")
    view.add_argument("scene", type=Path, help="a scene file (.toml) or a mesh file (.obj "
                      ".glb .gltf .ply .stl .off)")
    view.add_argument("--size", type=_size, help="window size WIDTHxHEIGHT (default: the "
                      "scene camera's size, scaled up below 512 pixels)")
    view.add_argument("--samples", type=int, default=0, help="MSAA samples (0, 2, 4, 8)")
    view.add_argument("--watch", action="store_true", help="reload the scene file and the "
                      "GLSL files when they change")
    view.add_argument("--shaders", type=Path, help="compile from this GLSL folder (a copy of "
                      "pyshade's shaders/) instead of pyshade's own")
    view.add_argument("--screenshot", type=Path, metavar="FILE", help="draw one frame in the "
                      "window, write it to FILE and exit")


def _model_arguments(render: argparse.ArgumentParser) -> None:
    """Options of `pyshade render MODEL` (pyshade.assets.command)."""
    render.add_argument("--azimuth", type=float, help="mesh files: camera angle about +y "
                        "from +z, degrees (default 30, or the file's camera)")
    render.add_argument("--elevation", type=float, help="mesh files: camera angle above "
                        "the horizon, degrees (default 20)")
    render.add_argument("--shading", choices=("flat", "gouraud", "phong", "wireframe"),
                        default="phong", help="mesh files: shading model (default phong)")
    render.add_argument("--crease-angle", type=float, default=30.0, help="mesh files "
                        "without normals: edges sharper than this stay sharp (degrees)")


def _render(args: argparse.Namespace) -> int:
    from .meshes import MESH_SUFFIXES
    from .render import get_renderer, image_format, save_png
    from .scene import load_scene

    started = time.perf_counter()
    if args.output is None and not args.explain:
        raise RenderError("render needs -o/--output (the image to write), unless it is "
                           "asked only to --explain the shader variants")
    if args.output is not None:
        image_format(args.output)  # an unknown suffix stops before anything is rendered
    if args.scene.suffix.lower() in MESH_SUFFIXES:
        from .assets.command import model_scene
        scene = model_scene(args)  # framed and lit unless the file has a camera and lights
    else:
        scene = load_scene(args.scene)
    scene = _with_encoding(scene, args.encoding)
    image: Any
    if args.reference:
        from .reference.image import render_reference

        image = render_reference(scene.with_size(args.size) if args.size else scene).color
        how = "NumPy reference"
    else:
        renderer = get_renderer(args.backend)
        if args.explain:
            for report in renderer.explain(scene):
                print("\n".join(report.lines()))
            if args.output is None:
                return 0
        if args.size:
            scene = scene.with_size(args.size)
        outputs = tuple(name.strip() for name in args.outputs.split(",") if name.strip())
        if args.max_error is not None:
            from .trade import Progress, grid, render_within_error

            bar = Progress(len(grid(scene, renderer.max_samples)) * 4,
                           title="measuring: ")
            image, choice = render_within_error(renderer, scene, args.max_error,
                                                metric=args.metric, on_step=bar.step)
            print(choice.summary())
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


def _render_outputs(args: argparse.Namespace, renderer: Any, scene: Any,
                    outputs: tuple[str, ...], started: float) -> int:
    from .views import save_views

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


def _read_png(path: Path) -> Any:
    import numpy as np
    from PIL import Image, UnidentifiedImageError

    from .errors import PyshadeError

    try:
        with Image.open(path) as image:
            return np.asarray(image.convert("RGBA"))
    except (OSError, UnidentifiedImageError) as exc:
        raise PyshadeError(f"{path}: cannot be read as an image ({exc})") from None


def _compare(args: argparse.Namespace) -> int:
    import numpy as np

    from .compare import compare_images, diff_heatmap, neighbourhood_mismatches
    from .errors import PyshadeError
    from .render import save_png

    actual, expected = _read_png(args.actual), _read_png(args.expected)
    if actual.shape != expected.shape:
        raise PyshadeError(f"{args.actual} is {actual.shape[1]}x{actual.shape[0]} but "
                           f"{args.expected} is {expected.shape[1]}x{expected.shape[0]}; "
                           "compare images of one size")
    result = compare_images(actual, expected, args.threshold, channels=4)
    if args.position_tolerance > 0:
        forgiven = ~neighbourhood_mismatches(actual, expected, args.threshold,
                                             args.position_tolerance)
        result = compare_images(actual, expected, args.threshold, channels=4,
                                mask=~(forgiven & result.mismatched))
    print(result.summary())
    if result.ok:
        return 0
    heatmap = args.heatmap or args.actual.with_name(f"{args.actual.stem}-diff.png")
    save_png(diff_heatmap(result), heatmap, encoding=None)  # false colour, not light
    print(f"wrote {heatmap}")
    if not np.isfinite(result.max_difference):
        return 2
    return 1


def _machine(renderer: Any) -> str:
    """The CPU (model, cores) and the GL driver, for the report's header."""
    import os

    model = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    info = renderer.ctx.info
    return (f"{model}, {os.cpu_count()} cores; {info['GL_RENDERER']}, "
            f"{info['GL_VERSION']}, {renderer.backend}")


def _bench_scenes(args: argparse.Namespace) -> list[tuple[str, Any]]:
    from .errors import PyshadeError
    from .scene import load_scene

    paths = args.scenes or sorted(Path("scenes").glob("*.toml"))
    if not paths:
        raise PyshadeError("no scenes given and no ./scenes folder; pass scene files")
    scenes = []
    for path in paths:
        scene = load_scene(path)
        if scene.lighting == "gl21":
            print(f"skipped {path}: lighting = gl21 reproduces fixed-function GL, held to "
                  "Mesa's own by tests/test_batch_and_peers.py")
            continue
        if any(o.material.reflectivity > 0 for o in scene.objects):
            # The exact ray-cast reference has no environment map, and reflections need Phong.
            print(f"skipped {path}: reflections are checked by tests/test_reflections.py "
                  "and tests/test_mirror.py")
            continue
        scenes.append((Path(path).stem, scene.with_size(args.size)))
    return scenes


def _bench(args: argparse.Namespace) -> int:
    from . import trade
    from .errors import PyshadeError
    from .render import get_renderer

    metrics = tuple(m.strip() for m in args.metrics.split(",") if m.strip())
    unknown = [m for m in metrics if m not in trade.METRICS]
    if unknown:
        raise PyshadeError(f"--metrics: unknown {unknown[0]!r}; use "
                           + ", ".join(trade.METRICS))
    if args.rounds < 1 or args.frames < 1:
        raise PyshadeError("--rounds and --frames must be at least 1")
    if args.from_csv:
        # The measurements as recorded; the front is derived, so it is marked afresh.
        results = trade.mark_front(trade.read_csv(args.from_csv), args.front_metric)
        header = f"reported from {args.from_csv}"
    else:
        for metric in metrics:
            if metric in ("ssim", "flip"):
                trade.require(metric)  # type: ignore[arg-type]
        scenes = _bench_scenes(args)
        renderer = get_renderer(args.backend)
        full = args.grid == "full"
        sizes = [len(trade.grid(scene, renderer.max_samples, full=full)) for _, scene in scenes]
        counts = ", ".join(f"{name} {n}" for (name, _), n in zip(scenes, sizes, strict=True))
        print(f"settings per scene ({args.grid} grid): {counts}")
        started = time.perf_counter()
        results = trade.run_bench(renderer, scenes, rounds=args.rounds, frames=args.frames,
                                  full=full, metrics=metrics,  # type: ignore[arg-type]
                                  front_metric=args.front_metric)
        header = (f"{_machine(renderer)}; {args.size[0]}x{args.size[1]}, {args.grid} grid, "
                  f"{args.rounds} rounds x {args.frames} frames per setting, measured in "
                  f"{time.perf_counter() - started:.0f} s")
    if args.note:
        header += f"; {args.note}"
    table = trade.markdown_table(results)
    print(f"{header}\n\n{table}")
    if args.markdown:
        args.markdown.write_text(_report(header, results, args.front_metric))
        print(f"wrote {args.markdown}")
    if args.csv:
        trade.write_csv(results, args.csv)
        print(f"wrote {args.csv}")
    if args.plot:
        trade.plot(results, args.plot, args.front_metric)
        print(f"wrote {args.plot}")
    return 0


def _report(header: str, results: Any, metric: str) -> str:
    """The Markdown report: per scene its Pareto front, then every setting."""
    from . import trade

    parts = ["<!-- written by pyshade bench --markdown; do not edit by hand -->",
             "# pyshade bench: every setting", "", f"*{header}.*", "",
             f"★ marks the Pareto front for the {metric} error (timing overlaps are ties). "
             "Times are medians with their 95 % interval, in ms.", ""]
    for name in dict.fromkeys(r.scene for r in results):
        rows = [r for r in results if r.scene == name]
        best = sorted((r for r in rows if r.pareto), key=lambda r: r.frame_ms)
        parts += [f"## {name}: the front ({len(best)} of {len(rows)} settings)", "",
                  trade.markdown_table(best), ""]
    parts += ["## Every setting", "", trade.markdown_table(results), ""]
    return "\n".join(parts)


def _batch(args: argparse.Namespace) -> int:
    from .errors import PyshadeError
    from .jobs import load_manifest, run_batch

    workers = args.workers if args.workers is not None else len(args.devices or (0,))
    if workers < 1 or args.retries < 0:
        raise PyshadeError("--workers must be at least 1 and --retries at least 0")
    jobs = load_manifest(args.manifest)
    summary = run_batch(jobs, workers=workers, dask=args.dask, scheduler=args.scheduler,
                        retries=args.retries, backend=args.backend, devices=args.devices)
    print("\n".join(summary.lines()))
    return 1 if summary.failures else 0


def _devices_command(args: argparse.Namespace) -> int:
    from .devices import list_devices

    found, problem = list_devices()
    egl = [d for d in found if d.index is not None]
    print("index  backend  kind       GL_VENDOR | GL_RENDERER | GL_VERSION")
    for device in found:
        print(device.line())
    if problem:
        print(f"EGL devices cannot be listed: {problem}")
    usable = [d for d in found if d.error is None]
    print(f"{len(egl)} EGL device(s); choose one with --backend egl:N, PYSHADE_BACKEND=egl:N "
          "or backend=\"egl:N\"; spread `pyshade batch` workers with --devices 0,1,...")
    if not usable:
        raise PyshadeError("no backend can create an OpenGL context here; see the reasons "
                           "above")
    return 0


def _turntable(args: argparse.Namespace) -> int:
    from .batch import render_batch, turntable
    from .errors import PyshadeError
    from .render import get_renderer
    from .scene import load_scene

    if args.frames < 1:
        raise PyshadeError(f"--frames must be at least 1, got {args.frames}")
    scene = _with_encoding(load_scene(args.scene), args.encoding)
    if args.size:
        scene = scene.with_size(args.size)
    result = render_batch(get_renderer(args.backend), turntable(scene, args.frames, args.turns),
                          args.output, total=args.frames)
    print(f"wrote {result.frames} PNGs to {args.output}: {result.summary()}")
    return 0


def _figure(args: argparse.Namespace) -> int:
    from . import figures
    from .render import get_renderer, save_png
    from .scene import load_scene

    scene_path = args.scene or Path(__file__).resolve().parent.parent / "scenes" / \
        "seed_comparison.toml"
    scene = load_scene(scene_path)
    renderer = get_renderer(args.backend)
    make = figures.shading_comparison if args.name == "shading-comparison" \
        else figures.twin_heatmaps
    path = save_png(make(renderer, scene, args.size), args.output)
    print(f"wrote {path}")
    return 0


def _view(args: argparse.Namespace) -> int:
    try:
        from .view.window import Viewer
    except ImportError as exc:  # glfw is an optional dependency
        raise PyshadeError(f"pyshade view needs glfw ({exc}); install it with "
                           "`pip install 'pyshade[viewer]'`") from None
    viewer = Viewer(args.scene, size=args.size, samples=args.samples, watch=args.watch,
                    shader_root=args.shaders)
    try:
        viewer.run(args.screenshot)
    finally:
        viewer.close()
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "render":
            return _render(args)
        if args.command == "info":
            from .assets.command import info
            return info(args)
        if args.command == "compare":
            return _compare(args)
        if args.command == "figure":
            return _figure(args)
        if args.command == "bench":
            return _bench(args)
        if args.command == "turntable":
            return _turntable(args)
        if args.command == "batch":
            return _batch(args)
        if args.command == "devices":
            return _devices_command(args)
        if args.command == "view":
            return _view(args)
    except PyshadeError as exc:
        print(f"pyshade: error: {exc}", file=sys.stderr)
        return 2
    return 1


if __name__ == "__main__":
    sys.exit(main())
