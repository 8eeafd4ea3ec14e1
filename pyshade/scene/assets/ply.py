"""Stanford PLY, ASCII and binary: positions, normals (nx ny nz), texture coordinates
(s t, u v, texture_u texture_v, or a face's texcoord list), vertex colours by their
declared type (uchar / 255, ushort / 65535, float as 0-1), polygons fanned; other
elements and properties are reported as skipped.

Binary triangle files are read with one ``numpy.frombuffer`` per element, so a
million-triangle scan loads in about the time of reading its bytes.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from ...errors import MeshError
from ..meshes import Mesh
from .asset import Asset, AssetPart
from .build import corner_mesh, fan, indexed_mesh
from .file_materials import default_material
from .normals import DEFAULT_CREASE_ANGLE

TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2",
         "int16": "i2", "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4",
         "uint": "u4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
         "float64": "f8"}
UV_NAMES = (("s", "t"), ("u", "v"), ("texture_u", "texture_v"), ("texture_s", "texture_t"))


@dataclass
class Property:
    name: str
    type: str
    count_type: str | None = None  # list properties: the count's type


@dataclass
class Element:
    name: str
    count: int
    properties: list[Property]


def _header(path: Path, data: bytes) -> tuple[str, list[Element], int]:
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise MeshError(f"{path}: not a PLY file (no 'ply' ... 'end_header' header)")
    stop = data.index(b"\n", end) + 1
    fmt = ""
    elements: list[Element] = []
    for raw in data[:end].decode("ascii", "replace").splitlines()[1:]:
        words = raw.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format":
            fmt = words[1]
        elif words[0] == "element":
            elements.append(Element(words[1], int(words[2]), []))
        elif words[0] == "property" and elements:
            if words[1] == "list":
                elements[-1].properties.append(Property(words[4], TYPES[words[3]],
                                                        TYPES[words[2]]))
            else:
                elements[-1].properties.append(Property(words[2], TYPES[words[1]]))
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise MeshError(f"{path}: unknown PLY format {fmt!r}")
    return fmt, elements, stop


def _read_binary(data: bytes, offset: int, element: Element, order: str
                 ) -> tuple[dict[str, npt.NDArray[np.generic]], int]:
    """One element's columns; list properties come back as (count, k) arrays when every
    row has k entries, else as a flat array with the counts under name + '#'."""
    if element.count == 0:
        return {p.name: np.zeros(0, p.type) for p in element.properties}, offset
    if all(p.count_type is None for p in element.properties):
        dtype = np.dtype([(p.name, order + p.type) for p in element.properties])
        rows = np.frombuffer(data, dtype, element.count, offset)
        return {p.name: rows[p.name] for p in element.properties}, offset + dtype.itemsize \
            * element.count
    # Try "every list holds as many entries as the first row's".
    guess: list[tuple[str, str] | tuple[str, str, tuple[int]]] = []
    cursor = offset
    for p in element.properties:
        if p.count_type is None:
            guess.append((p.name, order + p.type))
            cursor += np.dtype(p.type).itemsize
        else:
            k = int(np.frombuffer(data, order + p.count_type, 1, cursor)[0])
            guess.append((p.name + "#", order + p.count_type))
            guess.append((p.name, order + p.type, (k,)))
            cursor += np.dtype(p.count_type).itemsize + k * np.dtype(p.type).itemsize
    dtype = np.dtype(guess)  # type: ignore[arg-type]
    if offset + dtype.itemsize * element.count <= len(data):
        rows = np.frombuffer(data, dtype, element.count, offset)
        if all((rows[name] == rows[name][0]).all() for name, *_ in guess if name.endswith("#")):
            return {name: rows[name] for name, *_ in guess}, offset + dtype.itemsize * \
                element.count
    columns: dict[str, list[object]] = {p.name: [] for p in element.properties}
    counts: dict[str, list[int]] = {p.name: [] for p in element.properties if p.count_type}
    for _ in range(element.count):
        for p in element.properties:
            if p.count_type is None:
                columns[p.name].append(np.frombuffer(data, order + p.type, 1, offset)[0])
                offset += np.dtype(p.type).itemsize
            else:
                k = int(np.frombuffer(data, order + p.count_type, 1, offset)[0])
                offset += np.dtype(p.count_type).itemsize
                columns[p.name].extend(np.frombuffer(data, order + p.type, k, offset))
                counts[p.name].append(k)
                offset += k * np.dtype(p.type).itemsize
    out: dict[str, npt.NDArray[np.generic]] = {n: np.asarray(c) for n, c in columns.items()}
    for name, c in counts.items():
        out[name + "#"] = np.asarray(c)
    return out, offset


def _read_ascii(tokens: list[str], cursor: int, element: Element
                ) -> tuple[dict[str, npt.NDArray[np.generic]], int]:
    if all(p.count_type is None for p in element.properties):
        width = len(element.properties)
        block = np.asarray(tokens[cursor:cursor + width * element.count], np.float64)
        block = block.reshape(element.count, width)
        out = {p.name: block[:, i].astype(p.type) for i, p in enumerate(element.properties)}
        return out, cursor + width * element.count
    columns: dict[str, list[float]] = {p.name: [] for p in element.properties}
    counts: dict[str, list[int]] = {p.name: [] for p in element.properties if p.count_type}
    for _ in range(element.count):
        for p in element.properties:
            if p.count_type is None:
                columns[p.name].append(float(tokens[cursor]))
                cursor += 1
            else:
                k = int(tokens[cursor])
                columns[p.name].extend(float(t) for t in tokens[cursor + 1:cursor + 1 + k])
                counts[p.name].append(k)
                cursor += 1 + k
    result: dict[str, npt.NDArray[np.generic]] = {
        p.name: np.asarray(columns[p.name]).astype(p.type) for p in element.properties}
    for name, c in counts.items():
        result[name + "#"] = np.asarray(c)
    return result, cursor


def _colour_scale(type_: str) -> float:
    return {"u1": 255.0, "u2": 65535.0, "i1": 127.0, "i2": 32767.0}.get(type_, 1.0)


def _colours(columns: dict[str, npt.NDArray[np.generic]], element: Element
             ) -> npt.NDArray[np.float64] | None:
    names = {p.name: p for p in element.properties}
    rgb = [n for n in (("red", "green", "blue"), ("r", "g", "b"), ("diffuse_red",
           "diffuse_green", "diffuse_blue")) if all(c in names for c in n)]
    if not rgb:
        return None
    channels = [columns[c].astype(np.float64) / _colour_scale(names[c].type) for c in rgb[0]]
    alpha_name = "alpha" if "alpha" in names else "a" if "a" in names else None
    channels.append(columns[alpha_name].astype(np.float64) / _colour_scale(
        names[alpha_name].type) if alpha_name else np.ones(len(channels[0])))
    return np.clip(np.stack(channels, axis=1), 0.0, 1.0)


_Columns = dict[str, npt.NDArray[np.generic]]
COLOUR_NAMES = {"red", "green", "blue", "alpha", "r", "g", "b", "a", "diffuse_red",
                "diffuse_green", "diffuse_blue"}


@dataclass(frozen=True)
class _Vertices:
    """The vertex element's columns pyshade draws: (n, 3) positions, normals where given,
    (n, 2) UVs where given, (n, 4) RGBA colours where given."""

    positions: npt.NDArray[np.float64]
    normals: npt.NDArray[np.float64] | None
    uvs: npt.NDArray[np.float64] | None
    colours: npt.NDArray[np.float64] | None


@dataclass(frozen=True)
class _Faces:
    """The face element as triangles: ``triangles`` (t, 3) vertex indices; ``flat`` every
    corner's vertex in file order; ``corners`` (t, 3) indices into ``flat`` (None when every
    face is a triangle, read as is); ``polygon`` the face of each triangle; ``colours`` the
    per-face RGBA drawn where the vertices have none (else None)."""

    triangles: npt.NDArray[np.int64]
    flat: npt.NDArray[np.int64]
    corners: npt.NDArray[np.int64] | None
    polygon: npt.NDArray[np.int64]
    colours: npt.NDArray[np.float64] | None


def read_ply(path: Path, crease_angle: float = DEFAULT_CREASE_ANGLE) -> Asset:
    """A PLY file (see the module docstring)."""
    asset = Asset(str(path), "PLY")
    read = _read_elements(path, path.read_bytes())
    for name in read:
        if name not in ("vertex", "face"):
            asset.skip(f"element {name!r} ({read[name][0].count}) skipped: pyshade draws "
                       "triangles from 'vertex' and 'face'")
    if "vertex" not in read or "face" not in read or read["face"][0].count == 0:
        raise MeshError(f"mesh file {str(path)!r} holds no triangles (no 'face' element); "
                        "point clouds are not drawn")
    vertices = _vertices(*read["vertex"], asset)
    face_element, face = read["face"]
    faces = _faces(path, face_element, face, vertices, asset)
    mesh, how = _mesh(path, vertices, faces, face, crease_angle)
    material = default_material(mesh.colors is not None)
    asset.parts.append(AssetPart(mesh, material, np.eye(4), path.stem, how))
    return asset


def _read_elements(path: Path, data: bytes) -> dict[str, tuple[Element, _Columns]]:
    """Every element of the file by name, with its columns (ASCII or binary body)."""
    fmt, elements, offset = _header(path, data)
    tokens = data[offset:].decode("ascii", "replace").split() if fmt == "ascii" else []
    cursor = 0
    order = "<" if fmt == "binary_little_endian" else ">"
    read: dict[str, tuple[Element, _Columns]] = {}
    try:
        for element in elements:
            if fmt == "ascii":
                columns, cursor = _read_ascii(tokens, cursor, element)
            else:
                columns, offset = _read_binary(data, offset, element, order)
            read[element.name] = (element, columns)
    except (ValueError, IndexError) as exc:
        raise MeshError(f"{path}: the PLY body does not match its header ({exc})") from None
    return read


def _vertices(element: Element, vertex: _Columns, asset: Asset) -> _Vertices:
    """Positions, normals (nx ny nz), UVs (the first of UV_NAMES present) and colours;
    every other vertex property is noted as skipped."""
    positions = np.stack([vertex[c].astype(np.float64) for c in "xyz"], axis=1)
    normals = (np.stack([vertex[c].astype(np.float64) for c in ("nx", "ny", "nz")], axis=1)
               if all(c in vertex for c in ("nx", "ny", "nz")) else None)
    uv_names = next((n for n in UV_NAMES if all(c in vertex for c in n)), None)
    uvs = (np.stack([vertex[c].astype(np.float64) for c in uv_names], axis=1)
           if uv_names else None)
    colours = _colours(vertex, element)
    used = {"x", "y", "z", "nx", "ny", "nz", *(uv_names or ()), *COLOUR_NAMES}
    for p in element.properties:
        if p.name not in used:
            asset.skip(f"vertex property {p.name!r} skipped")
    return _Vertices(positions, normals, uvs, colours)


def _faces(path: Path, element: Element, face: _Columns, vertices: _Vertices,
           asset: Asset) -> _Faces:
    """The faces' vertex index lists fanned into triangles (all-triangle files as they
    are); per-face colours kept only where the vertices have none and no texcoord list
    splits them; every other face property is noted as skipped."""
    index_name = next((n for n in ("vertex_indices", "vertex_index") if n in face), None)
    if index_name is None:
        raise MeshError(f"{path}: the face element has no vertex_indices list")
    face_colours = _colours(face, element)
    use_face_colours = (face_colours is not None and vertices.colours is None
                        and "texcoord" not in face)
    for p in element.properties:
        if p.name in (index_name, "texcoord") or (use_face_colours and p.name in COLOUR_NAMES):
            continue
        asset.skip(f"face property {p.name!r} skipped (per-face values are drawn only as "
                   "colours, where the vertices have none)")
    indices = face[index_name]
    if indices.ndim == 2:
        sizes = np.full(len(indices), indices.shape[1])
    else:
        sizes = face[index_name + "#"].astype(np.int64)
    flat = indices.reshape(-1).astype(np.int64)
    if (sizes < 3).any():
        asset.skip(f"{int((sizes < 3).sum())} face(s) with fewer than 3 corners skipped")
    corners: npt.NDArray[np.int64] | None
    if indices.ndim == 2 and indices.shape[1] == 3:
        triangles = flat.reshape(-1, 3)
        corners = None
        polygon = np.arange(len(triangles))
    else:
        corners, polygon = fan(sizes)
        triangles = flat[corners]
    if len(triangles) == 0:
        raise MeshError(f"mesh file {str(path)!r} holds no triangles")
    return _Faces(triangles, flat, corners, polygon, face_colours if use_face_colours else None)


def _mesh(path: Path, vertices: _Vertices, faces: _Faces, face: _Columns,
          crease_angle: float) -> tuple[Mesh, str]:
    """The mesh and where its normals came from: per-corner UVs (a face texcoord list)
    split vertices; per-face colours give each corner its own vertex; else the file's
    vertices are indexed as they are."""
    positions, normals, uvs, colours = (vertices.positions, vertices.normals, vertices.uvs,
                                        vertices.colours)
    triangles, corners = faces.triangles, faces.corners
    if "texcoord" in face:  # per-corner UVs: the corner path splits vertices
        corner_uv = face["texcoord"].reshape(-1, 2).astype(np.float64)
        order_ = corners.reshape(-1) if corners is not None else np.arange(len(faces.flat))
        keys = np.stack([triangles.reshape(-1), np.arange(len(order_)) if normals is not None
                         else np.full(len(order_), -1), np.arange(len(order_))], axis=1)
        corner_normals = None if normals is None else normals[triangles.reshape(-1)]
        return corner_mesh(path.name, keys, positions, corner_normals,
                           corner_uv[order_], colours, crease_angle)
    if faces.colours is not None:
        # Each face its own colour: one vertex per corner (normals still smooth over the
        # welded positions where the file has none).
        corner = triangles.reshape(-1)
        return indexed_mesh(path.name, positions[corner],
                            np.arange(len(corner)).reshape(-1, 3),
                            None if normals is None else normals[corner],
                            None if uvs is None else uvs[corner],
                            np.repeat(faces.colours[faces.polygon], 3, axis=0), crease_angle)
    return indexed_mesh(path.name, positions, triangles, normals, uvs, colours, crease_angle)
