"""Shadow maps against exact ray-cast shadows, and the lighting with their visibility."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.compare import compare_edge_tolerant, edge_pixels
from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.errors import RenderError, SceneError
from pyshade.plan import point_light_faces
from pyshade.reference import lighting as ref
from pyshade.reference.environment import cube_face_coordinates
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.reference.shadows import (
    exact_visibility,
    point_shadow_coordinates,
    shadowing_disagreement,
)
from pyshade.render import Renderer
from pyshade.scene import (
    Light,
    Scene,
    SceneObject,
    Texture,
    Transform,
    load_scene,
    meshes,
    scene_from_dict,
)

from ..conftest import SCENES
from ..support.twin import twin_image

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


LAMP = Light("point", position=(0.2, 1.6, 0.6), diffuse=(0.9, 0.9, 1.0), casts_shadows=True)


def test_point_light_shadows(renderer: Renderer) -> None:
    # Measured at 96 x 72: 0.14 % with the default 1024 faces, 0.42 % at 128.
    count, share = _disagreement(renderer, _scene(LAMP))
    assert share <= DEFAULT_BOUND, f"{count} pixels ({100 * share:.2f} %)"


@pytest.mark.parametrize("position", [(8.0, 8.0, 8.0), (0.0, 6.0, 0.0)])
def test_point_light_outside_the_scene(renderer: Renderer, position: tuple) -> None:
    # Far from the scene its faces' near plane must still start before the scene does along
    # every axis (the offset's largest component can be |offset| / sqrt(3)): measured 0.19 %
    # and 0.33 % (an earlier near plane from |offset| lost every shadow: 7 %).
    count, share = _disagreement(renderer, _scene(replace(LAMP, position=position)))
    assert share <= DEFAULT_BOUND, f"{count} pixels ({100 * share:.2f} %)"


def test_point_light_shadows_on_every_side(renderer: Renderer) -> None:
    # scenes/lantern.toml: the lamp among pillars; measured 0.10 % at 128 x 96, shadows on
    # five faces (all but +y: nothing hangs above the lamp).
    scene = load_scene(SCENES / "lantern.toml")
    count, share = _disagreement(renderer, scene)
    assert share <= DEFAULT_BOUND, f"{count} pixels ({100 * share:.2f} %)"
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.visibility is not None
    covered = frame.object_id > 0
    lamp = scene.lights[0]
    faces = point_shadow_coordinates(frame.position[covered] - np.asarray(lamp.position),
                                     0.1, 10.0)[:, 2]
    assert set(faces[frame.visibility[covered] < 0.5].tolist()) == {0, 1, 3, 4, 5}


def test_point_light_faces_project_where_the_lookup_reads() -> None:
    # Each face's view-projection (the shadow pass) and the lookup's own face choice and
    # depth formula (shadow/point_shadow_visibility.glsl) must name the same texel.
    rng = np.random.default_rng(7)
    bounds = np.array([[-2.0, -1.0, -2.0], [2.0, 1.5, 2.0]])
    faces, near, far = point_light_faces(LAMP, bounds)
    from_light = rng.normal(size=(4000, 3))
    points = from_light + np.asarray(LAMP.position)
    expected = point_shadow_coordinates(from_light, near, far)
    inside = (np.abs(from_light).max(axis=1) > near) & (np.abs(from_light).max(axis=1) < far)
    # Every point of the scene's bounding sphere lies between the faces' planes.
    centre, radius = bounds.mean(axis=0), np.linalg.norm(bounds[1] - bounds[0]) / 2
    sphere = rng.normal(size=(2000, 3))
    sphere = centre + radius * sphere / np.linalg.norm(sphere, axis=1, keepdims=True)
    major = np.abs(sphere - np.asarray(LAMP.position)).max(axis=1)
    assert major.min() >= near and major.max() <= far
    for f, matrix in enumerate(faces):
        on_face = inside & (expected[:, 2] == f)
        clip = np.c_[points[on_face], np.ones(on_face.sum())] @ matrix.T
        window = clip[:, :3] / clip[:, 3:] * 0.5 + 0.5
        np.testing.assert_allclose(window, expected[on_face][:, [0, 1, 3]], atol=1e-9)
        assert on_face.sum() > 100


def test_cube_face_coordinates_match_the_twin(backend: str) -> None:
    rng = np.random.default_rng(3)
    d = rng.normal(size=(3000, 3)).astype(np.float32)
    d[:6] = [[1, 1, 0], [-1, 1, 1], [0, 1, 1], [0, -2, -2], [3, -3, 3], [0, 0, -1]]  # ties
    gpu = run_glsl_function("texture/cube_face_coordinates.glsl", "cube_face_coordinates",
                            "vec3", {"d": ("vec3", d)}, backend=backend)
    expected = cube_face_coordinates(d.astype(np.float64))
    np.testing.assert_array_equal(gpu[:, 2], expected[:, 2])
    np.testing.assert_allclose(gpu[:, :2], expected[:, :2], atol=2e-7)


@pytest.mark.parametrize("light", [None, LAMP], ids=["directional", "point"])
def test_lighting_with_the_gpus_visibility_matches_the_twin(renderer: Renderer,
                                                            light: Light | None) -> None:
    scene = _scene(light)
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
    before = len(renderer.caches["shadow_maps"])
    plain = load_scene(SCENES / "spot.toml")
    renderer.render(plain)
    assert len(renderer.caches["shadow_maps"]) == before
    renderer.render(_scene(replace(_scene().lights[0], shadow_map_size=64)))
    assert (0, (64, 64)) in renderer.caches["shadow_maps"]
    renderer.render(_scene(replace(LAMP, shadow_map_size=32)))
    assert (0, (96, 64)) in renderer.caches["shadow_maps"]  # six faces, 3 x 2


@pytest.mark.parametrize(("light", "fragment"), [
    ({"type": "directional", "direction": [0, 1, 0], "casts_shadows": True,
      "shadow_map_size": 1000}, "not a positive power of two"),
    ({"type": "directional", "direction": [0, 1, 0], "casts_shadows": True,
      "shadow_map_size": 0}, "not a positive power of two"),
    ({"type": "point", "position": [0, 1, 0], "casts_shadows": True,
      "shadow_map_size": 8192}, "too large for a point light"),
    ({"type": "directional", "direction": [0, 1, 0], "shadow_pcf": 4}, "odd kernel"),
    ({"type": "directional", "direction": [0, 1, 0], "shadow_filter": "vsm"},
     "allowed: none, pcf"),
])
def test_bad_shadow_settings(light: dict, fragment: str) -> None:
    with pytest.raises(SceneError, match=fragment):
        scene_from_dict({"lights": [light], "objects": [{"mesh": "cube"}]}, "s.toml")


CHECKER = Texture(checker=(8, 4), checker_colors=((1.0, 0.9, 0.7), (0.4, 0.5, 0.9)))


@pytest.mark.parametrize(("shading", "light", "texture"), [
    ("gouraud", None, None), ("flat", None, None), ("gouraud", LAMP, None),
    ("flat", LAMP, None), ("gouraud", None, CHECKER), ("flat", None, CHECKER),
], ids=["gouraud", "flat", "gouraud-point", "flat-point", "gouraud-textured", "flat-textured"])
def test_gouraud_and_flat_are_shadowed_per_fragment(renderer: Renderer, shading: str,
                                                    light: Light | None,
                                                    texture: Texture | None) -> None:
    # Lit per vertex or per face, shadowed per fragment: the shadow-casting light's
    # diffuse and specular terms travel apart (shadowed_split; textured: for both of the
    # texture's sums) and are scaled by the fragment's visibility. Checked against the
    # reference image given the GPU's own visibility, and the visibility against exact
    # shadows.
    scene = _scene(light)
    scene = replace(scene, objects=tuple(replace(o, shading=shading, material=replace(
        o.material, texture=texture)) for o in scene.objects))
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.visibility is not None and (frame.visibility < 0.5).any()
    reference = render_reference(scene, visibility={0: frame.visibility})
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far,
                        primitive_id=reference.primitive_id if shading == "flat" else None)
    covered = reference.object_id > 0
    result = compare_edge_tolerant(frame.color, to_unorm8(reference.color), edges, covered)
    # A texture coordinate on a sharp checker edge may weight the squares a little
    # differently, float32 against float64 (tests/features/test_textures.py: bound 0.1 %).
    allowed = 0 if texture is None else 0.001 * covered.sum()
    assert result.interior_mismatches <= allowed, result.summary()
    assert result.edge_mismatch_fraction <= 0.005, result.summary()
    count, share = _disagreement(renderer, scene)
    assert share <= DEFAULT_BOUND, f"{count} pixels ({100 * share:.2f} %)"
    # And the shadows show: without them, the shadowed pixels the light reaches (the vertex
    # or face lit by it) are brighter.
    unshadowed = render_reference(scene, visibility={0: np.ones_like(frame.visibility)})
    brighter = unshadowed.color[..., :3].sum(axis=-1) > reference.color[..., :3].sum(axis=-1) \
        + 0.05
    dark = covered & (frame.visibility < 0.5)
    assert brighter[dark].sum() > 100 and not brighter[covered & (frame.visibility == 1)].any()


@pytest.mark.parametrize("shading", ["gouraud", "flat", "phong"])
def test_shadow_maps_of_later_lights_and_of_several(renderer: Renderer, shading: str) -> None:
    # A fill light first (no shadows), then the key light's shadows split in two identical
    # casting lights of half the intensity: maps 0 and 1 belong to lights 1 and 2 and see
    # the same visibility, which the frame reports for the first.
    key = _scene().lights[0]
    half = replace(key, diffuse=tuple(c / 2 for c in key.diffuse),
                   specular=tuple(c / 2 for c in key.specular))
    fill = Light("directional", direction=(-1.0, 0.5, 1.0), diffuse=(0.2, 0.2, 0.25))
    scene = replace(_scene(), lights=(fill, half, half), objects=tuple(
        replace(o, shading=shading) for o in _scene().objects))
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.visibility is not None and (frame.visibility < 0.5).any()
    reference = render_reference(scene, visibility={1: frame.visibility, 2: frame.visibility})
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far,
                        primitive_id=reference.primitive_id if shading == "flat" else None)
    covered = reference.object_id > 0
    result = compare_edge_tolerant(frame.color, to_unorm8(reference.color), edges, covered)
    assert result.interior_mismatches == 0, result.summary()


def test_shadow_limits_hold_for_scenes_built_in_code(renderer: Renderer) -> None:
    key = replace(_scene().lights[0], shadow_map_size=64)
    with pytest.raises(SceneError, match="at most four lights cast shadows"):
        renderer.render(replace(_scene(), lights=(key,) * 5))
    with pytest.raises(SceneError, match="no shadow maps"):
        renderer.render(replace(_scene(), lighting="gl21", lights=(key,), objects=tuple(
            replace(o, shading="gouraud") for o in _scene().objects)))
    with pytest.raises(SceneError, match="at most four lights cast shadows"):
        renderer.explain(replace(_scene(), lights=(key,) * 5))


def test_the_uber_program_refuses_per_vertex_shadows(renderer: Renderer) -> None:
    with pytest.raises(RenderError, match="Phong surfaces only"):
        renderer.render(replace(_scene(), objects=tuple(
            replace(o, shading="gouraud") for o in _scene().objects)), uber=True)


def test_at_most_four_shadow_casting_lights() -> None:
    with pytest.raises(SceneError, match="at most four"):
        scene_from_dict({"lights": [{"type": "directional", "direction": [0, 1, i],
                                     "casts_shadows": True} for i in range(5)],
                         "objects": [{"mesh": "cube"}]})
