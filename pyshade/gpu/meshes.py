"""Meshes on the GPU: one interleaved vertex buffer and one index buffer per mesh, and a
vertex array per (mesh, program), least recently used meshes evicted past a limit.

Meshes are keyed by their content digest (``Mesh.key``), so a cache entry keeps no
mesh arrays alive and an equal mesh built again finds its buffers.
"""

from __future__ import annotations

from dataclasses import dataclass

import moderngl
import numpy as np

from ..scene.meshes import Mesh
from .registry import Cache, Registry


@dataclass
class GpuMesh:
    """A mesh's buffers and its vertex arrays by program (``Program.glo``)."""

    vbo: moderngl.Buffer
    ibo: moderngl.Buffer
    vertex_arrays: dict[int, moderngl.VertexArray]
    has_uvs: bool = False
    has_colors: bool = False

    def release(self) -> None:
        for vao in self.vertex_arrays.values():
            vao.release()
        self.vbo.release()
        self.ibo.release()

    @property
    def objects(self) -> int:
        return 2 + len(self.vertex_arrays)

    @property
    def nbytes(self) -> int:
        return int(self.vbo.size + self.ibo.size)


class GpuMeshes:
    """The registry's ``meshes`` cache (least recently used evicted past ``limit``)."""

    def __init__(self, ctx: moderngl.Context, caches: Registry, limit: int = 32) -> None:
        self.ctx = ctx
        self.cache: Cache[str, GpuMesh] = caches.add(Cache(
            "meshes", GpuMesh.release, policy="lru", limit=limit,
            objects=lambda gpu: gpu.objects, nbytes=lambda _, gpu: gpu.nbytes,
            memory="buffers"))

    def upload(self, mesh: Mesh) -> GpuMesh:
        """The mesh's buffers, uploaded on first use: positions, normals, then uvs and
        colours where the mesh has them, interleaved as float32."""
        return self.cache.use_or_add(mesh.key, lambda: self._create(mesh))

    def _create(self, mesh: Mesh) -> GpuMesh:
        columns = [mesh.positions, mesh.normals] + ([mesh.uvs] if mesh.uvs is not None else []) \
            + ([mesh.colors] if mesh.colors is not None else [])
        interleaved = np.hstack(columns).astype(np.float32)
        return GpuMesh(self.ctx.buffer(interleaved.tobytes()),
                       self.ctx.buffer(mesh.faces.tobytes()), {}, mesh.uvs is not None,
                       mesh.colors is not None)

    def vertex_array(self, gpu: GpuMesh, program: moderngl.Program,
                     index_buffer: moderngl.Buffer | None = None) -> moderngl.VertexArray:
        """The mesh's vertex array for a program (cached), or with another index buffer (a
        blended object's triangles sorted for this view; the caller releases it)."""
        vao = gpu.vertex_arrays.get(program.glo) if index_buffer is None else None
        if vao is None:
            # Attributes a program's compiler dropped (flat shading's in_normal, an
            # untextured variant's in_uv) are skipped in the interleaved buffer.
            formats, names = ["3f"], ["in_position"]
            attributes = [("in_normal", 3)] + ([("in_uv", 2)] if gpu.has_uvs else []) \
                + ([("in_color", 4)] if gpu.has_colors else [])
            for name, width in attributes:
                if name in program:
                    formats.append(f"{width}f")
                    names.append(name)
                else:
                    formats.append(f"{width}x4")
            vao = self.ctx.vertex_array(program, [(gpu.vbo, " ".join(formats), *names)],
                                        index_buffer=index_buffer or gpu.ibo,
                                        index_element_size=4)
            if index_buffer is None:
                gpu.vertex_arrays[program.glo] = vao
        return vao

    def forget_program(self, program: moderngl.Program) -> None:
        """Release the vertex arrays bound to ``program`` (before it is released)."""
        for gpu in self.cache.values():
            vao = gpu.vertex_arrays.pop(program.glo, None)
            if vao is not None:
                vao.release()
