"""Shadow maps against exact ray-cast shadows, and the lighting with their visibility."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade import meshes
from pyshade.errors import SceneError
from pyshade.reference import lighting as ref
from pyshade.reference.lighting import to_unorm8
from pyshade.reference.shadows import exact_visibility, shadowing_disagreement
from pyshade.render import Renderer
from pyshade.scene import Light, Scene, SceneObject, Transform, load_scene, scene_from_dict

from .conftest import SCENES
from .twin import twin_image

# The stated bound for the default maps (1024 x 1024, PCF 3 x 3): pixels whose shadowing
# disagrees with exact shadows, as a share of the pixels the light reaches. Measured on
# scenes/shadows.toml at 96 x 72: 0.02 % (directional); 0.32 % at 256 x 256, 0 at 2048.
DEFAULT_BOUND = 0.005


def _scene(light: Light | None = None, size: tuple[int, int] = (96, 72)) -> Scene:
    scene = load_scene(SCENES / "shadows.toml").with_size(size)
    return scene if light is None else replace(scene, lights=(light,))


def _disagreement(renderer: Renderer, scene: Scene) -> tuple[int, float]:
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.object_id is not None and frame.visibility is not None
    covered = frame.object_id > 0
    P = frame.position[covered].astype(np.float64)
    m = frame.normal[covered].astype(np.float64)
    light = scene.lights[0]
    s = (np.broadcast_to(np.asarray(light.direction, float), P.shape)
         if light.type == "directional" else np.asarray(light.position) - P)
    reached = (ref.lambert(s, m) > 0) & (ref.spot_factor(light, s) > 0)
    exact = exact_visibility(scene, P, light)
    return shadowing_disagreement(frame.visibility[covered], exact, reached)


def test_default_shadow_map_agrees_with_exact_shadows(renderer: Renderer) -> None:
    count, share = _disagreement(renderer, _scene())
    assert share <= DEFAULT_BOUND, f"{count} pixels ({100 * share:.2f} %) shadowed differently"


def test_finer_maps_disagree_less(renderer: Renderer) -> None:
    light = _scene().lights[0]
    coarse = _disagreement(renderer, _scene(replace(light, shadow_map_size=128)))[1]
    fine = _disagreement(renderer, _scene(replace(light, shadow_map_size=2048)))[1]
    assert coarse > fine and coarse > 0


def test_spot_light_shadows(renderer: Renderer) -> None:
    spot = Light("spot", position=(-0.5, 2.5, 1.0), direction=(0.25, -1.0, -0.3),
                 spot_cutoff=40, diffuse=(0.9, 0.9, 1.0), casts_shadows=True)
    count, share = _disagreement(renderer, _scene(spot))
    assert share <= DEFAULT_BOUND, f"{count} pixels ({100 * share:.2f} %)"


def test_lighting_with_the_gpus_visibility_matches_the_twin(renderer: Renderer) -> None:
    scene = _scene()
    frame = renderer.render(scene, surface_outputs=True)
    expected = to_unorm8(twin_image(scene, frame))
    assert np.abs(frame.color.astype(int) - expected.astype(int)).max() <= 1
    assert frame.visibility is not None and (frame.visibility < 0.5).any()  # shadows exist


def test_exact_visibility_of_a_point_under_a_sphere() -> None:
    scene = Scene(objects=(SceneObject(meshes.sphere(1.0, (32, 16)),
                                       transform=Transform(translate=(0.0, 2.0, 0.0))),))
    above = Light("directional", direction=(0.0, 1.0, 0.0))
    points = np.array([[0.0, 0.0, 0.0], [3.0, 0.0, 0.0]])
    np.testing.assert_array_equal(exact_visibility(scene, points, above), [False, True])
    lamp = Light("point", position=(0.0, 0.5, 0.0))  # between the point and the sphere
    np.testing.assert_array_equal(exact_visibility(scene, points[:1], lamp), [True])


def test_no_shadow_resources_without_a_casting_light(renderer: Renderer) -> None:
    before = len(renderer._shadow_maps)
    plain = load_scene(SCENES / "spot.toml")
    renderer.render(plain)
    assert len(renderer._shadow_maps) == before
    renderer.render(_scene(replace(_scene().lights[0], shadow_map_size=64)))
    assert (0, 64) in renderer._shadow_maps


@pytest.mark.parametrize(("light", "fragment"), [
    ({"type": "directional", "direction": [0, 1, 0], "casts_shadows": True,
      "shadow_map_size": 1000}, "not a positive power of two"),
    ({"type": "directional", "direction": [0, 1, 0], "casts_shadows": True,
      "shadow_map_size": 0}, "not a positive power of two"),
    ({"type": "point", "position": [0, 1, 0], "casts_shadows": True}, "cube maps"),
    ({"type": "directional", "direction": [0, 1, 0], "shadow_pcf": 4}, "odd kernel"),
    ({"type": "directional", "direction": [0, 1, 0], "shadow_filter": "vsm"},
     "allowed: none, pcf"),
])
def test_bad_shadow_settings(light: dict, fragment: str) -> None:
    with pytest.raises(SceneError, match=fragment):
        scene_from_dict({"lights": [light], "objects": [{"mesh": "cube"}]}, "s.toml")


def test_shadows_need_per_fragment_shading() -> None:
    with pytest.raises(SceneError, match="need shading"):
        scene_from_dict({"lights": [{"type": "directional", "direction": [0, 1, 0],
                                     "casts_shadows": True}],
                         "objects": [{"mesh": "cube", "shading": "gouraud"}]})
    with pytest.raises(SceneError, match="at most four"):
        scene_from_dict({"lights": [{"type": "directional", "direction": [0, 1, i],
                                     "casts_shadows": True} for i in range(5)],
                         "objects": [{"mesh": "cube"}]})
