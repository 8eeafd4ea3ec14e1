"""Measure the speed-accuracy trade: every quality knob's frame time and error.

Each knob is varied alone from the scene as written (one run, one process): shading model,
specular model, tessellation of the built-in shapes, render target, MSAA. For each
setting: GPU frame time (median of ``frames`` draws, ``ctx.finish()`` inside the timing),
readback time (median, separately), and the error of the 8-bit-displayable image against
the float64 reference of the exact surface (``pyshade.reference.exact``; for meshes from
files, the reference rasteriser supersampled 4 x 4): max and mean absolute error, PSNR,
and the share of pixels off by more than 1/255.

``choose_setting`` picks the fastest measured setting whose error stays within a budget.
"""

from __future__ import annotations

import csv
import math
import statistics
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Literal, TextIO

import numpy as np
import numpy.typing as npt

from .errors import PyshadeError, RenderError, SceneError
from .reference.exact import exact_available, render_exact
from .reference.image import render_reference
from .render import OutputType, Renderer
from .scene import Scene, Shading

TESSELLATIONS: tuple[tuple[int, int], ...] = ((8, 4), (16, 8), (32, 16), (64, 32), (128, 64),
                                              (256, 128))
SHADINGS: tuple[Shading, ...] = ("flat", "gouraud", "phong")
Metric = Literal["max", "mean", "share", "psnr"]
REFERENCE_SAMPLES = 4


@dataclass(frozen=True)
class Setting:
    """One point in the space of quality knobs; ``None`` keeps the scene's own choice."""

    shading: Shading | None = None
    specular_model: Literal["phong", "blinn"] | None = None
    segments: tuple[int, int] | None = None
    dtype: OutputType = "uint8"
    samples: int = 0

    def label(self) -> str:
        parts: list[str] = []
        if self.shading:
            parts.append(self.shading)
        if self.specular_model:
            parts.append(f"{self.specular_model} specular")
        if self.segments:
            parts.append(f"segments {self.segments[0]}x{self.segments[1]}")
        parts.append({"uint8": "RGBA8", "float16": "RGBA16F", "float32": "RGBA32F"}[self.dtype])
        parts.append(f"MSAA {self.samples}" if self.samples else "no MSAA")
        return ", ".join(parts)

    def apply(self, scene: Scene) -> Scene:
        """The scene with this setting's shading, specular model and tessellation."""
        objects = []
        for obj in scene.objects:
            if self.shading:
                obj = replace(obj, shading=self.shading)
            if self.specular_model:
                obj = replace(obj, material=replace(obj.material,
                                                    specular_model=self.specular_model))
            shape = obj.mesh.shape
            if self.segments and shape is not None and shape.kind in ("sphere", "torus"):
                obj = replace(obj, mesh=shape.tessellate(self.segments))
            objects.append(obj)
        return replace(scene, objects=tuple(objects))


@dataclass(frozen=True)
class Measurement:
    """A setting's cost and error on one scene."""

    scene: str
    knob: str
    setting: Setting
    frame_ms: float
    readback_ms: float
    max_error: float
    mean_error: float
    psnr_db: float
    share_off: float  # pixels off by more than 1/255
    triangles: int

    def error(self, metric: Metric) -> float:
        return {"max": self.max_error, "mean": self.mean_error, "share": self.share_off,
                "psnr": -self.psnr_db}[metric]


def reference_image(scene: Scene) -> npt.NDArray[np.float64]:
    """The float64 ideal: exact surfaces, else the reference rasteriser 4 x 4 supersampled."""
    if exact_available(scene):
        return render_exact(scene, samples=REFERENCE_SAMPLES)
    width, height = scene.camera.size
    big = render_reference(scene, (width * REFERENCE_SAMPLES, height * REFERENCE_SAMPLES)).color
    blocks = big.reshape(height, REFERENCE_SAMPLES, width, REFERENCE_SAMPLES, 4)
    averaged: npt.NDArray[np.float64] = blocks.mean(axis=(1, 3))
    return averaged


def image_error(image: npt.NDArray[np.generic],
                reference: npt.NDArray[np.float64]) -> tuple[float, float, float, float]:
    """(max, mean, PSNR dB, share off by > 1/255) of the displayed RGB, both in [0, 1]."""
    shown = image.astype(np.float64)
    if image.dtype == np.uint8:
        shown /= 255.0
    a = np.clip(shown[..., :3], 0.0, 1.0)
    b = np.clip(reference[..., :3], 0.0, 1.0)
    error = np.abs(a - b)
    mse = float((error ** 2).mean())
    psnr = math.inf if mse == 0 else 10 * math.log10(1.0 / mse)
    per_pixel = error.max(axis=-1)
    return (float(error.max()), float(error.mean()), psnr,
            float((per_pixel > 1.0 / 255 + 1e-9).mean()))


def measure(renderer: Renderer, scene: Scene, setting: Setting, reference: npt.NDArray[np.float64],
            *, frames: int, name: str = "", knob: str = "") -> Measurement:
    """Time and score one setting (raises RenderError for one the driver cannot do)."""
    configured = setting.apply(scene)
    kwargs = {"dtype": setting.dtype, "samples": setting.samples}
    renderer.draw(configured, **kwargs)  # type: ignore[arg-type]  # compile, JIT, allocate
    draws, reads = [], []
    for _ in range(frames):
        started = time.perf_counter()
        renderer.draw(configured, **kwargs)  # type: ignore[arg-type]
        draws.append(time.perf_counter() - started)
        started = time.perf_counter()
        frame = renderer.read_back(size=configured.camera.size, **kwargs)  # type: ignore[arg-type]
        reads.append(time.perf_counter() - started)
    errors = image_error(frame.color, reference)
    return Measurement(name, knob, setting, 1000 * statistics.median(draws),
                       1000 * statistics.median(reads), *errors,
                       triangles=sum(o.mesh.triangle_count for o in configured.objects))


def sweep_settings(scene: Scene, max_samples: int) -> list[tuple[str, Setting]]:
    """Each knob alone, from the scene as written."""
    settings: list[tuple[str, Setting]] = [("baseline", Setting())]
    settings += [("shading", Setting(shading=s)) for s in SHADINGS]
    settings += [("specular model", Setting(specular_model=m)) for m in ("phong", "blinn")]
    if any(o.mesh.shape is not None and o.mesh.shape.kind in ("sphere", "torus")
           for o in scene.objects):
        settings += [("tessellation", Setting(segments=t)) for t in TESSELLATIONS]
    settings += [("render target", Setting(dtype=d)) for d in ("uint8", "float16", "float32")]
    settings += [("MSAA", Setting(samples=n)) for n in (0, 2, 4, 8) if n <= max_samples]
    return settings


class Progress:
    """A one-line progress bar on stderr."""

    def __init__(self, total: int, stream: TextIO | None = None) -> None:
        self.total, self.done = total, 0
        self.stream = stream or sys.stderr

    def step(self, what: str) -> None:
        self.done += 1
        filled = int(30 * self.done / max(self.total, 1))
        line = f"\r[{'#' * filled}{'.' * (30 - filled)}] {self.done}/{self.total} {what[:50]:50}"
        print(line, end="" if self.done < self.total else "\n", file=self.stream, flush=True)


def run_bench(renderer: Renderer, scenes: Sequence[tuple[str, Scene]], *, frames: int = 20,
              progress: bool = True) -> list[Measurement]:
    """Sweep every knob on every scene; unavailable settings are skipped."""
    plans = [(name, scene, knob, setting) for name, scene in scenes
             for knob, setting in sweep_settings(scene, renderer.max_samples)]
    bar = Progress(len(plans)) if progress else None
    references: dict[str, npt.NDArray[np.float64]] = {}
    results = []
    for name, scene, knob, setting in plans:
        if name not in references:
            references[name] = reference_image(scene)
        try:
            results.append(measure(renderer, scene, setting, references[name], frames=frames,
                                   name=name, knob=knob))
        except (RenderError, SceneError):
            pass  # a setting this scene cannot take (Gouraud with shadow maps, ...)
        if bar:
            bar.step(f"{name}: {setting.label()}")
    return results


def markdown_table(results: Iterable[Measurement]) -> str:
    lines = ["| scene | knob | setting | triangles | frame ms | readback ms | max err | "
             "mean err | PSNR dB | off > 1/255 |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        lines.append(f"| {r.scene} | {r.knob} | {r.setting.label()} | {r.triangles} | "
                     f"{r.frame_ms:.2f} | {r.readback_ms:.2f} | {r.max_error:.3f} | "
                     f"{r.mean_error:.4f} | {r.psnr_db:.1f} | {100 * r.share_off:.1f} % |")
    return "\n".join(lines)


def write_csv(results: Iterable[Measurement], path: Path) -> None:
    with open(path, "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(["scene", "knob", "setting", *asdict(Setting()).keys(), "triangles",
                         "frame_ms", "readback_ms", "max_error", "mean_error", "psnr_db",
                         "share_off"])
        for r in results:
            writer.writerow([r.scene, r.knob, r.setting.label(), *asdict(r.setting).values(),
                             r.triangles, f"{r.frame_ms:.4f}", f"{r.readback_ms:.4f}",
                             f"{r.max_error:.6f}", f"{r.mean_error:.6f}", f"{r.psnr_db:.3f}",
                             f"{r.share_off:.6f}"])


def plot(results: Sequence[Measurement], path: Path) -> None:
    """Speed versus error, one colour per knob, one marker per scene (needs matplotlib)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise PyshadeError("the plot needs matplotlib: pip install 'pyshade[plot]'") from None
    figure, axes = plt.subplots(figsize=(8, 5), dpi=110)
    knobs = sorted({r.knob for r in results})
    scenes = sorted({r.scene for r in results})
    markers = "osD^vP*X"
    colours = plt.get_cmap("tab10")
    for k, knob in enumerate(knobs):
        for s, scene in enumerate(scenes):
            rows = [r for r in results if r.knob == knob and r.scene == scene]
            if rows:
                axes.scatter([r.frame_ms for r in rows], [r.mean_error for r in rows],
                             color=colours(k), marker=markers[s % len(markers)], s=36,
                             label=knob if s == 0 else None)
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("GPU frame time, ms (median, llvmpipe)")
    axes.set_ylabel("mean absolute error vs exact surface")
    axes.set_title("pyshade: speed vs accuracy, one knob at a time ("
                   + ", ".join(f"{markers[i % len(markers)]} {n}" for i, n in enumerate(scenes))
                   + ")", fontsize=8)
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=8)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    plt.close(figure)


@dataclass(frozen=True)
class Choice:
    """The setting ``choose_setting`` picked, with what it measured."""

    measurement: Measurement
    candidates: tuple[Measurement, ...]
    max_error: float
    metric: Metric

    def summary(self) -> str:
        m = self.measurement
        return (f"chose {m.setting.label()}: {self.metric} error {m.error(self.metric):.4g} "
                f"(budget {self.max_error:g}), {m.frame_ms:.2f} ms a frame, out of "
                f"{len(self.candidates)} measured settings")


def choice_grid(scene: Scene, max_samples: int) -> list[Setting]:
    """The settings ``choose_setting`` tries: shading x tessellation x MSAA (RGBA8)."""
    shaped = any(o.mesh.shape is not None and o.mesh.shape.kind in ("sphere", "torus")
                 for o in scene.objects)
    segments: tuple[tuple[int, int] | None, ...] = TESSELLATIONS if shaped else (None,)
    samples = [n for n in (0, 4) if n <= max_samples]
    return [Setting(shading=s, segments=t, samples=n)
            for s in SHADINGS for t in segments for n in samples]


def choose_setting(renderer: Renderer, scene: Scene, max_error: float, *,
                   metric: Metric = "mean", frames: int = 8,
                   on_step: Callable[[str], None] | None = None) -> Choice:
    """The fastest measured setting whose ``metric`` error is at most ``max_error``."""
    if not max_error > 0:
        raise PyshadeError(f"max_error must be positive, got {max_error!r}")
    if any(light.casts_shadows for light in scene.lights):
        raise PyshadeError("error budgets are not measured for scenes with shadow maps yet "
                           "(benchmarks/shadows.py measures the maps against exact shadows)")
    reference = reference_image(scene)
    measured = []
    for setting in choice_grid(scene, renderer.max_samples):
        try:
            measured.append(measure(renderer, scene, setting, reference, frames=frames,
                                    name=scene.source, knob="choice"))
        except (RenderError, SceneError):
            continue  # a setting this scene cannot take
        if on_step:
            on_step(setting.label())
    within = [m for m in measured if m.error(metric) <= max_error]
    if not within:
        best = min(measured, key=lambda m: m.error(metric))
        raise PyshadeError(
            f"no measured setting keeps the {metric} error within {max_error:g}; the most "
            f"accurate, {best.setting.label()}, has {best.error(metric):.4g}. Raise the "
            "budget or the image size")
    fastest = min(within, key=lambda m: m.frame_ms)
    return Choice(fastest, tuple(measured), max_error, metric)


def render_within_error(renderer: Renderer, scene: Scene, max_error: float, *,
                        metric: Metric = "mean",
                        frames: int = 8) -> tuple[npt.NDArray[np.generic], Choice]:
    """Render with the fastest setting whose measured error is within ``max_error``.

    >>> import pyshade
    >>> scene = pyshade.load_scene("scenes/spot.toml").with_size((32, 24))
    >>> image, choice = pyshade.render_within_error(pyshade.get_renderer(), scene, 0.05,
    ...                                             frames=1)
    >>> choice.measurement.mean_error <= 0.05
    True
    """
    choice = choose_setting(renderer, scene, max_error, metric=metric, frames=frames)
    setting = choice.measurement.setting
    frame = renderer.render(setting.apply(scene), dtype=setting.dtype, samples=setting.samples)
    return frame.color, choice
