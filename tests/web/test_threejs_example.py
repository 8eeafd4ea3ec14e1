"""examples/web/threejs: pyshade's gles300 programs as three.js RawShaderMaterials (the
std140 blocks as three UniformsGroups of pyshade's packed bytes) draw what the twin
draws, served over HTTP from the page's folder only, with no request leaving it."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from collections.abc import Iterator
from dataclasses import replace
from functools import partial
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import numpy as np
import pytest

from pyshade.scene import load_scene

from ..conftest import ROOT, SCENES
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser, ShownPage
from ..support.reference_check import check_image_against_reference

SIZE = (64, 48)
EXAMPLE = ROOT / "examples" / "web" / "threejs" / "make_page.py"


class _QuietHandler(SimpleHTTPRequestHandler):
    """Serves the test folder without a log line per request in the test output."""

    def log_message(self, format: str, *args: object) -> None:
        pass


@pytest.fixture
def served(tmp_path: Path) -> Iterator[tuple[str, Path]]:
    """A localhost HTTP server of tmp_path (module scripts load from http only)."""
    server = ThreadingHTTPServer(("127.0.0.1", 0),
                                 partial(_QuietHandler, directory=str(tmp_path)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/", tmp_path
    finally:
        server.shutdown()
        server.server_close()


def _run_example(scene: Path, folder: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    # As a user runs it: the script, in its own process, with pyshade importable.
    return subprocess.run([sys.executable, str(EXAMPLE), str(scene), "-o", str(folder),
                           "--size", f"{SIZE[0]}x{SIZE[1]}", *extra], capture_output=True,
                          text=True, env={**os.environ, "PYTHONPATH": str(ROOT)})


def _make_page(scene: str, folder: Path, shading: str | None) -> None:
    chosen = [] if shading is None else ["--shading", shading]
    done = _run_example(SCENES / f"{scene}.toml", folder, *chosen)
    assert done.returncode == 0, done.stderr


def _open(browser: Browser, url: str, requests: list[str]) -> ShownPage:
    page = browser.new_page(SIZE)
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.on("request", lambda request: requests.append(request.url))
    page.goto(url)
    page.wait_for_function("window.pyshade && (window.pyshade.ready || window.pyshade.error)",
                           timeout=60_000)
    error = page.evaluate("window.pyshade.error")
    assert error is None and not errors, error or errors
    return ShownPage(page)


# One scene in every shading model the example draws, and one of several lights and
# objects as its file shades them.
@pytest.mark.parametrize(("scene", "shading"), [
    ("single_directional", "flat"), ("single_directional", "gouraud"),
    ("single_directional", "phong"), ("mixed_lights", None)])
def test_the_threejs_page_draws_the_twins_image(browser: Browser, served: tuple[str, Path],
                                                scene: str, shading: str | None) -> None:
    url, folder = served
    _make_page(scene, folder / "site", shading)
    requests: list[str] = []
    shown = _open(browser, url + "site/index.html", requests)
    # Only the page's own three files: three.js comes from the folder, not a CDN.
    assert sorted({r.removeprefix(url + "site/") for r in requests}) == \
        ["index.html", "pyshade_three.js", "three.bundle.min.js"]
    expected_scene = load_scene(SCENES / f"{scene}.toml").with_size(SIZE)
    if shading is not None:
        expected_scene = replace(expected_scene, objects=tuple(
            replace(obj, shading=shading) for obj in expected_scene.objects))
    # three's renderer made the draw calls, one per object.
    assert shown.page.evaluate("window.pyshade.renderer.info.render.calls") == \
        len(expected_scene.objects)
    drawn = shown.pixels()
    assert (drawn[..., :3] != drawn[0, 0, :3]).any(), "the page drew nothing"
    check_image_against_reference(drawn, np.zeros(SIZE[::-1], bool), expected_scene,
                                  f"threejs-{scene}-{shading}", SWIFTSHADER_SUBPIXEL_BITS)


def test_a_wireframe_object_is_refused_by_name(tmp_path: Path) -> None:
    text = (SCENES / "single_directional.toml").read_text()
    wired = tmp_path / "wired.toml"
    wired.write_text(text.replace('mesh = "sphere"', 'mesh = "sphere"\nshading = "wireframe"'))
    done = _run_example(wired, tmp_path / "site")
    assert done.returncode == 2
    assert "wired.toml: objects[0].shading: wireframe is not drawn by this example" \
        in done.stderr
    assert not (tmp_path / "site").exists()  # nothing half-written
    assert _run_example(wired, tmp_path / "site", "--shading", "phong").returncode == 0
