"""`pyshade compare` of an RGB image (a viewer screenshot) with an RGBA render compares
RGB and says so, rather than counting every pixel whose alpha the RGB side cannot hold."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.cli import main


def _pair(tmp_path: Path) -> tuple[Path, Path, np.ndarray]:
    rng = np.random.default_rng(7)
    rgba = rng.integers(0, 256, (12, 16, 4), dtype=np.uint8)
    rgba[..., 3] = rng.integers(0, 200, (12, 16), dtype=np.uint8)  # transparent background
    render, shot = tmp_path / "render.png", tmp_path / "shot.png"
    Image.fromarray(rgba, "RGBA").save(render)
    Image.fromarray(np.ascontiguousarray(rgba[..., :3]), "RGB").save(shot)
    return render, shot, rgba


def test_rgb_against_rgba_compares_rgb_and_says_so(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    render, shot, _ = _pair(tmp_path)
    assert main(["compare", str(shot), str(render)]) == 0
    out = capsys.readouterr().out
    assert f"comparing RGB only: {shot} has no alpha channel" in out
    assert main(["compare", str(render), str(shot)]) == 0
    assert f"comparing RGB only: {shot} has no alpha channel" in capsys.readouterr().out


def test_an_rgb_difference_is_still_found(tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    render, shot, rgba = _pair(tmp_path)
    changed = rgba[..., :3].copy()
    changed[3, 5, 1] ^= 0x80
    Image.fromarray(changed, "RGB").save(shot)
    assert main(["compare", str(shot), str(render), "--heatmap",
                 str(tmp_path / "d.png")]) == 1
    assert "1 of 192" in capsys.readouterr().out


def test_two_rgba_images_still_compare_alpha(tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    render, _, rgba = _pair(tmp_path)
    other = tmp_path / "other.png"
    changed = rgba.copy()
    changed[0, 0, 3] ^= 0x40
    Image.fromarray(changed, "RGBA").save(other)
    assert main(["compare", str(other), str(render), "--heatmap",
                 str(tmp_path / "d.png")]) == 1
    assert "comparing RGB only" not in capsys.readouterr().out
