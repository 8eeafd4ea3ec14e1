"""The measurements as a Markdown table, a CSV file (and back) and a plot of the fronts."""

from __future__ import annotations

import csv
import math
from collections.abc import Iterable, Sequence
from dataclasses import fields
from pathlib import Path
from typing import Any

from ..errors import PyshadeError
from .measure import Measurement
from .metrics import Errors, Metric
from .setting import Setting
from .timing import Interval, Timing

FRONT_MARK = "★"
SETTING_COLUMNS = [f.name for f in fields(Setting)]
CSV_COLUMNS = ["scene", "setting", *SETTING_COLUMNS, "triangles", "frame_ms", "frame_ms_low",
               "frame_ms_high", "readback_ms", "readback_ms_low", "readback_ms_high", "frames",
               "max_error", "mean_error", "psnr_db", "share_off", "interior_max_error", "ssim",
               "flip_mean", "pareto"]


def _number(value: float, digits: str) -> str:
    return "–" if math.isnan(value) else format(value, digits)


def markdown_table(results: Iterable[Measurement]) -> str:
    """One row per setting; ★ marks the scene's Pareto front; times are medians with
    their 95 % interval."""
    lines = ["| scene | setting | front | triangles | frame ms [95 %] | readback ms [95 %] | "
             "max err | interior max | mean err | PSNR dB | SSIM | FLIP | off > 1/255 |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        e = r.errors
        lines.append(
            f"| {r.scene} | {r.setting.label()} | {FRONT_MARK if r.pareto else ''} | "
            f"{r.triangles} | {r.timing.frame} | {r.timing.readback} | {e.max_error:.3f} | "
            f"{_number(e.interior_max_error, '.3f')} | {e.mean_error:.4f} | "
            f"{e.psnr_db:.1f} | {_number(e.ssim, '.4f')} | {_number(e.flip_mean, '.4f')} | "
            f"{100 * e.share_off:.1f} % |")
    return "\n".join(lines)


def write_csv(results: Iterable[Measurement], path: Path) -> None:
    """CSV_COLUMNS, one row per setting (empty cells: a knob left at the scene's)."""
    with open(path, "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(CSV_COLUMNS)
        for r in results:
            knobs = ["" if v is None else ("x".join(map(str, v)) if isinstance(v, tuple) else v)
                     for v in (getattr(r.setting, name) for name in SETTING_COLUMNS)]
            t, e = r.timing, r.errors
            writer.writerow([
                r.scene, r.setting.label(), *knobs, r.triangles,
                *(f"{v:.4f}" for v in (t.frame.median, t.frame.low, t.frame.high,
                                       t.readback.median, t.readback.low, t.readback.high)),
                t.frames, *(f"{v:.6f}" for v in (e.max_error, e.mean_error)),
                f"{e.psnr_db:.3f}", f"{e.share_off:.6f}",
                *(f"{v:.6f}" for v in (e.interior_max_error, e.ssim, e.flip_mean)),
                "true" if r.pareto else "false"])


def _knob(name: str, text: str) -> Any:
    if text == "":
        return None
    if name == "segments":
        return tuple(int(v) for v in text.split("x"))
    if name in ("samples", "shadow_map_size", "shadow_pcf"):
        return int(text)
    return text


def read_csv(path: Path) -> list[Measurement]:
    """Measurements from a file ``write_csv`` wrote (for re-plotting and recorded tests)."""
    results = []
    with open(path, newline="") as stream:
        for row in csv.DictReader(stream):
            missing = [c for c in CSV_COLUMNS if c not in row]
            if missing:
                raise PyshadeError(f"{path}: not a pyshade bench CSV (no {', '.join(missing)} "
                                   "column); write one with pyshade bench --csv")
            setting = Setting(**{n: _knob(n, row[n]) for n in SETTING_COLUMNS})
            value = {c: float(row[c]) for c in CSV_COLUMNS[len(SETTING_COLUMNS) + 3:-1]}
            timing = Timing(Interval(value["frame_ms"], value["frame_ms_low"],
                                     value["frame_ms_high"]),
                            Interval(value["readback_ms"], value["readback_ms_low"],
                                     value["readback_ms_high"]), int(value["frames"]))
            errors = Errors(value["max_error"], value["mean_error"], value["psnr_db"],
                            value["share_off"], value["interior_max_error"], value["ssim"],
                            value["flip_mean"])
            results.append(Measurement(row["scene"], setting, timing, errors,
                                       int(row["triangles"]), row["pareto"] == "true"))
    return results


def plot(results: Sequence[Measurement], path: Path, metric: Metric = "mean",
         title: str = "") -> None:
    """One panel per scene: every setting faded, the front a line with labelled points
    (needs matplotlib)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise PyshadeError("the plot needs matplotlib: pip install 'pyshade[plot]'") from None
    scenes = list(dict.fromkeys(r.scene for r in results))
    columns = 2 if len(scenes) > 1 else 1
    rows = -(-len(scenes) // columns)
    figure, grid = plt.subplots(rows, columns, figsize=(6.2 * columns, 4.6 * rows), dpi=100,
                                squeeze=False)
    colours = plt.get_cmap("tab10")
    for k, scene in enumerate(scenes):
        axes = grid[k // columns][k % columns]
        mine = [r for r in results if r.scene == scene
                and math.isfinite(r.error(metric)) and r.error(metric) > 0]
        axes.scatter([r.frame_ms for r in mine], [r.error(metric) for r in mine],
                     color="0.6", alpha=0.35, s=14, label="every setting")
        best = sorted((r for r in mine if r.pareto), key=lambda r: r.frame_ms)
        axes.errorbar([r.frame_ms for r in best], [r.error(metric) for r in best],
                      xerr=[[r.frame_ms - r.frame.low for r in best],
                            [r.frame.high - r.frame_ms for r in best]],
                      color=colours(k), marker="o", ms=5, lw=1.6, capsize=2,
                      label="Pareto front (95 % time interval)")
        for r in best:
            axes.annotate(r.setting.short_label(), (r.frame_ms, r.error(metric)), fontsize=7,
                          xytext=(4, 3), textcoords="offset points", color=colours(k))
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_title(scene, fontsize=10)
        axes.set_xlabel("frame time, ms (median)")
        axes.set_ylabel(f"{metric} error vs exact surface")
        axes.grid(True, which="both", alpha=0.25)
        axes.legend(fontsize=7, loc="upper right")
    for k in range(len(scenes), rows * columns):
        grid[k // columns][k % columns].set_visible(False)
    figure.suptitle(title or "pyshade: speed vs accuracy, Pareto front per scene", fontsize=10)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    plt.close(figure)
