"""Wavefront OBJ (+ MTL): positions, per-corner normals and UVs (``f v/vt/vn``), vertex
colours (``v x y z r g b``, 0-1 floats), one part per material (``usemtl``), polygons
fanned into triangles; lines and points are skipped with a warning."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt

from ...errors import MeshError
from ..model import Material
from .asset import Asset, AssetPart
from .build import corner_mesh, fan
from .file_materials import MtlMaterial, default_material, mtl_to_material, parse_mtl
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


@dataclass
class _ObjStatements:
    """What an OBJ file's statements declare, in file order, before any mesh is built."""

    positions: list[list[float]] = field(default_factory=list)
    colours: list[list[float]] = field(default_factory=list)
    normals: list[list[float]] = field(default_factory=list)
    uvs: list[list[float]] = field(default_factory=list)
    groups: dict[str, list[list[int]]] = field(default_factory=dict)  # material -> (v, vn, vt)
    sizes: dict[str, list[int]] = field(default_factory=dict)  # material -> polygon sizes
    material: str = ""  # the current usemtl
    libraries: list[str] = field(default_factory=list)
    skipped: dict[str, int] = field(default_factory=dict)  # keyword -> count
    smoothing: bool = False
    groups_named: int = 0


def read_obj(path: Path, crease_angle: float = DEFAULT_CREASE_ANGLE) -> Asset:
    """An OBJ file and the MTL files it names (see the module docstring)."""
    asset = Asset(str(path), "OBJ")
    obj = _parse(read_text(path), path)
    _note_unused(obj, asset)
    library = _materials(path, obj.libraries, asset)
    colours = _vertex_colours(obj, asset)
    for name, corners in obj.groups.items():
        _add_part(asset, path, obj, name, corners, library, colours, crease_angle)
    if not asset.parts:
        raise MeshError(f"mesh file {str(path)!r} holds no triangles (faces 'f'); export "
                        "a triangle or polygon mesh")
    return asset


def _parse(text: str, path: Path) -> _ObjStatements:
    """Every statement of the file, comments and blank lines dropped; a malformed line
    raises MeshError naming its number."""
    obj = _ObjStatements()
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        keyword, *tail = line.split(None, 1)
        rest = tail[0].strip() if tail else ""
        try:
            _statement(obj, keyword, rest, number, path)
        except (ValueError, IndexError):
            raise MeshError(f"{path}: line {number}: cannot read {line!r}") from None
    return obj


def _statement(obj: _ObjStatements, keyword: str, rest: str, number: int, path: Path) -> None:
    """Record one statement: ``keyword`` and the text after it (``rest``)."""
    args = rest.split()
    if keyword == "v":
        values = [float(a) for a in args]
        obj.positions.append(values[:3])
        if len(values) >= 6:  # x y z r g b, or x y z w r g b
            obj.colours.append(values[3:6] if len(values) == 6 else values[4:7])
    elif keyword == "vn":
        obj.normals.append([float(a) for a in args[:3]])
    elif keyword == "vt":
        values = [float(a) for a in args[:2]] + [0.0]
        obj.uvs.append(values[:2])
    elif keyword == "f":
        corners = obj.groups.setdefault(obj.material, [])
        for token in args:
            parts = [*token.split("/"), "", ""]
            corners.append([
                _index(parts[0], len(obj.positions), number, path),
                _index(parts[2], len(obj.normals), number, path) if parts[2] else -1,
                _index(parts[1], len(obj.uvs), number, path) if parts[1] else -1])
        obj.sizes.setdefault(obj.material, []).append(len(args))
    elif keyword == "usemtl":
        obj.material = rest.strip()
    elif keyword == "mtllib":
        obj.libraries.append(rest.strip())
    elif keyword == "s":
        obj.smoothing = obj.smoothing or rest.lower() not in ("off", "0")
    elif keyword in GROUPING:
        obj.groups_named += 1
    else:
        obj.skipped[keyword] = obj.skipped.get(keyword, 0) + 1


def _note_unused(obj: _ObjStatements, asset: Asset) -> None:
    """Notes on the statements that draw nothing: lines, points, unknown keywords, and
    o/g groups (parts go by material)."""
    for keyword, count in obj.skipped.items():
        what = {"l": "line", "p": "point"}.get(keyword, f"{keyword!r} statement")
        asset.skip(f"{count} {what}(s) skipped: pyshade draws triangles only")
    if obj.groups_named > 1:
        asset.notes.append(f"{obj.groups_named} o/g groups: parts are made per material "
                           "(usemtl), not per group")


def _vertex_colours(obj: _ObjStatements, asset: Asset) -> npt.NDArray[np.float64] | None:
    """(n, 4) RGBA vertex colours (alpha 1), or None where the file gives none, or gives
    them for some vertices only (noted)."""
    colours = obj.colours
    if colours and len(colours) != len(obj.positions):
        asset.skip("vertex colours given for some vertices only: all ignored")
        colours = []
    return (np.concatenate([np.asarray(colours), np.ones((len(colours), 1))], axis=1)
            if colours else None)


def _add_part(asset: Asset, path: Path, obj: _ObjStatements, name: str,
              corners: list[list[int]], library: dict[str, Material],
              colours: npt.NDArray[np.float64] | None, crease_angle: float) -> None:
    """The part of material ``name``: its polygons fanned into triangles, drawn with the
    MTL material of that name (else the default, noted); none where it has no triangles."""
    polygon_sizes = np.asarray(obj.sizes[name])
    if (polygon_sizes < 3).any():
        asset.skip(f"{int((polygon_sizes < 3).sum())} face(s) with fewer than 3 corners "
                   "skipped")
    corner_rows = np.asarray(corners, np.int64)
    triangles, _ = fan(polygon_sizes)
    if not len(triangles):
        return
    keys = corner_rows[triangles.reshape(-1)]
    found = library.get(name)
    if name and found is None:
        asset.skip(f"usemtl {name!r}: no such material in the MTL files; default drawn")
    label = name or "default"
    mesh, how = corner_mesh(f"{path.name}:{label}", keys, obj.positions,
                            obj.normals or None, obj.uvs or None, colours, crease_angle)
    material_value = found if found is not None else default_material(mesh.colors is not None)
    if obj.smoothing and how != "file":
        asset.skip(f"part {label!r}: smoothing groups (s) not used; normals computed "
                   "with the crease angle instead")
    asset.parts.append(AssetPart(mesh, material_value, np.eye(4), label, how,
                                 material_name=name))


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
