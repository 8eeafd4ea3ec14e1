"""The viewer's default window size is the one viewer.md promises (the camera's size
scaled by a whole factor below 512 pixels), for the scene the page names."""

from __future__ import annotations

import re

import pytest

from pyshade.scene import load_scene

from ..conftest import ROOT, SCENES


def test_the_page_gives_the_size_the_window_opens_at() -> None:
    pytest.importorskip("glfw")
    from pyshade.viewer.window import default_window_size

    page = " ".join((ROOT / "docs" / "viewer.md").read_text().split())
    said = re.search(r"`scenes/(\w+\.toml)` \(`size = \[(\d+), (\d+)\]`\) opens at (\d+) x "
                     r"(\d+)", page)
    assert said is not None
    name, width, height, opened_width, opened_height = said.groups()
    camera = load_scene(SCENES / name).camera.size
    assert camera == (int(width), int(height))
    assert default_window_size(camera) == (int(opened_width), int(opened_height))
