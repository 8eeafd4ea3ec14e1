"""Scenes the trade's exact reference cannot draw (gl21 lighting, environment reflections,
the planar mirror) are refused by name by --max-error, choose_setting and bench, rather
than scored against a picture that lacks what they hold."""

from __future__ import annotations

from pathlib import Path

import pytest

from pyshade.cli import main
from pyshade.errors import PyshadeError
from pyshade.render import Renderer
from pyshade.scene import load_scene
from pyshade.trade import choose_setting, unmeasurable_reason

from ..conftest import SCENES

UNMEASURABLE = {"mirror.toml": "reflections", "reflections.toml": "reflections",
                "gl21_fixed_function.toml": "gl21"}


@pytest.mark.parametrize("name", sorted(UNMEASURABLE))
def test_choose_setting_refuses_what_its_reference_cannot_draw(name: str,
                                                                renderer: Renderer) -> None:
    scene = load_scene(SCENES / name).with_size((16, 12))
    with pytest.raises(PyshadeError, match=rf"{name}: max_error cannot measure this "
                       rf"scene.*{UNMEASURABLE[name]}"):
        choose_setting(renderer, scene, 0.05, rounds=1, frames=1)


def test_the_scenes_it_can_measure_have_no_reason() -> None:
    for path in sorted(SCENES.glob("*.toml")):
        reason = unmeasurable_reason(load_scene(path))
        assert (reason is None) == (path.name not in UNMEASURABLE), (path.name, reason)


def test_cli_max_error_refuses_the_mirror_by_name(tmp_path: Path, backend: str,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "m.png"
    assert main(["render", str(SCENES / "mirror.toml"), "-o", str(out), "--size", "32x24",
                 "--max-error", "0.05", "--backend", backend]) == 2
    captured = capsys.readouterr()
    assert "mirror.toml: --max-error cannot measure this scene" in captured.err
    assert "'floor'" in captured.err and "without --max-error" in captured.err
    assert "chose" not in captured.out and "measuring" not in captured.err
    assert not out.exists()


def test_bench_with_every_scene_skipped_fails_and_says_why(
        capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["bench", str(SCENES / "mirror.toml"), str(SCENES / "gl21_fixed_function.toml"),
                 "--size", "16x12", "--rounds", "1", "--frames", "1", "--metrics", "mean"])
    captured = capsys.readouterr()
    assert code == 2
    assert captured.out.count("skipped") == 2 and "|" not in captured.out  # no empty table
    assert "every scene given was skipped (2)" in captured.err
