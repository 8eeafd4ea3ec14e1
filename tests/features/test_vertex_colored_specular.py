"""Vertex colours on glTF metals: COLOR_0 multiplies the base colour, so it reaches
rho_s = 0.04 (1 - m) + base c m (Material.vertex_color_specular = base m). Held against
the twin in every shading model and the uber program, and against a colour computed by
hand for a glTF file the test writes, read by the file route and the trimesh route."""

from __future__ import annotations

import base64
import json
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import trimesh

from pyshade.errors import SceneError
from pyshade.plan import features_for
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, load_scene, meshes
from pyshade.scene.assets import AssetWarning, load_asset
from pyshade.scene.from_trimesh import scene_from_trimesh
from pyshade.scene.model.validate import validate

from ..support.reference_check import check_against_reference
from ..support.vertex_colors import coloured

# A gold-like metal with metallic 0.75 (rho_d = base / 4, rho_s = 0.01 + 0.75 base).
BASE = (0.8, 0.5, 0.2)
M = 0.75
METAL = Material(diffuse=tuple(b * (1 - M) for b in BASE),  # type: ignore[arg-type]
                 specular=tuple(0.04 * (1 - M) + b * M for b in BASE),  # type: ignore[arg-type]
                 vertex_color_specular=tuple(b * M for b in BASE),  # type: ignore[arg-type]
                 shininess=12.0, kind="metal")


def _scene(shading: str) -> Scene:
    return Scene(
        camera=Camera(eye=(0.0, 0.8, 3.2), size=(64, 48)),
        lights=(Light(type="directional", direction=(1.0, 1.0, 1.0)),
                Light(type="point", position=(-1.5, 1.0, 2.0), diffuse=(0.5, 0.4, 0.6))),
        global_ambient=(0.1, 0.1, 0.1),
        objects=(
            SceneObject(coloured(meshes.sphere(0.8, (24, 12))), METAL, shading=shading),
            SceneObject(coloured(meshes.torus(0.5, 0.2, (24, 12)), seed=5),
                        replace(METAL, specular_model="phong"), shading=shading),
        ))


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_vertex_coloured_metals_match_the_reference(renderer: Renderer, shading: str) -> None:
    scene = _scene(shading)
    assert all(features_for(scene, obj).vertex_colored_specular for obj in scene.objects)
    check_against_reference(renderer, scene, f"vertex-colored-specular-{shading}")


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_the_vertex_colour_changes_the_highlight(renderer: Renderer, shading: str) -> None:
    # The same scene without the part of rho_s the colour multiplies: the classic rule.
    scene = _scene(shading)
    classic = replace(scene, objects=tuple(
        replace(o, material=replace(o.material, vertex_color_specular=(0.0, 0.0, 0.0)))
        for o in scene.objects))
    assert not features_for(classic, classic.objects[0]).vertex_colored_specular
    coloured_image = renderer.render(scene, dtype="float32").color
    classic_image = renderer.render(classic, dtype="float32").color
    assert np.abs(coloured_image - classic_image).max() > 0.1


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_the_uber_program_draws_them_as_the_variants(renderer: Renderer, shading: str) -> None:
    scene = _scene(shading)
    specialised = renderer.render(scene, dtype="float32").color
    uber = renderer.render(scene, dtype="float32", uber=True).color
    # Constant-folded and uniform-driven code round float32 differently now and then.
    assert np.abs(specialised - uber).max() <= 2e-4


def test_the_part_must_lie_within_rho_s() -> None:
    bad = replace(METAL, vertex_color_specular=(0.9, 0.5, 0.2))
    scene = replace(_scene("phong"), objects=(SceneObject(coloured(meshes.sphere()), bad),))
    with pytest.raises(SceneError, match=r"vertex_color_specular.*more than rho_s"):
        validate(scene)


QUAD = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
COLOUR = (0.5, 1.0, 0.25)


def _metal_quad_gltf(path: Path) -> Path:
    """A quad facing +z, one linear float COLOR_0 on its corners, a metallic 0.75
    material of base BASE (roughness 0.5): the file as any glTF writer would write it."""
    indices = np.array([0, 1, 2, 0, 2, 3], np.uint16)
    normals = np.tile(np.float32([0, 0, 1]), (4, 1))
    colours = np.tile(np.float32([*COLOUR, 1.0]), (4, 1))
    data = QUAD.tobytes() + normals.tobytes() + colours.tobytes() + indices.tobytes()
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
             {"buffer": 0, "byteOffset": 48, "byteLength": 48},
             {"buffer": 0, "byteOffset": 96, "byteLength": 64},
             {"buffer": 0, "byteOffset": 160, "byteLength": 12}]
    accessors = [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                  "min": [-1, -1, 0], "max": [1, 1, 0]},
                 {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                 {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC4"},
                 {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}]
    document = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64,"
                            + base64.b64encode(data).decode()}],
        "bufferViews": views, "accessors": accessors,
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [*BASE, 1.0],
                                                "metallicFactor": M,
                                                "roughnessFactor": 0.5}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1,
                                                   "COLOR_0": 2},
                                    "indices": 3, "material": 0}]}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    path.write_text(json.dumps(document))
    return path


def _head_on(obj: SceneObject) -> Scene:
    """The object seen and lit head-on: an infinite viewer along +z and a white
    directional light from +z (no ambient), so lambert = 1 and N.H = 1 on every pixel:
    I = rho_d' + rho_s' whatever the exponent."""
    return Scene(camera=Camera(eye=(0.0, 0.0, 4.0), size=(24, 24)),
                 lights=(Light(type="directional", direction=(0.0, 0.0, 1.0),
                               ambient=(0.0, 0.0, 0.0)),),
                 global_ambient=(0.0, 0.0, 0.0), viewer="infinite",
                 objects=(replace(obj, shading="phong"),))


@pytest.mark.parametrize("route", ["file", "trimesh"])
def test_a_vertex_coloured_metal_shows_the_colour_computed_by_hand(
        renderer: Renderer, tmp_path: Path, route: str) -> None:
    path = _metal_quad_gltf(tmp_path / "metal.gltf")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        if route == "file":
            part = load_asset(path).parts[0]
            obj = SceneObject(part.mesh, part.material)
        else:
            obj = scene_from_trimesh(trimesh.load(path)).objects[0]
    # By hand: rho_d' = base (1 - m) c, rho_s' = 0.04 (1 - m) + base c m, so
    # I = base c + 0.04 (1 - m) = (0.41, 0.51, 0.06).
    c, base = np.array(COLOUR), np.array(BASE)
    expected = base * c + 0.04 * (1 - M)
    np.testing.assert_allclose(expected, [0.41, 0.51, 0.06])
    image = renderer.render(_head_on(obj), dtype="float32").color
    covered = image[..., 3] > 0
    assert covered.mean() > 0.1
    # trimesh keeps COLOR_0 as 8 bits (0.25 -> 64/255): its route within that rounding.
    tolerance = 1e-5 if route == "file" else 0.5 / 255
    np.testing.assert_allclose(image[covered][:, :3], np.broadcast_to(
        expected, (int(covered.sum()), 3)), atol=tolerance)
    # The classic rule (rho_s untouched) would show base c (1 - m) + rho_s instead.
    classic = base * c * (1 - M) + 0.04 * (1 - M) + base * M
    assert np.abs(classic - expected).max() > 0.2


def test_a_scene_files_specular_leaves_the_vertex_colour_out(tmp_path: Path) -> None:
    path = _metal_quad_gltf(tmp_path / "metal.gltf")
    scene_file = tmp_path / "s.toml"
    scene_file.write_text(f'[[objects]]\nmesh = "{path}"\n[objects.material]\n'
                          'specular = [0.1, 0.1, 0.1]\n')
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        material = load_scene(scene_file).objects[0].material
    assert material.specular == (0.1, 0.1, 0.1)
    assert material.vertex_color_specular == (0.0, 0.0, 0.0)


def test_a_scene_file_names_the_part_and_the_web_page_draws_it(tmp_path: Path) -> None:
    # The page draws the part now (tests/web/test_web_vertex_colored_specular.py holds it
    # to the twin), so it no longer names it among what it leaves out.
    from pyshade.web.payload import web_refusals
    scene_file = tmp_path / "s.toml"
    scene_file.write_text('[[objects]]\nmesh = "sphere"\n[objects.material]\nkind = "metal"\n'
                          'specular = [0.9, 0.7, 0.4]\n'
                          'vertex_color_specular = [0.8, 0.6, 0.3]\n')
    obj = load_scene(scene_file).objects[0]
    assert obj.material.vertex_color_specular == (0.8, 0.6, 0.3)
    scene = replace(_scene("phong"), objects=(replace(obj, mesh=coloured(obj.mesh)),))
    assert features_for(scene, scene.objects[0]).vertex_colored_specular
    assert web_refusals(scene) == []
    assert not web_refusals(replace(scene, objects=(obj,)))
