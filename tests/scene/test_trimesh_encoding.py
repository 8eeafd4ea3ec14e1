"""The trimesh route writes what the file routes write: a model's colours are
sRGB-authored, so `pyshade.render(trimesh.load(FILE))` and `scene_from_trimesh` give
sRGB-encoded 8-bit images unless the caller asks for linear, as `pyshade render MODEL`
and `pyshade.render("MODEL")` do. The encoding is checked against IEC 61966-2-1 written
out here, on the float image of the same scene."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

import pyshade
from pyshade.render import Renderer
from pyshade.scene import load_scene
from pyshade.scene.from_trimesh import scene_from_trimesh


def _srgb(linear: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1: 12.92 x below 0.0031308, else 1.055 x^(1/2.4) - 0.055."""
    x = np.clip(linear, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)


def _model(tmp_path: Path) -> Path:
    box = trimesh.creation.box()
    box.visual = trimesh.visual.TextureVisuals(material=trimesh.visual.material.PBRMaterial(
        baseColorFactor=[0.6, 0.3, 0.1, 1.0], metallicFactor=0.0, roughnessFactor=0.6))
    path = tmp_path / "box.glb"
    path.write_bytes(trimesh.Scene([box]).export(file_type="glb"))
    return path


def test_the_trimesh_route_is_srgb_unless_asked(renderer: Renderer, tmp_path: Path) -> None:
    path = _model(tmp_path)
    loaded = trimesh.load(path)
    scene = scene_from_trimesh(loaded, size=(32, 32))
    assert scene.output_encoding == "srgb"
    assert load_scene(path).output_encoding == "srgb"  # the file route's rule
    linear = renderer.render(scene, dtype="float32").color
    covered = linear[..., 3] > 0
    assert covered.mean() > 0.1
    image = pyshade.render(loaded, size=(32, 32), backend=renderer.backend)
    expected = np.round(_srgb(linear[..., :3].astype(np.float64)) * 255)
    assert np.abs(image[covered][:, :3].astype(int) - expected[covered]).max() <= 1
    # Asked otherwise: linear, through render's encoding or the scene's own field.
    asked = pyshade.render(loaded, size=(32, 32), backend=renderer.backend, encoding="linear")
    own = renderer.render(scene_from_trimesh(loaded, size=(32, 32),
                                             output_encoding="linear")).color
    by_hand = np.round(np.clip(linear[..., :3], 0.0, 1.0) * 255)
    for linear_image in (asked, own):
        assert np.abs(linear_image[covered][:, :3].astype(int) - by_hand[covered]).max() <= 1
    assert np.abs(image[covered][:, :3].astype(int)
                  - asked[covered][:, :3].astype(int)).max() > 30
