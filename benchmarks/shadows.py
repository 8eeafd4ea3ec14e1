"""Shadow maps against exact shadows: disagreement per map resolution and filter.

    .venv/bin/python benchmarks/shadows.py [--size 128x96]

For the directional light of scenes/shadows.toml, a spot light and a point light (six
cube faces) over the same objects:
the pixels the light reaches (lambert > 0, inside the cone) whose shadowing differs
between the GPU's shadow map (visibility above or below 1/2) and the NumPy twin's exact
shadows (a ray from the point to the light against every triangle), per resolution and
filter, with the frame time of the shadowed render (median of 20, readback included).
"""

from __future__ import annotations

import argparse
import statistics
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from pyshade.reference import lighting as ref
from pyshade.reference.shadows import exact_visibility, shadowing_disagreement
from pyshade.render import Renderer
from pyshade.scene import Light, load_scene

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", default="128x96")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    base = load_scene(ROOT / "scenes" / "shadows.toml").with_size((width, height))
    spot = Light("spot", position=(-0.5, 2.5, 1.0), direction=(0.25, -1.0, -0.3),
                 spot_cutoff=40, diffuse=(0.9, 0.9, 1.0), casts_shadows=True)
    lamp = Light("point", position=(0.2, 1.6, 0.6), diffuse=(0.9, 0.9, 1.0),
                 casts_shadows=True)
    renderer = Renderer()
    print(f"scenes/shadows.toml at {width}x{height}\n")
    print("| light | map | filter | disagreeing pixels | share of lit pixels | frame ms |")
    print("|---|---|---|---|---|---|")
    for light in (base.lights[0], spot, lamp):
        scene = replace(base, lights=(light,))
        frame = renderer.render(scene, surface_outputs=True)
        assert frame.object_id is not None
        covered = frame.object_id > 0
        P = frame.position[covered].astype(np.float64)
        m = frame.normal[covered].astype(np.float64)
        s = (np.broadcast_to(np.asarray(light.direction, float), P.shape)
             if light.type == "directional" else np.asarray(light.position) - P)
        reached = (ref.lambert(s, m) > 0) & (ref.spot_factor(light, s) > 0)
        exact = exact_visibility(scene, P, light)
        for size in (256, 512, 1024, 2048):
            for filter_, kernel in (("none", 1), ("pcf", 3), ("pcf", 5)):
                setting = replace(scene, lights=(replace(light, shadow_map_size=size,
                                                         shadow_filter=filter_,
                                                         shadow_pcf=kernel),))
                shadowed = renderer.render(setting, surface_outputs=True)
                assert shadowed.visibility is not None
                count, share = shadowing_disagreement(shadowed.visibility[covered], exact,
                                                      reached)
                times = []
                for _ in range(20):
                    started = time.perf_counter()
                    renderer.render(setting)
                    times.append(time.perf_counter() - started)
                name = f"PCF {kernel}x{kernel}" if filter_ == "pcf" else "none"
                print(f"| {light.type} | {size} | {name} | {count} | {100 * share:.2f} % | "
                      f"{1000 * statistics.median(times):.2f} |")


if __name__ == "__main__":
    main()
