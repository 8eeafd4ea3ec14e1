"""How dark the default light rig leaves model files: the share of a model's pixels that
are lit below 5 % luminance where its albedo is above 20 %.

    python scripts/light_rig_dark_share.py CORPUS... [--every N] [--out FILE.md]

Each file is opened as ``pyshade render MODEL`` opens it (its own camera, else the
framing camera; its own lights, else the key, fill and back rig with an ambient fill),
drawn at 128 x 128 in float32 with the ``albedo`` and ``mask`` outputs. Luminance is
Y = 0.2126 R + 0.7152 G + 0.0722 B of the linear values. A pixel counts where the mask
covers it, one pixel inside the model's outline, and the albedo's Y exceeds 0.2; it is
dark where the lit colour's Y is below 0.05. The goal is a dark share of at most 5 % on
every file lit by the rig; files that bring their own lights are listed apart.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

sys.path.insert(0, str(Path(__file__).resolve().parent))
from conformance import corpus_files, erode, shown_name  # a sibling script

SIZE = 128
GOAL = 0.05
REC_709 = np.array([0.2126, 0.7152, 0.0722])


@dataclass
class Share:
    name: str
    dark: float | None = None  # share of the counted pixels lit below 5 %
    counted: int = 0
    own_lights: bool = False
    error: str = ""


def dark_share(colour: npt.NDArray[np.float32], albedo: npt.NDArray[np.float32],
               mask: npt.NDArray[np.int32]) -> tuple[float | None, int]:
    """(dark share, pixels counted) of one frame (module docstring); None if none count."""
    counted = erode(mask > 0) & (albedo[..., :3] @ REC_709 > 0.2)
    if not counted.any():
        return None, 0
    dark = (colour[..., :3] @ REC_709 < 0.05) & counted
    return float(dark.sum() / counted.sum()), int(counted.sum())


def measure(path: Path, name: str, renderer: object) -> Share:
    from pyshade.scene.assets import load_asset
    from pyshade.scene.assets.compose import asset_scene
    result = Share(name)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        asset = load_asset(path)  # as load_scene(path) reads a model file
        scene = asset_scene(asset, (SIZE, SIZE))
    result.own_lights = bool(asset.lights)
    frame = renderer.render(scene, dtype="float32",  # type: ignore[attr-defined]
                            outputs=("color", "albedo", "mask"))
    result.dark, result.counted = dark_share(frame.color, frame.outputs["albedo"],
                                             frame.outputs["mask"])
    return result


def report(shares: list[Share], seconds: float) -> str:
    rig = [s for s in shares if not s.error and not s.own_lights and s.dark is not None]
    own = [s for s in shares if not s.error and s.own_lights and s.dark is not None]
    errors = [s for s in shares if s.error]
    empty = [s for s in shares if not s.error and s.dark is None]
    over = sorted((s for s in rig if s.dark is not None and s.dark > GOAL),
                  key=lambda s: -(s.dark or 0.0))
    lines = [f"{len(shares)} files in {seconds:.0f} s: {len(rig)} lit by the rig, "
             f"{len(own)} by their own lights, {len(empty)} with no pixel counted "
             f"(albedo at most 20 % everywhere), {len(errors)} not read.", "",
             "| | files | median dark share | worst | over 5 % |", "|---|---|---|---|---|"]
    for label, group in (("the rig", rig), ("their own lights", own)):
        values = [s.dark for s in group if s.dark is not None]
        if values:
            lines.append(f"| {label} | {len(values)} | {100 * statistics.median(values):.2f} % "
                         f"| {100 * max(values):.2f} % | "
                         f"{sum(v > GOAL for v in values)} |")
    if over:
        lines += ["", "Files lit by the rig with more than 5 % dark:", "",
                  "| file | dark share | pixels counted |", "|---|---|---|"]
        lines += [f"| `{s.name}` | {100 * (s.dark or 0):.2f} % | {s.counted} |" for s in over]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("corpus", nargs="+", type=Path, help="folders or files")
    parser.add_argument("--every", type=int, default=1, help="every Nth file only")
    parser.add_argument("--out", type=Path, help="write the markdown report here too")
    parser.add_argument("--backend", default="egl")
    args = parser.parse_args(argv)
    from pyshade.render import Renderer
    renderer = Renderer(backend=args.backend)
    files = corpus_files(args.corpus)[::args.every]
    shares, start = [], time.perf_counter()
    for number, path in enumerate(files, 1):
        name = shown_name(path, args.corpus)
        try:
            shares.append(measure(path, name, renderer))
        except Exception as exc:  # a file pyshade refuses is counted, not fatal
            shares.append(Share(name, error=f"{type(exc).__name__}: {exc}"))
        if number % 100 == 0:
            print(f"{number} / {len(files)}", file=sys.stderr, flush=True)
    text = report(shares, time.perf_counter() - start)
    print(text)
    if args.out:
        args.out.write_text(text)
    over = [s for s in shares if not s.error and not s.own_lights and (s.dark or 0) > GOAL]
    return 1 if over else 0


if __name__ == "__main__":
    raise SystemExit(main())
