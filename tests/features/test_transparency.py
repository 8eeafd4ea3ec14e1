"""Transparency: alpha = opacity x texel alpha x opacity texel x vertex alpha; "mask"
discards below the cut-off, "blend" draws after the opaque objects, back to front by
object and by triangle, C = a C_src + (1 - a) C_dst, A = a + (1 - a) A_dst, without depth
writes. Held against the twin's rasteriser (which draws the same order with the same
blend) and against the blend worked out by hand."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.compare import compare_edge_tolerant, edge_pixels, write_failure_images
from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.plan.draw_order import back_to_front, draw_order
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import (
    ALPHA_BLEND,
    ALPHA_MASK,
    alpha_test,
    surface_alpha,
    to_unorm8,
)
from pyshade.render import Renderer
from pyshade.scene import (
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    Texture,
    Transform,
    load_scene,
    meshes,
)

from ..conftest import ARTIFACTS, SCENES
from ..support.vertex_colors import coloured

BACKGROUND = (0.1, 0.2, 0.3, 0.25)


def _edges(scene: Scene) -> np.ndarray:
    """Silhouettes and depth edges of every object, each drawn alone and opaque (a blended
    surface's edges lie over whatever is behind it)."""
    edges = np.zeros(scene.camera.size[::-1], bool)
    for obj in scene.objects:
        alone = replace(scene, objects=(replace(obj, material=replace(
            obj.material, alpha_mode="opaque")),))
        frame = render_reference(alone, cull_hidden_back_faces=False)
        edges |= edge_pixels(frame.object_id, frame.depth, near=scene.camera.near,
                             far=scene.camera.far, primitive_id=np.where(
                                 obj.shading == "flat", frame.primitive_id, -1))
    return edges


def check_blended(renderer: Renderer, scene: Scene, name: str, dtype: str = "float32",
                  levels: int = 1, allowed: float = 0.0) -> None:
    """The GPU's image within ``levels`` / 255 of the twin's away from every edge (but for
    a share ``allowed`` of the pixels)."""
    gpu = renderer.render(scene, dtype=dtype).color  # type: ignore[arg-type]
    gpu8 = to_unorm8(gpu) if gpu.dtype != np.uint8 else gpu
    reference = render_reference(scene, fixed_point=dtype == "uint8")
    expected = to_unorm8(reference.color)
    edges = _edges(scene)
    covered = np.ones(edges.shape, bool)
    result = compare_edge_tolerant(gpu8, expected, edges, covered)
    interior = (np.abs(gpu8[..., :4].astype(int) - expected[..., :4]).max(axis=-1) > levels) \
        & ~edges
    if interior.mean() > allowed or result.edge_mismatch_fraction > 0.01:
        write_failure_images(ARTIFACTS, f"{name}-{renderer.backend}", gpu8, expected,
                             result.comparison)
    assert interior.mean() <= allowed, (int(interior.sum()), result.summary())
    assert result.edge_mismatch_fraction <= 0.01


def _quad(z: float, colour: tuple[float, float, float], opacity: float, size: float = 1.2,
          x: float = 0.0, mode: str = "blend") -> SceneObject:
    """An unlit square facing +z: it shows exactly its colour, with ``opacity``."""
    return SceneObject(meshes.plane((size, size)),
                       Material(diffuse=colour, specular=(0.0, 0.0, 0.0), unlit=True,
                                opacity=opacity, alpha_mode=mode),  # type: ignore[arg-type]
                       Transform(translate=(x, 0.0, z), rotate=(90.0, 0.0, 0.0)),
                       name=f"quad at z={z}")


def _camera() -> Camera:
    return Camera(eye=(0.0, 0.0, 4.0), size=(48, 40))


def test_an_unlit_quad_of_opacity_half_blends_exactly_over_the_background(
        renderer: Renderer) -> None:
    scene = Scene(camera=_camera(), background=BACKGROUND,
                  objects=(_quad(0.0, (0.9, 0.6, 0.1), 0.5),))
    image = renderer.render(scene, dtype="float32").color
    centre = image[20, 24].astype(np.float64)
    colour = 0.5 * np.array([0.9, 0.6, 0.1]) + 0.5 * np.array(BACKGROUND[:3])
    assert centre[:3] == pytest.approx(colour, abs=1e-6)
    assert centre[3] == pytest.approx(0.5 + 0.5 * BACKGROUND[3], abs=1e-6)
    assert image[0, 0] == pytest.approx(BACKGROUND, abs=1e-7)  # untouched


def test_blended_objects_are_drawn_back_to_front_whatever_the_scene_order(
        renderer: Renderer) -> None:
    near = _quad(1.0, (1.0, 0.0, 0.0), 0.6)
    far = _quad(0.0, (0.0, 0.0, 1.0), 0.3)
    opaque = _quad(-1.0, (0.0, 1.0, 0.0), 1.0, size=3.0, mode="opaque")
    expected = np.array([0.0, 1.0, 0.0])
    expected = 0.3 * np.array([0.0, 0.0, 1.0]) + 0.7 * expected
    expected = 0.6 * np.array([1.0, 0.0, 0.0]) + 0.4 * expected
    for objects in ((near, far, opaque), (far, opaque, near), (opaque, near, far)):
        scene = Scene(camera=_camera(), background=BACKGROUND, objects=objects)
        assert [scene.objects[i].name for i in draw_order(scene)] == [
            "quad at z=-1.0", "quad at z=0.0", "quad at z=1.0"]
        centre = renderer.render(scene, dtype="float32").color[20, 24].astype(np.float64)
        assert centre[:3] == pytest.approx(expected, abs=1e-6)
        assert centre[3] == pytest.approx(1.0, abs=1e-6)  # over an opaque surface


def test_blended_surfaces_behind_an_opaque_one_are_hidden_and_write_no_depth(
        renderer: Renderer) -> None:
    # The blended quad in front writes no depth: the opaque quad behind it, drawn first
    # anyway, shows through; the blended one behind the opaque quad is hidden.
    scene = Scene(camera=_camera(), background=BACKGROUND, objects=(
        _quad(1.0, (1.0, 0.0, 0.0), 0.5), _quad(0.0, (0.0, 1.0, 0.0), 1.0, mode="opaque"),
        _quad(-1.0, (0.0, 0.0, 1.0), 0.9, size=3.0)))
    image = renderer.render(scene, dtype="float32").color.astype(np.float64)
    assert image[20, 24, :3] == pytest.approx([0.5, 0.5, 0.0], abs=1e-6)
    far = 0.9 * np.array([0.0, 0.0, 1.0]) + 0.1 * np.array(BACKGROUND[:3])
    assert image[20, 12, :3] == pytest.approx(far, abs=1e-6)  # beside the others


def test_triangles_of_one_object_sort_by_centroid_depth() -> None:
    scene = Scene(camera=_camera(), objects=(_quad(0.0, (1.0, 1.0, 1.0), 0.5),))
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0],
                          [0, 0, -2], [1, 0, -2], [0, 1, -2],
                          [0, 0, 1], [1, 0, 1], [0, 1, 1]], float)
    faces = np.array([[0, 1, 2], [3, 4, 5], [6, 7, 8]])
    assert back_to_front(positions, faces, scene).tolist() == [1, 0, 2]


def _scene(mode: str, shading: str = "phong") -> Scene:
    """Opaque objects behind a vertex-coloured (alpha varying) sphere, a blended torus and
    a masked plane with a checker opacity map."""
    opacity = Texture(checker=(4, 4), checker_colors=((1.0, 1.0, 1.0), (0.2, 0.2, 0.2)),
                      filter="nearest", srgb=False)
    return Scene(
        camera=Camera(eye=(0.0, 0.6, 3.4), size=(72, 56)),
        lights=(Light(type="directional", direction=(1.0, 1.0, 1.0)),
                Light(type="point", position=(-1.5, 1.0, 2.0), diffuse=(0.5, 0.4, 0.6))),
        global_ambient=(0.15, 0.15, 0.15), background=BACKGROUND,
        objects=(
            SceneObject(meshes.cube(1.0), Material(diffuse=(0.7, 0.7, 0.2)),
                        Transform(translate=(0.0, -0.1, -1.2), rotate=(10, 30, 0)),
                        shading=shading, name="opaque cube"),
            SceneObject(coloured(meshes.sphere(0.6, (24, 12)), alpha=None),
                        Material(diffuse=(0.9, 0.9, 0.9), opacity=0.8,
                                 alpha_mode=mode),  # type: ignore[arg-type]
                        Transform(translate=(-0.6, 0.0, 0.3)), shading=shading,
                        name="coloured sphere"),
            SceneObject(meshes.torus(0.45, 0.15, (32, 12)),
                        Material(diffuse=(0.2, 0.5, 0.9), opacity=0.5, alpha_mode="blend"),
                        Transform(translate=(0.7, 0.1, 0.4), rotate=(60, 0, 0)),
                        shading=shading, name="blended torus"),
            SceneObject(meshes.plane((1.0, 1.0)),
                        Material(diffuse=(0.9, 0.3, 0.3), opacity_texture=opacity,
                                 alpha_mode="mask", alpha_cutoff=0.5),
                        Transform(translate=(0.1, -0.3, 0.9), rotate=(70, 0, 0)),
                        shading=shading, name="masked plane"),
        ))


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
@pytest.mark.parametrize("mode", ["blend", "mask"])
def test_transparent_scene_matches_the_twin(renderer: Renderer, mode: str,
                                            shading: str) -> None:
    check_blended(renderer, _scene(mode, shading), f"transparency-{mode}-{shading}")


def test_blending_on_an_8_bit_target_stays_within_the_rounding_of_each_layer(
        renderer: Renderer) -> None:
    # An 8-bit target stores (rounds) the colour after every blended layer, and its blend
    # unit rounds a C_src + (1 - a) C_dst in fixed point (measured: up to 2/255 off the
    # twin's exact product of the stored values, on a few pixels).
    check_blended(renderer, _scene("blend"), "transparency-8-bit", dtype="uint8", levels=2)


@pytest.mark.parametrize("mode", ["blend", "mask"])
def test_the_uber_program_blends_and_masks_as_the_variants(renderer: Renderer,
                                                           mode: str) -> None:
    scene = _scene(mode)
    specialised = renderer.render(scene, dtype="float32").color
    uber = renderer.render(scene, dtype="float32", uber=True).color
    assert np.abs(specialised - uber).max() <= 2e-4


def test_opaque_mode_ignores_alpha(renderer: Renderer) -> None:
    scene = _scene("opaque")
    solid = replace(scene, objects=tuple(
        replace(o, material=replace(o.material, opacity=1.0, opacity_texture=None,
                                    alpha_mode="opaque"),
                mesh=meshes.Mesh(o.mesh.positions, o.mesh.normals, o.mesh.faces,
                                 shape=o.mesh.shape,
                                 colors=None if o.mesh.colors is None else np.hstack([
                                     o.mesh.colors[:, :3], np.ones((len(o.mesh.colors), 1))])))
        for o in scene.objects[:2]))
    ignored = replace(scene, objects=scene.objects[:2])
    assert np.array_equal(renderer.render(solid).color, renderer.render(ignored).color)


def test_masked_and_blended_closed_meshes_show_their_back_faces(renderer: Renderer) -> None:
    # A closed sphere whose front is cut away by the mask: its inside shows through, so
    # neither the GPU nor the twin may cull its back faces.
    holes = Texture(checker=(8, 4), checker_colors=((1.0, 1.0, 1.0), (0.0, 0.0, 0.0)),
                    filter="nearest", srgb=False)
    sphere = SceneObject(meshes.sphere(0.8, (32, 16)),
                         Material(diffuse=(0.8, 0.5, 0.3), opacity_texture=holes,
                                  alpha_mode="mask"),
                         name="sphere with holes")
    scene = Scene(camera=Camera(eye=(0.0, 0.3, 3.0), size=(48, 40)),
                  lights=(Light(type="directional", direction=(0.2, 1.0, 1.0)),),
                  global_ambient=(0.3, 0.3, 0.3), background=BACKGROUND, objects=(sphere,))
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.normal is not None and frame.object_id is not None and frame.position is not None
    seen = frame.object_id == 1
    # Inner faces: the surface point lies on the far half of the sphere.
    far_half = (frame.position.astype(float) @ np.array([0.0, 0.1, 1.0])) < 0
    assert (seen & far_half).sum() > 50
    # A texture coordinate on a texel boundary of the mask may take either texel, float32
    # against float64 (as for textures): measured 1 pixel of 1,756.
    check_blended(renderer, scene, "mask-holes", allowed=0.002)
    check_blended(renderer, replace(scene, objects=(replace(sphere, material=replace(
        sphere.material, opacity_texture=None, opacity=0.5, alpha_mode="blend")),)),
        "blend-sphere")


def test_texel_alpha_multiplies_the_opacity(renderer: Renderer, tmp_path: Path) -> None:
    picture = Image.new("RGBA", (2, 1), (255, 255, 255, 51))  # alpha 0.2 ...
    picture.putpixel((1, 0), (255, 255, 255, 255))            # ... and 1
    picture.save(tmp_path / "alpha.png")
    quad = _quad(0.0, (0.9, 0.6, 0.1), 0.5)
    texture = Texture(image=str(tmp_path / "alpha.png"), filter="nearest", srgb=False)
    scene = Scene(camera=_camera(), background=BACKGROUND, objects=(replace(
        quad, material=replace(quad.material, texture=texture)),))
    image = renderer.render(scene, dtype="float32").color.astype(np.float64)
    for column, alpha in ((20, 0.5 * 51 / 255), (28, 0.5)):
        colour = alpha * np.array([0.9, 0.6, 0.1]) + (1 - alpha) * np.array(BACKGROUND[:3])
        assert image[20, column, :3] == pytest.approx(colour, abs=1e-6)
    check_blended(renderer, scene, "texel-alpha")


def test_blended_objects_stay_out_of_the_surface_outputs(renderer: Renderer) -> None:
    scene = Scene(camera=_camera(), background=BACKGROUND, objects=(
        _quad(1.0, (1.0, 0.0, 0.0), 0.5), _quad(0.0, (0.0, 1.0, 0.0), 1.0, size=3.0,
                                               mode="opaque")))
    frame = renderer.render(scene, outputs=("mask", "depth"))
    assert frame.outputs["mask"][20, 24] == 2  # the opaque quad behind the blended one
    assert frame.outputs["depth"][20, 24] == pytest.approx(4.0, abs=1e-4)


def test_explain_names_the_new_switches(renderer: Renderer) -> None:
    report = renderer.explain(_scene("mask"))
    lines = {r.object_name: " ".join(r.lines()) for r in report}
    assert "vertex_colors=True alpha_mode=mask" in lines["coloured sphere"]
    assert "PYSHADE_WITH_VERTEX_COLOR" in lines["coloured sphere"]
    assert "alpha_mode=blend" in lines["blended torus"]
    assert "maps=['opacity']" in lines["masked plane"]
    assert "PYSHADE_WITH_OPACITY_TEXTURE" in lines["masked plane"]


def test_the_transparency_scene_matches_the_twin(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "transparency.toml").with_size((96, 64))
    torus = next(o for o in scene.objects if o.name == "painted torus")
    assert torus.mesh.colors is not None  # the PLY's 8-bit colours, read as n / 255
    assert set(np.unique(np.round(torus.mesh.colors * 255, 6))) <= set(range(256))
    # The floor untextured here: its checker, filtered at grazing angles, is texturing's to
    # test (test_textures, with its own stated tolerances), not transparency's.
    floor = scene.objects[0]
    scene = replace(scene, objects=(replace(floor, material=replace(floor.material,
                                                                    texture=None)),
                                    *scene.objects[1:]))
    check_blended(renderer, scene, "transparency-scene")


def test_surface_alpha_glsl_against_its_twin(backend: str, rng: np.random.Generator) -> None:
    columns = {name: ("float", rng.uniform(0.0, 1.0, 500).astype(np.float32))
               for name in ("opacity", "texel_alpha", "opacity_texel", "vertex_alpha")}
    gpu = run_glsl_function("texture/surface_alpha.glsl", "surface_alpha", "float", columns,
                            backend=backend)
    twin = surface_alpha(*(values.astype(np.float64) for _, values in columns.values()))
    np.testing.assert_allclose(gpu, twin, rtol=1e-6, atol=1e-7)
    assert alpha_test(np.array([0.2, 0.5, 0.7]), ALPHA_MASK, 0.5).tolist() == [False, True, True]
    assert alpha_test(np.array([0.0, 0.2]), ALPHA_BLEND, 0.5).all()


def test_blended_and_masked_objects_in_a_planar_mirror(renderer: Renderer) -> None:
    # The mirror's pass draws the reflected scene in the same order (its own sort).
    scene = load_scene(SCENES / "mirror.toml").with_size((80, 60))
    objects = list(scene.objects)
    objects[1] = replace(objects[1], material=replace(objects[1].material, opacity=0.5,
                                                      alpha_mode="blend"))
    objects[2] = replace(objects[2], mesh=coloured(objects[2].mesh, alpha=None),
                         material=replace(objects[2].material, alpha_mode="mask",
                                          alpha_cutoff=0.6))
    check_blended(renderer, replace(scene, objects=tuple(objects)), "mirror-blend")
