"""A misspelt manifest key names the closest allowed one, as a scene file's does."""

from __future__ import annotations

from pathlib import Path

import pytest

from pyshade.batch.jobs.manifest import load_manifest
from pyshade.errors import SceneError


@pytest.mark.parametrize(("text", "expected"), [
    ('[[jobs]]\nscene = "s.toml"\noutput = "o"\nturntabel = 6\n',
     r"jobs\[0\]\.turntabel: unknown key; did you mean 'turntable'\? \(allowed: camera, "),
    ('[defualts]\nsize = [8, 8]\n', r": defualts: unknown key; did you mean 'defaults'\? "
     r"\(allowed: defaults, jobs\)"),
])
def test_manifest_key_typos_get_a_suggestion(tmp_path: Path, text: str, expected: str) -> None:
    path = tmp_path / "m.toml"
    path.write_text(text)
    with pytest.raises(SceneError, match=expected):
        load_manifest(path)
