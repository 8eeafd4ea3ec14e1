"""The shadow pass: each shadow-casting light's depth map, drawn from the plan's views."""

from __future__ import annotations

from typing import NamedTuple

import moderngl

from ...gpu import gl_state
from ...plan import MirrorPass, ShadowPass
from ...plan.render_origin import shifted_lookup
from ...scene.model.types import Matrix
from ...variant.report import set_uniform as _set
from .context import DrawContext
from .matrices import matrix_bytes, model_matrices


class ShadowMap(NamedTuple):
    """One light's shadow map as a surface pass reads it."""

    matrix: bytes  # world to the light's clip space (a point light: to the offset from it)
    texture: moderngl.Texture
    bias: float
    texel: float  # one texel of a face, in texture coordinates of the face
    depth_range: tuple[float, float]  # a point light's near and far planes (else unused)
    lookup: Matrix  # ``matrix`` in float64, composed with a far pass's render origin


def draw_shadow_maps(draw: DrawContext, shadows: tuple[ShadowPass, ...]) -> list[ShadowMap]:
    """Each pass's map (a point light's six cube faces as a 3 x 2 grid of tiles in one
    texture), as the main pass looks it up. A map whose light and casters did not change
    since it was drawn is not drawn again, whatever the camera."""
    maps: list[ShadowMap] = []
    if not shadows:
        return maps  # no shadow resources for a scene without a shadow-casting light
    program = draw.programs.get(shadows[0].draws[0].features)
    for shadow in shadows:
        target = draw.shadow_maps.for_light(shadow.index, shadow.map_size)
        maps.append(ShadowMap(matrix_bytes(shadow.lookup), target.texture,
                              shadow.light.shadow_bias, 1.0 / shadow.face_size,
                              shadow.depth_range, shadow.lookup))
        content = (shadow.light, shadow.casters)
        if target.holds == content:
            continue  # this light and its casters are already in the map
        target.holds = None  # until the draw finishes: one that raises leaves it unknown
        _draw_depth(draw, program, shadow, target.framebuffer)
        target.holds = content
    return maps


def _draw_depth(draw: DrawContext, program: moderngl.Program, shadow: ShadowPass,
                framebuffer: moderngl.Framebuffer) -> None:
    draw.counters.shadow_passes += 1
    size = shadow.face_size
    # Slope-scaled bias against acne: the map's depths pushed back by the slope.
    origin = shadow.origin  # the map's own render origin (ShadowPass)
    with gl_state.drawing_into(draw.ctx, framebuffer), \
            gl_state.depth_test(draw.gl_state, "<"), \
            gl_state.polygon_offset(draw.ctx, shadow.light.shadow_slope_bias, 1.0):
        framebuffer.clear(depth=1.0)
        for matrix, corner in shadow.views:
            framebuffer.viewport = (*corner, size, size)
            _set(program, "u_light_view_projection",
                 matrix_bytes(shifted_lookup(matrix, origin)))
            for caster in shadow.draws:
                model, _, _ = model_matrices(caster.obj.transform, caster.obj.mesh.origin,
                                             origin)
                _set(program, "u_model", model)
                # Large casters in parts on llvmpipe, as the surface passes draw them.
                draw.chunks.draw(draw.meshes.vertex_array(draw.meshes.upload(caster.obj.mesh),
                                                          program), True)


def seen_in_mirror(maps: list[ShadowMap], shadows: tuple[ShadowPass, ...],
                   mirror: MirrorPass) -> list[ShadowMap]:
    """The same maps as the mirror pass reads them: a point of the reflected scene is the
    reflection of a real one, so its light-space position is ``lookup @ reflect`` of it
    (the reflected scene's lights and casters are the real ones reflected)."""
    return [shadow_map._replace(matrix=matrix_bytes(lookup), lookup=lookup)
            for shadow_map, shadow in zip(maps, shadows, strict=True)
            for lookup in (mirror.shadow_lookup(shadow),)]
