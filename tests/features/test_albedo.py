"""The ``albedo`` output: the unlit base colour rho_d x vertex colour x texel, in every
shading model, against its twin (pyshade.reference: the GLSL function and the frame's
plane) and against analytic answers (no light, shadow or emission reaches it)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.reference.image import render_reference
from pyshade.reference.outputs import surface_albedo
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Texture, Transform, meshes

from ..support.vertex_colors import coloured

SHADINGS = ("phong", "gouraud", "flat", "wireframe")


def _scene(shading: str, texture: Texture | None = None, colours: bool = True) -> Scene:
    material = Material(diffuse=(0.9, 0.6, 0.3), ambient=(0.2, 0.3, 0.4),
                        specular=(0.8, 0.8, 0.8), emission=(0.1, 0.0, 0.2), texture=texture)
    sphere = meshes.sphere(0.8, (24, 12))
    return Scene(
        camera=Camera(eye=(0.0, 0.6, 3.0), size=(56, 48)),
        lights=(Light("directional", direction=(1.0, 1.0, 1.0)),
                Light("point", position=(-1.5, 1.0, 2.0), diffuse=(0.5, 0.4, 0.6))),
        objects=(SceneObject(coloured(sphere) if colours else sphere, material,
                             Transform(translate=(-0.5, 0.0, 0.0)), shading=shading),  # type: ignore[arg-type]
                 SceneObject(meshes.plane((3.0, 3.0)), Material(diffuse=(0.2, 0.7, 0.4)),
                             Transform(translate=(0.0, -0.8, 0.0)), shading=shading)))  # type: ignore[arg-type]


def test_surface_albedo_against_its_twin(backend: str, rng: np.random.Generator) -> None:
    diffuse, colour, texel = (rng.uniform(0, 1, (500, 3)).astype(np.float32) for _ in range(3))
    gpu = run_glsl_function("outputs/surface_albedo.glsl", "surface_albedo", "vec3",
                            {"diffuse": ("vec3", diffuse), "vertex_color": ("vec3", colour),
                             "texel": ("vec3", texel)}, backend=backend)
    np.testing.assert_allclose(gpu, surface_albedo(diffuse, colour, texel), atol=1e-7)


@pytest.mark.parametrize("shading", SHADINGS)
def test_albedo_plane_against_the_twin(renderer: Renderer, shading: str) -> None:
    scene = _scene(shading, Texture(checker=(8, 4), filter="nearest",
                                    checker_colors=((1.0, 0.9, 0.8), (0.3, 0.5, 0.9))))
    frame = renderer.render(scene, outputs=("albedo", "mask"))
    twin = render_reference(scene)
    albedo = frame.outputs["albedo"]
    assert albedo.shape == (48, 56, 3) and albedo.dtype == np.float32
    both = (frame.outputs["mask"] > 0) & (twin.object_id > 0)
    assert both.mean() > 0.2
    assert twin.albedo is not None
    error = np.abs(albedo - twin.albedo).max(axis=-1)[both]
    # float32 perspective-correct interpolation of the vertex colours against float64:
    # within a fifth of an 8-bit step; beyond it only where a nearest-filtered checker
    # edge falls between the two rasterisers' texture coordinates.
    assert (error < 1e-3).mean() > 0.97 and np.median(error) < 1e-4
    np.testing.assert_array_equal(albedo[frame.outputs["mask"] == 0], 0.0)


@pytest.mark.parametrize("shading", SHADINGS[:3])
def test_albedo_is_rho_d_whatever_the_lights(renderer: Renderer, shading: str) -> None:
    scene = _scene(shading, colours=False)
    lit = renderer.render(scene, outputs=("albedo", "mask")).outputs
    dark = renderer.render(replace(scene, lights=(), global_ambient=(0.0, 0.0, 0.0)),
                           outputs=("albedo",)).outputs["albedo"]
    np.testing.assert_array_equal(lit["albedo"], dark)
    for index, obj in enumerate(scene.objects, start=1):
        np.testing.assert_allclose(lit["albedo"][lit["mask"] == index],
                                   np.broadcast_to(obj.material.diffuse, (
                                       int((lit["mask"] == index).sum()), 3)), atol=1e-7)


def test_albedo_of_a_vertex_coloured_flat_face_is_rho_d_times_its_colour(
        renderer: Renderer) -> None:
    quad = meshes.plane((2.0, 2.0))
    rgba = np.tile([0.5, 0.25, 1.0, 1.0], (len(quad.positions), 1))
    mesh = meshes.Mesh(quad.positions, quad.normals, quad.faces, "quad", colors=rgba)
    scene = Scene(camera=Camera(eye=(0.0, 3.0, 0.01), size=(24, 24)),
                  lights=(Light("directional", direction=(0, 1, 0)),),
                  objects=(SceneObject(mesh, Material(diffuse=(0.8, 0.8, 0.4)), shading="flat"),))
    frame = renderer.render(scene, outputs=("albedo", "mask"))
    covered = frame.outputs["mask"] > 0
    np.testing.assert_allclose(frame.outputs["albedo"][covered], np.broadcast_to(
        [0.4, 0.2, 0.4], (int(covered.sum()), 3)), atol=1e-7)


def test_albedo_through_the_uber_program_and_the_surface_route(renderer: Renderer) -> None:
    scene = _scene("phong")
    planned = renderer.render(scene, outputs=("albedo",)).outputs["albedo"]
    uber = renderer.render(scene, outputs=("albedo",), uber=True).outputs["albedo"]
    # Constant-folded and uniform-driven code round float32 differently now and then.
    assert np.abs(planned - uber).max() <= 2e-5
    surface = renderer.render(scene, outputs=("albedo", "mask"), surface_outputs=True)
    np.testing.assert_array_equal(surface.outputs["albedo"], planned)
