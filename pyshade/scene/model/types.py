"""The scene model's shared names: vector and matrix types, the choices of each enumerated
field, and the limits the rules hold values to."""

from __future__ import annotations

from typing import Literal

import numpy as np
import numpy.typing as npt

from .rules import MAX_COORDINATE, MAX_IMAGE_SIDE, MAX_INTENSITY

Vec3 = tuple[float, float, float]
Matrix = npt.NDArray[np.float64]
LightType = Literal["directional", "point", "spot", "ambient"]
SpecularModel = Literal["phong", "blinn"]
MaterialKind = Literal["plastic", "metal"]
Shading = Literal["wireframe", "flat", "gouraud", "phong"]
Lighting = Literal["pyshade", "gl21"]
Projection = Literal["perspective", "orthographic"]
AlphaMode = Literal["opaque", "mask", "blend"]
TextureFilter = Literal["nearest", "bilinear", "trilinear"]
TextureWrap = Literal["repeat", "clamp", "mirror"]
# How 8- and 16-bit images store linear intensities (pyshade.outputs.encoding).
Encoding = Literal["linear", "srgb"]

LIGHT_TYPES: tuple[str, ...] = ("directional", "point", "spot", "ambient")
SPECULAR_MODELS: tuple[str, ...] = ("phong", "blinn")
MATERIAL_KINDS: tuple[str, ...] = ("plastic", "metal")
SHADING_MODELS: tuple[str, ...] = ("wireframe", "flat", "gouraud", "phong")
VIEWERS: tuple[str, ...] = ("local", "infinite")
LIGHTING_MODES: tuple[str, ...] = ("pyshade", "gl21")
# glShadeModel's two models: GL_SMOOTH (Gouraud) and GL_FLAT (the provoking vertex's colour).
GL21_SHADING: tuple[str, ...] = ("gouraud", "flat")
PROJECTIONS: tuple[str, ...] = ("perspective", "orthographic")
ALPHA_MODES: tuple[str, ...] = ("opaque", "mask", "blend")
TEXTURE_FILTERS: tuple[str, ...] = ("nearest", "bilinear", "trilinear")
TEXTURE_WRAPS: tuple[str, ...] = ("repeat", "clamp", "mirror")
SHADOW_FILTERS: tuple[str, ...] = ("none", "pcf")
ENVIRONMENT_FILTERS: tuple[str, ...] = ("nearest", "bilinear")
ENCODINGS: tuple[str, ...] = ("linear", "srgb")

MAX_SHADOW_LIGHTS = 4  # the Phong program declares this many shadow samplers
MAX_POINT_SHADOW_MAP = 4096  # 3 x 4096 wide: within every GL 4.x driver's texture size

__all__ = [
    "ALPHA_MODES", "ENCODINGS", "ENVIRONMENT_FILTERS", "GL21_SHADING", "LIGHTING_MODES",
    "LIGHT_TYPES",
    "MATERIAL_KINDS", "MAX_COORDINATE", "MAX_IMAGE_SIDE", "MAX_INTENSITY",
    "MAX_POINT_SHADOW_MAP", "MAX_SHADOW_LIGHTS", "PROJECTIONS", "SHADING_MODELS",
    "SHADOW_FILTERS", "SPECULAR_MODELS", "TEXTURE_FILTERS", "TEXTURE_WRAPS", "VIEWERS",
    "AlphaMode", "LightType", "Lighting", "MaterialKind", "Matrix", "Projection", "Shading",
    "SpecularModel", "TextureFilter", "TextureWrap", "Vec3",
]
