"""Independent readings of the conformance files: a few lines per format, written from the
format specifications, sharing no code with pyshade.scene.assets. Each returns triangles as
unshared corners: positions, normals, UVs and colours (3 F, k) per material."""

from __future__ import annotations

import base64
import json
import math
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class Corners:
    positions: list[list[float]] = field(default_factory=list)
    normals: list[list[float]] = field(default_factory=list)
    uvs: list[list[float]] = field(default_factory=list)
    colors: list[list[float]] = field(default_factory=list)

    def arrays(self) -> dict[str, np.ndarray | None]:
        return {k: (np.array(v, float) if v else None) for k, v in vars(self).items()}


def flat_normal(a: list[float], b: list[float], c: list[float]) -> list[float]:
    u = np.subtract(b, a)
    w = np.subtract(c, a)
    n = np.cross(u, w)
    return list(n / np.linalg.norm(n))


def obj(path: Path) -> tuple[dict[str, Corners], dict[str, dict[str, list[float]]]]:
    """OBJ corners per usemtl (fanned polygons; a face without vn gets its flat normal),
    and the MTL statements (keyword -> numbers) per material."""
    v, vn, vt, col = [], [], [], []
    parts: dict[str, Corners] = {}
    current = ""
    mtl: dict[str, dict[str, list[float]]] = {}
    for line in path.read_bytes().decode("latin-1").splitlines():
        w = line.split("#")[0].split()
        if not w:
            continue
        if w[0] == "v":
            v.append([float(x) for x in w[1:4]])
            col.append([float(x) for x in w[4:7]] + [1.0] if len(w) >= 7 else [])
        elif w[0] == "vn":
            vn.append([float(x) for x in w[1:4]])
        elif w[0] == "vt":
            vt.append([float(x) for x in w[1:3]])
        elif w[0] == "usemtl":
            current = w[1]
        elif w[0] == "mtllib":
            for m in (path.parent / w[1]).read_bytes().decode("latin-1").splitlines():
                m = m.split()
                if m and m[0] == "newmtl":
                    name = m[1]
                    mtl[name] = {}
                elif m and m[0].startswith("map"):
                    mtl[name][m[0]] = m[-1:]  # type: ignore[list-item]  # the image's name
                elif m and m[0] != "#":
                    mtl[name][m[0]] = [float(x) for x in m[1:]]
        elif w[0] == "f":
            refs = [([*t.split("/"), "", ""])[:3] for t in w[1:]]
            for k in range(1, len(refs) - 1):
                tri = [refs[0], refs[k], refs[k + 1]]
                part = parts.setdefault(current, Corners())
                points = [v[int(r[0]) - 1] for r in tri]
                for r, p in zip(tri, points, strict=True):
                    part.positions.append(p)
                    part.normals.append(vn[int(r[2]) - 1] if r[2] else flat_normal(*points))
                    if r[1]:
                        part.uvs.append(vt[int(r[1]) - 1])
                    if col[int(r[0]) - 1]:
                        part.colors.append(col[int(r[0]) - 1])
    return parts, mtl


def ply_ascii(path: Path) -> Corners:
    """An ASCII PLY with x y z [nx ny nz] [uchar red green blue] and triangle faces."""
    text = path.read_text().split("end_header\n")
    header, body = text[0].splitlines(), text[1].split()
    names = [line.split()[-1] for line in header if line.startswith("property") and
             "list" not in line]
    count = int(next(line for line in header if line.startswith("element vertex")).split()[2])
    rows = np.array(body[:count * len(names)], float).reshape(count, len(names))
    column = {n: rows[:, i] for i, n in enumerate(names)}
    corners = Corners()
    rest = body[count * len(names):]
    for i in range(0, len(rest), 4):
        for index in (int(x) for x in rest[i + 1:i + 4]):
            corners.positions.append([column[c][index] for c in "xyz"])
            corners.normals.append([column[c][index] for c in ("nx", "ny", "nz")])
            corners.colors.append([column[c][index] / 255 for c in ("red", "green", "blue")]
                                  + [1.0])
    return corners


def _accessor(document: dict, data: bytes, index: int) -> np.ndarray:
    a = document["accessors"][index]
    view = document["bufferViews"][a["bufferView"]]
    fmt = {5121: "B", 5123: "H", 5125: "I", 5126: "f"}[a["componentType"]]
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[a["type"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    values = struct.unpack_from(f"<{a['count'] * width}{fmt}", data, start)
    out = np.array(values, float).reshape(a["count"], width)
    if a.get("normalized"):
        out /= {"B": 255.0, "H": 65535.0}[fmt]
    return out


def _matrix(node: dict) -> np.ndarray:
    if "matrix" in node:
        return np.array(node["matrix"], float).reshape(4, 4).T
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = r * np.array(node.get("scale", [1, 1, 1]))
    m[:3, 3] = node.get("translation", [0, 0, 0])
    return m


@dataclass
class GltfPart:
    name: str
    matrix: np.ndarray
    corners: dict[str, np.ndarray | None]
    material: dict


def gltf(path: Path) -> tuple[list[GltfPart], dict]:
    """Triangle primitives of a .gltf with one data-URI buffer or a .glb, placed by their
    nodes' world matrices, as unshared corners (glTF v flipped to pyshade's bottom-up v).
    The document comes back with "_bin" holding the buffer's bytes."""
    raw = path.read_bytes()
    if raw[:4] == b"glTF":  # header, JSON chunk, BIN chunk
        length = struct.unpack_from("<I", raw, 12)[0]
        document = json.loads(raw[20:20 + length])
        data = raw[28 + length:28 + length + struct.unpack_from("<I", raw, 20 + length)[0]]
    else:
        document = json.loads(raw)
        data = base64.b64decode(document["buffers"][0]["uri"].split(",", 1)[1])
    document["_bin"] = data
    parts: list[GltfPart] = []

    def visit(index: int, parent: np.ndarray) -> None:
        node = document["nodes"][index]
        world = parent @ _matrix(node)
        if "mesh" in node:
            mesh = document["meshes"][node["mesh"]]
            for p, primitive in enumerate(mesh["primitives"]):
                if primitive.get("mode", 4) != 4:
                    continue
                at = primitive["attributes"]
                order = _accessor(document, data, primitive["indices"]).astype(int).ravel()
                positions = _accessor(document, data, at["POSITION"])
                corner = {"positions": positions[order],
                          "normals": (_accessor(document, data, at["NORMAL"])[order]
                                      if "NORMAL" in at else
                                      crease_normals(positions, order.reshape(-1, 3))),
                          "uvs": None, "colors": None}
                if "TEXCOORD_0" in at:
                    uv = _accessor(document, data, at["TEXCOORD_0"])[order]
                    corner["uvs"] = np.stack([uv[:, 0], 1 - uv[:, 1]], axis=1)
                if "COLOR_0" in at:
                    corner["colors"] = _accessor(document, data, at["COLOR_0"])[order]
                material = (document["materials"][primitive["material"]]
                            if "material" in primitive else {})
                parts.append(GltfPart(f"{mesh.get('name')}[{p}]", world, corner, material))
        for child in node.get("children", []):
            visit(child, world)

    for root in document["scenes"][document.get("scene", 0)]["nodes"]:
        visit(root, np.eye(4))
    return parts, document


def yfov_degrees(document: dict) -> float:
    return math.degrees(document["cameras"][0]["perspective"]["yfov"])


def gltf_image(document: dict, index: int) -> bytes:
    """The encoded bytes of image ``index`` (a buffer view of the binary buffer)."""
    view = document["bufferViews"][document["images"][index]["bufferView"]]
    start = view.get("byteOffset", 0)
    return bytes(document["_bin"][start:start + view["byteLength"]])


def ply_binary(path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A little-endian PLY of float x y z + uchar red green blue alpha and faces 'list
    uchar int': positions, (F, 3) faces, RGBA colours in [0, 1]."""
    raw = path.read_bytes()
    end = raw.index(b"end_header\n") + len(b"end_header\n")
    header = raw[:end].decode().splitlines()
    vertices = int(next(h for h in header if h.startswith("element vertex")).split()[2])
    faces = int(next(h for h in header if h.startswith("element face")).split()[2])
    rows = [struct.unpack_from("<3f4B", raw, end + 16 * i) for i in range(vertices)]
    offset = end + 16 * vertices
    triangles = []
    for _ in range(faces):
        assert raw[offset] == 3
        triangles.append(struct.unpack_from("<3i", raw, offset + 1))
        offset += 13
    table = np.array(rows, float)
    return table[:, :3], np.array(triangles), table[:, 3:] / 255


def crease_normals(positions: np.ndarray, faces: np.ndarray, crease: float = 30.0
                   ) -> np.ndarray:
    """(3 F, 3) corner normals by the crease-angle rule, face by face in plain Python:
    at each welded point, the faces reachable across edges whose two faces' normals are
    within ``crease`` degrees, weighted by area x corner angle."""
    key = [tuple(p) for p in positions.astype(np.float32).tolist()]
    f = [[key[i] for i in face] for face in faces]
    normal, weight = [], []
    for a, b, c in (np.array(face, float) for face in f):
        n = np.cross(b - a, c - a)
        area = np.linalg.norm(n) / 2
        normal.append(n / np.linalg.norm(n) if area > 0 else np.zeros(3))
        corner = []
        for p, q, r in ((a, b, c), (b, c, a), (c, a, b)):
            u, w = q - p, r - p
            cosine = np.dot(u, w) / (np.linalg.norm(u) * np.linalg.norm(w))
            corner.append(math.acos(min(max(cosine, -1.0), 1.0)) * area)
        weight.append(corner)
    edges: dict[frozenset, list[int]] = {}
    for i, face in enumerate(f):
        for k in range(3):
            edges.setdefault(frozenset((face[k], face[(k + 1) % 3])), []).append(i)
    limit = math.cos(math.radians(crease))
    out = []
    for i, face in enumerate(f):
        for point in face:
            fan, todo = {i}, [i]
            while todo:
                g = todo.pop()
                for other in f[g]:
                    shared = edges[frozenset((point, other))] if other != point else []
                    if len(shared) == 2 and g in shared:
                        h = shared[0] if shared[1] == g else shared[1]
                        if h not in fan and np.dot(normal[g], normal[h]) >= limit:
                            fan.add(h)
                            todo.append(h)
            total = sum(weight[g][f[g].index(point)] * normal[g] for g in fan)
            out.append(total / np.linalg.norm(total))
    return np.array(out)


def stl_binary(path: Path) -> np.ndarray:
    """(3 F, 3) corner positions of a binary STL: 80-byte header, count, 50-byte records."""
    raw = path.read_bytes()
    count = struct.unpack_from("<I", raw, 80)[0]
    return np.array([struct.unpack_from("<9f", raw, 84 + 50 * i + 12) for i in range(count)],
                    float).reshape(-1, 3)


def off(path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """COFF with integer RGBA per vertex and triangles: positions, faces, colours / 255."""
    words = path.read_text().split()
    vertices, faces = int(words[1]), int(words[2])
    rows = np.array(words[4:4 + 7 * vertices], float).reshape(vertices, 7)
    tail = np.array(words[4 + 7 * vertices:4 + 7 * vertices + 4 * faces], int).reshape(-1, 4)
    return rows[:, :3], tail[:, 1:], rows[:, 3:] / 255
