"""The Pareto front of time against error, with timing noise counted as ties.

Two settings' frame times are a tie when one's median lies inside the other's 95 %
interval: the measurement cannot tell them apart. Setting a beats setting b when their
times tie and a is strictly more accurate, or when a is faster (lower median, no tie)
and at least as accurate. The front holds the settings no setting on the front beats
(see :func:`front`): a user picking from it never takes a setting that is slower *and*
less accurate than another, and never loses accuracy to a speed-up that is only noise.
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


def ties(a: Timed, b: Timed) -> bool:
    """Whether the two frame times are within the noise: a median inside the other's
    interval."""
    return a.frame.contains(b.frame.median) or b.frame.contains(a.frame.median)


def beats(a: Timed, b: Timed, metric: Metric) -> bool:
    """Whether a is tied in time and more accurate, or faster and at least as accurate."""
    error_a, error_b = a.error(metric), b.error(metric)
    if ties(a, b):
        return error_a < error_b
    return a.frame.median < b.frame.median and error_a <= error_b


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
