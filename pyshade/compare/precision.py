"""How far a GPU's float32 results are from their expected values, in ULPs, and an
assertion that reports the worst row.

An ULP here is float32's spacing at the expected value e: ulp(e) = spacing(float32(|e|)),
the gap from |e| to the next float32 away from zero. The error of an actual value a is
|a - e| / ulp(e), a fraction when e is a float64 twin's value, the count of float32 steps
between them when e is a float32 of the same binade. Near zero the spacing is tiny (the
smallest subnormal at 0), which is why a comparison also takes an absolute tolerance.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import numpy.typing as npt


def ulp_error(actual: npt.ArrayLike, expected: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """|actual - expected| / spacing(float32(|expected|)), elementwise.

    Both NaN counts 0, one NaN infinity; equal infinities 0.

    >>> ulp_error(np.float32(1.0) + np.float32(2 ** -23), 1.0).item()
    1.0
    """
    a = np.asarray(actual, np.float64)
    e = np.asarray(expected, np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        spacing = np.spacing(np.abs(e).astype(np.float32)).astype(np.float64)
        error = np.abs(a - e) / spacing
    same = (a == e) | (np.isnan(a) & np.isnan(e))
    error = np.where(same, 0.0, error)
    return np.where(np.isnan(error), np.inf, error)


def assert_glsl_close(actual: npt.ArrayLike, expected: npt.ArrayLike, *,
                      ulp: float | None = None, atol: float = 0.0, rtol: float = 0.0,
                      inputs: Mapping[str, Any] | None = None, name: str = "GLSL") -> None:
    """Fail unless every row of ``actual`` matches ``expected``.

    A float component passes when |a - e| <= atol + rtol |e|, or when ``ulp`` is given and
    its error is at most ``ulp`` ULPs (:func:`ulp_error`); with no tolerance it must be
    equal. Integers and booleans must be equal. The first axis is the row; a row fails when
    any of its components does. The message gives how many rows failed, and for the worst
    (most ULPs off, for integers the first): its index, its inputs (``inputs``: name ->
    the arrays the function was given), both values and the error in ULPs and absolute,
    and the stage that ran it when ``actual`` is a glsl_eval result.
    """
    a_array = np.asarray(actual)
    e_array = np.asarray(expected)
    if a_array.shape != e_array.shape:
        e_array = np.broadcast_to(e_array, a_array.shape) if e_array.size == 1 else e_array
    if a_array.shape != e_array.shape:
        raise AssertionError(f"{name}: shapes differ, actual {a_array.shape} vs expected "
                             f"{e_array.shape}")
    rows = a_array.shape[0] if a_array.ndim else 1
    a2 = a_array.reshape(rows, -1)
    e2 = e_array.reshape(rows, -1)
    floating = a2.dtype.kind == "f" or e2.dtype.kind == "f"
    if floating:
        a64, e64 = a2.astype(np.float64), e2.astype(np.float64)
        ulps = ulp_error(a64, e64)
        with np.errstate(invalid="ignore"):
            absolute = np.abs(a64 - e64)
            ok = (absolute <= atol + rtol * np.abs(e64)) | (ulps == 0)
        if ulp is not None:
            ok |= ulps <= ulp
        row_ulps = np.where(ok, 0.0, ulps).max(axis=1)
    else:
        ok = a2 == e2
        row_ulps = (~ok).any(axis=1).astype(np.float64)
    failed = ~ok.all(axis=1)
    if not failed.any():
        return
    worst = int(np.argmax(np.where(failed, row_ulps, -1.0)))
    lines = [f"{name}: {int(failed.sum())} of {rows} rows differ"
             + (f" (ran in the {actual.stage} stage)" if hasattr(actual, "stage") else "")
             + f"; allowed ulp={ulp}, atol={atol:g}, rtol={rtol:g}",
             f"worst row {worst}:"]
    for key, values in (inputs or {}).items():
        value = values[1] if isinstance(values, tuple) else values
        lines.append(f"  input {key} = {_row(value, worst)}")
    lines += [f"  actual   = {_row(a_array, worst)}", f"  expected = {_row(e_array, worst)}"]
    if floating:
        component = int(np.argmax(np.where(ok[worst], -1.0, ulps[worst])))
        lines.append(f"  error    = {ulps[worst, component]:.4g} ULP, "
                     f"{absolute[worst, component]:.4g} absolute (component {component})")
    raise AssertionError("\n".join(lines))


def _row(values: Any, row: int) -> str:
    array = np.asarray(values)
    value = array if array.ndim == 0 else array[row]
    if value.ndim == 0:
        return repr(value.item())
    return np.array2string(value, precision=9, separator=", ")
