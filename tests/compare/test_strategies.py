"""pyshade.testing.strategies draws GLSL values within their promises, and
check_against_twin finds, and shrinks to, a disagreement planted in a twin."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings

from pyshade.reference import lighting as ref
from pyshade.testing import strategies as gst


@settings(max_examples=60, deadline=None, database=None)
@given(gst.vec3(min_norm=1e-3), gst.unit_vec3(), gst.colour(4), gst.matrix(2, 3), gst.ints(),
       gst.uints())
def test_strategies_keep_their_promises(v: tuple[float, ...], unit: tuple[float, ...],
                                        rgba: tuple[float, ...], m: tuple, i: int, u: int
                                        ) -> None:
    assert len(v) == 3 and np.linalg.norm(v) >= 1e-3 and np.all(np.isfinite(v))
    assert all(np.float32(x) == x for x in v)  # float32 values, as the GPU reads them
    assert abs(np.linalg.norm(np.float64(unit)) - 1) < 1e-6
    assert len(rgba) == 4 and all(0 <= c <= 1 for c in rgba)
    assert np.asarray(m).shape == (3, 2)  # rows first: mat2x3 has 3 rows, 2 columns
    assert -(2 ** 31) <= i < 2 ** 31 and 0 <= u < 2 ** 32


@settings(max_examples=20, deadline=None, database=None)
@given(gst.batch(max_rows=8, s=gst.vec3(), f=gst.float32(0, 10)))
def test_a_batch_is_one_array_per_column(columns: dict[str, np.ndarray]) -> None:
    n = len(columns["s"])
    assert 1 <= n <= 8 and columns["s"].shape == (n, 3) and columns["f"].shape == (n,)


def test_check_against_twin_passes_for_lambert(glsl_function) -> None:
    gst.check_against_twin(glsl_function, "lighting/lambert.glsl", "lambert", "float",
                           lambda s, m: ref.lambert(s.astype(np.float64), m), atol=2e-6,
                           s=("vec3", gst.vec3(min_norm=1e-2)),
                           m=("vec3", gst.vec3(min_norm=1e-2)))


def test_check_against_twin_shrinks_a_planted_bug_to_a_small_batch(glsl_function) -> None:
    def wrong(s: np.ndarray, m: np.ndarray) -> np.ndarray:
        right = ref.lambert(s.astype(np.float64), m)
        return np.where(s[:, 0] > 1.0, right + 0.5, right)  # off wherever s.x > 1

    with pytest.raises(AssertionError) as info:
        gst.check_against_twin(glsl_function, "lighting/lambert.glsl", "lambert", "float",
                               wrong, atol=2e-6, max_examples=100,
                               s=("vec3", gst.vec3(min_norm=1e-2)),
                               m=("vec3", gst.vec3(min_norm=1e-2)))
    report = str(info.value)
    assert "1 of 1 rows differ" in report  # shrunk to a single row
    assert "worst row 0:" in report and "input s = " in report
