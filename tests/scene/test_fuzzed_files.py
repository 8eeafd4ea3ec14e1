"""scripts/fuzz_files.py at a fixed seed: mutated OBJ/MTL, PLY, STL, OFF, glTF, GLB, DAE
and URDF files end in a finite image or one of pyshade's errors, never another
exception, a hang or a crash; and the crashes it found, each as a file written here."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from pyshade.errors import MeshError
from pyshade.scene.assets import load_asset

from ..support.scripts import load_script

fuzz_files = load_script("scripts/fuzz_files.py", "fuzz_files")


def test_fixed_seed_run_has_no_failures() -> None:
    failures: list[str] = []
    outcomes = fuzz_files.fuzz(300, seed=24, report=failures.append)
    assert failures == []
    assert sum(outcomes.values()) == 300
    assert outcomes["ok"] > 30 and outcomes["pyshade error"] > 30  # both kinds reached


def test_every_seed_renders_unmutated(tmp_path: Path) -> None:
    for kind in fuzz_files.FORMATS:
        folder = tmp_path / kind
        folder.mkdir()
        files = fuzz_files.seed_files(kind)
        for name, data in files.items():
            (folder / name).write_bytes(data)
        asset = load_asset(folder / next(iter(files)))
        assert asset.triangle_count >= 4, kind


def _gltf(tmp_path: Path, change: dict[str, object]) -> Path:
    files = fuzz_files.seed_files("gltf")
    document = json.loads(files["t.gltf"])
    for dotted, value in change.items():
        *head, last = dotted.split(".")
        node = document
        for key in head:
            node = node[int(key)] if key.isdigit() else node[key]
        node[int(last) if last.isdigit() else last] = value
    (tmp_path / "t.bin").write_bytes(files["t.bin"])
    path = tmp_path / "t.gltf"
    path.write_text(json.dumps(document))
    return path


@pytest.mark.parametrize(("change", "message"), [
    ({"buffers.0.uri": 7}, r"buffers\[0\]\.uri is the number 7; it must be a string"),
    ({"materials": [1, 2]}, r"materials is an array; it must be an array of objects"),
    ({"bufferViews.0": [[0]]}, r"bufferViews is an array; it must be an array of objects"),
    ({"cameras.0.perspective": 3}, r"cameras\[0\]\.perspective is the number 3"),
    ({"nodes.0.mesh": -1}, r"nodes\[0\]\.mesh is the number -1; it must be an index"),
    ({"nodes.0.translation": [0, "x", 0]}, r"translation is an array; it must be 3 finite"),
    ({"nodes.0.scale": [0, 0, 0]}, r"part .* cannot draw: the model matrix is singular"),
    ({"nodes.0.translation": [float("nan"), 0, 0]}, r"translation is an array; it must be "
                                                    r"3 finite numbers"),
    ({"nodes.0.translation": [1e300, 0, 0]}, r"cannot draw: the model matrix is too large"),
    ({"nodes.0.children": [0]}, r"node 0 is reached twice"),  # it hung the reader
])
def test_gltf_shapes_are_one_clear_error(tmp_path: Path, change: dict[str, object],
                                         message: str) -> None:
    with pytest.raises(MeshError, match=message):
        load_asset(_gltf(tmp_path, change))
