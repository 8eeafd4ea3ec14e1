"""Compatibility mode against hand-computed values of OpenGL 2.1's lighting equation.

The plane's centre vertex sits exactly at the centre pixel of a 65 x 65 image, so that
pixel shows the vertex's own colour, which is computed here by hand from section 2.14.1.
"""

from __future__ import annotations

import math
import re
from dataclasses import replace

import numpy as np
import pytest

from pyshade.compare import compare_edge_tolerant, edge_pixels
from pyshade.errors import SceneError
from pyshade.reference.gl21 import gl21_vertex_color
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.render import Renderer
from pyshade.scene import Camera, Texture, load_scene, meshes, scene_from_dict
from pyshade.scene.fixed_function import GLLight, GLLightModel, GLMaterial, fixed_function_scene

from ..conftest import SCENES
from ..support.reference_check import check_against_reference

ABOVE = Camera(eye=(0.0, 3.0, 0.0), target=(0.0, 0.0, 0.0), up=(0.0, 0.0, -1.0), fov_y=40,
               size=(65, 65))
BELOW = replace(ABOVE, eye=(0.0, -3.0, 0.0))
PLANE = meshes.plane((2.0, 2.0), (2, 2))  # a vertex at the origin, normal +y
MATERIAL = GLMaterial(ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.8, 0.8),
                      specular=(0.5, 0.5, 0.5), shininess=10)


def _centre(renderer: Renderer, lights: list[GLLight], model: GLLightModel | None = None,
            camera: Camera = ABOVE, material: GLMaterial = MATERIAL) -> np.ndarray:
    scene = fixed_function_scene(lights, [(PLANE, material)], model, camera)
    return renderer.render(scene, dtype="float32").color[32, 32, :3].astype(np.float64)


def test_attenuated_point_light(renderer: Renderer) -> None:
    light = GLLight(position=(0, 2, 0, 1), ambient=(0.3, 0.3, 0.3), diffuse=(0.9, 0.9, 0.9),
                    specular=(1, 1, 1), constant_attenuation=1.0, linear_attenuation=0.5,
                    quadratic_attenuation=0.25)
    # d = 2: att = 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3. n . VP = 1; infinite viewer:
    # h = VP + (0, 0, 1)_eye = 2 * up, n . h = 1, so (n . h)^10 = 1.
    primary = 0.2 * 0.2 + (0.2 * 0.3 + 1.0 * 0.8 * 0.9) / 3
    secondary = 1.0 * 0.5 * 1.0 / 3
    np.testing.assert_allclose(_centre(renderer, [light]), [primary + secondary] * 3, atol=1e-5)


@pytest.mark.parametrize(("cutoff", "inside"), [(45.0, True), (20.0, False), (180.0, True)])
def test_spot_cutoff_and_exponent(renderer: Renderer, cutoff: float, inside: bool) -> None:
    # The spot axis is 30 degrees off the line from the light to the vertex.
    axis = (math.sin(math.radians(30)), -math.cos(math.radians(30)), 0.0)
    light = GLLight(position=(0, 2, 0, 1), diffuse=(1, 1, 1), specular=(0, 0, 0),
                    spot_direction=axis, spot_exponent=2, spot_cutoff=cutoff)
    spot = math.cos(math.radians(30)) ** 2 if cutoff != 180 else 1.0
    if not inside:
        spot = 0.0
    expected = 0.2 * 0.2 + spot * 0.8
    np.testing.assert_allclose(_centre(renderer, [light]), [expected] * 3, atol=1e-5)


def test_two_sided_lighting_lights_the_back_with_the_reversed_normal(
        renderer: Renderer) -> None:
    under = GLLight(position=(0, -1, 0, 0), ambient=(0.1, 0.1, 0.1), diffuse=(1, 1, 1),
                    specular=(0, 0, 0))
    # One-sided: the back face shows the front colour; n . VP = max(-1, 0) = 0.
    one = _centre(renderer, [under], camera=BELOW)
    np.testing.assert_allclose(one, [0.2 * 0.2 + 0.2 * 0.1] * 3, atol=1e-5)
    # Two-sided: the back colour is lit with -n, n . VP = 1.
    two = _centre(renderer, [under], GLLightModel(two_side=True), camera=BELOW)
    np.testing.assert_allclose(two, [0.2 * 0.2 + 0.2 * 0.1 + 0.8] * 3, atol=1e-5)
    # The front face seen from above, lit from below, stays dark either way.
    np.testing.assert_allclose(_centre(renderer, [under], GLLightModel(two_side=True)),
                               one, atol=1e-6)


def test_local_viewer_and_emission(renderer: Renderer) -> None:
    # Light from 60 degrees; a local viewer straight above sees h between VP and up:
    # the angle between n and h is 30 degrees.
    light = GLLight(position=(0, math.cos(math.radians(60)), math.sin(math.radians(60)), 0),
                    diffuse=(0, 0, 0), specular=(1, 1, 1))
    material = replace(MATERIAL, ambient=(0, 0, 0), emission=(0.1, 0.0, 0.0), shininess=4)
    model = GLLightModel(ambient=(0, 0, 0), local_viewer=True)
    expected = 0.5 * math.cos(math.radians(30)) ** 4
    value = _centre(renderer, [light], model, material=material)
    np.testing.assert_allclose(value, [0.1 + expected, expected, expected], atol=1e-5)


def test_colour_clamps_per_vertex_and_separately_with_separate_specular() -> None:
    primary = np.array([[1.5, 0.2, 0.0]])
    secondary = np.array([[0.5, 0.9, 1.3]])
    single, zero = gl21_vertex_color(primary, secondary, separate_specular=False)
    np.testing.assert_allclose(single, [[1.0, 1.0, 1.0]])
    np.testing.assert_allclose(zero, 0.0)
    p, s = gl21_vertex_color(primary, secondary, separate_specular=True)
    np.testing.assert_allclose(p, [[1.0, 0.2, 0.0]])
    np.testing.assert_allclose(s, [[0.5, 0.9, 1.0]])


@pytest.mark.parametrize("separate", [False, True])
@pytest.mark.parametrize("two_sided", [False, True])
def test_compat_scene_against_reference(renderer: Renderer, separate: bool,
                                        two_sided: bool) -> None:
    scene = replace(load_scene(SCENES / "gl21_fixed_function.toml"),
                    separate_specular=separate, two_sided=two_sided)
    check_against_reference(renderer, scene, f"gl21-{separate}-{two_sided}")


@pytest.mark.parametrize("separate", [False, True])
@pytest.mark.parametrize("filter_", ["nearest", "bilinear"])
def test_textured_compat_scene_against_reference(renderer: Renderer, separate: bool,
                                                 filter_: str) -> None:
    # GL_MODULATE: the texel scales the primary colour (all of it, or without the specular
    # sum with separate_specular), the twin samples as GL addresses texels.
    texture = Texture(checker=(8, 4), checker_colors=((1.0, 0.9, 0.6), (0.3, 0.4, 0.9)),
                      filter=filter_, wrap="mirror", scale=(1.5, 1.0))
    scene = load_scene(SCENES / "gl21_fixed_function.toml")
    scene = replace(scene, separate_specular=separate, objects=tuple(
        replace(o, material=replace(o.material, texture=texture)) for o in scene.objects))
    gpu = renderer.render(scene).color
    reference = render_reference(scene)
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far)
    covered = reference.object_id > 0
    result = compare_edge_tolerant(gpu, to_unorm8(reference.color), edges, covered)
    # As in pyshade's own mode (tests/features/test_textures.py): a texture coordinate on a sharp
    # checker edge, float32 against float64, may weight the two squares a little
    # differently; measured 3 pixels of 8,471 (0.035 %), bound 0.1 %.
    assert result.interior_mismatches <= 0.001 * covered.sum(), result.summary()
    assert result.edge_mismatch_fraction <= 0.005


def test_modulate_specular_is_refused_in_code_too(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "gl21_fixed_function.toml")
    texture = Texture(checker=(4, 4), modulate_specular=True)
    scene = replace(scene, objects=tuple(replace(o, material=replace(o.material, texture=texture))
                                         for o in scene.objects))
    with pytest.raises(SceneError, match="GL_MODULATE textures the primary colour"):
        renderer.render(scene)


def test_eye_space_light_is_a_headlight(renderer: Renderer) -> None:
    headlight = GLLight(position=(0, 0, 1, 0), eye_space=True, specular=(0, 0, 0))
    world = headlight.to_light(0, ABOVE)
    np.testing.assert_allclose(world.direction, [0, 1, 0], atol=1e-12)  # toward the camera
    np.testing.assert_allclose(_centre(renderer, [headlight]), [0.04 + 0.8] * 3, atol=1e-5)


@pytest.mark.parametrize(("light", "fragment"), [
    ({"position": [0, 1, 0, 1], "spot_cutoff": 120}, "[0, 90] or 180"),
    ({"position": [0, 1, 0, 1], "spot_exponent": 200}, "out of range"),
    ({"position": [0, 0, 0, 0]}, "zero vector"),
    ({"type": "point"}, "unknown key"),
])
def test_gl_parameters_are_validated(light: dict, fragment: str) -> None:
    with pytest.raises(SceneError, match=re.escape(fragment)):
        scene_from_dict({"render": {"lighting": "gl21"}, "lights": [light],
                         "objects": [{"mesh": "cube"}]}, "gl.toml")


def test_gl21_mode_keeps_gl_limits() -> None:
    with pytest.raises(SceneError, match="reproduces fixed-function Gouraud"):
        scene_from_dict({"render": {"lighting": "gl21"},
                         "objects": [{"mesh": "cube", "shading": "phong"}]})
    with pytest.raises(SceneError, match="GL_SHININESS"):
        scene_from_dict({"render": {"lighting": "gl21"},
                         "objects": [{"mesh": "cube", "material": {"shininess": 200}}]})
    with pytest.raises(SceneError, match="GL_MODULATE textures the primary colour"):
        scene_from_dict({"render": {"lighting": "gl21"}, "objects": [{"mesh": "cube",
                         "material": {"texture": {"checker": [4, 4],
                                                  "modulate_specular": True}}}]})
    with pytest.raises(SceneError, match=r"separate_specular.*gl21"):
        scene_from_dict({"render": {"separate_specular": True}, "objects": [{"mesh": "cube"}]})
    defaults = scene_from_dict({"render": {"lighting": "gl21"}, "lights": [{}, {}],
                                "objects": [{"mesh": "cube"}]})
    assert defaults.global_ambient == (0.2, 0.2, 0.2) and defaults.viewer == "infinite"
    assert defaults.lights[0].diffuse == (1.0, 1.0, 1.0)
    assert defaults.lights[1].diffuse == (0.0, 0.0, 0.0)
    assert defaults.objects[0].material.ambient == (0.2, 0.2, 0.2)
    assert defaults.objects[0].material.specular == (0.0, 0.0, 0.0)
