"""``pyshade bench``: the grid of quality knobs measured on scenes (time, error, Pareto
front), reported as a table, Markdown, CSV and a plot."""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import PyshadeError
from .options import BACKEND_HELP, backend, size

if TYPE_CHECKING:
    from .options import Commands

_METRICS = ("mean", "max", "interior_max", "ssim", "flip", "share")


def add_parser(commands: Commands) -> None:
    bench = commands.add_parser(
        "bench", help="measure the combined grid of quality knobs: time, error, Pareto front")
    bench.set_defaults(run=run)
    bench.add_argument("scenes", type=Path, nargs="*",
                       help="scene files (default: every scene in ./scenes)")
    bench.add_argument("--size", type=size, default=(256, 256))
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
    bench.add_argument("--front-metric", choices=_METRICS, default="mean",
                       help="the error the Pareto front and the plot use (default mean)")
    bench.add_argument("--csv", type=Path, help="write the measurements as CSV")
    bench.add_argument("--markdown", type=Path, help="write the report as Markdown")
    bench.add_argument("--plot", type=Path, help="write the fronts' plot (matplotlib)")
    bench.add_argument("--from-csv", type=Path, metavar="CSV",
                       help="report (table, CSV, plot) from a CSV written by --csv, "
                       "measuring nothing; the front is marked afresh for --front-metric")
    bench.add_argument("--note", default="", help="a line for the report's header (the "
                       "machine's load, ...)")
    bench.add_argument("--backend", type=backend, default=None, help=BACKEND_HELP)


def run(args: argparse.Namespace) -> int:
    from .. import trade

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
        results, header = _measure(args, metrics)
    if args.note:
        header += f"; {args.note}"
    _write_reports(args, header, results)
    return 0


def _measure(args: argparse.Namespace, metrics: tuple[str, ...]) -> tuple[Any, str]:
    """Every setting of the grid measured on the scenes; (results, the report's header:
    machine, size, grid, rounds and the time it took)."""
    from .. import trade
    from ..render.renderer import get_renderer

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
    return results, header


def _write_reports(args: argparse.Namespace, header: str, results: Any) -> None:
    """The table printed; the Markdown report, CSV and plot written where asked."""
    from .. import trade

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
    """(name, scene at --size) of each scene to measure; those the exact reference cannot
    hold (gl21 lighting, reflections) are skipped with a line saying where they are
    tested."""
    from ..scene import load_scene
    from ..trade.measurable import unmeasurable_reason

    paths = args.scenes or sorted(Path("scenes").glob("*.toml"))
    if not paths:
        raise PyshadeError("no scenes given and no ./scenes folder; pass scene files")
    scenes = []
    for path in paths:
        scene = load_scene(path)
        reason = unmeasurable_reason(scene)
        if reason is not None:
            print(f"skipped {path}: {reason}")
            continue
        scenes.append((Path(path).stem, scene.with_size(args.size)))
    if not scenes:
        raise PyshadeError(f"every scene given was skipped ({len(paths)}), so there is "
                           "nothing to measure; pass a scene without gl21 lighting or "
                           "reflections")
    return scenes


def _report(header: str, results: Any, metric: str) -> str:
    """The Markdown report: per scene its Pareto front, then every setting."""
    from .. import trade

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
