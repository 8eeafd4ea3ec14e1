"""Numerical stability at the extremes: the GLSL functions against the twin, on the GPU.

Property tests (hypothesis) draw batches of vectors whose magnitudes span 1e-15..1e15,
with zero vectors, grazing angles and opposite pairs mixed in, and compare each GLSL
function with its float64 twin evaluated on the same float32 inputs. Fixed cases pin
the documented rule of every extreme (docs/lighting.md: "Degenerate cases and extremes").
Nothing may be NaN or Inf.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pyshade.compare import edge_pixels
from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.reference import lighting as ref
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Transform, load_scene, meshes

from ..conftest import SCENES
from ..support.reference_check import check_against_reference

EXPONENTS = [0.0, 1.0, 200.0, 1e3, 1e4, 1e6]
COSINE_TOLERANCE = 2e-6  # float32 cosines vs float64, with the inputs' own rounding
BATCH = 512


# The generic vector helpers live in shaders/math/, the rest in shaders/lighting/.
MATH = {"safe_normalize", "safe_pow", "safe_cosine", "unit_cosine", "reflection_vector"}


def _gpu(backend: str, name: str, returns: str, **args: tuple[str, np.ndarray]) -> np.ndarray:
    folder = "math" if name in MATH else "lighting"
    return run_glsl_function(f"{folder}/{name}.glsl", name, returns, args, backend=backend)


def _vectors(rng: np.random.Generator, n: int, low: float, high: float) -> np.ndarray:
    """Random directions with log-uniform magnitudes in [10^low, 10^high]; some zero."""
    directions = rng.normal(size=(n, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    magnitudes = 10.0 ** rng.uniform(low, high, size=(n, 1))
    vectors = (directions * magnitudes).astype(np.float32)
    vectors[rng.random(n) < 0.05] = 0.0
    return vectors


magnitude_range = st.tuples(st.integers(-15, 15), st.integers(-15, 15)).map(sorted)


def _batch(seed: int, span: list[int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    a = _vectors(rng, BATCH, span[0], span[1])
    b = _vectors(rng, BATCH, span[0], span[1])
    c = _vectors(rng, BATCH, span[0], span[1])
    # Grazing pairs: b nearly perpendicular to a, from both sides.
    k = BATCH // 8
    perpendicular = np.cross(a[:k].astype(np.float64), rng.normal(size=(k, 3)))
    tilt = rng.choice([-1e-7, -1e-6, 1e-7, 1e-6, 0.0], size=(k, 1))
    b[:k] = (perpendicular / np.maximum(np.linalg.norm(perpendicular, axis=1, keepdims=True),
                                        1e-300) + tilt * a[:k] /
             np.maximum(np.linalg.norm(a[:k], axis=1, keepdims=True), 1e-30)).astype(np.float32)
    # Opposite pairs: c = -a scaled (s = -v).
    c[k:2 * k] = (-a[k:2 * k] * rng.uniform(0.1, 10.0, size=(k, 1))).astype(np.float32)
    return a, b, c


@settings(max_examples=12, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**31), span=magnitude_range)
def test_cosines_and_normalisation_at_every_scale(backend: str, seed: int,
                                                  span: list[int]) -> None:
    a, b, _ = _batch(seed, span)
    cosine = _gpu(backend, "safe_cosine", "float", a=("vec3", a), b=("vec3", b))
    expected = ref.safe_cosine(a, b)
    assert np.isfinite(cosine).all()
    np.testing.assert_allclose(cosine, expected, atol=COSINE_TOLERANCE)
    unit = _gpu(backend, "safe_normalize", "vec3", a=("vec3", a))
    assert np.isfinite(unit).all()
    np.testing.assert_allclose(unit, ref.safe_normalize(a), atol=COSINE_TOLERANCE)
    lambert = _gpu(backend, "lambert", "float", s=("vec3", a), m=("vec3", b))
    np.testing.assert_allclose(lambert, ref.lambert(a, b), atol=COSINE_TOLERANCE)


def _agree_in_cosine_space(gpu: np.ndarray, twin: np.ndarray, f: float,
                           tolerance: np.ndarray | float) -> None:
    """c^f results agree if the cosines they come from agree within ``tolerance``.

    For large f a float32 rounding of c (1e-7) moves c^f by a factor exp(f * 1e-7):
    comparing c itself (the f-th root) states the error at its source. Results the
    GPU's float32 flushes to 0 (c^f < 1e-37) count as agreeing with a twin below 1e-30.
    """
    assert np.isfinite(gpu).all()
    if f == 0.0:
        np.testing.assert_array_equal(gpu, 1.0)
        return
    gpu64 = gpu.astype(np.float64)
    underflow = (gpu64 == 0.0) & (twin < 1e-30)
    c_gpu = np.power(np.maximum(gpu64, 0.0), 1.0 / f)
    c_twin = np.power(np.maximum(twin, 0.0), 1.0 / f)
    error = np.where(underflow, 0.0, np.abs(c_gpu - c_twin))
    assert (error <= tolerance).all(), f"worst cosine error {error.max():.3g} at f={f}"


@pytest.mark.parametrize("f", EXPONENTS)
@settings(max_examples=6, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**31), span=magnitude_range)
def test_specular_factors_at_every_scale_and_exponent(backend: str, f: float, seed: int,
                                                      span: list[int]) -> None:
    s, m, v = _batch(seed, span)
    exponent = np.full(BATCH, f, np.float32)
    args = {"s": ("vec3", s), "m": ("vec3", m), "v": ("vec3", v), "f": ("float", exponent)}
    phong = _gpu(backend, "phong", "float", **args)
    _agree_in_cosine_space(phong, ref.phong(s, m, v, exponent), f, 4 * COSINE_TOLERANCE)
    blinn = _gpu(backend, "blinn", "float", **args)
    # Near s = -v the halfway vector's direction carries float32 noise ~1e-7 / |h|.
    h = np.linalg.norm(ref.halfway(s, v), axis=1)
    noise = COSINE_TOLERANCE + 2e-7 / np.maximum(h, ref.HALFWAY_EPSILON)
    _agree_in_cosine_space(blinn, ref.blinn(s, m, v, exponent), f, noise)


def test_fixed_extremes(backend: str) -> None:
    up = [0.0, 1.0, 0.0]
    cases = {
        # name: (s, m, v, f, expected blinn, expected phong)
        "aligned f=1e6": (up, up, up, 1e6, 1.0, 1.0),
        # h = v there, so Blinn's factor is 1; lambert = 0 gates it in light_contribution.
        "light at the point": ([0, 0, 0], up, up, 8.0, 1.0, 0.0),
        "eye at the point": (up, up, [0, 0, 0], 8.0, 1.0, 0.0),
        "s = -v": ([1, 1, 0], up, [-1, -1, 0], 8.0, 0.0, 0.0),
        "zero normal": (up, [0, 0, 0], up, 8.0, 0.0, 0.0),
        "tiny normal": (up, [0, 1e-30, 0], up, 8.0, 1.0, 1.0),
        "huge normal": (up, [0, 1e30, 0], up, 8.0, 1.0, 1.0),
        "f = 0 behind": ([0, -1, 0], up, up, 0.0, 1.0, 1.0),
    }
    s = np.array([c[0] for c in cases.values()], np.float32)
    m = np.array([c[1] for c in cases.values()], np.float32)
    v = np.array([c[2] for c in cases.values()], np.float32)
    f = np.array([c[3] for c in cases.values()], np.float32)
    args = {"s": ("vec3", s), "m": ("vec3", m), "v": ("vec3", v), "f": ("float", f)}
    blinn = _gpu(backend, "blinn", "float", **args)
    phong = _gpu(backend, "phong", "float", **args)
    for i, (name, case) in enumerate(cases.items()):
        assert blinn[i] == pytest.approx(case[4], abs=1e-6), name
        assert phong[i] == pytest.approx(case[5], abs=1e-6), name
    np.testing.assert_allclose(blinn, ref.blinn(s, m, v, f), atol=1e-6)
    np.testing.assert_allclose(phong, ref.phong(s, m, v, f), atol=1e-6)


def _scaled(scene: Scene, k: float) -> Scene:
    camera = scene.camera
    camera = replace(camera, eye=tuple(k * c for c in camera.eye),  # type: ignore[arg-type]
                     target=tuple(k * c for c in camera.target),  # type: ignore[arg-type]
                     near=k * camera.near, far=k * camera.far)
    lights = tuple(replace(light, position=tuple(k * c for c in light.position))  # type: ignore[arg-type]
                   for light in scene.lights)
    objects = tuple(replace(o, transform=Transform(
        translate=tuple(k * c for c in o.transform.translate),  # type: ignore[arg-type]
        rotate=o.transform.rotate, scale=tuple(k * c for c in o.transform.scale)))  # type: ignore[arg-type]
        for o in scene.objects)
    return replace(scene, camera=camera, lights=lights, objects=objects)


@pytest.mark.parametrize("k", [1e-6, 1e6])
def test_scene_scale_does_not_change_the_image(renderer: Renderer, k: float) -> None:
    # Directional and unattenuated lights only: then the image is scale-invariant.
    scene = load_scene(SCENES / "materials.toml")
    scene = replace(scene, lights=tuple(replace(light, attenuation=(1.0, 0.0, 0.0))
                                        for light in scene.lights))
    unit = renderer.render(scene).color.astype(int)
    scaled = renderer.render(_scaled(scene, k), dtype="float32").color
    assert np.isfinite(scaled).all()
    eight = np.round(np.clip(scaled, 0, 1) * 255).astype(int)
    differing = np.abs(unit - eight).max(axis=-1)
    assert differing.max() <= 1 or (differing > 1).mean() < 0.002  # silhouettes may move
    check_against_reference(renderer, _scaled(scene, k), f"scale-{k:g}")


def test_near_far_ratio_of_a_million(renderer: Renderer) -> None:
    """With near/far = 1e-6 a 24-bit depth buffer separates surfaces farther apart than
    about d^2 2^-24 / near (5 cm at d = 3 here); only closer surfaces (the seams where
    objects interpenetrate) may resolve differently from the float64 reference."""
    scene = load_scene(SCENES / "interpenetrating.toml")
    near, far = 1e-5, 10.0
    scene = replace(scene, camera=replace(scene.camera, near=near, far=far))
    frame = renderer.render(scene, dtype="float32")
    assert np.isfinite(frame.color).all()
    gpu = renderer.render(scene).color.astype(int)
    reference = render_reference(scene)
    expected = to_unorm8(reference.color).astype(int)
    off = np.abs(gpu - expected).max(axis=-1) > 1
    edges = edge_pixels(reference.object_id, reference.depth, near=near, far=far)
    interior_off = off & ~edges
    # Distance to the nearest and second-nearest surface, object by object.
    depths = np.stack([render_reference(replace(scene, objects=(o,))).depth
                       for o in scene.objects])
    distance = near * far / (far - depths * (far - near))
    nearest_two = np.sort(distance, axis=0)[:2]
    gap = nearest_two[1] - nearest_two[0]
    resolution = nearest_two[0] ** 2 * 2.0 ** -24 / near
    unresolvable = gap < 4 * resolution
    assert (interior_off <= unresolvable).all(), (
        f"{int((interior_off & ~unresolvable).sum())} pixels differ where depth resolves")
    assert interior_off.mean() < 0.01


def _extreme_scenes() -> dict[str, Scene]:
    camera = Camera(eye=(0.0, 1.0, 3.0), size=(48, 40))
    sphere = meshes.sphere(1.0, (24, 12))
    zero_normals = meshes.Mesh(sphere.positions, np.zeros_like(sphere.normals), sphere.faces)
    degenerate = meshes.Mesh([[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]],
                             [[0, 0, 1]] * 4, [[0, 1, 2], [0, 1, 3]])
    bright = Light("point", position=(0.0, 1.0, 0.0), attenuation=(0.0, 0.0, 1e-6),
                   diffuse=(1e6,) * 3, specular=(1e6,) * 3)
    at_vertex = Light("point", position=tuple(float(c) for c in sphere.positions[5]),
                      attenuation=(0.0, 1.0, 0.0))
    shiny = Material(shininess=1e6, specular=(1e6,) * 3)
    return {
        "f = 1e6, intensities 1e6": Scene(camera, (bright,), (SceneObject(sphere, shiny),)),
        "zero normals": Scene(camera, (bright,), (SceneObject(zero_normals),)),
        "degenerate triangles": Scene(camera, (bright,), (SceneObject(degenerate),)),
        "light at a vertex, kc = 0": Scene(camera, (at_vertex,), (SceneObject(sphere),)),
        "eye on the surface": Scene(replace(camera, eye=(0.0, 0.0, 1.0), near=1e-6),
                                    (bright,), (SceneObject(sphere),)),
        "f = 0 ungated": Scene(camera, (bright,), (SceneObject(sphere, Material(shininess=0)),),
                               gated_specular=False),
    }


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
@pytest.mark.parametrize("name", list(_extreme_scenes()))
def test_no_nan_or_inf_reaches_an_image(renderer: Renderer, name: str, shading: str) -> None:
    scene = _extreme_scenes()[name]
    scene = replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))
    color = renderer.render(scene, dtype="float32").color
    assert np.isfinite(color).all(), f"{name}: {np.count_nonzero(~np.isfinite(color))} values"
    assert (color >= 0).all()
