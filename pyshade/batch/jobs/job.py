"""One job: what it renders and writes, how a worker process renders it, and what comes
back (a result, or a failure on bad input)."""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

from ...errors import PyshadeError
from ...outputs.dataset_files import output_suffixes


@dataclass(frozen=True)
class Job:
    """One frame to render: a scene file, a view, outputs, settings, a file stem."""

    id: str
    scene: Path
    stem: Path
    outputs: tuple[str, ...] = ("color",)
    size: tuple[int, int] | None = None
    dtype: str = "uint8"
    samples: int = 0
    camera: tuple[tuple[str, Any], ...] = ()   # overrides of the scene camera's fields
    turntable: tuple[int, int] | None = None   # (frame index, frame count)
    turns: float = 1.0
    encoding: str | None = None  # None: the scene's output_encoding

    def files(self) -> list[Path]:
        """The files this job writes (as pyshade.outputs.save_outputs names them)."""
        paths = [self.stem.with_name(self.stem.name + suffix)
                 for name in self.outputs for suffix in output_suffixes(name)]
        if any(name != "color" for name in self.outputs):
            paths.append(self.stem.with_name(self.stem.name + ".npz"))
        return paths

    def complete(self) -> bool:
        return all(path.is_file() for path in self.files())

    def absolute(self) -> Job:
        """This job with absolute scene and output paths (against this process's folder),
        as it must be sent to workers that may run in another folder."""
        return replace(self, scene=Path(os.path.abspath(self.scene)),
                       stem=Path(os.path.abspath(self.stem)))


@dataclass(frozen=True)
class JobResult:
    job: str
    files: tuple[str, ...]
    seconds: float
    worker: int
    backend: str = ""


@dataclass(frozen=True)
class JobFailed:
    """A job that failed on bad input (a PyshadeError): reported, never retried."""

    job: str
    error: str


@dataclass(frozen=True)
class Placement:
    """Where workers render: ``backend`` for all, or round robin over EGL ``devices``."""

    backend: str | None = None
    devices: tuple[int, ...] | None = None


Runner = Callable[[Job], JobResult]

# One GL context per process serves one job at a time: a Dask worker runs tasks on
# several threads (`dask worker` defaults to one per core), and concurrent draws on one
# context fail (seen: "cannot create program"). Encoding and writing files overlaps.
_gl_lock = threading.Lock()


@lru_cache(maxsize=32)
def _scene(path: Path, modified: float) -> Any:
    from ...scene import load_scene

    return load_scene(path)


def render_job(job: Job) -> JobResult:
    """Render one job in this process (its renderer and parsed scenes stay for the next)."""
    from ...outputs.dataset_files import save_outputs
    from ...render.renderer import get_renderer
    from ..frames import turntable
    from ..worker_devices import current_backend

    started = time.perf_counter()
    scene = _scene(job.scene, job.scene.stat().st_mtime if job.scene.exists() else 0.0)
    if job.camera:
        overrides = {k: tuple(v) if isinstance(v, tuple) else v for k, v in job.camera}
        scene = replace(scene, camera=replace(scene.camera, **overrides))
    if job.size:
        scene = scene.with_size(job.size)
    if job.turntable is not None:
        index, count = job.turntable
        for i, view in enumerate(turntable(scene, count, job.turns)):
            if i == index:
                scene = view
                break
    with _gl_lock:
        renderer = get_renderer(current_backend())
        frame = renderer.render(scene, outputs=job.outputs,  # type: ignore[arg-type]
                                dtype=job.dtype,  # type: ignore[arg-type]
                                samples=job.samples,
                                encoding=job.encoding)  # type: ignore[arg-type]
    files = save_outputs(frame, job.stem)
    return JobResult(job.id, tuple(str(f) for f in files), time.perf_counter() - started,
                     os.getpid(), renderer.backend)


def attempt(runner: Runner, job: Job) -> JobResult | JobFailed:
    """Run one job; bad input (a PyshadeError) comes back as a :class:`JobFailed` value
    instead of an exception, so neither the local pool nor Dask retries it."""
    try:
        return runner(job)
    except PyshadeError as exc:
        return JobFailed(job.id, error_text(exc))


def warm_up() -> None:
    """Create this worker's GL context (on the backend it was given) before the first job."""
    from ...render.renderer import get_renderer
    from ..worker_devices import current_backend

    with _gl_lock:
        get_renderer(current_backend())


def clean_partial_files(jobs: Iterable[Job]) -> int:
    """Remove temporary files a killed run left beside the jobs' outputs."""
    removed = 0
    for folder in {job.stem.parent for job in jobs}:
        if folder.is_dir():
            for stale in folder.glob(".*.tmp"):
                stale.unlink(missing_ok=True)
                removed += 1
    return removed


def error_text(exc: BaseException) -> str:
    """``Type: message``, as a failed job is reported."""
    return f"{type(exc).__name__}: {exc}".strip()
