"""What a shadow map holds is known only while it holds it: a map released, a draw into
it that raised, or reloaded shaders draw it again; a light has one map whatever sizes it
had; a host's leftover GL state does not reach the shadow pass. Each test compares with
a render of the same scene that had none of that happen."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import moderngl
import numpy as np
import pytest

from pyshade.render import Renderer
from pyshade.render.draw import shadow as shadow_pass
from pyshade.render.draw.context import DrawContext
from pyshade.scene import Light, Scene, load_scene

SCENES = Path(__file__).resolve().parents[2] / "scenes"


def _scene(direction: tuple[float, float, float] = (0.6, 1.5, 0.4),
           size: int = 256) -> Scene:
    scene = load_scene(SCENES / "shadows.toml").with_size((64, 48))
    light = Light("directional", direction=direction, casts_shadows=True,
                  shadow_map_size=size)
    return replace(scene, lights=(light,))


MOVED = (-0.8, 1.2, 0.3)


def _shadowed(renderer: Renderer, scene: Scene) -> np.ndarray:
    image = renderer.render(scene).color
    unshadowed = renderer.render(replace(scene, lights=(replace(
        scene.lights[0], casts_shadows=False),))).color
    assert (image != unshadowed).any()  # the comparison below sees the shadows
    return image


def test_a_depth_draw_that_raised_is_drawn_again(renderer: Renderer,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    expected = _shadowed(renderer, _scene(MOVED))
    renderer.render(_scene())  # the map now holds the first light
    real_draw = shadow_pass._draw_depth

    def raising(draw: DrawContext, program: moderngl.Program, shadow: object,
                framebuffer: moderngl.Framebuffer) -> None:
        framebuffer.clear(depth=1.0)  # half drawn: cleared, nothing in it
        raise RuntimeError("the driver failed mid-pass")

    monkeypatch.setattr(shadow_pass, "_draw_depth", raising)
    with pytest.raises(RuntimeError, match="mid-pass"):
        renderer.render(_scene(MOVED))
    monkeypatch.setattr(shadow_pass, "_draw_depth", real_draw)
    np.testing.assert_array_equal(renderer.render(_scene(MOVED)).color, expected)


def test_a_released_map_is_drawn_again(renderer: Renderer) -> None:
    expected = _shadowed(renderer, _scene())
    renderer.caches.release(memory="render_targets")
    np.testing.assert_array_equal(renderer.render(_scene()).color, expected)
    renderer.caches["shadow_maps"].clear()
    np.testing.assert_array_equal(renderer.render(_scene()).color, expected)


def test_reloaded_shaders_draw_the_maps_again(renderer: Renderer) -> None:
    renderer.render(_scene())
    drawn = renderer.shadow_passes
    renderer.render(_scene())
    assert renderer.shadow_passes == drawn  # unchanged light and casters: not redrawn
    renderer.reload_shaders()
    renderer.render(_scene())
    assert renderer.shadow_passes == drawn + 1


def test_a_light_keeps_one_map_whatever_sizes_it_had(renderer: Renderer) -> None:
    for size in (64, 128, 256, 32):
        renderer.render(_scene(size=size))
    maps = [key for key in renderer.caches["shadow_maps"] if key[0] == 0]
    assert maps == [(0, (32, 32))]


def test_the_shadow_pass_ignores_the_state_a_host_left(renderer: Renderer) -> None:
    expected = _shadowed(renderer, _scene(MOVED))
    renderer.render(_scene())  # so the next render draws the map again
    with renderer.current():
        renderer.ctx.enable(moderngl.CULL_FACE)  # as a host might leave it
        renderer.ctx.cull_face = "front_and_back"
        renderer.ctx.wireframe = True
    np.testing.assert_array_equal(renderer.render(_scene(MOVED)).color, expected)


def test_the_texture_cache_holds_at_least_one_draws_images(renderer: Renderer) -> None:
    with pytest.raises(ValueError, match=r"at least 4 \(one draw binds its texture"):
        renderer.max_textures = 3
    saved = renderer.max_textures
    renderer.max_textures = 4
    renderer.max_textures = saved


def test_an_empty_scene_under_a_shadow_casting_light_is_its_background(
        renderer: Renderer) -> None:
    from pyshade.reference.image import render_reference

    scene = replace(_scene(), objects=())
    image = renderer.render(scene).color
    assert (image == image[0, 0]).all()
    np.testing.assert_array_equal(image, renderer.render(replace(scene, lights=())).color)
    assert render_reference(scene).color.shape == image.shape
