"""The GPU's sRGB output pass: a linear float render target to 8-bit sRGB.

An 8-bit sRGB image is drawn into a float32 target (unclamped linear intensities, MSAA
resolved in linear light), then this pass runs ``shaders/programs/encode_srgb`` over it
into an RGBA8 target and reads that back: clamp, IEC 61966-2-1 exactly (the GLSL twin of
:func:`pyshade.encoding.encode_srgb`), and GL's float-to-unorm8 rounding.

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

from .shaders import assemble, compile_program

_UNIT = 0


class SrgbPass:
    """The encoding program and, per image size, its float copy and 8-bit target."""

    max_sizes = 2

    def __init__(self, ctx: moderngl.Context, shader_root: Path | None = None) -> None:
        self.ctx = ctx
        self.program = compile_program(ctx, {
            "vertex_shader": assemble("programs/encode_srgb.vert", (), shader_root),
            "fragment_shader": assemble("programs/encode_srgb.frag", (), shader_root)})
        sampler = self.program["u_linear"]
        assert isinstance(sampler, moderngl.Uniform)
        sampler.value = _UNIT
        self.vertex_array = ctx.vertex_array(self.program, [])
        self._targets: dict[tuple[int, int], tuple[moderngl.Texture, moderngl.Framebuffer,
                                                   moderngl.Renderbuffer,
                                                   moderngl.Framebuffer]] = {}

    def _target(self, size: tuple[int, int]) -> tuple[moderngl.Texture, moderngl.Framebuffer,
                                                      moderngl.Renderbuffer, moderngl.Framebuffer]:
        target = self._targets.get(size)
        if target is None:
            while len(self._targets) >= self.max_sizes:
                self._release(self._targets.pop(next(iter(self._targets))))
            linear = self.ctx.texture(size, 4, dtype="f4")
            linear.filter = (moderngl.NEAREST, moderngl.NEAREST)
            encoded = self.ctx.renderbuffer(size, 4, dtype="f1")
            target = (linear, self.ctx.framebuffer(color_attachments=[linear]), encoded,
                      self.ctx.framebuffer(color_attachments=[encoded]))
            self._targets[size] = target
        return target

    def encode(self, source: moderngl.Framebuffer) -> npt.NDArray[np.uint8]:
        """``source``'s first colour attachment (single-sample, linear float) as 8-bit
        sRGB, (H, W, 4) in GL's row order (row 0 at the bottom)."""
        width, height = source.size
        linear, linear_framebuffer, _, encoded_framebuffer = self._target((width, height))
        # Renderbuffers cannot be sampled: copy the image into a texture first (exact,
        # same format and size). The copy takes framebuffers with as many attachments:
        # a render target with surface planes is viewed through its colour alone.
        attachments = source.color_attachments
        single = self.ctx.framebuffer(color_attachments=[attachments[0]]) \
            if len(attachments) > 1 else None
        try:
            self.ctx.copy_framebuffer(linear_framebuffer, single or source)
        finally:
            if single is not None:
                single.release()
        encoded_framebuffer.use()
        encoded_framebuffer.viewport = (0, 0, width, height)
        linear.use(location=_UNIT)
        # Every pixel written as computed (the renderer sets its own state per frame).
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND | moderngl.CULL_FACE)
        self.vertex_array.render(moderngl.TRIANGLES, vertices=3)
        out = np.empty((height, width, 4), np.uint8)
        encoded_framebuffer.read_into(out, components=4, dtype="f1")
        return out

    @staticmethod
    def _release(target: tuple[moderngl.Texture, moderngl.Framebuffer, moderngl.Renderbuffer,
                               moderngl.Framebuffer]) -> None:
        linear, linear_framebuffer, encoded, encoded_framebuffer = target
        encoded_framebuffer.release()
        encoded.release()
        linear_framebuffer.release()
        linear.release()

    def live_objects(self) -> int:
        return 2 + 4 * len(self._targets)

    def release(self) -> None:
        for target in self._targets.values():
            self._release(target)
        self._targets.clear()
        self.vertex_array.release()
        self.program.release()
