"""Mutated model files against pyshade's readers: every case must end in a finite image or
one of pyshade's errors (PyshadeError), never another exception, a hang or a crash.

    python scripts/fuzz_files.py --cases 10000 --seed 1      # the issue's run
    python scripts/fuzz_files.py --cases 300 --formats gltf,glb --keep /tmp/fuzz

Seeds are small files written here, one per kind: OBJ + MTL, PLY (ascii, binary), STL
(ascii, binary), OFF, glTF (with a .bin), GLB, DAE and URDF (a box and an STL link).
A case is a seed with one to three mutations: a number made NaN, Inf, huge, negative or
an integer out of range; a line dropped or repeated; the file truncated; bytes flipped;
a header count changed; a JSON field swapped for junk or deleted; a side file (MTL,
.bin, texture, link mesh) removed. Cases run in a child worker process (one started at a
time, restarted after a crash or a hang): it reads the file, builds the scene pyshade
renders it with, and renders 16 x 16 in float32. A case over ``--timeout`` seconds (20)
is a hang; a worker that dies is a crash. Prints one line per failing case and a
summary; exit 1 when any case fails. The cases are reproducible from ``--seed``.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import re
import select
import shutil
import struct
import subprocess
import sys
import tempfile
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

JUNK: tuple[Any, ...] = (None, -1, 0, 1e308, -1e308, 2**40, "x", "", [], {}, [1, 2], {"a": 1},
                         True, 3.5, "NaN", [None], [[0]])
NUMBERS = ("nan", "inf", "-inf", "1e308", "-1e308", "0", "-1", "4294967295", "99999999",
           "1e-320", "-0")
FORMATS = ("obj", "ply_ascii", "ply_binary", "stl_ascii", "stl_binary", "off", "gltf", "glb",
           "dae", "urdf")


@dataclass
class Case:
    number: int
    kind: str
    main: str  # the file rendered, inside the case folder
    mutations: list[str]


def _tetra() -> tuple[list[tuple[float, float, float]], list[tuple[int, int, int]]]:
    return ([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)],
            [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)])


def seed_files(kind: str) -> dict[str, bytes]:
    """The unmutated files of ``kind``: file name -> contents (the first entry is the main
    file)."""
    v, f = _tetra()
    if kind == "obj":
        obj = "mtllib t.mtl\n" + "".join(f"v {x} {y} {z} 1 0.5 0.2\n" for x, y, z in v)
        obj += "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nusemtl m\n"
        obj += "".join(f"f {a + 1}/1/1 {b + 1}/2/1 {c + 1}/3/1\n" for a, b, c in f)
        mtl = "newmtl m\nKa 0.1 0.1 0.1\nKd 0.8 0.2 0.2\nKs 0.5 0.5 0.5\nNs 20\nd 1\nmap_Kd c.png\n"
        return {"t.obj": obj.encode(), "t.mtl": mtl.encode(), "c.png": _png()}
    if kind == "ply_ascii":
        text = (f"ply\nformat ascii 1.0\nelement vertex {len(v)}\nproperty float x\n"
                "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
                f"property uchar blue\nelement face {len(f)}\nproperty list uchar int "
                "vertex_indices\nend_header\n")
        text += "".join(f"{x} {y} {z} 200 100 50\n" for x, y, z in v)
        text += "".join(f"3 {a} {b} {c}\n" for a, b, c in f)
        return {"t.ply": text.encode()}
    if kind == "ply_binary":
        head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(v)}\nproperty float x\n"
                f"property float y\nproperty float z\nelement face {len(f)}\n"
                "property list uchar int vertex_indices\nend_header\n").encode()
        body = b"".join(struct.pack("<3f", *p) for p in v)
        body += b"".join(struct.pack("<B3i", 3, *t) for t in f)
        return {"t.ply": head + body}
    if kind == "stl_ascii":
        text = "solid t\n" + "".join(
            "facet normal 0 0 0\nouter loop\n" + "".join(
                f"vertex {v[i][0]} {v[i][1]} {v[i][2]}\n" for i in t) + "endloop\nendfacet\n"
            for t in f) + "endsolid t\n"
        return {"t.stl": text.encode()}
    if kind == "stl_binary":
        return {"t.stl": _binary_stl(v, f)}
    if kind == "off":
        text = f"OFF\n{len(v)} {len(f)} 0\n" + "".join(f"{x} {y} {z}\n" for x, y, z in v)
        text += "".join(f"3 {a} {b} {c}\n" for a, b, c in f)
        return {"t.off": text.encode()}
    if kind in ("gltf", "glb"):
        return _gltf_seed(v, f, kind)
    if kind == "dae":
        return {"t.dae": _dae_seed(v, f).encode()}
    if kind == "urdf":
        urdf = ("<robot name='r'><material name='red'><color rgba='1 0 0 1'/></material>"
                "<link name='base'><visual><origin xyz='0 0 0.1' rpy='0 0.3 0'/><geometry>"
                "<box size='0.2 0.3 0.1'/></geometry><material name='red'/></visual></link>"
                "<link name='arm'><visual><geometry><mesh filename='t.stl' scale='0.5 0.5 0.5'/>"
                "</geometry></visual></link><joint name='j' type='revolute'><parent link='base'/>"
                "<child link='arm'/><origin xyz='0 0 0.2'/><axis xyz='0 1 0'/>"
                "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>")
        return {"t.urdf": urdf.encode(), "t.stl": _binary_stl(v, f)}
    raise ValueError(f"unknown seed kind {kind!r}; choose from {', '.join(FORMATS)}")


def _png() -> bytes:
    import io

    from PIL import Image
    buffer = io.BytesIO()
    Image.new("RGB", (2, 2), (200, 30, 30)).save(buffer, "PNG")
    return buffer.getvalue()


def _binary_stl(v: list[tuple[float, float, float]], f: list[tuple[int, int, int]]) -> bytes:
    body = b"".join(struct.pack("<12fH", 0, 0, 0, *v[t[0]], *v[t[1]], *v[t[2]], 0) for t in f)
    return b"\0" * 80 + struct.pack("<I", len(f)) + body


def _gltf_seed(v: list[tuple[float, float, float]], f: list[tuple[int, int, int]],
               kind: str) -> dict[str, bytes]:
    positions = b"".join(struct.pack("<3f", *p) for p in v)
    indices = b"".join(struct.pack("<3H", *t) for t in f) + b"\0\0"
    # A sparse substitution of the last vertex by its own value: the file's shape stays,
    # and the mutations reach the sparse reader (count, indices, values, their views).
    sparse_rows, sparse_values = struct.pack("<HH", len(v) - 1, 0), struct.pack("<3f", *v[-1])
    data = positions + indices + sparse_rows + sparse_values
    document: dict[str, Any] = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "translation": [0, 0, 0], "scale": [1, 1, 1],
                   "rotation": [0, 0, 0, 1], "children": [1]}, {"camera": 0,
                   "translation": [0.5, 0.5, 3]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1,
                                    "material": 0, "mode": 4}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.3, 0.2, 1],
                                                "metallicFactor": 0.2, "roughnessFactor": 0.6},
                       "doubleSided": True}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 1],
                       "sparse": {"count": 1, "indices": {"bufferView": 2,
                                                          "componentType": 5123},
                                  "values": {"bufferView": 3}}},
                      {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
                        {"buffer": 0, "byteOffset": len(positions), "byteLength": 24},
                        {"buffer": 0, "byteOffset": len(positions) + len(indices),
                         "byteLength": 2},
                        {"buffer": 0, "byteOffset": len(positions) + len(indices) + 4,
                         "byteLength": 12}],
        "buffers": [{"byteLength": len(data)}]}
    if kind == "gltf":
        document["buffers"][0]["uri"] = "t.bin"
        return {"t.gltf": json.dumps(document).encode(), "t.bin": data}
    return {"t.glb": pack_glb(document, data)}


def pack_glb(document: dict[str, Any], binary: bytes) -> bytes:
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = (struct.pack("<II", len(text), 0x4E4F534A) + text
              + struct.pack("<II", len(binary), 0x004E4942) + binary)
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def _dae_seed(v: list[tuple[float, float, float]], f: list[tuple[int, int, int]]) -> str:
    points = " ".join(f"{c}" for p in v for c in p)
    index = " ".join(str(i) for t in f for i in t)
    return f"""<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit meter="0.5"/><up_axis>Z_UP</up_axis></asset>
<library_effects><effect id="e"><profile_COMMON><technique sid="t"><phong>
<diffuse><color>0.8 0.2 0.2 1</color></diffuse><specular><color>0.3 0.3 0.3 1</color></specular>
<shininess><float>20</float></shininess><transparent opaque="A_ONE"><color>0 0 0 1</color>
</transparent><transparency><float>1</float></transparency></phong></technique>
</profile_COMMON></effect></library_effects>
<library_materials><material id="m"><instance_effect url="#e"/></material></library_materials>
<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="pa" count="12">
{points}</float_array><technique_common><accessor source="#pa" count="4" stride="3">
<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
</accessor></technique_common></source><vertices id="v"><input semantic="POSITION" source="#p"/>
</vertices><triangles material="M" count="4"><input semantic="VERTEX" source="#v" offset="0"/>
<p>{index}</p></triangles></mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node><matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
<instance_geometry url="#g"><bind_material><technique_common>
<instance_material symbol="M" target="#m"/></technique_common></bind_material>
</instance_geometry></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene></COLLADA>"""


# --- mutations: each takes the case's files and the random source, returns a label ------

NUMBER = re.compile(rb"-?\d+(\.\d+)?([eE][-+]?\d+)?")


def _number(files: dict[str, bytes], name: str, rng: random.Random) -> str:
    text = files[name]
    found = list(NUMBER.finditer(text))
    if not found:
        return "no number"
    hit = rng.choice(found)
    value = rng.choice(NUMBERS).encode()
    files[name] = text[:hit.start()] + value + text[hit.end():]
    return f"{name}: number at {hit.start()} -> {value.decode()}"


def _lines(files: dict[str, bytes], name: str, rng: random.Random) -> str:
    rows = files[name].split(b"\n")
    i = rng.randrange(len(rows))
    if rng.random() < 0.5:
        del rows[i]
        what = "dropped"
    else:
        rows.insert(i, rows[i])
        what = "repeated"
    files[name] = b"\n".join(rows)
    return f"{name}: line {i} {what}"


def _truncate(files: dict[str, bytes], name: str, rng: random.Random) -> str:
    cut = rng.randrange(len(files[name]) + 1)
    files[name] = files[name][:cut]
    return f"{name}: truncated at {cut}"


def _flip(files: dict[str, bytes], name: str, rng: random.Random) -> str:
    data = bytearray(files[name])
    if not data:
        return f"{name}: empty"
    for _ in range(rng.randint(1, 8)):
        data[rng.randrange(len(data))] = rng.randrange(256)
    files[name] = bytes(data)
    return f"{name}: bytes flipped"


def _binary_float(files: dict[str, bytes], name: str, rng: random.Random) -> str:
    data = bytearray(files[name])
    if len(data) < 8:
        return f"{name}: too short"
    at = rng.randrange(len(data) - 4) & ~3
    value = rng.choice((float("nan"), float("inf"), -float("inf"), 3e38, -1.0))
    data[at:at + 4] = struct.pack("<f", value) if rng.random() < 0.7 else \
        struct.pack("<I", rng.choice((0xFFFFFFFF, 0x7FFFFFFF, 1 << 20)))
    files[name] = bytes(data)
    return f"{name}: 4 bytes at {at} -> {value}"


def _json_junk(document: Any, rng: random.Random) -> str:
    """Replace or delete one field anywhere in the JSON tree."""
    path: list[Any] = []
    node = document
    while isinstance(node, (dict, list)) and node and rng.random() < 0.8:
        key = rng.choice(list(node.keys())) if isinstance(node, dict) else \
            rng.randrange(len(node))
        path.append(key)
        parent, node = node, node[key]
    if not path:
        return "json untouched"
    if isinstance(parent, dict) and rng.random() < 0.25:
        del parent[path[-1]]
        return f"json {path} deleted"
    junk = rng.choice(JUNK)
    parent[path[-1]] = junk
    return f"json {path} -> {junk!r}"


def _gltf_json(files: dict[str, bytes], name: str, rng: random.Random) -> str:
    if name.endswith(".glb"):
        data = files[name]
        if len(data) < 20:
            return "glb too short for JSON"
        length = struct.unpack_from("<I", data, 12)[0]
        try:
            document = json.loads(data[20:20 + length])
        except ValueError:
            return "glb json unreadable"
        binary_at = 20 + length + 8
        label = _json_junk(document, rng)
        files[name] = pack_glb(document, data[binary_at:])
        return label
    try:
        document = json.loads(files[name])
    except ValueError:
        return "json unreadable"
    label = _json_junk(document, rng)
    files[name] = json.dumps(document).encode()
    return label


def _side_file(files: dict[str, bytes], name: str, rng: random.Random) -> str:
    others = [n for n in files if n != name]
    if not others:
        return "no side file"
    gone = rng.choice(others)
    del files[gone]
    return f"{gone} removed"


def _header_count(files: dict[str, bytes], name: str, rng: random.Random) -> str:
    data = files[name]
    match = re.search(rb"(element \w+ |count=\"|^OFF\n)(\d+)", data, re.M)
    if name.endswith(".stl") and len(data) >= 84 and not data.startswith(b"solid"):
        files[name] = data[:80] + struct.pack("<I", rng.choice((0, 5, 1 << 30))) + data[84:]
        return f"{name}: triangle count changed"
    if match is None:
        return _number(files, name, rng)
    value = str(rng.choice((0, 1, 3, 5, 1000000, 2**31))).encode()
    files[name] = data[:match.start(2)] + value + data[match.end(2):]
    return f"{name}: header count -> {value.decode()}"


Mutation = Callable[[dict[str, bytes], str, random.Random], str]
TEXT_MUTATIONS: tuple[Mutation, ...] = (_number, _number, _lines, _truncate, _flip,
                                        _header_count, _side_file)
BINARY_MUTATIONS: tuple[Mutation, ...] = (_binary_float, _binary_float, _truncate, _flip,
                                          _header_count, _side_file)
JSON_MUTATIONS: tuple[Mutation, ...] = (_gltf_json, _gltf_json, _gltf_json, _number,
                                        _truncate, _side_file, _binary_float)


def make_case(number: int, kind: str, rng: random.Random, folder: Path) -> Case:
    files = seed_files(kind)
    main = next(iter(files))
    mutations = (JSON_MUTATIONS if kind in ("gltf", "glb") else
                 BINARY_MUTATIONS if kind in ("ply_binary", "stl_binary") else TEXT_MUTATIONS)
    labels = []
    for _ in range(rng.randint(1, 3)):
        target = main if rng.random() < 0.8 or len(files) == 1 else rng.choice(list(files))
        if target not in files:
            continue
        mutation = rng.choice(mutations)
        if mutation is _gltf_json and not target.endswith((".gltf", ".glb")):
            mutation = _number
        labels.append(mutation(files, target, rng))
    folder.mkdir(parents=True, exist_ok=True)
    for name, data in files.items():
        (folder / name).write_bytes(data)
    return Case(number, kind, str(folder / main), labels)


# --- the worker: one case per line of stdin, one JSON line back --------------------------

WORKER = r"""
import json, sys, traceback, warnings
import numpy as np
from pyshade.errors import PyshadeError
from pyshade.render.renderer import get_renderer
from pyshade.scene.assets import load_asset
from pyshade.scene.assets.compose import asset_scene
renderer = None
for line in sys.stdin:
    path = line.strip()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            scene = asset_scene(load_asset(path), (16, 16))
            if renderer is None:
                renderer = get_renderer()
            image = renderer.render(scene, dtype="float32").color
        status = "ok" if np.isfinite(image).all() else "non-finite image"
        detail = ""
    except PyshadeError as exc:
        status, detail = "pyshade error", str(exc)[:200]
    except Exception as exc:
        status = "exception"
        detail = "".join(traceback.format_exception_only(type(exc), exc)).strip()[:300]
        detail += " | " + traceback.format_tb(exc.__traceback__)[-1].strip().replace("\n", " ")
    print(json.dumps({"status": status, "detail": detail}), flush=True)
"""


class Worker:
    """A child Python running WORKER; restarted after a crash or a hang."""

    def __init__(self) -> None:
        self.process: subprocess.Popen[str] | None = None

    def run(self, path: str, timeout: float) -> tuple[str, str]:
        if self.process is None or self.process.poll() is not None:
            self.process = subprocess.Popen([sys.executable, "-c", WORKER], text=True,
                                            stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                            stderr=subprocess.DEVNULL, env=os.environ.copy())
        assert self.process.stdin is not None and self.process.stdout is not None
        self.process.stdin.write(path + "\n")
        self.process.stdin.flush()
        # The first case also pays for the imports and the GL context.
        ready, _, _ = select.select([self.process.stdout], [], [], timeout + 30 * (
            not hasattr(self, "_warm")))
        self._warm = True
        if not ready:
            self.process.kill()
            self.process.wait()
            self.process = None
            return "hang", f"no answer in {timeout:g} s"
        line = self.process.stdout.readline()
        if not line:
            code = self.process.wait()
            self.process = None
            return "crash", f"worker exited with {code}"
        answer = json.loads(line)
        return answer["status"], answer["detail"]

    def close(self) -> None:
        if self.process is not None and self.process.poll() is None:
            assert self.process.stdin is not None
            self.process.stdin.close()
            self.process.wait(timeout=30)


FAILURES = ("exception", "hang", "crash", "non-finite image")


def fuzz(cases: int, seed: int, formats: tuple[str, ...] = FORMATS, timeout: float = 20.0,
         keep: Path | None = None, report: Callable[[str], None] = print) -> Counter[str]:
    """Run ``cases`` cases; the count of each outcome (failures reported one line each)."""
    rng = random.Random(seed)
    outcomes: Counter[str] = Counter()
    root = Path(tempfile.mkdtemp(prefix="pyshade-fuzz-")) if keep is None else keep
    worker = Worker()
    try:
        for number in range(cases):
            kind = formats[number % len(formats)]
            case = make_case(number, kind, rng, root / f"{number:05d}-{kind}")
            status, detail = worker.run(case.main, timeout)
            outcomes[status] += 1
            if status in FAILURES:
                report(f"case {number} {kind} {status}: {detail} [{'; '.join(case.mutations)}]"
                       f" {case.main}")
            else:  # only the failing cases stay (under --keep)
                shutil.rmtree(Path(case.main).parent, ignore_errors=True)
    finally:
        worker.close()
        if keep is None:
            shutil.rmtree(root, ignore_errors=True)
    return outcomes


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--formats", default=",".join(FORMATS),
                        help="comma-separated seed kinds: " + ", ".join(FORMATS))
    parser.add_argument("--timeout", type=float, default=20.0, help="seconds a case may take")
    parser.add_argument("--keep", type=Path, help="keep the failing cases' files here")
    args = parser.parse_args(argv)
    formats = tuple(f.strip() for f in args.formats.split(",") if f.strip())
    unknown = set(formats) - set(FORMATS)
    if unknown:
        parser.error(f"unknown format(s) {', '.join(sorted(unknown))}; choose from "
                     + ", ".join(FORMATS))
    outcomes = fuzz(args.cases, args.seed, formats, args.timeout, args.keep)
    print(", ".join(f"{k}: {v}" for k, v in sorted(outcomes.items())))
    return 1 if any(outcomes[k] for k in FAILURES) else 0


if __name__ == "__main__":
    sys.exit(main())
