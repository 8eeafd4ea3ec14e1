"""The viewer's controls: keys and mouse motion in, a changed scene out.

A pure state machine, testable without a window: :class:`ViewState` holds what the user
changed (``None`` everywhere means "as the scene file says"), :func:`press` and the
mouse functions return a new state, and :func:`apply` turns a scene plus a state into the
scene the renderer draws. The window (``pyshade.viewer.window``) only maps its events to
these calls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np

from ..scene import Camera, Scene, Vec3
from ..scene.model.types import Shading, SpecularModel

SHADING_KEYS: dict[str, Shading] = {"1": "wireframe", "2": "flat", "3": "gouraud",
                                          "4": "phong"}
LIGHT_KEYS = tuple(f"F{k}" for k in range(1, 13))  # F1..F12: lights[0]..lights[11]
MSAA_CYCLE = (0, 2, 4, 8)
PITCH_LIMIT = 1.5  # radians: the orbit stops short of the poles, where look-at degenerates
ORBIT_RADIANS_PER_PIXEL = 0.01
ZOOM_PER_STEP = 0.9  # one scroll step brings the eye 10 % closer
Command = Literal["screenshot", "quit"]

KEY_HELP = (
    "1 wireframe, 2 flat, 3 Gouraud, 4 Phong, 0 the scene's shading; B Phong/Blinn "
    "specular; A achromatic; G gated/ungated specular; F1..F12 light 1..12 on/off; "
    "H shadows on/off; M MSAA 0/2/4/8; R reset; S screenshot; Q or Esc quit. "
    "Mouse: left drag orbits, right (or middle) drag pans, the wheel zooms."
)


@dataclass(frozen=True)
class Orbit:
    """A camera on a sphere around ``target``: ``yaw`` about +y (0 puts the eye on the
    target's +z side), ``pitch`` above the horizon, both in radians.

    eye = target + distance * (cos(pitch) sin(yaw), sin(pitch), cos(pitch) cos(yaw))
    """

    target: Vec3
    distance: float
    yaw: float
    pitch: float

    @classmethod
    def of(cls, camera: Camera) -> Orbit:
        """The orbit through ``camera``'s eye."""
        offset = np.subtract(camera.eye, camera.target).astype(np.float64)
        distance = float(np.linalg.norm(offset)) or 1.0
        pitch = math.asin(max(-1.0, min(1.0, offset[1] / distance)))
        return cls(camera.target, distance, math.atan2(offset[0], offset[2]),
                   max(-PITCH_LIMIT, min(PITCH_LIMIT, pitch)))

    def eye(self) -> Vec3:
        c = math.cos(self.pitch)
        x, y, z = (self.distance * c * math.sin(self.yaw), self.distance * math.sin(self.pitch),
                   self.distance * c * math.cos(self.yaw))
        return (self.target[0] + x, self.target[1] + y, self.target[2] + z)

    def basis(self) -> tuple[np.ndarray, np.ndarray]:
        """The screen's right and up directions in world space."""
        forward = np.subtract(self.target, self.eye())
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, (0.0, 1.0, 0.0))
        right /= np.linalg.norm(right)
        return right, np.cross(right, forward)


@dataclass(frozen=True)
class ViewState:
    """What the user changed; ``None`` or empty keeps the scene's own value."""

    shading: Shading | None = None
    specular_model: SpecularModel | None = None
    achromatic: bool | None = None
    gated_specular: bool | None = None
    lights_off: frozenset[int] = field(default_factory=frozenset)
    shadows: bool = True  # False turns every light's casts_shadows off
    samples: int = 0
    orbit: Orbit | None = None  # None: the scene's camera, exactly


def press(state: ViewState, key: str, scene: Scene,
          max_samples: int = 8) -> tuple[ViewState, Command | None]:
    """The state after key ``key`` (a name: "1", "B", "F3", "ESCAPE", ...) and the command
    it asks of the window, if any. Unknown keys change nothing."""
    key = key.upper()
    if key in SHADING_KEYS:
        return replace(state, shading=SHADING_KEYS[key]), None
    if key in LIGHT_KEYS:
        index = LIGHT_KEYS.index(key)
        if index >= len(scene.lights):
            return state, None
        return replace(state, lights_off=state.lights_off ^ {index}), None
    toggles = {
        "0": lambda: replace(state, shading=None),
        "B": lambda: replace(state, specular_model="blinn" if _specular(state, scene) == "phong"
                             else "phong"),
        "A": lambda: replace(state, achromatic=not _pick(state.achromatic, scene.achromatic)),
        "G": lambda: replace(state, gated_specular=not _pick(state.gated_specular,
                                                             scene.gated_specular)),
        "H": lambda: replace(state, shadows=not state.shadows),
        "M": lambda: replace(state, samples=_next_samples(state.samples, max_samples)),
        "R": lambda: ViewState(samples=state.samples),
    }
    if key in toggles:
        return toggles[key](), None
    commands: dict[str, Command] = {"S": "screenshot", "Q": "quit", "ESCAPE": "quit"}
    return state, commands.get(key)


def _pick(value: bool | None, default: bool) -> bool:
    return default if value is None else value


def _specular(state: ViewState, scene: Scene) -> str:
    if state.specular_model is not None:
        return state.specular_model
    return scene.objects[0].material.specular_model if scene.objects else "blinn"


def _next_samples(samples: int, max_samples: int) -> int:
    allowed = [s for s in MSAA_CYCLE if s <= max_samples]
    later = [s for s in allowed if s > samples]
    return later[0] if later else 0


def orbit_by(state: ViewState, scene: Scene, dx: float, dy: float) -> ViewState:
    """Drag by (dx, dy) pixels: right turns the camera left around the target, down
    raises it (the scene follows the mouse)."""
    orbit = state.orbit or Orbit.of(scene.camera)
    pitch = max(-PITCH_LIMIT, min(PITCH_LIMIT, orbit.pitch + dy * ORBIT_RADIANS_PER_PIXEL))
    return replace(state, orbit=replace(orbit, yaw=orbit.yaw - dx * ORBIT_RADIANS_PER_PIXEL,
                                        pitch=pitch))


def pan_by(state: ViewState, scene: Scene, dx: float, dy: float, height: int) -> ViewState:
    """Drag by (dx, dy) pixels in a window ``height`` pixels tall: the point under the
    cursor at the target's depth follows it. One pixel there is
    2 distance tan(fov_y / 2) / height scene units."""
    orbit = state.orbit or Orbit.of(scene.camera)
    per_pixel = 2.0 * orbit.distance * math.tan(math.radians(scene.camera.fov_y) / 2) / height
    right, up = orbit.basis()
    shift = (-dx * right + dy * up) * per_pixel
    target = tuple(float(v) for v in np.add(orbit.target, shift))
    return replace(state, orbit=replace(orbit, target=target))  # type: ignore[arg-type]


def zoom_by(state: ViewState, scene: Scene, steps: float) -> ViewState:
    """Scroll ``steps`` (positive: toward the target): distance * 0.9 ** steps, kept
    beyond twice the near plane."""
    orbit = state.orbit or Orbit.of(scene.camera)
    distance = max(orbit.distance * ZOOM_PER_STEP ** steps, 2.0 * scene.camera.near)
    return replace(state, orbit=replace(orbit, distance=distance))


def apply(scene: Scene, state: ViewState) -> Scene:
    """The scene with the user's changes. Switching a reflective object away from Phong
    shading drops its reflection (reflections are looked up per fragment), a planar
    mirror's too: it becomes an ordinary surface of its own material."""
    objects = []
    for obj in scene.objects:
        material = obj.material
        if state.specular_model is not None:
            material = replace(material, specular_model=state.specular_model)
        shading = state.shading or obj.shading
        if shading != "phong" and material.reflectivity > 0:
            material = replace(material, reflectivity=0.0, mirror=False)
        objects.append(replace(obj, shading=shading, material=material))
    lights = tuple(light if state.shadows else replace(light, casts_shadows=False)
                   for i, light in enumerate(scene.lights) if i not in state.lights_off)
    camera = scene.camera
    if state.orbit is not None:
        camera = replace(camera, eye=state.orbit.eye(), target=state.orbit.target,
                         up=(0.0, 1.0, 0.0))
    return replace(scene, objects=tuple(objects), lights=lights, camera=camera,
                   achromatic=_pick(state.achromatic, scene.achromatic),
                   gated_specular=_pick(state.gated_specular, scene.gated_specular))


def status_line(scene: Scene, state: ViewState, frame_ms: float | None) -> str:
    """One line with the current settings (of the scene as drawn) and the frame time."""
    shading = state.shading or "scene's shading"
    specular = state.specular_model or "scene's specular"
    lights = " ".join(f"{i + 1}{'-' if i in state.lights_off else '+'}"
                      for i in range(len(scene.lights))) or "none"
    casting = any(light.casts_shadows for light in scene.lights)
    shadows = ("on" if state.shadows else "off") if casting else "none"
    timing = f"{frame_ms:.1f} ms" if frame_ms is not None else "-"
    return (f"{shading} | {specular} | "
            f"{'achromatic' if _pick(state.achromatic, scene.achromatic) else 'RGB'} | "
            f"{'gated' if _pick(state.gated_specular, scene.gated_specular) else 'ungated'} | "
            f"lights {lights} | shadows {shadows} | MSAA {state.samples} | {timing}")
