"""A blended object: its triangles sorted far to near for this view, blended over the
target without writing depth (pyshade.plan.draw_order's order and equation)."""

from __future__ import annotations

import moderngl
import numpy as np

from ...gpu import gl_state
from ...plan.draw_order import back_to_front
from ...scene import Scene, SceneObject
from ...scene.meshes import Mesh
from .context import DrawContext


def draw_blended(draw: DrawContext, scene: Scene, obj: SceneObject, mesh: Mesh,
                 program: moderngl.Program, fbo: moderngl.Framebuffer,
                 attachments: int) -> None:
    """Triangles far to near in an index buffer of the frame, C = a C_src + (1 - a) C_dst
    and A = a + (1 - a) A_dst, depth tested but not written; the surface planes keep the
    opaque surface under it."""
    ctx = draw.ctx
    model = obj.model_matrix()
    world = mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
    faces = np.ascontiguousarray(mesh.faces[back_to_front(world, mesh.faces, scene)])
    index_buffer = ctx.buffer(faces.tobytes())
    vao = draw.meshes.vertex_array(draw.meshes.upload(mesh), program, index_buffer)
    try:
        with gl_state.blending(draw.gl_state, gl_state.OVER), \
                gl_state.depth_writes(fbo, False), \
                gl_state.color_writes(fbo, [True] + [False] * (attachments - 1)):
            vao.render(moderngl.TRIANGLES)
    finally:
        vao.release()
        index_buffer.release()
