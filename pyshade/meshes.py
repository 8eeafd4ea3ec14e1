"""Triangle meshes: the built-in shapes and files loaded with trimesh, validated.

Built-in shapes carry their exact normals (the sphere's normal is its position over the
radius, the torus's points away from the tube's centre line) so shading errors measure
the renderer, not the normal estimate. Flat-sided shapes (cube, plane) have unshared
vertices so each face keeps its own normal.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import numpy.typing as npt
import trimesh

from .errors import MeshError

BUILTIN_SHAPES = ("sphere", "cube", "plane", "torus")
# trimesh revolves about z; pyshade's world is y-up: (x, y, z) -> (x, z, -y) is a rotation
# (determinant 1), so windings and outward normals are kept.
_Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
MESH_SUFFIXES = (".obj", ".ply", ".stl", ".glb", ".gltf", ".off")


@dataclass(frozen=True)
class Shape:
    """The exact surface behind a built-in mesh, so it can be re-tessellated or ray-cast.

    ``kind``: "sphere" (size = (radius,)), "torus" ((major, minor)), "cube" ((edge,)),
    "plane" ((x extent, z extent)); ``segments`` as the shape's function takes them.
    """

    kind: str
    size: tuple[float, ...]
    segments: tuple[int, int] | None = None

    def tessellate(self, segments: tuple[int, int] | None = None) -> Mesh:
        """This shape as a mesh, with ``segments`` (default: its own)."""
        segments = segments or self.segments
        if self.kind == "sphere":
            return sphere(self.size[0], segments or (64, 32))
        if self.kind == "torus":
            return torus(self.size[0], self.size[1], segments or (64, 32))
        if self.kind == "cube":
            return cube(self.size[0])
        return plane((self.size[0], self.size[1]), segments or (1, 1))


class Mesh:
    """Vertex positions and normals (float32, (N, 3)) and triangles (uint32, (M, 3)).

    The arrays are copied, validated (finite, in range) and made read-only; ``key`` is a
    digest of their contents, so equal meshes share GPU buffers.
    """

    __slots__ = ("faces", "key", "name", "normals", "positions", "shape")

    def __init__(self, positions: npt.ArrayLike, normals: npt.ArrayLike, faces: npt.ArrayLike,
                 name: str = "mesh", shape: Shape | None = None) -> None:
        self.name = name
        # The exact surface a built-in shape tessellates (None for meshes from files).
        self.shape = shape
        self.positions: npt.NDArray[np.float32] = np.array(positions, dtype=np.float32)
        self.normals: npt.NDArray[np.float32] = np.array(normals, dtype=np.float32)
        self.faces: npt.NDArray[np.uint32] = np.array(faces, dtype=np.uint32)
        validate_arrays(self.positions, self.normals, self.faces, name)
        digest = hashlib.blake2b(digest_size=16)
        for array in (self.positions, self.normals, self.faces):
            array.flags.writeable = False
            digest.update(array.tobytes())
        self.key: str = digest.hexdigest()

    def __repr__(self) -> str:
        return (f"Mesh({self.name!r}, {self.positions.shape[0]} vertices, "
                f"{self.triangle_count} triangles)")

    @property
    def triangle_count(self) -> int:
        return int(self.faces.shape[0])


def validate_arrays(
    positions: npt.NDArray[np.float32],
    normals: npt.NDArray[np.float32],
    faces: npt.NDArray[np.uint32],
    name: str,
) -> None:
    """Raise :class:`MeshError` for shapes that do not fit or values that are not finite."""
    if positions.ndim != 2 or positions.shape[1] != 3 or positions.shape[0] == 0:
        raise MeshError(f"mesh {name!r}: positions must be a non-empty (N, 3) array, "
                        f"got shape {positions.shape}")
    if normals.shape != positions.shape:
        raise MeshError(f"mesh {name!r}: normals have shape {normals.shape}, positions "
                        f"{positions.shape}; give one normal per vertex")
    if faces.ndim != 2 or faces.shape[1] != 3 or faces.shape[0] == 0:
        raise MeshError(f"mesh {name!r}: faces must be a non-empty (M, 3) array of triangles, "
                        f"got shape {faces.shape}")
    for label, array in (("position", positions), ("normal", normals)):
        bad = np.flatnonzero(~np.isfinite(array).all(axis=1))
        if bad.size:
            raise MeshError(
                f"mesh {name!r}: {bad.size} vertex {label}(s) are NaN or infinite "
                f"(first at vertex {int(bad[0])}: {array[bad[0]].tolist()}); "
                "repair or remove those vertices before rendering"
            )
    if int(faces.max()) >= positions.shape[0]:
        raise MeshError(f"mesh {name!r}: a face refers to vertex {int(faces.max())} but the "
                        f"mesh has {positions.shape[0]} vertices")


def vertex_normals(mesh: trimesh.Trimesh) -> npt.NDArray[np.float64]:
    """The normals stored with the mesh (an OBJ's vn, a PLY's nx ny nz), else area-weighted
    face normals summed per vertex. Computed here rather than by trimesh, whose fast path
    needs SciPy (not a pyshade dependency)."""
    stored = mesh._cache.cache.get("vertex_normals")  # set by loaders that read normals
    if stored is not None and len(stored) == len(mesh.vertices):
        return np.asarray(stored, np.float64)
    vertices = np.asarray(mesh.vertices, np.float64)
    faces = np.asarray(mesh.faces)
    p = vertices[faces]
    weighted = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])  # |cross| = 2 x area
    normals = np.zeros_like(vertices)
    for corner in range(3):
        np.add.at(normals, faces[:, corner], weighted)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    unit: npt.NDArray[np.float64] = np.divide(normals, length, out=np.zeros_like(normals),
                                              where=length > 0)
    return unit


def from_trimesh(mesh: trimesh.Trimesh, name: str) -> Mesh:
    """A pyshade mesh of a trimesh mesh (its normals as :func:`vertex_normals` finds them)."""
    return Mesh(np.asarray(mesh.vertices), vertex_normals(mesh), np.asarray(mesh.faces), name)


def _faceted(mesh: trimesh.Trimesh, name: str, shape: Shape | None = None) -> Mesh:
    """Give every triangle its own vertices so each keeps the exact face normal."""
    faces = np.asarray(mesh.faces)
    positions = np.asarray(mesh.vertices)[faces.reshape(-1)]
    normals = np.repeat(np.asarray(mesh.face_normals), 3, axis=0)
    return Mesh(positions, normals, np.arange(faces.size).reshape(-1, 3), name, shape)


@lru_cache(maxsize=64)
def sphere(radius: float = 1.0, segments: tuple[int, int] = (64, 32)) -> Mesh:
    """A UV sphere at the origin with ``segments`` = (longitude sections, latitude bands).

    It has 2 * lon * (lat - 1) triangles (the pole bands are fans); normals are exact
    (position / radius). Built with trimesh's revolve, which (unlike
    ``trimesh.creation.uv_sphere``) keeps the counts as given.
    """
    longitude, latitude = segments
    theta = np.linspace(0.0, np.pi, num=latitude + 1)
    profile = np.column_stack((np.sin(theta), -np.cos(theta))) * radius
    mesh = trimesh.creation.revolve(linestring=profile, sections=longitude)
    positions = np.asarray(mesh.vertices) @ _Z_UP_TO_Y_UP.T  # poles on the y axis
    return Mesh(positions, positions / radius, np.asarray(mesh.faces),
                f"sphere(r={radius}, {longitude}x{latitude})",
                Shape("sphere", (radius,), (longitude, latitude)))


@lru_cache(maxsize=64)
def torus(major_radius: float = 1.0, minor_radius: float = 0.35,
          segments: tuple[int, int] = (64, 32)) -> Mesh:
    """A torus around the y axis; normals are exact (away from the tube's centre line)."""
    mesh = trimesh.creation.torus(major_radius, minor_radius,
                                  major_sections=segments[0], minor_sections=segments[1])
    positions = np.asarray(mesh.vertices)
    # trimesh builds the torus around z; the ring's centre line is in the xy plane.
    ring = positions.copy()
    ring[:, 2] = 0.0
    ring *= major_radius / np.linalg.norm(ring, axis=1, keepdims=True)
    return Mesh(positions @ _Z_UP_TO_Y_UP.T, (positions - ring) @ _Z_UP_TO_Y_UP.T / minor_radius,
                np.asarray(mesh.faces), f"torus(R={major_radius}, r={minor_radius})",
                Shape("torus", (major_radius, minor_radius), segments))


@lru_cache(maxsize=64)
def cube(size: float = 1.0) -> Mesh:
    """An axis-aligned cube of edge ``size`` centred at the origin, one normal per face."""
    return _faceted(trimesh.creation.box(extents=[size, size, size]), f"cube({size})",
                    Shape("cube", (size,)))


@lru_cache(maxsize=64)
def plane(size: tuple[float, float] = (2.0, 2.0), segments: tuple[int, int] = (1, 1)) -> Mesh:
    """A plane in xz facing +y, ``size`` = (x extent, z extent), split into a grid."""
    nx, nz = segments
    xs = np.linspace(-size[0] / 2, size[0] / 2, nx + 1)
    zs = np.linspace(-size[1] / 2, size[1] / 2, nz + 1)
    gx, gz = np.meshgrid(xs, zs, indexing="xy")
    positions = np.stack([gx.ravel(), np.zeros(gx.size), gz.ravel()], axis=1)
    normals = np.tile([0.0, 1.0, 0.0], (positions.shape[0], 1))
    index = np.arange((nx + 1) * (nz + 1)).reshape(nz + 1, nx + 1)
    a, b = index[:-1, :-1].ravel(), index[:-1, 1:].ravel()
    c, d = index[1:, :-1].ravel(), index[1:, 1:].ravel()
    # Counter-clockwise seen from +y: (a, c, b) and (b, c, d) with z growing toward the viewer.
    faces = np.concatenate([np.stack([a, c, b], 1), np.stack([b, c, d], 1)])
    return Mesh(positions, normals, faces, f"plane({size[0]}x{size[1]})",
                Shape("plane", size, segments))


def load_mesh(path: str | Path) -> Mesh:
    """Load an OBJ/PLY/STL/GLB/... file with trimesh (a scene is merged into one mesh)."""
    path = Path(path)
    if not path.is_file():
        raise MeshError(f"mesh file {str(path)!r} does not exist; check the path (relative "
                        "paths in a scene file are relative to that file)")
    try:
        loaded = trimesh.load(str(path), force="mesh", process=False)
    except Exception as exc:  # trimesh raises many kinds; each means "cannot read this file"
        raise MeshError(f"mesh file {str(path)!r} could not be read by trimesh: "
                        f"{type(exc).__name__}: {exc}") from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise MeshError(f"mesh file {str(path)!r} holds no triangles; export a triangle mesh")
    positions = np.asarray(loaded.vertices, dtype=np.float64)
    bad = np.flatnonzero(~np.isfinite(positions).all(axis=1))
    if bad.size:
        raise MeshError(
            f"mesh file {str(path)!r}: {bad.size} vertex position(s) are NaN or infinite "
            f"(first at vertex {int(bad[0])}); repair the file before rendering"
        )
    return from_trimesh(loaded, path.name)
