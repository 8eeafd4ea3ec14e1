"""What the page draws beyond plain shading, each against the NumPy twin in the browser
(interior pixels within 1/255, edges within the suite's usual bounds): vertex colours in
every surface shading model (flat lights each face with its corners' mean)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Transform, meshes
from pyshade.viewer.controls import SHADING_KEYS
from pyshade.web import web_refusals, write_page

from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.reference_check import check_image_against_reference
from ..support.vertex_colors import coloured

SIZE = (64, 48)
SURFACE_KEYS = {key: shading for key, shading in SHADING_KEYS.items() if shading != "wireframe"}


def _shaded(scene: Scene, shading: str) -> Scene:
    return replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))


def _check(browser: Browser, tmp_path: Path, scene: Scene, name: str) -> None:
    """Every surface shading model of ``scene``, switched by the page's keys, against the
    twin."""
    assert web_refusals(scene) == []  # the page draws all of it
    page = browser.open(write_page(scene, tmp_path), SIZE)
    for key, shading in SURFACE_KEYS.items():
        page.press(key)
        check_image_against_reference(page.pixels(), np.zeros(SIZE[::-1], bool),
                                      _shaded(scene, shading), f"web-{name}-{shading}",
                                      SWIFTSHADER_SUBPIXEL_BITS)


def _coloured_scene() -> Scene:
    material = Material(diffuse=(0.9, 0.8, 0.7), ambient=(0.3, 0.3, 0.4),
                        specular=(0.5, 0.5, 0.5), emission=(0.02, 0.0, 0.03))
    return Scene(
        camera=Camera(eye=(0.0, 0.8, 3.2), size=SIZE),
        lights=(Light(type="directional", direction=(1.0, 1.0, 1.0)),
                Light(type="point", position=(-1.5, 1.0, 2.0), diffuse=(0.5, 0.4, 0.6))),
        global_ambient=(0.2, 0.2, 0.2),
        objects=(
            SceneObject(coloured(meshes.sphere(0.8, (24, 12))), material,
                        Transform(translate=(-0.7, 0.0, 0.0))),
            SceneObject(coloured(meshes.torus(0.5, 0.2, (24, 12)), seed=5), material,
                        Transform(translate=(0.8, 0.0, 0.0), rotate=(60, 0, 0))),
        ))


def test_vertex_colours_match_the_twin(browser: Browser, tmp_path: Path) -> None:
    _check(browser, tmp_path, _coloured_scene(), "vertex-colours")

