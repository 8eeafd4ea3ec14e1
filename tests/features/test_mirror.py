"""The planar mirror: a second pass of the scene reflected in the mirror's plane, against
the twin (the reference rasteriser draws the same two passes), on EGL and OSMesa."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.errors import SceneError
from pyshade.reference.environment import planar_reflection, reflection_weight
from pyshade.reference.image import render_reference
from pyshade.render import Renderer
from pyshade.scene import (
    Environment,
    Material,
    Scene,
    SceneObject,
    Transform,
    load_scene,
    meshes,
    scene_from_dict,
)

from ..conftest import SCENES
from ..support.cut_pass import check_reflection_pass_is_cut
from ..support.reference_check import check_against_reference


def _scene(size: tuple[int, int] = (96, 72)) -> Scene:
    return load_scene(SCENES / "mirror.toml").with_size(size)


def _without_mirror(scene: Scene) -> Scene:
    floor = scene.objects[0]
    return replace(scene, objects=(replace(floor, material=replace(
        floor.material, mirror=False, reflectivity=0.0)), *scene.objects[1:]))


def test_mirror_scene_matches_the_twin(renderer: Renderer) -> None:
    # Measured: every pixel within 1/255, silhouettes of the reflection included.
    check_against_reference(renderer, _scene(), "mirror")


def test_a_mirror_shows_environment_reflections_mirrored(renderer: Renderer) -> None:
    # A chrome sphere beside the mirror: in the mirror's pass its reflected rays are the
    # real rays reflected, so the environment's orientation is reflected with the scene.
    scene = _scene()
    sphere = scene.objects[1]
    chrome = replace(sphere, material=replace(sphere.material, reflectivity=0.7))
    # The map turned 40 degrees about z, so the order of turn and reflection shows.
    turn = Transform(rotate=(0.0, 0.0, 40.0)).matrix()[:3, :3].T
    scene = replace(scene, environment=Environment(sky=((0.9, 0.2, 0.1), (0.9, 0.9, 0.9),
                                                        (0.1, 0.3, 0.9)), orientation=turn),
                    objects=(scene.objects[0], chrome, *scene.objects[2:]))
    mirrored, _ = scene.mirrored()
    assert mirrored.environment is not None
    # A ray r' of the mirror's pass is the real ray R r' (R: y -> -y), looked up at turn R r'.
    reflect = np.diag([1.0, -1.0, 1.0])
    np.testing.assert_allclose(mirrored.environment.orientation, turn @ reflect, atol=1e-12)
    assert not np.allclose(turn @ reflect, reflect @ turn)
    check_against_reference(renderer, scene, "mirror-environment")


def test_the_mirror_shows_the_reflected_objects(renderer: Renderer) -> None:
    scene = _scene()
    with_mirror = renderer.render(scene).color.astype(int)
    plain = renderer.render(_without_mirror(scene)).color.astype(int)
    reference = render_reference(scene)
    assert reference.reflection is not None
    floor = reference.object_id == 1
    shows_object = floor & (reference.reflection.object_id > 0)
    # Where the floor reflects an object it visibly changes (the reflected objects are far
    # from the dark floor; the reflected background is near it: measured 99.4 % and 0 %).
    changed = np.abs(with_mirror - plain)[..., :3].max(axis=-1) > 8
    assert shows_object.sum() > 300 and changed[shows_object].mean() > 0.95
    assert changed[floor & ~shows_object].mean() < 0.05
    # Off the floor nothing changes.
    np.testing.assert_array_equal(with_mirror[~floor], plain[~floor])


def test_reflection_pass_is_cut_at_the_mirror(renderer: Renderer) -> None:
    # The cube is half sunk into the floor: reflected, its lower half comes up in front of
    # the mirror and would hide what the mirror shows, unless clipped at the plane.
    scene = _scene()
    renderer.render(scene)
    texture = renderer.caches["mirror_targets"][((96, 72), "mirror")][0]
    with renderer.current():
        gpu = np.flipud(np.frombuffer(texture.read(), np.float32).reshape(72, 96, 4))
    mirrored, plane = scene.mirrored()
    cut = render_reference(mirrored, clip_plane=plane)
    uncut = render_reference(mirrored)
    check_reflection_pass_is_cut(gpu, cut, uncut)


def test_mirrored_scene_reflects_objects_and_lights() -> None:
    scene = _scene()
    mirrored, plane = scene.mirrored()
    assert len(mirrored.objects) == len(scene.objects) - 1  # the mirror itself is not in it
    np.testing.assert_allclose(plane, [0.0, -1.0, 0.0, -0.5], atol=1e-12)  # keep y <= -0.5
    sphere = mirrored.objects[0].transform.matrix()
    np.testing.assert_allclose(sphere[:3, 3], [-0.7, -1.1, 0.0], atol=1e-12)
    assert np.linalg.det(sphere[:3, :3]) < 0  # mirrored: the winding flips
    np.testing.assert_allclose(mirrored.lights[1].position, [-1.5, -2.8, 1.0], atol=1e-12)
    np.testing.assert_allclose(mirrored.lights[0].direction, [0.6, -1.5, 1.2], atol=1e-12)


@pytest.mark.parametrize("two_sided", [False, True])
@pytest.mark.parametrize("fresnel", [False, True])
def test_planar_reflection_matches_the_twin(backend: str, fresnel: bool,
                                            two_sided: bool) -> None:
    rng = np.random.default_rng(5)
    n = 1000
    color, reflected = rng.uniform(0, 2, (n, 3)), rng.uniform(0, 2, (n, 3))
    v, m = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    m[:5] = 0.0  # degenerate normals: Schlick's cosine is 0, the weight 1
    args = {"color": ("vec3", color), "reflected": ("vec3", reflected), "v": ("vec3", v),
            "m": ("vec3", m), "reflectivity": ("float", np.full(n, 0.3))}
    defines = (f"PYSHADE_WITH_REFLECT_FRESNEL {'true' if fresnel else 'false'}",
               f"PYSHADE_WITH_TWO_SIDED {'true' if two_sided else 'false'}")
    gpu = run_glsl_function("reflection/planar_reflection.glsl", "planar_reflection", "vec3",
                            {k: (t, a.astype(np.float32)) for k, (t, a) in args.items()},
                            defines=defines, backend=backend)
    f32 = {k: a.astype(np.float32).astype(np.float64) for k, (_, a) in args.items()}
    expected = planar_reflection(f32["color"], f32["reflected"], f32["v"], f32["m"], 0.3,
                                 fresnel, two_sided)
    np.testing.assert_allclose(gpu, expected, atol=2e-5)
    weight = reflection_weight(f32["v"], f32["m"], 0.3, fresnel, two_sided)
    behind = np.einsum("ij,ij->i", f32["v"], f32["m"]) < 0
    assert 300 < behind.sum() < 700
    # Seen from behind: no reflection, unless two-sided lighting turns the normal round.
    front = ~behind | two_sided
    assert (weight[front] >= 0.3 - 1e-12).all() and (weight[front] <= 1 + 1e-12).all()
    np.testing.assert_array_equal(weight[~front], 0.0)


def test_a_mirror_seen_from_behind_reflects_nothing(renderer: Renderer) -> None:
    scene = _scene()
    below = replace(scene, camera=replace(scene.camera, eye=(0.0, -2.0, 4.0),
                                          target=(0.0, 0.0, 0.0)))
    floor = render_reference(below).object_id == 1
    assert floor.sum() > 500
    with_mirror = renderer.render(below).color
    plain = renderer.render(_without_mirror(below)).color
    np.testing.assert_array_equal(with_mirror[floor], plain[floor])
    check_against_reference(renderer, replace(below, two_sided=True), "mirror-behind")


def _mirror_dict(**material: object) -> dict:
    return {"objects": [{"mesh": "plane", "material": {"reflectivity": 0.5, "mirror": True,
                                                       **material}},
                        {"mesh": "sphere"}]}


@pytest.mark.parametrize(("change", "fragment"), [
    (lambda d: d["objects"][0]["material"].update(reflectivity=0.0), "needs reflectivity"),
    (lambda d: d["objects"].append(d["objects"][0]), "one planar mirror"),
    (lambda d: d["objects"][0].update(mesh="sphere"), "must be flat"),
    (lambda d: d["objects"][0].update(shading="gouraud"), "per fragment"),
])
def test_bad_mirrors(change: object, fragment: str) -> None:
    data = _mirror_dict()
    change(data)  # type: ignore[operator]
    with pytest.raises(SceneError, match=fragment):
        scene_from_dict(data, "m.toml")


def test_a_mirror_built_in_code_is_checked(renderer: Renderer) -> None:
    mirror = Material(reflectivity=0.5, mirror=True)
    curved = Scene(objects=(SceneObject(meshes.sphere(), material=mirror),))
    with pytest.raises(SceneError, match="must be flat"):
        renderer.render(curved)
    gouraud = Scene(objects=(SceneObject(meshes.plane(), material=mirror, shading="gouraud"),))
    with pytest.raises(SceneError, match="needs shading"):
        renderer.render(gouraud)
    flat = SceneObject(meshes.plane(), material=mirror)
    with pytest.raises(SceneError, match="one planar mirror per scene"):
        renderer.render(Scene(objects=(flat, flat)))
    with pytest.raises(SceneError, match="must be flat"):
        renderer.explain(curved)


def test_mirror_with_msaa_keeps_the_interior(renderer: Renderer) -> None:
    scene = _scene()
    single = renderer.render(scene).color.astype(int)
    multi = renderer.render(scene, samples=4).color.astype(int)
    reference = render_reference(scene)
    assert reference.reflection is not None
    # Away from every silhouette (of the scene and of the reflection) MSAA changes nothing:
    # the mirror's fragments fetch the reflection at their pixel either way.
    calm = reference.object_id == 1
    for ids in (reference.object_id, reference.reflection.object_id):
        for shift, axis in ((1, 0), (-1, 0), (1, 1), (-1, 1)):
            calm &= ids == np.roll(ids, shift, axis)
    assert calm.sum() > 1000
    assert np.abs(single - multi)[calm].max() <= 1
