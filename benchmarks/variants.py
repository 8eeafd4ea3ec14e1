"""Does specialising shaders to the scene pay? Specialised variants vs the uber program.

    .venv/bin/python benchmarks/variants.py [--size 512x512] [--frames 40] [--backend egl]

For each scene: GPU frame time (median of --frames draws, ctx.finish() inside the timing,
no readback; specialised and uber runs alternate in one process) and their ratio; first
frame (compile and JIT) in a fresh process with Mesa's shader cache disabled, with it
warm, and a repeated program lookup in-process; GPU memory of the scene's resources.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENES = ["single_directional", "spot", "mixed_lights", "materials", "showcase"]

_FIRST_FRAME = """
import json, sys, time
from pyshade.render import Renderer
from pyshade.scene import load_scene
scene = load_scene(sys.argv[1]).with_size((int(sys.argv[2]), int(sys.argv[3])))
uber = sys.argv[4] == "uber"
renderer = Renderer(sys.argv[5])
started = time.perf_counter()
renderer.draw(scene, uber=uber)
first = time.perf_counter() - started
started = time.perf_counter()
renderer.draw(scene, uber=uber)
print(json.dumps({"first": first, "second": time.perf_counter() - started}))
"""


def first_frame(scene: Path, size: tuple[int, int], uber: bool, backend: str,
                env: dict[str, str]) -> float:
    """Seconds of the first frame beyond a steady one: compile, link and JIT."""
    out = subprocess.run(
        [sys.executable, "-c", _FIRST_FRAME, str(scene), str(size[0]), str(size[1]),
         "uber" if uber else "specialised", backend],
        capture_output=True, text=True, check=True, env={**os.environ, **env}, cwd=ROOT)
    result = json.loads(out.stdout.strip().splitlines()[-1])
    return float(result["first"] - result["second"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", default="512x512")
    parser.add_argument("--frames", type=int, default=40)
    parser.add_argument("--backend", default="egl")
    args = parser.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))

    from pyshade.render import Renderer
    from pyshade.scene import load_scene

    renderer = Renderer(args.backend)
    print(f"{args.backend}, {size[0]}x{size[1]}, median of {args.frames} frames\n")
    print("| scene | lights | triangles | specialised ms | uber ms | uber / specialised "
          "| first frame cold: specialised / uber ms | Mesa cache warm ms | in-process "
          "lookup us | GPU memory KiB |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in SCENES:
        path = ROOT / "scenes" / f"{name}.toml"
        scene = load_scene(path).with_size(size)  # type: ignore[arg-type]
        for uber in (False, True):  # warm up: compile, JIT, allocate
            renderer.draw(scene, uber=uber)
        times: dict[bool, list[float]] = {False: [], True: []}
        for _ in range(args.frames):
            for uber in (False, True):
                started = time.perf_counter()
                renderer.draw(scene, uber=uber)
                times[uber].append(time.perf_counter() - started)
        special = statistics.median(times[False]) * 1000
        uber_ms = statistics.median(times[True]) * 1000

        cold_env = {"MESA_SHADER_CACHE_DISABLE": "true"}
        cold = [statistics.median(first_frame(path, size, uber, args.backend, cold_env)
                                  for _ in range(3)) * 1000 for uber in (False, True)]
        with tempfile.TemporaryDirectory() as cache:
            warm_env = {"MESA_SHADER_CACHE_DIR": cache, "MESA_SHADER_CACHE_DISABLE": "false"}
            first_frame(path, size, False, args.backend, warm_env)  # fill the cache
            warm = statistics.median(first_frame(path, size, False, args.backend, warm_env)
                                     for _ in range(3)) * 1000
        features = renderer.explain(scene)[0].features
        started = time.perf_counter()
        for _ in range(1000):
            renderer.program(features)
        lookup_us = (time.perf_counter() - started) * 1000
        memory = sum(renderer.gpu_memory(scene).values()) / 1024
        lights = len(scene.directed_lights())
        triangles = sum(o.mesh.triangle_count for o in scene.objects)
        print(f"| {name} | {lights} | {triangles} | {special:.2f} | {uber_ms:.2f} | "
              f"{uber_ms / special:.2f} | {cold[0]:.0f} / {cold[1]:.0f} | {warm:.0f} | "
              f"{lookup_us:.2f} | {memory:.0f} |")


if __name__ == "__main__":
    main()
