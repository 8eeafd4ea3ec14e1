"""Vector math in float64 NumPy shared by the host code and the NumPy twin.

The uniform packing (:mod:`pyshade.gpu.std140`) and the twin (:mod:`pyshade.reference`)
both need these. They live here so production code does not import the twin; the twin's
GLSL-named functions (``safe_normalize``, ``unit_halfway``) call them. Vectors are
arrays of shape (..., 3).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]

# The GPU flushes float32 subnormals to zero: components below this count as 0 there.
FLOAT32_TINY = float(np.finfo(np.float32).tiny)
# Blinn's halfway vector is 0 below this length (lighting/halfway.glsl, unit_halfway.glsl).
HALFWAY_EPSILON = 1e-4


def as_array(a: npt.ArrayLike) -> Array:
    """``a`` as a float64 array."""
    array: Array = np.asarray(a, dtype=np.float64)
    return array


def dot(a: Array, b: Array) -> Array:
    """dot(a, b) over the last axis."""
    product: Array = np.einsum("...i,...i->...", a, b)
    return product


def length(a: Array) -> Array:
    """|a| over the last axis."""
    return np.sqrt(dot(a, a))


def normalized(a: npt.ArrayLike) -> Array:
    """a / |a| after dividing by the largest component; 0 for a zero vector.

    Components below float32's smallest normal number count as 0, as on the GPU.
    """
    a = as_array(a)
    largest = np.abs(a).max(axis=-1, keepdims=True)
    zero = largest < FLOAT32_TINY
    with np.errstate(invalid="ignore", divide="ignore"):
        scaled = a / largest
        unit = scaled / length(scaled)[..., None]
    return np.where(zero, 0.0, unit)


def unit_sum(a: npt.ArrayLike, b: npt.ArrayLike, epsilon: float) -> Array:
    """h / |h| for h = a + b; 0 where |h| < epsilon (a and b near opposite, where the
    direction of h would be rounding noise)."""
    h = as_array(a) + as_array(b)
    length_h = length(h)[..., None]
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = h / length_h
    return np.where(length_h < epsilon, 0.0, unit)
