"""Smooth vertex normals with a crease angle, for files that carry no normals.

Positions are welded first (equal coordinates are one point, so a UV seam or an STL's
unshared corners do not split the surface). An edge is sharp where its two faces' normals
differ by more than the crease angle (or where it does not join exactly two faces). At a
point p, the corners of the faces around p that can be reached from one another without
crossing a sharp edge form a fan, and each corner of the fan gets

    n = normalize( sum over the fan's faces g of area_g * angle_g(p) * n_g )

(area x corner-angle weights): edges sharper than the crease angle stay sharp, smoother
ones are smooth, as Blender's auto smooth treats them. Corners with different normals get
their own vertices.

Fast path: a point where every adjacent face normal lies within crease / 2 of the point's
weighted mean has every pair of faces within the crease angle (triangle inequality on the
sphere), so none of its edges is sharp and all its corners share that mean; only the
other points' fans are worked out edge by edge.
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
    """Index of each vertex's welded point (equal coordinates, bit for bit) and their count.

    Points are grouped by a 64-bit hash of their float32 bits, then checked against the
    group's first point; a hash collision (never seen) falls back to sorting the bytes."""
    p = np.ascontiguousarray(positions, dtype=np.float32) + np.float32(0.0)  # -0.0 is 0.0
    bits = p.view(np.uint32).astype(np.uint64)
    key = (bits[:, 0] * np.uint64(0x9E3779B97F4A7C15)) ^ (bits[:, 1] * np.uint64(
        0xC2B2AE3D27D4EB4F)) ^ (bits[:, 2] * np.uint64(0x165667B19E3779F9))
    _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    if len(first) == len(p):
        return np.arange(len(p)), len(p)
    if not np.array_equal(p[first[inverse]], p):
        rows = p.view(np.dtype((np.void, 12))).reshape(-1)
        _, first, inverse = np.unique(rows, return_index=True, return_inverse=True)
        inverse = inverse.reshape(-1)
    return inverse.astype(np.int64), len(first)


def face_normals(positions: npt.ArrayLike, faces: I64
                 ) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.float32], float]:
    """Unit face normals (0 for degenerate faces), (F, 3) corner weights area x angle, and
    six times the signed volume, sum p0 . ((p1 - p0) x (p2 - p0)) = sum p0 . (p1 x p2).
    float32, as the meshes are stored (half the memory traffic of float64)."""
    p = np.asarray(positions, np.float32)
    p0, p1, p2 = (p[faces[:, i]] for i in range(3))
    e0, e1, e2 = p1 - p0, p2 - p1, p0 - p2            # the edges leaving each corner
    del p1, p2
    cross = np.empty_like(e0)                          # (p1 - p0) x (p2 - p0) = e2 x e0
    cross[:, 0] = e2[:, 1] * e0[:, 2] - e2[:, 2] * e0[:, 1]
    cross[:, 1] = e2[:, 2] * e0[:, 0] - e2[:, 0] * e0[:, 2]
    cross[:, 2] = e2[:, 0] * e0[:, 1] - e2[:, 1] * e0[:, 0]
    volume6 = float(np.einsum("ij,ij->i", p0, cross).sum(dtype=np.float64))
    del p0
    double_area = np.sqrt(np.einsum("ij,ij->i", cross, cross))
    unit = np.divide(cross, double_area[:, None], out=np.zeros_like(cross),
                     where=double_area[:, None] > 0)
    del cross
    lengths = [np.sqrt(np.einsum("ij,ij->i", e, e)) for e in (e0, e1, e2)]
    weights = np.empty((len(faces), 3), np.float32)
    # The corner at p_k lies between the edge leaving it (e_k) and the one arriving (e_k-1).
    for corner in range(3):
        leaving, arriving = (e0, e1, e2)[corner], (e0, e1, e2)[corner - 1]
        product = lengths[corner] * lengths[corner - 1]
        cosine = np.divide(-np.einsum("ij,ij->i", leaving, arriving), product,
                           out=np.ones(len(faces), np.float32), where=product > 0)
        weights[:, corner] = np.arccos(np.clip(cosine, -1.0, 1.0)) * double_area * 0.5
    return unit, weights, volume6


def signed_volume6(positions: npt.ArrayLike, faces: I64) -> float:
    """Six times the signed volume, sum p0 . (p1 x p2) (see :func:`face_normals`)."""
    p = np.asarray(positions, np.float32)
    p0, p1, p2 = (p[faces[:, i]] for i in range(3))
    cross = np.empty_like(p1)
    cross[:, 0] = p1[:, 1] * p2[:, 2] - p1[:, 2] * p2[:, 1]
    cross[:, 1] = p1[:, 2] * p2[:, 0] - p1[:, 0] * p2[:, 2]
    cross[:, 2] = p1[:, 0] * p2[:, 1] - p1[:, 1] * p2[:, 0]
    return float(np.einsum("ij,ij->i", p0, cross).sum(dtype=np.float64))


def crease_normals(positions: npt.ArrayLike, faces: npt.ArrayLike,
                   crease_angle: float = DEFAULT_CREASE_ANGLE,
                   welded: tuple[I64, int] | None = None,
                   face_data: tuple[npt.NDArray[np.float32], npt.NDArray[np.float32]]
                   | None = None) -> tuple[F64, F64, I64, I64]:
    """(positions, normals, faces, source) of the mesh with crease-angle normals.

    ``source[i]`` is the input vertex that output vertex i copies (its UVs, colours);
    ``welded``: :func:`weld`'s answer and ``face_data`` :func:`face_normals`' unit
    normals and weights for these positions, where already known.
    """
    p = np.asarray(positions, np.float64)
    f = np.asarray(faces, np.int64)
    point, count = welded or weld(p)
    identity = count == len(p)                      # nothing welded: points are vertices
    pf = f if identity else point[f]                # (F, 3) welded point of each corner
    unit, weights = face_data or face_normals(p, f)[:2]
    corner_point = pf.reshape(-1)
    # Per corner column: the face normal weighted by that corner's area x angle.
    summed = np.zeros((count, 3))
    columns = np.ascontiguousarray(unit.T)
    for corner in range(3):
        weight = np.ascontiguousarray(weights[:, corner])
        for axis in range(3):
            summed[:, axis] += np.bincount(pf[:, corner], columns[axis] * weight,
                                           minlength=count)
    length = np.linalg.norm(summed, axis=1, keepdims=True)
    mean = np.divide(summed, length, out=np.zeros_like(summed), where=length > 0)
    del summed
    half = math.cos(math.radians(min(crease_angle, 180.0)) / 2)
    sharp_point = np.zeros(count, bool)
    for corner in range(3):
        outside = np.einsum("ij,ij->i", unit, mean[pf[:, corner]]) < half
        sharp_point[pf[outside, corner]] = True
    normals = mean if identity else mean[point]
    if not sharp_point.any():
        return p, normals, f, np.arange(len(p))
    fan = _fans(pf, unit, sharp_point, math.cos(math.radians(crease_angle)))
    sharp_corner = np.flatnonzero(sharp_point[corner_point])
    label = fan[sharp_corner]
    contribution = unit[sharp_corner // 3] * weights.reshape(-1)[sharp_corner, None]
    fan_sum = np.stack([np.bincount(label, contribution[:, k], minlength=3 * len(f))
                        for k in range(3)], axis=1)
    own = fan_sum[label]
    own_length = np.linalg.norm(own, axis=1, keepdims=True)
    own = np.divide(own, own_length, out=np.zeros_like(own), where=own_length > 0)
    # Corners of one input vertex with equal normals share one new vertex.
    vertex = f.reshape(-1)[sharp_corner]
    keys = np.concatenate([vertex[:, None].astype(np.float64), own], axis=1)
    unique, inverse = np.unique(keys, axis=0, return_inverse=True)
    new_faces = f.reshape(-1).copy()
    new_faces[sharp_corner] = len(p) + inverse.reshape(-1)
    source = np.concatenate([np.arange(len(p)), unique[:, 0].astype(np.int64)])
    all_normals = np.concatenate([normals, unique[:, 1:]])
    # Input vertices only sharp corners used are dropped (they would be unused).
    used = np.zeros(len(source), bool)
    used[new_faces] = True
    renumber = np.cumsum(used) - 1
    return (p[source[used]], all_normals[used], renumber[new_faces].reshape(-1, 3),
            source[used])


def _fans(pf: I64, unit: npt.NDArray[np.floating], sharp_point: npt.NDArray[np.bool_],
          cos_crease: float) -> I64:
    """A label per corner (3 F): corners at one of the ``sharp_point`` points joined by
    smooth edges (two faces, normals within the crease angle) share a label."""
    faces = len(pf)
    a = pf.reshape(-1)
    b = np.roll(pf, -1, axis=1).reshape(-1)
    corner_a = np.arange(3 * faces)
    corner_b = (corner_a // 3) * 3 + (corner_a % 3 + 1) % 3
    touches = sharp_point[a] | sharp_point[b]
    edges = np.flatnonzero(touches)
    count = int(pf.max()) + 1
    key = np.minimum(a[edges], b[edges]) * count + np.maximum(a[edges], b[edges])
    order = np.argsort(key, kind="stable")
    edges, key = edges[order], key[order]
    same = key[1:] == key[:-1]
    # Exactly two faces on the edge: the pair (i, i + 1) with no third beside it.
    lone = same.copy()
    lone[1:] &= ~same[:-1]
    lone[:-1] &= ~same[1:]
    first, second = edges[:-1][lone], edges[1:][lone]
    smooth = np.einsum("ij,ij->i", unit[first // 3], unit[second // 3]) >= cos_crease
    first, second = first[smooth], second[smooth]
    # The corner of the second face at each end point of the first face's edge.
    second_at_a = np.where(a[second] == a[first], second, corner_b[second])
    second_at_b = np.where(a[second] == a[first], corner_b[second], second)
    left = np.concatenate([first, corner_b[first]])
    right = np.concatenate([second_at_a, second_at_b])
    label = np.arange(3 * faces)
    while True:  # propagate the smallest label along the joins (fans are small)
        before = label.copy()
        np.minimum.at(label, left, label[right])
        np.minimum.at(label, right, label[left])
        label = label[label]
        if np.array_equal(label, before):
            return label


def _mix(x: npt.NDArray[np.uint64]) -> npt.NDArray[np.uint64]:
    """splitmix64's finaliser: a well-spread 64-bit hash of each value."""
    x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


def closed_surface(positions: npt.ArrayLike, faces: npt.ArrayLike,
                   welded: tuple[I64, int] | None = None,
                   volume6: float | None = None) -> bool:
    """Whether the triangles close volumes wound counter-clockwise seen from outside, as
    back-face culling needs: over welded points, every directed edge (a, b) occurs as often
    as (b, a) (the oriented surface has no boundary), and the signed volume
    sum p0 . (p1 x p2) / 6 is positive.

    The edge condition is tested as the equality of two multisets by summing a 64-bit
    hash of each edge both ways round (linear in the edge count, no sorting; a surface
    with a boundary passes with probability about 2^-64).
    """
    f = np.asarray(faces, np.int64)
    point, count = welded or weld(np.asarray(positions))
    pf = point[f].astype(np.uint64)
    n = np.uint64(count)
    forward = np.uint64(0)
    backward = np.uint64(0)
    with np.errstate(over="ignore"):
        for k in range(3):
            a, b = pf[:, k], pf[:, (k + 1) % 3]
            forward += _mix(a * n + b).sum(dtype=np.uint64)
            backward += _mix(b * n + a).sum(dtype=np.uint64)
    if forward != backward:
        return False
    if volume6 is None:
        volume6 = signed_volume6(positions, f)
    return volume6 > 0
