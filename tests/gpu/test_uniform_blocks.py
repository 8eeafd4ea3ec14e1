"""Uniform blocks: bytes equal to what a buffer holds are not written again, and what
the buffer holds is always the last bytes given."""

from __future__ import annotations

import moderngl

from pyshade.gpu.registry import Registry
from pyshade.gpu.uniforms import UniformBlocks
from pyshade.render import Renderer


class CountingBuffer:
    """A buffer that counts its writes (moderngl's own cannot be patched)."""

    def __init__(self, buffer: moderngl.Buffer) -> None:
        self.buffer, self.writes = buffer, 0
        self.size = buffer.size

    def write(self, data: bytes) -> None:
        self.writes += 1
        self.buffer.write(data)

    def bind_to_uniform_block(self, binding: int) -> None:
        self.buffer.bind_to_uniform_block(binding)

    def release(self) -> None:
        self.buffer.release()


def test_equal_bytes_are_written_once_and_changed_bytes_always(renderer: Renderer) -> None:
    with renderer.current():
        caches = Registry()
        blocks = UniformBlocks(renderer.ctx, caches)
        buffer = renderer.ctx.buffer(reserve=256, dynamic=True)
        counting = CountingBuffer(buffer)
        blocks.cache.add("PyshadeFrame", counting)  # type: ignore[arg-type]
        for _ in range(3):
            assert blocks.write("PyshadeFrame", b"\x02" * 48) is counting  # type: ignore[comparison-overlap]
        assert counting.writes == 1
        assert buffer.read(48) == b"\x02" * 48
        blocks.write("PyshadeFrame", b"\x03" * 48)
        blocks.write("PyshadeFrame", b"\x02" * 48)  # back to earlier bytes: written again
        assert counting.writes == 3 and buffer.read(48) == b"\x02" * 48
        # A larger block replaces the buffer; the new one is written even with bytes the
        # old one held.
        bigger = blocks.write("PyshadeFrame", b"\x04" * 512)
        assert bigger is not buffer and bigger.read(512) == b"\x04" * 512
        caches.release()
