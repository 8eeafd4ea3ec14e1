"""STL, binary and ASCII: triangles only, no shared vertices in the file. Corners are
welded by equal coordinates and given crease-angle normals (the facet normals stored in
the file are flat per face and often zero, so they are not used)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ...errors import MeshError
from ..mesh_origin import mesh_origin
from ..model import Material
from .asset import Asset, AssetPart
from .build import indexed_mesh
from .normals import DEFAULT_CREASE_ANGLE, weld

RECORD = np.dtype([("normal", "<f4", (3,)), ("corners", "<f4", (3, 3)), ("attribute", "<u2")])
VERTEX = re.compile(rb"vertex\s+(\S+)\s+(\S+)\s+(\S+)")


def read_stl(path: Path, crease_angle: float = DEFAULT_CREASE_ANGLE) -> Asset:
    asset = Asset(str(path), "STL")
    data = path.read_bytes()
    count = int(np.frombuffer(data, "<u4", 1, 80)[0]) if len(data) >= 84 else -1
    if count >= 0 and len(data) == 84 + 50 * count:
        corners = np.frombuffer(data, RECORD, count, 84)["corners"].reshape(-1, 3)
    else:
        found = VERTEX.findall(data)
        if not found or len(found) % 3:
            raise MeshError(f"mesh file {str(path)!r} is neither binary STL nor ASCII STL "
                            "with whole triangles")
        try:
            corners = np.array(found, dtype=np.float64)
        except ValueError:
            raise MeshError(f"{path}: a vertex line holds something other than numbers") \
                from None
    if len(corners) == 0:
        raise MeshError(f"mesh file {str(path)!r} holds no triangles")
    asset.notes.append("facet normals in the file are not used (flat and often zero); "
                       "vertex normals computed over welded corners")
    # Welded relative to a far mesh's centre: float32 bits of coordinates near 1e7 would
    # merge corners a unit apart (an ASCII file's float64 corners keep their digits).
    origin = np.asarray(mesh_origin(np.asarray(corners, np.float64)), np.float64)
    point, _ = weld(corners - origin)
    first = np.zeros(int(point.max()) + 1, np.int64)
    first[point[::-1]] = np.arange(len(point))[::-1]
    mesh, how = indexed_mesh(path.name, np.asarray(corners, np.float64)[first],
                             point.reshape(-1, 3), None, None, None, crease_angle)
    asset.parts.append(AssetPart(mesh, Material(), np.eye(4), path.stem, how))
    return asset
