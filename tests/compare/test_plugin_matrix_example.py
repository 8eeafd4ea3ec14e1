"""docs/testing-plugin.md's example of testing a GLSL function of matrices (and integers):
a user's normal-matrix transform and a texel index, each held to NumPy.

Matrices are given rows first, as written on paper: a mat4 is an (N, 4, 4) array whose
``a[i] @ v`` is GLSL's ``m * v``; a non-square matCxR (C columns, R rows) is (N, R, C).
Integers come back exact, so they are compared with ``==``.
"""

from pathlib import Path

import numpy as np

from pyshade.testing import assert_glsl_close

MY_SHADER = """
// The normal matrix's product: normals stay perpendicular to surfaces under any model
// matrix, scaled and sheared ones included.
vec3 transform_normal(mat4 model, vec3 n) {
    return normalize(transpose(inverse(mat3(model))) * n);
}

// The texel a texture coordinate falls in, clamped to the image.
ivec2 texel_of(vec2 uv, ivec2 size) {
    return clamp(ivec2(floor(uv * vec2(size))), ivec2(0), size - 1);
}
"""


def transform_normal(model: np.ndarray, n: np.ndarray) -> np.ndarray:
    """The NumPy twin: (M^-1)^T n, normalised, in float64."""
    normal_matrix = np.swapaxes(np.linalg.inv(model[:, :3, :3]), 1, 2)
    out = np.einsum("nij,nj->ni", normal_matrix, n)
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def test_my_normal_transform_matches_numpy(glsl_function, tmp_path: Path) -> None:
    path = tmp_path / "my_functions.glsl"
    path.write_text(MY_SHADER)
    rng = np.random.default_rng(1)
    # Well-conditioned model matrices: rotation-ish plus scale, translation in column 3.
    model = np.tile(np.eye(4), (500, 1, 1))
    model[:, :3, :3] += rng.uniform(-0.4, 0.4, size=(500, 3, 3))
    model[:, :3, 3] = rng.normal(size=(500, 3))
    n = rng.normal(size=(500, 3))
    gpu = glsl_function(path, "transform_normal", "vec3", model=("mat4", model), n=("vec3", n))
    assert gpu.shape == (500, 3)
    assert_glsl_close(gpu, transform_normal(model, n), atol=2e-6,
                      inputs={"model": model, "n": n})


def test_my_texel_index_is_exact(glsl_function, tmp_path: Path) -> None:
    path = tmp_path / "my_functions.glsl"
    path.write_text(MY_SHADER)
    uv = np.array([[0.0, 0.0], [0.999, 0.5], [1.5, -0.2], [0.25, 0.75]])
    size = np.array([[4, 2], [4, 2], [4, 2], [8, 8]])
    gpu = glsl_function(path, "texel_of", "ivec2", uv=("vec2", uv), size=("ivec2", size))
    assert gpu.dtype == np.int32
    assert gpu.tolist() == [[0, 0], [3, 1], [3, 0], [2, 6]]
