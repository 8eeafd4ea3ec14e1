"""GL objects kept flat: 600 renders in one process after a warm-up leave GL objects and
memory as they were; programs, buffers, targets and colour views are reused; the mesh
cache is bounded; a target that fails to allocate releases what it made."""

from __future__ import annotations

import gc
import os
from dataclasses import replace
from typing import Any

import moderngl
import numpy as np
import pytest

from pyshade.gpu.plan_target import PlanKey
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Transform, load_scene, meshes
from pyshade.variant.output_layout import RAW_SURFACE_PLANES

from ..conftest import SCENES
from ..support.gl_census import highest_name, live_gl_objects


def _rss_bytes() -> int:
    with open("/proc/self/statm") as stream:
        return int(stream.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _scene(i: int) -> Scene:
    # Every 5th frame is a brand-new scene: new mesh (tessellation), size, material, lights.
    k = i // 5
    segments = (8 + k % 40, 4 + k % 20)
    light = Light("point", position=(1.0, 1.0 + k % 3, 2.0), diffuse=(1, 0.5, 0.2))
    obj = SceneObject(meshes.sphere(1.0, segments),
                      Material(diffuse=(0.2 + (k % 7) / 10, 0.5, 0.5),
                               specular_model="phong" if k % 2 else "blinn"),
                      Transform(rotate=(0.0, float(i), 0.0)))
    camera = Camera(size=(24 + k % 6, 24))
    return Scene(camera=camera, lights=(light,) * (1 + k % 3), objects=(obj,))


# _scene(i) repeats every 120 frames (40 meshes x 2 specular models x 3 light counts), so
# the caches are in the same state at moments a multiple of 120 renders apart.
CYCLE = 120


def test_600_renders_after_a_warm_up_leave_gl_objects_and_memory_flat(renderer: Renderer) -> None:
    for i in range(3 * CYCLE):  # warm up: fill the caches to their bounds
        renderer.render(_scene(i))
    gc.collect()
    objects_before = renderer.live_objects()
    # One window for both censuses, with room for the names the 600 renders hand out.
    top = highest_name(renderer) + 4096
    census_before = live_gl_objects(renderer, top)
    rss_before = _rss_bytes()
    programs_before = len(renderer.programs.cache)

    for i in range(3 * CYCLE, 8 * CYCLE):  # 600 renders: new scenes and re-renders
        frame = renderer.render(_scene(i))
        assert frame.color.shape[0] == 24
    gc.collect()

    assert renderer.live_objects() == objects_before
    assert highest_name(renderer) + 256 <= top  # the window still holds every new name
    census_after = live_gl_objects(renderer, top)
    assert census_after == census_before  # the driver's own count: nothing leaked
    growth = _rss_bytes() - rss_before
    assert growth < 16 * 2**20, f"resident memory grew by {growth / 2**20:.1f} MiB"
    # Programs are per variant (light count x specular model), not per frame.
    assert len(renderer.programs.cache) == programs_before


def test_rerender_reuses_programs_buffers_and_targets(renderer: Renderer) -> None:
    scene = _scene(10_000)
    first = renderer.render(scene).color
    held = {name: dict(renderer.caches[name]) for name in ("programs", "meshes", "targets")}
    for _ in range(20):
        again = renderer.render(scene).color
    np.testing.assert_array_equal(first, again)
    for name, entries in held.items():
        assert all(renderer.caches[name][k] is v for k, v in entries.items()), name


def test_mesh_cache_is_bounded_and_evicts_oldest(renderer: Renderer) -> None:
    base = _scene(0)
    for n in range(renderer.max_meshes + 10):
        obj = replace(base.objects[0], mesh=meshes.sphere(1.0, (50 + n, 9)))
        renderer.render(replace(base, objects=(obj,)))
    assert len(renderer.meshes.cache) == renderer.max_meshes
    assert meshes.sphere(1.0, (50, 9)).key not in renderer.meshes.cache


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
