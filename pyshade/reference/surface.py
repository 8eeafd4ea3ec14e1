"""One object's fragments in the twin, shaded as the GPU shades them: the variant the
frame plan gives it (pyshade.plan.features_for) decides what is textured, mapped,
vertex-coloured, unlit, shadowed, reflected or mirrored; nothing is decided here again.

Vertex colours multiply rho_a and rho_d (per fragment for Phong, per vertex for Gouraud,
the face's mean RGBA for flat shading), texels after them; alpha = opacity x texel alpha x
opacity texel x vertex alpha.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from ..scene import Material, Scene, SceneObject
from ..scene.meshes import with_uvs
from ..variant.source import ShaderFeatures
from . import gl21, outputs
from . import lighting as ref
from . import texture as tex
from .environment import environment_faces, environment_reflection, planar_reflection
from .raster import ClippedTriangles

Array = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True)
class World:
    positions: Array  # (N, 3) world
    normals: Array    # (N, 3) world, unnormalised (normal matrix applied)
    faces: IntArray
    winding_sign: float
    uvs: Array | None = None
    colors: Array | None = None  # (N, 4) RGBA per vertex


def world_of(obj: SceneObject, features: ShaderFeatures) -> World:
    """The object's mesh in world space, as the renderer draws it for ``features``."""
    mesh = with_uvs(obj.mesh) if features.uv else obj.mesh
    model = obj.model_matrix()
    positions = mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
    normal_matrix = np.linalg.inv(model[:3, :3]).T
    normals = mesh.normals.astype(np.float64) @ normal_matrix.T
    uvs = None if mesh.uvs is None else mesh.uvs.astype(np.float64)
    colors = mesh.colors.astype(np.float64) if features.vertex_colors \
        and mesh.colors is not None else None
    return World(positions, normals, mesh.faces.astype(np.int64),
                 float(np.sign(np.linalg.det(model[:3, :3]))), uvs, colors)


def interpolate(values: Array, corners: IntArray, weights: Array) -> Array:
    result: Array = np.einsum("nj,njk->nk", weights, values[corners])
    return result


def _options(features: ShaderFeatures) -> dict[str, object]:
    return {"two_sided": features.two_sided, "specular_model": features.specular_model,
            "gated_specular": features.gated_specular, "fresnel": features.fresnel}


def _view(scene: Scene, features: ShaderFeatures, P: Array) -> Array:
    camera = scene.camera
    return ref.view_vector(P, camera.eye, camera.view_direction(),
                           infinite_viewer=features.infinite_viewer)


def _shade(scene: Scene, features: ShaderFeatures, P: Array, m: Array, material: Material,
           visibility: dict[int, Array] | None = None) -> Array:
    lights = scene.directed_lights()
    seen = None if not visibility else [visibility.get(j, 1.0) for j in range(len(lights))]
    return ref.illumination(P, m, _view(scene, features, P), material, scene.total_global_ambient(),
                            lights, visibility=seen, **_options(features))  # type: ignore[arg-type]


def _shaded_sum(scene: Scene, features: ShaderFeatures, P: Array, m: Array,
                visibility: dict[int, Array], carried: Callable[[Array], Array],
                material: Material) -> Array:
    """Per-vertex or per-face lighting with per-fragment shadows: shadowed_split's parts
    at P, ``carried`` to the fragments like the colour they make, then
    base + sum_k s_k direct[k] with each fragment's visibility."""
    shadowed = [j for j, _, _ in features.shadows]
    base, direct = ref.shadowed_split(P, m, _view(scene, features, P), material,
                                      scene.total_global_ambient(), scene.directed_lights(),
                                      shadowed, **_options(features))
    n = len(carried(base))
    seen = [np.broadcast_to(np.asarray(visibility.get(j, 1.0), np.float64), (n,))
            for j in shadowed]
    return ref.shadowed_sum(carried(base), [carried(part) for part in direct], seen)


@dataclass(frozen=True)
class _Texels:
    """What the maps give each fragment: the texture's RGB (None untextured), the
    emission and specular maps' RGB (None without any map)."""

    rgb: Array | None
    maps: tuple[Array, Array] | None


class Surface:
    """One object's fragments as the GPU shades them: colour and alpha from the fragment's
    rasterised weights (vertex colour, texels and maps, lighting or unlit)."""

    def __init__(self, scene: Scene, obj: SceneObject, features: ShaderFeatures,
                 world: World, clipped: ClippedTriangles, size: tuple[int, int],
                 visibility: dict[int, Array], reflected: Array | None) -> None:
        self.scene, self.obj, self.features = scene, obj, features
        self.world, self.clipped = world, clipped
        self.size, self.visibility = size, visibility
        self.reflected = reflected if features.mirror else None

    def _sampled(self, texture: object, uv: Array, pixels: IntArray) -> Array:
        lod = self._lod(texture, uv, pixels) if getattr(texture, "filter", "") == \
            "trilinear" else None
        return tex.sample_texture(texture, uv, lod)  # type: ignore[arg-type]

    def _lod(self, texture: object, uv: Array, pixels: IntArray) -> Array:
        """Per-fragment level of detail from the image of these fragments' coordinates."""
        width, height = self.size
        uv_image = np.zeros((height * width, 2))
        uv_image[pixels] = uv
        covered = np.zeros(height * width, bool)
        covered[pixels] = True
        lod: Array = tex.level_of_detail(texture, uv_image.reshape(height, width, 2),  # type: ignore[arg-type]
                                         covered.reshape(height, width)).reshape(-1)[pixels]
        return lod

    def shade(self, triangle: IntArray, barycentric: Array, pixels: IntArray,
              front_facing: npt.NDArray[np.bool_], colour: bool = True
              ) -> tuple[Array, Array]:
        """RGB (n, 3) and alpha (n,) of fragments of the rasterised triangles ``triangle``
        with perspective-correct ``barycentric`` weights at GL pixels ``pixels`` (y W + x);
        ``colour=False`` computes the alpha only (for the alpha test)."""
        features, material, world = self.features, self.obj.material, self.world
        source = self.clipped.source[triangle]
        # Weights over the source triangle's vertices: fragment barycentrics through the
        # clipped corners' own weights.
        weights = np.einsum("ni,nij->nj", barycentric, self.clipped.weights[triangle])
        corners = world.faces[source]  # (n, 3) vertex indices
        n = len(source)
        uv = np.zeros((n, 2)) if world.uvs is None else interpolate(world.uvs, corners, weights)
        texel = self._sampled(material.texture, uv, pixels) \
            if features.texture and world.uvs is not None else None
        vertex_color = np.ones((n, 4))
        if world.colors is not None:
            vertex_color = (world.colors[world.faces[source]].mean(axis=1)
                            if features.shading == "flat"
                            else interpolate(world.colors, corners, weights))
        opacity_texel = self._sampled(material.opacity_texture, uv, pixels)[:, 0] \
            if features.opacity_texture else np.ones(n)
        alpha = ref.surface_alpha(material.opacity, 1.0 if texel is None else texel[:, 3],
                                  opacity_texel, vertex_color[:, 3])
        if not colour:
            return np.zeros((n, 3)), alpha
        texels = _Texels(None if texel is None else texel[:, :3], self._maps(uv, pixels, n))
        return self._colour(corners, source, weights, front_facing, pixels, texels,
                            vertex_color), alpha

    def albedo(self, triangle: IntArray, barycentric: Array, pixels: IntArray) -> Array:
        """The ``albedo`` output (n, 3) of the fragments :meth:`shade` would colour:
        surface_albedo(rho_d, vertex colour, texel), the vertex colour and texel as
        :meth:`shade` takes them (compatibility mode has no vertex colours); an unlit
        wireframe's edges their edge colour."""
        features, material, world = self.features, self.obj.material, self.world
        source = self.clipped.source[triangle]
        n = len(source)
        if features.shading == "wireframe" and not features.lit_edges:
            return np.broadcast_to(np.asarray(self.obj.wire_color, float), (n, 3)).copy()
        weights = np.einsum("ni,nij->nj", barycentric, self.clipped.weights[triangle])
        corners = world.faces[source]
        texel = np.ones((n, 3))
        if features.texture and world.uvs is not None:
            uv = interpolate(world.uvs, corners, weights)
            texel = self._sampled(material.texture, uv, pixels)[:, :3]
        vertex_color = np.ones((n, 3))
        if world.colors is not None and not features.gl21:
            vertex_color = (world.colors[world.faces[source]].mean(axis=1)[:, :3]
                            if features.shading == "flat"
                            else interpolate(world.colors, corners, weights)[:, :3])
        return outputs.surface_albedo(material.diffuse, vertex_color, texel)

    def _maps(self, uv: Array, pixels: IntArray, n: int) -> tuple[Array, Array] | None:
        """The emission and specular maps' texels (ones where the variant has none), or
        None when the variant samples no map at all."""
        features, material = self.features, self.obj.material
        if not features.uv:
            return None
        emission = self._sampled(material.emission_texture, uv, pixels)[:, :3] \
            if features.emission_texture else np.ones((n, 3))
        specular = self._sampled(material.specular_texture, uv, pixels)[:, :3] \
            if features.specular_texture else np.ones((n, 3))
        return emission, specular

    def _colour(self, corners: IntArray, source: IntArray, weights: Array,
                front_facing: npt.NDArray[np.bool_], pixels: IntArray, texels: _Texels,
                vertex_color: Array) -> Array:
        features, material, world = self.features, self.obj.material, self.world
        if features.unlit:
            unlit = ref.vertex_colored(material, vertex_color[:, :3])
            diffuse = np.asarray(unlit.diffuse) * (1.0 if texels.rgb is None else texels.rgb)
            emission = np.asarray(material.emission) * (
                texels.maps[0] if texels.maps is not None else np.ones_like(vertex_color[:, :3]))
            return ref.unlit_color(replace(unlit, diffuse=diffuse,  # type: ignore[arg-type]
                                           emission=emission))  # type: ignore[arg-type]
        if features.gl21:
            return self._gl21_colors(corners, weights, front_facing, texels.rgb)
        seen = {j: s_[pixels] for j, s_ in self.visibility.items()}
        rgb = self._fragment_colors(corners, source, weights, texels, seen)
        if self.reflected is not None:
            P = interpolate(world.positions, corners, weights)
            rgb = planar_reflection(rgb, self.reflected[pixels, :3], _view(self.scene, features, P),
                                    interpolate(world.normals, corners, weights),
                                    material.reflectivity, features.reflect_fresnel,
                                    features.two_sided)
        return rgb

    def _fragment_colors(self, corners: IntArray, source: IntArray, weights: Array,
                         texels: _Texels, visibility: dict[int, Array]) -> Array:
        """Colours of the drawn fragments. Vertex colours (``world.colors``) multiply
        rho_a and rho_d first: interpolated per fragment (Phong), per vertex (Gouraud), the
        face's mean (flat). The texture's texel modulates rho_a and rho_d per fragment; the
        emission and specular maps scale emission and rho_s. Gouraud and flat with any map
        carry the two sums of textured.glsl, I = emission E + texel modulated + S
        specular; shadows scale the shadow-casting lights per fragment."""
        features, obj = self.features, self.obj
        shadowed = bool(visibility) and bool(features.shadows)
        seen = visibility if shadowed else None
        if features.shading == "wireframe" and not features.lit_edges:
            return np.broadcast_to(np.asarray(obj.wire_color, float), (len(source), 3))
        if features.shading in ("phong", "wireframe"):
            return self._phong_colors(corners, weights, texels, seen)
        if features.shading == "gouraud":
            return self._per_vertex_colors(corners, weights, texels, seen)
        return self._per_face_colors(source, texels, seen)

    def _phong_colors(self, corners: IntArray, weights: Array, texels: _Texels,
                      visibility: dict[int, Array] | None) -> Array:
        scene, features, world = self.scene, self.features, self.world
        material = self.obj.material
        P = interpolate(world.positions, corners, weights)
        m = interpolate(world.normals, corners, weights)
        if world.colors is not None:
            material = ref.vertex_colored(material, interpolate(world.colors, corners, weights))
        if texels.rgb is not None:
            material = tex.textured_material(material, texels.rgb)
        if texels.maps is not None:
            material = replace(material,
                               emission=np.asarray(material.emission) * texels.maps[0],  # type: ignore[arg-type]
                               specular=np.asarray(material.specular) * texels.maps[1])  # type: ignore[arg-type]
        colour = _shade(scene, features, P, m, material, visibility)
        if features.reflection:
            environment = scene.environment
            assert environment is not None
            colour = environment_reflection(colour, environment_faces(environment),
                                            environment.filter, _view(scene, features, P), m,
                                            self.obj.material.reflectivity,
                                            environment.orientation,
                                            features.reflect_fresnel, features.two_sided)
        return colour

    def _summed(self, lit: Material, texels: _Texels,
                lit_sum: Callable[[Material], Array]) -> Array:
        """Gouraud's and flat shading's colour: the equation's result, or with any map
        emission E + texel modulated + S specular (textured.glsl's two sums)."""
        if texels.rgb is None and texels.maps is None:
            return lit_sum(lit)
        t: Array | float = 1.0 if texels.rgb is None else texels.rgb
        e_t, s_t = texels.maps if texels.maps is not None else (1.0, 1.0)
        emission = np.asarray(self.obj.material.emission) * e_t
        result: Array = (emission + t * lit_sum(tex.modulated_part(lit))
                         + s_t * lit_sum(tex.unmodulated_part(lit)))
        return result

    def _per_vertex_colors(self, corners: IntArray, weights: Array, texels: _Texels,
                           visibility: dict[int, Array] | None) -> Array:
        """Gouraud: the equation per vertex (the vertex's colour multiplying the material
        first), carried to the fragments perspective-correctly."""
        scene, features, world = self.scene, self.features, self.world
        material = self.obj.material
        lit = material if world.colors is None else ref.vertex_colored(material, world.colors)
        P, m = world.positions, world.normals

        def carried(values: Array) -> Array:
            return interpolate(values, corners, weights)

        def lit_sum(part: Material) -> Array:
            if visibility is not None:
                return _shaded_sum(scene, features, P, m, visibility, carried, part)
            return carried(_shade(scene, features, P, m, part))

        return self._summed(lit, texels, lit_sum)

    def _per_face_colors(self, source: IntArray, texels: _Texels,
                         visibility: dict[int, Array] | None) -> Array:
        """Flat: once per face, at its centre, with the true face normal and the face's
        mean vertex colour."""
        scene, features, world = self.scene, self.features, self.world
        p = world.positions[world.faces]
        faces_used, inverse = np.unique(source, return_inverse=True)
        p0, p1, p2 = p[faces_used, 0], p[faces_used, 1], p[faces_used, 2]
        m = ref.face_normal(p0, p1, p2, world.winding_sign)
        centre = (p0 + p1 + p2) / 3.0
        material = self.obj.material
        lit = material if world.colors is None else \
            ref.vertex_colored(material, world.colors[world.faces[faces_used]].mean(axis=1))
        picked = inverse.reshape(-1)

        def carried(values: Array) -> Array:
            result: Array = values[picked]
            return result

        def lit_sum(part: Material) -> Array:
            if visibility is not None:
                return _shaded_sum(scene, features, centre, m, visibility, carried, part)
            return carried(_shade(scene, features, centre, m, part))

        return self._summed(lit, texels, lit_sum)

    def _gl21_colors(self, corners: IntArray, weights: Array,
                     front_facing: npt.NDArray[np.bool_], texel: Array | None) -> Array:
        """GL 2.1 fixed-function Gouraud: per-vertex colours clamped, interpolated
        (GL_FLAT: the provoking vertex's, gl21.gl21_flat_color), the primary one modulated
        by the texel (GL_MODULATE), summed with the secondary, clamped."""
        scene, obj, world, features = self.scene, self.obj, self.world, self.features
        eye = _view(scene, features, world.positions)

        def side(normals: Array) -> Array:
            primary, secondary = gl21.gl21_light_sum(
                world.positions, normals, eye, obj.material, scene.total_global_ambient(),
                scene.directed_lights())
            primary, secondary = gl21.gl21_vertex_color(
                primary, secondary, separate_specular=features.separate_specular)
            if features.shading == "flat":
                modulated = gl21.gl21_flat_color(primary, corners)
                added = gl21.gl21_flat_color(secondary, corners)
            else:
                modulated = interpolate(primary, corners, weights)
                added = interpolate(secondary, corners, weights)
            if texel is not None:
                modulated = modulated * texel
            return modulated + added

        front = side(world.normals)
        back = side(-world.normals) if self.features.two_sided else front
        result: Array = np.clip(np.where(front_facing[:, None], front, back), 0.0, 1.0)
        return result
