"""The per-view matrices in plain floats agree with pyrr's gluLookAt bit for bit."""

from __future__ import annotations

import numpy as np
import pyrr

from pyshade.gpu.std140 import pack_frame
from pyshade.render.draw.look_at import camera_view, projection, view_direction
from pyshade.render.draw.matrices import (
    camera_matrices,
    forget_cameras,
    matrix_bytes,
    packed_frame,
)
from pyshade.scene import Camera


def _cameras(count: int) -> list[Camera]:
    rng = np.random.default_rng(25)
    cameras = []
    for i in range(count):
        scale = 10.0 ** int(rng.integers(-3, 4))
        eye = tuple(float(v) for v in rng.normal(size=3) * scale)
        target = tuple(float(v) for v in rng.normal(size=3) * scale * (i % 3) / 2)
        up = tuple(float(v) for v in rng.normal(size=3)) if i % 2 else (0.0, 1.0, 0.0)
        cameras.append(Camera(eye=eye, target=target, up=up,  # type: ignore[arg-type]
                              fov_y=float(rng.uniform(10, 120)), size=(64, 48)))
    return cameras


def test_view_matrix_is_pyrr_look_at_bit_for_bit() -> None:
    for camera in _cameras(2000):
        look = pyrr.matrix44.create_look_at(np.array(camera.eye, float),
                                            np.array(camera.target, float),
                                            np.array(camera.up, float))
        assert np.array_equal(camera_view(camera), np.asarray(look, np.float64).T)
        expected = np.subtract(camera.eye, camera.target, dtype=np.float64)
        expected /= np.linalg.norm(expected)
        assert view_direction(camera) == tuple(float(v) for v in expected)


def test_uniform_bytes_are_the_camera_methods() -> None:
    forget_cameras()
    for camera in _cameras(300):
        for size in ((64, 48), (17, 90)):
            view_projection, direction = camera_matrices(camera, size)
            assert view_projection == matrix_bytes(camera.projection_matrix(size)
                                                   @ camera.view_matrix())
            assert direction == tuple(float(v) for v in camera.view_direction())


def test_projection_is_shared_by_an_orbit_and_not_by_another_lens() -> None:
    first = Camera(eye=(0.0, 0.0, 3.0), fov_y=40.0, size=(32, 32))
    moved = Camera(eye=(3.0, 1.0, 0.0), target=(0.0, 0.5, 0.0), fov_y=40.0, size=(32, 32),
                   name="moved")
    wider = Camera(eye=(0.0, 0.0, 3.0), fov_y=70.0, size=(32, 32))
    assert projection(first, (32, 32)) is projection(moved, (32, 32))
    assert not np.array_equal(projection(wider, (32, 32)), projection(first, (32, 32)))
    assert np.array_equal(projection(first, (16, 32)), first.projection_matrix((16, 32)))
    assert not projection(first, (32, 32)).flags.writeable


def test_frame_block_bytes_are_pack_frames() -> None:
    rng = np.random.default_rng(7)
    for i in range(3000):
        scale = 10.0 ** int(rng.integers(-30, 30))
        eye = tuple(float(v) for v in rng.normal(size=3) * scale)
        direction = tuple(float(v) for v in rng.normal(size=3) * scale)
        if i % 7 == 0:
            direction = (0.0, direction[1], 0.0)
        ambient = tuple(float(v) for v in rng.uniform(0, 1, size=3))
        assert packed_frame(eye, direction, ambient) == pack_frame(eye, direction, ambient)
    for odd in ((0.0, 0.0, 0.0), (1e-40, 0.0, 0.0), (float("nan"), 1.0, 0.0)):
        assert packed_frame((0.0, 0.0, 1.0), odd, (0.1, 0.1, 0.1)) == pack_frame(
            (0.0, 0.0, 1.0), odd, (0.1, 0.1, 0.1))
    assert packed_frame((1e39, 0.0, 0.0), (0.0, 0.0, 1.0), (0.1, 0.1, 0.1)) == pack_frame(
        (1e39, 0.0, 0.0), (0.0, 0.0, 1.0), (0.1, 0.1, 0.1))
