"""A large object drawn in parts, flushed between (pyshade.render.draw.context.DrawChunks):
the same triangles in the same order, so every plane equals the one-call draw bit for bit;
the raw surface planes, whose primitive ids restart in each call, are never split."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace

import moderngl
import numpy as np
import pytest

from pyshade.gpu.context import DRAW_CHUNK, draw_chunk
from pyshade.render import Renderer
from pyshade.render.draw.context import DrawChunks
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Transform, meshes

OUTPUTS = ("color", "depth", "mask", "normal")
SEGMENTS = (24, 16)  # 2 x 24 x 15 = 720 triangles
TRIANGLES = 2 * SEGMENTS[0] * (SEGMENTS[1] - 1)


def _scene(shading: str) -> Scene:
    ball = meshes.sphere(1.0, SEGMENTS)
    return Scene(camera=Camera(eye=(0.4, 0.8, 3.0), fov_y=45, near=0.5, far=10.0,
                               size=(48, 40)),
                 lights=(Light("directional", direction=(1.0, 1.0, 1.0)),
                         Light("point", position=(-2.0, 1.0, 2.0))),
                 objects=(SceneObject(ball, Material(diffuse=(0.8, 0.5, 0.3),
                                                     specular=(0.5, 0.5, 0.5)),
                                      shading=shading),),
                 background=(0.0, 0.0, 0.0, 1.0))


@dataclass
class _Calls:
    draws: list[tuple[int, int]] = field(default_factory=list)  # (first, vertices)
    flushes: int = 0


@contextmanager
def _recorded(renderer: Renderer, monkeypatch: pytest.MonkeyPatch) -> Iterator[_Calls]:
    """The draw calls (first, vertices) and glFlushes made inside the block."""
    calls = _Calls()
    render = moderngl.VertexArray.render

    def counted(self: moderngl.VertexArray, mode: int | None = None, vertices: int = -1,
                first: int = 0, instances: int = -1) -> None:
        calls.draws.append((first, self.vertices if vertices < 0 else vertices))
        render(self, mode, vertices, first, instances)

    flush = renderer.draw_context.chunks.flush
    assert flush is not None

    def flushed() -> None:
        calls.flushes += 1
        flush()

    with monkeypatch.context() as patch:
        patch.setattr(moderngl.VertexArray, "render", counted)
        patch.setattr(renderer.draw_context.chunks, "flush", flushed)
        patch.setattr(renderer.executor, "gl_flush", flushed)
        yield calls


def test_llvmpipe_draws_large_objects_in_parts_by_default(renderer: Renderer) -> None:
    # Both backends here are llvmpipe; a GPU's driver (and softpipe) draw whole.
    assert renderer.draw_chunk == DRAW_CHUNK == 4096
    assert draw_chunk("llvmpipe (LLVM 15.0.6, 256 bits)") == 4096
    assert draw_chunk("NVIDIA GeForce RTX 4090/PCIe/SSE2") == 0
    assert draw_chunk("softpipe") == 0
    for bad in (-1, 1.5, True, "64"):
        with pytest.raises(ValueError, match="draw_chunk must be a whole number"):
            renderer.draw_chunk = bad  # type: ignore[assignment]
    assert renderer.draw_chunk == 4096


@pytest.mark.parametrize("shading", ["gouraud", "phong", "flat"])
@pytest.mark.parametrize("uber", [False, True])
def test_parts_draw_every_plane_as_one_call_does(
        renderer: Renderer, monkeypatch: pytest.MonkeyPatch, shading: str, uber: bool) -> None:
    scene = _scene(shading)
    cameras = [replace(scene.camera, eye=(3.0 * np.sin(a), 0.8, 3.0 * np.cos(a)),
                       name=f"view{i}") for i, a in enumerate((0.0, 2.0, 4.0))]
    monkeypatch.setattr(renderer, "draw_chunk", 0)
    whole = [f.outputs for f in renderer.iter_views(scene, cameras, outputs=OUTPUTS,
                                                    uber=uber)]
    monkeypatch.setattr(renderer, "draw_chunk", 100)
    with _recorded(renderer, monkeypatch) as calls:
        parts = [f.outputs for f in renderer.iter_views(scene, cameras, outputs=OUTPUTS,
                                                        uber=uber)]
    # 720 triangles in parts of at most 100: 8 equal parts of 90, flushed between, and
    # once more as each frame is handed to the driver.
    assert calls.draws == [(270 * k, 270) for k in range(8)] * len(cameras)
    assert calls.flushes == (8 - 1 + 1) * len(cameras)
    for one, split in zip(whole, parts, strict=True):
        assert set(one) == set(split)
        for name in one:
            np.testing.assert_array_equal(split[name], one[name], err_msg=name)
    assert (whole[0]["mask"] > 0).mean() > 0.2  # the ball fills a good part of the view


def test_the_small_objects_of_a_large_scene_are_flushed_every_part(
        renderer: Renderer, monkeypatch: pytest.MonkeyPatch) -> None:
    # Six balls of 80 triangles, parts of at most 200: a flush before the third and the
    # fifth (two drawn since the last flush and one more would be 240), each drawn whole.
    ball = meshes.sphere(0.3, (8, 6))
    material = Material(diffuse=(0.8, 0.5, 0.3), specular=(0.5, 0.5, 0.5))
    base = _scene("phong")
    scene = replace(base, objects=tuple(
        SceneObject(ball, material, transform=Transform(translate=(x, 0.0, 0.0)))
        for x in (-1.25, -0.75, -0.25, 0.25, 0.75, 1.25)))
    monkeypatch.setattr(renderer, "draw_chunk", 0)
    whole = renderer.render(scene, outputs=OUTPUTS).outputs
    monkeypatch.setattr(renderer, "draw_chunk", 200)
    renderer.render(scene, outputs=OUTPUTS)  # recorded; the next one is a replay
    with _recorded(renderer, monkeypatch) as calls:
        parts = renderer.render(scene, outputs=OUTPUTS).outputs
    assert calls.draws == [(0, 240)] * 6
    assert calls.flushes == 2 + 1  # and once as the frame is handed to the driver
    for name in whole:
        np.testing.assert_array_equal(parts[name], whole[name], err_msg=name)
    assert len(np.unique(whole["mask"])) == 7  # the background and six balls


def test_the_raw_surface_planes_are_drawn_in_one_call(renderer: Renderer,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    # gl_PrimitiveID counts from 0 in each call: the raw planes' primitive ids (the twin
    # tests light flat faces by them) would be wrong in every part after the first.
    scene = _scene("phong")
    monkeypatch.setattr(renderer, "draw_chunk", 100)
    with _recorded(renderer, monkeypatch) as calls:
        frame = renderer.render(scene, surface_outputs=True)
    assert calls.draws == [(0, 3 * TRIANGLES)]
    monkeypatch.setattr(renderer, "draw_chunk", 0)
    whole = renderer.render(scene, surface_outputs=True)
    for name in ("position", "normal", "object_id"):
        np.testing.assert_array_equal(getattr(frame, name), getattr(whole, name))


@dataclass
class _VertexArray:
    vertices: int
    drawn: list[tuple[int, int]] = field(default_factory=list)

    def render(self, mode: int, vertices: int = -1, first: int = 0) -> None:
        self.drawn.append((first, self.vertices if vertices < 0 else vertices))


@pytest.mark.parametrize(("triangles", "most", "parts"), [
    (720, 100, [(0, 270)] + [(270 * k, 270) for k in range(1, 8)]),
    (10, 3, [(0, 9), (9, 9), (18, 9), (27, 3)]),  # ceil(10 / 4) = 3 per part, 1 left
    (100, 100, [(0, 300)]),  # no larger than one part: one call
    (101, 100, [(0, 153), (153, 150)]),
    (5, 0, [(0, 15)]),  # 0: never split
])
def test_parts_are_equal_whole_triangles_in_order(triangles: int, most: int,
                                                  parts: list[tuple[int, int]]) -> None:
    flushes: list[int] = []
    chunks = DrawChunks(most, lambda: flushes.append(1))
    vao = _VertexArray(3 * triangles)
    chunks.draw(vao, True)  # type: ignore[arg-type]
    assert vao.drawn == parts
    assert sum(count for _, count in vao.drawn) == 3 * triangles
    assert all(first % 3 == 0 and count % 3 == 0 for first, count in vao.drawn)
    assert len(flushes) == len(parts) - 1  # between the parts, not after the last
    # The last part waits for the next flush (with no parts, nothing is counted).
    assert chunks.queued == (vao.drawn[-1][1] if most else 0)
    unsplit = _VertexArray(3 * triangles)
    chunks.draw(unsplit, False)  # type: ignore[arg-type]
    assert unsplit.drawn == [(0, 3 * triangles)]


def test_shadow_maps_drawn_in_parts_shade_alike(renderer: Renderer,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    # The shadow pass draws its casters in parts too: the maps, and so the shadows, are
    # the same.
    from pyshade.scene import load_scene

    from ..conftest import SCENES

    scene = load_scene(SCENES / "shadows.toml").with_size((48, 40))
    assert sum(light.casts_shadows for light in scene.lights) >= 1
    frames, draws = {}, {}
    for triangles in (0, 8):
        monkeypatch.setattr(renderer, "draw_chunk", triangles)
        renderer.shadow_maps.forget_contents()  # each map drawn again, in parts or not
        with _recorded(renderer, monkeypatch) as calls:
            frames[triangles] = renderer.render(scene, outputs=OUTPUTS).outputs
        draws[triangles] = len(calls.draws)
    assert draws[8] > draws[0]  # in parts, shadow pass included
    for name in OUTPUTS:
        np.testing.assert_array_equal(frames[8][name], frames[0][name], err_msg=name)
