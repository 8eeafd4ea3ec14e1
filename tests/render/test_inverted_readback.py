"""Planes read top row first (GL_MESA_pack_invert) straight into the arrays a frame hands
out: every output equal, bit for bit, to the bottom-row-first read and flipped copy it
replaces, and the pixel-store state put back after every read, so a host sharing the
context reads as GL defines."""

from __future__ import annotations

from dataclasses import replace

import moderngl
import numpy as np
import pytest

from pyshade.render import OUTPUTS, Renderer
from pyshade.scene import load_scene

from ..conftest import SCENES

PLANNED = tuple(OUTPUTS)  # every output, window depth and alpha too


def test_mesa_drivers_read_planes_top_row_first(renderer: Renderer) -> None:
    # Both backends here are Mesa's llvmpipe, which has GL_MESA_pack_invert.
    assert renderer.executor.pack_invert is not None


@pytest.mark.parametrize("dtype", ["uint8", "float16", "float32"])
@pytest.mark.parametrize("scene_name", ["textured.toml", "spot.toml"])
def test_inverted_reads_equal_the_flipped_copies(renderer: Renderer,
                                                 monkeypatch: pytest.MonkeyPatch,
                                                 dtype: str, scene_name: str) -> None:
    scene = load_scene(SCENES / scene_name).with_size((40, 30))
    # A see-through background, so that alpha (coverage) can be read too.
    scene = replace(scene, background=(*scene.background[:3], 0.0))
    inverted = renderer.render(scene, dtype=dtype, outputs=PLANNED)  # type: ignore[arg-type]
    views = list(renderer.iter_views(scene, [scene.camera] * 2, dtype=dtype,  # type: ignore[arg-type]
                                     outputs=PLANNED, pipelined=False))
    monkeypatch.setattr(renderer.executor, "pack_invert", None)
    copied = renderer.render(scene, dtype=dtype, outputs=PLANNED)  # type: ignore[arg-type]
    assert set(inverted.outputs) == set(copied.outputs) == set(PLANNED)
    for frame in (inverted, *views):
        for name, plane in copied.outputs.items():
            assert frame.outputs[name].dtype == plane.dtype, name
            np.testing.assert_array_equal(frame.outputs[name], plane, err_msg=name)
    # Not flipped by accident: the image is not its own mirror image.
    assert not np.array_equal(copied.outputs["depth"], copied.outputs["depth"][::-1])
    # Each frame owns its planes.
    assert not np.shares_memory(views[0].outputs["depth"], views[1].outputs["depth"])
    assert views[1].outputs["color"].flags.writeable


def _rows_as_gl_reads(renderer: Renderer) -> bool:
    """Whether a plain moderngl read on the renderer's context gives the bottom row first
    (GL's order, GL_PACK_INVERT_MESA off)."""
    with renderer.current():
        colour = renderer.ctx.renderbuffer((4, 3), 4)
        framebuffer = renderer.ctx.framebuffer([colour])
        try:
            framebuffer.use()
            framebuffer.clear(0.0, 0.0, 0.0, 1.0)
            framebuffer.clear(1.0, 0.0, 0.0, 1.0, viewport=(0, 0, 4, 1))  # the bottom row
            rows = np.frombuffer(framebuffer.read(components=4), np.uint8).reshape(3, 4, 4)
        finally:
            framebuffer.release()
            colour.release()
    return bool(rows[0, 0, 0] == 255 and rows[2, 0, 0] == 0)


def test_the_read_order_is_put_back_after_every_frame(renderer: Renderer,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    scene = load_scene(SCENES / "spot.toml").with_size((24, 16))
    renderer.render(scene, outputs=("color", "depth", "mask"))
    assert _rows_as_gl_reads(renderer)
    # Also when a read fails half-way.
    read_into = moderngl.Framebuffer.read_into
    reads = []

    def failing(self: moderngl.Framebuffer, *args: object, **kwargs: object) -> None:
        reads.append(1)
        if len(reads) == 2:
            raise moderngl.Error("the second plane's read fails (test)")
        read_into(self, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(moderngl.Framebuffer, "read_into", failing)
    with pytest.raises(moderngl.Error, match="second plane"):
        renderer.render(scene, outputs=("color", "depth", "mask"))
    monkeypatch.undo()
    assert _rows_as_gl_reads(renderer)
