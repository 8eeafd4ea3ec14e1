"""Each GLSL lighting function against its NumPy twin, over random and degenerate inputs.

The GPU evaluates the function itself (pyshade.compare.glsl_eval); the twin gets the same
float32 inputs promoted to float64. Degenerate rows (zero vectors, s = -v, f = 0,
grazing angles) must give the documented value on both sides and never NaN.
"""

from __future__ import annotations

import numpy as np
import pytest

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.gpu import std140 as blocks
from pyshade.reference import lighting as ref
from pyshade.scene import Light


def _vectors(rng: np.random.Generator, n: int) -> np.ndarray:
    return rng.normal(size=(n, 3)).astype(np.float32)


def _degenerate(n: int) -> dict[str, np.ndarray]:
    zero = np.zeros((n, 3), np.float32)
    up = np.tile(np.float32([0, 1, 0]), (n, 1))
    return {"zero": zero, "up": up, "down": -up}


# The generic vector helpers live in shaders/math/, the rest in shaders/lighting/.
MATH = {"safe_normalize", "safe_pow", "safe_cosine", "unit_cosine", "reflection_vector"}


def _gpu(backend: str, name: str, returns: str, **args: tuple[str, np.ndarray]) -> np.ndarray:
    folder = "math" if name in MATH else "lighting"
    return run_glsl_function(f"{folder}/{name}.glsl", name, returns, args, backend=backend)


N = 2000


def test_safe_cosine_and_lambert(backend: str, rng: np.random.Generator) -> None:
    a, b = _vectors(rng, N), _vectors(rng, N)
    a[:10] = 0.0  # zero vectors: cosine 0
    b[10:20] = a[10:20] * 3.5  # parallel: cosine 1
    for name, twin in (("safe_cosine", ref.safe_cosine), ("lambert", ref.lambert)):
        argument_names = ("a", "b") if name == "safe_cosine" else ("s", "m")
        gpu = _gpu(backend, name, "float", **{argument_names[0]: ("vec3", a),
                                                argument_names[1]: ("vec3", b)})
        expected = twin(a.astype(np.float64), b.astype(np.float64))
        assert np.isfinite(gpu).all()
        np.testing.assert_allclose(gpu, expected, atol=2e-6)
        np.testing.assert_array_equal(gpu[:10], 0.0)
    np.testing.assert_allclose(expected[10:20], 1.0, atol=1e-12)


def test_safe_normalize_and_halfway(backend: str, rng: np.random.Generator) -> None:
    s, v = _vectors(rng, N), _vectors(rng, N)
    s[:10] = 0.0
    v[10:20] = -s[10:20] * 2.0  # s = -v direction: zero halfway vector
    gpu = _gpu(backend, "safe_normalize", "vec3", a=("vec3", s))
    np.testing.assert_allclose(gpu, ref.safe_normalize(s.astype(np.float64)), atol=1e-6)
    np.testing.assert_array_equal(gpu[:10], 0.0)
    gpu = _gpu(backend, "halfway", "vec3", s=("vec3", s), v=("vec3", v))
    expected = ref.halfway(s.astype(np.float64), v.astype(np.float64))
    np.testing.assert_allclose(gpu, expected, atol=2e-6)
    np.testing.assert_allclose(gpu[10:20], 0.0, atol=2e-7)


def test_reflection_vector(backend: str, rng: np.random.Generator) -> None:
    s, m = _vectors(rng, N), _vectors(rng, N)
    m[:10] = 0.0
    gpu = _gpu(backend, "reflection_vector", "vec3", s=("vec3", s), m=("vec3", m))
    expected = ref.reflection_vector(s.astype(np.float64), m.astype(np.float64))
    np.testing.assert_allclose(gpu, expected, atol=1e-5, rtol=1e-5)
    np.testing.assert_array_equal(gpu[:10], 0.0)
    # |r| = |s| and the angle to m is kept: a real mirror.
    keep = slice(10, None)
    np.testing.assert_allclose(np.linalg.norm(expected[keep], axis=1),
                               np.linalg.norm(s[keep], axis=1), rtol=1e-6)


@pytest.mark.parametrize("f", [0.0, 1.0, 8.0, 64.0, 200.0])
def test_phong_and_blinn(backend: str, rng: np.random.Generator, f: float) -> None:
    s, m, v = _vectors(rng, N), _vectors(rng, N), _vectors(rng, N)
    m[:5] = 0.0          # no normal
    s[5:10] = -v[5:10]   # zero halfway vector
    s[10:15] = 0.0       # light at the point
    exponent = np.full(N, f, np.float32)
    for name, twin in (("phong", ref.phong), ("blinn", ref.blinn)):
        gpu = _gpu(backend, name, "float", s=("vec3", s), m=("vec3", m), v=("vec3", v),
                   f=("float", exponent))
        expected = twin(s.astype(np.float64), m.astype(np.float64), v.astype(np.float64),
                        exponent.astype(np.float64))
        assert np.isfinite(gpu).all()
        # float32 cosines are good to ~1e-7; the exponent amplifies that by f.
        np.testing.assert_allclose(gpu, expected, atol=2e-6 * max(f, 1.0))
        if f == 0.0:
            np.testing.assert_array_equal(gpu, 1.0)  # x^0 = 1, even 0^0
        else:
            assert (gpu[:5] == 0).all()
    if f > 0:
        blinn = _gpu(backend, "blinn", "float", s=("vec3", s), m=("vec3", m), v=("vec3", v),
                     f=("float", exponent))
        assert (blinn[5:10] == 0).all()


def test_safe_pow_edges(backend: str) -> None:
    c = np.float32([0.0, 0.0, 1.0, 0.5, 0.5, 1e-30, 1.0])
    f = np.float32([0.0, 3.0, 1e6, 1.0, 0.0, 2.0, 0.0])
    gpu = _gpu(backend, "safe_pow", "float", c=("float", c), f=("float", f))
    expected = ref.safe_pow(c.astype(np.float64), f.astype(np.float64))
    np.testing.assert_allclose(gpu, expected, atol=1e-7)
    np.testing.assert_allclose(expected, [1.0, 0.0, 1.0, 0.5, 1.0, 1e-60, 1.0], rtol=1e-7)


# light_direction and unit_halfway take a Light: wrappers set its type (and the member the
# host would have packed) so the functions run over arrays like the rest.
LIGHT_WRAPPERS = """
#include "lighting/light_direction.glsl"
#include "lighting/unit_halfway.glsl"
Light light_of_type(int type, vec3 from_host) {
    Light light;
    light.type = type;
    light.unit_direction = from_host;
    light.halfway = from_host;
    return light;
}
vec3 point_light_direction(vec3 s) {
    return light_direction(light_of_type(LIGHT_POINT, vec3(0.0)), s);
}
vec3 directional_light_direction(vec3 s, vec3 from_host) {
    return light_direction(light_of_type(LIGHT_DIRECTIONAL, from_host), s);
}
vec3 point_light_halfway(vec3 s_unit, vec3 v_unit) {
    return unit_halfway(light_of_type(LIGHT_POINT, vec3(0.0)), s_unit, v_unit);
}
vec3 directional_light_halfway(vec3 s_unit, vec3 v_unit, vec3 from_host) {
    return unit_halfway(light_of_type(LIGHT_DIRECTIONAL, from_host), s_unit, v_unit);
}
"""


def _wrapped(backend: str, tmp_path, name: str, defines: tuple[str, ...] = (),
             **args: tuple[str, np.ndarray]) -> np.ndarray:
    path = tmp_path / "light_wrappers.glsl"
    path.write_text(LIGHT_WRAPPERS)
    return run_glsl_function(str(path), name, "vec3", args, defines=defines,
                             backend=backend)


def test_unit_cosine(backend: str, rng: np.random.Generator) -> None:
    a = ref.safe_normalize(_vectors(rng, N)).astype(np.float32)
    b = ref.safe_normalize(_vectors(rng, N)).astype(np.float32)
    a[:10] = 0.0
    b[10:20] = a[10:20]  # parallel unit vectors: |dot| may round past 1, clamped
    gpu = _gpu(backend, "unit_cosine", "float", a=("vec3", a), b=("vec3", b))
    expected = ref.unit_cosine(a.astype(np.float64), b.astype(np.float64))
    np.testing.assert_allclose(gpu, expected, atol=2e-7)
    np.testing.assert_array_equal(gpu[:10], 0.0)
    assert (np.abs(gpu) <= 1.0).all()
    # On unit vectors it is safe_cosine, the general form lambert uses.
    np.testing.assert_allclose(expected, ref.safe_cosine(a, b), atol=3e-7)


def test_light_direction(backend: str, rng: np.random.Generator, tmp_path) -> None:
    s = _vectors(rng, N) * np.float32(1e3)
    s[:10] = 0.0
    gpu = _wrapped(backend, tmp_path, "point_light_direction", s=("vec3", s))
    point = Light("point", position=(0.0, 0.0, 0.0))
    np.testing.assert_allclose(gpu, ref.light_direction(point, s.astype(np.float64)),
                               atol=1e-6)
    np.testing.assert_array_equal(gpu[:10], 0.0)
    # A directional light's comes from the block, where pack_lights put it.
    packed = ref.safe_normalize(_vectors(rng, N)).astype(np.float32)
    gpu = _wrapped(backend, tmp_path, "directional_light_direction", s=("vec3", s),
                   from_host=("vec3", packed))
    np.testing.assert_array_equal(gpu, packed)


def test_unit_halfway(backend: str, rng: np.random.Generator, tmp_path) -> None:
    s = ref.safe_normalize(_vectors(rng, N)).astype(np.float32)
    v = ref.safe_normalize(_vectors(rng, N)).astype(np.float32)
    v[:10] = -s[:10]  # opposite: the zero vector, as halfway() rules
    point = Light("point", position=(0.0, 0.0, 0.0))
    gpu = _wrapped(backend, tmp_path, "point_light_halfway", s_unit=("vec3", s),
                   v_unit=("vec3", v))
    expected = ref.unit_halfway(point, s.astype(np.float64), v.astype(np.float64))
    np.testing.assert_allclose(gpu, expected, atol=1e-6)
    np.testing.assert_array_equal(gpu[:10], 0.0)
    # The general halfway() made unit length (it renormalises the float32 inputs).
    general = ref.safe_normalize(ref.halfway(s.astype(np.float64), v.astype(np.float64)))
    np.testing.assert_allclose(expected, general, atol=1e-6)
    # A directional light under an infinite viewer reads the packed vector; a local viewer
    # computes it per point.
    packed = np.tile(np.float32([0.0, 0.0, 1.0]), (N, 1))
    for defines, wanted in ((("PYSHADE_WITH_INFINITE_VIEWER true",), packed),
                            ((), expected)):
        gpu = _wrapped(backend, tmp_path, "directional_light_halfway", defines,
                       s_unit=("vec3", s), v_unit=("vec3", v), from_host=("vec3", packed))
        np.testing.assert_allclose(gpu, wanted, atol=1e-6)


def test_packed_lights_carry_the_frames_vectors() -> None:
    view = np.array([0.3, -0.2, 2.0])  # not unit length: pack_lights normalises it
    lights = [Light("directional", direction=(1e-3, 2e-3, -4e-3)),
              Light("directional", direction=tuple(-view)),  # behind the eye's view: h = 0
              Light("spot", position=(0.0, 2.0, 0.0), direction=(0.0, -5.0, 0.0))]
    packed = np.frombuffer(blocks.pack_lights(lights, 4, view_direction=view),
                           blocks.LIGHT_DTYPE)
    # Written out by hand, not with the twin functions pack_lights itself calls.
    v_unit = view / np.linalg.norm(view)
    for light, entry in zip(lights, packed, strict=False):
        s = np.array(light.direction)
        s_unit = s / np.linalg.norm(s)
        np.testing.assert_allclose(entry["unit_direction"], s_unit, atol=1e-7)
        h = s_unit + v_unit
        wanted = h / np.linalg.norm(h) if light.type == "directional" and \
            np.linalg.norm(h) > 1e-4 else np.zeros(3)
        np.testing.assert_allclose(entry["halfway"], wanted, atol=1e-7)
    np.testing.assert_array_equal(packed[1]["halfway"], 0.0)
    np.testing.assert_array_equal(packed[3]["unit_direction"], 0.0)  # padding: dark
    # A local viewer has no constant halfway vector: None packs zeros.
    local = np.frombuffer(blocks.pack_lights(lights, 4, view_direction=None),
                          blocks.LIGHT_DTYPE)
    np.testing.assert_array_equal(local["halfway"], 0.0)
    np.testing.assert_array_equal(local["unit_direction"], packed["unit_direction"])


SHADOWED_SUM_WRAPPER = """
#include "shadow/shadowed_sum.glsl"
vec3 sum_of_three(vec3 base, vec3 d0, vec3 d1, vec3 d2, vec4 s) {
    vec3 direct[PYSHADE_NUM_SHADOWS] = vec3[](d0, d1, d2);
    return shadowed_sum(base, direct, s);
}
"""


def test_shadowed_sum(backend: str, rng: np.random.Generator, tmp_path) -> None:
    path = tmp_path / "shadowed_sum_wrapper.glsl"
    path.write_text(SHADOWED_SUM_WRAPPER)
    base, *direct = (rng.uniform(0, 1, (N, 3)).astype(np.float32) for _ in range(4))
    seen = rng.uniform(0, 1, (N, 4)).astype(np.float32)
    seen[:10, :3] = 0.0  # fully shadowed: the base alone
    seen[10:20, :3] = 1.0  # fully lit: every part added
    seen[:, 3] = 0.5  # a fourth map's visibility that a three-map program must not read
    args = {"base": ("vec3", base), **{f"d{k}": ("vec3", d) for k, d in enumerate(direct)},
            "s": ("vec4", seen)}
    gpu = run_glsl_function(str(path), "sum_of_three", "vec3", args,
                            defines=("PYSHADE_NUM_SHADOWS 3",), backend=backend)
    expected = ref.shadowed_sum(base, direct, [seen[:, k] for k in range(3)])
    np.testing.assert_allclose(gpu, expected, atol=2e-6)
    np.testing.assert_array_equal(gpu[:10], base[:10])
