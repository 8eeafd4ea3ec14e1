"""scripts/conformance.py's own pieces, without a renderer: the encoding its colour measure
puts pyshade's albedo in, the silhouette measure, and the results file a stopped run
resumes from (the corpus run takes an hour and is stopped and resumed)."""

from __future__ import annotations

import math
import os
from pathlib import Path
from types import ModuleType, SimpleNamespace

import numpy as np
import pytest

from ..support.scripts import load_script


@pytest.fixture
def harness(monkeypatch: pytest.MonkeyPatch) -> ModuleType:
    # The script sets pyrender's GL platform when first imported: keep it out of the
    # suite's environment once this test is done.
    for name in ("PYOPENGL_PLATFORM", "EGL_PLATFORM"):
        if name in os.environ:
            monkeypatch.setenv(name, os.environ[name])
        else:
            monkeypatch.delenv(name, raising=False)
    return load_script("scripts/conformance.py", "pyshade_conformance")


def test_albedo_is_encoded_as_the_flat_shader_writes(harness: ModuleType) -> None:
    # Object 1 textured, object 2 not; mask 0 is the background. IEC 61966-2-1 by hand:
    # 0.2 encodes to 1.055 * 0.2^(1/2.4) - 0.055 = 0.48453, 255 x that = 123.6 -> 124.
    albedo = np.full((1, 3, 3), 0.2, np.float32)
    mask = np.array([[0, 1, 2]], np.int32)
    shown = harness.albedo_as_flat_shader_writes(albedo, mask, [True, False])
    srgb = round(255 * (1.055 * 0.2 ** (1 / 2.4) - 0.055))
    assert srgb == 124
    assert shown[0, :, 0].tolist() == [51.0, 124.0, 51.0]  # background: as untextured


def test_silhouettes_forgive_one_pixel_of_position(harness: ModuleType) -> None:
    a = np.zeros((8, 12), bool)
    a[2:6, 2:6] = True  # columns 2-5
    assert harness.silhouette_agreement(a, np.roll(a, 1, axis=1)) == 1.0  # a pixel over
    far = np.roll(a, 3, axis=1)  # columns 5-8: 16 + 16 - 4 = 28 pixels covered
    # Agreeing: both cover column 5; a's column 4 and far's column 6 are a pixel from the
    # other's cover; columns 2, 3, 7 and 8 are not: 3 columns of 4 rows.
    assert math.isclose(harness.silhouette_agreement(a, far), 12 / 28)
    assert math.isnan(harness.silhouette_agreement(a & False, a & False))  # nothing drawn


def test_a_stopped_run_resumes_from_its_results(harness: ModuleType, tmp_path: Path) -> None:
    results = tmp_path / harness.RESULTS
    done = harness.Result("corpus/a.stl", triangles=12, silhouette=1.0)
    harness.record(done, tmp_path)
    with results.open("a") as log:
        log.write('{"name": "corpus/b.obj", "triang')  # the stop cut this line short
    loaded = harness.load_results(results)
    assert list(loaded) == ["corpus/a.stl"]  # b is measured again
    assert loaded["corpus/a.stl"].passed and loaded["corpus/a.stl"].triangles == 12
    (tmp_path / harness.CURRENT).write_text("corpus/c.dae")  # the process died on c
    assert harness.died_on(tmp_path) == "corpus/c.dae"
    harness.record(harness.Result("corpus/c.dae", error="died"), tmp_path)
    assert harness.died_on(tmp_path) == ""  # recorded: the marker is gone


def test_pass_counts_by_source_and_format(harness: ModuleType) -> None:
    results = [harness.Result("erd/x/a.stl", silhouette=1.0),
               harness.Result("erd/x/b.dae", silhouette=0.5),
               harness.Result("assets/c.stl", silhouette=1.0, colour=3.0),
               harness.Result("assets/d.glb", error="ValueError: no")]
    lines = harness.summary_lines(results)
    assert "| source `erd` | 2 | 1 | 1 | 0 |" in lines
    assert "| source `assets` | 2 | 0 | 1 | 1 |" in lines
    assert "| format `STL` | 2 | 1 | 1 | 0 |" in lines
    assert lines[-1] == "| **all** | 4 | 1 | 2 | 1 |"


def test_pyrender_s_convention_put_on_the_albedo(harness: ModuleType) -> None:
    # Part 1: textured, rho_d 0.5; part 2: vertex colours under no material from the file,
    # white diffuse in pyshade as in pyrender. pyrender's flat shader writes 0.5 t (t the
    # stored byte) for the first and c for the second: from albedos 0.5 decode(t) and c.
    def part(diffuse: tuple[float, ...], texture: object, colors: object) -> SimpleNamespace:
        return SimpleNamespace(material=SimpleNamespace(diffuse=diffuse, texture=texture),
                               mesh=SimpleNamespace(colors=colors), material_name="")
    asset = SimpleNamespace(format="PLY", materials={}, parts=[
        part((0.5, 0.5, 0.5), object(), None),
        part((1.0, 1.0, 1.0), None, np.ones((3, 4)))])
    t = 0.4  # the stored texel, 102 / 255
    decoded = ((t + 0.055) / 1.055) ** 2.4
    albedo = np.array([[[0.5 * decoded] * 3, [0.25] * 3]], np.float32)
    mask = np.array([[1, 2]], np.int32)
    out, applied = harness.as_pyrender_conventions(albedo, mask, asset, [True, False])
    assert out[0, 0].tolist() == [round(255 * 0.5 * t)] * 3  # 51
    assert out[0, 1].tolist() == [round(255 * 0.25)] * 3
    assert applied == "the factor on the stored texel"
