"""``pyshade view``: a scene or mesh file in a window (glfw), optionally reloaded as its
files change."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import PyshadeError
from .options import size

if TYPE_CHECKING:
    from .options import Commands


def add_parser(commands: Commands) -> None:
    view = commands.add_parser("view", help="open a scene or mesh file in a window (glfw)")
    view.set_defaults(run=run)
    view.add_argument("scene", type=Path, help="a scene file (.toml) or a mesh file (.obj "
                      ".glb .gltf .ply .stl .off)")
    view.add_argument("--size", type=size, help="window size WIDTHxHEIGHT (default: the "
                      "scene camera's size, scaled up below 512 pixels)")
    view.add_argument("--samples", type=int, default=0, help="MSAA samples (0, 2, 4, 8)")
    view.add_argument("--watch", action="store_true", help="reload the scene file and the "
                      "GLSL files when they change")
    view.add_argument("--shaders", type=Path, help="compile from this GLSL folder (a copy of "
                      "pyshade's shaders/) instead of pyshade's own")
    view.add_argument("--screenshot", type=Path, metavar="FILE", help="draw one frame in the "
                      "window, write it to FILE and exit")


def run(args: argparse.Namespace) -> int:
    try:
        from ..viewer.window import Viewer
    except ImportError as exc:  # glfw is an optional dependency
        raise PyshadeError(f"pyshade view needs glfw ({exc}); install it with "
                           "`pip install 'pyshade[viewer]'`") from None
    viewer = Viewer(args.scene, size=args.size, samples=args.samples, watch=args.watch,
                    shader_root=args.shaders)
    try:
        viewer.run(args.screenshot)
    finally:
        viewer.close()
    return 0
