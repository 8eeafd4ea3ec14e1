"""What sRGB output costs: a frame rendered linear (RGBA8), sRGB (float32 target + the GPU
encoding pass + RGBA8 readback), float32 (linear, 16 bytes a pixel read back), and sRGB
encoded in NumPy from the float32 frame (the alternative the pass replaces).

    .venv/bin/python benchmarks/encoding_cost.py [--frames 30] [--scene scenes/showcase.toml]

Median whole-frame times (draw + readback), all in one run, and their ratios to linear.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable

from pyshade.encoding import quantize
from pyshade.render import get_renderer
from pyshade.scene import load_scene


def median_ms(work: Callable[[], object], frames: int) -> float:
    work()  # compile, allocate
    times = []
    for _ in range(frames):
        started = time.perf_counter()
        work()
        times.append(time.perf_counter() - started)
    return 1000 * statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--scene", default="scenes/showcase.toml")
    parser.add_argument("--backend", default=None)
    args = parser.parse_args()
    renderer = get_renderer(args.backend)
    print(f"{args.scene}, {renderer.backend}, median of {args.frames} frames")
    print("| size | linear 8-bit | sRGB 8-bit (GPU pass) | float32 | sRGB from float32 in NumPy |")
    print("|---|---|---|---|---|")
    for size in ((256, 256), (1024, 1024)):
        scene = load_scene(args.scene).with_size(size)
        linear = median_ms(lambda: renderer.render(scene), args.frames)
        srgb = median_ms(lambda: renderer.render(scene, encoding="srgb"), args.frames)
        floats = median_ms(lambda: renderer.render(scene, dtype="float32"), args.frames)
        numpy = median_ms(lambda: quantize(renderer.render(scene, dtype="float32").color,
                                           "srgb"), args.frames)
        print(f"| {size[0]}x{size[1]} | {linear:.2f} ms | {srgb:.2f} ms ({srgb / linear:.2f}x) "
              f"| {floats:.2f} ms ({floats / linear:.2f}x) "
              f"| {numpy:.2f} ms ({numpy / linear:.2f}x) |")


if __name__ == "__main__":
    main()
