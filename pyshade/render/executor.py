"""Run a frame plan: shadow maps, then the mirror's reflection, then the main pass."""

from __future__ import annotations

from typing import TYPE_CHECKING

import moderngl

from ..plan import FramePlan
from .draw.mirror import draw_mirror
from .draw.shadow import draw_shadow_maps
from .draw.surfaces import SurfacePass, draw_surfaces

if TYPE_CHECKING:
    from .renderer import Renderer


def execute_plan(renderer: Renderer, plan: FramePlan, size: tuple[int, int],
                 fbo: moderngl.Framebuffer, uber: bool = False,
                 corner: tuple[int, int] = (0, 0)) -> None:
    """Draw ``plan``'s passes into ``fbo`` (the main pass at ``corner``, the lower-left
    pixel of its tile); the readback is the caller's. Each light's shadow map is drawn
    at most once, and only when its light or casters changed since it was last drawn."""
    # The shadow pass too draws from the baseline, not from what a host sharing the
    # context left (face culling, wireframe, an offset).
    renderer.gl_state.frame()
    shadow_maps = draw_shadow_maps(renderer, plan.shadows)
    mirror_image = None
    if plan.mirror is not None:
        mirror_image = draw_mirror(renderer, plan.mirror, plan.shadows, shadow_maps, size,
                                   uber)
    main = plan.main
    draw_surfaces(renderer, SurfacePass(main.scene, main.draws, fbo, size, main.surface,
                                        main.outputs, uber, None, shadow_maps, mirror_image,
                                        corner))
