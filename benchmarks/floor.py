"""The machine's floor for a dataset view: a bare moderngl loop written for the purpose.

What a view costs with no scene model, no checks and no plan: the mesh in one vertex
buffer, one program per shading (the lighting written bare, no guards: one directional
light, ambient + Lambert + Blinn-Phong, per vertex for Gouraud, per fragment for Phong),
the same attachments as pyshade's output plans (RGBA8 colour, R32F metric depth, R32F
object id, RGBA32F normal), one ``u_mvp`` and one eye written per view, and each plane
read back with ``glReadPixels`` into a preallocated array and handed out top row first,
as pyshade hands its planes out, copied into arrays the floor keeps: the planes a view
returns hold until the next view (a bare loop needs no more, and fresh arrays a view cost
this machine's VM a page fault per 4 KiB page, 1.9 ms a view at 512 x 512 for colour +
depth, which is not the draw's or the readback's cost). benchmarks/datasets.py times it
beside pyshade.

    I = rho_a (global_ambient + La) + Ld rho_d max(n.l, 0)
        + Ls rho_s max(n.h, 0)^f [n.l > 0],   h = normalize(l + normalize(eye - P))
"""

from __future__ import annotations

from typing import Any

import moderngl
import numpy as np
import numpy.typing as npt

# The planes pyshade's output plans attach after colour: (GL components, read components).
PLANES = {"depth": (1, 1), "mask": (1, 1), "normal": (4, 3)}

_LIGHTING = """
uniform vec3 u_light_to;      // unit direction toward the light
uniform vec3 u_ambient;       // rho_a (global ambient + La)
uniform vec3 u_diffuse;       // Ld rho_d
uniform vec3 u_specular;      // Ls rho_s
uniform float u_shininess;
uniform vec3 u_eye;
vec3 shade(vec3 p, vec3 n) {
    float lambert = max(dot(n, u_light_to), 0.0);
    vec3 h = normalize(u_light_to + normalize(u_eye - p));
    float spec = lambert > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
    return u_ambient + u_diffuse * lambert + u_specular * spec;
}
"""


def _sources(shading: str, planes: tuple[str, ...]) -> tuple[str, str]:
    per_vertex = shading == "gouraud"
    vertex = ("#version 330 core\nin vec3 in_position;\nin vec3 in_normal;\n"
              "uniform mat4 u_mvp;\nout vec3 v_position;\nout vec3 v_normal;\n"
              "out vec3 v_color;\n" + (_LIGHTING if per_vertex else "") +
              "void main() {\n  v_position = in_position;\n  v_normal = in_normal;\n"
              + ("  v_color = shade(in_position, normalize(in_normal));\n" if per_vertex
                 else "  v_color = vec3(0.0);\n")
              + "  gl_Position = u_mvp * vec4(in_position, 1.0);\n}\n")
    outs = {"depth": "out float o_depth;", "mask": "out float o_mask;",
            "normal": "out vec4 o_normal;"}
    writes = {"depth": "  o_depth = dot(v_position - u_eye_depth, u_forward);\n",
              "mask": "  o_mask = 1.0;\n",
              "normal": "  o_normal = vec4(normalize(v_normal), 0.0);\n"}
    fragment = ("#version 330 core\nin vec3 v_position;\nin vec3 v_normal;\nin vec3 v_color;\n"
                + ("" if per_vertex else _LIGHTING)
                + "uniform vec3 u_eye_depth;\nuniform vec3 u_forward;\n"
                "layout(location = 0) out vec4 o_color;\n"
                + "".join(f"layout(location = {i}) {outs[name]}\n"
                          for i, name in enumerate(planes, start=1))
                + "void main() {\n"
                + ("  o_color = vec4(v_color, 1.0);\n" if per_vertex else
                   "  o_color = vec4(shade(v_position, normalize(v_normal)), 1.0);\n")
                + "".join(writes[name] for name in planes) + "}\n")
    return vertex, fragment


class Floor:
    """One shading and one set of planes, drawn and read back view after view."""

    def __init__(self, ctx: moderngl.Context, positions: npt.NDArray[Any],
                 normals: npt.NDArray[Any], faces: npt.NDArray[Any], size: int,
                 shading: str, planes: tuple[str, ...], material: dict[str, Any],
                 parts: Any = None) -> None:
        """``parts``: a pyshade.render.draw.context.DrawChunks to draw the mesh in parts,
        flushed between (benchmarks/draw_chunks.py); None draws it in one call, as the
        floor of benchmarks/datasets.py does."""
        self.ctx, self.planes, self.parts = ctx, planes, parts
        vertex, fragment = _sources(shading, planes)
        self.program = ctx.program(vertex_shader=vertex, fragment_shader=fragment)
        for name in ("u_light_to", "u_ambient", "u_diffuse", "u_specular", "u_shininess"):
            self.program[name].value = material[name]
        self.vbo = ctx.buffer(np.hstack([positions, normals]).astype(np.float32).tobytes())
        self.ibo = ctx.buffer(np.ascontiguousarray(faces, np.uint32).tobytes())
        self.vao = ctx.vertex_array(self.program, [(self.vbo, "3f 3f", "in_position",
                                                    "in_normal")],
                                    index_buffer=self.ibo, index_element_size=4)
        attachments = [ctx.renderbuffer((size, size), 4, dtype="f1")]
        attachments += [ctx.renderbuffer((size, size), PLANES[name][0], dtype="f4")
                        for name in planes]
        self.fbo = ctx.framebuffer(color_attachments=attachments,
                                   depth_attachment=ctx.depth_renderbuffer((size, size)))
        self.staging = [np.empty((size, size, 4), np.uint8)]
        self.staging += [np.empty((size, size, PLANES[name][1]), np.float32) for name in planes]
        self.handed = [np.empty_like(plane) for plane in self.staging]
        self.uniforms = [self.program[n] for n in ("u_mvp", "u_eye", "u_eye_depth",
                                                   "u_forward") if n in self.program]

    def view(self, mvp: bytes, eye: tuple[float, float, float],
             forward: tuple[float, float, float]) -> list[npt.NDArray[Any]]:
        """Draw one view and read its planes back, top row first (valid until the next)."""
        ctx, fbo = self.ctx, self.fbo
        self.program["u_mvp"].write(mvp)
        for name, value in (("u_eye", eye), ("u_eye_depth", eye), ("u_forward", forward)):
            if name in self.program:
                self.program[name].value = value
        fbo.use()
        fbo.clear(0.0, 0.0, 0.0, 1.0, depth=1.0)
        ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        if self.parts is None:
            self.vao.render(moderngl.TRIANGLES)
        else:
            self.parts.draw(self.vao, True)
        fbo.read_into(self.staging[0], components=4, attachment=0, dtype="f1")
        for k, name in enumerate(self.planes, start=1):
            fbo.read_into(self.staging[k], components=PLANES[name][1], attachment=k,
                          dtype="f4")
        for handed, plane in zip(self.handed, self.staging, strict=True):
            np.copyto(handed, plane[::-1])
        return list(self.handed)
