"""Gouraud's depth output: where nothing else needs the world position per fragment, the
vertex stage carries the metric depth as one float (outputs/vertex_view_depth.glsl); it is
the depth the position would give, to float32 rounding."""

from __future__ import annotations

from dataclasses import replace

import moderngl
import numpy as np
import pytest

from pyshade.render import Renderer
from pyshade.scene import load_scene
from pyshade.variant.source import ShaderFeatures, variant_sources

from ..conftest import SCENES


def _links_with_varying(ctx: moderngl.Context, outputs: tuple[str, ...], varying: str) -> bool:
    """Whether the Gouraud vertex stage drawing ``outputs`` writes ``varying`` (linked
    alone for transform feedback, which fails on a name the stage does not write)."""
    features = ShaderFeatures(shading="gouraud").with_outputs(outputs)
    vertex = variant_sources(features)["vertex_shader"].text
    try:
        ctx.program(vertex_shader=vertex, varyings=[varying]).release()
    except moderngl.Error:
        return False
    return True


def test_only_a_depth_without_the_position_travels_as_one_float(renderer: Renderer) -> None:
    with renderer.current():
        ctx = renderer.ctx
        assert _links_with_varying(ctx, ("depth",), "v_view_depth")
        assert not _links_with_varying(ctx, ("depth",), "v_position")
        assert _links_with_varying(ctx, ("depth", "mask", "normal"), "v_view_depth")
        # The position asked for too: the position travels, the depth is taken from it.
        assert _links_with_varying(ctx, ("depth", "position"), "v_position")
        assert not _links_with_varying(ctx, ("depth", "position"), "v_view_depth")


@pytest.mark.parametrize("name", ["single_directional.toml", "materials.toml"])
def test_the_vertex_depth_is_the_depth_of_the_position(renderer: Renderer, name: str) -> None:
    scene = load_scene(SCENES / name)
    scene = replace(scene, objects=tuple(replace(o, shading="gouraud") for o in scene.objects))
    alone = renderer.render(scene, outputs=("depth",)).outputs["depth"]
    with_position = renderer.render(scene, outputs=("depth", "position")).outputs
    position, depth = with_position["position"], with_position["depth"]
    covered = depth != 0.0
    assert covered.any()
    np.testing.assert_array_equal(alone != 0.0, covered)  # the same pixels drawn
    camera = scene.camera
    forward = np.asarray(camera.forward(), np.float64)
    expected = (position.astype(np.float64) - np.asarray(camera.eye, np.float64)) @ forward
    scale = float(np.abs(expected[covered]).max())
    assert np.abs(alone[covered] - expected[covered]).max() <= 1e-5 * scale
    assert np.abs(alone[covered] - depth[covered]).max() <= 1e-5 * scale
