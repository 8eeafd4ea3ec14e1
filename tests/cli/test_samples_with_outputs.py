"""--samples N with data outputs is refused in the command line's own words (--samples 0),
naming the outputs; colour and alpha combine with it, and the two runs the docs give
write the antialiased image beside the data planes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.cli import main
from pyshade.render import Renderer
from pyshade.scene import load_scene

from ..conftest import SCENES


@pytest.mark.parametrize("outputs", ["color,depth,normal,mask", "window_depth", "alpha,uv"])
def test_data_outputs_with_samples_say_samples_0(outputs: str, tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out.png"
    assert main(["render", str(SCENES / "spot.toml"), "-o", str(out), "--size", "16x12",
                 "--outputs", outputs, "--samples", "4"]) == 2
    err = capsys.readouterr().err
    refused = ",".join(name for name in outputs.split(",") if name not in ("color", "alpha"))
    assert err.startswith(f"pyshade: error: --outputs {refused} cannot be drawn with "
                          "--samples 4") and err.count("\n") == 1
    assert "give them --samples 0" in err and "samples=0" not in err
    assert list(tmp_path.iterdir()) == []


def test_the_two_runs_the_docs_give(tmp_path: Path, renderer: Renderer, backend: str) -> None:
    out, scene = tmp_path / "out.png", str(SCENES / "spot.toml")
    common = ["-o", str(out), "--size", "16x12", "--backend", backend]
    assert main(["render", scene, "--outputs", "color,alpha", "--samples", "4", *common]) == 0
    assert main(["render", scene, "--outputs", "depth,normal,mask", *common]) == 0
    expected = load_scene(SCENES / "spot.toml").with_size((16, 12))
    np.testing.assert_array_equal(np.asarray(Image.open(out)),
                                  renderer.render(expected, samples=4).color)
    assert {"out.alpha.png", "out.depth.png", "out.normal.png", "out.mask.png"} <= \
        {p.name for p in tmp_path.iterdir()}
