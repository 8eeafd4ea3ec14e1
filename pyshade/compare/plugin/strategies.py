"""hypothesis strategies for GLSL values, and a check that holds a GLSL function to its
NumPy twin on generated batches (importable as ``pyshade.testing.strategies``).

Each strategy draws one row's value as NumPy gives it to glsl_eval: a float, a tuple of
K floats for a vector, a (rows, columns) nested tuple for a matrix. :func:`batch` draws a
list of rows, one dict per row, and hands the function the columns; hypothesis shrinks a
failing batch to the fewest, simplest rows that still fail, so the report shows the
smallest input that breaks the function. Floats are float32 values (``width=32``), as the
GPU will read them.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import numpy.typing as npt
from hypothesis import given, settings
from hypothesis import strategies as st

from ..precision import assert_glsl_close

Row = Mapping[str, Any]


def float32(min_value: float = -1e3, max_value: float = 1e3, *, finite: bool = True,
            subnormal: bool = False) -> st.SearchStrategy[float]:
    """A float32 value in [min_value, max_value]; ``finite=False`` adds inf and NaN (the
    bounds then go: hypothesis cannot bound a range that holds NaN). Subnormal values are
    left out unless ``subnormal``: GLSL lets a GPU flush them to zero (llvmpipe does), so
    the same input would mean 1.4e-45 to the twin and 0 to the shader."""
    if not finite:
        return st.floats(width=32, allow_subnormal=subnormal)
    return st.floats(min_value, max_value, width=32, allow_nan=False, allow_infinity=False,
                     allow_subnormal=subnormal)


def vec(size: int, min_value: float = -1e3, max_value: float = 1e3, *,
        min_norm: float = 0.0, finite: bool = True) -> st.SearchStrategy[tuple[float, ...]]:
    """A vecN: ``size`` float32 components, its length at least ``min_norm``."""
    values = st.tuples(*[float32(min_value, max_value, finite=finite)] * size)
    if min_norm > 0:
        values = values.filter(lambda v: bool(np.linalg.norm(v) >= min_norm))
    return values


def vec2(**options: Any) -> st.SearchStrategy[tuple[float, ...]]:
    return vec(2, **options)


def vec3(**options: Any) -> st.SearchStrategy[tuple[float, ...]]:
    """A vec3, as ``vec3(min_norm=1e-3, finite=True)`` (see :func:`vec`)."""
    return vec(3, **options)


def vec4(**options: Any) -> st.SearchStrategy[tuple[float, ...]]:
    return vec(4, **options)


def unit_vec3() -> st.SearchStrategy[tuple[float, ...]]:
    """A unit vec3: a vector of length at least 1e-3 divided by its length (in float64,
    then rounded to float32, so its length is 1 within float32's rounding)."""
    return vec(3, -1.0, 1.0, min_norm=1e-3).map(
        lambda v: tuple(float(x) for x in (np.asarray(v) / np.linalg.norm(v)).astype(np.float32)))


def colour(channels: int = 3) -> st.SearchStrategy[tuple[float, ...]]:
    """An RGB (or RGBA with ``channels=4``) colour, each channel in [0, 1]."""
    return vec(channels, 0.0, 1.0)


def matrix(columns: int, rows: int | None = None, min_value: float = -10.0,
           max_value: float = 10.0) -> st.SearchStrategy[tuple[tuple[float, ...], ...]]:
    """A matC / matCxR as glsl_eval takes it: ``rows`` tuples of ``columns`` floats (rows
    first, as written on paper)."""
    row = st.tuples(*[float32(min_value, max_value)] * columns)
    return st.tuples(*[row] * (rows or columns))


def ints(min_value: int = -(2 ** 31), max_value: int = 2 ** 31 - 1) -> st.SearchStrategy[int]:
    return st.integers(min_value, max_value)


def uints(min_value: int = 0, max_value: int = 2 ** 32 - 1) -> st.SearchStrategy[int]:
    return st.integers(min_value, max_value)


def bools() -> st.SearchStrategy[bool]:
    return st.booleans()


def batch(max_rows: int = 64, **columns: st.SearchStrategy[Any]
          ) -> st.SearchStrategy[dict[str, npt.NDArray[Any]]]:
    """A batch of 1 to ``max_rows`` rows, given as one array per column (name ->
    (N, ...)); shrinking drops rows and simplifies values."""
    rows = st.lists(st.fixed_dictionaries(columns), min_size=1, max_size=max_rows)
    return rows.map(lambda drawn: {name: np.asarray([row[name] for row in drawn])
                                   for name in columns})


def check_against_twin(glsl_function: Callable[..., Any], include: str, function: str,
                       returns: str, twin: Callable[..., npt.ArrayLike], *,
                       ulp: float | None = None, atol: float = 0.0, rtol: float = 0.0,
                       max_rows: int = 64, max_examples: int = 30,
                       **arguments: tuple[str, st.SearchStrategy[Any]]) -> None:
    """Hold ``function`` of ``include`` to ``twin`` on generated batches: each example is
    one batch (``arguments``: name -> (GLSL type, strategy of one row's value)) run in
    one GPU call through ``glsl_function`` (the plugin's fixture) and once through
    ``twin(**columns)``, compared by :func:`assert_glsl_close`. A failure is shrunk to the
    smallest failing batch, which hypothesis prints."""
    types = {name: glsl_type for name, (glsl_type, _) in arguments.items()}
    generated = batch(max_rows, **{name: strategy for name, (_, strategy) in arguments.items()})

    @settings(max_examples=max_examples, deadline=None, database=None)
    @given(generated)
    def agrees(columns: dict[str, npt.NDArray[Any]]) -> None:
        gpu = glsl_function(include, function, returns,
                            **{name: (types[name], columns[name]) for name in arguments})
        assert_glsl_close(gpu, twin(**columns), ulp=ulp, atol=atol, rtol=rtol,
                          inputs=columns, name=function)

    agrees()


__all__ = ["batch", "bools", "check_against_twin", "colour", "float32", "ints", "matrix",
           "uints", "unit_vec3", "vec", "vec2", "vec3", "vec4"]
