"""The per-view matrices in plain floats agree with pyrr's gluLookAt bit for bit."""

from __future__ import annotations

import numpy as np
import pyrr

from pyshade.render.draw.look_at import camera_view, projection, view_direction
from pyshade.render.draw.matrices import camera_matrices, matrix_bytes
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
    camera_matrices.cache_clear()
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
