"""Back-face culling only where it cannot change the image (pyshade.plan.culling)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.plan.culling import back_faces_hidden
from pyshade.reference.image import render_reference
from pyshade.render import Renderer
from pyshade.scene import Camera, Intrinsics, Scene, SceneObject, Transform, load_scene, meshes
from pyshade.scene.meshes import load_mesh

from ..conftest import SCENES

CAMERA = Camera(eye=(0.0, 0.0, 5.0), target=(0.0, 0.0, 0.0), near=0.5, size=(64, 48))


def test_which_objects_are_culled(tmp_path: Path) -> None:
    sphere = SceneObject(meshes.sphere(1.0, (16, 8)))
    assert back_faces_hidden(sphere, CAMERA)
    assert not back_faces_hidden(replace(sphere, shading="wireframe"), CAMERA)
    assert not back_faces_hidden(SceneObject(meshes.plane()), CAMERA)  # open: no
    # The camera inside the object, or the near plane cutting it open: its back faces show.
    room = SceneObject(meshes.cube(20.0))
    assert not back_faces_hidden(room, CAMERA)
    near = SceneObject(meshes.sphere(1.0, (16, 8)), transform=Transform(translate=(0, 0, 3.8)))
    assert not back_faces_hidden(near, CAMERA)
    # Meshes from files: only watertight, consistently and outward wound ones count.
    import trimesh

    box = trimesh.creation.box()
    box.export(tmp_path / "box.obj")
    assert load_mesh(tmp_path / "box.obj").closed
    inverted = box.copy()
    inverted.invert()
    inverted.export(tmp_path / "inside-out.obj")
    assert not load_mesh(tmp_path / "inside-out.obj").closed
    trimesh.Trimesh(box.vertices, box.faces[:-1]).export(tmp_path / "open.obj")
    assert not load_mesh(tmp_path / "open.obj").closed


def _both(renderer: Renderer, scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    culled = renderer.render(scene).color
    renderer.cull_hidden_back_faces = False
    try:
        every_face = renderer.render(scene).color
    finally:
        renderer.cull_hidden_back_faces = True
    return culled, every_face


@pytest.mark.parametrize("name", ["showcase", "interpenetrating", "materials", "mirror",
                                  "lantern", "textured"])
def test_culling_leaves_every_pixel_as_it_was(renderer: Renderer, name: str) -> None:
    scene = load_scene(SCENES / f"{name}.toml").with_size((96, 72))
    assert any(back_faces_hidden(o, scene.camera) for o in scene.objects)  # not vacuous
    culled, every_face = _both(renderer, scene)
    np.testing.assert_array_equal(culled, every_face)


def test_culling_follows_a_mirroring_transform(renderer: Renderer) -> None:
    # scale x by -1: the outside winds clockwise on screen, so the front faces are those.
    flipped = SceneObject(meshes.torus(1.0, 0.4, (24, 12)),
                          transform=Transform(rotate=(50.0, 0.0, 0.0), scale=(-1.0, 1.0, 1.0)))
    scene = Scene(camera=CAMERA, objects=(flipped,))
    culled, every_face = _both(renderer, scene)
    np.testing.assert_array_equal(culled, every_face)
    assert (culled[..., 3] > 0).sum() > 500


def test_culling_keeps_gl_front_facing(renderer: Renderer) -> None:
    # Two-sided compatibility lighting picks front or back colours by gl_FrontFacing; a
    # mirroring transform must cull the other winding without redefining which is front.
    scene = load_scene(SCENES / "gl21_fixed_function.toml").with_size((96, 72))
    flipped = tuple(replace(o, transform=Transform.from_matrix(
        np.diag([-1.0, 1.0, 1.0, 1.0]) @ o.transform.matrix())) for o in scene.objects)
    scene = replace(scene, objects=flipped)
    assert any(back_faces_hidden(o, scene.camera) for o in scene.objects)
    culled, every_face = _both(renderer, scene)
    np.testing.assert_array_equal(culled, every_face)


def test_no_culling_through_a_mirroring_projection(renderer: Renderer) -> None:
    k = Intrinsics(fx=-60.0, fy=60.0, cx=31.5, cy=23.5)  # fx < 0: the image is mirrored
    camera = replace(CAMERA, intrinsics=k)
    sphere = SceneObject(meshes.sphere(1.0, (24, 12)))
    assert not back_faces_hidden(sphere, camera)
    assert back_faces_hidden(sphere, replace(camera, intrinsics=replace(k, fx=60.0)))
    culled, every_face = _both(renderer, Scene(camera=camera, objects=(sphere,)))
    np.testing.assert_array_equal(culled, every_face)


def test_culling_under_msaa(renderer: Renderer) -> None:
    # With samples, a triangle seen almost exactly edge-on can have its winding flipped by
    # sub-pixel snapping and be culled where it covered a sample: measured 1 pixel of 6,912
    # on the showcase with 2x and 4x MSAA, none single-sampled.
    scene = load_scene(SCENES / "showcase.toml").with_size((96, 72))
    culled = renderer.render(scene, samples=4).color.astype(int)
    renderer.cull_hidden_back_faces = False
    try:
        every_face = renderer.render(scene, samples=4).color.astype(int)
    finally:
        renderer.cull_hidden_back_faces = True
    differing = np.abs(culled - every_face).max(axis=-1) > 1
    assert differing.sum() <= 0.001 * differing.size


def test_the_twin_culls_the_same_way() -> None:
    scene = load_scene(SCENES / "showcase.toml").with_size((64, 48))
    assert sum(back_faces_hidden(o, scene.camera) for o in scene.objects) >= 2
    culled = render_reference(scene)
    every_face = render_reference(scene, cull_hidden_back_faces=False)
    np.testing.assert_array_equal(culled.color, every_face.color)
    np.testing.assert_array_equal(culled.primitive_id, every_face.primitive_id)
