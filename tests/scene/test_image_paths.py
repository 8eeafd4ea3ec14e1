"""A texture a mesh file names at a path that does not exist, with the image beside the
file (exporters write the author's folders: pybullet_data's duck.dae names
images/duckCM.png, shipped as duckCM.png beside it): drawn from beside the file, with a
warning, as trimesh finds it; the texel checked against the IEC 61966-2-1 decoding done
here by hand."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
from PIL import Image

from pyshade.render import Renderer
from pyshade.scene.assets import load_asset
from pyshade.scene.assets.compose import asset_scene
from pyshade.scene.assets.image_paths import find_image

TEXEL = (200, 100, 50)
QUAD = """mtllib quad.mtl
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl painted
f 1/1 2/2 3/3 4/4
"""


def _decode(byte: int) -> float:
    c = byte / 255
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def test_an_image_named_in_a_missing_folder_is_found_beside_the_file(
        tmp_path: Path, renderer: Renderer) -> None:
    Image.new("RGB", (2, 2), TEXEL).save(tmp_path / "tex.png")
    (tmp_path / "quad.obj").write_text(QUAD)
    (tmp_path / "quad.mtl").write_text("newmtl painted\nKd 0.5 0.5 0.5\n"
                                       "map_Kd C:\\work\\images\\tex.png\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        asset = load_asset(tmp_path / "quad.obj")
    assert any("'tex.png' beside the file drawn instead" in str(w.message) for w in caught)
    texture = asset.parts[0].material.texture
    assert texture is not None and Path(texture.image) == tmp_path / "tex.png"
    frame = renderer.render(asset_scene(asset, (32, 32)), outputs=("albedo", "mask"))
    covered = frame.outputs["mask"] > 0
    assert covered.sum() > 100
    expected = [0.5 * _decode(b) for b in TEXEL]  # rho_d x the decoded texel
    np.testing.assert_allclose(frame.outputs["albedo"][covered], np.broadcast_to(
        expected, (int(covered.sum()), 3)), atol=2e-3)


def test_the_written_path_wins_and_nothing_found_is_none(tmp_path: Path) -> None:
    (tmp_path / "images").mkdir()
    Image.new("RGB", (1, 1)).save(tmp_path / "images" / "a.png")
    Image.new("RGB", (1, 1)).save(tmp_path / "a.png")
    assert find_image("images/a.png", tmp_path) == (tmp_path / "images" / "a.png", "")
    assert find_image("images\\a.png", tmp_path) == (tmp_path / "images" / "a.png", "")
    found, note = find_image("textures/a.png", tmp_path)
    assert found == tmp_path / "a.png" and "'a.png' beside the file" in note
    assert find_image("textures/b.png", tmp_path) == (None, "")
