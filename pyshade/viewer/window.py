"""``pyshade view``'s window: glfw, an OpenGL 3.3 core context, and the headless Renderer
drawing into it.

The Renderer runs on the window's own context (``moderngl.create_context()`` on the
context glfw made current), draws every frame into its usual offscreen target, exactly as
a headless render does, and the image is copied into the window (see ``present``). The
glfw callbacks call the public handler methods ``on_key``, ``on_mouse_button``,
``on_cursor`` and ``on_scroll``, which tests call directly with synthetic events.
"""

from __future__ import annotations

import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import glfw
import moderngl
import numpy as np
import numpy.typing as npt

from ..errors import PyshadeError, RenderError
from ..render.renderer import OutputType, Renderer, save_png
from ..scene import Scene
from ..variant.source import shader_root as default_shader_root
from . import controls
from .controls import KEY_HELP, ViewState
from .opened import load_view_source
from .present import Presenter
from .watch import FileWatcher, glsl_files, scene_files

MIN_DEFAULT_SIDE = 512  # a scene's camera size below this opens a window scaled up


def key_name(key: int) -> str | None:
    """The controls' name of a glfw key code ("1", "B", "F3", "ESCAPE"), or None."""
    if glfw.KEY_0 <= key <= glfw.KEY_9:
        return str(key - glfw.KEY_0)
    if glfw.KEY_A <= key <= glfw.KEY_Z:
        return chr(ord("A") + key - glfw.KEY_A)
    if glfw.KEY_F1 <= key <= glfw.KEY_F12:
        return f"F{key - glfw.KEY_F1 + 1}"
    return "ESCAPE" if key == glfw.KEY_ESCAPE else None


def default_window_size(camera_size: tuple[int, int]) -> tuple[int, int]:
    """The camera's size, scaled by a whole factor while its longer side is under 512."""
    factor = max(1, -(-MIN_DEFAULT_SIDE // max(camera_size)))
    return camera_size[0] * factor, camera_size[1] * factor


def open_window(size: tuple[int, int], title: str, visible: bool = True) -> Any:
    """A glfw window with a current OpenGL 3.3 core context (one clear error if not)."""
    reporting, glfw.ERROR_REPORTING = glfw.ERROR_REPORTING, "raise"  # errors into ours
    try:
        glfw.init()
        for hint, value in ((glfw.CONTEXT_VERSION_MAJOR, 3), (glfw.CONTEXT_VERSION_MINOR, 3),
                            (glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE),
                            (glfw.OPENGL_FORWARD_COMPAT, True), (glfw.VISIBLE, visible)):
            glfw.window_hint(hint, value)
        window = glfw.create_window(size[0], size[1], title, None, None)
        glfw.make_context_current(window)
    except glfw.GLFWError as exc:
        glfw.terminate()
        raise RenderError(f"glfw could not open a window with an OpenGL 3.3 core context "
                          f"({exc}); without a display, run under a virtual screen: "
                          "xvfb-run pyshade view ...") from None
    finally:
        glfw.ERROR_REPORTING = reporting
    return window


class Viewer:
    """One window showing one scene file or mesh file, with live controls."""

    def __init__(self, source: Path, *, size: tuple[int, int] | None = None,
                 samples: int = 0, watch: bool = False, shader_root: Path | None = None,
                 visible: bool = True) -> None:
        self.source = source
        self.scene: Scene = load_view_source(source)
        self.window = open_window(size or default_window_size(self.scene.camera.size),
                                  f"pyshade view: {source.name}", visible)
        self.ctx = moderngl.create_context(require=330)
        self.shader_root = shader_root or default_shader_root()
        self.renderer = Renderer(context=self.ctx, shader_root=shader_root)
        self.presenter = Presenter(self.ctx, shader_root, self.renderer.gl_state)
        self.state = ViewState(samples=samples)
        self._good: tuple[Scene, ViewState] | None = None  # the last state that drew
        self.watchers = (FileWatcher(lambda: scene_files(self.source, self.scene)),
                         FileWatcher(lambda: glsl_files(self.shader_root))) if watch else None
        self.frame_ms: float | None = None
        self.status = ""
        self.dirty = True
        self.cursor = (0.0, 0.0)
        self.dragging: tuple[int, int] | None = None  # (button, mods) while held
        self.screenshots = 0
        self._wants_screenshot = False
        self._install_callbacks()

    def _install_callbacks(self) -> None:
        glfw.set_key_callback(self.window, self.on_key)
        glfw.set_mouse_button_callback(self.window, self.on_mouse_button)
        glfw.set_cursor_pos_callback(self.window, self.on_cursor)
        glfw.set_scroll_callback(self.window, self.on_scroll)
        glfw.set_framebuffer_size_callback(self.window, lambda *_: self._touch())
        glfw.set_window_refresh_callback(self.window, lambda *_: self._touch())

    def _touch(self) -> None:
        self.dirty = True

    # ------------------------------------------------------------------ input
    def on_key(self, window: Any, key: int, scancode: int, action: int, mods: int) -> None:
        """glfw's key callback: a press of a key the controls know (held keys do not
        repeat: each toggles once)."""
        name = key_name(key)
        if action == glfw.PRESS and name is not None:
            self.press(name)

    def press(self, name: str) -> None:
        """Act on the key called ``name`` (see controls.KEY_HELP)."""
        self.state, command = controls.press(self.state, name, self.scene,
                                             self.renderer.max_samples)
        if command == "quit":
            glfw.set_window_should_close(self.window, True)
        elif command == "screenshot":
            self._wants_screenshot = True
        self.dirty = True

    def on_mouse_button(self, window: Any, button: int, action: int, mods: int) -> None:
        """glfw's button callback: a press starts a drag from the cursor's position."""
        if action == glfw.PRESS:
            self.dragging = (button, mods)
        elif action == glfw.RELEASE and self.dragging and self.dragging[0] == button:
            self.dragging = None

    def on_cursor(self, window: Any, x: float, y: float) -> None:
        """glfw's cursor callback: left drag orbits; right, middle or shift-left pans."""
        dx, dy = x - self.cursor[0], y - self.cursor[1]
        self.cursor = (x, y)
        if self.dragging is None or (dx == 0 and dy == 0):
            return
        button, mods = self.dragging
        if button == glfw.MOUSE_BUTTON_LEFT and not mods & glfw.MOD_SHIFT:
            self.state = controls.orbit_by(self.state, self.scene, dx, dy)
        else:
            height = glfw.get_window_size(self.window)[1]  # the cursor's units, not pixels
            self.state = controls.pan_by(self.state, self.scene, dx, dy, height)
        self.dirty = True

    def on_scroll(self, window: Any, dx: float, dy: float) -> None:
        """glfw's scroll callback: the wheel zooms toward the target."""
        self.state = controls.zoom_by(self.state, self.scene, dy)
        self.dirty = True

    # ------------------------------------------------------------------ drawing
    def draw(self) -> None:
        """Draw the scene with the current state; a state that fails to draw (a variant
        that does not compile, a combination the scene rules refuse) is reported and the
        last one that drew is restored."""
        try:
            self._draw(controls.apply(self.scene, self.state))
        except PyshadeError as exc:
            good = self._good
            if good is None or (good[0] is self.scene and good[1] == self.state):
                raise
            print(f"pyshade view: {exc}\n(back to the last settings that drew)",
                  file=sys.stderr)
            self.scene, self.state = good
            self._draw(controls.apply(self.scene, self.state))
        self._good = (self.scene, self.state)
        self._report()

    def _draw(self, scene: Scene) -> None:
        size = glfw.get_framebuffer_size(self.window)
        srgb = scene.output_encoding == "srgb"
        dtype: OutputType = "float32" if srgb else "uint8"
        started = time.perf_counter()
        self.renderer.draw(scene, size=size, dtype=dtype, samples=self.state.samples)
        image = self.renderer.drawn_framebuffer(size=size, dtype=dtype,
                                                samples=self.state.samples)
        self.presenter.present(image, size, srgb)
        self.ctx.finish()
        self.frame_ms = 1000.0 * (time.perf_counter() - started)

    def _report(self) -> None:
        line = controls.status_line(self.scene, self.state, self.frame_ms)
        glfw.set_window_title(self.window, f"pyshade view: {self.source.name} | {line}")
        settings = line.rsplit(" | ", 1)[0]
        if settings != self.status:  # stdout gets a line when the settings change
            self.status = settings
            print(line, flush=True)

    def image(self) -> npt.NDArray[np.uint8]:
        """What the window shows now, (H, W, 3) RGB, row 0 at the top (its back buffer:
        call after ``draw`` and before the buffers swap)."""
        width, height = glfw.get_framebuffer_size(self.window)
        raw = self.ctx.screen.read(viewport=(0, 0, width, height), components=3, alignment=1)
        return np.flipud(np.frombuffer(raw, np.uint8).reshape(height, width, 3)).copy()

    def save_screenshot(self, path: Path | None = None) -> Path:
        """Write the window's image to ``path`` (default: the next free
        pyshade-view-NNNN.png in the current folder) and say where."""
        if path is None:
            path = Path(f"pyshade-view-{self.screenshots:04d}.png")
            while path.exists():
                self.screenshots += 1
                path = Path(f"pyshade-view-{self.screenshots:04d}.png")
        save_png(self.image(), path)
        print(f"wrote {path}", flush=True)
        return path

    # ------------------------------------------------------------------ watching
    def poll_watch(self) -> None:
        """With ``--watch``: reload the scene file (when it or an image it names changed)
        and recompile the GLSL (when a GLSL file changed) since the last poll. A broken
        file is reported (the GLSL compiler's lines mapped to the original files) and what
        drew last keeps drawing."""
        if self.watchers is None:
            return
        scene_changed, shaders_changed = (w.changed() for w in self.watchers)
        if scene_changed:
            self._reload_scene()
        if shaders_changed:
            self._reload_shaders()

    def _reload_scene(self) -> None:
        try:
            scene = load_view_source(self.source)
        except PyshadeError as exc:
            print(f"pyshade view: {exc}\n(keeping the last scene that loaded)", file=sys.stderr)
            return
        lights = len(scene.lights)
        self.scene = scene
        self.renderer.forget_images()  # an image may have changed under the same name
        if self.watchers is not None:
            self.watchers[0].rescan()  # the scene may name other images now
        self.state = replace(self.state, lights_off=frozenset(
            i for i in self.state.lights_off if i < lights))
        self.dirty = True
        print(f"reloaded {self.source}", flush=True)

    def _reload_shaders(self) -> None:
        try:
            count = self.renderer.reload_shaders()
            self.presenter.reload()
        except PyshadeError as exc:
            print(f"pyshade view: in {self.shader_root}: {exc}\n(the last good programs keep "
                  "running)", file=sys.stderr)
            return
        self.dirty = True
        print(f"recompiled {count} programs from {self.shader_root}", flush=True)

    # ------------------------------------------------------------------ the loop
    def frame(self) -> bool:
        """One turn of the loop without the swap: poll the watched files, draw if anything
        changed, write the screenshot ``S`` asked for. True when it drew."""
        self.poll_watch()
        if not self.dirty:
            return False
        self.dirty = False
        self.draw()
        if self._wants_screenshot:
            self._wants_screenshot = False
            self.save_screenshot()
        return True

    def run(self, screenshot: Path | None = None) -> None:
        """Show the window until it is closed; with ``screenshot``, draw one frame, write
        it there and return."""
        if screenshot is None:
            print(KEY_HELP, flush=True)
        while not glfw.window_should_close(self.window):
            if self.frame():
                if screenshot is not None:
                    self.save_screenshot(screenshot)
                    return
                glfw.swap_buffers(self.window)
            glfw.wait_events_timeout(0.25)

    def close(self) -> None:
        """Release the GL objects and the window."""
        self.renderer.release()
        self.presenter.release()
        glfw.destroy_window(self.window)
        glfw.terminate()
