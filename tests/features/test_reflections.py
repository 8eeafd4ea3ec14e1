"""Environment-mapped reflections against the twin of GL's cube-map lookup."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.errors import SceneError
from pyshade.reference.environment import cube_lookup, face_directions
from pyshade.render import Renderer
from pyshade.scene import Scene, scene_from_dict
from pyshade.scene.texels import environment_faces

from ..support.twin import twin_image


def _scene(environment: object, fresnel: bool = False) -> Scene:
    return scene_from_dict({
        "camera": {"size": [96, 72], "eye": [0, 0.5, 3]},
        "render": {"environment": environment},
        "lights": [{"type": "directional", "direction": [1, 1, 1]}],
        "objects": [
            {"mesh": "sphere", "radius": 0.7, "transform": {"translate": [-0.6, 0, 0]},
             "material": {"name": "chrome", "reflectivity": 0.8}},
            {"mesh": "torus", "radii": [0.5, 0.2], "transform": {"translate": [0.8, 0, 0],
                                                                 "rotate": [60, 0, 0]},
             "material": {"name": "gold", "reflectivity": 0.3, "reflect_fresnel": fresnel}},
        ]})


def test_the_lookup_twin_inverts_the_face_directions() -> None:
    size = 8
    faces = np.zeros((6, size, size, 4))
    faces[..., 0] = np.arange(6)[:, None, None]                 # face index
    faces[..., 1] = np.arange(size)[None, :, None]              # row
    faces[..., 2] = np.arange(size)[None, None, :]              # column
    looked = cube_lookup(faces, face_directions(size).reshape(-1, 3), "nearest")
    np.testing.assert_array_equal(looked[:, :3], faces.reshape(-1, 4)[:, :3])


@pytest.mark.parametrize("fresnel", [False, True])
def test_nearest_reflections_match_the_twin(renderer: Renderer, fresnel: bool) -> None:
    scene = _scene({"filter": "nearest", "size": 64}, fresnel)
    frame = renderer.render(scene, surface_outputs=True, dtype="float32")
    assert frame.object_id is not None
    covered = frame.object_id > 0
    error = np.abs(frame.color.astype(np.float64) - twin_image(scene, frame))[covered].max(-1)
    # A reflected ray within float32 rounding of a texel or face boundary may pick the
    # neighbouring texel: allowed on 0.5 % of pixels; everywhere else within 1e-4.
    assert (error > 1e-4).mean() <= 0.005, (error > 1e-4).mean()
    # ... and the environment really shows: without it the twin is far from the frame.
    plain = replace(scene, objects=tuple(replace(o, material=replace(o.material, reflectivity=0.0))
                                         for o in scene.objects))
    unreflected = np.abs(frame.color.astype(np.float64) - twin_image(plain, frame))[covered]
    assert (unreflected.max(-1) > 0.05).mean() > 0.5


def test_a_rotated_environment_turns_the_lookup(renderer: Renderer) -> None:
    # The sky varies with height only: turned 90 degrees about z, its zenith lies along -x.
    scene = _scene({"filter": "nearest", "size": 64, "rotate": [0, 0, 90]})
    assert scene.environment is not None
    np.testing.assert_allclose(np.asarray(scene.environment.orientation) @ [1.0, 0.0, 0.0],
                               [0.0, -1.0, 0.0], atol=1e-12)  # world +x: the map's down
    frame = renderer.render(scene, surface_outputs=True, dtype="float32")
    assert frame.object_id is not None
    covered = frame.object_id > 0
    error = np.abs(frame.color.astype(np.float64) - twin_image(scene, frame))[covered].max(-1)
    assert (error > 1e-4).mean() <= 0.005, (error > 1e-4).mean()
    upright = renderer.render(_scene({"filter": "nearest", "size": 64}), dtype="float32")
    assert (np.abs(upright.color - frame.color)[covered].max(-1) > 0.05).mean() > 0.3
    cubes = renderer.textures.cubes
    assert len(cubes) >= 1 and all(  # one cube map serves every orientation
        key.orientation == type(key).orientation for key in cubes)


def test_bilinear_reflections_match_the_twin(renderer: Renderer) -> None:
    scene = _scene("sky")
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.object_id is not None
    covered = frame.object_id > 0
    from pyshade.reference.lighting import to_unorm8

    expected = to_unorm8(twin_image(scene, frame)).astype(int)
    error = np.abs(frame.color.astype(int) - expected)[covered].max(-1)
    assert (error > 1).mean() <= 0.005


def test_environment_sources_and_bad_input(tmp_path: Path) -> None:
    for i, colour in enumerate(["red", "green", "blue", "yellow", "white", "black"]):
        Image.new("RGB", (8, 8), colour).save(tmp_path / f"f{i}.png")
    faces = [str(tmp_path / f"f{i}.png") for i in range(6)]
    scene = _scene({"faces": faces, "srgb": False})
    texels = environment_faces(scene.environment)  # type: ignore[union-attr]
    assert texels.shape == (6, 8, 8, 4) and texels[0, 0, 0, 0] == 1.0  # +x is red
    Image.new("RGB", (64, 32), (10, 200, 30)).save(tmp_path / "pano.png")
    pano = _scene({"equirect": str(tmp_path / "pano.png"), "size": 16, "srgb": False})
    assert np.allclose(environment_faces(pano.environment)[..., 1], 200 / 255)  # type: ignore[union-attr]
    Image.new("RGB", (4, 4)).save(tmp_path / "small.png")
    with pytest.raises(SceneError, match="square and of one size"):
        _scene({"faces": [*faces[:5], str(tmp_path / "small.png")]})
    with pytest.raises(SceneError, match="six images"):
        _scene({"faces": faces[:3]})
    with pytest.raises(SceneError, match="does not exist"):
        _scene({"equirect": "missing.png"})
    with pytest.raises(SceneError, match="environment: is missing"):
        scene_from_dict({"objects": [{"mesh": "cube", "material": {"reflectivity": 0.5}}]})
    with pytest.raises(SceneError, match="reflections are looked up per fragment"):
        scene_from_dict({"render": {"environment": "sky"}, "objects": [
            {"mesh": "cube", "shading": "gouraud", "material": {"reflectivity": 0.5}}]})
