"""One test per row of docs/mesh-files.md's mapping table: each file field lands in the
pyshade term the table names, by the formula it states; plus the geometry rules (per-corner
normals, crease angle, welding, parts per material, skipped primitives named)."""

from __future__ import annotations

import base64
import json
import math
import re
import struct
import warnings
from pathlib import Path

import numpy as np
import pytest
import trimesh

from pyshade.cli import main
from pyshade.errors import MeshError, SceneError
from pyshade.scene import load_scene
from pyshade.scene.assets import AssetWarning, load_asset
from pyshade.scene.assets.info import describe
from pyshade.scene.from_trimesh import scene_from_trimesh

ASSETS = Path(__file__).resolve().parents[1] / "assets"
TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\n"


def _mtl(tmp_path: Path, statements: str, image: bool = False) -> object:
    """The material of a one-triangle OBJ whose MTL holds ``statements``."""
    if image:
        (tmp_path / "t.png").write_bytes((ASSETS / "checker.png").read_bytes())
    (tmp_path / "m.mtl").write_text(f"newmtl m\n{statements}\n")
    (tmp_path / "m.obj").write_text(f"mtllib m.mtl\n{TRIANGLE}usemtl m\nf 1/1/1 2/2/1 3/3/1\n")
    return load_asset(tmp_path / "m.obj").parts[0].material


def test_mtl_colours_map_to_rho_and_are_never_rescaled(tmp_path: Path) -> None:
    m = _mtl(tmp_path, "Ka 0.1 0.2 0.3\nKd 0.003 0.004 0.005\nKs 0.003906 0.003906 0.003906\n"
             "Ke 0.5 0.25 0\nNs 10")
    assert m.ambient == (0.1, 0.2, 0.3)  # type: ignore[attr-defined]
    assert m.diffuse == (0.003, 0.004, 0.005)  # type: ignore[attr-defined]  # Blender's: not 0-255
    assert m.specular == (0.003906,) * 3  # type: ignore[attr-defined]
    assert m.emission == (0.5, 0.25, 0.0)  # type: ignore[attr-defined]
    assert m.shininess == 10 and m.specular_model == "blinn"  # type: ignore[attr-defined]


@pytest.mark.parametrize(("ns", "f"), [("-1.96", 0.0), ("0", 0.0), ("2e7", 1e6)])
def test_mtl_ns_outside_range_is_clamped_with_a_warning(tmp_path: Path, ns: str,
                                                        f: float) -> None:
    if ns == "0":
        with warnings.catch_warnings():
            warnings.simplefilter("error", AssetWarning)
            assert _mtl(tmp_path, f"Kd 1 1 1\nNs {ns}").shininess == 0.0  # type: ignore[attr-defined]
        return
    with pytest.warns(AssetWarning, match=re.escape(f"Ns {float(ns):g} is outside")):
        assert _mtl(tmp_path, f"Kd 1 1 1\nNs {ns}").shininess == f  # type: ignore[attr-defined]


@pytest.mark.parametrize(("statement", "opacity", "mode"),
                         [("d 0.25", 0.25, "blend"), ("Tr 0.25", 0.75, "blend"),
                          ("d 1", 1.0, "opaque")])
def test_mtl_d_and_tr_are_opacity(tmp_path: Path, statement: str, opacity: float,
                                  mode: str) -> None:
    m = _mtl(tmp_path, f"Kd 1 1 1\n{statement}")
    assert m.opacity == opacity and m.alpha_mode == mode  # type: ignore[attr-defined]


@pytest.mark.parametrize(("illum", "unlit", "specular"), [(0, True, (0.5,) * 3),
                                                          (1, False, (0.0,) * 3),
                                                          (2, False, (0.5,) * 3)])
def test_mtl_illum(tmp_path: Path, illum: int, unlit: bool, specular: tuple) -> None:
    m = _mtl(tmp_path, f"Kd 1 1 1\nKs 0.5 0.5 0.5\nillum {illum}")
    assert m.unlit == unlit and m.specular == specular  # type: ignore[attr-defined]


def test_mtl_maps(tmp_path: Path) -> None:
    m = _mtl(tmp_path, "Kd 0.5 0.5 0.5\nmap_Kd t.png\nmap_Ks t.png\nmap_d -clamp on t.png",
             image=True)
    assert m.texture.image == str(tmp_path / "t.png") and m.texture.srgb  # type: ignore[attr-defined]
    assert m.diffuse == (0.5, 0.5, 0.5)  # map_Kd multiplies Kd (texel x rho_d)  # type: ignore[attr-defined]
    assert m.specular_texture.image == str(tmp_path / "t.png")  # type: ignore[attr-defined]
    assert not m.opacity_texture.srgb and m.alpha_mode == "blend"  # type: ignore[attr-defined]


def test_mtl_unsupported_statements_are_named(tmp_path: Path) -> None:
    with pytest.warns(AssetWarning, match="map_bump is not supported"):
        _mtl(tmp_path, "Kd 1 1 1\nmap_bump n.png")
    with pytest.warns(AssetWarning, match="map_Kd image 'missing.png' not found"):
        _mtl(tmp_path, "Kd 1 1 1\nmap_Kd missing.png")


def _gltf(tmp_path: Path, material: dict, attributes: dict[str, np.ndarray] | None = None,
          extensions: list[str] | None = None, extra: dict | None = None) -> object:
    """A one-triangle glTF with this material (and extra attributes)."""
    arrays = {"POSITION": np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "<f4"),
              "NORMAL": np.array([[0, 0, 1]] * 3, "<f4"), **(attributes or {})}
    data, views, accessors, refs = b"", [], [], {}
    kinds = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4"}
    codes = {np.dtype("<f4"): 5126, np.dtype("u1"): 5121, np.dtype("<u2"): 5123}
    for name, array in arrays.items():
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": array.nbytes})
        accessor = {"bufferView": len(views) - 1, "componentType": codes[array.dtype],
                    "count": len(array), "type": kinds[array.shape[1]]}
        if array.dtype != np.dtype("<f4"):
            accessor["normalized"] = True
        accessors.append(accessor)
        refs[name] = len(accessors) - 1
        data += array.tobytes() + b"\0" * (-array.nbytes % 4)
    document = {"asset": {"version": "2.0"}, "extensionsUsed": extensions or [],
                "buffers": [{"byteLength": len(data), "uri": "data:;base64,"
                             + base64.b64encode(data).decode()}],
                "bufferViews": views, "accessors": accessors, "materials": [material],
                "meshes": [{"primitives": [{"attributes": refs, "material": 0}]}],
                "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], **(extra or {})}
    (tmp_path / "t.gltf").write_text(json.dumps(document))
    return load_asset(tmp_path / "t.gltf").parts[0]


def test_gltf_metallic_roughness_formula(tmp_path: Path) -> None:
    part = _gltf(tmp_path, {"pbrMetallicRoughness": {
        "baseColorFactor": [0.8, 0.4, 0.2, 1.0], "metallicFactor": 0.25,
        "roughnessFactor": 0.5}})
    m = part.material  # type: ignore[attr-defined]
    assert m.diffuse == pytest.approx((0.6, 0.3, 0.15))               # base (1 - m)
    assert m.specular == pytest.approx([0.04 + (c - 0.04) * 0.25 for c in (0.8, 0.4, 0.2)])
    assert m.shininess == pytest.approx(2 / 0.25 ** 2 - 2) and m.kind == "plastic"
    # The specification's defaults: metallic 1 and roughness 1 (a rough metal). Eq. 33
    # gives f = 0 there, a constant wash; the mapping's floor makes it f = 1.
    default = _gltf(tmp_path, {}).material  # type: ignore[attr-defined]
    assert default.kind == "metal" and default.diffuse == (0.0, 0.0, 0.0)
    assert default.specular == (1.0, 1.0, 1.0) and default.shininess == 1.0


def test_gltf_emissive_double_sided_alpha_unlit(tmp_path: Path) -> None:
    part = _gltf(tmp_path, {"emissiveFactor": [0.5, 0.25, 1.0], "doubleSided": True,
                            "alphaMode": "MASK", "alphaCutoff": 0.3,
                            "extensions": {"KHR_materials_emissive_strength":
                                           {"emissiveStrength": 4.0}}})
    m = part.material  # type: ignore[attr-defined]
    assert m.emission == (2.0, 1.0, 4.0) and part.two_sided  # type: ignore[attr-defined]
    assert m.alpha_mode == "mask" and m.alpha_cutoff == 0.3
    blend = _gltf(tmp_path, {"alphaMode": "BLEND", "pbrMetallicRoughness": {
        "baseColorFactor": [1, 1, 1, 0.4]}}).material  # type: ignore[attr-defined]
    assert blend.alpha_mode == "blend" and blend.opacity == pytest.approx(0.4)
    unlit = _gltf(tmp_path, {"extensions": {"KHR_materials_unlit": {}}, "pbrMetallicRoughness":
                             {"baseColorFactor": [0.9, 0.5, 0.1, 1]}}).material  # type: ignore[attr-defined]
    assert unlit.unlit and unlit.diffuse == pytest.approx((0.9, 0.5, 0.1))


def test_gltf_colour_0_by_its_declared_type(tmp_path: Path) -> None:
    bytes_ = _gltf(tmp_path, {}, {"COLOR_0": np.array([[255, 128, 0]] * 3, "u1")})
    assert bytes_.mesh.colors[0] == pytest.approx([1.0, 128 / 255, 0.0, 1.0])  # type: ignore[attr-defined]
    floats = _gltf(tmp_path, {}, {"COLOR_0": np.array([[0.003, 0.5, 1.0, 0.25]] * 3, "<f4")})
    assert floats.mesh.colors[0] == pytest.approx([0.003, 0.5, 1.0, 0.25])  # type: ignore[attr-defined]
    shorts = _gltf(tmp_path, {}, {"COLOR_0": np.array([[65535, 0, 32768, 65535]] * 3, "<u2")})
    assert shorts.mesh.colors[0] == pytest.approx([1.0, 0.0, 32768 / 65535, 1.0])  # type: ignore[attr-defined]


def test_gltf_texture_set_sampler_and_srgb(tmp_path: Path) -> None:
    png = (ASSETS / "checker.png").read_bytes()
    uv0 = np.array([[0, 0], [1, 0], [0, 1]], "<f4")
    uv1 = np.array([[0.5, 0.25], [1, 0.25], [0.5, 1]], "<f4")
    (tmp_path / "c.png").write_bytes(png)
    part = _gltf(tmp_path, {"pbrMetallicRoughness": {
        "baseColorTexture": {"index": 0, "texCoord": 1}, "metallicFactor": 0},
        "emissiveTexture": {"index": 0, "texCoord": 1}},
        {"TEXCOORD_0": uv0, "TEXCOORD_1": uv1},
        extra={"images": [{"uri": "c.png"}], "samplers": [{"magFilter": 9729, "minFilter": 9986,
                                                           "wrapS": 33648, "wrapT": 33648}],
               "textures": [{"source": 0, "sampler": 0}]})
    texture = part.material.texture
    assert texture is not None and texture.srgb and texture.data == png
    assert texture.wrap == "mirror" and texture.filter == "trilinear"
    assert part.material.emission_texture is not None and part.material.emission_texture.srgb
    np.testing.assert_allclose(part.mesh.uvs, [[0.5, 0.75], [1, 0.75], [0.5, 0]])  # v = 1 - v


def test_gltf_lights_cameras_and_hierarchy() -> None:
    asset = load_asset(ASSETS / "scene.gltf")
    sun, bulb = asset.lights
    document = json.loads((ASSETS / "scene.gltf").read_text())
    x, y, z, w = document["nodes"][3]["rotation"]
    toward = [2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)]  # node +z
    assert sun.type == "directional" and sun.direction == pytest.approx(toward)
    assert sun.diffuse == pytest.approx((0.9, 0.855, 0.81))              # colour x intensity
    assert bulb.type == "point" and bulb.position == (0.0, 1.5, 1.5)
    assert bulb.attenuation == (0.0, 0.0, 1.0)                          # 1 / d^2
    camera = asset.cameras[0]
    assert camera.yfov == pytest.approx(40) and (camera.znear, camera.zfar) == (0.5, 20.0)
    assert camera.aspect == 1.5
    arm = asset.parts[1]  # child of 'base': base's TRS times the child's matrix
    angle = math.radians(30)
    expected = np.array([[math.cos(angle), 0, math.sin(angle), -0.4],
                         [0, 1, 0, 0], [-math.sin(angle), 0, math.cos(angle), 0],
                         [0, 0, 0, 1]])
    child = np.diag([0.6, 0.6, 0.6, 1.0])
    child[0, 3] = 1.1
    np.testing.assert_allclose(arm.matrix, expected @ child, atol=1e-12)


def test_non_triangle_primitives_are_skipped_by_name(tmp_path: Path) -> None:
    with pytest.warns(AssetWarning, match="mesh 'coloured' primitive 1: mode LINES skipped"):
        asset = load_asset(ASSETS / "scene.gltf")
    assert len(asset.parts) == 2
    with pytest.warns(AssetWarning, match=r"1 line\(s\) skipped"):
        load_asset(ASSETS / "tetra_colours.obj")
    # The trimesh route: a line beside triangles is skipped, not "holds no triangles".
    with pytest.warns(AssetWarning, match="Path3D"):
        scene = scene_from_trimesh(trimesh.load(ASSETS / "scene.gltf"))
    assert len(scene.objects) == 2


def test_file_normals_are_kept_per_corner() -> None:
    # The link's f v//vn indexes normals separately: cap and side corners of one position
    # keep their own normals (split vertices), exactly as written.
    part = load_asset(ASSETS / "link.obj").parts[0]
    assert part.normals == "file"
    at_rim = np.flatnonzero(np.all(np.isclose(part.mesh.positions, [0, -0.8, 0.18]), axis=1))
    normals = {tuple(np.round(part.mesh.normals[i], 6)) for i in at_rim}
    assert normals == {(0.0, 0.0, 1.0), (0.0, -1.0, 0.0)}
    up = trimesh.load(ASSETS / "scan.ply", process=False)
    assert np.allclose(load_asset(ASSETS / "scan.ply").parts[0].mesh.normals,
                       up.vertex_normals, atol=1e-6)


def test_crease_angle_normals_where_the_file_has_none(tmp_path: Path) -> None:
    ball = load_asset(ASSETS / "ball.stl").parts[0]          # STL: welded, then smoothed
    assert len(ball.mesh.positions) == 162 and ball.mesh.closed
    assert ball.normals == "computed (crease angle 30 deg)"
    radial = ball.mesh.positions / np.linalg.norm(ball.mesh.positions, axis=1, keepdims=True)
    assert np.einsum("ij,ij->i", radial, ball.mesh.normals).min() > 0.99
    box = trimesh.creation.box()
    box.export(tmp_path / "box.stl")
    cube = load_asset(tmp_path / "box.stl").parts[0].mesh    # sharp edges stay sharp
    assert len(cube.positions) == 24
    assert set(map(tuple, np.abs(np.round(cube.normals, 6)))) == {(1, 0, 0), (0, 1, 0), (0, 0, 1)}
    smooth = load_asset(tmp_path / "box.stl", crease_angle=120).parts[0].mesh
    assert len(smooth.positions) == 8                        # every edge smooth
    scene_file = tmp_path / "s.toml"
    scene_file.write_text('[[objects]]\nmesh = "box.stl"\ncrease_angle = 120\n')
    assert len(load_scene(scene_file).objects[0].mesh.positions) == 8


def test_vertex_colours_of_ply_and_off_by_declared_type() -> None:
    uchar = load_asset(ASSETS / "scan.ply").parts[0].mesh.colors
    floats = load_asset(ASSETS / "scan_float.ply").parts[0].mesh.colors
    off = load_asset(ASSETS / "ball.off").parts[0].mesh.colors
    text = (ASSETS / "scan.ply").read_text().split("end_header\n")[1].split("\n")
    first = [int(t) for t in text[0].split()[6:9]]
    assert uchar is not None and list(uchar[0]) == pytest.approx([*np.array(first) / 255, 1])
    assert off is not None and np.array_equal(off, uchar)     # integers: 0-255
    assert floats is not None
    header = (ASSETS / "scan_float.ply").read_bytes().split(b"end_header\n")[1]
    assert list(floats[0, :3]) == pytest.approx(struct.unpack_from("<6f", header)[3:])


def test_face_colours_of_ply_and_off_are_drawn_per_face(tmp_path: Path) -> None:
    points = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    rgb = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0)]
    (tmp_path / "t.ply").write_text(
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n" + points
        + "".join(f"3 {a} {b} {c} {r} {g} {bl}\n" for (a, b, c), (r, g, bl) in
                  zip(faces, rgb, strict=True)))
    (tmp_path / "t.off").write_text("OFF\n4 4 0\n" + points + "".join(
        f"3 {a} {b} {c} {r} {g} {bl}\n" for (a, b, c), (r, g, bl) in zip(faces, rgb, strict=True)))
    for name in ("t.ply", "t.off"):
        with warnings.catch_warnings():
            warnings.simplefilter("error", AssetWarning)  # nothing skipped
            mesh = load_asset(tmp_path / name).parts[0].mesh
        assert mesh.colors is not None and mesh.closed
        per_face = mesh.colors[mesh.faces][:, :, :3]
        assert (per_face == per_face[:, :1]).all()  # one colour per face
        assert sorted(map(tuple, per_face[:, 0].tolist())) == sorted(
            tuple(c / 255 for c in colour) for colour in rgb)


def test_scene_file_gets_one_object_per_material_and_overrides_named_fields(
        tmp_path: Path) -> None:
    scene_file = tmp_path / "s.toml"
    scene_file.write_text(f'[[objects]]\nmesh = "{ASSETS / "link.obj"}"\n'
                          "[objects.material]\nshininess = 5\n")
    shaft, hub = load_scene(scene_file).objects
    assert (shaft.name, hub.name) == ("link.obj:shaft", "link.obj:hub")
    assert shaft.material.shininess == hub.material.shininess == 5
    assert hub.material.diffuse == (0.9, 0.4, 0.08) and hub.material.emission == (0.05, 0.02, 0)
    scene_file.write_text(f'[[objects]]\nmesh = "{ASSETS / "link.obj"}"\nmaterial = "gold"\n')
    assert load_scene(scene_file).objects[0].material.kind == "metal"
    scene_file.write_text(f'[[objects]]\nmesh = "{ASSETS / "scene.gltf"}"\ntwo_sided = false\n'
                          'shading = "wireframe"\nedge_color = [1, 0, 0]\n')
    with pytest.warns(AssetWarning):
        parts = load_scene(scene_file).objects
    assert [o.two_sided for o in parts] == [False, False] and parts[1].edge_color == (1, 0, 0)
    scene_file.write_text(f'[[objects]]\nmesh = "{ASSETS / "link.obj"}"\ncrease = 3\n')
    with pytest.raises(SceneError, match="unknown key"):
        load_scene(scene_file)


def test_blender_mtl_through_the_trimesh_route_stays_dark(tmp_path: Path) -> None:
    # Kd 0.003 read as 0-1 (trimesh keeps 8 bits: 1/255), never as 0-255 (a white blob);
    # a negative Ns clamped to 0 rather than passed on.
    (tmp_path / "b.mtl").write_text("newmtl b\nKd 0.003 0.003 0.003\nKs 0.003906 0.003906 "
                                    "0.003906\nNs -1.96\n")
    (tmp_path / "b.obj").write_text(f"mtllib b.mtl\n{TRIANGLE}usemtl b\nf 1//1 2//1 3//1\n")
    material = scene_from_trimesh(trimesh.load(tmp_path / "b.obj")).objects[0].material
    assert max(material.diffuse) <= 1 / 255 and max(material.specular) <= 1 / 255
    assert material.shininess == 0.0


def test_latin1_obj_and_bad_files(tmp_path: Path) -> None:
    asset = load_asset(ASSETS / "tetra_colours.obj")
    assert asset.parts[0].material_name == "mat\xe9riau"   # decoded, its MTL found
    # trimesh's own OBJ loader needs charset-normalizer for it (a pyshade dependency).
    assert len(scene_from_trimesh(trimesh.load(ASSETS / "tetra_colours.obj")).objects) == 1
    (tmp_path / "cut.ply").write_bytes((ASSETS / "scan_float.ply").read_bytes()[:-40])
    with pytest.raises(MeshError, match=r"cut\.ply"):
        load_asset(tmp_path / "cut.ply")
    (tmp_path / "points.obj").write_text("v 0 0 0\nv 1 0 0\np 1 2\n")
    with pytest.raises(MeshError, match="holds no triangles"):
        load_asset(tmp_path / "points.obj")


def test_load_mesh_joins_the_parts_where_one_mesh_is_wanted() -> None:
    from pyshade.scene.meshes import load_mesh
    with pytest.warns(AssetWarning):
        joined = load_mesh(ASSETS / "scene.gltf")
    parts = load_asset(ASSETS / "scene.gltf").parts
    assert joined.triangle_count == sum(p.mesh.triangle_count for p in parts)
    arm = parts[1]
    placed = arm.mesh.positions.astype(float) @ arm.matrix[:3, :3].T + arm.matrix[:3, 3]
    np.testing.assert_allclose(joined.positions[-len(placed):], placed, atol=1e-6)


def test_info_reports_what_was_read(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["info", str(ASSETS / "scene.gltf")]) == 0
    out = capsys.readouterr().out
    assert "2 part(s), 24 triangles" in out and "normals: file" in out
    assert "camera 'view': perspective" in out and "znear 0.5, zfar 20" in out
    assert "light: directional" in out and "mode LINES skipped" in out
    assert "texture: checker (embedded, sRGB, nearest, clamp)" in out
    lines = describe(load_asset(ASSETS / "ball.stl"))
    assert any("computed (crease angle 30 deg)" in line for line in lines)


@pytest.mark.parametrize("crease", [10.0, 30.0, 60.0])
def test_crease_normals_match_the_plain_rule(crease: float) -> None:
    # The vectorised rule (fast path, fans by edge) against the face-by-face reading in
    # tests/support/asset_reader.py, on shapes with sharp and smooth edges and bumps.
    from pyshade.scene.assets.normals import crease_normals

    from ..support import asset_reader
    rng = np.random.default_rng(7)
    cylinder = trimesh.creation.cylinder(radius=1.0, height=1.5, sections=14)  # 25.7 deg
    bumpy = trimesh.creation.icosphere(subdivisions=2)
    bumpy.vertices *= rng.uniform(0.85, 1.15, (len(bumpy.vertices), 1))
    for shape in (cylinder, bumpy, trimesh.creation.box()):
        positions, faces = np.asarray(shape.vertices), np.asarray(shape.faces)
        p, n, f, _ = crease_normals(positions, faces, crease)
        np.testing.assert_allclose(p[f.reshape(-1)], positions[faces.reshape(-1)])
        expected = asset_reader.crease_normals(positions, faces, crease)
        np.testing.assert_allclose(n[f.reshape(-1)], expected, atol=2e-6)


def test_gltf_external_buffer_and_orthographic_camera(tmp_path: Path) -> None:
    document = json.loads((ASSETS / "far_camera.gltf").read_text())
    data = base64.b64decode(document["buffers"][0]["uri"].split(",", 1)[1])
    (tmp_path / "box data.bin").write_bytes(data)
    document["buffers"][0]["uri"] = "box%20data.bin"  # a relative, percent-encoded URI
    document["cameras"] = [{"type": "orthographic", "orthographic": {
        "xmag": 3.0, "ymag": 1.5, "znear": 0.1, "zfar": 100.0}}]
    (tmp_path / "ortho.gltf").write_text(json.dumps(document))
    asset = load_asset(tmp_path / "ortho.gltf")
    np.testing.assert_array_equal(asset.parts[0].mesh.positions,
                                  load_asset(ASSETS / "far_camera.gltf").parts[0].mesh.positions)
    from pyshade.scene.assets.compose import asset_scene
    camera = asset_scene(asset).camera
    assert camera.projection == "orthographic" and camera.ortho_height == 3.0
    assert camera.size == (1024, 512) and (camera.near, camera.far) == (0.1, 100.0)
    (tmp_path / "box data.bin").unlink()
    with pytest.raises(MeshError, match=r"box%20data\.bin"):
        load_asset(tmp_path / "ortho.gltf")
