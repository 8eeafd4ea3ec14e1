"""Vertex colours in a metal's highlight in the page (Material.vertex_color_specular: a
glTF metal's COLOR_0 reaches rho_s' = rho_s + k (c - 1), k = base x metallic): the
variant with PYSHADE_WITH_VERTEX_COLORED_SPECULAR and u_vertex_color_specular set per
object from the payload, held to the twin in flat, Gouraud and Phong shading (interior
pixels within 1/255, edges within the suite's usual bounds)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from pyshade.plan import features_for
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.scene import Scene
from pyshade.web import web_refusals, write_page
from pyshade.web.payload import scene_payload

from ..features.test_vertex_colored_specular import _scene
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.reference_check import check_image_against_reference
from ..support.shading import SURFACE_KEYS

SIZE = (64, 48)
# Where the coloured highlight and the classic one (k = 0) differ by more than this, the
# page's pixel tells which rule it drew: far beyond the 1/255 the check allows.
TELLING = 4 / 255


def _classic(scene: Scene) -> Scene:
    """``scene`` with k = 0: the classic rule, which leaves rho_s alone (what the page
    draws if u_vertex_color_specular is never set: an unset uniform reads 0)."""
    return replace(scene, objects=tuple(
        replace(o, material=replace(o.material, vertex_color_specular=(0.0, 0.0, 0.0)))
        for o in scene.objects))


def _twin(scene: Scene) -> np.ndarray:
    reference = render_reference(scene, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    return to_unorm8(reference.color, scene.output_encoding)[..., :3].astype(np.float64)


def test_the_payload_carries_k_and_the_variants_add_its_term() -> None:
    scene = _scene("phong")
    assert web_refusals(scene) == []  # the note "vertex colours in a metal's highlight" is gone
    payload = scene_payload(scene, SIZE)
    for obj, drawn in zip(scene.objects, payload["objects"], strict=True):
        assert features_for(scene, obj).vertex_colored_specular
        np.testing.assert_allclose(drawn["u_vertex_color_specular"],
                                   obj.material.vertex_color_specular)
        for shading in ("flat", "gouraud", "phong"):
            # Flat and Gouraud light in the vertex stage, Phong in the fragment stage.
            stages = drawn["variants"][shading]["vertex"] + drawn["variants"][shading]["fragment"]
            assert "#define PYSHADE_WITH_VERTEX_COLORED_SPECULAR" in stages, shading
            assert "uniform vec3 u_vertex_color_specular;" in stages, shading


def test_vertex_coloured_metals_match_the_twin(browser: Browser, tmp_path: Path) -> None:
    scene = _scene("phong").with_size(SIZE)
    page = browser.open(write_page(scene, tmp_path), SIZE)
    for key, shading in SURFACE_KEYS.items():
        page.press(key)
        shaded = _scene(shading).with_size(SIZE)
        drawn = page.pixels()
        check_image_against_reference(drawn, np.zeros(SIZE[::-1], bool), shaded,
                                      f"web-vertex-colored-specular-{shading}",
                                      SWIFTSHADER_SUBPIXEL_BITS)
        # The check can tell the two rules apart: many pixels where they differ by more
        # than it allows, and there the page drew the coloured one.
        expected, classic = _twin(shaded), _twin(_classic(shaded))
        telling = np.abs(expected - classic).max(-1) > TELLING * 255
        assert telling.sum() > 100, shading
        error = np.abs(drawn[..., :3].astype(np.float64) - expected).max(-1)[telling]
        assert np.median(error) <= 1, shading
