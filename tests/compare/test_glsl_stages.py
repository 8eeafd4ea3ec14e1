"""glsl_eval's three stages give the same words, record which ran, and refuse what a stage
cannot do: derivatives outside the fragment stage, a compute stage without GL 4.3, more
output words than the fragment stage's eight targets."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyshade.compare.glsl_eval import GlslStageError, run_glsl_function
from pyshade.errors import ShaderCompileError
from pyshade.reference import lighting as ref

HERE = Path(__file__).parent / "glsl"
STAGES = ("fragment", "vertex", "compute")


@pytest.mark.parametrize("stage", STAGES)
def test_each_stage_runs_blinn_and_says_so(backend: str, stage: str,
                                           rng: np.random.Generator) -> None:
    n = 3000  # more than one texture line and one compute group
    s, m, v = (rng.normal(size=(n, 3)).astype(np.float32) for _ in range(3))
    f = rng.uniform(0, 200, n).astype(np.float32)
    gpu = run_glsl_function("lighting/blinn.glsl", "blinn", "float",
                            {"s": ("vec3", s), "m": ("vec3", m), "v": ("vec3", v),
                             "f": ("float", f)}, backend=backend, stage=stage)
    assert gpu.stage == stage and gpu.shape == (n,)
    expected = ref.blinn(s.astype(np.float64), m, v, f)
    np.testing.assert_allclose(gpu, expected, atol=2e-4)


def test_the_stages_agree_on_integer_and_matrix_work(backend: str,
                                                     rng: np.random.Generator) -> None:
    a = rng.integers(-1000, 1000, size=(700, 2))
    m = rng.normal(size=(700, 3, 2)).astype(np.float32)
    results = [run_glsl_function("types.glsl", "transposed", "mat3x2", {"m": ("mat2x3", m)},
                                 backend=backend, stage=stage, near=HERE) for stage in STAGES]
    sums = [run_glsl_function("types.glsl", "ivec_abs_sum", "ivec2",
                              {"v": ("ivec4", np.concatenate([a, a], axis=1))},
                              backend=backend, stage=stage, near=HERE) for stage in STAGES]
    for result, total in zip(results[1:], sums[1:], strict=True):
        assert np.array_equal(result, results[0]) and np.array_equal(total, sums[0])
    assert np.array_equal(sums[0][:, 0], np.abs(a).sum(axis=1))


def test_derivatives_compile_only_in_the_fragment_stage(backend: str) -> None:
    x = np.linspace(0, 1, 16)
    slope = run_glsl_function("derivatives.glsl", "screen_slope", "float", {"x": ("float", x)},
                              backend=backend, near=HERE)
    assert slope.shape == (16,) and np.all(np.isfinite(slope))
    with pytest.raises(ShaderCompileError, match=r"vertex stage"):
        run_glsl_function("derivatives.glsl", "screen_slope", "float", {"x": ("float", x)},
                          backend=backend, stage="vertex", near=HERE)


def test_a_large_output_needs_another_stage(backend: str) -> None:
    rows = np.zeros((2, 3, 4, 4), np.float32)
    rows[:, :] = np.eye(4)
    with pytest.raises(GlslStageError, match=r"more than the fragment stage's 32.*stage='vertex'"):
        run_glsl_function("stages.glsl", "three_identities", "mat4[3]", {"m": ("mat4[3]", rows)},
                          backend=backend, near=HERE)
    for stage in ("vertex", "compute"):
        out = run_glsl_function("stages.glsl", "three_identities", "mat4[3]",
                                {"m": ("mat4[3]", rows)}, backend=backend, stage=stage,
                                near=HERE)
        assert np.array_equal(out, rows)


def test_compute_is_refused_below_gl_4_3(backend: str, monkeypatch: pytest.MonkeyPatch) -> None:
    from pyshade.compare import glsl_eval
    from pyshade.render.renderer import get_renderer

    real = get_renderer(backend)

    class OldContext:
        version_code = 330

    class OldRenderer:
        ctx = OldContext()
        backend = real.backend

    monkeypatch.setattr(glsl_eval, "get_renderer", lambda _=None: OldRenderer())
    with pytest.raises(GlslStageError, match=r"needs OpenGL 4\.3.*is 3\.3"):
        glsl_eval.run_glsl_function("lighting/lambert.glsl", "lambert", "float",
                                    {"s": ("vec3", [[0, 1, 0]]), "m": ("vec3", [[0, 1, 0]])},
                                    stage="compute")


def test_an_unknown_stage_is_refused() -> None:
    with pytest.raises(GlslStageError, match="stage must be one of"):
        run_glsl_function("lighting/lambert.glsl", "lambert", "float",
                          {"s": ("vec3", [[0, 1, 0]])}, stage="geometry")
