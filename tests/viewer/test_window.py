"""pyshade view in a real window (a virtual X display): its pixels against the headless
render, keys and mouse through the viewer's handler methods, and --watch.

Every window runs in its own process (``pyshade view`` or tests/support/view_driver.py), where
its GLX context is the only one; the headless renders here run on EGL or OSMesa.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import pytest
from PIL import Image

from pyshade.outputs.encoding import encode_srgb
from pyshade.render import Renderer, get_renderer
from pyshade.scene import Scene, load_scene
from pyshade.viewer.opened import load_view_source

# Phong fragment stage's last colour write, and a darker edit of it.
LIT_OUTPUT = "out_color = vec4(color, PYSHADE_ALPHA_MODE == ALPHA_BLEND ? alpha : 1.0);"
DARKER_OUTPUT = LIT_OUTPUT.replace("vec4(color,", "vec4(color * 0.5,")

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "scenes"
SIZE = (96, 72)
LEFT, RIGHT = 0, 1  # glfw.MOUSE_BUTTON_LEFT, MOUSE_BUTTON_RIGHT


@pytest.fixture(scope="module")
def headless() -> Renderer:
    """One headless renderer (the window side does not depend on the headless backend,
    so these tests run once, not once per backend)."""
    return get_renderer()


def _run(display: str, args: list[str], cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    environment = {**os.environ, "DISPLAY": display, "PYTHONPATH": str(ROOT)}
    result = subprocess.run([sys.executable, *args], env=environment, cwd=cwd,
                            capture_output=True, text=True, timeout=300, check=False)
    assert result.returncode == 0, result.stderr[-3000:]
    return result


def _drive(display: str, source: Path, steps: list[dict[str, Any]], out: Path,
           *extra: str) -> tuple[dict[str, Any], str]:
    size = f"{SIZE[0]}x{SIZE[1]}"
    result = _run(display, ["-m", "tests.support.view_driver", str(source), size, str(out),
                            json.dumps(steps), *extra], cwd=out)
    *printed, last = result.stdout.strip().splitlines()
    log = json.loads(last)
    log["printed"] = printed  # what the viewer wrote to stdout before the driver's line
    return log, result.stderr


def _shot(path: Path) -> npt.NDArray[np.int64]:
    return np.asarray(Image.open(path)).astype(np.int64)


def _assert_matches(window: npt.NDArray[np.int64], headless: npt.NDArray[np.generic]) -> None:
    """Within 1/255 on at least 99.9 % of the pixels (the window has no alpha)."""
    expected = np.asarray(headless)[..., :3].astype(np.int64)
    assert window.shape == expected.shape
    close = (np.abs(window - expected) <= 1).all(axis=-1)
    assert close.mean() >= 0.999, f"{(~close).sum()} pixels differ by more than 1"


def _headless(renderer: Renderer, scene: Scene, samples: int = 0) -> npt.NDArray[np.generic]:
    return renderer.render(scene, size=SIZE, samples=samples).color


@pytest.mark.parametrize(("name", "samples"), [("textured", 0), ("shadows", 0), ("mirror", 0),
                                               ("reflections", 0), ("textured", 4)])
def test_window_matches_the_headless_render(display: str, headless: Renderer, tmp_path: Path,
                                            name: str, samples: int) -> None:
    shot = tmp_path / "window.png"
    _run(display, ["-m", "pyshade", "view", str(SCENES / f"{name}.toml"), "--size",
                   f"{SIZE[0]}x{SIZE[1]}", "--samples", str(samples), "--screenshot", str(shot)])
    _assert_matches(_shot(shot), _headless(headless, load_scene(SCENES / f"{name}.toml"),
                                           samples))


def test_a_mesh_file_opens_framed_and_lit(display: str, headless: Renderer,
                                          tmp_path: Path) -> None:
    import trimesh

    model = tmp_path / "capsule.obj"
    trimesh.creation.capsule(height=1.0, radius=0.4).export(model)
    shot = tmp_path / "window.png"
    _run(display, ["-m", "pyshade", "view", str(model), "--size", f"{SIZE[0]}x{SIZE[1]}",
                   "--screenshot", str(shot)])
    image = _shot(shot)
    _assert_matches(image, _headless(headless, load_view_source(model)))
    assert (image.max(axis=-1) > 40).mean() > 0.05  # the model is in view, and lit


def test_view_refuses_an_unknown_file_with_one_line(tmp_path: Path) -> None:
    (tmp_path / "notes.txt").write_text("hello")
    result = subprocess.run([sys.executable, "-m", "pyshade", "view", str(tmp_path / "notes.txt")],
                            capture_output=True, text=True, timeout=120, check=False)
    assert result.returncode == 2
    assert "allowed: .toml, .obj" in result.stderr and "Traceback" not in result.stderr


def test_keys_switch_what_is_drawn(display: str, headless: Renderer, tmp_path: Path) -> None:
    steps: list[dict[str, Any]] = []
    for name, key in [("wireframe", "1"), ("gouraud", "3"), ("other_specular", "B"),
                      ("achromatic", "A"), ("ungated", "G"), ("no_shadows", "H"),
                      ("msaa", "M"), ("no_light", "F1")]:
        steps += [{"key": key}, {"shot": name}]
    steps += [{"key": "S"}, {"frame": True}, {"key": "ESCAPE"}]
    log, _ = _drive(display, SCENES / "shadows.toml", steps, tmp_path)
    scene = load_scene(SCENES / "shadows.toml")
    first = scene.objects[0].material.specular_model
    other = "phong" if first == "blinn" else "blinn"

    def objects(**changes: Any) -> tuple[Any, ...]:
        return tuple(replace(o, **changes) for o in scene.objects)

    expected = {"wireframe": replace(scene, objects=objects(shading="wireframe"))}
    expected["gouraud"] = scene = replace(scene, objects=objects(shading="gouraud"))
    expected["other_specular"] = scene = replace(scene, objects=tuple(
        replace(o, material=replace(o.material, specular_model=other)) for o in scene.objects))
    expected["achromatic"] = scene = replace(scene, achromatic=True)
    expected["ungated"] = scene = replace(scene, gated_specular=False)
    expected["no_shadows"] = scene = replace(scene, lights=tuple(
        replace(light, casts_shadows=False) for light in scene.lights))
    expected["msaa"] = scene
    expected["no_light"] = replace(scene, lights=scene.lights[1:])
    for name, want in expected.items():
        samples = 2 if name in ("msaa", "no_light") else 0
        assert log[name]["state"]["samples"] == samples
        _assert_matches(_shot(tmp_path / f"{name}.png"), _headless(headless, want, samples))
    # S wrote the window's image into the working folder; Esc asked the window to close.
    np.testing.assert_array_equal(_shot(tmp_path / "pyshade-view-0000.png"),
                                  _shot(tmp_path / "no_light.png"))
    assert log["should_close"]
    # stdout got a status line per change of settings, with the frame time.
    status = [line for line in log["printed"] if line.endswith(" ms")]
    assert status[0].startswith("wireframe | scene's specular | RGB | gated | lights 1+ | "
                                "shadows on | MSAA 0 | ")
    assert status[-1].startswith(f"gouraud | {other} | achromatic | ungated | lights 1- | "
                                 "shadows off | MSAA 2 | ")
    assert len(status) == 8 and "wrote pyshade-view-0000.png" in log["printed"]


def test_mouse_orbits_pans_and_zooms(display: str, headless: Renderer, tmp_path: Path) -> None:
    steps = [{"drag": [LEFT, 0, [40, 30], [70, 20]]}, {"shot": "orbit"},
             {"drag": [RIGHT, 0, [10, 10], [30, 10]]}, {"shot": "pan"},
             {"scroll": 3}, {"shot": "zoom"}]
    log, _ = _drive(display, SCENES / "mirror.toml", steps, tmp_path)
    scene = load_scene(SCENES / "mirror.toml")
    start = np.subtract(scene.camera.eye, scene.camera.target)
    distance = np.linalg.norm(start)
    orbit, pan, zoom = (log[name] for name in ("orbit", "pan", "zoom"))
    offset = np.subtract(orbit["eye"], orbit["target"])
    assert np.allclose(orbit["target"], scene.camera.target)
    assert np.linalg.norm(offset) == pytest.approx(distance)
    # Dragging right turns the eye about +y by -30 pixels * 0.01 rad; up by 10 lowers it.
    assert np.arctan2(offset[0], offset[2]) == pytest.approx(np.arctan2(start[0], start[2]) - 0.3)
    assert offset[1] < start[1]
    assert np.allclose(np.subtract(pan["eye"], pan["target"]), offset)  # both moved
    assert not np.allclose(pan["target"], orbit["target"])
    zoomed = np.subtract(zoom["eye"], zoom["target"])
    assert np.linalg.norm(zoomed) == pytest.approx(distance * 0.9 ** 3)
    for name in ("orbit", "pan", "zoom"):
        camera = replace(scene.camera, eye=tuple(log[name]["eye"]),
                         target=tuple(log[name]["target"]), up=(0.0, 1.0, 0.0))
        _assert_matches(_shot(tmp_path / f"{name}.png"),
                        _headless(headless, replace(scene, camera=camera)))


def test_settings_a_scene_refuses_fall_back_to_the_last_that_drew(
        display: str, tmp_path: Path) -> None:
    # Compatibility mode lights per vertex only: Phong shading is refused.
    steps = [{"shot": "before"}, {"key": "4"}, {"shot": "after"}]
    log, stderr = _drive(display, SCENES / "gl21_fixed_function.toml", steps, tmp_path)
    assert "gouraud" in stderr and "back to the last settings that drew" in stderr
    assert log["after"]["state"]["shading"] is None
    np.testing.assert_array_equal(_shot(tmp_path / "after.png"), _shot(tmp_path / "before.png"))


def test_an_srgb_scene_is_encoded_in_the_window(display: str, headless: Renderer,
                                                tmp_path: Path) -> None:
    _log, _ = _drive(display, SCENES / "textured.toml", [{"srgb": True}, {"shot": "srgb"}],
                    tmp_path)
    linear = headless.render(load_scene(SCENES / "textured.toml"), size=SIZE,
                             dtype="float32").color
    encoded = np.round(encode_srgb(np.clip(linear[..., :3], 0.0, 1.0)) * 255.0)
    _assert_matches(_shot(tmp_path / "srgb.png"), encoded)
    assert _shot(tmp_path / "srgb.png").mean() > linear[..., :3].mean() * 255 + 20  # brighter


def test_watch_reloads_the_scene_and_glsl_and_keeps_the_last_good(
        display: str, headless: Renderer, tmp_path: Path) -> None:
    scene_file, shaders = tmp_path / "scene.toml", tmp_path / "shaders"
    original = (SCENES / "single_directional.toml").read_text()
    scene_file.write_text(original)
    shutil.copytree(ROOT / "shaders", shaders)
    program = shaders / "programs" / "phong_shading.frag"
    good_glsl = program.read_text()
    lines = good_glsl.splitlines(keepends=True)
    main_line = next(i for i, line in enumerate(lines, 1) if line.startswith("void main()"))
    broken_glsl = "".join([*lines[:main_line], "    undeclared_name = 1.0;\n",
                           *lines[main_line:]])
    darker_glsl = good_glsl.replace(LIT_OUTPUT, DARKER_OUTPUT)
    assert darker_glsl != good_glsl
    greener = original.replace("diffuse = [0.7, 0.5, 0.3]", "diffuse = [0.2, 0.8, 0.3]")
    steps = [{"shot": "start"},
             {"write": [str(scene_file), greener]}, {"poll": True}, {"shot": "greener"},
             {"write": [str(scene_file), greener + "\n[[objects]]\nmesh = 'nope'\n"]},
             {"poll": True}, {"shot": "bad_scene"},
             {"write": [str(program), broken_glsl]}, {"poll": True}, {"shot": "bad_glsl"},
             {"write": [str(program), darker_glsl]}, {"poll": True}, {"shot": "darker"}]
    _log, stderr = _drive(display, scene_file, steps, tmp_path, "--watch", "--shaders",
                         str(shaders))
    (tmp_path / "greener.toml").write_text(greener)
    greener_scene = load_scene(tmp_path / "greener.toml")
    _assert_matches(_shot(tmp_path / "start.png"),
                    _headless(headless, load_scene(SCENES / "single_directional.toml")))
    _assert_matches(_shot(tmp_path / "greener.png"), _headless(headless, greener_scene))
    assert "keeping the last scene that loaded" in stderr and "objects[1].mesh" in stderr
    np.testing.assert_array_equal(_shot(tmp_path / "bad_scene.png"),
                                  _shot(tmp_path / "greener.png"))
    # The compile error names the line in the original file; the old program kept drawing.
    assert f"programs/phong_shading.frag:{main_line + 1}:" in stderr
    assert "undeclared_name" in stderr and "the last good programs keep running" in stderr
    np.testing.assert_array_equal(_shot(tmp_path / "bad_glsl.png"),
                                  _shot(tmp_path / "greener.png"))
    edited = Renderer(headless.backend, shader_root=shaders)
    darker = _shot(tmp_path / "darker.png")
    _assert_matches(darker, _headless(edited, greener_scene))
    assert darker.sum() < 0.7 * _shot(tmp_path / "greener.png").sum()
    edited.release()


def test_view_without_a_display_is_one_clear_error(tmp_path: Path) -> None:
    pytest.importorskip("glfw")
    environment = {k: v for k, v in os.environ.items()
                   if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = subprocess.run([sys.executable, "-m", "pyshade", "view",
                             str(SCENES / "textured.toml"), "--screenshot",
                             str(tmp_path / "shot.png")], env=environment, capture_output=True,
                            text=True, timeout=120, check=False)
    assert result.returncode == 2
    assert result.stderr.startswith("pyshade: error: glfw could not open a window")
    assert "xvfb-run" in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "shot.png").exists()


def test_watch_reloads_an_image_the_scene_names(display: str, headless: Renderer,
                                                tmp_path: Path) -> None:
    texture, red, green = tmp_path / "tex.png", tmp_path / "red.png", tmp_path / "green.png"
    Image.new("RGBA", (4, 4), (220, 30, 30, 255)).save(red)
    Image.new("RGBA", (4, 4), (30, 200, 40, 255)).save(green)
    shutil.copy(red, texture)
    scene_file = tmp_path / "scene.toml"
    scene_file.write_text(
        "[camera]\neye = [0, 0, 2.5]\nsize = [96, 72]\n\n[[lights]]\ntype = \"directional\"\n"
        "direction = [0, 0, 1]\n\n[[objects]]\nmesh = \"plane\"\ntransform = { rotate = "
        "[90, 0, 0] }\n[objects.material]\ndiffuse = 1.0\nspecular = 0.0\n"
        "texture = { image = \"tex.png\", filter = \"nearest\" }\n")
    steps = [{"shot": "before"}, {"copy": [str(green), str(texture)]}, {"poll": True},
             {"shot": "after"}]
    log, _ = _drive(display, scene_file, steps, tmp_path, "--watch")
    assert f"reloaded {scene_file}" in log["printed"]
    red_shot, green_shot = _shot(tmp_path / "before.png"), _shot(tmp_path / "after.png")
    fresh = Renderer(headless.backend)  # no texture of that name uploaded before
    try:
        _assert_matches(green_shot, _headless(fresh, load_scene(scene_file)))
    finally:
        fresh.release()
    centre = (SIZE[1] // 2, SIZE[0] // 2)
    assert red_shot[centre][0] > 100 > red_shot[centre][1]
    assert green_shot[centre][1] > 100 > green_shot[centre][0]
