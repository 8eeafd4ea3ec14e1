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
pyshade.batch.worker_devices), or on a Dask distributed cluster. Paths are made absolute before
jobs leave this process, so workers started in any folder find the same files. Nothing is
lost or half-written: every file is written under a temporary name and renamed when
complete; a re-run skips jobs whose files all exist (resume after a kill) and removes
temporary files a killed run left; a job that fails on bad input (a missing or malformed
scene: any PyshadeError) is reported at once, since a retry would fail the same way; other
failures are retried a bounded number of times and then reported while the rest of the
batch goes on; jobs on a worker that dies are rescheduled.

The parts: :mod:`.manifest` reads manifests, :mod:`.job` renders one job in a worker,
:mod:`.local` and :mod:`.cluster` run jobs on local processes and on Dask,
:mod:`.summary` counts what happened; :func:`run_batch` chooses between them.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Sequence

from ...errors import PyshadeError
from .cluster import SCHEDULER_TIMEOUT_S, local_cluster_client, run_dask, scheduler_client
from .job import (
    Job,
    JobFailed,
    JobResult,
    Placement,
    Runner,
    attempt,
    clean_partial_files,
    render_job,
)
from .local import run_local
from .manifest import load_manifest
from .summary import BatchSummary

__all__ = ["SCHEDULER_TIMEOUT_S", "BatchSummary", "Job", "JobFailed", "JobResult",
           "Placement", "Runner", "attempt", "clean_partial_files", "load_manifest",
           "render_job", "run_batch"]


def run_batch(jobs: Sequence[Job], *, workers: int = 1, dask: bool = False,
              scheduler: str | None = None, retries: int = 2, progress: bool = True,
              runner: Runner = render_job, backend: str | None = None,
              devices: Sequence[int] | None = None) -> BatchSummary:
    """Render every job not yet complete; see the module's docstring for the guarantees.

    ``backend`` is every worker's GL backend (default: PYSHADE_BACKEND, then auto);
    ``devices`` spreads the workers over EGL devices round robin (worker k on
    ``devices[k % len(devices)]``). Neither applies to a ``scheduler``'s workers, which
    choose theirs with PYSHADE_BACKEND when they are started. A ``scheduler`` is
    connected to even when every job is already complete, so an address that does not
    answer is reported whether or not there is work.
    """
    from ..worker_devices import check_worker_choice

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
    if scheduler:
        with scheduler_client(scheduler) as client:
            if todo:
                run_dask(client, todo, summary, retries, progress, runner)
    elif todo and dask:
        with local_cluster_client(workers, placement) as client:
            run_dask(client, todo, summary, retries, progress, runner)
    elif todo:
        run_local(todo, summary, workers, retries, progress, runner, placement)
    summary.seconds = time.perf_counter() - started
    if progress:
        print(file=sys.stderr)
    return summary
