"""The Debian packages: the demo installs what rendering needs, the tests what they use too.

Read from scripts/system-deps.sh itself (its --print mode), so the lists checked are the
ones the script would install.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "system-deps.sh"


def _packages(target: str) -> list[str]:
    done = subprocess.run(["bash", str(SCRIPT), target, "--print"], capture_output=True,
                          text=True, check=True)
    return done.stdout.split()


def test_rendering_needs_mesa_and_no_browser() -> None:
    render = _packages("render")
    assert "libosmesa6" in render and "libegl1" in render
    assert "chromium" not in render and "xvfb" not in render


def test_the_tests_need_everything_rendering_needs_and_a_browser_and_a_screen() -> None:
    render, test = _packages("render"), _packages("test")
    assert set(render) <= set(test) and {"chromium", "xvfb"} <= set(test)


def test_an_unknown_target_is_refused_by_name() -> None:
    done = subprocess.run(["bash", str(SCRIPT), "demo"], capture_output=True, text=True)
    assert done.returncode == 2 and "'render' or 'test'" in done.stderr


@pytest.mark.parametrize(("make_target", "deps_target"), [("demo", "render"), ("test", "test")])
def test_make_targets_install_their_own_list(make_target: str, deps_target: str) -> None:
    done = subprocess.run(["make", "-n", "-C", str(ROOT), make_target], capture_output=True,
                          text=True)
    assert f"scripts/system-deps.sh {deps_target}" in done.stdout
