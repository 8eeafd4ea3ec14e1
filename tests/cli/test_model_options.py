"""The mesh-file options on a TOML scene: --shading applies to every object, --azimuth,
--elevation and --crease-angle are refused by name (they used to change nothing)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.cli import main
from pyshade.render import Renderer
from pyshade.scene import load_scene

from ..conftest import SCENES


def test_shading_applies_to_every_object_of_a_toml_scene(tmp_path: Path, renderer: Renderer,
                                                         backend: str) -> None:
    out = tmp_path / "flat.png"
    assert main(["render", str(SCENES / "materials.toml"), "-o", str(out), "--size", "32x24",
                 "--shading", "flat", "--backend", backend]) == 0
    scene = load_scene(SCENES / "materials.toml").with_size((32, 24))
    flat = replace(scene, objects=tuple(replace(o, shading="flat") for o in scene.objects))
    written = np.asarray(Image.open(out))
    np.testing.assert_array_equal(written, renderer.render(flat).color)
    assert not np.array_equal(written, renderer.render(scene).color)


@pytest.mark.parametrize(("flag", "value", "instead"), [
    ("--azimuth", "40", "its [camera] eye"), ("--elevation", "10", "its [camera] eye"),
    ("--crease-angle", "10", "crease_angle in its [[objects]] tables")])
def test_mesh_file_options_on_a_toml_scene_are_refused(
        flag: str, value: str, instead: str, tmp_path: Path,
        capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "o.png"
    assert main(["render", str(SCENES / "spot.toml"), "-o", str(out), flag, value]) == 2
    err = capsys.readouterr().err
    assert f"{flag} applies to mesh files only" in err and instead in err
    assert not out.exists()
