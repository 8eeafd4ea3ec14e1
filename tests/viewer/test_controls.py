"""pyshade view's controls, without a window: keys and mouse to scene changes, the status
line, what a file becomes, and the file watcher."""

from __future__ import annotations

import math
import os
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.errors import MeshError, SceneError
from pyshade.scene import load_scene
from pyshade.viewer import controls
from pyshade.viewer.controls import Orbit, ViewState, apply, press
from pyshade.viewer.opened import load_view_source
from pyshade.viewer.watch import FileWatcher, glsl_files, scene_files

SCENES = Path(__file__).resolve().parents[2] / "scenes"


def _press(scene_name: str, *keys: str) -> tuple[ViewState, object]:
    scene = load_scene(SCENES / f"{scene_name}.toml")
    state = ViewState()
    for key in keys:
        state, _ = press(state, key, scene)
    return state, apply(scene, state)


def test_untouched_state_is_the_scene_itself() -> None:
    scene = load_scene(SCENES / "mirror.toml")
    drawn = apply(scene, ViewState())
    assert drawn.camera == scene.camera and drawn.lights == scene.lights
    assert [o.shading for o in drawn.objects] == [o.shading for o in scene.objects]
    assert [o.material for o in drawn.objects] == [o.material for o in scene.objects]


@pytest.mark.parametrize(("key", "shading"), [("1", "wireframe"), ("2", "flat"),
                                              ("3", "gouraud"), ("4", "phong")])
def test_number_keys_set_every_objects_shading(key: str, shading: str) -> None:
    state, drawn = _press("textured", key)
    assert state.shading == shading
    assert {o.shading for o in drawn.objects} == {shading}  # type: ignore[attr-defined]
    _back, drawn = _press("textured", key, "0")
    original = load_scene(SCENES / "textured.toml")
    assert [o.shading for o in drawn.objects] == [o.shading for o in original.objects]  # type: ignore[attr-defined]


def test_leaving_phong_drops_the_mirror_reflection_only_then() -> None:
    _, flat = _press("mirror", "2")
    assert flat.objects[0].material.reflectivity == 0.0  # type: ignore[attr-defined]
    _, phong = _press("mirror", "2", "4")
    assert phong.objects[0].material.reflectivity == 0.35  # type: ignore[attr-defined]


@pytest.mark.parametrize("scene_name", ["mirror", "reflections"])
@pytest.mark.parametrize("key", ["1", "2", "3", "4"])
def test_every_shading_key_gives_a_scene_the_renderer_takes(scene_name: str, key: str) -> None:
    # The mirror floor away from Phong used to keep mirror = true with reflectivity 0,
    # which validate refuses ("a mirror needs reflectivity > 0"): the window raised.
    from pyshade.scene.model.validate import validate
    _, drawn = _press(scene_name, key)
    validate(drawn)  # type: ignore[arg-type]
    mirrors = [o.material.mirror for o in drawn.objects]  # type: ignore[attr-defined]
    assert any(mirrors) == (key == "4" and scene_name == "mirror")


def test_b_flips_specular_from_the_scenes_model() -> None:
    scene = load_scene(SCENES / "textured.toml")
    first = scene.objects[0].material.specular_model
    _, drawn = _press("textured", "B")
    flipped = "phong" if first == "blinn" else "blinn"
    assert {o.material.specular_model for o in drawn.objects} == {flipped}  # type: ignore[attr-defined]
    _state, drawn = _press("textured", "B", "B")
    assert {o.material.specular_model for o in drawn.objects} == {first}  # type: ignore[attr-defined]


def test_achromatic_and_gated_toggle_the_scenes_values() -> None:
    scene = load_scene(SCENES / "textured.toml")
    _, drawn = _press("textured", "A")
    assert drawn.achromatic is (not scene.achromatic)  # type: ignore[attr-defined]
    _, drawn = _press("textured", "G")
    assert drawn.gated_specular is (not scene.gated_specular)  # type: ignore[attr-defined]
    _, drawn = _press("textured", "G", "G")
    assert drawn.gated_specular is scene.gated_specular  # type: ignore[attr-defined]


def test_function_keys_toggle_lights_and_h_toggles_shadows() -> None:
    scene = load_scene(SCENES / "mirror.toml")
    state, drawn = _press("mirror", "F2")
    assert drawn.lights == scene.lights[:1] and state.lights_off == {1}  # type: ignore[attr-defined]
    state, drawn = _press("mirror", "F2", "F1", "F2")
    assert drawn.lights == scene.lights[1:]  # type: ignore[attr-defined]
    state, _ = _press("mirror", "F9")  # no ninth light: nothing changes
    assert state == ViewState()
    shadows = load_scene(SCENES / "shadows.toml")
    assert any(light.casts_shadows for light in shadows.lights)
    _, drawn = _press("shadows", "H")
    assert not any(light.casts_shadows for light in drawn.lights)  # type: ignore[attr-defined]
    _, drawn = _press("shadows", "H", "H")
    assert drawn.lights == shadows.lights  # type: ignore[attr-defined]


def test_msaa_cycles_within_the_drivers_limit_and_commands() -> None:
    scene = load_scene(SCENES / "textured.toml")
    state, seen = ViewState(), []
    for _ in range(5):
        state, _ = press(state, "M", scene, max_samples=4)
        seen.append(state.samples)
    assert seen == [2, 4, 0, 2, 4]
    assert press(state, "S", scene)[1] == "screenshot"
    assert press(state, "escape", scene)[1] == "quit"
    assert press(state, "Q", scene)[1] == "quit"
    assert press(state, "Z", scene) == (state, None)
    moved, _ = press(replace(state, shading="flat", lights_off=frozenset({0})), "R", scene)
    assert moved == ViewState(samples=state.samples)


def test_orbit_round_trips_the_camera_and_keeps_distance() -> None:
    scene = load_scene(SCENES / "textured.toml")
    orbit = Orbit.of(scene.camera)
    np.testing.assert_allclose(orbit.eye(), scene.camera.eye, atol=1e-12)
    state = controls.orbit_by(ViewState(), scene, 50.0, 0.0)
    assert state.orbit is not None
    assert state.orbit.yaw == pytest.approx(orbit.yaw - 0.5)
    offset = np.subtract(apply(scene, state).camera.eye, scene.camera.target)
    assert np.linalg.norm(offset) == pytest.approx(orbit.distance)
    high = controls.orbit_by(ViewState(), scene, 0.0, 10_000.0)
    assert high.orbit is not None and high.orbit.pitch == controls.PITCH_LIMIT


def test_pan_moves_eye_and_target_together_by_the_pixel_scale() -> None:
    scene = load_scene(SCENES / "textured.toml")
    state = controls.pan_by(ViewState(), scene, 10.0, 0.0, height=200)
    drawn = apply(scene, state)
    shift = np.subtract(drawn.camera.target, scene.camera.target)
    distance = np.linalg.norm(np.subtract(scene.camera.eye, scene.camera.target))
    expected = 10 * 2 * distance * math.tan(math.radians(scene.camera.fov_y) / 2) / 200
    assert np.linalg.norm(shift) == pytest.approx(expected)
    assert abs(shift[1]) < 1e-12  # a sideways drag moves along the horizon
    np.testing.assert_allclose(np.subtract(drawn.camera.eye, drawn.camera.target),
                               np.subtract(scene.camera.eye, scene.camera.target), atol=1e-12)


def test_zoom_scales_the_distance_and_stops_near_the_near_plane() -> None:
    scene = load_scene(SCENES / "textured.toml")
    distance = Orbit.of(scene.camera).distance
    state = controls.zoom_by(ViewState(), scene, 2.0)
    assert state.orbit is not None and state.orbit.distance == pytest.approx(distance * 0.81)
    close = controls.zoom_by(ViewState(), scene, 1000.0)
    assert close.orbit is not None and close.orbit.distance == 2 * scene.camera.near


def test_status_line_names_the_settings_and_the_frame_time() -> None:
    scene = load_scene(SCENES / "shadows.toml")
    state, _ = _press("shadows", "2", "A", "G", "F1", "H")
    line = controls.status_line(scene, state, 12.34)
    assert line == ("flat | scene's specular | achromatic | ungated | lights 1- | "
                    "shadows off | MSAA 0 | 12.3 ms")


def test_view_sources(tmp_path: Path) -> None:
    import trimesh

    path = tmp_path / "box.stl"
    trimesh.creation.box().export(path)
    scene = load_view_source(path)
    assert len(scene.objects) == 1 and scene.source == str(path)
    assert scene.objects[0].mesh.triangle_count == 12
    with pytest.raises(SceneError, match=r"\.toml, \.obj"):
        load_view_source(tmp_path / "notes.txt")
    with pytest.raises(MeshError, match="does not exist"):
        load_view_source(tmp_path / "missing.obj")
    (tmp_path / "broken.ply").write_text("not a ply file")
    with pytest.raises(MeshError, match=r"broken\.ply"):
        load_view_source(tmp_path / "broken.ply")


def test_file_watcher_sees_edits_creation_and_deletion(tmp_path: Path) -> None:
    a = tmp_path / "a.glsl"
    a.write_text("one")
    watcher = FileWatcher(lambda: glsl_files(tmp_path))
    assert not watcher.changed()
    a.write_text("two!")
    assert watcher.changed() and not watcher.changed()
    stamp = a.stat().st_mtime_ns
    a.write_text("six!")  # same size: the modification time tells
    os.utime(a, ns=(stamp + 10**9, stamp + 10**9))
    assert watcher.changed()
    (tmp_path / "b.frag").write_text("new")
    assert watcher.changed()
    (tmp_path / "b.frag").unlink()
    assert watcher.changed()
    (tmp_path / "notes.txt").write_text("not GLSL")
    assert not watcher.changed()


def test_scene_files_are_the_scene_and_the_images_it_names(tmp_path: Path) -> None:
    from PIL import Image

    Image.new("RGB", (2, 2)).save(tmp_path / "wood.png")
    Image.new("RGB", (8, 4)).save(tmp_path / "sky.png")
    path = tmp_path / "scene.toml"
    path.write_text('[render]\nenvironment = { equirect = "sky.png" }\n[[lights]]\n'
                    'type = "directional"\ndirection = [0, 0, 1]\n[[objects]]\nmesh = "sphere"\n'
                    '[objects.material]\ntexture = "wood.png"\n')
    scene = load_scene(path)
    assert scene_files(path, scene) == [path, tmp_path / "wood.png", tmp_path / "sky.png"]
    assert scene_files(path, load_scene(SCENES / "textured.toml")) == [path]  # checkers only
    watcher = FileWatcher(lambda: scene_files(path, scene))
    (tmp_path / "wood.png").write_bytes((tmp_path / "sky.png").read_bytes())
    assert watcher.changed()
    Image.new("RGB", (3, 3)).save(tmp_path / "sky.png")
    watcher.rescan()  # taken as seen: no change reported
    assert not watcher.changed()
