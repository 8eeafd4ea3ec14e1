"""A job runner for tests that kills its worker process once (importable by spawned
worker processes, which unpickle it by module name)."""

from __future__ import annotations

import os
from pathlib import Path

from pyshade.jobs import Job, JobResult, render_job


def crash_once(job: Job) -> JobResult:
    """Kill this worker the first time the job named in PYSHADE_TEST_CRASH_JOB runs."""
    marker = Path(os.environ["PYSHADE_TEST_CRASH_MARKER"])
    if job.id == os.environ.get("PYSHADE_TEST_CRASH_JOB") and not marker.exists():
        marker.write_text("crashed")
        os._exit(1)
    return render_job(job)
