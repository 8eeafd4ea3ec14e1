"""The web page against the NumPy twin: per scene and shading model, the largest
interior difference and the share of covered pixels mismatched on edges (the table in
docs/web.md). Needs Chromium (Debian's chromium) and Playwright.

    python scripts/web_agreement.py [--size 64x48] [--egl] [--only TEXT]

With --egl the EGL render at the same size is measured beside it; --only keeps the rows
whose label contains TEXT. Scenes with blended objects are measured as
tests/web/test_web_transparency.py holds them: every object's edges drawn alone and
opaque, against the twin that rounds after every layer as an 8-bit target does (the
float twin for sRGB output, which the page blends in a float target).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pyshade.compare import compare_edge_tolerant, edge_pixels  # noqa: E402
from pyshade.reference.image import render_reference  # noqa: E402
from pyshade.reference.lighting import to_unorm8  # noqa: E402
from pyshade.scene import Scene, load_scene  # noqa: E402
from pyshade.viewer.controls import SHADING_KEYS, ViewState, apply  # noqa: E402
from pyshade.web import write_page  # noqa: E402
from tests.support.blend_check import blended_edges  # noqa: E402
from tests.support.browser import (  # noqa: E402
    SWIFTSHADER_SUBPIXEL_BITS,
    Browser,
    find_chromium,
)
from tests.support.vertex_colors import coloured  # noqa: E402

SCENES = ["single_directional", "point_attenuated", "spot", "mixed_lights", "materials"]
# What the page draws beyond plain shading, each on one scene: (row label, scene file, how
# the scene is changed to show it).
FEATURES: list[tuple[str, str, Callable[[Scene], Scene]]] = [
    ("mixed_lights, sRGB output", "mixed_lights",
     lambda scene: replace(scene, output_encoding="srgb")),
    ("materials, vertex colours", "materials",
     lambda scene: replace(scene, objects=tuple(replace(o, mesh=coloured(o.mesh, seed=i))
                                                for i, o in enumerate(scene.objects)))),
    ("materials, vertex-coloured metals (k = 3/4 rho_s)", "materials",
     lambda scene: _coloured_metals(scene)),
    ("textured, bilinear (repeat, mirror, clamp)", "textured",
     lambda scene: replace(scene, objects=scene.objects[1:])),
    ("textured, the trilinear floor", "textured",
     lambda scene: replace(scene, objects=scene.objects[:1])),
    ("reflections (bilinear sky, Fresnel on the torus)", "reflections", lambda scene: scene),
    ("reflections, nearest", "reflections", lambda scene: _nearest_environment(scene)),
    ("planar mirror", "mirror", lambda scene: scene),
    ("transparency, floor untextured", "transparency", lambda scene: _untextured_floor(scene)),
    ("transparency, floor untextured, sRGB output", "transparency",
     lambda scene: replace(_untextured_floor(scene), output_encoding="srgb")),
]


def _shaded(scene: Scene, shading: str) -> Scene:
    # As controls.apply, and a mirror left without reflectivity no longer a mirror (the
    # renderer refuses a mirror of reflectivity 0).
    shaded = apply(scene, ViewState(shading=shading))  # type: ignore[arg-type]
    return replace(shaded, objects=tuple(
        replace(o, material=replace(o.material, mirror=False))
        if o.material.mirror and o.material.reflectivity == 0 else o
        for o in shaded.objects))


def _coloured_metals(scene: Scene) -> Scene:
    # Vertex colours reaching the highlight (Material.vertex_color_specular = k, as a
    # glTF metal's base x metallic): rho_s' = rho_s + k (c - 1).
    return replace(scene, objects=tuple(
        replace(o, mesh=coloured(o.mesh, seed=i), material=replace(
            o.material, vertex_color_specular=tuple(0.75 * s for s in o.material.specular)))
        for i, o in enumerate(scene.objects)))


def _nearest_environment(scene: Scene) -> Scene:
    assert scene.environment is not None
    return replace(scene, environment=replace(scene.environment, filter="nearest"))


def _untextured_floor(scene: Scene) -> Scene:
    # Its trilinear checker at grazing angles is texturing's row, not transparency's.
    floor = scene.objects[0]
    return replace(scene, objects=(replace(floor, material=replace(floor.material,
                                                                   texture=None)),
                                   *scene.objects[1:]))


def measure(image: np.ndarray, scene: Scene, subpixel_bits: int) -> tuple[float, float]:
    """(max interior difference in 1/255, edge mismatches / covered pixels) against the
    twin snapping vertices to ``subpixel_bits``."""
    blends = any(o.material.alpha_mode == "blend" for o in scene.objects)
    reference = render_reference(scene, subpixel_bits=subpixel_bits, fixed_point=blends
                                 and scene.output_encoding == "linear")
    expected = to_unorm8(reference.color, scene.output_encoding)
    flat = [i + 1 for i, o in enumerate(scene.objects) if o.shading == "flat"]
    faces = np.where(np.isin(reference.object_id, flat), reference.primitive_id, -1)
    edges = blended_edges(scene, subpixel_bits) if blends else edge_pixels(
        reference.object_id, reference.depth, near=scene.camera.near, far=scene.camera.far,
        primitive_id=faces)
    if reference.reflection is not None:
        # A mirror's pixels show the reflection pass: its silhouettes are edges there too.
        mirror = reference.object_id == scene.mirror_index() + 1  # type: ignore[operator]
        edges |= mirror & edge_pixels(reference.reflection.object_id,
                                      reference.reflection.depth, near=scene.camera.near,
                                      far=scene.camera.far)
    # A pixel under a blended surface alone is no object's in object_id: the share of a
    # blended scene is of the whole image, as the test states it.
    covered = np.ones(edges.shape, bool) if blends else reference.object_id > 0
    result = compare_edge_tolerant(image, expected, edges, covered)
    diff = np.abs(image.astype(np.float64) - expected.astype(np.float64))[..., :3].max(-1)
    return float(diff[~edges].max()), result.edge_mismatch_fraction


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="64x48")
    parser.add_argument("--egl", action="store_true")
    parser.add_argument("--only", default="")
    args = parser.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    executable = find_chromium()
    if executable is None:
        sys.exit("no chromium: install Debian's chromium or set PYSHADE_CHROMIUM")
    browser = Browser(executable)
    renderer = None
    if args.egl:
        from pyshade.render import Renderer
        renderer = Renderer(backend="egl")
    print("| scene | shading | max interior error (1/255) | edge mismatch share |"
          + (" EGL edge share |" if args.egl else ""))
    print("|---|---|---|---|" + ("---|" if args.egl else ""))
    with tempfile.TemporaryDirectory() as folder:
        cases = [(name, name, lambda scene: scene) for name in SCENES] + FEATURES
        for label, name, change in cases:
            if args.only not in label:
                continue
            scene = change(load_scene(ROOT / "scenes" / f"{name}.toml")).with_size(size)
            page = browser.open(write_page(scene, folder), size)  # type: ignore[arg-type]
            for key, shading in SHADING_KEYS.items():
                if shading == "wireframe":
                    continue
                page.press(key)
                # As the page's keys (and `pyshade view`'s) shade it: away from Phong, a
                # reflective object is drawn without its reflection.
                shaded = _shaded(scene, shading)
                interior, edges = measure(page.pixels(), shaded, SWIFTSHADER_SUBPIXEL_BITS)
                row = f"| {label} | {shading} | {interior:.0f} | {100 * edges:.2f} % |"
                if renderer is not None:
                    _, egl = measure(renderer.render(shaded).color, shaded, 8)
                    row += f" {100 * egl:.2f} % |"
                print(row, flush=True)
    browser.close()


if __name__ == "__main__":
    main()
