"""The Pareto front of time against error, with timing noise counted as ties.

Setting a beats setting b when a's error is no larger and a is faster, where "faster"
means a's 95 % frame-time interval lies wholly below b's. When the two intervals overlap
the times are a tie, and then a beats b only with a strictly smaller error. The front
holds the settings no setting on the front beats (see :func:`front`): a user picking from
it never takes a setting that is slower *and* less accurate than another, and never
loses accuracy to a speed-up that is only noise.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Protocol

from .metrics import Metric
from .timing import Interval


class Timed(Protocol):
    """What the front needs of a measurement."""

    @property
    def frame(self) -> Interval: ...

    def error(self, metric: Metric) -> float: ...


def beats(a: Timed, b: Timed, metric: Metric) -> bool:
    """Whether a is at least as accurate and clearly faster, or tied in time and more
    accurate."""
    error_a, error_b = a.error(metric), b.error(metric)
    if a.frame.overlaps(b.frame):
        return error_a < error_b
    return a.frame.high < b.frame.low and error_a <= error_b


def front(points: Sequence[Timed], metric: Metric) -> list[int]:
    """Indices of the front, fastest (by median) first; points whose ``metric`` was not
    measured (NaN) take no part.

    Ties do not chain: a point leaves the front only when a point *on the front* beats
    it. Taking the points from the most accurate down (then by median time), each joins
    the front unless one already on it beats it. Without this, a cheap setting could be
    removed by a slightly slower tie that is itself removed by a slower tie, and so on
    up to a setting many times slower than the first.
    """
    measured = [i for i, p in enumerate(points) if not math.isnan(p.error(metric))]
    kept: list[int] = []
    for i in sorted(measured, key=lambda i: (points[i].error(metric), points[i].frame.median)):
        if not any(beats(points[j], points[i], metric) for j in kept):
            kept.append(i)
    return sorted(kept, key=lambda i: (points[i].frame.median, points[i].error(metric)))
