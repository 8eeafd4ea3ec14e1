"""Cameras: pinhole intrinsics, perspective and orthographic projections, and their rules."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pyrr

from ...errors import SceneError
from .rules import (
    MAX_COORDINATE,
    SIZE,
    VEC3,
    Choice,
    OrNone,
    Ranged,
    Rule,
    Text,
    check_fields,
    join,
    nonzero,
    number,
    ruled,
)
from .types import PROJECTIONS, Matrix, Projection, Vec3


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics in OpenCV's convention: pixel (u, v), u right, v down, the centre
    of the top-left pixel at (0, 0); a camera-space point (X, Y, Z), Y down, Z forward,
    lands at u = fx X / Z + cx, v = fy Y / Z + cy."""

    fx: float
    fy: float
    cx: float
    cy: float

    def matrix(self) -> Matrix:
        """K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def scaled(self, from_size: tuple[int, int], to_size: tuple[int, int]) -> Intrinsics:
        """The same camera at another image size (pixel centres map to pixel centres)."""
        sx, sy = to_size[0] / from_size[0], to_size[1] / from_size[1]
        return Intrinsics(self.fx * sx, self.fy * sy, (self.cx + 0.5) * sx - 0.5,
                          (self.cy + 0.5) * sy - 0.5)


class IntrinsicsRule(Rule):
    """Four finite numbers fx, fy, cx, cy (a scene file's table or array forms are the
    reader's to turn into :class:`Intrinsics`)."""

    def parse(self, source: str, key: str, value: object) -> Intrinsics:
        if not isinstance(value, Intrinsics):
            raise SceneError(source, key, f"must be Intrinsics(fx, fy, cx, cy), got {value!r}")
        fx, fy, cx, cy = (number(source, f"{key}.{name}", getattr(value, name))
                          for name in ("fx", "fy", "cx", "cy"))
        return Intrinsics(fx, fy, cx, cy)

    def describe(self) -> str:
        return "fx, fy (not 0), cx, cy: the principal point inside the image"


_POSITIVE = Ranged(0, MAX_COORDINATE, low_open=True)


@dataclass(frozen=True)
class Camera:
    """A camera looking from ``eye`` at ``target``, ``up`` toward the image's top.

    Perspective by vertical field of view ``fov_y`` (degrees), or by pinhole
    ``intrinsics`` (OpenCV convention; they replace ``fov_y``), or orthographic with
    ``ortho_height`` world units from the image's bottom to its top.
    """

    eye: Vec3 = ruled((0.0, 0.0, 3.0), VEC3)
    target: Vec3 = ruled((0.0, 0.0, 0.0), VEC3)
    up: Vec3 = ruled((0.0, 1.0, 0.0), VEC3)
    fov_y: float = ruled(45.0, Ranged(0, 180, low_open=True, high_open=True))
    near: float = ruled(0.1, _POSITIVE)
    far: float = ruled(100.0, _POSITIVE)
    size: tuple[int, int] = ruled((256, 256), SIZE)  # width, height in pixels
    projection: Projection = ruled("perspective", Choice(PROJECTIONS))
    ortho_height: float = ruled(2.0, _POSITIVE)
    intrinsics: Intrinsics | None = ruled(None, OrNone(IntrinsicsRule()))
    name: str = ruled("camera", Text())

    def view_matrix(self) -> Matrix:
        """World to eye space, for column vectors (pyrr's row-vector matrix, transposed)."""
        look = pyrr.matrix44.create_look_at(
            np.array(self.eye, float), np.array(self.target, float), np.array(self.up, float)
        )
        return np.asarray(look, dtype=np.float64).T.copy()

    def projection_matrix(self, size: tuple[int, int] | None = None) -> Matrix:
        """Eye to clip space, for column vectors: OpenGL's perspective or orthographic
        matrix, or the off-centre frustum of the intrinsics (the y flip from OpenCV's
        y-down image to GL's y-up window happens here, once)."""
        width, height = size or self.size
        near, far = self.near, self.far
        if self.projection == "orthographic":
            top = self.ortho_height / 2
            right = top * width / height
            projection = pyrr.matrix44.create_orthogonal_projection(
                -right, right, -top, top, near, far)
            return np.asarray(projection, dtype=np.float64).T.copy()
        if self.intrinsics is not None:
            k = self.intrinsics.scaled(self.size, (width, height))
            return np.array([
                [2 * k.fx / width, 0.0, 1 - 2 * (k.cx + 0.5) / width, 0.0],
                [0.0, 2 * k.fy / height, 2 * (k.cy + 0.5) / height - 1, 0.0],
                [0.0, 0.0, (far + near) / (near - far), 2 * far * near / (near - far)],
                [0.0, 0.0, -1.0, 0.0],
            ])
        projection = pyrr.matrix44.create_perspective_projection(
            self.fov_y, width / height, near, far)
        return np.asarray(projection, dtype=np.float64).T.copy()

    def view_direction(self) -> npt.NDArray[np.float64]:
        """The unit vector from the target toward the eye (the infinite viewer's v)."""
        d = np.subtract(self.eye, self.target, dtype=np.float64)
        unit: npt.NDArray[np.float64] = d / np.linalg.norm(d)
        return unit

    def forward(self) -> npt.NDArray[np.float64]:
        """The unit viewing direction (eye toward target): depth is measured along it."""
        return -self.view_direction()

    def intrinsics_matrix(self, size: tuple[int, int] | None = None) -> Matrix:
        """OpenCV's K for this perspective camera (from ``fov_y`` or its intrinsics)."""
        width, height = size or self.size
        if self.projection != "perspective":
            raise ValueError("an orthographic camera has no pinhole intrinsics")
        if self.intrinsics is not None:
            return self.intrinsics.scaled(self.size, (width, height)).matrix()
        f = height / (2 * math.tan(math.radians(self.fov_y) / 2))
        return Intrinsics(f, f, (width - 1) / 2, (height - 1) / 2).matrix()

    def opencv_extrinsics(self) -> tuple[Matrix, npt.NDArray[np.float64]]:
        """(R, t) with X_camera = R X_world + t, OpenCV's axes (x right, y down, z forward)."""
        view = self.view_matrix()  # GL eye axes: x right, y up, z backward
        flip = np.diag([1.0, -1.0, -1.0])
        return flip @ view[:3, :3], flip @ view[:3, 3]

    @classmethod
    def from_opencv(cls, K: npt.ArrayLike, R: npt.ArrayLike, t: npt.ArrayLike,
                    size: tuple[int, int], near: float = 0.1, far: float = 100.0,
                    name: str = "camera") -> Camera:
        """A camera from OpenCV's K (3 x 3), R (3 x 3) and t (3,): X_cam = R X_world + t."""
        K, R, t = np.asarray(K, float), np.asarray(R, float), np.asarray(t, float).reshape(3)
        eye = -R.T @ t
        forward = R.T @ np.array([0.0, 0.0, 1.0])
        up = -(R.T @ np.array([0.0, 1.0, 0.0]))
        intrinsics = Intrinsics(float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2]))
        return cls(eye=tuple(eye), target=tuple(eye + forward), up=tuple(up),  # type: ignore[arg-type]
                   near=near, far=far, size=size, intrinsics=intrinsics, name=name)


def check_camera(camera: Camera, source: str, prefix: str = "camera") -> None:
    """A camera's fields, then how they fit together: intrinsics and the image agree, far
    beyond near, a view direction, and an up vector off it."""
    check_fields(camera, source, prefix)
    if camera.intrinsics is not None:
        k, (width, height) = camera.intrinsics, camera.size
        where = join(prefix, "intrinsics")
        if camera.projection == "orthographic":
            raise SceneError(source, where, "an orthographic camera has no pinhole intrinsics")
        if k.fx == 0 or k.fy == 0:  # negative: a mirrored image, which code may ask for
            raise SceneError(source, where, f"fx and fy must not be 0 (a pinhole camera has "
                             f"a focal length), got {float(k.fx)}, {float(k.fy)}")
        if not (-0.5 <= k.cx <= width - 0.5 and -0.5 <= k.cy <= height - 0.5):
            raise SceneError(source, where, f"principal point ({k.cx}, {k.cy}) lies outside "
                             f"the {width}x{height} image; intrinsics and size disagree",
                             f"cx in [-0.5, {width - 0.5}], cy in [-0.5, {height - 0.5}]")
    if camera.far <= camera.near:
        raise SceneError(source, join(prefix, "far"), f"must be greater than {prefix}.near "
                         f"({float(camera.near)}), got {float(camera.far)}")
    # In plain floats, not NumPy: a dataset checks one camera per view, and three small
    # arrays cost more than the rest of this check.
    vx, vy, vz = (float(t) - float(e) for t, e in zip(camera.target, camera.eye, strict=True))
    if not (vx or vy or vz):
        raise SceneError(source, join(prefix, "target"), f"equals {prefix}.eye; the camera "
                         "has no view direction")
    nonzero(source, join(prefix, "up"), camera.up)
    ux, uy, uz = (float(u) for u in camera.up)
    cx, cy, cz = vy * uz - vz * uy, vz * ux - vx * uz, vx * uy - vy * ux
    across = math.sqrt(cx * cx + cy * cy + cz * cz)
    if across <= 1e-9 * math.sqrt(vx * vx + vy * vy + vz * vz) \
            * math.sqrt(ux * ux + uy * uy + uz * uz):
        raise SceneError(source, join(prefix, "up"), "is parallel to the view direction; "
                         "pick an up vector that is not")
