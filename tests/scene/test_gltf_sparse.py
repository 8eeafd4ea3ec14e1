"""glTF 2.0 sparse accessors (section 3.6.2.3): a base (a bufferView's rows, or zeros
without one) with ``count`` rows replaced, at strictly increasing indices, by tightly
packed values. Each file is written here byte by byte; the expected positions are the
substitution done in the test with NumPy, not pyshade's reader."""

from __future__ import annotations

import base64
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pyshade.errors import MeshError
from pyshade.scene.assets import load_asset

# Two triangles of a unit quad in the z = 0 plane.
BASE = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], np.float32)
FACES = np.array([0, 1, 2, 0, 2, 3], np.uint16)


def _write(tmp_path: Path, sparse_rows: list[int], sparse_values: np.ndarray,
           with_base: bool = True, index_type: int = 5123) -> Path:
    index_dtype = {5121: "<u1", 5123: "<u2", 5125: "<u4"}[index_type]
    chunks = [FACES.tobytes(), BASE.tobytes() if with_base else b"",
              np.array(sparse_rows, index_dtype).tobytes(),
              sparse_values.astype("<f4").tobytes()]
    blob, views = b"", []
    for chunk in chunks:
        blob += b"\0" * (-len(blob) % 4)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": max(len(chunk), 1)})
        blob += chunk or b"\0"
    position: dict[str, Any] = {
        "componentType": 5126, "count": 4, "type": "VEC3",
        "sparse": {"count": len(sparse_rows),
                   "indices": {"bufferView": 2, "componentType": index_type},
                   "values": {"bufferView": 3}}}
    if with_base:
        position["bufferView"] = 1
    document = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0}]}],
        "accessors": [{"bufferView": 0, "componentType": 5123, "count": 6, "type": "SCALAR"},
                      position],
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64,"
                     + base64.b64encode(blob).decode()}]}
    path = tmp_path / "sparse.gltf"
    path.write_text(json.dumps(document))
    return path


def _positions(path: Path) -> np.ndarray:
    part = load_asset(path).parts[0]
    world = part.mesh.positions.astype(np.float64) + part.mesh.origin
    return np.unique(np.round(world, 6), axis=0)


def test_sparse_rows_replace_the_base(tmp_path: Path) -> None:
    lifted = np.array([[1, 1, 0.5], [0, 1, 0.25]], np.float32)
    expected = BASE.astype(np.float64).copy()
    expected[[2, 3]] = lifted
    got = _positions(_write(tmp_path, [2, 3], lifted))
    assert np.allclose(got, np.unique(np.round(expected, 6), axis=0))


@pytest.mark.parametrize("index_type", [5121, 5123, 5125])
def test_sparse_without_a_base_starts_from_zeros(tmp_path: Path, index_type: int) -> None:
    # Vertex 0 stays (0, 0, 0); the other three come from the sparse values.
    values = BASE[1:] * 2.0
    got = _positions(_write(tmp_path, [1, 2, 3], values, with_base=False,
                            index_type=index_type))
    expected = np.vstack([[0.0, 0.0, 0.0], values.astype(np.float64)])
    assert np.allclose(got, np.unique(np.round(expected, 6), axis=0))


@pytest.mark.parametrize("rows", [[3, 2], [1, 4]], ids=["not-increasing", "out-of-range"])
def test_bad_sparse_indices_are_one_clear_error(tmp_path: Path, rows: list[int]) -> None:
    with pytest.raises(MeshError, match="sparse indices must be strictly increasing"):
        load_asset(_write(tmp_path, rows, np.zeros((2, 3), np.float32)))


def test_sparse_indices_of_a_signed_type_are_refused_by_name(tmp_path: Path) -> None:
    path = _write(tmp_path, [1], np.zeros((1, 3), np.float32))
    document = json.loads(path.read_text())
    document["accessors"][1]["sparse"]["indices"]["componentType"] = 5122
    path.write_text(json.dumps(document))
    with pytest.raises(MeshError, match="sparse indices of component type 5122"):
        load_asset(path)


def test_a_sparse_object_of_the_wrong_shape_names_the_property(tmp_path: Path) -> None:
    path = _write(tmp_path, [1], np.zeros((1, 3), np.float32))
    document = json.loads(path.read_text())
    document["accessors"][1]["sparse"]["values"] = 3
    path.write_text(json.dumps(document))
    with pytest.raises(MeshError, match=r"accessors\[1\]\.sparse\.values is the number 3"):
        load_asset(path)
