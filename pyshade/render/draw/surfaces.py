"""A surface pass (the main pass, or the mirror's): clear, set the frame's state and
uniform blocks, then draw the pass's objects in their order."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from functools import cached_property
from typing import TYPE_CHECKING

import moderngl
import numpy as np
import numpy.typing as npt

from ...gpu import gl_state
from ...plan import Draw
from ...plan.plan import same_but_cameras
from ...plan.render_origin import Origin, camera_origin, shifted_lights, shifted_point
from ...scene import Scene
from ...variant.output_layout import ATTACHMENTS, RAW_SURFACE_PLANES
from ...variant.switch_table import UBER_MAX_LIGHTS
from .context import DrawContext
from .matrices import camera_matrices, packed_frame, packed_lights, packed_material
from .shadow import ShadowMap

if TYPE_CHECKING:
    from .objects import ObjectCall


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


@dataclass(frozen=True, eq=False)
class RecordedPass:
    """A surface pass as the GL calls it makes (pyshade.render.draw.objects.ObjectCall per
    draw), recorded once and played into a framebuffer: its clear, its three uniform
    blocks' bytes, its view-projection and its draws. :meth:`seen_by` records again only
    what a camera changes, for the next view of the same scene."""

    surface_pass: SurfacePass
    calls: tuple[ObjectCall, ...]
    view_projection: bytes
    lights: bytes
    frame: bytes
    materials: bytes
    # Which GL objects the calls hold: any cache release since makes them stale.
    releases: int
    global_ambient: tuple[float, ...]  # the frame block's, which no camera changes

    def seen_by(self, surface_pass: SurfacePass, releases: int) -> RecordedPass | None:
        """This recording for ``surface_pass``, when it is the same pass of the same
        scene seen by another camera: the same draws (pyshade.plan.plan_frame keeps them
        when the camera culls alike), at the same size and tile, with the same shadow
        maps and render origin, no mirror and no clip plane, no GL object released since.
        Only the camera's uniforms are recorded again then; None otherwise."""
        recorded = self.surface_pass
        if surface_pass.draws is not recorded.draws or releases != self.releases \
                or surface_pass.size != recorded.size \
                or surface_pass.corner != recorded.corner \
                or surface_pass.mirror_image is not None or recorded.mirror_image is not None \
                or surface_pass.clip_plane is not None or recorded.clip_plane is not None \
                or surface_pass.surface != recorded.surface \
                or surface_pass.outputs != recorded.outputs \
                or not _same_maps(surface_pass.shadow_maps, recorded.shadow_maps) \
                or not same_but_cameras(recorded.scene, surface_pass.scene) \
                or surface_pass.origin != recorded.origin:
            return None
        view_projection, lights, frame = _camera_blocks(surface_pass, self.global_ambient,
                                                        self.lights)
        return RecordedPass(surface_pass, self.calls, view_projection, lights, frame,
                            self.materials, releases, self.global_ambient)

    def play(self, draw: DrawContext, fbo: moderngl.Framebuffer,
             calls: Iterable[ObjectCall] | None = None) -> tuple[ObjectCall, ...]:
        """Clear the pass's target (only its tile), write the lights and frame blocks,
        draw every object from the frame's GL baseline (set by the executor: depth test
        "<", no blending or culling, GL_FLAT from the last vertex); GL_CLIP_DISTANCE0 is
        on for the mirror pass only, and off again even when a draw raised. The
        framebuffer bound before (a host's, say) is bound again after, with its viewport
        (gl_state.drawing_into's steps, written out: this runs once per view). ``calls``:
        the draws as they are recorded (:func:`draw_recorded`), each played as soon as it
        is made, instead of the recording's own; returns the calls played."""
        surface_pass, ctx = self.surface_pass, draw.ctx
        previous = ctx.fbo if ctx.fbo is not None and not gl_state.released(ctx.fbo) \
            else None
        previous_viewport = previous.viewport if previous is not None else None
        was = fbo.viewport
        fbo.use()
        fbo.viewport = (*surface_pass.corner, *surface_pass.size)
        clipping = surface_pass.clip_plane is not None
        was_clipping = gl_state.GL_CLIP_DISTANCE0 in draw.gl_state.enabled
        try:
            _clear(surface_pass, fbo)
            blocks = draw.blocks
            blocks.write("PyshadeLights", self.lights)
            blocks.write("PyshadeFrame", self.frame)
            # Every object's material in one buffer written once, each draw binding its
            # range: writing a buffer that queued draws still read makes llvmpipe flush
            # them first.
            materials = blocks.write("PyshadeMaterial", self.materials)
            if clipping:
                draw.gl_state.switch(gl_state.GL_CLIP_DISTANCE0, True)
            attachments, scene = surface_pass.attachments, surface_pass.scene
            view_projection = self.view_projection
            played: list[ObjectCall] = []
            for call in self.calls if calls is None else calls:
                call.play(draw, view_projection, materials, fbo, attachments, scene)
                if calls is not None:
                    played.append(call)
        finally:
            if clipping:  # even when a draw raised, later passes do not clip
                draw.gl_state.switch(gl_state.GL_CLIP_DISTANCE0, was_clipping)
            fbo.viewport = was
            if previous is not None and previous is not fbo \
                    and not gl_state.released(previous):
                previous.use()
                if previous_viewport is not None:
                    previous.viewport = previous_viewport
        return self.calls if calls is None else tuple(played)


def _same_maps(a: list[ShadowMap], b: list[ShadowMap]) -> bool:
    """The same shadow maps as a pass reads them (the same textures, lookups and biases)."""
    return len(a) == len(b) and all(
        x.texture is y.texture and x.matrix == y.matrix and x.bias == y.bias
        and x.texel == y.texel and x.depth_range == y.depth_range
        for x, y in zip(a, b, strict=True))


def draw_recorded(draw: DrawContext, surface_pass: SurfacePass, fbo: moderngl.Framebuffer,
                  releases: Callable[[], int]) -> RecordedPass | None:
    """Record ``surface_pass`` and play it into ``fbo``: each draw's program, vertex array
    and textures are fetched from their caches just before it is drawn, as the caches'
    limits assume (one draw's worth at a time, pyshade.gpu.registry.Cache.minimum), not
    the whole pass's at once. Returns the recording, or None where a cache released
    something while the pass drew (``releases()``, pyshade.gpu.registry.Registry.releases,
    changed): a draw of a larger scene than the caches hold may have let go of what an
    earlier draw of the same pass holds, so that recording could not be played again."""
    from .objects import record_objects

    before = releases()
    draw.counters.passes_recorded += 1
    scene = surface_pass.scene
    global_ambient = tuple(scene.total_global_ambient())
    view_projection, lights, frame = _camera_blocks(surface_pass, global_ambient, None)
    stride = draw.material_stride
    materials = b"".join(packed_material(obj.material).ljust(stride, b"\0")
                         for obj in scene.objects)
    recorded = RecordedPass(surface_pass, (), view_projection, lights, frame, materials,
                            before, global_ambient)
    calls = recorded.play(draw, fbo, record_objects(draw, surface_pass))
    if releases() != before:
        return None
    return replace(recorded, calls=calls)


def draw_surfaces(draw: DrawContext, surface_pass: SurfacePass) -> None:
    """Record the pass and play it into its framebuffer (see :class:`RecordedPass`)."""
    draw_recorded(draw, surface_pass, surface_pass.fbo, lambda: 0)


def _clear(surface_pass: SurfacePass, fbo: moderngl.Framebuffer) -> None:
    scene = surface_pass.scene
    corner, size = surface_pass.corner, surface_pass.size
    tile = None if corner == (0, 0) else (*corner, *size)  # clear only the tile
    if surface_pass.surface and not _background_clears_planes(surface_pass):
        # Surface planes clear to 0 (object id 0 = background), colour to the background.
        fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0, viewport=tile)
        was = fbo.color_mask
        gl_state.set_color_mask(fbo, [True] + [False] * surface_pass.planes)
        try:
            fbo.clear(*scene.background, viewport=tile)
        finally:
            fbo.color_mask = was
            fbo.use()
    else:
        fbo.clear(*scene.background, depth=1.0, viewport=tile)


def _background_clears_planes(surface_pass: SurfacePass) -> bool:
    """Whether clearing every attachment to the background colour leaves the data planes
    at 0 where they are read: each plane keeps the clear colour's first components (a
    one-component depth plane its red), and the background's are 0 as far as the widest
    plane reads (a black background, for depth, mask and normal)."""
    names = surface_pass.outputs or RAW_SURFACE_PLANES
    read = max(ATTACHMENTS[name][0] for name in names)
    return all(c == 0.0 for c in surface_pass.scene.background[:read])


def _camera_blocks(surface_pass: SurfacePass, global_ambient: tuple[float, ...],
                   lights_before: bytes | None) -> tuple[bytes, bytes, bytes]:
    """What the pass's camera decides: the view-projection uniform and the lights and
    frame blocks' bytes. ``lights_before``: the lights block of the same pass seen by
    another camera, which only an infinite viewer changes (its halfway vectors follow
    the view direction)."""
    camera = surface_pass.scene.camera
    view_projection, view_direction = camera_matrices(camera, surface_pass.size)
    lights = lights_before
    if lights is None or surface_pass.scene.viewer == "infinite":
        lights = _lights_block(surface_pass, view_direction)
    frame = packed_frame(shifted_point(camera.eye, surface_pass.origin), view_direction,
                         global_ambient)
    return view_projection, lights, frame


def _lights_block(surface_pass: SurfacePass, view_direction: tuple[float, ...]) -> bytes:
    """The pass's lights block: positions in its render origin's shifted world; the
    lights' halfway vectors are constant, and packed, only for an infinite viewer (the
    uber program too reads them only then)."""
    scene = surface_pass.scene
    lights = shifted_lights(scene.directed_lights(), surface_pass.origin)
    slots = max(len(lights), 1, UBER_MAX_LIGHTS if surface_pass.uber else 1)
    return packed_lights(lights, slots,
                         view_direction if scene.viewer == "infinite" else None)
