"""The README's example of a user's shader test, run as part of pyshade's own suite.

It uses only the pytest plugin's fixtures (``glsl_function``, ``pyshade_renderer``) and
``assert_images_close``, as a user's test file would.
"""

from pathlib import Path

import numpy as np
import pytest

import pyshade
from pyshade.testing import assert_images_close

MY_SHADER = """
// A user's own GLSL function, in a file of theirs: a wrapped-Lambert diffuse factor.
float wrapped_lambert(vec3 s, vec3 m, float wrap) {
    float c = dot(normalize(s), normalize(m));
    return max((c + wrap) / (1.0 + wrap), 0.0);
}
"""


def wrapped_lambert(s: np.ndarray, m: np.ndarray, wrap: np.ndarray) -> np.ndarray:
    """The NumPy twin of the GLSL above."""
    c = np.einsum("ij,ij->i", s / np.linalg.norm(s, axis=1, keepdims=True),
                  m / np.linalg.norm(m, axis=1, keepdims=True))
    return np.maximum((c + wrap) / (1.0 + wrap), 0.0)


def test_my_glsl_function_matches_numpy(glsl_function, tmp_path: Path) -> None:
    path = tmp_path / "wrapped_lambert.glsl"
    path.write_text(MY_SHADER)
    rng = np.random.default_rng(0)
    s, m = rng.normal(size=(1000, 3)), rng.normal(size=(1000, 3))
    wrap = rng.uniform(0, 1, size=1000)
    gpu = glsl_function(path, "wrapped_lambert", "float",
                        s=("vec3", s), m=("vec3", m), wrap=("float", wrap))
    np.testing.assert_allclose(gpu, wrapped_lambert(s, m, wrap), atol=1e-6)


def test_pyshade_blinn_matches_numpy(glsl_function) -> None:
    s = np.array([[0.0, 1.0, 0.0], [1.0, 1.0, 0.0]])
    m = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    v = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    f = np.array([8.0, 8.0])
    gpu = glsl_function("lighting/blinn.glsl", "blinn", "float",
                        s=("vec3", s), m=("vec3", m), v=("vec3", v), f=("float", f))
    expected = [1.0, np.cos(np.radians(22.5)) ** 8]
    np.testing.assert_allclose(gpu, expected, atol=1e-6)


def test_my_render_matches_a_reference(pyshade_renderer, tmp_path: Path) -> None:
    scene = pyshade.load_scene(Path(__file__).parent.parent / "scenes" / "spot.toml")
    image = pyshade_renderer.render(scene).color
    reference = pyshade.render(scene, backend=pyshade_renderer.backend)
    assert_images_close(image, reference, threshold=1)


def test_a_failing_comparison_writes_images(tmp_path: Path) -> None:
    black = np.zeros((8, 8, 4), np.uint8)
    white = np.full((8, 8, 4), 255, np.uint8)
    with pytest.raises(AssertionError, match=r"64 of 64 pixels .* Wrote") as info:
        assert_images_close(black, white, artifacts=tmp_path, name="demo")
    assert "demo-diff.png" in str(info.value)
    assert {p.name for p in tmp_path.iterdir()} == {"demo-actual.png", "demo-expected.png",
                                                    "demo-diff.png"}
    # A one-pixel shift of a line is forgiven with a position tolerance.
    line = black.copy()
    line[3, :, :] = 255
    shifted = black.copy()
    shifted[4, :, :] = 255
    assert_images_close(line, shifted, position_tolerance=1)
