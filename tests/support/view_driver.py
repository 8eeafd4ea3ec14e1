"""Drives ``pyshade view``'s window with synthetic events, for tests/viewer/test_window.py.

    python -m tests.support.view_driver SOURCE WxH OUT_DIR STEPS_JSON [--watch --shaders DIR]

Runs in its own process under a virtual X display (the window's GLX context stays the
only context there). Each step is one of
    {"key": "B"}                                 the key callback with glfw's code
    {"drag": [button, mods, [x0, y0], [x1, y1]]} press at (x0, y0), move, release
    {"scroll": dy}
    {"write": [path, text]}                      rewrite a watched file
    {"copy": [source, path]}                     overwrite a watched file with another's bytes
    {"poll": true}                               one --watch poll
    {"frame": true}                              one turn of the viewer's loop (no swap)
    {"srgb": true}                               the scene with output_encoding = "srgb"
    {"shot": NAME}                               draw, save OUT_DIR/NAME.png
and the driver prints one JSON line: per shot, the camera and state it drew with.
"""

from __future__ import annotations

import json
import sys
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

import glfw

from pyshade.viewer import controls
from pyshade.viewer.window import Viewer

KEYS = {**{str(d): glfw.KEY_0 + d for d in range(10)},
        **{chr(ord("A") + i): glfw.KEY_A + i for i in range(26)},
        **{f"F{k}": glfw.KEY_F1 + k - 1 for k in range(1, 13)}, "ESCAPE": glfw.KEY_ESCAPE}


def step(viewer: Viewer, action: dict[str, Any], out: Path, log: dict[str, Any]) -> None:
    if "key" in action:
        viewer.on_key(None, KEYS[action["key"]], 0, glfw.PRESS, 0)
        viewer.on_key(None, KEYS[action["key"]], 0, glfw.RELEASE, 0)
    elif "drag" in action:
        button, mods, start, end = action["drag"]
        viewer.on_cursor(None, *start)
        viewer.on_mouse_button(None, button, glfw.PRESS, mods)
        viewer.on_cursor(None, *end)
        viewer.on_mouse_button(None, button, glfw.RELEASE, mods)
    elif "scroll" in action:
        viewer.on_scroll(None, 0.0, action["scroll"])
    elif "write" in action:
        Path(action["write"][0]).write_text(action["write"][1])
    elif "copy" in action:
        Path(action["copy"][1]).write_bytes(Path(action["copy"][0]).read_bytes())
    elif "poll" in action:
        viewer.poll_watch()
    elif "frame" in action:
        viewer.frame()
    elif "srgb" in action:
        viewer.scene = replace(viewer.scene, output_encoding="srgb")
    elif "shot" in action:
        viewer.draw()
        viewer.save_screenshot(out / f"{action['shot']}.png")
        drawn = controls.apply(viewer.scene, viewer.state)
        log[action["shot"]] = {"eye": drawn.camera.eye, "target": drawn.camera.target,
                               "state": {k: v for k, v in asdict(viewer.state).items()
                                         if k != "orbit" and k != "lights_off"},
                               "lights_off": sorted(viewer.state.lights_off)}


def main(argv: list[str]) -> int:
    source, size, out, steps = Path(argv[0]), argv[1], Path(argv[2]), json.loads(argv[3])
    width, height = (int(v) for v in size.split("x"))
    watch = "--watch" in argv
    shaders = Path(argv[argv.index("--shaders") + 1]) if "--shaders" in argv else None
    viewer = Viewer(source, size=(width, height), watch=watch, shader_root=shaders,
                    visible=True)
    log: dict[str, Any] = {}
    try:
        for action in steps:
            step(viewer, action, out, log)
        log["should_close"] = bool(glfw.window_should_close(viewer.window))
    finally:
        viewer.close()
    print(json.dumps(log))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
