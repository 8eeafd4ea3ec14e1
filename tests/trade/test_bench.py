"""The speed-accuracy measurements on the GPU: the exact reference (shadows, textures),
errors that fall with the knobs, the bench's CSV / table / plot, and the error-budget
choice (tiny images, one round of one frame; no timing is asserted)."""

from __future__ import annotations

import csv
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.cli import main
from pyshade.errors import PyshadeError, RenderError
from pyshade.reference.exact import exact_image, exact_uv, exact_visibility, render_exact
from pyshade.reference.shadows import exact_visibility as triangle_visibility
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Texture, load_scene, meshes
from pyshade.trade import (
    Setting,
    choose_setting,
    image_errors,
    markdown_table,
    measure_scene,
    plot,
    read_csv,
    reference,
    reference_image,
    render_within_error,
    run_bench,
    write_csv,
)

from ..conftest import SCENES

SMALL = (48, 36)


def _materials() -> Scene:
    return load_scene(SCENES / "materials.toml").with_size(SMALL)


def _spot() -> Scene:
    """A plane and a cube under a spot light: 12 settings (3 shadings x 2 specular x MSAA)."""
    return load_scene(SCENES / "spot.toml").with_size((32, 24))


def test_exact_surface_reference_matches_analytic_values() -> None:
    # A sphere of radius 1 seen head-on, light from the eye: lambert at the centre = 1,
    # and the exact image's silhouette lies at the analytic radius.
    camera = Camera(eye=(0.0, 0.0, 4.0), fov_y=40, size=(65, 65))
    light = Light("directional", direction=(0, 0, 1), specular=(0, 0, 0))
    material = Material(diffuse=(1, 1, 1), ambient=(0, 0, 0), specular=(0, 0, 0))
    scene = Scene(camera, (light,), (SceneObject(meshes.sphere(1.0, (8, 4)), material),))
    exact = exact_image(scene, samples=1)
    image = exact.color
    assert image[32, 32, 0] == pytest.approx(1.0, abs=1e-9)
    # Angular radius asin(1/4); half the image spans 20 degrees.
    radius_px = np.tan(np.arcsin(0.25)) / np.tan(np.radians(20)) * 32.5
    row = image[32, :, 3] > 0
    assert abs(row.sum() / 2 - radius_px) <= 1.0
    assert exact.object_index[32, 32] == 0 and exact.object_index[0, 0] == -1
    # With 4 x 4 rays a pixel the silhouette's pixels are mixed (-2).
    assert (exact_image(scene, samples=4).object_index == -2).sum() > 50
    # The torus is found by sphere tracing: its lit centre line is where lambert = 1.
    torus = load_scene(SCENES / "seed_comparison.toml").with_size((48, 40))
    exact_torus = render_exact(torus, samples=1)
    assert np.isfinite(exact_torus).all() and (exact_torus[..., 3] > 0).mean() > 0.2


def test_exact_shadows_agree_with_the_triangle_shadow_twin() -> None:
    # Independent readings: shadow rays against the analytic shapes here, against a fine
    # tessellation's triangles (Moller-Trumbore) in the shadow twin.
    light = Light("directional", direction=(0.3, 1.0, 0.2), casts_shadows=True)
    ball = SceneObject(meshes.sphere(0.5, (96, 48)), Material())
    floor = SceneObject(meshes.plane((4.0, 4.0)), Material(),
                        transform=replace(SceneObject(meshes.plane()).transform,
                                          translate=(0.0, -0.8, 0.0)))
    scene = Scene(Camera(eye=(0.0, 2.0, 3.0), size=(32, 24)), (light,), (ball, floor)).prepared()
    x, z = np.meshgrid(np.linspace(-1.5, 1.5, 31), np.linspace(-1.5, 1.5, 31))
    points = np.stack([x.ravel(), np.full(x.size, -0.8), z.ravel()], axis=1)
    normals = np.broadcast_to([0.0, 1.0, 0.0], points.shape)
    analytic = exact_visibility(scene, points, normals, light) > 0.5
    triangles = triangle_visibility(scene, points + 1e-6 * normals, light)
    assert 0.05 < 1 - analytic.mean() < 0.5  # a shadow, not everything or nothing
    assert (analytic != triangles).mean() < 0.01  # only at the rim, where facets differ
    # Under the ball's centre, along the light, the floor is dark; far off it is lit.
    below = np.array([[-0.8 * 0.3, -0.8, -0.8 * 0.2]])
    up = np.array([[0.0, 1.0, 0.0]])
    assert exact_visibility(scene, below, up, light)[0] == 0.0
    assert exact_visibility(scene, np.array([[1.5, -0.8, 1.5]]), up, light)[0] == 1.0


def test_exact_texture_coordinates_are_the_meshes_parameterisation() -> None:
    for mesh in (meshes.sphere(0.7, (32, 16)), meshes.torus(1.0, 0.3, (32, 16)), meshes.cube(0.6),
                 meshes.plane((2.0, 3.0))):
        textured = meshes.with_uvs(mesh)
        assert mesh.shape is not None and textured.uvs is not None
        p = textured.positions.astype(np.float64)
        got = exact_uv(mesh.shape.kind, mesh.shape.size, p, textured.normals.astype(np.float64))
        # Seams (u = 0 / 1 taken as 1 by the mesh) and poles (u averaged) aside, equal.
        diff = np.abs(got - textured.uvs)
        diff = np.minimum(diff, 1 - diff)
        regular = np.ones(len(p), bool)
        if mesh.shape.kind == "sphere":
            regular = np.abs(np.abs(p[:, 1]) - 0.7) > 1e-6
        assert diff[regular].max() < 1e-5, mesh.shape.kind


def test_exact_textured_image_matches_a_finely_tessellated_phong_render(
        renderer: Renderer) -> None:
    camera = Camera(eye=(0.0, 0.0, 3.0), size=(64, 64), fov_y=40)
    texture = Texture(checker=(8, 4))
    ball = SceneObject(meshes.sphere(1.0, (256, 128)), Material(texture=texture),
                       shading="phong")
    scene = Scene(camera, (Light("directional", direction=(0.2, 0.4, 1.0)),), (ball,))
    exact = exact_image(scene)
    gpu = renderer.render(scene, samples=4).color[..., :3] / 255.0
    inside = exact.object_index == 0
    error = np.abs(gpu - exact.color[..., :3]).max(axis=-1)[inside]
    assert np.median(error) < 0.01  # texture and lighting agree...
    assert (error > 0.1).mean() < 0.1  # ...except on a few pixels along the checker edges


def test_finer_tessellation_and_msaa_reduce_the_error(renderer: Renderer) -> None:
    scene = _materials()
    ideal = reference_image(scene)

    def mean_error(setting: Setting) -> float:
        applied = setting.apply(scene)
        frame = renderer.render(applied, dtype=setting.dtype, samples=setting.samples)
        return image_errors(frame.color, ideal, metrics=("mean",)).mean_error

    coarse, fine = mean_error(Setting(segments=(8, 4))), mean_error(Setting(segments=(64, 32)))
    assert fine < coarse / 3
    assert mean_error(Setting(samples=4)) < mean_error(Setting())
    assert mean_error(Setting(shading="flat")) > mean_error(Setting(shading="phong"))
    float16 = mean_error(Setting(dtype="float16"))
    float32 = mean_error(Setting(dtype="float32"))
    assert abs(float16 - float32) < 1e-3


def test_interior_error_is_the_shading_error_not_the_silhouettes(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "single_directional.toml").with_size((64, 64))
    coarse_flat = Setting(shading="flat", segments=(16, 8))
    fine_phong = Setting(shading="phong", segments=(128, 64), samples=4)
    coarse, smooth = (r.errors for r in measure_scene(
        renderer, "sphere", scene, [coarse_flat, fine_phong], rounds=1, frames=1,
        metrics=("mean", "interior_max")))
    assert coarse.interior_max_error > 3 * smooth.interior_max_error
    assert smooth.interior_max_error < smooth.max_error / 3  # the max is the silhouette's


def test_bench_writes_table_csv_with_intervals_and_front_and_plot(renderer: Renderer,
                                                                  tmp_path: Path) -> None:
    results = run_bench(renderer, [("spot", _spot())], rounds=2, frames=1,
                        metrics=("mean",), progress=False)
    assert len(results) == 12 and any(r.pareto for r in results)
    labels = {r.setting.label() for r in results}
    assert "gouraud, blinn specular, RGBA8, MSAA 4" in labels
    table = markdown_table(results)
    assert table.count("\n") == len(results) + 1 and "★" in table and " [" in table
    write_csv(results, tmp_path / "bench.csv")
    with open(tmp_path / "bench.csv") as stream:
        rows = list(csv.DictReader(stream))
    assert len(rows) == 12 and {"frame_ms_low", "frame_ms_high", "pareto", "ssim",
                                "flip_mean", "interior_max_error"} <= set(rows[0])
    assert all(float(r["frame_ms_low"]) <= float(r["frame_ms"]) <= float(r["frame_ms_high"])
               for r in rows)
    assert [r["pareto"] == "true" for r in rows] == [r.pareto for r in results]
    again = read_csv(tmp_path / "bench.csv")
    assert [r.setting for r in again] == [r.setting for r in results]
    assert [r.errors.mean_error for r in again] == pytest.approx(
        [r.errors.mean_error for r in results], abs=1e-6)
    assert [r.frame.high for r in again] == pytest.approx(
        [r.frame.high for r in results], abs=1e-4)
    plot(results, tmp_path / "bench.png")
    assert (tmp_path / "bench.png").stat().st_size > 10_000


def test_choice_is_the_fastest_front_point_within_budget(renderer: Renderer) -> None:
    scene = _spot()
    choice = choose_setting(renderer, scene, 0.02, rounds=1, frames=1)
    chosen = choice.measurement
    assert chosen.mean_error <= 0.02 and chosen in choice.front
    assert not any(m.mean_error <= 0.02 and m.frame.high < chosen.frame.low
                   for m in choice.front)
    assert "chose" in choice.summary() and "budget 0.02" in choice.summary()
    assert "runner-up" in choice.summary()
    image, again = render_within_error(renderer, scene, 0.02, rounds=1, frames=1)
    assert image.shape == (24, 32, 4) and again.measurement.mean_error <= 0.02


def test_impossible_budget_is_one_clear_error(renderer: Renderer) -> None:
    with pytest.raises(PyshadeError, match=r"no measured setting keeps the max error within"):
        choose_setting(renderer, _spot(), 1e-9, metric="max", rounds=1, frames=1)
    with pytest.raises(PyshadeError, match="must be positive"):
        choose_setting(renderer, _spot(), 0.0)


def test_meshes_from_files_fall_back_to_the_supersampled_rasteriser(tmp_path: Path) -> None:
    import trimesh

    trimesh.creation.icosphere(subdivisions=2).export(tmp_path / "ico.ply")
    (tmp_path / "s.toml").write_text('[camera]\nsize = [32, 24]\n[[lights]]\ntype = '
                                     '"directional"\ndirection = [0, 0, 1]\n[[objects]]\n'
                                     'mesh = "ico.ply"\n')
    scene = load_scene(tmp_path / "s.toml")
    with pytest.raises(RenderError, match="no exact surface"):
        render_exact(scene)
    ideal = reference(scene)
    assert ideal.color.shape == (24, 32, 4) and ideal.color[..., 3].max() == 1.0
    assert ideal.object_index is None  # interior error not measured for file meshes


def test_cli_bench_and_max_error(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                 backend: str) -> None:
    out_csv, md, png = tmp_path / "b.csv", tmp_path / "b.md", tmp_path / "b.png"
    assert main(["bench", str(SCENES / "spot.toml"), str(SCENES / "gl21_fixed_function.toml"),
                 str(SCENES / "reflections.toml"), "--size", "32x24", "--rounds", "1",
                 "--frames", "1", "--metrics", "mean", "--csv", str(out_csv),
                 "--markdown", str(md), "--backend", backend, "--note", "under load"]) == 0
    captured = capsys.readouterr()
    assert "skipped" in captured.out and "gl21" in captured.out
    assert "test_reflections.py" in captured.out and "| reflections |" not in captured.out
    assert "settings per scene (default grid): spot 12" in captured.out
    assert "cores" in captured.out and "under load" in captured.out
    assert "12/12" in captured.err or "24/24" in captured.err  # the progress bar
    report = md.read_text()
    assert "## spot: the front" in report and "★" in report and "## Every setting" in report
    assert main(["bench", "--from-csv", str(out_csv), "--plot", str(png)]) == 0
    assert png.is_file() and "from " in capsys.readouterr().out
    out = tmp_path / "m.png"
    assert main(["render", str(SCENES / "spot.toml"), "-o", str(out), "--size", "32x24",
                 "--max-error", "0.02", "--backend", backend]) == 0
    captured = capsys.readouterr()
    assert "chose" in captured.out and "runner-up" in captured.out and out.is_file()
    assert "measuring" in captured.err
    assert main(["bench", str(SCENES / "spot.toml"), "--metrics", "nope"]) == 2
    assert "unknown 'nope'" in capsys.readouterr().err
