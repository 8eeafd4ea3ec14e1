"""What the pass drawers draw with: one object, built by the Renderer and handed to them.

Three.js's WebGL factories get their collaborators in the constructor; pyshade's pass
drawers get a :class:`DrawContext` the same way, so none of them reaches into the
Renderer. It holds the context, the GL state, the caches the passes draw from (programs,
meshes, textures, uniform blocks, shadow maps, the mirror's targets), the driver limits a
draw needs, and the counters a test or a profile reads.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import moderngl

from ...gpu.gl_state import GlState
from ...gpu.meshes import GpuMeshes
from ...gpu.programs import Programs
from ...gpu.targets import MirrorTargets, ShadowMaps
from ...gpu.textures import GpuTextures
from ...gpu.uniforms import UniformBlocks
from ...gpu.units import MATERIAL_BYTES


@dataclass
class DrawCounters:
    """What the passes did so far, for tests and profiles."""

    shadow_passes: int = 0  # shadow maps drawn (one per light per redraw)
    passes_recorded: int = 0  # surface passes recorded (pyshade.render.draw.surfaces)
    passes_replayed: int = 0  # main passes played again from the last view's recording


@dataclass
class DrawChunks:
    """How the passes split their draws: into calls of at most ``triangles`` triangles
    between two flushes (0: one call per object, no flushes), the driver handed what was
    drawn so far (``flush``, glFlush) before more is drawn. llvmpipe bins a draw on the
    calling thread and rasterises only what was flushed on its own threads, so one part
    is rasterised while the next is binned: a large object is drawn in equal parts, and
    the small objects of a large scene are flushed every ``triangles`` or so. The parts
    are the same triangles in the same order, which GL rasterises to the same pixels.
    Programs that write gl_PrimitiveID (the raw surface planes) are never split: it counts
    from 0 in each call."""

    triangles: int = 0
    flush: Callable[[], None] | None = None
    # Indices drawn since the last flush (set to 0 by the frame executor's flush too).
    queued: int = 0

    def draw(self, vao: moderngl.VertexArray, splittable: bool) -> None:
        """``vao``'s triangles: in equal parts, flushed between, where ``splittable`` and
        it is larger than one part; after a flush where what was drawn since the last
        one and this would be more than one part."""
        indices, most = vao.vertices, 3 * self.triangles
        if not splittable or most <= 0 or self.flush is None:
            vao.render(moderngl.TRIANGLES)
            return
        if self.queued and self.queued + indices > most:
            self.flush()
            self.queued = 0
        if indices <= most:
            vao.render(moderngl.TRIANGLES)
            self.queued += indices
            return
        parts = -(-indices // most)
        step = 3 * -(-indices // (3 * parts))
        for first in range(0, indices, step):
            if first:
                self.flush()
            vao.render(moderngl.TRIANGLES, vertices=min(step, indices - first), first=first)
        self.queued = indices - first


class DrawChunkLimit:
    """A renderer's ``draw_chunk``: the most triangles one draw call of a surface pass
    holds, a larger object split into equal parts (0: never split; see
    :class:`DrawChunks`). The default is 4096 on llvmpipe (pyshade.gpu.context.draw_chunk),
    0 elsewhere and on a host's context, whose glFlush pyshade does not hold (there a
    non-zero value draws whole all the same)."""

    def __get__(self, owner: object, kind: type | None = None) -> int:
        if owner is None:
            raise AttributeError("draw_chunk is per renderer")
        chunks: DrawChunks = owner.draw_context.chunks  # type: ignore[attr-defined]
        return chunks.triangles

    def __set__(self, owner: object, triangles: int) -> None:
        if isinstance(triangles, bool) or not isinstance(triangles, int) or triangles < 0:
            raise ValueError(f"draw_chunk must be a whole number of triangles, 0 or more "
                             f"(0: one draw call per object), got {triangles!r}")
        owner.draw_context.chunks.triangles = triangles  # type: ignore[attr-defined]


@dataclass(frozen=True, eq=False)
class DrawContext:
    """The GL context and the resources a frame's passes draw with."""

    ctx: moderngl.Context
    gl_state: GlState
    programs: Programs
    meshes: GpuMeshes
    textures: GpuTextures
    blocks: UniformBlocks
    shadow_maps: ShadowMaps
    mirror_targets: MirrorTargets
    # GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT: where a bound range of a uniform buffer may start.
    block_alignment: int
    counters: DrawCounters = field(default_factory=DrawCounters)
    chunks: DrawChunks = field(default_factory=DrawChunks)

    @property
    def material_stride(self) -> int:
        """One material's range in the materials buffer, rounded up to the driver's
        offset alignment for uniform blocks."""
        return -(-MATERIAL_BYTES // self.block_alignment) * self.block_alignment
