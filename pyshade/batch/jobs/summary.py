"""What a batch did, counted as its jobs finish, and the progress bar drawn from it."""

from __future__ import annotations

import sys
from dataclasses import dataclass, field

from .job import JobResult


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


def show_progress(summary: BatchSummary, progress: bool) -> None:
    """Redraw the bar on stderr: rendered, skipped and failed jobs all move it."""
    if not progress:
        return
    done = summary.rendered + summary.skipped + len(summary.failures)
    filled = int(30 * done / max(summary.total, 1))
    print(f"\r[{'#' * filled}{'.' * (30 - filled)}] {done}/{summary.total} "
          f"({len(summary.failures)} failed)", end="", file=sys.stderr, flush=True)
