"""Meshes with random vertex colours, for the tests of vertex colours and of what combines
with them (material maps, transparency)."""

from __future__ import annotations

import numpy as np

from pyshade.scene import meshes


def coloured(mesh: meshes.Mesh, seed: int = 3, alpha: float | None = 1.0) -> meshes.Mesh:
    """``mesh`` with random vertex colours (and random alpha where ``alpha`` is None)."""
    rng = np.random.default_rng(seed)
    n = len(mesh.positions)
    rgba = np.hstack([rng.uniform(0.05, 1.0, (n, 3)),
                      rng.uniform(0.2, 1.0, (n, 1)) if alpha is None else np.full((n, 1), alpha)])
    return meshes.Mesh(mesh.positions, mesh.normals, mesh.faces, "coloured", mesh.shape,
                       mesh.uvs, mesh.closed, colors=rgba)
