"""Hand-computed intensities at chosen pixels, independent of the reference code."""

from __future__ import annotations

import math

import numpy as np

from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Transform, meshes

CENTRE = (32, 32)


def _plane_scene(light: Light, material: Material, *, tilt: float = 0.0,
                 eye: tuple[float, float, float] = (0.0, 3.0, 0.0)) -> Scene:
    # A large plane facing +y, rotated about x by ``tilt`` degrees; the camera looks down.
    camera = Camera(eye=eye, target=(0.0, 0.0, 0.0), up=(0.0, 0.0, -1.0), fov_y=30,
                    near=0.1, far=10, size=(64, 64))
    plane = SceneObject(meshes.plane((20.0, 20.0)), material, Transform(rotate=(tilt, 0, 0)))
    return Scene(camera=camera, lights=(light,), objects=(plane,))


def _centre_value(renderer: Renderer, scene: Scene) -> np.ndarray:
    image = renderer.render(scene, dtype="float32").color
    # Average the 2x2 pixels round the image centre (the plane is flat there anyway).
    y, x = CENTRE
    return image[y - 1:y + 1, x - 1:x + 1, :3].mean(axis=(0, 1))


def test_plane_tilted_60_degrees_from_light_gives_lambert_half(renderer: Renderer) -> None:
    light = Light("directional", diffuse=(1, 1, 1), specular=(0, 0, 0), direction=(0, 1, 0))
    material = Material(diffuse=(0.8, 0.6, 0.4), ambient=(0, 0, 0), specular=(0, 0, 0))
    value = _centre_value(renderer, _plane_scene(light, material, tilt=60.0))
    np.testing.assert_allclose(value, [0.4, 0.3, 0.2], atol=1e-5)
    # and 8-bit: round(0.4 * 255) = 102, round(0.3 * 255) = 76 (76.5 rounds either way)
    image = renderer.render(_plane_scene(light, material, tilt=60.0)).color
    assert image[CENTRE][0] == 102
    assert image[CENTRE][2] == 51


def test_ambient_terms_add_up(renderer: Renderer) -> None:
    light = Light("directional", ambient=(0.2, 0.1, 0.0), diffuse=(0, 0, 0),
                  specular=(0, 0, 0), direction=(0, 1, 0))
    material = Material(diffuse=(0.5, 0.5, 0.5), ambient=(0.5, 1.0, 0.5),
                        emission=(0.1, 0.0, 0.05), specular=(0, 0, 0))
    scene = _plane_scene(light, material)
    scene = Scene(camera=scene.camera, lights=scene.lights, objects=scene.objects,
                  global_ambient=(0.1, 0.2, 0.3))
    # I = emission + global * rho_a + La * rho_a
    expected = np.array([0.1 + 0.05 + 0.1, 0.0 + 0.2 + 0.1, 0.05 + 0.15 + 0.0])
    np.testing.assert_allclose(_centre_value(renderer, scene), expected, atol=1e-5)


def test_blinn_highlight_at_mirror_angle_is_full_strength(renderer: Renderer) -> None:
    # Light straight above and infinite viewer straight above: h = m, blinn = 1 for any f.
    light = Light("directional", diffuse=(0, 0, 0), specular=(0.5, 0.5, 0.5),
                  direction=(0, 1, 0))
    material = Material(diffuse=(0, 0, 0), ambient=(0, 0, 0), specular=(1, 1, 1),
                        shininess=500)
    scene = _plane_scene(light, material)
    scene = Scene(camera=scene.camera, lights=scene.lights, objects=scene.objects,
                  viewer="infinite")
    np.testing.assert_allclose(_centre_value(renderer, scene), [0.5, 0.5, 0.5], atol=1e-5)


def test_phong_and_blinn_exponents_at_a_known_angle(renderer: Renderer) -> None:
    # Light 60 degrees from the normal, eye along the normal (infinite viewer):
    # phong: angle(r, v) = 60 -> cos^f = 0.5^f; blinn: angle(h, m) = 30 -> cos(30)^f.
    s = (0.0, math.cos(math.radians(60)), math.sin(math.radians(60)))
    light = Light("directional", diffuse=(0, 0, 0), specular=(1, 1, 1), direction=s)
    for model, expected in (("phong", 0.5 ** 3), ("blinn", math.cos(math.radians(30)) ** 3)):
        material = Material(diffuse=(0, 0, 0), ambient=(0, 0, 0), specular=(1, 1, 1),
                            shininess=3, specular_model=model)  # type: ignore[arg-type]
        scene = _plane_scene(light, material)
        scene = Scene(camera=scene.camera, lights=scene.lights, objects=scene.objects,
                      viewer="infinite")
        np.testing.assert_allclose(_centre_value(renderer, scene), [expected] * 3, atol=1e-5)


def test_point_light_attenuation(renderer: Renderer) -> None:
    # Point light 2 units straight above the plane's centre: lambert 1, d = 2,
    # atten = 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3.
    light = Light("point", position=(0, 2, 0), attenuation=(1.0, 0.5, 0.25),
                  diffuse=(0.9, 0.9, 0.9), specular=(0, 0, 0))
    material = Material(diffuse=(1, 1, 1), ambient=(0, 0, 0), specular=(0, 0, 0))
    value = _centre_value(renderer, _plane_scene(light, material))
    # The 2x2 average sits a fraction of a pixel off centre: d and lambert move by < 1e-4.
    np.testing.assert_allclose(value, [0.3] * 3, atol=2e-4)


def test_light_behind_surface_gives_no_diffuse_and_no_highlight(renderer: Renderer) -> None:
    light = Light("directional", diffuse=(1, 1, 1), specular=(1, 1, 1), direction=(0, -1, 0))
    material = Material(diffuse=(1, 1, 1), ambient=(0, 0, 0), specular=(1, 1, 1), shininess=1)
    np.testing.assert_allclose(_centre_value(renderer, _plane_scene(light, material)),
                               [0, 0, 0], atol=1e-7)


def test_face_turned_from_eye_is_unlit_unless_two_sided(renderer: Renderer) -> None:
    # Camera below the plane looks at its back; the light is above, on the front.
    light = Light("directional", diffuse=(1, 1, 1), specular=(0, 0, 0), direction=(0, 1, 0))
    material = Material(diffuse=(0.5, 0.5, 0.5), ambient=(0, 0, 0), specular=(0, 0, 0))
    below = _plane_scene(light, material, eye=(0.0, -3.0, 0.0))
    np.testing.assert_allclose(_centre_value(renderer, below), [0, 0, 0], atol=1e-7)
    # Two-sided: m flips toward the eye (down), away from the light above: still dark.
    two_sided = Scene(camera=below.camera, lights=below.lights, objects=below.objects,
                      two_sided=True)
    np.testing.assert_allclose(_centre_value(renderer, two_sided), [0, 0, 0], atol=1e-7)
    # A light below, two-sided: the back face is lit as a front face would be.
    under = Light("directional", diffuse=(1, 1, 1), specular=(0, 0, 0), direction=(0, -1, 0))
    lit = Scene(camera=below.camera, lights=(under,), objects=below.objects, two_sided=True)
    np.testing.assert_allclose(_centre_value(renderer, lit), [0.5] * 3, atol=1e-5)
    one_sided = Scene(camera=below.camera, lights=(under,), objects=below.objects)
    np.testing.assert_allclose(_centre_value(renderer, one_sided), [0, 0, 0], atol=1e-7)


def test_spot_cone(renderer: Renderer) -> None:
    # A spot straight above the centre pointing down: inside the cone at the centre
    # (spot factor 1^e = 1), and a narrow cone leaves the image's corner dark.
    light = Light("spot", position=(0, 2, 0), direction=(0, -1, 0), spot_cutoff=10,
                  spot_exponent=5, diffuse=(1, 1, 1), specular=(0, 0, 0))
    material = Material(diffuse=(0.6, 0.6, 0.6), ambient=(0, 0, 0), specular=(0, 0, 0))
    image = renderer.render(_plane_scene(light, material), dtype="float32").color
    assert abs(image[32, 32, 0] - 0.6) < 1e-3
    assert image[2, 2, 0] == 0.0
