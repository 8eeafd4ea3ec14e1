"""Wavefront OBJ (+ MTL): positions, per-corner normals and UVs (``f v/vt/vn``), vertex
colours (``v x y z r g b``, 0-1 floats), one part per material (``usemtl``), polygons
fanned into triangles; lines and points are skipped with a warning."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import MeshError
from ..scene import Material
from .build import corner_mesh, fan
from .materials import MtlMaterial, mtl_to_material, parse_mtl
from .model import Asset, AssetPart
from .normals import DEFAULT_CREASE_ANGLE
from .text import read_text

GROUPING = {"o", "g", "mg"}  # object and group names: parts go by material (noted)


def _index(token: str, count: int, line: int, path: Path) -> int:
    try:
        i = int(token)
    except ValueError:
        raise MeshError(f"{path}: line {line}: {token!r} is not a vertex index") from None
    i = i - 1 if i > 0 else count + i  # 1-based, or negative from the end
    if not 0 <= i < count:
        raise MeshError(f"{path}: line {line}: index {token} is outside the {count} defined")
    return i


def read_obj(path: Path, crease_angle: float = DEFAULT_CREASE_ANGLE) -> Asset:
    """An OBJ file and the MTL files it names (see the module docstring)."""
    asset = Asset(str(path), "OBJ")
    text = read_text(path)
    positions: list[list[float]] = []
    colours: list[list[float]] = []
    normals: list[list[float]] = []
    uvs: list[list[float]] = []
    groups: dict[str, list[list[int]]] = {}   # material -> flat (v, vn, vt) triples
    sizes: dict[str, list[int]] = {}
    material = ""
    libraries: list[str] = []
    skipped: dict[str, int] = {}
    smoothing = False
    groups_named = 0
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        keyword, *tail = line.split(None, 1)
        rest = tail[0].strip() if tail else ""
        args = rest.split()
        try:
            if keyword == "v":
                values = [float(a) for a in args]
                positions.append(values[:3])
                if len(values) >= 6:
                    colours.append(values[3:6] if len(values) == 6 else values[4:7])
            elif keyword == "vn":
                normals.append([float(a) for a in args[:3]])
            elif keyword == "vt":
                values = [float(a) for a in args[:2]] + [0.0]
                uvs.append(values[:2])
            elif keyword == "f":
                corners = groups.setdefault(material, [])
                for token in args:
                    parts = [*token.split("/"), "", ""]
                    corners.append([
                        _index(parts[0], len(positions), number, path),
                        _index(parts[2], len(normals), number, path) if parts[2] else -1,
                        _index(parts[1], len(uvs), number, path) if parts[1] else -1])
                sizes.setdefault(material, []).append(len(args))
            elif keyword == "usemtl":
                material = rest.strip()
            elif keyword == "mtllib":
                libraries.append(rest.strip())
            elif keyword == "s":
                smoothing = smoothing or rest.lower() not in ("off", "0")
            elif keyword in GROUPING:
                groups_named += 1
            else:
                skipped[keyword] = skipped.get(keyword, 0) + 1
        except (ValueError, IndexError):
            raise MeshError(f"{path}: line {number}: cannot read {line!r}") from None
    for keyword, count in skipped.items():
        what = {"l": "line", "p": "point"}.get(keyword, f"{keyword!r} statement")
        asset.skip(f"{count} {what}(s) skipped: pyshade draws triangles only")
    if groups_named > 1:
        asset.notes.append(f"{groups_named} o/g groups: parts are made per material "
                           "(usemtl), not per group")
    library = _materials(path, libraries, asset)
    if colours and len(colours) != len(positions):
        asset.skip("vertex colours given for some vertices only: all ignored")
        colours = []
    colour_array = (np.concatenate([np.asarray(colours), np.ones((len(colours), 1))], axis=1)
                    if colours else None)
    for name, corners in groups.items():
        polygon_sizes = np.asarray(sizes[name])
        if (polygon_sizes < 3).any():
            asset.skip(f"{int((polygon_sizes < 3).sum())} face(s) with fewer than 3 corners "
                       "skipped")
        corner_rows = np.asarray(corners, np.int64)
        triangles, _ = fan(polygon_sizes)
        if not len(triangles):
            continue
        keys = corner_rows[triangles.reshape(-1)]
        found = library.get(name)
        if name and found is None:
            asset.skip(f"usemtl {name!r}: no such material in the MTL files; default drawn")
        material_value = found if found is not None else Material()
        label = name or "default"
        mesh, how = corner_mesh(f"{path.name}:{label}", keys, positions,
                                normals or None, uvs or None, colour_array, crease_angle)
        if smoothing and how != "file":
            asset.skip(f"part {label!r}: smoothing groups (s) not used; normals computed "
                       "with the crease angle instead")
        asset.parts.append(AssetPart(mesh, material_value, np.eye(4), label, how,
                                     material_name=name))
    if not asset.parts:
        raise MeshError(f"mesh file {str(path)!r} holds no triangles (faces 'f'); export "
                        "a triangle or polygon mesh")
    return asset


def _materials(path: Path, libraries: list[str], asset: Asset) -> dict[str, Material]:
    found: dict[str, Material] = {}
    for name in libraries:
        mtl_path = path.parent / name
        if not mtl_path.is_file():
            asset.skip(f"mtllib {name!r} not found next to the file: its materials are "
                       "drawn in pyshade's default grey")
            continue
        blocks: list[MtlMaterial] = parse_mtl(read_text(mtl_path))
        for block in blocks:
            material, notes = mtl_to_material(block, mtl_path.parent)
            for note in notes:
                asset.skip(f"material {block.name!r}: {note}")
            found[block.name] = material
            asset.materials[block.name] = {k: " ".join(a) for k, a in block.values.items()}
    return found
