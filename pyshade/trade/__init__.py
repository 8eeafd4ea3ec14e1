"""The speed-accuracy trade, measured: every setting's frame time and error.

- :mod:`.setting`: one point in knob space (:class:`Setting`) and how it changes a scene;
- :mod:`.grid`: the combined, pruned grid of settings for a scene;
- :mod:`.timing`: interleaved round-robin timing, medians with 95 % intervals;
- :mod:`.metrics`: mean / max / PSNR / share off / interior max / SSIM / FLIP errors;
- :mod:`.measurable`: the scenes its reference cannot draw (gl21, reflections), refused;
- :mod:`.measure`: the exact reference, scoring and timing a grid (:func:`measure_scene`);
- :mod:`.pareto`: the front of time against error, timing noise counted as ties;
- :mod:`.choose`: the deterministic choice by error budget;
- :mod:`.report`: Markdown, CSV and the plot of the fronts.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence

import numpy as np
import numpy.typing as npt

from ..errors import PyshadeError, did_you_mean
from ..render.renderer import Renderer
from ..scene import Scene
from .choose import Choice, choose
from .grid import Levels, grid, levels
from .measurable import require_measurable, unmeasurable_reason
from .measure import (
    Measurement,
    Progress,
    mark_front,
    measure_scene,
    reference,
    reference_image,
    score,
)
from .metrics import METRICS, Errors, Metric, image_errors, require
from .pareto import front
from .report import markdown_table, plot, read_csv, write_csv
from .setting import Setting
from .timing import Interval, Timing, median_interval, time_settings

__all__ = [
    "METRICS", "Choice", "Errors", "Interval", "Levels", "Measurement", "Metric", "Progress",
    "Setting", "Timing", "choose", "choose_setting", "front", "grid", "image_errors",
    "levels", "mark_front", "markdown_table", "measure_scene", "median_interval", "plot",
    "read_csv", "reference", "reference_image", "render_within_error", "require",
    "require_measurable", "run_bench", "score", "time_settings", "unmeasurable_reason", "write_csv",
]


def run_bench(renderer: Renderer, scenes: Sequence[tuple[str, Scene]], *, rounds: int = 8,
              frames: int = 3, full: bool = False, metrics: Collection[Metric] = METRICS,
              front_metric: Metric = "mean", progress: bool = True) -> list[Measurement]:
    """Measure every scene's grid (:func:`grid`), each scene's settings interleaved."""
    plans = [(name, scene, grid(scene, renderer.max_samples, full=full))
             for name, scene in scenes]
    total = sum(len(settings) * (1 + rounds) for _, _, settings in plans)
    bar = Progress(total) if progress else None
    results: list[Measurement] = []
    for name, scene, settings in plans:
        results += measure_scene(renderer, name, scene, settings, rounds=rounds,
                                 frames=frames, metrics=metrics, front_metric=front_metric,
                                 on_step=bar.step if bar else None)
    return results


def choose_setting(renderer: Renderer, scene: Scene, max_error: float, *,
                   metric: Metric = "mean", rounds: int = 3, frames: int = 3,
                   on_step: Callable[[str], None] | None = None) -> Choice:
    """Measure the default grid on ``scene`` and :func:`choose` within ``max_error``.

    Only the mean error and ``metric`` are computed (SSIM and FLIP cost time).
    """
    if not max_error > 0:
        raise PyshadeError(f"max_error must be positive, got {max_error!r}")
    require_measurable(scene)
    if metric not in METRICS:
        raise PyshadeError(f"unknown metric {metric!r}; use one of {', '.join(METRICS)}"
                           f"{did_you_mean(str(metric), METRICS)}")
    if metric in ("ssim", "flip"):
        require(metric)
    measured = measure_scene(renderer, scene.source or "scene", scene,
                             grid(scene, renderer.max_samples), rounds=rounds, frames=frames,
                             metrics=("mean", metric), front_metric=metric, on_step=on_step)
    if not measured:
        raise PyshadeError("no setting of the grid could be rendered for this scene")
    return choose(measured, max_error, metric)


def render_within_error(renderer: Renderer, scene: Scene, max_error: float, *,
                        metric: Metric = "mean", rounds: int = 3, frames: int = 3,
                        on_step: Callable[[str], None] | None = None
                        ) -> tuple[npt.NDArray[np.generic], Choice]:
    """Render with the setting :func:`choose_setting` picks for ``max_error``.

    >>> import pyshade
    >>> scene = pyshade.load_scene("scenes/spot.toml").with_size((32, 24))
    >>> image, choice = pyshade.render_within_error(pyshade.get_renderer(), scene, 0.05,
    ...                                             rounds=1, frames=1)
    >>> choice.measurement.mean_error <= 0.05
    True
    """
    choice = choose_setting(renderer, scene, max_error, metric=metric, rounds=rounds,
                            frames=frames, on_step=on_step)
    setting = choice.measurement.setting
    frame = renderer.render(setting.apply(scene), dtype=setting.dtype, samples=setting.samples)
    return frame.color, choice
