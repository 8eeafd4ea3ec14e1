"""The frame executor: one way to run a frame plan, for every caller.

``render``, ``render_views`` / ``iter_views`` (one view after another, pipelined, or an
atlas) and the viewer all hand a :class:`~pyshade.plan.FramePlan` and a target to
:meth:`FrameExecutor.execute`: the shadow maps, the mirror's reflection, the main passes
(one per atlas tile), the MSAA resolve. What comes back is a :class:`DrawnFrame`, read
when the caller chooses (pipelined views read view k - 1 after drawing view k): the plan's
planes, colour encoded to sRGB on the GPU where the plan says, cut into its tiles, and
turned into :class:`~pyshade.render.frame.Frame` values.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from ..gpu.plan_target import PlanTarget, finish_planes
from ..gpu.registry import Cache, Registry
from ..plan import FramePlan
from .draw.context import DrawContext
from .draw.mirror import draw_mirror
from .draw.shadow import draw_shadow_maps
from .draw.surfaces import RecordedPass, SurfacePass, draw_recorded
from .frame import Frame, planned_frame, surface_frame
from .srgb_pass import SrgbPass

Planes = dict[str, npt.NDArray[np.generic]]


class FrameExecutor:
    """Runs frame plans with a draw context; the sRGB pass is kept in ``encode_passes``."""

    def __init__(self, draw: DrawContext, encode_passes: Cache[str, SrgbPass],
                 backend: str, caches: Registry,
                 flush: Callable[[], None] | None = None,
                 pack_invert: Callable[[bool], None] | None = None) -> None:
        self.draw = draw
        self.encode_passes = encode_passes
        self.backend = backend  # named in each Frame
        self.caches = caches  # whose releases make a recorded pass stale
        self.gl_flush = flush  # the context's glFlush, where pyshade knows it
        # GL_MESA_pack_invert's switch, where the driver has it: planes read top row first
        # straight into the frames' arrays (PlanTarget.read_inverted).
        self.pack_invert = pack_invert
        # The last single-view main pass as recorded: the next view of the same scene
        # plays it with its own camera's uniforms (RecordedPass.seen_by).
        self.last_pass: RecordedPass | None = None
        # False records every pass anew (the same pixels; for comparisons and tests).
        self.replays = True

    def execute(self, plan: FramePlan, target: PlanTarget) -> DrawnFrame:
        """Draw ``plan``'s passes into ``target`` (made for ``plan.target``) and resolve
        its samples; read it back with the returned handle. Each light's shadow map is
        drawn at most once, and only when its light or casters changed since it was last
        drawn."""
        draw = self.draw
        # Every pass, the shadow pass too, draws from the baseline, not from what a host
        # sharing the context left (face culling, wireframe, an offset).
        draw.gl_state.frame()
        shadow_maps = draw_shadow_maps(draw, plan.shadows)
        mirror_image = None
        if plan.mirror is not None:
            mirror_image = draw_mirror(draw, plan.mirror, plan.shadows, shadow_maps,
                                       plan.main.size)
        releases = self.caches.releases
        for view in plan.views:
            surface_pass = SurfacePass(
                scene=view.scene, draws=view.draws, fbo=target.framebuffer, size=view.size,
                surface=view.surface, outputs=view.outputs, shadow_maps=shadow_maps,
                mirror_image=mirror_image, corner=view.corner)
            last = self.last_pass if self.replays else None
            recorded = None if last is None else last.seen_by(surface_pass, releases())
            if recorded is None:
                recorded = draw_recorded(draw, surface_pass, target.framebuffer, releases)
            else:
                draw.counters.passes_replayed += 1
                recorded.play(draw, target.framebuffer)
            # The next view replays this one (None: it cannot, see draw_recorded).
            self.last_pass = recorded if len(plan.views) == 1 else None
        if plan.readback.resolve:
            target.resolve_samples(draw.ctx)
        # The frame to the rasteriser now, not when it is read: it is drawn while the
        # caller does the rest of its work (llvmpipe rasterises a binned frame only once
        # it is flushed; a render() loop measured 0.93x its time a view at 128 x 128).
        if self.gl_flush is not None:
            self.gl_flush()
            draw.chunks.queued = 0
        return DrawnFrame(self, plan, target)

    def encode_pass(self) -> SrgbPass:
        """The GPU's sRGB pass (pyshade.render.srgb_pass), made on first use."""
        draw = self.draw
        return self.encode_passes.use_or_add(
            "srgb", lambda: SrgbPass(draw.ctx, draw.programs.shader_root, draw.gl_state))


@dataclass(frozen=True, eq=False)
class DrawnFrame:
    """A plan drawn into its target, not read yet."""

    executor: FrameExecutor
    plan: FramePlan
    target: PlanTarget

    def read(self) -> ReadFrame:
        """Read the plan's planes (the wait for the frame to be drawn, then GL's copy):
        top row first straight into the arrays the frame hands out, where the driver can
        (PlanTarget.read_inverted); otherwise into the target's staging arrays, colour
        encoded by the GPU's sRGB pass where the plan says, converted by the ReadFrame."""
        readback, target = self.plan.readback, self.target
        output = readback.output
        srgb = readback.encode_srgb and output.color
        invert = self.executor.pack_invert
        if invert is not None and not srgb and not output.surface \
                and len(readback.tiles) == 1:
            return ReadFrame(self, target.read_inverted(output, invert), final=True)
        staging = target.read_staged(replace(output, color=False) if srgb else output)
        if srgb:
            # The float colour encoded by the GPU pass, as an 8-bit plane (bottom row first).
            framebuffer = target.colour_framebuffer(self.executor.draw.ctx)
            staging = {**staging, "color": self.executor.encode_pass().encode(framebuffer)}
        return ReadFrame(self, staging)

    def planes(self) -> list[Planes]:
        """The plan's planes, top row first, one dict per tile (per view)."""
        return self.read().planes()

    def frames(self) -> list[Frame]:
        """One Frame per view: the read planes with the outputs asked for."""
        return self.read().frames()


@dataclass(frozen=True, eq=False)
class ReadFrame:
    """A drawn frame's planes as read: bottom row first in its target's staging arrays,
    to be converted (:meth:`planes`, :meth:`frames`) before the target is read again,
    which overwrites them (drawing into the target meanwhile does not: a dataset's next
    view is drawn while this one is converted, pyshade.render.views); or, ``final``, read
    top row first into arrays of the frame's own already."""

    drawn: DrawnFrame
    staging: Planes
    # True: ``staging`` holds the one view's planes as handed out already, top row first
    # in arrays of their own (read inverted: PlanTarget.read_inverted).
    final: bool = False

    def planes(self) -> list[Planes]:
        """The plan's planes, top row first, one dict per tile (per view)."""
        if self.final:
            return [self.staging]
        readback, staging = self.drawn.plan.readback, self.staging
        output, arrays = readback.output, self.drawn.target.outputs
        width, height = readback.tile_size
        if len(readback.tiles) == 1:
            return [finish_planes(staging, output, arrays)]
        return [finish_planes({name: plane[y:y + height, x:x + width]
                               for name, plane in staging.items()}, output, arrays)
                for x, y in readback.tiles]

    def frames(self) -> list[Frame]:
        """One Frame per view: the read planes with the outputs asked for."""
        plan, backend = self.drawn.plan, self.drawn.executor.backend
        readback = plan.readback
        make = surface_frame if readback.output.surface else planned_frame
        frames = [make(planes, readback.output, view.scene, backend)
                  for planes, view in zip(self.planes(), plan.views, strict=True)]
        # The same Frame values either way; a dataset's views are mostly linear, the
        # default, and need no copy.
        return [frame if frame.encoding == readback.encoding
                else replace(frame, encoding=readback.encoding) for frame in frames]
