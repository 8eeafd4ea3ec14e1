"""Shadow maps in the page: each shadow-casting light's depth pass drawn in the browser
as `pyshade render` draws it (a point light's six faces as tiles of one depth texture),
looked up by the same sampler2DShadow code with the same bias and PCF kernel.

Held as the GL target is (tests/support/shadow_check.py): the lighting against the
twin given the GL target's own visibility where that is unambiguous, and the shadowing
against exact shadows, each with the GL target's bound for the default maps
(DEFAULT_BOUND, a share of the pixels the light reaches). Lit differently, where both
lookups would be unambiguous, are only pixels whose self-shadowing differs between the
two GPUs' maps (rasterised at 4 and 8 subpixel bits, with their own polygon-offset
units): with a 5 x 5 kernel a curved surface's own taps shadow it a little near its
terminator, differently on each."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import numpy.typing as npt
import pytest

from pyshade.render import Renderer
from pyshade.scene import Light, Scene, load_scene
from pyshade.web import web_refusals, write_page

from ..conftest import SCENES
from ..features.test_shadows import DEFAULT_BOUND, LAMP
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.shading import SURFACE_KEYS, shaded
from ..support.shadow_check import shadow_agreement

SIZE = (64, 48)
SPOT = Light("spot", position=(-0.5, 2.5, 1.0), direction=(0.25, -1.0, -0.3), spot_cutoff=40,
             diffuse=(0.9, 0.9, 1.0), casts_shadows=True, shadow_filter="none")


def _scene(case: str) -> Scene:
    scene = load_scene(SCENES / "shadows.toml").with_size(SIZE)
    key = scene.lights[0]
    if case == "spot, unfiltered":
        return replace(scene, lights=(SPOT,))
    if case == "point":
        return replace(scene, lights=(LAMP,))
    if case == "two maps, PCF 5 x 5":
        # A fill light first (no map), then the key light split in two identical casting
        # halves: maps 0 and 1 belong to lights 1 and 2 and see the same visibility.
        half = replace(key, diffuse=tuple(c / 2 for c in key.diffuse),
                       specular=tuple(c / 2 for c in key.specular), shadow_pcf=5)
        fill = Light("directional", direction=(-1.0, 0.5, 1.0), diffuse=(0.2, 0.2, 0.25))
        return replace(scene, lights=(fill, half, half))
    return scene



CASES = ["directional", "spot, unfiltered", "point", "two maps, PCF 5 x 5"]


@pytest.fixture(scope="module")
def drawn(browser: Browser, tmp_path_factory: pytest.TempPathFactory
          ) -> dict[tuple[str, str], npt.NDArray[np.uint8]]:
    """Each case's page loaded once, its image after each surface shading key: the same
    images are held to both GL backends' visibility."""
    images = {}
    for case in CASES:
        scene = _scene(case)
        assert web_refusals(scene) == []  # the page draws all of it
        page = browser.open(write_page(scene, tmp_path_factory.mktemp("page")), SIZE)
        for key, shading in SURFACE_KEYS.items():
            page.press(key)
            images[case, shading] = page.pixels()
        page.page.close()
    return images


@pytest.mark.parametrize("case", CASES)
def test_shadow_maps_match_the_gl_targets_shadows(
        drawn: dict[tuple[str, str], npt.NDArray[np.uint8]], renderer: Renderer,
        case: str) -> None:
    for shading in SURFACE_KEYS.values():
        scene = shaded(_scene(case), shading)
        frame = renderer.render(scene, surface_outputs=True)
        assert frame.visibility is not None and (frame.visibility < 0.5).any()  # shadows
        found = shadow_agreement(drawn[case, shading], scene, frame.visibility,
                                 SWIFTSHADER_SUBPIXEL_BITS)
        name = f"{case}, {shading}: {found}"
        assert found.lit_differently <= DEFAULT_BOUND * found.reached, name
        assert found.share <= DEFAULT_BOUND, name
        assert found.read_share > 0.5, name  # most of the lit image is measured
