"""What a mesh file holds once read: parts (one mesh and material each), cameras, lights,
and notes on everything that was skipped or adjusted.

Every reader in :mod:`pyshade.scene.assets` returns an :class:`Asset`; the scene-file loader,
the trimesh route and the ``pyshade render MODEL`` / ``pyshade info MODEL`` commands all
build their scenes from it, so a file draws the same whichever way it comes in.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt

from ..meshes import Mesh
from ..model import Light, Material


class AssetWarning(UserWarning):
    """Content of a mesh file that pyshade does not draw, or draws adjusted (named)."""


@dataclass(frozen=True)
class AssetPart:
    """One draw: a triangle mesh with one material, placed by ``matrix`` (4 x 4, model to
    world, column vectors). ``normals`` says where the normals came from."""

    mesh: Mesh
    material: Material
    matrix: npt.NDArray[np.float64]
    name: str
    normals: str = "file"
    two_sided: bool | None = None
    material_name: str = ""


@dataclass(frozen=True)
class AssetCamera:
    """A camera as the file sets it: ``matrix`` camera to world (looking along -z, +y up),
    ``yfov`` degrees; ``zfar`` None where the file leaves it infinite; ``aspect`` width
    over height where the file gives one; orthographic cameras give ``ymag`` (half height)."""

    matrix: npt.NDArray[np.float64]
    yfov: float
    znear: float
    zfar: float | None
    aspect: float | None = None
    projection: Literal["perspective", "orthographic"] = "perspective"
    ymag: float = 1.0
    name: str = "camera"


@dataclass
class Asset:
    """A mesh file's content (see the module docstring)."""

    path: str
    format: str
    parts: list[AssetPart] = field(default_factory=list)
    cameras: list[AssetCamera] = field(default_factory=list)
    lights: list[Light] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    # name -> the file's own values, as `pyshade info` prints them
    materials: dict[str, dict[str, object]] = field(default_factory=dict)

    def skip(self, what: str) -> None:
        """Record and warn about content not drawn (or drawn adjusted)."""
        message = f"{self.path}: {what}"
        self.notes.append(what)
        warnings.warn(message, AssetWarning, stacklevel=3)

    @property
    def triangle_count(self) -> int:
        return sum(part.mesh.triangle_count for part in self.parts)

    def world_bounds(self) -> npt.NDArray[np.float64]:
        """(2, 3) low and high corner of every part's box in world space."""
        corners = []
        for part in self.parts:
            low, high = part.mesh.bounds
            box = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                            for z in (low[2], high[2])])
            world = box @ part.matrix[:3, :3].T + part.matrix[:3, 3]
            corners += [world.min(axis=0), world.max(axis=0)]
        stacked = np.array(corners)
        return np.array([stacked.min(axis=0), stacked.max(axis=0)])
