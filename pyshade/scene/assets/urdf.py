"""URDF robots, read through yourdfpy: every link's ``<visual>`` elements placed by the
forward kinematics of a joint configuration (zero where not given).

Each visual is a mesh file (.dae, .stl, .obj, .glb, ... read by pyshade's own readers) or a
box, cylinder or sphere, placed by the visual's ``<origin>`` and its mesh ``scale``. A
visual's URDF ``<material>`` (its own, or one named at the robot's top level) overrides the
mesh file's materials, as ROS viewers draw it: ``<color rgba>`` -> rho_d (and rho_a) with
opacity a, ``<texture filename>`` -> the texture. ``package://PKG/PATH`` is looked up in
each package path (as PKG/PATH and PATH), then in the URDF's folder and the folders above
it (a ROS package is the folder named PKG); relative paths are relative to the URDF, or
else to the nearest folder above it that holds them (as pybullet's search path resolves
them; noted).

URDF is z-up; pyshade's world is y-up, so the robot is turned as COLLADA's Z_UP is (a
COLLADA link mesh keeps its raw axes, whatever its <up_axis>, with its <unit>). Parts
keep link order, and :attr:`RobotAsset.part_links` says which link each part draws, so a
mask output (object ids) maps to links with :meth:`RobotAsset.link_mask`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from ...errors import MeshError, SceneError
from ..meshes import cube, sphere
from ..model import Material, Texture
from .asset import Asset, AssetPart
from .dae import UP_AXIS_TO_Y
from .normals import DEFAULT_CREASE_ANGLE
from .placement import check_placements
from .urdf_shapes import cylinder_mesh


@dataclass
class RobotAsset(Asset):
    """An :class:`Asset` of a robot: ``links`` in file order, ``part_links[i]`` the index
    in ``links`` of part i's link."""

    links: list[str] = field(default_factory=list)
    part_links: list[int] = field(default_factory=list)

    def link_mask(self, object_id: npt.ArrayLike) -> npt.NDArray[np.int32]:
        """A mask of object ids (0 background, i + 1 for part i, as pyshade's ``mask``
        output gives it for this asset's scene) as link ids: 0 background, j + 1 for
        ``links[j]``."""
        table = np.concatenate([[0], np.asarray(self.part_links, np.int32) + 1])
        ids = np.asarray(object_id)
        linked: npt.NDArray[np.int32] = table[np.clip(ids, 0, len(table) - 1)].astype(np.int32)
        return linked


def load_urdf(path: str | Path, joints: Mapping[str, float] | None = None,
              package_paths: Sequence[str | Path] = (),
              crease_angle: float = DEFAULT_CREASE_ANGLE) -> RobotAsset:
    """The robot of a URDF file at a joint configuration (radians or metres by joint type,
    zero where not given); see the module docstring."""
    import yourdfpy

    path = Path(path)
    if not path.is_file():
        raise MeshError(f"URDF file {str(path)!r} does not exist; check the path")
    try:
        robot = yourdfpy.URDF.load(str(path), build_scene_graph=True, load_meshes=False)
    except Exception as exc:  # lxml, KeyError, ValueError ...: yourdfpy does not wrap them
        raise MeshError(f"{path}: not a readable URDF ({type(exc).__name__}: {exc}); is it "
                        "complete and valid XML with a <robot>?") from None
    _configure(robot, path, dict(joints or {}))
    asset = RobotAsset(str(path), "URDF")
    asset.links = [link.name for link in robot.robot.links]
    root = np.eye(4)
    root[:3, :3] = UP_AXIS_TO_Y["Z_UP"]
    named = {m.name: m for m in robot.robot.materials if m.name}
    search = _search_folders(path, package_paths)
    for index, link in enumerate(robot.robot.links):
        placed = root @ np.asarray(robot.get_transform(frame_to=link.name), np.float64)
        for number, visual in enumerate(link.visuals):
            label = f"{link.name}/{visual.name or number}"
            origin = np.eye(4) if visual.origin is None else np.asarray(visual.origin, float)
            for part in _visual_parts(visual, label, path, search, crease_angle, asset):
                material = _urdf_material(visual.material, named, path, search, part.material)
                matrix = placed @ origin @ part.matrix
                if not np.isfinite(matrix).all():
                    raise MeshError(f"{path}: link {link.name!r}: its placement is not "
                                    "finite; check the joint values and <origin> elements")
                asset.parts.append(replace(part, material=material, matrix=matrix,
                                           name=f"{label}:{part.name}"))
                asset.part_links.append(index)
    if not asset.parts:
        raise MeshError(f"{path}: the robot has no <visual> to draw")
    check_placements(asset)
    return asset


def read_urdf(path: Path, crease_angle: float) -> RobotAsset:
    """A URDF robot as a mesh-file reader reads: every joint at zero, ``package://``
    names looked up beside the file (:func:`load_urdf` takes joints and package paths)."""
    return load_urdf(path, crease_angle=crease_angle)


def _configure(robot: Any, path: Path, joints: dict[str, float]) -> None:
    """Forward kinematics at ``joints``; an unknown joint or a non-finite value is an error."""
    names = list(robot.actuated_joint_names)
    for name, value in joints.items():
        if name not in names:
            raise SceneError(str(path), f"joints.{name}", "no such movable joint",
                             ", ".join(names) or "none: the robot has no movable joints")
        if not math.isfinite(float(value)):
            raise SceneError(str(path), f"joints.{name}", f"value {value} is not finite")
    if joints:
        robot.update_cfg({name: float(value) for name, value in joints.items()})


def _search_folders(path: Path, package_paths: Sequence[str | Path]) -> list[Path]:
    """Where package:// names are looked up: the package paths, then the URDF's folder and
    every folder above it."""
    urdf_dir = path.resolve().parent
    return [Path(p) for p in package_paths] + [urdf_dir, *urdf_dir.parents]


def resolve(name: str, path: Path, search: list[Path]) -> Path | None:
    """The file a URDF filename names (module docstring), or None where none exists."""
    from urllib.parse import unquote

    if name.startswith("package://"):
        package, _, rest = name[len("package://"):].partition("/")
        for folder in search:
            for candidate in (folder / package / rest, folder / rest):
                if candidate.is_file():
                    return candidate
        return None
    if name.startswith("file://"):
        name = unquote(name[len("file://"):])
    if Path(name).is_absolute():
        return Path(name) if Path(name).is_file() else None
    # Relative to the URDF; else, as pybullet resolves a name against its search path too
    # (pybullet_data's differential/diff_ring.urdf names differential/diff_ring.stl from
    # the data folder's root), in the folders above it, nearest first.
    for folder in (path.parent, *path.resolve().parent.parents):
        if (folder / name).is_file():
            return folder / name
    return None


def _visual_parts(visual: Any, label: str, path: Path, search: list[Path],
                  crease_angle: float, asset: Asset) -> list[AssetPart]:
    """The parts of one visual in the visual's frame (before its origin)."""
    geometry = visual.geometry
    if geometry is None:
        asset.skip(f"visual {label!r} has no geometry: skipped")
        return []
    if geometry.mesh is not None:
        return _mesh_parts(geometry.mesh, label, path, search, crease_angle, asset)
    grey = Material()
    sizes = ([*np.asarray(geometry.box.size, float).ravel()] if geometry.box is not None else
             [geometry.cylinder.radius, geometry.cylinder.length]
             if geometry.cylinder is not None else
             [geometry.sphere.radius] if geometry.sphere is not None else [1.0])
    if not all(np.isfinite(float(s)) and float(s) > 0 for s in sizes):
        # Robots use zero-size spheres as contact points (laikago_toes.urdf): nothing to see
        asset.skip(f"visual {label!r}: a shape of size {sizes} draws nothing: skipped")
        return []
    if geometry.box is not None:
        scale = np.diag([*np.asarray(geometry.box.size, float), 1.0])
        return [AssetPart(cube(1.0), grey, scale, "box", "exact")]
    if geometry.cylinder is not None:
        mesh = cylinder_mesh(float(geometry.cylinder.radius), float(geometry.cylinder.length))
        return [AssetPart(mesh, grey, np.eye(4), "cylinder", "exact")]
    if geometry.sphere is not None:
        return [AssetPart(sphere(float(geometry.sphere.radius), (48, 24)), grey, np.eye(4),
                          "sphere", "exact")]
    asset.skip(f"visual {label!r}: a geometry pyshade does not draw (capsule?): skipped")
    return []


def _mesh_parts(mesh: Any, label: str, path: Path, search: list[Path],
                crease_angle: float, asset: Asset) -> list[AssetPart]:
    from . import load_asset

    if not mesh.filename:
        raise MeshError(f"{path}: link {label.split('/')[0]!r}: its <mesh> has no filename")
    found = resolve(mesh.filename, path, search)
    if found is None:
        raise MeshError(f"{path}: link {label.split('/')[0]!r}: mesh {mesh.filename!r} not "
                        "found (looked in the package paths, the URDF's folder and the ones "
                        "above it); give the folder holding the package with --package-path "
                        "(package_paths=)")
    plain = mesh.filename
    if "://" not in plain and not Path(plain).is_absolute() and not (
            path.parent / plain).is_file():
        asset.skip(f"link {label.split('/')[0]!r}: mesh {plain!r} is not beside the URDF: "
                   f"drawn from {found} (a folder above it, as pybullet's search path finds "
                   "it)")
    if found.suffix.lower() == ".dae":
        # A link mesh's coordinates are the link's own, whatever <up_axis> says: exporters
        # write Y_UP over z-up link geometry, and ROS viewers draw the raw axes (with
        # the <unit> scale), as trimesh does.
        from .dae import read_dae
        inner = check_placements(read_dae(found, crease_angle, up_axis=False))
    else:
        inner = load_asset(found, crease_angle)
    asset.notes += [f"{found.name}: {note}" for note in inner.notes]
    asset.materials.update({f"{found.name}:{k}": v for k, v in inner.materials.items()})
    scale = np.eye(4)
    if mesh.scale is not None:
        factors = np.asarray(mesh.scale, float).ravel()
        if factors.size == 1:
            factors = np.repeat(factors, 3)
        if factors.size != 3:
            raise MeshError(f"{path}: link {label.split('/')[0]!r}: mesh scale "
                            f"{mesh.scale!r} is not one or three numbers")
        scale = np.diag([*factors, 1.0])
    return [replace(part, matrix=scale @ part.matrix) for part in inner.parts]


def _urdf_material(material: Any, named: dict[str, Any], path: Path, search: list[Path],
                   mesh_material: Material) -> Material:
    """The visual's material where the URDF gives one (its colour and texture), else the
    mesh file's own."""
    if material is None:
        return mesh_material
    def given(m: Any) -> bool:
        return m.color is not None or (m.texture is not None and bool(m.texture.filename))

    if not given(material) and material.name in named:
        material = named[material.name]
    if not given(material):
        return mesh_material
    fields: dict[str, Any] = {"specular": (0.0, 0.0, 0.0), "emission": (0.0, 0.0, 0.0),
                              "ambient": None, "texture": None, "specular_texture": None,
                              "emission_texture": None}
    if material.color is not None:
        rgba = np.clip(np.asarray(material.color.rgba, float), 0.0, 1.0)
        fields["diffuse"] = (float(rgba[0]), float(rgba[1]), float(rgba[2]))
        fields["opacity"] = float(rgba[3])
        fields["alpha_mode"] = "blend" if rgba[3] < 1.0 else "opaque"
    if material.texture is not None and material.texture.filename:
        image = resolve(material.texture.filename, path, search)
        if image is None:
            raise MeshError(f"{path}: material {material.name!r}: texture "
                            f"{material.texture.filename!r} not found")
        fields["texture"] = Texture(image=str(image))
        if material.color is None:
            fields["diffuse"] = (1.0, 1.0, 1.0)
    return replace(Material(), **fields)
