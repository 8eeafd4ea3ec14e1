"""Camera, Light, Material, SceneObject and Scene, and the TOML scene loader: one import
for both halves.

The model lives in :mod:`pyshade.model` (frozen dataclasses, each field's rule beside it,
:func:`~pyshade.model.validate` for the whole scene); scene files are read by
:mod:`pyshade.scene_file`; texels are decoded by :mod:`pyshade.texels`. Every bad field
raises :class:`~pyshade.errors.SceneError` naming the source, the key and the allowed
values, whether the scene came from a file or was built in code.
"""

from __future__ import annotations

from typing import Any

# Names this module exported before the model had a package of its own.
from .errors import MeshError, SceneError  # noqa: F401
from .meshes import Mesh  # noqa: F401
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
    check_scene,
    mirror_plane,
    validate,
)
from .model import grey as _grey  # noqa: F401
from .model import matrix3 as _matrix3  # noqa: F401
from .model.rules import (
    COLOR,
    RGB,
    VEC3,
    Boolean,
    Choice,
    Colors,
    IntPair,
    OddKernel,
    PowerOfTwo,
    Ranged,
    Rgba,
    Text,
    Vector,
    nonzero,
    number,
)
from .model.rules import kind_of as _kind  # noqa: F401
from .scene_file import load_scene, parse_size, scene_from_dict
from .scene_file.camera import camera as _camera  # noqa: F401
from .scene_file.camera import cameras as _cameras  # noqa: F401
from .scene_file.camera import intrinsics as _intrinsics  # noqa: F401
from .scene_file.environment import environment as _environment  # noqa: F401
from .scene_file.light import gl21 as _gl21_light  # noqa: F401
from .scene_file.light import light as _light  # noqa: F401
from .scene_file.material import material as _material  # noqa: F401
from .scene_file.material import texture as _texture  # noqa: F401
from .scene_file.objects import _file_objects, _object  # noqa: F401
from .scene_file.objects import mesh as _mesh  # noqa: F401
from .scene_file.objects import objects as _objects  # noqa: F401
from .scene_file.objects import transform as _transform  # noqa: F401
from .scene_file.table import Table as _Table  # noqa: F401
from .scene_file.table import array_of_tables as _array_of_tables  # noqa: F401
from .texels import srgb_to_linear

# Former private names of this module (its parsers and helpers), for code that reached in.
_number = number
_not_degenerate = nonzero
_vec3 = VEC3.parse
_rgb = RGB.parse
_color = COLOR.parse
_rgba = Rgba().parse
_boolean = Boolean().parse
_string = Text().parse
_power_of_two = PowerOfTwo().parse
_odd_kernel = OddKernel().parse
_sky_colours = Colors(3, "three colours: zenith, horizon, ground").parse
_color_pair = Colors(2, "two colours").parse


def _ranged(low: float | None = None, high: float | None = None, *, low_open: bool = False,
            high_open: bool = False) -> Any:
    return Ranged(low, high, low_open, high_open).parse


def _vector(length: int, *, non_negative: bool = False, limit: float = MAX_COORDINATE) -> Any:
    return Vector(length, non_negative, limit).parse


def _choice(choices: tuple[str, ...]) -> Any:
    return Choice(choices).parse


def _int_pair(low: int, high: int) -> Any:
    return IntPair(low, high).parse


__all__ = [
    "ALPHA_MODES", "GL21_SHADING", "GL_DEFAULT_MATERIAL", "LIGHTING_MODES", "LIGHT_TYPES",
    "LUMINANCE", "MATERIAL_KINDS", "MAX_COORDINATE", "MAX_IMAGE_SIDE", "MAX_INTENSITY",
    "MAX_POINT_SHADOW_MAP", "MAX_SHADOW_LIGHTS", "PROJECTIONS", "SHADING_MODELS",
    "SPECULAR_MODELS", "TEXTURE_FILTERS", "TEXTURE_WRAPS", "VIEWERS", "AlphaMode", "Camera",
    "Environment", "Intrinsics", "Light", "LightType", "Lighting", "Material", "MaterialKind",
    "Matrix", "Projection", "Scene", "SceneObject", "Shading", "SpecularModel", "Texture",
    "TextureFilter", "TextureWrap", "Transform", "Vec3", "check_scene", "load_scene",
    "mirror_plane", "parse_size", "scene_from_dict", "srgb_to_linear", "validate",
]
