"""``pyshade turntable``: a camera orbit about the scene, rendered to numbered PNGs."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import PyshadeError
from .options import BACKEND_HELP, ENCODING_HELP, backend, size, with_encoding

if TYPE_CHECKING:
    from .options import Commands


def add_parser(commands: Commands) -> None:
    spin = commands.add_parser("turntable", help="render a camera orbit to numbered PNGs")
    spin.set_defaults(run=run)
    spin.add_argument("scene", type=Path)
    spin.add_argument("-o", "--output", type=Path, required=True, help="folder for the PNGs")
    spin.add_argument("--frames", type=int, default=120)
    spin.add_argument("--turns", type=float, default=1.0)
    spin.add_argument("--size", type=size, default=None)
    spin.add_argument("--backend", type=backend, default=None, help=BACKEND_HELP)
    spin.add_argument("--encoding", choices=("linear", "srgb"), default=None,
                      help=ENCODING_HELP)


def run(args: argparse.Namespace) -> int:
    from ..batch.frames import render_batch, turntable
    from ..render.renderer import get_renderer
    from ..scene import load_scene

    if args.frames < 1:
        raise PyshadeError(f"--frames must be at least 1, got {args.frames}")
    scene = with_encoding(load_scene(args.scene), args.encoding)
    if args.size:
        scene = scene.with_size(args.size)
    result = render_batch(get_renderer(args.backend), turntable(scene, args.frames, args.turns),
                          args.output, total=args.frames)
    print(f"wrote {result.frames} PNGs to {args.output}: {result.summary()}")
    return 0
