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
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from ..errors import MeshError
from .mesh_origin import ZERO, Origin, recentred

if TYPE_CHECKING:
    from .model import Scene

BUILTIN_SHAPES = ("sphere", "cube", "plane", "torus")
# The built-in model formats; pyshade.scene.assets.model_suffixes() is every registered one.
MESH_SUFFIXES = (".obj", ".ply", ".stl", ".glb", ".gltf", ".off", ".dae", ".urdf")
# Where a file has no normals: edges sharper than this (degrees) stay sharp.
DEFAULT_CREASE_ANGLE = 30.0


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

    ``positions`` are stored relative to ``origin`` (float64, the mesh's own coordinates
    of its stored (0, 0, 0)): a vertex is at ``positions[i] + origin``. With ``origin``
    None it is chosen by :func:`pyshade.scene.mesh_origin.mesh_origin` from the positions
    as given, in float64 before the cast to float32: (0, 0, 0) unless the mesh lies
    farther than 256 times its size from (0, 0, 0), then the centre of its box. Every
    model matrix built for the stored positions carries it (``SceneObject.model_matrix``).
    """

    __slots__ = ("bounds", "closed", "colors", "faces", "key", "name", "normals", "origin",
                 "positions", "shape", "uvs")

    def __init__(self, positions: npt.ArrayLike, normals: npt.ArrayLike, faces: npt.ArrayLike,
                 name: str = "mesh", shape: Shape | None = None,
                 uvs: npt.ArrayLike | None = None, closed: bool = False,
                 colors: npt.ArrayLike | None = None,
                 origin: npt.ArrayLike | None = None) -> None:
        self.name = name
        # A closed surface wound counter-clockwise seen from outside: from outside it, its
        # back faces are always behind its front faces (pyshade.plan.culling may skip them).
        self.closed = closed
        # The exact surface a built-in shape tessellates (None for meshes from files).
        self.shape = shape
        self.positions: npt.NDArray[np.float32]
        self.origin: Origin
        self.positions, self.origin = _stored_positions(positions, origin, name)
        self.normals: npt.NDArray[np.float32] = np.array(normals, dtype=np.float32)
        self.faces: npt.NDArray[np.uint32] = np.array(faces, dtype=np.uint32)
        # Texture coordinates (N, 2), (0, 0) at the texture's bottom left; None if untextured.
        self.uvs: npt.NDArray[np.float32] | None = (
            None if uvs is None else np.array(uvs, dtype=np.float32))
        validate_arrays(self.positions, self.normals, self.faces, name)
        if self.uvs is not None and (self.uvs.shape != (len(self.positions), 2)
                                     or not np.isfinite(self.uvs).all()):
            raise MeshError(f"mesh {name!r}: texture coordinates must be finite, one (u, v) per "
                            f"vertex; got shape {self.uvs.shape}")
        # Vertex colours (N, 4), linear RGBA in [0, 1]: RGB multiplies rho_a and rho_d, A the
        # opacity, interpolated like any attribute; None where the file has none.
        self.colors: npt.NDArray[np.float32] | None = (
            None if colors is None else np.array(colors, dtype=np.float32))
        if self.colors is not None and (
                self.colors.shape != (len(self.positions), 4)
                or not np.isfinite(self.colors).all()
                or self.colors.min(initial=0.0) < 0.0 or self.colors.max(initial=0.0) > 1.0):
            raise MeshError(f"mesh {name!r}: vertex colours must be one RGBA in [0, 1] per "
                            f"vertex; got shape {self.colors.shape}")
        # (2, 3) bounding box in the mesh's own coordinates (the stored positions' box
        # moved by origin), low and high corner (positions are read-only).
        self.bounds: npt.NDArray[np.float64] = np.array(
            [self.positions.min(axis=0), self.positions.max(axis=0)], np.float64) \
            if len(self.positions) else np.zeros((2, 3))
        if self.origin != ZERO:
            self.bounds += np.asarray(self.origin, np.float64)
        digest = hashlib.blake2b(digest_size=16)
        arrays = [self.positions, self.normals, self.faces]
        if self.uvs is not None:
            arrays.append(self.uvs)
        if self.colors is not None:
            digest.update(b"colors")
            arrays.append(self.colors)
        if self.origin != ZERO:  # a mesh at (0, 0, 0) keeps the key it always had
            digest.update(b"origin" + np.asarray(self.origin, np.float64).tobytes())
        for array in arrays:
            array.flags.writeable = False
            digest.update(array.tobytes())
        self.key: str = digest.hexdigest()

    def __repr__(self) -> str:
        return (f"Mesh({self.name!r}, {self.positions.shape[0]} vertices, "
                f"{self.triangle_count} triangles)")

    @property
    def triangle_count(self) -> int:
        return int(self.faces.shape[0])

    def float64_positions(self) -> npt.NDArray[np.float64]:
        """The vertices in the mesh's own coordinates, float64: positions + origin (a new
        array)."""
        positions: npt.NDArray[np.float64] = self.positions.astype(np.float64)
        if self.origin != ZERO:
            positions += np.asarray(self.origin, np.float64)
        return positions


def _stored_positions(positions: npt.ArrayLike, origin: npt.ArrayLike | None, name: str
                      ) -> tuple[npt.NDArray[np.float32], Origin]:
    """(float32 positions as stored, their origin): positions in the mesh's own coordinates
    recentred when far (``origin`` None), or already relative to the given ``origin``."""
    if origin is not None:
        values = np.asarray(origin, np.float64)
        if values.shape != (3,) or not np.isfinite(values).all():
            raise MeshError(f"mesh {name!r}: origin must be 3 finite numbers, got {origin!r}")
        given_origin = (float(values[0]), float(values[1]), float(values[2]))
        return np.array(positions, dtype=np.float32), given_origin
    # The subtraction in float64, then float32: the digits a far mesh would lose.
    relative, chosen = recentred(np.asarray(positions, dtype=np.float64))
    return relative.astype(np.float32), chosen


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


def check_texture_coordinates(scene: Scene) -> None:
    """Every object that samples a texture has texture coordinates to sample it by (its
    mesh's own, or a built-in shape's :func:`with_uvs`); else a MeshError naming the scene,
    the object's key, its mesh and the map that needs them. Unlit wireframe edges sample
    none."""
    from .model.material import TEXTURE_FIELDS

    for index, obj in enumerate(scene.objects):
        maps = [name for name in TEXTURE_FIELDS if getattr(obj.material, name) is not None]
        edges = obj.shading == "wireframe" and not obj.lit_edges
        if maps and not edges and obj.mesh.uvs is None and obj.mesh.shape is None:
            key = f"objects[{index}]"
            raise MeshError(f"{scene.source}: {key}.mesh: mesh {obj.mesh.name!r} has no "
                            f"texture coordinates, which {key}.material.{maps[0]} needs; "
                            f"export the mesh with UVs, or remove the {maps[0]}")


@lru_cache(maxsize=64)
def with_uvs(mesh: Mesh) -> Mesh:
    """The mesh with texture coordinates: a file's own, or for a built-in shape its natural
    parameterisation, every triangle with its own three vertices so seams stay sharp.

    sphere: u = longitude / 2 pi (0 on +z, growing toward +x), v = 1 at the north pole;
    torus: u around the axis as the sphere, v around the tube; cube: each face [0, 1]^2;
    plane: u along +x, v along -z, each [0, 1] over the plane.
    """
    if mesh.uvs is not None:
        return mesh
    shape = mesh.shape
    if shape is None:
        raise MeshError(f"mesh {mesh.name!r} has no texture coordinates; export it with UVs")
    corners = mesh.faces.reshape(-1)
    p = mesh.float64_positions()[corners]
    if shape.kind in ("sphere", "torus"):
        u = (np.arctan2(p[:, 0], p[:, 2]) / (2 * np.pi)) % 1.0
        if shape.kind == "sphere":
            v = 1.0 - np.arccos(np.clip(p[:, 1] / shape.size[0], -1.0, 1.0)) / np.pi
        else:
            radial = np.hypot(p[:, 0], p[:, 2]) - shape.size[0]
            v = (np.arctan2(p[:, 1], radial) / (2 * np.pi)) % 1.0
        uv = np.stack([u, v], axis=1).reshape(-1, 3, 2)
        for axis in ((0,) if shape.kind == "sphere" else (0, 1)):
            values = uv[:, :, axis]
            seam = values.max(axis=1) - values.min(axis=1) > 0.5
            values[seam] = np.where(values[seam] < 0.5, values[seam] + 1.0, values[seam])
        if shape.kind == "sphere":  # a pole corner takes the mean u of its triangle's others
            at_pole = np.abs(np.abs(p[:, 1]) - shape.size[0]) < 1e-6 * shape.size[0]
            at_pole = at_pole.reshape(-1, 3)
            for corner in range(3):
                others = [c for c in range(3) if c != corner]
                rows = at_pole[:, corner]
                uv[rows, corner, 0] = uv[rows][:, others, 0].mean(axis=1)
        uvs = uv.reshape(-1, 2)
    elif shape.kind == "cube":
        n = mesh.normals.astype(np.float64)[corners]
        axis = np.argmax(np.abs(n), axis=1)
        half = shape.size[0] / 2
        a = np.where(axis == 0, p[:, 2] * -np.sign(n[:, 0]), p[:, 0] * np.where(
            axis == 2, np.sign(n[:, 2]), 1.0))
        b = np.where(axis == 1, -p[:, 2] * np.sign(n[:, 1]), p[:, 1])
        uvs = np.stack([a / (2 * half) + 0.5, b / (2 * half) + 0.5], axis=1)
    else:  # plane
        uvs = np.stack([p[:, 0] / shape.size[0] + 0.5, 0.5 - p[:, 2] / shape.size[1]], axis=1)
    colors = None if mesh.colors is None else mesh.colors[corners]
    return Mesh(mesh.positions[corners], mesh.normals[corners],
                np.arange(len(corners)).reshape(-1, 3), f"{mesh.name} with uvs", shape, uvs,
                closed=mesh.closed, colors=colors, origin=mesh.origin)


def _grid_faces(rows: int, columns: int, wrap_columns: bool) -> npt.NDArray[np.int64]:
    """Two triangles per cell of a rows x columns vertex grid (indices row * columns + col),
    counter-clockwise when rows run along +v and columns along +u of a right-handed (u, v)."""
    r, c = np.meshgrid(np.arange(rows - 1), np.arange(columns if wrap_columns else columns - 1),
                       indexing="ij")
    a = r * columns + c
    b = r * columns + (c + 1) % columns
    d = (r + 1) * columns + c
    e = (r + 1) * columns + (c + 1) % columns
    return np.concatenate([np.stack([a, b, e], -1).reshape(-1, 3),
                           np.stack([a, e, d], -1).reshape(-1, 3)])


@lru_cache(maxsize=64)
def sphere(radius: float = 1.0, segments: tuple[int, int] = (64, 32)) -> Mesh:
    """A UV sphere at the origin, poles on the y axis, ``segments`` = (longitude sections,
    latitude bands).

    2 * lon * (lat - 1) triangles (the pole bands are fans); normals are exact
    (position / radius). Generated with NumPy (trimesh's generator costs its 0.8 s import
    on every first frame).
    """
    longitude, latitude = segments
    theta = np.linspace(0.0, np.pi, latitude + 1)[1:-1]          # inner rings, top down
    phi = np.linspace(0.0, 2 * np.pi, longitude, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    rings = np.stack([np.sin(t) * np.sin(p), np.cos(t), np.sin(t) * np.cos(p)], -1).reshape(-1, 3)
    positions = np.vstack([[0.0, 1.0, 0.0], rings, [0.0, -1.0, 0.0]]) * radius
    bands = _grid_faces(latitude - 1, longitude, wrap_columns=True) + 1
    j = np.arange(longitude)
    top = np.stack([np.zeros_like(j), 1 + j, 1 + (j + 1) % longitude], -1)
    bottom_pole = len(positions) - 1
    last = 1 + (latitude - 2) * longitude
    bottom = np.stack([np.full_like(j, bottom_pole), last + (j + 1) % longitude, last + j], -1)
    # Counter-clockwise seen from outside (the grid's cells run the other way round).
    faces = np.concatenate([top, bands[:, [0, 2, 1]], bottom])
    return Mesh(positions, positions / radius, faces, f"sphere(r={radius}, {longitude}x{latitude})",
                Shape("sphere", (radius,), (longitude, latitude)), closed=True)


@lru_cache(maxsize=64)
def torus(major_radius: float = 1.0, minor_radius: float = 0.35,
          segments: tuple[int, int] = (64, 32)) -> Mesh:
    """A torus around the y axis, ``segments`` = (sections around, sections of the tube);
    normals are exact (away from the tube's centre line)."""
    around, tube = segments
    u = np.linspace(0.0, 2 * np.pi, around, endpoint=False)
    v = np.linspace(0.0, 2 * np.pi, tube, endpoint=False)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    ring = np.stack([np.sin(uu), np.zeros_like(uu), np.cos(uu)], -1)
    normals = ring * np.cos(vv)[..., None] + np.array([0.0, 1.0, 0.0]) * np.sin(vv)[..., None]
    positions = major_radius * ring + minor_radius * normals
    faces = _grid_faces(around + 1, tube, wrap_columns=True)
    # The last row of cells wraps to the first ring; wound counter-clockwise outside.
    faces = (faces % (around * tube))[:, [0, 2, 1]]
    return Mesh(positions.reshape(-1, 3), normals.reshape(-1, 3), faces,
                f"torus(R={major_radius}, r={minor_radius})",
                Shape("torus", (major_radius, minor_radius), segments), closed=True)


@lru_cache(maxsize=64)
def cube(size: float = 1.0) -> Mesh:
    """An axis-aligned cube of edge ``size`` centred at the origin, one normal per face."""
    corners = []
    for axis in range(3):
        for sign in (1.0, -1.0):
            normal = np.zeros(3)
            normal[axis] = sign
            u = np.roll(np.array([0.0, 1.0, 0.0]), axis) * sign
            w = np.cross(normal, u)
            quad = [normal + (-u - w), normal + (u - w), normal + (u + w), normal + (-u + w)]
            # (a, b, c), (a, c, d): counter-clockwise seen from outside (along -normal)
            order = [0, 1, 2, 0, 2, 3] if np.dot(np.cross(quad[1] - quad[0], quad[2] - quad[0]),
                                                 normal) > 0 else [0, 2, 1, 0, 3, 2]
            corners += [(quad[i], normal) for i in order]
    positions = np.array([c[0] for c in corners]) * size / 2
    normals = np.array([c[1] for c in corners])
    return Mesh(positions, normals, np.arange(len(positions)).reshape(-1, 3), f"cube({size})",
                Shape("cube", (size,)), closed=True)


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


def load_mesh(path: str | Path, crease_angle: float = DEFAULT_CREASE_ANGLE) -> Mesh:
    """One mesh of an OBJ/glTF/PLY/STL/OFF file, read by :func:`pyshade.scene.assets.load_asset`
    (normals as the file gives them, else crease-angle ones). A file of several parts
    (materials, glTF primitives) is joined into one mesh, each part placed by its node;
    texture coordinates and vertex colours are kept where every part has them. Use
    :func:`pyshade.scene.assets.load_asset` for the parts and their materials."""
    from .assets import load_asset

    asset = load_asset(path, crease_angle)
    parts = asset.parts
    if len(parts) == 1 and np.array_equal(parts[0].matrix, np.eye(4)):
        return parts[0].mesh
    positions, normals, faces, uvs, colors = [], [], [], [], []
    offset = 0
    for part in parts:
        m = part.matrix
        positions.append(part.mesh.float64_positions() @ m[:3, :3].T + m[:3, 3])
        normal_matrix = np.linalg.inv(m[:3, :3]).T
        normals.append(part.mesh.normals.astype(np.float64) @ normal_matrix.T)
        faces.append(part.mesh.faces.astype(np.int64) + offset)
        offset += len(part.mesh.positions)
        uvs.append(part.mesh.uvs)
        colors.append(part.mesh.colors)
    n = np.concatenate(normals)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
    return Mesh(np.concatenate(positions), n, np.concatenate(faces), Path(path).name,
                uvs=None if any(u is None for u in uvs) else np.concatenate(uvs),  # type: ignore[arg-type]
                colors=None if any(c is None for c in colors) else np.concatenate(colors),  # type: ignore[arg-type]
                closed=all(part.mesh.closed for part in parts) and len(parts) == 1)
