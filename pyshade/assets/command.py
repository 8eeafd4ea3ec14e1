"""The ``pyshade render MODEL`` and ``pyshade info MODEL`` commands."""

from __future__ import annotations

import argparse
import time
import warnings
from typing import Any

from . import load_asset
from .compose import asset_scene
from .info import describe
from .model import AssetWarning


def render_model(args: argparse.Namespace) -> int:
    """Render a mesh file framed and lit (unless it brings its own camera and lights)."""
    from ..render import get_renderer, save_png

    started = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)  # printed below, once each
        asset = load_asset(args.scene, args.crease_angle)
    for note in asset.notes:
        print(f"pyshade: {args.scene}: {note}")
    scene = asset_scene(asset, args.size, args.azimuth, args.elevation, args.shading)
    image: Any
    if args.reference:
        from ..reference.image import render_reference
        image = render_reference(scene).color
        how = "NumPy reference"
    else:
        renderer = get_renderer(args.backend)
        image = renderer.render(scene, dtype=args.dtype, samples=args.samples).color
        how = renderer.backend
    path = save_png(image, args.output)
    height, width = image.shape[:2]
    print(f"wrote {path} ({width}x{height}, {asset.triangle_count} triangles, {how}, "
          f"{time.perf_counter() - started:.2f} s)")
    return 0


def info(args: argparse.Namespace) -> int:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)  # listed by describe()
        asset = load_asset(args.model, args.crease_angle)
    print("\n".join(describe(asset)))
    return 0
