"""``pyshade info``: what pyshade reads from a mesh file, or a scene file's objects
(pyshade.cli.model_file.info)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .options import Commands


def add_parser(commands: Commands) -> None:
    info = commands.add_parser("info", help="print what pyshade reads from a mesh file (what "
                                  "was read, skipped and repaired), or a scene file's "
                                  "objects")
    info.set_defaults(run=run)
    info.add_argument("model", type=Path)
    info.add_argument("--crease-angle", type=float, default=30.0)


def run(args: argparse.Namespace) -> int:
    from .model_file import info

    return info(args)
