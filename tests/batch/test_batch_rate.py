"""A turntable's progress bar and its summary give one frames/s figure: the bar's last
line is drawn once every PNG is written, at the summary's own seconds."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from pyshade.batch import turntable
from pyshade.batch.frames import frames_per_second, render_batch
from pyshade.render import Renderer
from pyshade.scene import load_scene

from ..conftest import SCENES


def test_the_bar_and_the_summary_say_one_rate(renderer: Renderer, tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    scene = load_scene(SCENES / "spot.toml").with_size((16, 12))
    result = render_batch(renderer, turntable(scene, 30), tmp_path, total=30)
    bar = capsys.readouterr().err.split("\r")[-1]
    assert bar.startswith(f"[{'#' * 30}] 30/30 ")
    shown = re.search(r"(\d+) frames/s", bar)
    summary = re.search(r"\((\d+) frames/s\)", result.summary())
    assert shown is not None and summary is not None and shown.group(1) == summary.group(1)
    assert result.frames_per_second == frames_per_second(30, result.seconds)
