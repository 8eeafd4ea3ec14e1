"""What the page draws beyond plain shading, each against the NumPy twin in the browser
(interior pixels within 1/255, edges within the suite's usual bounds): vertex colours in
every surface shading model (flat lights each face with its corners' mean)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.scene import (
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    Texture,
    Transform,
    load_scene,
    meshes,
)
from pyshade.web import web_refusals, write_page

from ..conftest import SCENES
from ..features.test_textures import TRILINEAR_TOLERANCE, TRILINEAR_WORST
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.reference_check import check_image_against_reference
from ..support.shading import SURFACE_KEYS, shaded
from ..support.vertex_colors import coloured

SIZE = (64, 48)



def _check(browser: Browser, tmp_path: Path, scene: Scene, name: str) -> None:
    """Every surface shading model of ``scene``, switched by the page's keys, against the
    twin."""
    assert web_refusals(scene) == []  # the page draws all of it
    page = browser.open(write_page(scene, tmp_path), SIZE)
    for key, shading in SURFACE_KEYS.items():
        page.press(key)
        check_image_against_reference(page.pixels(), np.zeros(SIZE[::-1], bool),
                                      shaded(scene, shading), f"web-{name}-{shading}",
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




def _textured() -> Scene:
    return load_scene(SCENES / "textured.toml").with_size(SIZE)


def test_textures_match_the_twin(browser: Browser, tmp_path: Path) -> None:
    # textured.toml without its trilinear floor (below): bilinear checkers with repeat,
    # mirrored repeat (folded in GLSL) and clamp, tiled by scale.
    scene = _textured()
    scene = replace(scene, objects=tuple(o for o in scene.objects
                                         if o.material.texture is None
                                         or o.material.texture.filter != "trilinear"))
    assert len(scene.objects) == 3
    _check(browser, tmp_path, scene, "textures")


def test_material_maps_match_the_twin(browser: Browser, tmp_path: Path) -> None:
    scene = _textured()
    checker = Texture(checker=(6, 3), checker_colors=((0.3, 0.1, 0.0), (0.0, 0.05, 0.2)),
                      filter="nearest", wrap="mirror", scale=(1.5, 1.5))
    spots = Texture(checker=(4, 4), checker_colors=((1.0, 1.0, 1.0), (0.1, 0.1, 0.1)),
                    filter="bilinear")
    scene = replace(scene, objects=tuple(
        replace(o, material=replace(o.material, emission_texture=checker,
                                    specular_texture=spots))
        for o in scene.objects[1:]))
    _check(browser, tmp_path, scene, "maps")


# Trilinear: the browser picks mipmap levels from its own derivatives, as every GPU does
# (tests/features/test_textures.py states Mesa's bound). At 64 x 48 the receding floor
# spans many levels within few pixels, so more of them differ. Stated bound: never more
# than the suite's 12/255, and at most 8 % of the floor's pixels beyond 4/255 (measured:
# 5.4 %, worst 11/255, in Phong).
TRILINEAR_SHARE = 0.08


def test_trilinear_textures_keep_the_suites_trilinear_bound(browser: Browser,
                                                            tmp_path: Path) -> None:
    scene = _textured()
    scene = replace(scene, objects=scene.objects[:1])
    assert scene.objects[0].material.texture.filter == "trilinear"
    page = browser.open(write_page(scene, tmp_path), SIZE)
    reference = render_reference(scene, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    expected = to_unorm8(reference.color, scene.output_encoding).astype(int)
    floor = reference.object_id == 1
    error = np.abs(page.pixels().astype(int) - expected)[..., :3].max(-1)[floor]
    assert error.max() <= round(TRILINEAR_WORST * 255)
    assert (error > round(TRILINEAR_TOLERANCE * 255)).mean() <= TRILINEAR_SHARE
