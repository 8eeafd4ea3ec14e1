"""A GLSL file that does not exist is reported by the path it was given: an absolute path
is not looked for under the shader folder."""

from __future__ import annotations

from pathlib import Path

import pytest

from pyshade.errors import ShaderCompileError
from pyshade.variant.source import assemble, shader_root


def test_a_missing_absolute_path_is_named_as_given(tmp_path: Path) -> None:
    missing = tmp_path / "nope.glsl"
    with pytest.raises(ShaderCompileError) as caught:
        assemble(str(missing))
    assert str(caught.value) == f"GLSL file {str(missing)!r} does not exist"


def test_a_missing_relative_path_is_named_under_the_shader_folder() -> None:
    with pytest.raises(ShaderCompileError, match=r"'math/nope\.glsl' not found under .*shaders"):
        assemble("math/nope.glsl", (), shader_root())
