"""Can a view's Python hide behind llvmpipe's rasterisation, and does a PBO readback help?

    .venv/bin/python benchmarks/floor_overlap.py [--size 128] [--busy-ms 0.3] [--rounds 5]

The bare floor of benchmarks/floor.py (4k sphere, Gouraud, colour + metric depth, one
view after another), with ``--busy-ms`` of pure Python work a view standing in for
pyshade's own (a spin on ``time.perf_counter``), placed:

- ``before draw``: the work, then draw and read (what a render loop does);
- ``after draw, flushed``: draw, ``glFlush`` (llvmpipe hands the frame to its rasteriser
  threads), the work, then read: the next view's Python while this one rasterises;
- ``double-buffered``: view k drawn into one target, then view k - 1 read from the other,
  the work before each draw (what ``iter_views`` does);
- ``double-buffered, flushed``: the same with ``glFlush`` after each draw.

Then the readback alone, with no busy work: ``glReadPixels`` into a NumPy array
(moderngl's ``read_into`` an array), into a pixel buffer object then copied out
(``read_into`` a Buffer, ``Buffer.read_into`` the array), and the PBO as a ring of two
(view k's reads started, view k - 1's copied out). Each row: wall, main-thread CPU and
process CPU (every thread) ms a view, median of ``--rounds`` rounds, the variants
alternating in one process.
"""

from __future__ import annotations

import argparse
import ctypes
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import moderngl
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))


def spin(seconds: float) -> None:
    """Busy Python work on the main thread, like pyshade's per-view checks and plans."""
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        pass


class Loops:
    """Two floors (targets) of one shading and size, two PBO pairs, and the loops timed."""

    def __init__(self, size: int, views: int, busy_ms: float) -> None:
        from datasets import scene_and_cameras
        from floor import Floor

        from pyshade.gpu.context import get_context, gl_function_address

        scene, cameras = scene_and_cameras("4k", size, views)
        sphere = scene.objects[0].mesh  # type: ignore[attr-defined]
        terms = {"u_light_to": (0.577, 0.577, 0.577), "u_ambient": (0.1, 0.1, 0.1),
                 "u_diffuse": (0.8, 0.5, 0.3), "u_specular": (0.5, 0.5, 0.5),
                 "u_shininess": 32.0}
        self.ctx, _ = get_context("egl")
        self.ctx.__enter__()
        self.flush = ctypes.CFUNCTYPE(None)(gl_function_address("egl", "glFlush"))
        self.floors = [Floor(self.ctx, sphere.positions, sphere.normals, sphere.faces, size,
                             "gouraud", ("depth",), terms) for _ in range(2)]
        self.pbos = [[self.ctx.buffer(reserve=size * size * 4) for _ in range(2)]
                     for _ in range(2)]
        self.views = [(np.ascontiguousarray((c.projection_matrix() @ c.view_matrix()).T,  # type: ignore[attr-defined]
                                            np.float32).tobytes(),
                       tuple(float(v) for v in c.eye),  # type: ignore[attr-defined]
                       tuple(float(v) for v in c.forward()))  # type: ignore[attr-defined]
                      for c in cameras]
        self.busy = busy_ms / 1000

    def draw(self, k: int, view: tuple[Any, ...]) -> None:
        floor = self.floors[k]
        floor.program["u_mvp"].write(view[0])
        for name, value in (("u_eye", view[1]), ("u_eye_depth", view[1]),
                            ("u_forward", view[2])):
            if name in floor.program:
                floor.program[name].value = value
        floor.fbo.use()
        floor.fbo.clear(0.0, 0.0, 0.0, 1.0, depth=1.0)
        self.ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        floor.vao.render(moderngl.TRIANGLES)

    def read(self, k: int) -> list[Any]:
        """glReadPixels into the floor's NumPy arrays, handed out top row first."""
        floor = self.floors[k]
        floor.fbo.read_into(floor.staging[0], components=4, attachment=0, dtype="f1")
        floor.fbo.read_into(floor.staging[1], components=1, attachment=1, dtype="f4")
        return [plane[::-1].copy() for plane in floor.staging]

    def start_pbo(self, k: int) -> None:
        fbo, pbos = self.floors[k].fbo, self.pbos[k]
        fbo.read_into(pbos[0], components=4, attachment=0, dtype="f1")
        fbo.read_into(pbos[1], components=1, attachment=1, dtype="f4")

    def finish_pbo(self, k: int) -> list[Any]:
        staging = self.floors[k].staging
        self.pbos[k][0].read_into(staging[0])
        self.pbos[k][1].read_into(staging[1])
        return [plane[::-1].copy() for plane in staging]

    def before_draw(self) -> None:
        for view in self.views:
            spin(self.busy)
            self.draw(0, view)
            self.read(0)

    def after_draw_flushed(self) -> None:
        for view in self.views:
            self.draw(0, view)
            self.flush()
            spin(self.busy)
            self.read(0)

    def double_buffered(self, flushed: bool) -> None:
        for k, view in enumerate(self.views):
            spin(self.busy)
            self.draw(k % 2, view)
            if flushed:
                self.flush()
            if k:
                self.read((k - 1) % 2)
        self.read((len(self.views) - 1) % 2)

    def numpy_reads(self) -> None:
        for view in self.views:
            self.draw(0, view)
            self.read(0)

    def pbo_reads(self) -> None:
        for view in self.views:
            self.draw(0, view)
            self.start_pbo(0)
            self.finish_pbo(0)

    def pbo_ring(self) -> None:
        for k, view in enumerate(self.views):
            self.draw(k % 2, view)
            self.start_pbo(k % 2)
            if k:
                self.finish_pbo((k - 1) % 2)
        self.finish_pbo((len(self.views) - 1) % 2)

    def variants(self, busy_ms: float) -> dict[str, Callable[[], None]]:
        return {
            f"{busy_ms} ms busy, before draw": self.before_draw,
            f"{busy_ms} ms busy, after draw, flushed": self.after_draw_flushed,
            f"{busy_ms} ms busy, double-buffered": lambda: self.double_buffered(False),
            f"{busy_ms} ms busy, double-buffered, flushed": lambda: self.double_buffered(True),
            "no busy work, glReadPixels into NumPy": self.numpy_reads,
            "no busy work, into a PBO, then copied": self.pbo_reads,
            "no busy work, PBO ring of two": self.pbo_ring,
        }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--busy-ms", type=float, default=0.3)
    parser.add_argument("--views", type=int, default=300)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    from datasets import cpu_name, load_average

    loops = Loops(args.size, args.views, args.busy_ms)
    loops.draw(0, loops.views[0])
    expected = loops.read(0)
    loops.start_pbo(0)
    same = all(np.array_equal(a, b) for a, b in zip(expected, loops.finish_pbo(0),
                                                      strict=True))
    variants = loops.variants(args.busy_ms)
    times: dict[str, list[tuple[float, float, float]]] = {name: [] for name in variants}
    loads = [load_average()]
    count = len(loops.views)
    for _ in range(args.rounds):
        for name, run in variants.items():
            run()  # warm
            wall, cpu, process = time.perf_counter(), time.thread_time(), time.process_time()
            run()
            times[name].append((1000 * (time.perf_counter() - wall) / count,
                                1000 * (time.thread_time() - cpu) / count,
                                1000 * (time.process_time() - process) / count))
        loads.append(load_average())
    print(f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL); load average before and after each "
          f"round: {' / '.join(loads)}; {count} views, {args.size} x {args.size}, medians "
          f"of {args.rounds} rounds, ms a view; the PBO's planes equal glReadPixels': {same}\n")
    print("| loop | wall | main-thread CPU | process CPU |\n|---|---|---|---|")
    for name, runs in times.items():
        cells = [f"{statistics.median(r[i] for r in runs):.3f}" for i in range(3)]
        print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
