"""Measuring a grid of settings on a scene: the reference, each setting's errors, then
the interleaved timing of them all."""

from __future__ import annotations

import sys
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, replace
from typing import TextIO

import numpy as np
import numpy.typing as npt

from ..errors import RenderError, SceneError
from ..reference.exact import exact_available, exact_image
from ..reference.image import render_reference
from ..render.renderer import Renderer
from ..scene import Scene
from .metrics import METRICS, Errors, Metric, image_errors, interior_mask
from .pareto import front
from .setting import Setting
from .timing import Interval, Timing, time_settings

REFERENCE_SAMPLES = 4


@dataclass(frozen=True)
class Measurement:
    """A setting's cost and error on one scene; ``pareto``: on the scene's front."""

    scene: str
    setting: Setting
    timing: Timing
    errors: Errors
    triangles: int
    pareto: bool = False

    @property
    def frame(self) -> Interval:
        return self.timing.frame

    @property
    def frame_ms(self) -> float:
        return self.timing.frame.median

    @property
    def readback_ms(self) -> float:
        return self.timing.readback.median

    @property
    def mean_error(self) -> float:
        return self.errors.mean_error

    @property
    def max_error(self) -> float:
        return self.errors.max_error

    def error(self, metric: Metric) -> float:
        return self.errors.error(metric)


@dataclass(frozen=True)
class Reference:
    """The float64 ideal and, where known, which object every pixel wholly shows."""

    color: npt.NDArray[np.float64]
    object_index: npt.NDArray[np.int64] | None


def reference(scene: Scene) -> Reference:
    """The exact ray-cast surfaces, else (meshes from files) the reference rasteriser
    supersampled 4 x 4 (no object index: interior_max_error is then not measured)."""
    if exact_available(scene):
        exact = exact_image(scene, samples=REFERENCE_SAMPLES)
        return Reference(exact.color, exact.object_index)
    width, height = scene.camera.size
    big = render_reference(scene, (width * REFERENCE_SAMPLES, height * REFERENCE_SAMPLES)).color
    blocks = big.reshape(height, REFERENCE_SAMPLES, width, REFERENCE_SAMPLES, 4)
    averaged: npt.NDArray[np.float64] = blocks.mean(axis=(1, 3))
    return Reference(averaged, None)


def reference_image(scene: Scene) -> npt.NDArray[np.float64]:
    """The reference colour alone (see :func:`reference`)."""
    return reference(scene).color


def coverage(renderer: Renderer, scene: Scene, setting: Setting) -> npt.NDArray[np.int64]:
    """Which object (index, -1 background) each pixel of the setting's render shows.

    Coverage depends on the geometry alone (tessellation), not on shading, so it is
    rendered with only the setting's tessellation applied, without MSAA (surface outputs
    are per sample under MSAA); callers cache it per tessellation.
    """
    ids = renderer.render(Setting(segments=setting.segments).apply(scene),
                          surface_outputs=True).object_id
    assert ids is not None
    return ids.astype(np.int64) - 1


def score(renderer: Renderer, scene: Scene, setting: Setting, ideal: Reference,
          metrics: Collection[Metric] = METRICS,
          covered: npt.NDArray[np.int64] | None = None) -> Errors:
    """The errors of one setting's image (raises RenderError for one the driver cannot do).

    ``covered``: the setting's :func:`coverage`, computed here when not given.
    """
    applied = setting.apply(scene)
    # Errors are of the linear intensities the ideal holds, whatever the scene's output
    # encoding asks of its images.
    frame = renderer.render(applied, dtype=setting.dtype, samples=setting.samples,
                            encoding="linear")
    interior = None
    if ideal.object_index is not None:
        if covered is None:
            covered = coverage(renderer, scene, setting)
        interior = interior_mask(ideal.object_index, covered)
    return image_errors(frame.color, ideal.color, interior, metrics)


class Progress:
    """A one-line progress bar on stderr (a line per step where stderr is not a terminal
    would flood logs, so there it prints every tenth of the way)."""

    def __init__(self, total: int, title: str = "", stream: TextIO | None = None) -> None:
        self.total, self.done, self.title = total, 0, title
        self.stream = stream or sys.stderr
        self.shown = -1

    def step(self, what: str) -> None:
        self.done += 1
        filled = int(30 * self.done / max(self.total, 1))
        tty = getattr(self.stream, "isatty", lambda: False)()
        tenth = 10 * self.done // max(self.total, 1)
        if not tty and tenth == self.shown and self.done < self.total:
            return
        self.shown = tenth
        line = (f"[{'#' * filled}{'.' * (30 - filled)}] {self.done}/{self.total} "
                f"{self.title}{what[:60]:60}")
        end = "" if tty and self.done < self.total else "\n"
        print(("\r" if tty else "") + line, end=end, file=self.stream, flush=True)


def measure_scene(renderer: Renderer, name: str, scene: Scene, settings: Sequence[Setting], *,
                  rounds: int = 5, frames: int = 4, metrics: Collection[Metric] = METRICS,
                  front_metric: Metric = "mean",
                  on_step: Callable[[str], None] | None = None) -> list[Measurement]:
    """Score every setting, time the ones the driver can do (round robin), mark the front.

    Settings the scene cannot take (a RenderError or SceneError) are left out.
    """
    ideal = reference(scene)
    scored: list[tuple[Setting, Errors]] = []
    covered: dict[tuple[int, int] | None, npt.NDArray[np.int64]] = {}
    for setting in settings:
        try:
            if ideal.object_index is not None and setting.segments not in covered:
                covered[setting.segments] = coverage(renderer, scene, setting)
            scored.append((setting, score(renderer, scene, setting, ideal, metrics,
                                          covered.get(setting.segments))))
        except (RenderError, SceneError):
            pass  # a setting this scene cannot take
        if on_step:
            on_step(f"{name}: error of {setting.label()}")
    timings = time_settings(renderer, scene, [s for s, _ in scored], rounds=rounds,
                            frames=frames, on_step=on_step)
    rows = [Measurement(name, setting, timing, errors,
                        sum(o.mesh.triangle_count for o in setting.apply(scene).objects))
            for (setting, errors), timing in zip(scored, timings, strict=True)]
    return mark_front(rows, front_metric)


def mark_front(rows: Sequence[Measurement], metric: Metric) -> list[Measurement]:
    """The rows with ``pareto`` set where they are on their scene's front for ``metric``."""
    on_front: set[int] = set()
    for name in dict.fromkeys(r.scene for r in rows):
        indices = [i for i, r in enumerate(rows) if r.scene == name]
        on_front |= {indices[k] for k in front([rows[i] for i in indices], metric)}
    return [replace(r, pareto=i in on_front) for i, r in enumerate(rows)]
