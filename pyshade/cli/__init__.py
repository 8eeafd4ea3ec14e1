"""The ``pyshade`` command line: render, compare, bench, batch, turntable, figure,
devices, view, export-web."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence

from ..errors import PyshadeError
from . import batch, bench, compare, devices, export_web, figure, info, render, turntable, view

__all__ = ["main"]

# In the order `pyshade --help` lists them; each module adds its parser and its command.
_COMMANDS = (render, compare, bench, batch, devices, turntable, view, export_web, info,
             figure)


def _parser() -> argparse.ArgumentParser:
    from .. import __version__

    parser = argparse.ArgumentParser(prog="pyshade", description=__doc__)
    parser.add_argument("--version", action="version", version=f"pyshade {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    for command in _COMMANDS:
        command.add_parser(commands)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run one ``pyshade`` command: its exit status; bad input is one ``pyshade: error:``
    line on stderr and status 2."""
    args = _parser().parse_args(argv)
    run: Callable[[argparse.Namespace], int] = args.run
    try:
        return run(args)
    except PyshadeError as exc:
        print(f"pyshade: error: {exc}", file=sys.stderr)
        return 2

