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
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import numpy.typing as npt

from .meshes import Mesh
from .scene import Camera, SceneObject, Transform


def _box_corners(mesh: Mesh, transform: Transform) -> npt.NDArray[np.float64]:
    """The eight corners (8, 3) of the mesh's local bounding box, in world space (a box
    around the object, looser than its own world box: culling only gets more cautious)."""
    low, high = mesh.bounds
    return _corners((*low, *high), transform)


@lru_cache(maxsize=1024)
def _corners(bounds: tuple[float, ...], transform: Transform) -> npt.NDArray[np.float64]:
    # Keyed on the box's numbers, not the mesh: the cache holds no mesh alive.
    low, high = bounds[:3], bounds[3:]
    corners = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                        for z in (low[2], high[2])])
    model = transform.matrix()
    result: npt.NDArray[np.float64] = corners @ model[:3, :3].T + model[:3, 3]
    result.flags.writeable = False
    return result


def back_faces_hidden(obj: SceneObject, camera: Camera) -> bool:
    """True when drawing ``obj``'s back faces cannot change the image from ``camera``."""
    if not obj.mesh.closed or obj.shading == "wireframe":
        return False
    k = camera.intrinsics
    if k is not None and k.fx * k.fy < 0:
        return False  # the projection mirrors the image: on-screen winding flips
    eye, forward = _eye_and_forward(camera)
    depth = (_box_corners(obj.mesh, obj.transform) - eye) @ forward
    # A margin over the near plane for the clip-space rounding of the nearest corner.
    return bool(depth.min() > camera.near * (1.0 + 1e-6))


@lru_cache(maxsize=256)
def _eye_and_forward(camera: Camera) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    return np.asarray(camera.eye, np.float64), camera.forward()
