"""``pyshade figure``: the README's figures (shading comparison, twin heat-maps)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from .options import BACKEND_HELP, backend, size

if TYPE_CHECKING:
    from .options import Commands

# The repository's scenes/ folder (beside the pyshade package).
_SCENES = Path(__file__).resolve().parent.parent.parent / "scenes"


def add_parser(commands: Commands) -> None:
    figure = commands.add_parser("figure", help="render the README's figures")
    figure.set_defaults(run=run)
    figure.add_argument("name", choices=("shading-comparison", "twin-heatmaps"))
    figure.add_argument("-o", "--output", type=Path, required=True)
    figure.add_argument("--scene", type=Path, default=None,
                        help="scene to draw (default: scenes/seed_comparison.toml)")
    figure.add_argument("--size", type=size, default=(200, 160), help="size of one tile")
    figure.add_argument("--backend", type=backend, default=None, help=BACKEND_HELP)


def run(args: argparse.Namespace) -> int:
    from ..compare import figures
    from ..render.renderer import get_renderer, save_png
    from ..scene import load_scene

    scene = load_scene(args.scene or _SCENES / "seed_comparison.toml")
    renderer = get_renderer(args.backend)
    make = figures.shading_comparison if args.name == "shading-comparison" \
        else figures.twin_heatmaps
    path = save_png(make(renderer, scene, args.size), args.output)
    print(f"wrote {path}")
    return 0
