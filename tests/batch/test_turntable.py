"""The batch path: turntables to PNGs (in code and through `pyshade turntable`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.batch import render_batch, turntable
from pyshade.cli import main
from pyshade.render import Renderer
from pyshade.scene import load_scene

from ..conftest import SCENES


def test_turntable_orbits_the_target(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml")
    frames = list(turntable(scene, 8))
    assert frames[0].camera == scene.camera
    distance = np.linalg.norm(np.subtract(scene.camera.eye, scene.camera.target))
    heights = {round(f.camera.eye[1], 9) for f in frames}
    for f in frames:
        assert np.linalg.norm(np.subtract(f.camera.eye, f.camera.target)) == pytest.approx(
            distance)
    assert len(heights) == 1  # about the up axis: the height stays
    halfway = frames[4].camera.eye
    assert halfway[0] == pytest.approx(-scene.camera.eye[0], abs=1e-9)
    assert halfway[2] == pytest.approx(-scene.camera.eye[2], abs=1e-9)
    with pytest.raises(ValueError, match="at least 1"):
        list(turntable(scene, 0))


def test_batch_writes_every_frame_and_matches_single_renders(renderer: Renderer,
                                                             tmp_path: Path) -> None:
    scene = load_scene(SCENES / "materials.toml").with_size((48, 32))
    result = render_batch(renderer, turntable(scene, 30), tmp_path, total=30, progress=False)
    assert result.frames == 30 and len(result.paths) == 30
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"frame_{i:05d}.png" for i in range(30)]
    for index in (0, 17, 29):
        single = renderer.render(list(turntable(scene, 30))[index]).color
        np.testing.assert_array_equal(np.asarray(Image.open(result.paths[index])), single)
    assert result.frames_per_second > 0 and "frames/s" in result.summary()


def test_cli_turntable(tmp_path: Path, capsys: pytest.CaptureFixture[str], backend: str) -> None:
    assert main(["turntable", str(SCENES / "spot.toml"), "-o", str(tmp_path / "spin"),
                 "--frames", "12", "--size", "32x24", "--backend", backend]) == 0
    assert "wrote 12 PNGs" in capsys.readouterr().out
    assert len(list((tmp_path / "spin").glob("frame_*.png"))) == 12
    assert main(["turntable", str(SCENES / "spot.toml"), "-o", str(tmp_path / "x"),
                 "--frames", "0"]) == 2
