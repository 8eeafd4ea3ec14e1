"""A frame's notebook tooltip names a camera only when the scene named it: the default
camera, named "camera", used to read "camera camera"."""

from __future__ import annotations

import re
from dataclasses import replace

from pyshade.outputs.notebook import frame_html
from pyshade.render import Renderer
from pyshade.scene import load_scene

from ..conftest import SCENES


def _title(html: str) -> str:
    found = re.search(r'<div title="([^"]*)"', html)
    assert found is not None
    return found.group(1)


def test_the_tooltip_names_a_named_camera_once(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml").with_size((8, 6))
    plain = _title(frame_html(renderer.render(scene)))
    assert plain == f"8x6, {renderer.backend}" and "camera" not in plain
    named = replace(scene, camera=replace(scene.camera, name="front"))
    assert _title(frame_html(renderer.render(named))) == \
        f"8x6, {renderer.backend}, camera &#x27;front&#x27;"
