"""Scene errors that point the right way: a misspelt environment name lists the names, a
mesh without texture coordinates names the scene and key, and compatibility mode blames
render.shading where that is what was written."""

from __future__ import annotations

from pathlib import Path

import pytest
import trimesh

from pyshade.errors import MeshError, SceneError
from pyshade.reference.image import render_reference
from pyshade.render import Renderer
from pyshade.scene import scene_from_dict

SPHERE = [{"mesh": "sphere"}]


def test_a_misspelt_environment_name_says_the_allowed_ones() -> None:
    with pytest.raises(SceneError) as caught:
        scene_from_dict({"render": {"environment": "skye"}, "objects": SPHERE}, "e.toml")
    text = str(caught.value)
    assert text.startswith("e.toml: render.environment: unknown environment 'skye'; did you "
                           "mean 'sky'? (allowed: \"sky\", or a table of faces, equirect")
    assert "must be a table" not in text


def test_a_mesh_without_uvs_names_the_file_the_object_and_the_map(
        tmp_path: Path, renderer: Renderer) -> None:
    trimesh.creation.icosphere(subdivisions=1).export(tmp_path / "ball.stl")
    scene = scene_from_dict({"objects": [{"mesh": "sphere"}, {"mesh": "ball.stl", "material": {
        "emission_texture": {"checker": [2, 2]}}}]}, "s.toml", base_dir=tmp_path)
    expected = (r"^s\.toml: objects\[1\]\.mesh: mesh 'ball\.stl' has no texture coordinates, "
                r"which objects\[1\]\.material\.emission_texture needs; export the mesh with "
                r"UVs, or remove the emission_texture$")
    with pytest.raises(MeshError, match=expected):
        renderer.render(scene)
    with pytest.raises(MeshError, match=expected):
        render_reference(scene)


def test_gl21_blames_render_shading_when_that_is_what_was_written() -> None:
    with pytest.raises(SceneError, match=r"^g\.toml: render\.shading: is 'phong'; lighting = "
                       r"\"gl21\".*\(allowed: gouraud, flat\)$"):
        scene_from_dict({"render": {"lighting": "gl21", "shading": "phong"},
                         "objects": SPHERE}, "g.toml")
    with pytest.raises(SceneError, match=r"objects\[0\]\.shading: is 'phong'"):
        scene_from_dict({"render": {"lighting": "gl21"},
                         "objects": [{"mesh": "sphere", "shading": "phong"}]}, "g.toml")


def test_a_light_without_a_type_says_why_it_is_needed() -> None:
    with pytest.raises(SceneError, match=r"lights\[0\]\.type: is missing; a scene file names "
                       r"each light's type \(Light\(\) in Python defaults to \"directional\"\)"):
        scene_from_dict({"lights": [{"direction": [0, 0, 1]}], "objects": SPHERE})
