"""Scene.seen_by copies the fields instead of calling dataclasses.replace: the two must
give equal scenes, field for field, for every scene file and a scene built in code."""

from __future__ import annotations

from dataclasses import fields, replace

import pytest

from pyshade.scene import Camera, Scene, load_scene

from ..conftest import SCENES

CAMERA = Camera(eye=(1.0, 2.0, 4.0), target=(0.0, 0.5, 0.0), size=(32, 24), name="side")


@pytest.mark.parametrize("path", sorted(SCENES.glob("*.toml")), ids=lambda p: p.stem)
def test_seen_by_is_replace_field_for_field(path: object) -> None:
    scene = load_scene(path)  # type: ignore[arg-type]
    seen = scene.seen_by(CAMERA)
    expected = replace(scene, camera=CAMERA, cameras=())
    assert type(seen) is Scene
    assert seen == expected and hash(seen) == hash(expected)
    for f in fields(Scene):
        assert getattr(seen, f.name) is getattr(expected, f.name), f.name
    assert vars(seen).keys() == vars(expected).keys()


def test_seen_by_leaves_the_scene_as_it_was() -> None:
    scene = Scene(camera=Camera(name="a"), cameras=(Camera(name="b"),))
    seen = scene.seen_by(CAMERA)
    assert scene.camera.name == "a" and [c.name for c in scene.cameras] == ["b"]
    assert seen.camera is CAMERA and seen.cameras == ()
    with pytest.raises(AttributeError):
        seen.camera = scene.camera  # type: ignore[misc]  # still frozen


def test_scene_has_nothing_that_copying_the_fields_would_skip() -> None:
    # The copy runs no __init__: a __post_init__ or a field left out of __init__ would be
    # skipped or copied stale. If Scene gains one, seen_by must go back to replace.
    assert not hasattr(Scene, "__post_init__")
    assert all(f.init for f in fields(Scene))
