"""The scene model: frozen dataclasses that describe a scene and the rules they obey.

Nothing here reads a file or imports the NumPy twin. Each field declares what it accepts
beside it (:func:`.rules.ruled`); :func:`validate` holds a whole scene to those rules and
to the ones spanning objects and lights, raising :class:`~pyshade.errors.SceneError` with
a scene file's key path, whether the scene was read from a file or built in code.

>>> from pyshade import meshes
>>> from pyshade.scene.model import Light, Scene, SceneObject, validate
>>> spot = Light("spot", position=(0, 2, 0), direction=(0, -1, 0), spot_cutoff=120)
>>> validate(Scene(objects=(SceneObject(meshes.cube()),), lights=(spot,)))
Traceback (most recent call last):
    ...
pyshade.errors.SceneError: <scene>: lights[0].cutoff: 120.0 is out of range (allowed: [0, 90])
"""

from __future__ import annotations

from .camera import Camera, Intrinsics, check_camera
from .gl21 import GL_DEFAULT_MATERIAL, gl21_light
from .light import Light, check_light
from .material import Material, check_material
from .objects import SceneObject, Transform, check_object, mirror_plane
from .rules import MAX_COORDINATE, MAX_IMAGE_SIDE, MAX_INTENSITY
from .scene import LUMINANCE, Scene, grey
from .texture import Environment, Texture, check_environment, check_texture, matrix3
from .types import (
    ALPHA_MODES,
    ENVIRONMENT_FILTERS,
    GL21_SHADING,
    LIGHT_TYPES,
    LIGHTING_MODES,
    MATERIAL_KINDS,
    MAX_POINT_SHADOW_MAP,
    MAX_SHADOW_LIGHTS,
    PROJECTIONS,
    SHADING_MODELS,
    SHADOW_FILTERS,
    SPECULAR_MODELS,
    TEXTURE_FILTERS,
    TEXTURE_WRAPS,
    VIEWERS,
    AlphaMode,
    Lighting,
    LightType,
    MaterialKind,
    Matrix,
    Projection,
    Shading,
    SpecularModel,
    TextureFilter,
    TextureWrap,
    Vec3,
)
from .validate import validate, validate_view

__all__ = [
    "ALPHA_MODES", "ENVIRONMENT_FILTERS", "GL21_SHADING", "GL_DEFAULT_MATERIAL",
    "LIGHTING_MODES", "LIGHT_TYPES", "LUMINANCE", "MATERIAL_KINDS", "MAX_COORDINATE",
    "MAX_IMAGE_SIDE", "MAX_INTENSITY", "MAX_POINT_SHADOW_MAP", "MAX_SHADOW_LIGHTS",
    "PROJECTIONS", "SHADING_MODELS", "SHADOW_FILTERS", "SPECULAR_MODELS", "TEXTURE_FILTERS",
    "TEXTURE_WRAPS", "VIEWERS", "AlphaMode", "Camera", "Environment", "Intrinsics", "Light",
    "LightType", "Lighting", "Material", "MaterialKind", "Matrix", "Projection", "Scene",
    "SceneObject", "Shading", "SpecularModel", "Texture", "TextureFilter", "TextureWrap",
    "Transform", "Vec3", "check_camera", "check_environment", "check_light", "check_material",
    "check_object", "check_texture", "gl21_light", "grey", "matrix3",
    "mirror_plane", "validate", "validate_view",
]
