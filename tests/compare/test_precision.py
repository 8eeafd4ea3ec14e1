"""ulp_error counts float32 steps (checked against NumPy's nextafter walk) and
assert_glsl_close reports the worst row with its inputs, values, ULPs and stage."""

from __future__ import annotations

import numpy as np
import pytest

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.testing import assert_glsl_close, ulp_error


@pytest.mark.parametrize("start", [1.0, -3.5, 1e-30, 6.0e37, 0.75])
def test_ulp_error_counts_the_float32_steps_between_two_values(start: float) -> None:
    a = np.float32(start)
    walked = a
    for steps in range(1, 6):
        walked = np.nextafter(walked, np.float32(np.inf) if start > 0 else np.float32(-np.inf))
        assert ulp_error(walked, a) == steps


def test_ulp_error_of_special_values() -> None:
    assert ulp_error(np.nan, np.nan) == 0 and ulp_error(1.0, np.nan) == np.inf
    assert ulp_error(np.inf, np.inf) == 0 and ulp_error(0.0, -0.0) == 0
    assert ulp_error(1.0 + 2 ** -24, 1.0) == pytest.approx(0.5)  # a float64 twin's half step


def test_the_report_names_the_worst_row_its_inputs_and_the_stage(backend: str) -> None:
    x = np.array([1.0, 2.0, 3.0, 4.0], np.float32)
    gpu = run_glsl_function("math/safe_pow.glsl", "safe_pow", "float",
                            {"c": ("float", x), "f": ("float", np.full(4, 2.0))},
                            backend=backend, stage="vertex")
    expected = x.astype(np.float64) ** 2
    expected[2] += 1e-5  # row 2 is 1e-5 off, about 10.5 ULPs at 9 (float32's step there is 2**-20)
    expected[1] += 1e-6  # row 1 is 1e-6 off, about 2.1 ULPs at 4 (a step of 2**-21)
    with pytest.raises(AssertionError) as info:
        assert_glsl_close(gpu, expected, ulp=1, inputs={"c": x, "f": ("float", np.full(4, 2.0))})
    report = str(info.value)
    assert "2 of 4 rows differ (ran in the vertex stage)" in report
    assert "worst row 2:" in report and "input c = 3.0" in report
    assert "actual   = 9.0" in report and "expected = 9.00001" in report
    assert f"{ulp_error(np.float32(9), 9 + 1e-5).item():.4g} ULP, 1e-05 absolute" in report
    assert_glsl_close(gpu, expected, ulp=100)  # within 100 ULPs everywhere
    assert_glsl_close(gpu, expected, atol=1.1e-5)


def test_integers_must_be_equal() -> None:
    assert_glsl_close(np.array([1, 2, 3]), [1, 2, 3])
    with pytest.raises(AssertionError, match=r"(?s)1 of 3 rows differ.*worst row 1:.*actual   = 5"
                       r".*expected = 2"):
        assert_glsl_close(np.array([1, 5, 3]), np.array([1, 2, 3]))


def test_vector_rows_fail_as_a_whole_and_shapes_must_agree() -> None:
    actual = np.zeros((3, 2), np.float32)
    expected = np.zeros((3, 2))
    expected[1, 1] = 1.0
    with pytest.raises(AssertionError, match=r"(?s)1 of 3 rows.*component 1"):
        assert_glsl_close(actual, expected, atol=0.5)
    with pytest.raises(AssertionError, match="shapes differ"):
        assert_glsl_close(actual, np.zeros((3, 3)))
