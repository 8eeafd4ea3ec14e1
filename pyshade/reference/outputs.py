"""Twins of the data outputs' GLSL functions (``shaders/outputs/``)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]


def view_depth(P: npt.ArrayLike, eye: npt.ArrayLike, forward: npt.ArrayLike) -> Array:
    """Metric depth of world points P (..., 3), their distance along the camera's viewing
    axis: dot(P - eye, forward) with forward the unit direction from the eye toward the
    target (the same for perspective and orthographic cameras, and off-centre intrinsics)."""
    offset = np.asarray(P, np.float64) - np.asarray(eye, np.float64)
    depth: Array = offset @ np.asarray(forward, np.float64)
    return depth
