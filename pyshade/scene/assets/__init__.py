"""Mesh files read as they say: OBJ + MTL, glTF 2.0 (.gltf / .glb), PLY, STL, OFF
COLLADA (.dae),
and URDF robots (.urdf, through :func:`.urdf.load_urdf`).

:func:`load_asset` reads a file into an :class:`~.model.Asset` (parts with their meshes and
materials, cameras, lights, notes on what was skipped); :func:`asset_scene` makes the
scene ``pyshade render MODEL`` draws; scene files (``mesh = "FILE"``) and the trimesh
route use the same readers and mappings.

Which reader reads a file is decided by its suffix alone, in one table (:data:`READERS`,
filled by :func:`register_reader`, one line per format below); every entry point that
takes a model file by path (:func:`pyshade.scene.load_scene`, ``pyshade render``, ``view``,
``info``, turntables, batch jobs) asks :func:`model_suffixes` what it reads.
"""

from __future__ import annotations

import struct
from collections.abc import Callable
from importlib import import_module
from pathlib import Path

from ...errors import MeshError
from .asset import Asset, AssetCamera, AssetPart, AssetWarning
from .normals import DEFAULT_CREASE_ANGLE
from .placement import check_placements
from .repairs import collecting

AssetReader = Callable[[Path, float], Asset]

# suffix (lower case, with the dot) -> (module of this package, reader function in it); the
# module is imported on first use, so a reader's dependencies cost nothing until a file
# of its format is read.
READERS: dict[str, tuple[str, str]] = {}


def register_reader(suffix: str, module: str, function: str) -> None:
    """Read files ending in ``suffix`` with ``function(path, crease_angle) -> Asset`` of
    ``module`` (relative to this package, e.g. ``".obj"``)."""
    READERS[suffix.lower()] = (module, function)


register_reader(".obj", ".obj", "read_obj")
register_reader(".gltf", ".gltf", "read_gltf")
register_reader(".glb", ".gltf", "read_gltf")
register_reader(".ply", ".ply", "read_ply")
register_reader(".stl", ".stl", "read_stl")
register_reader(".off", ".off", "read_off")
register_reader(".dae", ".dae", "read_dae")
# At joint zero, packages beside the file; load_urdf takes joints and package paths.
register_reader(".urdf", ".urdf", "read_urdf")


def model_suffixes() -> tuple[str, ...]:
    """The suffixes of the model files pyshade reads, in the order registered."""
    return tuple(READERS)


SUFFIXES = model_suffixes()  # the built-in formats (a later register_reader adds to READERS)

__all__ = ["DEFAULT_CREASE_ANGLE", "READERS", "SUFFIXES", "Asset", "AssetCamera", "AssetPart",
           "AssetReader", "AssetWarning", "load_asset", "model_suffixes", "register_reader"]


def load_asset(path: str | Path, crease_angle: float = DEFAULT_CREASE_ANGLE) -> Asset:
    """Read a mesh file by its suffix; raises :class:`~pyshade.errors.MeshError` naming the
    file and the problem, and warns (:class:`AssetWarning`) about content not drawn and
    about what was repaired (:mod:`.repairs`: bad normals, faces of no area)."""
    path = Path(path)
    if not path.is_file():
        raise MeshError(f"mesh file {str(path)!r} does not exist; check the path (relative "
                        "paths in a scene file are relative to that file)")
    if not 0 <= crease_angle <= 180:
        raise MeshError(f"crease angle {crease_angle} is outside [0, 180] degrees")
    try:
        with collecting() as repairs:
            asset = check_placements(_read(path, crease_angle))
    except MeshError:
        raise
    except (struct.error, KeyError, IndexError, ValueError, TypeError, OverflowError) as exc:
        # A file cut short or with fields of the wrong kind: one error naming it.
        raise MeshError(f"mesh file {str(path)!r} could not be read as {path.suffix} "
                        f"({type(exc).__name__}: {exc}); is it complete and valid?") from None
    for repair in repairs:  # listed by `pyshade info`, warned about once each
        asset.skip(f"repaired: {repair}")
    return asset


def _read(path: Path, crease_angle: float) -> Asset:
    entry = READERS.get(path.suffix.lower())
    if entry is None:
        raise MeshError(f"mesh file {str(path)!r}: unknown format {path.suffix!r} (pyshade "
                        "reads " + ", ".join(model_suffixes()) + ")")
    module, function = entry
    reader: AssetReader = getattr(import_module(module, __name__), function)
    return reader(path, crease_angle)
