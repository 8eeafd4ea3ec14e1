"""A surface pass (the main pass, or the mirror's): clear, set the frame's state and
uniform blocks, then draw the pass's objects in their order."""

from __future__ import annotations

from contextlib import nullcontext
from dataclasses import dataclass
from typing import TYPE_CHECKING

import moderngl
import numpy as np
import numpy.typing as npt

from ...gpu import gl_state
from ...gpu.units import BINDINGS, MATERIAL_BYTES
from ...plan import Draw
from ...scene import Scene
from ...variant.output_layout import RAW_SURFACE_PLANES
from ...variant.source import UBER_MAX_LIGHTS
from .matrices import camera_matrices, packed_frame, packed_lights, packed_material
from .shadow import ShadowMap

if TYPE_CHECKING:
    from ..renderer import Renderer

SURFACE_PLANES = len(RAW_SURFACE_PLANES)  # position + id, normal + primitive id, uv


@dataclass(frozen=True, eq=False)
class SurfacePass:
    """What a surface pass draws and with what: ``surface`` the three raw surface planes
    after colour, or ``outputs`` an output plan's data attachments; ``clip_plane`` the
    mirror pass's plane; ``corner`` the lower-left pixel of the tile drawn into."""

    scene: Scene
    draws: tuple[Draw, ...]
    fbo: moderngl.Framebuffer
    size: tuple[int, int]
    surface: bool
    outputs: tuple[str, ...]
    uber: bool
    clip_plane: npt.NDArray[np.float64] | None
    shadow_maps: list[ShadowMap]
    mirror_image: moderngl.Texture | None
    corner: tuple[int, int] = (0, 0)

    @property
    def planes(self) -> int:
        """The data planes after colour (when drawn: see ``attachments``)."""
        return len(self.outputs) if self.outputs else SURFACE_PLANES

    @property
    def attachments(self) -> int:
        return 1 + self.planes if self.surface else 1


def draw_surfaces(renderer: Renderer, surface_pass: SurfacePass) -> None:
    """Clear the pass's target (only its tile), set depth test LESS and the provoking
    vertex, write the lights and frame blocks, draw every object; GL_CLIP_DISTANCE0 is on
    for the mirror pass only, and off again even when a draw raised."""
    from .objects import draw_objects

    viewport = (*surface_pass.corner, *surface_pass.size)
    # Bound for the pass, then the framebuffer bound before (a host's, say) again.
    with gl_state.drawing_into(renderer.ctx, surface_pass.fbo, viewport):
        _clear(surface_pass)
        # Depth test "<", no blending or culling, GL_FLAT from the last vertex (GL's
        # default, which compatibility mode's flat shading takes), whatever a host
        # sharing the context chose.
        renderer.gl_state.frame()
        view_projection, materials = _write_frame_blocks(renderer, surface_pass)
        # Even when a draw raises, later passes do not clip.
        clipping = gl_state.clip_distance(renderer.gl_state) \
            if surface_pass.clip_plane is not None else nullcontext()
        with clipping:
            draw_objects(renderer, surface_pass, view_projection, materials)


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


def _write_frame_blocks(renderer: Renderer, surface_pass: SurfacePass
                        ) -> tuple[bytes, moderngl.Buffer]:
    """The lights and the frame once per pass, every object's material in one buffer;
    returns the camera's view-projection uniform and the materials' buffer."""
    scene = surface_pass.scene
    camera = scene.camera
    view_projection, view_direction = camera_matrices(camera, surface_pass.size)
    lights = scene.directed_lights()
    slots = max(len(lights), 1, UBER_MAX_LIGHTS if surface_pass.uber else 1)
    # The lights' halfway vectors are constant, and packed, only for an infinite viewer
    # (the uber program too reads them only then).
    renderer.blocks.write("PyshadeLights", packed_lights(
        lights, slots, view_direction if scene.viewer == "infinite" else None))
    renderer.blocks.write("PyshadeFrame", packed_frame(camera.eye, view_direction,
                                                       tuple(scene.total_global_ambient())))
    # Every object's material in one buffer written once, each draw binding its range:
    # writing a buffer that queued draws still read makes llvmpipe flush them first.
    stride = material_stride(renderer)
    materials = renderer.blocks.write("PyshadeMaterial", b"".join(
        packed_material(obj.material).ljust(stride, b"\0") for obj in scene.objects))
    return view_projection, materials


def material_stride(renderer: Renderer) -> int:
    """One material's range in the materials buffer, rounded up to the driver's offset
    alignment for uniform blocks."""
    alignment = renderer._block_alignment
    return -(-MATERIAL_BYTES // alignment) * alignment


def bind_material(materials: moderngl.Buffer, stride: int, index: int) -> None:
    """Object ``index``'s range of the materials buffer on the material block."""
    materials.bind_to_uniform_block(BINDINGS["PyshadeMaterial"], offset=index * stride,
                                    size=MATERIAL_BYTES)
