"""Every scene of scenes/ moved to 1e7 (camera, lights and objects together) renders as at
the origin, with the specialised programs and the uber program: shadows of each light
type, the planar mirror's pass and clip plane, environment reflections, textures,
blending order, GL 2.1 lighting (camera-relative rendering, pyshade.plan.render_origin)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pyshade.render import Renderer
from pyshade.scene import Scene, Transform, load_scene

from ..conftest import SCENES

OFFSET = np.array([1e7, -1e7 / 3.0, 5e6])
NAMES = sorted(path.stem for path in SCENES.glob("*.toml"))
# A gl21 scene always draws with its compatibility program, never the uber one.
CASES = [(name, uber) for name in NAMES for uber in (False, True)
         if not (uber and load_scene(SCENES / f"{name}.toml").lighting == "gl21")]


def _point(p: tuple[float, ...]) -> tuple[float, float, float]:
    moved = OFFSET + np.asarray(p, np.float64)
    return (float(moved[0]), float(moved[1]), float(moved[2]))


def translated(scene: Scene) -> Scene:
    """The scene moved by OFFSET: the camera's eye and target, every light's position and
    every object's model matrix (translate(OFFSET) @ M, in float64)."""
    move = np.eye(4)
    move[:3, 3] = OFFSET
    camera = replace(scene.camera, eye=_point(scene.camera.eye),
                     target=_point(scene.camera.target))
    lights = tuple(replace(light, position=_point(light.position)) for light in scene.lights)
    objects = tuple(replace(obj, transform=Transform.from_matrix(move @ obj.transform.matrix()))
                    for obj in scene.objects)
    return replace(scene, camera=camera, cameras=(), lights=lights, objects=objects)


@pytest.mark.parametrize(("name", "uber"), CASES, ids=[
    f"{name}-{'uber' if uber else 'specialised'}" for name, uber in CASES])
def test_a_scene_moved_to_1e7_renders_as_at_the_origin(renderer: Renderer, name: str,
                                                       uber: bool) -> None:
    scene = load_scene(SCENES / f"{name}.toml").with_size((96, 72))
    near = renderer.render(scene, uber=uber).color.astype(int)
    far = renderer.render(translated(scene), uber=uber).color.astype(int)
    off = np.abs(near - far).max(axis=-1)
    # Every pixel, edges included: the shifted world is the same numbers to float32's
    # last bits, so nothing moves by more than a rounding.
    assert off.max() <= 1, f"{name}: {int((off > 1).sum())} pixels differ by more than 1/255"
