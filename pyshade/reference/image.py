"""Whole images from the NumPy twin: the reference rasteriser plus the lighting twin.

``render_reference(scene)`` draws a scene the way the GPU renderer does, in float64:
objects in order, depth test LESS, and per shading model

- ``phong``: the equation per pixel at the perspective-correct interpolated position and
  normal;
- ``gouraud``: the equation per vertex, colours interpolated perspective-correctly;
- ``flat``: the equation once per face at its centre with the true face normal (in
  compatibility mode GL_FLAT instead: the provoking vertex's lit colour);
- ``wireframe``: a depth-only fill pushed back by polygon offset, then the triangles'
  edges as one-pixel lines (depth test <=), in the edge colour or lit per fragment.

Vertex colours multiply rho_a and rho_d (per fragment for Phong, per vertex for Gouraud,
the face's mean RGBA for flat shading), texels after them; alpha = opacity x texel alpha x
opacity texel x vertex alpha. Objects are drawn in pyshade.transparency's order: masked
ones discard fragments below the cut-off before the depth test resolves, blended ones
(triangles sorted far to near) combine every fragment in front of the opaque depth with
C = a C_src + (1 - a) C_dst, A = a + (1 - a) A_dst, without writing depth. With several
blended fragments on one pixel, a trilinear texture's level of detail is taken from the
coordinates of the last one drawn there.

A planar mirror is drawn as the GPU draws it: first the scene reflected in its plane
(``Scene.mirrored``), triangles clipped at the plane as GL clips by gl_ClipDistance, then
the mirror's fragments mix in that image's pixel under them (``planar_reflection``).

It returns the colour and the buffers a comparison needs to find silhouettes and depth
edges (object id, primitive id, window depth), row 0 at the top like the GPU's images.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from ..culling import back_faces_hidden
from ..meshes import with_uvs
from ..scene import Material, Scene, SceneObject
from ..transparency import alpha_mode, back_to_front, draw_order
from . import gl21
from . import lighting as ref
from . import texture as tex
from .environment import environment_faces, environment_reflection, planar_reflection
from .raster import (
    ClippedTriangles,
    Coverage,
    Fragments,
    clip_by_distances,
    clip_near_far,
    nearest,
    rasterize,
    rasterize_fragments,
    then,
    to_window,
)

Array = npt.NDArray[np.float64]
# GL polygon offset (1, 1) on a 24-bit depth buffer: factor * max slope + units * 2^-24.
POLYGON_OFFSET = (1.0, 1.0)
DEPTH_RESOLUTION = 2.0 ** -24


@dataclass(frozen=True)
class ReferenceFrame:
    """The twin's image (H, W, 4) float64 and its per-pixel buffers, row 0 at the top."""

    color: Array
    depth: Array                       # window depth, 1.0 for the background
    object_id: npt.NDArray[np.int32]   # 0 background, i + 1 for scene.objects[i]
    primitive_id: npt.NDArray[np.int32]  # source triangle, -1 for the background
    position: Array                    # (H, W, 3) world position, 0 for the background
    normal: Array                      # (H, W, 3) unit normal as modelled, 0 background
    view_depth: Array                  # distance along the viewing axis, 0 background
    reflection: ReferenceFrame | None = None  # what a planar mirror shows (its pass)


@dataclass(frozen=True)
class _World:
    positions: Array  # (N, 3) world
    normals: Array    # (N, 3) world, unnormalised (normal matrix applied)
    faces: npt.NDArray[np.int64]
    winding_sign: float
    uvs: Array | None = None
    colors: Array | None = None  # (N, 4) RGBA per vertex


def _unlit_edges(obj: SceneObject) -> bool:
    return obj.shading == "wireframe" and not obj.lit_edges


def _textured(obj: SceneObject) -> bool:
    return obj.material.texture is not None and not _unlit_edges(obj)


def _mapped(obj: SceneObject) -> bool:
    """Whether some map samples texture coordinates (the texture or a further map)."""
    m = obj.material
    return not _unlit_edges(obj) and any(
        t is not None for t in (m.texture, m.emission_texture, m.specular_texture,
                                m.opacity_texture))


def _world(obj: SceneObject) -> _World:
    mesh = with_uvs(obj.mesh) if _mapped(obj) else obj.mesh  # as the renderer draws it
    model = obj.transform.matrix()
    positions = mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
    normal_matrix = np.linalg.inv(model[:3, :3]).T
    normals = mesh.normals.astype(np.float64) @ normal_matrix.T
    uvs = None if mesh.uvs is None else mesh.uvs.astype(np.float64)
    colors = None if mesh.colors is None or _unlit_edges(obj) else \
        mesh.colors.astype(np.float64)
    return _World(positions, normals, mesh.faces.astype(np.int64),
                  float(np.sign(np.linalg.det(model[:3, :3]))), uvs, colors)


def _options(scene: Scene, obj: SceneObject) -> dict[str, object]:
    return {"two_sided": scene.two_sided_for(obj), "specular_model": obj.material.specular_model,
            "gated_specular": scene.gated_specular, "fresnel": obj.material.fresnel}


def _shade(scene: Scene, obj: SceneObject, P: Array, m: Array,
           material: Material | None = None,
           visibility: dict[int, Array] | None = None) -> Array:
    camera = scene.camera
    v = ref.view_vector(P, camera.eye, camera.view_direction(),
                        infinite_viewer=scene.viewer == "infinite")
    lights = scene.directed_lights()
    seen = None if not visibility else [visibility.get(j, 1.0) for j in range(len(lights))]
    return ref.illumination(P, m, v, material or obj.material, scene.total_global_ambient(),
                            lights, visibility=seen, **_options(scene, obj))  # type: ignore[arg-type]


def _shaded_sum(scene: Scene, obj: SceneObject, P: Array, m: Array,
                visibility: dict[int, Array], corners: npt.NDArray[np.int64] | None,
                weights: Array | None, faces: npt.NDArray[np.int64] | None,
                material: Material | None = None) -> Array:
    """Per-vertex (``corners``, ``weights``) or per-face (``faces``) lighting with
    per-fragment shadows: shadowed_split's parts at P, carried to the fragments like the
    colour they make, then base + sum_k s_k direct[k] with each fragment's visibility."""
    camera = scene.camera
    v = ref.view_vector(P, camera.eye, camera.view_direction(),
                        infinite_viewer=scene.viewer == "infinite")
    lights = scene.directed_lights()
    shadowed = [j for j, light in enumerate(lights) if light.casts_shadows]
    base, direct = ref.shadowed_split(P, m, v, material or obj.material,
                                      scene.total_global_ambient(), lights, shadowed,
                                      **_options(scene, obj))

    def carried(values: Array) -> Array:
        if faces is not None:
            result: Array = values[faces]
            return result
        assert corners is not None and weights is not None
        return _interpolate(values, corners, weights)

    n = len(carried(base))
    seen = [np.broadcast_to(np.asarray(visibility.get(j, 1.0), np.float64), (n,))
            for j in shadowed]
    return ref.shadowed_sum(carried(base), [carried(part) for part in direct], seen)


def render_reference(scene: Scene, size: tuple[int, int] | None = None,
                     clip_plane: npt.ArrayLike | None = None, *,
                     cull_hidden_back_faces: bool = True,
                     visibility: dict[int, npt.ArrayLike] | None = None,
                     fixed_point: bool = False) -> ReferenceFrame:
    """Render ``scene`` with the reference rasteriser and the lighting twin (float64).

    ``clip_plane`` (4,): keep only where dot(plane, (x, y, z, 1)) >= 0 (a mirror's pass).
    Back faces are culled where the GPU renderer culls them (pyshade.culling), unless
    ``cull_hidden_back_faces`` is False. ``visibility``: per directed-light index, an
    (H, W) image (row 0 at the top) of the share of that light reaching each pixel, such
    as a frame's own shadow-map ``visibility``; the twin has no shadow maps of its own
    (exact shadows are pyshade.reference.shadows')."""
    width, height = size or scene.camera.size
    scene = scene.prepared()
    reflection = None
    if scene.mirror_index() is not None:
        mirrored, plane = scene.mirrored()
        reflection = render_reference(mirrored, (width, height), clip_plane=plane)
        reflected = np.flipud(reflection.color)  # GL rows, as drawn
    camera = scene.camera
    view_projection = camera.projection_matrix((width, height)) @ camera.view_matrix()
    color = np.empty((height, width, 4))
    color[...] = scene.background
    depth = np.ones((height, width))
    object_id = np.zeros((height, width), np.int32)
    primitive_id = np.full((height, width), -1, np.int32)
    position = np.zeros((height, width, 3))
    normal = np.zeros((height, width, 3))

    # GL rows, as drawn
    seen = {j: np.flipud(np.asarray(image, np.float64)) for j, image in (visibility or {}).items()}
    # Opaque and masked objects in scene order, then blended ones far to near.
    for index in draw_order(scene):
        obj = scene.objects[index]
        world = _world(obj)
        mode = alpha_mode(obj)
        if mode == "blend":
            world = replace(world, faces=world.faces[back_to_front(world.positions,
                                                                   world.faces, scene)])
        homogeneous = np.hstack([world.positions, np.ones((len(world.positions), 1))])
        clip = (homogeneous @ view_projection.T)[world.faces]  # (T, 3, 4)
        if clip_plane is None:
            clipped = clip_near_far(clip)
        else:
            cut = clip_by_distances(clip, (homogeneous @ np.asarray(clip_plane, float))[
                world.faces])
            clipped = then(cut, clip_near_far(cut.clip))
        window = to_window(clipped.clip, (width, height))
        if cull_hidden_back_faces and clip_plane is None and mode != "blend" \
                and back_faces_hidden(obj, camera):
            # GL's facing: the sign of the window-space area, flipped by a mirroring model.
            x, y = window[..., 0], window[..., 1]
            area = (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) \
                - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
            front = area * world.winding_sign > 0
            clipped = ClippedTriangles(clipped.clip[front], clipped.source[front],
                                       clipped.weights[front])
            window = window[front]
        surface = _Surface(scene, obj, world, clipped, (width, height),
                           {j: s_.reshape(-1) for j, s_ in seen.items()},
                           reflected.reshape(-1, 4) if reflection is not None
                           and index == scene.mirror_index() else None)
        if mode == "blend":
            _blend(color, surface, rasterize_fragments(window, (width, height),
                                                       depth_buffer=depth), fixed_point)
            continue
        if obj.shading == "wireframe":
            depth = _fill_depth(window, (width, height), depth)
            coverage = _rasterize_edges(window, (width, height), depth)
        elif mode == "mask":
            fragments = rasterize_fragments(window, (width, height), depth_buffer=depth)
            _, alpha = surface.shade(fragments.triangle, fragments.barycentric,
                                     fragments.pixel, fragments.front_facing, colour=False)
            kept = ref.alpha_test(alpha, ref.ALPHA_MASK, obj.material.alpha_cutoff)
            coverage = nearest(Fragments(fragments.pixel[kept], fragments.triangle[kept],
                                         fragments.barycentric[kept], fragments.depth[kept],
                                         fragments.front_facing[kept]),
                               (width, height), depth)
        else:
            coverage = rasterize(window, (width, height), depth_buffer=depth)
        drawn = coverage.triangle >= 0
        if not drawn.any():
            continue
        triangle = coverage.triangle[drawn]
        source = clipped.source[triangle]
        pixels = np.flatnonzero(drawn.reshape(-1))
        color[drawn, :3], _ = surface.shade(triangle, coverage.barycentric[drawn], pixels,
                                            coverage.front_facing[drawn])
        weights = np.einsum("ni,nij->nj", coverage.barycentric[drawn], clipped.weights[triangle])
        corners = world.faces[source]  # (n, 3) vertex indices
        color[drawn, 3] = 1.0
        depth[drawn] = coverage.depth[drawn]
        object_id[drawn] = index + 1
        primitive_id[drawn] = source
        position[drawn] = _interpolate(world.positions, corners, weights)
        if obj.shading == "flat" and scene.lighting != "gl21":  # GL_FLAT: vertex normals
            p = world.positions[world.faces[source]]
            m = ref.face_normal(p[:, 0], p[:, 1], p[:, 2], world.winding_sign)
        else:
            m = _interpolate(world.normals, corners, weights)
        normal[drawn] = ref.safe_normalize(m)
    covered = object_id > 0
    view_depth = np.where(covered, (position - camera.eye) @ camera.forward(), 0.0)

    def top_down(a: npt.NDArray[np.generic]) -> npt.NDArray[np.generic]:
        return np.flipud(a).copy()

    return ReferenceFrame(top_down(color), top_down(depth), top_down(object_id),  # type: ignore[arg-type]
                          top_down(primitive_id), top_down(position),  # type: ignore[arg-type]
                          top_down(normal), top_down(view_depth),  # type: ignore[arg-type]
                          reflection)


class _Surface:
    """One object's fragments as the GPU shades them: colour and alpha from the fragment's
    rasterised weights (vertex colour, texels and maps, lighting or unlit)."""

    def __init__(self, scene: Scene, obj: SceneObject, world: _World,
                 clipped: ClippedTriangles, size: tuple[int, int],
                 visibility: dict[int, Array], reflected: Array | None) -> None:
        self.scene, self.obj, self.world, self.clipped = scene, obj, world, clipped
        self.size, self.visibility, self.reflected = size, visibility, reflected

    def _lod(self, texture: object, uv: Array, pixels: npt.NDArray[np.int64]) -> Array:
        """Per-fragment level of detail from the image of these fragments' coordinates."""
        width, height = self.size
        uv_image = np.zeros((height * width, 2))
        uv_image[pixels] = uv
        covered = np.zeros(height * width, bool)
        covered[pixels] = True
        lod: Array = tex.level_of_detail(texture, uv_image.reshape(height, width, 2),  # type: ignore[arg-type]
                                         covered.reshape(height, width)).reshape(-1)[pixels]
        return lod

    def shade(self, triangle: npt.NDArray[np.int64], barycentric: Array,
              pixels: npt.NDArray[np.int64], front_facing: npt.NDArray[np.bool_],
              colour: bool = True) -> tuple[Array, Array]:
        """RGB (n, 3) and alpha (n,) of fragments of the rasterised triangles ``triangle``
        with perspective-correct ``barycentric`` weights at GL pixels ``pixels`` (y W + x);
        ``colour=False`` computes the alpha only (for the alpha test)."""
        scene, obj, world = self.scene, self.obj, self.world
        material = obj.material
        source = self.clipped.source[triangle]
        # Weights over the source triangle's vertices: fragment barycentrics through the
        # clipped corners' own weights.
        weights = np.einsum("ni,nij->nj", barycentric, self.clipped.weights[triangle])
        corners = world.faces[source]  # (n, 3) vertex indices
        n = len(source)
        uv = np.zeros((n, 2)) if world.uvs is None else _interpolate(world.uvs, corners, weights)

        def sampled(texture: object) -> Array:
            lod = self._lod(texture, uv, pixels) if getattr(texture, "filter", "") == \
                "trilinear" else None
            return tex.sample_texture(texture, uv, lod)  # type: ignore[arg-type]

        texel = sampled(material.texture) if _textured(obj) and world.uvs is not None else None
        vertex_color = np.ones((n, 4))
        if world.colors is not None:
            vertex_color = (world.colors[world.faces[source]].mean(axis=1)
                            if obj.shading == "flat"
                            else _interpolate(world.colors, corners, weights))
        mapped = _mapped(obj)
        opacity_texel = sampled(material.opacity_texture)[:, 0] \
            if mapped and material.opacity_texture is not None else np.ones(n)
        alpha = ref.surface_alpha(material.opacity, 1.0 if texel is None else texel[:, 3],
                                  opacity_texel, vertex_color[:, 3])
        if not colour:
            return np.zeros((n, 3)), alpha
        emission_texel = sampled(material.emission_texture)[:, :3] \
            if mapped and material.emission_texture is not None else np.ones((n, 3))
        specular_texel = sampled(material.specular_texture)[:, :3] \
            if mapped and material.specular_texture is not None else np.ones((n, 3))
        rgb_texel = None if texel is None else texel[:, :3]
        if material.unlit and not _unlit_edges(obj):
            unlit = ref.vertex_colored(material, vertex_color[:, :3])
            diffuse = np.asarray(unlit.diffuse) * (1.0 if rgb_texel is None else rgb_texel)
            emission = np.asarray(material.emission) * emission_texel
            return ref.unlit_color(replace(unlit, diffuse=diffuse,  # type: ignore[arg-type]
                                           emission=emission)), alpha  # type: ignore[arg-type]
        if scene.lighting == "gl21":
            return _gl21_colors(scene, obj, world, corners, weights, front_facing,
                                rgb_texel), alpha
        seen = {j: s_[pixels] for j, s_ in self.visibility.items()}
        maps = (emission_texel, specular_texel) if mapped else None
        rgb = _fragment_colors(scene, obj, world, corners, source, weights, rgb_texel, seen,
                               maps)
        if self.reflected is not None:
            camera = scene.camera
            P = _interpolate(world.positions, corners, weights)
            v = ref.view_vector(P, camera.eye, camera.view_direction(),
                                infinite_viewer=scene.viewer == "infinite")
            rgb = planar_reflection(rgb, self.reflected[pixels, :3], v,
                                    _interpolate(world.normals, corners, weights),
                                    material.reflectivity, material.reflect_fresnel,
                                    scene.two_sided_for(obj))
        return rgb, alpha


def _blend(color: Array, surface: _Surface, fragments: Fragments,
           fixed_point: bool = False) -> None:
    """Blend every fragment into ``color`` (H, W, 4, GL rows) in drawing order:
    C = a C_src + (1 - a) C_dst, A = a + (1 - a) A_dst (``fixed_point``: sources clamped
    to [0, 1], the buffer stored in 8 bits before and after every blend)."""
    if not fragments.pixel.size:
        return
    rgb, alpha = surface.shade(fragments.triangle, fragments.barycentric, fragments.pixel,
                               fragments.front_facing)
    flat = color.reshape(-1, 4)

    def stored(values: Array) -> Array:
        result: Array = np.round(np.clip(values, 0.0, 1.0) * 255.0) / 255.0 \
            if fixed_point else values
        return result

    if fixed_point:
        rgb, alpha = np.clip(rgb, 0.0, 1.0), np.clip(alpha, 0.0, 1.0)
        flat[:] = stored(flat)
    # Fragments are in drawing order; the k-th one at each pixel is blended in round k.
    order = np.argsort(fragments.pixel, kind="stable")
    pixel = fragments.pixel[order]
    starts = np.flatnonzero(np.r_[True, pixel[1:] != pixel[:-1]])
    rank = np.arange(pixel.size) - np.repeat(starts, np.diff(np.r_[starts, pixel.size]))
    for k in range(int(rank.max()) + 1):
        chosen = order[rank == k]
        a = alpha[chosen][:, None]
        where = fragments.pixel[chosen]
        flat[where, :3] = stored(a * rgb[chosen] + (1.0 - a) * flat[where, :3])
        flat[where, 3] = stored(a[:, 0] + (1.0 - a[:, 0]) * flat[where, 3])


def _interpolate(values: Array, corners: npt.NDArray[np.int64], weights: Array) -> Array:
    result: Array = np.einsum("nj,njk->nk", weights, values[corners])
    return result


def _fragment_colors(scene: Scene, obj: SceneObject, world: _World,
                     corners: npt.NDArray[np.int64], source: npt.NDArray[np.int64],
                     weights: Array, texel: Array | None = None,
                     visibility: dict[int, Array] | None = None,
                     maps: tuple[Array, Array] | None = None) -> Array:
    """Colours of the drawn fragments. Vertex colours (``world.colors``) multiply rho_a and
    rho_d first: interpolated per fragment (Phong), per vertex (Gouraud), the face's mean
    (flat). With a texture, ``texel`` (n, 3) modulates rho_a and rho_d per fragment; with
    ``maps`` (emission texel, specular texel), each (n, 3), emission and rho_s are scaled.
    Gouraud and flat with any map carry the two sums of textured.glsl,
    I = emission E + texel modulated + S specular; with ``visibility`` (per light, (n,))
    shadows scale the shadow-casting lights per fragment."""
    material = obj.material
    colors = world.colors
    shadowed = bool(visibility) and obj.shading in ("phong", "gouraud", "flat")
    if obj.shading == "wireframe" and not obj.lit_edges:
        return np.broadcast_to(np.asarray(obj.wire_color, float), (len(source), 3))
    if obj.shading in ("phong", "wireframe"):
        P = _interpolate(world.positions, corners, weights)
        m = _interpolate(world.normals, corners, weights)
        if colors is not None:
            material = ref.vertex_colored(material, _interpolate(colors, corners, weights))
        if texel is not None:
            material = tex.textured_material(material, texel)
        if maps is not None:
            material = replace(material,
                               emission=np.asarray(material.emission) * maps[0],  # type: ignore[arg-type]
                               specular=np.asarray(material.specular) * maps[1])  # type: ignore[arg-type]
        colour = _shade(scene, obj, P, m, material, visibility if shadowed else None)
        if obj.material.reflectivity > 0 and not obj.material.mirror \
                and scene.environment is not None:
            camera = scene.camera
            v = ref.view_vector(P, camera.eye, camera.view_direction(),
                                infinite_viewer=scene.viewer == "infinite")
            colour = environment_reflection(colour, environment_faces(scene.environment),
                                            scene.environment.filter, v, m,
                                            obj.material.reflectivity,
                                            scene.environment.orientation,
                                            obj.material.reflect_fresnel,
                                            scene.two_sided_for(obj))
        return colour
    two_sums = texel is not None or maps is not None
    t: Array | float = 1.0 if texel is None else texel
    e_t, s_t = maps if maps is not None else (1.0, 1.0)
    emission = np.asarray(material.emission) * e_t
    if obj.shading == "gouraud":
        # Per vertex: the vertex's colour multiplies the material before the equation.
        lit = material if colors is None else ref.vertex_colored(material, colors)
        if shadowed:
            assert visibility is not None
            if not two_sums:
                return _shaded_sum(scene, obj, world.positions, world.normals, visibility,
                                   corners, weights, None, lit)
            modulated = _shaded_sum(scene, obj, world.positions, world.normals, visibility,
                                    corners, weights, None, tex.modulated_part(lit))
            specular = _shaded_sum(scene, obj, world.positions, world.normals, visibility,
                                   corners, weights, None, tex.unmodulated_part(lit))
            textured: Array = emission + t * modulated + s_t * specular
            return textured
        if not two_sums:
            vertex_colors = _shade(scene, obj, world.positions, world.normals, lit)
            return _interpolate(vertex_colors, corners, weights)
        modulated = _shade(scene, obj, world.positions, world.normals, tex.modulated_part(lit))
        specular = _shade(scene, obj, world.positions, world.normals, tex.unmodulated_part(lit))
        result: Array = (emission + t * _interpolate(modulated, corners, weights)
                         + s_t * _interpolate(specular, corners, weights))
        return result
    # flat: once per face, at its centre, with the true face normal and the face's mean
    # vertex colour
    p = world.positions[world.faces]
    faces_used, inverse = np.unique(source, return_inverse=True)
    p0, p1, p2 = p[faces_used, 0], p[faces_used, 1], p[faces_used, 2]
    m = ref.face_normal(p0, p1, p2, world.winding_sign)
    centre = (p0 + p1 + p2) / 3.0
    lit = material if colors is None else \
        ref.vertex_colored(material, colors[world.faces[faces_used]].mean(axis=1))
    picked = inverse.reshape(-1)
    if shadowed:
        assert visibility is not None
        if not two_sums:
            return _shaded_sum(scene, obj, centre, m, visibility, None, None, picked, lit)
        modulated = _shaded_sum(scene, obj, centre, m, visibility, None, None, picked,
                                tex.modulated_part(lit))
        specular = _shaded_sum(scene, obj, centre, m, visibility, None, None, picked,
                               tex.unmodulated_part(lit))
        faced: Array = emission + t * modulated + s_t * specular
        return faced
    if not two_sums:
        face_colors: Array = _shade(scene, obj, centre, m, lit)[picked]
        return face_colors
    modulated = _shade(scene, obj, centre, m, tex.modulated_part(lit))[picked]
    specular = _shade(scene, obj, centre, m, tex.unmodulated_part(lit))[picked]
    flat: Array = emission + t * modulated + s_t * specular
    return flat


def _gl21_colors(scene: Scene, obj: SceneObject, world: _World,
                 corners: npt.NDArray[np.int64], weights: Array,
                 front_facing: npt.NDArray[np.bool_], texel: Array | None = None) -> Array:
    """GL 2.1 fixed-function Gouraud: per-vertex colours clamped, interpolated (GL_FLAT:
    the provoking vertex's, gl21.gl21_flat_color), the primary one modulated by the texel
    (GL_MODULATE), summed with the secondary, clamped."""
    camera = scene.camera
    eye = ref.view_vector(world.positions, camera.eye, camera.view_direction(),
                          infinite_viewer=scene.viewer == "infinite")

    def side(normals: Array) -> Array:
        primary, secondary = gl21.gl21_light_sum(
            world.positions, normals, eye, obj.material, scene.total_global_ambient(),
            scene.directed_lights())
        primary, secondary = gl21.gl21_vertex_color(
            primary, secondary, separate_specular=scene.separate_specular)
        if obj.shading == "flat":
            modulated = gl21.gl21_flat_color(primary, corners)
            added = gl21.gl21_flat_color(secondary, corners)
        else:
            modulated = _interpolate(primary, corners, weights)
            added = _interpolate(secondary, corners, weights)
        if texel is not None:
            modulated = modulated * texel
        return modulated + added

    front = side(world.normals)
    back = side(-world.normals) if scene.two_sided_for(obj) else front
    result: Array = np.clip(np.where(front_facing[:, None], front, back), 0.0, 1.0)
    return result


def _depth_slopes(window: Array) -> Array:
    """max(|dz/dx|, |dz/dy|) per window-space triangle (GL's polygon-offset slope)."""
    x, y, z = window[..., 0], window[..., 1], window[..., 2]
    e1x, e1y, e1z = x[:, 1] - x[:, 0], y[:, 1] - y[:, 0], z[:, 1] - z[:, 0]
    e2x, e2y, e2z = x[:, 2] - x[:, 0], y[:, 2] - y[:, 0], z[:, 2] - z[:, 0]
    area = e1x * e2y - e2x * e1y
    with np.errstate(divide="ignore", invalid="ignore"):
        dzdx = (e1z * e2y - e2z * e1y) / area
        dzdy = (e2z * e1x - e1z * e2x) / area
    slopes: Array = np.nan_to_num(np.maximum(np.abs(dzdx), np.abs(dzdy)), posinf=0.0)
    return slopes


def _fill_depth(window: Array, size: tuple[int, int], depth: Array) -> Array:
    factor, units = POLYGON_OFFSET
    offset = factor * _depth_slopes(window) + units * DEPTH_RESOLUTION
    fill = rasterize(window, size, depth_offset=offset, depth_buffer=depth)
    updated = depth.copy()
    drawn = fill.triangle >= 0
    updated[drawn] = np.clip(fill.depth[drawn], 0.0, 1.0)
    return updated


def _rasterize_edges(window: Array, size: tuple[int, int], depth: Array) -> Coverage:
    """One-pixel lines along every triangle edge, depth test <= against ``depth``.

    For an x-major edge, each pixel column whose centre lies in [x_start, x_end) gets
    the pixel the line crosses at that centre (y-major likewise): the usual digital
    differential analyser, close to GL's diamond-exit rule but not identical to it; a
    comparison of wireframes therefore allows lines to sit one pixel off.
    """
    width, height = size
    best_depth = np.full(height * width, np.inf)
    best_triangle = np.full(height * width, -1, np.int64)
    best_bary = np.zeros((height * width, 3))
    for a, b in ((0, 1), (1, 2), (2, 0)):
        start, end = window[:, a], window[:, b]
        dx = end[:, 0] - start[:, 0]
        dy = end[:, 1] - start[:, 1]
        x_major = np.abs(dx) >= np.abs(dy)
        length = np.where(x_major, np.abs(dx), np.abs(dy))
        major_start = np.where(x_major, start[:, 0], start[:, 1])
        major_end = np.where(x_major, end[:, 0], end[:, 1])
        low = np.ceil(np.minimum(major_start, major_end) - 0.5).astype(np.int64)
        high = np.ceil(np.maximum(major_start, major_end) - 0.5).astype(np.int64)
        counts = np.maximum(high - low, 0)
        triangle = np.repeat(np.arange(len(window)), counts)
        offsets = np.repeat(np.cumsum(counts) - counts, counts)
        centre = low[triangle] + (np.arange(triangle.size) - offsets) + 0.5
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (centre - major_start[triangle]) / (major_end - major_start)[triangle]
        t = np.clip(np.nan_to_num(t), 0.0, 1.0)
        s, e = start[triangle], end[triangle]
        minor = np.where(x_major[triangle], s[:, 1] + t * (e[:, 1] - s[:, 1]),
                         s[:, 0] + t * (e[:, 0] - s[:, 0]))
        px = np.where(x_major[triangle], np.floor(centre), np.floor(minor)).astype(np.int64)
        py = np.where(x_major[triangle], np.floor(minor), np.floor(centre)).astype(np.int64)
        keep = (px >= 0) & (px < width) & (py >= 0) & (py < height) & (length[triangle] > 0)
        px, py, t, triangle = px[keep], py[keep], t[keep], triangle[keep]
        s, e = start[triangle], end[triangle]
        z = s[:, 2] + t * (e[:, 2] - s[:, 2])
        # Perspective-correct position along the edge: weights over corners a and b.
        inv_w = np.stack([(1 - t) * s[:, 3], t * e[:, 3]], axis=1)
        inv_w /= inv_w.sum(axis=1, keepdims=True)
        pixel = py * width + px
        visible = z <= depth.reshape(-1)[pixel]
        order = np.lexsort((triangle[visible], z[visible], pixel[visible]))
        pixel_v = pixel[visible][order]
        first = np.ones(pixel_v.size, bool)
        first[1:] = pixel_v[1:] != pixel_v[:-1]
        chosen = np.flatnonzero(visible)[order][first]
        pixel_c = pixel[chosen]
        better = z[chosen] < best_depth[pixel_c]
        chosen, pixel_c = chosen[better], pixel_c[better]
        best_depth[pixel_c] = z[chosen]
        best_triangle[pixel_c] = triangle[chosen]
        weights = np.zeros((chosen.size, 3))
        weights[:, a] = inv_w[chosen, 0]
        weights[:, b] = inv_w[chosen, 1]
        best_bary[pixel_c] = weights
    drawn = best_triangle >= 0
    best_depth[~drawn] = 1.0
    return Coverage(best_triangle.reshape(height, width), best_bary.reshape(height, width, 3),
                    best_depth.reshape(height, width), np.ones((height, width), bool))
