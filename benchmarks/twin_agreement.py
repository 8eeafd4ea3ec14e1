"""How closely the GPU matches the NumPy twin, scene by scene and shading model by model.

    .venv/bin/python benchmarks/twin_agreement.py [--backend egl|osmesa] [--size WxH]

Prints a Markdown table: interior pixels off by more than 1/255 (must be 0), edge pixels
off (as a share of covered pixels), line pixels without a match within one pixel, and
the reference rasteriser's time for the image (median of 3).
"""

from __future__ import annotations

import argparse
import statistics
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from pyshade.compare import (
    compare_edge_tolerant,
    dilate,
    edge_pixels,
    neighbourhood_mismatches,
)
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.render import get_renderer
from pyshade.scene import Scene, load_scene

SCENES = Path(__file__).resolve().parent.parent / "scenes"
NAMES = ["single_directional", "point_attenuated", "spot", "mixed_lights", "interpenetrating",
         "materials", "showcase"]


def measure(scene: Scene, backend: str) -> tuple[int, float, float, float]:
    frame = get_renderer(backend).render(scene, surface_outputs=True)
    assert frame.object_id is not None
    times = []
    for _ in range(3):
        started = time.perf_counter()
        reference = render_reference(scene)
        times.append(time.perf_counter() - started)
    expected = to_unorm8(reference.color)
    wire_ids = [i + 1 for i, o in enumerate(scene.objects) if o.shading == "wireframe"]
    lines = np.isin(reference.object_id, wire_ids)
    zone = dilate(lines | np.isin(frame.object_id, wire_ids))
    flat_ids = [i + 1 for i, o in enumerate(scene.objects) if o.shading == "flat"]
    faces = np.where(np.isin(reference.object_id, flat_ids), reference.primitive_id, -1)
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far, primitive_id=faces)
    result = compare_edge_tolerant(frame.color, expected, edges & ~zone,
                                   (reference.object_id > 0) & ~zone, mask=~zone)
    unmatched = (neighbourhood_mismatches(frame.color, expected) & zone).sum()
    line_share = unmatched / lines.sum() if lines.any() else 0.0
    return (result.interior_mismatches, result.edge_mismatch_fraction, float(line_share),
            statistics.median(times))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--backend", default="egl")
    parser.add_argument("--size", default="256x256")
    args = parser.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    print(f"backend {args.backend}, {size[0]}x{size[1]}\n")
    print("| scene | shading | triangles | interior off | edge off (% covered) "
          "| lines unmatched | reference time |")
    print("|---|---|---|---|---|---|---|")
    for name in NAMES:
        base = load_scene(SCENES / f"{name}.toml").with_size(size)  # type: ignore[arg-type]
        triangles = sum(o.mesh.triangle_count for o in base.objects)
        for shading in ("wireframe", "flat", "gouraud", "phong"):
            scene = replace(base, objects=tuple(replace(o, shading=shading)
                                                for o in base.objects))
            interior, edge, line, seconds = measure(scene, args.backend)
            print(f"| {name} | {shading} | {triangles} | {interior} | {100 * edge:.3f} | "
                  f"{100 * line:.2f} % | {seconds:.2f} s |")


if __name__ == "__main__":
    main()
