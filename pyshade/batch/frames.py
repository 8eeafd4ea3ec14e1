"""Many frames back to back: camera paths, turntables, lists of scenes.

Frames render one after another on one renderer (programs, buffers and targets reused),
and PNGs are encoded and written by background threads while the next frames render, so
the GL work and the encoding overlap. Each file is written under a temporary name and
renamed when complete.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Iterable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..render.renderer import Renderer, save_png
from ..scene import Scene


@dataclass(frozen=True)
class BatchResult:
    """What a batch did: frames, files, seconds, and frames per second."""

    frames: int
    paths: tuple[Path, ...]
    seconds: float

    @property
    def frames_per_second(self) -> float:
        return frames_per_second(self.frames, self.seconds)

    def summary(self) -> str:
        return (f"{self.frames} frames in {self.seconds:.2f} s "
                f"({self.frames_per_second:.0f} frames/s)")


def frames_per_second(frames: int, seconds: float) -> float:
    """The batch's one rate: frames over the wall-clock seconds since it started. The
    progress bar and the summary both say this figure; the bar's last line is drawn once
    every file is written, at the summary's own seconds."""
    return frames / seconds if seconds > 0 else math.inf


def turntable(scene: Scene, frames: int, turns: float = 1.0) -> Iterator[Scene]:
    """The scene seen from ``frames`` cameras orbiting its target about the up axis."""
    if frames < 1:
        raise ValueError(f"frames must be at least 1, got {frames}")
    camera = scene.camera
    target = np.asarray(camera.target, np.float64)
    up = np.asarray(camera.up, np.float64)
    up /= np.linalg.norm(up)
    offset = np.asarray(camera.eye, np.float64) - target
    for i in range(frames):
        angle = 2 * math.pi * turns * i / frames
        # Rodrigues' rotation of the eye's offset about the up axis.
        rotated = (offset * math.cos(angle) + np.cross(up, offset) * math.sin(angle)
                   + up * np.dot(up, offset) * (1 - math.cos(angle)))
        eye = target + rotated
        yield replace(scene, camera=replace(camera, eye=(float(eye[0]), float(eye[1]),
                                                         float(eye[2]))))


def render_batch(renderer: Renderer, scenes: Iterable[Scene], directory: str | Path, *,
                 pattern: str = "frame_{index:05d}.png", total: int | None = None,
                 writers: int = 2, progress: bool = True) -> BatchResult:
    """Render every scene and write it to ``directory / pattern.format(index=i)``.

    ``writers`` threads encode PNGs while the GPU renders; at most ``4 * writers``
    frames wait in memory, so a long batch does not grow.
    """
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    pending: list[Future[Path]] = []
    paths: list[Path] = []
    done = 0
    with ThreadPoolExecutor(max_workers=max(writers, 1)) as pool:
        for index, scene in enumerate(scenes):
            image = renderer.render(scene).color
            path = directory / pattern.format(index=index)
            pending.append(pool.submit(save_png, image, path, encoding=scene.output_encoding))
            while len(pending) >= 4 * max(writers, 1):
                paths.append(pending.pop(0).result())
            done += 1
            if progress and done % 25 == 0 and done != total:
                _progress(done, total, time.perf_counter() - started)
        paths += [future.result() for future in pending]
    result = BatchResult(done, tuple(paths), time.perf_counter() - started)
    if progress:
        _progress(done, total, result.seconds)  # the last frames written: the summary's rate
        print(file=sys.stderr)
    return result


def _progress(done: int, total: int | None, seconds: float) -> None:
    rate = frames_per_second(done, seconds)
    if total:
        filled = int(30 * done / total)
        bar = f"[{'#' * filled}{'.' * (30 - filled)}] {done}/{total}"
    else:
        bar = f"{done} frames"
    print(f"\r{bar} {rate:.0f} frames/s", end="", file=sys.stderr, flush=True)
