"""The GPU computes the lighting equation of docs/lighting.md: shading only, against the twin.

The GPU writes, per pixel, the position and interpolated normal it lit with; the NumPy
twin evaluates the equation on exactly those inputs in float64. 8-bit colours must agree
within 1 level everywhere, float32 colours within a tight relative error.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.compare import compare_images, write_failure_images
from pyshade.reference.lighting import to_unorm8
from pyshade.render import Renderer
from pyshade.scene import Scene, load_scene

from ..conftest import ARTIFACTS, SCENES
from ..support.twin import twin_image

SCENE_FILES = ["single_directional", "point_attenuated", "spot", "mixed_lights", "showcase"]


def _with_specular_model(scene: Scene, model: str) -> Scene:
    objects = tuple(replace(o, material=replace(o.material, specular_model=model))
                    for o in scene.objects)
    return replace(scene, objects=objects)


def _variants() -> list[tuple[str, str]]:
    cases = [(name, "as-written") for name in SCENE_FILES]
    cases += [(name, model) for name in ("single_directional", "mixed_lights")
              for model in ("phong", "blinn")]
    # Under an infinite viewer the directional lights' halfway vectors come packed from
    # the host; Fresnel reads them too.
    cases += [("mixed_lights", "infinite-viewer"), ("mixed_lights", "infinite-viewer-fresnel"),
              ("mixed_lights", "two-sided"),
              ("mixed_lights", "ungated")]
    return cases


def _scene(name: str, variant: str) -> Scene:
    scene = load_scene(SCENES / f"{name}.toml")
    if name == "showcase":
        scene = scene.with_size((128, 96))
    if variant in ("phong", "blinn"):
        scene = _with_specular_model(scene, variant)
    elif variant == "infinite-viewer":
        scene = replace(scene, viewer="infinite")
    elif variant == "infinite-viewer-fresnel":
        scene = replace(scene, viewer="infinite", objects=tuple(
            replace(o, material=replace(o.material, kind="metal", fresnel=True))
            for o in scene.objects))
    elif variant == "two-sided":
        scene = replace(scene, two_sided=True)
    elif variant == "ungated":
        scene = replace(scene, gated_specular=False)
    return scene


@pytest.mark.parametrize(("name", "variant"), _variants())
def test_gpu_matches_twin_8bit(renderer: Renderer, name: str, variant: str) -> None:
    scene = _scene(name, variant)
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.object_id is not None
    covered = frame.object_id > 0
    assert covered.mean() > 0.1, "the scene should fill a good part of the image"
    expected = to_unorm8(twin_image(scene, frame))
    result = compare_images(frame.color, expected, threshold=1.0, channels=4)
    if not result.ok:
        write_failure_images(ARTIFACTS, f"twin-{name}-{variant}-{renderer.backend}",
                             frame.color, expected, result)
    assert result.ok, result.summary()


@pytest.mark.parametrize("name", SCENE_FILES)
def test_gpu_matches_twin_float32(renderer: Renderer, name: str) -> None:
    scene = _scene(name, "as-written")
    frame = renderer.render(scene, dtype="float32", surface_outputs=True)
    assert frame.color.dtype == np.float32
    assert np.isfinite(frame.color).all()
    expected = twin_image(scene, frame)
    error = np.abs(frame.color.astype(np.float64) - expected)
    tolerance = 2e-5 + 2e-4 * np.abs(expected)
    worst = float((error / tolerance).max())
    assert worst <= 1.0, f"float32 vs float64: worst error {worst:.2f}x the tolerance"


def test_float_target_keeps_values_past_one(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "single_directional.toml")
    bright = replace(scene, lights=tuple(replace(light, diffuse=(4.0, 4.0, 4.0))
                                         for light in scene.lights))
    frame = renderer.render(bright, dtype="float32")
    assert frame.color[..., :3].max() > 1.5  # kept, not clamped
    eight_bit = renderer.render(bright).color
    assert eight_bit[..., :3].max() == 255


def test_uncovered_pixels_are_background(renderer: Renderer) -> None:
    scene = replace(load_scene(SCENES / "single_directional.toml"),
                    background=(0.2, 0.4, 0.6, 0.8))
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.object_id is not None
    background = frame.color[frame.object_id == 0]
    assert background.size
    np.testing.assert_array_equal(background, np.tile([51, 102, 153, 204], (len(background), 1)))
    assert (frame.color[frame.object_id > 0, 3] == 255).all()
