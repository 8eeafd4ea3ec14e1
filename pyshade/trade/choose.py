"""Choosing a setting by error budget, deterministically.

From the scene's Pareto front (for the budget's metric) keep the points whose error is
within the budget. Order them by median frame time; the fastest is the first candidate.
Every other kept point whose time ties the fastest one's (one median inside the other's
95 % interval: the intervals overlap across a median) is as fast as far as the
measurement can tell, and among those the most accurate wins (then the faster median,
then the label, so equal inputs always give one answer). Overlap of the tails alone is
not enough: on a loaded machine a fast setting's interval can reach five times its
median, and would hand the choice to a far slower one. The runner-up
is the best of the rest by the same rule. Given the same measurements, in any order, the
choice is the same.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from ..errors import PyshadeError
from .measure import Measurement
from .metrics import Metric
from .pareto import front, ties


@dataclass(frozen=True)
class Choice:
    """The chosen measurement, the runner-up (None: nothing else met the budget), the
    front it was chosen from and every measurement behind it."""

    measurement: Measurement
    runner_up: Measurement | None
    front: tuple[Measurement, ...]
    candidates: tuple[Measurement, ...]
    max_error: float
    metric: Metric

    def summary(self) -> str:
        """What was chosen, its error and time with its interval, and the runner-up."""
        m = self.measurement
        lines = [f"chose {m.setting.label()}: {self.metric} error "
                 f"{m.error(self.metric):.4g} (budget {self.max_error:g}), frame "
                 f"{m.frame} ms (median [95 % interval]), out of {len(self.candidates)} "
                 f"measured settings ({len(self.front)} on the front)"]
        if self.runner_up is None:
            lines.append("runner-up: none (no other front setting meets the budget)")
        else:
            r = self.runner_up
            lines.append(f"runner-up: {r.setting.label()}: {self.metric} error "
                         f"{r.error(self.metric):.4g}, frame {r.frame} ms")
        return "\n".join(lines)


def _rank(pool: Sequence[Measurement], metric: Metric) -> Measurement:
    """The fastest of ``pool``, or a more accurate one timed within its interval."""
    fastest = min(pool, key=lambda m: (m.frame_ms, m.error(metric), m.setting.label()))
    tied = [m for m in pool if ties(m, fastest)]
    return min(tied, key=lambda m: (m.error(metric), m.frame_ms, m.setting.label()))


def choose(measured: Sequence[Measurement], max_error: float,
           metric: Metric = "mean") -> Choice:
    """The choice for one scene's measurements (see the module's rule)."""
    if not max_error > 0:
        raise PyshadeError(f"max_error must be positive, got {max_error!r}")
    usable = [m for m in measured if not math.isnan(m.error(metric))]
    if not usable:
        raise PyshadeError(f"no setting was measured with the {metric} metric")
    ordered = sorted(usable, key=lambda m: (m.setting.label(), m.frame_ms))
    on_front = [ordered[i] for i in front(ordered, metric)]
    within = [m for m in on_front if m.error(metric) <= max_error]
    if not within:
        best = min(ordered, key=lambda m: (m.error(metric), m.frame_ms, m.setting.label()))
        raise PyshadeError(
            f"no measured setting keeps the {metric} error within {max_error:g}; the most "
            f"accurate, {best.setting.label()}, has {best.error(metric):.4g}. Raise the "
            "budget or the image size")
    chosen = _rank(within, metric)
    rest = [m for m in within if m is not chosen]
    return Choice(chosen, _rank(rest, metric) if rest else None, tuple(on_front),
                  tuple(measured), max_error, metric)
