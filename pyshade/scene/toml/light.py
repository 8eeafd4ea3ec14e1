"""[[lights]] tables: pyshade's own (by type), and glLight's terms under lighting = "gl21"."""

from __future__ import annotations

from typing import Any

from ...errors import SceneError
from ..model import LIGHT_TYPES, Light, check_light, gl21_light
from .table import Table, raw

SHADOW_FIELDS = ("casts_shadows", "shadow_map_size", "shadow_filter", "shadow_pcf",
                 "shadow_bias", "shadow_slope_bias")


def _required(table: Table, name: str, problem: str) -> None:
    if not table.has(name):
        raise SceneError(table.source, table.key(name), problem)


def light(source: str, index: int, data: Any) -> Light:
    """A light of one of LIGHT_TYPES, with the keys its type uses."""
    table = Table(source, f"lights[{index}]", data)
    kind: Any = table.take(Light, "type", None)
    if kind is None:
        # Required here though Light() defaults to directional: a light's keys depend on
        # its type, so a table without one is more likely a slip than a directional light.
        raise SceneError(source, table.key("type"), "is missing; a scene file names each "
                         "light's type (Light() in Python defaults to \"directional\")",
                         ", ".join(LIGHT_TYPES))
    fields = ["ambient"]
    if kind != "ambient":
        fields += ["diffuse", "specular"]
    if kind in ("point", "spot"):
        _required(table, "position", f"is required for a {kind} light")
        fields += ["position", "attenuation"]
    if kind in ("directional", "spot"):
        meaning = "toward the light" if kind == "directional" else "the cone's axis"
        _required(table, "direction", f"is required for a {kind} light ({meaning})")
        fields += ["direction"]
    if kind == "spot":
        fields += ["spot_cutoff", "spot_exponent"]
    if kind != "ambient":
        fields += SHADOW_FIELDS
    made = Light(type=kind, **{name: table.take(Light, name) for name in fields})
    table.finish()
    check_light(made, source, table.prefix)
    return made


GL21_KEYS = ("position", "ambient", "diffuse", "specular", "spot_direction", "spot_exponent",
             "spot_cutoff", "attenuation")


def gl21(source: str, index: int, data: Any) -> Light:
    """A light in glLight terms (:func:`pyshade.scene.model.gl21_light`); GL's defaults."""
    table = Table(source, f"lights[{index}]", data)
    given = {name: table.get(name, raw, None) for name in GL21_KEYS}
    table.finish()
    return gl21_light(source, table.prefix, index,
                      **{name: value for name, value in given.items() if value is not None})
