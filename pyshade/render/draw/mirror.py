"""The mirror pass: the reflected scene, clipped at the mirror's plane, into a float image."""

from __future__ import annotations

from typing import TYPE_CHECKING

import moderngl

from ...gpu.targets import new_mirror_target
from ...gpu.units import MIRROR_UNIT
from ...plan import MirrorPass, ShadowPass
from .shadow import ShadowMap, seen_in_mirror
from .surfaces import SurfacePass, draw_surfaces

if TYPE_CHECKING:
    from ..renderer import Renderer


def draw_mirror(renderer: Renderer, mirror: MirrorPass, shadows: tuple[ShadowPass, ...],
                shadow_maps: list[ShadowMap], size: tuple[int, int],
                uber: bool = False) -> moderngl.Texture:
    """Draw what the planar mirror shows into a float texture (linear colour, so the
    mirror mixes unclamped intensities as the twin does), shadowed by the frame's own
    shadow maps looked up through the reflection."""
    texture, framebuffer = _mirror_target(renderer, size)
    # Last frame's reflection is still on the mirror unit: drawing into it while the
    # (uber) program samples it would be a feedback loop.
    renderer.textures.blank().use(location=MIRROR_UNIT)
    draw_surfaces(renderer, SurfacePass(
        mirror.scene, mirror.draws, framebuffer, size, False, (), uber, mirror.plane,
        seen_in_mirror(shadow_maps, shadows, mirror), None))
    return texture


def _mirror_target(renderer: Renderer, size: tuple[int, int]
                   ) -> tuple[moderngl.Texture, moderngl.Framebuffer]:
    """The mirror pass's float colour texture and its framebuffer for ``size`` (kept in
    the renderer's mirror-target cache)."""
    texture, _, framebuffer = renderer._mirror_targets.use_or_add(
        (size, "mirror"), lambda: new_mirror_target(renderer.ctx, size))
    return texture, framebuffer
