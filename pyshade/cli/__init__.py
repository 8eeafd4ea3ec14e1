"""The ``pyshade`` command line: render, compare, bench, batch, turntable, figure,
devices, view, export-web."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from ..errors import PyshadeError
from . import (
    batch,
    bench,
    compare,
    devices,
    export_web,
    figure,
    info,
    render,
    turntable,
    view,
)
from .parser import Parser, parse

if TYPE_CHECKING:
    from .options import Commands

__all__ = ["main"]

# In the order `pyshade --help` lists them; each module adds its parser and its command.
_COMMANDS = (render, compare, bench, batch, devices, turntable, view, export_web, info,
             figure)


def _parser() -> tuple[Parser, Commands]:
    from .. import __version__

    parser = Parser(prog="pyshade", description=__doc__)
    parser.add_argument("--version", action="version", version=f"pyshade {__version__}")
    # Made of the Parser class too (add_subparsers' default: the parent's class).
    commands: Commands = parser.add_subparsers(  # type: ignore[assignment]
        dest="command", required=True)
    for command in _COMMANDS:
        command.add_parser(commands)
    return parser, commands


def main(argv: Sequence[str] | None = None) -> int:
    """Run one ``pyshade`` command: its exit status; bad input is one ``pyshade: error:``
    line on stderr and status 2 (a usage mistake: one ``pyshade COMMAND: error:`` line,
    with a did-you-mean, and SystemExit(2) as argparse raises)."""
    args = parse(*_parser(), argv)
    run: Callable[[argparse.Namespace], int] = args.run
    try:
        return run(args)
    except PyshadeError as exc:
        print(f"pyshade: error: {exc}", file=sys.stderr)
        return 2

