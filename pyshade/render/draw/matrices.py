"""The bytes a pass uploads: uniform blocks and matrices, packed once per (frozen) value."""

from __future__ import annotations

import math
import struct
import threading
from functools import lru_cache

import numpy as np
import numpy.typing as npt

from ...gpu.std140 import pack_frame, pack_lights, pack_material
from ...plan.render_origin import ZERO, Origin, camera_origin, shifted_model, shifted_point
from ...scene import Camera, Light, Material, Transform
from ...scene.mesh_origin import placed
from ...scene.vectors import FLOAT32_TINY
from .look_at import camera_view, look_at, projection, view_direction


# The uniform blocks' bytes, packed once per value (lights, materials and frames are frozen
# or tuples; a frame of an animation packs only what changed).
@lru_cache(maxsize=256)
def packed_lights(lights: tuple[Light, ...], slots: int,
                   view_direction: tuple[float, ...] | None) -> bytes:
    return pack_lights(lights, slots, view_direction=view_direction)


@lru_cache(maxsize=1024)
def packed_material(material: Material) -> bytes:
    return pack_material(material)


def packed_frame(eye: tuple[float, ...], view_direction: tuple[float, ...],
                  global_ambient: tuple[float, ...]) -> bytes:
    """``pack_frame``'s bytes; every view of an orbit has its own eye, so in plain floats
    (pyshade.scene.vectors.normalized's steps, packed by struct) rather than through
    NumPy's small arrays, and not cached; tests/render/test_look_at.py holds the two to
    the same bytes."""
    x, y, z = float(view_direction[0]), float(view_direction[1]), float(view_direction[2])
    largest = max(abs(x), abs(y), abs(z))
    if not largest >= FLOAT32_TINY:  # zero (or NaN): pack_frame's own rule decides
        return pack_frame(eye, view_direction, global_ambient)
    x, y, z = x / largest, y / largest, z / largest
    length = math.sqrt(x * x + y * y + z * z)
    try:
        return _FRAME.pack(float(eye[0]), float(eye[1]), float(eye[2]),
                           x / length, y / length, z / length, float(global_ambient[0]),
                           float(global_ambient[1]), float(global_ambient[2]))
    except OverflowError:  # beyond float32, which struct refuses and NumPy makes inf
        return pack_frame(eye, view_direction, global_ambient)


# std140 PyshadeFrame (pyshade.gpu.std140.FRAME_DTYPE): three vec3s, each padded to 16 bytes.
_FRAME = struct.Struct("<3f4x3f4x3f4x")


CameraMatrices = tuple[bytes, tuple[float, ...]]


def camera_matrices(camera: Camera, size: tuple[int, int]) -> CameraMatrices:
    """The view-projection uniform (bytes) and the view direction, computed once per camera
    (cameras are frozen; a turntable's are each used once, a re-render's again) in plain
    floats, the projection once per lens (pyshade.render.draw.look_at). The view looks
    from the eye in the camera's render origin's shifted world (pyshade.plan.render_origin):
    look_at(eye - o, target - o, up), composed in float64."""
    key = (camera, size)
    held = _MATRICES.get(key)
    if held is None:
        held = _remember(key, _camera_matrices(camera, size))
    return held


def _camera_matrices(camera: Camera, size: tuple[int, int]) -> CameraMatrices:
    origin = camera_origin(camera)
    if origin == ZERO:
        view = camera_view(camera)
    else:
        eye, target = shifted_point(camera.eye, origin), shifted_point(camera.target, origin)
        up = camera.up
        view = look_at(eye, target, (float(up[0]), float(up[1]), float(up[2])))
    view_projection = projection(camera, size) @ view
    return matrix_bytes(view_projection), view_direction(camera)


# camera_matrices' results by (camera, size), the oldest dropped first past _MEMO.
_MEMO = 1024
_MATRICES: dict[tuple[Camera, tuple[int, int]], CameraMatrices] = {}


def _remember(key: tuple[Camera, tuple[int, int]], value: CameraMatrices) -> CameraMatrices:
    with _MEMO_LOCK:  # renderers on other threads share the memo
        if len(_MATRICES) >= _MEMO:
            del _MATRICES[next(iter(_MATRICES))]
        _MATRICES[key] = value
    return value


_MEMO_LOCK = threading.Lock()


def forget_cameras() -> None:
    """Empty camera_matrices' memo (for tests that compare what it computes, not what it
    remembered)."""
    _MATRICES.clear()


@lru_cache(maxsize=1024)
def model_matrices(transform: Transform, origin: Origin = ZERO,
                   render_origin: Origin = ZERO) -> tuple[bytes, bytes, float]:
    """u_model, u_normal_matrix (bytes) and the winding sign of a (frozen) transform, for a
    mesh stored relative to ``origin`` (Mesh.origin) drawn in the world shifted by
    ``render_origin``: u_model = translate(-render_origin) @ transform @ translate(origin),
    composed in float64 and only then rounded to float32 (the two translations cancel
    there, not on the GPU). The normal matrix and winding are the transform's."""
    model = shifted_model(placed(transform.matrix(), origin), render_origin)
    normal_matrix = np.linalg.inv(model[:3, :3]).T.astype(np.float64)
    winding = float(np.sign(np.linalg.det(model[:3, :3])))
    return matrix_bytes(model), matrix_bytes(normal_matrix), winding


def matrix_bytes(matrix: npt.NDArray[np.float64]) -> bytes:
    # GLSL matrices are column-major: write the transpose's rows.
    return np.ascontiguousarray(matrix.T, dtype=np.float32).tobytes()
