"""A surface pass (the main pass, or the mirror's): clear, set the frame's state and
uniform blocks, then draw the pass's objects in their order."""

from __future__ import annotations

from contextlib import nullcontext
from dataclasses import dataclass
from functools import cached_property

import moderngl
import numpy as np
import numpy.typing as npt

from ...gpu import gl_state
from ...gpu.units import BINDINGS, MATERIAL_BYTES
from ...plan import Draw
from ...plan.render_origin import Origin, camera_origin, shifted_lights, shifted_point
from ...scene import Scene
from ...variant.output_layout import RAW_SURFACE_PLANES
from ...variant.switch_table import UBER_MAX_LIGHTS
from .context import DrawContext
from .matrices import camera_matrices, packed_frame, packed_lights, packed_material
from .shadow import ShadowMap


@dataclass(frozen=True, eq=False)
class SurfacePass:
    """What a surface pass draws and with what: ``surface`` the three raw surface planes
    after colour, or ``outputs`` an output plan's data attachments; ``clip_plane`` the
    mirror pass's plane; ``mirror_image`` what the mirror shows; ``corner`` the lower-left
    pixel of the tile drawn into."""

    scene: Scene
    draws: tuple[Draw, ...]
    fbo: moderngl.Framebuffer
    size: tuple[int, int]
    shadow_maps: list[ShadowMap]
    surface: bool = False
    outputs: tuple[str, ...] = ()
    clip_plane: npt.NDArray[np.float64] | None = None
    mirror_image: moderngl.Texture | None = None
    corner: tuple[int, int] = (0, 0)

    @cached_property  # asked once per object: the camera is hashed once per pass
    def origin(self) -> Origin:
        """The render origin the pass draws from (its camera's; pyshade.plan.render_origin):
        every world-space uniform of the pass is relative to it."""
        return camera_origin(self.scene.camera)

    @property
    def uber(self) -> bool:
        """Whether the pass's draws use the uber program (the plan decides, per draw)."""
        return any(draw.uber_program is not None for draw in self.draws)

    @property
    def planes(self) -> int:
        """The data planes after colour (when drawn: see ``attachments``)."""
        return len(self.outputs) if self.outputs else len(RAW_SURFACE_PLANES)

    @property
    def attachments(self) -> int:
        return 1 + self.planes if self.surface else 1


def draw_surfaces(draw: DrawContext, surface_pass: SurfacePass) -> None:
    """Clear the pass's target (only its tile), write the lights and frame blocks, draw
    every object from the frame's GL baseline (set by the executor: depth test "<", no
    blending or culling, GL_FLAT from the last vertex); GL_CLIP_DISTANCE0 is on for the
    mirror pass only, and off again even when a draw raised."""
    from .objects import draw_objects

    viewport = (*surface_pass.corner, *surface_pass.size)
    # Bound for the pass, then the framebuffer bound before (a host's, say) again.
    with gl_state.drawing_into(draw.ctx, surface_pass.fbo, viewport):
        _clear(surface_pass)
        view_projection, materials = _write_frame_blocks(draw, surface_pass)
        # Even when a draw raises, later passes do not clip.
        clipping = gl_state.clip_distance(draw.gl_state) \
            if surface_pass.clip_plane is not None else nullcontext()
        with clipping:
            draw_objects(draw, surface_pass, view_projection, materials)


def _clear(surface_pass: SurfacePass) -> None:
    fbo, scene = surface_pass.fbo, surface_pass.scene
    corner, size = surface_pass.corner, surface_pass.size
    tile = None if corner == (0, 0) else (*corner, *size)  # clear only the tile
    if surface_pass.surface:
        # Surface planes clear to 0 (object id 0 = background), colour to the background.
        planes = surface_pass.planes
        fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0, viewport=tile)
        with gl_state.color_writes(fbo, [True] + [False] * planes):
            fbo.clear(*scene.background, viewport=tile)
    else:
        fbo.clear(*scene.background, depth=1.0, viewport=tile)


def _write_frame_blocks(draw: DrawContext, surface_pass: SurfacePass
                        ) -> tuple[bytes, moderngl.Buffer]:
    """The lights and the frame once per pass, every object's material in one buffer;
    returns the camera's view-projection uniform and the materials' buffer."""
    scene = surface_pass.scene
    camera = scene.camera
    view_projection, view_direction = camera_matrices(camera, surface_pass.size)
    origin = surface_pass.origin
    lights = shifted_lights(scene.directed_lights(), origin)
    slots = max(len(lights), 1, UBER_MAX_LIGHTS if surface_pass.uber else 1)
    # The lights' halfway vectors are constant, and packed, only for an infinite viewer
    # (the uber program too reads them only then).
    draw.blocks.write("PyshadeLights", packed_lights(
        lights, slots, view_direction if scene.viewer == "infinite" else None))
    draw.blocks.write("PyshadeFrame", packed_frame(shifted_point(camera.eye, origin),
                                                   view_direction,
                                                   tuple(scene.total_global_ambient())))
    # Every object's material in one buffer written once, each draw binding its range:
    # writing a buffer that queued draws still read makes llvmpipe flush them first.
    stride = draw.material_stride
    materials = draw.blocks.write("PyshadeMaterial", b"".join(
        packed_material(obj.material).ljust(stride, b"\0") for obj in scene.objects))
    return view_projection, materials


def bind_material(materials: moderngl.Buffer, stride: int, index: int) -> None:
    """Object ``index``'s range of the materials buffer on the material block."""
    materials.bind_to_uniform_block(BINDINGS["PyshadeMaterial"], offset=index * stride,
                                    size=MATERIAL_BYTES)
