"""Fixtures: every GPU test runs once per backend (EGL, OSMesa).

A backend that cannot start here is skipped, unless PYSHADE_REQUIRE_BACKENDS names it
(CI sets egl,osmesa): then its tests fail, so a missing driver cannot pass silently.
Window tests get a virtual X display from ``display`` (required with
PYSHADE_REQUIRE_WINDOW=1, as in CI).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings

from pyshade.errors import BackendError
from pyshade.gpu.context import get_context
from pyshade.render import Renderer, get_renderer

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"
ARTIFACTS = ROOT / "test-artifacts"
REQUIRED = {b.strip() for b in os.environ.get("PYSHADE_REQUIRE_BACKENDS", "").split(",") if b}

# In CI (CI=true) hypothesis draws the same examples every run, so a submission's result
# does not depend on its luck; on a developer's machine it keeps exploring.
settings.register_profile("ci", derandomize=True, deadline=None)
if os.environ.get("CI"):
    settings.load_profile("ci")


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


@pytest.fixture(scope="session")
def display() -> Iterator[str]:
    """A virtual X display (Xvfb); CI requires it with PYSHADE_REQUIRE_WINDOW=1."""
    required = os.environ.get("PYSHADE_REQUIRE_WINDOW") == "1"
    missing = [name for name in ("Xvfb",) if shutil.which(name) is None]
    try:
        import glfw  # noqa: F401
    except ImportError:
        missing.append("the glfw package")
    if missing:
        if required:
            pytest.fail(f"the window test needs {', '.join(missing)}")
        pytest.skip(f"no {', '.join(missing)}")
    number = 90 + os.getpid() % 50
    server = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "640x480x24", "-nolisten",
                               "tcp"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    socket = Path(f"/tmp/.X11-unix/X{number}")
    for _ in range(100):
        if socket.exists() or server.poll() is not None:
            break
        time.sleep(0.05)
    if server.poll() is not None:
        pytest.fail(f"Xvfb :{number} did not start")
    yield f":{number}"
    server.terminate()
    server.wait(timeout=10)
