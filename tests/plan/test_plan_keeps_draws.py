"""plan_frame(again=) keeps the last view's draws when the new camera decides them alike,
and builds them anew otherwise; either way the draws equal a fresh plan's."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from pyshade.plan import plan_frame
from pyshade.plan.culling import _corners, back_faces_hidden
from pyshade.scene import Camera, Material, Scene, SceneObject, Transform, load_scene, meshes

from ..conftest import SCENES


def decided(plan: object) -> list[tuple[int, object, bool, object]]:
    return [(d.index, d.features, d.cull_back_faces, d.uber_program)
            for d in plan.main.draws]  # type: ignore[attr-defined]


def orbit(scene: Scene, count: int) -> list[Scene]:
    return [scene.seen_by(replace(scene.camera, eye=(4 * np.sin(a), 1.0, 4 * np.cos(a))))
            for a in np.linspace(0.0, 2 * np.pi, count, endpoint=False)]


def test_an_orbit_keeps_the_draws_and_they_equal_a_fresh_plan() -> None:
    scene = load_scene(SCENES / "shadows.toml").prepared()
    plan = plan_frame(scene, outputs=("depth",))
    first = plan.main.draws
    for view in orbit(scene, 8):
        plan = plan_frame(view, outputs=("depth",), again=plan)
        assert plan.main.draws is first
        assert plan.main.scene is view and plan.scene is view
        assert decided(plan) == decided(plan_frame(view, outputs=("depth",)))


def test_a_changed_culling_decision_plans_the_draws_anew() -> None:
    sphere = SceneObject(meshes.sphere(1.0, (16, 8)), transform=Transform(translate=(0, 0, 0)))
    far = Scene(camera=Camera(eye=(0.0, 0.0, 5.0), near=0.5, size=(32, 32)),
                objects=(sphere,))
    near = far.seen_by(replace(far.camera, eye=(0.0, 0.0, 1.2)))  # the near plane cuts it
    first = plan_frame(far)
    again = plan_frame(near, again=first)
    assert first.main.draws[0].cull_back_faces and not again.main.draws[0].cull_back_faces
    assert again.main.draws is not first.main.draws
    assert decided(again) == decided(plan_frame(near))


def test_blended_objects_and_other_outputs_are_planned_anew() -> None:
    glass = SceneObject(meshes.sphere(0.5, (16, 8)), Material(opacity=0.5, alpha_mode="blend"),
                        transform=Transform(translate=(1.0, 0.0, 0.0)))
    solid = SceneObject(meshes.sphere(0.5, (16, 8)), transform=Transform(translate=(-1.0, 0, 0)))
    scene = Scene(camera=Camera(eye=(5.0, 0.0, 0.5), size=(32, 32)), objects=(glass, solid))
    first = plan_frame(scene)
    behind = scene.seen_by(replace(scene.camera, eye=(-5.0, 0.0, 0.5)))
    again = plan_frame(behind, again=first)
    assert again.main.draws is not first.main.draws
    assert decided(again) == decided(plan_frame(behind))
    other = plan_frame(scene, outputs=("depth",), again=first)
    assert other.main.draws is not first.main.draws
    assert decided(other) == decided(plan_frame(scene, outputs=("depth",)))


def test_the_box_test_agrees_with_numpy() -> None:
    # The per-view box test runs in plain floats; the NumPy formula it replaced decides
    # every camera alike (nearest corner's view depth against the near plane's margin).
    rng = np.random.default_rng(25)
    sphere = SceneObject(meshes.sphere(1.0, (16, 8)))
    agreed = set()
    for _ in range(300):
        obj = replace(sphere, transform=Transform(translate=tuple(rng.uniform(-1, 1, 3)),
                                                  scale=tuple(rng.uniform(0.5, 2.0, 3))))
        camera = Camera(eye=tuple(rng.uniform(-4, 4, 3)), target=tuple(rng.uniform(-1, 1, 3)),
                        near=float(rng.uniform(0.05, 2.0)), size=(16, 16))
        low, high = obj.mesh.bounds
        depth = (_corners((*low, *high), obj.transform) - np.asarray(camera.eye)) \
            @ camera.forward()
        expected = bool(depth.min() > camera.near * (1.0 + 1e-6))
        assert back_faces_hidden(obj, camera) == expected
        agreed.add(expected)
    assert agreed == {True, False}
