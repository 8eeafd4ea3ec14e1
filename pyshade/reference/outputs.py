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


def surface_albedo(diffuse: npt.ArrayLike, vertex_color: npt.ArrayLike,
                   texel: npt.ArrayLike) -> Array:
    """The unlit base colour at a surface point, rho_d after the vertex colour c and the
    texel t (GL_MODULATE): albedo = rho_d c t, the diffuse reflectance intrinsic-image data
    sets give beside depth and normals. rho_d already holds the material's factors (a glTF
    base colour times 1 - metallic, an MTL Kd); no light, shadow or emission reaches it.
    Arguments broadcast, (..., 3) each."""
    albedo: Array = (np.asarray(diffuse, np.float64) * np.asarray(vertex_color, np.float64)
                     * np.asarray(texel, np.float64))
    return albedo
