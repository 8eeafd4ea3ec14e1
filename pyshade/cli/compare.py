"""``pyshade compare``: two images, their difference summarised, and a heat-map of it
when they differ."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import PyshadeError

if TYPE_CHECKING:
    from .options import Commands


def add_parser(commands: Commands) -> None:
    compare = commands.add_parser(
        "compare", help="compare two PNGs; exit 1 and write a diff heat-map if they differ")
    compare.set_defaults(run=run)
    compare.add_argument("actual", type=Path)
    compare.add_argument("expected", type=Path)
    compare.add_argument("--threshold", type=float, default=1.0,
                         help="largest allowed per-channel difference in 8-bit levels "
                         "(default 1)")
    compare.add_argument("--position-tolerance", type=int, default=0, metavar="PIXELS",
                         help="forgive a differing pixel if the other image has a match this "
                         "many pixels away (edges, lines; default 0)")
    compare.add_argument("--heatmap", type=Path, help="where to write the diff heat-map "
                         "(default: ACTUAL-diff.png when they differ)")


def _read_png(path: Path) -> tuple[Any, bool]:
    """The image as RGBA, and whether the file has an alpha channel of its own (a
    screenshot often has none: its alpha is then filled with 255 and not compared)."""
    import numpy as np
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as image:
            alpha = image.mode in ("RGBA", "LA", "PA") or "transparency" in image.info
            return np.asarray(image.convert("RGBA")), alpha
    except (OSError, UnidentifiedImageError) as exc:
        raise PyshadeError(f"{path}: cannot be read as an image ({exc})") from None


def run(args: argparse.Namespace) -> int:
    """0 when the images agree, 1 when they differ, 2 when a difference is not finite."""
    import numpy as np

    from ..compare.images import compare_images, diff_heatmap, neighbourhood_mismatches
    from ..render.renderer import save_png

    (actual, actual_alpha), (expected, expected_alpha) = (_read_png(args.actual),
                                                          _read_png(args.expected))
    if actual.shape != expected.shape:
        raise PyshadeError(f"{args.actual} is {actual.shape[1]}x{actual.shape[0]} but "
                           f"{args.expected} is {expected.shape[1]}x{expected.shape[0]}; "
                           "compare images of one size")
    channels = 4 if actual_alpha and expected_alpha else 3
    if channels == 3 and actual_alpha != expected_alpha:
        # One side cannot differ in alpha, so comparing it would count only the fill.
        rgb_only = args.expected if actual_alpha else args.actual
        print(f"comparing RGB only: {rgb_only} has no alpha channel")
    result = compare_images(actual, expected, args.threshold, channels=channels)
    if args.position_tolerance > 0:
        forgiven = ~neighbourhood_mismatches(actual, expected, args.threshold,
                                             args.position_tolerance, channels=channels)
        result = compare_images(actual, expected, args.threshold, channels=channels,
                                mask=~(forgiven & result.mismatched))
    print(result.summary())
    if result.ok:
        return 0
    heatmap = args.heatmap or args.actual.with_name(f"{args.actual.stem}-diff.png")
    save_png(diff_heatmap(result), heatmap, encoding=None)  # false colour, not light
    print(f"wrote {heatmap}")
    if not np.isfinite(result.max_difference):
        return 2
    return 1
