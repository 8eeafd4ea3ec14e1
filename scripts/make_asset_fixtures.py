"""Write the small mesh files of the import conformance suite into tests/assets/.

Each file exercises a few fields of its format; tests/scene/test_asset_conformance.py reads
them back with pyshade and with its own independent readers. Run from the repository root:

    python scripts/make_asset_fixtures.py

The output is deterministic (committed files only change when this script does).
"""

from __future__ import annotations

import base64
import io
import json
import math
import struct
from pathlib import Path

import numpy as np
from PIL import Image

OUT = Path(__file__).resolve().parent.parent / "tests" / "assets"


def _cylinder(segments: int, radius: float, height: float, y0: float
              ) -> tuple[list[list[float]], list[list[float]], list[list[tuple[int, int]]]]:
    """Positions, normals and faces (corner = (position, normal) indices, 0-based) of a
    capped cylinder along y: smooth sides (one normal per ring column), flat caps."""
    positions, normals, faces = [], [], []
    for k in range(segments):
        a = 2 * math.pi * k / segments
        x, z = radius * math.sin(a), radius * math.cos(a)
        positions += [[x, y0, z], [x, y0 + height, z]]
        normals.append([math.sin(a), 0.0, math.cos(a)])
    top, bottom = len(positions), len(positions) + 1
    positions += [[0.0, y0 + height, 0.0], [0.0, y0, 0.0]]
    up, down = len(normals), len(normals) + 1
    normals += [[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]
    for k in range(segments):
        j = (k + 1) % segments
        b0, t0, b1, t1 = 2 * k, 2 * k + 1, 2 * j, 2 * j + 1
        faces.append([(b0, k), (b1, j), (t1, j), (t0, k)])       # a quad: fanned
        faces.append([(top, up), (t0, up), (t1, up)])
        faces.append([(bottom, down), (b1, down), (b0, down)])
    return positions, normals, faces


def robot_link() -> None:
    """link.obj + link.mtl: a two-material link (a grey metal-like shaft, an orange plastic
    hub) with per-corner normals indexed separately (f v//vn), quads, no textures."""
    shaft = _cylinder(24, 0.18, 1.6, -0.8)
    hub = _cylinder(20, 0.45, 0.4, -0.2)
    lines = ["# robot-link-like test part: two materials, f v//vn, quads", "mtllib link.mtl",
             "o link"]
    offset_v = offset_n = 0
    for (positions, normals, faces), material in ((shaft, "shaft"), (hub, "hub")):
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in positions]
        lines += [f"vn {x:.6f} {y:.6f} {z:.6f}" for x, y, z in normals]
        lines.append(f"usemtl {material}")
        for face in faces:
            lines.append("f " + " ".join(f"{v + 1 + offset_v}//{n + 1 + offset_n}"
                                         for v, n in face))
        offset_v += len(positions)
        offset_n += len(normals)
    (OUT / "link.obj").write_text("\n".join(lines) + "\n")
    (OUT / "link.mtl").write_text(
        "# Ka Kd Ks Ns Ke illum as a CAD exporter writes them\n"
        "newmtl shaft\nKa 0.100000 0.100000 0.120000\nKd 0.350000 0.370000 0.400000\n"
        "Ks 0.600000 0.600000 0.600000\nNs 48.000000\nillum 2\n\n"
        "newmtl hub\nKa 0.300000 0.120000 0.020000\nKd 0.900000 0.400000 0.080000\n"
        "Ks 0.200000 0.200000 0.200000\nNs 12.000000\nKe 0.050000 0.020000 0.000000\n"
        "illum 2\n")


def checker_png(path: Path, size: int = 8) -> bytes:
    ii, jj = np.meshgrid(np.arange(size), np.arange(size), indexing="ij")
    odd = ((ii // 2) + (jj // 2)) % 2 == 1
    rgb = np.where(odd[..., None], [230, 180, 40], [30, 90, 200]).astype(np.uint8)
    rgb[0, :] = [200, 30, 30]  # the top row red: which way up the image goes shows
    buffer = io.BytesIO()
    Image.fromarray(rgb, "RGB").save(buffer, format="PNG")
    path.write_bytes(buffer.getvalue())
    return buffer.getvalue()


def textured_obj() -> None:
    """quad.obj + quad.mtl + checker.png: map_Kd times Kd, UVs indexed separately."""
    checker_png(OUT / "checker.png")
    (OUT / "quad.obj").write_text(
        "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl painted\n"
        "f 1/1/1 2/2/1 3/3/1 4/4/1\n")
    (OUT / "quad.mtl").write_text("newmtl painted\nKa 0.2 0.2 0.2\nKd 0.9 0.9 0.9\n"
                                  "Ks 0 0 0\nNs 1\nillum 1\nmap_Kd checker.png\n")


def coloured_obj() -> None:
    """tetra_colours.obj: 'v x y z r g b' vertex colours (floats 0-1), no normals, a line
    (skipped with a warning), Latin-1 comment and material name."""
    text = ("# t\xe9tra\xe8dre, \xe9crit en Latin-1\nmtllib tetra.mtl\n"
            "v 0 1 0 1.0 0.2 0.1\nv -0.9 -0.5 0.5 0.1 0.8 0.2\nv 0.9 -0.5 0.5 0.2 0.3 0.9\n"
            "v 0 -0.5 -0.9 0.9 0.9 0.2\nusemtl mat\xe9riau\n"
            "f 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\nl 1 2\n")
    (OUT / "tetra_colours.obj").write_bytes(text.encode("latin-1"))
    (OUT / "tetra.mtl").write_bytes("newmtl mat\xe9riau\nKd 1 1 1\nKs 0 0 0\n".encode("latin-1"))


def icosphere(subdivisions: int) -> tuple[np.ndarray, np.ndarray]:
    t = (1 + 5 ** 0.5) / 2
    v = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t],
         [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]
    f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
         [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
         [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    vertices = [np.array(p, float) / np.linalg.norm(p) for p in v]
    faces = f
    for _ in range(subdivisions):
        cache: dict[tuple[int, int], int] = {}

        def middle(a: int, b: int, cache: dict[tuple[int, int], int] = cache) -> int:
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = vertices[a] + vertices[b]
                vertices.append(m / np.linalg.norm(m))
                cache[key] = len(vertices) - 1
            return cache[key]
        new = []
        for a, b, c in faces:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            new += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        faces = new
    return np.array(vertices), np.array(faces)


def scans() -> None:
    """scan.ply (ASCII, normals, uchar colours), scan_float.ply (binary, float colours,
    no normals), ball.stl (binary soup), ball.off (COFF, integer colours)."""
    v, f = icosphere(2)
    colour = np.clip(np.stack([0.5 + 0.5 * v[:, 0], 0.5 + 0.5 * v[:, 1],
                               0.5 - 0.5 * v[:, 2]], axis=1), 0, 1)
    rgb8 = np.round(colour * 255).astype(int)
    lines = ["ply", "format ascii 1.0", "comment pyshade test scan", f"element vertex {len(v)}",
             "property float x", "property float y", "property float z", "property float nx",
             "property float ny", "property float nz", "property uchar red",
             "property uchar green", "property uchar blue", f"element face {len(f)}",
             "property list uchar int vertex_indices", "end_header"]
    lines += [" ".join(f"{c:.6f}" for c in (*p, *p)) + " " + " ".join(str(c) for c in rgb)
              for p, rgb in zip(v, rgb8, strict=True)]
    lines += ["3 " + " ".join(str(i) for i in face) for face in f]
    (OUT / "scan.ply").write_text("\n".join(lines) + "\n")
    header = ("ply\nformat binary_little_endian 1.0\n"
              f"element vertex {len(v)}\nproperty float x\nproperty float y\n"
              "property float z\nproperty float red\nproperty float green\n"
              f"property float blue\nelement face {len(f)}\n"
              "property list uchar uint vertex_indices\nend_header\n").encode()
    vertex = np.concatenate([v, colour[:, ::-1]], axis=1).astype("<f4").tobytes()
    face = b"".join(struct.pack("<B3I", 3, *row) for row in f)
    (OUT / "scan_float.ply").write_bytes(header + vertex + face)
    corners = v[f].astype("<f4")
    records = b"".join(struct.pack("<3f", 0, 0, 0) + tri.tobytes() + b"\0\0" for tri in corners)
    (OUT / "ball.stl").write_bytes(b"pyshade test ball".ljust(80, b" ")
                                   + struct.pack("<I", len(f)) + records)
    off = ["COFF", f"{len(v)} {len(f)} 0"]
    off += [" ".join(f"{c:.6f}" for c in p) + " " + " ".join(str(c) for c in (*rgb, 255))
            for p, rgb in zip(v, rgb8, strict=True)]
    off += ["3 " + " ".join(str(i) for i in face) for face in f]
    (OUT / "ball.off").write_text("\n".join(off) + "\n")


class _Buffer:
    """A glTF buffer being filled: accessors appended with their views."""

    def __init__(self, document: dict) -> None:
        self.data = bytearray()
        self.document = document
        for key in ("bufferViews", "accessors"):
            document.setdefault(key, [])

    def add(self, array: np.ndarray, kind: str, component: int, normalized: bool = False,
            with_bounds: bool = False) -> int:
        while len(self.data) % 4:
            self.data.append(0)
        raw = array.tobytes()
        self.document["bufferViews"].append({"buffer": 0, "byteOffset": len(self.data),
                                             "byteLength": len(raw)})
        self.data += raw
        accessor = {"bufferView": len(self.document["bufferViews"]) - 1,
                    "componentType": component, "count": len(array), "type": kind}
        if normalized:
            accessor["normalized"] = True
        if with_bounds:
            accessor["min"] = array.min(axis=0).tolist()
            accessor["max"] = array.max(axis=0).tolist()
        self.document["accessors"].append(accessor)
        return len(self.document["accessors"]) - 1

    def add_image(self, png: bytes) -> int:
        while len(self.data) % 4:
            self.data.append(0)
        self.document["bufferViews"].append({"buffer": 0, "byteOffset": len(self.data),
                                             "byteLength": len(png)})
        self.data += png
        return len(self.document["bufferViews"]) - 1

    def finish(self) -> None:
        self.document["buffers"] = [{"byteLength": len(self.data), "uri":
                                     "data:application/octet-stream;base64,"
                                     + base64.b64encode(bytes(self.data)).decode()}]


def _box(half: float = 0.5) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A box with a normal and UV per face corner: positions, normals, uvs, indices."""
    positions, normals, uvs, indices = [], [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = np.zeros(3)
            n[axis] = sign
            u = np.roll([0.0, 1.0, 0.0], axis) if axis != 1 else np.array([1.0, 0.0, 0.0])
            w = np.cross(n, u)
            base = len(positions)
            for du, dw, uv in ((-1, -1, (0, 1)), (1, -1, (1, 1)), (1, 1, (1, 0)),
                               (-1, 1, (0, 0))):
                positions.append(half * (n + du * u + dw * w))
                normals.append(n)
                uvs.append(uv)
            quad = [base, base + 1, base + 2, base, base + 2, base + 3]
            p = np.array(positions[base:base + 3])
            if np.dot(np.cross(p[1] - p[0], p[2] - p[0]), n) < 0:
                quad = [base, base + 2, base + 1, base, base + 3, base + 2]
            indices += quad
    return (np.array(positions, "<f4"), np.array(normals, "<f4"), np.array(uvs, "<f4"),
            np.array(indices, "<u2"))


def gltf_scene() -> None:
    """scene.gltf: a node hierarchy (parent TRS, child matrix), a vertex-coloured box
    (COLOR_0 normalized ubyte, metallic 0 rough 0.5), a textured box (embedded PNG,
    nearest + clamp sampler, TEXCOORD_0, doubleSided, emissive x strength), a LINES
    primitive (skipped), a camera and KHR_lights_punctual lights."""
    document: dict = {"asset": {"version": "2.0", "generator": "pyshade fixtures"},
                      "extensionsUsed": ["KHR_lights_punctual",
                                         "KHR_materials_emissive_strength"]}
    buffer = _Buffer(document)
    positions, normals, uvs, indices = _box()
    position = buffer.add(positions, "VEC3", 5126, with_bounds=True)
    normal = buffer.add(normals, "VEC3", 5126)
    uv = buffer.add(uvs, "VEC2", 5126)
    index = buffer.add(indices, "SCALAR", 5123)
    colours = np.clip(np.round((positions + 0.5) * 255), 0, 255).astype("u1")
    colours = np.concatenate([colours, np.full((len(colours), 1), 255, "u1")], axis=1)
    colour = buffer.add(colours, "VEC4", 5121, normalized=True)
    line = buffer.add(np.array([[0, 0, 0], [0, 1.5, 0]], "<f4"), "VEC3", 5126, with_bounds=True)
    image_view = buffer.add_image(checker_png(OUT / "checker.png"))
    document["images"] = [{"bufferView": image_view, "mimeType": "image/png", "name": "checker"}]
    document["samplers"] = [{"magFilter": 9728, "minFilter": 9728, "wrapS": 33071,
                             "wrapT": 33071}]
    document["textures"] = [{"sampler": 0, "source": 0}]
    document["materials"] = [
        {"name": "painted", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.8, 0.7, 1.0],
                                                     "metallicFactor": 0.0,
                                                     "roughnessFactor": 0.5}},
        {"name": "screen", "doubleSided": True,
         "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                  "metallicFactor": 0.0, "roughnessFactor": 0.7},
         "emissiveFactor": [0.1, 0.05, 0.0],
         "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2.0}}}]
    document["meshes"] = [
        {"name": "coloured", "primitives": [{"attributes": {"POSITION": position,
                                                            "NORMAL": normal,
                                                            "COLOR_0": colour},
                                             "indices": index, "material": 0},
                                            {"attributes": {"POSITION": line}, "mode": 1}]},
        {"name": "textured", "primitives": [{"attributes": {"POSITION": position,
                                                            "NORMAL": normal,
                                                            "TEXCOORD_0": uv},
                                             "indices": index, "material": 1}]}]
    half = math.sqrt(0.5)
    child = np.eye(4)
    child[:3, :3] *= 0.6
    child[:3, 3] = [1.1, 0.0, 0.0]
    document["cameras"] = [{"type": "perspective", "perspective": {
        "yfov": math.radians(40), "znear": 0.5, "zfar": 20.0, "aspectRatio": 1.5}}]
    document["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "sun", "type": "directional", "color": [1.0, 0.95, 0.9], "intensity": 0.9},
        {"name": "bulb", "type": "point", "color": [0.6, 0.7, 1.0], "intensity": 6.0}]}}
    document["nodes"] = [
        {"name": "base", "mesh": 0, "translation": [-0.4, 0.0, 0.0],
         "rotation": [0.0, math.sin(math.radians(15)), 0.0, math.cos(math.radians(15))],
         "children": [1]},
        {"name": "arm", "mesh": 1, "matrix": child.T.reshape(-1).tolist()},
        {"name": "view", "camera": 0, "translation": [0.3, 1.2, 4.0],
         "rotation": [-math.sin(math.radians(8)), 0.0, 0.0, math.cos(math.radians(8))]},
        {"name": "sun", "extensions": {"KHR_lights_punctual": {"light": 0}},
         "rotation": [-half * 0.5, half * 0.5, 0.0, math.sqrt(1 - 0.25)]},
        {"name": "bulb", "extensions": {"KHR_lights_punctual": {"light": 1}},
         "translation": [0.0, 1.5, 1.5]}]
    document["scenes"] = [{"nodes": [0, 2, 3, 4]}]
    document["scene"] = 0
    buffer.finish()
    (OUT / "scene.gltf").write_text(json.dumps(document, indent=1))


def gltf_far_camera() -> None:
    """far_camera.gltf: a unit box seen by a camera 60 units away, yfov 3 degrees, znear 1,
    zfar 1000, no NORMAL (computed), default material (metallic 1 by the specification)."""
    document: dict = {"asset": {"version": "2.0"}}
    buffer = _Buffer(document)
    positions, _, _, indices = _box()
    position = buffer.add(positions, "VEC3", 5126, with_bounds=True)
    index = buffer.add(indices, "SCALAR", 5123)
    document["meshes"] = [{"primitives": [{"attributes": {"POSITION": position},
                                           "indices": index}]}]
    document["cameras"] = [{"type": "perspective", "perspective": {
        "yfov": math.radians(3.0), "znear": 1.0, "zfar": 1000.0}}]
    document["nodes"] = [{"mesh": 0, "rotation": [0.2, 0.3, 0.0, math.sqrt(1 - 0.13)]},
                         {"camera": 0, "translation": [0.0, 0.0, 60.0]}]
    document["scenes"] = [{"nodes": [0, 1]}]
    buffer.finish()
    (OUT / "far_camera.gltf").write_text(json.dumps(document, indent=1))


def gltf_alpha() -> None:
    """alpha.gltf: three quads, MASK (cutoff 0.5 against a COLOR_0 alpha ramp), BLEND
    (baseColorFactor alpha 0.5) and KHR_materials_unlit."""
    document: dict = {"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_materials_unlit"]}
    buffer = _Buffer(document)
    quad = np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]], "<f4")
    normals = np.tile(np.array([0, 0, 1], "<f4"), (4, 1))
    position = buffer.add(quad, "VEC3", 5126, with_bounds=True)
    normal = buffer.add(normals, "VEC3", 5126)
    ramp = buffer.add(np.array([[1, 1, 1, 0], [1, 1, 1, 1], [1, 1, 1, 1], [1, 1, 1, 0]],
                               "<f4"), "VEC4", 5126)
    index = buffer.add(np.array([0, 1, 2, 0, 2, 3], "<u2"), "SCALAR", 5123)
    document["materials"] = [
        {"name": "cutout", "alphaMode": "MASK", "alphaCutoff": 0.5,
         "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.8, 0.3, 1.0],
                                  "metallicFactor": 0.0}},
        {"name": "glass", "alphaMode": "BLEND",
         "pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.4, 0.9, 0.5],
                                  "metallicFactor": 0.0}},
        {"name": "flat", "extensions": {"KHR_materials_unlit": {}},
         "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.5, 0.1, 1.0]}}]
    attributes = {"POSITION": position, "NORMAL": normal}
    document["meshes"] = [
        {"name": "cutout", "primitives": [{"attributes": {**attributes, "COLOR_0": ramp},
                                           "indices": index, "material": 0}]},
        {"name": "glass", "primitives": [{"attributes": attributes, "indices": index,
                                          "material": 1}]},
        {"name": "flat", "primitives": [{"attributes": attributes, "indices": index,
                                         "material": 2}]}]
    document["nodes"] = [{"mesh": 0, "translation": [-1.1, 0, 0]},
                         {"mesh": 2, "translation": [1.1, 0, 0]},
                         {"mesh": 1, "translation": [0.0, 0, 0.5]}]
    document["scenes"] = [{"nodes": [0, 1, 2]}]
    buffer.finish()
    (OUT / "alpha.gltf").write_text(json.dumps(document, indent=1))


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    robot_link()
    textured_obj()
    coloured_obj()
    scans()
    gltf_scene()
    gltf_far_camera()
    gltf_alpha()
    for path in sorted(OUT.iterdir()):
        print(f"{path.stat().st_size:8d}  {path.relative_to(OUT.parent.parent)}")


if __name__ == "__main__":
    main()
