"""Every shading model, light type and scene: GPU vs the whole-image reference."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.reference.image import render_reference
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Transform, load_scene, meshes

from ..conftest import SCENES
from ..support.reference_check import check_against_reference

SHADING = ["wireframe", "flat", "gouraud", "phong"]
SCENE_FILES = ["single_directional", "point_attenuated", "spot", "mixed_lights",
               "interpenetrating", "showcase"]


def _shaded(name: str, shading: str) -> Scene:
    scene = load_scene(SCENES / f"{name}.toml")
    if name == "showcase":
        scene = scene.with_size((128, 96))
    return replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))


@pytest.mark.parametrize("shading", SHADING)
@pytest.mark.parametrize("name", SCENE_FILES)
def test_gpu_matches_reference(renderer: Renderer, name: str, shading: str) -> None:
    check_against_reference(renderer, _shaded(name, shading), f"{name}-{shading}")


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_two_sided_infinite_viewer_ungated(renderer: Renderer, shading: str) -> None:
    scene = replace(_shaded("mixed_lights", shading), two_sided=True, viewer="infinite",
                    gated_specular=False)
    check_against_reference(renderer, scene, f"options-{shading}")


def test_lit_edges_and_edge_colour(renderer: Renderer) -> None:
    scene = _shaded("single_directional", "wireframe")
    lit = replace(scene, objects=(replace(scene.objects[0], lit_edges=True),))
    check_against_reference(renderer, lit, "lit-edges")
    coloured = replace(scene, objects=(replace(scene.objects[0], edge_color=(0.0, 1.0, 0.5)),))
    image = renderer.render(coloured).color
    drawn = image[..., 3] > 0
    assert drawn.any() and (image[drawn][:, :3] == [0, 255, 128]).all()


def test_wireframe_hides_back_edges(renderer: Renderer) -> None:
    # A cube seen along a diagonal: only 9 of its edges are visible. Without hidden-line
    # removal the far corner's three edges would appear inside the silhouette.
    scene = Scene(
        camera=Camera(eye=(2.0, 2.0, 2.0), size=(64, 64), fov_y=40),
        objects=(SceneObject(meshes.cube(1.0), shading="wireframe",
                             edge_color=(1.0, 1.0, 1.0)),),
    )
    image = renderer.render(scene).color
    # The image centre is the near corner; the far corner projects there too, and the
    # pixels around it belong to the faces, not to edges, except the near corner's own.
    ring = image[24:40, 24:40, 0]
    assert ring.mean() < 0.3 * 255
    check_against_reference(renderer, scene, "cube-wire")


def test_depth_test_resolves_draw_order_independently(renderer: Renderer) -> None:
    scene = _shaded("interpenetrating", "phong")
    reversed_order = replace(scene, objects=scene.objects[::-1])
    a = renderer.render(scene).color
    b = renderer.render(reversed_order).color
    differing = np.abs(a.astype(int) - b.astype(int)).max(axis=-1) > 1
    # Only where two surfaces meet at equal depth may draw order matter.
    assert differing.mean() < 0.002
    reference = render_reference(scene)
    # The sphere pokes out of the cube: both are visible, neither hides the other.
    ids = set(np.unique(reference.object_id)) - {0}
    assert ids == {1, 2, 3, 4}


def test_near_and_far_planes_clip(renderer: Renderer) -> None:
    # A plane crossing the near plane and a sphere beyond the far plane.
    camera = Camera(eye=(0.0, 0.3, 0.0), target=(0.0, 0.0, -5.0), near=0.5, far=6.0,
                    size=(64, 48))
    floor = SceneObject(meshes.plane((20.0, 20.0), (4, 4)), Material(diffuse=(0.6, 0.6, 0.6)))
    far_sphere = SceneObject(meshes.sphere(1.0, (16, 8)), transform=Transform(
        translate=(0.0, 0.3, -9.0)))
    light = Light("directional", direction=(0.0, 1.0, 0.3))
    scene = Scene(camera=camera, lights=(light,), objects=(floor, far_sphere))
    reference = render_reference(scene)
    assert 2 not in set(np.unique(reference.object_id))  # beyond far: clipped away
    check_against_reference(renderer, scene, "near-far")


def test_flat_shading_uses_the_true_face_normal(renderer: Renderer) -> None:
    # A cube whose vertex normals point the wrong way: flat shading must ignore them.
    cube = meshes.cube(1.0)
    wrong = meshes.Mesh(cube.positions, -cube.normals, cube.faces, "inside-out normals")
    light = Light("directional", direction=(0.0, 1.0, 0.0), specular=(0, 0, 0))
    material = Material(diffuse=(1.0, 1.0, 1.0), ambient=(0, 0, 0), specular=(0, 0, 0))
    scene = Scene(camera=Camera(eye=(0.0, 3.0, 0.01), size=(32, 32)), lights=(light,),
                  objects=(SceneObject(wrong, material, shading="flat"),))
    image = renderer.render(scene).color
    assert (image[16, 16, :3] == 255).all()  # top face, lambert 1
    mirrored = replace(scene, objects=(replace(scene.objects[0], transform=Transform(
        scale=(-1.0, 1.0, 1.0))),))
    assert (renderer.render(mirrored).color[16, 16, :3] == 255).all()
