"""A mesh file as ``pyshade render MODEL`` and ``pyshade info MODEL`` read it: the scene
made of it, the notes on what was skipped, and the report of what it holds."""

from __future__ import annotations

import argparse
import warnings
from typing import TYPE_CHECKING

from ..scene.assets import load_asset
from ..scene.assets.asset import Asset, AssetWarning
from ..scene.assets.compose import asset_scene
from ..scene.assets.info import describe
from ..scene.meshes import DEFAULT_CREASE_ANGLE

if TYPE_CHECKING:
    from ..scene.model import Scene


def model_scene(args: argparse.Namespace) -> Scene:
    """The scene `pyshade render MODEL` draws (:func:`.compose.asset_scene`), with the
    notes on skipped content printed once each."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)  # printed below, once each
        asset: Asset
        crease = DEFAULT_CREASE_ANGLE if args.crease_angle is None else args.crease_angle
        if args.scene.suffix.lower() == ".urdf":
            from ..scene.assets.urdf import load_urdf
            from .joints import joint_values

            asset = load_urdf(args.scene, joint_values(getattr(args, "joint", [])),
                              getattr(args, "package_path", []), crease)
        else:
            asset = load_asset(args.scene, crease)
    for note in asset.notes:
        print(f"pyshade: {args.scene}: {note}")
    print(f"pyshade: {args.scene}: {len(asset.parts)} part(s), {asset.triangle_count} "
          "triangles")
    return asset_scene(asset, args.size, args.azimuth, args.elevation, args.shading or "phong")


def info(args: argparse.Namespace) -> int:
    """Print what a model file holds as read (:func:`.assets.info.describe`), or for a
    scene file each object's mesh, triangles and material (:func:`scene_lines`)."""
    from ..scene.files import is_model_file, load_scene

    if not is_model_file(args.model):
        print("\n".join(scene_lines(load_scene(args.model))))
        return 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)  # listed by describe()
        asset = load_asset(args.model, args.crease_angle)
    print("\n".join(describe(asset)))
    return 0


def scene_lines(scene: Scene) -> list[str]:
    """``pyshade info SCENE.toml``: the scene's camera, lights and objects."""
    camera = scene.camera
    lines = [f"{scene.source}: scene, {len(scene.objects)} object(s), "
             f"{sum(o.mesh.triangle_count for o in scene.objects)} triangles, "
             f"{len(scene.lights)} light(s), output encoding {scene.output_encoding}",
             f"camera {camera.name!r}: eye {list(camera.eye)}, target {list(camera.target)}, "
             f"{camera.size[0]}x{camera.size[1]}"]
    for obj in scene.objects:
        m = obj.material
        lines.append(f"object {obj.name!r}: mesh {obj.mesh.name!r}, "
                     f"{obj.mesh.triangle_count} triangles, {obj.shading}, rho_d "
                     f"{list(m.diffuse)}, rho_s {list(m.specular)}, f {m.shininess:g}")
    return lines
