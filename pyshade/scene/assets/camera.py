"""Cameras and lights for a model: a file's camera as the file sets it, else one that frames
the model; near and far from the model's bounds as seen from the eye, so nothing is clipped;
a key, fill and back light where the file brings none."""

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
    """A camera looking at the box's centre from ``azimuth`` degrees about +y, measured from
    +z toward +x (0: in front, on +z; 90: on +x), and ``elevation`` degrees above the xz
    plane (90: straight down), at the nearest distance where every corner of the box
    projects inside the view with a 2 % margin (:func:`fitting_distance`): the framing fits
    the model's projected extent, not only its bounding sphere."""
    low, high = bounds
    centre = (low + high) / 2
    a, e = math.radians(azimuth), math.radians(elevation)
    direction = np.array([math.cos(e) * math.sin(a), math.sin(e), math.cos(e) * math.cos(a)])
    up = (0.0, 1.0, 0.0) if abs(elevation) < 89.9 else (0.0, 0.0, -math.copysign(1, elevation))
    distance = fitting_distance(bounds, direction, np.asarray(up, np.float64), size, fov_y)
    eye = centre + distance * direction
    near, far = near_far(eye, -direction, bounds)
    return Camera(eye=_vec(eye), target=_vec(centre), up=up, fov_y=fov_y, near=near, far=far,
                  size=size, name="auto")


def fitting_distance(bounds: npt.NDArray[np.float64], direction: npt.NDArray[np.float64],
                     up: npt.NDArray[np.float64], size: tuple[int, int],
                     fov_y: float) -> float:
    """The distance d from the box's centre along ``direction`` (unit, toward the eye) at
    which every corner c fits the view: with x, y, z its offsets from the centre along the
    camera's right, up and ``direction``, the corner is at depth d - z and fits where
    |x| <= (d - z) tan(h_x) and |y| <= (d - z) tan(h_y) (h the half angles, narrowed 2 %),
    so d = max over corners of z + max(|x| / tan h_x, |y| / tan h_y). A flat or point-like
    box still gets a camera in front of it (d at least a thousandth of its diagonal, or 1)."""
    low, high = bounds
    centre = (low + high) / 2
    right = np.cross(up, direction)
    right /= np.linalg.norm(right) or 1.0
    true_up = np.cross(direction, right)
    offsets = box_corners(bounds) - centre
    x, y, z = offsets @ right, offsets @ true_up, offsets @ direction
    tan_y = math.tan(math.radians(fov_y) / 2) / 1.02
    tan_x = tan_y * size[0] / size[1]
    distance = float(np.max(z + np.maximum(np.abs(x) / tan_x, np.abs(y) / tan_y)))
    diagonal = float(np.linalg.norm(high - low))
    return max(distance, z.max() + 1e-3 * diagonal) if diagonal > 0 else 1.0


def file_camera(camera: AssetCamera, bounds: npt.NDArray[np.float64],
                size: tuple[int, int] | None) -> Camera:
    """The file's camera: its placement, yfov, znear and zfar (far from the bounds where the
    file leaves it infinite); the image's aspect from the file's where no size is given.
    Its target is the point it looks at within the model (:func:`look_at_point`), so an
    orbit or turntable of the scene circles the model, not a point beside the eye."""
    m = camera.matrix
    eye = m[:3, 3]
    forward = -m[:3, 2] / (np.linalg.norm(m[:3, 2]) or 1.0)
    if size is None:
        height = DEFAULT_SIZE[1]
        aspect = camera.aspect or 1.0
        size = (max(1, round(height * aspect)), height)
    far = camera.zfar if camera.zfar is not None else max(
        near_far(eye, forward, bounds)[1], camera.znear * 2)
    return Camera(eye=_vec(eye), target=_vec(look_at_point(eye, forward, bounds)),
                  up=_vec(m[:3, 1]), fov_y=camera.yfov, near=camera.znear, far=far, size=size,
                  projection=camera.projection, ortho_height=2 * camera.ymag, name=camera.name)


def look_at_point(eye: npt.NDArray[np.float64], forward: npt.NDArray[np.float64],
                  bounds: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Where the view ray eye + t forward (t > 0) meets the box: the middle of the stretch of
    the ray inside it (slab test: t between max over axes of the entry and min of the exit
    parameters). A ray that misses the box aims at the ray's point nearest the box's centre
    (at least a unit, or a thousandth of the box's diagonal, in front of the eye)."""
    low, high = bounds
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (low - eye) / forward, (high - eye) / forward
    inside = (low <= eye) & (eye <= high)
    # An axis the ray runs parallel to bounds nothing where the eye is inside its slab.
    parallel = forward == 0
    t_in = np.where(parallel, np.where(inside, -np.inf, np.inf), np.minimum(t1, t2))
    t_out = np.where(parallel, np.where(inside, np.inf, -np.inf), np.maximum(t1, t2))
    enter, leave = max(float(t_in.max()), 0.0), float(t_out.min())
    if leave > enter:
        return np.asarray(eye + forward * (enter + leave) / 2, np.float64)
    diagonal = float(np.linalg.norm(high - low))
    t = max(float(((low + high) / 2 - eye) @ forward), 1e-3 * diagonal or 1.0)
    return np.asarray(eye + forward * t, np.float64)


def default_lights(camera: Camera) -> tuple[Light, ...]:
    """The light rig of a model file that brings no lights: three directional lights fixed
    to the first view, as studio photographers and model viewers light an object (pyrender's
    viewer uses three directional lights, f3d a light kit), and a dim ambient.

    With v the unit vector toward the eye, r its right and u its up (camera frame):

    - key  0.8 white, from v + 0.6 u - 0.4 r (above left of the camera), with highlights;
    - fill 0.4, from v - 0.2 u + 0.8 r (right, a little below): lights what the key misses;
    - back 0.3, from -v + 0.7 u (behind, above): rims the silhouette, separates the model
      from the background;
    - ambient 0.15: a face turned from all three keeps its albedo's colour.

    Any face the camera sees (n . v > 0) gets key or fill or both; the fill and back carry
    no specular, so there is one highlight, the key's.
    """
    view = np.subtract(camera.eye, camera.target, dtype=np.float64)
    view /= np.linalg.norm(view)
    right = np.cross(np.asarray(camera.up, np.float64), view)
    right /= np.linalg.norm(right) or 1.0
    up = np.cross(view, right)

    def toward(v: npt.NDArray[np.float64]) -> tuple[float, float, float]:
        return _vec(v / np.linalg.norm(v))

    return (Light("directional", direction=toward(view + 0.6 * up - 0.4 * right),
                  diffuse=(0.8, 0.8, 0.8), specular=(0.6, 0.6, 0.6)),
            Light("directional", direction=toward(view - 0.2 * up + 0.8 * right),
                  diffuse=(0.4, 0.4, 0.4), specular=(0.0, 0.0, 0.0)),
            Light("directional", direction=toward(-view + 0.7 * up),
                  diffuse=(0.3, 0.3, 0.3), specular=(0.0, 0.0, 0.0)),
            Light("ambient", ambient=(0.15, 0.15, 0.15)))
