"""Compatibility mode against Mesa's own fixed-function pipeline (PyOpenGL on an EGL
compatibility-profile context, benchmarks/peers.py): lit, textured and GL_FLAT."""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import replace
from types import ModuleType

import numpy as np
import pytest

from pyshade.render import Renderer
from pyshade.scene import Texture

from ..support.scripts import load_script


@pytest.fixture(scope="module")
def peers() -> Iterator[ModuleType]:
    pytest.importorskip("OpenGL")
    saved = dict(os.environ)
    yield load_script("benchmarks/peers.py", "pyshade_peers")
    os.environ.clear()
    os.environ.update(saved)


@pytest.mark.parametrize("case_index", [0, 3, 4])  # 1, 4 and 8 directional lights
def test_compatibility_mode_matches_mesas_fixed_function(peers: ModuleType, renderer: Renderer,
                                                         case_index: int) -> None:
    case = peers.CASES()[case_index]
    fixed = peers.FixedFunction()
    fixed.setup(case)
    fixed.draw()
    real = fixed.read().astype(int)
    fixed.close()
    scene = replace(case.scene("gouraud"), lighting="gl21", global_ambient=(0.0, 0.0, 0.0))
    ours = renderer.render(scene).color.astype(int)
    difference = np.abs(real - ours)[..., :3].max(axis=-1)
    assert difference.max() <= 1, f"{int((difference > 1).sum())} pixels off by more than 1"


@pytest.mark.parametrize("separate", [False, True])
def test_textured_compatibility_mode_matches_mesas_fixed_function(
        peers: ModuleType, renderer: Renderer, separate: bool) -> None:
    # GL_MODULATE on Mesa's own fixed function: the primary colour times the texel, the
    # separate specular colour added after it. Bilinear, so texel-boundary ties between
    # the two pipelines' float rounding move values smoothly, not by a whole texel.
    case = peers.CASES()[0]
    texture = Texture(checker=(8, 4), checker_colors=((1.0, 0.85, 0.5), (0.25, 0.4, 0.9)),
                      filter="bilinear", scale=(2.0, 1.0))
    fixed = peers.FixedFunction(texture=texture, separate_specular=separate)
    fixed.setup(case)
    fixed.draw()
    real = fixed.read().astype(int)
    fixed.close()
    scene = replace(case.scene("gouraud"), lighting="gl21", global_ambient=(0.0, 0.0, 0.0),
                    separate_specular=separate)
    scene = replace(scene, objects=tuple(replace(o, material=replace(o.material,
                                                                     texture=texture))
                                         for o in scene.objects))
    ours = renderer.render(scene).color.astype(int)
    difference = np.abs(real - ours)[..., :3].max(axis=-1)
    assert difference.max() <= 1, f"{int((difference > 1).sum())} pixels off by more than 1"
    untextured = renderer.render(replace(scene, objects=tuple(
        replace(o, material=replace(o.material, texture=None)) for o in scene.objects)))
    assert np.abs(untextured.color.astype(int) - ours).max() > 50  # the texture shows


@pytest.mark.parametrize("case_index", [0, 3])  # 1 and 4 directional lights
def test_gl_flat_compatibility_mode_matches_mesas_fixed_function(
        peers: ModuleType, renderer: Renderer, case_index: int) -> None:
    # glShadeModel(GL_FLAT) on Mesa's own fixed function: each triangle in its last
    # vertex's lit colour. Compatibility mode's flat must match it pixel for pixel
    # (within 1/255), and differ from both GL_SMOOTH and pyshade's face-normal flat.
    case = peers.CASES()[case_index]
    fixed = peers.FixedFunction(shade_model="flat")
    fixed.setup(case)
    fixed.draw()
    real = fixed.read().astype(int)
    fixed.close()
    scene = replace(case.scene("flat"), lighting="gl21", global_ambient=(0.0, 0.0, 0.0))
    ours = renderer.render(scene).color.astype(int)
    difference = np.abs(real - ours)[..., :3].max(axis=-1)
    assert difference.max() <= 1, f"{int((difference > 1).sum())} pixels off by more than 1"
    smooth = renderer.render(replace(case.scene("gouraud"), lighting="gl21",
                                     global_ambient=(0.0, 0.0, 0.0))).color.astype(int)
    face_normal_flat = renderer.render(case.scene("flat")).color.astype(int)
    for other in (smooth, face_normal_flat):
        assert (np.abs(other - ours)[..., :3].max(axis=-1) > 1).mean() > 0.05
