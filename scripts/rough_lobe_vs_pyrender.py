"""How the Blinn exponent a rough glTF material maps to compares with pyrender's GGX.

    .venv/bin/pip install -e '.[peers]'      # pyrender (optional extra)
    .venv/bin/python scripts/rough_lobe_vs_pyrender.py [--size 128] [--markdown F]

A rough metal sphere (base (0.9, 0.6, 0.3), metallic 1, roughness 1 and 0.95) is written
as a GLB, read back by pyshade's glTF reader and drawn with the exponent f = max(eq. 33,
floor) for several floors (0 is Walter's eq. 33 as it stands: f = 0 at roughness 1), and
drawn by pyrender from the same camera under one directional light with no ambient.
Both images are turned into linear luminance (pyrender writes colour^(1/2.2)); pyshade's
is scaled by the least-squares factor onto pyrender's (the two models' light units
differ), and the script prints, per floor, the relative RMS difference over the pixels
both cover, and the spread (std / mean) of each image's lit pixels: a spread near 0 is
the constant specular wash, pyrender's spread is what a viewer shows.

pyrender runs in a child process (its EGL platform code and another EGL context in the
same process interfere; benchmarks/peers.py has the same note).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np

BASE = (0.9, 0.6, 0.3)
ROUGHNESSES = (1.0, 0.95)
FLOORS = (0.0, 0.5, 1.0, 2.0, 4.0)
EYE = (0.0, 0.0, 3.0)
FOV_Y = 45.0
TOWARD_LIGHT = np.array([1.0, 1.0, 1.0]) / np.sqrt(3.0)
LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


def write_sphere(path: Path, roughness: float) -> None:
    """A UV-free icosphere with NORMALs and a metallic-roughness material, as a GLB."""
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=4, radius=1.0)
    material = trimesh.visual.material.PBRMaterial(
        baseColorFactor=[*BASE, 1.0], metallicFactor=1.0, roughnessFactor=roughness)
    sphere.visual = trimesh.visual.TextureVisuals(material=material)
    path.write_bytes(trimesh.Scene([sphere]).export(file_type="glb"))


def pyrender_image(path: Path, size: int) -> np.ndarray:
    """pyrender's RGB of the GLB (uint8, gamma 1/2.2 as its shader writes it)."""
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    import pyrender
    import trimesh

    loaded = trimesh.load(path)
    scene = pyrender.Scene.from_trimesh_scene(loaded, ambient_light=[0.0, 0.0, 0.0],
                                              bg_color=[0.0, 0.0, 0.0, 0.0])
    scene.add(pyrender.PerspectiveCamera(yfov=np.radians(FOV_Y), aspectRatio=1.0),
              pose=_pose(np.array(EYE), -np.array(EYE)))
    # A directional light shines along its node's -z: from the light toward the origin.
    scene.add(pyrender.DirectionalLight(color=[1.0, 1.0, 1.0], intensity=2.0),
              pose=_pose(TOWARD_LIGHT * 5.0, -TOWARD_LIGHT))
    renderer = pyrender.OffscreenRenderer(size, size)
    color, _ = renderer.render(scene)
    renderer.delete()
    return np.asarray(color)


def _pose(position: np.ndarray, forward: np.ndarray) -> np.ndarray:
    """A node matrix at ``position`` whose -z looks along ``forward``."""
    z = -forward / np.linalg.norm(forward)
    up = np.array([0.0, 1.0, 0.0]) if abs(z[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = x, y, z, position
    return pose


def pyshade_luminance(path: Path, size: int, floor: float) -> tuple[np.ndarray, np.ndarray]:
    """(linear luminance, coverage) of pyshade's drawing of the GLB, its exponent
    max(eq. 33, floor) (the reader's own floor undone: eq. 33 computed here)."""
    from pyshade.render import Renderer
    from pyshade.scene import Camera, Light, Scene, SceneObject
    from pyshade.scene.assets import AssetWarning, load_asset

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        asset = load_asset(path)
    roughness = float(asset.materials[next(iter(asset.materials))]["roughnessFactor"])  # type: ignore[arg-type]
    alpha = roughness ** 2
    shininess = max(2.0 / alpha ** 2 - 2.0, floor)
    part = asset.parts[0]
    scene = Scene(camera=Camera(eye=EYE, target=(0.0, 0.0, 0.0), fov_y=FOV_Y,
                                size=(size, size)),
                  lights=(Light(type="directional", direction=tuple(TOWARD_LIGHT),  # type: ignore[arg-type]
                                ambient=(0.0, 0.0, 0.0)),),
                  global_ambient=(0.0, 0.0, 0.0),
                  objects=(SceneObject(part.mesh, replace(part.material, shininess=shininess)),))
    color = Renderer().render(scene, dtype="float32").color.astype(np.float64)
    return color[..., :3] @ LUMINANCE, color[..., 3] > 0


def compare(size: int) -> list[tuple[float, float, float, float, float]]:
    """(roughness, floor, relative RMS, pyshade spread, pyrender spread) per case."""
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for roughness in ROUGHNESSES:
            path = Path(folder) / f"sphere_{roughness}.glb"
            write_sphere(path, roughness)
            out = Path(folder) / f"pyrender_{roughness}.npy"
            subprocess.run([sys.executable, __file__, "--pyrender", str(path), str(out),
                            "--size", str(size)], check=True)
            theirs = (np.load(out)[..., :3].astype(np.float64) / 255.0) ** 2.2 @ LUMINANCE
            for floor in FLOORS:
                ours, covered = pyshade_luminance(path, size, floor)
                both = covered & (theirs > 0)
                lit = both & (ours > 0) & (theirs > 1e-4)
                a, b = ours[both], theirs[both]
                scale = float(a @ b / (a @ a))
                rms = float(np.sqrt(np.mean((scale * a - b) ** 2)) / b.mean())
                rows.append((roughness, floor, rms, float(ours[lit].std() / ours[lit].mean()),
                             float(theirs[lit].std() / theirs[lit].mean())))
    return rows


def markdown(rows: list[tuple[float, float, float, float, float]]) -> str:
    lines = ["| roughness | floor | eq. 33 f | f drawn | relative RMS to pyrender | "
             "pyshade spread | pyrender spread |", "|---|---|---|---|---|---|---|"]
    for roughness, floor, rms, ours, theirs in rows:
        f33 = 2.0 / roughness ** 4 - 2.0
        lines.append(f"| {roughness:g} | {floor:g} | {f33:.3f} | {max(f33, floor):.3f} | "
                     f"{rms:.3f} | {ours:.3f} | {theirs:.3f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--markdown", type=Path)
    parser.add_argument("--pyrender", nargs=2, type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.pyrender:  # the child process
        np.save(args.pyrender[1], pyrender_image(args.pyrender[0], args.size))
        return
    table = markdown(compare(args.size))
    print(table)
    if args.markdown:
        args.markdown.write_text(table + "\n")


if __name__ == "__main__":
    main()
