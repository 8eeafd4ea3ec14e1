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

if TYPE_CHECKING:
    from ..scene.model import Scene


def model_scene(args: argparse.Namespace) -> Scene:
    """The scene `pyshade render MODEL` draws (:func:`.compose.asset_scene`), with the
    notes on skipped content printed once each."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)  # printed below, once each
        asset: Asset
        if args.scene.suffix.lower() == ".urdf":
            from ..scene.assets.urdf import load_urdf
            from .joints import joint_values
            asset = load_urdf(args.scene, joint_values(args.joint), args.package_path,
                              args.crease_angle)
        else:
            asset = load_asset(args.scene, args.crease_angle)
    for note in asset.notes:
        print(f"pyshade: {args.scene}: {note}")
    print(f"pyshade: {args.scene}: {len(asset.parts)} part(s), {asset.triangle_count} "
          "triangles")
    return asset_scene(asset, args.size, args.azimuth, args.elevation, args.shading)


def info(args: argparse.Namespace) -> int:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)  # listed by describe()
        asset = load_asset(args.model, args.crease_angle)
    print("\n".join(describe(asset)))
    return 0
