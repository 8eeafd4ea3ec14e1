"""Putting the renderer's image into the window: a copy, or an sRGB-encoding pass.

A linear scene's image is copied as it is (``glBlitFramebuffer`` from the renderer's
RGBA8 target to the window: the same bytes the headless render reads back). An sRGB scene
is drawn into a float target and encoded by shaders/programs/present.frag on its way to
the window, so the 8-bit rounding happens once, after the encoding, as in an sRGB image
file; this works whatever the window's own framebuffer format is (an sRGB-capable
default framebuffer, which GL_FRAMEBUFFER_SRGB needs, is not guaranteed under X).
"""

from __future__ import annotations

from pathlib import Path

import moderngl

from ..gpu.gl_state import GlState, drawing_into
from ..variant.source import assemble, compile_program


class Presenter:
    """Copies or encodes one rendered image into ``ctx.screen``."""

    def __init__(self, ctx: moderngl.Context, shader_root: Path | None = None,
                 state: GlState | None = None) -> None:
        self.ctx = ctx
        self.shader_root = shader_root
        self.state = state or GlState(ctx)  # the renderer's record of the shared context
        self.program = self._compile()
        self.vao = ctx.vertex_array(self.program, [])
        self._image: tuple[moderngl.Texture, moderngl.Framebuffer] | None = None

    def _compile(self) -> moderngl.Program:
        stages = {stage: assemble(f"programs/present.{suffix}", (), self.shader_root)
                  for suffix, stage in (("vert", "vertex_shader"), ("frag", "fragment_shader"))}
        return compile_program(self.ctx, stages)

    def reload(self) -> None:
        """Recompile from the files as they are now (the old program stays on failure)."""
        program = self._compile()
        self.vao.release()
        self.program.release()
        self.program, self.vao = program, self.ctx.vertex_array(program, [])

    def present(self, image: moderngl.Framebuffer, size: tuple[int, int], srgb: bool) -> None:
        """Show ``image`` (single-sample, ``size``) in the window: copied when linear,
        through the encoding pass when ``srgb`` (then it must be a float target)."""
        screen = self.ctx.screen
        if not srgb:
            self.ctx.copy_framebuffer(screen, image)
            return
        texture, framebuffer = self._float_image(size)
        self.ctx.copy_framebuffer(framebuffer, image)
        texture.use(location=0)
        sampler = self.program["u_image"]
        assert isinstance(sampler, moderngl.Uniform)
        sampler.value = 0
        state = self.state
        with drawing_into(self.ctx, screen, (0, 0, *size)), \
                state.flag(moderngl.DEPTH_TEST, False), state.flag(moderngl.BLEND, False), \
                state.flag(moderngl.CULL_FACE, False):
            self.vao.render(moderngl.TRIANGLES, vertices=3)

    def _float_image(self, size: tuple[int, int]) -> tuple[moderngl.Texture, moderngl.Framebuffer]:
        if self._image is None or self._image[0].size != size:
            if self._image is not None:
                self._image[1].release()
                self._image[0].release()
            texture = self.ctx.texture(size, 4, dtype="f4")
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._image = (texture, self.ctx.framebuffer(color_attachments=[texture]))
        return self._image

    def release(self) -> None:
        if self._image is not None:
            self._image[1].release()
            self._image[0].release()
        self.vao.release()
        self.program.release()
