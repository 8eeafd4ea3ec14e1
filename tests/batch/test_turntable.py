"""The batch path (turntables to PNGs) and compatibility mode against Mesa's own fixed
function pipeline (PyOpenGL on an EGL compatibility-profile context)."""

from __future__ import annotations

import importlib.util
import os
import sys
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from PIL import Image

from pyshade.batch import render_batch, turntable
from pyshade.cli import main
from pyshade.render import Renderer
from pyshade.scene import Texture, load_scene

from ..conftest import ROOT, SCENES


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


@pytest.fixture(scope="module")
def peers() -> Iterator[ModuleType]:
    pytest.importorskip("OpenGL")
    saved = dict(os.environ)
    spec = importlib.util.spec_from_file_location("pyshade_peers", ROOT / "benchmarks" /
                                                  "peers.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["pyshade_peers"] = module
    spec.loader.exec_module(module)
    yield module
    os.environ.clear()
    os.environ.update(saved)


@pytest.mark.parametrize("case_index", [0, 3, 4])  # 1, 4 and 8 directional lights
def test_compatibility_mode_matches_mesas_fixed_function(peers: ModuleType, renderer: Renderer,
                                                         case_index: int) -> None:
    case = peers.CASES()[case_index]
    fixed = peers.FixedFunction()
    fixed.setup(case)
    fixed.draw()
    real = fixed.read().astype(int)
    fixed.close()
    scene = replace(case.scene("gouraud"), lighting="gl21", global_ambient=(0.0, 0.0, 0.0))
    ours = renderer.render(scene).color.astype(int)
    difference = np.abs(real - ours)[..., :3].max(axis=-1)
    assert difference.max() <= 1, f"{int((difference > 1).sum())} pixels off by more than 1"


@pytest.mark.parametrize("separate", [False, True])
def test_textured_compatibility_mode_matches_mesas_fixed_function(
        peers: ModuleType, renderer: Renderer, separate: bool) -> None:
    # GL_MODULATE on Mesa's own fixed function: the primary colour times the texel, the
    # separate specular colour added after it. Bilinear, so texel-boundary ties between
    # the two pipelines' float rounding move values smoothly, not by a whole texel.
    case = peers.CASES()[0]
    texture = Texture(checker=(8, 4), checker_colors=((1.0, 0.85, 0.5), (0.25, 0.4, 0.9)),
                      filter="bilinear", scale=(2.0, 1.0))
    fixed = peers.FixedFunction(texture=texture, separate_specular=separate)
    fixed.setup(case)
    fixed.draw()
    real = fixed.read().astype(int)
    fixed.close()
    scene = replace(case.scene("gouraud"), lighting="gl21", global_ambient=(0.0, 0.0, 0.0),
                    separate_specular=separate)
    scene = replace(scene, objects=tuple(replace(o, material=replace(o.material,
                                                                     texture=texture))
                                         for o in scene.objects))
    ours = renderer.render(scene).color.astype(int)
    difference = np.abs(real - ours)[..., :3].max(axis=-1)
    assert difference.max() <= 1, f"{int((difference > 1).sum())} pixels off by more than 1"
    untextured = renderer.render(replace(scene, objects=tuple(
        replace(o, material=replace(o.material, texture=None)) for o in scene.objects)))
    assert np.abs(untextured.color.astype(int) - ours).max() > 50  # the texture shows


@pytest.mark.parametrize("case_index", [0, 3])  # 1 and 4 directional lights
def test_gl_flat_compatibility_mode_matches_mesas_fixed_function(
        peers: ModuleType, renderer: Renderer, case_index: int) -> None:
    # glShadeModel(GL_FLAT) on Mesa's own fixed function: each triangle in its last
    # vertex's lit colour. Compatibility mode's flat must match it pixel for pixel
    # (within 1/255), and differ from both GL_SMOOTH and pyshade's face-normal flat.
    case = peers.CASES()[case_index]
    fixed = peers.FixedFunction(shade_model="flat")
    fixed.setup(case)
    fixed.draw()
    real = fixed.read().astype(int)
    fixed.close()
    scene = replace(case.scene("flat"), lighting="gl21", global_ambient=(0.0, 0.0, 0.0))
    ours = renderer.render(scene).color.astype(int)
    difference = np.abs(real - ours)[..., :3].max(axis=-1)
    assert difference.max() <= 1, f"{int((difference > 1).sum())} pixels off by more than 1"
    smooth = renderer.render(replace(case.scene("gouraud"), lighting="gl21",
                                     global_ambient=(0.0, 0.0, 0.0))).color.astype(int)
    face_normal_flat = renderer.render(case.scene("flat")).color.astype(int)
    for other in (smooth, face_normal_flat):
        assert (np.abs(other - ours)[..., :3].max(axis=-1) > 1).mean() > 0.05
