"""Every basic GLSL type through glsl_eval: integers and booleans exact, floats bit for bit,
matrices rows first, arrays, out/inout parameters; shapes that do not fit are refused.

The GLSL functions here are one line each and their answers are computed independently:
integer arithmetic wraps as two's complement (Python's own integers masked to 32 bits),
float results are compared by their bits (``struct``), matrices by NumPy's ``@``.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

from pyshade.compare.glsl_eval import GlslTypeError, run_glsl_function
from pyshade.compare.glsl_eval.types import from_words, parse_type, to_words

HERE = Path(__file__).parent / "glsl"


def _run(backend: str, name: str, returns: str, **arguments: tuple[str, object]) -> np.ndarray:
    return run_glsl_function("types.glsl", name, returns, arguments, backend=backend, near=HERE)


def test_int_arithmetic_is_exact_and_wraps(backend: str) -> None:
    a = np.array([0, 1, -1, 2 ** 31 - 1, -(2 ** 31), 123456789, -987654321], np.int64)
    b = np.array([0, 2, -3, 1, -1, 1000, 7], np.int64)
    gpu = _run(backend, "int_mad", "int", a=("int", a), b=("int", b))
    # a * b + 3 in 32-bit two's complement, worked out with Python's unbounded integers.
    expected = [((int(x) * int(y) + 3 + 2 ** 31) % 2 ** 32) - 2 ** 31
                for x, y in zip(a, b, strict=True)]
    assert gpu.dtype == np.int32
    assert gpu.tolist() == expected


def test_uint_and_bool_vectors_are_exact(backend: str) -> None:
    u = np.array([[0, 1, 2 ** 32 - 1], [7, 2 ** 31, 5]], np.uint64)
    flags = np.array([[True, False], [False, False]])
    gpu = _run(backend, "uint_shift", "uvec3", u=("uvec3", u))
    assert gpu.dtype == np.uint32
    assert gpu.tolist() == [[(int(x) << 1) & 0xFFFFFFFF for x in row] for row in u]
    any_ = _run(backend, "either", "bool", flags=("bvec2", flags))
    assert any_.dtype == np.bool_ and any_.tolist() == [True, False]
    not_ = _run(backend, "negated", "bvec2", flags=("bvec2", flags))
    assert not_.tolist() == [[False, True], [True, True]]


def test_ivec_arguments_and_results(backend: str) -> None:
    v = np.array([[1, -2, 3, -4], [2 ** 31 - 1, 0, -5, 6]])
    gpu = _run(backend, "ivec_abs_sum", "ivec2", v=("ivec4", v))
    assert gpu.tolist() == [[3, 7], [2 ** 31 - 1, 11]]


def test_floats_come_back_bit_for_bit(backend: str) -> None:
    # Values an 8-bit or half-float path would mangle: subnormal-adjacent, huge, -0, and
    # the largest float below 1; the identity function must return every bit.
    values = np.array([1.0, -0.0, np.nextafter(np.float32(1), np.float32(0)), 3.4e38,
                       1.17549435e-38, -2.5e-7, np.pi], np.float32)
    gpu = _run(backend, "identity", "float", x=("float", values))
    assert [struct.pack("<f", v) for v in gpu] == [struct.pack("<f", v) for v in values]


def test_square_and_non_square_matrices_are_rows_first(backend: str, rng: np.random.Generator
                                                       ) -> None:
    m3 = rng.normal(size=(20, 3, 3)).astype(np.float32)
    v3 = rng.normal(size=(20, 3)).astype(np.float32)
    gpu = _run(backend, "mat3_times", "vec3", m=("mat3", m3), v=("vec3", v3))
    np.testing.assert_allclose(gpu, np.einsum("nij,nj->ni", m3.astype(np.float64), v3),
                               atol=1e-5)
    # mat2x3: 2 columns, 3 rows, so NumPy's (N, 3, 2); GLSL's m[c][r] is a[n, r, c].
    m23 = rng.normal(size=(20, 3, 2)).astype(np.float32)
    column = _run(backend, "second_column", "vec3", m=("mat2x3", m23))
    assert np.array_equal(column, m23[:, :, 1])
    transposed = _run(backend, "transposed", "mat3x2", m=("mat2x3", m23))
    assert transposed.shape == (20, 2, 3) and np.array_equal(transposed,
                                                             np.swapaxes(m23, 1, 2))
    m4 = rng.normal(size=(5, 4, 4)).astype(np.float32)
    assert np.array_equal(_run(backend, "mat4_identity", "mat4", m=("mat4", m4)), m4)


def test_a_column_major_array_is_refused_with_the_transpose_named() -> None:
    with pytest.raises(GlslTypeError, match=r"mat2x3 has 3 rows and 2 columns.*np\.swapaxes"):
        to_words(parse_type("mat2x3", "m"), np.zeros((4, 2, 3)), "argument 'm'")


def test_fixed_size_arrays_in_and_out(backend: str, rng: np.random.Generator) -> None:
    values = rng.normal(size=(30, 8)).astype(np.float32)
    total = _run(backend, "sum8", "float", a=("float[8]", values))
    np.testing.assert_allclose(total, values.astype(np.float64).sum(axis=1), atol=1e-5)
    vectors = rng.normal(size=(30, 2, 3)).astype(np.float32)
    swapped = _run(backend, "swap_pair", "vec3[2]", p=("vec3[2]", vectors))
    assert np.array_equal(swapped, vectors[:, ::-1])


def test_out_and_inout_parameters_come_back_beside_the_result(backend: str) -> None:
    x = np.array([1.5, -2.0, 0.25], np.float32)
    count = np.array([1, 2, 3])
    result = _run(backend, "split", "float", x=("float", x), whole=("out int", None),
                  count=("inout int", count))
    assert result.tolist() == [0.5, 0.0, 0.25]  # fract
    assert result.outputs["whole"].tolist() == [1, -2, 0]  # floor
    assert result.outputs["count"].tolist() == [2, 3, 4]
    assert result.stage == "fragment"


def test_a_void_function_returns_its_out_parameters(backend: str) -> None:
    result = _run(backend, "minmax", "void", a=("vec2", [[3.0, -1.0], [2.0, 2.0]]),
                  low=("out float", None), high=("out float", None))
    assert result.outputs["low"].tolist() == [-1.0, 2.0]
    assert result.outputs["high"].tolist() == [3.0, 2.0]


def test_a_struct_is_built_with_call(backend: str) -> None:
    result = run_glsl_function(
        "types.glsl", "", "float",
        {"weight": ("float", [2.0, 3.0]), "x": ("vec2", [[1, 2], [3, 4]])},
        call="weighted_sum(Weighted(weight, x))", backend=backend, near=HERE)
    assert result.tolist() == [6.0, 21.0]


@pytest.mark.parametrize("glsl_type, rows", [
    ("float", np.zeros(3)), ("ivec3", np.zeros((3, 3), int)), ("mat4x2", np.zeros((3, 2, 4))),
    ("bool[5]", np.zeros((3, 5), bool)), ("uvec2[3]", np.zeros((3, 3, 2), np.uint32)),
])
def test_words_round_trip(glsl_type: str, rows: np.ndarray, rng: np.random.Generator) -> None:
    glsl = parse_type(glsl_type, "t")
    values = rng.integers(0, 100, size=rows.shape).astype(rows.dtype)
    back = from_words(glsl, to_words(glsl, values, "t"))
    assert back.shape == rows.shape and np.array_equal(back, values)


@pytest.mark.parametrize("glsl_type, values, message", [
    ("int", [1.5], "whole numbers"),
    ("uint", [-1], "0..4294967295"),
    ("int", [2 ** 31], "-2147483648..2147483647"),
    ("float[4]", np.zeros((2, 3)), r"shape \(N, 4\)"),
])
def test_values_that_would_change_on_the_way_are_refused(glsl_type: str, values: object,
                                                         message: str) -> None:
    with pytest.raises(GlslTypeError, match=message):
        to_words(parse_type(glsl_type, "x"), values, "argument 'x'")


def test_unknown_types_name_the_ones_that_work() -> None:
    with pytest.raises(GlslTypeError, match=r"not a GLSL type .* mat2-4 .*call="):
        parse_type("dvec3", "argument 'x'")
