"""Camera-relative rendering: the point a pass measures world space from on the GPU.

A shader works in float32; at x = 1e7 its positions, eye and lights are whole numbers, and
``eye - P`` or a view matrix's translation loses every digit that shading needs. A pass far
from the world's origin therefore draws in world space shifted by a render origin ``o``:
the host composes, in float64 and once per object and frame, u_model = translate(-o) M and
the view-projection P V translate(o), and hands the shaders eye - o, light positions - o,
shadow lookups L translate(o) and clip planes (n, d + n.o). The shaders' arithmetic is
unchanged; it runs on numbers the size of the view. The twin draws the absolute geometry
in float64, the same scene.

The rule (:func:`relative_origin`): ``o`` is 0 while the point a pass looks from lies
within FAR_RATIO times the pass's own scale of the world's origin (a camera: the eye and
|eye - target|; a shadow map: its bounds' centre and radius), so a scene of ordinary
coordinates draws bit for bit as it always did; beyond, ``o`` is that point rounded to a
multiple of the power of two at or above the scale, so the shifted quantities stay the size
of the view, and a camera moving within one cell (a turntable's orbit) keeps the origin,
and the packed light block, of its previous views.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import numpy.typing as npt

from ..scene import Camera, Light
from ..scene.mesh_origin import FAR_RATIO, ZERO, Origin
from ..scene.model.types import Vec3

Matrix = npt.NDArray[np.float64]

__all__ = ["FAR_RATIO", "ZERO", "Origin", "camera_origin", "relative_origin", "shifted_lights",
           "shifted_lookup", "shifted_model", "shifted_plane", "shifted_point"]


def relative_origin(point: npt.ArrayLike, scale: float) -> Origin:
    """(0, 0, 0) where max |point_i| <= FAR_RATIO * scale, else ``point`` rounded per axis
    to a multiple of 2^ceil(log2(scale)) (exact in float64)."""
    p = np.asarray(point, np.float64)
    if not (scale > 0 and math.isfinite(scale)) or not np.isfinite(p).all() \
            or float(np.abs(p).max()) <= FAR_RATIO * scale:
        return ZERO
    cell = 2.0 ** math.ceil(math.log2(scale))
    x, y, z = (float(cell * round(float(c) / cell)) for c in p)
    return (x, y, z)


def camera_origin(camera: Camera) -> Origin:
    """A camera's render origin: :func:`relative_origin` of its eye at the scale of its
    distance to the target. In plain floats: a dataset asks once per view of a new camera,
    where NumPy's small arrays cost ten times the arithmetic; only a far eye goes on to
    relative_origin's rounding."""
    global _last
    held = _last
    if held[0] is camera:  # a view asks for its camera's origin in several places
        return held[1]
    eye, target = camera.eye, camera.target
    x, y, z = float(eye[0]), float(eye[1]), float(eye[2])
    dx, dy, dz = x - float(target[0]), y - float(target[1]), z - float(target[2])
    scale = math.sqrt(dx * dx + dy * dy + dz * dz)
    # NaN and infinities fail the first test, as they fail relative_origin's.
    if 0.0 < scale < math.inf and max(abs(x), abs(y), abs(z)) <= FAR_RATIO * scale:
        origin = ZERO
    else:
        origin = relative_origin((x, y, z), scale)
    _last = (camera, origin)
    return origin


_last: tuple[Camera | None, Origin] = (None, ZERO)  # the last camera asked, and its origin


def shifted_model(model: Matrix, origin: Origin) -> Matrix:
    """translate(-origin) @ model: a model matrix into the shifted world (``model`` itself
    for the zero origin)."""
    if origin == ZERO:
        return model
    result = model.copy()
    result[:3, 3] = model[:3, 3] - np.asarray(origin, np.float64)
    return result


def shifted_lookup(matrix: Matrix, origin: Origin) -> Matrix:
    """matrix @ translate(origin): a matrix from world space (a light's view-projection, a
    shadow lookup) applied to shifted points (``matrix`` itself for the zero origin)."""
    if origin == ZERO:
        return matrix
    result = matrix.copy()
    result[:, 3] = matrix[:, :3] @ np.asarray(origin, np.float64) + matrix[:, 3]
    return result


def shifted_plane(plane: npt.NDArray[np.float64], origin: Origin) -> npt.NDArray[np.float64]:
    """The plane (n, d), n.x + d = 0, for shifted points x' = x - origin: (n, d + n.origin)."""
    if origin == ZERO:
        return plane
    result = np.array(plane, np.float64)
    result[3] += float(result[:3] @ np.asarray(origin, np.float64))
    return result


def shifted_point(point: Vec3, origin: Origin) -> Vec3:
    """point - origin, in float64: an eye, a target, a light's position (``point`` itself
    for the zero origin)."""
    if origin == ZERO:
        return point
    return (float(point[0]) - origin[0], float(point[1]) - origin[1],
            float(point[2]) - origin[2])


@lru_cache(maxsize=256)
def shifted_lights(lights: tuple[Light, ...], origin: Origin) -> tuple[Light, ...]:
    """The lights with their positions less ``origin`` (directions are unchanged)."""
    if origin == ZERO:
        return lights
    from dataclasses import replace

    return tuple(replace(light, position=shifted_point(light.position, origin))
                 for light in lights)
