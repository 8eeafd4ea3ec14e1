"""Large objects drawn in parts on llvmpipe, against one call: pyshade and the bare floor.

    .venv/bin/python benchmarks/draw_chunks.py [--meshes 4k,80k] [--shadings gouraud,phong]
        [--size 128] [--views 40] [--rounds 7] [--chunk 4096]

llvmpipe bins a draw on the calling thread and rasterises it on its own threads only once
it is flushed; a surface pass splits an object of more than ``--chunk`` triangles into
equal parts and flushes between them (pyshade.render.draw.context.DrawChunks, the
renderer's ``draw_chunk``), so one part is rasterised while the next is binned. In one
process, alternating, over the orbit of benchmarks/datasets.py (colour + depth): the floor
of benchmarks/floor.py in one call and in the same parts, and pyshade's ``iter_views``
with ``draw_chunk = 0`` and ``--chunk``. Medians of ``--rounds`` passes, ms a view, wall
and the main thread's CPU (``time.thread_time``).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))


def loops(mesh: str, shading: str, size: int, views: int, chunk: int
          ) -> dict[str, Callable[[], None]]:
    """The four loops over one orbit: floor and pyshade, whole and in parts."""
    import numpy as np
    from datasets import WARMUP, scene_and_cameras
    from floor import Floor

    from pyshade.gpu.context import get_context, gl_flush
    from pyshade.render import Renderer
    from pyshade.render.draw.context import DrawChunks

    scene: Any
    scene, cameras = scene_and_cameras(mesh, size, views)
    scene = replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))
    sphere = scene.objects[0].mesh
    terms = {"u_light_to": (0.577, 0.577, 0.577), "u_ambient": (0.1, 0.1, 0.1),
             "u_diffuse": (0.8, 0.5, 0.3), "u_specular": (0.5, 0.5, 0.5),
             "u_shininess": 32.0}
    ctx, _ = get_context("egl")
    parts = DrawChunks(chunk, gl_flush("egl"))
    with ctx:
        floors = {split: Floor(ctx, sphere.positions, sphere.normals, sphere.faces, size,
                               shading, ("depth",), terms, parts if split else None)
                  for split in (False, True)}
    matrices = [(np.ascontiguousarray((c.projection_matrix() @ c.view_matrix()).T,
                                      np.float32).tobytes(),
                 tuple(float(v) for v in c.eye), tuple(float(v) for v in c.forward()))
                for c in cameras]
    renderer = Renderer("egl")
    list(renderer.iter_views(scene, cameras[:WARMUP], outputs=("color", "depth")))

    def floor(split: bool) -> Callable[[], None]:
        def run() -> None:
            with ctx:
                for view in matrices:
                    floors[split].view(*view)
        return run

    def pyshade(triangles: int) -> Callable[[], None]:
        def run() -> None:
            renderer.draw_chunk = triangles
            for _ in renderer.iter_views(scene, cameras, outputs=("color", "depth")):
                pass
        return run

    return {"floor, one call": floor(False), "floor, in parts": floor(True),
            "pyshade, one call": pyshade(0), "pyshade, in parts": pyshade(chunk)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--meshes", default="4k,80k")
    parser.add_argument("--shadings", default="gouraud,phong")
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--views", type=int, default=40)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--chunk", type=int, default=4096)
    args = parser.parse_args()
    from datasets import MESHES, cpu_name, load_average

    loads = [load_average()]
    rows = []
    for mesh in args.meshes.split(","):
        for shading in args.shadings.split(","):
            runs = loops(mesh, shading, args.size, args.views, args.chunk)
            for run in runs.values():
                run()  # each loop once before the clock: programs, targets, caches
            spent: dict[str, list[tuple[float, float]]] = {name: [] for name in runs}
            for index in range(args.rounds):
                for name in (list(runs) if index % 2 else list(runs)[::-1]):
                    wall, cpu = time.perf_counter(), time.thread_time()
                    runs[name]()
                    spent[name].append(((time.perf_counter() - wall) * 1000 / args.views,
                                        (time.thread_time() - cpu) * 1000 / args.views))
            for name, times in spent.items():
                rows.append((mesh, shading, name, statistics.median(t[0] for t in times),
                             statistics.median(t[1] for t in times)))
            loads.append(load_average())
    segments = {name: u * (v - 1) * 2 for name, (u, v) in MESHES.items()}
    print(f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL); load average before and after each "
          f"mesh and shading: {' / '.join(loads)}; {args.views} views, colour + depth, "
          f"{args.size} x {args.size}, parts of at most {args.chunk} triangles; medians "
          f"of {args.rounds} rounds, ms a view\n")
    print("| mesh | shading | loop | wall | main-thread CPU |\n|---|---|---|---|---|")
    for mesh, shading, name, wall, cpu in rows:
        print(f"| {mesh} ({segments.get(mesh, '?')} triangles) | {shading} | {name} | "
              f"{wall:.3f} | {cpu:.3f} |")


if __name__ == "__main__":
    main()
