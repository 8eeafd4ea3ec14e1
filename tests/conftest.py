"""Fixtures: every GPU test runs once per backend (EGL, OSMesa).

A backend that cannot start here is skipped, unless PYSHADE_REQUIRE_BACKENDS names it
(CI sets egl,osmesa): then its tests fail, so a missing driver cannot pass silently.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from pyshade.context import get_context
from pyshade.errors import BackendError
from pyshade.render import Renderer, get_renderer

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"
ARTIFACTS = ROOT / "test-artifacts"
REQUIRED = {b.strip() for b in os.environ.get("PYSHADE_REQUIRE_BACKENDS", "").split(",") if b}


@pytest.fixture(scope="session", params=["egl", "osmesa"])
def backend(request: pytest.FixtureRequest) -> str:
    name: str = request.param
    try:
        get_context(name)
    except BackendError as exc:
        if name in REQUIRED:
            pytest.fail(f"backend {name} is required (PYSHADE_REQUIRE_BACKENDS) but: {exc}")
        pytest.skip(f"backend {name} unavailable: {exc}")
    return name


@pytest.fixture(scope="session")
def renderer(backend: str) -> Renderer:
    return get_renderer(backend)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20261213)
