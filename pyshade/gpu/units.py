"""Where each program reads its inputs: texture units and uniform-block bindings.

Texture units: the material's image, then one per shadow-casting light (a scene has at
most MAX_SHADOW_LIGHTS), then the environment cube map, the planar mirror's reflection
and the material's further maps (emission, specular, opacity). Every sampler of the uber
program is live at once, so no two samplers share a unit.
"""

from __future__ import annotations

from ..scene import MAX_SHADOW_LIGHTS
from .std140 import BINDINGS, MATERIAL_DTYPE

TEXTURE_UNIT = 0
FIRST_SHADOW_UNIT = 1
ENVIRONMENT_UNIT = FIRST_SHADOW_UNIT + MAX_SHADOW_LIGHTS
MIRROR_UNIT = ENVIRONMENT_UNIT + 1  # the planar mirror's reflection pass
# The material's further maps (emission, specular, opacity), after the mirror's unit.
MAP_UNITS = {"emission": MIRROR_UNIT + 1, "specular": MIRROR_UNIT + 2,
             "opacity": MIRROR_UNIT + 3}
MATERIAL_BYTES = MATERIAL_DTYPE.itemsize  # PyshadeMaterial's std140 size


def sampler_units() -> dict[str, int]:
    """Every sampler uniform of the uber program and its texture unit."""
    units = {"u_texture": TEXTURE_UNIT, "u_environment": ENVIRONMENT_UNIT,
             "u_mirror_image": MIRROR_UNIT}
    units.update({f"u_{name}_texture": unit for name, unit in MAP_UNITS.items()})
    units.update({f"u_shadow_map_{k}": FIRST_SHADOW_UNIT + k for k in range(MAX_SHADOW_LIGHTS)})
    return units


__all__ = ["BINDINGS", "ENVIRONMENT_UNIT", "FIRST_SHADOW_UNIT", "MAP_UNITS", "MATERIAL_BYTES",
           "MIRROR_UNIT", "TEXTURE_UNIT", "sampler_units"]
