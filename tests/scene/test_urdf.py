"""URDF robots placed as their joints say: public robot descriptions (example-robot-data)
against the test's own forward kinematics (read from the XML with ElementTree, STL
triangles read with struct), URDF colours over the mesh's, primitives, package://
lookup, one mask id per link, and the errors."""

from __future__ import annotations

import math
import struct
import warnings
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from pyshade.cli import main
from pyshade.errors import MeshError, SceneError
from pyshade.render import Renderer
from pyshade.scene.assets.compose import asset_scene
from pyshade.scene.assets.urdf import load_urdf

ROBOTS = Path(__file__).resolve().parents[1] / "assets" / "example-robot-data" / "robots"
PENDULUM = ROBOTS / "double_pendulum_description" / "urdf" / "double_pendulum.urdf"
QUADRUPED = ROBOTS / "quadruped_description" / "urdf" / "quadruped.urdf"
Z_UP_TO_Y_UP = np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]])


def _origin(element: ET.Element | None) -> np.ndarray:
    """URDF <origin xyz rpy>: R = Rz(yaw) Ry(pitch) Rx(roll), then the translation."""
    matrix = np.eye(4)
    if element is None:
        return matrix
    x, y, z = (float(v) for v in element.get("xyz", "0 0 0").split())
    roll, pitch, yaw = (float(v) for v in element.get("rpy", "0 0 0").split())
    matrix[:3, :3] = _axis_angle([0, 0, 1], yaw) @ _axis_angle([0, 1, 0], pitch) \
        @ _axis_angle([1, 0, 0], roll)
    matrix[:3, 3] = (x, y, z)
    return matrix


def _axis_angle(axis: list[float], angle: float) -> np.ndarray:
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * cross + (1 - math.cos(angle)) * cross @ cross


def _link_frames(path: Path, q: dict[str, float]) -> dict[str, np.ndarray]:
    """Each link's frame in the robot's base frame, revolute joints only."""
    robot = ET.parse(path).getroot()
    frames = {}
    joints = {j.find("child").get("link"): j for j in robot.findall("joint")}  # type: ignore[union-attr]
    for link in robot.findall("link"):
        chain, name = [], link.get("name")
        while name in joints:
            chain.append(joints[name])
            name = joints[name].find("parent").get("link")  # type: ignore[union-attr]
        frame = np.eye(4)
        for joint in reversed(chain):
            turn = np.eye(4)
            axis = joint.find("axis")
            turn[:3, :3] = _axis_angle([float(v) for v in (axis.get("xyz") if axis is not None
                                                           else "1 0 0").split()],
                                       q.get(joint.get("name", ""), 0.0))
            frame = frame @ _origin(joint.find("origin")) @ turn
        frames[link.get("name", "")] = frame
    return frames


def _stl_points(path: Path) -> np.ndarray:
    data = path.read_bytes()
    count = struct.unpack_from("<I", data, 80)[0]
    rows = [struct.unpack_from("<12f", data, 84 + 50 * i) for i in range(count)]
    return np.array(rows)[:, 3:].reshape(-1, 3)


@pytest.mark.parametrize("q", [{}, {"joint1": 0.7, "joint2": -1.1}])
def test_links_placed_by_the_forward_kinematics(q: dict[str, float]) -> None:
    asset = load_urdf(PENDULUM, joints=q)
    frames = _link_frames(PENDULUM, q)
    robot = ET.parse(PENDULUM).getroot()
    for link in robot.findall("link"):
        name = link.get("name", "")
        visual = link.find("visual")
        if visual is None:
            continue
        mesh = visual.find("geometry/mesh").get("filename")  # type: ignore[union-attr]
        points = _stl_points(ROBOTS / mesh.split("robots/", 1)[1])  # type: ignore[union-attr]
        world = frames[name] @ _origin(visual.find("origin"))
        expected = (points @ world[:3, :3].T + world[:3, 3]) @ Z_UP_TO_Y_UP.T
        index = asset.links.index(name)
        parts = [p for p, link_index in zip(asset.parts, asset.part_links, strict=True)
                 if link_index == index]
        assert len(parts) == 1
        part = parts[0]
        got = part.mesh.positions @ part.matrix[:3, :3].T + part.matrix[:3, 3]
        np.testing.assert_allclose(got.min(axis=0), expected.min(axis=0), atol=1e-5)
        np.testing.assert_allclose(got.max(axis=0), expected.max(axis=0), atol=1e-5)
        rgba = [float(v) for v in visual.find("material/color").get("rgba").split()]  # type: ignore[union-attr]
        assert part.material.diffuse == pytest.approx(rgba[:3])


def test_primitive_and_scaled_obj_visuals() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        asset = load_urdf(QUADRUPED)
    robot = ET.parse(QUADRUPED).getroot()
    assert len(asset.parts) == len(robot.findall("link/visual"))
    # The body: cube.obj (edge 2 about the origin) scaled by 0.2 0.4 0.05 -> a box of
    # those half extents, at the base link's frame
    body = asset.parts[0]
    got = body.mesh.positions @ body.matrix[:3, :3].T + body.matrix[:3, 3]
    extent = got.max(axis=0) - got.min(axis=0)
    obj = np.array([[float(v) for v in line.split()[1:4]] for line in
                    (QUADRUPED.parent / "cube.obj").read_text().splitlines()
                    if line.startswith("v ")])
    size = (obj.max(axis=0) - obj.min(axis=0)) * [0.2, 0.4, 0.05]
    np.testing.assert_allclose(extent, np.abs(Z_UP_TO_Y_UP @ size), atol=1e-6)


def test_box_cylinder_sphere(tmp_path: Path) -> None:
    path = tmp_path / "shapes.urdf"
    path.write_text("""<robot name="shapes">
      <material name="red"><color rgba="1 0 0 1"/></material>
      <link name="a"><visual><geometry><box size="0.1 0.2 0.3"/></geometry>
        <material name="red"/></visual></link>
      <link name="b"><visual><origin xyz="1 0 0"/>
        <geometry><cylinder radius="0.05" length="0.4"/></geometry></visual></link>
      <link name="c"><visual><origin xyz="0 1 0"/>
        <geometry><sphere radius="0.1"/></geometry></visual></link>
      <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
      <joint name="ac" type="fixed"><parent link="a"/><child link="c"/></joint>
    </robot>""")
    asset = load_urdf(path)
    boxes = {}
    for part, index in zip(asset.parts, asset.part_links, strict=True):
        world = part.mesh.positions @ part.matrix[:3, :3].T + part.matrix[:3, 3]
        boxes[asset.links[index]] = (world.min(axis=0), world.max(axis=0))
    # z-up (x, y, z) -> y-up (x, z, -y)
    np.testing.assert_allclose(boxes["a"][1] - boxes["a"][0], [0.1, 0.3, 0.2], atol=1e-6)
    np.testing.assert_allclose(boxes["b"][0], [0.95, -0.2, -0.05], atol=1e-6)
    np.testing.assert_allclose(boxes["c"][1], [0.1, 0.1, -0.9], atol=1e-3)
    assert asset.parts[0].material.diffuse == (1.0, 0.0, 0.0)  # the robot-level material


def test_missing_mesh_names_link_and_path(tmp_path: Path) -> None:
    path = tmp_path / "missing.urdf"
    path.write_text("""<robot name="r"><link name="arm"><visual><geometry>
      <mesh filename="package://nowhere/meshes/arm.stl"/></geometry></visual></link></robot>""")
    with pytest.raises(MeshError, match=r"link 'arm': mesh 'package://nowhere/meshes/arm.stl'"):
        load_urdf(path)
    (tmp_path / "pkgs" / "nowhere" / "meshes").mkdir(parents=True)
    stl = ROBOTS / "double_pendulum_description" / "meshes" / "link2.stl"
    (tmp_path / "pkgs" / "nowhere" / "meshes" / "arm.stl").write_bytes(stl.read_bytes())
    assert load_urdf(path, package_paths=[tmp_path / "pkgs"]).triangle_count > 0


def test_unknown_joint_is_an_error() -> None:
    with pytest.raises(SceneError, match=r"joints\.elbow: no such movable joint.*joint1, joint2"):
        load_urdf(PENDULUM, joints={"elbow": 1.0})


def test_cli_render_with_joints(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "robot.png"
    assert main(["render", str(PENDULUM), "--joint", "joint1=0.5", "-o", str(out),
                 "--size", "48x48"]) == 0
    assert out.is_file()
    assert main(["render", str(PENDULUM), "--joint", "joint1", "-o", str(out)]) != 0
    assert "--joint: joint1: is not NAME=VALUE" in capsys.readouterr().err


def test_mask_by_link(renderer: Renderer) -> None:
    asset = load_urdf(PENDULUM, joints={"joint1": 1.2, "joint2": 0.8})
    scene = asset_scene(asset, (96, 96))
    frame = renderer.render(scene, outputs=("color", "mask"))
    links = asset.link_mask(frame.outputs["mask"])
    seen = set(np.unique(links).tolist())
    assert seen == {0, *(i + 1 for i in set(asset.part_links))}


def test_zero_size_shapes_are_skipped_and_bad_scales_named(tmp_path: Path) -> None:
    stl = ROBOTS / "double_pendulum_description" / "meshes" / "link2.stl"
    path = tmp_path / "toes.urdf"
    path.write_text(f"""<robot name="r"><link name="foot"><visual><geometry>
      <sphere radius="0"/></geometry></visual><visual><geometry>
      <mesh filename="{stl}"/></geometry></visual></link></robot>""")
    with pytest.warns(UserWarning, match="draws nothing: skipped"):
        assert len(load_urdf(path).parts) == 1
    path.write_text(f"""<robot name="r"><link name="foot"><visual><geometry>
      <mesh filename="{stl}" scale="1 1 1 1"/></geometry></visual></link></robot>""")
    with pytest.raises(MeshError, match="link 'foot': mesh scale"):
        load_urdf(path)


def test_a_relative_mesh_missing_beside_the_urdf_is_found_above_it(tmp_path: Path) -> None:
    # pybullet_data's differential/diff_ring.urdf names "differential/diff_ring.stl" from
    # the data folder's root, as pybullet's search path resolves it: found in the nearest
    # folder above that holds it, with a note; the triangles are the STL's own (its
    # header's count, read with struct).
    stl = ROBOTS / "double_pendulum_description" / "meshes" / "link2.stl"
    folder = tmp_path / "differential"
    folder.mkdir()
    (folder / "ring.stl").write_bytes(stl.read_bytes())
    path = folder / "ring.urdf"
    path.write_text("""<robot name="r"><link name="ring"><visual><geometry>
      <mesh filename="differential/ring.stl"/></geometry></visual></link></robot>""")
    with pytest.warns(UserWarning, match=r"'differential/ring.stl' is not beside the URDF"):
        asset = load_urdf(path)
    (count,) = struct.unpack_from("<I", stl.read_bytes(), 80)
    assert asset.triangle_count == count
    path.write_text("""<robot name="r"><link name="ring"><visual><geometry>
      <mesh filename="elsewhere/ring.stl"/></geometry></visual></link></robot>""")
    with pytest.raises(MeshError, match=r"link 'ring': mesh 'elsewhere/ring.stl' not found"):
        load_urdf(path)
