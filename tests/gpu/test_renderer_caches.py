"""The renderer's registry: every GL object in a named cache, counted, measured and
released through it; GL state restored when a draw in a pass raises."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

import moderngl
import numpy as np
import pytest

from pyshade.compare import glsl_eval
from pyshade.gpu.gl_state import GL_CLIP_DISTANCE0
from pyshade.gpu.plan_target import PlanKey, plan_target_bytes
from pyshade.render import Renderer
from pyshade.scene import Scene, load_scene
from pyshade.variant.output_layout import RAW_SURFACE_PLANES

from ..conftest import SCENES
from ..support.gl_probe import gl_state as driver_state

CACHES = {"programs", "meshes", "targets", "lent_targets", "textures", "environment_cubes",
          "blank_texture", "uniform_blocks", "shadow_maps", "mirror_targets", "encode_passes"}


def test_every_gl_object_is_in_a_registry_cache(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "mirror.toml").with_size((40, 30))
    renderer.render(scene)
    stats = renderer.cache_stats()
    assert CACHES <= set(stats)
    assert sum(s.objects for s in stats.values()) == renderer.live_objects()
    assert stats["programs"].entries == len(renderer.programs.cache) > 0
    assert stats["mirror_targets"].entries >= 1 and stats["mirror_targets"].policy == "fifo"
    memory = renderer.gpu_memory()
    assert memory["render_targets"] == sum(s.bytes or 0 for name, s in stats.items()
                                           if renderer.caches[name].memory == "render_targets")
    assert memory["buffers"] >= stats["meshes"].bytes > 0  # type: ignore[operator]


def test_a_rerender_hits_every_cache_it_uses(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "textured.toml").with_size((40, 30))
    renderer.render(scene)
    before = renderer.cache_stats()
    renderer.render(scene)
    after = renderer.cache_stats()
    for name in ("programs", "meshes", "targets", "textures"):
        assert after[name].misses == before[name].misses, name
        assert after[name].hits > before[name].hits, name
        assert after[name].evictions == before[name].evictions, name
    assert after["programs"].hit_rate > 0


def test_limits_evict_and_count(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml")
    limit = renderer.max_targets
    evictions = renderer.cache_stats()["targets"].evictions
    try:
        renderer.max_targets = 2
        for width in (20, 21, 22, 23):
            renderer.render(scene.with_size((width, 16)))
        stats = renderer.cache_stats()["targets"]
        assert stats.entries <= 2 and stats.evictions >= evictions + 2
        assert PlanKey(23, 16, "uint8", 0, ()) in renderer.targets.cache
        assert PlanKey(20, 16, "uint8", 0, ()) not in renderer.targets.cache
    finally:
        renderer.max_targets = limit
    with pytest.raises(ValueError, match="at least 1"):
        renderer.max_meshes = 0


def test_glsl_eval_programs_are_counted_and_released_with_their_renderer(
        backend: str, monkeypatch: pytest.MonkeyPatch) -> None:
    own = Renderer(backend)  # on the shared context, with a registry of its own
    monkeypatch.setattr(glsl_eval, "get_renderer", lambda _=None: own)
    values = glsl_eval.run_glsl_function("lighting/lambert.glsl", "lambert", "float",
                                         {"s": ("vec3", [[0.0, 1, 0]]),
                                          "m": ("vec3", [[0.0, 2, 0]])}, backend=backend)
    np.testing.assert_array_equal(values, [1.0])
    programs = own.caches["glsl_eval_programs"]
    assert len(programs) == 1 and own.live_objects() == 1  # the temporaries are gone
    glsl_eval.run_glsl_function("lighting/lambert.glsl", "lambert", "float",
                                {"s": ("vec3", [[0.0, 1, 0]]), "m": ("vec3", [[1.0, 0, 0]])},
                                backend=backend)
    assert (programs.hits, programs.misses) == (1, 1)
    program = programs[next(iter(programs))]
    own.release()
    assert own.live_objects() == 0 and len(programs) == 0
    assert isinstance(program.mglo, moderngl.InvalidObject)  # released, not just dropped


def test_lent_targets_count_until_given_back(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml").with_size((30, 20))
    held, memory = renderer.live_objects(), renderer.gpu_memory()["render_targets"]
    key = PlanKey(30, 20, "uint8", 0, ("depth",))
    with renderer.current():  # the registry's caches expect the context current
        target = renderer.targets.lend(key)
    assert renderer.live_objects() == held + target.objects
    assert renderer.gpu_memory()["render_targets"] == memory + plan_target_bytes(key)
    with renderer.current():
        renderer.targets.give_back(target)
    assert renderer.live_objects() == held
    assert isinstance(target.framebuffer.mglo, moderngl.InvalidObject)
    # A pipelined iter_views holds two targets while it runs, and gpu_memory says so.
    single = renderer.gpu_memory(scene)["render_targets"]
    assert renderer.gpu_memory(scene, pipelined=True)["render_targets"] == 2 * single
    cameras = [replace(scene.camera, name=f"c{i}") for i in range(3)]
    views = renderer.iter_views(scene, cameras)
    next(views)
    assert len(renderer.targets.lent) == 2
    views.close()  # type: ignore[attr-defined]
    assert len(renderer.targets.lent) == 0


def test_srgb_surface_planes_reuse_one_colour_view(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "shadows.toml").with_size((36, 28))
    first = renderer.render(scene, surface_outputs=True, encoding="srgb")
    target = renderer.targets.cache[PlanKey(36, 28, "float32", 0, RAW_SURFACE_PLANES)]
    view = target.colour_view
    assert view is not None and len(view.color_attachments) == 1
    held = renderer.live_objects()
    again = renderer.render(scene, surface_outputs=True, encoding="srgb")
    assert target.colour_view is view and renderer.live_objects() == held
    np.testing.assert_array_equal(first.color, again.color)
    planned = renderer.render(scene, outputs=("color", "depth"), encoding="srgb")
    np.testing.assert_array_equal(planned.color, first.color)  # one sRGB route


class _DrawFailed(Exception):
    pass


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


def test_forget_images_releases_the_texture_caches_only(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "reflections.toml").with_size((32, 24))
    renderer.render(scene)
    before = renderer.cache_stats()
    assert before["environment_cubes"].entries >= 1
    renderer.forget_images()
    after = renderer.cache_stats()
    for name, stats in after.items():
        if renderer.caches[name].memory == "textures":
            assert stats.entries == 0, name
        else:
            assert stats.entries == before[name].entries, name


def test_a_target_that_fails_to_allocate_releases_what_it_made(
        renderer: Renderer, monkeypatch: pytest.MonkeyPatch) -> None:
    from pyshade.errors import RenderError
    from pyshade.gpu.plan_target import PlanTarget

    ctx = renderer.ctx
    made: list[Any] = []
    real_framebuffer, real_renderbuffer = ctx.framebuffer, ctx.renderbuffer

    def framebuffer(*args: Any, **kwargs: Any) -> moderngl.Framebuffer:
        made.append(real_framebuffer(*args, **kwargs))
        return made[-1]

    def renderbuffer(*args: Any, **kwargs: Any) -> moderngl.Renderbuffer:
        if "samples" not in kwargs:  # the MSAA resolve's, after the multisampled target
            raise moderngl.Error("out of memory")
        made.append(real_renderbuffer(*args, **kwargs))
        return made[-1]

    monkeypatch.setattr(ctx, "framebuffer", framebuffer)
    monkeypatch.setattr(ctx, "renderbuffer", renderbuffer)
    with renderer.current(), pytest.raises(RenderError, match="could not allocate"):
        PlanTarget.create(ctx, PlanKey(16, 16, "uint8", 4, ()))
    assert any(isinstance(m, moderngl.Framebuffer) for m in made)
    assert all(type(m.mglo).__name__ == "InvalidObject" for m in made)  # all released
