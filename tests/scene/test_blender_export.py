"""A Blender-style export whose MTL says Ks 0.0039, Ns -1.96 (a near-black material, Kd
0.003) stays dark on both routes that take a file: `pyshade render MODEL` and
`pyshade.render(trimesh.load(FILE))`. The issue saw 3.8 % (CLI) and 11 % (trimesh) of its
pixels saturate to white; here no pixel passes the brightest value the route's own
material can reach under its own lights, a bound computed by hand from the lighting
equation (every lambert, highlight and attenuation at most 1, directional lights)."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

import pyshade
from pyshade.cli import main
from pyshade.render import Renderer
from pyshade.scene import Scene, load_scene
from pyshade.scene.assets import AssetWarning
from pyshade.scene.from_trimesh import scene_from_trimesh

# As Blender's exporter writes a block, with the values of the file the issue names; one
# variant with Blender's Ka 1 (its default ambient), one without Ka (rho_a = rho_d).
BLENDER_MTL = ("newmtl dark\nNs -1.960000\n{ka}Kd 0.003000 0.003000 0.003000\n"
               "Ks 0.003906 0.003906 0.003906\nKe 0.000000 0.000000 0.000000\n"
               "Ni 1.450000\nd 1.000000\nillum 2\n")


def _blender_obj(folder: Path, ka: str) -> Path:
    sphere = trimesh.creation.icosphere(subdivisions=2)
    lines = ["# Blender OBJ File", "mtllib dark.mtl", "o Sphere"]
    lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in sphere.vertices]
    lines += [f"vn {x:.6f} {y:.6f} {z:.6f}" for x, y, z in sphere.vertex_normals]
    lines += ["usemtl dark", "s 1"]
    lines += [f"f {a}//{a} {b}//{b} {c}//{c}" for a, b, c in sphere.faces + 1]
    (folder / "dark.mtl").write_text(BLENDER_MTL.format(ka=ka))
    path = folder / "dark.obj"
    path.write_text("\n".join(lines) + "\n")
    return path


def _brightest(scene: Scene) -> np.ndarray:
    """The largest sRGB-encoded 8-bit value the scene's one material can reach: I <=
    global ambient rho_a + sum_j (La_j rho_a + Ld_j rho_d + Ls_j rho_s) + emission."""
    (obj,) = scene.objects
    m = obj.material
    assert all(light.type == "directional" for light in scene.directed_lights())
    rho_a, rho_d, rho_s = (np.array(v, np.float64) for v in (m.rho_a, m.diffuse, m.specular))
    total = scene.total_global_ambient() * rho_a + np.array(m.emission)
    for light in scene.directed_lights():
        total = total + (np.array(light.ambient) * rho_a + np.array(light.diffuse) * rho_d
                         + np.array(light.specular) * rho_s)
    x = np.clip(total, 0.0, 1.0)
    encoded = np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)
    return np.round(encoded * 255)


def _check(image: np.ndarray, scene: Scene) -> None:
    covered = image[..., 3] > 0
    assert covered.mean() > 0.05
    rgb = image[covered][:, :3].astype(int)
    assert not (rgb >= 250).all(axis=-1).any(), "pixels saturate to white"
    assert (rgb <= _brightest(scene) + 1).all()


@pytest.mark.parametrize("ka", ["Ka 1.000000 1.000000 1.000000\n", ""])
def test_the_command_keeps_a_blender_export_dark(renderer: Renderer, tmp_path: Path,
                                                 ka: str) -> None:
    path = _blender_obj(tmp_path, ka)
    out = tmp_path / "dark.png"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        assert main(["render", str(path), "-o", str(out), "--size", "64x64",
                     "--backend", renderer.backend]) == 0
        scene = load_scene(path)
    assert scene.objects[0].material.shininess == 0.0  # Ns -1.96 clamped to 0
    _check(np.asarray(Image.open(out)), scene)


@pytest.mark.parametrize("ka", ["Ka 1.000000 1.000000 1.000000\n", ""])
def test_the_trimesh_route_keeps_a_blender_export_dark(renderer: Renderer, tmp_path: Path,
                                                       ka: str) -> None:
    loaded = trimesh.load(_blender_obj(tmp_path, ka))
    image = pyshade.render(loaded, size=(64, 64), backend=renderer.backend)
    _check(image, scene_from_trimesh(loaded))
