"""The render origin a pass draws from (pyshade.plan.render_origin): 0 for ordinary scenes,
a grid point near the eye far away; every shifted quantity the same geometry."""

from __future__ import annotations

import numpy as np

from pyshade.plan import plan_frame
from pyshade.plan.render_origin import (
    FAR_RATIO,
    ZERO,
    camera_origin,
    relative_origin,
    shifted_lights,
    shifted_lookup,
    shifted_model,
    shifted_plane,
    shifted_point,
)
from pyshade.scene import Camera, Light, Scene, SceneObject, Transform
from pyshade.scene.meshes import plane, sphere

RNG = np.random.default_rng(24)


def test_ordinary_cameras_draw_from_the_world_origin() -> None:
    assert camera_origin(Camera()) == ZERO
    # Scale-invariant: a scene scaled by 1e6 (eye 3e6 out, 3e6 from its target) stays put.
    assert camera_origin(Camera(eye=(0.0, 0.0, 3e6), near=1e5, far=1e7)) == ZERO
    assert relative_origin((FAR_RATIO * 2.0, 0.0, 0.0), 2.0) == ZERO


def test_a_far_camera_draws_from_a_grid_point_near_its_eye() -> None:
    eye = (1e7 + 0.4, -3.3e6 + 0.8, 5e6 + 3.2)
    camera = Camera(eye=eye, target=(1e7, -3.3e6, 5e6), near=0.5, far=12.0)
    origin = camera_origin(camera)
    cell = 4.0  # the power of two at or above |eye - target| = 3.3
    assert all(o % cell == 0 for o in origin)
    assert np.abs(np.subtract(eye, origin)).max() <= cell / 2
    # A small move keeps the cell (an orbit's views share the packed lights).
    moved = Camera(eye=(eye[0] + 0.1, eye[1], eye[2]), target=camera.target, near=0.5, far=12.0)
    assert camera_origin(moved) == origin


def _homogeneous(points: np.ndarray) -> np.ndarray:
    return np.hstack([points, np.ones((len(points), 1))])


def test_shifted_matrices_and_planes_describe_the_same_geometry() -> None:
    origin = (4096.0 * 2441, -4096.0 * 813, 4096.0 * 1220)
    o = np.asarray(origin)
    model = np.eye(4)
    model[:3, :3] = RNG.normal(size=(3, 3))
    model[:3, 3] = o + RNG.normal(size=3)
    local = RNG.normal(size=(20, 3))
    world = _homogeneous(local) @ model.T
    shifted = _homogeneous(local) @ shifted_model(model, origin).T
    np.testing.assert_allclose(shifted[:, :3] + o, world[:, :3], rtol=0, atol=1e-6)
    lookup = RNG.normal(size=(4, 4))
    np.testing.assert_allclose(_homogeneous(shifted[:, :3]) @ shifted_lookup(lookup, origin).T,
                               world @ lookup.T, rtol=1e-6)
    n = RNG.normal(size=3)
    n /= np.linalg.norm(n)
    plane_vector = np.array([*n, -float(n @ world[0, :3])])  # through the first point
    moved = shifted_plane(plane_vector, origin)
    assert abs(float(moved[:3] @ shifted[0, :3] + moved[3])) < 1e-6
    np.testing.assert_allclose(shifted_point((o[0] + 1.0, o[1], o[2] - 2.0), origin),
                               (1.0, 0.0, -2.0))
    light = Light("point", position=(o[0] + 3.0, o[1], o[2]))
    assert shifted_lights((light,), origin)[0].position == (3.0, 0.0, 0.0)


def test_the_zero_origin_changes_nothing() -> None:
    model, plane_vector = np.eye(4), np.array([0.0, 1.0, 0.0, 2.0])
    lights = (Light("point", position=(1.0, 2.0, 3.0)),)
    assert shifted_model(model, ZERO) is model
    assert shifted_lookup(model, ZERO) is model
    assert shifted_plane(plane_vector, ZERO) is plane_vector
    assert shifted_lights(lights, ZERO) is lights
    eye = (1.0, 2.0, 3.0)
    assert shifted_point(eye, ZERO) is eye


def test_a_shadow_pass_draws_from_its_bounds_centre() -> None:
    far = (1e7, -3.3e6, 5e6)
    light = Light("point", position=(far[0] + 1.0, far[1] + 3.0, far[2]), casts_shadows=True,
                  shadow_map_size=64)
    objects = (SceneObject(sphere(1.0, (16, 8)), transform=Transform(translate=far)),
               SceneObject(plane((4.0, 4.0)), transform=Transform(
                   translate=(far[0], far[1] - 1.0, far[2]))))
    camera = Camera(eye=(far[0], far[1] + 1.0, far[2] + 3.0), target=far, near=0.5, far=10)
    shadow = plan_frame(Scene(camera=camera, lights=(light,), objects=objects)).shadows[0]
    assert shadow.origin != ZERO and np.abs(np.subtract(shadow.origin, far)).max() <= 4.0
    near_scene = Scene(camera=Camera(), lights=(light,), objects=(SceneObject(sphere()),))
    assert plan_frame(near_scene).shadows[0].origin == ZERO
