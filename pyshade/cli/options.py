"""Argument types and help texts shared by several ``pyshade`` subcommands."""

from __future__ import annotations

import argparse
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from ..errors import PyshadeError

if TYPE_CHECKING:
    # The object add_subparsers() returns; each command module adds its parser to it.
    Commands = argparse._SubParsersAction[argparse.ArgumentParser]

BACKEND_HELP = ("headless GL backend: egl, egl:N (EGL device N, see `pyshade devices`), "
                "osmesa or auto (default: PYSHADE_BACKEND, else auto: EGL then OSMesa)")
ENCODING_HELP = ("8/16-bit colour encoding: linear (round(clamp(I) * 255)) or srgb "
                 "(IEC 61966-2-1); default: the scene's render.output_encoding, else linear")


def size(text: str) -> tuple[int, int]:
    """``WIDTHxHEIGHT`` (e.g. 256x256) as (width, height), both positive."""
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not WIDTHxHEIGHT, e.g. 256x256") from None
    if width <= 0 or height <= 0:
        raise argparse.ArgumentTypeError(f"{text!r}: width and height must be positive")
    return width, height


def backend(text: str) -> str:
    """A backend name as pyshade.gpu.context.parse_backend accepts it (egl, egl:N, osmesa,
    auto), checked here so a typo is a usage error."""
    from ..gpu.context import parse_backend

    try:
        parse_backend(text, "--backend")
    except PyshadeError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return text


def devices(text: str) -> tuple[int, ...]:
    """Comma-separated EGL device indices, e.g. ``0,1``."""
    parts = [part.strip() for part in text.split(",")]
    if not parts or not all(part.isdigit() for part in parts):
        raise argparse.ArgumentTypeError(f"{text!r} is not a list of EGL device indices, "
                                         "e.g. 0,1 (list them with `pyshade devices`)")
    return tuple(int(part) for part in parts)


def with_encoding(scene: Any, encoding: str | None) -> Any:
    """The scene with ``--encoding``'s output encoding, or as it is when none was given."""
    return scene if encoding is None else replace(scene, output_encoding=encoding)
