"""How long llvmpipe takes to draw pyshade's frame and the floor's, in one process and context.

    .venv/bin/python benchmarks/floor_raster.py SHADING SIZE   # gouraud|phong, 128|512

60 views of benchmarks/datasets.py's 4k orbit, colour only, through ``render()`` in a loop
and through benchmarks/floor.py's bare loop on the renderer's own context, four rounds
alternating; each view's ``read_into`` is timed, which right after the draw is the wait for
llvmpipe's rasteriser threads plus the copy. Prints the whole view and the read, ms a view,
medians of the rounds.
"""

from __future__ import annotations

import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

import floor
import moderngl
from datasets import scene_and_cameras


def main() -> None:
    shading, size = sys.argv[1], int(sys.argv[2])
    from pyshade.render import Renderer
    from pyshade.render.draw.matrices import camera_matrices

    built, cameras = scene_and_cameras("4k", size, 60)
    scene: Any = built
    scene = replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))
    renderer = Renderer("egl")
    read_into = moderngl.Framebuffer.read_into
    waits = [0.0]

    def timed_read(self: moderngl.Framebuffer, *args: Any, **kwargs: Any) -> None:
        started = time.perf_counter()
        read_into(self, *args, **kwargs)
        waits[0] += time.perf_counter() - started

    moderngl.Framebuffer.read_into = timed_read  # type: ignore[method-assign]
    for camera in cameras[:3]:
        renderer.render(scene.seen_by(camera))
    mesh = scene.objects[0].mesh
    material = {"u_light_to": (0.577, 0.577, 0.577), "u_ambient": (0.1, 0.1, 0.1),
                "u_diffuse": (0.8, 0.5, 0.3), "u_specular": (0.5, 0.5, 0.5),
                "u_shininess": 32.0}
    with renderer.current():
        bare = floor.Floor(renderer.ctx, mesh.positions, mesh.normals, mesh.faces, size,
                           shading, (), material)
    matrices = [camera_matrices(c, (size, size))[0] for c in cameras]  # type: ignore[arg-type]
    spent: dict[str, list[tuple[float, float]]] = {"pyshade": [], "floor": []}
    for _ in range(4):
        waits[0], started = 0.0, time.perf_counter()
        for camera in cameras:
            renderer.render(scene.seen_by(camera))
        spent["pyshade"].append((time.perf_counter() - started, waits[0]))
        waits[0], started = 0.0, time.perf_counter()
        with renderer.current():
            for camera, matrix in zip(cameras, matrices, strict=True):
                bare.view(matrix, camera.eye, (0.0, 0.0, -1.0))  # type: ignore[attr-defined]
        spent["floor"].append((time.perf_counter() - started, waits[0]))
    for name, rounds in spent.items():
        view = statistics.median(w for w, _ in rounds) / len(cameras) * 1000
        read = statistics.median(r for _, r in rounds) / len(cameras) * 1000
        print(f"{shading} {size} x {size}, {name}: view {view:.3f} ms, read {read:.3f} ms")


if __name__ == "__main__":
    main()
