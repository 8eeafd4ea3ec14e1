"""URDF's cylinder in its URDF frame: along z, of ``radius`` and ``length``, centred at the
origin (boxes and spheres are pyshade's cube and sphere, scaled)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..meshes import Mesh

CYLINDER_SECTIONS = 48


@lru_cache(maxsize=64)
def cylinder_mesh(radius: float, length: float, sections: int = CYLINDER_SECTIONS) -> Mesh:
    """A closed cylinder about z: the side with radial normals (smooth), two caps with
    axial normals (flat); counter-clockwise seen from outside."""
    angle = np.linspace(0.0, 2 * np.pi, sections, endpoint=False)
    ring = np.stack([np.cos(angle), np.sin(angle), np.zeros(sections)], axis=1)
    half = length / 2
    side = np.concatenate([ring * radius + [0, 0, -half], ring * radius + [0, 0, half]])
    side_normals = np.concatenate([ring, ring])
    j = np.arange(sections)
    k = (j + 1) % sections
    side_faces = np.concatenate([np.stack([j, k, sections + k], 1),
                                 np.stack([j, sections + k, sections + j], 1)])
    top_centre, bottom_centre = 2 * sections, 2 * sections + 1 + sections
    top = np.vstack([[0, 0, half], ring * radius + [0, 0, half]])
    bottom = np.vstack([[0, 0, -half], ring * radius + [0, 0, -half]])
    top_faces = np.stack([np.full(sections, top_centre), top_centre + 1 + j,
                          top_centre + 1 + k], 1)
    bottom_faces = np.stack([np.full(sections, bottom_centre), bottom_centre + 1 + k,
                             bottom_centre + 1 + j], 1)
    positions = np.concatenate([side, top, bottom])
    normals = np.concatenate([side_normals, np.tile([0.0, 0, 1], (sections + 1, 1)),
                              np.tile([0.0, 0, -1], (sections + 1, 1))])
    faces = np.concatenate([side_faces, top_faces, bottom_faces])
    return Mesh(positions, normals, faces, f"cylinder(r={radius}, l={length})", closed=True)
