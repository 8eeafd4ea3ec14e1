"""Rendering trimesh scenes and meshes directly, visuals mapped to materials."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import trimesh

import pyshade
from pyshade.errors import MeshError, RenderError
from pyshade.render import Renderer
from pyshade.scene import Camera, Scene, SceneObject, Transform
from pyshade.scene.assets.asset import AssetWarning
from pyshade.scene.from_trimesh import material_from_visual, scene_from_trimesh

ASSETS = Path(__file__).resolve().parents[1] / "assets"


def _box(colour: list[int]) -> trimesh.Trimesh:
    box = trimesh.creation.box(extents=[1.0, 1.0, 1.0])
    box.visual.face_colors = colour
    return box


def test_visuals_map_to_materials() -> None:
    # Face colours are drawn per face (each face's corners get its colour), not averaged.
    red = scene_from_trimesh(_box([255, 0, 0, 255])).objects[0]
    # No material but colours: white diffuse, so the colours show as authored.
    assert red.material == pyshade.Material(diffuse=(1.0, 1.0, 1.0))
    assert red.mesh.colors is not None and np.all(red.mesh.colors == [1.0, 0.0, 0.0, 1.0])
    pbr = trimesh.visual.TextureVisuals(material=trimesh.visual.material.PBRMaterial(
        baseColorFactor=[0.9, 0.6, 0.2, 1.0], metallicFactor=1.0, roughnessFactor=0.2))
    metal = material_from_visual(pbr)
    # rho_d = base (1 - m), rho_s = mix(0.04, base, m), f = 2 / r^4 - 2
    assert metal.kind == "metal" and metal.diffuse == (0.0, 0.0, 0.0)
    assert metal.specular == pytest.approx((0.9, 0.6, 0.2), abs=1 / 255)  # trimesh: 8 bits
    assert metal.shininess == pytest.approx(2 / 0.2 ** 4 - 2)
    simple = trimesh.visual.TextureVisuals(material=trimesh.visual.material.SimpleMaterial(
        diffuse=[0.2, 0.4, 0.6], ambient=[0.1, 0.1, 0.1], specular=[0.5, 0.5, 0.5],
        glossiness=40))
    plastic = material_from_visual(simple)
    assert plastic.shininess == 40
    assert plastic.ambient == pytest.approx((0.1, 0.1, 0.1), abs=1 / 255)


def test_a_trimesh_scene_renders_like_the_same_pyshade_scene(renderer: Renderer) -> None:
    red, blue = _box([200, 30, 30, 255]), _box([30, 30, 200, 255])
    placed = trimesh.Scene()
    left = trimesh.transformations.translation_matrix([-0.8, 0.0, 0.0])
    right = trimesh.transformations.rotation_matrix(0.5, [0, 1, 0]) @ \
        trimesh.transformations.translation_matrix([0.9, 0.2, 0.0])
    placed.add_geometry(red, transform=left)
    placed.add_geometry(blue, transform=right)
    scene = scene_from_trimesh(placed, size=(64, 48))
    assert len(scene.objects) == 2
    np.testing.assert_allclose(scene.objects[1].transform.matrix(), right)
    same = Scene(camera=scene.camera, lights=scene.lights, objects=tuple(
        SceneObject(o.mesh, o.material, Transform.from_matrix(m), name=o.name)
        for o, m in zip(scene.objects, (left, right), strict=True)),
        output_encoding=scene.output_encoding)  # sRGB, as a model file's
    np.testing.assert_array_equal(renderer.render(scene).color, renderer.render(same).color)
    image = pyshade.render(placed, backend=renderer.backend)
    covered = image[..., 3] > 0
    assert 0.05 < covered.mean() < 0.9  # framed: in view, not filling it
    assert image[..., 0][covered].max() > 100 and image[..., 2][covered].max() > 100


def test_scene_camera_and_lights_are_used() -> None:
    placed = trimesh.Scene(_box([255, 255, 255, 255]))
    placed.set_camera(angles=[0.3, 0.2, 0.0], distance=4.0, fov=[50.0, 40.0])
    light = trimesh.scene.lighting.DirectionalLight(color=[255, 128, 0, 255], intensity=2.0)
    placed.lights = [light]
    placed.graph.update(frame_to=light.name, matrix=np.eye(4))
    scene = scene_from_trimesh(placed, size=(32, 32))
    assert scene.camera.fov_y == pytest.approx(40.0)
    assert [light.type for light in scene.lights] == ["directional"]
    assert scene.lights[0].diffuse == pytest.approx((2.0, 128 / 255 * 2, 0.0))
    assert np.allclose(scene.lights[0].direction, [0, 0, 1])


def test_bad_inputs() -> None:
    with pytest.raises(MeshError, match="no geometry"):
        scene_from_trimesh(trimesh.Scene())
    with pytest.raises(RenderError, match="cannot render a dict"):
        pyshade.render({"objects": []})  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="singular"):
        Transform.from_matrix(np.zeros((4, 4)))


def test_camera_fits_the_whole_scene() -> None:
    big = trimesh.creation.box(extents=[10.0, 2.0, 2.0])
    scene = scene_from_trimesh(big, size=(40, 40))
    camera: Camera = scene.camera
    corners = np.array([[x, y, z] for x in (-5, 5) for y in (-1, 1) for z in (-1, 1)])
    depth = (corners - camera.eye) @ camera.forward()
    assert camera.near < depth.min() and depth.max() < camera.far  # near/far from the box
    image = pyshade.render(scene)
    assert image[..., 3].any() and not image[0, :, 3].any()  # the edges of the view are empty


def test_a_camera_trimesh_misplaces_is_moved_along_its_view_to_frame_the_model() -> None:
    # Duck.glb's camera node sits under the duck's 0.01 scale: the file route reads it 6.9
    # units from the duck; trimesh hangs it on the world with its own transform alone,
    # 748 units from the duck, where the duck covers no pixel.
    loaded = trimesh.load(ASSETS / "Duck.glb")
    forward = -np.asarray(loaded.camera_transform, np.float64)[:3, 2]
    assert np.linalg.norm(loaded.camera_transform[:3, 3]) > 500  # trimesh's placement
    with pytest.warns(AssetWarning, match="drops a glTF camera's parent transforms"):
        scene = scene_from_trimesh(loaded, size=(64, 64))
    eye, target = np.asarray(scene.camera.eye), np.asarray(scene.camera.target)
    view = (target - eye) / np.linalg.norm(target - eye)
    assert np.allclose(view, forward / np.linalg.norm(forward), atol=1e-9)  # its direction
    assert np.linalg.norm(eye) < 10
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        image = pyshade.render(loaded, size=(64, 64))
    assert (image[..., 3] > 0).mean() > 0.05


def test_a_camera_that_frames_the_model_is_kept() -> None:
    placed = trimesh.Scene(_box([255, 255, 255, 255]))
    placed.set_camera(angles=[0.3, 0.2, 0.0], distance=4.0, fov=[50.0, 40.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error", AssetWarning)
        scene = scene_from_trimesh(placed, size=(32, 32))
    assert np.allclose(scene.camera.eye, placed.camera_transform[:3, 3])


def test_a_double_sided_gltf_material_is_lit_from_both_sides() -> None:
    quad = trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]],
                           process=False)
    quad.visual = trimesh.visual.TextureVisuals(
        material=trimesh.visual.material.PBRMaterial(doubleSided=True))
    assert scene_from_trimesh(quad).objects[0].two_sided
    quad.visual = trimesh.visual.TextureVisuals(material=trimesh.visual.material.PBRMaterial())
    assert not scene_from_trimesh(quad).objects[0].two_sided
