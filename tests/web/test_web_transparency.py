"""Transparency in the page, against the twin drawn in the same order with the same blend
(pyshade.plan.draw_order): opaque and masked objects first, blended ones back to front by
object and by face, C = a C_src + (1 - a) C_dst, A = a + (1 - a) A_dst, no depth writes;
opacity maps and vertex alpha; "mask" discards below the cut-off. The bounds are the GL
target's (tests/features/test_transparency.py): a linear scene is drawn, as `pyshade
render` draws it, into an 8-bit target that rounds after every layer (within 2/255 of
the twin that rounds the same way); an sRGB one into a float target then encoded (within
1/255 of the float twin); edges within 1 % of the image."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from pyshade.plan.draw_order import draw_order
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
from pyshade.viewer import controls
from pyshade.web import web_refusals, write_page

from ..conftest import SCENES
from ..support.blend_check import check_blended_image
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser, ShownPage
from ..support.shading import SURFACE_KEYS, shaded
from ..support.vertex_colors import coloured

SIZE = (64, 48)
BACKGROUND = (0.1, 0.2, 0.3, 0.25)
# The GL target's bounds: an 8-bit target rounds each layer and its blend unit rounds in
# fixed point (2/255); a float target blends exactly (1/255, the final rounding).
EIGHT_BIT_LEVELS = 2
FLOAT_LEVELS = 1


def _scene(mode: str) -> Scene:
    """An opaque cube behind a vertex-coloured sphere (alpha varying per vertex, opacity
    0.8, ``mode``), a blended torus that overlaps itself, and a plane cut by a checker
    opacity map at 0.5."""
    holes = Texture(checker=(4, 4), checker_colors=((1.0, 1.0, 1.0), (0.2, 0.2, 0.2)),
                    filter="nearest", srgb=False)
    return Scene(
        camera=Camera(eye=(0.0, 0.6, 3.4), size=SIZE),
        lights=(Light(type="directional", direction=(1.0, 1.0, 1.0)),
                Light(type="point", position=(-1.5, 1.0, 2.0), diffuse=(0.5, 0.4, 0.6))),
        global_ambient=(0.15, 0.15, 0.15), background=BACKGROUND,
        objects=(
            SceneObject(coloured(meshes.sphere(0.6, (24, 12)), alpha=None),
                        Material(diffuse=(0.9, 0.9, 0.9), opacity=0.8,
                                 alpha_mode=mode),  # type: ignore[arg-type]
                        Transform(translate=(-0.6, 0.0, 0.3)), name="coloured sphere"),
            SceneObject(meshes.torus(0.45, 0.15, (32, 12)),
                        Material(diffuse=(0.2, 0.5, 0.9), opacity=0.5, alpha_mode="blend"),
                        Transform(translate=(0.7, 0.1, 0.4), rotate=(60, 0, 0)),
                        name="blended torus"),
            SceneObject(meshes.cube(1.0), Material(diffuse=(0.7, 0.7, 0.2)),
                        Transform(translate=(0.0, -0.1, -1.2), rotate=(10, 30, 0)),
                        name="opaque cube"),
            SceneObject(meshes.plane((1.0, 1.0)),
                        Material(diffuse=(0.9, 0.3, 0.3), opacity_texture=holes,
                                 alpha_mode="mask", alpha_cutoff=0.5),
                        Transform(translate=(0.1, -0.3, 0.9), rotate=(70, 0, 0)),
                        name="masked plane"),
        ))



def _open(browser: Browser, tmp_path: Path, scene: Scene) -> ShownPage:
    assert web_refusals(scene) == []  # the page draws all of it
    return browser.open(write_page(scene, tmp_path), SIZE)


@pytest.mark.parametrize("mode", ["blend", "mask"])
def test_transparency_in_every_shading_model_matches_the_twin(browser: Browser,
                                                               tmp_path: Path,
                                                               mode: str) -> None:
    scene = _scene(mode)
    # Scene order is not drawing order: the cube is drawn first, the blended ones after.
    assert draw_order(scene)[0] == (2 if mode == "blend" else 0)
    page = _open(browser, tmp_path, scene)
    for key, shading in SURFACE_KEYS.items():
        page.press(key)
        check_blended_image(page.pixels(), shaded(scene, shading), f"web-{mode}-{shading}",
                            subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS, fixed_point=True,
                            levels=EIGHT_BIT_LEVELS)


def test_blending_into_the_float_target_of_srgb_output_matches_the_float_twin(
        browser: Browser, tmp_path: Path) -> None:
    scene = replace(_scene("blend"), output_encoding="srgb")
    page = _open(browser, tmp_path, scene)
    for key, shading in SURFACE_KEYS.items():
        page.press(key)
        check_blended_image(page.pixels(), shaded(scene, shading), f"web-blend-srgb-{shading}",
                            subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS, fixed_point=False,
                            levels=FLOAT_LEVELS)


def test_blended_objects_resort_when_the_view_orbits(browser: Browser,
                                                     tmp_path: Path) -> None:
    # Orbited, the eye has moved: the page sorts objects and faces again for it, as the
    # renderer sorts for the orbited camera.
    scene = _scene("blend")
    page = _open(browser, tmp_path, scene)
    page.page.mouse.move(20, 20)
    page.page.mouse.down()
    page.page.mouse.move(60, 24)  # orbit by 40 pixels sideways, 4 down
    page.page.mouse.up()
    orbited = controls.apply(scene, controls.orbit_by(controls.ViewState(), scene, 40, 4))
    check_blended_image(page.pixels(), orbited, "web-blend-orbited",
                        subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS, fixed_point=True,
                        levels=EIGHT_BIT_LEVELS)


def test_the_transparency_scene_matches_the_twin(browser: Browser, tmp_path: Path) -> None:
    # scenes/transparency.toml: a PLY torus's 8-bit vertex colours, a blended glass
    # sphere and pane, a two-sided card cut by its opacity map. The floor untextured, as
    # the GL target's test has it: its trilinear checker is texturing's to test.
    scene = load_scene(SCENES / "transparency.toml").with_size(SIZE)
    floor = scene.objects[0]
    scene = replace(scene, objects=(replace(floor, material=replace(floor.material,
                                                                    texture=None)),
                                    *scene.objects[1:]))
    page = _open(browser, tmp_path, scene)
    check_blended_image(page.pixels(), scene, "web-transparency-scene",
                        subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS, fixed_point=True,
                        levels=EIGHT_BIT_LEVELS)
