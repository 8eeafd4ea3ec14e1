"""A job runner for tests that kills its worker process once (importable by spawned
worker processes, which unpickle it by module name)."""

from __future__ import annotations

import os
from pathlib import Path

from pyshade.batch.jobs import Job, JobResult, render_job


def crash_once(job: Job) -> JobResult:
    """Kill this worker the first time the job named in PYSHADE_TEST_CRASH_JOB runs."""
    marker = Path(os.environ["PYSHADE_TEST_CRASH_MARKER"])
    if job.id == os.environ.get("PYSHADE_TEST_CRASH_JOB") and not marker.exists():
        marker.write_text("crashed")
        os._exit(1)
    return render_job(job)


def report_slot(job: Job) -> JobResult:
    """Render the job and name, in the result's backend, this worker's round-robin slot."""
    from dataclasses import replace

    from pyshade.batch.worker_devices import current_slot

    result = render_job(job)
    return replace(result, backend=f"{result.backend}@slot{current_slot()}")


def count_attempts(job: Job) -> JobResult:
    """Append the job's id to the file PYSHADE_TEST_ATTEMPTS names, then render it."""
    with open(os.environ["PYSHADE_TEST_ATTEMPTS"], "a") as attempts:
        attempts.write(job.id + "\n")
    return render_job(job)
