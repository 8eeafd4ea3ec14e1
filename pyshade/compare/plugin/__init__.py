"""pytest plugin for testing shaders against CPU output (loaded automatically once
pyshade is installed: it is registered under the ``pytest11`` entry point).

Fixtures:

- ``pyshade_backend``: the backend name (``--pyshade-backend``, else PYSHADE_BACKEND,
  else auto); the test is skipped if no headless GL driver starts.
- ``pyshade_renderer``: a :class:`pyshade.Renderer` on that backend, shared per session.
- ``glsl_function``: ``glsl_function(include, name, returns, defines=(), stage=, call=,
  **arguments)`` runs one GLSL function over NumPy arrays on the GPU and returns a NumPy
  array (each argument given as ``(glsl_type, array)``; any basic GLSL type, samplers as
  :class:`GlslTexture`, out/inout parameters in the result's ``outputs``); a relative
  ``include`` is looked for beside the test file, in the current folder, then in
  pyshade's ``shaders/``. See :func:`pyshade.compare.glsl_eval.run_glsl_function`.

Helpers: :func:`assert_images_close`, which writes the two images and a diff heat-map
when it fails; :func:`assert_glsl_close` and :func:`ulp_error` for float32 results in
ULPs; hypothesis strategies for GLSL values in :mod:`pyshade.testing.strategies`.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pytest

from ...errors import BackendError
from ...gpu.context import parse_backend
from ...render.renderer import Renderer, get_renderer
from ..glsl_eval import GlslResult, GlslTexture, run_glsl_function
from ..images import compare_images, neighbourhood_mismatches, write_failure_images
from ..precision import assert_glsl_close, ulp_error

ARTIFACTS_ENV = "PYSHADE_TEST_ARTIFACTS"


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("pyshade")
    group.addoption("--pyshade-backend", default=None,
                    help="headless GL backend for pyshade's fixtures: egl, egl:N (EGL "
                    "device N), osmesa or auto (default: PYSHADE_BACKEND, else auto)")


@pytest.fixture(scope="session")
def pyshade_backend(request: pytest.FixtureRequest) -> str:
    choice = request.config.getoption("--pyshade-backend")
    if choice is not None:
        parse_backend(choice, "--pyshade-backend")  # a misspelt name errors, never skips
    try:
        return get_renderer(choice).backend
    except BackendError as exc:
        pytest.skip(f"no headless OpenGL: {exc}")


@pytest.fixture(scope="session")
def pyshade_renderer(pyshade_backend: str) -> Renderer:
    return get_renderer(pyshade_backend)


GlslFunction = Callable[..., GlslResult]


@pytest.fixture
def glsl_function(pyshade_backend: str, request: pytest.FixtureRequest) -> GlslFunction:
    near = Path(request.path).parent  # a relative file is looked for beside the test first

    def run(include: str | os.PathLike[str], name: str, returns: str,
            defines: tuple[str, ...] = (), stage: str = "fragment", call: str | None = None,
            **arguments: tuple[str, object]) -> GlslResult:
        return run_glsl_function(str(include), name, returns, arguments, defines=defines,
                                 backend=pyshade_backend, stage=stage, call=call, near=near)
    return run


def assert_images_close(actual: npt.ArrayLike, expected: npt.ArrayLike, *,
                        threshold: float = 1.0, position_tolerance: int = 0,
                        max_mismatch_fraction: float = 0.0, channels: int = 4,
                        name: str = "image", artifacts: str | os.PathLike[str] | None = None
                        ) -> None:
    """Fail unless the images agree within ``threshold`` per channel (8-bit levels for
    uint8 images, their own units otherwise).

    ``position_tolerance`` forgives a differing pixel if the other image has a matching
    one that many pixels away (edges and lines); ``max_mismatch_fraction`` allows that
    share of the pixels to differ anyway. On failure the actual and expected images and a
    diff heat-map go to ``artifacts`` (default: PYSHADE_TEST_ARTIFACTS, else a temporary
    folder) and the message says where.
    """
    a, e = np.asarray(actual), np.asarray(expected)
    if a.shape[:2] != e.shape[:2]:
        raise AssertionError(f"{name}: sizes differ, {a.shape[:2]} vs {e.shape[:2]}")
    result = compare_images(a, e, threshold, channels=channels)
    mismatched = result.mismatched
    if position_tolerance:
        mismatched = mismatched & neighbourhood_mismatches(a, e, threshold, position_tolerance,
                                                           channels)
    share = float(mismatched.mean())
    if share <= max_mismatch_fraction:
        return
    folder = Path(artifacts or os.environ.get(ARTIFACTS_ENV) or tempfile.mkdtemp(
        prefix="pyshade-"))
    paths = write_failure_images(folder, name, a, e, result)  # type: ignore[arg-type]
    raise AssertionError(
        f"{name}: {int(mismatched.sum())} of {mismatched.size} pixels ({100 * share:.3f} %) "
        f"differ by more than {threshold:g} (allowed {100 * max_mismatch_fraction:.3f} %); "
        f"max difference {result.max_difference:.4g}. Wrote " + ", ".join(map(str, paths)))


__all__ = ["GlslResult", "GlslTexture", "assert_glsl_close", "assert_images_close",
           "glsl_function", "pyshade_backend", "pyshade_renderer", "ulp_error"]

