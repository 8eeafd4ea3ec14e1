"""Cameras and lights for a model: a file's camera as the file sets it, else one that frames
the model; near and far from the model's bounds as seen from the eye, so nothing is clipped."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from ..model import Camera, Light
from .asset import AssetCamera

DEFAULT_FOV = 40.0
DEFAULT_SIZE = (512, 512)


def _vec(v: npt.ArrayLike) -> tuple[float, float, float]:
    x, y, z = (float(c) for c in np.asarray(v, np.float64).reshape(3))
    return (x, y, z)


def box_corners(bounds: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    low, high = bounds
    return np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                     for z in (low[2], high[2])])


def near_far(eye: npt.ArrayLike, forward: npt.ArrayLike,
             bounds: npt.NDArray[np.float64]) -> tuple[float, float]:
    """Planes around the bounding box's depths along ``forward`` from ``eye``: near at 99%
    of the nearest corner's depth (a thousandth of the farthest where the eye is inside
    the box), far at 101% of the farthest. Every point of the box lies between them."""
    depth = (box_corners(bounds) - np.asarray(eye, np.float64)) @ np.asarray(forward, np.float64)
    farthest = float(depth.max())
    if farthest <= 0:  # everything behind the eye: any planes do
        return 0.1, 100.0
    nearest = float(depth.min())
    near = nearest * 0.99 if nearest > farthest * 1e-3 else farthest * 1e-3
    return near, farthest * 1.01


def orbit_camera(bounds: npt.NDArray[np.float64], size: tuple[int, int],
                 azimuth: float = 30.0, elevation: float = 20.0,
                 fov_y: float = DEFAULT_FOV) -> Camera:
    """A camera on a sphere around the box's centre, ``azimuth`` degrees about +y from +z
    (toward +x) and ``elevation`` above the xz plane, at the distance where the box's
    circumscribed sphere fills the narrower field of view."""
    low, high = bounds
    centre = (low + high) / 2
    radius = float(np.linalg.norm(high - low) / 2) or 1.0
    aspect = size[0] / size[1]
    half = math.radians(fov_y) / 2
    narrow = min(half, math.atan(math.tan(half) * aspect))
    distance = radius / math.sin(narrow) * 1.02
    a, e = math.radians(azimuth), math.radians(elevation)
    direction = np.array([math.cos(e) * math.sin(a), math.sin(e), math.cos(e) * math.cos(a)])
    eye = centre + distance * direction
    up = (0.0, 1.0, 0.0) if abs(elevation) < 89.9 else (0.0, 0.0, -math.copysign(1, elevation))
    near, far = near_far(eye, -direction, bounds)
    return Camera(eye=_vec(eye), target=_vec(centre), up=up, fov_y=fov_y, near=near, far=far,
                  size=size, name="auto")


def file_camera(camera: AssetCamera, bounds: npt.NDArray[np.float64],
                size: tuple[int, int] | None) -> Camera:
    """The file's camera: its placement, yfov, znear and zfar (far from the bounds where the
    file leaves it infinite); the image's aspect from the file's where no size is given."""
    m = camera.matrix
    eye = m[:3, 3]
    forward = -m[:3, 2]
    if size is None:
        height = DEFAULT_SIZE[1]
        aspect = camera.aspect or 1.0
        size = (max(1, round(height * aspect)), height)
    far = camera.zfar if camera.zfar is not None else max(
        near_far(eye, forward, bounds)[1], camera.znear * 2)
    return Camera(eye=_vec(eye), target=_vec(eye + forward), up=_vec(m[:3, 1]),
                  fov_y=camera.yfov, near=camera.znear, far=far, size=size,
                  projection=camera.projection, ortho_height=2 * camera.ymag, name=camera.name)


def default_lights(camera: Camera) -> tuple[Light, ...]:
    """A white key light from above-left of the camera and a dim ambient fill, both fixed
    to the view, for files that bring no lights."""
    view = np.subtract(camera.eye, camera.target, dtype=np.float64)
    view /= np.linalg.norm(view)
    right = np.cross(np.asarray(camera.up, np.float64), view)
    right /= np.linalg.norm(right) or 1.0
    up = np.cross(view, right)
    key = view + 0.6 * up - 0.4 * right
    return (Light("directional", direction=_vec(key / np.linalg.norm(key)),
                  diffuse=(0.85, 0.85, 0.85), specular=(0.6, 0.6, 0.6)),
            Light("ambient", ambient=(0.2, 0.2, 0.2)))
