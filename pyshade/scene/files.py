"""Any scene by its path: a TOML scene file or a model file, the suffix decides.

``.toml`` is a scene file (:mod:`pyshade.scene.toml`); every suffix registered with
:func:`pyshade.scene.assets.register_reader` is a model file, read by
:func:`~pyshade.scene.assets.load_asset` and made into the scene ``pyshade render MODEL``
draws (:func:`~pyshade.scene.assets.compose.asset_scene`: framed, lit, sRGB-encoded). Any
other suffix is one :class:`~pyshade.errors.SceneError` listing what is read. Every entry
point that takes a scene by path goes through :func:`load_scene`.
"""

from __future__ import annotations

import warnings
from pathlib import Path

from ..errors import SceneError
from .model import Scene, Shading

SCENE_SUFFIX = ".toml"


def readable_suffixes() -> tuple[str, ...]:
    """Every suffix :func:`load_scene` reads: ``.toml`` and the model files'."""
    from .assets import model_suffixes

    return (SCENE_SUFFIX, *model_suffixes())


def is_model_file(path: str | Path) -> bool:
    """Whether ``path``'s suffix is a registered model file's (not a scene file's)."""
    from .assets import model_suffixes

    return Path(path).suffix.lower() in model_suffixes()


def load_scene(path: str | Path) -> Scene:
    """The scene of a file: a TOML scene file as written (mesh paths relative to it), or a
    model file framed and lit as :func:`model_file_scene` makes it."""
    path = Path(path)
    if is_model_file(path):
        return model_file_scene(path)
    if path.suffix.lower() != SCENE_SUFFIX:
        raise SceneError(str(path), "<file>", f"has the suffix {path.suffix or '(none)'!r}, "
                         "which is neither a scene file nor a model file pyshade reads; "
                         "rename it or convert it to one of these",
                         ", ".join(readable_suffixes()))
    from .toml import load_scene as load_toml_scene

    return load_toml_scene(path)


def model_file_scene(path: str | Path, size: tuple[int, int] | None = None,
                     azimuth: float | None = None, elevation: float | None = None,
                     shading: Shading = "phong", crease_angle: float | None = None,
                     quiet: bool = False) -> Scene:
    """A model file as ``pyshade render MODEL`` draws it: the file's camera (else one at
    ``azimuth`` / ``elevation`` degrees, see :func:`~.assets.camera.orbit_camera`) and
    lights (else a key, fill and back light), sRGB-encoded 8-bit output. What the reader
    skipped or repaired is warned about (:class:`~.assets.AssetWarning`) unless ``quiet``."""
    from .assets import DEFAULT_CREASE_ANGLE, AssetWarning, load_asset
    from .assets.compose import asset_scene

    angle = DEFAULT_CREASE_ANGLE if crease_angle is None else crease_angle
    with warnings.catch_warnings():
        if quiet:
            warnings.simplefilter("ignore", AssetWarning)
        asset = load_asset(path, angle)
    return asset_scene(asset, size, azimuth, elevation, shading)


__all__ = ["is_model_file", "load_scene", "model_file_scene", "readable_suffixes"]
