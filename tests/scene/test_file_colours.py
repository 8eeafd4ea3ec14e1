"""Colours as authored: a glTF primitive with COLOR_0 and no material shows its colours
(glTF's default rough white metal would put them where vertex colours do not reach), a
given material keeps the metallic-roughness mapping, and a model file's image is
sRGB-encoded: an unlit texel comes out as the texel's own 8-bit value."""

from __future__ import annotations

import base64
import json
import warnings
from pathlib import Path

import numpy as np
import pytest

from pyshade.render import Renderer
from pyshade.scene import load_scene
from pyshade.scene.assets import AssetWarning, load_asset

QUAD = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)


def _quad_gltf(path: Path, colour: tuple[float, float, float], material: dict | None) -> Path:
    """A unit quad facing +z with one COLOR_0 for all corners; ``material`` None: none."""
    indices = np.array([0, 1, 2, 0, 2, 3], np.uint16)
    colours = np.tile(np.float32([*colour, 1.0]), (4, 1))
    data = QUAD.tobytes() + colours.tobytes() + indices.tobytes()
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
             {"buffer": 0, "byteOffset": 48, "byteLength": 64},
             {"buffer": 0, "byteOffset": 112, "byteLength": 12}]
    accessors = [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                  "min": [-1, -1, 0], "max": [1, 1, 0]},
                 {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC4"},
                 {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]
    primitive: dict = {"attributes": {"POSITION": 0, "COLOR_0": 1}, "indices": 2}
    document: dict = {"asset": {"version": "2.0"}, "buffers": [{
        "byteLength": len(data), "uri": "data:;base64," + base64.b64encode(data).decode()}],
        "bufferViews": views, "accessors": accessors, "meshes": [{"primitives": [primitive]}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]}
    if material is not None:
        primitive["material"] = 0
        document["materials"] = [material]
    path.write_text(json.dumps(document))
    return path


def test_colour_0_without_a_material_shows(renderer: Renderer, tmp_path: Path) -> None:
    path = _quad_gltf(tmp_path / "q.gltf", (0.8, 0.1, 0.1), None)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        part = load_asset(path).parts[0]
    assert part.material.diffuse == (1.0, 1.0, 1.0) and part.material.kind == "plastic"
    assert any("COLOR_0" in str(w.message) for w in caught if w.category is AssetWarning)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        image = renderer.render(load_scene(path), size=(32, 32), dtype="float32").color
    covered = image[..., 3] > 0
    red, green, blue = (image[..., c][covered].mean() for c in range(3))
    assert covered.mean() > 0.2 and red > 4 * green and red > 4 * blue


@pytest.mark.parametrize(("material", "diffuse"), [
    ({"pbrMetallicRoughness": {"metallicFactor": 0.0}}, (1.0, 1.0, 1.0)),
    ({}, (0.0, 0.0, 0.0)),  # the specification's default, given explicitly: a rough metal
])
def test_a_given_material_keeps_the_metallic_roughness_mapping(
        tmp_path: Path, material: dict, diffuse: tuple[float, ...]) -> None:
    part = load_asset(_quad_gltf(tmp_path / "q.gltf", (0.8, 0.1, 0.1), material)).parts[0]
    assert part.material.diffuse == diffuse


def test_a_model_file_is_written_in_the_colours_it_was_authored_in(
        renderer: Renderer, tmp_path: Path) -> None:
    # An unlit material of base colour 0.2159 (linear, sRGB 128): the sRGB-encoded image
    # stores 128, as a viewer shows the file; a linear image would store 55.
    linear = ((128 / 255 + 0.055) / 1.055) ** 2.4
    unlit = {"pbrMetallicRoughness": {"baseColorFactor": [linear] * 3 + [1.0]},
             "extensions": {"KHR_materials_unlit": {}}}
    path = _quad_gltf(tmp_path / "q.gltf", (1.0, 1.0, 1.0), unlit)
    image = renderer.render(load_scene(path), size=(16, 16)).color
    covered = image[..., 3] > 0
    assert covered.mean() > 0.2
    np.testing.assert_array_equal(np.unique(image[covered][:, :3]), [128])
    linear_image = renderer.render(load_scene(path), size=(16, 16), encoding="linear").color
    np.testing.assert_array_equal(np.unique(linear_image[covered][:, :3]), [55])
