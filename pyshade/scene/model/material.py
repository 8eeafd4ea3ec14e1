"""Materials: the classic model's reflection coefficients, reflections, coverage and maps,
with their rules."""

from __future__ import annotations

from dataclasses import dataclass

from ...errors import SceneError
from .rules import (
    COLOR,
    MAX_INTENSITY,
    Boolean,
    Choice,
    OrNone,
    Ranged,
    check_fields,
    join,
    ruled,
)
from .texture import Texture, check_texture
from .types import (
    ALPHA_MODES,
    MATERIAL_KINDS,
    SPECULAR_MODELS,
    AlphaMode,
    MaterialKind,
    SpecularModel,
    Vec3,
)

UNIT = Ranged(0, 1)
TEXTURE_FIELDS = ("texture", "emission_texture", "specular_texture", "opacity_texture")


@dataclass(frozen=True)
class Material:
    """Reflection coefficients rho_a, rho_d, rho_s (RGB), emission and exponent f.

    ``ambient`` defaults to ``diffuse`` (rho_a = rho_d, the classic model's convention). ``kind``
    "plastic" has a grey rho_s (highlights in the light's colour); "metal" a rho_s
    tinted by the metal (the default for a metal without ``specular`` is rho_d) and,
    with ``fresnel``, a highlight whose colour varies across it (Schlick's Fresnel,
    F = rho_s + (1 - rho_s)(1 - cos(h, v))^5, in place of rho_s).
    """

    diffuse: Vec3 = ruled((0.8, 0.8, 0.8), COLOR)
    ambient: Vec3 | None = ruled(None, OrNone(COLOR))
    specular: Vec3 = ruled((0.5, 0.5, 0.5), COLOR)
    emission: Vec3 = ruled((0.0, 0.0, 0.0), COLOR)
    shininess: float = ruled(32.0, Ranged(0, MAX_INTENSITY))
    specular_model: SpecularModel = ruled("blinn", Choice(SPECULAR_MODELS))
    kind: MaterialKind = ruled("plastic", Choice(MATERIAL_KINDS))
    fresnel: bool = ruled(False, Boolean())
    texture: Texture | None = None
    # Mirror reflection of the scene's environment, mixed in by this weight (or by
    # Schlick's Fresnel with this weight as F0, with reflect_fresnel); Phong shading.
    reflectivity: float = ruled(0.0, UNIT)
    reflect_fresnel: bool = ruled(False, Boolean())
    # A planar mirror instead: the scene reflected in this (flat) object's plane, drawn by
    # a second pass and mixed in by the same weight.
    mirror: bool = ruled(False, Boolean())
    # Coverage: alpha = opacity x texel alpha x vertex alpha. "opaque" ignores alpha (as
    # glTF's OPAQUE does); "mask" discards where alpha < alpha_cutoff; "blend" draws the
    # object after the opaque ones, back to front, as C = a C_src + (1 - a) C_dst.
    opacity: float = ruled(1.0, UNIT)
    alpha_mode: AlphaMode = ruled("opaque", Choice(ALPHA_MODES))
    alpha_cutoff: float = ruled(0.5, UNIT)
    # Colour only, no lighting: rho_d (x texel x vertex colour) + emission (MTL illum 0,
    # glTF KHR_materials_unlit).
    unlit: bool = ruled(False, Boolean())
    # Further maps from mesh files: emission x texel (glTF emissiveTexture), rho_s x texel
    # (MTL map_Ks), opacity x texel's first channel (MTL map_d).
    emission_texture: Texture | None = None
    specular_texture: Texture | None = None
    opacity_texture: Texture | None = None
    # The part k of rho_s that a vertex colour c multiplies, rho_s' = rho_s + k (c - 1)
    # (0 <= k <= rho_s): a glTF metal's base x metallic, since COLOR_0 multiplies the base
    # colour and so reaches rho_s = 0.04 (1 - m) + base m. Zero (rho_s untouched by vertex
    # colours, the classic rule) for every other material.
    vertex_color_specular: Vec3 = ruled((0.0, 0.0, 0.0), COLOR)

    @property
    def rho_a(self) -> Vec3:
        """The ambient coefficient in effect: ``ambient``, else ``diffuse``."""
        return self.diffuse if self.ambient is None else self.ambient


def check_maps(material: Material, source: str, prefix: str) -> None:
    """Each of a material's textures (``prefix.texture``, ``prefix.opacity_texture``, ...)."""
    for name in TEXTURE_FIELDS:
        texture = getattr(material, name)
        if texture is not None:
            if not isinstance(texture, Texture):
                raise SceneError(source, join(prefix, name), f"must be a Texture, got "
                                 f"{type(texture).__name__}")
            check_texture(texture, source, join(prefix, name))


def check_material(material: Material, source: str, prefix: str) -> None:
    """A material's fields and maps, then how they fit together: Fresnel highlights are
    a metal's, a mirror reflects by a weight > 0, rho_s is scaled by one map only, and the
    part of rho_s a vertex colour multiplies is within rho_s."""
    check_fields(material, source, prefix)
    check_maps(material, source, prefix)
    if material.fresnel and material.kind != "metal":
        raise SceneError(source, join(prefix, "fresnel"), "applies to metals only; set kind = "
                         "\"metal\" or remove fresnel")
    if material.mirror and material.reflectivity == 0:
        raise SceneError(source, join(prefix, "mirror"), "a mirror needs reflectivity > 0 (the "
                         "weight of the reflected scene)", "reflectivity in (0, 1]")
    if material.specular_texture is not None and material.texture is not None \
            and material.texture.modulate_specular:
        raise SceneError(source, join(prefix, "specular_texture"), "and "
                         "texture.modulate_specular both scale rho_s; keep one of them")
    if any(k > s for k, s in zip(material.vertex_color_specular, material.specular,
                                 strict=True)):
        raise SceneError(source, join(prefix, "vertex_color_specular"),
                         f"{list(material.vertex_color_specular)} is more than rho_s "
                         f"{list(material.specular)}: it is the part of rho_s that vertex "
                         "colours multiply", "each channel in [0, specular]")
