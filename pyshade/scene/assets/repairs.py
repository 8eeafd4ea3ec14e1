"""Repairs, not refusals, for what files get wrong: normals that are NaN, infinite or zero
are recomputed from the faces, and faces of no area are dropped, where every viewer
(pyrender, trimesh, three.js) draws the rest of the file. A Mesh built in code stays
strict (:class:`~pyshade.scene.meshes.Mesh` refuses non-finite values).

Each repair is noted once per mesh: inside :func:`collecting` (how
:func:`~pyshade.scene.assets.load_asset` reads a file) the notes go to the Asset, so
``pyshade info`` lists them and a warning names each; elsewhere (the trimesh route) each
is an :class:`~.asset.AssetWarning` at once.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

import numpy as np
import numpy.typing as npt

from .asset import AssetWarning
from .normals import face_normals, weld

_notes: ContextVar[list[str] | None] = ContextVar("pyshade_repair_notes", default=None)

I64 = npt.NDArray[np.int64]
F64 = npt.NDArray[np.float64]


@contextmanager
def collecting() -> Iterator[list[str]]:
    """Gather the repairs made while the block runs into the list it yields."""
    notes: list[str] = []
    token = _notes.set(notes)
    try:
        yield notes
    finally:
        _notes.reset(token)


def note(what: str) -> None:
    """Record a repair (see the module docstring)."""
    notes = _notes.get()
    if notes is None:
        warnings.warn(what, AssetWarning, stacklevel=3)
    else:
        notes.append(what)


def drop_degenerate(name: str, positions: F64, faces: I64) -> npt.NDArray[np.bool_]:
    """Which faces to keep: those with three distinct corners and an area above zero,
    |(p1 - p0) x (p2 - p0)| != 0 in float64. A face of no area covers no pixel and has no
    normal, so dropping it changes no image; it is noted with the count."""
    p0, p1, p2 = (positions[faces[:, i]] for i in range(3))
    area2 = np.linalg.norm(np.cross(p1 - p0, p2 - p0), axis=1)
    repeated = (faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2]) \
        | (faces[:, 0] == faces[:, 2])
    # A NaN area (a NaN position) is not "no area": the position check refuses it by name.
    keep: npt.NDArray[np.bool_] = ~repeated & (area2 != 0)
    dropped = int((~keep).sum())
    if dropped:
        note(f"{name}: {dropped} degenerate face(s) (repeated corners or no area) dropped")
    return keep


def bad_normals(normals: npt.ArrayLike) -> npt.NDArray[np.bool_]:
    """Rows that cannot be a normal: any component NaN or infinite, or length zero."""
    n = np.asarray(normals, np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        length = np.sqrt(np.einsum("ij,ij->i", n, n))
    result: npt.NDArray[np.bool_] = ~np.isfinite(n).all(axis=1) | ~(length > 0) \
        | ~np.isfinite(length)
    return result


def repaired_normals(name: str, positions: F64, faces: I64, normals: npt.ArrayLike) -> F64:
    """The file's normals with each bad one (:func:`bad_normals`) replaced by the
    normalised sum of the unit normals of the faces around its point (positions welded),
    weighted by area x corner angle, the rule computed normals follow without creases;
    (0, 0, 1) where no face of any area reaches the point (such a vertex draws nothing)."""
    n = np.array(normals, np.float64)
    bad = bad_normals(n)
    if not bad.any():
        return n
    welded, count = weld(positions)
    unit, weights, _ = face_normals(positions, faces)
    summed = np.zeros((count, 3))
    for corner in range(3):
        np.add.at(summed, welded[faces[:, corner]],
                  unit.astype(np.float64) * weights[:, corner, None])
    length = np.linalg.norm(summed, axis=1, keepdims=True)
    smooth = np.divide(summed, length, out=np.tile([0.0, 0.0, 1.0], (count, 1)),
                       where=length > 0)
    n[bad] = smooth[welded[bad]]
    note(f"{name}: {int(bad.sum())} of {len(n)} normal(s) NaN, infinite or zero: recomputed "
         "from the faces")
    return n
