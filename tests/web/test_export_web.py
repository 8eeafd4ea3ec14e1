"""`pyshade export-web`: the page is self-contained, its first frame (a screenshot of the
page) is the twin's image at the scene's size, and its keys and mouse do what `pyshade
view`'s do (pyshade.viewer.controls), checked against the twin of the scene they make."""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.cli import main
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.scene import Scene, load_scene
from pyshade.scene.assets import load_asset
from pyshade.scene.assets.compose import asset_scene
from pyshade.viewer import controls
from pyshade.web import write_page

from ..conftest import ROOT, SCENES
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.reference_check import check_image_against_reference

SIZE = (64, 48)


def _export(tmp_path: Path, name: str, *extra: str) -> Path:
    assert main(["export-web", str(SCENES / f"{name}.toml"), "-o", str(tmp_path),
                 "--size", f"{SIZE[0]}x{SIZE[1]}", *extra]) == 0
    return tmp_path / "index.html"


def _check(image: np.ndarray, scene: Scene, name: str) -> None:
    check_image_against_reference(image, np.zeros(SIZE[::-1], bool), scene, name,
                                  SWIFTSHADER_SUBPIXEL_BITS)


def test_the_page_needs_no_network(tmp_path: Path, browser: Browser) -> None:
    path = _export(tmp_path, "materials")
    text = path.read_text()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", text)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["index.html"]
    requests: list[str] = []
    page = browser.open(path, SIZE, on_request=requests.append)
    assert [url for url in requests if not url.startswith("file:")] == []
    assert page.page.evaluate("document.getElementById('pyshade-help').hidden")


def test_the_first_frame_is_the_twins_image_at_the_scenes_size(tmp_path: Path,
                                                               browser: Browser) -> None:
    scene = load_scene(SCENES / "materials.toml").with_size(SIZE)
    page = browser.open(_export(tmp_path, "materials"), SIZE)
    drawn = page.pixels()
    _check(drawn, scene, "web-export-first-frame")
    # A screenshot of the page is the canvas, with no overlay: the drawn pixels where the
    # objects are (the background's alpha shows the page's black behind it).
    shot = page.screenshot()
    assert shot.shape[:2] == (SIZE[1], SIZE[0])
    reference = render_reference(scene, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    covered = reference.object_id > 0
    assert np.abs(shot[covered].astype(int) - drawn[covered][:, :3]).max() <= 1
    page.press("?")  # the key help, only on demand
    assert not page.page.evaluate("document.getElementById('pyshade-help').hidden")
    assert (page.screenshot() != shot).any()


@pytest.mark.parametrize("keys", [["F1"], ["F2", "3"], ["2", "F3", "F1"]])
def test_keys_switch_shading_and_lights_as_pyshade_view(tmp_path: Path, browser: Browser,
                                                        keys: list[str]) -> None:
    scene = load_scene(SCENES / "mixed_lights.toml").with_size(SIZE)
    page = browser.open(_export(tmp_path, "mixed_lights"), SIZE)
    state = controls.ViewState()
    for key in keys:
        page.press(key)
        state, _ = controls.press(state, key, scene)
    _check(page.pixels(), controls.apply(scene, state), f"web-keys-{'-'.join(keys)}")
    page.press("R")  # back to the scene as written
    _check(page.pixels(), scene, "web-keys-reset")


def test_orbit_pan_and_zoom_follow_pyshade_views_camera(tmp_path: Path,
                                                        browser: Browser) -> None:
    scene = load_scene(SCENES / "materials.toml").with_size(SIZE)
    page = browser.open(_export(tmp_path, "materials"), SIZE)
    mouse = page.page.mouse
    mouse.move(30, 20)
    mouse.down()
    mouse.move(40, 26)  # left drag: orbit
    mouse.up()
    mouse.move(30, 20)
    mouse.down(button="right")
    mouse.move(26, 22, steps=1)  # right drag: pan
    mouse.up(button="right")
    mouse.wheel(0, -100)  # one step up: closer
    state = controls.orbit_by(controls.ViewState(), scene, 10, 6)
    state = controls.pan_by(state, scene, -4, 2, SIZE[1])
    state = controls.zoom_by(state, scene, 1)
    page.page.wait_for_function("window.pyshade.frames >= 4")
    expected = controls.apply(scene, state)
    camera = page.page.evaluate("window.pyshade.camera()")
    np.testing.assert_allclose(camera["eye"], expected.camera.eye, atol=1e-9)
    np.testing.assert_allclose(camera["target"], expected.camera.target, atol=1e-9)
    _check(page.pixels(), expected, "web-orbit")


def test_export_web_names_what_the_page_does_not_draw(tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]
                                                      ) -> None:
    # Lit wireframe edges are drawn in polygon-line mode, which ES 3.00 lacks (the planar
    # mirror, refused here before, is drawn now: test_web_mirror.py).
    text = (SCENES / "single_directional.toml").read_text()
    scene = tmp_path / "lit_edges.toml"
    scene.write_text(text.replace('mesh = "sphere"',
                                  'mesh = "sphere"\nshading = "wireframe"\nlit_edges = true'))
    assert main(["export-web", str(scene), "-o", str(tmp_path / "site"), "--size",
                 f"{SIZE[0]}x{SIZE[1]}", "--explain"]) == 0
    captured = capsys.readouterr()
    assert "not drawn by the gles300 target: lit wireframe edges (drawn in polygon-line " \
           "mode" in captured.out
    assert "pyshade: warning: the web page does not draw lit wireframe edges" in captured.err



def test_a_mesh_file_exports_as_pyshade_render_frames_it(tmp_path: Path,
                                                          browser: Browser) -> None:
    model = ROOT / "tests" / "assets" / "ball.stl"
    assert main(["export-web", str(model), "-o", str(tmp_path), "--size",
                 f"{SIZE[0]}x{SIZE[1]}", "--shading", "flat", "--azimuth", "30"]) == 0
    scene = asset_scene(load_asset(model), SIZE, 30.0, None, "flat")
    assert scene.output_encoding == "srgb"  # model files are written sRGB
    page = browser.open(tmp_path / "index.html", SIZE)
    _check(page.pixels(), scene, "web-export-stl")


@pytest.mark.parametrize("shading", ["wireframe", "phong"])
def test_an_srgb_scene_comes_out_encoded_as_pyshade_render_writes_it(
        tmp_path: Path, browser: Browser, shading: str) -> None:
    # The encoding pass runs over the whole image: the background, the faces and, in
    # wireframe, the edges over their depth-only fill.
    source = load_scene(SCENES / "mixed_lights.toml")
    scene = replace(source, output_encoding="srgb").with_size(SIZE)
    scene = replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))
    drawn = browser.open(write_page(scene, tmp_path, SIZE), SIZE).pixels()
    _check(drawn, scene, f"web-srgb-{shading}")
    # Not the linear image: the encoding happened (every mid-tone rises, by up to 55 / 255).
    reference = render_reference(scene, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    linear = to_unorm8(reference.color, "linear")
    assert (drawn[..., :3].astype(int) - linear[..., :3]).max() > 30



def test_an_image_texture_is_decoded_as_pyshade_render_decodes_it(tmp_path: Path,
                                                                  browser: Browser) -> None:
    # BoxTextured.glb embeds its image: sRGB texels, decoded by the GPU before filtering,
    # in a model written sRGB. Bilinear here: its trilinear sampler is held to the suite's
    # trilinear bound in test_web_features.py.
    scene = asset_scene(load_asset(ROOT / "tests" / "assets" / "BoxTextured.glb"), SIZE,
                        30.0, None, "phong")
    obj = scene.objects[0]
    assert obj.material.texture is not None and obj.material.texture.srgb
    texture = replace(obj.material.texture, filter="bilinear")
    scene = replace(scene, objects=(replace(obj, material=replace(obj.material,
                                                                  texture=texture)),))
    _check(browser.open(write_page(scene, tmp_path, SIZE), SIZE).pixels(), scene,
           "web-image-texture")
