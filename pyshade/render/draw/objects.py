"""One object of a surface pass: its program, uniforms, maps and the draw call its kind
needs (culled, plain, wireframe, or blended through pyshade.render.draw.blend)."""

from __future__ import annotations

import moderngl
import numpy as np

from ...gpu import gl_state
from ...gpu.units import (
    ENVIRONMENT_UNIT,
    FIRST_SHADOW_UNIT,
    MAP_UNITS,
    MIRROR_UNIT,
    TEXTURE_UNIT,
)
from ...plan import Draw
from ...plan.render_origin import ZERO, Origin, shifted_lookup, shifted_plane
from ...scene import Material
from ...scene.meshes import with_uvs
from ...variant.report import set_switches as _set_switches
from ...variant.report import set_uniform as _set
from ...variant.source import ShaderFeatures
from .blend import draw_blended
from .context import DrawContext
from .matrices import matrix_bytes, model_matrices
from .shadow import ShadowMap
from .surfaces import SurfacePass, bind_material


def draw_objects(draw: DrawContext, surface_pass: SurfacePass, view_projection: bytes,
                 materials: moderngl.Buffer) -> None:
    """Every draw of the pass in its order; ``Draw.index`` stays the object's place in
    the scene (its id in the mask) and picks its range of ``materials``."""
    stride = draw.material_stride
    viewport = surface_pass.fbo.viewport
    viewport_half = (viewport[2] / 2.0, viewport[3] / 2.0)
    for item in surface_pass.draws:
        program = _program(draw, surface_pass, item)
        _set_object_uniforms(program, surface_pass, item, view_projection)
        bind_material(materials, stride, item.index)
        _bind_textures(draw, program, surface_pass, item)
        mesh = with_uvs(item.obj.mesh) if item.features.uv else item.obj.mesh
        if item.blended:
            # Seen through: every face drawn (none culled), farthest first.
            draw_blended(draw, surface_pass.scene, item.obj, mesh, program,
                         surface_pass.fbo, surface_pass.attachments)
            continue
        vao = draw.meshes.vertex_array(draw.meshes.upload(mesh), program)
        if item.obj.shading == "wireframe":
            draw_wireframe(draw, vao, surface_pass.fbo, surface_pass.attachments)
        elif item.cull_back_faces:
            _draw_culled(draw, program, vao, item, viewport_half)
        else:
            vao.render(moderngl.TRIANGLES)


def _program(draw: DrawContext, surface_pass: SurfacePass, item: Draw) -> moderngl.Program:
    """The draw's program: its variant's, or the uber program switched to the variant."""
    program = draw.programs.get(item.program)
    if item.uber_program is not None:
        _set_switches(program, item.features, len(surface_pass.scene.directed_lights()))
    return program


def _set_object_uniforms(program: moderngl.Program, surface_pass: SurfacePass, draw: Draw,
                         view_projection: bytes) -> None:
    obj = draw.obj
    model, normal_matrix, winding = model_matrices(obj.transform, obj.mesh.origin,
                                                   surface_pass.origin)
    _set(program, "u_winding_sign", winding)
    _set(program, "u_edge_color", tuple(obj.wire_color))
    _set(program, "u_view_projection", view_projection)
    _set(program, "u_model", model)
    _set(program, "u_normal_matrix", normal_matrix)
    _set(program, "u_alpha", float(obj.material.opacity))
    _set(program, "u_alpha_cutoff", float(obj.material.alpha_cutoff))
    _set(program, "u_object_id", draw.index)
    # Declared only by variants with vertex_colored_specular (and the uber program).
    _set(program, "u_vertex_color_specular", tuple(obj.material.vertex_color_specular))
    if surface_pass.clip_plane is not None:
        plane = shifted_plane(surface_pass.clip_plane, surface_pass.origin)
        _set(program, "u_clip_plane", tuple(float(c) for c in plane))
    elif surface_pass.uber:
        # The uber program always writes gl_ClipDistance[0], and llvmpipe clips by it even
        # with GL_CLIP_DISTANCE0 off: a zero plane keeps everything.
        _set(program, "u_clip_plane", (0.0, 0.0, 0.0, 0.0))


def _bind_textures(draw: DrawContext, program: moderngl.Program, surface_pass: SurfacePass,
                   item: Draw) -> None:
    """The mirror's image, shadow maps, environment, texture and maps the variant reads."""
    features, material = item.features, item.obj.material
    if features.mirror and surface_pass.mirror_image is not None:
        surface_pass.mirror_image.use(location=MIRROR_UNIT)
        _set(program, "u_mirror_image", MIRROR_UNIT)
        _set(program, "u_reflectivity", float(material.reflectivity))
    if features.shadows:
        bind_shadow_maps(program, surface_pass.shadow_maps, surface_pass.origin)
    if features.reflection:
        environment = surface_pass.scene.environment
        assert environment is not None
        draw.textures.environment(environment).use(location=ENVIRONMENT_UNIT)
        _set(program, "u_environment", ENVIRONMENT_UNIT)
        _set(program, "u_environment_orientation", matrix_bytes(
            np.asarray(environment.orientation, np.float64)))
        _set(program, "u_reflectivity", float(material.reflectivity))
    if features.texture:
        texture = material.texture
        assert texture is not None
        draw.textures.image(texture).use(location=TEXTURE_UNIT)
        _set(program, "u_texture", TEXTURE_UNIT)
        _set(program, "u_texture_scale", tuple(texture.scale))
    bind_maps(draw, program, material, features)


def bind_shadow_maps(program: moderngl.Program, shadow_maps: list[ShadowMap],
                     origin: Origin = ZERO) -> None:
    """The maps on their units and their matrices (from the world shifted by ``origin``,
    the pass's render origin), ranges, biases and texel sizes."""
    member = program.get("u_shadow_matrix", None)
    if isinstance(member, moderngl.Uniform):
        # The compiler keeps only the array elements the shader reads (the uber program
        # keeps all four: the rest are padding).
        matrices = b"".join(
            m.matrix if origin == ZERO else matrix_bytes(shifted_lookup(m.lookup, origin))
            for m in shadow_maps).ljust(64 * member.array_length, b"\0")
        member.write(matrices[:64 * member.array_length])
    for k, shadow_map in enumerate(shadow_maps):
        shadow_map.texture.use(location=FIRST_SHADOW_UNIT + k)
        _set(program, f"u_shadow_map_{k}", FIRST_SHADOW_UNIT + k)
    member = program.get("u_shadow_depth_range", None)
    if isinstance(member, moderngl.Uniform):
        ranges = np.zeros((max(member.array_length, len(shadow_maps)), 2), np.float32)
        ranges[:len(shadow_maps)] = [m.depth_range for m in shadow_maps]
        member.write(ranges[:member.array_length].tobytes())
    for name, values in (("u_shadow_bias", [m.bias for m in shadow_maps]),
                         ("u_shadow_texel", [m.texel for m in shadow_maps])):
        array = program.get(name, None)
        if isinstance(array, moderngl.Uniform):  # one member for the whole array
            count = max(array.array_length, 1)
            padded = (values + [0.0] * count)[:count]
            array.value = tuple(padded) if count > 1 else padded[0]


def bind_maps(draw: DrawContext, program: moderngl.Program, material: Material,
              features: ShaderFeatures) -> None:
    """Bind the material's emission, specular and opacity maps the variant samples."""
    for name, used in (("emission", features.emission_texture),
                       ("specular", features.specular_texture),
                       ("opacity", features.opacity_texture)):
        texture = getattr(material, f"{name}_texture")
        if not used or texture is None:
            continue
        draw.textures.image(texture).use(location=MAP_UNITS[name])
        _set(program, f"u_{name}_texture", MAP_UNITS[name])
        _set(program, f"u_{name}_texture_scale", tuple(texture.scale))
        _set(program, f"u_{name}_texture_mirrored_repeat", texture.wrap == "mirror")


def _draw_culled(draw: DrawContext, program: moderngl.Program, vao: moderngl.VertexArray,
                 item: Draw, viewport_half: tuple[float, float]) -> None:
    _, _, winding = model_matrices(item.obj.transform)
    # The flat and uber geometry stages drop what GL will cull before lighting it
    # (u_cull_winding is 0 otherwise: GL's default, and reset below).
    _set(program, "u_cull_winding", float(winding))
    _set(program, "u_viewport_half", viewport_half)
    try:
        # A mirroring transform turns the outside's winding clockwise on screen: cull
        # the counter-clockwise faces then, leaving gl_FrontFacing as GL defines it.
        with gl_state.face_culling(draw.gl_state, "back" if winding > 0 else "front"):
            vao.render(moderngl.TRIANGLES)
    finally:
        # Programs are shared (one per variant): whoever draws with this one next
        # without GL culling must not lose faces in its geometry stage.
        _set(program, "u_cull_winding", 0.0)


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
