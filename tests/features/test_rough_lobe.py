"""Rough glTF surfaces keep a highlight that falls off: roughness 1 gives Walter's eq. 33
exponent f = 0, (N.H)^0 = 1 over the whole lit side; the mapping floors f at 1. Checked on
the numbers (f for roughnesses either side of where eq. 33 crosses 1) and on a rendered
rough metal sphere, whose lit pixels must vary (scripts/rough_lobe_vs_pyrender.py measures
the spread against pyrender's: 0.29 here, 0.43 in pyrender, 0 without the floor)."""

from __future__ import annotations

import warnings
from pathlib import Path

import pytest
import trimesh

from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Scene, SceneObject
from pyshade.scene.assets import AssetWarning, load_asset
from pyshade.scene.assets.file_materials import pbr_to_classic


@pytest.mark.parametrize(("roughness", "shininess"), [
    (1.0, 1.0), (0.95, 1.0),                    # eq. 33: 0 and 0.455, floored
    (0.9, 2 / 0.9 ** 4 - 2), (0.5, 30.0),      # eq. 33 above 1: as it stands
])
def test_the_exponent_is_walters_eq_33_floored_at_1(roughness: float,
                                                    shininess: float) -> None:
    _, _, f, _ = pbr_to_classic((0.9, 0.6, 0.3), 1.0, roughness)
    assert f == pytest.approx(shininess)


def test_a_rough_metal_sphere_is_not_a_flat_disc(renderer: Renderer, tmp_path: Path) -> None:
    sphere = trimesh.creation.icosphere(subdivisions=3)
    sphere.visual = trimesh.visual.TextureVisuals(material=trimesh.visual.material.PBRMaterial(
        baseColorFactor=[0.9, 0.6, 0.3, 1.0], metallicFactor=1.0, roughnessFactor=1.0))
    path = tmp_path / "rough.glb"
    path.write_bytes(trimesh.Scene([sphere]).export(file_type="glb"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        part = load_asset(path).parts[0]
    assert part.material.shininess == 1.0 and part.material.diffuse == (0.0, 0.0, 0.0)
    scene = Scene(camera=Camera(eye=(0.0, 0.0, 3.0), size=(32, 32)),
                  lights=(Light(type="directional", direction=(1.0, 1.0, 1.0),
                                ambient=(0.0, 0.0, 0.0)),),
                  global_ambient=(0.0, 0.0, 0.0),
                  objects=(SceneObject(part.mesh, part.material),))
    color = renderer.render(scene, dtype="float32").color
    lit = color[..., :3].sum(axis=-1)
    lit = lit[lit > 0]
    assert lit.size > 100
    # f = 1: rho_s (N.H) ranges over the lit side; f = 0 would make every lit pixel equal.
    assert lit.std() / lit.mean() > 0.2
    assert lit.max() == pytest.approx(0.9 + 0.6 + 0.3, abs=0.02)  # N.H = 1 somewhere
