"""Batch rendering at dataset scale: a job manifest, local worker processes, or Dask.

A manifest (TOML, or JSONL with one job per line) lists jobs::

    [defaults]                       # optional, applied to every job
    outputs = ["color", "depth", "mask"]
    size = [256, 256]
    dtype = "uint8"                  # render target
    samples = 0                      # MSAA
    encoding = "srgb"                # 8/16-bit colour: linear or srgb (default: the scene's)

    [[jobs]]
    scene = "scenes/spot.toml"       # relative to the manifest
    output = "out/spot"              # file stem: out/spot.png, out/spot.depth.png, ...

    [[jobs]]
    scene = "scenes/materials.toml"
    output = "out/materials"
    turntable = 24                   # a camera path: 24 frames, out/materials/frame_00000...
    camera = { eye = [0, 1, 4] }     # fields overriding the scene's camera

``run_batch`` renders them with a pool of worker processes, each holding its own GL
context and renderer across jobs (on one backend, or spread over EGL devices: see
pyshade.worker_devices), or on a Dask distributed cluster. Paths are made absolute before
jobs leave this process, so workers started in any folder find the same files. Nothing is
lost or half-written: every file is written under a temporary name and renamed when
complete; a re-run skips jobs whose files all exist (resume after a kill) and removes
temporary files a killed run left; a job that fails on bad input (a missing or malformed
scene: any PyshadeError) is reported at once, since a retry would fail the same way; other
failures are retried a bounded number of times and then reported while the rest of the
batch goes on; jobs on a worker that dies are rescheduled.
"""

from __future__ import annotations

import functools
import json
import multiprocessing
import os
import sys
import threading
import time
import tomllib
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

from .encoding import ENCODINGS
from .errors import PyshadeError, SceneError
from .render import OUTPUT_TYPES, OUTPUTS

_STEM_SUFFIXES = {"color": [".png"], "depth": [".depth.png", ".depth.npy"],
                  "normal": [".normal.npy", ".normal.png"], "mask": [".mask.png"],
                  "alpha": [".alpha.png"], "position": [".position.npy"],
                  "window_depth": [".window_depth.npy"]}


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
                 for name in self.outputs for suffix in _STEM_SUFFIXES[name]]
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


@dataclass
class BatchSummary:
    """What a batch did."""

    total: int
    rendered: int = 0
    skipped: int = 0
    failures: dict[str, str] = field(default_factory=dict)
    retried: int = 0
    seconds: float = 0.0
    workers: set[int] = field(default_factory=set)
    frames_by_backend: dict[str, int] = field(default_factory=dict)

    @property
    def frames_per_second(self) -> float:
        return self.rendered / self.seconds if self.seconds > 0 else 0.0

    def add(self, result: JobResult) -> None:
        """Count one rendered job."""
        self.rendered += 1
        self.workers.add(result.worker)
        self.frames_by_backend[result.backend] = self.frames_by_backend.get(result.backend,
                                                                            0) + 1

    def lines(self) -> list[str]:
        backends = ", ".join(f"{name} {count}" for name, count
                             in sorted(self.frames_by_backend.items()))
        lines = [f"{self.rendered} frames rendered, {self.skipped} already complete, "
                 f"{len(self.failures)} failed, {self.retried} retries; {self.seconds:.2f} s, "
                 f"{self.frames_per_second:.1f} frames/s on {len(self.workers)} worker(s)"
                 + (f" ({backends})" if backends else "")]
        lines += [f"failed {job}: {error}" for job, error in self.failures.items()]
        return lines


# ---------------------------------------------------------------------------- manifest

def _bad(source: Path, key: str, problem: str, allowed: str | None = None) -> SceneError:
    return SceneError(str(source), key, problem, allowed)


def _job_fields(source: Path, key: str, table: dict[str, Any], defaults: dict[str, Any],
                base: Path) -> list[Job]:
    known = {"scene", "output", "outputs", "size", "dtype", "samples", "camera", "turntable",
             "turns", "name", "encoding"}
    for name in table:
        if name not in known:
            raise _bad(source, f"{key}.{name}", "unknown key", ", ".join(sorted(known)))
    merged = {**defaults, **table}
    for required in ("scene", "output"):
        if not isinstance(merged.get(required), str):
            raise _bad(source, f"{key}.{required}", "is missing or not a string")
    outputs = merged.get("outputs", ["color"])
    if isinstance(outputs, str):
        outputs = [outputs]
    unknown = [o for o in outputs if o not in OUTPUTS]
    if unknown or not outputs:
        raise _bad(source, f"{key}.outputs", f"unknown output {unknown[0]!r}" if unknown
                   else "is empty", ", ".join(OUTPUTS))
    size = merged.get("size")
    if size is not None and not (isinstance(size, list) and len(size) == 2 and all(
            isinstance(v, int) and v > 0 for v in size)):
        raise _bad(source, f"{key}.size", f"must be [width, height] in pixels, got {size!r}")
    dtype = merged.get("dtype", "uint8")
    if dtype not in OUTPUT_TYPES:
        raise _bad(source, f"{key}.dtype", f"unknown value {dtype!r}", ", ".join(OUTPUT_TYPES))
    samples = merged.get("samples", 0)
    if samples not in (0, 2, 4, 8):
        raise _bad(source, f"{key}.samples", f"{samples!r}", "0, 2, 4, 8")
    encoding = merged.get("encoding")
    if encoding is not None and encoding not in ENCODINGS:
        raise _bad(source, f"{key}.encoding", f"unknown value {encoding!r}", ", ".join(ENCODINGS))
    camera = merged.get("camera", {})
    if not isinstance(camera, dict):
        raise _bad(source, f"{key}.camera", "must be a table of camera fields")
    frames = merged.get("turntable")
    if frames is not None and not (isinstance(frames, int) and frames > 0):
        raise _bad(source, f"{key}.turntable", f"must be a positive frame count, got {frames!r}")
    scene = Path(merged["scene"])
    stem = Path(merged["output"])
    scene = scene if scene.is_absolute() else base / scene
    stem = stem if stem.is_absolute() else base / stem
    common = {"scene": scene, "outputs": tuple(outputs),
              "size": tuple(size) if size else None, "dtype": dtype, "samples": samples,
              "camera": tuple(sorted((k, _frozen(v)) for k, v in camera.items())),
              "turns": float(merged.get("turns", 1.0)), "encoding": encoding}
    name = merged.get("name", key)
    if frames is None:
        return [Job(id=str(name), stem=stem, **common)]  # type: ignore[arg-type]
    return [Job(id=f"{name}#{i}", stem=stem / f"frame_{i:05d}", turntable=(i, frames),
                **common) for i in range(frames)]  # type: ignore[arg-type]


def _frozen(value: Any) -> Any:
    return tuple(_frozen(v) for v in value) if isinstance(value, list) else value


def load_manifest(path: str | Path) -> list[Job]:
    """Read a TOML or JSONL manifest into jobs (a turntable job becomes one per frame)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise _bad(path, "<file>", f"cannot be read: {exc.strerror or exc}") from None
    # Absolute, so jobs mean the same files in any worker's folder.
    base = Path(os.path.abspath(path)).parent
    if path.suffix == ".jsonl":
        tables = []
        for number, line in enumerate(text.splitlines(), start=1):
            if not line.strip():
                continue
            try:
                tables.append((f"line {number}", json.loads(line)))
            except json.JSONDecodeError as exc:
                raise _bad(path, f"line {number}", f"is not valid JSON: {exc.msg}") from None
        defaults: dict[str, Any] = {}
    else:
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise _bad(path, "<toml>", f"is not valid TOML: {exc}") from None
        unknown = set(data) - {"defaults", "jobs"}
        if unknown:
            raise _bad(path, sorted(unknown)[0], "unknown key", "defaults, jobs")
        defaults = data.get("defaults", {})
        tables = [(f"jobs[{i}]", t) for i, t in enumerate(data.get("jobs", []))]
    jobs = [job for key, table in tables for job in _job_fields(path, key, table, defaults, base)]
    if not jobs:
        raise _bad(path, "jobs", "the manifest has no jobs; add [[jobs]] tables")
    ids = [job.id for job in jobs]
    duplicate = next((i for i in ids if ids.count(i) > 1), None)
    if duplicate:
        raise _bad(path, duplicate, "two jobs have this name; give each job a unique name")
    return jobs


# ---------------------------------------------------------------------------- one job

Runner = Callable[[Job], JobResult]

# One GL context per process serves one job at a time: a Dask worker runs tasks on
# several threads (`dask worker` defaults to one per core), and concurrent draws on one
# context fail (seen: "cannot create program"). Encoding and writing files overlaps.
_gl_lock = threading.Lock()


@lru_cache(maxsize=32)
def _scene(path: Path, modified: float) -> Any:
    from .scene import load_scene

    return load_scene(path)


def render_job(job: Job) -> JobResult:
    """Render one job in this process (its renderer and parsed scenes stay for the next)."""
    from .batch import turntable
    from .outputs import save_outputs
    from .render import get_renderer
    from .worker_devices import current_backend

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
        return JobFailed(job.id, _error(exc))


def _warm_up() -> None:
    """Create this worker's GL context (on the backend it was given) before the first job."""
    from .render import get_renderer
    from .worker_devices import current_backend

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


# ---------------------------------------------------------------------------- executors


# How long a --scheduler address may take to answer before the batch gives up.
SCHEDULER_TIMEOUT_S = 5


@dataclass(frozen=True)
class Placement:
    """Where workers render: ``backend`` for all, or round robin over EGL ``devices``."""

    backend: str | None = None
    devices: tuple[int, ...] | None = None


def run_batch(jobs: Sequence[Job], *, workers: int = 1, dask: bool = False,
              scheduler: str | None = None, retries: int = 2, progress: bool = True,
              runner: Runner = render_job, backend: str | None = None,
              devices: Sequence[int] | None = None) -> BatchSummary:
    """Render every job not yet complete; see the module's docstring for the guarantees.

    ``backend`` is every worker's GL backend (default: PYSHADE_BACKEND, then auto);
    ``devices`` spreads the workers over EGL devices round robin (worker k on
    ``devices[k % len(devices)]``). Neither applies to a ``scheduler``'s workers, which
    choose theirs with PYSHADE_BACKEND when they are started.
    """
    from .worker_devices import check_worker_choice

    if scheduler and (devices or backend):
        raise PyshadeError("--devices and --backend choose devices for workers pyshade "
                           "starts; a --scheduler cluster's workers choose theirs: start "
                           "each `dask worker` with PYSHADE_BACKEND=egl:N")
    check_worker_choice(devices, backend)
    placement = Placement(backend, tuple(devices) if devices else None)
    jobs = [job.absolute() for job in jobs]
    clean_partial_files(jobs)
    todo = [job for job in jobs if not job.complete()]
    summary = BatchSummary(total=len(jobs), skipped=len(jobs) - len(todo))
    started = time.perf_counter()
    if todo:
        if dask or scheduler:
            _run_dask(todo, summary, workers, scheduler, retries, progress, runner, placement)
        else:
            _run_local(todo, summary, workers, retries, progress, runner, placement)
    summary.seconds = time.perf_counter() - started
    if progress:
        print(file=sys.stderr)
    return summary


def _report(summary: BatchSummary, progress: bool) -> None:
    if not progress:
        return
    done = summary.rendered + summary.skipped + len(summary.failures)
    filled = int(30 * done / max(summary.total, 1))
    print(f"\r[{'#' * filled}{'.' * (30 - filled)}] {done}/{summary.total} "
          f"({len(summary.failures)} failed)", end="", file=sys.stderr, flush=True)


def _error(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}".strip()


def _run_local(todo: list[Job], summary: BatchSummary, workers: int, retries: int,
               progress: bool, runner: Runner, placement: Placement) -> None:
    from .worker_devices import start_local_worker

    attempts: dict[str, int] = {job.id: 0 for job in todo}
    queue = list(todo)
    context = multiprocessing.get_context("spawn")  # no GL state crosses a fork
    slots = context.Value("i", 0)  # the round robin over devices, across pool restarts
    run = functools.partial(attempt, runner)
    while queue:
        pool = ProcessPoolExecutor(max_workers=max(workers, 1), mp_context=context,
                                   initializer=start_local_worker,
                                   initargs=(slots, placement.devices, placement.backend))
        running: dict[Future[JobResult | JobFailed], Job] = {}
        broken = False
        try:
            while queue or running:
                while queue and len(running) < 2 * max(workers, 1):
                    job = queue.pop(0)
                    attempts[job.id] += 1
                    running[pool.submit(run, job)] = job
                finished, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in finished:
                    job = running.pop(future)
                    try:
                        result = future.result()
                    except BrokenProcessPool:
                        broken = True
                        _again(job, attempts, retries, queue, summary, "its worker died")
                        continue
                    except Exception as exc:
                        _again(job, attempts, retries, queue, summary, _error(exc))
                        continue
                    if isinstance(result, JobFailed):
                        summary.failures[job.id] = result.error
                    else:
                        summary.add(result)
                if broken:
                    # Every job in flight on a broken pool is rescheduled on a new one.
                    for job in running.values():
                        _again(job, attempts, retries, queue, summary, "its worker died")
                    running.clear()
                # Rendered, skipped and failed jobs all move the bar.
                _report(summary, progress)
                if broken:
                    break
        finally:
            pool.shutdown(wait=not broken, cancel_futures=True)


def _again(job: Job, attempts: dict[str, int], retries: int, queue: list[Job],
           summary: BatchSummary, error: str) -> None:
    if attempts[job.id] <= retries:
        summary.retried += 1
        queue.append(job)
    else:
        summary.failures[job.id] = error


def _connect(scheduler: str) -> Any:
    """A Dask client of the scheduler at ``scheduler``, or one clear error within
    SCHEDULER_TIMEOUT_S seconds (Dask's own default waits 30 s, then raises a traceback)."""
    from dask.distributed import Client

    try:
        return Client(scheduler, timeout=f"{SCHEDULER_TIMEOUT_S}s")
    except OSError as exc:
        reason = str(exc).strip() or type(exc).__name__
    except Exception as exc:  # a malformed address, or something that is not a scheduler
        reason = f"{type(exc).__name__}: {str(exc).strip()[:120]}"
    raise PyshadeError(f"no Dask scheduler answered at {scheduler} ({reason}); start one "
                       "with `dask scheduler` and pass the address it prints "
                       "(tcp://HOST:8786)")


def _run_dask(todo: list[Job], summary: BatchSummary, workers: int, scheduler: str | None,
              retries: int, progress: bool, runner: Runner, placement: Placement) -> None:
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise PyshadeError("Dask is not installed: pip install 'pyshade[dask]'") from None
    cluster = None
    if scheduler:
        client = _connect(scheduler)
    else:
        cluster = LocalCluster(n_workers=max(workers, 1), threads_per_worker=1,
                               processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        if cluster is not None:
            from .dask_workers import BackendPlugin

            client.register_plugin(BackendPlugin(placement.devices, placement.backend))
        client.run(_warm_up)
        futures = client.map(functools.partial(attempt, runner), todo, retries=retries,
                             pure=False,
                             key=[f"pyshade-{job.id}-{os.getpid()}" for job in todo])
        jobs_by_key = {future.key: job for future, job in zip(futures, todo, strict=True)}
        for future in as_completed(futures):
            job = jobs_by_key[future.key]
            try:
                result = future.result()
            except Exception as exc:
                summary.failures[job.id] = _error(exc)
                _report(summary, progress)
                continue
            if isinstance(result, JobFailed):
                summary.failures[job.id] = result.error
            else:
                summary.add(result)
            _report(summary, progress)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

