"""Lights: directional, point, spot and ambient, their shadow maps, and their rules."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from ...errors import SceneError
from .rules import (
    COLOR,
    MAX_INTENSITY,
    RGB,
    VEC3,
    Boolean,
    Choice,
    OddKernel,
    PowerOfTwo,
    Ranged,
    check_fields,
    join,
    key_of,
    nonzero,
    ruled,
)
from .types import (
    LIGHT_TYPES,
    MAX_POINT_SHADOW_MAP,
    SHADOW_FILTERS,
    LightType,
    Vec3,
)


@dataclass(frozen=True)
class Light:
    """A light with its own RGB ambient (La), diffuse (Ld) and specular (Ls) intensity.

    ``direction`` points toward the light for a directional light and along the cone's
    axis (away from the light) for a spot. Ambient lights add ``La * rho_a`` everywhere.
    """

    type: LightType = ruled("directional", Choice(LIGHT_TYPES))
    ambient: Vec3 = ruled((0.0, 0.0, 0.0), COLOR)
    diffuse: Vec3 = ruled((1.0, 1.0, 1.0), COLOR)
    specular: Vec3 = ruled((1.0, 1.0, 1.0), COLOR)
    position: Vec3 = ruled((0.0, 0.0, 0.0), VEC3)
    direction: Vec3 = ruled((0.0, 0.0, 1.0), VEC3)
    attenuation: Vec3 = ruled((1.0, 0.0, 0.0), RGB)  # kc, kl, kq
    # degrees, half-angle of the cone; a scene file's spot light calls it ``cutoff``
    spot_cutoff: float = ruled(30.0, Ranged(0, 90), key="cutoff")
    spot_exponent: float = ruled(0.0, Ranged(0, MAX_INTENSITY), key="exponent")
    # Shadow maps (Phong shading; a point light's map is six faces of this size): the
    # map's resolution (a power of two), "none" or "pcf" filtering with a pcf x pcf
    # kernel, a constant depth bias and a slope-scaled one (polygon offset factor).
    casts_shadows: bool = ruled(False, Boolean())
    shadow_map_size: int = ruled(1024, PowerOfTwo())
    shadow_filter: Literal["none", "pcf"] = ruled("pcf", Choice(SHADOW_FILTERS))
    shadow_pcf: int = ruled(3, OddKernel())
    shadow_bias: float = ruled(0.0005, Ranged(0, 1))
    shadow_slope_bias: float = ruled(2.0, Ranged(0, 100))

    @property
    def spot_cos_cutoff(self) -> float:
        return math.cos(math.radians(self.spot_cutoff))


ZERO_ATTENUATION = "must not be all zero (kc + kl d + kq d^2 would be 0 everywhere)"


def check_light(light: Light, source: str, prefix: str) -> None:
    """A light's fields, then what its type needs: attenuation that is not all zero (point,
    spot), a direction (directional, spot), a point light's six faces within one texture."""
    check_fields(light, source, prefix)
    if light.type in ("point", "spot") and not any(light.attenuation):
        raise SceneError(source, join(prefix, "attenuation"), ZERO_ATTENUATION)
    if light.type in ("directional", "spot"):
        nonzero(source, join(prefix, "direction"), light.direction)
    if light.type == "point" and light.shadow_map_size > MAX_POINT_SHADOW_MAP:
        raise SceneError(source, join(prefix, key_of(Light, "shadow_map_size")),
                         f"{light.shadow_map_size} is too large for a point light: its six "
                         "faces share one 3 x 2 texture", f"16, 32, ..., {MAX_POINT_SHADOW_MAP}")
