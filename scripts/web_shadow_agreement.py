"""The web page's shadow maps against the GL target's and exact shadows: per case of
tests/web/test_web_shadows.py and surface shading model, what that test bounds (the
shadow table in docs/web.md). Needs Chromium (Debian's chromium), Playwright and EGL.

    python scripts/web_shadow_agreement.py [--size 64x48]

Columns: the largest error where the GL target's lookup is unambiguous (away from edges
and shadow boundaries), the pixels lit differently there, the share of the reached
pixels the page shadows differently from exact shadows, and the same share for EGL's own
visibility (its surface outputs), the GL target's measure.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pyshade.reference import lighting as ref  # noqa: E402
from pyshade.reference.shadows import exact_visibility, shadowing_disagreement  # noqa: E402
from pyshade.render import Renderer  # noqa: E402
from pyshade.scene import Scene  # noqa: E402
from pyshade.web import write_page  # noqa: E402
from tests.support.browser import (  # noqa: E402
    SWIFTSHADER_SUBPIXEL_BITS,
    Browser,
    find_chromium,
)
from tests.support.shadow_check import shadow_agreement  # noqa: E402
from tests.web.test_web_shadows import CASES, SURFACE_KEYS, _scene  # noqa: E402


def gl_share(renderer: Renderer, scene: Scene) -> float:
    """EGL's shadowing disagreement with exact shadows (tests/features/test_shadows)."""
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.object_id is not None and frame.visibility is not None
    covered = frame.object_id > 0
    P = frame.position[covered].astype(np.float64)
    m = frame.normal[covered].astype(np.float64)
    light = next(light for light in scene.prepared().directed_lights() if light.casts_shadows)
    s = (np.broadcast_to(np.asarray(light.direction, float), P.shape)
         if light.type == "directional" else np.asarray(light.position) - P)
    reached = (ref.lambert(s, m) > 0) & (ref.spot_factor(light, s) > 0)
    return shadowing_disagreement(frame.visibility[covered],
                                  exact_visibility(scene, P, light), reached)[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="64x48")
    args = parser.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    executable = find_chromium()
    if executable is None:
        sys.exit("no chromium: install Debian's chromium or set PYSHADE_CHROMIUM")
    browser = Browser(executable)
    renderer = Renderer(backend="egl")
    print("| case | shading | max error, unambiguous (1/255) | lit differently | "
          "shadowed differently | EGL shadowed differently |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for case in CASES:
            scene = _scene(case).with_size(size)  # type: ignore[arg-type]
            page = browser.open(write_page(scene, folder), size)  # type: ignore[arg-type]
            for key, shading in SURFACE_KEYS.items():
                page.press(key)
                shaded = replace(scene, objects=tuple(replace(o, shading=shading)
                                                      for o in scene.objects))
                frame = renderer.render(shaded, surface_outputs=True)
                assert frame.visibility is not None
                found = shadow_agreement(page.pixels(), shaded, frame.visibility,
                                         SWIFTSHADER_SUBPIXEL_BITS)
                print(f"| {case} | {shading} | {found.max_error} | {found.lit_differently} "
                      f"of {found.reached} | {100 * found.share:.2f} % | "
                      f"{100 * gl_share(renderer, shaded):.2f} % |", flush=True)
    browser.close()


if __name__ == "__main__":
    main()
