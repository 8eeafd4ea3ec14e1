"""render() in a loop over the views of one scene takes over the last frame's plan where
only the camera changed: the same plans' draws and shadow passes, and every plane equal
to what a renderer that never drew the scene before gives."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from pyshade.render import Renderer
from pyshade.scene import Scene, load_scene

from ..conftest import SCENES

OUTPUTS = ("color", "depth", "mask", "normal")


def orbit(scene: Scene, count: int) -> list[Scene]:
    return [scene.seen_by(replace(scene.camera, eye=(5 * np.sin(a), 2.0, 5 * np.cos(a)),
                                  size=(40, 30)))
            for a in np.linspace(0.0, 2 * np.pi, count, endpoint=False)]


def test_a_render_loop_gives_the_planes_of_fresh_renders(renderer: Renderer,
                                                         backend: str) -> None:
    views = orbit(load_scene(SCENES / "shadows.toml"), 4)
    looped = [renderer.render(view, outputs=OUTPUTS) for view in views]
    for view, frame in zip(views, looped, strict=True):
        fresh = Renderer(backend)
        try:
            alone = fresh.render(view, outputs=OUTPUTS)
        finally:
            fresh.release()
        for name in OUTPUTS:
            assert np.array_equal(frame.outputs[name], alone.outputs[name]), name


def test_the_next_view_keeps_the_plans_camera_free_parts(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "shadows.toml").prepared()
    first, second = orbit(scene, 2)
    plan = renderer.frame_plan(first, outputs=("color", "depth"))
    again = renderer.frame_plan(second, outputs=("color", "depth"))
    assert plan.shadows and again.shadows is plan.shadows
    assert again.main.draws is plan.main.draws and again.scene is second
    # Another scene (its lights moved) is planned anew.
    lights = tuple(replace(light, position=(0.5, 4.0, 1.0)) if light.casts_shadows
                   else light for light in scene.lights)
    relit = renderer.frame_plan(replace(second, lights=lights), outputs=("color", "depth"))
    assert relit.shadows is not again.shadows and relit.main.draws is not again.main.draws
