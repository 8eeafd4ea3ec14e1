"""Jobs on Dask: a local cluster of worker processes, or the scheduler at an address
(imported only when Dask is used)."""

from __future__ import annotations

import functools
import os
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from ...errors import PyshadeError
from .job import Job, JobFailed, Placement, Runner, attempt, error_text, warm_up
from .summary import BatchSummary, show_progress

# How long a --scheduler address may take to answer before the batch gives up.
SCHEDULER_TIMEOUT_S = 5


def _distributed() -> Any:
    """The dask.distributed module, or one error saying how to install it."""
    try:
        import dask.distributed
    except ImportError:
        raise PyshadeError("Dask is not installed: pip install 'pyshade[dask]'") from None
    return dask.distributed


@contextmanager
def scheduler_client(scheduler: str) -> Iterator[Any]:
    """A Dask client of the scheduler at ``scheduler``, or one clear error within
    SCHEDULER_TIMEOUT_S seconds (Dask's own default waits 30 s, then raises a traceback);
    closed on leaving."""
    distributed = _distributed()
    try:
        client = distributed.Client(scheduler, timeout=f"{SCHEDULER_TIMEOUT_S}s")
    except OSError as exc:
        reason = str(exc).strip() or type(exc).__name__
    except Exception as exc:  # a malformed address, or something that is not a scheduler
        reason = f"{type(exc).__name__}: {str(exc).strip()[:120]}"
    else:
        try:
            yield client
        finally:
            client.close()
        return
    raise PyshadeError(f"no Dask scheduler answered at {scheduler} ({reason}); start one "
                       "with `dask scheduler` and pass the address it prints "
                       "(tcp://HOST:8786)")


@contextmanager
def local_cluster_client(workers: int, placement: Placement) -> Iterator[Any]:
    """A client of a new local cluster of ``workers`` single-threaded processes, each
    given its backend or device by a worker plugin; cluster and client closed on
    leaving."""
    distributed = _distributed()
    cluster = distributed.LocalCluster(n_workers=max(workers, 1), threads_per_worker=1,
                                       processes=True, dashboard_address=None)
    try:
        client = distributed.Client(cluster)
        try:
            from ..dask_workers import BackendPlugin

            client.register_plugin(BackendPlugin(placement.devices, placement.backend))
            yield client
        finally:
            client.close()
    finally:
        cluster.close()


def run_dask(client: Any, todo: list[Job], summary: BatchSummary, retries: int,
             progress: bool, runner: Runner) -> None:
    """Run ``todo`` on the client's workers (Dask retries a job up to ``retries`` times;
    bad input is not retried), counting into ``summary`` as jobs finish."""
    as_completed = _distributed().as_completed
    client.run(warm_up)
    futures = client.map(functools.partial(attempt, runner), todo, retries=retries,
                         pure=False, key=[f"pyshade-{job.id}-{os.getpid()}" for job in todo])
    jobs_by_key = {future.key: job for future, job in zip(futures, todo, strict=True)}
    for future in as_completed(futures):
        job = jobs_by_key[future.key]
        try:
            result = future.result()
        except Exception as exc:
            summary.failures[job.id] = error_text(exc)
            show_progress(summary, progress)
            continue
        if isinstance(result, JobFailed):
            summary.failures[job.id] = result.error
        else:
            summary.add(result)
        show_progress(summary, progress)
