"""examples/web/threejs: pyshade's gles300 programs as three.js RawShaderMaterials (the
std140 blocks as three UniformsGroups of pyshade's packed bytes, textures as
DataTextures, vertex colours as geometry attributes, sRGB output through a float render
target and pyshade's encode pass) draw what the twin draws, served over HTTP from the
page's folder only, with no request leaving it."""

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

from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.scene import Scene, load_scene

from ..conftest import ROOT, SCENES
from ..features.test_textures import TRILINEAR_TOLERANCE, TRILINEAR_WORST
from ..support.browser import SWIFTSHADER_SUBPIXEL_BITS, Browser, ShownPage
from ..support.reference_check import check_image_against_reference

SIZE = (64, 48)
EXAMPLE = ROOT / "examples" / "web" / "threejs" / "make_page.py"
ASSETS = ROOT / "tests" / "assets"
PAGE_FILES = ["index.html", "pyshade_three.js", "three.bundle.min.js"]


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


def _make_page(scene: Path, folder: Path, shading: str | None) -> None:
    chosen = [] if shading is None else ["--shading", shading]
    done = _run_example(scene, folder, *chosen)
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


def _expected(scene_file: Path, shading: str | None) -> Scene:
    """The scene the page shows: the file at the test size, shaded as asked."""
    scene = load_scene(scene_file).with_size(SIZE)
    if shading is not None:
        scene = replace(scene, objects=tuple(replace(obj, shading=shading)
                                             for obj in scene.objects))
    return scene


def _drawn(browser: Browser, served: tuple[str, Path], scene_file: Path,
           shading: str | None) -> np.ndarray:
    """The canvas of the example's page for ``scene_file``, after checking that the page
    asked for its own three files only and that three made one draw call per object
    (and one for the sRGB pass of an sRGB scene)."""
    url, folder = served
    _make_page(scene_file, folder / "site", shading)
    requests: list[str] = []
    shown = _open(browser, url + "site/index.html", requests)
    # Only the page's own three files: three.js and the textures come from the folder.
    assert sorted({r.removeprefix(url + "site/") for r in requests}) == PAGE_FILES
    scene = load_scene(scene_file)
    encoded = scene.output_encoding == "srgb"
    assert shown.page.evaluate("window.pyshade.encoded") is encoded
    assert shown.page.evaluate("window.pyshade.renderer.info.render.calls") == \
        len(scene.objects) + encoded
    drawn = shown.pixels()
    assert (drawn[..., :3] != drawn[0, 0, :3]).any(), "the page drew nothing"
    return drawn


def _check(browser: Browser, served: tuple[str, Path], scene_file: Path,
           shading: str | None, name: str) -> Scene:
    """The page against the twin with the suite's bounds (interior within 1/255, edges
    within 0.5 % of the covered pixels, the twin snapped to SwiftShader's 4 bits)."""
    expected = _expected(scene_file, shading)
    check_image_against_reference(_drawn(browser, served, scene_file, shading),
                                  np.zeros(SIZE[::-1], bool), expected,
                                  f"threejs-{name}-{shading}", SWIFTSHADER_SUBPIXEL_BITS)
    return expected


# One scene in every shading model the example draws, and one of several lights and
# objects as its file shades them.
@pytest.mark.parametrize(("scene", "shading"), [
    ("single_directional", "flat"), ("single_directional", "gouraud"),
    ("single_directional", "phong"), ("mixed_lights", None)])
def test_the_threejs_page_draws_the_twins_image(browser: Browser, served: tuple[str, Path],
                                                scene: str, shading: str | None) -> None:
    _check(browser, served, SCENES / f"{scene}.toml", shading, scene)


def _textured_parts() -> tuple[str, str, list[str]]:
    """textured.toml as (its camera, render and lights; the trilinear floor; the three
    bilinear objects), each object's [[objects]] table with its material."""
    head, floor, *bilinear = (SCENES / "textured.toml").read_text().split("\n[[objects]]\n")
    assert 'filter = "trilinear"' in floor and len(bilinear) == 3
    return head, floor, bilinear


def _scene_file(folder: Path, name: str, head: str, objects: list[str]) -> Path:
    path = folder / f"{name}.toml"
    path.write_text("\n[[objects]]\n".join([head, *objects]))
    return path


def test_textures_match_the_twin(browser: Browser, served: tuple[str, Path]) -> None:
    # textured.toml without its trilinear floor (below): bilinear float checkers with
    # repeat (a Phong sphere), mirrored repeat (a Gouraud torus) and clamp (a flat cube),
    # tiled by scale, as THREE.DataTextures of RGBA32F texels.
    head, _, bilinear = _textured_parts()
    _check(browser, served, _scene_file(served[1], "bilinear", head, bilinear), None,
           "textures")


# Image textures, sRGB-encoded as files are (THREE.SRGBColorSpace, SRGB8_ALPHA8: decoded
# before filtering), and the emission and specular maps, on each shading model.
MAPPED = """
mesh = "{mesh}"
shading = "{shading}"
transform = {{ translate = [{x}, 0.0, 0.0], rotate = [30.0, 20.0, 0.0] }}
[objects.material]
diffuse = 1.0
specular = 0.7
shininess = 30
texture = {{ image = "checker.png", wrap = "{wrap}", scale = [2.0, 2.0] }}
[objects.material.emission_texture]
checker = [6, 3]
checker_colors = [[0.3, 0.1, 0.0], [0.0, 0.05, 0.2]]
filter = "nearest"
wrap = "mirror"
scale = [1.5, 1.5]
[objects.material.specular_texture]
checker = [4, 4]
checker_colors = [[1.0, 1.0, 1.0], [0.1, 0.1, 0.1]]
"""


def test_image_textures_and_material_maps_match_the_twin(
        browser: Browser, served: tuple[str, Path]) -> None:
    head, _, _ = _textured_parts()
    (served[1] / "checker.png").write_bytes((ASSETS / "checker.png").read_bytes())
    objects = [MAPPED.format(mesh=mesh, shading=shading, x=x, wrap=wrap)
               for mesh, shading, x, wrap in (("sphere", "phong", -1.1, "repeat"),
                                              ("torus", "gouraud", 0.1, "mirror"),
                                              ("cube", "flat", 1.2, "clamp"))]
    scene = _check(browser, served, _scene_file(served[1], "mapped", head, objects), None,
                   "maps")
    for obj in scene.objects:
        material = obj.material
        assert material.texture is not None and material.texture.image is not None
        assert material.texture.srgb
        assert material.emission_texture is not None and material.specular_texture is not None


# Trilinear: the browser picks mipmap levels from its own derivatives, as every GPU does;
# held to the bound the page's own test states (tests/web/test_web_features.py): never
# more than the suite's 12/255, at most 8 % of the floor's pixels beyond 4/255.
TRILINEAR_SHARE = 0.08


def test_a_trilinear_texture_keeps_the_suites_trilinear_bound(
        browser: Browser, served: tuple[str, Path]) -> None:
    head, floor, _ = _textured_parts()
    scene_file = _scene_file(served[1], "floor", head, [floor])
    drawn = _drawn(browser, served, scene_file, None)
    scene = _expected(scene_file, None)
    reference = render_reference(scene, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    expected = to_unorm8(reference.color, scene.output_encoding).astype(int)
    error = np.abs(drawn.astype(int) - expected)[..., :3].max(-1)[reference.object_id == 1]
    assert error.max() <= round(TRILINEAR_WORST * 255)
    assert (error > round(TRILINEAR_TOLERANCE * 255)).mean() <= TRILINEAR_SHARE


# A mesh file with vertex colours (in_color; flat shading reads the face's mean), drawn as
# `pyshade render MODEL` frames it: lit by the default rig and written sRGB.
@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_vertex_colours_match_the_twin(browser: Browser, served: tuple[str, Path],
                                       shading: str) -> None:
    scene = _check(browser, served, ASSETS / "scan.ply", shading, "vertex-colours")
    assert scene.objects[0].mesh.colors is not None and scene.output_encoding == "srgb"


def test_srgb_output_is_encoded_as_pyshade_render_encodes_it(
        browser: Browser, served: tuple[str, Path]) -> None:
    text = (SCENES / "mixed_lights.toml").read_text()
    assert "\n[render]\n" in text
    scene_file = served[1] / "mixed_lights_srgb.toml"
    scene_file.write_text(text.replace("\n[render]\n", '\n[render]\noutput_encoding = "srgb"\n'))
    drawn = _drawn(browser, served, scene_file, None)
    scene = _expected(scene_file, None)
    check_image_against_reference(drawn, np.zeros(SIZE[::-1], bool), scene,
                                  "threejs-srgb", SWIFTSHADER_SUBPIXEL_BITS)
    # Not the linear image: the encoding happened (mid-tones rise by tens of steps).
    reference = render_reference(scene, subpixel_bits=SWIFTSHADER_SUBPIXEL_BITS)
    linear = to_unorm8(reference.color, "linear")
    assert (drawn[..., :3].astype(int) - linear[..., :3]).max() > 30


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


@pytest.mark.parametrize(("scene_name", "left_out"), [
    ("shadows.toml", "shadow maps (drawn unshadowed)"),
    ("blended sphere", "transparency and opacity maps (drawn opaque)"),
    ("reflections.toml", "reflections and the mirror (drawn without)"),
])
def test_what_the_example_leaves_out_is_named_and_drawn_without(
        browser: Browser, served: tuple[str, Path], scene_name: str, left_out: str) -> None:
    # pyshade's own page draws these in passes of its own; one three.js material per
    # object does not, so the example warns and draws the scene without them (no
    # sampler left unbound), which the twin of the stripped scene then holds.
    sys.path.insert(0, str(EXAMPLE.parent))
    try:
        from make_page import without_what_the_example_leaves_out
    finally:
        sys.path.remove(str(EXAMPLE.parent))
    url, folder = served
    scene_file = SCENES / scene_name
    if scene_name == "blended sphere":  # transparency.toml's floor is trilinear: its own bound
        scene_file = folder / "blended.toml"
        scene_file.write_text((SCENES / "single_directional.toml").read_text()
                              + 'opacity = 0.4\nalpha_mode = "blend"\n')
    done = _run_example(scene_file, folder / "site")
    assert done.returncode == 0, done.stderr
    assert f"this example does not draw {left_out}" in done.stderr
    stripped, notes = without_what_the_example_leaves_out(_expected(scene_file, None))
    assert any(left_out in note for note in notes)
    shown = _open(browser, url + "site/index.html", [])
    check_image_against_reference(shown.pixels(), np.zeros(SIZE[::-1], bool), stripped,
                                  f"threejs-{scene_name}", SWIFTSHADER_SUBPIXEL_BITS)


# A metal with vertex colours (Material.vertex_color_specular: the part k of rho_s the
# colour multiplies, a glTF metal's base x metallic): the glue sets u_vertex_color_specular
# per object as a material uniform (an unset one reads 0, the classic highlight, which
# the twin's bound tells apart).
@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_vertex_coloured_metals_match_the_twin(browser: Browser, served: tuple[str, Path],
                                               shading: str) -> None:
    from ..features.test_vertex_colored_specular import _scene

    sys.path.insert(0, str(EXAMPLE.parent))
    try:
        from make_page import write_scene_page
    finally:
        sys.path.remove(str(EXAMPLE.parent))
    url, folder = served
    scene = _scene(shading).with_size(SIZE)
    assert all(obj.material.vertex_color_specular != (0.0, 0.0, 0.0) for obj in scene.objects)
    write_scene_page(scene, folder / "site")
    shown = _open(browser, url + "site/index.html", [])
    check_image_against_reference(shown.pixels(), np.zeros(SIZE[::-1], bool), scene,
                                  f"threejs-vertex-colored-specular-{shading}",
                                  SWIFTSHADER_SUBPIXEL_BITS)
