"""Where a dataset view's time goes, without a profiler: each step timed by a wrapper.

    .venv/bin/python benchmarks/view_split.py [--views 300] [--loop iter_views|render]
        [--shading gouraud|phong] [--outputs color,depth] [--size 128] [--repeats 5]

The 4k sphere of benchmarks/datasets.py, seen by an orbit. Each step of a view is wrapped
with ``time.perf_counter`` (wall) and ``time.thread_time`` (the main thread's CPU, in
which waits for llvmpipe's rasteriser threads do not count): the scene rules (``validate``
/ ``validate_view``), planning (``plan_frame``), recording the camera's part of the main
pass for the next view of the same scene (``RecordedPass.seen_by``, less the camera's
matrices, ``camera_matrices``; a pass recorded whole, the first view's, plays as it
records and counts under playing), playing it (``RecordedPass.play``: clear, blocks,
uniforms, state, less the draw call), the draw call (``VertexArray.render``: llvmpipe runs
the vertex stage and binning in the calling thread), the frames (``DrawnFrame.read`` and
``ReadFrame.frames``, less the readback), the readback (``Framebuffer.read_into``: the
wait for the frame, then the copy) and the rest (the remaining Python: the loop, the
context made current, the GL baseline, the shadow maps' check). A wrapper costs about a
microsecond, far less than cProfile's slowdown of every Python call
(``benchmarks/datasets.py --profile``). The whole
loop is also timed unwrapped first: ``time.process_time`` (every thread of the process)
beside wall and main-thread time. Each figure is the median of ``--repeats`` passes in one
process, in ms a view; run it with PYTHONPATH set to another checkout to compare code.
``--no-gl`` replaces the draw call and the readback by no-ops after the warm-up (nothing
is drawn then): what is left is pyshade's own Python a view, which other jobs' threads on
the machine disturb far less than any timing with llvmpipe's work in it.
"""

from __future__ import annotations

import argparse
import importlib
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

STEPS = (  # (label, module, attribute): wrapped where the caller looks the name up
    ("rules", "pyshade.render.views", "validate_view"),
    ("rules", "pyshade.render.views", "validate"),
    ("rules", "pyshade.render.renderer", "validate"),
    ("rules", "pyshade.render.renderer", "validate_view"),
    ("planning", "pyshade.render.views", "plan_frame"),
    ("planning", "pyshade.render.renderer", "plan_frame"),
    ("recording", "pyshade.render.draw.surfaces", "RecordedPass.seen_by"),
    ("matrices", "pyshade.render.draw.surfaces", "camera_matrices"),
    ("playing", "pyshade.render.draw.surfaces", "RecordedPass.play"),
    ("draw call", "moderngl", "VertexArray.render"),
    ("frames", "pyshade.render.executor", "DrawnFrame.read"),
    ("frames", "pyshade.render.executor", "ReadFrame.frames"),
    # Checkouts before the read was split from the conversion (no ReadFrame) read and
    # convert in DrawnFrame.frames, which now calls the two above.
    ("frames", "pyshade.render.executor", "DrawnFrame.frames"),
    ("readback", "moderngl", "Framebuffer.read_into"),
)
LABELS = ("rules", "planning", "recording", "matrices", "playing", "draw call", "frames",
          "readback")
# Steps timed inside another: their time is taken out of the outer one's.
INSIDE = {"matrices": "recording", "draw call": "playing", "readback": "frames"}


def wrap_steps(spent: dict[str, list[float]]) -> None:
    """Wrap every step so that its wall and main-thread time add up in ``spent``."""
    for label, module, attribute in STEPS:
        owner: Any = importlib.import_module(module)
        *path, name = attribute.split(".")
        for part in path:
            owner = getattr(owner, part, None)
        function = getattr(owner, name, None)
        if function is None:  # not in the checkout timed (an older one, say)
            continue
        if attribute == "DrawnFrame.frames" and hasattr(importlib.import_module(module),
                                                        "ReadFrame"):
            continue  # timed as its two parts

        def timed(*args: Any, _function: Callable[..., Any] = function, _label: str = label,
                  **kwargs: Any) -> Any:
            wall, cpu = time.perf_counter(), time.thread_time()
            try:
                return _function(*args, **kwargs)
            finally:
                totals = spent[_label]
                totals[0] += time.perf_counter() - wall
                totals[1] += time.thread_time() - cpu

        setattr(owner, name, timed)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--views", type=int, default=300)
    parser.add_argument("--loop", choices=("iter_views", "render"), default="iter_views")
    parser.add_argument("--shading", default="gouraud")
    parser.add_argument("--outputs", default="color,depth")
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--no-gl", action="store_true",
                        help="the draw call and the readback as no-ops: Python alone")
    args = parser.parse_args()
    from datasets import WARMUP, cpu_name, load_average, scene_and_cameras

    from pyshade.render import Renderer

    outputs = tuple(args.outputs.split(","))
    scene, cameras = scene_and_cameras("4k", args.size, args.views)
    scene = replace(scene, objects=tuple(replace(o, shading=args.shading)  # type: ignore[attr-defined]
                                         for o in scene.objects))  # type: ignore[attr-defined]
    renderer = Renderer("egl")
    list(renderer.iter_views(scene, cameras[:WARMUP], outputs=outputs))
    if args.no_gl:
        import moderngl

        moderngl.VertexArray.render = lambda *_, **__: None  # type: ignore[method-assign]
        moderngl.Framebuffer.read_into = lambda *_, **__: None  # type: ignore[method-assign]

    def loop() -> None:
        if args.loop == "render":
            for camera in cameras:
                renderer.render(scene.seen_by(camera), outputs=outputs)  # type: ignore[attr-defined]
        else:
            for _ in renderer.iter_views(scene, cameras, outputs=outputs):
                pass

    views = len(cameras)
    whole: dict[str, list[float]] = {"wall": [], "main thread": [], "process": []}
    for _ in range(args.repeats):
        wall, cpu, process = time.perf_counter(), time.thread_time(), time.process_time()
        loop()
        whole["wall"].append(time.perf_counter() - wall)
        whole["main thread"].append(time.thread_time() - cpu)
        whole["process"].append(time.process_time() - process)
    spent: dict[str, list[float]] = {label: [0.0, 0.0] for label in LABELS}
    wrap_steps(spent)
    passes: list[dict[str, tuple[float, float]]] = []
    for _ in range(args.repeats):
        for totals in spent.values():
            totals[:] = [0.0, 0.0]
        wall, cpu = time.perf_counter(), time.thread_time()
        loop()
        wall, cpu = time.perf_counter() - wall, time.thread_time() - cpu
        steps = {label: (w, c) for label, (w, c) in spent.items()}
        for inner, outer in INSIDE.items():
            steps[outer] = (steps[outer][0] - steps[inner][0],
                            steps[outer][1] - steps[inner][1])
        steps["the rest"] = (wall - sum(w for w, _ in steps.values()),
                             cpu - sum(c for _, c in steps.values()))
        passes.append(steps)

    def ms(seconds: list[float]) -> str:
        return f"{1000 * statistics.median(seconds) / views:.3f}"

    root = Path(importlib.import_module("pyshade").__file__ or "").resolve().parent.parent
    print(f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL); load average {load_average()}; "
          f"pyshade from {root}; {views} views ({args.loop}, {args.shading}, "
          f"{' + '.join(outputs)}, {args.size} x {args.size}"
          f"{', GL draw and readback as no-ops' if args.no_gl else ''}), medians of "
          f"{args.repeats} "
          "passes, ms a view\n")
    print("unwrapped: wall " + ms(whole["wall"]) + ", main thread " + ms(whole["main thread"])
          + ", process (every thread) " + ms(whole["process"]) + "\n")
    print("| step | wall | main-thread CPU |\n|---|---|---|")
    for label in (*LABELS, "the rest"):
        print(f"| {label} | {ms([p[label][0] for p in passes])} | "
              f"{ms([p[label][1] for p in passes])} |")


if __name__ == "__main__":
    main()
