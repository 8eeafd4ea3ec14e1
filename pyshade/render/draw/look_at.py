"""A camera's view matrix and view direction in plain floats, for one view at a time.

``Camera.view_matrix`` builds gluLookAt through pyrr: three ``numpy.cross`` calls and a
dozen small arrays, which cost a dataset view more than its uniform writes. This is the
same construction (the same operations in the same order, in IEEE doubles) without them:

    f = normalize(target - eye),  s = normalize(f x up),  u = normalize(s x f)
    V = [[ s, -s.eye], [ u, -u.eye], [-f, f.eye], [0, 0, 0, 1]]

and v = (eye - target) / |eye - target|. The GPU receives these as float32, where they
agree bit for bit with pyrr's (tests/render/test_look_at.py holds them to it).
"""

from __future__ import annotations

import math

import numpy as np

from ...scene import Camera
from ...scene.model.types import Matrix

Vector = tuple[float, float, float]


def _normalize(x: float, y: float, z: float) -> Vector:
    """v / sqrt(v . v), as pyrr's vector.normalize (NaN for a zero vector)."""
    length = math.sqrt(x * x + y * y + z * z)
    return (x / length, y / length, z / length)


def _cross(a: Vector, b: Vector) -> Vector:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a: Vector, b: Vector) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def look_at(eye: Vector, target: Vector, up: Vector) -> Matrix:
    """World to eye space for column vectors, as ``Camera.view_matrix``."""
    f = _normalize(target[0] - eye[0], target[1] - eye[1], target[2] - eye[2])
    s = _normalize(*_cross(f, up))
    u = _normalize(*_cross(s, f))
    return np.array(((s[0], s[1], s[2], -_dot(s, eye)),
                     (u[0], u[1], u[2], -_dot(u, eye)),
                     (-f[0], -f[1], -f[2], _dot(f, eye)),
                     (0.0, 0.0, 0.0, 1.0)), np.float64)


def view_direction(camera: Camera) -> Vector:
    """The unit vector from the target toward the eye, as ``Camera.view_direction``."""
    eye, target = camera.eye, camera.target
    return _normalize(float(eye[0]) - float(target[0]), float(eye[1]) - float(target[1]),
                      float(eye[2]) - float(target[2]))


def camera_view(camera: Camera) -> Matrix:
    """``camera``'s view matrix (see :func:`look_at`)."""
    eye, target, up = camera.eye, camera.target, camera.up
    return look_at((float(eye[0]), float(eye[1]), float(eye[2])),
                   (float(target[0]), float(target[1]), float(target[2])),
                   (float(up[0]), float(up[1]), float(up[2])))


def projection(camera: Camera, size: tuple[int, int]) -> Matrix:
    """``camera.projection_matrix(size)``, computed once per lens and size: it reads
    neither the eye, the target, the up vector nor the name, so an orbit's cameras share
    one (the matrix is returned for reading, never to be written)."""
    key = (camera.projection, camera.fov_y, camera.near, camera.far, camera.size,
           camera.ortho_height, camera.intrinsics, size)
    matrix = _projections.get(key)
    if matrix is None:
        if len(_projections) >= 256:  # a bounded cache: the oldest lens goes first
            del _projections[next(iter(_projections))]
        matrix = _projections[key] = camera.projection_matrix(size)
        matrix.setflags(write=False)
    return matrix


_projections: dict[tuple[object, ...], Matrix] = {}
