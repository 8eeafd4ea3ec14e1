"""`pyshade info` writes numbers for people (four significant digits, not float reprs) and
each light with only the placement its type has."""

from __future__ import annotations

import re

import pytest

from pyshade.cli import main
from pyshade.scene.assets.info import rgb

from ..conftest import ROOT

ASSETS = ROOT / "tests" / "assets"


def test_rgb_rounds_for_people() -> None:
    assert rgb([3.5999999999999996, 4.199999999999999, 6.0]) == "[3.6, 4.2, 6]"
    assert rgb(0.6123724356957946) == "0.6124" and rgb("OPAQUE") == "OPAQUE"
    assert rgb(True) == "True"


def test_info_lights_and_materials(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["info", str(ASSETS / "scene.gltf")]) == 0
    out = capsys.readouterr().out
    lights = [line for line in out.splitlines() if line.startswith("light: ")]
    assert lights == ["light: directional, diffuse [0.9, 0.855, 0.81], direction "
                      "[0.6124, 0.6124, 0.5]",
                      "light: point, diffuse [3.6, 4.2, 6], position [0, 1.5, 1.5]"]
    assert not re.search(r"\d\.\d{7,}", out)  # no float repr anywhere in the report
