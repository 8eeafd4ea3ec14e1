"""docs/testing-plugin.md's example of a user's shader test, run as part of pyshade's own
suite (tests/project/test_doc_snippets.py checks that the page shows this file as it is).

It uses only the pytest plugin's fixtures (``glsl_function``, ``pyshade_renderer``),
``assert_images_close`` and ``assert_glsl_close``, as a user's test file would, and needs
no file of pyshade's: its scene is built in code, and the render is held to pyshade's NumPy
twin (the reference rasteriser and the lighting equation in float64).
"""

from pathlib import Path

import numpy as np
import pytest

import pyshade
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.testing import assert_glsl_close, assert_images_close

# A spot light on a floor and a cube, as a scene file's tables would say it.
MY_SCENE = {
    "camera": {"eye": [0.0, 3.0, 3.0], "target": [0.0, 0.0, 0.0], "size": [96, 96]},
    "lights": [{"type": "spot", "position": [0.0, 2.0, 0.5], "direction": [0.0, -1.0, -0.2],
                "cutoff": 35, "exponent": 4, "attenuation": [1.0, 0.0, 0.05]}],
    "objects": [
        {"mesh": "plane", "size": [4.0, 4.0], "segments": [16, 16],
         "material": {"diffuse": [0.7, 0.7, 0.7], "specular": 0.3, "shininess": 16}},
        {"mesh": "cube", "size": 0.6,
         "transform": {"translate": [0.3, 0.3, 0.0], "rotate": [0.0, 35.0, 0.0]},
         "material": {"diffuse": [0.2, 0.6, 0.3], "shininess": 50}},
    ],
}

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
    # On failure: how many rows, the worst row's inputs, both values, ULPs and abs error.
    assert_glsl_close(gpu, wrapped_lambert(s, m, wrap), atol=1e-6,
                      inputs={"s": s, "m": m, "wrap": wrap})


def test_pyshade_blinn_matches_numpy(glsl_function) -> None:
    s = np.array([[0.0, 1.0, 0.0], [1.0, 1.0, 0.0]])
    m = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    v = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    f = np.array([8.0, 8.0])
    gpu = glsl_function("lighting/blinn.glsl", "blinn", "float",
                        s=("vec3", s), m=("vec3", m), v=("vec3", v), f=("float", f))
    expected = [1.0, np.cos(np.radians(22.5)) ** 8]
    np.testing.assert_allclose(gpu, expected, atol=1e-6)


def test_my_render_matches_the_numpy_twin(pyshade_renderer) -> None:
    scene = pyshade.scene_from_dict(MY_SCENE)
    image = pyshade_renderer.render(scene).color
    twin = render_reference(scene)  # the same frame drawn on the CPU in float64
    expected = to_unorm8(twin.color, scene.output_encoding)
    # Within one 8-bit level inside the surfaces; silhouette pixels, where the GPU's
    # fixed-point rasteriser and the twin's may pick different sides, a pixel apart.
    assert_images_close(image, expected, threshold=1, position_tolerance=1)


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
