"""A scene's lights and objects are held to their rules once per part, never skipped."""

from __future__ import annotations

import gc
import importlib
from dataclasses import replace

import pytest

from pyshade.errors import SceneError
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, meshes
from pyshade.scene.checked_parts import RENDERED_PARTS, CheckedParts
from pyshade.scene.model import validate
from pyshade.scene.model.light import check_light

# The module, not the function pyshade.scene.model re-exports under the same name.
validate_module = importlib.import_module("pyshade.scene.model.validate")


class Counting:
    def __init__(self) -> None:
        self.calls: list[tuple[object, str, str]] = []

    def __call__(self, part: object, source: str, prefix: str) -> None:
        self.calls.append((part, source, prefix))


def test_a_part_is_checked_once_per_source_and_key() -> None:
    parts, check = CheckedParts(), Counting()
    light = Light("directional", direction=(1.0, 1.0, 1.0))
    for _ in range(3):
        parts.check_once(check, light, "a.toml", "lights[0]")
    assert len(check.calls) == 1
    parts.check_once(check, light, "a.toml", "lights[1]")  # another key: its own message
    parts.check_once(check, light, "b.toml", "lights[0]")  # another scene's name
    assert len(check.calls) == 3


def test_a_part_built_anew_is_checked_even_when_equal() -> None:
    parts, check = CheckedParts(), Counting()
    light = Light("directional", direction=(1.0, 1.0, 1.0))
    parts.check_once(check, light, "s", "lights[0]")
    again = replace(light)
    assert again == light and again is not light
    parts.check_once(check, again, "s", "lights[0]")
    assert [c[0] for c in check.calls] == [light, again]


def test_a_failing_part_fails_every_time() -> None:
    bad = Light("directional", direction=(0.0, 0.0, 0.0))
    scene = Scene(lights=(bad,))
    for _ in range(2):
        with pytest.raises(SceneError, match=r"lights\[0\]\.direction"):
            validate(scene, parts=RENDERED_PARTS)


def test_a_dead_part_leaves_no_entry() -> None:
    parts, light = CheckedParts(), Light("point", position=(0.0, 2.0, 0.0))
    parts.check_once(check_light, light, "s", "lights[0]")
    key = id(light)
    assert key in parts.passed
    del light
    gc.collect()
    assert key not in parts.passed


def test_views_of_one_scene_check_its_lights_and_objects_once(
        monkeypatch: pytest.MonkeyPatch) -> None:
    counting_lights, counting_objects = Counting(), Counting()
    monkeypatch.setattr(validate_module, "check_light", counting_lights)
    monkeypatch.setattr(validate_module, "check_object", counting_objects)
    scene = Scene(lights=(Light("directional", direction=(0.0, 1.0, 1.0)),),
                  objects=(SceneObject(meshes.sphere(1.0, (8, 6)), Material()),),
                  source="orbit")
    cameras = [Camera(eye=(3.0 * i, 1.0, 3.0), name=f"c{i}") for i in range(4)]
    parts = CheckedParts()
    for camera in cameras:
        validate(scene.seen_by(camera), parts=parts)
    assert len(counting_lights.calls) == 1 and len(counting_objects.calls) == 1
    validate(scene.seen_by(cameras[0]))  # without the memo: every part checked
    assert len(counting_lights.calls) == 2 and len(counting_objects.calls) == 2
    # Every camera is still checked: a bad one is reported as it would be alone.
    with pytest.raises(SceneError, match=r"camera\.target: equals camera\.eye"):
        validate(scene.seen_by(Camera(eye=(1.0, 1.0, 1.0), target=(1.0, 1.0, 1.0))),
                 parts=parts)


def test_the_renderer_refuses_a_bad_part_after_rendering_good_views(renderer: Renderer
                                                                   ) -> None:
    light = Light("directional", direction=(0.0, 1.0, 1.0))
    scene = Scene(lights=(light,), objects=(SceneObject(meshes.sphere(1.0, (8, 6))),),
                  camera=Camera(size=(8, 8)))
    for camera in (Camera(eye=(0.0, 1.0, 3.0), size=(8, 8)), Camera(size=(8, 8))):
        renderer.render(scene.seen_by(camera))
    bad = replace(scene, lights=(light, replace(light, direction=(0.0, 0.0, 0.0))))
    with pytest.raises(SceneError, match=r"lights\[1\]\.direction"):
        renderer.render(bad)
    with pytest.raises(SceneError, match=r"lights\[1\]\.direction"):
        list(renderer.iter_views(bad, [Camera(size=(8, 8))]))


def test_a_part_dying_after_the_module_s_globals_are_gone_forgets_quietly(
        monkeypatch: pytest.MonkeyPatch) -> None:
    # At interpreter shutdown a module's globals are set to None before the last parts
    # die; the weak reference's callback must not look _forget up by name then (it
    # printed "Exception ignored ... 'NoneType' object is not callable" after each run).
    import sys

    import pyshade.scene.checked_parts as module
    memo = CheckedParts()
    part = Light("directional", direction=(0.0, 1.0, 1.0))
    memo.check_once(lambda *_: None, part, "scene", "lights[0]")
    assert len(memo.passed) == 1
    monkeypatch.setattr(module, "_forget", None)
    reported: list[object] = []
    monkeypatch.setattr(sys, "unraisablehook", reported.append)
    del part
    gc.collect()
    assert reported == [] and memo.passed == {}
