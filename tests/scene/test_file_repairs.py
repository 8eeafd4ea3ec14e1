"""Repairs, not refusals, for files: NaN, infinite or zero normals recomputed from the
faces, faces of no area dropped, MTL ``Tr 1`` without ``d`` read as the writers mean; each
listed by ``pyshade info`` and warned about. A Mesh built in code stays strict."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import trimesh

from pyshade.cli import main
from pyshade.errors import MeshError
from pyshade.render import Renderer
from pyshade.scene import load_scene
from pyshade.scene.assets import AssetWarning, load_asset
from pyshade.scene.meshes import Mesh

QUAD = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"


def _read(path: Path) -> tuple[object, list[str]]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        asset = load_asset(path)
    return asset, [str(w.message) for w in caught if issubclass(w.category, AssetWarning)]


def _sphere_obj(path: Path, broken: dict[int, str]) -> trimesh.Trimesh:
    """An icosphere OBJ with its exact normals (p / |p|), the rows in ``broken`` replaced."""
    sphere = trimesh.creation.icosphere(subdivisions=3)
    normals = sphere.vertices / np.linalg.norm(sphere.vertices, axis=1, keepdims=True)
    lines = [f"v {x:.17g} {y:.17g} {z:.17g}" for x, y, z in sphere.vertices]
    lines += [broken.get(i, f"vn {x:.17g} {y:.17g} {z:.17g}")
              for i, (x, y, z) in enumerate(normals)]
    lines += [f"f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}"
              for a, b, c in sphere.faces]
    path.write_text("\n".join(lines) + "\n")
    return sphere


@pytest.mark.parametrize("bad", ["vn nan nan nan", "vn inf 0 0", "vn 0 0 0"])
def test_a_bad_obj_normal_is_recomputed_from_the_faces(tmp_path: Path, bad: str) -> None:
    (tmp_path / "q.obj").write_text(QUAD + f"vn 0 0 1\n{bad}\nf 1//1 2//1 3//2\nf 1//1 3//2 4//1\n")
    asset, messages = _read(tmp_path / "q.obj")
    normals = asset.parts[0].mesh.normals  # type: ignore[attr-defined]
    # The faces lie in z = 0 and face +z (counter-clockwise): the only normal they give.
    np.testing.assert_allclose(normals, np.tile([0, 0, 1], (len(normals), 1)), atol=1e-7)
    assert any("1 normal(s) NaN, infinite or zero: recomputed" in m for m in messages)
    assert any("recomputed" in note for note in asset.notes)  # type: ignore[attr-defined]


def test_zero_normals_on_a_sphere_come_back_as_the_sphere_s(tmp_path: Path,
                                                            renderer: Renderer) -> None:
    broken = {i: "vn 0 0 0" for i in range(0, 640, 9)}  # 72 of 642 normals zero
    _sphere_obj(tmp_path / "bad.obj", broken)
    _sphere_obj(tmp_path / "good.obj", {})
    asset, _ = _read(tmp_path / "bad.obj")
    mesh = asset.parts[0].mesh  # type: ignore[attr-defined]
    exact = mesh.positions / np.linalg.norm(mesh.positions, axis=1, keepdims=True)
    # Area x angle weighted face normals of a 642-vertex icosphere: within 1 degree.
    assert (np.einsum("ij,ij->i", mesh.normals, exact) > np.cos(np.radians(1))).all()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        bad = renderer.render(load_scene(tmp_path / "bad.obj"), size=(64, 64)).color
    good = renderer.render(load_scene(tmp_path / "good.obj"), size=(64, 64)).color
    off = np.abs(bad.astype(int) - good.astype(int))[..., :3].max(axis=-1) > 3
    assert off.mean() < 0.002  # no dark spots (the file's zero normals drew 3.4 % off)


def test_nan_normals_in_a_ply_are_recomputed(tmp_path: Path) -> None:
    header = ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
              "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n")
    (tmp_path / "t.ply").write_text(header + "0 0 0 0 0 1\n1 0 0 nan nan nan\n0 1 0 0 0 1\n"
                                    "3 0 1 2\n")
    asset, messages = _read(tmp_path / "t.ply")
    np.testing.assert_allclose(asset.parts[0].mesh.normals[1], [0, 0, 1])  # type: ignore[attr-defined]
    assert "recomputed" in asset.parts[0].normals  # type: ignore[attr-defined]
    assert any("1 of 3 normal(s)" in m for m in messages)


def test_degenerate_faces_are_dropped_and_listed(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    # Two real triangles, one with a repeated corner, one of three collinear points.
    (tmp_path / "d.obj").write_text(QUAD + "v 2 0 0\nf 1 2 3\nf 1 3 4\nf 1 1 2\nf 1 2 5\n")
    asset, messages = _read(tmp_path / "d.obj")
    assert asset.triangle_count == 2  # type: ignore[attr-defined]
    assert any("2 degenerate face(s)" in m for m in messages)
    assert main(["info", str(tmp_path / "d.obj")]) == 0
    assert "2 degenerate face(s) (repeated corners or no area) dropped" in capsys.readouterr().out
    (tmp_path / "all.obj").write_text(QUAD + "f 1 1 2\n")
    with pytest.raises(MeshError, match="every face is degenerate"):
        _read(tmp_path / "all.obj")


@pytest.mark.parametrize(("statements", "opacity", "warned"), [
    ("Tr 1.000000", 1.0, True),     # Meshlab's opaque
    ("Tr 0.25", 0.75, False),       # the format's transparency
    ("Tr 0", 1.0, False),
    ("d 0.5\nTr 1", 0.5, False),    # d wins
])
def test_mtl_tr_as_the_writers_mean(tmp_path: Path, statements: str, opacity: float,
                                    warned: bool) -> None:
    (tmp_path / "m.mtl").write_text(f"newmtl m\nKd 0.8 0.2 0.2\n{statements}\n")
    (tmp_path / "m.obj").write_text("mtllib m.mtl\n" + QUAD + "usemtl m\nf 1 2 3 4\n")
    asset, messages = _read(tmp_path / "m.obj")
    assert asset.parts[0].material.opacity == opacity  # type: ignore[attr-defined]
    assert any("Meshlab" in m for m in messages) == warned


def test_a_meshlab_obj_renders_its_model(tmp_path: Path, renderer: Renderer) -> None:
    (tmp_path / "m.mtl").write_text("newmtl m\nKa 0.2 0.2 0.2\nKd 0.8 0.8 0.8\nTr 1.000000\n"
                                    "illum 2\nNs 8\n")
    (tmp_path / "m.obj").write_text("mtllib m.mtl\n" + QUAD + "usemtl m\nf 1 2 3 4\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        image = renderer.render(load_scene(tmp_path / "m.obj"), size=(32, 32),
                                ).color
    assert (image[..., 3] > 0).mean() > 0.2 and image[..., :3].max() > 100


def test_a_mesh_built_in_code_stays_strict() -> None:
    with pytest.raises(MeshError, match="NaN or infinite"):
        Mesh(np.eye(3), np.full((3, 3), np.nan), np.array([[0, 1, 2]]))
