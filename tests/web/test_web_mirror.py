"""The planar mirror in the page: the reflection pass (every other object and light
reflected in the mirror's plane, cut at it by gl_ClipDistance through WebGL2's
WEBGL_clip_cull_distance) drawn into a float image the mirror's Phong variant reads per
pixel, against the twin with the GL target's bounds (tests/features/test_mirror.py:
check_against_reference, interior pixels within 1/255, edges of the scene and of the
reflection within the suite's share)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.scene import load_scene
from pyshade.viewer import controls
from pyshade.viewer.controls import SHADING_KEYS
from pyshade.web import web_refusals, write_page

from ..conftest import SCENES
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.cut_pass import check_reflection_pass_is_cut
from ..support.reference_check import check_image_against_reference

SIZE = (64, 48)


def test_the_mirror_scene_matches_the_twin_in_every_shading(browser: Browser,
                                                             tmp_path: Path) -> None:
    # scenes/mirror.toml: a floor mirror with Fresnel under a sphere, a Gouraud torus and
    # a cube half sunk into it (the reflection pass must cut its lower half away). Away
    # from Phong the mirror has no reflection, as `pyshade view` draws it.
    scene = load_scene(SCENES / "mirror.toml").with_size(SIZE)
    assert web_refusals(scene) == []  # the page draws all of it
    page = browser.open(write_page(scene, tmp_path), SIZE)
    for key in ("0", "2", "3", "4"):
        page.press(key)
        state = controls.ViewState(shading=SHADING_KEYS.get(key))
        check_image_against_reference(page.pixels(), np.zeros(SIZE[::-1], bool),
                                      controls.apply(scene, state), f"web-mirror-{key}",
                                      SWIFTSHADER_SUBPIXEL_BITS)


def test_the_mirror_reflects_what_stands_on_it(browser: Browser, tmp_path: Path) -> None:
    # Without the reflection pass the floor is far from the page where the sphere's
    # reflection lies; and orbited to another side, the page reflects for its new eye.
    scene = load_scene(SCENES / "mirror.toml").with_size(SIZE)
    page = browser.open(write_page(scene, tmp_path), SIZE)
    floor = scene.objects[0]
    plain = replace(scene, objects=(replace(floor, material=replace(
        floor.material, reflectivity=0.0)), *scene.objects[1:]))
    reference = render_reference(scene, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    unreflected = to_unorm8(render_reference(
        plain, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS).color).astype(int)
    on_floor = reference.object_id == 1
    shown = reference.reflection is not None and (
        reference.reflection.object_id[on_floor] > 0)
    assert np.any(shown)
    differs = np.abs(page.pixels().astype(int) - unreflected)[..., :3].max(-1)[on_floor]
    assert (differs[shown] > 8).mean() > 0.5
    page.page.mouse.move(20, 20)
    page.page.mouse.down()
    page.page.mouse.move(44, 26)  # orbit
    page.page.mouse.up()
    orbited = controls.apply(scene, controls.orbit_by(controls.ViewState(), scene, 24, 6))
    check_image_against_reference(page.pixels(), np.zeros(SIZE[::-1], bool), orbited,
                                  "web-mirror-orbited", SWIFTSHADER_SUBPIXEL_BITS)


# The mirror pass's float image, rows from the top, read from its framebuffer.
READ_MIRROR = """() => {
  const gl = window.pyshade.gl, [width, height] = [gl.drawingBufferWidth, gl.drawingBufferHeight];
  const pixels = new Float32Array(width * height * 4);
  gl.bindFramebuffer(gl.FRAMEBUFFER, window.pyshade.mirror.framebuffer);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, pixels);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return Array.from(pixels);
}"""


def test_the_reflection_pass_is_cut_at_the_mirror(browser: Browser, tmp_path: Path) -> None:
    # As the GL target's test_mirror: the cube is half sunk into the floor; reflected, its
    # lower half comes up in front of the mirror and would hide what the mirror shows,
    # unless clipped at the plane. The pass's float image against the twin's, cut and
    # uncut, with the GL target's bound (1e-3 on interior pixels, float colour).
    scene = load_scene(SCENES / "mirror.toml").with_size(SIZE)
    page = browser.open(write_page(scene, tmp_path), SIZE)
    image = np.flipud(np.asarray(page.page.evaluate(READ_MIRROR), np.float64).reshape(
        SIZE[1], SIZE[0], 4))
    mirrored, plane = scene.mirrored()
    cut = render_reference(mirrored, clip_plane=plane, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    uncut = render_reference(mirrored, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    check_reflection_pass_is_cut(image, cut, uncut)
