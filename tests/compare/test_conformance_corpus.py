"""scripts/conformance.py on the public files committed under tests/assets: pyshade's
silhouette and unlit colour against pyrender's (through trimesh and yourdfpy), from one
camera, as the harness measures them on the whole corpus."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

from pyshade.render.renderer import get_renderer

from ..conftest import ROOT

ASSETS = ROOT / "tests" / "assets"
ROBOTS = ASSETS / "example-robot-data" / "robots"
FILES = [ASSETS / "Duck.glb",
         *sorted((ROBOTS / "double_pendulum_description").rglob("*.stl")),
         *sorted((ROBOTS / "double_pendulum_description").rglob("*.urdf")),
         *sorted((ROBOTS / "quadruped_description").rglob("*.obj")),
         *sorted((ROBOTS / "quadruped_description").rglob("*.urdf")),
         *sorted((ROBOTS / "ur_description").rglob("*.dae"))]


def _harness() -> ModuleType:
    spec = importlib.util.spec_from_file_location("conformance", ROOT / "scripts/conformance.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["conformance"] = module  # dataclasses look their module up by name
    spec.loader.exec_module(module)
    return module


conformance = _harness()  # sets PYOPENGL_PLATFORM=egl before pyrender is imported


@pytest.fixture(scope="module")
def peer() -> Any:
    pytest.importorskip("pyrender", reason="pyrender (installed by `make test`) is the peer")
    import pyrender
    offscreen = pyrender.OffscreenRenderer(128, 128)
    yield offscreen
    try:
        offscreen.delete()
    except Exception:  # another test's GL context may be current by now
        pass


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_committed_file_agrees_with_pyrender(path: Path, peer: Any) -> None:
    # pyrender draws on EGL; one backend is enough to check the file reading
    renderer = get_renderer("egl")
    result, images = conformance.compare(path, renderer, peer)
    assert result.coverage > 0.01, "the model is in view"
    assert result.silhouette >= conformance.SILHOUETTE_MIN, result
    assert result.passed, result
    assert len(images) == 4
