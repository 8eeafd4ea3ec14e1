"""Bad input gets one clear error naming the file, the key and the fix."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import trimesh

from pyshade.errors import MeshError, RenderError, SceneError
from pyshade.render import Renderer
from pyshade.scene import load_scene, meshes, scene_from_dict

GOOD_OBJECT = {"mesh": "sphere", "segments": [8, 4]}


def _write(tmp_path: Path, text: str, name: str = "scene.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_malformed_toml_names_file_and_position(tmp_path: Path) -> None:
    path = _write(tmp_path, "[camera]\neye = [0 0 3]\n")
    with pytest.raises(SceneError) as info:
        load_scene(path)
    message = str(info.value)
    assert str(path) in message and "not valid TOML" in message and "line" in message


def test_missing_scene_file(tmp_path: Path) -> None:
    with pytest.raises(SceneError, match=r"nope\.toml: <file>: cannot be read"):
        load_scene(tmp_path / "nope.toml")


def test_binary_scene_file(tmp_path: Path) -> None:
    path = tmp_path / "scene.toml"
    path.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(SceneError, match="not UTF-8"):
        load_scene(path)


@pytest.mark.parametrize(("data", "key", "fragment"), [
    ({"camera": {"eyes": [0, 0, 1]}}, "camera.eyes", "did you mean 'eye'"),
    ({"lamps": []}, "lamps", "unknown key"),
    ({"objects": [{**GOOD_OBJECT, "materal": {}}]}, "objects[0].materal", "did you mean"),
    ({"objects": [{**GOOD_OBJECT, "material": {"shinyness": 3}}]},
     "objects[0].material.shinyness", "did you mean 'shininess'"),
    ({"lights": [{"type": "point", "position": [0, 1, 0], "cutoff": 3}]},
     "lights[0].cutoff", "unknown key"),
    ({"render": {"backgroud": [0, 0, 0, 1]}}, "render.backgroud", "did you mean 'background'"),
])
def test_unknown_keys(data: dict, key: str, fragment: str) -> None:
    data = {"objects": [GOOD_OBJECT], **data}
    with pytest.raises(SceneError) as info:
        scene_from_dict(data, "s.toml")
    assert info.value.key == key
    assert fragment in str(info.value)
    assert str(info.value).startswith("s.toml: ")


@pytest.mark.parametrize(("data", "key", "fragment"), [
    ({"camera": {"eye": "far away"}}, "camera.eye", "array of 3 numbers"),
    ({"camera": {"eye": [0, 0]}}, "camera.eye", "array of 3 numbers"),
    ({"camera": {"fov_y": "wide"}}, "camera.fov_y", "must be a number"),
    ({"camera": {"fov_y": True}}, "camera.fov_y", "must be a number"),
    ({"camera": {"fov_y": 180}}, "camera.fov_y", "out of range"),
    ({"camera": {"near": 0}}, "camera.near", "out of range"),
    ({"camera": {"near": 2, "far": 1}}, "camera.far", "greater than camera.near"),
    ({"camera": {"eye": [0, 0, 0], "target": [0, 0, 0]}}, "camera.target", "equals camera.eye"),
    ({"camera": {"up": [0, 0, -1]}}, "camera.up", "parallel"),
    ({"camera": {"eye": [0, 0, math.nan]}}, "camera.eye[2]", "finite"),
    ({"lights": [{"type": "laser"}]}, "lights[0].type", "unknown value 'laser'"),
    ({"lights": [{"diffuse": [1, 1, 1]}]}, "lights[0].type", "is missing"),
    ({"lights": [{"type": "directional"}]}, "lights[0].direction", "required"),
    ({"lights": [{"type": "directional", "direction": [0, 0, 0]}]},
     "lights[0].direction", "zero vector"),
    ({"lights": [{"type": "directional", "direction": [0, 1, 0], "diffuse": [-1, 0, 0]}]},
     "lights[0].diffuse", "must not be negative"),
    ({"lights": [{"type": "point", "position": [0, 1, 0], "attenuation": [0, 0, 0]}]},
     "lights[0].attenuation", "all zero"),
    ({"lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                  "cutoff": 120}]}, "lights[0].cutoff", "out of range"),
    ({"lights": {"type": "point"}}, "lights", "array of tables"),
    ({"objects": [{"mesh": "sphere", "shading": "toon"}]}, "objects[0].shading",
     "unknown value 'toon'"),
    ({"objects": [{"mesh": "sphere", "material": {"specular_model": "cook"}}]},
     "objects[0].material.specular_model", "allowed: phong, blinn"),
    ({"objects": [{"mesh": "sphere", "material": {"shininess": -1}}]},
     "objects[0].material.shininess", "out of range"),
    ({"objects": [{"mesh": "sphere", "segments": [2, 2]}]}, "objects[0].segments", "range"),
    ({"objects": [{"mesh": "torus", "radii": [0.2, 1.0]}]}, "objects[0].radii", "minor < major"),
    ({"objects": [{"mesh": "cube", "transform": {"scale": 0}}]},
     "objects[0].transform.scale", "must not contain 0"),
    ({"objects": [{"mesh": "teapot"}]}, "objects[0].mesh", "neither a built-in shape"),
    ({"objects": [{"material": {}}]}, "objects[0].mesh", "is missing"),
    ({"objects": []}, "objects", "no objects"),
    ({"render": {"background": [0, 0, 0, 2]}}, "render.background", "[0, 1]"),
    ({"render": {"viewer": "orthographic"}}, "render.viewer", "allowed: local, infinite"),
    ({"render": {"two_sided": "yes"}}, "render.two_sided", "true or false"),
])
def test_wrong_values(data: dict, key: str, fragment: str) -> None:
    data = {"objects": [GOOD_OBJECT], **data}
    with pytest.raises(SceneError) as info:
        scene_from_dict(data, "s.toml")
    assert info.value.key == key, str(info.value)
    assert fragment in str(info.value)


@pytest.mark.parametrize("size", [[-1, 64], [0, 64], [64, 100000], [64.5, 64], [64]])
def test_impossible_sizes_in_scene(size: list) -> None:
    with pytest.raises(SceneError) as info:
        scene_from_dict({"camera": {"size": size}, "objects": [GOOD_OBJECT]}, "s.toml")
    assert info.value.key == "camera.size"


@pytest.mark.parametrize("size", [(-4, 4), (0, 0), (4, 20000), (4.0, 4), ("4", 4), (4,)])
def test_impossible_sizes_at_render(renderer: Renderer, size: tuple) -> None:
    scene = scene_from_dict({"objects": [GOOD_OBJECT]})
    with pytest.raises(RenderError, match="size"):
        renderer.render(scene, size=size)


def test_size_beyond_the_driver_limit(renderer: Renderer, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(renderer.targets, "max_side", 64)
    scene = scene_from_dict({"objects": [GOOD_OBJECT]})
    with pytest.raises(RenderError, match=r"65x8 is impossible on this GL driver.*at most 64"):
        renderer.render(scene, size=(65, 8))


def test_more_lights_than_the_driver_holds(renderer: Renderer,
                                           monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(renderer, "max_block_bytes", 16384)  # GL's minimum
    light = {"type": "directional", "direction": [0.0, 0.0, 1.0], "diffuse": [0.01] * 3}
    scene = scene_from_dict({"lights": [light] * 129, "objects": [GOOD_OBJECT]})
    with pytest.raises(RenderError, match=r"129 lights: .* at most 16384 \(128 lights of 128 "
                                          r"bytes\); use fewer lights"):
        renderer.render(scene)
    renderer.render(replace(scene, lights=scene.lights[:128]))  # the most that fit


def test_unknown_output_dtype(renderer: Renderer) -> None:
    scene = scene_from_dict({"objects": [GOOD_OBJECT]})
    with pytest.raises(RenderError, match="dtype 'float64'"):
        renderer.render(scene, dtype="float64")  # type: ignore[arg-type]
    with pytest.raises(RenderError, match="MSAA takes 0, 2, 4 or 8"):
        renderer.render(scene, samples=3)
    with pytest.raises(RenderError, match="cannot be resolved"):
        renderer.render(scene, samples=2, surface_outputs=True)


def test_missing_mesh_file_is_named_relative_to_the_scene(tmp_path: Path) -> None:
    path = _write(tmp_path, '[[objects]]\nmesh = "models/bunny.obj"\n')
    with pytest.raises(SceneError) as info:
        load_scene(path)
    message = str(info.value)
    assert info.value.key == "objects[0].mesh"
    assert str(tmp_path / "models" / "bunny.obj") in message and "does not exist" in message


def test_nan_vertex_in_mesh_file(tmp_path: Path) -> None:
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")
    path = _write(tmp_path, '[[objects]]\nmesh = "bad.obj"\n')
    with pytest.raises(SceneError, match=r"NaN or infinite \(first at vertex 1\)"):
        load_scene(path)


def test_unreadable_mesh_file(tmp_path: Path) -> None:
    (tmp_path / "broken.glb").write_bytes(b"glTF\x02\x00\x00\x00garbage")
    with pytest.raises(MeshError, match=r"could not be read as \.glb"):
        meshes.load_mesh(tmp_path / "broken.glb")


def test_mesh_without_triangles(tmp_path: Path) -> None:
    (tmp_path / "points.obj").write_text("v 0 0 0\nv 1 0 0\n")
    with pytest.raises(MeshError, match="no triangles"):
        meshes.load_mesh(tmp_path / "points.obj")


def test_nan_in_mesh_built_from_arrays() -> None:
    positions = np.zeros((3, 3))
    positions[2, 1] = np.inf
    with pytest.raises(MeshError, match=r"vertex position.*first at vertex 2"):
        meshes.Mesh(positions, np.ones((3, 3)), np.array([[0, 1, 2]]), "arrays")
    with pytest.raises(MeshError, match="normal"):
        meshes.Mesh(np.zeros((3, 3)), np.full((3, 3), np.nan), np.array([[0, 1, 2]]))
    with pytest.raises(MeshError, match="refers to vertex 7"):
        meshes.Mesh(np.zeros((3, 3)), np.ones((3, 3)), np.array([[0, 1, 7]]))


@pytest.mark.parametrize("suffix", [".obj", ".ply", ".stl", ".glb"])
def test_mesh_files_load_through_trimesh(tmp_path: Path, suffix: str,
                                         renderer: Renderer) -> None:
    source = trimesh.creation.icosphere(subdivisions=1)
    path = tmp_path / f"ico{suffix}"
    source.export(path)
    mesh = meshes.load_mesh(path)
    assert mesh.triangle_count == len(source.faces)
    scene_path = _write(tmp_path, f'[camera]\nsize = [32, 32]\n[[lights]]\ntype = "directional"\n'
                        f'direction = [0, 0, 1]\n[[objects]]\nmesh = "ico{suffix}"\n')
    image = renderer.render(load_scene(scene_path)).color
    assert image[16, 16, 3] == 255 and image[16, 16, :3].max() > 0


@pytest.mark.parametrize("mesh", [meshes.sphere(1.0, (16, 8)), meshes.sphere(2.0, (7, 5)),
                                  meshes.torus(1.0, 0.3, (16, 8)), meshes.cube(2.0),
                                  meshes.plane((2.0, 3.0), (3, 2))], ids=lambda m: m.name)
def test_built_in_shapes_wind_outward_with_exact_normals(mesh: meshes.Mesh) -> None:
    p = mesh.positions.astype(np.float64)[mesh.faces]
    face_normal = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    centre = p.mean(axis=1)
    if mesh.shape is not None and mesh.shape.kind == "torus":
        ring = centre.copy()
        ring[:, 1] = 0
        ring *= mesh.shape.size[0] / np.linalg.norm(ring, axis=1, keepdims=True)
        outward = centre - ring
    elif mesh.shape is not None and mesh.shape.kind == "plane":
        outward = np.tile([0.0, 1.0, 0.0], (len(centre), 1))
    else:
        outward = centre
    assert (np.einsum("ij,ij->i", face_normal, outward) > 0).all()  # counter-clockwise outside
    assert (np.linalg.norm(face_normal, axis=1) > 0).all()          # no degenerate triangles
    assert len(np.unique(mesh.faces)) == len(mesh.positions)         # no unused vertices
    np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-6)


def test_euler_rotation_matches_trimesh() -> None:
    import trimesh.transformations as tf

    from pyshade.scene import Transform

    rng = np.random.default_rng(3)
    for angles in rng.uniform(-180, 180, size=(10, 3)):
        ours = Transform(rotate=tuple(angles), translate=(1.0, 2.0, 3.0)).matrix()
        theirs = tf.translation_matrix([1.0, 2.0, 3.0]) @ tf.euler_matrix(
            *np.radians(angles), axes="sxyz")
        np.testing.assert_allclose(ours, theirs, atol=1e-12)


def test_errors_survive_pickling() -> None:
    import pickle

    error = SceneError("s.toml", "camera.fov_y", "out of range", "(0, 180)")
    again = pickle.loads(pickle.dumps(error))
    assert str(again) == str(error) and again.key == "camera.fov_y"
    for other in (MeshError("m"), RenderError("r")):
        assert str(pickle.loads(pickle.dumps(other))) == str(other)
