"""The GPU's sRGB output pass: a linear float render target to 8-bit sRGB.

An 8-bit sRGB image is drawn into a float32 target (unclamped linear intensities, MSAA
resolved in linear light), then this pass runs ``shaders/programs/encode_srgb`` over it
into an RGBA8 target and reads that back: clamp, IEC 61966-2-1 exactly (the GLSL twin of
:func:`pyshade.outputs.encoding.encode_srgb`), and GL's float-to-unorm8 rounding.

Why not an sRGB framebuffer (GL_SRGB8_ALPHA8 with GL_FRAMEBUFFER_SRGB)? Its encoding is
the driver's (Mesa encodes through a table or a polynomial fit, not the formula); with
MSAA whether samples are averaged before or after the encoding is the driver's choice
too; and the float outputs must stay linear anyway. One small pass is exact everywhere.
"""

from __future__ import annotations

from pathlib import Path

import moderngl
import numpy as np
import numpy.typing as npt

from ..gpu.gl_state import GlState, drawing_into
from ..gpu.registry import Cache
from ..variant.source import assemble, compile_program

_UNIT = 0
_EncodeTarget = tuple[moderngl.Texture, moderngl.Framebuffer, moderngl.Renderbuffer,
                      moderngl.Framebuffer]


def _release(target: _EncodeTarget) -> None:
    linear, linear_framebuffer, encoded, encoded_framebuffer = target
    encoded_framebuffer.release()
    encoded.release()
    linear_framebuffer.release()
    linear.release()


class SrgbPass:
    """The encoding program and, per image size, its float copy and 8-bit target."""

    max_sizes = 2

    def __init__(self, ctx: moderngl.Context, shader_root: Path | None = None,
                 state: GlState | None = None) -> None:
        self.ctx = ctx
        self.state = state or GlState(ctx)  # the context's owner's record (pyshade.gpu)
        self.program = compile_program(ctx, {
            "vertex_shader": assemble("programs/encode_srgb.vert", (), shader_root),
            "fragment_shader": assemble("programs/encode_srgb.frag", (), shader_root)})
        sampler = self.program["u_linear"]
        assert isinstance(sampler, moderngl.Uniform)
        sampler.value = _UNIT
        self.vertex_array = ctx.vertex_array(self.program, [])
        # Per image size: the float copy (a texture, to sample) and the 8-bit target.
        self.targets: Cache[tuple[int, int], _EncodeTarget] = Cache(
            "srgb_targets", _release, policy="fifo", limit=self.max_sizes,
            objects=lambda _: 4, nbytes=lambda size, _: (16 + 4) * size[0] * size[1])

    def _target(self, size: tuple[int, int]) -> _EncodeTarget:
        def create() -> _EncodeTarget:
            linear = self.ctx.texture(size, 4, dtype="f4")
            linear.filter = (moderngl.NEAREST, moderngl.NEAREST)
            encoded = self.ctx.renderbuffer(size, 4, dtype="f1")
            return (linear, self.ctx.framebuffer(color_attachments=[linear]), encoded,
                    self.ctx.framebuffer(color_attachments=[encoded]))

        return self.targets.use_or_add(size, create)

    def encode(self, source: moderngl.Framebuffer) -> npt.NDArray[np.uint8]:
        """``source``'s colour (single-sample, linear float, its only attachment: see
        PlanTarget.colour_framebuffer) as 8-bit sRGB, (H, W, 4) in GL's row order (row 0
        at the bottom)."""
        if len(source.color_attachments) != 1:
            raise ValueError(f"the sRGB pass copies from a framebuffer of one colour "
                             f"attachment, this one has {len(source.color_attachments)}; "
                             "pass PlanTarget.colour_framebuffer(ctx)")
        width, height = source.size
        linear, linear_framebuffer, _, encoded_framebuffer = self._target((width, height))
        # Renderbuffers cannot be sampled: copy the image into a texture first (exact,
        # same format and size).
        self.ctx.copy_framebuffer(linear_framebuffer, source)
        linear.use(location=_UNIT)
        # Every pixel written as computed.
        with drawing_into(self.ctx, encoded_framebuffer, (0, 0, width, height)), \
                self.state.flag(moderngl.DEPTH_TEST, False), \
                self.state.flag(moderngl.BLEND, False), \
                self.state.flag(moderngl.CULL_FACE, False):
            self.vertex_array.render(moderngl.TRIANGLES, vertices=3)
        out = np.empty((height, width, 4), np.uint8)
        encoded_framebuffer.read_into(out, components=4, dtype="f1")
        return out

    def live_objects(self) -> int:
        """GL objects held: the program, its vertex array and the per-size targets."""
        return 2 + self.targets.live_objects()

    def nbytes(self) -> int:
        return self.targets.nbytes() or 0

    def release(self) -> None:
        self.targets.clear()
        self.vertex_array.release()
        self.program.release()
