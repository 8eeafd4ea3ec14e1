"""Smooth vertex normals with a crease angle, for files that carry no normals.

Positions are welded first (equal coordinates are one point, so a UV seam or an STL's
unshared corners do not split the surface). At each welded point p, a corner of face f
gets

    n(corner) = normalize( sum over faces g at p with angle(n_f, n_g) < crease of
                           area_g * angle_g(p) * n_g )

(area x corner-angle weights), so edges sharper than the crease angle stay sharp and
everything smoother is smooth. Corners whose normals differ get their own vertices.

Fast path: a point where every adjacent face normal lies within crease / 2 of the point's
weighted mean has all pairs within the crease angle (triangle inequality on the sphere),
so all its corners share that mean, as the formula gives; only the other points are
worked pair by pair.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from ..meshes import DEFAULT_CREASE_ANGLE

__all__ = ["DEFAULT_CREASE_ANGLE", "crease_normals", "weld"]

F64 = npt.NDArray[np.float64]
I64 = npt.NDArray[np.int64]


def weld(positions: npt.NDArray[np.floating]) -> tuple[I64, int]:
    """Index of each vertex's welded point (equal coordinates, bit for bit) and their count."""
    p = np.ascontiguousarray(positions, dtype=np.float32)
    p = p + np.float32(0.0)  # -0.0 and 0.0 are one point
    keys = p.view(np.dtype((np.void, 12))).reshape(-1)
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    return inverse.reshape(-1).astype(np.int64), len(first)


def face_normals(positions: F64, faces: I64) -> tuple[F64, F64]:
    """Unit face normals (0 for degenerate faces) and (F, 3) corner weights area x angle."""
    p0, p1, p2 = (positions[faces[:, i]] for i in range(3))
    cross = np.cross(p1 - p0, p2 - p0)
    double_area = np.linalg.norm(cross, axis=1)
    unit = np.divide(cross, double_area[:, None], out=np.zeros_like(cross),
                     where=double_area[:, None] > 0)
    weights = np.empty((len(faces), 3))
    for corner, (a, b, c) in enumerate(((p0, p1, p2), (p1, p2, p0), (p2, p0, p1))):
        e1, e2 = b - a, c - a
        lengths = np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1)
        cosine = np.divide(np.einsum("ij,ij->i", e1, e2), lengths, out=np.ones(len(faces)),
                           where=lengths > 0)
        weights[:, corner] = np.arccos(np.clip(cosine, -1.0, 1.0)) * double_area * 0.5
    return unit, weights


def crease_normals(positions: npt.ArrayLike, faces: npt.ArrayLike,
                   crease_angle: float = DEFAULT_CREASE_ANGLE
                   ) -> tuple[F64, F64, I64, I64]:
    """(positions, normals, faces, source) of the mesh with crease-angle normals.

    ``source[i]`` is the input vertex that output vertex i copies (its UVs, colours).
    """
    p = np.asarray(positions, np.float64)
    f = np.asarray(faces, np.int64)
    point, count = weld(p)
    pf = point[f]                                   # (F, 3) welded point of each corner
    unit, weights = face_normals(p, f)
    corner_point = pf.reshape(-1)
    corner_face = np.repeat(np.arange(len(f)), 3)
    corner_weight = weights.reshape(-1)
    contribution = unit[corner_face] * corner_weight[:, None]
    summed = np.stack([np.bincount(corner_point, contribution[:, k], minlength=count)
                       for k in range(3)], axis=1)
    length = np.linalg.norm(summed, axis=1, keepdims=True)
    mean = np.divide(summed, length, out=np.zeros_like(summed), where=length > 0)
    half = math.cos(math.radians(min(crease_angle, 180.0)) / 2)
    outside = np.einsum("ij,ij->i", unit[corner_face], mean[corner_point]) < half
    sharp_point = np.bincount(corner_point[outside], minlength=count) > 0
    normals = mean[point]
    sharp_corner = sharp_point[corner_point]
    if not sharp_corner.any():
        return p, normals, f, np.arange(len(p))
    corners = np.flatnonzero(sharp_corner)
    order = corners[np.argsort(corner_point[corners], kind="stable")]
    grouped = corner_point[order]
    starts = np.flatnonzero(np.r_[True, grouped[1:] != grouped[:-1]])
    sizes = np.diff(np.r_[starts, len(order)])
    size_of = np.repeat(sizes, sizes)
    start_of = np.repeat(starts, sizes)
    left = np.repeat(np.arange(len(order)), size_of)           # each corner ...
    offsets = np.arange(len(left)) - np.repeat(np.cumsum(size_of) - size_of, size_of)
    right = np.repeat(start_of, size_of) + offsets              # ... with each at its point
    a, b = corner_face[order[left]], corner_face[order[right]]
    cos_crease = math.cos(math.radians(crease_angle))
    near = np.einsum("ij,ij->i", unit[a], unit[b]) >= cos_crease
    near |= a == b                                               # a face always counts itself
    term = unit[b] * (corner_weight[order[right]] * near)[:, None]
    own = np.stack([np.bincount(left, term[:, k], minlength=len(order)) for k in range(3)], 1)
    own_length = np.linalg.norm(own, axis=1, keepdims=True)
    own = np.divide(own, own_length, out=np.zeros_like(own), where=own_length > 0)
    # Corners of one input vertex with equal normals share one new vertex.
    vertex = f.reshape(-1)[order]
    keys = np.concatenate([vertex[:, None].astype(np.float64), own], axis=1)
    unique, inverse = np.unique(keys, axis=0, return_inverse=True)
    new_faces = f.reshape(-1).copy()
    new_faces[order] = len(p) + inverse.reshape(-1)
    source = np.concatenate([np.arange(len(p)), unique[:, 0].astype(np.int64)])
    all_normals = np.concatenate([normals, unique[:, 1:]])
    # Input vertices only sharp corners used are dropped (they would be unused).
    used = np.zeros(len(source), bool)
    used[new_faces] = True
    renumber = np.cumsum(used) - 1
    return (p[source[used]], all_normals[used], renumber[new_faces].reshape(-1, 3),
            source[used])


def closed_surface(positions: npt.ArrayLike, faces: npt.ArrayLike) -> bool:
    """Whether the triangles close a volume wound counter-clockwise seen from outside:
    over welded points, every directed edge (a, b) appears once and (b, a) once, and the
    signed volume (sum of p0 . (p1 x p2) / 6) is positive. Culling relies on it."""
    p = np.asarray(positions, np.float64)
    point, count = weld(p)
    f = point[np.asarray(faces, np.int64)]
    a = f.reshape(-1)
    b = np.roll(f, -1, axis=1).reshape(-1)
    forward = np.sort(a * count + b)
    if len(forward) > 1 and (forward[1:] == forward[:-1]).any():
        return False
    backward = np.sort(b * count + a)
    if not np.array_equal(forward, backward):
        return False
    p0, p1, p2 = (p[np.asarray(faces, np.int64)[:, i]] for i in range(3))
    return float(np.einsum("ij,ij->", p0, np.cross(p1, p2))) > 0
