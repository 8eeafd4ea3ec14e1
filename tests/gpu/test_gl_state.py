"""Scoped GL state: each helper restores what it changed, also when its block raises."""

from __future__ import annotations

from collections.abc import Callable
from contextlib import AbstractContextManager

import moderngl
import pytest

from pyshade.gpu import gl_state
from pyshade.render import Renderer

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
