"""Uniform buffers by block name (PyshadeLights, PyshadeFrame, PyshadeMaterial), each
grown when a frame needs more and bound to the block's binding point when written; bytes
equal to what the buffer already holds are not written again (a dataset's views share
their lights and materials, and each write of a buffer that queued draws still read
makes llvmpipe finish those draws first)."""

from __future__ import annotations

import moderngl

from .registry import Cache, Registry
from .units import BINDINGS


def _release(buffer: moderngl.Buffer) -> None:
    buffer.release()


class UniformBlocks:
    """The registry's ``uniform_blocks`` cache: one buffer per block name."""

    def __init__(self, ctx: moderngl.Context, caches: Registry) -> None:
        self.ctx = ctx
        self.cache: Cache[str, moderngl.Buffer] = caches.add(Cache(
            "uniform_blocks", _release, policy="keep", nbytes=lambda _, b: int(b.size),
            memory="buffers"))
        # What each block's buffer holds now, by name: (the buffer, its bytes).
        self.held: dict[str, tuple[moderngl.Buffer, bytes]] = {}

    def write(self, name: str, data: bytes) -> moderngl.Buffer:
        """Fill block ``name``'s buffer (a larger one replaces it when needed), bind it to
        the block's binding point and return it."""
        buffer = self.cache.use(name)
        if buffer is None or buffer.size < len(data):
            buffer = self.ctx.buffer(reserve=max(len(data), 256), dynamic=True)
            self.cache.add(name, buffer)  # releases the smaller one
        held = self.held.get(name)
        if held is None or held[0] is not buffer or held[1] != data:
            buffer.write(data)
            self.held[name] = (buffer, data)
        buffer.bind_to_uniform_block(BINDINGS[name])
        return buffer
