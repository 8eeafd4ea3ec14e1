"""The bytes a pass uploads: uniform blocks and matrices, packed once per (frozen) value."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import numpy.typing as npt

from ...gpu.std140 import pack_frame, pack_lights, pack_material
from ...scene import Camera, Light, Material, Transform
from .look_at import camera_view, projection, view_direction


# The uniform blocks' bytes, packed once per value (lights, materials and frames are frozen
# or tuples; a frame of an animation packs only what changed).
@lru_cache(maxsize=256)
def packed_lights(lights: tuple[Light, ...], slots: int,
                   view_direction: tuple[float, ...] | None) -> bytes:
    return pack_lights(lights, slots, view_direction=view_direction)


@lru_cache(maxsize=1024)
def packed_material(material: Material) -> bytes:
    return pack_material(material)


@lru_cache(maxsize=256)
def packed_frame(eye: tuple[float, ...], view_direction: tuple[float, ...],
                  global_ambient: tuple[float, ...]) -> bytes:
    return pack_frame(eye, view_direction, global_ambient)


@lru_cache(maxsize=256)
def camera_matrices(camera: Camera, size: tuple[int, int]) -> tuple[bytes, tuple[float, ...]]:
    """The view-projection uniform (bytes) and the view direction, computed once per camera
    (cameras are frozen; a turntable's are each used once, a re-render's again) in plain
    floats, the projection once per lens (pyshade.render.draw.look_at)."""
    view_projection = projection(camera, size) @ camera_view(camera)
    return matrix_bytes(view_projection), view_direction(camera)


@lru_cache(maxsize=1024)
def model_matrices(transform: Transform) -> tuple[bytes, bytes, float]:
    """u_model, u_normal_matrix (bytes) and the winding sign of a (frozen) transform."""
    model = transform.matrix()
    normal_matrix = np.linalg.inv(model[:3, :3]).T.astype(np.float64)
    winding = float(np.sign(np.linalg.det(model[:3, :3])))
    return matrix_bytes(model), matrix_bytes(normal_matrix), winding


def matrix_bytes(matrix: npt.NDArray[np.float64]) -> bytes:
    # GLSL matrices are column-major: write the transpose's rows.
    return np.ascontiguousarray(matrix.T, dtype=np.float32).tobytes()
