"""The speed-accuracy measurements and the error-budget choice (no timings asserted)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyshade import meshes
from pyshade.bench import (
    Setting,
    choose_setting,
    image_error,
    markdown_table,
    plot,
    reference_image,
    render_within_error,
    run_bench,
    write_csv,
)
from pyshade.cli import main
from pyshade.errors import PyshadeError, RenderError
from pyshade.reference.exact import render_exact
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, load_scene

from .conftest import SCENES

SMALL = (64, 48)


def _materials() -> Scene:
    return load_scene(SCENES / "materials.toml").with_size(SMALL)


def test_exact_surface_reference_matches_analytic_values() -> None:
    # A sphere of radius 1 seen head-on, light from the eye: lambert at the centre = 1,
    # and the exact image's silhouette lies at the analytic radius.
    camera = Camera(eye=(0.0, 0.0, 4.0), fov_y=40, size=(65, 65))
    light = Light("directional", direction=(0, 0, 1), specular=(0, 0, 0))
    material = Material(diffuse=(1, 1, 1), ambient=(0, 0, 0), specular=(0, 0, 0))
    scene = Scene(camera, (light,), (SceneObject(meshes.sphere(1.0, (8, 4)), material),))
    image = render_exact(scene, samples=1)
    assert image[32, 32, 0] == pytest.approx(1.0, abs=1e-9)
    # Angular radius asin(1/4); half the image spans 20 degrees.
    radius_px = np.tan(np.arcsin(0.25)) / np.tan(np.radians(20)) * 32.5
    row = image[32, :, 3] > 0
    assert abs(row.sum() / 2 - radius_px) <= 1.0
    # The torus is found by sphere tracing: its lit centre line is where lambert = 1.
    torus = load_scene(SCENES / "seed_comparison.toml").with_size((48, 40))
    exact = render_exact(torus, samples=1)
    assert np.isfinite(exact).all() and (exact[..., 3] > 0).mean() > 0.2


def test_finer_tessellation_and_msaa_reduce_the_error(renderer: Renderer) -> None:
    scene = _materials()
    reference = reference_image(scene)

    def mean_error(setting: Setting) -> float:
        applied = setting.apply(scene)
        frame = renderer.render(applied, dtype=setting.dtype, samples=setting.samples)
        return image_error(frame.color, reference)[1]

    coarse, fine = mean_error(Setting(segments=(8, 4))), mean_error(Setting(segments=(64, 32)))
    assert fine < coarse / 3
    assert mean_error(Setting(samples=4)) < mean_error(Setting())
    assert mean_error(Setting(shading="flat")) > mean_error(Setting(shading="phong"))
    float16 = mean_error(Setting(dtype="float16"))
    float32 = mean_error(Setting(dtype="float32"))
    assert abs(float16 - float32) < 1e-3


def test_bench_sweeps_every_knob_and_writes_table_csv_and_plot(renderer: Renderer,
                                                               tmp_path: Path) -> None:
    results = run_bench(renderer, [("materials", _materials())], frames=2, progress=False)
    knobs = {r.knob for r in results}
    assert knobs == {"baseline", "shading", "specular model", "tessellation", "render target",
                     "MSAA"}
    assert all(r.frame_ms > 0 and r.readback_ms > 0 and r.psnr_db > 10 for r in results)
    table = markdown_table(results)
    assert table.count("\n") == len(results) + 1 and "segments 8x4" in table
    write_csv(results, tmp_path / "bench.csv")
    assert len((tmp_path / "bench.csv").read_text().splitlines()) == len(results) + 1
    plot(results, tmp_path / "bench.png")
    assert (tmp_path / "bench.png").stat().st_size > 10_000


def test_choice_is_the_fastest_within_budget(renderer: Renderer) -> None:
    scene = _materials()
    choice = choose_setting(renderer, scene, 0.01, frames=2)
    chosen = choice.measurement
    assert chosen.mean_error <= 0.01
    within = [m for m in choice.candidates if m.mean_error <= 0.01]
    assert chosen.frame_ms == min(m.frame_ms for m in within)
    assert "chose" in choice.summary() and "budget 0.01" in choice.summary()
    image, again = render_within_error(renderer, scene, 0.01, frames=1)
    assert image.shape == (SMALL[1], SMALL[0], 4) and again.measurement.mean_error <= 0.01


def test_impossible_budget_is_one_clear_error(renderer: Renderer) -> None:
    with pytest.raises(PyshadeError, match=r"no measured setting keeps the max error within"):
        choose_setting(renderer, _materials(), 1e-9, metric="max", frames=1)
    with pytest.raises(PyshadeError, match="must be positive"):
        choose_setting(renderer, _materials(), 0.0)


def test_meshes_from_files_fall_back_to_the_supersampled_rasteriser(tmp_path: Path) -> None:
    import trimesh

    trimesh.creation.icosphere(subdivisions=2).export(tmp_path / "ico.ply")
    (tmp_path / "s.toml").write_text('[camera]\nsize = [32, 24]\n[[lights]]\ntype = '
                                     '"directional"\ndirection = [0, 0, 1]\n[[objects]]\n'
                                     'mesh = "ico.ply"\n')
    scene = load_scene(tmp_path / "s.toml")
    with pytest.raises(RenderError, match="no exact surface"):
        render_exact(scene)
    reference = reference_image(scene)
    assert reference.shape == (24, 32, 4) and reference[..., 3].max() == 1.0


def test_cli_bench_and_max_error(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                 backend: str) -> None:
    csv = tmp_path / "b.csv"
    assert main(["bench", str(SCENES / "spot.toml"), str(SCENES / "gl21_fixed_function.toml"),
                 str(SCENES / "reflections.toml"), "--size", "48x32", "--frames", "1",
                 "--csv", str(csv), "--backend", backend]) == 0
    out = capsys.readouterr().out
    assert "skipped" in out and "gl21" in out and "| spot | MSAA |" in out
    assert "skipped" in out and "test_reflections.py" in out and "| reflections |" not in out
    assert csv.is_file()
    png = tmp_path / "m.png"
    assert main(["render", str(SCENES / "spot.toml"), "-o", str(png), "--size", "48x32",
                 "--max-error", "0.02", "--backend", backend]) == 0
    assert "chose" in capsys.readouterr().out and png.is_file()
