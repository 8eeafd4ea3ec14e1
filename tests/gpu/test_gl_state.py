"""Scoped GL state: each helper restores what it changed, also when its block raises; and
the state is restored when a draw in a pass raises."""

from __future__ import annotations

from collections.abc import Callable
from contextlib import AbstractContextManager
from dataclasses import replace
from typing import Any

import moderngl
import numpy as np
import pytest

from pyshade.gpu import gl_state
from pyshade.gpu.gl_state import GL_CLIP_DISTANCE0
from pyshade.render import Renderer
from pyshade.scene import Scene, load_scene

from ..conftest import SCENES
from ..support.gl_probe import gl_state as driver_state


class _DrawFailed(Exception):
    pass


def _scopes(renderer: Renderer, fbo: moderngl.Framebuffer
            ) -> list[tuple[str, Callable[[], AbstractContextManager[None]]]]:
    state = renderer.gl_state
    return [
        ("depth_test", lambda: gl_state.depth_test(state, "<=")),
        ("blending", lambda: gl_state.blending(state)),
        ("face_culling", lambda: gl_state.face_culling(state, "front")),
        ("clip_distance", lambda: gl_state.clip_distance(state)),
        ("polygon_offset", lambda: gl_state.polygon_offset(renderer.ctx, 1.0, 1.0)),
        ("wireframe", lambda: gl_state.wireframe(renderer.ctx)),
        ("color_writes", lambda: gl_state.color_writes(fbo, [False])),
        ("depth_writes", lambda: gl_state.depth_writes(fbo, False)),
        ("drawing_into", lambda: gl_state.drawing_into(renderer.ctx, fbo, (1, 1, 2, 2))),
    ]


@pytest.mark.parametrize("index", range(9))
@pytest.mark.parametrize("raises", [False, True])
def test_each_scope_changes_state_and_restores_it(renderer: Renderer, index: int,
                                                  raises: bool) -> None:
    with renderer.current():
        colour = renderer.ctx.renderbuffer((4, 4))
        depth = renderer.ctx.depth_renderbuffer((4, 4))
        fbo = renderer.ctx.framebuffer(color_attachments=[colour], depth_attachment=depth)
        try:
            renderer.gl_state.frame()
            name, scope = _scopes(renderer, fbo)[index]
            if name.startswith(("color", "depth_w")):
                fbo.use()  # the masks are the framebuffer's: compare them bound
            before = driver_state(renderer)
            try:
                with scope():
                    inside = driver_state(renderer)
                    if raises:
                        raise _DrawFailed
            except _DrawFailed:
                assert raises
            after = driver_state(renderer)
        finally:
            fbo.release()
            depth.release()
            colour.release()
    assert inside != before, f"{name} changed nothing"
    assert after == before, name


def test_nested_scopes_unwind_in_order(renderer: Renderer) -> None:
    state = renderer.gl_state
    with renderer.current():
        state.frame()
        before = driver_state(renderer)
        with pytest.raises(_DrawFailed):
            with gl_state.blending(state), gl_state.depth_test(state, "<="), \
                    gl_state.polygon_offset(renderer.ctx, 2.0, 1.0):
                with gl_state.depth_test(state, ">"):
                    raise _DrawFailed
        assert driver_state(renderer) == before
        assert state.depth_func == "<" and moderngl.BLEND not in state.enabled


def test_only_recorded_flags_switch(renderer: Renderer) -> None:
    with pytest.raises(ValueError, match="one at a time"):
        renderer.gl_state.switch(moderngl.DEPTH_TEST | moderngl.BLEND, False)


def _moved_shadows(scene: Scene) -> Scene:
    """The scene with its shadow maps out of date (a shadow caster's bias changed)."""
    return replace(scene, lights=tuple(
        replace(light, shadow_slope_bias=light.shadow_slope_bias + 0.5)
        if light.casts_shadows else light for light in scene.lights))


# Which pass's scoped state a failing draw leaves: the scene, and when to fail.
FAILURES: dict[str, tuple[str, Callable[[Renderer], bool]]] = {
    "blended": ("transparency.toml", lambda r: moderngl.BLEND in r.gl_state.enabled),
    "culled": ("shadows.toml", lambda r: moderngl.CULL_FACE in r.gl_state.enabled),
    "shadow": ("shadows.toml", lambda r: r.ctx.polygon_offset not in ((0.0, 0.0), (1.0, 1.0))),
    "hidden lines": ("wireframe", lambda r: r.ctx.polygon_offset == (1.0, 1.0)),
    "wireframe": ("wireframe", lambda r: r.ctx.wireframe),
    "mirror": ("mirror.toml", lambda r: GL_CLIP_DISTANCE0 in r.gl_state.enabled),
}


@pytest.mark.parametrize("failure", FAILURES)
def test_state_is_restored_after_a_draw_raises_in_a_pass(
        renderer: Renderer, monkeypatch: pytest.MonkeyPatch, failure: str) -> None:
    name, failing = FAILURES[failure]
    if name == "wireframe":  # the spot scene's objects as hidden-line wireframes
        spot = load_scene(SCENES / "spot.toml")
        scene = replace(spot, objects=tuple(replace(obj, shading="wireframe")
                                            for obj in spot.objects))
    else:
        scene = load_scene(SCENES / name)
    scene = scene.with_size((48, 36))
    expected = renderer.render(scene).color
    with renderer.current():
        renderer.gl_state.frame()
        before = driver_state(renderer)
    render = moderngl.VertexArray.render
    failed: list[bool] = []

    def render_or_fail(vao: moderngl.VertexArray, *args: Any, **kwargs: Any) -> None:
        if failing(renderer):
            failed.append(True)
            raise _DrawFailed
        render(vao, *args, **kwargs)

    monkeypatch.setattr(moderngl.VertexArray, "render", render_or_fail)
    with pytest.raises(_DrawFailed):  # a map already drawn for this light is not redrawn
        renderer.render(_moved_shadows(scene) if failure == "shadow" else scene)
    monkeypatch.undo()
    assert failed, f"no {failure} draw"
    after = driver_state(renderer)
    ignore = {"draw_framebuffer", "viewport"}  # the pass's target stays bound
    assert {k: v for k, v in after.items() if k not in ignore} == \
        {k: v for k, v in before.items() if k not in ignore}
    np.testing.assert_array_equal(renderer.render(scene).color, expected)
