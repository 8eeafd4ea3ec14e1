"""validate_view: the rules a camera can break, as validate(scene.seen_by(camera)) holds them.

iter_views checks the whole scene once, then each view's camera alone; these tests hold
that per-view check to the full one, camera by camera, and through iter_views and render.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from pyshade.errors import SceneError
from pyshade.render import Renderer
from pyshade.scene import Camera, Intrinsics, Light, Material, Scene, SceneObject, meshes
from pyshade.scene.model import validate, validate_view

GOOD = Camera(eye=(0.0, 1.0, 3.0), size=(8, 8), name="good")

# Cameras that break one rule each: a field's range, the fields against each other.
BAD = {
    "fov_y beyond 180 degrees": replace(GOOD, fov_y=200.0),
    "far not beyond near": replace(GOOD, near=2.0, far=1.0),
    "no view direction": replace(GOOD, target=GOOD.eye),
    "an up vector of zero": replace(GOOD, up=(0.0, 0.0, 0.0)),
    "a principal point off the image": replace(GOOD, intrinsics=Intrinsics(8.0, 8.0, 20.0, 4.0)),
    "pinhole intrinsics on an orthographic camera": replace(
        GOOD, projection="orthographic", intrinsics=Intrinsics(8.0, 8.0, 4.0, 4.0)),
}


def _scene(*, mirror: bool = False) -> Scene:
    objects = [SceneObject(meshes.sphere(1.0, (8, 6)), Material())]
    if mirror:
        glass = Material(reflectivity=0.5, mirror=True)
        objects.append(SceneObject(meshes.plane((4.0, 4.0)), glass, shading="phong"))
    return Scene(lights=(Light("directional", direction=(0.0, 1.0, 1.0)),),
                 objects=tuple(objects), camera=GOOD, source="orbit")


def _failure(check: object) -> tuple[str, str, str]:
    with pytest.raises(SceneError) as info:
        check()  # type: ignore[operator]
    return info.value.source, info.value.key, info.value.problem


@pytest.mark.parametrize("why", sorted(BAD))
def test_a_bad_camera_fails_as_the_whole_scene_check_fails(why: str) -> None:
    scene, camera = _scene(), BAD[why]
    full = _failure(lambda: validate(scene.seen_by(camera)))
    assert full[1].startswith("camera")  # the rule is the camera's, reported as camera.*
    assert _failure(lambda: validate_view(scene, camera)) == full


@pytest.mark.parametrize("mirror", [False, True])
def test_good_cameras_pass_on_every_side(mirror: bool) -> None:
    """The mirror's plane is oriented by the eye; no eye (above or below it) breaks it."""
    scene = _scene(mirror=mirror)
    for eye in ((0.0, 1.0, 3.0), (0.0, -2.0, 0.5), (3.0, 0.5, -3.0)):
        camera = replace(GOOD, eye=eye)
        validate(scene.seen_by(camera))
        validate_view(scene, camera)


def test_a_camera_that_is_not_a_camera_is_named() -> None:
    source, key, problem = _failure(lambda: validate_view(_scene(), "front"))  # type: ignore[arg-type]
    assert (source, key) == ("orbit", "camera") and "str" in problem


@pytest.mark.parametrize("why", sorted(BAD))
def test_iter_views_refuses_a_bad_camera_as_render_does(renderer: Renderer, why: str) -> None:
    """After good views, a bad one gets render's error, not a drawing."""
    scene, camera = _scene(), BAD[why]
    alone = _failure(lambda: renderer.render(scene.seen_by(camera)))
    views = renderer.iter_views(scene, [GOOD, replace(GOOD, eye=(1.0, 1.0, 3.0)), camera])
    assert next(views).color.shape[:2] == (8, 8)
    assert _failure(lambda: list(views)) == alone


@pytest.mark.parametrize("why", sorted(BAD))
def test_a_render_loop_refuses_a_bad_camera_as_a_first_render_does(backend: str,
                                                                   why: str) -> None:
    """render() of scene.seen_by(camera) after good views of the same scene checks the
    camera alone; a bad one gets the error a renderer that never saw the scene gives."""
    scene, camera = _scene(), BAD[why]
    fresh = Renderer(backend)
    try:
        alone = _failure(lambda: fresh.render(scene.seen_by(camera)))
    finally:
        fresh.release()
    looped = Renderer(backend)
    try:
        for eye in ((0.0, 1.0, 3.0), (1.0, 1.0, 3.0)):
            looped.render(scene.seen_by(replace(GOOD, eye=eye)))
        assert _failure(lambda: looped.render(scene.seen_by(camera))) == alone
        # A good view after the refused one still draws.
        assert looped.render(scene.seen_by(GOOD)).color.shape[:2] == (8, 8)
    finally:
        looped.release()


def test_a_render_loop_checks_the_whole_of_another_scene(renderer: Renderer) -> None:
    """Only the very same parts skip their rules: a scene that differs in anything but
    its camera is checked whole, so its broken light is found."""
    scene = _scene()
    renderer.render(scene)
    broken = replace(scene, lights=(Light("directional", direction=(0.0, 0.0, 0.0)),))
    source, key, _ = _failure(lambda: renderer.render(broken.seen_by(GOOD)))
    assert (source, key) == ("orbit", "lights[0].direction")
