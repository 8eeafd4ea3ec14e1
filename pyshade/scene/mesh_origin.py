"""Where a mesh's stored positions are measured from, and the model matrix that carries it.

float32 holds about 7 significant digits: an icosphere of radius 1 stored at x = 1e7 has
its vertices rounded to whole units, so its shape is lost before any shader runs. A mesh
far from its coordinate origin compared with its own size therefore stores its vertices
relative to its centre (the subtraction done in float64, the readers' precision), and the
centre travels, in float64, in the object's model matrix: M = T * translate(origin).

The rule: ``origin`` is the centre of the box around the vertices when
max |centre_i| > FAR_RATIO * (the box's largest side), else exactly (0, 0, 0). Below the
ratio float32 positions are already within FAR_RATIO * 2^-24 (1.5e-5) of the mesh's size,
and a mesh of ordinary coordinates keeps its positions and its matrices bit for bit.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .model.objects import placed

__all__ = ["FAR_RATIO", "ZERO", "Origin", "mesh_origin", "placed", "recentred"]

Origin = tuple[float, float, float]
ZERO: Origin = (0.0, 0.0, 0.0)  # where a mesh of ordinary coordinates keeps its positions

# How far (in multiples of its size) a mesh may sit from its origin before it is recentred.
FAR_RATIO = 256.0


def mesh_origin(positions: npt.NDArray[np.float64]) -> Origin:
    """The origin a mesh's (N, 3) float64 ``positions`` are stored relative to: the centre
    of their box where it lies beyond FAR_RATIO times the box's largest side from (0, 0, 0),
    else (0, 0, 0). Non-finite or empty input gives (0, 0, 0): validation reports it."""
    if positions.ndim != 2 or positions.shape[1] != 3 or len(positions) == 0 \
            or not np.isfinite(positions).all():
        return ZERO
    low, high = positions.min(axis=0), positions.max(axis=0)
    centre = (low + high) / 2.0
    if float(np.abs(centre).max()) <= FAR_RATIO * float((high - low).max()):
        return ZERO
    return (float(centre[0]), float(centre[1]), float(centre[2]))


def recentred(positions: npt.NDArray[np.float64]
              ) -> tuple[npt.NDArray[np.float64], Origin]:
    """``positions`` relative to their :func:`mesh_origin`, subtracted in float64 (the
    same array where the origin is (0, 0, 0)), and that origin."""
    origin = mesh_origin(positions)
    if origin == ZERO:
        return positions, ZERO
    return positions - np.asarray(origin, np.float64), origin
