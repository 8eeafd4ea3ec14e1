"""Two checkouts of pyshade timed against each other and the floor, in alternating processes.

    .venv/bin/python benchmarks/checkouts.py BEFORE AFTER [--rounds 3] [--views 300]
        [--shadings gouraud,phong] [--outputs color,depth] [--size 128]

BEFORE and AFTER are the roots of two checkouts (``git worktree add`` or ``git archive``
of two commits). Each measurement runs in a fresh process with PYTHONPATH set to its
checkout: pyshade's ``iter_views`` and ``render(scene.seen_by(camera))`` in a loop, and the
bare floor of benchmarks/floor.py (run from AFTER), over the orbit of benchmarks/datasets.py
on its 4k sphere; the checkouts alternate, their order reversed every other round, so a
drift in the machine's load hits both alike. In each process the loop runs three times
after a warm-up and the pass with the least main-thread time counts. Printed per loop and
checkout: wall, main-thread CPU (``time.thread_time``) and process CPU
(``time.process_time``, every thread) ms a view, medians over the rounds with the range.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

PASSES = 3


def measure(loop: str, shading: str, outputs: tuple[str, ...], size: int, views: int
            ) -> dict[str, float]:
    """One process's measurement: the fastest of PASSES passes, ms a view."""
    from datasets import WARMUP, scene_and_cameras

    scene, cameras = scene_and_cameras("4k", size, views)
    run = _floor_loop(scene, cameras, shading, outputs, size) if loop == "floor" else \
        _pyshade_loop(scene, cameras, shading, outputs, loop)
    for _ in range(WARMUP):
        run()
    best: dict[str, float] | None = None
    for _ in range(PASSES):
        wall, cpu, process = time.perf_counter(), time.thread_time(), time.process_time()
        run()
        now = {"wall": 1000 * (time.perf_counter() - wall) / views,
               "main thread": 1000 * (time.thread_time() - cpu) / views,
               "process": 1000 * (time.process_time() - process) / views}
        if best is None or now["main thread"] < best["main thread"]:
            best = now
    assert best is not None
    return best


def _pyshade_loop(scene: Any, cameras: list[Any], shading: str, outputs: tuple[str, ...],
                  loop: str) -> Any:
    from pyshade.render import Renderer

    scene = replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))
    renderer = Renderer("egl")

    def run() -> None:
        if loop == "render":
            for camera in cameras:
                renderer.render(scene.seen_by(camera), outputs=outputs)
        else:
            for _ in renderer.iter_views(scene, cameras, outputs=outputs):
                pass
    return run


def _floor_loop(scene: Any, cameras: list[Any], shading: str, outputs: tuple[str, ...],
                size: int) -> Any:
    import numpy as np
    from floor import Floor

    from pyshade.gpu.context import get_context

    sphere = scene.objects[0].mesh
    terms = {"u_light_to": (0.577, 0.577, 0.577), "u_ambient": (0.1, 0.1, 0.1),
             "u_diffuse": (0.8, 0.5, 0.3), "u_specular": (0.5, 0.5, 0.5), "u_shininess": 32.0}
    ctx, _ = get_context("egl")
    ctx.__enter__()
    floor = Floor(ctx, sphere.positions, sphere.normals, sphere.faces, size, shading,
                  outputs[1:], terms)
    views = [(np.ascontiguousarray((c.projection_matrix() @ c.view_matrix()).T,
                                   np.float32).tobytes(),
              tuple(float(v) for v in c.eye), tuple(float(v) for v in c.forward()))
             for c in cameras]

    def run() -> None:
        for view in views:
            floor.view(*view)
    return run


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--views", type=int, default=300)
    parser.add_argument("--shadings", default="gouraud,phong")
    parser.add_argument("--outputs", default="color,depth")
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    here = Path(__file__).resolve().parent
    sys.path.insert(0, str(here))
    if args.child:
        spec = json.loads(args.child)
        print(json.dumps(measure(spec["loop"], spec["shading"], tuple(spec["outputs"]),
                                 spec["size"], spec["views"])))
        return
    from datasets import cpu_name, load_average

    trees = {"before": args.before.resolve(), "after": args.after.resolve()}
    results: dict[tuple[str, str, str], list[dict[str, float]]] = {}
    loads = [load_average()]
    for index in range(args.rounds):
        order = list(trees) if index % 2 == 0 else list(trees)[::-1]
        for name in order:
            for loop in ("iter_views", "render") + (("floor",) if name == "after" else ()):
                for shading in args.shadings.split(","):
                    spec = {"loop": loop, "shading": shading, "size": args.size,
                            "outputs": args.outputs.split(","), "views": args.views}
                    done = subprocess.run(
                        [sys.executable, __file__, str(args.before), str(args.after),
                         "--child", json.dumps(spec)], capture_output=True, text=True,
                        check=True, env={**os.environ, "PYTHONPATH": str(trees[name])})
                    key = (loop, shading, "" if loop == "floor" else name)
                    results.setdefault(key, []).append(json.loads(done.stdout))
        loads.append(load_average())
    print(f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL); load average before and after each "
          f"round: {' / '.join(loads)}; {args.views} views, {args.outputs}, {args.size} x "
          f"{args.size}; medians of {args.rounds} rounds (range), ms a view\n")
    print("| loop | shading | checkout | wall | main thread | process |\n|---|---|---|---|---|---|")
    for (loop, shading, name), runs in sorted(results.items()):
        cells = [f"{statistics.median(r[k] for r in runs):.3f} "
                 f"({min(r[k] for r in runs):.3f}-{max(r[k] for r in runs):.3f})"
                 for k in ("wall", "main thread", "process")]
        print(f"| {loop} | {shading} | {name or '-'} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
