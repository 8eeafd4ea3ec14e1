"""One entry point: every API and command that takes a scene by path takes a TOML scene or
any model file, the suffix decides; a file camera aims into the model; model files get
the key, fill and back rig and a framing that fits their projected extent."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import pyshade
from pyshade.batch import turntable
from pyshade.batch.jobs import load_manifest, run_batch
from pyshade.cli import main
from pyshade.errors import SceneError
from pyshade.render import Renderer
from pyshade.scene import load_scene
from pyshade.scene.assets import READERS, load_asset, model_suffixes, register_reader
from pyshade.scene.assets.camera import default_lights, look_at_point, orbit_camera
from pyshade.scene.files import model_file_scene, readable_suffixes

from ..conftest import ROOT, SCENES
from ..support import asset_reader

ASSETS = ROOT / "tests" / "assets"
MODELS = ("Duck.glb", "BoxTextured.glb", "link.obj", "ball.stl", "ball.off", "scan.ply",
          "scene.gltf")


def _coverage(image: np.ndarray) -> float:
    return float((image[..., 3] > 0).mean())


@pytest.mark.parametrize("name", MODELS)
def test_load_scene_reads_model_files_as_the_render_command_draws_them(
        renderer: Renderer, name: str) -> None:
    scene = load_scene(ASSETS / name)
    assert scene.output_encoding == "srgb" and scene.source == str(ASSETS / name)
    via_path = pyshade.render_frame(ASSETS / name, size=(40, 40), backend=renderer.backend)
    made = model_file_scene(ASSETS / name, quiet=True)
    expected = renderer.render(made, size=(40, 40)).color
    np.testing.assert_array_equal(via_path.color, expected)
    assert _coverage(expected) > 0.02


def test_an_unknown_suffix_is_one_error_listing_what_is_read(tmp_path: Path) -> None:
    path = tmp_path / "notes.txt"
    path.write_text("hello")
    for call in (load_scene, pyshade.render):
        with pytest.raises(SceneError) as info:
            call(path)
        message = str(info.value)
        assert str(path) in message and "'.txt'" in message
        assert all(suffix in message for suffix in readable_suffixes())
    assert readable_suffixes()[0] == ".toml" and set(model_suffixes()) >= {
        ".obj", ".gltf", ".glb", ".ply", ".stl", ".off"}


def test_a_registered_suffix_reaches_every_entry_point(tmp_path: Path,
                                                       capsys: pytest.CaptureFixture[str]
                                                       ) -> None:
    copy = tmp_path / "ball.mystl"
    shutil.copy(ASSETS / "ball.stl", copy)
    with pytest.raises(SceneError, match="neither a scene file nor a model file"):
        load_scene(copy)
    register_reader(".mystl", ".stl", "read_stl")  # one line, as a new format adds itself
    try:
        scene = load_scene(copy)
        assert scene.objects[0].mesh.triangle_count == load_asset(
            ASSETS / "ball.stl").triangle_count
        assert main(["info", str(copy)]) == 0
        assert "triangles" in capsys.readouterr().out
        scene_file = tmp_path / "s.toml"
        scene_file.write_text('[[objects]]\nmesh = "ball.mystl"\n')
        assert len(load_scene(scene_file).objects) == 1
    finally:
        del READERS[".mystl"]


def test_render_info_and_turntable_commands_take_model_files(
        renderer: Renderer, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "duck.png"
    assert main(["render", str(ASSETS / "Duck.glb"), "-o", str(out), "--size", "32x32",
                 "--backend", renderer.backend]) == 0
    expected = renderer.render(load_scene(ASSETS / "Duck.glb"), size=(32, 32)).color
    with Image.open(out) as image:
        np.testing.assert_array_equal(np.asarray(image.convert("RGBA")), expected)
    assert main(["turntable", str(ASSETS / "link.obj"), "-o", str(tmp_path / "spin"),
                 "--frames", "3", "--size", "24x24", "--backend", renderer.backend]) == 0
    assert len(list((tmp_path / "spin").glob("*.png"))) == 3
    assert main(["info", str(SCENES / "spot.toml")]) == 0
    text = capsys.readouterr().out
    assert "scene, " in text and "object " in text and "output encoding linear" in text


def test_show_takes_a_model_file(renderer: Renderer, capsys: pytest.CaptureFixture[str]
                                 ) -> None:
    frame = pyshade.show(ASSETS / "ball.stl", size=(24, 24), backend=renderer.backend)
    assert "not in a notebook" in capsys.readouterr().out
    expected = renderer.render(load_scene(ASSETS / "ball.stl"), size=(24, 24)).color
    np.testing.assert_array_equal(frame.color, expected)


def test_a_batch_job_takes_a_model_file(renderer: Renderer, tmp_path: Path) -> None:
    manifest = tmp_path / "m.toml"
    manifest.write_text(f'[[jobs]]\nscene = "{ASSETS / "ball.off"}"\noutput = "out/ball"\n'
                        'size = [24, 24]\n')
    summary = run_batch(load_manifest(manifest), progress=False, backend=renderer.backend)
    assert not summary.failures and summary.rendered == 1
    with Image.open(tmp_path / "out/ball.png") as image:
        got = np.asarray(image.convert("RGBA"))
    np.testing.assert_array_equal(got, renderer.render(load_scene(ASSETS / "ball.off"),
                                                      size=(24, 24)).color)


def test_look_at_point_is_the_middle_of_the_view_ray_inside_the_box() -> None:
    bounds = np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]])
    # Along -z from z = 5 through x = 0.5: enters at z = 1, leaves at z = -1.
    point = look_at_point(np.array([0.5, 0.0, 5.0]), np.array([0.0, 0.0, -1.0]), bounds)
    np.testing.assert_allclose(point, [0.5, 0.0, 0.0])
    # Diagonal ray from a corner's far side: enters at (1, 1, 1), leaves at (-1, -1, -1).
    d = -np.ones(3) / math.sqrt(3)
    np.testing.assert_allclose(look_at_point(np.full(3, 4.0), d, bounds), [0, 0, 0],
                               atol=1e-12)
    # A ray that misses aims at its point nearest the box centre (here 5 in front).
    miss = look_at_point(np.array([3.0, 0.0, 5.0]), np.array([0.0, 0.0, -1.0]), bounds)
    np.testing.assert_allclose(miss, [3.0, 0.0, 0.0])
    # From inside the box: the middle of the rest of the ray.
    np.testing.assert_allclose(look_at_point(np.zeros(3), np.array([1.0, 0, 0]), bounds),
                               [0.5, 0, 0])


def test_orbiting_a_file_camera_circles_the_model(renderer: Renderer) -> None:
    scene = load_scene(ASSETS / "Duck.glb").with_size((48, 48))
    parts, _ = asset_reader.gltf(ASSETS / "Duck.glb")  # the tests' own reader's bounds
    world = np.concatenate([np.asarray(p.corners["positions"]) @ p.matrix[:3, :3].T
                            + p.matrix[:3, 3] for p in parts])
    low, high = world.min(axis=0), world.max(axis=0)
    target = np.asarray(scene.camera.target)
    assert ((low - 1e-9 <= target) & (target <= high + 1e-9)).all()
    covered = [_coverage(renderer.render(view).color) for view in turntable(scene, 6)]
    first = covered[0]
    assert first > 0.02 and min(covered) > first / 3, covered


@pytest.mark.parametrize(("azimuth", "elevation"), [(0, 0), (30, 20), (90, 60), (-140, -30)])
def test_framing_fits_the_projected_extent(azimuth: float, elevation: float) -> None:
    bounds = np.array([[-4.0, -0.2, -0.5], [4.0, 0.2, 0.5]])  # long and thin
    for size in ((64, 64), (96, 48)):
        camera = orbit_camera(bounds, size, azimuth, elevation)
        corners = np.array([[x, y, z] for x in bounds[:, 0] for y in bounds[:, 1]
                            for z in bounds[:, 2]])
        clip = np.c_[corners, np.ones(8)] @ (camera.projection_matrix()
                                              @ camera.view_matrix()).T
        ndc = clip[:, :2] / clip[:, 3:]
        # Inside, and touching the 2 % margin on one side: not framed for a sphere.
        assert np.abs(ndc).max() <= 1.0 and np.abs(ndc).max() > 0.97, ndc


def test_azimuth_and_elevation_are_as_documented() -> None:
    bounds = np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]])
    for azimuth, elevation, along in ((0, 0, (0, 0, 1)), (90, 0, (1, 0, 0)),
                                      (180, 0, (0, 0, -1)), (0, 90, (0, 1, 0))):
        eye = np.asarray(orbit_camera(bounds, (32, 32), azimuth, elevation).eye)
        np.testing.assert_allclose(eye / np.linalg.norm(eye), along, atol=1e-9)


def test_the_light_rig_leaves_no_visible_face_black(renderer: Renderer) -> None:
    # A sphere of albedo 0.5 from 12 views: every pixel the camera sees is lit above 5 %
    # luminance (sRGB-encoded, as the model file's image is written).
    mesh = pyshade.load_mesh(ASSETS / "ball.stl")
    objects = (pyshade.SceneObject(mesh, pyshade.Material(diffuse=(0.5, 0.5, 0.5),
                                                          specular=(0, 0, 0))),)
    bounds = np.array(mesh.bounds)
    for azimuth in range(0, 360, 30):
        camera = orbit_camera(bounds, (48, 48), azimuth, (azimuth % 90) - 45)
        lights = default_lights(camera)
        assert [light.type for light in lights] == ["directional"] * 3 + ["ambient"]
        image = renderer.render(pyshade.Scene(camera=camera, lights=lights, objects=objects),
                                encoding="srgb").color
        seen = image[..., 3] > 0
        luminance = image[..., :3].astype(float) @ [0.2126, 0.7152, 0.0722] / 255
        assert (luminance[seen] < 0.05).mean() <= 0.05 and luminance[seen].min() > 0.05
