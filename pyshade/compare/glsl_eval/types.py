"""GLSL's basic types as NumPy arrays and as raw 32-bit words.

Every value crosses between NumPy and the GPU as unsigned 32-bit words, so nothing is
converted on the way: a float's bits go through ``floatBitsToUint`` / ``uintBitsToFloat``,
an int's and a uint's bits as they are (GLSL's int(uint) keeps the bit pattern), a bool
as 0 or 1. Integers and booleans come back exact, floats bit for bit.

NumPy shapes, per row (the first axis is the row, one function call each):

- scalars ``float int uint bool``: (N,)
- vectors ``vecK ivecK uvecK bvecK``: (N, K)
- matrices ``matC`` / ``matCxR`` (C columns, R rows): (N, R, C), rows first as the matrix is
  written on paper, so ``a[i] @ v`` is GLSL's ``m * v``; GLSL's ``m[c][r]`` is ``a[i, r, c]``
- arrays ``T[n]``: (N, n, ...) with T's shape after n.

The words of a row are GLSL's order: matrices column by column, arrays element by element.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ...errors import PyshadeError

_TYPE = re.compile(r"^(?P<element>float|int|uint|bool|(?P<prefix>[ibu]?)vec(?P<size>[234])"
                   r"|mat(?P<cols>[234])(?:x(?P<rows>[234]))?)(?:\[(?P<array>\d+)\])?$")
_PREFIX_SCALAR = {"": "float", "i": "int", "u": "uint", "b": "bool"}
_DTYPES = {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": np.bool_}
_INTEGER_RANGE = {"int": (-(2 ** 31), 2 ** 31 - 1), "uint": (0, 2 ** 32 - 1)}
BASIC_TYPES = ("float int uint bool vec2-4 ivec2-4 uvec2-4 bvec2-4 mat2-4 matCxR, "
               "and fixed-size arrays of these such as float[8]")


class GlslTypeError(PyshadeError, ValueError):
    """An argument or result whose GLSL type or NumPy array does not fit."""


@dataclass(frozen=True)
class GlslType:
    """One basic GLSL type (or a fixed-size array of one) and its NumPy layout."""

    name: str  # as GLSL writes it: "mat2x3", "float[8]"
    element: str  # the type without the array size
    scalar: str  # float, int, uint or bool
    element_shape: tuple[int, ...]  # () scalar, (K,) vector, (rows, columns) matrix
    array: int | None  # the array's length, None for a plain value

    @property
    def shape(self) -> tuple[int, ...]:
        """The NumPy shape of one row."""
        return self.element_shape if self.array is None else (self.array, *self.element_shape)

    @property
    def words(self) -> int:
        return int(np.prod(self.shape, dtype=np.int64))

    @property
    def dtype(self) -> type[np.generic]:
        return _DTYPES[self.scalar]

    @property
    def is_matrix(self) -> bool:
        return len(self.element_shape) == 2


def parse_type(name: str, what: str) -> GlslType:
    """The GlslType of ``name``; ``what`` names the argument or result in the error."""
    match = _TYPE.match(name.replace(" ", ""))
    if match is None:
        raise GlslTypeError(f"{what}: {name!r} is not a GLSL type glsl_eval can pass; use one "
                            f"of {BASIC_TYPES} (a struct: give its members and build it "
                            "with call=)")
    array = int(match["array"]) if match["array"] else None
    if array == 0:
        raise GlslTypeError(f"{what}: {name!r} has no elements; give an array size of 1 or more")
    shape: tuple[int, ...]
    if match["size"]:
        scalar, shape = _PREFIX_SCALAR[match["prefix"]], (int(match["size"]),)
    elif match["cols"]:
        cols = int(match["cols"])
        scalar, shape = "float", (int(match["rows"] or cols), cols)
    else:
        scalar, shape = match["element"], ()
    return GlslType(name.replace(" ", ""), match["element"], scalar, shape, array)


def to_words(glsl: GlslType, values: npt.ArrayLike, what: str) -> npt.NDArray[np.uint32]:
    """Rows of ``values`` as (N, words) uint32 in GLSL's order (see the module's shapes).

    Scalars and vectors keep glsl_eval's first, lenient form: any array of N * K numbers
    is read as N rows of K. Matrices and arrays must have the full (N, ...) shape.
    """
    array = np.asarray(values)
    if glsl.is_matrix or glsl.array is not None:
        array = _checked_shape(glsl, array, what)
    else:
        array = array.reshape(-1, *glsl.shape) if array.size else array.reshape(0, *glsl.shape)
    typed = _typed(glsl, array, what)
    if glsl.is_matrix:
        typed = np.swapaxes(typed, -1, -2)  # GLSL's words run down each column
    rows = typed.reshape(typed.shape[0], -1)
    if glsl.scalar == "float":
        return np.ascontiguousarray(rows, np.float32).view(np.uint32)
    return np.ascontiguousarray(rows.astype(np.int64) & 0xFFFFFFFF, np.uint32) \
        if glsl.scalar == "int" else np.ascontiguousarray(rows, np.uint32)


def from_words(glsl: GlslType, words: npt.NDArray[np.uint32]) -> npt.NDArray[np.generic]:
    """The inverse of :func:`to_words`: (N, words) uint32 back to NumPy's (N, ...) shape."""
    words = np.ascontiguousarray(words, np.uint32)
    if glsl.scalar == "float":
        values: npt.NDArray[np.generic] = words.view(np.float32)
    elif glsl.scalar == "int":
        values = words.view(np.int32)
    elif glsl.scalar == "bool":
        values = words != 0
    else:
        values = words
    if glsl.is_matrix:
        rows, cols = glsl.element_shape
        lead = (words.shape[0],) if glsl.array is None else (words.shape[0], glsl.array)
        return np.ascontiguousarray(np.swapaxes(values.reshape(*lead, cols, rows), -1, -2))
    return values.reshape(words.shape[0], *glsl.shape)


def _checked_shape(glsl: GlslType, array: npt.NDArray[np.generic], what: str
                   ) -> npt.NDArray[np.generic]:
    if array.shape[1:] == glsl.shape:
        return array
    if array.shape == glsl.shape:
        return array[None]  # a single row
    if glsl.is_matrix and array.shape[-2:] == glsl.element_shape[::-1]:
        rows, cols = glsl.element_shape
        raise GlslTypeError(
            f"{what}: {glsl.name} has {rows} rows and {cols} columns, so each row's matrix "
            f"is ({rows}, {cols}) (rows first, as written on paper); your array's "
            f"{array.shape} holds ({cols}, {rows}) matrices, which is GLSL's column-major "
            "order: pass np.swapaxes(a, -1, -2)")
    raise GlslTypeError(f"{what}: {glsl.name} takes an array of shape (N, "
                        f"{', '.join(map(str, glsl.shape))}), got {array.shape}")


def _typed(glsl: GlslType, array: npt.NDArray[np.generic], what: str
           ) -> npt.NDArray[np.generic]:
    """``array`` as the type's values, refusing integers that would change on the way."""
    if glsl.scalar == "float":
        return array.astype(np.float32)
    if glsl.scalar == "bool":
        return array.astype(np.bool_).astype(np.uint32)
    if array.dtype.kind == "f":
        floats = array.astype(np.float64)
        if not np.all(np.isfinite(floats)) or not np.all(floats == np.round(floats)):
            raise GlslTypeError(f"{what}: {glsl.name} takes whole numbers; round the array "
                                "first (np.round(a).astype(int))")
    low, high = _INTEGER_RANGE[glsl.scalar]
    wide = array.astype(np.int64)
    if wide.size and (wide.min() < low or wide.max() > high):
        raise GlslTypeError(f"{what}: {glsl.name} holds {low}..{high}; the array has values "
                            f"from {wide.min()} to {wide.max()}")
    return wide


def construct(glsl: GlslType, word: list[str]) -> str:
    """The GLSL expression that builds a value of ``glsl`` from its words (uint
    expressions, GLSL's order)."""
    per = int(np.prod(glsl.element_shape, dtype=np.int64))
    if glsl.array is not None:
        elements = [_construct_element(glsl, word[i * per:(i + 1) * per])
                    for i in range(glsl.array)]
        return f"{glsl.element}[{glsl.array}]({', '.join(elements)})"
    return _construct_element(glsl, word)


def _construct_element(glsl: GlslType, word: list[str]) -> str:
    scalars = [{"float": f"uintBitsToFloat({w})", "int": f"int({w})", "uint": w,
                "bool": f"({w} != 0u)"}[glsl.scalar] for w in word]
    if not glsl.element_shape:
        return scalars[0]
    return f"{glsl.element}({', '.join(scalars)})"  # matrices fill column by column


def flatten(glsl: GlslType, value: str) -> list[str]:
    """The words (uint expressions, GLSL's order) of the GLSL value ``value``."""
    if glsl.array is not None:
        element = GlslType(glsl.element, glsl.element, glsl.scalar, glsl.element_shape, None)
        return [w for i in range(glsl.array) for w in flatten(element, f"{value}[{i}]")]
    if glsl.is_matrix:
        rows, cols = glsl.element_shape
        components = [f"{value}[{c}][{r}]" for c in range(cols) for r in range(rows)]
    elif glsl.element_shape:
        components = [f"{value}[{i}]" for i in range(glsl.element_shape[0])]
    else:
        components = [value]
    return [{"float": f"floatBitsToUint({c})", "int": f"uint({c})", "uint": c,
             "bool": f"({c} ? 1u : 0u)"}[glsl.scalar] for c in components]
