"""COLLADA files read as they say: a real robot mesh (Universal Robots' UR5, from
example-robot-data) against the test's own reading of its XML, and a hand-written file
holding each common-profile shader, both opaque modes, a polylist, a node hierarchy, a
unit and Z_UP, checked field by field against the COLLADA 1.4.1 specification."""

from __future__ import annotations

import warnings
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from pyshade.cli import main
from pyshade.errors import MeshError
from pyshade.scene.assets import load_asset
from pyshade.scene.assets.compose import asset_scene

ASSETS = Path(__file__).resolve().parents[1] / "assets"
UR5 = ASSETS / "example-robot-data/robots/ur_description/meshes/ur5/visual"
NS = {"c": "http://www.collada.org/2005/11/COLLADASchema"}


def _own_reading(path: Path) -> tuple[int, np.ndarray]:
    """Triangle count and world bounds of every instanced <triangles> (flat <node>s
    with one <matrix>, as the UR5 files have), with <unit> and Z_UP applied."""
    root = ET.parse(path).getroot()
    meter = float(root.find("c:asset/c:unit", NS).get("meter", "1"))  # type: ignore[union-attr]
    up = root.findtext("c:asset/c:up_axis", "Y_UP", NS)
    count, points = 0, []
    for node in root.iter(f"{{{NS['c']}}}node"):
        text = node.findtext("c:matrix", None, NS)
        matrix = np.eye(4) if text is None else np.array(text.split(), float).reshape(4, 4)
        for instance in node.findall("c:instance_geometry", NS):
            geometry = root.find(f".//c:geometry[@id='{instance.get('url')[1:]}']", NS)
            assert geometry is not None
            vertices = geometry.find("c:mesh/c:vertices/c:input[@semantic='POSITION']", NS)
            source = geometry.find(f".//c:source[@id='{vertices.get('source')[1:]}']", NS)  # type: ignore[union-attr]
            xyz = np.array(source.findtext("c:float_array", "", NS).split(), float)  # type: ignore[union-attr]
            xyz = xyz.reshape(-1, 3)
            for triangles in geometry.findall("c:mesh/c:triangles", NS):
                count += int(triangles.get("count", "0"))
                stride = len(triangles.findall("c:input", NS))
                offset = int(triangles.find("c:input[@semantic='VERTEX']", NS).get("offset"))  # type: ignore[union-attr]
                index = np.array(triangles.findtext("c:p", "", NS).split(), int)
                used = xyz[index.reshape(-1, stride)[:, offset]]
                points.append(used @ matrix[:3, :3].T + matrix[:3, 3])
    world = np.concatenate(points) * meter
    if up == "Z_UP":
        world = np.stack([world[:, 0], world[:, 2], -world[:, 1]], axis=1)
    return count, np.array([world.min(axis=0), world.max(axis=0)])


@pytest.mark.parametrize("name", ["base.dae", "wrist3.dae"])
def test_real_robot_mesh_matches_its_xml(name: str) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        asset = load_asset(UR5 / name)
    count, bounds = _own_reading(UR5 / name)
    assert asset.format == "COLLADA"
    assert asset.triangle_count == count
    np.testing.assert_allclose(asset.world_bounds(), bounds, atol=1e-6)
    assert all(part.normals == "file" for part in asset.parts)


HAND_MADE = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimetre" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_images><image id="img"><init_from>checker.png</init_from></image></library_images>
  <library_effects>
    <effect id="phong-fx"><profile_COMMON><technique sid="t"><phong>
      <emission><color>0.1 0.0 0.0 1</color></emission>
      <ambient><color>0.2 0.2 0.2 1</color></ambient>
      <diffuse><color>0.6 0.5 0.4 1</color></diffuse>
      <specular><color>0.3 0.3 0.3 1</color></specular>
      <shininess><float>40</float></shininess>
      <transparent opaque="A_ONE"><color>0 0 0 0.5</color></transparent>
      <transparency><float>0.8</float></transparency>
    </phong></technique></profile_COMMON></effect>
    <effect id="blinn-fx"><profile_COMMON><technique sid="t"><blinn>
      <diffuse><color>0.2 0.4 0.6 1</color></diffuse>
      <specular><color>0.5 0.5 0.5 1</color></specular>
      <shininess><float>12</float></shininess>
      <transparent opaque="RGB_ZERO"><color>0.5 0.5 0.5 1</color></transparent>
      <transparency><float>1</float></transparency>
    </blinn></technique></profile_COMMON></effect>
    <effect id="lambert-fx"><profile_COMMON>
      <newparam sid="surf"><surface type="2D"><init_from>img</init_from></surface></newparam>
      <newparam sid="samp"><sampler2D><source>surf</source>
        <minfilter>NEAREST</minfilter><magfilter>NEAREST</magfilter></sampler2D></newparam>
      <technique sid="t"><lambert>
      <diffuse><texture texture="samp" texcoord="UVSET0"/></diffuse>
    </lambert></technique></profile_COMMON></effect>
    <effect id="constant-fx"><profile_COMMON><technique sid="t"><constant>
      <emission><color>0.9 0.8 0.1 1</color></emission>
    </constant></technique></profile_COMMON></effect>
  </library_effects>
  <library_materials>
    <material id="phong-m" name="phong"><instance_effect url="#phong-fx"/></material>
    <material id="blinn-m" name="blinn"><instance_effect url="#blinn-fx"/></material>
    <material id="lambert-m" name="lambert"><instance_effect url="#lambert-fx"/></material>
    <material id="constant-m" name="constant"><instance_effect url="#constant-fx"/></material>
  </library_materials>
  <library_geometries><geometry id="quad" name="quad"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0 100 0 0 100 100 0 0 100 0</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <source id="uv"><float_array id="uva" count="8">0 0 1 0 1 1 0 1</float_array>
      <technique_common><accessor source="#uva" count="4" stride="2">
        <param name="S" type="float"/><param name="T" type="float"/>
      </accessor></technique_common></source>
    <source id="c"><float_array id="ca" count="12">1 0 0 0 1 0 0 0 1 1 1 1</float_array>
      <technique_common><accessor source="#ca" count="4" stride="3">
        <param name="R" type="float"/><param name="G" type="float"/><param name="B" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <polylist material="M" count="1">
      <input semantic="VERTEX" source="#v" offset="0"/>
      <input semantic="TEXCOORD" source="#uv" offset="1" set="0"/>
      <input semantic="COLOR" source="#c" offset="2"/>
      <vcount>4</vcount><p>0 0 0 1 1 1 2 2 2 3 3 3</p>
    </polylist>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="parent"><translate>0 0 50</translate>
      NODES
    </node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""
INSTANCE = """<node id="n{i}"><translate>{x} 0 0</translate>
  <instance_geometry url="#quad"><bind_material><technique_common>
    <instance_material symbol="M" target="#{material}-m"/>
  </technique_common></bind_material></instance_geometry></node>"""
SHADERS = ("phong", "blinn", "lambert", "constant")


@pytest.fixture
def hand_made(tmp_path: Path) -> Path:
    (tmp_path / "checker.png").write_bytes((ASSETS / "checker.png").read_bytes())
    nodes = "\n".join(INSTANCE.format(i=i, x=200 * i, material=m) for i, m in enumerate(SHADERS))
    path = tmp_path / "shaders.dae"
    path.write_text(HAND_MADE.replace("NODES", nodes))
    return path


def test_hierarchy_unit_and_up_axis(hand_made: Path) -> None:
    asset = load_asset(hand_made)
    assert [p.material_name for p in asset.parts] == list(SHADERS)
    for i, part in enumerate(asset.parts):
        assert part.mesh.triangle_count == 2  # the polylist's quad, fanned
        world = part.mesh.positions @ part.matrix[:3, :3].T + part.matrix[:3, 3]
        # file (x, y, z) cm -> (x + 200 i, y, z + 50) -> metres -> Z_UP to Y_UP (x, z, -y)
        expected_low = np.array([2.0 * i, 0.5, -1.0])
        np.testing.assert_allclose(world.min(axis=0), expected_low, atol=1e-6)
        expected_high = expected_low + np.array([1.0, 0.0, 1.0])
        np.testing.assert_allclose(world.max(axis=0), expected_high, atol=1e-6)
        assert part.mesh.uvs is not None and part.mesh.colors is not None
        # every vertex keeps its colour: the corner at file (100, 100) is blue
        corner = np.flatnonzero((part.mesh.positions[:, :2] == [100, 100]).all(axis=1))[0]
        np.testing.assert_allclose(part.mesh.colors[corner], [0, 0, 1, 1])


def test_common_profile_mapped_field_by_field(hand_made: Path) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        phong, blinn, lambert, constant = (p.material for p in load_asset(hand_made).parts)
    assert phong.specular_model == "phong" and phong.shininess == 40
    assert phong.emission == (0.1, 0.0, 0.0) and phong.ambient == (0.2, 0.2, 0.2)
    assert phong.diffuse == (0.6, 0.5, 0.4) and phong.specular == (0.3, 0.3, 0.3)
    assert phong.opacity == pytest.approx(0.5 * 0.8)  # A_ONE: transparent.a x transparency
    assert phong.alpha_mode == "blend"
    assert blinn.specular_model == "blinn" and blinn.shininess == 12
    # RGB_ZERO: 1 - luminance(0.5, 0.5, 0.5) x 1 (the weights sum to 1)
    assert blinn.opacity == pytest.approx(0.5, abs=1e-6)
    assert lambert.specular == (0.0, 0.0, 0.0) and lambert.diffuse == (1.0, 1.0, 1.0)
    assert lambert.texture is not None and lambert.texture.filter == "nearest"
    assert Path(lambert.texture.image or "").name == "checker.png"
    assert lambert.opacity == 1.0 and lambert.alpha_mode == "opaque"
    assert constant.unlit and constant.emission == (0.9, 0.8, 0.1)
    assert constant.diffuse == (0.0, 0.0, 0.0)


def test_transparency_zero_written_for_opaque_is_drawn(tmp_path: Path) -> None:
    text = (HAND_MADE.replace("<color>0 0 0 0.5</color>", "<color>0 0 0 1</color>")
            .replace("<float>0.8</float>", "<float>0</float>")
            .replace("NODES", INSTANCE.format(i=0, x=0, material="phong")))
    path = tmp_path / "opaque.dae"
    path.write_text(text)
    with pytest.warns(UserWarning, match="exporters write for opaque"):
        asset = load_asset(path)
    assert asset.parts[0].material.opacity == 1.0


def test_info_lists_what_was_read(hand_made: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["info", str(hand_made)]) == 0
    out = capsys.readouterr().out
    assert "COLLADA, 4 part(s), 8 triangles" in out
    assert "file material 'phong': shader phong" in out
    assert "skipped/adjusted: unit 0.01 m, Z_UP turned to Y-up" in out


def test_renders_through_the_cli(hand_made: Path, tmp_path: Path) -> None:
    out = tmp_path / "out.png"
    assert main(["render", str(UR5 / "wrist3.dae"), "-o", str(out), "--size", "48x48"]) == 0
    from PIL import Image
    image = np.asarray(Image.open(out))
    assert image[..., 3].astype(bool).mean() > 0.05  # the part is in view


@pytest.mark.parametrize("text", ["", "<COLLADA>", "<COLLADA xmlns='x'><scene/></COLLADA>",
                                  HAND_MADE.replace("NODES", "")])
def test_broken_files_are_one_clear_error(tmp_path: Path, text: str) -> None:
    path = tmp_path / "broken.dae"
    path.write_text(text)
    with pytest.raises(MeshError, match=r"broken\.dae"):
        load_asset(path)


def test_scene_from_a_dae_is_valid(hand_made: Path) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        scene = asset_scene(load_asset(hand_made), (32, 32))
    assert len(scene.objects) == 4


def test_a_material_with_broken_references_keeps_its_geometry(tmp_path: Path) -> None:
    # pycollada drops the whole instance_geometry binding a material it cannot load (here
    # its effect is missing, as Blender 2.79 exports with a missing texture surface do)
    text = (HAND_MADE.replace('<instance_effect url="#phong-fx"/>',
                              '<instance_effect url="#missing-fx"/>')
            .replace("NODES", "\n".join(INSTANCE.format(i=i, x=200 * i, material=m)
                                        for i, m in enumerate(("phong", "blinn")))))
    path = tmp_path / "broken_ref.dae"
    path.write_text(text)
    with pytest.warns(UserWarning, match="phong-m could not be read"):
        asset = load_asset(path)
    assert len(asset.parts) == 2
    assert asset.parts[0].material_name == "" and asset.parts[1].material_name == "blinn"
