"""Where glsl_eval finds a file: beside the calling test, then the current folder, then
pyshade's library; a user's file includes the library's and its own files; a compile
error names the user's file and line."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.errors import ShaderCompileError

S = ("vec3", [[0.0, 1.0, 0.0], [1.0, 1.0, 0.0]])
M = ("vec3", [[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
HALF_LAMBERT = [0.5, 0.5 * np.cos(np.pi / 4)]


def test_a_name_is_found_beside_the_calling_test_file(backend: str) -> None:
    # No near=: the folder of this file is the first place looked in.
    gpu = run_glsl_function("glsl/user/tone.glsl", "half_lambert", "float",
                            {"s": S, "m": M}, backend=backend)
    np.testing.assert_allclose(gpu, HALF_LAMBERT, atol=1e-7)


def test_then_in_the_current_folder(backend: str, tmp_path: Path,
                                    monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "mine.glsl").write_text("float twice(float x) { return 2.0 * x; }\n")
    monkeypatch.chdir(tmp_path)
    assert run_glsl_function("mine.glsl", "twice", "float", {"x": ("float", [1.5])},
                             backend=backend).tolist() == [3.0]


def test_then_in_the_library_and_the_fixture_looks_beside_the_test(glsl_function) -> None:
    assert glsl_function("math/safe_pow.glsl", "safe_pow", "float", x=("float", [2.0]),
                         f=("float", [3.0])).tolist() == [8.0]
    gpu = glsl_function("glsl/user/tone.glsl", "half_lambert", "float", s=S, m=M)
    np.testing.assert_allclose(gpu, HALF_LAMBERT, atol=1e-7)


def test_a_missing_file_says_where_it_was_looked_for(tmp_path: Path) -> None:
    with pytest.raises(ShaderCompileError, match=r"'nowhere\.glsl' not found in .*shaders"):
        run_glsl_function("nowhere.glsl", "f", "float", {"x": ("float", [1.0])},
                          near=tmp_path)


def test_a_compile_error_names_the_users_file_and_line(backend: str, tmp_path: Path) -> None:
    broken = tmp_path / "broken.glsl"
    broken.write_text('#include "lighting/lambert.glsl"\n\nfloat oops(float x) {\n'
                      "    return x +* 2.0;\n}\n")
    with pytest.raises(ShaderCompileError) as info:
        run_glsl_function(broken, "oops", "float", {"x": ("float", [1.0])}, backend=backend)
    assert f"{broken}:4:" in str(info.value)


def test_an_include_of_ones_own_missing_file_names_the_includer(tmp_path: Path) -> None:
    (tmp_path / "a.glsl").write_text('#include "missing.glsl"\n')
    with pytest.raises(ShaderCompileError, match=r"'missing\.glsl' \(included from .*a\.glsl\)"):
        run_glsl_function(tmp_path / "a.glsl", "f", "float", {"x": ("float", [1.0])})


def test_an_absolute_path_is_taken_as_it_is(backend: str, tmp_path: Path) -> None:
    path = tmp_path / "abs.glsl"
    path.write_text("float neg(float x) { return -x; }\n")
    elsewhere = tmp_path / "other"
    elsewhere.mkdir()
    cwd = os.getcwd()
    try:
        os.chdir(elsewhere)
        assert run_glsl_function(str(path), "neg", "float", {"x": ("float", [1.0])},
                                 backend=backend).tolist() == [-1.0]
    finally:
        os.chdir(cwd)
