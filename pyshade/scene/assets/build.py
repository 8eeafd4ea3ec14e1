"""From a file's arrays to a :class:`~pyshade.scene.meshes.Mesh`: normals as the file gives them,
else crease-angle normals (see :mod:`.normals`); polygons fanned into triangles; bad
normals recomputed and faces of no area dropped (:mod:`.repairs`)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ...errors import MeshError
from ..mesh_origin import ZERO, Origin, recentred
from ..meshes import Mesh
from .normals import DEFAULT_CREASE_ANGLE, closed_surface, crease_normals, face_normals, weld
from .repairs import bad_normals, drop_degenerate, note, repaired_normals


def fan(polygon_sizes: npt.NDArray[np.int64]) -> tuple[npt.NDArray[np.int64],
                                                         npt.NDArray[np.int64]]:
    """Triangles (as indices into the flat corner list) of polygons with these corner
    counts, each fanned from its first corner: (a, b, c), (a, c, d), ...; and the polygon
    of each triangle."""
    sizes = np.asarray(polygon_sizes, np.int64)
    starts = np.cumsum(sizes) - sizes
    count = np.maximum(sizes - 2, 0)
    polygon = np.repeat(np.arange(len(sizes)), count)
    k = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
    first = starts[polygon]
    return np.stack([first, first + k + 1, first + k + 2], axis=1), polygon


def indexed_mesh(name: str, positions: npt.ArrayLike, faces: npt.ArrayLike,
                 normals: npt.ArrayLike | None = None, uvs: npt.ArrayLike | None = None,
                 colors: npt.ArrayLike | None = None,
                 crease_angle: float = DEFAULT_CREASE_ANGLE, origin: Origin = ZERO
                 ) -> tuple[Mesh, str]:
    """The mesh, and where its normals came from ("file" or "computed, crease N deg").

    ``positions`` are relative to ``origin``; with the zero origin, a mesh far from it is
    recentred here (:func:`pyshade.scene.mesh_origin.recentred`), in float64 before
    welding and normals, which work in float32 and would merge a far mesh's vertices."""
    p = np.asarray(positions, np.float64)
    f = np.asarray(faces, np.int64)
    if len(f) == 0 or len(p) == 0:
        raise MeshError(f"{name}: holds no triangles")
    if int(f.max()) >= len(p) or int(f.min()) < 0:
        raise MeshError(f"{name}: a face refers to vertex {int(f.max())} but there are "
                        f"{len(p)} vertices")
    bad = np.flatnonzero(~np.isfinite(p).all(axis=1))
    if bad.size:
        raise MeshError(f"{name}: {bad.size} vertex position(s) are NaN or infinite (first at "
                        f"vertex {int(bad[0])}); repair the file before rendering")
    if origin == ZERO:
        p, origin = recentred(p)
    f = f[drop_degenerate(name, p, f)]
    if len(f) == 0:
        raise MeshError(f"{name}: holds no triangles of any area (every face is degenerate)")
    welded = weld(p)
    if normals is not None:
        closed = closed_surface(p, f, welded)
        broken = int(bad_normals(normals).sum())
        n = repaired_normals(name, p, f, normals) if broken else normals
        how = f"file ({broken} bad one(s) recomputed from the faces)" if broken else "file"
        return Mesh(p, n, f, name, uvs=uvs, colors=colors, closed=closed, origin=origin), how
    unit, weights, volume6 = face_normals(p, f)
    closed = closed_surface(p, f, welded, volume6)
    p, n, f, source = crease_normals(p, f, crease_angle, welded, (unit, weights))
    del unit, weights
    uv = None if uvs is None else np.asarray(uvs)[source]
    colour = None if colors is None else np.asarray(colors)[source]
    return (Mesh(p, n, f, name, uvs=uv, colors=colour, closed=closed, origin=origin),
            f"computed (crease angle {crease_angle:g} deg)")


def corner_mesh(name: str, corner_keys: npt.NDArray[np.int64], positions: npt.ArrayLike,
                normals: npt.ArrayLike | None, uvs: npt.ArrayLike | None,
                colors: npt.ArrayLike | None, crease_angle: float = DEFAULT_CREASE_ANGLE
                ) -> tuple[Mesh, str]:
    """A mesh from triangles whose corners index positions, normals and UVs separately.

    ``corner_keys``: (3 F, 3) index of each corner's position, normal (-1: none) and UV
    (-1: none). Corners with equal triples share a vertex; a corner without a normal takes
    the crease-angle normal at its position.
    """
    corner_keys = np.array(corner_keys, np.int64)
    if normals is not None and np.size(normals):
        # A NaN, infinite or zero file normal counts as none: the corner gets the
        # crease-angle normal at its position, as a corner without one does.
        given = corner_keys[:, 1] >= 0
        broken = given & bad_normals(normals)[np.maximum(corner_keys[:, 1], 0)]
        if broken.any():
            note(f"{name}: {int(np.unique(corner_keys[broken, 1]).size)} normal(s) NaN, "
                 "infinite or zero: recomputed from the faces")
            corner_keys[broken, 1] = -1
    keys, corner_vertex = np.unique(corner_keys, axis=0, return_inverse=True)
    corner_vertex = corner_vertex.reshape(-1)
    faces = corner_vertex.reshape(-1, 3)
    p = np.asarray(positions, np.float64)[keys[:, 0]]
    # Relative to a far mesh's centre before any step in float32 (see indexed_mesh).
    p, origin = recentred(p)
    faces = faces[drop_degenerate(name, p, faces)]
    if len(faces) == 0:
        raise MeshError(f"{name}: holds no triangles of any area (every face is degenerate)")
    uv = None
    if uvs is not None and (keys[:, 2] >= 0).any():
        uv_rows = np.asarray(uvs, np.float64)
        uv = np.where((keys[:, 2] >= 0)[:, None], uv_rows[np.maximum(keys[:, 2], 0)], 0.0)
    colour = None if colors is None else np.asarray(colors)[keys[:, 0]]
    has = keys[:, 1] >= 0
    if normals is not None and has.all():
        return indexed_mesh(name, p, faces, np.asarray(normals)[keys[:, 1]], uv, colour,
                            origin=origin)
    mesh, how = indexed_mesh(name, p, faces, None, uv, colour, crease_angle, origin)
    if normals is None or not has.any():
        return mesh, how
    _, n, _, source = crease_normals(p, faces, crease_angle)
    n = np.where(has[source][:, None], np.asarray(normals, np.float64)[
        np.maximum(keys[source, 1], 0)], n)
    return (Mesh(mesh.positions, n, mesh.faces, name, uvs=mesh.uvs, colors=mesh.colors,
                 closed=mesh.closed, origin=mesh.origin),
            f"file where given, else {how}")
