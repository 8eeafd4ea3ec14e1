"""The ``pyshade`` command line: ``pyshade render SCENE.toml -o out.png``."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from .errors import PyshadeError


def _size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT, e.g. 256x256") from None
    if width <= 0 or height <= 0:
        raise argparse.ArgumentTypeError(f"{text!r}: width and height must be positive")
    return width, height


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="pyshade", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    render = commands.add_parser("render", help="render a TOML scene to a PNG")
    render.add_argument("scene", type=Path, help="the scene file (TOML)")
    render.add_argument("-o", "--output", type=Path, required=True, help="the PNG to write")
    render.add_argument("--size", type=_size, help="image size WIDTHxHEIGHT (default: the "
                        "scene camera's size)")
    render.add_argument("--backend", choices=("auto", "egl", "osmesa"), default=None,
                        help="headless GL backend (default: PYSHADE_BACKEND, else auto: EGL "
                        "then OSMesa)")
    return parser


def _render(args: argparse.Namespace) -> int:
    from .render import get_renderer, save_png
    from .scene import load_scene

    started = time.perf_counter()
    scene = load_scene(args.scene)
    renderer = get_renderer(args.backend)
    frame = renderer.render(scene, size=args.size)
    path = save_png(frame.color, args.output)
    height, width = frame.color.shape[:2]
    elapsed = time.perf_counter() - started
    print(f"wrote {path} ({width}x{height}, {renderer.backend}, {elapsed:.2f} s)")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "render":
            return _render(args)
    except PyshadeError as exc:
        print(f"pyshade: error: {exc}", file=sys.stderr)
        return 2
    return 1


if __name__ == "__main__":
    sys.exit(main())
