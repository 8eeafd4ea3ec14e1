"""The gles300 variants in a real browser (headless Chromium, WebGL2 on SwiftShader)
against the NumPy twin: every shading model and light type, interior pixels within 1/255,
edges and lines within the suite's usual bounds (tests/support/reference_check.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyshade.compare import dilate, edge_pixels, neighbourhood_mismatches
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.render import Renderer
from pyshade.scene import load_scene
from pyshade.web import web_refusals, write_page

from ..conftest import SCENES
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.reference_check import check_image_against_reference
from ..support.shading import SURFACE_KEYS, shaded

SIZE = (64, 48)
# One scene per light type (directional, point with attenuation, spot), one with all three
# and several materials.
SCENE_NAMES = ["single_directional", "point_attenuated", "spot", "mixed_lights", "materials"]
# Barycentric edges are not GL's line rasterisation: a face seen edge-on (at a
# silhouette) covers no pixel centre, so its edges, which GL draws as lines, are missing.
# Stated bound: line pixels with no match within one pixel, as a share of the twin's line
# pixels (measured: at most 4.4 %, on single_directional's dense sphere).
MAX_UNMATCHED_BARYCENTRIC_FRACTION = 0.06



@pytest.mark.parametrize("name", SCENE_NAMES)
def test_every_shading_model_matches_the_twin_in_the_browser(browser: Browser, tmp_path: Path,
                                                              name: str) -> None:
    scene = load_scene(SCENES / f"{name}.toml").with_size(SIZE)
    assert web_refusals(scene) == []  # the page draws all of it
    page = browser.open(write_page(scene, tmp_path), SIZE)
    for key, shading in SURFACE_KEYS.items():
        page.press(key)  # the viewer's keys switch every object's shading model
        check_image_against_reference(page.pixels(), np.zeros(SIZE[::-1], bool),
                                      shaded(scene, shading), f"web-{name}-{shading}",
                                      SWIFTSHADER_SUBPIXEL_BITS)


@pytest.mark.parametrize("name", ["single_directional", "materials"])
def test_barycentric_wireframe_edges_lie_on_the_twins_lines(browser: Browser, tmp_path: Path,
                                                            name: str) -> None:
    scene = load_scene(SCENES / f"{name}.toml").with_size(SIZE)
    page = browser.open(write_page(scene, tmp_path), SIZE)
    page.press("1")
    image = page.pixels()
    reference = render_reference(shaded(scene, "wireframe"),
                                 subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    expected = to_unorm8(reference.color, scene.output_encoding)
    background = np.round(np.asarray(scene.background) * 255)
    ref_lines = reference.object_id > 0
    drawn = np.abs(image.astype(np.float64) - background).max(-1) > 0
    assert not (drawn & ~dilate(ref_lines)).any()  # nothing drawn away from an edge
    unmatched = neighbourhood_mismatches(image, expected) & dilate(ref_lines | drawn)
    assert unmatched.sum() <= MAX_UNMATCHED_BARYCENTRIC_FRACTION * ref_lines.sum(), (
        f"{int(unmatched.sum())} of {int(ref_lines.sum())} line pixels have no match within "
        "one pixel")


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_the_browser_draws_the_headless_renderers_pixels(browser: Browser, renderer: Renderer,
                                                         tmp_path: Path, shading: str) -> None:
    # Both held to the twin above; here to each other, away from the edges either
    # rasteriser's twin sees: they differ by no more than the twin snapped as each
    # snaps (4 subpixel bits in the browser, 8 in Mesa) differs from itself, plus 1/255.
    # (At 64 x 48 a highlight moves by a few 1/255 when its vertices move 1/32 pixel.)
    scene = shaded(load_scene(SCENES / "mixed_lights.toml").with_size(SIZE), shading)
    page = browser.open(write_page(scene, tmp_path), SIZE)
    drawn = page.pixels().astype(int)
    headless = renderer.render(scene).color.astype(int)
    edges = np.zeros(SIZE[::-1], bool)
    twins = []
    for bits in (SWIFTSHADER_SUBPIXEL_BITS, 8):
        reference = render_reference(scene, subpixel_bits=bits)
        twins.append(to_unorm8(reference.color, scene.output_encoding).astype(int))
        flat = np.where(reference.object_id > 0, reference.primitive_id, -1) \
            if shading == "flat" else None
        edges |= edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                             far=scene.camera.far, primitive_id=flat)
    assert (~edges).sum() > SIZE[0] * SIZE[1] // 2
    allowed = np.abs(twins[0] - twins[1]) + 1
    assert (np.abs(drawn - headless) <= allowed)[~edges].all()
