"""The mirror pass: the reflected scene, clipped at the mirror's plane, into a float image."""

from __future__ import annotations

import moderngl

from ...gpu.units import MIRROR_UNIT
from ...plan import MirrorPass, ShadowPass
from .context import DrawContext
from .shadow import ShadowMap, seen_in_mirror
from .surfaces import SurfacePass, draw_surfaces


def draw_mirror(draw: DrawContext, mirror: MirrorPass, shadows: tuple[ShadowPass, ...],
                shadow_maps: list[ShadowMap], size: tuple[int, int]) -> moderngl.Texture:
    """Draw what the planar mirror shows into a float texture (linear colour, so the
    mirror mixes unclamped intensities as the twin does), shadowed by the frame's own
    shadow maps looked up through the reflection."""
    texture, framebuffer = draw.mirror_targets.get(size)
    # Last frame's reflection is still on the mirror unit: drawing into it while the
    # (uber) program samples it would be a feedback loop.
    draw.textures.blank().use(location=MIRROR_UNIT)
    draw_surfaces(draw, SurfacePass(
        scene=mirror.scene, draws=mirror.draws, fbo=framebuffer, size=size,
        shadow_maps=seen_in_mirror(shadow_maps, shadows, mirror), clip_plane=mirror.plane))
    return texture
