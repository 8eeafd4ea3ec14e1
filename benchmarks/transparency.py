"""What transparency costs: frame times of the same objects drawn opaque, masked and
blended (a blended object's triangles are sorted far to near every frame, and none is
culled), and of vertex colours against none.

    .venv/bin/python benchmarks/transparency.py [--frames 30] [--size 256x256] [--segments 256x128]

One renderer, one run: the cases take turns frame by frame (so a change in the machine's
load touches them alike); medians of ``--frames`` renders (draw + readback) after a
warm-up, each case as a ratio to the opaque sphere, and the median time of the per-frame
triangle sort alone.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from dataclasses import replace

import numpy as np

from pyshade.plan.draw_order import back_to_front
from pyshade.render import get_renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Texture, meshes


def _medians(scenes: dict[str, Scene], frames: int, backend: str | None) -> dict[str, float]:
    renderer = get_renderer(backend)
    for scene in scenes.values():
        renderer.render(scene)  # compile and upload
    times: dict[str, list[float]] = {label: [] for label in scenes}
    for _ in range(frames):
        for label, scene in scenes.items():
            started = time.perf_counter()
            renderer.render(scene)
            times[label].append(time.perf_counter() - started)
    return {label: statistics.median(values) for label, values in times.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--size", default="256x256")
    parser.add_argument("--segments", default="256x128")
    parser.add_argument("--backend", default=None)
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    segments = tuple(int(v) for v in args.segments.split("x"))
    sphere = meshes.sphere(1.0, (segments[0], segments[1]))
    rng = np.random.default_rng(0)
    painted = meshes.Mesh(sphere.positions, sphere.normals, sphere.faces, "painted",
                          sphere.shape, closed=True,
                          colors=np.hstack([rng.uniform(0, 1, (len(sphere.positions), 3)),
                                            np.ones((len(sphere.positions), 1))]))
    holes = Texture(checker=(16, 8), checker_colors=((1.0, 1.0, 1.0), (0.0, 0.0, 0.0)),
                    filter="nearest", srgb=False)
    base = Scene(camera=Camera(eye=(0.0, 0.5, 3.0), size=(width, height)),
                 lights=(Light(type="directional", direction=(1.0, 1.0, 1.0)),),
                 objects=(SceneObject(sphere, Material()),))
    obj = base.objects[0]
    cases = {
        "opaque": base,
        "vertex colours": replace(base, objects=(replace(obj, mesh=painted),)),
        "mask (opacity map)": replace(base, objects=(replace(obj, material=Material(
            opacity_texture=holes, alpha_mode="mask")),)),
        "blend (sorted per frame)": replace(base, objects=(replace(obj, material=Material(
            opacity=0.5, alpha_mode="blend")),)),
    }
    renderer = get_renderer(args.backend)
    print(f"{platform.processor() or platform.machine()}, backend {renderer.backend}: "
          f"sphere of {sphere.triangle_count} triangles at {width}x{height}, median of "
          f"{args.frames} frames\n")
    print("| case | ms per frame | x opaque |")
    print("|---|---|---|")
    medians = _medians(cases, args.frames, args.backend)
    for label, seconds in medians.items():
        print(f"| {label} | {1000 * seconds:.2f} | {seconds / medians['opaque']:.2f} |")
    positions = sphere.positions.astype(np.float64)
    sorts = []
    for _ in range(args.frames):
        started = time.perf_counter()
        back_to_front(positions, sphere.faces, base)
        sorts.append(time.perf_counter() - started)
    print(f"\ntriangle sort alone (pyshade.plan.draw_order.back_to_front): "
          f"{1000 * statistics.median(sorts):.2f} ms per frame")

if __name__ == "__main__":
    main()
