"""Back-face culling where it cannot change the image.

Both the GPU renderer and the reference rasteriser skip an object's back faces when
``back_faces_hidden`` says they are hidden anyway: the mesh is closed and wound counter-
clockwise seen from outside (``Mesh.closed``: the built-in sphere, torus and cube,
watertight outward meshes from files), the object is not a wireframe, a box around it lies
wholly beyond the camera's near plane, and the projection does not mirror the image. Then
the camera is outside the object and nothing cuts it open, so every view ray meets a front
face of the object before any of its back faces, and a back-face fragment could only ever
lose the depth test to one. Skipping them saves their rasterisation and shading: on
llvmpipe about 40 % of a Phong frame of a sphere (benchmarks/peers.py).

One exception, found by review: on a silhouette pixel whose centre lies within sub-pixel
snapping of the edge, a nearly edge-on back face can win the depth test by a hair (a cube
at 17 x 61 through a mirroring transform: 1 pixel, depth 3.43570 against the front face's
3.43589, drawn black as a back face). Culled, the front face shows there instead, which is
what the surface itself shows.
"""

from __future__ import annotations

import math
import threading
import weakref
from functools import lru_cache

import numpy as np
import numpy.typing as npt

from ..scene import Camera, SceneObject, Transform


@lru_cache(maxsize=1024)
def _corners(bounds: tuple[float, ...], transform: Transform) -> npt.NDArray[np.float64]:
    # The eight corners (8, 3) of the mesh's local box, in world space: a box around the
    # object, looser than its own world box, so culling only gets more cautious. Keyed on
    # the box's numbers, not the mesh: the cache holds no mesh alive.
    low, high = bounds[:3], bounds[3:]
    corners = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                        for z in (low[2], high[2])])
    model = transform.matrix()
    result: npt.NDArray[np.float64] = corners @ model[:3, :3].T + model[:3, 3]
    result.flags.writeable = False
    return result


def back_faces_hidden(obj: SceneObject, camera: Camera) -> bool:
    """True when drawing ``obj``'s back faces cannot change the image from ``camera``.

    Never for a masked or blended material: its back faces show through its holes and
    through its translucent front."""
    if not obj.mesh.closed or obj.shading == "wireframe" or obj.material.alpha_mode != "opaque":
        return False
    return _box_beyond_near_plane(_object_corners(obj), camera)


def _object_corners(obj: SceneObject) -> tuple[tuple[float, float, float], ...]:
    """:func:`_corner_rows` of the object's mesh box and transform, kept beside the
    (frozen) object for the next view: hashing a transform and a box costs more than the
    per-view test. Held by a weak reference, so no object or mesh is kept alive, and an
    id reused by a new object finds its reference dead."""
    held = _corners_of.get(id(obj))
    if held is not None and held[0]() is obj:
        return held[1]
    low, high = obj.mesh.bounds
    rows = _corner_rows((*low, *high), obj.transform)
    with _corners_lock:  # renderers on other threads share the memo
        if len(_corners_of) >= 256:
            del _corners_of[next(iter(_corners_of))]
        _corners_of[id(obj)] = (weakref.ref(obj), rows)
    return rows


_corners_of: dict[int, tuple[weakref.ref[SceneObject],
                             tuple[tuple[float, float, float], ...]]] = {}
_corners_lock = threading.Lock()


def _box_beyond_near_plane(corners: tuple[tuple[float, float, float], ...],
                           camera: Camera) -> bool:
    # Asked for every object every view, with a new camera for each view of a dataset:
    # in plain floats, (corner - eye) . forward for the eight corners, as the NumPy
    # version did (the same value up to the last bit; the margin below is a million
    # times wider).
    k = camera.intrinsics
    if k is not None and k.fx * k.fy < 0:
        return False  # the projection mirrors the image: on-screen winding flips
    eye, target = camera.eye, camera.target
    ex, ey, ez = float(eye[0]), float(eye[1]), float(eye[2])
    dx, dy, dz = float(target[0]) - ex, float(target[1]) - ey, float(target[2]) - ez
    length = math.sqrt(dx * dx + dy * dy + dz * dz)
    fx, fy, fz = dx / length, dy / length, dz / length  # Camera.forward(): eye to target
    nearest = min((x - ex) * fx + (y - ey) * fy + (z - ez) * fz for x, y, z in corners)
    # A margin over the near plane for the clip-space rounding of the nearest corner.
    return nearest > camera.near * (1.0 + 1e-6)


@lru_cache(maxsize=1024)
def _corner_rows(bounds: tuple[float, ...], transform: Transform
                 ) -> tuple[tuple[float, float, float], ...]:
    """:func:`_corners` as tuples of floats, for the per-view test above."""
    return tuple((float(x), float(y), float(z)) for x, y, z in _corners(bounds, transform))


def surely_culled(p0: npt.ArrayLike, p1: npt.ArrayLike, p2: npt.ArrayLike,
                  cull_winding: float, viewport_half: npt.ArrayLike) -> npt.NDArray[np.bool_]:
    """Whether GL's face culling is sure to discard triangles with clip-space corners p0,
    p1, p2 (arrays (..., 4)): twice the signed screen area in pixels (counter-clockwise
    positive), ``e1 x e2`` for edges e1 = b - a, e2 = c - a of the projected corners, has
    the culled sign by more than the margin 0.1 (|e1| + |e2| + |c - b|) + 1e-5 |e1| |e2|,
    past what sub-pixel snapping (1/512 pixel per corner) and rounding could change.
    ``cull_winding``: 1 culls clockwise faces (GL_BACK), -1 counter-clockwise, 0 none.
    Twin of raster/surely_culled.glsl (the flat and uber geometry stages).
    """
    corners = [np.asarray(p, np.float64) for p in (p0, p1, p2)]
    w = np.minimum(np.minimum(corners[0][..., 3], corners[1][..., 3]), corners[2][..., 3])
    half = np.asarray(viewport_half, np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        a, b, c = (p[..., :2] / p[..., 3:4] * half for p in corners)
    e1, e2 = b - a, c - a
    twice_area = e1[..., 0] * e2[..., 1] - e1[..., 1] * e2[..., 0]
    length = np.linalg.norm
    margin = 0.1 * (length(e1, axis=-1) + length(e2, axis=-1) + length(c - b, axis=-1)) \
        + 1e-5 * length(e1, axis=-1) * length(e2, axis=-1)
    result: npt.NDArray[np.bool_] = (cull_winding != 0.0) & (w > 0.0) \
        & (cull_winding * twice_area < -margin)
    return result
