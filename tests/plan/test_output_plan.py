"""Only the outputs asked for: each drawn into its own attachment and read back alone,
equal to the raw surface planes the twin tests read (the pre-plan way of computing them
on the CPU), and view_depth against its twin."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.plan.outputs import OutputPlan
from pyshade.reference.outputs import view_depth
from pyshade.render import OUTPUTS, Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Transform, load_scene, meshes
from pyshade.variant.output_layout import DATA_OUTPUTS

from ..conftest import SCENES

ALL = tuple(OUTPUTS)


def _legacy(renderer: Renderer, scene: Scene, outputs: tuple[str, ...],
            dtype: str = "uint8") -> dict[str, np.ndarray]:
    """The outputs computed on the CPU from the three raw surface planes."""
    return renderer.render(scene, outputs=outputs, surface_outputs=True,
                           dtype=dtype).outputs  # type: ignore[arg-type]


def test_view_depth_against_its_twin(backend: str, rng: np.random.Generator) -> None:
    points = rng.normal(size=(500, 3)).astype(np.float32) * 10
    eye = np.tile(np.float32([0.5, -2.0, 3.0]), (500, 1))
    forward = rng.normal(size=(500, 3))
    forward = (forward / np.linalg.norm(forward, axis=1, keepdims=True)).astype(np.float32)
    gpu = run_glsl_function("outputs/view_depth.glsl", "view_depth", "float",
                            {"P": ("vec3", points), "eye": ("vec3", eye),
                             "forward": ("vec3", forward)}, backend=backend)
    expected = view_depth(points, eye[0], forward.T).diagonal()
    np.testing.assert_allclose(gpu, expected, rtol=1e-5, atol=1e-5)
    # A point on the axis, 2.5 units in front of the eye.
    assert view_depth([0.0, 0.0, -2.5], [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]) == 2.5


@pytest.mark.parametrize("scene_name", ["interpenetrating.toml", "textured.toml",
                                        "shadows.toml", "mirror.toml",
                                        "gl21_fixed_function.toml"])
def test_planned_outputs_equal_the_surface_planes(renderer: Renderer, scene_name: str) -> None:
    scene = load_scene(SCENES / scene_name).with_size((72, 56))
    scene = replace(scene, background=(*scene.background[:3], 0.0))
    planned = renderer.render(scene, outputs=ALL).outputs
    legacy = _legacy(renderer, scene, ALL)
    assert set(planned) == set(legacy) == set(ALL)
    for name in ("color", "mask", "position", "uv", "window_depth", "alpha"):
        np.testing.assert_array_equal(planned[name], legacy[name], err_msg=name)
        assert planned[name].dtype == legacy[name].dtype, name
    # Depth and normals: float32 in the shader against float64 on the CPU.
    np.testing.assert_allclose(planned["depth"], legacy["depth"], rtol=2e-6, atol=1e-6)
    np.testing.assert_allclose(planned["normal"], legacy["normal"], atol=2e-7)
    assert planned["depth"].dtype == planned["normal"].dtype == np.float32
    assert planned["mask"].dtype == np.int32


@pytest.mark.parametrize("shading", ["gouraud", "flat", "wireframe"])
def test_each_subset_draws_and_reads_only_its_planes(renderer: Renderer, shading: str) -> None:
    sphere = SceneObject(meshes.sphere(1.0, (24, 12)), Material(), shading=shading)  # type: ignore[arg-type]
    scene = Scene(camera=Camera(eye=(0.4, 0.3, 3.0), size=(48, 40)),
                  lights=(Light("directional", direction=(0.3, 1.0, 0.6)),), objects=(sphere,),
                  background=(0.1, 0.2, 0.3, 0.5))
    full = _legacy(renderer, scene, ALL)
    for subset in [("color",), ("depth",), ("color", "depth"), ("mask", "normal"),
                   ("uv", "alpha", "position")]:
        frame = renderer.render(scene, outputs=subset)
        assert set(frame.outputs) == set(subset)
        plan = OutputPlan.of(set(subset))
        target = renderer.targets.cache[next(reversed(renderer.targets.cache))]
        # Colour plus exactly the data outputs asked for, plus depth.
        assert target.key.data == plan.data == tuple(n for n in DATA_OUTPUTS if n in subset)
        assert len(target.attachments) == 2 + len(plan.data)
        read = [name for name, *_ in target.planes(plan)]
        assert read == ((["color"] if {"color", "alpha"} & set(subset) else [])
                        + list(plan.data))
        if not {"color", "alpha"} & set(subset):
            assert frame.color.shape == (0, 0, 4)
        for name in subset:
            if name in ("depth", "normal"):
                np.testing.assert_allclose(frame.outputs[name], full[name], atol=1e-5)
            else:
                np.testing.assert_array_equal(frame.outputs[name], full[name], err_msg=name)


def test_uber_program_writes_the_planned_outputs(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "interpenetrating.toml").with_size((48, 40))
    specialised = renderer.render(scene, outputs=("color", "depth", "mask", "normal")).outputs
    uber = renderer.render(scene, outputs=("color", "depth", "mask", "normal"),
                           uber=True).outputs
    np.testing.assert_array_equal(uber["mask"], specialised["mask"])
    np.testing.assert_allclose(uber["depth"], specialised["depth"], atol=1e-5)
    np.testing.assert_allclose(uber["normal"], specialised["normal"], atol=1e-5)


def test_orthographic_and_mirrored_depth(renderer: Renderer) -> None:
    plane = SceneObject(meshes.plane((8.0, 8.0), (2, 2)), Material(),
                        Transform(scale=(-1.0, 1.0, 1.0)))  # a mirroring transform
    camera = Camera(eye=(0.0, 3.0, 0.0), target=(0.0, 0.0, 0.0), up=(0.0, 0.0, -1.0),
                    size=(32, 32), projection="orthographic", ortho_height=4.0)
    scene = Scene(camera=camera, lights=(Light("directional", direction=(0.0, 1.0, 0.0)),),
                  objects=(plane,))
    frame = renderer.render(scene, outputs=("depth", "mask", "normal"))
    assert (frame.outputs["mask"] == 1).all()
    np.testing.assert_allclose(frame.outputs["depth"], 3.0, rtol=1e-6)
    legacy = _legacy(renderer, scene, ("normal",))["normal"]
    np.testing.assert_allclose(frame.outputs["normal"], legacy, atol=2e-7)


def test_data_outputs_refuse_msaa(renderer: Renderer) -> None:
    from pyshade.errors import RenderError

    scene = load_scene(SCENES / "single_directional.toml").with_size((16, 16))
    with pytest.raises(RenderError, match="samples=0"):
        renderer.render(scene, outputs=("color", "depth"), samples=4)
    colour = renderer.render(scene, outputs=("color",), samples=4).outputs["color"]
    assert colour.shape == (16, 16, 4)


def test_plans_name_their_attachments() -> None:
    plan = OutputPlan.of({"color", "normal", "depth"})
    assert plan.data == ("depth", "normal") and plan.color and not plan.window_depth
    assert (plan.location("depth"), plan.location("normal")) == (1, 2)
    from pyshade.variant.source import ShaderFeatures

    defines = ShaderFeatures().with_outputs(plan.data).defines()
    assert "PYSHADE_OUT_DEPTH 1" in defines and "PYSHADE_OUT_NORMAL 2" in defines
    assert "PYSHADE_OUTPUT_PLAN" in defines and "PYSHADE_SURFACE_OUTPUTS" in defines
    # Nothing asked for: the colour image alone, as before.
    assert OutputPlan.of(set()) == OutputPlan(True, (), False, False, False)
    assert not OutputPlan.of({"mask"}).color
