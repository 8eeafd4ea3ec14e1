"""How many rows a second glsl_eval evaluates, against the float64 NumPy twin: pyshade's
Blinn specular (lighting/blinn.glsl) over a million rows of s, m, v and f, in each stage.

    .venv/bin/python benchmarks/glsl_eval_rows.py [--rows 1000000] [--repeats 5] [--backend egl]

Each figure is the median of ``--repeats`` whole calls after one warm-up (which compiles
the program): packing the arguments' words, uploading them, the draw / transform feedback /
dispatch, the readback and unpacking. The twin's time is pyshade.reference.lighting.blinn
on the same rows in float64. Prints the CPU and the load average beside the figures.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

import numpy as np

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.reference import lighting as ref


def cpu_name() -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return f"{os.cpu_count()}-core {line.split(':', 1)[1].strip()}"
    return f"{os.cpu_count()}-core CPU"


def median_seconds(run: object, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()  # type: ignore[operator]
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--backend", default="egl")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    s, m, v = (rng.normal(size=(args.rows, 3)).astype(np.float32) for _ in range(3))
    f = rng.uniform(0, 200, args.rows).astype(np.float32)
    arguments = {"s": ("vec3", s), "m": ("vec3", m), "v": ("vec3", v), "f": ("float", f)}
    wide = [x.astype(np.float64) for x in (s, m, v, f)]
    load = os.getloadavg()
    print(f"CPU: {cpu_name()}; GL: Mesa llvmpipe ({args.backend}); load average "
          f"{load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; {args.rows:,} rows of blinn, median "
          f"of {args.repeats}\n")
    print("| evaluator | seconds | rows/s |\n|---|---|---|")
    for stage in ("fragment", "vertex", "compute"):
        def gpu(stage: str = stage) -> None:
            run_glsl_function("lighting/blinn.glsl", "blinn", "float", arguments,
                              backend=args.backend, stage=stage)
        gpu()  # compiles the program
        seconds = median_seconds(gpu, args.repeats)
        print(f"| glsl_eval, {stage} stage | {seconds:.3f} | {args.rows / seconds:,.0f} |")
    seconds = median_seconds(lambda: ref.blinn(*wide), args.repeats)
    print(f"| NumPy twin (float64) | {seconds:.3f} | {args.rows / seconds:,.0f} |")


if __name__ == "__main__":
    main()
