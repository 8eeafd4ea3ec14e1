"""One object of a surface pass: its program, uniforms, maps and the draw call its kind
needs (culled, plain, wireframe, or blended through pyshade.render.draw.blend), recorded
as an :class:`ObjectCall` first and played after (pyshade.render.draw.recorded)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import moderngl
import numpy as np

from ...gpu import gl_state
from ...gpu.units import (
    BINDINGS,
    ENVIRONMENT_UNIT,
    FIRST_SHADOW_UNIT,
    MAP_UNITS,
    MATERIAL_BYTES,
    MIRROR_UNIT,
    TEXTURE_UNIT,
)
from ...plan import Draw
from ...plan.render_origin import ZERO, Origin, shifted_lookup, shifted_plane
from ...scene import Material, Scene, SceneObject
from ...scene.meshes import Mesh, with_uvs
from ...variant.report import set_switches, uniform_member, write_member
from ...variant.source import ShaderFeatures
from .blend import draw_blended
from .context import DrawContext
from .matrices import matrix_bytes, model_matrices
from .shadow import ShadowMap
from .surfaces import SurfacePass

Texture = moderngl.Texture | moderngl.TextureCube


class UniformWrites:
    """What one draw hands its program, in the order it is set: uniform values (the
    members the compiler kept; it drops those a variant does not read) and textures on
    their units."""

    __slots__ = ("program", "textures", "values")

    def __init__(self, program: moderngl.Program) -> None:
        self.program = program
        self.values: list[tuple[moderngl.Uniform, object]] = []
        self.textures: list[tuple[Texture, int]] = []

    def member(self, name: str) -> moderngl.Uniform | None:
        return uniform_member(self.program, name)

    def set(self, name: str, value: object) -> None:
        """``program[name] = value`` when played (bytes written raw); nothing if the
        program has no such uniform."""
        member = self.member(name)
        if member is not None:
            self.values.append((member, value))

    def texture(self, texture: Texture, unit: int) -> None:
        self.textures.append((texture, unit))


def write_uniforms(values: tuple[tuple[moderngl.Uniform, object], ...]) -> None:
    """Play recorded uniform values (pyshade.variant.report.write_member each)."""
    for member, value in values:
        write_member(member, value)


@dataclass(frozen=True, eq=False, slots=True)
class ObjectCall:
    """One draw of a pass as GL receives it: ``how`` it is drawn ("plain", "culled" with
    ``cull_face``, "wireframe" or "blended"), its program's uniform values and textures,
    its range of the materials buffer and its vertex array (a blended object's, sorted
    per view, is made when played); ``after``: values written once it is drawn. The
    view-projection is the pass's, written into ``view_projection`` when played."""

    program: moderngl.Program
    values: tuple[tuple[moderngl.Uniform, object], ...]
    view_projection: moderngl.Uniform | None
    textures: tuple[tuple[Texture, int], ...]
    material_offset: int
    how: str
    vao: moderngl.VertexArray | None
    cull_face: str = "back"
    after: tuple[tuple[moderngl.Uniform, object], ...] = ()
    obj: SceneObject | None = None
    mesh: Mesh | None = None
    # Whether the draw may be split into parts (DrawChunks): not for a program that
    # writes gl_PrimitiveID, the raw surface planes', which restarts in each call.
    splittable: bool = False

    def play(self, draw: DrawContext, view_projection: bytes, materials: moderngl.Buffer,
             fbo: moderngl.Framebuffer, attachments: int, scene: Scene) -> None:
        if self.view_projection is not None:
            self.view_projection.write(view_projection)
        write_uniforms(self.values)
        materials.bind_to_uniform_block(BINDINGS["PyshadeMaterial"],
                                        offset=self.material_offset, size=MATERIAL_BYTES)
        for texture, unit in self.textures:
            texture.use(location=unit)
        how, vao = self.how, self.vao
        if how == "blended":
            assert self.obj is not None and self.mesh is not None
            # Seen through: every face drawn (none culled), farthest first.
            draw_blended(draw, scene, self.obj, self.mesh, self.program, fbo, attachments)
            return
        assert vao is not None
        if how == "culled":
            # A mirroring transform turns the outside's winding clockwise on screen: cull
            # the counter-clockwise faces then, leaving gl_FrontFacing as GL defines it.
            # (gl_state.face_culling's steps, written out: this runs once per view.)
            state = draw.gl_state
            was_face, was_on = state.cull_face, moderngl.CULL_FACE in state.enabled
            try:
                state.switch(moderngl.CULL_FACE, True)
                state.set_cull_face(self.cull_face)
                draw.chunks.draw(vao, self.splittable)
            finally:
                state.set_cull_face(was_face)
                state.switch(moderngl.CULL_FACE, was_on)
                # Programs are shared (one per variant): whoever draws with this one next
                # without GL culling must not lose faces in its geometry stage.
                write_uniforms(self.after)
        elif how == "wireframe":
            draw_wireframe(draw, vao, fbo, attachments)
        else:
            draw.chunks.draw(vao, self.splittable)


def record_objects(draw: DrawContext, surface_pass: SurfacePass) -> Iterator[ObjectCall]:
    """Every draw of the pass in its order, each made when asked for (so that the pass
    plays it before the next fetches its own from the caches); ``Draw.index`` stays the
    object's place in the scene (its id in the mask) and picks its range of the materials
    buffer."""
    stride = draw.material_stride
    width, height = surface_pass.size
    viewport_half = (width / 2.0, height / 2.0)
    for item in surface_pass.draws:
        program = draw.programs.get(item.program)
        writes = UniformWrites(program)
        if item.uber_program is not None:
            # The uber program switched to the draw's variant.
            set_switches(writes.set, item.features, len(surface_pass.scene.directed_lights()))
        _set_object_uniforms(writes, surface_pass, item)
        _bind_textures(draw, writes, surface_pass, item)
        mesh = with_uvs(item.obj.mesh) if item.features.uv else item.obj.mesh
        how, vao, after, cull_face = "plain", None, [], "back"
        if item.blended:
            how = "blended"
        else:
            vao = draw.meshes.vertex_array(draw.meshes.upload(mesh), program)
            if item.obj.shading == "wireframe":
                how = "wireframe"
            elif item.cull_back_faces:
                how = "culled"
                _, _, winding = model_matrices(item.obj.transform)
                # The flat and uber geometry stages drop what GL will cull before lighting
                # it (u_cull_winding is 0 otherwise: GL's default, and reset after).
                writes.set("u_cull_winding", float(winding))
                writes.set("u_viewport_half", viewport_half)
                cull_face = "back" if winding > 0 else "front"
                reset = writes.member("u_cull_winding")
                if reset is not None:
                    after.append((reset, 0.0))
        raw_planes = item.features.surface_outputs and not item.features.outputs
        yield ObjectCall(
            program, tuple(writes.values), writes.member("u_view_projection"),
            tuple(writes.textures), item.index * stride, how, vao, cull_face, tuple(after),
            item.obj if how == "blended" else None, mesh if how == "blended" else None,
            splittable=not raw_planes)


def _set_object_uniforms(writes: UniformWrites, surface_pass: SurfacePass, draw: Draw
                         ) -> None:
    obj = draw.obj
    model, normal_matrix, winding = model_matrices(obj.transform, obj.mesh.origin,
                                                   surface_pass.origin)
    writes.set("u_winding_sign", winding)
    writes.set("u_edge_color", tuple(obj.wire_color))
    writes.set("u_model", model)
    writes.set("u_normal_matrix", normal_matrix)
    writes.set("u_alpha", float(obj.material.opacity))
    writes.set("u_alpha_cutoff", float(obj.material.alpha_cutoff))
    writes.set("u_object_id", draw.index)
    # Declared only by variants with vertex_colored_specular (and the uber program).
    writes.set("u_vertex_color_specular", tuple(obj.material.vertex_color_specular))
    if surface_pass.clip_plane is not None:
        plane = shifted_plane(surface_pass.clip_plane, surface_pass.origin)
        writes.set("u_clip_plane", tuple(float(c) for c in plane))
    elif surface_pass.uber:
        # The uber program always writes gl_ClipDistance[0], and llvmpipe clips by it even
        # with GL_CLIP_DISTANCE0 off: a zero plane keeps everything.
        writes.set("u_clip_plane", (0.0, 0.0, 0.0, 0.0))


def _bind_textures(draw: DrawContext, writes: UniformWrites, surface_pass: SurfacePass,
                   item: Draw) -> None:
    """The mirror's image, shadow maps, environment, texture and maps the variant reads."""
    features, material = item.features, item.obj.material
    if features.mirror and surface_pass.mirror_image is not None:
        writes.texture(surface_pass.mirror_image, MIRROR_UNIT)
        writes.set("u_mirror_image", MIRROR_UNIT)
        writes.set("u_reflectivity", float(material.reflectivity))
    if features.shadows:
        bind_shadow_maps(writes, surface_pass.shadow_maps, surface_pass.origin)
    if features.reflection:
        environment = surface_pass.scene.environment
        assert environment is not None
        writes.texture(draw.textures.environment(environment), ENVIRONMENT_UNIT)
        writes.set("u_environment", ENVIRONMENT_UNIT)
        writes.set("u_environment_orientation", matrix_bytes(
            np.asarray(environment.orientation, np.float64)))
        writes.set("u_reflectivity", float(material.reflectivity))
    if features.texture:
        texture = material.texture
        assert texture is not None
        writes.texture(draw.textures.image(texture), TEXTURE_UNIT)
        writes.set("u_texture", TEXTURE_UNIT)
        writes.set("u_texture_scale", tuple(texture.scale))
    bind_maps(draw, writes, material, features)


def bind_shadow_maps(writes: UniformWrites, shadow_maps: list[ShadowMap],
                     origin: Origin = ZERO) -> None:
    """The maps on their units and their matrices (from the world shifted by ``origin``,
    the pass's render origin), ranges, biases and texel sizes."""
    member = writes.member("u_shadow_matrix")
    if member is not None:
        # The compiler keeps only the array elements the shader reads (the uber program
        # keeps all four: the rest are padding).
        matrices = b"".join(
            m.matrix if origin == ZERO else matrix_bytes(shifted_lookup(m.lookup, origin))
            for m in shadow_maps).ljust(64 * member.array_length, b"\0")
        writes.values.append((member, matrices[:64 * member.array_length]))
    for k, shadow_map in enumerate(shadow_maps):
        writes.texture(shadow_map.texture, FIRST_SHADOW_UNIT + k)
        writes.set(f"u_shadow_map_{k}", FIRST_SHADOW_UNIT + k)
    member = writes.member("u_shadow_depth_range")
    if member is not None:
        ranges = np.zeros((max(member.array_length, len(shadow_maps)), 2), np.float32)
        ranges[:len(shadow_maps)] = [m.depth_range for m in shadow_maps]
        writes.values.append((member, ranges[:member.array_length].tobytes()))
    for name, values in (("u_shadow_bias", [m.bias for m in shadow_maps]),
                         ("u_shadow_texel", [m.texel for m in shadow_maps])):
        array = writes.member(name)
        if array is not None:  # one member for the whole array
            count = max(array.array_length, 1)
            padded = (values + [0.0] * count)[:count]
            writes.values.append((array, tuple(padded) if count > 1 else padded[0]))


def bind_maps(draw: DrawContext, writes: UniformWrites, material: Material,
              features: ShaderFeatures) -> None:
    """Bind the material's emission, specular and opacity maps the variant samples."""
    for name, used in (("emission", features.emission_texture),
                       ("specular", features.specular_texture),
                       ("opacity", features.opacity_texture)):
        texture = getattr(material, f"{name}_texture")
        if not used or texture is None:
            continue
        writes.texture(draw.textures.image(texture), MAP_UNITS[name])
        writes.set(f"u_{name}_texture", MAP_UNITS[name])
        writes.set(f"u_{name}_texture_scale", tuple(texture.scale))
        writes.set(f"u_{name}_texture_mirrored_repeat", texture.wrap == "mirror")


def draw_wireframe(draw: DrawContext, vao: moderngl.VertexArray, fbo: moderngl.Framebuffer,
                   attachments: int) -> None:
    ctx = draw.ctx
    # Hidden lines: fill the depth buffer first, pushed back by polygon offset so the
    # mesh's own visible edges pass, then draw the edges with depth test <=.
    with gl_state.color_writes(fbo, [False] * attachments), \
            gl_state.polygon_offset(ctx, 1.0, 1.0):
        vao.render(moderngl.TRIANGLES)
    with gl_state.wireframe(ctx), gl_state.depth_test(draw.gl_state, "<="):
        vao.render(moderngl.TRIANGLES)
