"""The trade's pure parts, without a GPU: grid pruning, timing intervals and interleaving,
error measures, the Pareto front and the deterministic choice from recorded measurements."""

from __future__ import annotations

import math
import random
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.errors import PyshadeError
from pyshade.scene import Scene, load_scene
from pyshade.trade import (
    Errors,
    Interval,
    Measurement,
    Setting,
    Timing,
    choose,
    front,
    grid,
    image_errors,
    levels,
    median_interval,
    read_csv,
    time_settings,
    write_csv,
)
from pyshade.trade.metrics import available, interior_mask

from ..conftest import SCENES

RECORDED = Path(__file__).parents[1] / "data" / "trade_recorded.csv"


def _row(label: str, median: float, low: float, high: float, mean: float,
         scene: str = "s") -> Measurement:
    """A measurement with a frame-time interval and a mean error (the rest irrelevant)."""
    shading = {"f": "flat", "g": "gouraud", "p": "phong"}[label[0]]
    setting = Setting(shading=shading, segments=(int(label[1:]), int(label[1:]) // 2))  # type: ignore[arg-type]
    errors = Errors(0.5, mean, 30.0, 0.1, 0.1, 0.99, 0.05)
    return Measurement(scene, setting, Timing(Interval(median, low, high),
                                              Interval(0.1, 0.1, 0.1), 20), errors, 100)


# -- grid ------------------------------------------------------------------------------

def test_grid_combines_the_knobs_that_matter_and_prunes_the_rest() -> None:
    sphere = load_scene(SCENES / "single_directional.toml")
    knobs = levels(sphere, 4)
    settings = grid(sphere, 4)
    assert len(settings) == knobs.count() == 3 * 4 * 2 * 2  # shading, segments, specular, MSAA
    assert len({s.label() for s in settings}) == len(settings)  # each row names its setting
    assert all(s.shading and s.segments and s.specular_model for s in settings)
    assert not knobs.shadow_map_size and not knobs.texture_filter
    # A cube and a plane are exact at any tessellation; no specular light: no specular model.
    spot = load_scene(SCENES / "spot.toml")
    matte = replace(spot, lights=tuple(replace(light, specular=(0.0, 0.0, 0.0))
                                       for light in spot.lights))
    assert not levels(spot, 4).segments and levels(spot, 4).specular_model
    assert not levels(matte, 4).specular_model and len(grid(matte, 4)) == 3 * 2
    # Objects that mix Phong and Blinn: the scene's own mix is a level of its own.
    mixed = load_scene(SCENES / "materials.toml")
    assert levels(mixed, 4).specular_model == ("phong", "blinn", "scene")
    as_written = Setting(specular_model="scene").apply(mixed)
    assert [o.material.specular_model for o in as_written.objects] == \
        [o.material.specular_model for o in mixed.objects]
    assert "scene's specular models" in Setting(specular_model="scene").label()
    # MSAA levels above the driver's are left out.
    assert levels(sphere, 0).samples == (0,)
    shadows = levels(load_scene(SCENES / "shadows.toml"), 4)
    assert shadows.shadow_map_size and shadows.shadow_pcf and not shadows.texture_filter
    textured = grid(load_scene(SCENES / "textured.toml"), 4, full=True)
    assert {s.texture_filter for s in textured} == {"nearest", "bilinear", "trilinear"}
    assert {s.dtype for s in textured} == {"uint8", "float16", "float32"}
    assert len(textured) == 3 * 6 * 2 * 3 * 3 * 3


def test_setting_applies_shadow_maps_and_texture_filters() -> None:
    scene = load_scene(SCENES / "shadows.toml")
    applied = Setting(shadow_map_size=512, shadow_pcf=1).apply(scene)
    assert applied.lights[0].shadow_map_size == 512 and applied.lights[0].shadow_filter == "none"
    applied = Setting(shadow_pcf=5).apply(scene)
    assert applied.lights[0].shadow_filter == "pcf" and applied.lights[0].shadow_pcf == 5
    textured = Setting(texture_filter="nearest").apply(load_scene(SCENES / "textured.toml"))
    assert {o.material.texture.filter for o in textured.objects  # type: ignore[union-attr]
            } == {"nearest"}


# -- timing ----------------------------------------------------------------------------

def test_median_interval_is_the_median_with_a_bootstrap_interval() -> None:
    rounds = [[1.0, 1.1, 0.9, 1.0], [1.2, 1.0, 1.1, 1.0], [3.0, 1.0, 1.0, 1.1]]
    interval = median_interval(rounds)
    assert interval.median == pytest.approx(1.0)
    assert interval.low <= interval.median <= interval.high < 3.0
    assert median_interval(rounds) == interval  # fixed seed: same frames, same interval
    assert median_interval([[2.0] * 5] * 3) == Interval(2.0, 2.0, 2.0)
    wide = median_interval([[1.0, 5.0], [2.0, 9.0], [3.0, 7.0]])
    assert wide.high - wide.low > interval.high - interval.low
    with pytest.raises(ValueError, match="no timings"):
        median_interval([])


class _Recorder:
    """A renderer that records which scene each draw was for and takes no time."""

    max_meshes, max_targets = 32, 4

    def __init__(self) -> None:
        self.drawn: list[int] = []

    def draw(self, scene: Scene, **_: object) -> None:
        self.drawn.append(scene.objects[0].mesh.triangle_count)

    def read_back(self, **_: object) -> None:
        pass


def test_timing_is_interleaved_round_robin_with_a_warm_up_per_round() -> None:
    scene = load_scene(SCENES / "single_directional.toml")
    settings = [Setting(segments=(8, 4)), Setting(segments=(16, 8)), Setting(segments=(32, 16))]
    recorder = _Recorder()
    timings = time_settings(recorder, scene, settings, rounds=3, frames=2)  # type: ignore[arg-type]
    order = [recorder.drawn[i] for i in range(0, len(recorder.drawn), 3)]  # one per block
    triangles = [s.apply(scene).objects[0].mesh.triangle_count for s in settings]
    # Round r starts at setting r: 0 1 2 | 1 2 0 | 2 0 1, each block 1 warm-up + 2 frames.
    assert order == [triangles[i] for i in (0, 1, 2, 1, 2, 0, 2, 0, 1)]
    assert len(recorder.drawn) == 3 * 3 * 3
    assert all(t.frames == 6 and t.frame.low <= t.frame.median <= t.frame.high
               for t in timings)
    assert (recorder.max_meshes, recorder.max_targets) == (32, 4)  # caches restored


# -- metrics ---------------------------------------------------------------------------

def test_interior_mask_keeps_pixels_away_from_silhouettes() -> None:
    ids = np.full((12, 12), -1)
    ids[2:10, 2:10] = 0
    ids[2:10, 6:10] = 1
    mask = interior_mask(ids, None, margin=1)
    assert mask[5, 3] and mask[5, 8] and not mask[5, 5] and not mask[5, 6]  # edge 0|1
    assert not mask[2, 4] and not mask[0, 0]
    rendered = ids.copy()
    rendered[3, 3] = -1  # the render misses a pixel: it and its neighbours are not interior
    assert not interior_mask(ids, rendered, margin=1)[4, 4]


def test_interior_error_shows_shading_and_ignores_a_moved_silhouette() -> None:
    reference = np.zeros((20, 20, 4))
    ids = np.full((20, 20), -1)
    reference[4:16, 4:16, :3] = 0.5
    ids[4:16, 4:16] = 0
    interior = interior_mask(ids, None)
    moved = np.round(reference * 255).astype(np.uint8)
    moved[4:16, 16, :3] = 128  # the silhouette one pixel wider
    errors = image_errors(moved, reference, interior, metrics=("mean",))
    assert errors.max_error > 0.45 and errors.interior_max_error < 0.003
    shaded = moved.copy()
    shaded[9, 9, :3] = 140  # a shading error in the middle
    assert image_errors(shaded, reference, interior, ("mean",)).interior_max_error == \
        pytest.approx(abs(140 / 255 - 0.5))
    assert math.isnan(errors.ssim) and math.isnan(errors.flip_mean)  # not asked for


@pytest.mark.skipif(not (available("ssim") and available("flip")),
                    reason="needs the metrics extra (scikit-image, flip-evaluator)")
def test_ssim_and_flip_are_zero_error_for_identical_images_and_grow_with_noise() -> None:
    rng = np.random.default_rng(3)
    reference = np.zeros((32, 32, 4))
    reference[..., :3] = np.linspace(0.2, 0.8, 32)[None, :, None]
    same = image_errors(reference.astype(np.float32), reference)
    assert same.ssim == pytest.approx(1.0) and same.flip_mean == pytest.approx(0.0, abs=1e-6)
    noisy = reference.copy()
    noisy[..., :3] += rng.normal(0, 0.05, (32, 32, 3))
    worse = image_errors(noisy.astype(np.float32), reference)
    assert worse.ssim < 0.9 and worse.flip_mean > 0.02
    assert worse.error("ssim") == pytest.approx(1 - worse.ssim)


# -- front and choice ------------------------------------------------------------------

def test_front_counts_overlapping_timings_as_ties() -> None:
    rows = [_row("f8", 1.0, 0.9, 1.1, 0.010),      # fastest, least accurate: on the front
            _row("g16", 2.0, 1.8, 2.2, 0.005),     # beaten by p16: tied time, less accurate
            _row("p16", 2.1, 1.9, 2.5, 0.003),     # ties g16 in time and is more accurate
            _row("g32", 3.0, 2.9, 3.1, 0.006),     # slower and worse than p16: beaten
            _row("p32", 4.0, 3.8, 4.4, 0.003)]     # as accurate as p16, clearly slower
    assert [rows[i].setting.label() for i in front(rows, "mean")] == \
        [rows[0].setting.label(), rows[2].setting.label()]
    # Ties do not chain: c ties b and beats it, b ties a, but a stays (c is clearly slower).
    chain = [_row("f8", 1.0, 0.9, 1.3, 0.020), _row("g8", 1.2, 1.0, 3.0, 0.010),
             _row("p8", 2.8, 2.5, 3.5, 0.005)]
    assert front(chain, "mean") == [0, 2]
    # Intervals that only touch at their tails are not a tie: both medians lie outside.
    apart = [_row("f8", 1.0, 0.9, 1.5, 0.010), _row("g8", 2.0, 1.4, 2.6, 0.005)]
    assert front(apart, "mean") == [0, 1]
    twins = [_row("f8", 1.0, 0.8, 1.2, 0.01), _row("g8", 1.1, 0.9, 1.3, 0.01)]
    assert front(twins, "mean") == [0, 1]  # equal error, tied time: neither beats the other


def test_choice_prefers_the_more_accurate_within_the_timing_noise() -> None:
    rows = [_row("g16", 1.50, 1.2, 1.9, 0.0040),   # fastest median...
            _row("p16", 1.60, 1.3, 2.0, 0.0025),   # ...but this one ties it and is better
            _row("p64", 3.00, 2.8, 3.2, 0.0012)]
    choice = choose(rows, 0.003)
    assert choice.measurement is rows[1] and choice.runner_up is rows[2]
    summary = choice.summary()
    assert "chose phong, segments 16x8" in summary and "1.60 [1.30, 2.00] ms" in summary
    assert "runner-up: phong, segments 64x32" in summary
    assert choose(rows, 0.002).measurement is rows[2]
    assert choose(rows, 0.002).runner_up is None
    # Tails that overlap are no tie: the fast setting is not given up for a 5x slower one.
    skewed = [_row("g32", 2.8, 2.1, 10.3, 0.006), _row("g64", 15.4, 9.0, 27.5, 0.002)]
    assert choose(skewed, 0.01).measurement is skewed[0]
    assert choose(skewed, 0.01).runner_up is skewed[1]
    with pytest.raises(PyshadeError, match="most accurate, phong, segments 64x32"):
        choose(rows, 0.001)
    with pytest.raises(PyshadeError, match="must be positive"):
        choose(rows, 0.0)


def test_recorded_measurements_always_give_the_same_choice(tmp_path: Path) -> None:
    # Measured with `pyshade bench scenes/single_directional.toml --size 256x256` (the
    # default grid, 5 rounds x 4 frames, under load).
    recorded = read_csv(RECORDED)
    assert len(recorded) == 48 and any(r.pareto for r in recorded)
    write_csv(recorded, tmp_path / "again.csv")
    assert read_csv(tmp_path / "again.csv") == recorded  # the CSV keeps every figure
    shuffler = random.Random(7)
    for metric, budget in (("mean", 0.003), ("mean", 0.0015), ("interior_max", 0.02),
                           ("max", 0.5), ("ssim", 0.002), ("flip", 0.05)):
        first = choose(recorded, budget, metric)  # type: ignore[arg-type]
        for _ in range(20):
            shuffled = recorded[:]
            shuffler.shuffle(shuffled)
            again = choose(shuffled, budget, metric)  # type: ignore[arg-type]
            assert again.measurement == first.measurement
            assert again.runner_up == first.runner_up
        chosen = first.measurement
        assert chosen.error(metric) <= budget  # type: ignore[arg-type]
        # Nothing within the budget on the front is clearly faster than the choice.
        assert not any(m.error(metric) <= budget and m.frame.high < chosen.frame.low  # type: ignore[arg-type]
                       for m in first.front)
