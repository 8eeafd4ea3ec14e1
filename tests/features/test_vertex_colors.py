"""Vertex colours (Mesh.colors): RGB multiplies rho_a and rho_d per vertex before the
lighting equation, a texel after it; held against the twin in every shading model and
the uber program, and against barycentric interpolation computed by hand."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.errors import SceneError
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import vertex_colored
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Texture, Transform, meshes

from ..support.reference_check import check_against_reference
from ..support.vertex_colors import coloured


def _scene(shading: str, texture: Texture | None = None) -> Scene:
    material = Material(diffuse=(0.9, 0.8, 0.7), ambient=(0.3, 0.3, 0.4),
                        specular=(0.5, 0.5, 0.5), emission=(0.02, 0.0, 0.03), texture=texture)
    return Scene(
        camera=Camera(eye=(0.0, 0.8, 3.2), size=(64, 48)),
        lights=(Light(type="directional", direction=(1.0, 1.0, 1.0)),
                Light(type="point", position=(-1.5, 1.0, 2.0), diffuse=(0.5, 0.4, 0.6))),
        global_ambient=(0.2, 0.2, 0.2),
        objects=(
            SceneObject(coloured(meshes.sphere(0.8, (24, 12))), material,
                        Transform(translate=(-0.7, 0.0, 0.0)), shading=shading),
            SceneObject(coloured(meshes.torus(0.5, 0.2, (24, 12)), seed=5), material,
                        Transform(translate=(0.8, 0.0, 0.0), rotate=(60, 0, 0)),
                        shading=shading),
        ))


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_vertex_colours_match_the_reference(renderer: Renderer, shading: str) -> None:
    check_against_reference(renderer, _scene(shading), f"vertex-colours-{shading}")


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_vertex_colours_times_texels_match_the_reference(renderer: Renderer,
                                                         shading: str) -> None:
    checker = Texture(checker=(8, 4), checker_colors=((1.0, 0.9, 0.8), (0.3, 0.5, 0.9)),
                      filter="nearest")
    check_against_reference(renderer, _scene(shading, checker), f"vertex-texel-{shading}")


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_the_uber_program_draws_vertex_colours_as_the_variants(renderer: Renderer,
                                                               shading: str) -> None:
    scene = _scene(shading, Texture(checker=(4, 4), filter="nearest"))
    specialised = renderer.render(scene, dtype="float32").color
    uber = renderer.render(scene, dtype="float32", uber=True).color
    # Constant-folded and uniform-driven code round float32 differently now and then.
    assert np.abs(specialised - uber).max() <= 2e-4


def _flat_triangle(shading: str) -> tuple[Scene, np.ndarray, np.ndarray]:
    """A triangle facing the eye, lit by the global ambient alone with rho_a = 1: every
    pixel shows its vertex colour as the rasteriser interpolated it."""
    corners = np.array([[-1.0, -0.8, 0.0], [1.1, -0.7, 0.0], [-0.2, 1.0, 0.0]])
    colours = np.array([[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.1, 0.2, 1.0, 1.0]])
    mesh = meshes.Mesh(corners, np.tile([0.0, 0.0, 1.0], (3, 1)), [[0, 1, 2]], "triangle",
                       colors=colours)
    material = Material(diffuse=(0.0, 0.0, 0.0), ambient=(1.0, 1.0, 1.0),
                        specular=(0.0, 0.0, 0.0))
    scene = Scene(camera=Camera(eye=(0.3, -0.2, 2.5), target=(0.0, 0.0, 0.0), size=(40, 40)),
                  global_ambient=(1.0, 1.0, 1.0),
                  objects=(SceneObject(mesh, material, shading=shading),))
    return scene, corners, colours


@pytest.mark.parametrize("member", ["ambient", "diffuse", "specular", "emission",
                                    "shininess"])
def test_vertex_colored_glsl_against_its_twin(backend: str, rng: np.random.Generator,
                                              member: str) -> None:
    # Function by function, as the lighting functions are: the GLSL takes and returns a
    # Material struct, so the call builds one from the columns and reads one member back.
    n = 400
    columns = {name: ("vec3", rng.uniform(0.0, 1.0, (n, 3)).astype(np.float32))
               for name in ("ambient", "diffuse", "specular", "emission", "color")}
    columns["shininess"] = ("float", rng.uniform(0.0, 128.0, n).astype(np.float32))
    call = ("vertex_colored(Material(ambient, shininess, diffuse, specular, emission), "
            f"color).{member}")
    gpu = run_glsl_function("lighting/vertex_colored.glsl", "vertex_colored",
                            "float" if member == "shininess" else "vec3", columns,
                            backend=backend, call=call)
    value = {name: values.astype(np.float64) for name, (_, values) in columns.items()}
    twin = vertex_colored(Material(ambient=value["ambient"], diffuse=value["diffuse"],  # type: ignore[arg-type]
                                   specular=value["specular"], emission=value["emission"],  # type: ignore[arg-type]
                                   shininess=value["shininess"]),  # type: ignore[arg-type]
                          value["color"])
    expected = {"ambient": twin.rho_a, "diffuse": twin.diffuse, "specular": twin.specular,
                "emission": twin.emission, "shininess": twin.shininess}[member]
    np.testing.assert_allclose(gpu, np.broadcast_to(expected, gpu.shape), rtol=1e-6,
                               atol=1e-7)


@pytest.mark.parametrize("shading", ["phong", "gouraud"])
def test_vertex_colours_interpolate_to_the_barycentric_value(renderer: Renderer,
                                                              shading: str) -> None:
    scene, corners, colours = _flat_triangle(shading)
    frame = renderer.render(scene, dtype="float32", surface_outputs=True)
    assert frame.object_id is not None and frame.position is not None
    inside = frame.object_id == 1
    assert inside.sum() > 200
    # Barycentric coordinates of the GPU's own world positions, solved here by hand.
    P = frame.position[inside].astype(np.float64)
    edges = np.stack([corners[1] - corners[0], corners[2] - corners[0]], axis=1)  # (3, 2)
    lam12 = np.linalg.lstsq(edges, (P - corners[0]).T, rcond=None)[0].T
    lam = np.column_stack([1.0 - lam12.sum(axis=1), lam12])
    expected = lam @ colours[:, :3]
    assert np.abs(frame.color[inside, :3] - expected).max() <= 2e-4


def test_flat_shading_takes_the_faces_mean_vertex_colour(renderer: Renderer) -> None:
    scene, _, colours = _flat_triangle("flat")
    frame = renderer.render(scene, dtype="float32", surface_outputs=True)
    assert frame.object_id is not None
    inside = frame.object_id == 1
    assert np.abs(frame.color[inside, :3] - colours[:, :3].mean(axis=0)).max() <= 1e-6
    twin = render_reference(scene)
    stored = scene.objects[0].mesh.colors  # float32, as the GPU reads them
    assert stored is not None
    assert np.abs(twin.color[inside, :3] - stored[:, :3].astype(float).mean(axis=0)).max() \
        <= 1e-12


def test_vertex_colours_change_nothing_when_white(renderer: Renderer) -> None:
    scene = _scene("gouraud")
    plain = replace(scene, objects=tuple(
        replace(o, mesh=meshes.Mesh(o.mesh.positions, o.mesh.normals, o.mesh.faces,
                                    shape=o.mesh.shape)) for o in scene.objects))
    white = replace(scene, objects=tuple(
        replace(o, mesh=coloured(o.mesh, alpha=1.0)) for o in plain.objects))
    white = replace(white, objects=tuple(replace(o, mesh=meshes.Mesh(
        o.mesh.positions, o.mesh.normals, o.mesh.faces, shape=o.mesh.shape,
        colors=np.ones((len(o.mesh.positions), 4)))) for o in white.objects))
    assert np.array_equal(renderer.render(plain).color, renderer.render(white).color)


def test_compatibility_mode_refuses_vertex_colours(renderer: Renderer) -> None:
    scene, _, _ = _flat_triangle("gouraud")
    with pytest.raises(SceneError, match="vertex colours"):
        renderer.render(replace(scene, lighting="gl21"))
