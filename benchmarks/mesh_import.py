"""Mesh-file import speed: `pyshade render FILE -o x.png` beside trimesh.load and pyrender.

    .venv/bin/pip install -e '.[peers]'     # pyrender (optional: its column is skipped)
    .venv/bin/python benchmarks/mesh_import.py [--subdivisions 8] [--rounds 3] [--markdown F]

Writes a binary PLY of trimesh.creation.icosphere(subdivisions) (1,310,720 triangles at 8,
no normals: pyshade computes crease-angle normals), then times, in fresh processes and in
rounds that alternate the commands:

- trimesh:  python -c "import trimesh; trimesh.load(FILE)"
- pyshade:  pyshade render FILE -o x.png            (start to PNG, 512 x 512)
- pyrender: trimesh.load + pyrender.OffscreenRenderer(512, 512).render (start to image)

Per command: the median wall time and the median peak resident memory of the process
(getrusage's ru_maxrss of the child), and pyshade's ratios to trimesh's time and to
pyrender's memory.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PYRENDER = """
import os, sys
os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
import numpy as np, trimesh, pyrender
mesh = trimesh.load(sys.argv[1])
scene = pyrender.Scene(ambient_light=[0.2, 0.2, 0.2])
scene.add(pyrender.Mesh.from_trimesh(mesh))
camera = pyrender.PerspectiveCamera(yfov=0.7)
pose = np.eye(4); pose[2, 3] = 3.0
scene.add(camera, pose=pose)
scene.add(pyrender.DirectionalLight(intensity=3.0), pose=pose)
color, depth = pyrender.OffscreenRenderer(512, 512).render(scene)
"""


def run(command: list[str]) -> tuple[float, float]:
    """(wall seconds, peak resident MiB) of one fresh process."""
    started = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(process.pid, 0)
    elapsed = time.perf_counter() - started
    if status != 0:
        error = process.stderr.read().decode() if process.stderr else ""
        raise RuntimeError(f"{' '.join(command)} failed: {error[-2000:]}")
    return elapsed, usage.ru_maxrss / 1024  # kilobytes on Linux


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--subdivisions", type=int, default=8)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--markdown", type=Path)
    args = parser.parse_args()
    import trimesh

    bin_dir = Path(sys.executable).parent
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "icosphere.ply"
        sphere = trimesh.creation.icosphere(subdivisions=args.subdivisions)
        triangles = len(sphere.faces)
        sphere.export(path)
        del sphere
        commands = {
            "trimesh.load": [sys.executable, "-c", f"import trimesh; trimesh.load({str(path)!r})"],
            "pyshade render": [str(bin_dir / "pyshade"), "render", str(path), "-o",
                               str(Path(folder) / "x.png")],
        }
        try:
            import pyrender  # noqa: F401
            commands["pyrender"] = [sys.executable, "-c", PYRENDER, str(path)]
        except ImportError:
            print("pyrender not installed: its column is skipped (pip install -e '.[peers]')")
        times: dict[str, list[float]] = {name: [] for name in commands}
        memory: dict[str, list[float]] = {name: [] for name in commands}
        for _ in range(args.rounds):
            for name, command in commands.items():
                seconds, mib = run(command)
                times[name].append(seconds)
                memory[name].append(mib)
    cpu = _cpu()
    lines = [f"{triangles:,} triangles (binary PLY, no normals), median of {args.rounds} "
             f"fresh processes, {cpu}", "",
             "| command | wall time (s) | peak memory (MiB) |", "|---|---|---|"]
    for name in commands:
        lines.append(f"| {name} | {statistics.median(times[name]):.2f} | "
                     f"{statistics.median(memory[name]):.0f} |")
    ratio_time = statistics.median(times["pyshade render"]) / statistics.median(
        times["trimesh.load"])
    lines += ["", f"pyshade render / trimesh.load time: {ratio_time:.2f}x"]
    if "pyrender" in commands:
        ratio_memory = statistics.median(memory["pyshade render"]) / statistics.median(
            memory["pyrender"])
        lines.append(f"pyshade render / pyrender peak memory: {ratio_memory:.2f}x")
    print("\n".join(lines))
    if args.markdown:
        args.markdown.write_text("\n".join(lines) + "\n")


def _cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return f"{os.cpu_count()} x {line.split(':', 1)[1].strip()}, llvmpipe"
    except OSError:
        pass
    return f"{os.cpu_count()} CPUs"


if __name__ == "__main__":
    main()
