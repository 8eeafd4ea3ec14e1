"""Frame and readback times a user can trust: interleaved rounds, medians, 95 % intervals.

Every setting is timed in each of ``rounds`` rounds, round robin (setting 1, 2, ..., n,
then again), so slow drift of the machine (other processes, clock changes, caches) lands
on all settings alike instead of on whichever ran during it. Each round starts a
setting with one untimed draw (its buffers, render target and program come back into
the caches), then times ``frames`` draws (``ctx.finish()`` inside) and their readbacks.
The reported time is the median of all frames; its 95 % interval is a two-stage
bootstrap: resample the rounds, then the frames within each, and take the 2.5 and 97.5
percentiles of the resampled medians (fixed seed: the same frames give the same interval).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..render.renderer import Renderer
from ..scene import Scene
from .setting import Setting

BOOTSTRAP_RESAMPLES = 1000


@dataclass(frozen=True)
class Interval:
    """A median and its 95 % interval, in milliseconds."""

    median: float
    low: float
    high: float

    def contains(self, value: float) -> bool:
        """Whether ``value`` lies in the interval (ends included)."""
        return self.low <= value <= self.high

    def __str__(self) -> str:
        return f"{self.median:.2f} [{self.low:.2f}, {self.high:.2f}]"


@dataclass(frozen=True)
class Timing:
    """A setting's frame (draw + finish) and readback times."""

    frame: Interval
    readback: Interval
    frames: int  # timed frames behind each median


def median_interval(rounds: Sequence[Sequence[float]], *, seed: int = 0,
                    resamples: int = BOOTSTRAP_RESAMPLES) -> Interval:
    """Median of all values and the 2.5-97.5 percentile of two-stage bootstrap medians
    (rounds with replacement, then values within each chosen round with replacement)."""
    groups = [np.asarray(r, np.float64) for r in rounds if len(r)]
    if not groups:
        raise ValueError("no timings to summarise")
    pooled = np.concatenate(groups)
    rng = np.random.default_rng(seed)
    if len({len(g) for g in groups}) == 1:  # rounds of equal length: all resamples at once
        table = np.stack(groups)
        count, size = table.shape
        chosen = rng.integers(count, size=(resamples, count, 1))
        within = rng.integers(size, size=(resamples, count, size))
        medians = np.median(table[chosen, within].reshape(resamples, -1), axis=1)
    else:
        medians = np.empty(resamples)
        for k in range(resamples):
            picked = rng.integers(len(groups), size=len(groups))
            medians[k] = np.median(np.concatenate(
                [groups[i][rng.integers(len(groups[i]), size=len(groups[i]))]
                 for i in picked]))
    low, high = np.percentile(medians, [2.5, 97.5])
    return Interval(float(statistics.median(pooled.tolist())), float(low), float(high))


def time_settings(renderer: Renderer, scene: Scene, settings: Sequence[Setting], *,
                  rounds: int = 5, frames: int = 4,
                  on_step: Callable[[str], None] | None = None) -> list[Timing]:
    """Time every setting on ``scene``, round robin over ``rounds`` rounds of ``frames``.

    Round r starts at setting r (mod n), so no setting always runs first after a
    reference or a plot. ``on_step`` hears each (round, setting) as it is done.
    """
    if rounds < 1 or frames < 1:
        raise ValueError(f"rounds and frames must be at least 1, got {rounds} and {frames}")
    configured = [setting.apply(scene) for setting in settings]
    draws: list[list[list[float]]] = [[] for _ in settings]
    reads: list[list[list[float]]] = [[] for _ in settings]
    # Hold every setting's buffers and targets at once, so round robin does not evict them.
    caches = renderer.max_meshes, renderer.max_targets
    renderer.max_meshes = max(renderer.max_meshes, 4 * len(settings) * len(scene.objects))
    renderer.max_targets = max(renderer.max_targets, 2 * len(settings))
    try:
        for r in range(rounds):
            for k in range(len(settings)):
                i = (k + r) % len(settings)
                setting, applied = settings[i], configured[i]
                kwargs = {"dtype": setting.dtype, "samples": setting.samples}
                renderer.draw(applied, **kwargs)  # type: ignore[arg-type]  # back in caches
                round_draws, round_reads = [], []
                for _ in range(frames):
                    started = time.perf_counter()
                    renderer.draw(applied, **kwargs)  # type: ignore[arg-type]
                    round_draws.append(1000 * (time.perf_counter() - started))
                    started = time.perf_counter()
                    renderer.read_back(size=applied.camera.size, **kwargs)  # type: ignore[arg-type]
                    round_reads.append(1000 * (time.perf_counter() - started))
                draws[i].append(round_draws)
                reads[i].append(round_reads)
                if on_step:
                    on_step(f"round {r + 1}/{rounds}: {setting.label()}")
    finally:
        renderer.max_meshes, renderer.max_targets = caches
    return [Timing(median_interval(d), median_interval(b), rounds * frames)
            for d, b in zip(draws, reads, strict=True)]
