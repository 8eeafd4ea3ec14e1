"""A view's plan takes over the camera-independent parts of the last view's plan, and
only when the two scenes differ in nothing but their cameras."""

from __future__ import annotations

from dataclasses import replace

from pyshade.plan import plan_frame
from pyshade.plan.plan import same_but_cameras
from pyshade.scene import load_scene

from ..conftest import SCENES


def test_a_second_view_takes_over_shadows_and_features() -> None:
    scene = load_scene(SCENES / "shadows.toml").prepared()
    first = plan_frame(scene)
    moved = replace(scene, camera=replace(scene.camera, eye=(2.0, 1.5, 3.0)))
    again = plan_frame(moved, again=first)
    fresh = plan_frame(moved)
    assert first.shadows and again.shadows is first.shadows
    assert [(d.index, d.features, d.cull_back_faces) for d in again.main.draws] == [
        (d.index, d.features, d.cull_back_faces) for d in fresh.main.draws]
    assert [s.lookup.tolist() for s in again.shadows] == [
        s.lookup.tolist() for s in fresh.shadows]


def test_another_scene_is_planned_anew() -> None:
    scene = load_scene(SCENES / "shadows.toml").prepared()
    first = plan_frame(scene)
    lights = tuple(replace(light, position=(0.5, 4.0, 1.0)) if light.casts_shadows
                   else light for light in scene.lights)
    relit = replace(scene, lights=lights)
    assert not same_but_cameras(scene, relit)
    again = plan_frame(relit, again=first)
    assert again.shadows is not first.shadows
    assert [s.lookup.tolist() for s in again.shadows] == [
        s.lookup.tolist() for s in plan_frame(relit).shadows]
