"""The ``pyshade render MODEL`` and ``pyshade info MODEL`` commands."""

from __future__ import annotations

import argparse
import warnings
from typing import TYPE_CHECKING

from . import load_asset
from .asset import AssetWarning
from .compose import asset_scene
from .info import describe

if TYPE_CHECKING:
    from ..model import Scene


def model_scene(args: argparse.Namespace) -> Scene:
    """The scene `pyshade render MODEL` draws (:func:`.compose.asset_scene`), with the
    notes on skipped content printed once each."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)  # printed below, once each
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
