"""The next view of the same scene replays the last view's recorded main pass
(pyshade.render.draw.surfaces.RecordedPass) with only its camera's uniforms recorded again:
every plane equal, bit for bit, to the same views recorded anew; and a recording is never
replayed after anything it holds may have changed (the scene, a program, a texture, the
culling, the render origin) or where the camera shapes more than its uniforms (a
mirror, blended objects)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.render import Frame, Renderer
from pyshade.scene import Camera, Scene, load_scene

from ..conftest import SCENES

OUTPUTS = ("color", "depth", "mask", "normal")


def orbit(scene: Scene, count: int, radius: float = 5.0, height: float = 2.0
          ) -> list[Camera]:
    return [replace(scene.camera, eye=(radius * np.sin(a), height, radius * np.cos(a)),
                    size=(40, 30), name=f"view{i}")
            for i, a in enumerate(np.linspace(0.0, 2 * np.pi, count, endpoint=False))]


@contextmanager
def counted(renderer: Renderer) -> Iterator[dict[str, int]]:
    """The passes recorded and replayed inside the block."""
    counters = renderer.draw_context.counters
    before = (counters.passes_recorded, counters.passes_replayed)
    spent: dict[str, int] = {}
    try:
        yield spent
    finally:
        spent["recorded"] = counters.passes_recorded - before[0]
        spent["replayed"] = counters.passes_replayed - before[1]


def recorded_anew(renderer: Renderer, draw: Callable[[], list[Frame]]) -> list[Frame]:
    """What ``draw`` gives with every pass recorded from scratch."""
    renderer.executor.replays = False
    try:
        return draw()
    finally:
        renderer.executor.replays = True


def assert_same_frames(frames: list[Frame], expected: list[Frame]) -> None:
    assert len(frames) == len(expected)
    for frame, want in zip(frames, expected, strict=True):
        assert frame.camera == want.camera
        assert np.array_equal(frame.color, want.color), frame.camera
        for name, plane in want.outputs.items():
            assert np.array_equal(frame.outputs[name], plane), (frame.camera, name)


@pytest.mark.parametrize("pipelined", [False, True])
@pytest.mark.parametrize("name", ["shadows.toml", "textured.toml", "materials.toml",
                                  "gl21_fixed_function.toml", "spot.toml"])
def test_replayed_views_are_the_views_recorded_anew(renderer: Renderer, name: str,
                                                     pipelined: bool) -> None:
    scene = load_scene(SCENES / name)
    cameras = orbit(scene, 5)

    def views() -> list[Frame]:
        return list(renderer.iter_views(scene, cameras, outputs=OUTPUTS, pipelined=pipelined))

    def loop() -> list[Frame]:
        return [renderer.render(scene.seen_by(c), outputs=OUTPUTS) for c in cameras]

    expected = recorded_anew(renderer, views)
    with counted(renderer) as spent:
        assert_same_frames(views(), expected)
    assert spent["replayed"] >= 3, spent  # the orbit's views after the first replay
    with counted(renderer) as spent:
        assert_same_frames(loop(), expected)
    assert spent["replayed"] >= 4, spent


def test_an_infinite_viewer_packs_its_lights_for_each_camera(renderer: Renderer) -> None:
    # Its halfway vectors follow the view direction: the lights block is per camera.
    scene = replace(load_scene(SCENES / "materials.toml"), viewer="infinite")
    cameras = orbit(scene, 4)
    expected = recorded_anew(renderer, lambda: list(renderer.iter_views(scene, cameras)))
    with counted(renderer) as spent:
        assert_same_frames(list(renderer.iter_views(scene, cameras)), expected)
    assert spent["replayed"] >= 2


def test_the_uber_program_replays_its_switches(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "materials.toml")
    cameras = orbit(scene, 4)

    def views() -> list[Frame]:
        return list(renderer.iter_views(scene, cameras, uber=True, outputs=OUTPUTS))

    expected = recorded_anew(renderer, views)
    with counted(renderer) as spent:
        assert_same_frames(views(), expected)
    assert spent["replayed"] >= 2


def test_another_scene_between_two_views_is_not_replayed_over(renderer: Renderer) -> None:
    # Scene B shares A's programs and writes its own uniforms into them; A's next view
    # is recorded again, not played with B's values left in the programs.
    a = load_scene(SCENES / "materials.toml")
    b = replace(a, objects=tuple(replace(o, transform=replace(o.transform,
                                                              scale=(0.5, 0.5, 0.5)))
                                 for o in a.objects))
    ca, cb = orbit(a, 3), orbit(b, 3, radius=4.0)

    def interleaved() -> list[Frame]:
        return [renderer.render(scene.seen_by(camera), outputs=OUTPUTS)
                for pair in zip(ca, cb, strict=True)
                for scene, camera in ((a, pair[0]), (b, pair[1]))]

    expected = recorded_anew(renderer, interleaved)
    with counted(renderer) as spent:
        assert_same_frames(interleaved(), expected)
    assert spent["replayed"] == 0


def test_a_camera_that_culls_otherwise_is_recorded_again(renderer: Renderer) -> None:
    # Inside the sphere its back faces show: the plan draws them, the pass is recorded.
    scene = load_scene(SCENES / "single_directional.toml")
    outside = orbit(scene, 2)
    inside = replace(outside[0], eye=(0.0, 0.0, 0.2), name="inside")
    cameras = [*outside, inside, replace(outside[1], name="out again")]

    def views() -> list[Frame]:
        return list(renderer.iter_views(scene, cameras, outputs=OUTPUTS))

    expected = recorded_anew(renderer, views)
    with counted(renderer) as spent:
        assert_same_frames(views(), expected)
    assert spent["recorded"] >= 3  # the first view, the inside one, the one after it


def test_a_far_camera_is_recorded_in_its_own_render_origin(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "single_directional.toml")
    near = orbit(scene, 2)
    moved = 1e6
    far = replace(scene, objects=tuple(
        replace(o, transform=replace(o.transform, translate=(
            o.transform.translate[0] + moved, *o.transform.translate[1:])))
        for o in scene.objects))
    far_cameras = [replace(c, eye=(c.eye[0] + moved, *c.eye[1:]),
                           target=(c.target[0] + moved, *c.target[1:])) for c in near]

    def views() -> list[Frame]:
        return [*renderer.iter_views(scene, near), *renderer.iter_views(far, far_cameras)]

    expected = recorded_anew(renderer, views)
    with counted(renderer) as spent:
        assert_same_frames(views(), expected)
    # Near: one recording, replayed; far: each camera's own origin (the eye on a grid of
    # its view's scale), recorded when it moves to another cell.
    assert spent["recorded"] >= 2 and spent["replayed"] >= 1, spent
    assert expected[2].color[..., :3].any()  # the far views show the sphere


def test_a_mirror_is_never_replayed(renderer: Renderer) -> None:
    # The reflection depends on the eye: every view records its passes.
    scene = load_scene(SCENES / "mirror.toml")
    cameras = orbit(scene, 3)
    with counted(renderer) as spent:
        list(renderer.iter_views(scene, cameras))
    assert spent["replayed"] == 0 and spent["recorded"] >= 6  # mirror + main, each view


def test_a_reload_or_forgotten_images_make_the_recording_stale(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "textured.toml")
    first, second, third = orbit(scene, 3)
    expected = recorded_anew(renderer, lambda: [
        renderer.render(scene.seen_by(c), outputs=OUTPUTS) for c in (first, second, third)])
    renderer.render(scene.seen_by(first), outputs=OUTPUTS)
    renderer.reload_shaders()  # the recording's programs are released
    with counted(renderer) as spent:
        after_reload = renderer.render(scene.seen_by(second), outputs=OUTPUTS)
    assert spent == {"recorded": 1, "replayed": 0}
    renderer.forget_images()  # and its textures
    with counted(renderer) as spent:
        after_forget = renderer.render(scene.seen_by(third), outputs=OUTPUTS)
    assert spent == {"recorded": 1, "replayed": 0}
    assert_same_frames([after_reload, after_forget], expected[1:])


def test_a_bad_camera_after_good_ones_is_refused_by_name(renderer: Renderer) -> None:
    # Field values that passed are not checked again; a new bad value always is.
    from pyshade.errors import SceneError

    scene = load_scene(SCENES / "single_directional.toml")
    good = orbit(scene, 3)
    bad = replace(good[0], eye=(float("nan"), 1.0, 2.0), name="bad")
    with pytest.raises(SceneError, match=r"camera\.eye"):
        list(renderer.iter_views(scene, [*good, bad]))
    same_as_target = replace(good[1], eye=good[1].target, name="blind")
    with pytest.raises(SceneError, match=r"camera\.target"):
        renderer.render(scene.seen_by(same_as_target))


def test_a_pass_of_more_meshes_than_the_cache_holds_draws_each(renderer: Renderer) -> None:
    # Each draw fetches its mesh just before it is drawn: a later draw's upload may
    # evict an earlier one's (already drawn), and that pass is not kept for a replay.
    from pyshade.scene import SceneObject, Transform, meshes

    shapes = (meshes.sphere(0.6, (16, 8)), meshes.cube(0.8), meshes.torus(0.5, 0.2))
    base = load_scene(SCENES / "single_directional.toml")
    scene = replace(base, objects=tuple(
        SceneObject(shape, base.objects[0].material, transform=Transform(
            translate=(1.6 * i - 1.6, 0.0, 0.0)), name=f"shape{i}")
        for i, shape in enumerate(shapes)))
    cameras = orbit(scene, 3, radius=6.0, height=1.0)
    saved = renderer.max_meshes
    renderer.max_meshes = 1
    try:
        with counted(renderer) as spent:
            frames = list(renderer.iter_views(scene, cameras, outputs=OUTPUTS))
        assert spent == {"recorded": 3, "replayed": 0}
    finally:
        renderer.max_meshes = saved
    expected = recorded_anew(renderer, lambda: list(
        renderer.iter_views(scene, cameras, outputs=OUTPUTS)))
    assert_same_frames(frames, expected)
    assert set(np.unique(frames[0].outputs["mask"])) == {0, 1, 2, 3}


def test_a_scene_refused_once_is_refused_again(renderer: Renderer, tmp_path: Path) -> None:
    # The checks after the rules (texture coordinates, the lights' block) must pass
    # before a scene counts as checked for the next view.
    import trimesh

    from pyshade.errors import MeshError
    from pyshade.scene import scene_from_dict

    trimesh.creation.icosphere(subdivisions=1).export(tmp_path / "ball.stl")
    scene = scene_from_dict({"objects": [{"mesh": "ball.stl", "material": {
        "emission_texture": {"checker": [2, 2]}}}]}, "s.toml", base_dir=tmp_path)
    for attempt in (scene, scene, scene.seen_by(orbit(scene, 2)[1])):
        with pytest.raises(MeshError, match="has no texture coordinates"):
            renderer.render(attempt)


@pytest.mark.parametrize("pipelined", [False, True])
def test_iter_views_refuses_a_malformed_camera_after_the_good_views(
        renderer: Renderer, pipelined: bool) -> None:
    # Each camera is checked by its own view, refused by name there, after the good ones
    # (a list size, too, is read only then).
    from pyshade.errors import SceneError

    scene = load_scene(SCENES / "single_directional.toml")
    good = orbit(scene, 2)
    short = replace(good[0], eye=(1.0, 2.0), name="short")  # type: ignore[arg-type]
    seen = []
    with pytest.raises(SceneError, match=r"camera\.eye"):
        views = renderer.iter_views(scene, [*good, short], pipelined=pipelined,
                                    size=[40, 30])  # type: ignore[arg-type]
        for frame in views:
            seen.append(frame.camera)
    # The pipeline reads view k - 1 after it checks and draws view k: the last good view
    # is still waiting to be read when the bad one is refused. One view at a time, every
    # good view comes out first.
    assert seen == (["view0"] if pipelined else ["view0", "view1"])
