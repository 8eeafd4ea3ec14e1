"""A part its file gives no material: with vertex colours it is drawn white diffuse, so
the colours show as authored (rho_d x c = c), as trimesh, pyrender, MeshLab and Blender
show them; without colours it is pyshade's grey. Each reader, on a file written here."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from pathlib import Path

import pytest

from pyshade.scene.assets import load_asset

PLY = """ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
{colour_properties}element face 1
property list uchar int vertex_indices
end_header
0 0 0{c0}
1 0 0{c1}
0 1 0{c2}
3 0 1 2
"""


def _ply(tmp_path: Path, coloured: bool) -> Path:
    properties = "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    path = tmp_path / f"tri{int(coloured)}.ply"
    path.write_text(PLY.format(colour_properties=properties if coloured else "",
                               c0=" 255 0 0" if coloured else "",
                               c1=" 0 255 0" if coloured else "",
                               c2=" 0 0 255" if coloured else ""))
    return path


def _off(tmp_path: Path, coloured: bool) -> Path:
    path = tmp_path / f"tri{int(coloured)}.off"
    rows = ["0 0 0", "1 0 0", "0 1 0"]
    if coloured:
        rows = [row + colour for row, colour in zip(rows, (" 1 0 0 1", " 0 1 0 1",
                                                           " 0 0 1 1"), strict=True)]
    path.write_text(("COFF" if coloured else "OFF") + "\n3 1 0\n" + "\n".join(rows)
                    + "\n3 0 1 2\n")
    return path


def _obj(tmp_path: Path, coloured: bool) -> Path:
    path = tmp_path / f"tri{int(coloured)}.obj"
    colours = [" 1 0 0", " 0 1 0", " 0 0 1"] if coloured else ["", "", ""]
    path.write_text("".join(f"v {p}{c}\n" for p, c in zip(("0 0 0", "1 0 0", "0 1 0"),
                                                          colours, strict=True)) + "f 1 2 3\n")
    return path


@pytest.mark.parametrize("write", [_ply, _off, _obj], ids=["ply", "off", "obj"])
def test_coloured_parts_without_a_material_are_white_diffuse(
        tmp_path: Path, write: Callable[[Path, bool], Path]) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        coloured = load_asset(write(tmp_path, True)).parts[0]
        plain = load_asset(write(tmp_path, False)).parts[0]
    assert coloured.mesh.colors is not None
    assert coloured.material.diffuse == (1.0, 1.0, 1.0)
    assert plain.mesh.colors is None and plain.material.diffuse == (0.8, 0.8, 0.8)
    # Only rho_d changes: the highlight and the rest stay pyshade's default.
    assert coloured.material.specular == plain.material.specular
    assert coloured.material.shininess == plain.material.shininess
