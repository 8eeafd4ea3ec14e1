"""The page's H key: shadows on and off as `pyshade view` has it (pyshade.viewer.controls:
every light's casts_shadows off), checked against the twin of the scene controls.apply
makes of the keys, as test_export_web.py checks the others. With shadows off the twin
needs no visibility of its own, so the image is held to the suite's usual bounds;
switched back on, the page draws its first frame again, pixel for pixel."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.gpu.embedding import shader_source
from pyshade.scene import Scene, load_scene
from pyshade.viewer import controls
from pyshade.web import web_refusals, write_page
from pyshade.web.payload import scene_payload, web_features

from ..conftest import SCENES
from ..features.test_shadows import LAMP
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.reference_check import check_image_against_reference

SIZE = (64, 48)


def _scene(light: str) -> Scene:
    scene = load_scene(SCENES / "shadows.toml").with_size(SIZE)
    if light == "point":  # six faces in one depth texture
        scene = replace(scene, lights=(LAMP,))
    assert any(light.casts_shadows for light in scene.lights)
    return scene


def test_the_unshadowed_variants_are_those_of_the_scene_h_makes() -> None:
    # What `pyshade view` draws after H: the scene controls.apply makes, every variant
    # without shadow lookups; only a scene with a shadow-casting light carries them.
    scene = _scene("directional")
    state, _ = controls.press(controls.ViewState(), "H", scene)
    after = controls.apply(scene, state)
    payload = scene_payload(scene)
    for unlit_by_maps, drawn in zip(after.objects, payload["objects"], strict=True):
        for shading in ("flat", "gouraud", "phong"):
            assert "#define PYSHADE_NUM_SHADOWS 1" in drawn["variants"][shading]["vertex"]
            source = shader_source(web_features(after, unlit_by_maps, shading),
                                   target="gles300")
            assert drawn["unshadowed"][shading] == {"vertex": source.vertex,
                                                    "fragment": source.fragment}
            assert "#define PYSHADE_NUM_SHADOWS " not in source.vertex + source.fragment
    plain = scene_payload(load_scene(SCENES / "materials.toml").with_size(SIZE))
    assert all(obj["unshadowed"] is None for obj in plain["objects"])


@pytest.mark.parametrize(("light", "keys"), [
    ("directional", ["H"]), ("directional", ["3", "H"]), ("point", ["H", "2"])])
def test_h_turns_shadows_off_and_on_as_pyshade_view(tmp_path: Path, browser: Browser,
                                                    light: str, keys: list[str]) -> None:
    scene = _scene(light)
    assert web_refusals(scene) == []
    page = browser.open(write_page(scene, tmp_path, SIZE), SIZE)
    state = controls.ViewState()
    for key in keys:
        page.press(key)
        state, _ = controls.press(state, key, scene)
    assert not state.shadows
    unshadowed = controls.apply(scene, state)
    drawn = page.pixels()
    check_image_against_reference(drawn, np.zeros(SIZE[::-1], bool), unshadowed,
                                  f"web-shadow-key-{light}-{'-'.join(keys)}",
                                  SWIFTSHADER_SUBPIXEL_BITS)
    # The shadows were there to drop: with them on, the same view is darker in places.
    page.press("H")
    shadowed = page.pixels()
    assert (drawn[..., :3].astype(int) - shadowed[..., :3]).max() > 20
    # R resets shadows to on with everything else: the first frame again.
    page.press("H")
    page.press("R")
    first = browser.open(write_page(scene, tmp_path / "again", SIZE), SIZE).pixels()
    np.testing.assert_array_equal(page.pixels(), first)
