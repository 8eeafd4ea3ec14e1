"""Environment reflections in the page: the scene's environment as a float32 cube map,
looked up by the same reflection code (reflect the view about the normal, turn by the
environment's orientation, mix by the reflectivity, optionally Schlick's Fresnel), against
the twin with the GL target's bound (tests/features/test_reflections.py): a reflected
ray within rounding of a texel or face boundary may pick the neighbouring texel, so at
most 0.5 % of the covered pixels may differ by more than 1/255, edges aside (within the
suite's usual share)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.compare import compare_edge_tolerant, edge_pixels, write_failure_images
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.scene import Scene, scene_from_dict
from pyshade.viewer import controls
from pyshade.viewer.controls import SHADING_KEYS
from pyshade.web import web_refusals, write_page

from ..conftest import ARTIFACTS
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.reference_check import MAX_EDGE_FRACTION

SIZE = (64, 48)
# The GL target's bound: covered pixels off by more than 1/255 (test_reflections).
MAX_REFLECTION_MISMATCH = 0.005


def _scene(environment: object, fresnel: bool = False) -> Scene:
    """A chrome sphere, a gold torus (``fresnel``: Schlick's) and a matte cube."""
    return scene_from_dict({
        "camera": {"size": list(SIZE), "eye": [0, 0.5, 3]},
        "render": {"environment": environment},
        "lights": [{"type": "directional", "direction": [1, 1, 1]}],
        "objects": [
            {"mesh": "sphere", "radius": 0.7, "transform": {"translate": [-0.6, 0, 0]},
             "material": {"name": "chrome", "reflectivity": 0.8}},
            {"mesh": "torus", "radii": [0.5, 0.2], "transform": {"translate": [0.8, 0, 0],
                                                                 "rotate": [60, 0, 0]},
             "material": {"name": "gold", "reflectivity": 0.3, "reflect_fresnel": fresnel}},
            {"mesh": "cube", "size": 0.5, "transform": {"translate": [0.1, -0.5, -0.8]},
             "material": {"name": "red plastic"}},
        ]})


def _check(drawn: np.ndarray, scene: Scene, name: str) -> float:
    """The share of covered pixels beyond 1/255 off edges; asserts the bounds."""
    reference = render_reference(scene, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    expected = to_unorm8(reference.color, scene.output_encoding)
    flat = [i + 1 for i, o in enumerate(scene.objects) if o.shading == "flat"]
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far, primitive_id=np.where(
                            np.isin(reference.object_id, flat), reference.primitive_id, -1))
    covered = reference.object_id > 0
    result = compare_edge_tolerant(drawn, expected, edges, covered)
    share = result.interior_mismatches / covered.sum()
    if share > MAX_REFLECTION_MISMATCH or result.edge_mismatch_fraction > MAX_EDGE_FRACTION:
        write_failure_images(ARTIFACTS, name, drawn, expected, result.comparison)
    assert share <= MAX_REFLECTION_MISMATCH, result.summary()
    assert result.edge_mismatch_fraction <= MAX_EDGE_FRACTION, result.summary()
    return float(share)


@pytest.mark.parametrize(("environment", "fresnel"), [
    ({"filter": "nearest", "size": 64}, False), ({"filter": "nearest", "size": 64}, True),
    ({"filter": "nearest", "size": 64, "rotate": [0, 0, 90]}, False), ("sky", True)],
    ids=["nearest", "nearest-fresnel", "rotated", "bilinear-fresnel"])
def test_reflections_match_the_twin(browser: Browser, tmp_path: Path, environment: object,
                                    fresnel: bool) -> None:
    scene = _scene(environment, fresnel)
    assert web_refusals(scene) == []  # the page draws all of it
    page = browser.open(write_page(scene, tmp_path), SIZE)
    drawn = page.pixels()
    _check(drawn, scene, f"web-reflections-{environment}-{fresnel}")
    # ... and the environment really shows: without it the twin is far from the page.
    plain = replace(scene, objects=tuple(
        replace(o, material=replace(o.material, reflectivity=0.0)) for o in scene.objects))
    unreflected = to_unorm8(render_reference(plain, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS
                                             ).color).astype(int)
    reflective = render_reference(scene, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS
                                  ).object_id == 1
    assert (np.abs(drawn.astype(int) - unreflected)[..., :3].max(-1)[reflective] > 12).mean() \
        > 0.5


def test_other_shading_keys_drop_reflections_as_pyshade_view_does(browser: Browser,
                                                                  tmp_path: Path) -> None:
    # Reflections are looked up per fragment: flat and Gouraud draw the objects without.
    scene = _scene({"filter": "nearest", "size": 64}, True)
    page = browser.open(write_page(scene, tmp_path), SIZE)
    for key, shading in SHADING_KEYS.items():
        if shading == "wireframe":
            continue
        page.press(key)
        expected = controls.apply(scene, controls.ViewState(shading=shading))
        _check(page.pixels(), expected, f"web-reflections-{shading}")
