"""Jobs on a pool of local worker processes (spawned, each with its own GL context): a
failing job is retried a bounded number of times, and the jobs of a worker that dies go
to a fresh pool."""

from __future__ import annotations

import functools
import multiprocessing
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field

from .job import Job, JobFailed, JobResult, Placement, Runner, attempt, error_text
from .summary import BatchSummary, show_progress


@dataclass
class _Queue:
    """The jobs still to run, with how often each was tried; a job that failed is queued
    again while it has retries left, else reported in the summary."""

    jobs: list[Job]
    retries: int
    summary: BatchSummary
    attempts: dict[str, int] = field(default_factory=dict)

    def take(self) -> Job:
        job = self.jobs.pop(0)
        self.attempts[job.id] = self.attempts.get(job.id, 0) + 1
        return job

    def again(self, job: Job, error: str) -> None:
        if self.attempts[job.id] <= self.retries:
            self.summary.retried += 1
            self.jobs.append(job)
        else:
            self.summary.failures[job.id] = error


def run_local(todo: list[Job], summary: BatchSummary, workers: int, retries: int,
              progress: bool, runner: Runner, placement: Placement) -> None:
    """Run ``todo`` on ``workers`` processes, counting into ``summary``."""
    from ..worker_devices import start_local_worker

    queue = _Queue(list(todo), retries, summary)
    context = multiprocessing.get_context("spawn")  # no GL state crosses a fork
    slots = context.Value("i", 0)  # the round robin over devices, across pool restarts
    while queue.jobs:
        pool = ProcessPoolExecutor(max_workers=max(workers, 1), mp_context=context,
                                   initializer=start_local_worker,
                                   initargs=(slots, placement.devices, placement.backend))
        broken = False
        try:
            broken = _run_pool(pool, queue, workers, progress, runner)
        finally:
            pool.shutdown(wait=not broken, cancel_futures=True)


def _run_pool(pool: ProcessPoolExecutor, queue: _Queue, workers: int, progress: bool,
              runner: Runner) -> bool:
    """Keep up to two jobs per worker in flight on ``pool`` until the queue is empty;
    True when the pool broke (a worker died), its jobs in flight queued again."""
    run = functools.partial(attempt, runner)
    summary = queue.summary
    running: dict[Future[JobResult | JobFailed], Job] = {}
    while queue.jobs or running:
        while queue.jobs and len(running) < 2 * max(workers, 1):
            job = queue.take()
            running[pool.submit(run, job)] = job
        finished, _ = wait(running, return_when=FIRST_COMPLETED)
        broken = False
        for future in finished:
            job = running.pop(future)
            try:
                result = future.result()
            except BrokenProcessPool:
                broken = True
                queue.again(job, "its worker died")
                continue
            except Exception as exc:
                queue.again(job, error_text(exc))
                continue
            if isinstance(result, JobFailed):
                summary.failures[job.id] = result.error
            else:
                summary.add(result)
        if broken:
            # Every job in flight on a broken pool is rescheduled on a new one.
            for job in running.values():
                queue.again(job, "its worker died")
            running.clear()
        # Rendered, skipped and failed jobs all move the bar.
        show_progress(summary, progress)
        if broken:
            return True
    return False
