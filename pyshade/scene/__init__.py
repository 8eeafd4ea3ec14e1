"""The scene step: Camera, Light, Material, SceneObject and Scene, and the TOML scene
loader, in one import.

The model lives in :mod:`pyshade.scene.model` (frozen dataclasses, each field's rule beside
it, :func:`~pyshade.scene.model.validate` for the whole scene); scene files are read by
:mod:`pyshade.scene.toml`, mesh files by :mod:`pyshade.scene.assets`, trimesh objects by
:mod:`pyshade.scene.from_trimesh`; texels are decoded by :mod:`pyshade.scene.texels`. Every
bad field raises :class:`~pyshade.errors.SceneError` naming the source, the key and the
allowed values, whether the scene came from a file or was built in code.
"""

from __future__ import annotations

from ..errors import MeshError, SceneError
from .files import load_scene
from .meshes import Mesh
from .model import (
    ALPHA_MODES,
    GL21_SHADING,
    GL_DEFAULT_MATERIAL,
    LIGHT_TYPES,
    LIGHTING_MODES,
    LUMINANCE,
    MATERIAL_KINDS,
    MAX_COORDINATE,
    MAX_IMAGE_SIDE,
    MAX_INTENSITY,
    MAX_POINT_SHADOW_MAP,
    MAX_SHADOW_LIGHTS,
    PROJECTIONS,
    SHADING_MODELS,
    SPECULAR_MODELS,
    TEXTURE_FILTERS,
    TEXTURE_WRAPS,
    VIEWERS,
    AlphaMode,
    Camera,
    Environment,
    Intrinsics,
    Light,
    Lighting,
    LightType,
    Material,
    MaterialKind,
    Matrix,
    Projection,
    Scene,
    SceneObject,
    Shading,
    SpecularModel,
    Texture,
    TextureFilter,
    TextureWrap,
    Transform,
    Vec3,
    mirror_plane,
    validate,
)
from .texels import srgb_to_linear
from .toml import parse_size, scene_from_dict

__all__ = [
    "ALPHA_MODES",
    "GL21_SHADING",
    "GL_DEFAULT_MATERIAL",
    "LIGHTING_MODES",
    "LIGHT_TYPES",
    "LUMINANCE",
    "MATERIAL_KINDS",
    "MAX_COORDINATE",
    "MAX_IMAGE_SIDE",
    "MAX_INTENSITY",
    "MAX_POINT_SHADOW_MAP",
    "MAX_SHADOW_LIGHTS",
    "PROJECTIONS",
    "SHADING_MODELS",
    "SPECULAR_MODELS",
    "TEXTURE_FILTERS",
    "TEXTURE_WRAPS",
    "VIEWERS",
    "AlphaMode",
    "Camera",
    "Environment",
    "Intrinsics",
    "Light",
    "LightType",
    "Lighting",
    "Material",
    "MaterialKind",
    "Matrix",
    "Mesh",
    "MeshError",
    "Projection",
    "Scene",
    "SceneError",
    "SceneObject",
    "Shading",
    "SpecularModel",
    "Texture",
    "TextureFilter",
    "TextureWrap",
    "Transform",
    "Vec3",
    "load_scene",
    "mirror_plane",
    "parse_size",
    "scene_from_dict",
    "srgb_to_linear",
    "validate",
]
