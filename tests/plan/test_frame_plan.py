"""The frame plan: passes as objects, one features_for for every pass, shadow maps drawn
once per frame and shared by the mirror's pass, which the twin draws from the same plan."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.compare import compare_edge_tolerant, dilate, edge_pixels
from pyshade.errors import RenderError
from pyshade.plan import SHADOW_FEATURES, features_for, plan_frame
from pyshade.plan.draw_order import draw_order
from pyshade.reference.image import ReferenceFrame, render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.reference.shadows import exact_visibility
from pyshade.render import Renderer
from pyshade.scene import Scene, load_scene, scene_from_dict

from ..conftest import SCENES

LIGHTS = {
    "directional": {"type": "directional", "direction": [0.5, 1.6, 0.9],
                    "diffuse": [0.9, 0.85, 0.8], "specular": [0.6, 0.6, 0.6]},
    "spot": {"type": "spot", "position": [0.6, 2.2, 0.9], "direction": [-0.3, -1.0, -0.6],
             "cutoff": 45.0, "exponent": 2.0, "diffuse": [0.9, 0.85, 0.8]},
    "point": {"type": "point", "position": [0.7, 1.5, 0.8], "diffuse": [0.9, 0.85, 0.8],
              "specular": [0.5, 0.5, 0.5]},
}
# Stated bound, as the mirror test's: mismatches on silhouettes, depth edges and (in the
# mirror) shadow boundaries, as a share of the covered pixels (measured at 64 x 48 on EGL
# and OSMesa: at most 0.13 %; reading the real maps without the reflection: 3.4 to 4.5 %).
MAX_EDGE_FRACTION = 0.005


def _mirror_scene(light: str, size: tuple[int, int] = (64, 48)) -> Scene:
    """A mirror wall behind a ball and a block on a floor, one shadow-casting light in
    front of the wall: the wall shows the floor with the objects' shadows on it."""
    return scene_from_dict({
        "camera": {"eye": [0.4, 1.3, 3.4], "target": [0.0, 0.0, -0.6], "size": list(size),
                   "fov_y": 50},
        "render": {"global_ambient": [0.1, 0.1, 0.12], "background": [0.1, 0.12, 0.2, 1.0]},
        "lights": [{**LIGHTS[light], "casts_shadows": True}],
        "objects": [
            {"name": "wall", "mesh": "plane", "size": [4.0, 3.0],
             "transform": {"translate": [0.0, 0.9, -1.6], "rotate": [90.0, 0.0, 0.0]},
             "material": {"diffuse": [0.1, 0.1, 0.12], "specular": 0.2,
                          "reflectivity": 0.7, "mirror": True}},
            {"name": "floor", "mesh": "plane", "size": [4.0, 4.0],
             "transform": {"translate": [0.0, -0.5, 0.0]},
             "material": {"diffuse": [0.8, 0.8, 0.75]}},
            {"name": "ball", "mesh": "sphere", "radius": 0.35, "segments": [32, 16],
             "transform": {"translate": [-0.45, -0.1, -0.6]},
             "material": {"diffuse": [0.85, 0.3, 0.2], "specular": 0.5, "shininess": 32}},
            {"name": "block", "mesh": "cube", "size": 0.45,
             "transform": {"translate": [0.45, -0.27, -0.9], "rotate": [0.0, 25.0, 0.0]},
             "material": {"diffuse": [0.3, 0.5, 0.85]}},
        ]})


def test_the_plan_lists_shadow_mirror_main_and_readback_passes_in_order() -> None:
    scene = _mirror_scene("point").prepared()
    plan = plan_frame(scene)
    assert [p.kind for p in plan.passes] == ["shadow", "mirror", "main", "readback"]
    shadow, = plan.shadows
    assert shadow.map_size == (3 * shadow.face_size, 2 * shadow.face_size)  # six faces
    assert len(shadow.views) == 6 and len(shadow.draws) == len(scene.objects)
    assert plan.mirror is not None and plan.mirror.mirror_index == 0
    assert [d.obj.name for d in plan.mirror.draws] == ["floor", "ball", "block"]
    assert all(d.features.clip_plane for d in plan.mirror.draws)
    assert [d.index for d in plan.main.draws] == draw_order(scene)
    assert plan.main.draws[0].features.mirror and plan.main.draws[1].features.shadows
    assert plan.describe()[0].startswith("shadow: light 0 (point)")
    assert plan.describe()[-1] == "readback: color"
    assert plan_frame(load_scene(SCENES / "spot.toml")).passes[0].kind == "main"


def test_the_reflection_reads_the_real_maps_through_the_mirror() -> None:
    # A point of the reflected scene is the reflection of a real point: the real maps'
    # lookup after the reflection takes it to the same light-space position.
    scene = _mirror_scene("spot").prepared()
    plan = plan_frame(scene)
    assert plan.mirror is not None
    reflect = plan.mirror.reflect
    np.testing.assert_allclose(reflect @ reflect, np.eye(4), atol=1e-12)
    real = np.array([0.3, -0.2, -0.4, 1.0])
    shadow = plan.shadows[0]
    np.testing.assert_allclose(plan.mirror.shadow_lookup(shadow) @ (reflect @ real),
                               shadow.lookup @ real, atol=1e-12)
    mirrored_light = plan.mirror.scene.lights[0]
    np.testing.assert_allclose((reflect @ [*scene.lights[0].position, 1.0])[:3],
                               mirrored_light.position, atol=1e-12)


def test_blended_objects_come_last_back_to_front() -> None:
    scene = load_scene(SCENES / "transparency.toml").prepared()
    draws = plan_frame(scene).main.draws
    assert [d.index for d in draws] == draw_order(scene)
    blended = [d.blended for d in draws]
    assert blended == sorted(blended) and any(blended)


def test_features_for_decides_every_pass() -> None:
    scene = _mirror_scene("directional").prepared()
    ball = scene.objects[2]
    main = features_for(scene, ball, "main")
    assert main.shadows == ((0, 3, False),) and not main.clip_plane
    mirrored, _ = scene.mirrored()
    assert features_for(mirrored, mirrored.objects[1], "mirror") == replace(
        main, clip_plane=True)
    assert features_for(scene, ball, "shadow") == SHADOW_FEATURES
    assert features_for(scene, ball, "main", outputs=("depth",)).outputs == ("depth",)
    assert features_for(scene, ball, True).surface_outputs  # the older bool form
    with pytest.raises(RenderError, match="unknown pass 'shadows'; passes are shadow"):
        features_for(scene, ball, "shadows")  # type: ignore[arg-type]
    with pytest.raises(RenderError, match="readback pass draws nothing"):
        features_for(scene, ball, "readback")


def test_explain_lists_the_passes_of_the_plan(renderer: Renderer) -> None:
    scene = _mirror_scene("point")
    plan = renderer.frame_plan(scene.prepared())
    reports = renderer.explain(scene)
    assert plan.mirror is not None
    expected = [(d.obj.name, d.features) for d in sorted(plan.main.draws, key=lambda d: d.index)]
    expected += [(f"{d.obj.name} (in the mirror)", d.features) for d in plan.mirror.draws]
    expected += [("shadow maps", SHADOW_FEATURES)]
    assert [(r.object_name, r.features) for r in reports] == expected


@pytest.mark.parametrize("light", sorted(LIGHTS))
def test_a_mirror_draws_each_shadow_map_once_per_frame(renderer: Renderer, light: str) -> None:
    scene = _mirror_scene(light)
    moved = replace(scene, lights=(replace(scene.lights[0], diffuse=(0.8, 0.8, 0.8)),))
    renderer.caches["shadow_maps"].clear()  # whatever earlier tests left in map 0
    before = renderer.shadow_passes
    renderer.render(scene)
    assert renderer.shadow_passes - before == 1  # not again for the mirror's pass
    renderer.render(scene)
    assert renderer.shadow_passes - before == 1  # nothing changed: the map is kept
    renderer.render(moved)
    assert renderer.shadow_passes - before == 2


def test_the_twin_draws_the_plan_it_is_given(renderer: Renderer) -> None:
    scene = _mirror_scene("directional")
    plan = renderer.frame_plan(scene.prepared())
    given = render_reference(scene, plan=plan)
    own = render_reference(scene)
    np.testing.assert_array_equal(given.color, own.color)
    np.testing.assert_array_equal(given.object_id, own.object_id)
    # Without the mirror's pass in the plan the mirror shows nothing reflected.
    bare = render_reference(scene, plan=replace(plan, mirror=None))
    assert bare.reflection is None
    assert (np.abs(bare.color - own.color).max(axis=-1) > 0.01)[own.object_id == 1].any()
    # A draw left out of the main pass is not drawn: its pixels are the background's.
    dropped = max(plan.main.draws, key=lambda d: int((own.object_id == d.index + 1).sum()))
    kept = tuple(d for d in plan.main.draws if d is not dropped)
    without = render_reference(scene, plan=replace(plan, main=replace(plan.main, draws=kept)))
    assert not (without.object_id == dropped.index + 1).any()
    assert (own.object_id == dropped.index + 1).any()


def test_views_of_a_mirror_draw_each_shadow_map_once(renderer: Renderer) -> None:
    scene = _mirror_scene("spot")
    cameras = [replace(scene.camera, name=f"view {k}", eye=(0.4 + 0.3 * k, 1.3, 3.4))
               for k in range(3)]
    renderer.render(replace(scene, lights=(replace(scene.lights[0], position=(0.5, 2.0, 1.0)),)))
    before = renderer.shadow_passes
    frames = renderer.render_views(scene, cameras)
    assert renderer.shadow_passes - before == 1  # one light: once for every view and mirror
    for camera in cameras:
        single = renderer.render(scene.seen_by(camera)).color
        np.testing.assert_array_equal(frames[camera.name].color, single)


def _reflection_visibility(scene: Scene, plain: ReferenceFrame) -> np.ndarray:
    """Exact visibility of the light at what the mirror shows (the reflected scene's
    points, lit by the reflected light), 1 where it shows the background."""
    assert plain.reflection is not None
    mirrored, _ = scene.prepared().mirrored()
    covered = plain.reflection.object_id > 0
    visibility = np.ones(covered.shape)
    points = plain.reflection.position[covered]
    visibility[covered] = exact_visibility(mirrored, points, mirrored.directed_lights()[0])
    return visibility


@pytest.mark.parametrize("light", sorted(LIGHTS))
def test_a_mirror_with_shadows_matches_the_twin(renderer: Renderer, light: str) -> None:
    # The main pass is lit with the GPU's own visibility (its maps are checked against
    # exact shadows in test_shadows); the mirror's pass with exact visibility, so a map
    # looked up from the wrong place in the reflection shows as interior mismatches.
    scene = _mirror_scene(light)
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.visibility is not None and (frame.visibility < 0.5).any()
    plain = render_reference(scene)
    seen = _reflection_visibility(scene, plain)
    mirror = plain.object_id == 1
    assert (mirror & (seen < 0.5)).sum() > 20  # the mirror shows shadows
    reference = render_reference(scene, visibility={0: frame.visibility},
                                 reflection_visibility={0: seen})
    assert reference.reflection is not None
    camera = scene.camera
    edges = edge_pixels(reference.object_id, reference.depth, near=camera.near, far=camera.far)
    edges |= mirror & edge_pixels(reference.reflection.object_id, reference.reflection.depth,
                                  near=camera.near, far=camera.far)
    boundary = dilate(seen < 0.5) & dilate(seen >= 0.5)
    edges |= mirror & dilate(boundary)
    result = compare_edge_tolerant(frame.color, to_unorm8(reference.color), edges,
                                   reference.object_id > 0)
    assert result.interior_mismatches == 0, result.summary()
    assert result.edge_mismatch_fraction <= MAX_EDGE_FRACTION, result.summary()


@pytest.mark.parametrize("light", sorted(LIGHTS))
def test_the_uber_program_draws_a_mirror_with_shadows_as_the_variants(
        renderer: Renderer, light: str) -> None:
    scene = _mirror_scene(light)
    specialised = renderer.render(scene, dtype="float32").color
    uber = renderer.render(scene, dtype="float32", uber=True).color
    assert np.abs(specialised - uber).max() <= 2e-4


def test_the_frame_plan_doc_runs_and_prints_what_it_shows(
        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    doc = (SCENES.parent / "docs" / "frame-plan.md").read_text()
    code, after = doc.split("```python\n", 1)[1].split("```\n", 1)
    shown = after.split("```text\n", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(SCENES.parent)
    exec(compile(code, "docs/frame-plan.md", "exec"), {})
    assert capsys.readouterr().out == shown
