"""The notebook widget (anywidget): its JavaScript is the page's viewer, run here in the
browser through anywidget's render hook with a stand-in for the widget model; the camera
the user orbits to comes back into Python and renders as the twin draws it."""

from __future__ import annotations

import base64
import json
from dataclasses import replace

import numpy as np
import pytest

import pyshade
from pyshade.scene import load_scene
from pyshade.viewer import controls
from pyshade.web.viewer_source import viewer_script

from ..conftest import SCENES
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser
from ..support.reference_check import check_image_against_reference

pytest.importorskip("anywidget", reason="the widget needs anywidget (pip install "
                    "'pyshade[notebook]')")
SIZE = (64, 48)
# anywidget's side of a widget: a model with get / set / save_changes, an element; the
# module loaded from a blob URL as the notebook front end loads it.
RENDER = """async ({ esm, state }) => {
  const model = { state, saved: 0, get(name) { return this.state[name]; },
                  set(name, value) { this.state[name] = value; },
                  save_changes() { this.saved++; } };
  window.model = model;
  const url = URL.createObjectURL(new Blob([esm], { type: "text/javascript" }));
  const widget = (await import(url)).default;
  const el = document.createElement("div");
  document.body.style.margin = "0";
  document.body.append(el);
  widget.render({ model, el });
  window.viewer = el.pyshade;
  return el.pyshade ? el.pyshade.error : "no viewer";
}"""


def test_show_interactive_gives_the_viewer_widget(capsys: pytest.CaptureFixture[str]) -> None:
    scene = load_scene(SCENES / "materials.toml")
    widget = pyshade.show(scene, interactive=True, size=SIZE)
    assert "not in a notebook" in capsys.readouterr().out
    assert widget._esm.startswith(viewer_script())  # the page's viewer, the same text
    assert widget.scene["size"] == list(SIZE)
    assert widget.camera == {"eye": list(scene.camera.eye),
                             "target": list(scene.camera.target), "up": list(scene.camera.up)}
    widget.camera = {"eye": [0.0, 4.0, 0.5], "target": [0.0, 0.0, 0.0], "up": [0.0, 1.0, 0.0]}
    seen = widget.viewed_scene().camera
    assert (seen.eye, seen.target, seen.size) == ((0.0, 4.0, 0.5), (0.0, 0.0, 0.0),
                                                  scene.camera.size)


def test_the_widget_draws_the_twin_and_hands_back_the_orbited_camera(browser: Browser) -> None:
    scene = load_scene(SCENES / "materials.toml").with_size(SIZE)
    widget = pyshade.show(scene, interactive=True)
    page = browser.new_page(SIZE)
    state = {"scene": widget.scene, "camera": widget.camera, "key_help": widget.key_help}
    assert page.evaluate(RENDER, {"esm": widget._esm, "state": state}) is None

    def pixels() -> np.ndarray:
        raw = base64.b64decode(page.evaluate("window.viewer.readPixels()"))
        return np.frombuffer(raw, np.uint8).reshape(SIZE[1], SIZE[0], 4).copy()

    check_image_against_reference(pixels(), np.zeros(SIZE[::-1], bool), scene,
                                  "web-widget-first", SWIFTSHADER_SUBPIXEL_BITS)
    page.mouse.move(20, 20)
    page.mouse.down()
    page.mouse.move(32, 14)  # orbit
    page.mouse.up()
    page.mouse.click(20, 20)  # the canvas takes the keyboard
    page.keyboard.press("2")  # flat, as `pyshade view`'s key
    assert page.evaluate("window.model.saved") >= 2
    widget.camera = json.loads(json.dumps(page.evaluate("window.model.state.camera")))
    expected = controls.apply(scene, controls.orbit_by(controls.ViewState(), scene, 12, -6))
    np.testing.assert_allclose(widget.camera["eye"], expected.camera.eye, atol=1e-9)
    # The view reached in the browser, rendered from Python: the twin of viewed_scene().
    viewed = widget.viewed_scene()
    flat = replace(viewed, objects=tuple(replace(o, shading="flat") for o in viewed.objects))
    check_image_against_reference(pixels(), np.zeros(SIZE[::-1], bool), flat,
                                  "web-widget-orbited", SWIFTSHADER_SUBPIXEL_BITS)
    page.close()
