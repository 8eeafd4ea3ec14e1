"""Unlit materials, emission / specular maps, embedded texture images (Texture.data) and
per-object two-sided lighting, against the twin and by hand; and their scene-file keys."""

from __future__ import annotations

import io
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.errors import SceneError
from pyshade.plan import features_for
from pyshade.render import Renderer
from pyshade.scene import (
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    Texture,
    Transform,
    meshes,
    scene_from_dict,
    validate,
)
from pyshade.scene.texels import texture_texels

from ..support.reference_check import check_against_reference
from ..support.vertex_colors import coloured

CHECKER = Texture(checker=(4, 2), checker_colors=((1.0, 0.8, 0.6), (0.2, 0.4, 0.9)),
                  filter="nearest")
STRIPES = Texture(checker=(8, 1), checker_colors=((1.0, 1.0, 1.0), (0.1, 0.3, 0.0)),
                  filter="bilinear", wrap="mirror", scale=(1.5, 1.0))


def _scene(shading: str, material: Material) -> Scene:
    return Scene(
        camera=Camera(eye=(0.0, 0.7, 3.2), size=(64, 48)),
        lights=(Light(type="directional", direction=(1.0, 1.0, 1.0)),
                Light(type="point", position=(-1.5, 1.0, 2.0), diffuse=(0.5, 0.4, 0.6))),
        global_ambient=(0.2, 0.2, 0.2),
        objects=(
            SceneObject(coloured(meshes.sphere(0.8, (24, 12))), material,
                        Transform(translate=(-0.7, 0.0, 0.0)), shading=shading),
            SceneObject(meshes.torus(0.5, 0.2, (24, 12)), material,
                        Transform(translate=(0.8, 0.0, 0.0), rotate=(60, 0, 0)),
                        shading=shading),
        ))


MAPPED = Material(diffuse=(0.8, 0.7, 0.6), specular=(0.9, 0.9, 0.9), emission=(0.3, 0.2, 0.1),
                  shininess=20, texture=CHECKER, emission_texture=STRIPES,
                  specular_texture=replace(CHECKER, checker_colors=((1.0, 1.0, 1.0),
                                                                    (0.0, 0.0, 0.0))))


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_emission_and_specular_maps_match_the_reference(renderer: Renderer,
                                                        shading: str) -> None:
    check_against_reference(renderer, _scene(shading, MAPPED), f"maps-{shading}")


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_unlit_materials_match_the_reference(renderer: Renderer, shading: str) -> None:
    check_against_reference(renderer, _scene(shading, replace(MAPPED, unlit=True)),
                            f"unlit-{shading}")


@pytest.mark.parametrize("unlit", [False, True])
@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_the_uber_program_draws_maps_and_unlit_as_the_variants(
        renderer: Renderer, shading: str, unlit: bool) -> None:
    scene = _scene(shading, replace(MAPPED, unlit=unlit))
    specialised = renderer.render(scene, dtype="float32").color
    uber = renderer.render(scene, dtype="float32", uber=True).color
    assert np.abs(specialised - uber).max() <= 2e-4


def test_an_unlit_quad_shows_diffuse_times_texel_times_vertex_colour_plus_emission(
        renderer: Renderer) -> None:
    plane = meshes.plane((2.0, 2.0))
    colour = np.array([0.5, 0.25, 1.0, 1.0])
    mesh = meshes.Mesh(plane.positions, plane.normals, plane.faces, shape=plane.shape,
                       colors=np.tile(colour, (len(plane.positions), 1)))
    texel = (0.8, 0.6, 0.4)
    material = Material(diffuse=(0.9, 0.8, 1.0), emission=(0.05, 0.1, 0.0), unlit=True,
                        texture=Texture(checker=(1, 1), checker_colors=(texel, texel)))
    scene = Scene(camera=Camera(eye=(0.0, 0.0, 3.0), size=(16, 16)),
                  lights=(Light(type="directional", direction=(0.0, 0.0, 1.0)),),
                  global_ambient=(0.5, 0.5, 0.5),
                  objects=(SceneObject(mesh, material, Transform(rotate=(90, 0, 0))),))
    expected = np.array(material.diffuse) * texel * colour[:3] + material.emission
    for shading in ("phong", "gouraud", "flat"):
        one = replace(scene, objects=(replace(scene.objects[0], shading=shading),))
        image = renderer.render(one, dtype="float32").color
        assert image[8, 8, :3] == pytest.approx(expected, abs=1e-6), shading


def _png(colour: tuple[int, int, int, int]) -> bytes:
    image = Image.new("RGBA", (4, 2), colour)
    image.putpixel((0, 0), (10, 200, 30, 255))
    stream = io.BytesIO()
    image.save(stream, format="PNG")
    return stream.getvalue()


def test_embedded_images_draw_as_the_same_image_from_a_file(renderer: Renderer,
                                                             tmp_path: Path) -> None:
    data = _png((200, 120, 40, 255))
    (tmp_path / "t.png").write_bytes(data)
    from_file = Texture(image=str(tmp_path / "t.png"), filter="bilinear")
    embedded = Texture(image="inside a model file", data=data, filter="bilinear")
    scene = _scene("phong", Material(texture=from_file))
    inline = _scene("phong", Material(texture=embedded))
    image = renderer.render(scene).color
    assert np.array_equal(image, renderer.render(inline).color)
    unnamed = _scene("phong", Material(texture=replace(embedded, image=None)))
    assert np.array_equal(image, renderer.render(unnamed).color)
    check_against_reference(renderer, inline, "embedded-image")


def test_an_unreadable_embedded_image_is_one_clear_error(renderer: Renderer) -> None:
    broken = Texture(image="model.glb image 0", data=b"not an image")
    with pytest.raises(SceneError, match=r"model\.glb image 0.*cannot be read as an image"):
        renderer.render(_scene("phong", Material(texture=broken)))


def _back_faces(two_sided: tuple[bool | None, bool | None], scene_two_sided: bool,
                lighting: str = "pyshade") -> Scene:
    """Two planes seen from below, lit from below: only two-sided lighting lights them."""
    plane = meshes.plane((1.2, 1.2), (2, 2))
    material = Material(diffuse=(0.8, 0.7, 0.6), ambient=(0.1, 0.1, 0.1),
                        specular=(0.4, 0.4, 0.4), shininess=10)
    shading = "gouraud"
    return Scene(
        camera=Camera(eye=(0.0, -3.0, 0.5), size=(64, 40)),
        lights=(Light(type="directional", direction=(0.3, -1.0, 0.4)),),
        global_ambient=(0.2, 0.2, 0.2), two_sided=scene_two_sided, lighting=lighting,  # type: ignore[arg-type]
        viewer="infinite" if lighting == "gl21" else "local",
        objects=tuple(SceneObject(plane, material, Transform(translate=(x, 0.0, 0.0)),
                                  shading=shading, two_sided=side)
                      for x, side in zip((-0.7, 0.7), two_sided, strict=True)))


@pytest.mark.parametrize("lighting", ["pyshade", "gl21"])
@pytest.mark.parametrize(("sides", "scene_two_sided"),
                         [((True, None), False), ((False, None), True)])
def test_two_sided_lighting_per_object(renderer: Renderer, sides: tuple[bool | None, ...],
                                       scene_two_sided: bool, lighting: str) -> None:
    scene = _back_faces(sides, scene_two_sided, lighting)  # type: ignore[arg-type]
    assert [features_for(scene, o, "main").two_sided for o in scene.objects] == [
        sides[0], scene_two_sided]
    check_against_reference(renderer, scene, f"two-sided-{lighting}-{scene_two_sided}")
    image = renderer.render(scene, dtype="float32").color
    left, right = image[20, 16, :3], image[20, 48, :3]
    lit, dark = (left, right) if sides[0] else (right, left)
    assert lit.sum() > dark.sum() + 0.3  # the two-sided plane takes the light's diffuse


# ------------------------------------------------------------------ scene-file keys

GOOD = {"mesh": "plane"}


def test_scene_file_keys_read_into_the_model(tmp_path: Path) -> None:
    Image.new("L", (2, 2), 128).save(tmp_path / "mask.png")
    scene = scene_from_dict({"objects": [{
        "mesh": "plane", "two_sided": True,
        "material": {"opacity": 0.4, "alpha_mode": "mask", "alpha_cutoff": 0.25,
                     "unlit": True, "emission_texture": "checker",
                     "specular_texture": {"checker": [2, 2]},
                     "opacity_texture": {"image": "mask.png"}}}]}, "s.toml", tmp_path)
    obj = scene.objects[0]
    m = obj.material
    assert (obj.two_sided, m.opacity, m.alpha_mode, m.alpha_cutoff, m.unlit) == (
        True, 0.4, "mask", 0.25, True)
    assert m.emission_texture is not None and m.emission_texture.checker == (8, 8)
    assert m.specular_texture is not None and m.specular_texture.checker == (2, 2)
    assert m.opacity_texture is not None and not m.opacity_texture.srgb  # data, not colour
    assert texture_texels(m.opacity_texture)[0, 0, 0] == pytest.approx(128 / 255)


@pytest.mark.parametrize(("material", "key", "fragment"), [
    ({"opacity": 1.5}, "objects[0].material.opacity", "out of range"),
    ({"alpha_cutoff": -1}, "objects[0].material.alpha_cutoff", "out of range"),
    ({"alpha_mode": "foo"}, "objects[0].material.alpha_mode",
     "unknown value 'foo' (allowed: opaque, mask, blend)"),
    ({"unlit": 1}, "objects[0].material.unlit", "true or false"),
    ({"opacty": 0.5}, "objects[0].material.opacty", "did you mean 'opacity'"),
    ({"emission_texture": {"checker": [2, 2], "fliter": "nearest"}},
     "objects[0].material.emission_texture.fliter", "did you mean 'filter'"),
    ({"opacity_texture": {"image": "missing.png"}},
     "objects[0].material.opacity_texture.image", "does not exist"),
    ({"specular_texture": "checker", "texture": {"checker": [2, 2],
                                                 "modulate_specular": True}},
     "objects[0].material.specular_texture", "keep one of them"),
])
def test_bad_material_keys(material: dict[str, object], key: str, fragment: str) -> None:
    with pytest.raises(SceneError) as info:
        scene_from_dict({"objects": [{**GOOD, "material": material}]}, "s.toml")
    assert info.value.key == key, str(info.value)
    assert fragment in str(info.value)


def test_bad_two_sided_key() -> None:
    with pytest.raises(SceneError, match=r"objects\[0\].two_sided: must be true or false"):
        scene_from_dict({"objects": [{**GOOD, "two_sided": "yes"}]}, "s.toml")


@pytest.mark.parametrize(("change", "key", "fragment"), [
    ({"opacity": 1.5}, "objects[0].material.opacity", "1.5 is out of range (allowed: [0, 1])"),
    ({"alpha_cutoff": -1}, "objects[0].material.alpha_cutoff",
     "-1.0 is out of range (allowed: [0, 1])"),
    ({"alpha_mode": "foo"}, "objects[0].material.alpha_mode",
     "unknown value 'foo' (allowed: opaque, mask, blend)"),
])
def test_scenes_built_in_code_meet_the_same_rules(renderer: Renderer, change: dict[str, object],
                                                  key: str, fragment: str) -> None:
    scene = Scene(source="code", objects=(SceneObject(meshes.plane(), replace(Material(),
                                                                               **change)),))
    with pytest.raises(SceneError) as info:
        validate(scene)
    assert info.value.key == key and fragment in str(info.value)
    from_file = {"opacity": 1.5, "alpha_cutoff": -1, "alpha_mode": "foo"}
    with pytest.raises(SceneError) as parsed:
        scene_from_dict({"objects": [{**GOOD, "material": {
            k: v for k, v in from_file.items() if k in change}}]}, "code")
    assert str(parsed.value) == str(info.value)
    with pytest.raises(SceneError, match=key.replace("[", r"\[").replace("]", r"\]")):
        renderer.render(scene)
