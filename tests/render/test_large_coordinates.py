"""Far from the origin: a model and its camera moved together to 1e6 and 1e7 render as at
the origin (camera-relative rendering, pyshade.plan.render_origin; far meshes stored
relative to their centre, pyshade.scene.mesh_origin), and the float64 twin agrees.

Without either, float32 positions at 1e7 are whole numbers: the same sphere differs from
the one at the origin on about half of its pixels (docs/checking.md, "Far from the
origin", and scripts/large_coordinates.py).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pytest
import trimesh

from pyshade.compare import edge_pixels
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Transform
from pyshade.scene.assets import load_asset
from pyshade.scene.assets.compose import asset_scene
from pyshade.scene.meshes import Mesh, plane, sphere
from pyshade.scene.model.types import Shading

from ..support.reference_check import check_against_reference
from ..support.twin import twin_image

# Each axis moved, so no coordinate stays small: (d, -d / 3, d / 2).
DISTANCES = (1e6, 1e7)
SHADINGS: tuple[Shading, ...] = ("flat", "gouraud", "phong")


def _offset(distance: float) -> npt.NDArray[np.float64]:
    return np.array([distance, -distance / 3.0, distance / 2.0])


def _at(offset: npt.NDArray[np.float64], x: float, y: float, z: float
        ) -> tuple[float, float, float]:
    """offset + (x, y, z), in float64."""
    p = offset + np.array([x, y, z])
    return (float(p[0]), float(p[1]), float(p[2]))


def _scene(offset: npt.NDArray[np.float64], shading: Shading, *, code_mesh: bool,
           shadows: bool = False) -> Scene:
    """A sphere lit by a point light, seen from 3.3 units, everything moved by ``offset``:
    the mesh's own vertices (``code_mesh``, a Mesh built with far positions) or its
    transform. With ``shadows`` the light casts a shadow map onto a floor under it."""
    ball = sphere(1.0, (48, 24))
    if code_mesh:
        mesh = Mesh(ball.positions.astype(np.float64) + offset, ball.normals, ball.faces, "far")
        placement = Transform()
    else:
        mesh, placement = ball, Transform(translate=_at(offset, 0.0, 0.0, 0.0))
    objects = [SceneObject(mesh, Material(diffuse=(0.7, 0.4, 0.2), shininess=30.0), placement,
                           shading=shading, name="ball")]
    if shadows:
        floor = Transform(translate=_at(offset, 0.0, -1.0, 0.0))
        objects.append(SceneObject(plane((6.0, 6.0)), Material(diffuse=(0.6, 0.6, 0.6)), floor,
                                   shading="phong", name="floor"))
    camera = Camera(eye=_at(offset, 0.4, 0.8, 3.2), target=_at(offset, 0.0, 0.0, 0.0),
                    size=(96, 96), near=0.5, far=12.0)
    light = Light("point", position=_at(offset, 1.5, 3.0, 1.0),
                  ambient=(0.1, 0.1, 0.1), diffuse=(0.8, 0.8, 0.8), specular=(0.6, 0.6, 0.6),
                  casts_shadows=shadows, shadow_map_size=256)
    return Scene(camera=camera, lights=(light,), objects=tuple(objects))


def _interior(scene: Scene) -> npt.NDArray[np.bool_]:
    """Covered pixels away (one pixel) from silhouettes, depth edges and, for flat
    shading, face edges, where a pixel centre may fall to either side under rounding."""
    reference = render_reference(scene)
    flat = [i + 1 for i, o in enumerate(scene.objects) if o.shading == "flat"]
    faces = np.where(np.isin(reference.object_id, flat), reference.primitive_id, -1)
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far, primitive_id=faces)
    interior: npt.NDArray[np.bool_] = (reference.object_id > 0) & ~edges
    return interior


def _assert_same_interior(near: npt.NDArray[np.uint8], far: npt.NDArray[np.uint8],
                          interior: npt.NDArray[np.bool_], what: str) -> None:
    difference = np.abs(near.astype(int) - far.astype(int))[..., :3].max(axis=-1)
    worst = int(difference[interior].max())
    assert interior.sum() > 300, what  # the model covers the view: the check means something
    assert worst <= 1, f"{what}: {int((difference[interior] > 1).sum())} interior pixels " \
                       f"differ by more than 1/255 (worst {worst}/255)"


@pytest.mark.parametrize("shading", SHADINGS)
@pytest.mark.parametrize("distance", DISTANCES)
@pytest.mark.parametrize("code_mesh", [True, False], ids=["far-mesh", "far-transform"])
def test_a_far_model_renders_as_at_the_origin(renderer: Renderer, shading: Shading,
                                              distance: float, code_mesh: bool) -> None:
    at_origin = _scene(np.zeros(3), shading, code_mesh=code_mesh)
    far = _scene(_offset(distance), shading, code_mesh=code_mesh)
    _assert_same_interior(renderer.render(at_origin).color, renderer.render(far).color,
                          _interior(at_origin), f"{shading} at {distance:g}")


@pytest.mark.parametrize("distance", DISTANCES)
def test_a_far_model_matches_the_twin(renderer: Renderer, distance: float) -> None:
    # The twin draws the absolute geometry in float64: the far frame is checked against it
    # as every scene is (interior within 1/255, edges within the stated share).
    for shading in SHADINGS:
        check_against_reference(renderer, _scene(_offset(distance), shading, code_mesh=True),
                                f"far-{shading}-{distance:g}")


@pytest.mark.parametrize("distance", DISTANCES)
def test_a_far_point_light_shadow_map_matches_the_origin_and_the_twin(
        renderer: Renderer, distance: float) -> None:
    # The shadow pass draws from its own render origin (its bounds' centre), the main pass
    # looks the map up from the camera's.
    offset = _offset(distance)
    at_origin = _scene(np.zeros(3), "phong", code_mesh=True, shadows=True)
    far = _scene(offset, "phong", code_mesh=True, shadows=True)
    near_frame = renderer.render(at_origin, surface_outputs=True)
    far_frame = renderer.render(far, surface_outputs=True)
    assert near_frame.visibility is not None and far_frame.visibility is not None
    interior = _interior(at_origin)
    shadowed = interior & (near_frame.visibility < 0.5)
    assert shadowed.sum() > 100  # the floor holds a shadow to compare
    _assert_same_interior(near_frame.color, far_frame.color, interior,
                          f"shadowed at {distance:g}")
    # The map's visibility is the origin's, but where a PCF tap's depth test flips.
    flips = np.abs(near_frame.visibility - far_frame.visibility)[interior] > 0.2
    assert flips.mean() < 0.002, f"{int(flips.sum())} interior pixels shadowed differently"
    # The twin's lighting at the far points, in float64: the origin frame's points moved by
    # the offset (the far frame's own float32 positions are whole units at 1e7), with the
    # far frame's normals and visibility (shadow maps are held to exact shadows in
    # tests/features/test_shadows.py; their ray caster's step grows with |coordinates|).
    assert near_frame.position is not None
    points = near_frame.position.astype(np.float64) + offset
    expected = to_unorm8(twin_image(far, replace(far_frame, position=points)))
    _assert_same_interior(expected, far_frame.color, interior,
                          f"twin, shadowed at {distance:g}")


def _write_obj(path: Path, positions: npt.NDArray[np.float64],
               faces: npt.NDArray[np.integer]) -> None:
    # Seventeen significant digits: the float64 a reader gets back is the one written.
    lines = [f"v {x:.17g} {y:.17g} {z:.17g}" for x, y, z in positions]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    path.write_text("\n".join(lines) + "\n")


def _icosphere() -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]:
    """A twice-subdivided icosahedron on the unit sphere (162 vertices), from trimesh."""
    mesh = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
    return np.asarray(mesh.vertices, np.float64), np.asarray(mesh.faces, np.int64)


@pytest.mark.parametrize("distance", DISTANCES)
def test_a_far_obj_file_renders_as_at_the_origin(renderer: Renderer, tmp_path: Path,
                                                 distance: float) -> None:
    # The file route: OBJ text near 1e7 read by pyshade's reader (float64, recentred before
    # welding and normals), framed and lit as `pyshade render MODEL` does.
    positions, faces = _icosphere()
    _write_obj(tmp_path / "origin.obj", positions, faces)
    _write_obj(tmp_path / "far.obj", positions + _offset(distance), faces)
    near_scene = asset_scene(load_asset(tmp_path / "origin.obj"), size=(96, 96))
    far_scene = asset_scene(load_asset(tmp_path / "far.obj"), size=(96, 96))
    far_mesh = far_scene.objects[0].mesh
    assert far_mesh.origin != (0.0, 0.0, 0.0)
    assert len(far_mesh.positions) == len(near_scene.objects[0].mesh.positions)  # none merged
    for shading in SHADINGS:
        near_s = replace(near_scene, objects=tuple(replace(o, shading=shading)
                                                   for o in near_scene.objects))
        far_s = replace(far_scene, objects=tuple(replace(o, shading=shading)
                                                 for o in far_scene.objects))
        _assert_same_interior(renderer.render(near_s).color, renderer.render(far_s).color,
                              _interior(near_s), f"OBJ, {shading}, at {distance:g}")
    check_against_reference(renderer, far_scene, f"far-obj-{distance:g}")


def test_far_position_and_depth_outputs_are_world_space(renderer: Renderer) -> None:
    # The GPU writes positions relative to the render origin; the frame hands back world
    # space (float32 of the absolute point) and depth from the shifted eye and point.
    near_scene = _scene(np.zeros(3), "phong", code_mesh=True)
    offset = _offset(1e7)
    far_scene = _scene(offset, "phong", code_mesh=True)
    outputs = ("color", "position", "depth", "mask")
    near = renderer.render(near_scene, outputs=outputs).outputs
    far = renderer.render(far_scene, outputs=outputs).outputs
    surface = renderer.render(far_scene, surface_outputs=True)
    covered = near["mask"] > 0
    interior = _interior(near_scene) & covered & (far["mask"] > 0)
    # float32 holds 1e7 to a unit: the far positions are the near ones moved, to that step.
    for position in (far["position"], surface.position):
        assert position is not None
        moved = position[interior].astype(np.float64) - offset
        np.testing.assert_allclose(moved, near["position"][interior], atol=1.0)
    assert np.all(far["position"][~(far["mask"] > 0)] == 0.0)
    np.testing.assert_allclose(far["depth"][interior], near["depth"][interior], atol=1e-4)
