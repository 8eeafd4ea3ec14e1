"""The named material table, plastic vs metal, Schlick's Fresnel, and achromatic mode."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.errors import SceneError
from pyshade.reference import lighting as ref
from pyshade.reference.lighting import to_unorm8
from pyshade.render import Renderer
from pyshade.scene import (
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    load_scene,
    meshes,
    scene_from_dict,
)
from pyshade.scene.named_materials import MATERIAL_NAMES, named_material

from ..conftest import SCENES
from ..support.reference_check import check_against_reference
from ..support.twin import twin_image

REQUIRED = ["brass", "bronze", "chrome", "copper", "gold", "pewter", "silver", "emerald",
            "jade", "obsidian", "pearl", "ruby", "turquoise"] + [
    f"{colour} {kind}" for kind in ("plastic", "rubber")
    for colour in ("black", "cyan", "green", "red", "white", "yellow")]


def test_table_has_the_classic_materials() -> None:
    assert set(REQUIRED) <= set(MATERIAL_NAMES)
    gold = named_material("gold")
    assert gold.kind == "metal"
    assert gold.diffuse == (0.75164, 0.60648, 0.22648) and gold.shininess == 51.2
    assert named_material("Red_Plastic").kind == "plastic"
    metals = {name for name in MATERIAL_NAMES if named_material(name).kind == "metal"}
    assert {"brass", "bronze", "chrome", "copper", "gold", "pewter", "silver"} <= metals
    assert not metals & {"emerald", "jade", "red plastic", "black rubber"}
    for name in MATERIAL_NAMES:
        assert 0 <= named_material(name).shininess <= 128  # the table is in GL's range


def test_names_in_scene_files_with_overrides() -> None:
    scene = load_scene(SCENES / "materials.toml")
    red, gold, copper, jade = (o.material for o in scene.objects)
    assert red == named_material("red plastic")
    assert gold == named_material("gold")
    assert copper.fresnel and copper.kind == "metal" and copper.specular_model == "phong"
    assert jade.shininess == 60 and jade.diffuse == named_material("jade").diffuse


def test_metal_highlight_defaults_to_its_colour() -> None:
    scene = scene_from_dict({"objects": [{"mesh": "cube", "material": {
        "kind": "metal", "diffuse": [0.9, 0.5, 0.1]}}]})
    assert scene.objects[0].material.specular == (0.9, 0.5, 0.1)
    plastic = scene_from_dict({"objects": [{"mesh": "cube", "material": {
        "diffuse": [0.9, 0.5, 0.1], "specular": 0.6}}]})
    assert plastic.objects[0].material.specular == (0.6, 0.6, 0.6)  # grey from one number


@pytest.mark.parametrize(("material", "fragment"), [
    ({"name": "goldd"}, "did you mean 'gold'"),
    ({"name": "unobtainium"}, "unknown material 'unobtainium'"),
    ({"fresnel": True}, "applies to metals only"),
    ({"kind": "glass"}, "allowed: plastic, metal"),
    ("adamantium", "unknown material"),
])
def test_bad_materials(material: object, fragment: str) -> None:
    with pytest.raises(SceneError, match=fragment):
        scene_from_dict({"objects": [{"mesh": "cube", "material": material}]}, "m.toml")


def test_fresnel_reflectance_limits() -> None:
    rho_s = np.array([[0.9, 0.6, 0.2]])
    # h along v: F = rho_s; h perpendicular to v: F = 1.
    np.testing.assert_allclose(ref.schlick_fresnel(rho_s, [[0, 0, 1.0]], [[0, 0, 2.0]]), rho_s)
    np.testing.assert_allclose(ref.schlick_fresnel(rho_s, [[1.0, 0, 0]], [[0, 0, 1.0]]),
                               [[1.0, 1.0, 1.0]])
    np.testing.assert_allclose(ref.schlick_fresnel(rho_s, [[0.0, 0, 0]], [[0, 0, 1.0]]),
                               [[1.0, 1.0, 1.0]])


def test_fresnel_glsl_matches_twin(backend: str, rng: np.random.Generator) -> None:
    from pyshade.compare.glsl_eval import run_glsl_function

    rho = rng.random((500, 3)).astype(np.float32)
    h = rng.normal(size=(500, 3)).astype(np.float32)
    v = rng.normal(size=(500, 3)).astype(np.float32)
    gpu = run_glsl_function("lighting/schlick_fresnel.glsl", "schlick_fresnel", "vec3",
                            {"rho_s": ("vec3", rho), "h": ("vec3", h), "v": ("vec3", v)},
                            backend=backend)
    np.testing.assert_allclose(gpu, ref.schlick_fresnel(rho, h, v), atol=2e-6)


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_material_classes_against_reference(renderer: Renderer, shading: str) -> None:
    scene = load_scene(SCENES / "materials.toml")
    scene = replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))
    check_against_reference(renderer, scene, f"materials-{shading}")


def test_material_classes_shading_only(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "materials.toml")
    frame = renderer.render(scene, surface_outputs=True)
    expected = to_unorm8(twin_image(scene, frame))
    assert np.abs(frame.color.astype(int) - expected.astype(int)).max() <= 1


def test_fresnel_whitens_a_metal_highlight_at_grazing_angles(renderer: Renderer) -> None:
    # Light and eye both near grazing over a copper plane: h is nearly perpendicular to
    # v, so F -> 1 and the highlight is nearly white instead of copper.
    camera = Camera(eye=(0.0, 0.15, 3.0), target=(0.0, 0.0, 0.0), size=(32, 32), fov_y=20)
    light = Light("directional", direction=(0.0, 0.05, -1.0), diffuse=(0, 0, 0),
                  specular=(1, 1, 1))
    copper = named_material("copper", ambient=(0, 0, 0), diffuse=(0, 0, 0), shininess=1)
    plane = SceneObject(meshes.plane((4.0, 4.0)), copper)
    plain = Scene(camera=camera, lights=(light,), objects=(plane,))
    lit = replace(plain, objects=(replace(plane, material=replace(copper, fresnel=True)),))
    a = renderer.render(plain, dtype="float32").color[20, 16, :3]
    b = renderer.render(lit, dtype="float32").color[20, 16, :3]
    assert a[0] > 2 * a[2]  # copper tint
    assert b.min() > 0.8 * b.max()  # nearly white
    assert (b > a).all()


def test_achromatic_mode_is_a_single_intensity(renderer: Renderer) -> None:
    scene = replace(load_scene(SCENES / "materials.toml"), achromatic=True)
    image = renderer.render(scene).color
    assert (image[..., 0] == image[..., 1]).all() and (image[..., 1] == image[..., 2]).all()
    check_against_reference(renderer, scene, "achromatic")
    # Single numbers in a scene file are grey colours.
    grey = scene_from_dict({"render": {"achromatic": True},
                            "lights": [{"type": "directional", "direction": [0, 0, 1],
                                        "diffuse": 0.5}],
                            "objects": [{"mesh": "plane", "material": {"diffuse": 0.8,
                                                                     "specular": 0}}]})
    assert grey.lights[0].diffuse == (0.5, 0.5, 0.5) and grey.achromatic
    flat_on = Scene(camera=Camera(size=(8, 8)), lights=grey.lights, achromatic=True,
                    objects=(replace(grey.objects[0], transform=replace(
                        grey.objects[0].transform, rotate=(90.0, 0.0, 0.0))),))
    value = renderer.render(flat_on, dtype="float32").color[4, 4, :3]
    np.testing.assert_allclose(value, [0.4, 0.4, 0.4], atol=1e-5)
    coloured = Material(diffuse=(1.0, 0.0, 0.0), specular=(0, 0, 0), ambient=(0, 0, 0))
    red = replace(flat_on, objects=(replace(flat_on.objects[0], material=coloured),))
    np.testing.assert_allclose(renderer.render(red, dtype="float32").color[4, 4, :3],
                               [0.5 * 0.2126] * 3, atol=1e-5)
