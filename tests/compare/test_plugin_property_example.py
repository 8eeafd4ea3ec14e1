"""docs/testing-plugin.md's example of a property-based test: hypothesis draws batches of
GLSL values (``pyshade.testing.strategies``), each batch runs in one GPU call and through
the NumPy twin, and a failure shrinks to the smallest batch that still fails.

Needs hypothesis (``pip install hypothesis``).
"""

from pathlib import Path

import numpy as np

from pyshade.reference import lighting
from pyshade.testing import strategies as gst

MY_SHADER = """
// Rec. 709 luminance of a linear RGB colour.
float luminance(vec3 rgb) { return dot(rgb, vec3(0.2126, 0.7152, 0.0722)); }
"""


def luminance(rgb: np.ndarray) -> np.ndarray:
    return rgb.astype(np.float64) @ [0.2126, 0.7152, 0.0722]


def test_my_luminance_holds_for_any_colours(glsl_function, tmp_path: Path) -> None:
    path = tmp_path / "luminance.glsl"
    path.write_text(MY_SHADER)
    gst.check_against_twin(glsl_function, str(path), "luminance", "float", luminance,
                           atol=1e-7, rgb=("vec3", gst.colour()))


def test_pyshade_blinn_holds_for_any_unit_vectors(glsl_function) -> None:
    def twin(s: np.ndarray, m: np.ndarray, v: np.ndarray, f: np.ndarray) -> np.ndarray:
        return lighting.blinn(s.astype(np.float64), m, v, f)

    # float32 cosines are good to about 1e-7; an exponent f multiplies that by f.
    gst.check_against_twin(glsl_function, "lighting/blinn.glsl", "blinn", "float", twin,
                           atol=2e-5, s=("vec3", gst.unit_vec3()), m=("vec3", gst.unit_vec3()),
                           v=("vec3", gst.unit_vec3()), f=("float", gst.float32(0.0, 10.0)))
