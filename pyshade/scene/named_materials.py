"""The named table of classic materials, addressable from scene files by name.

Values are the classic OpenGL table (SGI's teapots demo, Kilgard 1994, and McReynolds and
Blythe's "Advanced Graphics Programming Using OpenGL"; reprinted in F. S. Hill's
"Computer Graphics Using OpenGL", table 8.1): rho_a, rho_d, rho_s and the exponent f
(already multiplied by 128). Metals have a tinted rho_s; plastics and rubbers a grey or
nearly grey one; gems are dielectrics and listed as plastic for their highlight model.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from ..errors import UnknownNameError
from . import Material, Vec3

# name: (kind, ambient, diffuse, specular, shininess)
_TABLE: dict[str, tuple[str, Vec3, Vec3, Vec3, float]] = {
    "brass": ("metal", (0.329412, 0.223529, 0.027451), (0.780392, 0.568627, 0.113725),
              (0.992157, 0.941176, 0.807843), 27.8974),
    "bronze": ("metal", (0.2125, 0.1275, 0.054), (0.714, 0.4284, 0.18144),
               (0.393548, 0.271906, 0.166721), 25.6),
    "polished bronze": ("metal", (0.25, 0.148, 0.06475), (0.4, 0.2368, 0.1036),
                        (0.774597, 0.458561, 0.200621), 76.8),
    "chrome": ("metal", (0.25, 0.25, 0.25), (0.4, 0.4, 0.4), (0.774597, 0.774597, 0.774597),
               76.8),
    "copper": ("metal", (0.19125, 0.0735, 0.0225), (0.7038, 0.27048, 0.0828),
               (0.256777, 0.137622, 0.086014), 12.8),
    "polished copper": ("metal", (0.2295, 0.08825, 0.0275), (0.5508, 0.2118, 0.066),
                        (0.580594, 0.223257, 0.0695701), 51.2),
    "gold": ("metal", (0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648),
             (0.628281, 0.555802, 0.366065), 51.2),
    "polished gold": ("metal", (0.24725, 0.2245, 0.0645), (0.34615, 0.3143, 0.0903),
                      (0.797357, 0.723991, 0.208006), 83.2),
    "pewter": ("metal", (0.105882, 0.058824, 0.113725), (0.427451, 0.470588, 0.541176),
               (0.333333, 0.333333, 0.521569), 9.84615),
    "silver": ("metal", (0.19225, 0.19225, 0.19225), (0.50754, 0.50754, 0.50754),
               (0.508273, 0.508273, 0.508273), 51.2),
    "polished silver": ("metal", (0.23125, 0.23125, 0.23125), (0.2775, 0.2775, 0.2775),
                        (0.773911, 0.773911, 0.773911), 89.6),
    "emerald": ("plastic", (0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568),
                (0.633, 0.727811, 0.633), 76.8),
    "jade": ("plastic", (0.135, 0.2225, 0.1575), (0.54, 0.89, 0.63),
             (0.316228, 0.316228, 0.316228), 12.8),
    "obsidian": ("plastic", (0.05375, 0.05, 0.06625), (0.18275, 0.17, 0.22525),
                 (0.332741, 0.328634, 0.346435), 38.4),
    "pearl": ("plastic", (0.25, 0.20725, 0.20725), (1.0, 0.829, 0.829),
              (0.296648, 0.296648, 0.296648), 11.264),
    "ruby": ("plastic", (0.1745, 0.01175, 0.01175), (0.61424, 0.04136, 0.04136),
             (0.727811, 0.626959, 0.626959), 76.8),
    "turquoise": ("plastic", (0.1, 0.18725, 0.1745), (0.396, 0.74151, 0.69102),
                  (0.297254, 0.30829, 0.306678), 12.8),
    "black plastic": ("plastic", (0.0, 0.0, 0.0), (0.01, 0.01, 0.01), (0.5, 0.5, 0.5), 32.0),
    "cyan plastic": ("plastic", (0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392),
                     (0.50196078, 0.50196078, 0.50196078), 32.0),
    "green plastic": ("plastic", (0.0, 0.0, 0.0), (0.1, 0.35, 0.1), (0.45, 0.55, 0.45), 32.0),
    "red plastic": ("plastic", (0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.7, 0.6, 0.6), 32.0),
    "white plastic": ("plastic", (0.0, 0.0, 0.0), (0.55, 0.55, 0.55), (0.7, 0.7, 0.7), 32.0),
    "yellow plastic": ("plastic", (0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.6, 0.6, 0.5), 32.0),
    "black rubber": ("plastic", (0.02, 0.02, 0.02), (0.01, 0.01, 0.01), (0.4, 0.4, 0.4), 10.0),
    "cyan rubber": ("plastic", (0.0, 0.05, 0.05), (0.4, 0.5, 0.5), (0.04, 0.7, 0.7), 10.0),
    "green rubber": ("plastic", (0.0, 0.05, 0.0), (0.4, 0.5, 0.4), (0.04, 0.7, 0.04), 10.0),
    "red rubber": ("plastic", (0.05, 0.0, 0.0), (0.5, 0.4, 0.4), (0.7, 0.04, 0.04), 10.0),
    "white rubber": ("plastic", (0.05, 0.05, 0.05), (0.5, 0.5, 0.5), (0.7, 0.7, 0.7), 10.0),
    "yellow rubber": ("plastic", (0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 10.0),
}

MATERIAL_NAMES: tuple[str, ...] = tuple(sorted(_TABLE))


def named_material(name: str, **overrides: Any) -> Material:
    """The table's material ``name`` (case and ``_``/``-`` insensitive), fields overridden.

    >>> named_material("gold").kind, named_material("gold", shininess=10).shininess
    ('metal', 10)
    """
    key = " ".join(name.lower().replace("_", " ").replace("-", " ").split())
    if key not in _TABLE:
        raise UnknownNameError("material", name, MATERIAL_NAMES)
    kind, ambient, diffuse, specular, shininess = _TABLE[key]
    material = Material(diffuse=diffuse, ambient=ambient, specular=specular,
                        shininess=shininess, kind=kind)  # type: ignore[arg-type]
    return replace(material, **overrides)
