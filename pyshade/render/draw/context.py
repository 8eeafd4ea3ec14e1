"""What the pass drawers draw with: one object, built by the Renderer and handed to them.

Three.js's WebGL factories get their collaborators in the constructor; pyshade's pass
drawers get a :class:`DrawContext` the same way, so none of them reaches into the
Renderer. It holds the context, the GL state, the caches the passes draw from (programs,
meshes, textures, uniform blocks, shadow maps, the mirror's targets), the driver limits a
draw needs, and the counters a test or a profile reads.
"""

from __future__ import annotations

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

    @property
    def material_stride(self) -> int:
        """One material's range in the materials buffer, rounded up to the driver's
        offset alignment for uniform blocks."""
        return -(-MATERIAL_BYTES // self.block_alignment) * self.block_alignment
