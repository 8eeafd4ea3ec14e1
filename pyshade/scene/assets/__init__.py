"""Mesh files read as they say: OBJ + MTL, glTF 2.0 (.gltf / .glb), PLY, STL, OFF
COLLADA (.dae),
and URDF robots (.urdf, through :func:`.urdf.load_urdf`).

:func:`load_asset` reads a file into an :class:`~.model.Asset` (parts with their meshes and
materials, cameras, lights, notes on what was skipped); :func:`asset_scene` makes the
scene ``pyshade render MODEL`` draws; scene files (``mesh = "FILE"``) and the trimesh
route use the same readers and mappings.
"""

from __future__ import annotations

import struct
from pathlib import Path

from ...errors import MeshError
from .asset import Asset, AssetCamera, AssetPart, AssetWarning
from .normals import DEFAULT_CREASE_ANGLE
from .placement import check_placements

SUFFIXES = (".obj", ".gltf", ".glb", ".ply", ".stl", ".off", ".dae", ".urdf")

__all__ = ["DEFAULT_CREASE_ANGLE", "SUFFIXES", "Asset", "AssetCamera", "AssetPart",
           "AssetWarning", "load_asset"]


def load_asset(path: str | Path, crease_angle: float = DEFAULT_CREASE_ANGLE) -> Asset:
    """Read a mesh file by its suffix; raises :class:`~pyshade.errors.MeshError` naming the
    file and the problem, and warns (:class:`AssetWarning`) about content not drawn."""
    path = Path(path)
    if not path.is_file():
        raise MeshError(f"mesh file {str(path)!r} does not exist; check the path (relative "
                        "paths in a scene file are relative to that file)")
    if not 0 <= crease_angle <= 180:
        raise MeshError(f"crease angle {crease_angle} is outside [0, 180] degrees")
    try:
        return check_placements(_read(path, crease_angle))
    except MeshError:
        raise
    except (struct.error, KeyError, IndexError, ValueError, TypeError, OverflowError) as exc:
        # A file cut short or with fields of the wrong kind: one error naming it.
        raise MeshError(f"mesh file {str(path)!r} could not be read as {path.suffix} "
                        f"({type(exc).__name__}: {exc}); is it complete and valid?") from None


def _read(path: Path, crease_angle: float) -> Asset:
    suffix = path.suffix.lower()
    if suffix == ".obj":
        from .obj import read_obj
        return read_obj(path, crease_angle)
    if suffix in (".gltf", ".glb"):
        from .gltf import read_gltf
        return read_gltf(path, crease_angle)
    if suffix == ".ply":
        from .ply import read_ply
        return read_ply(path, crease_angle)
    if suffix == ".stl":
        from .stl import read_stl
        return read_stl(path, crease_angle)
    if suffix == ".dae":
        from .dae import read_dae
        return read_dae(path, crease_angle)
    if suffix == ".urdf":  # at joint zero; load_urdf takes joints and package paths
        from .urdf import load_urdf
        return load_urdf(path, crease_angle=crease_angle)
    if suffix == ".off":
        from .off import read_off
        return read_off(path, crease_angle)
    raise MeshError(f"mesh file {str(path)!r}: unknown format {suffix!r} (pyshade reads "
                    + ", ".join(SUFFIXES) + ")")
