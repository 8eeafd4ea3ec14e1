"""scripts/conformance.py on the public files committed under tests/assets: pyshade's
silhouette and its ``albedo`` output against pyrender's flat render (through trimesh and
yourdfpy), from one camera, as the harness measures them on the whole corpus. The harness
runs in a child process: pyrender's EGL context must not stay current under the suite's
own."""

from __future__ import annotations

import importlib.util
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

from ..conftest import ROOT

ASSETS = ROOT / "tests" / "assets"
ROBOTS = ASSETS / "example-robot-data" / "robots"
FILES = [ASSETS / "Duck.glb", ASSETS / "BoxTextured.glb",
         *sorted((ROBOTS / "double_pendulum_description").rglob("*.stl")),
         *sorted((ROBOTS / "double_pendulum_description").rglob("*.urdf")),
         *sorted((ROBOTS / "quadruped_description").rglob("*.obj")),
         *sorted((ROBOTS / "quadruped_description").rglob("*.urdf")),
         *sorted((ROBOTS / "ur_description").rglob("*.dae"))]


def test_committed_files_agree_with_pyrender(tmp_path: Path) -> None:
    if importlib.util.find_spec("pyrender") is None:
        pytest.skip("pyrender (installed by `make test`) is the peer")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])])}
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "conformance.py"),
                           *map(str, FILES), "--out", str(tmp_path), "--backend", "egl"],
                          capture_output=True, text=True, env=env, timeout=600)
    written = tmp_path / "conformance.md"
    assert written.is_file(), done.stdout + done.stderr  # the harness did not finish
    table = written.read_text()
    rows = [line for line in table.splitlines() if line.startswith("| `")]
    assert len(rows) == len(FILES), done.stdout + done.stderr
    failing = [row for row in rows if "| pass |" not in row]
    assert failing == [], "\n".join(failing)
    assert done.returncode == 0, done.stderr
    assert len(list(tmp_path.glob("*.png"))) == len(FILES)  # a montage per file
    # The files that give colours (textures, COLLADA effects) had them compared: the
    # albedo measure ran, it did not fall back to "-".
    measured = [json.loads(line)
                for line in (tmp_path / "results.jsonl").read_text().splitlines()]
    coloured = {r["name"].rsplit("/", 1)[-1]: r["colour"] for r in measured
                if r["name"].endswith((".glb", ".dae"))}
    assert sorted(coloured) == ["BoxTextured.glb", "Duck.glb", "base.dae", "wrist3.dae"]
    assert all(not math.isnan(c) and c <= 2.0 for c in coloured.values()), coloured
