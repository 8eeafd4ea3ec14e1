"""A far mesh's vertices stored relative to its centre (pyshade.scene.mesh_origin): the
rule, the float64 subtraction, and every route keeping the origin it was given."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyshade.errors import MeshError
from pyshade.scene import SceneObject, Transform
from pyshade.scene.assets import load_asset
from pyshade.scene.assets.info import describe
from pyshade.scene.mesh_origin import FAR_RATIO, ZERO, mesh_origin, placed
from pyshade.scene.meshes import Mesh, load_mesh, sphere, with_uvs

FAR = np.array([1e7, -3.3e6, 5e6])


def _far_sphere() -> tuple[Mesh, np.ndarray]:
    ball = sphere(1.0, (16, 8))
    given = ball.positions.astype(np.float64) + FAR
    return Mesh(given, ball.normals, ball.faces, "far"), given


def test_a_mesh_of_ordinary_coordinates_keeps_its_positions_and_key() -> None:
    ball = sphere(1.0, (16, 8))
    moved = ball.positions.astype(np.float64) + np.array([3.0, 0.0, 0.0])  # not 256 sizes out
    mesh = Mesh(moved, ball.normals, ball.faces)
    assert mesh.origin == ZERO
    assert np.array_equal(mesh.positions, moved.astype(np.float32))
    again = Mesh(moved.astype(np.float32), ball.normals, ball.faces)
    assert again.key == mesh.key and ball.origin == ZERO


def test_a_far_mesh_is_stored_relative_to_its_centre_in_float64() -> None:
    mesh, given = _far_sphere()
    low, high = given.min(axis=0), given.max(axis=0)
    assert mesh.origin == tuple((low + high) / 2)
    # The subtraction happened in float64: exactly float32(given - centre).
    assert np.array_equal(mesh.positions, (given - np.asarray(mesh.origin)).astype(np.float32))
    # Back in the mesh's coordinates, within float32 of the radius, not of 1e7.
    assert np.abs(mesh.float64_positions() - given).max() < 1e-6
    assert np.abs(given.astype(np.float32).astype(np.float64) - given).max() > 0.1
    np.testing.assert_allclose(mesh.bounds, [low, high], atol=1e-6)


def test_the_rule_is_the_centre_against_far_ratio_sizes() -> None:
    unit = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])  # size 1, centre 0.5
    at_limit = unit + (FAR_RATIO - 0.5)  # centre exactly FAR_RATIO sizes out: kept
    assert mesh_origin(at_limit) == ZERO
    beyond = unit + FAR_RATIO
    assert mesh_origin(beyond) == (FAR_RATIO + 0.5,) * 3
    assert mesh_origin(np.array([[np.nan, 0.0, 0.0]])) == ZERO  # validation reports it


def test_the_digest_tells_origins_apart() -> None:
    mesh, _ = _far_sphere()
    same_rows = Mesh(mesh.positions, mesh.normals, mesh.faces, origin=ZERO)
    assert same_rows.key != mesh.key
    assert Mesh(mesh.positions, mesh.normals, mesh.faces, origin=mesh.origin).key == mesh.key


def test_a_given_origin_is_kept_and_checked() -> None:
    ball = sphere(1.0, (16, 8))
    mesh = Mesh(ball.positions, ball.normals, ball.faces, origin=(5.0, 6.0, 7.0))
    assert mesh.origin == (5.0, 6.0, 7.0)
    assert np.array_equal(mesh.positions, ball.positions)
    with pytest.raises(MeshError, match="origin must be 3 finite numbers"):
        Mesh(ball.positions, ball.normals, ball.faces, origin=(0.0, np.inf, 0.0))


def test_derived_meshes_keep_the_origin() -> None:
    mesh, given = _far_sphere()
    textured = with_uvs(Mesh(given, mesh.normals, mesh.faces, "far",
                             uvs=np.zeros((len(given), 2))))
    assert textured.origin == mesh.origin
    far_shape = Mesh(given, mesh.normals, mesh.faces, "far", sphere(1.0, (16, 8)).shape)
    assert with_uvs(far_shape).origin == mesh.origin


def test_the_model_matrix_carries_the_origin() -> None:
    mesh, given = _far_sphere()
    transform = Transform(translate=(1.0, 2.0, 3.0), rotate=(10.0, 20.0, 30.0), scale=(2, 2, 2))
    obj = SceneObject(mesh, transform=transform)
    model = obj.model_matrix()
    world = mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
    expected = given @ transform.matrix()[:3, :3].T + transform.matrix()[:3, 3]
    assert np.abs(world - expected).max() < 1e-5
    near = SceneObject(sphere(1.0, (16, 8)), transform=transform)
    assert np.array_equal(near.model_matrix(), transform.matrix())
    assert placed(transform.matrix(), ZERO) is not None


def _write_obj(path: Path, positions: np.ndarray, faces: np.ndarray) -> None:
    lines = [f"v {x:.17g} {y:.17g} {z:.17g}" for x, y, z in positions]
    path.write_text("\n".join(lines + [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]))


def _read_obj_vertices(path: Path) -> np.ndarray:
    """The file's vertex lines, read here with NumPy (not pyshade's reader)."""
    rows = [line.split()[1:4] for line in path.read_text().splitlines() if line.startswith("v ")]
    return np.array(rows, np.float64)


@pytest.mark.parametrize("distance", [1e6, 1e7])
def test_the_obj_reader_recentres_before_welding_and_normals(tmp_path: Path,
                                                             distance: float) -> None:
    # Vertices a unit apart at 1e7 are distinct in float64 and equal in float32: welding
    # (float32 bits) and crease normals must see them relative to the centre.
    ball = sphere(1.0, (24, 12))
    near_path, far_path = tmp_path / "near.obj", tmp_path / "far.obj"
    _write_obj(near_path, ball.positions.astype(np.float64), ball.faces)
    _write_obj(far_path, ball.positions.astype(np.float64) + distance, ball.faces)
    near, far = load_asset(near_path).parts[0].mesh, load_asset(far_path).parts[0].mesh
    assert near.origin == ZERO and far.origin != ZERO
    assert len(far.positions) == len(near.positions)
    np.testing.assert_allclose(far.normals, near.normals, atol=1e-5)
    # Against the file's own numbers, read independently.
    in_file = _read_obj_vertices(far_path)
    order = np.lexsort(in_file.T)
    read = far.float64_positions()
    assert np.abs(read[np.lexsort(read.T)] - in_file[order]).max() < 1e-6
    assert load_mesh(far_path).origin == far.origin


def test_ascii_stl_is_welded_relative_to_the_centre(tmp_path: Path) -> None:
    ball = sphere(1.0, (24, 12))
    corners = ball.positions.astype(np.float64)[ball.faces] + 1e7
    facets = "".join("facet normal 0 0 0\nouter loop\n" + "".join(
        f"vertex {x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in triangle) + "endloop\nendfacet\n"
        for triangle in corners)
    (tmp_path / "far.stl").write_text(f"solid far\n{facets}endsolid far\n")
    (tmp_path / "near.stl").write_text("solid near\n" + "".join(
        "facet normal 0 0 0\nouter loop\n" + "".join(
            f"vertex {x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in triangle)
        + "endloop\nendfacet\n" for triangle in corners - 1e7) + "endsolid near\n")
    far = load_asset(tmp_path / "far.stl").parts[0].mesh
    near = load_asset(tmp_path / "near.stl").parts[0].mesh
    assert far.triangle_count == near.triangle_count
    assert len(far.positions) == len(near.positions)


def test_info_says_where_a_far_part_is_stored(tmp_path: Path) -> None:
    ball = sphere(1.0, (16, 8))
    _write_obj(tmp_path / "far.obj", ball.positions.astype(np.float64) + 1e7, ball.faces)
    _write_obj(tmp_path / "near.obj", ball.positions.astype(np.float64), ball.faces)
    far = describe(load_asset(tmp_path / "far.obj"))
    assert "  vertices stored relative to [10000000.0, 10000000.0, 10000000.0] (far from the " \
           "origin for its size)" in far
    assert not any("stored relative" in line for line in describe(load_asset(
        tmp_path / "near.obj")))
    assert "bounds [9999999.0, 9999999.0, 9999999.0] .. [10000001.0, 10000001.0, 10000001.0]" \
        in far
