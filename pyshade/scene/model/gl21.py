"""OpenGL 2.1's terms for lights and materials: glLight's parameters turned into a
:class:`Light`, glMaterial's defaults, and the limits compatibility mode keeps.

One conversion serves the scene file's ``lighting = "gl21"`` lights and
:func:`pyshade.scene.fixed_function.fixed_function_scene`, so both report a bad parameter alike.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from ...errors import SceneError
from .light import ZERO_ATTENUATION, Light
from .material import Material
from .rules import COLOR, RGB, VEC3, Ranged, Vector, join, nonzero, number

# glMaterial's defaults, used by lighting = "gl21".
GL_DEFAULT_MATERIAL = Material(diffuse=(0.8, 0.8, 0.8), ambient=(0.2, 0.2, 0.2),
                               specular=(0.0, 0.0, 0.0), shininess=0.0)
GL_SHININESS = Ranged(0, 128)
GL_SPOT_EXPONENT = Ranged(0, 128)
GL_CUTOFF = "[0, 90] or 180 (no cone), as glLight(GL_SPOT_CUTOFF)"


def gl_default_colour(index: int) -> tuple[float, float, float]:
    """GL_DIFFUSE's and GL_SPECULAR's default: white for light 0, black for the others."""
    return (1.0, 1.0, 1.0) if index == 0 else (0.0, 0.0, 0.0)


def gl21_light(source: str, prefix: str, index: int, position: Any = (0.0, 0.0, 1.0, 0.0),
               ambient: Any = (0.0, 0.0, 0.0), diffuse: Any = None, specular: Any = None,
               spot_direction: Any = (0.0, 0.0, -1.0), spot_exponent: Any = 0.0,
               spot_cutoff: Any = 180.0, attenuation: Any = (1.0, 0.0, 0.0)) -> Light:
    """A light in glLight terms: GL_POSITION (x, y, z, w; w = 0 a direction toward the
    light), GL_SPOT_CUTOFF 0..90 or 180 (no cone), GL_SPOT_EXPONENT 0..128, attenuation
    (kc, kl, kq); ``None`` colours are GL's defaults (:func:`gl_default_colour`)."""

    def where(name: str) -> str:
        return join(prefix, name)

    x, y, z, w = Vector(4).parse(source, where("position"), position)
    cutoff = number(source, where("spot_cutoff"), spot_cutoff)
    if not (0 <= cutoff <= 90 or cutoff == 180):
        raise SceneError(source, where("spot_cutoff"), f"{cutoff!r} is out of range", GL_CUTOFF)
    white = gl_default_colour(index)
    light = Light(
        type="point",
        ambient=COLOR.parse(source, where("ambient"), ambient),
        diffuse=COLOR.parse(source, where("diffuse"), white if diffuse is None else diffuse),
        specular=COLOR.parse(source, where("specular"),
                             white if specular is None else specular),
        attenuation=RGB.parse(source, where("attenuation"), attenuation),  # type: ignore[arg-type]
        direction=VEC3.parse(source, where("spot_direction"), spot_direction),  # type: ignore[arg-type]
        spot_exponent=GL_SPOT_EXPONENT.parse(source, where("spot_exponent"), spot_exponent),
        spot_cutoff=cutoff,
    )
    if w == 0:
        nonzero(source, where("position"), (x, y, z))
        return replace(light, type="directional", direction=(x, y, z), spot_cutoff=30.0)
    if not any(light.attenuation):
        raise SceneError(source, where("attenuation"), ZERO_ATTENUATION)
    if cutoff != 180:
        nonzero(source, where("spot_direction"), light.direction)
    return replace(light, type="point" if cutoff == 180 else "spot",
                   position=(x / w, y / w, z / w), spot_cutoff=30.0 if cutoff == 180 else cutoff)
