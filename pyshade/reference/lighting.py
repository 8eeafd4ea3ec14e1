"""The lighting equation in NumPy, one function per GLSL file in ``shaders/lighting/``
and ``shaders/math/`` (and a few of ``shadow/`` and ``texture/``: the shadowed split, alpha).

Each function has its GLSL twin's name, argument order and comments, so the two read side
by side. Vectors are arrays of shape (..., 3) in float64; scalars per point have shape
(...). Where GLSL tests a ``#define`` the twin takes a keyword argument of the same
meaning. Light and material structs are the dataclasses of :mod:`pyshade.scene`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from ..scene import Light, Material
from ..scene.vectors import FLOAT32_TINY as FLOAT32_TINY
from ..scene.vectors import HALFWAY_EPSILON as HALFWAY_EPSILON
from ..scene.vectors import as_array, dot, length, normalized, unit_sum

Array = npt.NDArray[np.float64]
ArrayLike = npt.ArrayLike

LIGHT_DIRECTIONAL = 0
LIGHT_POINT = 1
LIGHT_SPOT = 2
_LIGHT_TYPES = {"directional": LIGHT_DIRECTIONAL, "point": LIGHT_POINT, "spot": LIGHT_SPOT}


# The vector math the host code shares (pyshade.scene.vectors), under the twin's names.
_vec = as_array
_dot = dot
_length = length


def safe_normalize(a: ArrayLike) -> Array:
    """a / |a| after dividing by the largest component; 0 for a zero vector.

    Components below float32's smallest normal number count as 0, as on the GPU.
    """
    return normalized(a)


def safe_cosine(a: ArrayLike, b: ArrayLike) -> Array:
    """dot(a, b) / (|a| |b|) clamped to [-1, 1], any magnitude; 0 where a vector is zero."""
    return np.clip(_dot(safe_normalize(a), safe_normalize(b)), -1.0, 1.0)


def unit_cosine(a: ArrayLike, b: ArrayLike) -> Array:
    """dot(a, b) clamped to [-1, 1], for unit (or zero) vectors: safe_cosine without the
    normalisations, which illumination and light_contribution have done once."""
    return np.clip(_dot(_vec(a), _vec(b)), -1.0, 1.0)


def safe_pow(c: ArrayLike, f: ArrayLike) -> Array:
    """c^f for c >= 0, f >= 0: 0^f = 0 for f > 0, and x^0 = 1 ("no falloff")."""
    c, f = np.broadcast_arrays(_vec(c), _vec(f))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        powered = np.power(np.where(c > 0.0, c, 1.0), f)
    return np.where(f == 0.0, 1.0, np.where(c <= 0.0, 0.0, powered))


def lambert(s: ArrayLike, m: ArrayLike) -> Array:
    """Lambert's diffuse factor, max(dot(s, m) / (|s| |m|), 0).

    The general form; light_contribution works on vectors normalised once (unit_cosine).
    """
    return np.maximum(safe_cosine(s, m), 0.0)


def reflection_vector(s: ArrayLike, m: ArrayLike) -> Array:
    """The reflection of s about m, r = -s + 2 m' dot(s, m') with m' = m / |m|; 0 for m = 0."""
    s = _vec(s)
    unit_m = safe_normalize(m)
    r = -s + 2.0 * unit_m * _dot(s, unit_m)[..., None]
    return np.where((unit_m == 0.0).all(axis=-1, keepdims=True), 0.0, r)


def phong(s: ArrayLike, m: ArrayLike, v: ArrayLike, f: ArrayLike) -> Array:
    """Phong's specular factor, max(dot(r, v) / (|r| |v|), 0)^f with r = reflection_vector(s, m)."""
    return safe_pow(np.maximum(safe_cosine(reflection_vector(s, m), v), 0.0), f)


def halfway(s: ArrayLike, v: ArrayLike) -> Array:
    """Blinn's halfway vector h = s / |s| + v / |v|; 0 where |h| < HALFWAY_EPSILON.

    s and v within 1e-4 radians of opposite give the zero vector: there the direction of
    h would be float32 rounding noise.
    """
    h = safe_normalize(s) + safe_normalize(v)
    return np.where(_length(h)[..., None] < HALFWAY_EPSILON, 0.0, h)


def blinn(s: ArrayLike, m: ArrayLike, v: ArrayLike, f: ArrayLike) -> Array:
    """Blinn's specular factor, max(dot(h, m) / (|h| |m|), 0)^f with h = halfway(s, v).

    The general form; light_contribution works on vectors normalised once (unit_halfway,
    unit_cosine).
    """
    return safe_pow(np.maximum(safe_cosine(halfway(s, v), m), 0.0), f)


def light_type(light: Light) -> int:
    """The GLSL LIGHT_* constant of a light."""
    return _LIGHT_TYPES[light.type]


def light_vector(light: Light, P: ArrayLike) -> Array:
    """s, from P toward the light: position - P (point, spot), the direction (directional)."""
    P = _vec(P)
    if light_type(light) == LIGHT_DIRECTIONAL:
        return np.broadcast_to(_vec(light.direction), P.shape).copy()
    return _vec(light.position) - P


def light_direction(light: Light, s: ArrayLike) -> Array:
    """s / |s|, the unit vector toward the light: light.direction normalised for a
    directional light (GLSL reads it from the block, normalised once on the host),
    safe_normalize(s) otherwise."""
    s = _vec(s)
    if light_type(light) == LIGHT_DIRECTIONAL:
        return np.broadcast_to(safe_normalize(light.direction), s.shape).copy()
    return safe_normalize(s)


def unit_halfway(light: Light, s_unit: ArrayLike, v_unit: ArrayLike) -> Array:
    """h / |h| for h = s_unit + v_unit (unit vectors); 0 where |h| < HALFWAY_EPSILON.

    GLSL reads a directional light's h under an infinite viewer from the block
    (light.halfway), which :func:`pyshade.gpu.std140.pack_lights` computes with the same
    :func:`pyshade.scene.vectors.unit_sum`.
    """
    return unit_sum(s_unit, v_unit, HALFWAY_EPSILON)


def attenuation(light: Light, d: ArrayLike) -> Array:
    """1 / (kc + kl d + kq d^2), the denominator held at >= 1e-6; 1 for directional."""
    d = _vec(d)
    if light_type(light) == LIGHT_DIRECTIONAL:
        return np.ones_like(d)
    kc, kl, kq = light.attenuation
    return 1.0 / np.maximum(kc + kl * d + kq * d * d, 1e-6)


def spot_factor(light: Light, s: ArrayLike) -> Array:
    """max(dot(-s/|s|, spot_dir), 0)^exponent inside the cone, 0 outside; 1 for non-spots."""
    s = _vec(s)
    if light_type(light) != LIGHT_SPOT:
        return np.ones(s.shape[:-1])
    c = safe_cosine(-s, _vec(light.direction))
    inside = c >= light.spot_cos_cutoff
    return np.where(inside, safe_pow(np.maximum(c, 0.0), light.spot_exponent), 0.0)


def schlick_fresnel(rho_s: ArrayLike, h: ArrayLike, v: ArrayLike) -> Array:
    """Schlick's Fresnel F = rho_s + (1 - rho_s)(1 - cos(h, v))^5, cos clamped at 0."""
    c = np.maximum(safe_cosine(h, v), 0.0)
    k = 1.0 - c
    k2 = k * k
    rho_s = _vec(rho_s)
    return rho_s + (1.0 - rho_s) * (k2 * k2 * k)[..., None]


def light_contribution(
    light: Light,
    P: ArrayLike,
    m: ArrayLike,
    v: ArrayLike,
    facing: ArrayLike,
    material: Material,
    *,
    specular_model: str = "blinn",
    gated_specular: bool = True,
    fresnel: bool = False,
    visibility: ArrayLike = 1.0,
) -> Array:
    """atten * spot * (La rho_a + Ld rho_d lambert + Ls rho_s spec), RGB per point.

    ``specular_model`` is GLSL's PYSHADE_WITH_SPECULAR_PHONG, ``gated_specular=False`` its
    PYSHADE_WITH_UNGATED_SPECULAR, ``fresnel`` its PYSHADE_WITH_FRESNEL (rho_s replaced by
    Schlick's F). Diffuse and specular are 0 where ``facing`` is False. m and v are unit
    length (or zero), as :func:`illumination` passes them; the light's direction is made
    unit once, so lambert and Blinn's factor are unit_cosines.
    """
    m, v = _vec(m), _vec(v)
    facing = np.asarray(facing, dtype=bool)
    s = light_vector(light, P)
    s_unit = light_direction(light, s)
    factor = attenuation(light, _length(s)) * spot_factor(light, s)
    h = unit_halfway(light, s_unit, v)
    diffuse = np.where(facing, np.maximum(unit_cosine(s_unit, m), 0.0), 0.0)  # lambert
    if specular_model == "phong":
        specular = np.where(facing, phong(s_unit, m, v, material.shininess), 0.0)
    else:  # blinn
        specular = np.where(facing, safe_pow(np.maximum(unit_cosine(h, m), 0.0),
                                             material.shininess), 0.0)
    if gated_specular:
        # No highlight from a light behind the surface.
        specular = np.where(diffuse == 0.0, 0.0, specular)
    if fresnel:
        rho_s = schlick_fresnel(material.specular, h, v)
    else:
        rho_s = _vec(material.specular)
    visibility = _vec(visibility)[..., None] if np.ndim(visibility) else _vec(visibility)
    return factor[..., None] * (
        _vec(light.ambient) * _vec(material.rho_a)
        + visibility * (_vec(light.diffuse) * _vec(material.diffuse) * diffuse[..., None]
                        + _vec(light.specular) * rho_s * specular[..., None])
    )


def illumination(
    P: ArrayLike,
    m: ArrayLike,
    v: ArrayLike,
    material: Material,
    global_ambient: ArrayLike,
    lights: Sequence[Light],
    *,
    two_sided: bool = False,
    visibility: Sequence[ArrayLike] | None = None,
    **options: Any,
) -> Array:
    """I = emission + global_ambient rho_a + sum_j light_contribution(light_j, ...), RGB.

    Where dot(v, m) < 0 the face turns away from the eye: diffuse and specular are 0,
    unless ``two_sided`` (GLSL's PYSHADE_WITH_TWO_SIDED) flips m toward the eye. ``options``
    go to :func:`light_contribution`. m and v are normalised once for all lights (GLSL
    skips v's for an infinite viewer, whose direction the host sends unit length; a unit
    vector normalised again is unchanged here).
    """
    P = _vec(P)
    m = safe_normalize(m)
    v = safe_normalize(v)
    facing = _dot(v, m) >= 0.0
    if two_sided:
        m = np.where(facing[..., None], m, -m)
        facing = np.ones_like(facing)
    color = np.broadcast_to(
        _vec(material.emission) + _vec(global_ambient) * _vec(material.rho_a), P.shape
    ).copy()
    for j, light in enumerate(lights):
        seen = 1.0 if visibility is None else visibility[j]
        color += light_contribution(light, P, m, v, facing, material, visibility=seen, **options)
    return color


def view_vector(
    P: ArrayLike, eye: ArrayLike, view_direction: ArrayLike, *, infinite_viewer: bool = False
) -> Array:
    """v, from P toward the eye: eye - P (local viewer), view_direction (infinite viewer)."""
    P = _vec(P)
    if infinite_viewer:
        return np.broadcast_to(_vec(view_direction), P.shape).copy()
    return _vec(eye) - P


def face_normal(p0: ArrayLike, p1: ArrayLike, p2: ArrayLike, winding_sign: float) -> Array:
    """The true face normal cross(p1 - p0, p2 - p0), times winding_sign (-1 if mirrored)."""
    p0 = _vec(p0)
    normal: Array = winding_sign * np.cross(_vec(p1) - p0, _vec(p2) - p0)
    return normal


def to_unorm8(color: ArrayLike, encoding: str = "linear") -> npt.NDArray[np.uint8]:
    """8-bit output: round(clamp(I, 0, 1) * 255); with ``encoding="srgb"``
    round(encode_srgb(clamp(I, 0, 1)) * 255) on R, G, B (pyshade.outputs.encoding; a fourth
    channel, alpha, is never encoded)."""
    if encoding != "linear":
        from ..outputs.encoding import check_encoding, quantize

        return quantize(_vec(color), check_encoding(encoding), 8)  # type: ignore[return-value]
    return np.round(np.clip(_vec(color), 0.0, 1.0) * 255.0).astype(np.uint8)


def shadowed_split(
    P: ArrayLike,
    m: ArrayLike,
    v: ArrayLike,
    material: Material,
    global_ambient: ArrayLike,
    lights: Sequence[Light],
    shadowed: Sequence[int],
    **options: Any,
) -> tuple[Array, list[Array]]:
    """The equation in parts for per-vertex and per-face shading with per-fragment shadows:
    base, all of :func:`illumination` but the diffuse and specular terms of the lights
    ``shadowed`` (indices into ``lights``), and direct[k], those terms of light shadowed[k],
    so that with visibilities s_k, illumination = base + sum_k s_k direct[k]. Each part is
    illumination() with the visibilities 0 or 1. Twin of shadow/shadowed_split.glsl."""
    visibility = [0.0 if j in shadowed else 1.0 for j in range(len(lights))]
    base = illumination(P, m, v, material, global_ambient, lights, visibility=visibility,
                        **options)
    direct = []
    for j in shadowed:
        visibility[j] = 1.0
        direct.append(illumination(P, m, v, material, global_ambient, lights,
                                   visibility=visibility, **options) - base)
        visibility[j] = 0.0
    return base, direct


def shadowed_sum(base: ArrayLike, direct: Sequence[ArrayLike],
                 s: Sequence[ArrayLike]) -> Array:
    """base + sum_k s[k] direct[k]: :func:`shadowed_split`'s parts with each shadow map's
    visibility s[k] (per point). Twin of shadow/shadowed_sum.glsl."""
    color = np.array(base, dtype=np.float64)
    for part, seen in zip(direct, s, strict=True):
        color = color + np.asarray(seen, np.float64)[..., None] * np.asarray(part, np.float64)
    return color


def vertex_colored(material: Material, color: ArrayLike) -> Material:
    """The material at a vertex colour c (RGB): rho_a' = c rho_a, rho_d' = c rho_d, before
    the lighting equation; emission is left alone, and so is rho_s except for the part
    k = ``material.vertex_color_specular`` that the vertex colour multiplies (a glTF
    metal's base x metallic): rho_s' = rho_s + k (c - 1). A texel modulates the result
    the same way afterwards (GL_MODULATE). ``color`` (..., 3) makes the coefficients arrays."""
    from dataclasses import replace

    c = _vec(color)[..., :3]
    colored = replace(material, ambient=np.asarray(material.rho_a) * c,  # type: ignore[arg-type]
                      diffuse=np.asarray(material.diffuse) * c)  # type: ignore[arg-type]
    k = np.asarray(material.vertex_color_specular, np.float64)
    if not k.any():  # the classic rule: rho_s untouched (and not turned into an array)
        return colored
    return replace(colored, specular=np.asarray(material.specular) + k * (c - 1.0))  # type: ignore[arg-type]


def surface_alpha(opacity: ArrayLike, texel_alpha: ArrayLike, opacity_texel: ArrayLike,
                  vertex_alpha: ArrayLike) -> Array:
    """The coverage of a surface point,
    alpha = opacity x texel alpha x opacity texel (its first channel) x vertex alpha,
    each factor 1 where the material or mesh has none."""
    alpha: Array = _vec(opacity) * _vec(texel_alpha) * _vec(opacity_texel) * _vec(vertex_alpha)
    return alpha


ALPHA_OPAQUE, ALPHA_MASK, ALPHA_BLEND = 0, 1, 2


def alpha_test(alpha: ArrayLike, mode: int, cutoff: float) -> npt.NDArray[np.bool_]:
    """Whether fragments are kept under the alpha mode: only "mask" drops them, where
    alpha < cutoff; "opaque" ignores alpha, "blend" weighs by it when blending."""
    a = _vec(alpha)
    kept: npt.NDArray[np.bool_] = np.ones(a.shape, bool) if mode != ALPHA_MASK else a >= cutoff
    return kept


def unlit_color(material: Material) -> Array:
    """A material drawn without lighting (MTL illum 0, glTF KHR_materials_unlit):
    I = rho_d + emission, with rho_d already multiplied by the vertex colour and the
    texel, and emission by the emission texel; no ambient, no lights, no specular."""
    color: Array = _vec(material.diffuse) + _vec(material.emission)
    return color
