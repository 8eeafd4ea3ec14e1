"""What ``out.npz`` holds is what docs/outputs.md says it holds: every data output asked
for, and not the colour (that is ``out.png``, in its own bit depth and encoding)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from pyshade.cli import main

from ..conftest import ROOT, SCENES


def test_the_npz_holds_the_data_outputs_and_the_page_says_so(tmp_path: Path,
                                                             backend: str) -> None:
    out = tmp_path / "out.png"
    assert main(["render", str(SCENES / "spot.toml"), "-o", str(out), "--size", "24x16",
                 "--outputs", "color,depth,normal,mask", "--backend", backend]) == 0
    with np.load(tmp_path / "out.npz") as bundle:
        assert sorted(bundle.files) == ["depth", "mask", "normal"]
    page = " ".join((ROOT / "docs" / "outputs.md").read_text().split())
    said = re.search(r"and every ([^;]*) in `out\.npz`", page)
    assert said is not None and "but the colour" in said.group(1), said
