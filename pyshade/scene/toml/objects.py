"""[[objects]] tables: built-in shapes with their parameters, or mesh files (one object per
part), each with a material, a transform and a shading model."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

from ...errors import MeshError, SceneError
from .. import meshes
from ..assets import model_suffixes
from ..meshes import Mesh
from ..model import SceneObject, Shading, Transform, check_object
from ..model.rules import IntPair, Ranged, Text, Vector
from .material import material
from .table import Table

OBJECT_FIELDS = ("edge_color", "lit_edges", "two_sided")
POSITIVE = Ranged(0, None, low_open=True)
SEGMENTS = IntPair(3, 4096)


def transform(source: str, prefix: str, data: Any) -> Transform:
    table = Table(source, prefix, data)
    made = Transform(**{name: table.take(Transform, name)
                        for name in ("translate", "rotate", "scale")})
    table.finish()
    return made


def _plane(table: Table) -> Mesh:
    whole: tuple[float, ...] = (2.0, 2.0)
    size = table.get("size", Vector(2, non_negative=True).parse, whole)
    if not all(size):
        raise SceneError(table.source, table.key("size"), f"must be positive, got {list(size)}")
    return meshes.plane((size[0], size[1]), table.get("segments", IntPair(1, 4096).parse, (1, 1)))


def _torus(table: Table) -> Mesh:
    usual: tuple[float, ...] = (1.0, 0.35)
    radii = table.get("radii", Vector(2, non_negative=True).parse, usual)
    if not 0 < radii[1] < radii[0]:
        raise SceneError(table.source, table.key("radii"), f"need 0 < minor < major, got "
                         f"{list(radii)}")
    return meshes.torus(radii[0], radii[1], table.get("segments", SEGMENTS.parse, (64, 32)))


def mesh(source: str, table: Table) -> Mesh:
    """A built-in shape (sphere, torus, cube, plane) with its parameters."""
    spec = table.get("mesh", Text().parse, None)
    if spec is None:
        raise SceneError(source, table.key("mesh"), "is missing",
                         ", ".join(meshes.BUILTIN_SHAPES) + ", or a mesh file path")
    if spec == "sphere":
        return meshes.sphere(table.get("radius", POSITIVE.parse, 1.0),
                             table.get("segments", SEGMENTS.parse, (64, 32)))
    if spec == "torus":
        return _torus(table)
    if spec == "cube":
        return meshes.cube(table.get("size", POSITIVE.parse, 1.0))
    if spec == "plane":
        return _plane(table)
    # Mesh files never get here: objects() reads them (one object per part).
    raise SceneError(source, table.key("mesh"), f"{spec!r} is neither a built-in shape nor "
                     "a mesh file", ", ".join(meshes.BUILTIN_SHAPES) + ", or a path ending "
                     + "/".join(model_suffixes()))


def _file_objects(source: str, table: Table, base_dir: Path, default_shading: Shading,
                  gl21: bool) -> list[SceneObject]:
    """A mesh file's objects (one per part: per material, per glTF primitive), each with
    the file's material, overridden field by field by the scene file's material table."""
    from ..assets import load_asset
    from ..assets.compose import asset_objects, override_material

    spec = table.get("mesh", Text().parse, "")
    crease = table.get("crease_angle", Ranged(0, 180).parse, meshes.DEFAULT_CREASE_ANGLE)
    path = Path(spec) if Path(spec).is_absolute() else base_dir / spec
    try:
        asset = load_asset(path, crease)
    except MeshError as exc:
        raise SceneError(source, table.key("mesh"), str(exc)) from None
    given_data = table.data.get("material", {})
    given = material(source, table.key("material"), given_data, gl21, base_dir)
    keys = {"name"} if isinstance(given_data, str) else set(given_data)
    placed = transform(source, table.key("transform"), table.data.get("transform", {}))
    shading = table.take(SceneObject, "shading", default_shading)
    name = table.take(SceneObject, "name", path.name)
    edges = {field: table.take(SceneObject, field) for field in OBJECT_FIELDS}
    table.finish(allowed_extra=("material", "transform"))
    made = [replace(obj, material=override_material(obj.material, given, keys),
                    name=f"{name}:{obj.name}" if len(asset.parts) > 1 else name,
                    edge_color=edges["edge_color"], lit_edges=edges["lit_edges"],
                    two_sided=obj.two_sided if edges["two_sided"] is None
                    else edges["two_sided"])
            for obj in asset_objects(asset, shading, placed)]
    for obj in made:
        check_object(obj, source, table.prefix)
    return made


def _object(source: str, index: int, data: Any, base_dir: Path,
            default_shading: Shading, gl21: bool = False) -> SceneObject:
    table = Table(source, f"objects[{index}]", data)
    made = SceneObject(
        mesh=mesh(source, table),
        material=material(source, table.key("material"), table.data.get("material", {}), gl21,
                          base_dir),
        transform=transform(source, table.key("transform"), table.data.get("transform", {})),
        shading=table.take(SceneObject, "shading", default_shading),
        name=table.take(SceneObject, "name", f"object {index}"),
        **{field: table.take(SceneObject, field) for field in OBJECT_FIELDS},
    )
    table.finish(allowed_extra=("material", "transform"))
    check_object(made, source, table.prefix)
    return made


def objects(source: str, index: int, data: Any, base_dir: Path,
            default_shading: Shading, gl21: bool = False) -> list[SceneObject]:
    """An [[objects]] table's objects: one, or a mesh file's parts."""
    table = Table(source, f"objects[{index}]", data)
    spec = table.data.get("mesh")
    if isinstance(spec, str) and Path(spec).suffix.lower() in model_suffixes() \
            and spec not in meshes.BUILTIN_SHAPES:
        return _file_objects(source, table, base_dir, default_shading, gl21)
    return [_object(source, index, data, base_dir, default_shading, gl21)]
