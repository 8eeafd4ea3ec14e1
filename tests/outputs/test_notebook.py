"""Frames in notebooks: their PNG and HTML displays, pyshade.show in and out of a kernel.

docs/notebooks.md's cells run as written in tests/project/test_doc_snippets.py."""

from __future__ import annotations

import base64
import io
import re
import sys
import types

import numpy as np
import pytest
from PIL import Image

import pyshade
from pyshade.outputs.encoding import png_chunks
from pyshade.outputs.notebook import depth_picture, mask_picture, normal_picture
from pyshade.render import Renderer

from ..conftest import SCENES


def _pictures(html: str) -> dict[str, np.ndarray]:
    """The inline PNGs of a frame's HTML, by their alt text."""
    found = re.findall(r'<img src="data:image/png;base64,([^"]+)"[^>]*alt="([^"]+)"', html)
    return {name: np.asarray(Image.open(io.BytesIO(base64.b64decode(data))))
            for data, name in found}


def test_html_shows_each_output_side_by_side(renderer: Renderer) -> None:
    scene = pyshade.load_scene(SCENES / "showcase.toml").with_size((64, 48))
    frame = renderer.render(scene, outputs=("color", "depth", "normal", "mask"))
    pictures = _pictures(frame._repr_html_())
    assert list(pictures) == ["color", "depth", "normal", "mask"]
    np.testing.assert_array_equal(pictures["color"], frame.color)
    covered = frame.outputs["mask"] > 0
    depth = frame.outputs["depth"]
    grey = pictures["depth"]
    assert (grey[~covered] == 0).all() and grey[covered].min() == 64
    # Nearest surface white: the brightest pixel is where the depth is smallest.
    assert grey.flat[np.argmin(np.where(covered, depth, np.inf))] == 255
    normal = frame.outputs["normal"]
    np.testing.assert_array_equal(pictures["normal"][covered],
                                  np.round((normal[covered] * 0.5 + 0.5) * 255))
    ids = frame.outputs["mask"]
    colours = {int(i): tuple(pictures["mask"][ids == i][0]) for i in np.unique(ids)}
    assert colours[0] == (0, 0, 0) and len(set(colours.values())) == len(colours)
    for i in colours:  # one colour per object, everywhere it is seen
        assert (pictures["mask"][ids == i] == colours[i]).all()
    assert 'width="192"' in frame._repr_html_()  # 64 px wide: shown 3x


def test_png_is_the_colour_in_its_encoding(renderer: Renderer) -> None:
    scene = pyshade.load_scene(SCENES / "spot.toml").with_size((40, 30))
    for encoding in ("linear", "srgb"):
        frame = renderer.render(scene, encoding=encoding)  # type: ignore[arg-type]
        data = frame._repr_png_()
        np.testing.assert_array_equal(np.asarray(Image.open(io.BytesIO(data))), frame.color)
        kinds = [kind for kind, _ in png_chunks(data)]
        assert (b"sRGB" in kinds) == (encoding == "srgb") and b"gAMA" in kinds
    # A float frame is encoded as an 8-bit file of it would be.
    floats = renderer.render(scene, dtype="float32", encoding="srgb")
    eight = renderer.render(scene, encoding="srgb").color.astype(int)
    shown = np.asarray(Image.open(io.BytesIO(floats._repr_png_()))).astype(int)
    assert np.abs(shown - eight).max() <= 1
    only_colour = renderer.render(scene)
    assert only_colour._repr_html_().count("<img") == 1


def test_pictures_of_edge_cases() -> None:
    assert (depth_picture(np.zeros((3, 4))) == 0).all()
    assert (depth_picture(np.full((2, 2), 1.5)) == 255).all()  # one depth: all nearest
    assert (normal_picture(np.zeros((2, 2, 3))) == 0).all()
    np.testing.assert_array_equal(normal_picture([[[0.0, 0.0, 1.0]]]), [[[128, 128, 255]]])
    assert (mask_picture(np.zeros((2, 2), np.int32)) == 0).all()
    many = mask_picture(np.arange(1, 301).reshape(15, 20)).reshape(-1, 3)
    assert (many.max(axis=1) > 0).all()  # no object drawn black
    assert len({tuple(c) for c in many[:12]}) == 12


def test_show_outside_a_notebook_prints_and_returns_the_frame(
        capsys: pytest.CaptureFixture[str], backend: str) -> None:
    frame = pyshade.show(SCENES / "spot.toml", size=(32, 24), backend=backend)
    assert frame.color.shape == (24, 32, 4) and set(frame.outputs) == {
        "color", "depth", "normal", "mask"}
    out = capsys.readouterr().out
    assert "pyshade.show: 32x24 frame" in out and "nothing is displayed" in out
    assert pyshade.show(frame) is frame


def test_show_in_a_kernel_displays(monkeypatch: pytest.MonkeyPatch,
                                   capsys: pytest.CaptureFixture[str], backend: str) -> None:
    # An IPython kernel as pyshade sees one: IPython imported, get_ipython() with a kernel.
    shown: list[object] = []
    ipython = types.ModuleType("IPython")
    ipython.get_ipython = lambda: types.SimpleNamespace(kernel=object())  # type: ignore[attr-defined]
    display = types.ModuleType("IPython.display")
    display.display = shown.append  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "IPython", ipython)
    monkeypatch.setitem(sys.modules, "IPython.display", display)
    frame = pyshade.show(SCENES / "spot.toml", size=(32, 24), backend=backend)
    assert shown == [frame] and capsys.readouterr().out == ""
    # A terminal IPython has no kernel: nothing is displayed there.
    ipython.get_ipython = lambda: types.SimpleNamespace()  # type: ignore[attr-defined]
    pyshade.show(frame)
    assert shown == [frame] and "nothing is displayed" in capsys.readouterr().out
