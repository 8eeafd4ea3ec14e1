"""``pyshade.bench``: the speed-accuracy measurements, kept importable under this name.

The work lives in :mod:`pyshade.trade` (setting, grid, timing, metrics, measure, pareto,
choose, report); this module re-exports its public names for existing callers.
"""

from __future__ import annotations

from .trade import (
    METRICS,
    Choice,
    Errors,
    Interval,
    Measurement,
    Metric,
    Progress,
    Setting,
    Timing,
    choose,
    choose_setting,
    front,
    grid,
    image_errors,
    levels,
    markdown_table,
    measure_scene,
    plot,
    read_csv,
    reference,
    reference_image,
    render_within_error,
    run_bench,
    score,
    write_csv,
)

__all__ = [
    "METRICS", "Choice", "Errors", "Interval", "Measurement", "Metric", "Progress", "Setting",
    "Timing", "choose", "choose_setting", "front", "grid", "image_errors", "levels",
    "markdown_table", "measure_scene", "plot", "read_csv", "reference", "reference_image",
    "render_within_error", "run_bench", "score", "write_csv",
]
