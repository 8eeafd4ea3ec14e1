"""The bytes a pass uploads: uniform blocks and matrices, packed once per (frozen) value."""

from __future__ import annotations

import math
import struct
import threading
from collections.abc import Sequence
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
    look_at(eye - o, target - o, up), composed in float64. :func:`prepare_cameras` computes
    many cameras' together."""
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


def prepare_cameras(cameras: Sequence[Camera], size: tuple[int, int]) -> None:
    """:func:`camera_matrices` of every camera at ``size``, computed together: the same
    operations as look_at's, in the same order, on arrays of all the eyes at once (so the
    same IEEE doubles, bit for bit; tests/render/test_look_at.py holds them to it), then
    one matrix product per lens. Cameras far from the origin, and degenerate views (which
    the scene rules refuse), are left to camera_matrices' own path. At most half the memo's
    size at a time (the rest waits for a later call)."""
    todo, lenses = [], []
    for camera in cameras[:_MEMO // 2]:
        if not _well_formed(camera) or (camera, size) in _MATRICES \
                or camera_origin(camera) != ZERO:
            continue
        try:
            lens = projection(camera, size)
        except Exception:  # a lens the rules refuse: its own view says why
            continue
        todo.append(camera)
        lenses.append(lens)
    if not todo:
        return
    eye, target, up = (np.array([getattr(c, name) for c in todo], np.float64)
                       for name in ("eye", "target", "up"))
    with np.errstate(all="ignore"):  # a degenerate camera's NaNs are look_at's too
        f = _normalized(target - eye)
        s = _normalized(_crossed(f, up))
        u = _normalized(_crossed(s, f))
        view = np.zeros((len(todo), 4, 4))
        view[:, 0, :3], view[:, 1, :3], view[:, 2, :3] = s, u, -f
        view[:, 0, 3], view[:, 1, 3] = -_dotted(s, eye), -_dotted(u, eye)
        view[:, 2, 3] = _dotted(f, eye)
        view[:, 3, 3] = 1.0
        back = _normalized(eye - target)
    by_lens: dict[int, list[int]] = {}
    for i, lens in enumerate(lenses):
        by_lens.setdefault(id(lens), []).append(i)
    for rows in by_lens.values():
        products = np.ascontiguousarray(
            (lenses[rows[0]] @ view[rows]).transpose(0, 2, 1), dtype=np.float32)
        for row, product in zip(rows, products, strict=True):
            direction = back[row]
            if not (np.isfinite(view[row]).all() and np.isfinite(direction).all()):
                continue  # a degenerate view: camera_matrices' own path says what it is
            _remember((todo[row], size), (product.tobytes(), (float(direction[0]),
                                          float(direction[1]), float(direction[2]))))


def _well_formed(camera: Camera) -> bool:
    """Whether a camera not checked yet can be prepared: three floats in each vector (any
    other camera is left to its view's checks, which name what is wrong)."""
    return all(type(v) is tuple and len(v) == 3 and all(type(c) is float for c in v)
               for v in (camera.eye, camera.target, camera.up))


def _normalized(v: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Each row / sqrt(x * x + y * y + z * z), look_at's _normalize on every row."""
    x, y, z = v[:, 0], v[:, 1], v[:, 2]
    length = np.sqrt(x * x + y * y + z * z)
    return np.stack((x / length, y / length, z / length), axis=1)


def _crossed(a: npt.NDArray[np.float64], b: npt.NDArray[np.float64]
             ) -> npt.NDArray[np.float64]:
    return np.stack((a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]), axis=1)


def _dotted(a: npt.NDArray[np.float64], b: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    result: npt.NDArray[np.float64] = a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]
    return result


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
    """Empty camera_matrices' memo (for tests that time or compare its two paths)."""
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
